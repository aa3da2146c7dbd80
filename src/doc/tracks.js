// Animation tracks and keys as pure commands doc -> doc (docs/format.md, "Animation"). Unchanged
// tracks, keys, nodes and curves are shared with the input, which is never mutated; every output
// is a valid document. Keys are named by reference { trackId, index }. Wrong arguments throw
// RangeError with a message for the user.
// Bezier handles are absolute [time, value]. When a command has to bring a handle back into its
// segment (a neighbour came closer in time), it shortens the handle towards its key along its own
// direction: the slope, value per second, is kept.
import { LIMITS } from './restore.js';
import { CHANNELS, TRACK_TYPES, TRACK_CONTINUITY, DEFAULT_TRACK_CONTINUITY, DEFAULT_TRACK_TYPE, EXTRAPOLATIONS } from './scene.js';
import { TIMINGS, TIMED_TYPES, PARAMETERIZED_TYPES, PARAMETERIZATIONS } from './scene.js';
import { nodeById, number } from './nodes.js';
import { keysOver, tracksOver } from './document.js';
import { renumberShapeKeys, setShapeKey, SHAPE_CHANNEL } from './shapekeys.js';
import { clampHandles } from './handles.js';
import { isColourChannel } from './paintchannels.js';
import { setColourKey } from './paintkeys.js';

export { setSceneProps } from './nodes.js';

/** Keys closer in time than this are at the same time: setKey and paste replace the key there. */
export const SAME_TIME = 1e-9;

export const trackById = (doc, id) => doc.animation.tracks.find((t) => t.id === id) ?? null;
export const trackOf = (doc, nodeId, channel) => doc.animation.tracks.find((t) => t.node === nodeId && t.channel === channel) ?? null;

/** The first of t1, t2, ... that no track of `doc` uses. */
export function newTrackId(doc) {
  const used = new Set(doc.animation.tracks.map((t) => t.id));
  let k = 1;
  while (used.has(`t${k}`)) k++;
  return `t${k}`;
}

const withTracks = (doc, tracks) => ({ ...doc, animation: { ...doc.animation, tracks } });

/** Replaces track `id` by `next` (null removes it); `doc` itself when there is no such track. */
function putTrack(doc, id, next) {
  // A shape track's values are its keys' places (0, 1, 2, ...), also after keys moved or went.
  // So are a colour track's (paintkeys.js).
  if (next && (next.channel === SHAPE_CHANNEL || isColourChannel(next.channel))) next = renumberShapeKeys(next);
  const tracks = doc.animation.tracks;
  const i = tracks.findIndex((t) => t.id === id);
  if (i < 0 || tracks[i] === next) return doc;
  const out = tracks.slice();
  if (next) out[i] = next; else out.splice(i, 1);
  return withTracks(doc, out);
}

function checkTime(t, what = 'time') {
  if (typeof t !== 'number' || !Number.isFinite(t) || Math.abs(t) > LIMITS.maxDuration) {
    throw new RangeError(`${what}: expected seconds from -${LIMITS.maxDuration} to ${LIMITS.maxDuration}, got ${String(t)}`);
  }
  return t === 0 ? 0 : t;
}

function checkChannel(channel) {
  if (channel === SHAPE_CHANNEL) throw new RangeError('a shape key holds a curve\'s keys: make it with setShapeKey (Key shape)');
  if (!CHANNELS.includes(channel)) throw new RangeError(`unknown channel ${JSON.stringify(channel)} (expected ${CHANNELS.join(', ')})`);
}

function requireNode(doc, nodeId) {
  if (!nodeById(doc, nodeId)) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
}

function roomForTrack(n) {
  const over = tracksOver(n);
  if (over) throw new RangeError(over);
}

