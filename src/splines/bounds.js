// Exact axis-aligned bounds: on each segment a coordinate a t^3 + b t^2 + c t + d has its extremes
// at t = 0, t = 1 and the roots of 3a t^2 + 2b t + c in (0, 1).
import { compile, coefficientsOf } from './segments.js';
/** @import { Box, Curve } from './types.js' */

/** Roots of A t^2 + B t + C = 0 inside (0, 1), numerically stable form. */
export function quadraticRoots01(A, B, C) {
  const out = [];
  const scale = Math.max(Math.abs(A), Math.abs(B), Math.abs(C));
  if (scale === 0) return out;
  if (Math.abs(A) <= 1e-14 * scale) {
    if (B !== 0) { const t = -C / B; if (t > 0 && t < 1) out.push(t); }
    return out;
  }
  const disc = B * B - 4 * A * C;
  if (disc < 0) return out;
  const q = -0.5 * (B + Math.sign(B || 1) * Math.sqrt(disc));
  const r1 = q / A, r2 = q !== 0 ? C / q : r1;
  if (r1 > 0 && r1 < 1) out.push(r1);
  if (r2 > 0 && r2 < 1 && r2 !== r1) out.push(r2);
  return out;
}

/** [min, max] of one coordinate over segment with coefficients at coef[o..o+3]. */
function extent(coef, o) {
  const a = coef[o], b = coef[o + 1], c = coef[o + 2], d = coef[o + 3];
  let lo = Math.min(d, a + b + c + d), hi = Math.max(d, a + b + c + d);
  for (const t of quadraticRoots01(3 * a, 2 * b, c)) {
    const v = ((a * t + b) * t + c) * t + d;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  return [lo, hi];
}

/**
 * Bounds of segment i: { min: [x, y], max: [x, y] }.
 * @param {Curve} curve
 * @param {number} i
 * @returns {Box}
 */
export function segmentBounds(curve, i) {
  const { coef } = compile(curve);
  const [x0, x1] = extent(coef, 8 * i), [y0, y1] = extent(coef, 8 * i + 4);
  return { min: [x0, y0], max: [x1, y1] };
}

/**
 * Exact bounds of the whole curve: { min: [x, y], max: [x, y] }.
 * @param {Curve} curve
 * @returns {Box}
 */
export function bounds(curve) {
  const { count, coef, first } = coefficientsOf(curve);
  if (count === 0) return { min: [first[0], first[1]], max: [first[0], first[1]] };
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < count; i++) {
    const o = 8 * i;
    const ex = extent(coef, o), ey = extent(coef, o + 4);
    if (ex[0] < x0) x0 = ex[0];
    if (ex[1] > x1) x1 = ex[1];
    if (ey[0] < y0) y0 = ey[0];
    if (ey[1] > y1) y1 = ey[1];
  }
  return { min: [x0, y0], max: [x1, y1] };
}

/**
 * The smallest box holding every box of `boxes` (any iterable of { min: [x, y], max: [x, y] });
 * null and undefined entries are skipped; null when none is left. A new box: no argument is
 * shared or changed.
 */
export function unionBox(boxes) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, any = false;
  for (const b of boxes) {
    if (!b) continue;
    any = true;
    // Math.min, not <: a NaN corner makes the union NaN (it is not silently dropped).
    x0 = Math.min(x0, b.min[0]); y0 = Math.min(y0, b.min[1]);
    x1 = Math.max(x1, b.max[0]); y1 = Math.max(y1, b.max[1]);
  }
  return any ? { min: [x0, y0], max: [x1, y1] } : null;
}
