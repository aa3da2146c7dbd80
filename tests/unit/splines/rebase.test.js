// The four bases side by side (issue 16): a segment's geometry vector converted by M_to^-1 · M_from
// into each basis evaluates, in that basis, to the same point as the segment itself at many t,
// to 1e-12 of the segment's size, for every curve kind and parameterization; converting into a
// basis and back is the identity; the segment's own kind gets the identity.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { BASES, segmentCount, segmentAt, toBeziers } from '../../../src/splines/index.js';
import { segmentInBases, pointInBasis, applyChange, BASIS_ORDER } from '../../../src/splines/rebase.js';
import { rng, randomCurve, TYPES, approx, bernstein, sizeOf } from '../helpers.js';

const cases = [...TYPES.map((type) => ({ type })), { type: 'catmull-rom', parameterization: 'centripetal' }, { type: 'catmull-rom', parameterization: 'chordal' }];

describe('segmentInBases', () => {
  for (const c of cases) {
    const label = c.parameterization ? `${c.type} (${c.parameterization})` : c.type;
    test(`${label}: every basis' G evaluates to the segment's points at 101 values of t, to 1e-12`, () => {
      const rand = rng(21 + label.length);
      for (let n = 0; n < 12; n++) {
        const curve = { ...randomCurve(rand, c.type, { n: 6, closed: n % 3 === 0 }), ...(c.parameterization ? { parameterization: c.parameterization } : {}) };
        const size = sizeOf(curve), bez = toBeziers(curve);
        for (let i = 0; i < segmentCount(curve); i++) {
          const r = segmentInBases(curve, i);
          assert.deepEqual(r.bases.map((b) => b.id), BASIS_ORDER);
          for (const b of r.bases) {
            for (let k = 0; k <= 100; k++) {
              const t = k / 100;
              // Against an independent reference: the Bernstein form of the segment's exact Bezier points.
              approx(pointInBasis(b.basis, b.G, t), bernstein(bez[i], t), { abs: 1e-12 * size }, `${label} seg ${i} in ${b.id} at t=${t}`);
              approx(pointInBasis(b.basis, b.G, t), segmentAt(curve, i, t).point, { abs: 1e-12 * size });
            }
            assert.ok(b.deviation <= 1e-12 * size, `${b.id}: deviation ${b.deviation}`);
          }
        }
      }
    });
  }
  test('the own kind gets the identity; a centripetal segment has no own column (its CR column is uniform)', () => {
    const rand = rng(4);
    for (const type of TYPES) {
      const curve = randomCurve(rand, type, { n: 5 });
      const own = segmentInBases(curve, 1).bases.filter((b) => b.own);
      assert.equal(own.length, 1);
      assert.deepEqual(own[0].matrix, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    }
    const cr = { ...randomCurve(rand, 'catmull-rom', { n: 5 }), parameterization: 'centripetal' };
    assert.equal(segmentInBases(cr, 1).bases.filter((b) => b.own).length, 0);
  });
  test('Bezier to B-spline is the inverse of B-spline to Bezier (the notes\' matrices, exactly)', () => {
    const curve = randomCurve(rng(8), 'bezier', { n: 3 });
    const toB = segmentInBases(curve, 0).bases.find((b) => b.id === 'bspline').matrix;
    assert.deepEqual(toB, [6, -7, 2, 0, 0, 2, -1, 0, 0, -1, 2, 0, 0, 2, -7, 6]);
    const back = applyChange([1, 4, 1, 0, 0, 4, 2, 0, 0, 2, 4, 0, 0, 1, 4, 1].map((v) => v / 6), applyChange(toB, [[1, 2], [3, 5], [7, 11], [13, 17]]));
    approx(back, [[1, 2], [3, 5], [7, 11], [13, 17]], 1e-12);
    assert.ok(BASES.bspline);
  });
});
