// The Curves panel and the Show math panel, used with the real mouse and keyboard.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, loadCurves, clickWorld } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const three = [
  { id: 'a', name: 'Alpha', type: 'bezier', closed: true, keys: [[0, 0], [100, 0], [50, 80]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) },
  { id: 'b', name: 'Beta', type: 'catmull-rom', keys: [[150, 0], [200, 60], [260, 0]].map((p) => ({ p })) },
  { id: 'c', name: '<img src=x onerror=alert(1)>', type: 'bspline', keys: [[300, 0], [350, 80], [400, 0], [450, 80]].map((p) => ({ p })) },
];

test('the Curves panel lists curves top-most first; rename, hide, reorder and delete are undoable', async () => {
  const page = await env.open();
  await loadCurves(page, three);
  const items = page.getByRole('listitem');
  assert.deepEqual(await items.evaluateAll((els) => els.map((e) => e.getAttribute('aria-label'))), ['<img src=x onerror=alert(1)>', 'Beta', 'Alpha']);
  assert.equal(await page.locator('#curves-panel img').count(), 0, 'a name is text, never markup');

  const beta = page.getByRole('listitem', { name: 'Beta', exact: true });
  await beta.getByRole('button', { name: 'Rename', exact: true }).click();
  const box = page.getByRole('textbox', { name: 'Curve name' });
  await box.fill('Wave');
  await box.press('Enter');
  assert.equal((await getDoc(page)).curves[1].name, 'Wave');

  await page.getByRole('listitem', { name: 'Alpha', exact: true }).getByRole('button', { name: 'Hide', exact: true }).click();
  assert.equal((await getDoc(page)).curves[0].hidden, true);

  await page.getByRole('listitem', { name: 'Alpha', exact: true }).getByRole('button', { name: 'Move up', exact: true }).click();
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), ['b', 'a', 'c']);

  await page.getByRole('listitem', { name: 'Wave', exact: true }).getByRole('button', { name: 'Delete curve', exact: true }).click();
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), ['a', 'c']);

  await page.locator('#stage').focus();
  for (let k = 0; k < 4; k++) await page.keyboard.press('Control+z');
  const back = await getDoc(page);
  assert.deepEqual(back.curves.map((c) => [c.id, c.name, c.hidden]), [['a', 'Alpha', false], ['b', 'Beta', false], ['c', three[2].name, false]]);
  assert.deepEqual(page.errors, []);
});

test('style: stroke and fill colours and width, with one undo entry per change', async () => {
  const page = await env.open();
  await loadCurves(page, three);
  await page.getByRole('listitem', { name: 'Alpha', exact: true }).click();
  const before = (await page.evaluate(() => window.app.undoDepth()));
  await page.locator('.curve-style').getByLabel('Stroke colour', { exact: true }).fill('#ff0000'); // the Curves panel's (the Node inspector has its own)
  await page.getByRole('checkbox', { name: 'Fill', exact: true }).check();
  await page.locator('.curve-style').getByLabel('Fill colour', { exact: true }).fill('#00ff00');
  const width = page.getByRole('spinbutton', { name: 'Width', exact: true });
  await width.fill('5');
  await width.press('Enter');
  const c = (await getDoc(page)).curves[0];
  assert.deepEqual(c.style, { stroke: '#ff0000', fill: '#00ff00', width: 5 });
  assert.equal(await page.evaluate(() => window.app.undoDepth()) - before, 4);
  // The canvas shows the new fill inside the triangle.
  const px = await page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const canvas = document.querySelector('#scene'), rect = canvas.getBoundingClientRect(), dpr = canvas.width / rect.width;
    const [x, y] = window.app.worldToScreen([50, 30]);
    return Array.from(window.app.stagePixels(Math.round((x - rect.left) * dpr), Math.round((y - rect.top) * dpr), 1, 1));
  });
  assert.deepEqual(px.slice(0, 3), [0, 255, 0]);
});

test('Show math explains the selected segment: matrix, geometry, coefficients equal to the core, and t drives the construction', async () => {
  const page = await env.open();
  await loadCurves(page, three);
  assert.equal(await page.locator('#math-panel').isHidden(), true);
  await page.getByRole('button', { name: 'Show math', exact: true }).click();
  await page.getByText('Select a curve (click it) to see the math of one of its segments.').waitFor();
  // Click the Catmull-Rom curve on its first segment.
  const p = await page.evaluate(async () => (await import('/src/splines/index.js')).pointAt(window.app.getDocument().curves[1], 0.25));
  await clickWorld(page, p);
  const panel = page.locator('#math-panel');
  await panel.getByText(/Segment 1 of 2 · Catmull-Rom/).waitFor();
  const shown = await panel.locator('td[data-coef]').evaluateAll((tds) => tds.map((td) => ({ coef: td.dataset.coef, axis: td.dataset.axis, value: Number(td.dataset.value) })));
  const compiled = await page.evaluate(async () => Array.from((await import('/src/splines/index.js')).compile(window.app.getDocument().curves[1]).coef.slice(0, 8)));
  const order = ['a', 'b', 'c', 'd'];
  for (const { coef, axis, value } of shown) assert.equal(value, compiled[(axis === 'x' ? 0 : 4) + order.indexOf(coef)], `${coef}_${axis}`);
  assert.equal(shown.length, 8);
  // Drag the t slider with the keyboard and the mouse: the editor's t follows and the canvas redraws.
  const slider = panel.getByRole('slider', { name: 't' });
  await slider.scrollIntoViewIfNeeded();
  const bb = await slider.boundingBox();
  await page.mouse.click(bb.x + bb.width * 0.8, bb.y + bb.height / 2);
  const t = await page.evaluate(() => window.app.editor.mathT);
  assert.ok(Math.abs(t - 0.8) < 0.08, `t = ${t}`);
  // The red point of the construction is drawn at P(t) on the overlay.
  const red = await page.evaluate(async (tt) => {
    const S = await import('/src/splines/index.js');
    const c = window.app.getDocument().curves[1];
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const [x, y] = window.app.worldToScreen(S.segmentAt(c, 0, tt).point);
    const canvas = document.querySelector('#overlay'), rect = canvas.getBoundingClientRect(), dpr = canvas.width / rect.width;
    return Array.from(canvas.getContext('2d').getImageData(Math.round((x - rect.left) * dpr), Math.round((y - rect.top) * dpr), 1, 1).data);
  }, t);
  assert.ok(red[0] > 180 && red[1] < 90 && red[2] < 90, `red point at P(t): ${red}`);
  assert.deepEqual(page.errors, []);
});
