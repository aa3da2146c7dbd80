// Trim paths: the part of a path between two fractions of its arc length, exactly. s is arc length
// from a curve's start, u the global parameter, t local to a segment (measure.js). A sub-path is
// cut from the exact Bezier form of the segments (bezier.js) at the parameters where the arc
// length reaches its ends (uAtLength: Newton on the Gauss-Kronrod length), so the piece's shape
// is the curve's own and its length is s1 - s0 to the measure's accuracy.
//
// The trim values (After Effects' and Lottie's Trim Paths): start and end are fractions 0..1 of
// the length, clamped; offset shifts both by a fraction that wraps (1 is a whole turn). As Lottie
// (lottie-web's TrimModifier) and After Effects: a = start + o, b = end + o with o = offset mod 1,
// swapped when a > b; what is drawn is [a, b] taken around the path, so it may wrap past the end
// back to the start (two pieces on an open path; one piece through the start on a closed one,
// as After Effects draws it). a = b draws nothing; b - a = 1 draws the whole path.
//
// A "path" here is a list of curves in order (a node's curves trimmed "as one path", Lottie's
// tm m 2, which After Effects calls Trim Multiple Shapes: Individually): its length is the sum of theirs, and each curve keeps its own pieces.
// Pure, no DOM; results are new curves (Bezier type, open) or the input curve itself when it is
// shown whole.
import { segmentBezier, bezierPart } from './bezier.js';
import { compile, locate } from './segments.js';
import { lengthTable, uAtLength } from './measure.js';

const clamp01 = (x) => (x > 0 ? (x < 1 ? x : 1) : 0);

/**
 * The visible intervals of a trim, as fractions of the length within [0, 1]: [] (nothing),
 * [[0, 1]] (everything), [[a, b]] or, when it wraps, [[a, 1], [0, b]] (drawn in that order).
 * Non-finite values count as the defaults (start 0, end 1, offset 0).
 */
export function trimIntervals(start = 0, end = 1, offset = 0) {
  const s = Number.isFinite(start) ? clamp01(start) : 0, e = Number.isFinite(end) ? clamp01(end) : 1;
  let o = Number.isFinite(offset) ? offset - Math.floor(offset) : 0;
  if (o >= 1) o = 0; // offset - floor(offset) rounds up to 1 for a tiny negative offset
  // The span before the offset is added (1.4 - 0.4 is not 1 in floating point).
  if (Math.abs(e - s) >= 1) return [[0, 1]];
  if (e === s) return [];
  let a = s + o, b = e + o;
  if (a > b) [a, b] = [b, a];
  if (a >= 1) return [[a - 1, b - 1]];
  if (b <= 1) return [[a, b]];
  return [[a, 1], [0, b - 1]];
}

/** The curve's length (cached by the core per curve object). */
export const curveLength = (curve) => {
  const { count } = compile(curve);
  return count ? lengthTable(curve)[count] : 0;
};

// [segment, t] where the arc length reaches s (clamped), on a curve of `count` segments.
function placeAt(curve, count, s) {
  return locate(count, uAtLength(curve, s));
}

// The Bezier control points of segment i over local [a, b]. A whole segment of a Bezier curve is
// its keys' own points, not copied (the pieces are drawn, never edited): a trim of a long curve
// then allocates little beyond its two cut segments.
function spanOf(curve, i, a, b) {
  if (a === 0 && b === 1 && curve.type === 'bezier') {
    const keys = curve.keys, k = keys[i], q = keys[i + 1 === keys.length ? 0 : i + 1];
    return [k.p, k.out, q.in, q.p];
  }
  return bezierPart(segmentBezier(curve, i), a, b);
}

/** Bezier segments [[p0, p1, p2, p3], ...] of a curve from arc length s0 to s1 (0 <= s0 <= s1 <= L). */
export function subSegments(curve, s0, s1) {
  const { count } = compile(curve);
  if (!count || !(s1 > s0)) return [];
  const [i0, t0] = placeAt(curve, count, s0), [i1, t1] = placeAt(curve, count, s1);
  const out = [];
  for (let i = i0; i <= i1; i++) {
    const a = i === i0 ? t0 : 0, b = i === i1 ? t1 : 1;
    if (b > a) out.push(spanOf(curve, i, a, b));
  }
  return out;
}

/** An open Bezier curve of `segs` (joined end to start) with the look and id of `like`. */
export function curveOfSegments(like, segs) {
  const n = segs.length, keys = new Array(n + 1);
  for (let j = 0; j <= n; j++) {
    const before = j > 0 ? segs[j - 1] : null, after = j < n ? segs[j] : null;
    const p = after ? after[0] : before[3];
    keys[j] = { p, in: before ? before[2] : p, out: after ? after[1] : p, continuity: 'C0' };
  }
  return { ...like, type: 'bezier', closed: false, keys };
}

