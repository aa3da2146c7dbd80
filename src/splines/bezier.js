// Every basis reaches the screen, SVG and the other measures by exact conversion to cubic Bezier
// form: G_bezier = M_bezier^-1 · M_from · G_from, one segment at a time.
import { BASES, changeOfBasis } from './bases.js';
import { structure, geometry, segmentIntervals } from './segments.js';
import { tangents } from './parameterization.js';
/** @import { Bezier, Curve, Point } from './types.js' */

const toBezierMatrix = new Map();
function matrixFrom(basis) {
  let m = toBezierMatrix.get(basis);
  if (!m) toBezierMatrix.set(basis, m = changeOfBasis(basis, BASES.bezier));
  return m;
}

/**
 * Bezier control points [p0, p1, p2, p3] of segment i. Bezier curves return their keys as they are.
 * @param {Curve} curve
 * @param {number} i
 * @returns {Bezier}
 */
export function segmentBezier(curve, i) {
  if (curve.type === 'bezier' || curve.type === 'hermite') {
    // Read the keys directly: segment i joins key i to key i + 1 (the first key on a closed curve).
    const keys = curve.keys, a = keys[i], b = keys[i + 1 === keys.length ? 0 : i + 1];
    if (curve.type === 'bezier') return [a.p.slice(), a.out.slice(), b.in.slice(), b.p.slice()];
    // Exact closed form of M_bezier^-1 · M_hermite: B = P0 + R0/3, C = P1 - R1/3.
    return [a.p.slice(), [a.p[0] + a.out[0] / 3, a.p[1] + a.out[1] / 3], [b.p[0] - b.in[0] / 3, b.p[1] - b.in[1] / 3], b.p.slice()];
  }
  const G = geometry(curve, i);
  if (curve.type === 'bspline') {
    // M_bezier^-1 · M_bspline = [1 4 1 0; 0 4 2 0; 0 2 4 0; 0 1 4 1] / 6, written as offsets from
    // the middle points so that repeated control points (a tripled key) give exactly equal points.
    const [B0, B1, B2, B3] = G, xy = (f) => [f(0), f(1)];
    return [xy((k) => B1[k] + (B0[k] - B1[k] + (B2[k] - B1[k])) / 6), xy((k) => B1[k] + (B2[k] - B1[k]) / 3),
      xy((k) => B2[k] + (B1[k] - B2[k]) / 3), xy((k) => B2[k] + (B1[k] - B2[k] + (B3[k] - B2[k])) / 6)];
  }
  const st = structure(curve);
  if (st.alpha) {
    // A centripetal or chordal Catmull-Rom segment in Hermite form (parameterization.js):
    // B = P1 + m1/3, C = P2 - m2/3, the ends the keys themselves.
    const [m1, m2] = tangents(G[0], G[1], G[2], G[3], segmentIntervals(curve, i));
    return [G[1].slice(), [G[1][0] + m1[0] / 3, G[1][1] + m1[1] / 3], [G[2][0] - m2[0] / 3, G[2][1] - m2[1] / 3], G[2].slice()];
  }
  const m = matrixFrom(st.basis);
  const out = [];
  for (let r = 0; r < 4; r++) {
    let x = 0, y = 0;
    for (let k = 0; k < 4; k++) { x += m[4 * r + k] * G[k][0]; y += m[4 * r + k] * G[k][1]; }
    out.push([x, y]);
  }
  return /** @type {Bezier} */ (out);
}

/**
 * The exact cubic Bezier form of every segment, in order: [[p0, p1, p2, p3], ...].
 * @param {Curve} curve
 * @returns {Bezier[]}
 */
export function toBeziers(curve) {
  const { count } = structure(curve);
  const out = new Array(count);
  for (let i = 0; i < count; i++) out[i] = segmentBezier(curve, i);
  return out;
}

const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];

/**
 * de Casteljau at t: the construction of the notes. Returns the points of every level
 * { level1: [P, Q, R], level2: [S, T], point } and the two halves [left, right].
 * @param {Bezier} bez
 * @param {number} t
 * @returns {{ level1: Point[], level2: Point[], point: Point, left: Bezier, right: Bezier }}
 */
export function deCasteljau([A, B, C, D], t) {
  const P = lerp(A, B, t), Q = lerp(B, C, t), R = lerp(C, D, t);
  const S = lerp(P, Q, t), T = lerp(Q, R, t);
  const X = lerp(S, T, t);
  return { level1: [P, Q, R], level2: [S, T], point: X, left: [A.slice(), P, S, X], right: [X.slice(), T, R, D.slice()] };
}

/**
 * Exact sub-segment of a cubic Bezier over [t0, t1].
 * @param {Bezier} bez
 * @param {number} t0
 * @param {number} t1
 * @returns {Bezier}
 */
export function bezierPart(bez, t0, t1) {
  if (t0 === 0 && t1 === 1) return /** @type {Bezier} */ (bez.map((p) => p.slice()));
  let b = bez;
  if (t1 < 1) b = deCasteljau(b, t1).left;
  if (t0 > 0) b = deCasteljau(b, t1 > 0 ? t0 / t1 : 0).right;
  return b;
}