/** A key of `type` at (time, value); bezier handles are left null, to be made flat by merge. */
function plainKey(type, time, value, continuity) {
  const c = continuity !== undefined && TRACK_CONTINUITY[type].includes(continuity) ? continuity : DEFAULT_TRACK_CONTINUITY[type];
  if (type === 'hermite') return { time, value, in: 0, out: 0, continuity: c };
  if (type === 'bezier') return { time, value, in: null, out: null, continuity: c };
  return { time, value, continuity: c };
}

/**
 * `keys` with `added` (sorted by time) merged in: an old key within SAME_TIME of an added key is
 * replaced by it. Bezier keys without handles get flat ones at a third of their spans, then every
 * handle is clamped into its span.
 */
function mergeKeys(type, keys, added, channel = '') {
  const out = [];
  let i = 0;
  for (const k of added) {
    while (i < keys.length && keys[i].time < k.time - SAME_TIME) out.push(keys[i++]);
    while (i < keys.length && keys[i].time <= k.time + SAME_TIME) i++;
    if (out.length && out[out.length - 1].time >= k.time) out.pop(); // two added keys at one time: the later wins
    out.push(k);
  }
  while (i < keys.length) out.push(keys[i++]);
  if (out.length > LIMITS.maxKeys) throw new RangeError(keysOver(out.length, channel, 'track'));
  return type === 'bezier' ? clampHandles(flatHandles(out)) : out;
}

/**
 * Sets the value of `channel` of node `nodeId` at `time`: the key at that time (within 1e-9) gets
 * the value (a bezier key's handles move with it, a hermite key keeps its slopes), else a key is
 * inserted in time order. A missing track is created, of `type` (default "bezier"); an existing
 * track keeps its type. A new bezier key gets flat handles at a third of its neighbouring spans
 * (ease in-out). A path track is made with addPathTrack, not here.
 */
export function setKey(doc, nodeId, channel, time, value, { type } = {}) {
  requireNode(doc, nodeId);
  checkChannel(channel);
  time = checkTime(time);
  // A colour key holds a colour (value: its place): paintkeys.js.
  if (isColourChannel(channel)) {
    return setColourKey(doc, nodeId, channel, time, value, { type }, {
      trackOf, newTrackId, put: putTrack, add: (d, t) => { roomForTrack(d.animation.tracks.length + 1); return withTracks(d, [...d.animation.tracks, t]); },
    });
  }
  value = number(value, 'value');
  // A trim's start and end are fractions of the length (doc/readtrim.js); its offset wraps.
  if ((channel === 'trim.start' || channel === 'trim.end') && !(value >= 0 && value <= 1)) {
    throw new RangeError(`${channel}: expected a fraction from 0 to 1 of the path's length, got ${value}`);
  }
  // Paint: opacities 0..1, widths 0..1000 (doc/readpaint.js).
  if ((channel === 'fill.opacity' || channel === 'stroke.opacity') && !(value >= 0 && value <= 1)) throw new RangeError(`${channel}: expected an opacity from 0 to 1, got ${value}`);
  if (channel === 'stroke.width' && !(value >= 0 && value <= LIMITS.maxWidth)) throw new RangeError(`${channel}: expected a width from 0 to ${LIMITS.maxWidth}, got ${value}`);
  const track = trackOf(doc, nodeId, channel);
  if (!track) {
    if (channel === 'path') throw new RangeError('a path track follows a curve: make it with addPathTrack');
    const t = type ?? DEFAULT_TRACK_TYPE;
    if (!TRACK_TYPES.includes(t)) throw new RangeError(`unknown track type ${JSON.stringify(t)}`);
    roomForTrack(doc.animation.tracks.length + 1);
    const key = mergeKeys(t, [], [plainKey(t, time, value)], channel);
    return withTracks(doc, [...doc.animation.tracks, { id: newTrackId(doc), node: nodeId, channel, type: t, extrapolate: 'hold', keys: key }]);
  }
  const at = track.keys.findIndex((k) => Math.abs(k.time - time) <= SAME_TIME);
  if (at < 0) return putTrack(doc, track.id, { ...track, keys: mergeKeys(track.type, track.keys, [plainKey(track.type, time, value)], channel) });
  const old = track.keys[at];
  if (old.value === value) return doc;
  const dv = value - old.value;
  const key = track.type === 'bezier'
    ? { ...old, value, in: [old.in[0], old.in[1] + dv], out: [old.out[0], old.out[1] + dv] }
    : { ...old, value };
  const keys = track.keys.slice();
  keys[at] = key;
  return putTrack(doc, track.id, { ...track, keys: track.type === 'bezier' ? clampHandles(keys) : keys });
}

