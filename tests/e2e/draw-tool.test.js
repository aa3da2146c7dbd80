// The Draw tool (F) with the real mouse: a stroke becomes one Bezier curve within the tolerance,
// corners where it turns sharply, one undo entry; Esc mid-stroke adds nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, loadCurves, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Press at the first page point, move through the rest, release (unless release is false). */
async function stroke(page, points, { release = true } = {}) {
  await page.mouse.move(points[0][0], points[0][1]);
  await page.mouse.down();
  for (const [x, y] of points.slice(1)) await page.mouse.move(x, y);
  if (release) await page.mouse.up();
}

/** Page points of a circle about the world origin (whole pixels: what a mouse reports). */
async function circlePoints(page, r, n = 72) {
  const [cx, cy] = await page.evaluate(() => window.app.worldToScreen([0, 0]));
  return Array.from({ length: n + 1 }, (_, i) => [Math.round(cx + r * Math.cos((2 * Math.PI * i) / n)), Math.round(cy + r * Math.sin((2 * Math.PI * i) / n))]);
}

/** Page points along a square of side 2h about the world origin, from its top-left corner round to it. */
async function squarePoints(page, h, per = 20) {
  const [cx, cy] = await page.evaluate(() => window.app.worldToScreen([0, 0]));
  const c = [[cx - h, cy - h], [cx + h, cy - h], [cx + h, cy + h], [cx - h, cy + h]];
  const out = [];
  for (let k = 0; k < 4; k++) {
    const a = c[k], b = c[(k + 1) % 4];
    for (let i = 0; i < per; i++) out.push([Math.round(a[0] + ((b[0] - a[0]) * i) / per), Math.round(a[1] + ((b[1] - a[1]) * i) / per)]);
  }
  out.push(out[0]);
  return out;
}

/** The largest distance from the page points (as world points) to curve i, by the core's exact nearest point. */
function worstDistance(page, points, i = 0) {
  return page.evaluate(async ({ pts, i }) => {
    const S = await import('/src/splines/index.js');
    const c = window.app.getDocument().curves[i];
    return Math.max(...pts.map((p) => S.nearest(c, window.app.screenToWorld(p)).distance));
  }, { pts: points, i });
}

test('F draws: a circle-ish stroke becomes one closed smooth Bezier curve within the tolerance; Ctrl+Z removes it', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await centreView(page);
  await page.locator('#stage').focus();
  await page.keyboard.press('f');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'draw.idle');
  assert.equal(await page.locator('.tool-options').isVisible(), true, 'the tolerance field shows with the Draw tool');
  assert.equal(await page.locator('.tool-options input').inputValue(), '2');
  const pts = await circlePoints(page, 150);
  await stroke(page, pts, { release: false });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'draw.drawing');
  await page.screenshot({ path: '/tmp/draw-live.png' });
  await page.mouse.up();
  await page.screenshot({ path: '/tmp/draw-circle.png' });
  const doc = await getDoc(page);
  assert.equal(doc.curves.length, 1);
  const c = doc.curves[0];
  assert.equal(c.type, 'bezier');
  assert.equal(c.closed, true, 'ending where it began closes the curve');
  assert.ok(c.keys.length >= 3 && c.keys.length <= 16, `${c.keys.length} keys`);
  assert.ok(c.keys.every((k) => k.continuity !== 'C0'), `no corner on a circle: ${c.keys.map((k) => k.continuity)}`);
  const zoom = await page.evaluate(() => window.app.getCamera().zoom);
  const worst = await worstDistance(page, pts);
  assert.ok(worst <= 2 / zoom + 1e-9, `every sample within the tolerance (2 px): worst ${worst}`);
  assert.deepEqual(await page.evaluate(() => window.app.getSelection()), { curveId: c.id, keys: [] }, 'the new curve is selected');
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves.length, 0, 'one undo removes the stroke');
  await page.keyboard.press('Control+Shift+z');
  assert.equal((await getDoc(page)).curves.length, 1);
  assert.deepEqual(page.errors, []);
});

test('a square stroke has exactly four corners (C0) at its corners', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await centreView(page);
  await page.locator('#stage').focus();
  await page.keyboard.press('f');
  const pts = await squarePoints(page, 120);
  await stroke(page, pts);
  const c = (await getDoc(page)).curves[0];
  assert.equal(c.closed, true);
  const corners = c.keys.filter((k) => k.continuity === 'C0');
  assert.equal(corners.length, 4, `continuity ${c.keys.map((k) => k.continuity)}`);
  const worldCorners = await page.evaluate((q) => q.map((p) => window.app.screenToWorld(p)), [pts[0], pts[20], pts[40], pts[60]]);
  for (const w of worldCorners) assert.ok(corners.some((k) => Math.hypot(k.p[0] - w[0], k.p[1] - w[1]) < 1e-6), `a corner key at ${w}`);
  assert.ok(await worstDistance(page, pts) <= 2 + 1e-9);
  assert.deepEqual(page.errors, []);
});

test('Esc mid-stroke adds nothing; a larger tolerance gives fewer keys', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await centreView(page);
  await page.locator('#stage').focus();
  await page.keyboard.press('f');
  const pts = await circlePoints(page, 150);
  const undos = () => page.evaluate(() => window.app.undoDepth());
  const before = await undos();
  await stroke(page, pts.slice(0, 40), { release: false });
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'draw.idle');
  for (const [x, y] of pts.slice(40, 50)) await page.mouse.move(x, y);
  await page.mouse.up();
  assert.equal((await getDoc(page)).curves.length, 0, 'nothing added');
  assert.equal(await undos(), before, 'no undo entry either');
  // A cancelled pointer (the system took it) mid-stroke adds nothing either.
  await stroke(page, pts.slice(0, 30), { release: false });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'draw.drawing');
  await page.evaluate(() => document.querySelector('#overlay').dispatchEvent(new PointerEvent('pointercancel', { pointerId: 1, bubbles: true })));
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'draw.idle');
  await page.mouse.up();
  assert.equal((await getDoc(page)).curves.length, 0, 'nothing added after pointercancel');
  assert.equal(await undos(), before);

  // A wavy open stroke at 1 px and at 10 px.
  const [cx, cy] = await page.evaluate(() => window.app.worldToScreen([0, 0]));
  const wave = Array.from({ length: 121 }, (_, i) => [Math.round(cx - 300 + 5 * i), Math.round(cy + 60 * Math.sin(i / 9))]);
  const keysAt = async (tol) => {
    await page.locator('.tool-options input').fill(String(tol));
    await page.locator('.tool-options input').press('Enter');
    await stroke(page, wave);
    const doc = await getDoc(page);
    const c = doc.curves[doc.curves.length - 1];
    assert.equal(c.closed, false);
    assert.ok(await worstDistance(page, wave, doc.curves.length - 1) <= tol + 1e-9, `within ${tol} px`);
    return c.keys.length;
  };
  const fine = await keysAt(1), coarse = await keysAt(10);
  assert.ok(coarse < fine, `10 px: ${coarse} keys, 1 px: ${fine} keys`);
  assert.deepEqual(page.errors, []);
});
