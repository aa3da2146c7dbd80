// From a curve (the plain object of the document) to its segments.
//   bezier   segment i: G = (keys[i].p, keys[i].out, keys[i+1].in, keys[i+1].p)
//   hermite  segment i: G = (keys[i].p, keys[i+1].p, keys[i].out, keys[i+1].in)   (rates)
//   catmull-rom: segment i runs from key i to key i+1 with G = (K[i-1], K[i], K[i+1], K[i+2]);
//            at an end of an open curve, and at a "C0" key, the missing neighbour is the key itself.
//            With `parameterization` "centripetal" or "chordal" each segment has its own matrix
//            (parameterization.js: Barry and Goldman's pyramid over knots spaced by the chords);
//            "uniform" (the default, absent) is the notes' matrix.
//   bspline  the control sequence repeats each end key (open curves) and each "C0" key three
//            times; every window of four consecutive control points is one segment.
// A closed curve also joins the last key to the first. The compiled form packs the polynomial
// coefficients of every segment, x then y, highest power first: [ax bx cx dx ay by cy dy] * m,
// cached by curve identity (documents are immutable, so identity is a safe key).
import { BASIS_OF_TYPE } from './bases.js';
import { alphaOf, intervals, tangents, segmentMatrix as catmullRomMatrix, PARAMETERIZATION_LABELS } from './parameterization.js';
import { createDerivedCache } from './derivedcache.js';
/** @import { Basis, Compiled, Curve, Point } from './types.js' */

// Everything derived from a curve lives in one record per curve object (structure, coefficients,
// the nearest-point tree, the arc-length table), found through one WeakMap; the last curve asked
// about is remembered too, since callers usually ask about the same curve many times in a row.
const records = createDerivedCache();
let lastCurve = null, lastRecord = null;

/** The record of derived data of a curve object (modules add their own fields to it). */
export function derived(curve) {
  if (curve === lastCurve) return lastRecord;
  let r = records.get(curve);
  if (!r) { r = { structure: null, compiled: null }; records.set(curve, r, curve.keys.length); }
  lastCurve = curve; lastRecord = r;
  return r;
}

/**
 * Which keys feed which segment. For bspline and catmull-rom, `refs[4i..4i+3]` are the key
 * indices of segment i's geometry; bezier and hermite read fields of keys i and i+1.
 * @param {Curve} curve
 * @returns {{ basis: Basis, count: number, closed: boolean, refs: Int32Array | null, alpha: number }}
 */
export function structure(curve) {
  const record = derived(curve);
  let s = record.structure;
  if (s) return s;
  const basis = BASIS_OF_TYPE[curve.type];
  if (!basis) throw new Error(`unknown curve type "${curve.type}"`);
  const keys = curve.keys, n = keys.length, closed = !!curve.closed && n >= 2;
  let refs = null, count;
  if (curve.type === 'bspline') {
    const seq = [];
    for (let j = 0; j < n; j++) {
      const corner = keys[j].continuity === 'C0' || (!closed && (j === 0 || j === n - 1));
      seq.push(j);
      if (corner) seq.push(j, j);
    }
    if (n < 2) count = 0;
    else if (closed) {
      // Windows start one control point before key 0 (before the middle copy of a tripled key 0),
      // so that segment 0 starts near key 0 (on it, if it is a corner) and reversal is symmetric.
      const L = seq.length, start = keys[0].continuity === 'C0' ? 0 : -1;
      count = L;
      refs = new Int32Array(4 * count);
      for (let i = 0; i < count; i++) for (let k = 0; k < 4; k++) refs[4 * i + k] = seq[(i + start + k + L) % L];
    } else {
      count = seq.length - 3;
      refs = new Int32Array(4 * count);
      for (let i = 0; i < count; i++) for (let k = 0; k < 4; k++) refs[4 * i + k] = seq[i + k];
    }
  } else {
    count = n < 2 ? 0 : closed ? n : n - 1;
    if (curve.type === 'catmull-rom') {
      refs = new Int32Array(4 * count);
      const isEnd = (j) => keys[j].continuity === 'C0' || (!closed && (j === 0 || j === n - 1));
      for (let i = 0; i < count; i++) {
        const b = i, c = (i + 1) % n;
        refs[4 * i] = isEnd(b) ? b : (b - 1 + n) % n;
        refs[4 * i + 1] = b;
        refs[4 * i + 2] = c;
        refs[4 * i + 3] = isEnd(c) ? c : (c + 1) % n;
      }
    }
  }
  // alpha: 0 for every curve but a centripetal (0.5) or chordal (1) Catmull-Rom.
  const alpha = curve.type === 'catmull-rom' ? alphaOf(curve.parameterization) : 0;
  s = { basis, count, closed, refs, alpha };
  record.structure = s;
  return s;
}