/** refs [{ trackId, index }] grouped: Map trackId -> Set of valid indices. */
function group(doc, refs) {
  const by = new Map();
  const tracks = new Map(doc.animation.tracks.map((t) => [t.id, t])); // one lookup per ref, not a scan
  for (const { trackId, index } of refs) {
    const t = tracks.get(trackId);
    if (!t || !Number.isInteger(index) || index < 0 || index >= t.keys.length) continue;
    if (!by.has(trackId)) by.set(trackId, new Set());
    by.get(trackId).add(index);
  }
  return by;
}

/** Removes keys; a track left without keys is removed. */
export function removeKeys(doc, refs) {
  let out = doc;
  for (const [id, indices] of group(doc, refs)) {
    const t = trackById(out, id);
    const keys = t.keys.filter((_, i) => !indices.has(i));
    out = putTrack(out, id, keys.length ? { ...t, keys } : null);
  }
  return out;
}

/**
 * Moves keys by `dt` seconds (limited so that every moved key stays within ±3600 s). Keys are
 * sorted again, so a moved key may pass others; one landing on an unmoved key's time (within
 * 1e-9) replaces it. Bezier handles travel with their keys, then every handle is clamped into its span.
 */
export function shiftKeys(doc, refs, dt) {
  dt = number(dt, 'dt');
  const by = group(doc, refs);
  const M = LIMITS.maxDuration;
  for (const [id, indices] of by) {
    const keys = trackById(doc, id).keys;
    for (const i of indices) dt = Math.min(M - keys[i].time, Math.max(-M - keys[i].time, dt));
  }
  if (dt === 0) return doc;
  let out = doc;
  for (const [id, indices] of by) {
    const t = trackById(out, id);
    const moved = [], kept = [];
    t.keys.forEach((k, i) => {
      if (!indices.has(i)) { kept.push(k); return; }
      const time = Math.min(M, Math.max(-M, k.time + dt)) + 0;
      moved.push(t.type === 'bezier'
        ? { ...k, time, in: [k.in[0] + dt, k.in[1]], out: [k.out[0] + dt, k.out[1]] }
        : { ...k, time });
    });
    out = putTrack(out, id, { ...t, keys: mergeKeys(t.type, kept, moved, t.channel) });
  }
  return out;
}

/**
 * Changes a track's type, keeping every key's time and value. To hermite or bezier the slopes
 * come from the old handles (bezier <-> hermite), else Catmull-Rom-like slopes (the chord through
 * the two neighbours; one-sided at ends and at C0 keys of catmull-rom and bspline tracks), so the
 * motion stays smooth. Continuity is kept where the new type allows it, else its default.
 */
