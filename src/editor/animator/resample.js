// Rewriting a channel's track as a function of other tracks, exactly where the track types allow.
// Every track type evaluates linearly in its key values, Bezier handle values and Hermite slopes
// once its times (and Bezier handle times, continuity, timing) are fixed (src/anim/tracks.js),
// except a Catmull-Rom track with a centripetal or chordal parameterization, whose slopes weigh
// distances in (time, value) (linearInValues says which), so, for the linear ones:
//   mapTrack        v -> a v + b on every key (handles and slopes follow);
//   combineTracks   sum of w_i track_i + b key by key, for tracks of one structure: exact;
//   resampleTrack   any function f(time) written as Hermite (or Bezier) keys at given times. On
//                   each span the cubic through f at 0, 1/3, 2/3 and 1 of it is fitted; where f is
//                   cubic between the times (every hermite, catmull-rom, bspline and linear track
//                   is, on the union of its keys' times) that reproduces f to rounding, elsewhere
//                   the span is halved until f is within `tol` (keys are added).
// Pure: tracks in, new tracks out.
import { valueAt } from '../../anim/index.js';
import { LIMITS } from '../../limits.js';

const HAS_HANDLES = new Set(['bezier']);
const HAS_SLOPES = new Set(['hermite']);

/** Whether a track's values can be scaled and summed key by key (all but a non-uniform Catmull-Rom). */
export const linearInValues = (t) => !(t.type === 'catmull-rom' && (t.parameterization ?? 'uniform') !== 'uniform');

/**
 * Whether two tracks, each linear in its values, evaluate by the same structure (type, times,
 * continuity, Bezier handle times, extrapolation, timing): then combineTracks is exact.
 */
export function sameStructure(a, b) {
  if (!linearInValues(a) || !linearInValues(b)) return false;
  if (a.type !== b.type || a.keys.length !== b.keys.length || (a.extrapolate ?? 'hold') !== (b.extrapolate ?? 'hold')) return false;
  if ((a.timing ?? 'time') !== (b.timing ?? 'time')) return false;
  for (let i = 0; i < a.keys.length; i++) {
    const p = a.keys[i], q = b.keys[i];
    if (p.time !== q.time || p.continuity !== q.continuity) return false;
    if (HAS_HANDLES.has(a.type) && (p.in[0] !== q.in[0] || p.out[0] !== q.out[0])) return false;
  }
  return true;
}

/**
 * Key by key, sum of w_i * parts[i].track + beta over tracks of one structure (sameStructure):
 * a new track shaped as the first (its id, node, channel and extrapolation unless `as` says).
 */
export function combineTracks(parts, beta = 0, as = {}) {
  const first = parts[0].track;
  const keys = first.keys.map((k, i) => {
    let value = beta, hin = beta, hout = beta, sin = 0, sout = 0;
    for (const { track, w } of parts) {
      const q = track.keys[i];
      value += w * q.value;
      if (HAS_HANDLES.has(first.type)) { hin += w * q.in[1]; hout += w * q.out[1]; }
      if (HAS_SLOPES.has(first.type)) { sin += w * (q.in ?? 0); sout += w * (q.out ?? 0); }
    }
    const out = { ...k, value: value + 0 };
    if (HAS_HANDLES.has(first.type)) { out.in = [k.in[0], hin + 0]; out.out = [k.out[0], hout + 0]; }
    if (HAS_SLOPES.has(first.type)) { out.in = sin + 0; out.out = sout + 0; }
    return out;
  });
  return { ...first, ...as, keys };
}

/** The track with every value v made a v + b (handles and slopes follow): exact where linearInValues. */
export const mapTrack = (track, a, b = 0, as = {}) => combineTracks([{ track, w: a }], b, as);

/**
 * The key times a function of `tracks` changes its piece at: every key time, with the keys of a
 * looping or ping-ponging track unrolled over [0, duration] (its pieces repeat there).
 */
