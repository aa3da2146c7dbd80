// length(curve, { tolerance }): the rough rule (tolerance >= 1e-3) against the exact length, on many
// random curves of all four types, open and closed, per curve and per segment, and on the shapes
// its minimum search has to get right (two minima, a linear speed-squared derivative, cusps at the
// ends, a speed that vanishes inside); the default stays exact to 1e-10 against an independent
// reference built here from the Bernstein form.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { length, segmentLength } from '../../../src/splines/measure.js';
import { segmentCount } from '../../../src/splines/segments.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { rng, makeCurve, randomCurve, CASES } from '../helpers.js';

const ROUGH = { tolerance: 1e-3 };
const key = (p, hin, hout) => ({ p, in: hin, out: hout, continuity: 'C0' });
const segment = ([A, B, C, D]) => makeCurve('bezier', [key(A, A, B), key(D, C, D)]);
const rel = (a, b) => Math.abs(a - b) / b;

// Independent reference for one Bezier segment: speed from the Bernstein form of P'; the interval
// cut at the speed's local minima (found on a 1024-point grid, refined by golden section), each
// piece integrated by composite Simpson on a mesh graded toward both ends, doubled until stable.
function speedOf([A, B, C, D], t) {
  const s = 1 - t, d = [0, 1].map((k) => 3 * (s * s * (B[k] - A[k]) + 2 * s * t * (C[k] - B[k]) + t * t * (D[k] - C[k])));
  return Math.hypot(d[0], d[1]);
}
function refLength(b) {
  const f = (t) => speedOf(b, t), N = 1024, cuts = [0];
  for (let k = 1; k < N; k++) {
    const t = k / N;
    if (f(t) <= f(t - 1 / N) && f(t) <= f(t + 1 / N)) {
      let lo = t - 1 / N, hi = t + 1 / N;
      const g = (Math.sqrt(5) - 1) / 2;
      for (let it = 0; it < 80; it++) {
        const x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        if (f(x1) < f(x2)) hi = x2; else lo = x1;
      }
      cuts.push(0.5 * (lo + hi));
    }
  }
  cuts.push(1);
  let total = 0;
  for (let k = 0; k + 1 < cuts.length; k++) total += graded(f, cuts[k], cuts[k + 1]);
  return total;
}
// Composite Simpson on t = a + (b - a) * smoothstep-like grading x^2 (3 - 2x) toward both ends.
function graded(f, a, b) {
  const h = b - a;
  if (!(h > 0)) return 0;
  const g = (x) => { const m = x * x * (3 - 2 * x); return f(a + h * m) * h * 6 * x * (1 - x); };
  let prev = NaN;
  for (let n = 64; n <= 1 << 16; n *= 2) {
    let s = g(0) + g(1);
    for (let k = 1; k < n; k++) s += (k & 1 ? 4 : 2) * g(k / n);
    const v = s / (3 * n);
    if (Math.abs(v - prev) <= 1e-13 * Math.abs(v)) return v;
    prev = v;
  }
  return prev;
}

const randomSegment = (r) => Array.from({ length: 4 }, () => [100 * r(), 100 * r()]);
// A near-cusp: |P'(t0)| = eps at t0 in [0.3, 0.7], eps from 1e-1 down to 1e-7 of the size.
function nearCusp(r) {
  const [A, B, C] = randomSegment(r), t = 0.3 + 0.4 * r(), s = 1 - t;
  const eps = 100 * 10 ** -(1 + 6 * r()), ang = 2 * Math.PI * r(), v = [eps * Math.cos(ang), eps * Math.sin(ang)];
  const D = [0, 1].map((d) => C[d] + (v[d] / 3 - s * s * (B[d] - A[d]) - 2 * s * t * (C[d] - B[d])) / (t * t));
  return [A, B, C, D];
}