export function setTrackType(doc, trackId, type) {
  if (!TRACK_TYPES.includes(type)) throw new RangeError(`unknown track type ${JSON.stringify(type)} (expected ${TRACK_TYPES.join(', ')})`);
  const t = trackById(doc, trackId);
  if (!t || t.type === type) return doc;
  const corners = TRACK_CONTINUITY[t.type].length > 1; // a C0 key of the old type was a chosen corner
  const allowed = TRACK_CONTINUITY[type];
  const continuity = (k) => (corners && allowed.includes(k.continuity) ? k.continuity : DEFAULT_TRACK_CONTINUITY[type]);
  let keys;
  if (type === 'hermite' || type === 'bezier') {
    const slopes = fitSlopes(t);
    const n = t.keys.length;
    keys = t.keys.map((k, i) => {
      const [a, b] = slopes[i];
      if (type === 'hermite') return carry(k, { time: k.time, value: k.value, in: a, out: b, continuity: continuity(k) });
      const hp = i > 0 ? (k.time - t.keys[i - 1].time) / 3 : 0, hn = i < n - 1 ? (t.keys[i + 1].time - k.time) / 3 : 0;
      return carry(k, { time: k.time, value: k.value, in: [k.time - hp, k.value - a * hp], out: [k.time + hn, k.value + b * hn], continuity: continuity(k) });
    });
    if (type === 'bezier') keys = clampHandles(keys);
  } else {
    keys = t.keys.map((k) => carry(k, { time: k.time, value: k.value, continuity: continuity(k) }));
  }
  return putTrack(doc, trackId, shapedFor({ ...t, type, keys }));
}

// A key of a new type keeps what is not its timing: a shape key's shape.
const carry = (from, key) => (from.shape ? { ...key, shape: from.shape } : from.color ? { ...key, color: from.color } : key);

// A track without the settings its type does not have (timing: catmull-rom and bspline;
// parameterization: catmull-rom), so a type change never leaves one behind.
function shapedFor(t) {
  if (!TIMED_TYPES.includes(t.type)) delete t.timing;
  if (!PARAMETERIZED_TYPES.includes(t.type)) delete t.parameterization;
  return t;
}

/**
 * The easing presets in menu order, the one list for setEasing and the timeline's Easing menu:
 * { id, label, bezier: CSS cubic-bezier(x1, y1, x2, y2) }; 'linear' puts the handles at the thirds.
 */
export const EASING_PRESETS = Object.freeze([
  { id: 'linear', label: 'Linear', bezier: [1 / 3, 1 / 3, 2 / 3, 2 / 3] },
  { id: 'ease-in', label: 'Ease in', bezier: [0.42, 0, 1, 1] },
  { id: 'ease-out', label: 'Ease out', bezier: [0, 0, 0.58, 1] },
  { id: 'ease-in-out', label: 'Ease in-out', bezier: [0.42, 0, 0.58, 1] },
].map((e) => Object.freeze({ ...e, bezier: Object.freeze(e.bezier) })));

/** id -> the preset's cubic-bezier(x1, y1, x2, y2). */
export const EASINGS = Object.freeze(Object.fromEntries(EASING_PRESETS.map((e) => [e.id, e.bezier])));

/**
 * Gives the segment that starts at each key of `indices` (of a bezier track) the easing
 * `preset`: the out handle of that key and the in handle of the next are set as in CSS
 * cubic-bezier, scaled to the segment's time and value span. The last key starts no segment and
 * is skipped. A key whose two sides then have different slopes becomes a corner (C0).
 */
export function setEasing(doc, trackId, indices, preset) {
  const e = EASINGS[preset];
  if (!Object.hasOwn(EASINGS, preset)) throw new RangeError(`unknown easing ${JSON.stringify(preset)} (expected ${Object.keys(EASINGS).join(', ')})`);
  const t = trackById(doc, trackId);
  if (!t) return doc;
  if (t.type !== 'bezier') throw new RangeError(`easing presets apply to bezier tracks; this track is ${t.type}`);
  const keys = t.keys.slice();
  const touched = new Set();
  for (const i of new Set(indices)) {
    if (!Number.isInteger(i) || i < 0 || i >= keys.length - 1) continue;
    const a = keys[i], b = keys[i + 1];
    const h = b.time - a.time, dv = b.value - a.value;
    keys[i] = { ...a, out: [a.time + e[0] * h, a.value + e[1] * dv + 0] };
    keys[i + 1] = { ...b, in: [b.time - (1 - e[2]) * h, b.value - (1 - e[3]) * dv + 0] };
    touched.add(i).add(i + 1);
  }
  if (!touched.size) return doc;
  for (const i of touched) if (keys[i].continuity !== 'C0' && !isSmooth(keys, i)) keys[i] = { ...keys[i], continuity: 'C0' };
  return putTrack(doc, trackId, { ...t, keys: clampHandles(keys) });
}

