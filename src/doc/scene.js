// Reading and checking `scene` (nodes) and `animation` (tracks) of a version-3 document
// (docs/format.md). restore() calls readSceneAndAnimation() once the curves are read; the Editor
// calls checkAnimation(doc) after an edit that changed the scene or the animation, without
// checking every curve again. Same conventions as restore() (readers.js): own properties only, known fields
// rebuilt, absent fields defaulted, errors are DocumentError with the path of the bad value.
// The track types and the continuities each allows are the track kinds of src/splines/kinds.js.
import { TRACK_TYPES, TRACK_CONTINUITY, TRACK_SMOOTH } from '../splines/kinds.js';
import {
  LIMITS, fail, within, own, isRecord, list, quote,
  readName, readBoolean, readPoint, readNumber, readIds,
} from './readers.js';
import { readColourValue } from './readstyle.js';
import { PARAMETERIZATIONS, DEFAULT_PARAMETERIZATION } from '../splines/parameterization.js';
import { CURVE_CHANNELS, readCurveTrack } from './readshapes.js';
import { TRIM_CHANNELS, readTrim, readTrimValue } from './readtrim.js';
import { PAINT_CHANNELS, COLOUR_CHANNELS } from './paintchannels.js';
import { readPaintTrack, withPlaces } from './readpaint.js';

export const CHANNELS = Object.freeze(['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y', 'opacity', 'path', ...TRIM_CHANNELS, ...PAINT_CHANNELS]);
/** Channels of a curve rather than a node (a track of one names its `curve`): readshapes.js. */
export { CURVE_CHANNELS };
/** Allowed key continuities per track type; the key order is the order of track types. */
export { TRACK_CONTINUITY, TRACK_TYPES };
export const DEFAULT_TRACK_CONTINUITY = TRACK_SMOOTH;
export const DEFAULT_ANIMATION = Object.freeze({ duration: 5, fps: 30, loop: true });
export const DEFAULT_TRACK_TYPE = 'bezier';
export const EXTRAPOLATIONS = Object.freeze(['hold', 'loop', 'pingpong']);
/** A Catmull-Rom or B-spline track's knots: at the key times (the default), or the key indices. */
export const TIMINGS = Object.freeze(['time', 'uniform']);
/** The track types that have a `timing`, and those that have a `parameterization`. */
export const TIMED_TYPES = Object.freeze(['catmull-rom', 'bspline']);
export const PARAMETERIZED_TYPES = Object.freeze(['catmull-rom']);
export { PARAMETERIZATIONS };
export const FILL_RULES = Object.freeze(['nonzero', 'evenodd']);
export const DEFAULT_SCENE = Object.freeze({ width: 1280, height: 720, background: '#ffffff' });

/**
 * Validates doc.scene and doc.animation of an in-memory document against its curve ids (the
 * curves themselves are not checked). Returns the normalised { scene, animation } (new objects);
 * throws DocumentError with paths such as `animation.tracks[2].keys[1].time`.
 */
export function checkAnimation(doc) {
  const curveIds = new Map();
  for (const c of own(doc, 'curves') ?? []) curveIds.set(c.id, c);
  return readSceneAndAnimation(own(doc, 'scene'), own(doc, 'animation'), curveIds);
}

/**
 * { scene, animation } from raw values; `curveIds` is a Map of the document's curves by id (read
 * already: a shape track checks its keys against its curve's type and key count).
 */
export function readSceneAndAnimation(rawScene, rawAnimation, curveIds) {
  const scene = section(rawScene, 'scene', (s) => readScene(s, curveIds));
  const nodeIds = new Set();
  for (const n of scene.nodes) nodeIds.add(n.id);
  const animation = section(rawAnimation, 'animation', (a) => readAnimation(a, nodeIds, curveIds));
  return { scene, animation };
}

function section(v, path, read) {
  try {
    if (v !== undefined && !isRecord(v)) fail('', 'expected an object');
    return read(v ?? {});
  } catch (error) {
    throw within(path, error);
  }
}

// ---- scene ---------------------------------------------------------------------------------

function readScene(s, curveIds) {
  return {
    width: readSize(own(s, 'width'), 'width', DEFAULT_SCENE.width),
    height: readSize(own(s, 'height'), 'height', DEFAULT_SCENE.height),
    background: own(s, 'background') === undefined ? DEFAULT_SCENE.background : readColourValue(own(s, 'background'), 'background'),
    nodes: readNodes(own(s, 'nodes'), curveIds),
  };
}

function readSize(v, path, fallback) {
  if (v === undefined) return fallback;
  if (!Number.isInteger(v) || v < 1 || v > LIMITS.maxSceneSize) fail(path, `expected an integer from 1 to ${LIMITS.maxSceneSize}`);
  return v;
}

