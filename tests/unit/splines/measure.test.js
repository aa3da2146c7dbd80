// Arc length against curves with known lengths, and its inverse.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { length, segmentLength, lengthTable, pointAtLength, uAtLength } from '../../../src/splines/measure.js';
import { pointAt } from '../../../src/splines/evaluate.js';
import { segmentCount, locate } from '../../../src/splines/segments.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { split, reverse } from '../../../src/splines/edit.js';
import { approx, rng, makeCurve, randomCurve, CASES, bernstein, dist } from '../helpers.js';

const bezierKey = (p, hin, hout, continuity = 'C0') => ({ p, in: hin, out: hout, continuity });
/** A one-segment Bezier curve A B C D. */
const segment = (A, B, C, D) => makeCurve('bezier', [bezierKey(A, A, B), bezierKey(D, C, D)]);
/** A one-segment Hermite curve: P(0) = P0, P(1) = P1, P'(0) = R0, P'(1) = R1. */
const hermite = (P0, P1, R0, R1) => makeCurve('hermite', [{ p: P0, in: R0, out: R0, continuity: 'C1' }, { p: P1, in: R1, out: R1, continuity: 'C1' }]);
const along = (dir, xs) => xs.map((x) => [dir[0] * x, dir[1] * x]);
/** Length from u = 0 to u, summed from the segment lengths. */
function lengthTo(curve, u) {
  const m = segmentCount(curve), [i, t] = locate(m, u);
  let s = 0;
  for (let k = 0; k < i; k++) s += segmentLength(curve, k);
  return s + segmentLength(curve, i, 0, t);
}

// An independent reference: 20-point Gauss-Legendre (nodes by Newton on the Legendre recurrence)
// on a mesh graded geometrically toward every local minimum of the speed (found on a dense grid
// and refined by golden section), where a cusp or near-cusp makes the integrand hard.
const GL = (() => {
  const n = 20, x = [], w = [];
  for (let i = 1; i <= n; i++) {
    let z = Math.cos(Math.PI * (i - 0.25) / (n + 0.5)), dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = z;
      for (let k = 2; k <= n; k++) [p0, p1] = [p1, ((2 * k - 1) * z * p1 - (k - 1) * p0) / k];
      dp = (n * (z * p1 - p0)) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) < 1e-16) break;
    }
    x.push(z); w.push(2 / ((1 - z * z) * dp * dp));
  }
  return { x, w };
})();
const gauss = (f, a, b) => GL.x.reduce((s, x, i) => s + GL.w[i] * f(a + ((b - a) * (x + 1)) / 2), 0) * (b - a) / 2;
function referenceLength(speed, a = 0, b = 1) {
  const N = 400, mins = [];
  for (let k = 1; k < N; k++) {
    const [l, c, r] = [k - 1, k, k + 1].map((j) => speed(a + ((b - a) * j) / N));
    if (c <= l && c <= r) {
      let lo = a + ((b - a) * (k - 1)) / N, hi = a + ((b - a) * (k + 1)) / N;
      for (let it = 0; it < 200; it++) {
        const m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
        if (speed(m1) < speed(m2)) hi = m2; else lo = m1;
      }
      mins.push((lo + hi) / 2);
    }
  }
  const cuts = [a, ...mins, b];
  let total = 0;
  for (let k = 0; k + 1 < cuts.length; k++) {
    const [l, r] = [cuts[k], cuts[k + 1]], mid = (l + r) / 2;
    // Graded toward both ends of the piece (each end may be a minimum).
    for (const [from, to] of [[l, mid], [r, mid]]) {
      let near = from, far = from + (to - from) * 0.5 ** 50;
      total += Math.abs(gauss(speed, Math.min(from, far), Math.max(from, far)));
      for (let j = 49; j >= 0; j--) {
        near = far; far = from + (to - from) * 0.5 ** j;
        total += Math.abs(gauss(speed, Math.min(near, far), Math.max(near, far)));
      }
    }
  }
  return total;
}
const speedOf = (b) => (t) => {
  const s = 1 - t, d = [0, 1].map((k) => 3 * (s * s * (b[1][k] - b[0][k]) + 2 * s * t * (b[2][k] - b[1][k]) + t * t * (b[3][k] - b[2][k])));
  return Math.hypot(d[0], d[1]);
};