/**
 * Sets extrapolate ("hold", "loop", "pingpong"), for a path track orient, for a Catmull-Rom or
 * B-spline track timing ("time": knots at the key times, the default; "uniform": version 2's
 * motion), and for a Catmull-Rom track parameterization ("uniform", "centripetal", "chordal").
 * A default value removes the field (the document's normal form keeps it only when not default).
 */
export function setTrackProps(doc, trackId, props) {
  const t = trackById(doc, trackId);
  if (!t) return doc;
  const next = { ...t };
  for (const k of Object.keys(props)) {
    const v = props[k];
    if (v === undefined) continue;
    if (k === 'extrapolate') {
      if (!EXTRAPOLATIONS.includes(v)) throw new RangeError(`extrapolate: expected ${EXTRAPOLATIONS.join(', ')}`);
      next.extrapolate = v;
    } else if (k === 'orient') {
      if (t.channel !== 'path') throw new RangeError('orient is a setting of path tracks');
      next.orient = !!v;
    } else if (k === 'timing') {
      if (!TIMINGS.includes(v)) throw new RangeError(`timing: expected ${TIMINGS.join(', ')}`);
      if (!TIMED_TYPES.includes(t.type)) throw new RangeError(`timing is a setting of Catmull-Rom and B-spline tracks; this track is ${t.type}`);
      if (v === 'time') delete next.timing; else next.timing = v;
    } else if (k === 'parameterization') {
      if (!PARAMETERIZATIONS.includes(v)) throw new RangeError(`parameterization: expected ${PARAMETERIZATIONS.join(', ')}`);
      if (!PARAMETERIZED_TYPES.includes(t.type)) throw new RangeError(`parameterization is a setting of Catmull-Rom tracks; this track is ${t.type}`);
      if (v === 'uniform') delete next.parameterization; else next.parameterization = v;
    } else throw new RangeError(`unknown track property ${JSON.stringify(k)} (expected extrapolate, orient, timing, parameterization)`);
  }
  return putTrack(doc, trackId, next);
}

export const removeTrack = (doc, trackId) => putTrack(doc, trackId, null);

/**
 * A plain clipboard object of keys: { keys: [{ node, channel, type, dt, key }] } (path keys also
 * carry `curve`), dt in seconds from the earliest copied key, entries in time order.
 */
export function copyKeys(doc, refs) {
  const entries = [];
  for (const [id, indices] of group(doc, refs)) {
    const t = trackById(doc, id);
    for (const i of [...indices].sort((a, b) => a - b)) {
      const k = t.keys[i];
      const entry = { node: t.node, channel: t.channel, type: t.type, dt: k.time, key: structuredClone(k) };
      if (t.channel === 'path' || t.channel === SHAPE_CHANNEL) entry.curve = t.curve;
      entries.push(entry);
    }
  }
  const start = Math.min(...entries.map((e) => e.dt));
  for (const e of entries) e.dt -= start;
  entries.sort((a, b) => a.dt - b.dt);
  return { keys: entries };
}

/**
 * Pastes a clipboard of copyKeys at `time` (the earliest key lands there), on each entry's node
 * or, given `node`, all on that node. A missing track is made (of the entry's type; a path track
 * only if the entry's curve still exists, else that key is skipped); an existing track keeps its
 * type and the pasted keys are converted to it. Pasted keys replace keys at the same time.
 */