/**
 * The knot intervals [d0, d1, d2] of segment i of a non-uniform Catmull-Rom curve (an end or a
 * corner counts its own segment's interval for its missing neighbour), null on any other curve.
 * @param {Curve} curve
 * @param {number} i
 * @returns {number[] | null}
 */
export function segmentIntervals(curve, i) {
  const { refs, alpha } = structure(curve);
  if (!alpha) return null;
  const G = geometry(curve, i);
  return intervals(G[0], G[1], G[2], G[3], alpha, refs[4 * i] === refs[4 * i + 1], refs[4 * i + 3] === refs[4 * i + 2]);
}

/**
 * The basis of segment i: the curve's basis, or for a non-uniform Catmull-Rom curve one of the
 * same shape (size, matrix, roles, label...) whose matrix is the segment's own
 * (parameterization.js), with its knot intervals. Cached per curve object and segment.
 * @param {Curve} curve
 * @param {number} i
 * @returns {Basis}
 */
export function segmentBasis(curve, i) {
  const s = structure(curve);
  if (!s.alpha) return s.basis;
  const record = derived(curve);
  const cache = record.segmentBases ??= new Array(s.count);
  let b = cache[i];
  if (b) return b;
  const knots = segmentIntervals(curve, i);
  b = Object.freeze({
    ...s.basis, label: `${s.basis.label} (${PARAMETERIZATION_LABELS[curve.parameterization].toLowerCase()})`,
    matrix: Object.freeze(catmullRomMatrix(...knots)), inverse: null,
    parameterization: curve.parameterization, intervals: Object.freeze(knots),
  });
  cache[i] = b;
  return b;
}

/**
 * Number of segments.
 * @param {Curve} curve
 * @returns {number}
 */
export function segmentCount(curve) {
  if (curve.type === 'bezier' || curve.type === 'hermite') {
    const n = curve.keys.length;
    return n < 2 ? 0 : curve.closed ? n : n - 1;
  }
  return structure(curve).count;
}

/**
 * The geometry vector of segment i: four [x, y] points (rates for hermite R0, R1).
 * @param {Curve} curve
 * @param {number} i
 * @returns {Point[]}
 */
export function geometry(curve, i) {
  const { refs } = structure(curve);
  const keys = curve.keys, n = keys.length;
  if (refs) return [keys[refs[4 * i]].p, keys[refs[4 * i + 1]].p, keys[refs[4 * i + 2]].p, keys[refs[4 * i + 3]].p];
  const a = keys[i], b = keys[(i + 1) % n];
  return curve.type === 'bezier' ? [a.p, a.out, b.in, b.p] : [a.p, b.p, a.out, b.in];
}

/**
 * The packed coefficients of every segment (see header); cached per curve object.
 * @param {Curve} curve
 * @returns {Compiled}
 */
export function compile(curve) {
  const record = derived(curve);
  let c = record.compiled;
  if (c) return c;
  const { basis, count, alpha, refs } = structure(curve);
  const M = basis.matrix;
  const coef = new Float64Array(8 * count);
  for (let i = 0; i < count; i++) {
    const G = geometry(curve, i);
    if (alpha) { catmullRomInto(coef, 8 * i, G, alpha, refs[4 * i] === refs[4 * i + 1], refs[4 * i + 3] === refs[4 * i + 2]); continue; }
    for (let r = 0; r < 4; r++) {
      const m0 = M[4 * r], m1 = M[4 * r + 1], m2 = M[4 * r + 2], m3 = M[4 * r + 3];
      coef[8 * i + r] = m0 * G[0][0] + m1 * G[1][0] + m2 * G[2][0] + m3 * G[3][0];
      coef[8 * i + 4 + r] = m0 * G[0][1] + m1 * G[1][1] + m2 * G[2][1] + m3 * G[3][1];
    }
  }
  c = { count, coef, first: curve.keys.length ? curve.keys[0].p : [0, 0] };
  record.compiled = c;
  return c;
}

