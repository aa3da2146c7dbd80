// Shape keys as pure commands doc -> doc (docs/format.md, "Shape tracks"). A curve's shape track
// holds snapshots of its keys; key j has value j, so that the track is an ordinary track whose
// value runs from j to j + 1 between shapes j and j + 1 (src/anim/shapes.js blends them). Every
// shape key of a curve has the curve's key count and type: the structural edits of commands.js
// (insert, delete, reverse, convert, close) go through mapShapes, which makes the same edit in
// every shape key. The document layer does not evaluate tracks: a caller that keys the shape a
// curve has at some time passes those keys (the editor takes them from src/anim/shapes.js).
// Inputs are never mutated; unchanged tracks and keys are shared.
import { LIMITS } from '../limits.js';
import { hasHandles } from '../splines/kinds.js';
import { clampHandles } from './handles.js'; // the one rule of a Bezier track's handles

export const SHAPE_CHANNEL = 'shape';
/** Keys closer in time than this are at the same time (as in tracks.js). */
const SAME_TIME = 1e-9;

/** The shape track of curve `curveId` in `doc`, or null. */
export const shapeTrackFor = (doc, curveId) => doc.animation?.tracks.find((t) => t.channel === SHAPE_CHANNEL && t.curve === curveId) ?? null;

const withTracks = (doc, tracks) => ({ ...doc, animation: { ...doc.animation, tracks } });
const putTrack = (doc, track, next) => withTracks(doc, next
  ? doc.animation.tracks.map((t) => (t === track ? next : t))
  : doc.animation.tracks.filter((t) => t !== track));

function newTrackId(doc) {
  const used = new Set(doc.animation.tracks.map((t) => t.id));
  let k = 1;
  while (used.has(`t${k}`)) k++;
  return `t${k}`;
}

/** A copy of `keys` as keys of a curve of `type` (p, handles where the type has them, continuity). */
function copyKeys(keys, type) {
  const handles = hasHandles(type);
  return keys.map((k) => (handles
    ? { p: [k.p[0], k.p[1]], in: [k.in[0], k.in[1]], out: [k.out[0], k.out[1]], continuity: k.continuity }
    : { p: [k.p[0], k.p[1]], continuity: k.continuity }));
}

/** Throws RangeError unless `keys` could be a shape of `curve` (its count; handles where its type has them). */
function checkShape(curve, keys) {
  if (!Array.isArray(keys) || keys.length !== curve.keys.length) {
    throw new RangeError(`a shape of "${curve.name}" has its ${curve.keys.length} keys (got ${Array.isArray(keys) ? keys.length : 'none'})`);
  }
  const handles = hasHandles(curve.type);
  for (const k of keys) {
    const ok = (v) => Array.isArray(v) && v.length === 2 && Number.isFinite(v[0]) && Number.isFinite(v[1]);
    if (!ok(k?.p) || (handles && (!ok(k.in) || !ok(k.out)))) throw new RangeError(`a shape of "${curve.name}" is keys of a ${curve.type} curve`);
  }
}

function roomFor(shapes, n, name) {
  if (shapes * n > LIMITS.maxKeys) {
    throw new RangeError(`this would make ${shapes} shape keys of ${n} keys each in "${String(name).slice(0, 40)}"; a shape track holds at most ${LIMITS.maxKeys.toLocaleString('en')} keys in all its shapes`);
  }
}

/**
 * The track with every key's value made its index (0, 1, 2, ...): Bezier handles move with their
 * keys, then every handle is brought within its segment's time span (shortened along itself).
 * The track itself when nothing changes.
 */
export function renumberShapeKeys(track) {
  let changed = false;
  const keys = track.keys.map((k, j) => {
    if (k.value === j) return k;
    changed = true;
    const dv = j - k.value;
    return track.type === 'bezier' ? { ...k, value: j, in: [k.in[0], k.in[1] + dv], out: [k.out[0], k.out[1] + dv] } : { ...k, value: j };
  });
  const clamped = track.type === 'bezier' ? clampHandles(keys) : keys;
  return changed || clamped !== keys ? { ...track, keys: clamped } : track;
}

/**
 * Key the shape of curve `curveId` at `time`: `keys` (the curve's keys as they should be there,
 * as many as the curve has) become the shape key at that time, replacing one within 1e-9 s, else
 * inserted in time order (later keys renumbered). A curve without a shape track gets one, of
 * track `type` (default "bezier": flat handles, so each morph eases in and out).
 */
