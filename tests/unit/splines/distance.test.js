// The one "shape moved" measure: a sampled symmetric Hausdorff distance, checked against shapes
// whose distance is known in closed form and against a dense brute-force reference.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { shapeDistance, shapeDistanceSteps, coefficientsOfPieces, SAMPLES } from '../../../src/splines/distance.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { rng, makeCurve, randomCurve, sizeOf, bernstein, between, CASES } from '../helpers.js';

const line = (A, D) => [A, [A[0] + (D[0] - A[0]) / 3, A[1] + (D[1] - A[1]) / 3], [A[0] + 2 * (D[0] - A[0]) / 3, A[1] + 2 * (D[1] - A[1]) / 3], D];
const shift = (pieces, [dx, dy]) => pieces.map((b) => b.map(([x, y]) => [x + dx, y + dy]));
/** A square of side s from (x, y) as four straight Bezier pieces. */
const square = (x, y, s) => [line([x, y], [x + s, y]), line([x + s, y], [x + s, y + s]), line([x + s, y + s], [x, y + s]), line([x, y + s], [x, y])];
/** A circle of radius r about c as n Bezier arcs (handle length 4/3 tan(θ/4) r): within 1e-7 r for n = 16. */
function circle([cx, cy], r, n = 16) {
  const k = (4 / 3) * Math.tan(Math.PI / (2 * n)), out = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n, b = (2 * Math.PI * (i + 1)) / n;
    const P = (t) => [cx + r * Math.cos(t), cy + r * Math.sin(t)], T = (t) => [-Math.sin(t), Math.cos(t)];
    const A = P(a), D = P(b), ta = T(a), tb = T(b);
    out.push([A, [A[0] + k * r * ta[0], A[1] + k * r * ta[1]], [D[0] - k * r * tb[0], D[1] - k * r * tb[1]], D]);
  }
  return out;
}

/**
 * Dense reference, independent of the code under test: `n` points per piece of each side, each
 * measured to the other side's pieces exactly (a scan of 64 steps, then golden-section search
 * about the best step, per piece).
 */
function reference(a, b, n = 100) {
  const toPieces = (pieces, p) => {
    let best = Infinity;
    for (const bz of pieces) {
      const at = (t) => { const q = bernstein(bz, t); return Math.hypot(q[0] - p[0], q[1] - p[1]); };
      let bt = 0;
      for (let q = 0; q <= 64; q++) if (at(q / 64) < at(bt)) bt = q / 64;
      let lo = Math.max(0, bt - 1 / 64), hi = Math.min(1, bt + 1 / 64);
      for (let it = 0; it < 50; it++) {
        const m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
        if (at(m1) < at(m2)) hi = m2; else lo = m1;
      }
      best = Math.min(best, at(bt), at((lo + hi) / 2));
    }
    return best;
  };
  let d = 0;
  for (const [from, to] of [[a, b], [b, a]]) for (const bz of from) for (let q = 0; q <= n; q++) d = Math.max(d, toPieces(to, bernstein(bz, q / n)));
  return d;
}

