// Keys and joints, in one vocabulary for Bezier and Hermite: the *handle vectors* of a key,
//   bezier   hIn = in - p,      hOut = out - p          (absolute handle positions in the document)
//   hermite  hIn = -R_in / 3,   hOut = R_out / 3        (rates in the document)
// are the offsets of the equivalent Bezier control points, so one rule enforces a joint:
//   C1 (matching derivatives)  hOut = -hIn          G1 (aligned)  hOut = -k hIn, k > 0
// (segments share equal ranges of u, so equal derivatives in t are equal derivatives in u).

import { CURVE_SMOOTH, hasHandles } from './kinds.js';
/** @import { Continuity, CurveType, Key, Point } from './types.js' */

/** The default (smoothest) continuity of a key of each curve type. */
export const SMOOTH = CURVE_SMOOTH;
/** Whether keys of `type` have in and out handles (bezier, hermite). */
export const HAS_HANDLES = hasHandles;

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const scale = (a, k) => [a[0] * k, a[1] * k];
const norm = (a) => Math.sqrt(a[0] * a[0] + a[1] * a[1]);

/**
 * The handle vectors [hIn, hOut] of a key of a curve of `type`.
 * @param {CurveType} type
 * @param {Key} key
 * @returns {[Point, Point]} [hIn, hOut]
 */
export function handles(type, key) {
  if (type === 'bezier') return [sub(key.in, key.p), sub(key.out, key.p)];
  if (type === 'hermite') return [scale(key.in, -1 / 3), scale(key.out, 1 / 3)];
  return [[0, 0], [0, 0]];
}

/**
 * A key of `type` at p with handle vectors hIn, hOut and a continuity.
 * @param {CurveType} type
 * @param {Point} p
 * @param {Point} [hIn]
 * @param {Point} [hOut]
 * @param {Continuity} [continuity]
 * @returns {Key}
 */
export function makeKey(type, p, hIn = [0, 0], hOut = [0, 0], continuity = SMOOTH[type]) {
  const P = [p[0], p[1]];
  if (type === 'bezier') return { p: P, in: add(P, hIn), out: add(P, hOut), continuity };
  // (+ 0 turns -0 into 0, so keys stay in the document's normal form.)
  if (type === 'hermite') return { p: P, in: [hIn[0] * -3 + 0, hIn[1] * -3 + 0], out: [hOut[0] * 3 + 0, hOut[1] * 3 + 0], continuity };
  return { p: P, continuity };
}

/** The same key with new handle vectors (p and continuity kept). */
export function withHandles(type, key, hIn, hOut) {
  return makeKey(type, key.p, hIn, hOut, key.continuity);
}

/**
 * Handle positions in world space (where an editor draws and grabs them).
 * @param {CurveType} type
 * @param {Key} key
 * @returns {[Point, Point]}
 */
export function handlePositions(type, key) {
  const [hIn, hOut] = handles(type, key);
  return [add(key.p, hIn), add(key.p, hOut)];
}

/**
 * Enforce `continuity` on a pair of handle vectors. `keep` says which side is authoritative
 * ('in' or 'out'); with keep = null, C1 averages the lengths and G1 keeps both lengths.
 * @param {Continuity} continuity
 * @param {Point} hIn
 * @param {Point} hOut
 * @param {'in' | 'out' | null} [keep]
 * @returns {[Point, Point]}
 */
export function enforce(continuity, hIn, hOut, keep = null) {
  if (continuity === 'C0' || continuity === 'C2') return [hIn, hOut];
  const li = norm(hIn), lo = norm(hOut);
  let dir;
  if (keep === 'out') dir = lo > 0 ? scale(hOut, 1 / lo) : null;
  else if (keep === 'in') dir = li > 0 ? scale(hIn, -1 / li) : null;
  else {
    // Handles pointing the same way (a cusp) have no mean direction: take the out handle's.
    const d = sub(hOut, hIn), ld = norm(d);
    dir = ld > 0 ? scale(d, 1 / ld) : lo > 0 ? scale(hOut, 1 / lo) : null;
  }
  // A retracted kept handle: its C1 mirror is retracted too; G1 has no direction to align to.
  if (!dir) return continuity === 'C1' && keep ? [[0, 0], [0, 0]] : [hIn, hOut];
  if (continuity === 'C1') {
    const L = keep === 'out' ? lo : keep === 'in' ? li : (li + lo) / 2;
    return [scale(dir, -L), scale(dir, L)];
  }
  return [scale(dir, -li), scale(dir, lo)]; // G1
}

/**
 * How smooth a joint is, from its handle vectors: 'C1', 'G1' or 'C0'. `tol` is relative to the
 * handles' lengths; `abs` is the rounding allowance of their coordinates (tolerance.js roundingOf
 * the key's magnitude: handle vectors near 1e9 carry errors of ~1e-7 whatever their length).
 * @param {Point} hIn
 * @param {Point} hOut
 * @param {number} [tol]
 * @param {number} [abs]
 * @returns {'C1' | 'G1' | 'C0'}
 */
export function classify(hIn, hOut, tol = 1e-9, abs = 0) {
  const li = norm(hIn), lo = norm(hOut), size = Math.max(li, lo);
  if (size <= abs) return 'C1';
  if (norm(add(hIn, hOut)) <= tol * size + abs) return 'C1';
  if (li <= abs || lo <= abs) return 'C0';
  const cross = hIn[0] * hOut[1] - hIn[1] * hOut[0], dot = hIn[0] * hOut[0] + hIn[1] * hOut[1];
  return Math.abs(cross) <= tol * li * lo + abs * (li + lo) && dot < 0 ? 'G1' : 'C0';
}
