// The value of one track at a time in seconds. Keys { time, value, ... } sorted by time; segment i
// runs over [time_i, time_i+1] with duration dt and local t = (time - time_i) / dt in [0, 1].
// Time is never a spline coordinate, except for Bezier tracks, whose handles are points in
// (time, value):
//   hermite      G = (v_i, v_i+1, out_i dt, in_i+1 dt): in and out are slopes in value per
//                second (Unity AnimationCurve tangents), so dv/dtime at a key is its slope.
//   bezier       control points (key_i, out_i, in_i+1, key_i+1) in absolute (time, value); the
//                curve x(t) = time is solved for t (monotone once the handles stay within the
//                segment's time span; see bezierParameter), and y(t) is the value.
//   catmull-rom  smooth in time: a cubic Hermite segment in t whose slope (value per second) at a
//                smooth key is the one slope both of its segments use, so the velocity is the
//                same on both sides (C1 in time). The slope is the direction of the Catmull-Rom
//                tangent of the keys as points (time, value) (parameterization.js): uniform (the
//                default) (v_i+1 - v_i-1) / (time_i+1 - time_i-1), the chord of the neighbours, as
//                the notes' tangent (P_i+1 - P_i-1)/2 is in the plane of the graph; centripetal
//                and chordal weight the two sides by their distances |P_i+1 - P_i|^alpha (in
//                seconds and the channel's unit). With evenly spaced keys the uniform track is
//                exactly the notes' catmullRom. At the first or last key, and at a "C0" key,
//                the missing neighbour is the key itself, in the segment's own t: dv/dt there is
//                (v_other - v_j) / 2, as in the notes and as before.
//   bspline      a non-uniform cubic B-spline with the key times as knots and the key values as
//                control values: C2 in time at smooth keys (Farin's Bezier points of each
//                segment from the knot intervals). Each run between corners (the ends and "C0"
//                keys) is its own spline, extended past its ends by reflection, knots mirrored
//                (time_s - k = 2 time_s - time_s+k) and the ghost control value 2 v_s - v_s+1:
//                then it starts (ends) exactly at v_s with zero second derivative, like a natural
//                spline end, so the track starts at the first key's value, ends at the last one's
//                and passes through every C0 key. A smooth interior key is approached, not
//                reached. With evenly spaced keys these are today's uniform windows
//                (B_i-1, v_i, v_i+1, B_i+2) exactly; a run of two keys is a straight line.
//   timing: "uniform" (catmull-rom and bspline): the knots are the key indices instead of their
//                times, and each segment is stretched over its own time span: version 2's
//                motion, which hitches at smooth keys wherever the keys are unevenly spaced.
//   linear       (1 - t) v_i + t v_i+1;   step: v_i, held until time_i+1.
// One key is a constant. Outside [time_first, time_last] the time is mapped back by
// `extrapolate`: hold (the end value), loop (periodic), pingpong (reflected back and forth).
// Each key list compiles once (by identity: documents are immutable) into packed polynomial
// coefficients in each segment's local t, highest power first (so every segment is a cubic in
// time, which timeline-segments.js turns into exact Bezier pieces); the segment is found by
// binary search.
import { BASES, coefficients } from '../splines/bases.js';
import { TRACK_KINDS } from '../splines/kinds.js';
import { alphaOf, interval, tangents } from '../splines/parameterization.js';
import { createDerivedCache } from '../splines/derivedcache.js';

const STEP = 0, LINEAR = 1, CUBIC = 2, BEZIER = 3;
// The evaluator of each track kind: by degree, and Bezier apart (its handles are points in time).
const KIND = new Map(TRACK_KINDS.map((k) => [k.type, k.degree === 0 ? STEP : k.degree === 1 ? LINEAR : k.handles === 'points' ? BEZIER : CUBIC]));

// keys array -> compiled form (for one track type and its settings; a change recompiles). Bounded:
// the undo history keeps earlier keys arrays alive, and their compiled forms must not follow.
const cache = createDerivedCache();

const isCorner = (keys, j) => j === 0 || j === keys.length - 1 || keys[j].continuity === 'C0';