export function pieceTimes(tracks, duration = 0) {
  const out = new Set();
  for (const t of tracks) {
    const times = t.keys.map((k) => k.time);
    for (const x of times) out.add(x);
    const mode = t.extrapolate ?? 'hold', first = times[0], last = times[times.length - 1], period = last - first;
    if (mode === 'hold' || !(period > 0)) continue;
    // Unroll the cycles that meet [0, duration]; a ping-pong cycle mirrors the key times.
    const lo = Math.min(0, first), hi = Math.max(duration, last);
    const k0 = Math.floor((lo - first) / period) - 1, k1 = Math.ceil((hi - first) / period) + 1;
    for (let k = k0; k <= k1 && out.size < LIMITS.maxKeys; k++) {
      for (const x of times) {
        const local = mode === 'pingpong' && k % 2 !== 0 ? first + last - x : x;
        const at = local + k * period;
        if (at >= lo && at <= hi) out.add(at + 0);
      }
    }
  }
  return [...out].sort((a, b) => a - b);
}

// The cubic through f at u = 0, 1/3, 2/3, 1 of [a, b]: its slopes at a and b (Lagrange).
function fitSpan(f, a, b, fa, fb) {
  const h = (b - a) / 3, f1 = f(a + h), f2 = f(a + 2 * h);
  return { m0: (-11 * fa + 18 * f1 - 9 * f2 + 2 * fb) / (6 * h), m1: (-2 * fa + 9 * f1 - 18 * f2 + 11 * fb) / (6 * h) };
}

// The Hermite cubic of (fa, fb, m0, m1) on [a, b] at time x.
function hermiteAt(a, b, fa, fb, m0, m1, x) {
  const d = b - a, s = (x - a) / d, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * fa + (s3 - 2 * s2 + s) * d * m0 + (-2 * s3 + 3 * s2) * fb + (s3 - s2) * d * m1;
}

/**
 * f(time) written as keys at `times` (sorted) and as many more as it takes to stay within `tol`
 * (every span is checked at 1/6, 1/2 and 5/6 of it, and halved up to `depth` times): a track of
 * `type` "hermite" or "bezier" (handles at a third of each span: the same cubic), extrapolation
 * hold. Returns { track, added: keys beyond `times`, worst: the largest error seen }.
 */
export function resampleTrack(f, times, { type = 'hermite', tol = 1e-6, depth = 8, as = {} } = {}) {
  const pts = []; // [{ time, value, in, out }]
  let worst = 0;
  const span = (a, b, fa, fb, level) => {
    const { m0, m1 } = fitSpan(f, a, b, fa, fb);
    let err = 0;
    for (const u of [1 / 6, 1 / 2, 5 / 6]) {
      const x = a + (b - a) * u;
      err = Math.max(err, Math.abs(f(x) - hermiteAt(a, b, fa, fb, m0, m1, x)));
    }
    if (err > tol && level < depth && pts.length < LIMITS.maxKeys / 2) {
      const mid = (a + b) / 2, fm = f(mid);
      span(a, mid, fa, fm, level + 1);
      span(mid, b, fm, fb, level + 1);
      return;
    }
    worst = Math.max(worst, err);
    pts[pts.length - 1].out = m0;
    pts.push({ time: b, value: fb, in: m1, out: 0 });
  };
  if (!times.length) throw new RangeError('resampleTrack needs at least one time');
  pts.push({ time: times[0], value: f(times[0]), in: 0, out: 0 });
  for (let i = 1; i < times.length; i++) span(times[i - 1], times[i], pts[pts.length - 1].value, f(times[i]), 0);
  const smooth = (p) => (Math.abs(p.in - p.out) <= 1e-9 * Math.max(1, Math.abs(p.in), Math.abs(p.out)) ? 'C1' : 'C0');
  const keys = pts.map((p, i) => {
    if (type !== 'bezier') return { time: p.time, value: p.value + 0, in: p.in + 0, out: p.out + 0, continuity: smooth(p) };
    const hp = i > 0 ? (p.time - pts[i - 1].time) / 3 : 0, hn = i < pts.length - 1 ? (pts[i + 1].time - p.time) / 3 : 0;
    return { time: p.time, value: p.value + 0, in: [p.time - hp, p.value - p.in * hp + 0], out: [p.time + hn, p.value + p.out * hn + 0], continuity: smooth(p) };
  });
  return { track: { ...as, type, extrapolate: 'hold', keys }, added: Math.max(0, keys.length - times.length), worst };
}

/** The value of a channel source: a track (extrapolation applied) or a constant. */
export const sourceValue = (src, time) => (src.track ? valueAt(src.track, time) : src.value);
