// The matrices of the curve kinds (kinds.js holds the rest of their data). Convention of the class notes, used everywhere:
//   [a b c d]^T = M · G,   P(t) = a t^3 + b t^2 + c t + d,   t in [0, 1] on one segment.
// M is stored row-major as (degree+1)^2 numbers; row r holds the coefficient of t^(degree-r).
// Geometry vectors G (the "roles"):
//   hermite    (P0, P1, R0, R1)   positions and rates at t = 0 and t = 1
//   bezier     (A, B, C, D)       end points and the two inner control points
//   bspline    (B0, B1, B2, B3)   four consecutive control points (uniform cubic B-spline)
//   catmullRom (A, B, C, D)       four consecutive keys; the segment runs from B to C
// Every matrix here is derived from its defining constraints in tests/unit/splines/bases.test.js.
// (The notes misprint the Hermite R0 polynomial, the first row of the B-spline matrix and the
// sample catmullRom code at t = 1; their Hermite, Bezier and Catmull-Rom matrices are right.)
import { CURVE_KINDS, CURVE_TYPES } from './kinds.js';
/** @import { Basis } from './types.js' */

// A basis's type, label, interpolation and key continuities are its curve kind's (kinds.js).
function basis(spec) {
  const kind = CURVE_KINDS.find((k) => k.basis === spec.id);
  if (!kind) throw new Error(`basis ${spec.id}: no curve kind uses it`);
  const n = kind.degree + 1;
  const matrix = Object.freeze(spec.matrix.slice());
  if (matrix.length !== n * n) throw new Error(`basis ${spec.id}: matrix must have ${n * n} entries`);
  return Object.freeze({
    id: spec.id, type: kind.type, label: kind.label, degree: kind.degree, size: n, matrix,
    inverse: Object.freeze(invert(matrix, n).map(snap)), roles: Object.freeze(spec.roles.slice()),
    interpolating: kind.interpolating, continuity: kind.smooth, keyContinuity: kind.continuityIds,
  });
}

// The bases have small rational entries (denominators divide 6); elimination leaves an ulp of
// noise on them. Snapping to the nearest p/720 gives the correctly rounded rational.
function snap(v) {
  const q = Math.round(v * 720);
  return Math.abs(v * 720 - q) < 1e-7 ? q / 720 : v;
}

/**
 * Inverse of an n x n row-major matrix by Gauss-Jordan elimination with partial pivoting.
 * @param {readonly number[]} m
 * @param {number} [n]
 * @returns {number[]}
 */
export function invert(m, n = Math.round(Math.sqrt(m.length))) {
  const a = Array.from({ length: n }, (_, r) => [...m.slice(r * n, r * n + n), ...Array.from({ length: n }, (_, c) => (c === r ? 1 : 0))]);
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(a[r][col]) > Math.abs(a[pivot][col])) pivot = r;
    if (a[pivot][col] === 0) throw new Error('matrix is singular');
    [a[col], a[pivot]] = [a[pivot], a[col]];
    const p = a[col][col];
    for (let c = 0; c < 2 * n; c++) a[col][c] /= p;
    for (let r = 0; r < n; r++) {
      if (r === col || a[r][col] === 0) continue;
      const f = a[r][col];
      for (let c = 0; c < 2 * n; c++) a[r][c] -= f * a[col][c];
    }
  }
  return a.flatMap((row) => row.slice(n));
}

/**
 * Product of two n x n row-major matrices.
 * @param {readonly number[]} x
 * @param {readonly number[]} y
 * @param {number} [n]
 * @returns {number[]}
 */
export function multiply(x, y, n = Math.round(Math.sqrt(x.length))) {
  const out = new Array(n * n).fill(0);
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += x[r * n + k] * y[k * n + c];
    out[r * n + c] = s;
  }
  return out;
}

const sixth = 1 / 6;

export const BASES = Object.freeze({
  hermite: basis({
    id: 'hermite', matrix: [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0], roles: ['P0', 'P1', 'R0', 'R1'],
  }),
  bezier: basis({
    id: 'bezier', matrix: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0], roles: ['A', 'B', 'C', 'D'],
  }),
  bspline: basis({
    id: 'bspline', matrix: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0].map((v) => v * sixth), roles: ['B0', 'B1', 'B2', 'B3'],
  }),
  catmullRom: basis({
    id: 'catmullRom', matrix: [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0], roles: ['A', 'B', 'C', 'D'],
  }),
});

/** Curve `type` strings of the document (kinds.js), mapped to their bases. */
export { CURVE_TYPES };
export const BASIS_OF_TYPE = Object.freeze(Object.fromEntries(CURVE_KINDS.map((k) => [k.type, BASES[k.basis]])));

/**
 * Change of basis M_to^-1 · M_from: maps a geometry vector of `from` to one of `to` (same degree).
 * @param {Basis} from
 * @param {Basis} to
 * @returns {number[]} a row-major square matrix
 */
export function changeOfBasis(from, to) {
  if (from.degree !== to.degree) throw new Error('change of basis needs bases of the same degree');
  return multiply(to.inverse, from.matrix, from.size).map(snap);
}

/**
 * Coefficients [a, b, c, d] (highest power first) of one coordinate: M · g.
 * @param {Basis} b
 * @param {number[]} g the geometry of one coordinate
 * @returns {number[]}
 */
export function coefficients(b, g) {
  const n = b.size, m = b.matrix, out = new Array(n).fill(0);
  for (let r = 0; r < n; r++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += m[r * n + k] * g[k];
    out[r] = s;
  }
  return out;
}

/**
 * Values of the basis functions (the weights of G) at t: [t^3 t^2 t 1] · M.
 * @param {Basis} b
 * @param {number} t
 * @returns {number[]}
 */
export function weights(b, t) {
  const n = b.size, m = b.matrix, out = new Array(n).fill(0);
  for (let c = 0; c < n; c++) {
    let s = 0;
    for (let r = 0; r < n; r++) s = s * t + m[r * n + c];
    out[c] = s;
  }
  return out;
}
