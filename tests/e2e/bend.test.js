// Bending a segment by a plain drag, as in Inkscape's node tool, with the real mouse: on the
// selected curve a drag from a segment (away from keys and handles) bends it, the curve passing
// through the point where the mouse lets go, its keys staying, one undo step, Esc cancelling; on a
// curve not selected the same drag still selects and moves the curve.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, toPage, loadCurves, bezierKey } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
// Segment 0 is a symmetric hump: at t = 1/2 it is at (-100, -75) with a horizontal tangent, so a
// press rounded to a whole pixel there is within half a pixel of the curve.
const hump = {
  id: 'c1', name: 'Hump', type: 'bezier', closed: false, style,
  keys: [bezierKey([-200, 0], [-220, 0], [-150, -100], 'C0'), bezierKey([0, 0], [-50, -100], [50, 100], 'C1'), bezierKey([200, 0], [150, 100], [220, 0], 'C0')],
};
const line = {
  id: 'c2', name: 'Line', type: 'bezier', closed: false, style,
  keys: [bezierKey([-200, 150], [-200, 150], [-100, 150], 'C0'), bezierKey([200, 150], [100, 150], [200, 150], 'C0')],
};

/** The distance in screen pixels from page point q to a curve of the document, and the nearest u. */
const pixelsFromCurve = (page, id, q) => page.evaluate(async ([cid, pt]) => {
  const S = await import('/src/splines/index.js');
  const c = window.app.getDocument().curves.find((x) => x.id === cid);
  const r = S.nearest(c, window.app.screenToWorld(pt));
  return { px: r.distance * window.app.getCamera().zoom, u: r.u };
}, [id, q]);

// Two animation frames: what the page draws for the events so far is on screen.
const frames = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));

// Whether the screen shows a dark (stroke) pixel within 1 px of page point q.
async function darkAt(page, [x, y]) {
  await frames(page);
  const png = await page.screenshot({ clip: { x: Math.round(x) - 1, y: Math.round(y) - 1, width: 3, height: 3 } });
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height), ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    const d = ctx.getImageData(0, 0, bmp.width, bmp.height).data;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 300) return true;
    return false;
  }, png.toString('base64'));
}

async function mouseDrag(page, [x0, y0], [x1, y1], { steps = 10, release = true } = {}) {
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps);
  if (release) await page.mouse.up();
}

test('a plain drag on a segment of the selected curve bends it through the release point; keys stay; one undo; Esc cancels', async () => {
  const page = await env.open();
  await loadCurves(page, [hump, line]);
  const loaded = await getDoc(page), before = loaded.curves[0];
  const mid = await toPage(page, [-100, -75]);
  const press = [Math.round(mid[0]), Math.round(mid[1])];
  assert.ok((await pixelsFromCurve(page, 'c1', press)).px <= 0.5, 'the press is on the curve');
  await page.mouse.click(press[0], press[1]); // select the curve
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), 'c1');
  assert.deepEqual((await getDoc(page)).curves[0], before, 'a click bends nothing');
  const depth = await page.evaluate(() => window.app.undoDepth());

  const release = [press[0] + 40, press[1] - 50];
  await mouseDrag(page, press, release);
  const after = (await getDoc(page)).curves[0];
  const through = await pixelsFromCurve(page, 'c1', release);
  assert.ok(through.px < 0.5, `the curve passes ${through.px} px from the release point`);
  assert.ok(through.u > 0.05 && through.u < 0.45, `and there with segment 0 (u = ${through.u})`);
  assert.deepEqual(after.keys.map((k) => k.p), before.keys.map((k) => k.p), 'the keys did not move');
  assert.notDeepEqual(after.keys[0].out, before.keys[0].out, 'the segment\'s handles did');
  assert.equal(await page.evaluate(() => window.app.undoDepth()), depth + 1, 'one undo step');
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Bend segment');
  assert.deepEqual((await getDoc(page)).curves[1], loaded.curves[1], 'the other curve is untouched');
  // What is drawn: the stroke at the release point, and no longer where the press was.
  assert.equal(await darkAt(page, release), true, 'stroke drawn through the release point');
  assert.equal(await darkAt(page, press), false, 'stroke gone from the pressed point');

  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).curves[0], before, 'undo gives the curve back');

  // Esc in the middle of the drag restores the curve; the release then does nothing.
  await mouseDrag(page, press, [press[0] - 30, press[1] + 60], { release: false });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'select.dragging');
  assert.notDeepEqual((await getDoc(page)).curves[0], before, 'the drag shows the bend');
  await page.keyboard.press('Escape');
  await page.mouse.up();
  assert.deepEqual((await getDoc(page)).curves[0], before);
  assert.equal(await page.evaluate(() => window.app.undoDepth()), depth);
  assert.deepEqual(page.errors, []);
});

test('a drag on a curve that is not selected still selects it and moves it whole', async () => {
  const page = await env.open();
  await loadCurves(page, [hump, line]);
  const loaded = await getDoc(page);
  // The hump selected: a drag on the line (not selected) moves the line.
  const mid = await toPage(page, [-100, -75]);
  await page.mouse.click(Math.round(mid[0]), Math.round(mid[1]));
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), 'c1');
  // Positions read to the view's precision (snap.js roundToView): a thousandth here.
  const zoom = await page.evaluate(() => window.app.getCamera().zoom);
  const on = await toPage(page, [0, 150]);
  await mouseDrag(page, on, [on[0] + 60, on[1] + 30]);
  const doc = await getDoc(page);
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), 'c2', 'the press selected the line');
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Move curve');
  doc.curves[1].keys.forEach((k, i) => {
    const was = line.keys[i].p;
    assert.ok(Math.abs(k.p[0] - was[0] - 60 / zoom) < 2e-3 && Math.abs(k.p[1] - was[1] - 30 / zoom) < 2e-3, `key ${i} moved by the drag: ${k.p}`);
  });
  assert.deepEqual(doc.curves[0], loaded.curves[0], 'the selected hump is untouched');
  // With nothing selected, a drag on the hump moves it too.
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), null);
  await mouseDrag(page, mid, [mid[0] - 20, mid[1] + 40]);
  const moved = (await getDoc(page)).curves[0];
  moved.keys.forEach((k, i) => {
    const was = hump.keys[i].p;
    assert.ok(Math.abs(k.p[0] - was[0] + 20 / zoom) < 2e-3 && Math.abs(k.p[1] - was[1] - 40 / zoom) < 2e-3, `hump key ${i}: ${k.p}`);
  });
  assert.deepEqual(page.errors, []);
});
