// 2-D affine matrices [a, b, c, d, e, f] in Canvas2D setTransform order:
//   x' = a x + c y + e,   y' = b x + d y + f.
// multiply(A, B) applies B first, then A. Angles are degrees; with y down, R(deg) =
// [cos, sin, -sin, cos, 0, 0] turns positive degrees clockwise on screen.
// A node's local matrix is T(translate) · T(pivot) · R(rotate) · S(scale) · T(-pivot); its world
// matrix is the parent's world matrix times that. The product, multiplication and inversion are
// the core's (src/splines/affine.js), so the editor and the animator share one definition.
import { multiplyAffine, invertAffine, applyAffine } from '../splines/affine.js';

/** A new identity matrix. */
export const identity = () => [1, 0, 0, 1, 0, 0];

/** A · B: B first, then A. */
export const multiply = multiplyAffine;

/** The inverse, or null when the matrix is singular (a scale of 0). */
export const invert = invertAffine;

/** The image of the point p = [x, y]. */
export const apply = applyAffine;

export const translate = (tx, ty) => [1, 0, 0, 1, tx, ty];

export const scale = (sx, sy = sx) => [sx, 0, 0, sy, 0, 0];

/**
 * [cos, sin] of an angle in degrees, exact at multiples of 90 (cos(pi / 2) is 6e-17 in floating
 * point, which would leave a 90-degree turn slightly skew).
 */
export function cosSin(deg) {
  const r = deg % 360;
  if (Number.isInteger(r) && r % 90 === 0) {
    const q = ((r / 90) + 4) % 4;
    return q === 0 ? [1, 0] : q === 1 ? [0, 1] : q === 2 ? [-1, 0] : [0, -1];
  }
  const a = (r * Math.PI) / 180;
  return [Math.cos(a), Math.sin(a)];
}

export function rotate(deg) {
  const [c, s] = cosSin(deg);
  return [c, s, -s + 0, c, 0, 0];
}

/**
 * T(translate) · T(pivot) · R(rotate) · S(scale) · T(-pivot) in one step: the linear part is
 * R · S, and the translation moves the pivot to pivot + translate.
 */
export function compose(translate, rotate, scale, pivot = [0, 0]) {
  const [c, s] = rotate === 0 ? [1, 0] : cosSin(rotate);
  const a = c * scale[0], b = s * scale[0], cc = -s * scale[1] + 0, d = c * scale[1];
  const px = pivot[0], py = pivot[1];
  return [a, b, cc, d, translate[0] + px - (a * px + cc * py), translate[1] + py - (b * px + d * py)];
}
