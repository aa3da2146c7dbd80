// Number fields (issue 15.18) show a sensible precision (0.01 for positions and pivots, 0.1 for
// degrees, 0.001 for scale, 0.01 for opacity) and fit what they show, while the document keeps
// the full value: a field committed as it was shown (Enter, Tab) writes nothing, an arrow key
// steps from the full value, a typed value is kept as typed. Node fields, key fields, the
// timeline's duration and the graph's key value.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const X = 1113.4883720930233, Y = 200.123456789, R = 12.3456789, S = [1.23456789, 0.5], O = 0.87654321, PX = 31.2849;
const DOC = {
  format: 'spline-studio', version: 2,
  curves: [{ id: 'c', name: 'Blob', type: 'bezier', closed: true, hidden: false, style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 },
    keys: [[X - 1000, 20.987654321], [X - 950, 30], [X - 975, 80]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) }],
  scene: { width: 800, height: 400, background: '#ffffff', nodes: [{ id: 'n', name: 'Blob', parent: null, hidden: false,
    shape: { curves: ['c'], fillRule: null }, pivot: [PX, 0], translate: [X, Y], rotate: R, scale: S, opacity: O }] },
  animation: { duration: 12.3456, fps: 30, loop: true, tracks: [{ id: 'tx', node: 'n', channel: 'translate.x', type: 'linear', extrapolate: 'hold',
    keys: [{ time: 0, value: X, continuity: 'C0' }, { time: 2, value: X + 100, continuity: 'C0' }] }] },
};

/** The field does not cut off what it shows. */
const fits = (loc) => loc.evaluate((el) => el.scrollWidth <= el.clientWidth + 1);

test('node fields: channel precision, fit, an unchanged commit keeps the full value, arrows step from it', async () => {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.pause(); window.app.setTime(0); window.app.selectNode('n'); }, DOC);
  const inspector = page.locator('#node-inspector');
  const field = (name) => inspector.getByRole('textbox', { name, exact: true });
  const shown = { 'Position x': '1113.49', 'Position y': '200.12', Rotation: '12.3', 'Scale x': '1.235', 'Scale y': '0.5', Opacity: '0.88', 'Pivot x': '31.28' };
  for (const [name, text] of Object.entries(shown)) {
    assert.equal(await field(name).inputValue(), text, name);
    assert.ok(await fits(field(name)), `${name} shows all of "${text}"`);
  }
  const before = await page.evaluate(() => window.app.getDocument());
  // Committed as shown: Enter, then Tab through every field: nothing is written.
  await field('Position x').click();
  await page.keyboard.press('Enter');
  for (let i = 0; i < 7; i++) await page.keyboard.press('Tab');
  const after = await page.evaluate(() => window.app.getDocument());
  assert.deepEqual(after, before, 'no value rounded by committing what the field showed');
  // An arrow steps the full value (Position y: 200.123456789 + 1), Alt by a tenth of the step.
  await field('Position y').click();
  await page.keyboard.press('ArrowUp');
  let n = (await page.evaluate(() => window.app.getDocument())).scene.nodes[0];
  assert.equal(n.translate[1], Number((Y + 1).toFixed(10)));
  assert.equal(await field('Position y').inputValue(), '201.12');
  await field('Scale x').click();
  await page.keyboard.press('Alt+ArrowDown');
  n = (await page.evaluate(() => window.app.getDocument())).scene.nodes[0];
  assert.equal(n.scale[0], Number((S[0] - 0.005).toFixed(10)));
  // A typed value is kept as typed, past the shown precision.
  await field('Rotation').fill('45.678901');
  await page.keyboard.press('Enter');
  n = (await page.evaluate(() => window.app.getDocument())).scene.nodes[0];
  assert.equal(n.rotate, 45.678901);
  assert.equal(await field('Rotation').inputValue(), '45.7');
  assert.deepEqual(page.errors, []);
});

test('key fields, the duration and the graph\'s key value: shown to their precision, fit, unchanged commits write nothing', async () => {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.pause(); window.app.select('c', [0]); }, DOC);
  const keyX = page.getByRole('spinbutton', { name: 'Key x' }), keyY = page.getByRole('spinbutton', { name: 'Key y' });
  assert.equal(await keyX.inputValue(), '113.49');
  assert.equal(await keyY.inputValue(), '20.99');
  assert.ok(await fits(keyX) && await fits(keyY));
  const before = await page.evaluate(() => window.app.getDocument());
  await keyX.click();
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before, 'the key keeps its full position');
  await keyY.click();
  await page.keyboard.press('ArrowDown');
  assert.equal((await page.evaluate(() => window.app.getDocument())).curves[0].keys[0].p[1], Number((20.987654321 - 1).toFixed(10)));
  await page.keyboard.press('Control+z');

  // The duration: 12.346 s, fitting its field; Enter on it writes nothing.
  const duration = page.getByRole('textbox', { name: 'Duration' });
  assert.equal(await duration.inputValue(), '12.346');
  assert.ok(await fits(duration), 'the duration field shows all of 12.346');
  await duration.click();
  await page.keyboard.press('Enter');
  assert.equal((await page.evaluate(() => window.app.getDocument())).animation.duration, 12.3456);

  // The graph: the first key of Position x clicked.
  await page.evaluate(() => window.app.selectNode('n'));
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  const plot = page.getByRole('application', { name: /Graph curves/ });
  await plot.waitFor();
  // Page coordinates of the first key (time 0, value X) of the graph.
  const at = await page.evaluate(async (X) => {
    const { graphOf } = await import('/src/editor/graph/graph.js');
    const g = graphOf(document.querySelector('#timeline'));
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const c = g.editor.camera, r = g.plot.querySelector('.gr-over').getBoundingClientRect();
    return [r.left + (0 - c.x) * c.zoom, r.top + (X - c.y) * c.zoomY];
  }, X);
  await page.mouse.click(at[0], at[1]);
  const value = page.getByRole('textbox', { name: 'Key value' });
  await page.waitForFunction(() => !document.querySelector('[aria-label="Key value"]').disabled);
  assert.equal(await value.inputValue(), '1113.49');
  assert.ok(await fits(value));
  await value.click();
  await page.keyboard.press('Enter');
  assert.equal((await page.evaluate(() => window.app.getDocument())).animation.tracks[0].keys[0].value, X, 'the key keeps its full value');
  assert.deepEqual(page.errors, []);
});