/** The settings of a track that shape it besides its keys: { timing, parameterization }. */
export function trackShape(track) {
  const timing = (track.type === 'catmull-rom' || track.type === 'bspline') && track.timing === 'uniform' ? 'uniform' : 'time';
  const alpha = track.type === 'catmull-rom' ? alphaOf(track.parameterization) : 0;
  return { timing, alpha, key: `${track.type}/${timing}/${alpha}` };
}

// Packed per segment: cubic a b c d (4 numbers); bezier normalised x(t) a b c then y a b c d
// (7 numbers). `ends[i]` is the value at t = 1, exact wherever the track passes through the key.
function compileKeys(keys, type, shape) {
  const kind = KIND.get(type);
  if (kind === undefined) throw new Error(`unknown track type "${type}"`);
  const n = keys.length, m = Math.max(0, n - 1);
  const times = new Float64Array(n), values = new Float64Array(n);
  for (let j = 0; j < n; j++) { times[j] = keys[j].time; values[j] = keys[j].value; }
  const width = kind === BEZIER ? 7 : 4;
  const coef = new Float64Array(width * m), ends = new Float64Array(m);
  // The spline's knots: the key times, or (timing "uniform") the key indices.
  const knots = shape.timing === 'uniform' ? Float64Array.from({ length: n }, (_, j) => j) : times;
  if (type === 'catmull-rom' && m > 0) catmullRomTrack(keys, knots, values, shape.alpha, coef, ends);
  else if (type === 'bspline' && m > 0) bsplineTrack(keys, knots, values, coef, ends);
  else {
    for (let i = 0; i < m; i++) {
      const v0 = values[i], v1 = values[i + 1], dt = times[i + 1] - times[i];
      ends[i] = v1;
      if (type === 'hermite') {
        coef.set(coefficients(BASES.hermite, [v0, v1, (keys[i].out ?? 0) * dt, (keys[i + 1].in ?? 0) * dt]), 4 * i);
      } else if (type === 'bezier') {
        const [x1, y1] = handle(keys[i].out, times[i], v0, dt);
        const [x2, y2] = handle(keys[i + 1].in, times[i + 1], v1, -dt);
        const cx = coefficients(BASES.bezier, [0, x1, x2, 1]), cy = coefficients(BASES.bezier, [v0, y1, y2, v1]);
        coef.set([cx[0], cx[1], cx[2], cy[0], cy[1], cy[2], cy[3]], 7 * i);
      }
    }
  }
  return { type, kind, shape: shape.key, times, values, coef, ends };
}

// Catmull-Rom: each smooth key's slope (value per knot unit), then Hermite segments in t.
function catmullRomTrack(keys, knots, values, alpha, coef, ends) {
  const n = keys.length, slope = new Float64Array(n);
  for (let j = 1; j < n - 1; j++) {
    if (keys[j].continuity === 'C0') continue;
    if (alpha === 0) { slope[j] = (values[j + 1] - values[j - 1]) / (knots[j + 1] - knots[j - 1]); continue; }
    const A = [knots[j - 1], values[j - 1]], B = [knots[j], values[j]], C = [knots[j + 1], values[j + 1]];
    const d0 = interval(A, B, alpha), d1 = interval(B, C, alpha);
    const [m1] = tangents(A, B, C, C, [d0, d1, d1]); // the tangent at B; its x is never 0 (knots increase)
    slope[j] = m1[1] / m1[0];
  }
  for (let i = 0; i < n - 1; i++) {
    const v0 = values[i], v1 = values[i + 1], h = knots[i + 1] - knots[i];
    // At an end or a corner the missing neighbour is the key itself: dv/dt = (v1 - v0) / 2.
    const r0 = isCorner(keys, i) ? (v1 - v0) / 2 : slope[i] * h;
    const r1 = isCorner(keys, i + 1) ? (v1 - v0) / 2 : slope[i + 1] * h;
    const chord = v1 - v0, o = 4 * i;
    coef[o] = r0 + r1 - 2 * chord; coef[o + 1] = 3 * chord - 2 * r0 - r1; coef[o + 2] = r0; coef[o + 3] = v0;
    ends[i] = v1;
  }
}

