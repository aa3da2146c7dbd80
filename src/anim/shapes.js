// Curves at a time: the shape tracks (docs/format.md, "Shape tracks"). A shape track is an
// ordinary track of a value v: key j holds shape S_j (a snapshot of the curve's keys) at value j.
// At a value v the curve's keys are the linear blend of two neighbouring shapes,
//   j = clamp(floor(v), 0, S - 2),  w = v - j,  keys = (1 - w) S_j + w S_j+1   (every coordinate),
// so easing the track eases the morph, and an eased value beyond an end (overshoot) carries the
// end pair's motion on, as Lottie's keyframes do. Positions, Bezier handle positions and Hermite
// rates blend alike: a Bezier handle vector (in - p) blends linearly with its key, so a C1 joint
// (in - p = p - out) in every shape is C1 at every blend; G1 stays G1 where the handle lengths'
// ratio is the same in both shapes (linear blending is what Lottie and SMIL do between keyframes,
// so the exports are exact). A key's continuity steps: it is the shape's at or before v (the
// nearest end's beyond the ends). One shape key is a constant shape.
// Pure, no DOM. Blends are cached per track and time (a few times each), so drawing the same
// time again (a paused stage, the editor's view of the playhead) gives the very same curve
// object, which the renderers' caches key on.
import { valueAt } from './tracks.js';
import { hasHandles } from '../splines/kinds.js';
import { createDerivedCache } from '../splines/derivedcache.js';

const EMPTY = Object.freeze([]);
const indexCache = new WeakMap(); // tracks array -> Map curve id -> shape track
const compiledCache = createDerivedCache(); // keys array -> packed shapes (bounded: splines/derivedcache.js)
const blendCache = createDerivedCache(); // keys array -> [{ time, base, result }] (most recent last)
const CACHED_TIMES = 12;

// Curve id -> its shape track (the first one: restore() allows only one), by tracks array.
function indexOf(doc) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  let m = indexCache.get(tracks);
  if (!m) {
    m = new Map();
    for (const t of tracks) if (t.channel === 'shape' && t.keys.length && !m.has(t.curve)) m.set(t.curve, t);
    indexCache.set(tracks, m);
  }
  return m;
}

/** The shape track of curve `curveId`, or null. */
export const shapeTrackOf = (doc, curveId) => indexOf(doc).get(curveId) ?? null;

/** Whether a document has any shape track. */
export const hasShapeTracks = (doc) => indexOf(doc).size > 0;

// Every shape's coordinates packed: per key p (and in, out where the type has handles).
function compiledShapes(track, type) {
  const keys = track.keys;
  let c = compiledCache.get(keys);
  if (c && c.type === type) return c;
  const S = keys.length, n = S ? keys[0].shape.length : 0, handles = hasHandles(type), stride = handles ? 6 : 2;
  const data = new Float64Array(S * n * stride);
  let o = 0;
  for (const k of keys) {
    for (const q of k.shape) {
      data[o++] = q.p[0]; data[o++] = q.p[1];
      if (handles) { data[o++] = q.in[0]; data[o++] = q.in[1]; data[o++] = q.out[0]; data[o++] = q.out[1]; }
    }
  }
  c = { type, S, n, handles, stride, data };
  compiledCache.set(keys, c, S * n);
  return c;
}

// (1 - w) a + w b, exact at w = 0 and w = 1, and a itself where both shapes agree.
const mix = (a, b, w, u) => (a === b ? a : u * a + w * b);

/**
 * The keys of a shape track's curve at the track's value v (see the header): a shape's own keys
 * where v is its index, else new keys. `type` is the curve's type.
 */
export function shapeKeysAtValue(track, type, v) {
  const keys = track.keys, S = keys.length;
  if (S === 1 || !(v === v)) return keys[0].shape;
  if (Number.isInteger(v) && v >= 0 && v < S) return keys[v].shape;
  const j = v <= 0 ? 0 : v >= S - 1 ? S - 2 : Math.floor(v), w = v - j, u = 1 - w;
  const c = compiledShapes(track, type), { n, stride, data, handles } = c;
  const A = j * n * stride, B = (j + 1) * n * stride;
  // The continuity of the shape at or before v (the nearest end's beyond the ends).
  const from = v >= S - 1 ? keys[S - 1].shape : v < 0 ? keys[0].shape : keys[j].shape;
  const out = new Array(n);
  for (let i = 0, a = A, b = B; i < n; i++, a += stride, b += stride) {
    const p = [mix(data[a], data[b], w, u), mix(data[a + 1], data[b + 1], w, u)];
    out[i] = handles
      ? { p, in: [mix(data[a + 2], data[b + 2], w, u), mix(data[a + 3], data[b + 3], w, u)], out: [mix(data[a + 4], data[b + 4], w, u), mix(data[a + 5], data[b + 5], w, u)], continuity: from[i].continuity }
      : { p, continuity: from[i].continuity };
  }
  return out;
}

/** The keys of a shape track's curve at `time` (seconds; extrapolation applied). */
export const shapeKeysAt = (track, type, time) => shapeKeysAtValue(track, type, valueAt(track, time));

/**
 * Curve `curve` of `doc` at `time`: the curve itself when it has no shape track (or time is not
 * a number), else the same curve with its keys at that time. The same object comes back for the
 * same track keys and time, also when `curve` is a result of this function (the editor's view of
 * the document at the playhead holds such curves).
 */
export function curveAt(doc, curve, time) {
  if (typeof time !== 'number' || !(time === time)) return curve;
  const track = shapeTrackOf(doc, curve.id);
  if (!track || curve.keys.length !== track.keys[0].shape.length) return curve;
  let memo = blendCache.get(track.keys);
  if (!memo) blendCache.set(track.keys, memo = [], track.keys.length * (track.keys[0]?.shape.length ?? 0));
  for (let i = memo.length - 1; i >= 0; i--) {
    const e = memo[i];
    if (e.time === time && (e.base === curve || e.result === curve)) return e.result;
  }
  const keys = shapeKeysAt(track, curve.type, time);
  const result = keys === curve.keys ? curve : { ...curve, keys };
  memo.push({ time, base: curve, result });
  if (memo.length > CACHED_TIMES) memo.shift();
  return result;
}