function readList(v, path, limit, noun) {
  if (v === undefined) return [];
  if (!Array.isArray(v)) fail(path, 'expected an array');
  if (v.length > limit) fail(path, `${v.length} ${noun}, more than the limit of ${limit}`);
  return v;
}

function readNodes(v, curveIds) {
  const items = readList(v, 'nodes', LIMITS.maxNodes, 'nodes');
  const ids = readIds(items, 'nodes', 'n', 'node');
  const known = new Set(ids);
  const owner = new Map(); // curve id -> id of the node that holds it
  const nodes = items.map((item, i) => {
    try {
      return readNode(item, ids[i], i, known, curveIds, owner);
    } catch (error) {
      throw within(`nodes[${i}]`, error);
    }
  });
  checkCycles(nodes);
  return nodes;
}

function readNode(n, id, index, known, curveIds, owner) {
  let parent = own(n, 'parent');
  if (parent === undefined) parent = null;
  else if (parent !== null) {
    if (typeof parent !== 'string') fail('parent', 'expected a node id or null');
    if (!known.has(parent)) fail('parent', `unknown node ${quote(parent)}`);
  }
  let opacity = own(n, 'opacity');
  if (opacity === undefined) opacity = 1;
  else if (typeof opacity !== 'number' || !(opacity >= 0 && opacity <= 1)) fail('opacity', 'expected a number from 0 to 1');
  const trim = readTrim(own(n, 'trim'));
  return {
    id,
    name: readName(own(n, 'name'), `Node ${index + 1}`),
    parent,
    hidden: readBoolean(own(n, 'hidden'), 'hidden'),
    shape: readShape(own(n, 'shape'), id, curveIds, owner),
    pivot: pointOr(own(n, 'pivot'), 'pivot', 0),
    translate: pointOr(own(n, 'translate'), 'translate', 0),
    rotate: own(n, 'rotate') === undefined ? 0 : readNumber(own(n, 'rotate'), 'rotate'),
    scale: pointOr(own(n, 'scale'), 'scale', 1),
    opacity: opacity === 0 ? 0 : opacity,
    // Trim paths (readtrim.js): kept only when the document has them.
    ...(trim ? { trim } : {}),
  };
}

const pointOr = (v, path, fill) => (v === undefined ? [fill, fill] : readPoint(v, path));

function readShape(s, nodeId, curveIds, owner) {
  if (s === undefined) return { curves: [], fillRule: null };
  if (!isRecord(s)) fail('shape', 'expected an object');
  const list = own(s, 'curves');
  let curves = [];
  if (list !== undefined) {
    if (!Array.isArray(list)) fail('shape.curves', 'expected an array of curve ids');
    // An index loop, not map: a hole in the array is read (and refused) as undefined.
    curves = new Array(list.length);
    for (let j = 0; j < list.length; j++) {
      const id = list[j];
      const path = `shape.curves[${j}]`;
      if (typeof id !== 'string') fail(path, 'expected a curve id (a string)');
      if (!curveIds.has(id)) fail(path, `unknown curve ${quote(id)}`);
      const other = owner.get(id);
      if (other === nodeId) fail(path, `curve ${quote(id)} is listed twice`);
      if (other !== undefined) fail(path, `curve ${quote(id)} is already in node ${quote(other)}`);
      owner.set(id, nodeId);
      curves[j] = id;
    }
  }
  let fillRule = own(s, 'fillRule');
  if (fillRule === undefined) fillRule = null;
  else if (fillRule !== null && !FILL_RULES.includes(fillRule)) fail('shape.fillRule', 'expected "nonzero", "evenodd" or null');
  return { curves, fillRule };
}

/** Parents form no cycle: the error names the cycle at the first node (in list order) on one. */
function checkCycles(nodes) {
  const index = new Map(nodes.map((n, i) => [n.id, i]));
  const state = new Uint8Array(nodes.length); // 0 unseen, 1 on the current walk, 2 done
  for (let i = 0; i < nodes.length; i++) {
    const walk = [];
    let j = i;
    while (j !== undefined && state[j] === 0) {
      state[j] = 1;
      walk.push(j);
      j = nodes[j].parent === null ? undefined : index.get(nodes[j].parent);
    }
    if (j !== undefined && state[j] === 1) {
      const cycle = walk.slice(walk.indexOf(j));
      const first = Math.min(...cycle);
      const at = cycle.indexOf(first);
      const names = [...cycle.slice(at), ...cycle.slice(0, at), first].map((k) => quote(nodes[k].id));
      fail(`nodes[${first}].parent`, `parent cycle ${names.join(' -> ')}`);
    }
    for (const k of walk) state[k] = 2;
  }
}