export function pasteKeys(doc, clip, time, { node } = {}) {
  time = checkTime(time);
  if (node !== undefined) requireNode(doc, node);
  if (!Array.isArray(clip?.keys)) throw new RangeError('not a clipboard of keys (expected { keys: [...] })');
  // Sets and maps built once: linear in the clipboard and the document, however many of each.
  const nodeIds = new Set(doc.scene.nodes.map((n) => n.id));
  const curveIds = new Set(doc.curves.map((c) => c.id));
  const slotOf = (nodeId, channel) => `${nodeId}\n${channel}`;
  const existing = new Map(doc.animation.tracks.map((t) => [slotOf(t.node, t.channel), t]));
  const groups = new Map(); // node + channel -> { track, node, channel, type, curve, added }
  const shapes = []; // shape keys: pasted onto their own curve (one of the same key count)
  for (const e of clip.keys) {
    if (e?.channel === SHAPE_CHANNEL || isColourChannel(e?.channel)) { shapes.push(e); continue; }
    const nodeId = node ?? e?.node;
    if (!nodeIds.has(nodeId)) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
    checkChannel(e.channel);
    const at = checkTime(time + number(e.dt, 'dt'), 'time of a pasted key');
    const slot = slotOf(nodeId, e.channel);
    let g = groups.get(slot);
    if (!g) {
      const track = existing.get(slot) ?? null;
      if (!track && e.channel === 'path' && !curveIds.has(e.curve)) continue;
      const type = track?.type ?? (TRACK_TYPES.includes(e.type) ? e.type : DEFAULT_TRACK_TYPE);
      groups.set(slot, g = { track, node: nodeId, channel: e.channel, type, curve: e.curve, added: [] });
    }
    g.added.push(pastedKey(e, g.type, at));
  }
  const replaced = new Map(), made = [];
  const used = new Set(doc.animation.tracks.map((t) => t.id));
  let k = 1;
  for (const g of groups.values()) {
    g.added.sort((a, b) => a.time - b.time);
    if (g.track) {
      replaced.set(g.track.id, { ...g.track, keys: mergeKeys(g.type, g.track.keys, g.added, g.channel) });
      continue;
    }
    while (used.has(`t${k}`)) k++;
    used.add(`t${k}`);
    const track = { id: `t${k}`, node: g.node, channel: g.channel, type: g.type, extrapolate: 'hold' };
    if (g.channel === 'path') Object.assign(track, { curve: g.curve, orient: false, offset: [0, 0] });
    track.keys = mergeKeys(g.type, [], g.added, g.channel);
    made.push(track);
  }
  let out = doc;
  if (replaced.size || made.length) {
    roomForTrack(doc.animation.tracks.length + made.length);
    const tracks = doc.animation.tracks.map((t) => replaced.get(t.id) ?? t);
    for (const t of made) tracks.push(t);
    out = withTracks(doc, tracks);
  }
  for (const e of shapes) {
    // A colour key pastes its colour onto the node's colour track (setKey: paintkeys.js).
    if (isColourChannel(e.channel)) {
      const nodeId = node ?? e.node;
      if (nodeIds.has(nodeId) && typeof e.key?.color === 'string') out = setKey(out, nodeId, e.channel, checkTime(time + number(e.dt, 'dt'), 'time of a pasted key'), e.key.color);
      continue;
    }
    const curve = curveIds.has(e.curve) ? doc.curves.find((c) => c.id === e.curve) : null;
    if (!curve || !Array.isArray(e.key?.shape) || e.key.shape.length !== curve.keys.length) continue;
    out = setShapeKey(out, curve.id, checkTime(time + number(e.dt, 'dt'), 'time of a pasted key'), e.key.shape);
  }
  return out;
}

/** The key of clipboard entry `e` as a key of `type` at time `at`. */
function pastedKey(e, type, at) {
  const k = e.key ?? {};
  const value = number(k.value, 'value of a pasted key');
  const key = plainKey(type, at, value, k.continuity);
  if (type === 'bezier' && e.type === 'bezier') {
    const shift = at - number(k.time, 'time of a pasted key');
    key.in = [number(k.in?.[0], 'handle') + shift, number(k.in?.[1], 'handle')];
    key.out = [number(k.out?.[0], 'handle') + shift, number(k.out?.[1], 'handle')];
  } else if (type === 'hermite' && e.type === 'hermite') {
    key.in = number(k.in, 'slope');
    key.out = number(k.out, 'slope');
  } else if (type === 'hermite' && e.type === 'bezier') {
    const p = [number(k.time, 'time'), value];
    key.in = slopeOf(k.in, p) ?? 0;
    key.out = slopeOf(p, k.out) ?? 0;
  }
  return key;
}