// B-spline: each run [s, e] between corners is a non-uniform cubic B-spline over knots u_j with
// control values d_j = v_j, reflected past its ends (see the header). Segment i's Bezier values
// (Farin, with D_k = u_k+1 - u_k):
//   b1 = ((D_i + D_i+1) d_i + D_i-1 d_i+1) / (D_i-1 + D_i + D_i+1),  b2 likewise towards d_i+1,
//   b0 = (D_i b2' + D_i-1 b1) / (D_i-1 + D_i), b2' the previous segment's b2 (b3 likewise).
function bsplineTrack(keys, knots, values, coef, ends) {
  const n = keys.length;
  let s = 0;
  for (let e = 1; e < n; e++) {
    if (!isCorner(keys, e)) continue;
    // Run [s, e]: intervals and control values with their reflections.
    const D = (k) => (k < s ? D(2 * s - 1 - k) : k > e - 1 ? D(2 * e - 1 - k) : knots[k + 1] - knots[k]);
    const d = (k) => (k < s ? 2 * values[s] - values[s + 1] : k > e ? 2 * values[e] - values[e - 1] : values[k]);
    const inner = (i) => { // [b1, b2] of segment i
      const p = D(i - 1), c = D(i), q = D(i + 1), sum = p + c + q;
      return [((c + q) * d(i) + p * d(i + 1)) / sum, (q * d(i) + (p + c) * d(i + 1)) / sum];
    };
    let prev = inner(s - 1);
    for (let i = s; i < e; i++) {
      const [b1, b2] = inner(i), next = inner(i + 1);
      const b0 = i === s ? values[s] : (D(i) * prev[1] + D(i - 1) * b1) / (D(i - 1) + D(i));
      const b3 = i + 1 === e ? values[e] : (D(i + 1) * b2 + D(i) * next[0]) / (D(i) + D(i + 1));
      const o = 4 * i;
      coef[o] = -b0 + 3 * (b1 - b2) + b3; coef[o + 1] = 3 * (b0 - 2 * b1 + b2); coef[o + 2] = 3 * (b1 - b0); coef[o + 3] = b0;
      ends[i] = b3;
      prev = [b1, b2];
    }
    s = e;
  }
}

// A Bezier handle as [time, value] with its time normalised to the segment (0 at key i, 1 at key
// i+1). restore() keeps handles within their spans; should one reach past it anyway, it is
// shortened along itself to the span's edge (keeping its slope), and one pointing backwards in
// time is made vertical, so that x(t) stays monotone.
function handle(h, time, value, span) {
  if (!Array.isArray(h) || !(span !== 0)) return [span > 0 ? 0 : 1, value];
  let dx = h[0] - time, dy = h[1] - value;
  const reach = dx / span; // in [0, 1] when the handle lies within the span
  if (reach > 1) { dx /= reach; dy /= reach; } else if (!(reach >= 0)) dx = 0;
  const x = dx / Math.abs(span);
  return [span > 0 ? x : 1 + x, value + dy];
}

/** The compiled form of a track's keys (cached by the identity of its keys array). */
export function compiled(track) {
  const keys = track.keys, shape = trackShape(track);
  let c = cache.get(keys);
  if (!c || c.type !== track.type || c.shape !== shape.key) { c = compileKeys(keys, track.type, shape); cache.set(keys, c, keys.length); }
  return c;
}

/**
 * `time` mapped into [first, last] by an extrapolation mode.
 * @param {number} time
 * @param {number} first
 * @param {number} last
 * @param {string} [mode] 'hold' (default), 'loop' or 'pingpong' (doc/scene.js EXTRAPOLATIONS)
 * @returns {number}
 */
export function extrapolateTime(time, first, last, mode = 'hold') {
  if (time >= first && time <= last) return time;
  const period = last - first;
  if (!(period > 0)) return first;
  if (mode === 'loop') {
    const r = (time - first) % period;
    return first + (r < 0 ? r + period : r);
  }
  if (mode === 'pingpong') {
    let r = (time - first) % (2 * period);
    if (r < 0) r += 2 * period;
    return first + (r > period ? 2 * period - r : r);
  }
  return time < first ? first : last;
}