/**
 * The packed coefficients (x at o, y at o + 4) of a Catmull-Rom segment with geometry G for
 * `alpha` (0: the notes' matrix; else parameterization.js's Hermite form M_hermite · (P1, P2,
 * m1, m2), written with the chord P2 - P1 so that a segment far from the origin keeps its
 * precision). startCorner / endCorner: G[0] is G[1] itself, G[3] is G[2] itself.
 */
export function catmullRomInto(coef, o, G, alpha, startCorner, endCorner) {
  if (!alpha) {
    const M = BASIS_OF_TYPE['catmull-rom'].matrix;
    for (let r = 0; r < 4; r++) for (let k = 0; k < 2; k++) {
      coef[o + 4 * k + r] = M[4 * r] * G[0][k] + M[4 * r + 1] * G[1][k] + M[4 * r + 2] * G[2][k] + M[4 * r + 3] * G[3][k];
    }
    return;
  }
  const P1 = G[1], P2 = G[2];
  const [m1, m2] = tangents(G[0], P1, P2, G[3], intervals(G[0], P1, P2, G[3], alpha, startCorner, endCorner));
  for (let k = 0; k < 2; k++) {
    const q = o + 4 * k, chord = P2[k] - P1[k];
    coef[q] = m1[k] + m2[k] - 2 * chord; coef[q + 1] = 3 * chord - 2 * m1[k] - m2[k]; coef[q + 2] = m1[k]; coef[q + 3] = P1[k];
  }
}

/**
 * The packed coefficients for a one-off question: the cached form when there is one; for a small
 * Bezier or Hermite curve not seen before, computed on the spot without caching (a WeakMap entry
 * costs more than the few multiplications it would save).
 */
export function coefficientsOf(curve) {
  const record = curve === lastCurve ? lastRecord : records.get(curve);
  if (record?.compiled) return record.compiled;
  const n = curve.keys.length;
  if (n > 8 || (curve.type !== 'bezier' && curve.type !== 'hermite')) return compile(curve);
  const count = n < 2 ? 0 : curve.closed ? n : n - 1;
  const coef = new Float64Array(8 * count);
  const hermite = curve.type === 'hermite';
  for (let i = 0; i < count; i++) {
    const a = curve.keys[i], b = curve.keys[(i + 1) % n];
    for (let k = 0; k < 2; k++) {
      const o = 8 * i + 4 * k;
      if (hermite) {
        // M_hermite · (P0, P1, R0, R1), the same sums as compile().
        const P0 = a.p[k], P1 = b.p[k], R0 = a.out[k], R1 = b.in[k];
        coef[o] = 2 * P0 - 2 * P1 + R0 + R1; coef[o + 1] = -3 * P0 + 3 * P1 - 2 * R0 - R1; coef[o + 2] = R0; coef[o + 3] = P0;
      } else {
        const A = a.p[k], B = a.out[k], C = b.in[k], D = b.p[k];
        coef[o] = -A + 3 * B - 3 * C + D; coef[o + 1] = 3 * A - 6 * B + 3 * C; coef[o + 2] = -3 * A + 3 * B; coef[o + 3] = A;
      }
    }
  }
  return { count, coef, first: n ? curve.keys[0].p : [0, 0] };
}

/**
 * Segment index and local t for a global u in [0, 1] (u = 1 is t = 1 of the last segment).
 * @param {number} count the number of segments
 * @param {number} u
 * @returns {[number, number]} [segment, t]
 */
export function locate(count, u) {
  if (!(u > 0)) return [0, 0];
  if (u >= 1) return [count - 1, 1];
  const x = u * count;
  const i = Math.min(Math.floor(x), count - 1);
  return [i, x - i];
}

/**
 * The segments whose geometry reads key j: their indices, ascending (on a closed curve key 0's
 * are the first and the last). Used for local redraw while dragging.
 * @param {Curve} curve
 * @param {number} j
 * @returns {number[]}
 */
export function segmentsOfKey(curve, j) {
  const { count, refs, closed } = structure(curve);
  if (count === 0) return [];
  const out = [];
  if (!refs) {
    const n = curve.keys.length;
    if (j < count) out.push(j);
    const prev = closed ? (j - 1 + n) % n : j - 1;
    if (prev >= 0 && prev < count && prev !== j) out.push(prev);
  } else {
    for (let i = 0; i < count; i++) {
      if (refs[4 * i] === j || refs[4 * i + 1] === j || refs[4 * i + 2] === j || refs[4 * i + 3] === j) out.push(i);
    }
  }
  return out.sort((a, b) => a - b);
}
