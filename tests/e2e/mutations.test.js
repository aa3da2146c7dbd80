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
  if (cam) window.app.setCamera(cam);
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
    return window.app.undoDepth();
  });
  await dragWorld(page, [1e9 - 60, 0], [1e9 + 1940, 0]);
  await page.waitForFunction(() => window.__messages.some((m) => /That edit was not made: .*1e9/.test(m)));
  assert.match(await page.locator('#toasts').innerText(), /That edit was not made/, 'the message is shown');
  assert.deepEqual(await getDoc(page), before, 'nothing moved');
  assert.deepEqual(await selection(page), { curveId: 'a', keys: [0] }, 'the key is still selected');
  assert.equal(await page.evaluate(() => window.app.undoDepth()), depth, 'no undo entry was added');
  assert.equal(await page.evaluate(() => window.app.inTransaction()), false);
  assert.deepEqual(page.errors, []);
});

test('resizing the window keeps the world point at the centre of the canvas where it was', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  await load(page, [curve('a', [[0, 0], [200, 100]])], { x: -123.5, y: -77.25, zoom: 1.75 });
  const centreOf = () => page.evaluate(() => {
    const { width, height } = window.app.getViewport(), cam = window.app.getCamera();
    return { size: [width, height], world: [width / 2 / cam.zoom + cam.x, height / 2 / cam.zoom + cam.y], zoom: cam.zoom };
  });
  const start = await centreOf();
  for (const [w, h] of [[900, 700], [1400, 620], [1024, 900]]) {
    const was = (await centreOf()).size;
    await page.setViewportSize({ width: w, height: h });
    await page.waitForFunction(([pw, ph]) => { const v = window.app.getViewport(); return v.width !== pw || v.height !== ph; }, was);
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

test('a drag redraws every segment the moving key shapes: no stale piece left on the cached scene, the new pieces on the overlay', async () => {
  const page = await env.open();
  const keys = Array.from({ length: 9 }, (_, i) => ({ p: [100 + i * 70, 300 + (i % 2) * 60], continuity: 'C2' }));
  await load(page, [{ id: 'b', name: 'b', type: 'bspline', closed: false, keys, style: { stroke: '#1f2937', fill: 'none', width: 3 } }], { x: 0, y: 0, zoom: 1 });
  await clickWorld(page, [380, 320]); // on the curve: selects it, its control polygon and keys show
  await page.waitForFunction(() => window.app.getSelection().curveId === 'b');
  await dragWorld(page, keys[4].p, [keys[4].p[0] + 10, keys[4].p[1] - 140], { release: false });
  await page.waitForFunction(() => window.app.inTransaction() && window.app.getShownDocument().curves[0].keys[4].p[1] < 200);
  const report = await page.evaluate(async () => {
    const { segmentsOfKey, segmentAt, segmentCount } = await import('/src/splines/index.js');
    const ed = window.app.editor, cam = ed.camera;
    window.app.view.renderNow();
    const toCanvas = (p) => [Math.round((p[0] - cam.x) * cam.zoom), Math.round((p[1] - cam.y) * cam.zoom)];
    const dark = (px) => { for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] < 300 && px[i + 3] > 128) return true; return false; };
    const scene = ([x, y]) => dark(window.app.stagePixels(x - 2, y - 2, 5, 5));
    const over = document.querySelector('#overlay'), c = document.createElement('canvas');
    c.width = 5; c.height = 5;
    const cx = c.getContext('2d', { willReadFrequently: true });
    const overlay = ([x, y]) => { cx.clearRect(0, 0, 5, 5); cx.drawImage(over, x - 2, y - 2, 5, 5, 0, 0, 5, 5); return dark(cx.getImageData(0, 0, 5, 5).data); };
    const base = ed.tx.base.curves[0], now = ed.doc.curves[0];
    const moving = new Set(segmentsOfKey(now, 4));
    const out = { moving: [...moving], stale: [], missing: [], lost: [] };
    for (let s = 0; s < segmentCount(now); s++) for (const t of [0.25, 0.5, 0.75]) {
      const was = toCanvas(segmentAt(base, s, t).point), is = toCanvas(segmentAt(now, s, t).point);
      if (moving.has(s)) {
        if (Math.hypot(was[0] - is[0], was[1] - is[1]) > 10 && scene(was)) out.stale.push([s, t]);
        if (!overlay(is)) out.missing.push([s, t]);
      } else if (!scene(was)) out.lost.push([s, t]);
    }
    return out;
  });
  await page.mouse.up();
  assert.ok(report.moving.length >= 3, `the key shapes several segments: ${report.moving}`);
  assert.deepEqual(report.stale, [], 'no old piece of a moving segment is left on the scene');
  assert.deepEqual(report.missing, [], 'every moving segment is drawn where it is now');
  assert.deepEqual(report.lost, [], 'the segments that do not move stay on the scene');
  assert.deepEqual(page.errors, []);
});