describe('shapeDistance: known pairs', () => {
  test('a square and the same square shifted by s: exactly s (straight pieces, so the polyline is the shape)', () => {
    for (const [s, d] of [[0.25, [0.25, 0]], [3, [0, -3]], [1e-6, [1e-6, 0]]]) {
      const a = square(0, 0, 10), b = shift(a, d);
      assert.ok(Math.abs(shapeDistance(a, b) - s) <= 1e-12 * 10, `${s}: ${shapeDistance(a, b)}`);
    }
  });
  test('a circle and the same circle shifted by s: s, to the arcs\' own error (1e-7 of the radius) plus the sampling\'s', () => {
    const r = 50;
    for (const [dx, dy] of [[4, 0], [0, 7.5], [3, 4], [0.01, 0]]) {
      const a = circle([100, -20], r), b = shift(a, [dx, dy]), s = Math.hypot(dx, dy);
      const d = shapeDistance(a, b);
      // Half a sample spacing (2 pi r / (16 * SAMPLES) / 2) bounds what the samples can miss.
      assert.ok(Math.abs(d - s) <= 1e-6 * r + Math.PI * r / (16 * SAMPLES), `shift ${s}: ${d}`);
      assert.ok(Math.abs(shapeDistance(a, b, { samples: 256 }) - s) <= 1e-6 * r, `shift ${s}, 256 samples: ${shapeDistance(a, b, { samples: 256 })}`);
    }
  });
  test('concentric circles of radii r and R: R - r', () => {
    const d = shapeDistance(circle([0, 0], 30), circle([0, 0], 42), { samples: 64 });
    assert.ok(Math.abs(d - 12) <= 1e-5, `${d}`);
  });
  test('a curve and itself: 0 to rounding (1e-12 of its size), every type, open and closed', () => {
    const rand = rng(71);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 7, closed });
      assert.ok(shapeDistance(c, c) <= 1e-12 * sizeOf(c), `${label}: ${shapeDistance(c, c)}`);
      assert.ok(shapeDistance(c, structuredClone(c)) <= 1e-12 * sizeOf(c), `${label}: a copy`);
    }
  });
  test('a curve of one key is a point: the distance from it to the other shape', () => {
    const p = makeCurve('bezier', [{ p: [3, 4], in: [3, 4], out: [3, 4], continuity: 'C1' }]);
    const q = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C1' }]);
    assert.ok(Math.abs(shapeDistance(p, q) - 5) <= 1e-15);
    // The square's farthest point from (3, 4) is its corner (10, -... ): (10, 0) at hypot(7, 4).
    assert.ok(Math.abs(shapeDistance(p, square(0, 0, 10)) - Math.hypot(7, 6)) <= 1e-12, `${shapeDistance(p, square(0, 0, 10))}`);
  });
});

