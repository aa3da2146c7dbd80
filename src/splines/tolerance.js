// When the core calls two things "the same" (an exact conversion, an insertion that kept the
// shape, a C1 joint, a key already at a point): within
//   tol = rel · size + ROUNDING · magnitude,
// where size is the diagonal of the curve's box (what the user sees) and magnitude its largest
// |coordinate| (what rounding sees). A double holds about 16 digits of a coordinate, so a curve of
// size 200 near 1e9 has only 9 digits of its shape, and every change of basis or least-squares
// solve there leaves errors of ~1e-7 (units) that a tolerance of 1e-9 of the size alone (2e-7)
// calls a different shape. ROUNDING is 256 ulps of the magnitude (those steps leave a few ulps:
// measured 1.3e-15 of the magnitude on 30-key round trips at 1e6 to 1e12).
// This is the one place where that is decided; the modules ask `toleranceOf(...)`.
/** @import { Curve, Extent, Point } from './types.js' */

/** The default relative tolerance of "exact": 1e-9 of the size. */
export const EXACT = 1e-9;
/** Rounding allowance per unit of coordinate magnitude (2^-44 ≈ 5.7e-14, 256 ulps). */
export const ROUNDING = 2 ** -44;

/**
 * { size, magnitude } of a list of [x, y] points (size: the diagonal of their box).
 * @param {Point[]} points
 * @returns {Extent}
 */
export function extentOfPoints(points) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of points) {
    if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
  }
  if (!(x1 >= x0)) return { size: 0, magnitude: 0 };
  return { size: Math.hypot(x1 - x0, y1 - y0), magnitude: Math.max(-x0, x1, -y0, y1, 0) };
}

/**
 * The extent of a curve's control points (keys, and Bezier handles, which bound the curve).
 * @param {Curve} curve
 * @returns {Extent}
 */
export function extentOfCurve(curve) {
  // Without building a list of points: split and insertKey ask this on every call.
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const keys = curve.keys, bezier = curve.type === 'bezier';
  for (let j = 0; j < keys.length; j++) {
    const k = keys[j];
    for (let r = 0; r < (bezier ? 3 : 1); r++) {
      const q = r === 0 ? k.p : r === 1 ? k.in : k.out, x = q[0], y = q[1];
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
  }
  if (!(x1 >= x0)) return { size: 0, magnitude: 0 };
  return { size: Math.hypot(x1 - x0, y1 - y0), magnitude: Math.max(-x0, x1, -y0, y1, 0) };
}

/** The extent of a chain of Bezier pieces [[A, B, C, D], ...]. */
export const extentOfPieces = (pieces) => extentOfPoints(pieces.flat());

/**
 * The absolute tolerance of "the same" for an extent: rel · size + ROUNDING · magnitude.
 * @param {Extent} extent
 * @param {number} [rel]
 * @returns {number}
 */
export function toleranceOf({ size, magnitude }, rel = EXACT) {
  return rel * size + ROUNDING * magnitude;
}

/** The rounding allowance alone, for values computed from coordinates of this magnitude. */
export const roundingOf = (magnitude) => ROUNDING * Math.abs(magnitude);