/**
 * A path track for node `nodeId` along curve `curveId`: linear from 0 at time 0 to 1 at the
 * duration, so the node travels the curve at constant speed over the whole animation (replacing
 * the node's path track, keeping its id and extrapolation). `offset` ([dx, dy] in the parent's
 * space, default none) moves the path: Blender's Follow Path keeps the object's own location as
 * such an offset, After Effects' paste of a path into Position has none. A node cannot follow a
 * curve of its own shape (it is drawn in the node's space, which the path moves).
 */
export function addPathTrack(doc, nodeId, curveId, { orient = false, offset = [0, 0] } = {}) {
  requireNode(doc, nodeId);
  if (!doc.curves.some((c) => c.id === curveId)) throw new RangeError(`unknown curve ${JSON.stringify(curveId)}`);
  if (nodeById(doc, nodeId).shape.curves.includes(curveId)) throw new RangeError('a node cannot follow a curve of its own shape');
  const off = [number(offset?.[0], 'offset'), number(offset?.[1], 'offset')];
  const old = trackOf(doc, nodeId, 'path');
  const track = {
    id: old?.id ?? newTrackId(doc), node: nodeId, channel: 'path', type: 'linear', extrapolate: old?.extrapolate ?? 'hold',
    curve: curveId, orient: !!orient, offset: [off[0] + 0, off[1] + 0],
    keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: doc.animation.duration, value: 1, continuity: 'C0' }],
  };
  if (!old) roomForTrack(doc.animation.tracks.length + 1);
  return old ? putTrack(doc, old.id, track) : withTracks(doc, [...doc.animation.tracks, track]);
}

/**
 * Path track `trackId` travelled the other way with the same timing: every progress value v
 * becomes lo + hi - v (lo, hi: the least and greatest key value), so 0 -> 1 becomes 1 -> 0 and a
 * part of the path keeps being the part travelled. Bezier handle values mirror with their keys,
 * Hermite slopes change sign; easing stays where it was in time. Twice gives the track back.
 */
export function reversePath(doc, trackId) {
  const t = trackById(doc, trackId);
  if (!t) return doc;
  if (t.channel !== 'path') throw new RangeError('only a path track has a direction to reverse');
  let lo = Infinity, hi = -Infinity;
  for (const k of t.keys) { if (k.value < lo) lo = k.value; if (k.value > hi) hi = k.value; }
  const m = (v) => lo + hi - v + 0;
  const keys = t.keys.map((k) => {
    if (t.type === 'bezier') return { ...k, value: m(k.value), in: [k.in[0], m(k.in[1])], out: [k.out[0], m(k.out[1])] };
    if (t.type === 'hermite') return { ...k, value: m(k.value), in: -k.in + 0, out: -k.out + 0 };
    return { ...k, value: m(k.value) };
  });
  return putTrack(doc, trackId, { ...t, keys });
}

/** Sets animation.duration (seconds, above 0, at most 3600), fps (integer 1 to 240) and loop. Keys past the duration stay. */
export function setAnimationProps(doc, props) {
  const a = { ...doc.animation };
  for (const k of Object.keys(props)) {
    const v = props[k];
    if (v === undefined) continue;
    if (k === 'duration') {
      if (typeof v !== 'number' || !(v > 0 && v <= LIMITS.maxDuration)) throw new RangeError(`duration: expected seconds above 0 and at most ${LIMITS.maxDuration}`);
      a.duration = v;
    } else if (k === 'fps') {
      if (!Number.isInteger(v) || v < LIMITS.minFps || v > LIMITS.maxFps) throw new RangeError(`fps: expected an integer from ${LIMITS.minFps} to ${LIMITS.maxFps}`);
      a.fps = v;
    } else if (k === 'loop') {
      a.loop = !!v;
    } else throw new RangeError(`unknown animation property ${JSON.stringify(k)} (expected duration, fps, loop)`);
  }
  return { ...doc, animation: a };
}

