// Browser tests written against mutations that the suites let pass (issue 7, "Tests that would
// catch a broken editor"), where a person's action is the point: a drag the document refuses,
// a window resize, a Shift box selection. Real mouse and keyboard; the model through window.app.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, dragWorld, clickWorld } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const curve = (id, pts) => ({ id, name: id, type: 'bezier', closed: false, keys: pts.map(corner), style: { stroke: '#1f2937', fill: 'none', width: 2 } });
const selection = (page) => page.evaluate(() => window.app.getSelection());
const load = (page, curves, camera) => page.evaluate(([cs, cam]) => {
  window.app.loadDocument({ format: 'spline-studio', version: 1, curves: cs });
  if (cam) window.app.editor.setCamera(cam);
  window.app.view.renderNow();
}, [curves, camera]);

test('a key dragged past the coordinate limit is refused with a message: the document and the selection stay as they were', async () => {
  const page = await env.open();
  // At the smallest zoom a pixel is 100 units: the key 60 units inside 1e9 crosses it in a few pixels.
  await load(page, [curve('a', [[1e9 - 60, 0], [1e9 - 3000, 0]]), curve('b', [[1e9 - 3000, 1500], [1e9 - 6000, 1500]])], { x: 1e9 - 60000, y: -30000, zoom: 0.01 });
  await clickWorld(page, [1e9 - 1500, 0]); // the stroke: selects the curve
  await clickWorld(page, [1e9 - 60, 0]); // then its key
  assert.deepEqual(await selection(page), { curveId: 'a', keys: [0] });
  const before = await getDoc(page);
  const depth = await page.evaluate(() => {
    window.__messages = [];
    window.app.editor.on((what) => { if (what.message) window.__messages.push(what.message.text); });
    return window.app.editor.history.past.length;
  });
  await dragWorld(page, [1e9 - 60, 0], [1e9 + 1940, 0]);
  await page.waitForFunction(() => window.__messages.some((m) => /That edit was not made: .*1e9/.test(m)));
  assert.match(await page.locator('#toasts').innerText(), /That edit was not made/, 'the message is shown');
  assert.deepEqual(await getDoc(page), before, 'nothing moved');
  assert.deepEqual(await selection(page), { curveId: 'a', keys: [0] }, 'the key is still selected');
  assert.equal(await page.evaluate(() => window.app.editor.history.past.length), depth, 'no undo entry was added');
  assert.equal(await page.evaluate(() => window.app.editor.inTransaction), false);
  assert.deepEqual(page.errors, []);
});

test('resizing the window keeps the world point at the centre of the canvas where it was', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  await load(page, [curve('a', [[0, 0], [200, 100]])], { x: -123.5, y: -77.25, zoom: 1.75 });
  const centreOf = () => page.evaluate(() => {
    const e = window.app.editor, { width, height } = e.viewport;
    return { size: [width, height], world: [width / 2 / e.camera.zoom + e.camera.x, height / 2 / e.camera.zoom + e.camera.y], zoom: e.camera.zoom };
  });
  const start = await centreOf();
  for (const [w, h] of [[900, 700], [1400, 620], [1024, 900]]) {
    const was = (await centreOf()).size;
    await page.setViewportSize({ width: w, height: h });
    await page.waitForFunction(([pw, ph]) => { const v = window.app.editor.viewport; return v.width !== pw || v.height !== ph; }, was);
    const now = await centreOf();
    assert.ok(Math.abs(now.world[0] - start.world[0]) < 1e-9 && Math.abs(now.world[1] - start.world[1]) < 1e-9, `centre ${now.world} after ${w}x${h}, was ${start.world}`);
    assert.equal(now.zoom, start.zoom);
  }
  assert.deepEqual(page.errors, []);
});

test('a Shift box over keys of the selected curve and of a curve with more keys adds the selected curve\'s keys', async () => {
  const page = await env.open();
  await load(page, [curve('a', [[100, 100], [400, 400], [500, 400]]), curve('b', [[120, 120], [140, 130], [160, 120], [600, 600]])], { x: 0, y: 0, zoom: 1 });
  await clickWorld(page, [450, 400]); // a's stroke
  await clickWorld(page, [500, 400]); // a's last key
  assert.deepEqual(await selection(page), { curveId: 'a', keys: [2] });
  // Shift held from before the press (a press on empty canvas without it clears the selection).
  await page.keyboard.down('Shift');
  await dragWorld(page, [60, 40], [200, 200]);
  await page.keyboard.up('Shift');
  await page.waitForFunction(() => window.app.toolPath() === 'select.idle');
  assert.deepEqual(await selection(page), { curveId: 'a', keys: [0, 2] }, 'a\'s key joins the selection though b has three keys in the box');
  // A plain box starts afresh: the curve with the most keys in it.
  await dragWorld(page, [60, 40], [200, 200]);
  await page.waitForFunction(() => window.app.toolPath() === 'select.idle');
  assert.deepEqual(await selection(page), { curveId: 'b', keys: [0, 1, 2] });
  assert.deepEqual(page.errors, []);
});
