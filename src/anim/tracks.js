// The value of one track at a time in seconds. Keys { time, value, ... } sorted by time; segment i
// runs over [time_i, time_i+1] with duration dt and local t = (time - time_i) / dt in [0, 1].
// Time is never a spline coordinate, except for Bezier tracks, whose handles are points in
// (time, value):
//   hermite      G = (v_i, v_i+1, out_i dt, in_i+1 dt): in and out are slopes in value per
//                second (Unity AnimationCurve tangents), so dv/dtime at a key is its slope.
//   bezier       control points (key_i, out_i, in_i+1, key_i+1) in absolute (time, value); the
//                curve x(t) = time is solved for t (monotone once the handles stay within the
//                segment's time span; see bezierParameter), and y(t) is the value.
//   catmull-rom  G = (v_i-1, v_i, v_i+1, v_i+2), the notes' basis on the key values. At the first
//                or last key, and at a "C0" key, the missing neighbour is the key itself (the rule
//                of curves, src/splines/segments.js, which this reuses).
//   bspline      one uniform B-spline window per segment, G = (B_i-1, v_i, v_i+1, B_i+2), the
//                window whose middle points are the segment's own two keys, so consecutive
//                segments share three control values and the track is C2 across smooth keys (in
//                t; in time too when keys are evenly spaced). Beyond an end or a "C0" key j the
//                neighbour is its reflection, B = 2 v_j - v_other: then the window starts (or
//                ends) exactly at v_j with zero second derivative, like a natural spline end, so
//                the track starts at the first key's value, ends at the last one's, and passes
//                through every C0 key. (Curves triple such keys instead; that puts two or three
//                windows in one time span, and dv/dtime would jump next to every end or corner.)
//                A smooth interior key is approached, not reached: (v_i-1 + 4 v_i + v_i+1) / 6.
//                A segment between two such keys (two keys alone, say) is linear.
//   linear       (1 - t) v_i + t v_i+1;   step: v_i, held until time_i+1.
// One key is a constant. Outside [time_first, time_last] the time is mapped back by
// `extrapolate`: hold (the end value), loop (periodic), pingpong (reflected back and forth).
// Each key list compiles once (by identity: documents are immutable) into packed polynomial
// coefficients, highest power first; the segment is found by binary search.
import { BASES, coefficients, structure } from '../splines/index.js';
import { TRACK_KINDS } from '../splines/kinds.js';

const STEP = 0, LINEAR = 1, CUBIC = 2, BEZIER = 3;
// The evaluator of each track kind: by degree, and Bezier apart (its handles are points in time).
const KIND = new Map(TRACK_KINDS.map((k) => [k.type, k.degree === 0 ? STEP : k.degree === 1 ? LINEAR : k.handles === 'points' ? BEZIER : CUBIC]));

// keys array -> compiled form (for one track type; a type change recompiles).
const cache = new WeakMap();

const isCorner = (keys, j) => j === 0 || j === keys.length - 1 || keys[j].continuity === 'C0';

// Packed per segment: cubic a b c d (4 numbers); bezier normalised x(t) a b c then y a b c d
// (7 numbers). `ends[i]` is the value at t = 1, exact wherever the track passes through the key.
function compileKeys(keys, type) {
  const kind = KIND.get(type);
  if (kind === undefined) throw new Error(`unknown track type "${type}"`);
  const n = keys.length, m = Math.max(0, n - 1);
  const times = new Float64Array(n), values = new Float64Array(n);
  for (let j = 0; j < n; j++) { times[j] = keys[j].time; values[j] = keys[j].value; }
  const width = kind === BEZIER ? 7 : 4;
  const coef = new Float64Array(width * m), ends = new Float64Array(m);
  let refs = null;
  if (type === 'catmull-rom' && m > 0) {
    const pseudo = { type, closed: false, keys: keys.map((k) => ({ p: [k.time, k.value], continuity: k.continuity })) };
    refs = structure(pseudo).refs;
  }
  for (let i = 0; i < m; i++) {
    const v0 = values[i], v1 = values[i + 1], dt = times[i + 1] - times[i];
    let c = null;
    ends[i] = v1;
    if (type === 'hermite') {
      c = coefficients(BASES.hermite, [v0, v1, (keys[i].out ?? 0) * dt, (keys[i + 1].in ?? 0) * dt]);
    } else if (type === 'catmull-rom') {
      c = coefficients(BASES.catmullRom, [values[refs[4 * i]], v0, v1, values[refs[4 * i + 3]]]);
    } else if (type === 'bspline') {
      const b0 = isCorner(keys, i) ? 2 * v0 - v1 : values[i - 1];
      const b3 = isCorner(keys, i + 1) ? 2 * v1 - v0 : values[i + 2];
      c = coefficients(BASES.bspline, [b0, v0, v1, b3]);
      // The start and end are exact at corners (where the sums would leave an ulp of noise).
      if (isCorner(keys, i)) c[3] = v0;
      ends[i] = isCorner(keys, i + 1) ? v1 : c[0] + c[1] + c[2] + c[3];
    } else if (type === 'bezier') {
      const [x1, y1] = handle(keys[i].out, times[i], v0, dt);
      const [x2, y2] = handle(keys[i + 1].in, times[i + 1], v1, -dt);
      const cx = coefficients(BASES.bezier, [0, x1, x2, 1]), cy = coefficients(BASES.bezier, [v0, y1, y2, v1]);
      coef.set([cx[0], cx[1], cx[2], cy[0], cy[1], cy[2], cy[3]], 7 * i);
    }
    if (c) coef.set(c, 4 * i);
  }
  return { type, kind, times, values, coef, ends };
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
  const keys = track.keys;
  let c = cache.get(keys);
  if (!c || c.type !== track.type) { c = compileKeys(keys, track.type); cache.set(keys, c); }
  return c;
}

/** `time` mapped into [first, last] by an extrapolation mode. */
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

/** The track's value at `time` (seconds), extrapolation applied. NaN for a track without keys. */
export function valueAt(track, time) {
  const keys = track.keys, n = keys.length;
  if (n < 2) return n === 1 ? keys[0].value : NaN;
  return evaluateAt(compiled(track), time, track.extrapolate);
}