describe('measure: known lengths', () => {
  test('a straight segment with uneven handles has the length of its chord', () => {
    const [A, B, C, D] = along([4, 3], [0, 0.1, 0.2, 1]);
    approx(length(segment(A, B, C, D)), 5, 1e-14);
  });
  test('a segment folding back on itself along a line has length = total variation (11/9 here)', () => {
    // x(t) = 6t^3 - 9t^2 + 4t: x(1/3) = 5/9, x(2/3) = 4/9, x(1) = 1, so it runs 5/9 + 1/9 + 5/9.
    const [A, B, C, D] = along([0.6, 0.8], [0, 4 / 3, -1 / 3, 1]);
    const c = segment(A, B, C, D);
    approx(pointAt(c, 1 / 3), along([0.6, 0.8], [5 / 9])[0], 1e-15, 'the first turn');
    approx(length(c), 11 / 9, 1e-13);
  });
  test('a segment whose handles overshoot both ends: length 1 + 2 * overshoot', () => {
    // Bezier 0, 2, -1, 1 on a line: x' = 6(5t^2 - 5t + 1), turning at t = (5 ± √5)/10.
    const x = (t) => 10 * t ** 3 - 15 * t ** 2 + 6 * t;
    const [t1, t2] = [(5 - Math.sqrt(5)) / 10, (5 + Math.sqrt(5)) / 10];
    const expected = x(t1) + (x(t1) - x(t2)) + (1 - x(t2));
    approx(length(segment([0, 0], [2, 0], [-1, 0], [1, 0])), expected, 1e-13);
  });
  test('the semicubical parabola x = t^2, y = t^3 on [-1, 1] (a cusp) has length 2/27 (13^1.5 - 8), to 1e-10', () => {
    // With t = 2s - 1: P(0) = (1, -1), P(1) = (1, 1), P'(0) = 2 (-2, 3), P'(1) = 2 (2, 3).
    const c = hermite([1, -1], [1, 1], [-4, 6], [4, 6]);
    approx(pointAt(c, 0.5), [0, 0], 1e-15, 'the cusp');
    const exact = (2 / 27) * (13 ** 1.5 - 8);
    assert.ok(Math.abs(length(c) - exact) <= 1e-10 * exact, `${length(c)} vs ${exact}`);
  });
  test('the cusp need not sit on a bisection point: x = t^2, y = t^3 on [a, b] for several a < 0 < b', () => {
    // Length of t in [0, c]: ((4 + 9c^2)^1.5 - 8) / 27.
    const F = (c) => ((4 + 9 * c * c) ** 1.5 - 8) / 27;
    for (const [a, b] of [[-1, 2], [-0.3, 1.7], [-2, 0.1], [-Math.SQRT2, Math.PI / 3], [-1e-3, 1]]) {
      const h = b - a; // t = a + h s
      const c = hermite([a * a, a ** 3], [b * b, b ** 3], [2 * a * h, 3 * a * a * h], [2 * b * h, 3 * b * b * h]);
      const exact = F(-a) + F(b);
      assert.ok(Math.abs(length(c) - exact) <= 1e-10 * exact, `[${a}, ${b}]: ${length(c)} vs ${exact}, rel ${Math.abs(length(c) - exact) / exact}`);
    }
  });
  test('near-cusps: x = t^2, y = t^3 + eps t (minimum speed eps) against the graded reference, to 1e-10', () => {
    for (const eps of [1e-2, 1e-4, 1e-6, 1e-9]) for (const [a, b] of [[-1, 1], [-0.01, 1], [-1, 3]]) {
      const h = b - a, P = (t) => [t * t, t ** 3 + eps * t], D = (t) => [2 * t * h, (3 * t * t + eps) * h];
      const c = hermite(P(a), P(b), D(a), D(b));
      const exact = referenceLength((s) => Math.hypot(...D(a + h * s)));
      assert.ok(Math.abs(length(c) - exact) <= 1e-10 * exact, `eps ${eps} [${a}, ${b}]: ${length(c)} vs ${exact}`);
    }
  });
  test('seeded random curves agree with the graded reference to 1e-10', () => {
    const rand = rng(48);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, type, { n: 4, closed });
      const exact = toBeziers(c).reduce((s, b) => s + referenceLength(speedOf(b)), 0);
      approx(length(c), exact, { rel: 1e-10 }, `${label} #${trial}`);
    }
  });
  test('a Bezier circle (k = 0.5523) has the length of its own dense polyline (Richardson-extrapolated)', () => {
    const k = (4 / 3) * Math.tan(Math.PI / 8), r = 10;
    const P = [[r, 0], [0, r], [-r, 0], [0, -r]];
    const keys = P.map(([x, y]) => bezierKey([x, y], [x + k * y, y - k * x], [x - k * y, y + k * x], 'C1'));
    const c = makeCurve('bezier', keys, { closed: true });
    const poly = (N) => toBeziers(c).reduce((s, b) => {
      let q = b[0];
      for (let j = 1; j <= N; j++) { const p = bernstein(b, j / N); s += dist(p, q); q = p; }
      return s;
    }, 0);
    const dense = (4 * poly(20000) - poly(10000)) / 3;
    approx(length(c), dense, { rel: 1e-10 }, 'against the polyline');
    approx(length(c), 2 * Math.PI * r, { rel: 1e-3 }, 'close to the circle');
  });
  test('a one-key curve and a curve of coincident points have length 0', () => {
    assert.equal(length(randomCurve(rng(41), 'bezier', { n: 1 })), 0);
    assert.equal(length(segment([2, 2], [2, 2], [2, 2], [2, 2])), 0);
  });
});