// ---- animation -----------------------------------------------------------------------------

function readAnimation(a, nodeIds, curveIds) {
  return {
    duration: readDuration(own(a, 'duration')),
    fps: readFps(own(a, 'fps')),
    loop: readBoolean(own(a, 'loop'), 'loop', DEFAULT_ANIMATION.loop),
    tracks: readTracks(own(a, 'tracks'), nodeIds, curveIds),
  };
}

function readDuration(v) {
  if (v === undefined) return DEFAULT_ANIMATION.duration;
  if (typeof v !== 'number' || !Number.isFinite(v)) fail('duration', 'expected a finite number');
  if (!(v > 0 && v <= LIMITS.maxDuration)) fail('duration', `expected seconds above 0 and at most ${LIMITS.maxDuration}`);
  return v;
}

function readFps(v) {
  if (v === undefined) return DEFAULT_ANIMATION.fps;
  if (!Number.isInteger(v) || v < LIMITS.minFps || v > LIMITS.maxFps) fail('fps', `expected an integer from ${LIMITS.minFps} to ${LIMITS.maxFps}`);
  return v;
}

function readTracks(v, nodeIds, curveIds) {
  const items = readList(v, 'tracks', LIMITS.maxTracks, 'tracks');
  const ids = readIds(items, 'tracks', 't', 'track');
  const taken = new Map(); // node + channel -> track index
  return items.map((item, i) => {
    let track;
    try {
      track = readTrack(item, ids[i], nodeIds, curveIds);
    } catch (error) {
      throw within(`tracks[${i}]`, error);
    }
    // A curve's track (no node) is in its own slot: its channels are not a node's.
    const owner = track.node === undefined ? `curve ${quote(track.curve)}` : `node ${quote(track.node)}`;
    const slot = `${owner}\n${track.channel}`;
    const other = taken.get(slot);
    if (other !== undefined) {
      fail(`tracks[${i}].channel`, `${owner} already has a ${JSON.stringify(track.channel)} track (animation.tracks[${other}])`);
    }
    taken.set(slot, i);
    return track;
  });
}

function oneOf(v, path, values, fallback, what = '') {
  if (v === undefined) {
    if (fallback === undefined) fail(path, `missing; expected one of ${list(values)}`);
    return fallback;
  }
  if (typeof v !== 'string' || !values.includes(v)) {
    fail(path, values.length === 1 ? `expected ${list(values)}${what}` : `expected one of ${list(values)}${what}`);
  }
  return v;
}

function readTrack(t, id, nodeIds, curveIds) {
  // A curve's channel (its shape) names the curve it animates, and no node.
  if (CURVE_CHANNELS.includes(own(t, 'channel'))) return readCurveTrack(t, id, curveIds, { readRef, readTiming, readTrackKeys });
  const node = readRef(own(t, 'node'), 'node', nodeIds, 'node');
  const channel = oneOf(own(t, 'channel'), 'channel', [...CHANNELS, ...CURVE_CHANNELS]);
  const track = /** @type {import('./types.js').Track} */ ({ id, node, channel, ...readTiming(t) });
  // Kept only when not the default, and only on the types they shape (dropped on the others).
  if (channel === 'path') {
    track.curve = readRef(own(t, 'curve'), 'curve', curveIds, 'curve', '; a path track needs the id of the curve it follows');
    track.orient = readBoolean(own(t, 'orient'), 'orient');
    track.offset = pointOr(own(t, 'offset'), 'offset', 0);
  }
  const colour = COLOUR_CHANNELS.includes(channel);
  track.keys = readTrackKeys(colour ? withPlaces(own(t, 'keys')) : own(t, 'keys'), track.type);
  // Animated paint (readpaint.js): colours on colour keys, ranges of the number channels.
  if (PAINT_CHANNELS.includes(channel)) readPaintTrack(track, colour ? { ...t, keys: withPlaces(own(t, 'keys')) } : t);
  // Trim start and end are fractions of the length (0..1); an offset is any number (it wraps).
  if (TRIM_CHANNELS.includes(channel)) track.keys.forEach((k, i) => readTrimValue(k.value, `keys[${i}].value`, channel));
  return track;
}

