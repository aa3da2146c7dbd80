// 2-D affine matrices [a, b, c, d, e, f] in Canvas2D setTransform order:
//   x' = a x + c y + e,   y' = b x + d y + f.
// multiplyAffine(A, B) applies B first, then A. Pure: new arrays out.
/** @import { Affine, Curve, Point } from './types.js' */

/** @type {Readonly<Affine>} */
export const IDENTITY = Object.freeze([1, 0, 0, 1, 0, 0]);

/**
 * @param {Affine} A
 * @param {Affine} B
 * @returns {Affine} A · B (B applied first)
 */
export function multiplyAffine(A, B) {
  return [
    A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1],
    A[0] * B[2] + A[2] * B[3], A[1] * B[2] + A[3] * B[3],
    A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5],
  ];
}

/**
 * The inverse of m, or null when m is singular (a scale of 0).
 * @param {Affine} m
 * @returns {Affine | null}
 */
export function invertAffine(m) {
  const det = m[0] * m[3] - m[1] * m[2];
  if (!det || !Number.isFinite(det)) return null;
  const a = m[3] / det, b = -m[1] / det, c = -m[2] / det, d = m[0] / det;
  return [a, b, c, d, -(a * m[4] + c * m[5]), -(b * m[4] + d * m[5])];
}

/** A point mapped by m. @type {(m: Affine, p: Point) => Point} */
export const applyAffine = (m, [x, y]) => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];

/** A vector (no translation), e.g. a Hermite rate. @type {(m: Affine, v: Point) => Point} */
export const applyLinear = (m, [x, y]) => [m[0] * x + m[2] * y, m[1] * x + m[3] * y];

/** The mean length scale of m: sqrt(|det|), for tolerances given in the other space. @type {(m: Affine) => number} */
export const affineScale = (m) => Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2]));

/** Whether m is absent or the identity. @type {(m: Affine | null | undefined) => boolean} */
export const isIdentity = (m) => !m || (m[0] === 1 && m[1] === 0 && m[2] === 0 && m[3] === 1 && m[4] === 0 && m[5] === 0);

/**
 * The curve mapped by m, exactly: every basis here is affine-invariant (the point bases' rows sum
 * to [0, 0, 0, 1]), so mapping the keys maps the curve. Bezier handles are points; Hermite rates
 * are vectors (linear part only). One exception: a centripetal or chordal Catmull-Rom curve's knots
 * are distances between its keys, which only similarities (moves, turns, flips, uniform scales)
 * scale alike, so under a non-uniform scale or a shear its keys map exactly and its shape nearly.
 * (Curvature-continuous "G2" joints are kept by every affine map: G2 is C2 after a change of
 * parameter, which an affine map keeps.)
 * @param {Curve} curve
 * @param {Affine} m
 * @returns {Curve}
 */
export function transformCurve(curve, m) {
  if (isIdentity(m)) return curve;
  const keys = curve.keys.map((k) => {
    const p = applyAffine(m, k.p);
    if (curve.type === 'bezier') return { ...k, p, in: applyAffine(m, k.in), out: applyAffine(m, k.out) };
    if (curve.type === 'hermite') return { ...k, p, in: applyLinear(m, k.in), out: applyLinear(m, k.out) };
    return { ...k, p };
  });
  return { ...curve, keys };
}