describe('measure: the arc-length parameter', () => {
  test('uAtLength is the inverse of the length from the start, to 1e-10', () => {
    const rand = rng(42);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 4; trial++) {
      const c = randomCurve(rand, type, { n: 2 + trial, closed }), L = length(c);
      for (let k = 0; k <= 10; k++) {
        const s = (k / 10) * L, u = uAtLength(c, s);
        approx(lengthTo(c, u), s, { rel: 1e-10, abs: 1e-10 * L }, `${label} #${trial} s=${k}/10 L`);
      }
    }
  });
  test('pointAtLength(s) = pointAt(uAtLength(s)); the ends are the ends', () => {
    const rand = rng(43);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 4, closed }), L = length(c);
      for (const f of [0, 0.13, 0.5, 0.77, 1]) approx(pointAtLength(c, f * L), pointAt(c, uAtLength(c, f * L)), 1e-12, `${label} ${f}`);
      assert.equal(uAtLength(c, 0), 0);
      assert.equal(uAtLength(c, L), 1);
      assert.equal(uAtLength(c, -5), 0, 'clamped below');
      assert.equal(uAtLength(c, 2 * L), 1, 'clamped above');
    }
  });
  test('equal steps in s are equal distances along a straight segment with uneven handles', () => {
    const [A, B, C, D] = along([4, 3], [0, 0.05, 0.1, 1]);
    const c = segment(A, B, C, D);
    for (let k = 0; k <= 10; k++) approx(pointAtLength(c, k / 2), [2 * k / 5, 1.5 * k / 5], 1e-10, `s = ${k / 2}`);
  });
  test('uAtLength skips zero-length segments and never returns NaN', () => {
    const c = makeCurve('bezier', [bezierKey([0, 0], [0, 0], [0, 0]), bezierKey([0, 0], [0, 0], [1, 0]), bezierKey([3, 0], [2, 0], [3, 0])]);
    approx(length(c), 3, 1e-14);
    assert.ok(uAtLength(c, 1.5) > 0.5 && uAtLength(c, 1.5) < 1);
    approx(pointAtLength(c, 1.5), [1.5, 0], 1e-10);
    assert.ok(Number.isFinite(uAtLength(segment([1, 1], [1, 1], [1, 1], [1, 1]), 0.5)));
  });
  test('a one-key curve: every length is its key', () => {
    const c = randomCurve(rng(44), 'catmull-rom', { n: 1 });
    assert.deepEqual(pointAtLength(c, 3), c.keys[0].p);
    assert.equal(uAtLength(c, 3), 0);
  });
});

describe('measure: additivity', () => {
  test('segment lengths add up: [0, t] + [t, 1] = [0, 1], and the table sums to the length', () => {
    const rand = rng(45);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed }), table = lengthTable(c), m = segmentCount(c);
      assert.equal(table.length, m + 1);
      approx(table[m], length(c), { rel: 1e-14 }, `${label} table`);
      for (let i = 0; i < m; i++) {
        const t = rand();
        approx(segmentLength(c, i, 0, t) + segmentLength(c, i, t, 1), segmentLength(c, i), { rel: 1e-12 }, `${label} segment ${i}`);
      }
    }
  });
  test('additivity over split: length(left) + length(right) = length, to 1e-10', () => {
    const rand = rng(46);
    for (const type of ['bezier', 'hermite']) for (const closed of [false, true]) for (let trial = 0; trial < 5; trial++) {
      const c = randomCurve(rand, type, { n: 4, closed }), u = rand();
      const [a, b] = split(c, u);
      approx(length(a) + length(b), length(c), { rel: 1e-10 }, `${type} ${closed} u=${u}`);
      approx(length(a), lengthTo(c, u), { rel: 1e-10 }, 'the left part is the length to u');
    }
  });
  test('length is invariant under reversal', () => {
    const rand = rng(47);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed });
      approx(length(reverse(c)), length(c), { rel: 1e-12 }, label);
    }
  });
});

describe('measure: a rough length on request', () => {
  test('length(curve, { tolerance: 1e-3 }) is within 1e-3 of the exact length, loops and near-cusps too', () => {
    const rand = rng(402);
    let worst = 0;
    for (const { type, closed } of CASES) for (let trial = 0; trial < 25; trial++) {
      const c = randomCurve(rand, type, { n: 2 + (trial % 4), closed });
      const L = length(c);
      if (L === 0) continue;
      worst = Math.max(worst, Math.abs(length(c, { tolerance: 1e-3 }) - L) / L);
    }
    // A near-cusp: |P'(1/2)| = 1e-6 of the size.
    const cusp = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [100, 100], continuity: 'C0' }, { p: [0, 1e-4 / 0.75], in: [100, 100], out: [0, 0], continuity: 'C0' }]);
    worst = Math.max(worst, Math.abs(length(cusp, { tolerance: 1e-3 }) - length(cusp)) / length(cusp));
    assert.ok(worst <= 1e-3, `worst ${worst}`);
    assert.ok(worst > 0, 'a rough rule, not the exact one');
  });
});