/** type, extrapolate and the settings of the type (kept only when not the default, only on the types they shape). */
function readTiming(t) {
  const type = oneOf(own(t, 'type'), 'type', TRACK_TYPES, DEFAULT_TRACK_TYPE);
  const out = { type, extrapolate: oneOf(own(t, 'extrapolate'), 'extrapolate', EXTRAPOLATIONS, 'hold') };
  if (TIMED_TYPES.includes(type)) {
    const timing = oneOf(own(t, 'timing'), 'timing', TIMINGS, 'time', ` for a ${type} track`);
    if (timing !== 'time') out.timing = timing;
  }
  if (PARAMETERIZED_TYPES.includes(type)) {
    const p = oneOf(own(t, 'parameterization'), 'parameterization', PARAMETERIZATIONS, DEFAULT_PARAMETERIZATION, ` for a ${type} track`);
    if (p !== DEFAULT_PARAMETERIZATION) out.parameterization = p;
  }
  return out;
}

function readRef(v, path, ids, noun, missing = '') {
  if (v === undefined) fail(path, `missing; expected a ${noun} id${missing}`);
  if (typeof v !== 'string') fail(path, `expected a ${noun} id (a string)`);
  if (!ids.has(v)) fail(path, `unknown ${noun} ${quote(v)}`);
  return v;
}

function readTrackKeys(keys, type) {
  if (keys === undefined) fail('keys', 'missing; expected an array of at least 1 key');
  if (!Array.isArray(keys)) fail('keys', 'expected an array of at least 1 key');
  const n = keys.length;
  if (n === 0) fail('keys', 'expected at least 1 key');
  if (n > LIMITS.maxKeys) fail('keys', `${n} keys, more than the limit of ${LIMITS.maxKeys}`);
  const allowed = TRACK_CONTINUITY[type], fallback = DEFAULT_TRACK_CONTINUITY[type];
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    let k;
    try {
      k = readTrackKey(keys[i], type, allowed, fallback);
    } catch (error) {
      throw within(`keys[${i}]`, error);
    }
    if (i > 0 && !(k.time > out[i - 1].time)) {
      const prev = out[i - 1].time;
      fail(`keys[${i}].time`, k.time === prev
        ? `two keys at time ${prev} (keys must be sorted by strictly increasing time)`
        : `keys must be sorted by increasing time (${k.time} after ${prev})`);
    }
    out[i] = k;
  }
  if (type === 'bezier') checkSpans(out);
  return out;
}

function readTrackKey(k, type, allowed, fallback) {
  if (!isRecord(k)) fail('', 'expected an object');
  const time = readTime(own(k, 'time'));
  const v = own(k, 'value');
  if (v === undefined) fail('value', 'missing; expected a finite number');
  const value = readNumber(v, 'value');
  const continuity = oneOf(own(k, 'continuity'), 'continuity', allowed, fallback, ` for a ${type} track`);
  if (type === 'hermite') {
    const a = own(k, 'in'), b = own(k, 'out');
    return { time, value, in: a === undefined ? 0 : readNumber(a, 'in'), out: b === undefined ? 0 : readNumber(b, 'out'), continuity };
  }
  if (type === 'bezier') {
    const a = own(k, 'in'), b = own(k, 'out');
    return { time, value, in: a === undefined ? [time, value] : readPoint(a, 'in'), out: b === undefined ? [time, value] : readPoint(b, 'out'), continuity };
  }
  return { time, value, continuity };
}

function readTime(v) {
  if (v === undefined) fail('time', 'missing; expected a time in seconds');
  if (typeof v !== 'number' || !Number.isFinite(v)) fail('time', 'expected a finite number');
  if (v > LIMITS.maxDuration || v < -LIMITS.maxDuration) fail('time', `expected a time from -${LIMITS.maxDuration} to ${LIMITS.maxDuration} seconds`);
  return v === 0 ? 0 : v;
}

/** A bezier handle's time lies within its segment, so every segment is a function of time. */
function checkSpans(keys) {
  const n = keys.length;
  for (let i = 0; i < n; i++) {
    const { time, in: a, out: b } = keys[i];
    if (i > 0 ? !(a[0] >= keys[i - 1].time && a[0] <= time) : !(a[0] <= time)) {
      fail(`keys[${i}].in[0]`, i > 0
        ? `handle time ${a[0]} outside its segment: expected ${keys[i - 1].time} to ${time} (the previous key's time to this key's)`
        : `handle time ${a[0]} after its key: expected at most ${time} (this key's time)`);
    }
    if (i < n - 1 ? !(b[0] >= time && b[0] <= keys[i + 1].time) : !(b[0] >= time)) {
      fail(`keys[${i}].out[0]`, i < n - 1
        ? `handle time ${b[0]} outside its segment: expected ${time} to ${keys[i + 1].time} (this key's time to the next key's)`
        : `handle time ${b[0]} before its key: expected at least ${time} (this key's time)`);
    }
  }
}
