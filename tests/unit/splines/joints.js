// Continuity measured numerically at the joints of a curve (shared by evaluate.test.js and
// edit.test.js). One-sided derivatives in u: segment i-1 at t = 1 against segment i at t = 0.
import assert from 'node:assert/strict';
import { segmentAt } from '../../../src/splines/evaluate.js';
import { segmentCount, structure } from '../../../src/splines/segments.js';
import { approx, sizeOf } from '../helpers.js';

const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];
const norm = (a) => Math.hypot(a[0], a[1]);
const scaled = (a, k) => [a[0] * k, a[1] * k];

/**
 * Check every joint of c against its key's label: positions always meet (C0); G1 tangents are
 * parallel and point the same way; C1 d/du are equal to 1e-12 relative; a B-spline is C2 at every
 * joint. Returns the number of joints checked.
 */
export function checkJoints(c, label) {
  const m = segmentCount(c), size = sizeOf(c);
  const side = (i, t) => { const s = segmentAt(c, i, t); return { p: s.point, d1: scaled(s.d1, m), d2: scaled(s.d2, m * m) }; };
  const closed = structure(c).closed;
  const joints = [];
  for (let i = closed ? 0 : 1; i < m; i++) {
    const L = side((i - 1 + m) % m, 1), R = side(i, 0);
    approx(R.p, L.p, { abs: 1e-12 * size }, `${label}: C0 at joint ${i}`);
    joints.push({ i, L, R });
  }
  if (c.type === 'bspline') {
    // Every joint of a uniform B-spline is C2 in u, tripled keys included (there P' = P'' = 0).
    for (const { i, L, R } of joints) {
      approx(R.d1, L.d1, { rel: 1e-12, abs: 1e-12 * m * size }, `${label}: C1 at joint ${i}`);
      approx(R.d2, L.d2, { rel: 1e-12, abs: 1e-11 * m * m * size }, `${label}: C2 at joint ${i}`);
    }
    return joints.length;
  }
  for (const { i, L, R } of joints) {
    const kind = c.keys[i % c.keys.length].continuity;
    if (kind === 'C1') approx(R.d1, L.d1, { rel: 1e-12, abs: 1e-12 * m * size }, `${label}: C1 at key ${i}`);
    if (kind === 'G1') {
      assert.ok(Math.abs(cross(L.d1, R.d1)) <= 1e-12 * norm(L.d1) * norm(R.d1) && dot(L.d1, R.d1) > 0,
        `${label}: G1 at key ${i}: ${L.d1} and ${R.d1} are not parallel`);
    }
  }
  return joints.length;
}

