// The page's size label (issue 15.19) is drawn outside the page, clear of the artwork: above the
// page's top-left corner, or below its bottom-left corner when there is no room above in the
// window or a drawing spills over the page's top edge there. Pixels of the stage as seen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const rect = (id, x0, y0, x1, y1, fill) => ({ id, name: id, type: 'bezier', closed: true, hidden: false, style: { stroke: 'none', fill, width: 0 },
  keys: [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
const DOC = (curves) => ({ format: 'spline-studio', version: 2, curves, scene: { width: 400, height: 300, background: '#ffffff', nodes: [] },
  animation: { duration: 1, fps: 30, loop: true, tracks: [] } });

/** Pixels of the label's grey type (#9aa3af, antialiased) in screen box [x0, y0, x1, y1] of the stage. */
const labelPixels = (page, box) => page.evaluate(([x0, y0, x1, y1]) => {
  const d = window.app.stagePixels(x0, y0, x1 - x0, y1 - y0);
  let n = 0;
  for (let i = 0; i < d.length; i += 4) {
    const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
    if (r > 110 && r < 195 && Math.abs(r - g) < 16 && b - r > 5 && b - r < 30) n++;
  }
  return n;
}, box);

/** Open with the page's top-left corner at (left, top) of the stage, zoom 1, no grid. */
async function openAt(curves, left, top) {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  await page.evaluate(({ d, left, top }) => { window.app.loadDocument(d); window.app.setCamera({ x: -left, y: -top, zoom: 1 }); }, { d: DOC(curves), left, top });
  if (await page.getByRole('button', { name: 'Grid', exact: true }).getAttribute('aria-pressed') === 'true') await page.getByRole('button', { name: 'Grid', exact: true }).click();
  return page;
}
const ABOVE = (l, t) => [l, t - 16, l + 80, t - 1], BELOW = (l, t) => [l, t + 302, l + 80, t + 318], INSIDE = (l, t) => [l + 2, t + 2, l + 398, t + 298];

test('with room and nothing there: above the top-left corner, never inside the page', async () => {
  const page = await openAt([rect('a', 100, 100, 300, 200, '#fde68a')], 200, 200);
  assert.ok(await labelPixels(page, ABOVE(200, 200)) > 20, 'the label above the page');
  assert.equal(await labelPixels(page, BELOW(200, 200)), 0);
  assert.equal(await labelPixels(page, INSIDE(200, 200)), 0, 'nothing of it inside the page');
  assert.deepEqual(page.errors, []);
});

test('artwork over the page\'s top edge: the label goes below the bottom-left corner, clear of it', async () => {
  const page = await openAt([rect('sky', -30, -60, 220, 40, '#fde68a')], 200, 200);
  assert.ok(await labelPixels(page, BELOW(200, 200)) > 20, 'the label below the page');
  assert.equal(await labelPixels(page, ABOVE(200, 200)), 0);
  assert.equal(await labelPixels(page, INSIDE(200, 200)), 0);
  // With the artwork gone, the label is above again.
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [], scene: { width: 400, height: 300, background: '#ffffff', nodes: [] }, animation: { duration: 1, fps: 30, loop: true, tracks: [] } }));
  await page.evaluate(() => window.app.setCamera({ x: -200, y: -200, zoom: 1 }));
  assert.ok(await labelPixels(page, ABOVE(200, 200)) > 20);
  assert.deepEqual(page.errors, []);
});

test('no room above in the window (the page\'s top at the canvas edge): below the bottom-left corner', async () => {
  const page = await openAt([], 200, 6);
  assert.ok(await labelPixels(page, BELOW(200, 6)) > 20, 'the label below the page');
  assert.equal(await labelPixels(page, [200, 0, 280, 6]), 0, 'no clipped label at the top');
  assert.deepEqual(page.errors, []);
});
