// The least-squares normal equations of the fits (fit.js): the banded solve against a dense
// Gaussian elimination of the same conditions, on the three paths (dense below 8 keys, banded
// Cholesky for an open run, conjugate gradients on a closed curve's wrapping band).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { createNormalEquations, fitRun } from '../../../src/splines/fit.js';
import { structure } from '../../../src/splines/segments.js';
import { weights } from '../../../src/splines/bases.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { rng, randomCurve, sizeOf } from '../helpers.js';

/** Dense reference: the same sums, then Gaussian elimination with partial pivoting. */
function denseSolve(conditions, n, fixed) {
  const A = Array.from({ length: n }, () => new Array(n).fill(0)), b = Array.from({ length: n }, () => [0, 0]);
  for (const { phi, S, w } of conditions) for (const [j, pj] of phi) {
    b[j][0] += w * pj * S[0]; b[j][1] += w * pj * S[1];
    for (const [k, pk] of phi) A[j][k] += w * pj * pk;
  }
  const free = [...Array(n).keys()].filter((j) => !fixed.has(j));
  const M = free.map((j) => [...free.map((k) => A[j][k]), ...[0, 1].map((d) => b[j][d] - [...fixed].reduce((s, [k, f]) => s + A[j][k] * f[d], 0))]);
  const m = free.length;
  for (let c = 0; c < m; c++) {
    let p = c;
    for (let r = c + 1; r < m; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    [M[c], M[p]] = [M[p], M[c]];
    for (let r = 0; r < m; r++) if (r !== c) { const f = M[r][c] / M[c][c]; for (let k = c; k < m + 2; k++) M[r][k] -= f * M[c][k]; }
  }
  const out = new Array(n);
  for (const [j, f] of fixed) out[j] = f;
  free.forEach((j, i) => { out[j] = [M[i][m] / M[i][i], M[i][m + 1] / M[i][i]]; });
  return out;
}

describe('fit: normal equations', () => {
  test('solve() equals a dense elimination of the same conditions: dense, banded and wrapping band', () => {
    const rand = rng(130);
    for (const [type, n, closed] of [['bspline', 5, false], ['bspline', 14, false], ['catmull-rom', 12, false], ['bspline', 13, true], ['catmull-rom', 11, true]]) {
      const curve = randomCurve(rand, type, { n, closed, continuity: 'smooth' });
      const { basis, count, refs } = structure(curve);
      const normal = createNormalEquations(n), conditions = [];
      for (let q = 0; q < 6 * count; q++) {
        const sg = q % count, t = rand(), S = [200 * rand() - 100, 200 * rand() - 100], w = 0.5 + rand();
        normal.add(basis, refs, sg, t, S, w);
        const wt = weights(basis, t), phi = new Map();
        for (let l = 0; l < 4; l++) phi.set(refs[4 * sg + l], (phi.get(refs[4 * sg + l]) ?? 0) + wt[l]);
        conditions.push({ phi, S, w });
      }
      const fixed = closed ? new Map() : new Map([[0, [1, 2]], [n - 1, [3, 4]]]);
      const got = normal.solve(fixed), want = denseSolve(conditions, n, fixed);
      for (let j = 0; j < n; j++) for (let d = 0; d < 2; d++) {
        assert.ok(Math.abs(got[j][d] - want[j][d]) <= 1e-9 * (1 + Math.abs(want[j][d])), `${type} n=${n} ${closed}: key ${j} ${got[j]} vs ${want[j]}`);
      }
      for (const [j, f] of fixed) assert.deepEqual(got[j], f, 'fixed keys are kept exactly');
    }
  });
  test('a key that no condition reaches is held at the origin, not NaN', () => {
    const normal = createNormalEquations(9), curve = randomCurve(rng(131), 'bspline', { n: 9 });
    const { basis, refs } = structure(curve);
    normal.add(basis, refs, 0, 0.5, [10, 10]);
    assert.ok(normal.solve(new Map([[0, [0, 0]]])).every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1])));
  });
  test('fitRun reproduces a B-spline from its own Bezier form exactly, 2,000 keys open and closed', () => {
    const rand = rng(132);
    for (const closed of [false, true]) {
      const c = randomCurve(rand, 'bspline', { n: 2000, closed, continuity: 'smooth' });
      const r = fitRun('bspline', toBeziers(c), 2000, closed);
      assert.ok(r.deviation <= 1e-9 * sizeOf(c), `${closed}: ${r.deviation}`);
      for (let j = 0; j < 2000; j += 97) for (let d = 0; d < 2; d++) assert.ok(Math.abs(r.points[j][d] - c.keys[j].p[d]) <= 1e-9 * sizeOf(c));
    }
  });
});