/** The segments [i, a, b] (local t from a to b) covering arc length s0 to s1, in order. */
function spansOf(curve, count, s0, s1) {
  if (!(s1 > s0)) return [];
  const [i0, t0] = placeAt(curve, count, s0), [i1, t1] = placeAt(curve, count, s1);
  const out = [];
  for (let i = i0; i <= i1; i++) {
    const a = i === i0 ? t0 : 0, b = i === i1 ? t1 : 1;
    if (b > a) out.push([i, a, b]);
  }
  return out;
}

// An open Bezier curve along consecutive spans of `curve`. On a Bezier curve a key between two
// whole segments is the curve's own key object (its handles are those segments' own), so a trim
// of a long curve makes new keys only at its cut ends; other types go through their exact Bezier
// form segment by segment.
function pieceOf(curve, spans) {
  const K = curve.keys, n = K.length, bez = curve.type === 'bezier', m = spans.length;
  const parts = spans.map(([i, a, b]) => (bez && a === 0 && b === 1 ? null : bezierPart(segmentBezier(curve, i), a, b)));
  const keys = new Array(m + 1);
  for (let j = 0; j <= m; j++) {
    const before = j > 0 ? parts[j - 1] : undefined, after = j < m ? parts[j] : undefined;
    const idx = j < m ? spans[j][0] : (spans[m - 1][0] + 1) % n;
    const k = K[idx];
    // Whole segments on both sides (or the start or end of a whole one): the key as it is.
    if (before == null && after == null) { keys[j] = k; continue; }
    const p = before ? before[3] : after ? after[0] : k.p;
    keys[j] = {
      p,
      in: before ? before[2] : j > 0 ? k.in : p,
      out: after ? after[1] : j < m ? k.out : p,
      continuity: 'C0',
    };
  }
  return { ...curve, type: 'bezier', closed: false, keys };
}

/**
 * A curve's pieces for the intervals `within` (fractions of its own length, each [a, b] with
 * 0 <= a <= b <= 1, as trimIntervals gives): the curve itself when shown whole, else new open
 * Bezier curves. On a closed curve a wrapped pair [[a, 1], [0, b]] is one piece through the start.
 */
export function trimCurve(curve, within) {
  if (!within.length) return [];
  if (within.length === 1 && within[0][0] <= 0 && within[0][1] >= 1) return [curve];
  const L = curveLength(curve), { count } = compile(curve);
  if (!(L > 0)) return [];
  const spans = within.map(([a, b]) => spansOf(curve, count, a * L, b * L));
  if (curve.closed && within.length === 2 && within[0][1] >= 1 && within[1][0] <= 0) {
    const joined = [...spans[0], ...spans[1]];
    return joined.length ? [pieceOf(curve, joined)] : [];
  }
  return spans.filter((s) => s.length).map((s) => pieceOf(curve, s));
}

/**
 * The pieces of each curve of a path trimmed "individually" (each curve on its own: Lottie's m 1,
 * which After Effects calls Simultaneously) or "simultaneously" (the curves in order as one path:
 * Lottie's m 2, After Effects' Individually; doc/trim.js): an array, per curve, of its
 * pieces (possibly none; the curve itself where it is shown whole).
 */
export function trimPath(curves, trim = {}, mode = 'individually') {
  const local = trimWithin(curves, trim, mode);
  return curves.map((c, k) => trimCurve(c, local[k]));
}

/**
 * The visible intervals of each curve of a path, as fractions of that curve's own length (as
 * trimIntervals gives them): the same for every curve "individually"; "simultaneously", each
 * curve's share of the whole path's intervals.
 */
export function trimWithin(curves, { start = 0, end = 1, offset = 0 } = {}, mode = 'individually') {
  const within = trimIntervals(start, end, offset);
  if (mode !== 'simultaneously' || curves.length < 2) return curves.map(() => within);
  const lengths = curves.map(curveLength);
  const total = lengths.reduce((x, y) => x + y, 0);
  if (!(total > 0)) return curves.map(() => []);
  let before = 0;
  return curves.map((c, k) => {
    const lo = before / total, L = lengths[k];
    before += L;
    const hi = k === curves.length - 1 ? 1 : before / total;
    if (!(L > 0)) return [];
    // Each visible interval of the whole path, as fractions of this curve.
    const local = [];
    for (const [a, b] of within) {
      const x = Math.max(a, lo), y = Math.min(b, hi);
      if (y > x) local.push([(x - lo) / (hi - lo), (y - lo) / (hi - lo)].map(clamp01));
    }
    return local;
  });
}

/**
 * Trim values { start, end, offset } that show exactly `within` (trimIntervals' form) on one
 * path: a wrap [[a, 1], [0, b]] is start 0, end 1 - a + b, offset a.
 */
export function trimOfIntervals(within) {
  if (!within.length) return { start: 0, end: 0, offset: 0 };
  if (within.length === 1) return { start: within[0][0], end: within[0][1], offset: 0 };
  const [[a], [, b]] = within;
  return { start: 0, end: 1 - a + b, offset: a };
}
