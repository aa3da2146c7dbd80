// Exact bounds from the roots of the derivative, against dense sampling and hand-worked cases.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { bounds, segmentBounds, quadraticRoots01 } from '../../../src/splines/bounds.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { segmentCount } from '../../../src/splines/segments.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, bernstein, CASES } from '../helpers.js';

/** Dense extremes of each coordinate: 2,000 samples per segment, each best one refined by golden section. */
function sampledBounds(curve) {
  const lo = [Infinity, Infinity], hi = [-Infinity, -Infinity], samples = [];
  for (const b of toBeziers(curve)) {
    const N = 2000;
    for (let k = 0; k <= N; k++) samples.push(bernstein(b, k / N));
    for (let d = 0; d < 2; d++) for (const sign of [1, -1]) {
      const g = (t) => sign * bernstein(b, t)[d];
      let bk = 0;
      for (let k = 1; k <= N; k++) if (g(k / N) > g(bk / N)) bk = k;
      let a = Math.max(0, (bk - 1) / N), c = Math.min(1, (bk + 1) / N);
      for (let it = 0; it < 80; it++) {
        const m1 = a + (c - a) * 0.381966, m2 = a + (c - a) * 0.618034;
        if (g(m1) > g(m2)) c = m2; else a = m1;
      }
      const v = Math.max(g((a + c) / 2), g(bk / N)) * sign;
      if (sign > 0) hi[d] = Math.max(hi[d], v); else lo[d] = Math.min(lo[d], v);
    }
  }
  return { lo, hi, samples };
}

describe('bounds: against dense sampling', () => {
  test('the box contains every sample and each side is touched by the curve to 1e-9 of its size', () => {
    const rand = rng(61);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 5; trial++) {
      const c = randomCurve(rand, type, { n: 2 + trial, closed }), size = sizeOf(c), slack = 1e-12 * size;
      const { min, max } = bounds(c), { lo, hi, samples } = sampledBounds(c);
      for (const [x, y] of samples) {
        assert.ok(x >= min[0] - slack && x <= max[0] + slack && y >= min[1] - slack && y <= max[1] + slack, `${label}: sample ${x},${y} outside`);
      }
      approx(min, lo, { abs: 1e-9 * size }, `${label} #${trial} min`);
      approx(max, hi, { abs: 1e-9 * size }, `${label} #${trial} max`);
    }
  });
  test('the bounds of the curve are the union of the bounds of its segments', () => {
    const rand = rng(62);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed }), m = segmentCount(c);
      const parts = Array.from({ length: m }, (_, i) => segmentBounds(c, i));
      assert.deepEqual(bounds(c), {
        min: [Math.min(...parts.map((b) => b.min[0])), Math.min(...parts.map((b) => b.min[1]))],
        max: [Math.max(...parts.map((b) => b.max[0])), Math.max(...parts.map((b) => b.max[1]))],
      }, label);
    }
  });
});

describe('bounds: exact, by hand', () => {
  const bez = (A, B, C, D) => makeCurve('bezier', [{ p: A, in: A, out: B, continuity: 'C0' }, { p: D, in: C, out: D, continuity: 'C0' }]);
  test('an arch (0,0) (0,4) (4,4) (4,0): y = 12t(1-t) peaks at t = 1/2 with y = 3', () => {
    assert.deepEqual(bounds(bez([0, 0], [0, 4], [4, 4], [4, 0])), { min: [0, 0], max: [4, 3] });
  });
  test('handles overshooting both ends: x = 0, 7, -18, -11 turns at t = 1/8 (x = 1.25) and 7/8 (x = -12.25)', () => {
    // x(t) = 64t^3 - 96t^2 + 21t, x' = 3(64t^2 - 64t + 7) = 192 (t - 1/8)(t - 7/8); y = 3t(1 - t).
    const c = bez([0, 0], [7, 1], [-18, 1], [-11, 0]);
    const x = (t) => 64 * t ** 3 - 96 * t ** 2 + 21 * t;
    assert.deepEqual([x(1 / 8), x(7 / 8), x(1)], [1.25, -12.25, -11]);
    assert.deepEqual(bounds(c), { min: [-12.25, 0], max: [1.25, 0.75] });
  });
  test('an extreme equal to an end value: x = 0, 3, -2, 1 has x(1/4) = x(1) = 1 and x(3/4) = x(0) = 0', () => {
    assert.deepEqual(bounds(bez([0, 0], [3, 1], [-2, 1], [1, 0])), { min: [0, 0], max: [1, 0.75] });
  });
  test('a catmull-rom diamond through (±1, 0), (0, ±1) is bounded by its keys, where its tangents are axis-parallel', () => {
    const c = makeCurve('catmull-rom', [[1, 0], [0, 1], [-1, 0], [0, -1]].map((p) => ({ p, continuity: 'C1' })), { closed: true });
    assert.deepEqual(bounds(c), { min: [-1, -1], max: [1, 1] });
  });
  test('a closed B-spline square (±3, ±3) is bounded by ±2.75 (the segment midpoints (1 + 23 + 23 + 1)/48)', () => {
    const c = makeCurve('bspline', [[-3, -3], [3, -3], [3, 3], [-3, 3]].map((p) => ({ p, continuity: 'C2' })), { closed: true });
    approx([bounds(c).min, bounds(c).max], [[-2.75, -2.75], [2.75, 2.75]], 1e-15);
  });
  test('a one-key curve is a box of size zero at its key', () => {
    const c = randomCurve(rng(63), 'hermite', { n: 1 });
    assert.deepEqual(bounds(c), { min: c.keys[0].p, max: c.keys[0].p });
  });
});

describe('bounds: quadraticRoots01', () => {
  test('roots of A t^2 + B t + C strictly inside (0, 1), stable when A is tiny', () => {
    const sorted = (a) => a.slice().sort((x, y) => x - y);
    approx(sorted(quadraticRoots01(16, -16, 3)), [0.25, 0.75], 1e-15);
    assert.deepEqual(quadraticRoots01(1, 0, 1), []);
    assert.deepEqual(quadraticRoots01(0, 2, -1), [0.5]);
    assert.deepEqual(quadraticRoots01(0, 0, 0), []);
    assert.deepEqual(quadraticRoots01(1, -1, 0), [], 'roots 0 and 1 are ends, not inside');
    approx(quadraticRoots01(1e-20, 1, -0.5), [0.5], 1e-15);
    approx(quadraticRoots01(1, -1, 0.25), [0.5], 1e-8, 'a double root');
  });
});
