// Helpers for browser tests: act with the real mouse and keyboard at document coordinates, then
// read the model through window.app.
export const getDoc = (page) => page.evaluate(() => window.app.getDocument());
export const toPage = (page, p) => page.evaluate((q) => window.app.worldToScreen(q), p);

export async function clickWorld(page, p, { modifiers = [] } = {}) {
  const [x, y] = await toPage(page, p);
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.click(x, y);
  for (const m of modifiers) await page.keyboard.up(m);
}

/** Press at `from`, move in steps to `to` (world coordinates), optionally release. */
export async function dragWorld(page, from, to, { steps = 8, modifiers = [], release = true } = {}) {
  const [x0, y0] = await toPage(page, from);
  const [x1, y1] = await toPage(page, to);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (const m of modifiers) await page.keyboard.down(m);
  for (let i = 1; i <= steps; i++) await page.mouse.move(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps);
  if (release) await page.mouse.up();
  for (const m of modifiers) await page.keyboard.up(m);
}

/**
 * Resolve after `n` animation frames of the page (2 by default: a frame begun after the call has
 * run, so what the page does on the next frame is done). The positive signal that the page has
 * processed an event, where a test asserts that something did not happen.
 */
export const frames = (page, n = 2) => page.evaluate((n) => new Promise((ok) => {
  let k = 0;
  const f = () => (++k >= n ? ok() : requestAnimationFrame(f));
  requestAnimationFrame(f);
}), n);
export const nextFrame = (page) => frames(page, 2);

/** `promise`, or a failure saying `what` did not happen if it has not settled within `ms`. */
export function within(promise, ms, what) {
  let timer;
  const late = new Promise((_, no) => { timer = setTimeout(() => no(new Error(`${what} (waited ${ms} ms)`)), ms); });
  return Promise.race([promise, late]).finally(() => clearTimeout(timer));
}

/** Load a document made of the given curves and fit it to the view. */
export async function loadCurves(page, curves) {
  await page.evaluate((cs) => window.app.loadDocument({ format: 'spline-studio', version: 1, curves: cs }), curves);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
}

export const bezierKey = (p, hin, hout, continuity = 'C1') => ({ p, in: hin, out: hout, continuity });

/** One-sided derivatives d/du at each joint of a curve: [{ left, right }], computed in the page by the core. */
export function jointDerivatives(page, curveIndex = 0) {
  return page.evaluate(async (ci) => {
    const S = await import('/src/splines/index.js');
    const c = window.app.getDocument().curves[ci];
    const m = S.segmentCount(c), out = [];
    for (let j = 1; j < (c.closed ? m + 1 : m); j++) {
      const l = S.segmentAt(c, (j - 1) % m, 1).d1, r = S.segmentAt(c, j % m, 0).d1;
      out.push({ left: l.map((v) => v * m), right: r.map((v) => v * m) });
    }
    return out;
  }, curveIndex);
}

/**
 * How far the first curve of the document now is from `old` as a shape (the largest distance from
 * a sample of either to the other), and how many keys it has.
 */
export function shapeGap(page, old) {
  return page.evaluate(async (was) => {
    const S = await import('/src/splines/index.js');
    const now = window.app.getDocument().curves[0];
    let worst = 0;
    for (let k = 0; k <= 200; k++) worst = Math.max(worst, S.nearest(now, S.pointAt(was, k / 200)).distance, S.nearest(was, S.pointAt(now, k / 200)).distance);
    return { worst, keys: now.keys.length };
  }, old);
}

/** The camera that puts world (0, 0) at the canvas centre at zoom 1. */
export const centreView = (page) => page.evaluate(() => { const v = window.app.getViewport(); window.app.setCamera({ x: -v.width / 2, y: -v.height / 2, zoom: 1 }); });

export async function toolPath(page) { return page.evaluate(() => window.app.toolPath()); }
