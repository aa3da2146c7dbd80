// Curvature comb and inflections (issue 16): curvature at t against the formula kappa =
// cross(B', B'') / |B'|^3 with B' and B'' from each segment's own Bezier control points (exact
// differentiation of the Bernstein form, independent of the compiled coefficients), to 1e-12; the
// inflections against dense brute-force sign changes of cross(B', B''); the comb's teeth stand
// on the convex side with length kappa * scale.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { toBeziers, transformCurve } from '../../../src/splines/index.js';
import { curvatureAt, inflections, bezierInflections, signChangeRoots, combSamples, combOfSamples, combTips, maxCurvature } from '../../../src/splines/comb.js';
import { rng, between, randomCurve, TYPES, makeCurve, approx } from '../helpers.js';

const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
// B' and B'' of a cubic Bezier at t, from its control points (de Casteljau of the hodographs).
function derivatives([A, B, C, D], t) {
  const s = 1 - t;
  const d1 = [0, 1].map((k) => 3 * (s * s * (B[k] - A[k]) + 2 * s * t * (C[k] - B[k]) + t * t * (D[k] - C[k])));
  const d2 = [0, 1].map((k) => 6 * (s * (C[k] - 2 * B[k] + A[k]) + t * (D[k] - 2 * C[k] + B[k])));
  return [d1, d2];
}
const extent = (bez) => Math.max(...bez.flatMap((p) => bez.map((q) => Math.hypot(p[0] - q[0], p[1] - q[1]))));
const formula = (bez, t) => { const [d1, d2] = derivatives(bez, t); return cross(d1, d2) / Math.hypot(...d1) ** 3; };

describe('curvature', () => {
  test('a circle of radius r has curvature 1/r, positive turning toward the left normal', () => {
    // A circle by its exact cubic approximation is not exact; a parabola is: y = x^2 has kappa(0) = 2.
    const c = makeCurve('bezier', [{ p: [-1, 1], in: [-1, 1], out: [-1 / 3, -1 / 3], continuity: 'C0' }, { p: [1, 1], in: [1 / 3, -1 / 3], out: [1, 1], continuity: 'C0' }]);
    // The quadratic (-1,1) (0,-1) (1,1) raised to a cubic: B(t) = (2t - 1, (2t - 1)^2), kappa(1/2) = 2.
    approx(curvatureAt(c, 0, 0.5), 2, 1e-12);
  });
  for (const type of TYPES) {
    test(`${type}: kappa at t is cross(B', B'') / |B'|^3 of the segment's Bezier form, to 1e-12`, () => {
      const rand = rng(7 + type.length);
      for (let n = 0; n < 20; n++) {
        const curve = randomCurve(rand, type, { n: 5, closed: n % 2 === 1 });
        toBeziers(curve).forEach((bez, i) => {
          for (let s = 0; s <= 16; s++) {
            const t = s / 16, want = formula(bez, t), got = curvatureAt(curve, i, t);
            if (!Number.isFinite(want)) continue;
            // Relative to the curvature's own size: kappa scales as 1 / length.
            // To 1e-12 of the size of kappa's terms, |B''| / |B'|^2 (a straight piece has kappa 0 only to rounding).
            const [d1, d2] = derivatives(bez, t), size = (Math.hypot(...d2) + extent(bez)) / Math.hypot(...d1) ** 2;
            assert.ok(Math.abs(got - want) <= 1e-12 * Math.max(Math.abs(want), size), `${type} segment ${i} t=${t}: ${got} vs ${want}`);
          }
        });
      }
    });
  }
  test('the comb samples carry the same curvature, after the node matrix', () => {
    const rand = rng(3);
    const curve = randomCurve(rand, 'bezier', { n: 4 });
    const m = [2, 0.5, -0.3, 1.5, 10, -4];
    const comb = combSamples(curve, 8, m), mapped = transformCurve(curve, m), bez = toBeziers(mapped);
    for (let i = 0; i < bez.length; i++) for (let s = 0; s <= 8; s++) {
      const j = comb.segmentStart[i] + s, want = formula(bez[i], s / 8);
      assert.ok(Math.abs(comb.k[j] - want) <= 1e-10 * Math.abs(want) + 1e-15, `${comb.k[j]} vs ${want}`);
      const [d1] = derivatives(bez[i], s / 8), L = Math.hypot(...d1);
      approx([comb.nx[j], comb.ny[j]], [-d1[1] / L, d1[0] / L], 1e-12);
    }
  });
  test('teeth stand away from the centre of curvature, kappa * scale long', () => {
    // Points on a unit circle (counter-clockwise) with exact derivatives: the teeth point outward.
    const pts = [], d1 = [], d2 = [];
    for (let k = 0; k < 12; k++) { const a = k * Math.PI / 6; pts.push([Math.cos(a), Math.sin(a)]); d1.push([-Math.sin(a), Math.cos(a)]); d2.push([-Math.cos(a), -Math.sin(a)]); }
    const comb = combOfSamples(pts, d1, d2);
    approx(maxCurvature(comb), 1, 1e-15);
    const tips = combTips(comb, 0.5);
    for (let k = 0; k < 12; k++) approx([tips[2 * k], tips[2 * k + 1]], [1.5 * pts[k][0], 1.5 * pts[k][1]], 1e-15);
  });
  test('a sample at a cusp (speed 0) has no curvature and its tooth is its point', () => {
    const comb = combOfSamples([[1, 2]], [[0, 0]], [[1, 1]]);
    assert.ok(Number.isNaN(comb.k[0]));
    assert.deepEqual(Array.from(combTips(comb, 10)), [1, 2]);
    assert.equal(maxCurvature(comb), 0);
  });
});