describe('shapeDistance: against a dense brute-force reference', () => {
  test('symmetric: H(a, b) = H(b, a), every type', () => {
    const rand = rng(72);
    for (const { type, closed, label } of CASES) {
      const a = randomCurve(rand, type, { n: 6, closed }), b = randomCurve(rand, type, { n: 6, closed });
      const ab = shapeDistance(a, b), ba = shapeDistance(b, a);
      assert.ok(Math.abs(ab - ba) <= 1e-12 * ab, `${label}: ${ab} vs ${ba}`);
    }
  });
  test('a curve against a perturbed copy: within the stated sampling error of the reference, and converging with more samples', () => {
    const rand = rng(73);
    for (const { type, closed, label } of CASES) {
      const a = randomCurve(rand, type, { n: 5, closed });
      const b = { ...a, keys: a.keys.map((k) => ({ ...k, p: [k.p[0] + between(rand, -4, 4), k.p[1] + between(rand, -4, 4)] })) };
      const pa = toBeziers(a), pb = toBeziers(b), ref = reference(pa, pb), size = sizeOf(a);
      const d16 = shapeDistance(a, b), d128 = shapeDistance(a, b, { samples: 128 });
      assert.ok(ref > 0.1, `${label}: the copy moved (${ref})`);
      assert.ok(Math.abs(d16 - ref) <= 0.02 * ref + 1e-3 * size, `${label}: 16 samples ${d16} vs reference ${ref}`);
      assert.ok(Math.abs(d128 - ref) <= 2e-3 * ref + 1e-5 * size, `${label}: 128 samples ${d128} vs reference ${ref}`);
      // Pieces and the curve they come from are the same shape to the measure.
      assert.ok(Math.abs(shapeDistance(pa, pb) - d16) <= 1e-9 * size, `${label}: pieces vs curve`);
    }
  });
  test('the grid (over 64 chords) finds what checking every segment finds, near and far (a shape moved off its own box)', () => {
    const rand = rng(74), samples = 4;
    for (const far of [0, 5, 500]) for (let trial = 0; trial < 3; trial++) {
      // Random walks as chains of straight pieces: the distance to them is exact by projection.
      const walk = (n, dx) => Array.from({ length: 3 }, () => {
        let x = between(rand, -50, 50) + dx, y = between(rand, -50, 50);
        return Array.from({ length: n }, () => [x, y, (x += between(rand, -3, 3)), (y += between(rand, -3, 3))]);
      }).flat();
      const a = walk(30, 0), b = walk(35, far);
      const toSegs = (segs, p) => Math.min(...segs.map(([ax, ay, bx, by]) => {
        const ex = bx - ax, ey = by - ay, L = ex * ex + ey * ey;
        const s = L > 0 ? Math.max(0, Math.min(1, ((p[0] - ax) * ex + (p[1] - ay) * ey) / L)) : 0;
        return Math.hypot(ax + s * ex - p[0], ay + s * ey - p[1]);
      }));
      const oneWay = (p, q) => Math.max(...p.flatMap(([ax, ay, bx, by]) => Array.from({ length: samples + 1 }, (_, k) => toSegs(q, [ax + (k / samples) * (bx - ax), ay + (k / samples) * (by - ay)]))));
      const expected = Math.max(oneWay(a, b), oneWay(b, a));
      const pieces = (segs) => segs.map(([ax, ay, bx, by]) => line([ax, ay], [bx, by]));
      const got = shapeDistance(pieces(a), pieces(b), { samples });
      assert.ok(Math.abs(got - expected) <= 1e-12 * expected, `far ${far}: ${got} vs ${expected}`);
      // The same pieces given as packed coefficients.
      assert.equal(shapeDistance(coefficientsOfPieces(pieces(a)), coefficientsOfPieces(pieces(b)), { samples }), got);
    }
  });
  test('two parametrisations of one shape measure 0 to rounding (a piece and its two halves)', () => {
    const rand = rng(75);
    for (let trial = 0; trial < 20; trial++) {
      const P = Array.from({ length: 4 }, () => [between(rand, -100, 100), between(rand, -100, 100)]);
      const t = between(rand, 0.1, 0.9), mix = (p, q) => [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
      const ab = mix(P[0], P[1]), bc = mix(P[1], P[2]), cd = mix(P[2], P[3]), abc = mix(ab, bc), bcd = mix(bc, cd), X = mix(abc, bcd);
      const halves = [[P[0], ab, abc, X], [X, bcd, cd, P[3]]];
      assert.ok(shapeDistance([P], halves) <= 1e-12 * 200, `trial ${trial}: ${shapeDistance([P], halves)}`);
    }
  });
});

describe('shapeDistance: bad input', () => {
  test('a sample count that is not a whole number of at least 1 is refused with a message', () => {
    const a = square(0, 0, 1);
    for (const samples of [0, -1, 2.5, NaN]) assert.throws(() => shapeDistance(a, a, { samples }), /samples must be a whole number/);
    assert.throws(() => shapeDistance({ type: 'bezier', keys: [] }, a), /at least one point/);
  });
});

describe('shapeDistanceSteps: the same measure in steps', () => {
  test('yields rising fractions in [0, 1) on a long chain and returns what shapeDistance returns', () => {
    const a = Array.from({ length: 9000 }, (_, i) => line([i, Math.sin(i)], [i + 1, Math.sin(i + 1)]));
    const b = shift(a, [0, 0.5]), steps = shapeDistanceSteps(a, b), seen = [];
    let s;
    while (!(s = steps.next()).done) seen.push(s.value);
    assert.ok(seen.length >= 2, `${seen.length} steps`);
    assert.ok(seen.every((f, i) => f >= 0 && f < 1 && (i === 0 || f >= seen[i - 1])), `${seen}`);
    assert.equal(s.value, shapeDistance(a, b));
  });
});
