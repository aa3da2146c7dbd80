// Arc length against the parameter, for showing the difference (issue 16): s(t) along one segment
// and s(u) along a whole curve, and the parameters at equal steps of arc length along a segment.
// Exact to the arc-length measure of measure.js (adaptive Gauss-Legendre between the speed's
// minima, 1e-13 of the segment's size), which every path track and export uses too. Names keep
// the parameter spaces apart (t local, u global, s arc length).
import { segmentLength, lengthTable, uAtLength } from './measure.js';
import { compile } from './segments.js';
/** @import { Curve } from './types.js' */

/**
 * s(t) along segment i at t = k / n, k = 0..n: a Float64Array of n + 1 lengths from the segment's start.
 * @param {Curve} curve
 * @param {number} i
 * @param {number} n
 * @returns {Float64Array}
 */
export function segmentArcLengths(curve, i, n) {
  const out = new Float64Array(n + 1);
  for (let k = 1; k <= n; k++) out[k] = out[k - 1] + segmentLength(curve, i, (k - 1) / n, k / n);
  return out;
}

/**
 * s(u) along the whole curve at u = k / n, k = 0..n (each step within one segment or split at joints).
 * @param {Curve} curve
 * @param {number} n
 * @returns {Float64Array}
 */
export function curveArcLengths(curve, n) {
  const { count } = compile(curve), table = lengthTable(curve), out = new Float64Array(n + 1);
  for (let k = 1; k <= n; k++) {
    const u = k / n, x = u * count, i = Math.min(count - 1, Math.floor(x));
    out[k] = table[i] + segmentLength(curve, i, 0, x - i);
  }
  return out;
}

/**
 * The local t on segment i at which the arc length from the segment's start is k / n of the
 * segment's length, k = 0..n (0 and 1 exactly at the ends).
 * @param {Curve} curve
 * @param {number} i
 * @param {number} n
 * @returns {Float64Array}
 */
export function equalLengthParameters(curve, i, n) {
  const { count } = compile(curve), table = lengthTable(curve), len = table[i + 1] - table[i];
  const out = new Float64Array(n + 1);
  out[n] = 1;
  if (!(len > 0)) { for (let k = 1; k < n; k++) out[k] = k / n; return out; }
  for (let k = 1; k < n; k++) {
    const t = uAtLength(curve, table[i] + (k / n) * len) * count - i;
    out[k] = Math.min(1, Math.max(0, t));
  }
  return out;
}