/**
 * The parameter t in [0, 1] at which a cubic x(t) = ((a t + b) t + c) t, non-decreasing with
 * x(0) = 0 and x(1) = 1, equals x. Newton steps, safeguarded by a bracket that every step keeps;
 * a step that leaves the bracket or fails to halve the residual is a bisection instead, so the
 * flat spots of x(t) (where x' = 0) cannot stall it.
 */
function solveUnit(a, b, c, x) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  let lo = 0, hi = 1, t = x, last = Infinity;
  for (let iter = 0; iter < 200; iter++) {
    const f = ((a * t + b) * t + c) * t - x, r = Math.abs(f);
    if (r <= 2e-16) return t; // an ulp of x near 1: as close as x(t) can be evaluated
    if (f < 0) lo = t; else hi = t;
    const d = (3 * a * t + 2 * b) * t + c;
    let next = d > 0 ? t - f / d : NaN;
    if (!(next > lo && next < hi) || r > 0.5 * last) next = 0.5 * (lo + hi);
    last = r;
    if (Math.abs(next - t) <= 1e-17 || hi - lo <= 2e-16) return next;
    t = next;
  }
  return t;
}

/**
 * The parameter t of a Bezier's time coordinate with control times x0 <= x1, x2 <= x3 at which
 * x(t) = time (x0 and x3 are the keys' times, x1 and x2 the handles' times).
 */
export function bezierParameter(x0, x1, x2, x3, time) {
  const span = x3 - x0;
  if (!(span > 0)) return time > x0 ? 1 : 0;
  const c = coefficients(BASES.bezier, [0, (x1 - x0) / span, (x2 - x0) / span, 1]);
  return solveUnit(c[0], c[1], c[2], (time - x0) / span);
}

// Value of a compiled track at a time within [times[0], times[n - 1]].
function evaluate(c, time) {
  const times = c.times, n = times.length;
  if (c.kind === STEP && time >= times[n - 1]) return c.values[n - 1];
  let lo = 0, hi = n - 1; // times[lo] <= time < times[hi], or the last segment
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= time) lo = mid; else hi = mid;
  }
  const i = lo, dt = times[i + 1] - times[i];
  let t = dt > 0 ? (time - times[i]) / dt : 1;
  if (!(t > 0)) t = 0; else if (t > 1) t = 1;
  switch (c.kind) {
    case STEP: return c.values[i];
    case LINEAR: return (1 - t) * c.values[i] + t * c.values[i + 1];
    case CUBIC: {
      if (t === 1) return c.ends[i];
      const k = c.coef, o = 4 * i;
      return ((k[o] * t + k[o + 1]) * t + k[o + 2]) * t + k[o + 3];
    }
    default: {
      if (t === 1) return c.ends[i];
      const k = c.coef, o = 7 * i;
      const s = solveUnit(k[o], k[o + 1], k[o + 2], t);
      return s === 1 ? c.ends[i] : ((k[o + 3] * s + k[o + 4]) * s + k[o + 5]) * s + k[o + 6];
    }
  }
}

/**
 * The value of a compiled track (see `compiled`) at `time` with extrapolation `mode`: the hot
 * path for callers that keep the compiled form (poseAt binds it to each node once per document).
 */
export function evaluateAt(c, time, mode) {
  const times = c.times, n = times.length;
  if (n < 2) return n === 1 ? c.values[0] : NaN;
  return evaluate(c, extrapolateTime(time, times[0], times[n - 1], mode));
}

/**
 * The track's value at `time` (seconds), extrapolation applied. NaN for a track without keys.
 * @param {import('../doc/types.js').Track} track
 * @param {number} time
 * @returns {number}
 */
export function valueAt(track, time) {
  const keys = track.keys, n = keys.length;
  if (n < 2) return n === 1 ? keys[0].value : NaN;
  return evaluateAt(compiled(track), time, track.extrapolate);
}