// ---- slopes and handles --------------------------------------------------------------------

const clampSlope = (s) => Math.max(-LIMITS.maxMagnitude, Math.min(LIMITS.maxMagnitude, s)) + 0;

/** The slope from point p to the later point q ([time, value]), or null when they share a time. */
function slopeOf(p, q) {
  const dt = q[0] - p[0];
  return dt > 0 ? clampSlope((q[1] - p[1]) / dt) : null;
}

/** [in, out] slope of every key of a track, as setTrackType carries them to hermite or bezier. */
function fitSlopes(track) {
  const keys = track.keys;
  if (track.type === 'hermite') return keys.map((k) => [k.in, k.out]);
  if (track.type === 'bezier') return keys.map((_, i) => bezierSlopes(keys, i));
  const corners = TRACK_CONTINUITY[track.type].length > 1; // C0 is a chosen corner (catmull-rom, bspline)
  return keys.map((k, i) => {
    const prev = keys[i - 1], next = keys[i + 1];
    const left = prev ? slopeOf([prev.time, prev.value], [k.time, k.value]) : null;
    const right = next ? slopeOf([k.time, k.value], [next.time, next.value]) : null;
    if (left === null || right === null) { const s = left ?? right ?? 0; return [s, s]; }
    if (corners && k.continuity === 'C0') return [left, right];
    const s = slopeOf([prev.time, prev.value], [next.time, next.value]);
    return [s, s];
  });
}

/**
 * [in, out] slope of bezier key i: the direction of its handle, or, for a handle of zero length
 * in time, of the next control point of the segment. An end key's missing side takes the other.
 */
function bezierSlopes(keys, i) {
  const k = keys[i], p = [k.time, k.value], prev = keys[i - 1], next = keys[i + 1];
  let a = slopeOf(k.in, p), b = slopeOf(p, k.out);
  if (a === null && prev) a = slopeOf(prev.out, p) ?? slopeOf([prev.time, prev.value], p);
  if (b === null && next) b = slopeOf(p, next.in) ?? slopeOf(p, [next.time, next.value]);
  return [a ?? b ?? 0, b ?? a ?? 0];
}

/** Whether bezier key i has the same slope on both sides (an end key always has). */
function isSmooth(keys, i) {
  if (i === 0 || i === keys.length - 1) return true;
  const [a, b] = bezierSlopes(keys, i);
  return Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
}

/** Bezier keys whose handles are null get flat ones at a third of their spans (in place). */
function flatHandles(keys) {
  const fresh = keys.map((k) => k.in === null);
  const still = (k, h) => h[0] === k.time && h[1] === k.value;
  for (let i = 0; i < keys.length; i++) {
    if (!fresh[i]) continue;
    const k = keys[i];
    const prev = keys[i - 1], next = keys[i + 1];
    k.in = prev ? [k.time - (k.time - prev.time) / 3, k.value] : [k.time, k.value];
    k.out = next ? [k.time + (next.time - k.time) / 3, k.value] : [k.time, k.value];
    // A neighbour keyed while it was alone has no handle on this side yet: it gets a flat one too,
    // so two keys made one after the other ease in and out alike (copies: inputs are not mutated).
    if (prev && !fresh[i - 1] && still(prev, prev.out)) keys[i - 1] = { ...prev, out: [prev.time + (k.time - prev.time) / 3, prev.value] };
    if (next && !fresh[i + 1] && still(next, next.in)) keys[i + 1] = { ...next, in: [next.time - (next.time - k.time) / 3, next.value] };
  }
  return keys;
}
