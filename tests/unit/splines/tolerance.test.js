// One tolerance of "the same" (tolerance.js): 1e-9 of the curve's size plus rounding at the
// magnitude of its coordinates, so that "exact" means the same near the origin and near 1e9.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { convert, insertKey, split, classify, toleranceOf, extentOfCurve, EXACT, ROUNDING, pointAt, segmentCount, handles } from '../../../src/splines/index.js';
import { nearest } from '../../../src/splines/nearest.js';
import { approx, rng, randomCurve, makeCurve, sizeOf, dist, CASES, TYPES } from '../helpers.js';

const shift = (c, d) => ({
  ...c, keys: c.keys.map((k) => (c.type === 'bezier'
    ? { ...k, p: [k.p[0] + d, k.p[1] + d], in: [k.in[0] + d, k.in[1] + d], out: [k.out[0] + d, k.out[1] + d] }
    : { ...k, p: [k.p[0] + d, k.p[1] + d] })),
});
/** The largest distance from either curve to the other, sampled (a Hausdorff distance). */
function moved(a, b, n = 400) {
  let e = 0;
  for (let k = 0; k <= n; k++) e = Math.max(e, nearest(b, pointAt(a, k / n)).distance, nearest(a, pointAt(b, k / n)).distance);
  return e;
}

describe('tolerance: one helper, relative to size and magnitude', () => {
  test('tol = 1e-9 · size + ROUNDING · magnitude; ROUNDING is 256 ulps', () => {
    assert.equal(EXACT, 1e-9);
    assert.equal(ROUNDING, 256 * Number.EPSILON);
    approx(toleranceOf({ size: 200, magnitude: 1e9 }), 2e-7 + 1e9 * 2 ** -44, 1e-15);
    const c = makeCurve('bspline', [[1e9, 1e9], [1e9 + 30, 1e9 + 40]].map((p) => ({ p, continuity: 'C2' })));
    assert.deepEqual(extentOfCurve(c), { size: 50, magnitude: 1e9 + 40 });
  });
  test('regression: a B-spline -> Bezier -> B-spline round trip at 1e9 - 200 gives the same 6 keys back, exact (it gave 35)', () => {
    const rand = rng(301);
    for (const closed of [false, true]) {
      const c = randomCurve(rand, 'bspline', { n: 6, closed, continuity: 'smooth' });
      const far = shift({ ...c, keys: c.keys.map((k) => ({ ...k, p: [k.p[0] + 100, k.p[1] + 100] })) }, 1e9 - 200);
      const bez = convert(far, 'bezier').curve;
      assert.ok(bez.keys.every((k, j) => (!closed && (j === 0 || j === bez.keys.length - 1)) || k.continuity === 'C1'), `closed=${closed}: no false corners ${bez.keys.map((k) => k.continuity)}`);
      const back = convert(bez, 'bspline');
      assert.equal(back.curve.keys.length, 6, `closed=${closed}`);
      assert.equal(back.exact, true, `closed=${closed}`);
      approx(back.curve.keys.map((k) => k.p), far.keys.map((k) => k.p), { abs: 1e-5 }, `closed=${closed}`);
    }
  });
  test('"exact" does not depend on where the curve is: convert and insertKey report the same at 0 and at 1e9', () => {
    const rand = rng(302);
    let seen = 0;
    for (const { type, closed, label } of CASES) for (const to of TYPES) {
      const c = randomCurve(rand, type, { n: 4, closed }), far = shift(c, 1e9);
      assert.equal(convert(far, to).exact, convert(c, to).exact, `${label} -> ${to}`);
      const u = 0.1 + 0.8 * rand();
      assert.equal(insertKey(far, u).exact, insertKey(c, u).exact, `${label} insert at ${u}`);
      seen++;
    }
    assert.equal(seen, 32);
  });
  test('regression: an insertion near 1e9 that moves the shape is not exact (it was: 1e-9 of the coordinates is a whole unit)', () => {
    // Dense keys (0.1 apart, size ~4): an insertion moves the shape by ~1e-3, far above rounding (6e-5).
    for (const type of ['catmull-rom', 'bspline']) {
      const keys = Array.from({ length: 40 }, (_, j) => ({ p: [1e9 + 0.1 * j, 1e9 + 0.5 * Math.sin(j / 3)], continuity: type === 'bspline' ? 'C2' : 'C1' }));
      const c = makeCurve(type, keys), r = insertKey(c, 20.4 / 39);
      const d = moved(c, r.curve);
      assert.ok(d > 1e-4, `${type}: moved ${d}`);
      assert.equal(r.exact, false, type);
    }
  });
  test('classify sees a C1 joint at 1e9 as C1 (its handle vectors carry 1e-7 of rounding)', () => {
    // The handle points of a C1 key at 1e9 are stored to 1.2e-7: the vectors differ by an ulp.
    const ulp = 2 ** -23, hIn = [-3.1 + ulp, 1.7], hOut = [3.1, -1.7 - ulp];
    assert.equal(classify(hIn, hOut), 'C0', 'without the rounding allowance: a false corner');
    assert.equal(classify(hIn, hOut, 1e-9, ROUNDING * 1e9), 'C1');
    assert.equal(classify([-1, 0], [0, 1], 1e-9, ROUNDING * 1e9), 'C0', 'a real corner stays one');
  });
});

describe('insertKey: no duplicate keys', () => {
  test('at a joint, at the ends, or within rounding of a key: refused, the same curve, the index of that key', () => {
    const rand = rng(303);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed, continuity: 'smooth' }), m = segmentCount(c), size = sizeOf(c);
      for (const [u, want] of [[0, 0], [1, closed ? 0 : 4], [2 / m, 2], [2 / m + 1e-15, 2], [3 / m - 1e-15, 3]]) {
        const r = insertKey(c, u);
        assert.equal(r.refused, true, `${label} u=${u}`);
        assert.equal(r.curve, c, `${label} u=${u}: the curve itself`);
        assert.equal(r.exact, true);
        if (type !== 'bspline') assert.equal(r.index, want, `${label} u=${u}`);
        else assert.ok(dist(c.keys[r.index].p, pointAt(c, u)) <= 0.5 * size, `${label}: a key near P(u)`);
      }
      const r = insertKey(c, 2.5 / m);
      assert.ok(!r.refused, `${label}: the middle of a segment inserts`);
      assert.equal(r.curve.keys.length, 6);
    }
  });
  test('regression: a pen click past a Bezier curve\'s end no longer duplicates the end key (whose handles then broke its label)', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [-10, 0], out: [10, 0], continuity: 'C1' }, { p: [40, 20], in: [30, 20], out: [50, 20], continuity: 'C1' },
      { p: [80, 0], in: [70, 0], out: [90, 0], continuity: 'C1' }]);
    const beyond = [120, 0];
    const u = nearest(c, beyond).u;
    assert.equal(u, 1, 'nearest gives the end');
    const r = insertKey(c, u);
    assert.equal(r.refused, true);
    assert.equal(r.curve.keys.length, 3);
    for (const k of r.curve.keys) {
      const [hIn, hOut] = handles('bezier', k);
      assert.equal(classify(hIn, hOut), k.continuity, 'every key\'s handles agree with its label');
    }
  });
  test('split at a key (or within rounding of one) adds no key and keeps the whole curve', () => {
    const c = randomCurve(rng(305), 'bezier', { n: 4, closed: true, continuity: 'smooth' });
    const [a, b] = split(c, 0.5 + 1e-16);
    assert.equal(a.keys.length + b.keys.length, 4 + 2);
    const [whole] = split(c, 1 - 1e-16);
    assert.equal(whole.keys.length, 5);
  });
});
