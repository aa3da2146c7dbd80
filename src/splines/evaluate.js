// Evaluation over the global parameter u in [0, 1]: with m segments, segment i covers
// [i/m, (i+1)/m], and u = 1 is the end of the last segment. Derivatives are d/du = m · d/dt.
import { compile, locate } from './segments.js';
/** @import { Curve, Point } from './types.js' */

// The compiled form of the curve asked about last, for the per-point hot paths (callers ask about
// one curve many times in a row; compile() would find it too, through two more calls). One record
// whose fields keep their types (a module `let` is checked for initialisation on every read); `o`
// and `t` are where seek() put the last u: the offset of its segment in coef and the local t.
const last = { curve: null, count: 0, coef: new Float64Array(0), o: 0, t: 0.5 };
function remember(curve) {
  const c = compile(curve);
  // A one-key curve evaluates as one constant segment at its point: no test for it per call.
  if (c.count === 0) { last.count = 1; last.coef = Float64Array.of(0, 0, 0, c.first[0], 0, 0, 0, c.first[1]); } else { last.count = c.count; last.coef = c.coef; }
  last.curve = curve;
}

// locate(), for the hot paths: the segment and local t of u on `curve`, into last.o and last.t
// (small enough to be inlined; a returned pair would be an allocation per point).
function seek(curve, u) {
  if (curve !== last.curve) remember(curve);
  const count = last.count;
  let i = 0, t = 0;
  if (u >= 1) { i = count - 1; t = 1; } else if (u > 0) {
    const x = u * count;
    i = Math.floor(x);
    if (i > count - 1) i = count - 1;
    t = x - i;
  }
  last.o = 8 * i; last.t = t;
}

/**
 * P(u) as [x, y], written into `out` when given (and returned). A one-key curve is that point.
 * @param {Curve} curve
 * @param {number} u
 * @param {Point} [out]
 * @returns {Point}
 */
export function pointAt(curve, u, out) {
  seek(curve, u);
  const coef = last.coef, o = last.o, t = last.t;
  if (out === undefined) out = [0, 0];
  out[0] = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3];
  out[1] = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
  return out;
}

/**
 * dP/du as [x, y], written into `out` when given. At a joint u = i/m this is the derivative of
 * the segment that starts there.
 * @param {Curve} curve
 * @param {number} u
 * @param {Point} [out]
 * @returns {Point}
 */
export function tangentAt(curve, u, out) {
  seek(curve, u);
  const coef = last.coef, o = last.o, t = last.t, count = last.count;
  if (out === undefined) out = [0, 0];
  out[0] = count * ((3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2]);
  out[1] = count * ((3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6]);
  return out;
}

/**
 * d²P/du² as [x, y].
 * @param {Curve} curve
 * @param {number} u
 * @returns {Point}
 */
export function curvatureVectorAt(curve, u) {
  const { count, coef } = compile(curve);
  if (count === 0) return [0, 0];
  const [i, t] = locate(count, u);
  const o = 8 * i, k = count * count;
  return [k * (6 * coef[o] * t + 2 * coef[o + 1]), k * (6 * coef[o + 4] * t + 2 * coef[o + 5])];
}

/**
 * P and its derivatives on segment i at local t (d/dt): { point, d1, d2 }.
 * @param {Curve} curve
 * @param {number} i
 * @param {number} t
 * @returns {{ point: Point, d1: Point, d2: Point }}
 */
export function segmentAt(curve, i, t) {
  const { coef } = compile(curve);
  const o = 8 * i;
  return {
    point: [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3],
      ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]],
    d1: [(3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2], (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6]],
    d2: [6 * coef[o] * t + 2 * coef[o + 1], 6 * coef[o + 4] * t + 2 * coef[o + 5]],
  };
}

/**
 * `count` points at uniform u = k / (count - 1), packed x0, y0, x1, y1, ... in a Float64Array.
 * Segment-major: each segment's points are swept with its coefficients in registers.
 * @param {Curve} curve
 * @param {number} count
 * @param {Float64Array} [out]
 * @returns {Float64Array}
 */
export function sample(curve, count, out = new Float64Array(2 * count)) {
  const { count: m, coef, first } = compile(curve);
  if (count <= 0) return out;
  if (m === 0 || count === 1) {
    const p = m === 0 ? first : [coef[3], coef[7]];
    for (let k = 0; k < count; k++) { out[2 * k] = p[0]; out[2 * k + 1] = p[1]; }
    return out;
  }
  const last = count - 1, scale = m / last;
  let k = 0;
  for (let i = 0; i < m && k <= last; i++) {
    const o = 8 * i;
    const ax = coef[o], bx = coef[o + 1], cx = coef[o + 2], dx = coef[o + 3];
    const ay = coef[o + 4], by = coef[o + 5], cy = coef[o + 6], dy = coef[o + 7];
    // Points with k * scale < i + 1 belong to segment i; the last segment takes the rest (u = 1).
    const end = i === m - 1 ? last : Math.min(last, Math.ceil((i + 1) / scale) - 1);
    for (; k <= end; k++) {
      let t = k * scale - i;
      if (t < 0) t = 0;
      out[2 * k] = ((ax * t + bx) * t + cx) * t + dx;
      out[2 * k + 1] = ((ay * t + by) * t + cy) * t + dy;
    }
  }
  return out;
}