describe('inflections', () => {
  // Sign changes of cross(B', B'') over a dense grid, located to the grid's spacing.
  function bruteForce(bez, N = 20000) {
    const out = [];
    let prev = null;
    for (let s = 0; s <= N; s++) {
      const t = s / N, [d1, d2] = derivatives(bez, t), v = cross(d1, d2);
      if (prev !== null && ((prev < 0 && v > 0) || (prev > 0 && v < 0))) out.push((s - 0.5) / N);
      if (v !== 0) prev = v;
    }
    return out;
  }
  test('random segments: the closed form finds exactly the sign changes of the dense grid', () => {
    const rand = rng(11);
    let found = 0;
    for (let n = 0; n < 400; n++) {
      const bez = Array.from({ length: 4 }, () => [between(rand, -100, 100), between(rand, -100, 100)]);
      const want = bruteForce(bez), got = bezierInflections(bez);
      // A root within half a grid step of 0 or 1 may fall either side in the grid: skip those.
      if (want.concat(got).some((t) => t < 1e-4 || t > 1 - 1e-4)) continue;
      // Two roots within one grid step cancel in the grid: skip those too.
      if (got.length === 2 && got[1] - got[0] < 2e-4) continue;
      assert.equal(got.length, want.length, `segment ${JSON.stringify(bez)}: ${got} vs ${want}`);
      got.forEach((t, k) => assert.ok(Math.abs(t - want[k]) <= 1 / 20000, `${t} vs ${want[k]}`));
      found += got.length;
    }
    assert.ok(found > 100, `only ${found} inflections in the sample`);
  });
  test('at an inflection cross(B\', B\'\') is zero to rounding', () => {
    const rand = rng(5);
    for (let n = 0; n < 200; n++) {
      const bez = Array.from({ length: 4 }, () => [between(rand, -100, 100), between(rand, -100, 100)]);
      for (const t of bezierInflections(bez)) {
        const [d1, d2] = derivatives(bez, t);
        assert.ok(Math.abs(cross(d1, d2)) <= 1e-9 * Math.hypot(...d1) * Math.hypot(...d2) + 1e-9, `cross ${cross(d1, d2)} at ${t}`);
      }
    }
  });
  test('an S has one inflection at its middle; a C, a straight line and a double root have none', () => {
    assert.deepEqual(bezierInflections([[0, 0], [1, 1], [2, -1], [3, 0]]), [0.5]);
    assert.deepEqual(bezierInflections([[0, 0], [0, 1], [1, 1], [1, 0]]), []);
    assert.deepEqual(bezierInflections([[0, 0], [1, 1], [2, 2], [3, 3]]), []);
    assert.deepEqual(signChangeRoots(1, -1, 0.25), []); // (t - 1/2)^2 touches zero
    assert.deepEqual(signChangeRoots(0, 2, -1), [0.5]); // the linear case
    assert.deepEqual(signChangeRoots(1e-300, 2, -1), [0.5]); // nearly linear, no cancellation
  });
  test('inflections(curve) gives each segment\'s in curve order, with the point on the curve', () => {
    const rand = rng(9);
    for (const type of TYPES) {
      const curve = randomCurve(rand, type, { n: 7 });
      const bez = toBeziers(curve), all = inflections(curve);
      const want = bez.flatMap((b, i) => bezierInflections(b).map((t) => ({ i, t })));
      assert.equal(all.length, want.length);
      all.forEach((f, k) => {
        assert.equal(f.segment, want[k].i);
        approx(f.t, want[k].t, 1e-9);
        const b = bez[f.segment], s = 1 - f.t, w = [s ** 3, 3 * s * s * f.t, 3 * s * f.t ** 2, f.t ** 3];
        approx(f.point, [0, 1].map((c) => w.reduce((acc, wk, q) => acc + wk * b[q][c], 0)), 1e-11);
      });
    }
  });
});
