// Chromium as an independent reference for path data: the browser measures the ORIGINAL d and the
// d we write from our curves; both must describe the same shape.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser } from './harness.js';
import { fromPathData, toPathData, curveToPathData } from '../../src/splines/svgpath.js';

const FRACTIONS = [0, 0.1, 0.25, 0.4, 0.5, 0.63, 0.8, 0.95, 1];
const TRICKY = [
  ['arc flags touching the next number', 'm10 10 a25,25 0 1125,25'],
  ['arc flags touching, both large arcs', 'M30 30a20,20 0 1020,0a20 20 0 10-20 0z'],
  ['full circle from two arcs', 'M0 50 A50 50 0 1 0 100 50 A50 50 0 1 0 0 50 Z'],
  ['rotated elliptic arcs', 'M100 80 A60 30 30 1 0 130 110 a10 20 -45 0 1 -20 10'],
  // Scaled-up radii make a half ellipse, where the centre depends on sqrt(1/d - 1/4) with d -> 4:
  // Chromium computes it in float, so a rotated case there differs by sqrt(float eps) * r (~0.01).
  // These cases keep its float arithmetic exact.
  ['arc radii too small are scaled up', 'M0 0 A1 1 0 0 1 100 0 a2 1 0 1 1 0 50'],
  ['arc with a zero radius is a line', 'M0 0 A0 20 0 0 1 40 10 a10 0 0 1 1 10 10'],
  ['repeated arcs without the letter', 'M0 0 a5 5 0 0 1 10 0 5 5 0 0 1 10 0 8 4 10 1 0 16 0'],
  ['S reflects after C and S', 'M0 0 C0 20 20 20 20 0 S40 -20 40 0 s20 20 20 0'],
  ['S after Q or L does not reflect', 'M0 0 Q10 20 20 0 S40 -20 40 0 L50 0 S60 10 70 0'],
  ['T reflects after Q and T', 'M0 0 Q15 30 30 0 T60 0 t30 0 T120 0'],
  ['T after C or L does not reflect', 'M0 0 C10 20 20 20 30 0 T60 0 L70 0 T90 10'],
  ['relative m after Z starts at the subpath start', 'M10 10 L40 10 L40 40 Z m5 5 l10 0 l0 10 z m-20 -20 h5 v5'],
  ['drawing right after Z starts at the subpath start', 'M10 10 L40 10 L40 40 Z L 60 60 z l 30 0 q 10 10 20 0'],
  ['implicit lines after M and m', 'M0 0 10 0 10 10 m5 5 10 0 0 10'],
  ['tricky numbers', 'M.5.5 10-2 1e1-3e0 1e-7 20 L+30+30 .5e2 40'],
  ['H and V, absolute and relative', 'M5 5 H50 V20 h-10 v10 H5 z'],
  ['closing on the start point keeps the shape', 'M0 0 C10 -10 30 -10 40 0 C30 10 10 10 0 0 Z M50 0 L70 0 L60 20 L50 0 z'],
  ['a syntax error keeps the prefix, as in the browser', 'M0 0 L50 0 L50 50 Z m10 10 l20 0 L20 x 30'],
  // Issue 10: more of what parsers get wrong.
  ['exponents: upper case, signed, touching the next number', 'M1e1 1E1 l1e+1-1e-0 2.5e1,0 L.5e2-2E1'],
  ['arc flags touching a signed number', 'M40 40 a10 10 0 01-20 0 a10 10 0 11 20 0'],
  ['an arc to its own start point draws nothing', 'M10 10 A5 5 0 0 1 10 10 L30 10 a5 5 0 1 1 0 0 l0 20'],
  ['zero radii on both axes are a line', 'M0 0 A0 0 0 1 1 30 40 a0 0 45 0 0 10 -10'],
  ['relative commands after Z, chained', 'M10 10 l20 0 l0 20 z l10 10 z m5 5 l5 0 l0 5 z'],
  ['implicit lines after a relative m', 'm10 10 20 0 0 20 z m30 0 10 10 -10 10'],
  ['commas everywhere, no spaces', 'M0,0C10,20,30,20,40,0S70,-20,80,0Q90,10,100,0T120,0'],
  ['relative quadratic chains', 'm0 0 q10 20 20 0 t20 0 t20 0 q5 -10 10 0'],
  ['runs of decimals', 'M0.5.5.5.5L1.5.5 10.25.75 20 0.125.5'],
  ['large coordinates', 'M-2000 -1500 C-1000 3000 1000 -3000 2000 1500 L2000 -1500 Z'],
];

let browser, page;
before(async () => {
  browser = await launchBrowser();
  page = await browser.newPage();
  await page.setContent('<svg xmlns="http://www.w3.org/2000/svg"></svg>');
});
after(async () => { await browser?.close(); });

/** Browser measures of d: total length and the points at the given lengths. */
function measure(d, lengthsOrFractions, { fractions = true } = {}) {
  return page.evaluate(([d, at, fractions]) => {
    const path = document.createElementNS('http://www.w3.org/2000/svg', 'path');
    path.setAttribute('d', d);
    document.querySelector('svg').append(path);
    const length = path.getTotalLength();
    const points = at.map((a) => { const p = path.getPointAtLength(fractions ? a * length : a); return [p.x, p.y]; });
    path.remove();
    return { length, points };
  }, [d, lengthsOrFractions, fractions]);
}

const close = (a, b, tol, what) => assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) <= tol,
  `${what}: (${a}) vs (${b}) differ by more than ${tol}`);

for (const [name, d] of TRICKY) {
  test(`the browser measures the same shape: ${name}`, async () => {
    const curves = fromPathData(d);
    assert.ok(curves.length > 0);
    const ours = toPathData(curves);
    const [ref, mine] = [await measure(d, FRACTIONS), await measure(ours, FRACTIONS)];
    assert.ok(ref.length > 0);
    assert.ok(Math.abs(mine.length - ref.length) <= 1e-3 * ref.length, `length ${mine.length} vs ${ref.length}`);
    ref.points.forEach((p, i) => close(mine.points[i], p, 1e-2, `point at ${FRACTIONS[i]} of the length`));
  });

  test(`each subpath starts where the browser's does: ${name}`, async () => {
    const curves = fromPathData(d);
    const starts = [0];
    for (const c of curves.slice(0, -1)) starts.push(starts.at(-1) + (await measure(curveToPathData(c), [])).length);
    // Just past the end of the earlier subpaths, where the browser enters subpath i.
    const ref = await measure(d, starts.map((s, i) => (i === 0 ? 0 : s + 1e-3)), { fractions: false });
    curves.forEach((c, i) => close(c.keys[0].p, ref.points[i], i === 0 ? 1e-4 : 1e-2, `start of subpath ${i + 1}`));
  });
}

test('a test that cannot fail is a defect: a wrong flag reading changes the measured shape', async () => {
  const ref = await measure('m10 10 a25,25 0 1125,25', FRACTIONS);
  const misread = await measure('m10 10 a25,25 0 1 1 2 5', FRACTIONS);
  assert.ok(Math.abs(ref.length - misread.length) > 1);
});