export function setShapeKey(doc, curveId, time, keys, { type = 'bezier' } = {}) {
  const curve = doc.curves.find((c) => c.id === curveId);
  if (!curve) throw new RangeError(`unknown curve ${JSON.stringify(curveId)}`);
  if (!Number.isFinite(time) || Math.abs(time) > LIMITS.maxDuration) throw new RangeError(`time: expected seconds from -${LIMITS.maxDuration} to ${LIMITS.maxDuration}`);
  checkShape(curve, keys);
  const shape = copyKeys(keys, curve.type), t0 = time + 0;
  const track = shapeTrackFor(doc, curveId);
  if (!track) {
    if (doc.animation.tracks.length + 1 > LIMITS.maxTracks) throw new RangeError(`this would make ${doc.animation.tracks.length + 1} tracks; an animation holds at most ${LIMITS.maxTracks.toLocaleString('en')}`);
    const key = plainKey(type, t0, 0, shape);
    if (type === 'bezier') { key.in = [t0, 0]; key.out = [t0, 0]; }
    return withTracks(doc, [...doc.animation.tracks, { id: newTrackId(doc), curve: curveId, channel: SHAPE_CHANNEL, type, extrapolate: 'hold', keys: [key] }]);
  }
  const at = track.keys.findIndex((k) => Math.abs(k.time - t0) <= SAME_TIME);
  if (at >= 0) {
    const out = track.keys.slice();
    out[at] = { ...track.keys[at], shape };
    return putTrack(doc, track, { ...track, keys: out });
  }
  roomFor(track.keys.length + 1, curve.keys.length, curve.name);
  const i = track.keys.filter((k) => k.time < t0).length;
  const list = track.keys.slice();
  list.splice(i, 0, plainKey(track.type, t0, i, shape));
  // Later keys' values follow their place; a new Bezier key gets flat handles a third of the way
  // to its neighbours (ease in and out, as a new key of any channel), and a neighbour that had no
  // handle on that side yet (it was an end) gets one too.
  const renumbered = list.map((k, j) => (j > i ? bump(track.type, k, j) : k));
  if (track.type === 'bezier') flatHandles(renumbered, i);
  return putTrack(doc, track, { ...track, keys: track.type === 'bezier' ? clampHandles(renumbered) : renumbered });
}

/** A shape key of a track of `type` (Bezier handles left for flatHandles). */
function plainKey(type, time, value, shape) {
  if (type === 'bezier') return { time, value, in: null, out: null, continuity: 'C1', shape };
  if (type === 'hermite') return { time, value, in: 0, out: 0, continuity: 'C1', shape };
  if (type === 'catmull-rom') return { time, value, continuity: 'C1', shape };
  if (type === 'bspline') return { time, value, continuity: 'C2', shape };
  return { time, value, continuity: 'C0', shape };
}

const bump = (type, k, j) => (k.value === j ? k : type === 'bezier'
  ? { ...k, value: j, in: [k.in[0], k.in[1] + j - k.value], out: [k.out[0], k.out[1] + j - k.value] }
  : { ...k, value: j });

function flatHandles(keys, i) {
  const k = keys[i], prev = keys[i - 1], next = keys[i + 1];
  keys[i] = { ...k, in: prev ? [k.time - (k.time - prev.time) / 3, k.value] : [k.time, k.value], out: next ? [k.time + (next.time - k.time) / 3, k.value] : [k.time, k.value] };
  const still = (q, h) => h[0] === q.time && h[1] === q.value;
  if (prev && still(prev, prev.out)) keys[i - 1] = { ...prev, out: [prev.time + (k.time - prev.time) / 3, prev.value] };
  if (next && still(next, next.in)) keys[i + 1] = { ...next, in: [next.time - (next.time - k.time) / 3, next.value] };
}

/**
 * The same edit made in every shape key of curve `curveId`: `edit(curve)` returns
 * { curve, deviation? } for a curve (a shape key is passed as the curve with that shape's keys);
 * `expect` is the curve the edit made of the curve itself, whose key count, type and closedness
 * every shape must get. Returns { doc, deviation } (the largest deviation of any shape), or the
 * document unchanged when the curve has no shape track. Throws RangeError when a shape comes out
 * with another structure (the edit cannot be made alike in every shape).
 */
export function mapShapes(doc, curveId, expect, edit) {
  const track = shapeTrackFor(doc, curveId);
  if (!track || !expect) return { doc, deviation: 0 };
  const curve = doc.curves.find((c) => c.id === curveId);
  roomFor(track.keys.length, expect.keys.length, curve.name);
  let deviation = 0;
  const keys = track.keys.map((k, j) => {
    const r = edit({ ...curve, keys: k.shape });
    const c = r.curve;
    if (c.keys.length !== expect.keys.length || c.type !== expect.type || !!c.closed !== !!expect.closed) {
      throw new RangeError(`"${curve.name}" has shape keys, and this edit would give shape ${j + 1} another number of keys (${c.keys.length}, the curve ${expect.keys.length}); every shape key of a curve has as many keys as the curve`);
    }
    deviation = Math.max(deviation, r.deviation ?? 0);
    return { ...k, shape: c.keys };
  });
  return { doc: putTrack(doc, track, { ...track, keys }), deviation };
}

/** Curve `curveId` without its shape track: its keys become `keys` (the shape it has where the track is removed). */
export function removeShapeTrack(doc, curveId, keys) {
  const track = shapeTrackFor(doc, curveId);
  if (!track) return doc;
  const out = putTrack(doc, track, null);
  if (!keys) return out;
  const curve = doc.curves.find((c) => c.id === curveId);
  checkShape(curve, keys);
  return { ...out, curves: out.curves.map((c) => (c === curve ? { ...c, keys: copyKeys(keys, c.type) } : c)) };
}

/** The shape track of curve `fromId` copied onto curve `toId` (a duplicate), each shape mapped by fn(keys). */
export function copyShapeTrack(doc, fromId, toId, fn = (keys) => keys) {
  const track = shapeTrackFor(doc, fromId);
  if (!track || shapeTrackFor(doc, toId)) return doc;
  if (doc.animation.tracks.length + 1 > LIMITS.maxTracks) throw new RangeError(`this would make ${doc.animation.tracks.length + 1} tracks; an animation holds at most ${LIMITS.maxTracks.toLocaleString('en')}`);
  const copy = { ...track, id: newTrackId(doc), curve: toId, keys: track.keys.map((k) => ({ ...k, shape: fn(k.shape) })) };
  return withTracks(doc, [...doc.animation.tracks, copy]);
}