describe('measure: length(curve, { tolerance: 1e-3 })', () => {
  test('within 1e-3 (relative) of the exact length on 400 random curves, all four types, open and closed', () => {
    const rand = rng(7001);
    let worst = 0, n = 0;
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 50; trial++) {
      const c = randomCurve(rand, type, { n: 2 + (trial % 7), closed });
      const L = length(c);
      if (!(L > 0)) continue;
      const e = rel(length(c, ROUGH), L);
      assert.ok(e <= 1e-3, `${label} trial ${trial}: relative error ${e}`);
      worst = Math.max(worst, e); n++;
    }
    assert.ok(n > 350, `${n} curves measured`);
    assert.ok(worst > 1e-9, `a rough rule, not the exact one (worst ${worst})`);
  });

  test('each segment within 1e-3: 2,000 random and 2,000 near-cusp segments against the exact length', () => {
    const rand = rng(7002);
    for (const [label, make] of [['random', randomSegment], ['near-cusp', nearCusp]]) {
      let worst = 0;
      for (let k = 0; k < 2000; k++) {
        const b = make(rand), c = segment(b), L = length(c), e = rel(length(c, ROUGH), L);
        assert.ok(e <= 1e-3, `${label} ${k} ${JSON.stringify(b)}: relative error ${e}`);
        worst = Math.max(worst, e);
      }
      assert.ok(worst > 1e-6, `${label}: rough (worst ${worst})`);
    }
  });

  test('the same per segment of a long mixed curve: the sum of rough segments is the rough length', () => {
    const rand = rng(7003);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 12, closed });
      const parts = toBeziers(c);
      assert.equal(parts.length, segmentCount(c));
      let sum = 0;
      for (const b of parts) sum += length(segment(b), ROUGH);
      assert.ok(rel(length(c, ROUGH), sum) <= 1e-12, label);
    }
  });

  test('shapes the minimum search must get right', () => {
    const cases = {
      // two near-cusps in one segment: P'(t) = 0 nearly at two parameters (an S traced back and forth)
      'two minima': [[0, 0], [100, 0], [0, 1], [100, 1.001]],
      // a quadratic raised to a cubic: P' is linear (g3 = 0), its speed's minimum inside
      'quadratic, sharp turn': (() => { const P0 = [0, 0], Q = [100, 50], P2 = [0.5, 1]; return [P0, P0.map((v, d) => v + 2 / 3 * (Q[d] - v)), P2.map((v, d) => v + 2 / 3 * (Q[d] - v)), P2]; })(),
      'retracted handles (speed 0 at both ends)': [[0, 0], [0, 0], [100, 40], [100, 40]],
      'one retracted handle': [[0, 0], [0, 0], [30, 90], [100, 0]],
      'a straight line that turns back (speed 0 inside)': [[0, 0], [100, 0], [100, 0], [20, 0]],
      'a straight line, uneven handles': [[0, 0], [90, 0], [95, 0], [100, 0]],
      'a loop': [[0, 0], [150, 100], [-50, 100], [100, 0]],
      'tiny (size 1e-6)': [[0, 0], [1e-6, 0], [1e-6, 1e-6], [0, 2e-6]],
      'huge (size 1e8)': [[0, 0], [1e8, 3e7], [-2e7, 9e7], [5e7, 0]],
    };
    for (const [label, b] of Object.entries(cases)) {
      const L = refLength(b), e = rel(length(segment(b), ROUGH), L);
      assert.ok(e <= 1e-3, `${label}: relative error ${e}`);
    }
  });

  test('degenerate curves: a point has length 0 (to rounding), one key has length 0, never NaN', () => {
    const p = [3, 4];
    assert.equal(length(segment([p, p, p, p]), ROUGH), 0);
    assert.equal(length(makeCurve('bezier', [key(p, p, p)]), ROUGH), 0);
    for (const type of ['hermite', 'bspline', 'catmull-rom']) for (const closed of [false, true]) {
      const c = makeCurve(type, [{ p: [1, 1], in: [0, 0], out: [0, 0], continuity: 'C0' }, { p: [1, 1], in: [0, 0], out: [0, 0], continuity: 'C0' }], { closed });
      const L = length(c, ROUGH);
      assert.ok(L >= 0 && L <= 1e-12, `${type} ${closed}: ${L}`);
    }
  });

  test('coarser tolerances take the same rule; finer ones the adaptive one', () => {
    const rand = rng(7004);
    const c = randomCurve(rand, 'bezier', { n: 6 });
    assert.equal(length(c, { tolerance: 1e-2 }), length(c, ROUGH));
    const L = length(c);
    assert.ok(rel(length(c, { tolerance: 1e-6 }), L) <= 1e-6);
  });
});

describe('measure: the default length stays exact', () => {
  test('to 1e-10 of the independent reference on random and near-cusp segments', () => {
    const rand = rng(7005);
    for (const [label, make] of [['random', randomSegment], ['near-cusp', nearCusp]]) {
      for (let k = 0; k < 30; k++) {
        const b = make(rand), L = refLength(b), c = segment(b);
        const e = rel(length(c), L);
        assert.ok(e <= 1e-10, `${label} ${k} ${JSON.stringify(b)}: relative error ${e}`);
        assert.ok(rel(segmentLength(c, 0), L) <= 1e-10, `${label} ${k}: segmentLength`);
      }
    }
  });
  // Two near-cusp segments (nearCuspSegments(5000, 98)[384] and (2000, 7)[669] of bench/cases.js)
  // where the Kronrod and Gauss estimates of one piece agreed by chance while both were off: the
  // QUADPACK heuristic alone passed them at 1.9e-9 and 2.0e-10. The error estimate is now at least
  // |K - G|.
  test('to 1e-10 where the Kronrod and Gauss estimates agree by chance', () => {
    for (const b of [
      [[95.33559835981578, 15.252430108375847], [94.73400409333408, 82.35986342187971], [9.94673331733793, 90.03696157597005], [105.37787565939544, 60.251085160150325]],
      [[55.27257909998298, 87.7029595663771], [98.56481363531202, 33.38833702728152], [0.3546198597177863, 14.946245751343668], [196.2755319906142, 188.65944048268457]],
    ]) {
      const e = rel(length(segment(b)), refLength(b));
      assert.ok(e <= 1e-10, `${JSON.stringify(b)}: relative error ${e}`);
    }
  });
});
