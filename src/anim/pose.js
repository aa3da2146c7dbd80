// The scene at a time: every node's channel values and world matrix. Pure: documents in, new
// objects out, no clock. A channel without a track (or whose track has no keys) takes the node's
// stored value. World matrix = parent · T(translate) · T(pivot) · R(rotate) · S(scale) · T(-pivot).
// A path track's value is the fraction of its curve's arc length travelled (clamped to [0, 1] on
// an open curve, wrapped on a closed one); the curve is in the parent's space, so translate
// becomes point - pivot + offset (the pivot rides the path, moved by the track's offset) and
// overrides the translate tracks; with
// `orient`, the tangent's angle (degrees, atan2 with y down) is added to rotate.
// A node with trim paths (stored or animated) gets `trim` { start, end, offset, mode } (raw values:
// splines/trim.js clamps and wraps them). Opacity is clamped to [0, 1]; alpha multiplies down the hierarchy; a hidden node hides its
// subtree. Nodes may come in any order; a missing parent, or a parent cycle, makes a root.
// Indexes of the document's arrays (nodes, tracks, curves) are cached by array identity.
import { valueAt, compiled, evaluateAt } from './tracks.js';
import { compose, multiply, apply } from './matrix.js';
import { compile } from '../splines/segments.js';
import { lengthTable, uAtLength } from '../splines/measure.js';
import { pointAt, tangentAt } from '../splines/evaluate.js';
import { curveAt } from './shapes.js';
import { CHANNELS } from '../doc/scene.js';
/** @import { Affine, Curve, Point } from '../splines/types.js' */
/**
 * @typedef {object} NodePose one node's entry in a pose
 * @property {Point} translate
 * @property {number} rotate degrees
 * @property {Point} scale
 * @property {number} opacity clamped to [0, 1]
 * @property {Affine} matrix the world matrix
 * @property {number} alpha the opacity times the ancestors'
 * @property {boolean} visible
 */

export { CHANNELS }; // the document's list of channels (doc/scene.js), in slot order
const SLOT = Object.freeze(Object.fromEntries(CHANNELS.map((c, i) => [c, i])));
const PATH = SLOT.path, TRIM_START = SLOT['trim.start'], TRIM_END = SLOT['trim.end'], TRIM_OFFSET = SLOT['trim.offset'];

const sceneCache = new WeakMap(), trackCache = new WeakMap(), curveCache = new WeakMap(), bindCache = new WeakMap();
const EMPTY = Object.freeze([]), ORIGIN = Object.freeze([0, 0]);

// Nodes: id -> index, parent index (-1 for a root) and an order with parents before children.
function sceneOf(doc) {
  const nodes = doc?.scene?.nodes ?? EMPTY;
  let s = sceneCache.get(nodes);
  if (s) return s;
  const n = nodes.length, byId = new Map();
  for (let k = 0; k < n; k++) if (!byId.has(nodes[k].id)) byId.set(nodes[k].id, k);
  const parent = new Int32Array(n).fill(-1);
  for (let k = 0; k < n; k++) {
    const p = nodes[k].parent == null ? undefined : byId.get(nodes[k].parent);
    if (p !== undefined && p !== k) parent[k] = p;
  }
  // Depth-first along parent links: 0 unseen, 1 on the current walk, 2 done. A walk that meets
  // itself has found a cycle: every node of the cycle becomes a root.
  const state = new Uint8Array(n), order = new Int32Array(n), walk = [];
  let count = 0;
  for (let k = 0; k < n; k++) {
    let j = k;
    while (j >= 0 && state[j] === 0) { state[j] = 1; walk.push(j); j = parent[j]; }
    if (j >= 0 && state[j] === 1) {
      for (let q = walk.length - 1; ; q--) { parent[walk[q]] = -1; if (walk[q] === j) break; }
    }
    while (walk.length) { const q = walk.pop(); state[q] = 2; order[count++] = q; }
  }
  s = { nodes, byId, parent, order };
  sceneCache.set(nodes, s);
  return s;
}

// Tracks: node id -> an array of tracks by channel slot (the first track of a channel wins).
function tracksOf(doc) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  let t = trackCache.get(tracks);
  if (t) return t;
  t = new Map();
  for (const track of tracks) {
    const slot = SLOT[track.channel];
    if (slot === undefined) continue;
    let slots = t.get(track.node);
    if (!slots) { slots = new Array(CHANNELS.length).fill(null); t.set(track.node, slots); }
    if (!slots[slot]) slots[slot] = track;
  }
  trackCache.set(tracks, t);
  return t;
}

// Each node's animated channels, by node index: null, or one entry per channel slot (null, or
// { track, c: compiled keys, mode }). Rebuilt when the tracks or the nodes array changes; keys
// compile once per keys array, so a drag recompiles only the track it edits.
function bindingsOf(doc, scene) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  const last = bindCache.get(tracks);
  if (last && last.nodes === scene.nodes) return last.bind;
  const index = tracksOf(doc), bind = new Array(scene.nodes.length).fill(null);
  for (let k = 0; k < bind.length; k++) {
    const slots = index.get(scene.nodes[k].id);
    if (slots && scene.byId.get(scene.nodes[k].id) === k) {
      bind[k] = slots.map((t) => (t && t.keys.length ? { track: t, c: compiled(t), mode: t.extrapolate } : null));
    }
  }
  bindCache.set(tracks, { nodes: scene.nodes, bind });
  return bind;
}

function curveOf(doc, id) {
  const curves = doc?.curves ?? EMPTY;
  let m = curveCache.get(curves);
  if (!m) { m = new Map(); for (const c of curves) if (!m.has(c.id)) m.set(c.id, c); curveCache.set(curves, m); }
  return m.get(id);
}

/**
 * The track of a node's channel, or null.
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {string} nodeId
 * @param {string} channel
 * @returns {import('../doc/types.js').Track | null}
 */
export function trackFor(doc, nodeId, channel) {
  const slot = SLOT[channel];
  return slot === undefined ? null : tracksOf(doc).get(nodeId)?.[slot] ?? null;
}

const stored = (node, slot) => {
  switch (slot) {
    case 0: return node.translate?.[0] ?? 0;
    case 1: return node.translate?.[1] ?? 0;
    case 2: return node.rotate ?? 0;
    case 3: return node.scale?.[0] ?? 1;
    case 4: return node.scale?.[1] ?? 1;
    case 5: return node.opacity ?? 1;
    case TRIM_START: return node.trim?.start ?? 0;
    case TRIM_END: return node.trim?.end ?? 1;
    case TRIM_OFFSET: return node.trim?.offset ?? 0;
    default: return null;
  }
};

// A channel's value from a node's binding (see bindingsOf).
function value(node, bound, slot, time) {
  const b = bound === null ? null : bound[slot];
  return b === null ? stored(node, slot) : evaluateAt(b.c, time, b.mode);
}

/**
 * A channel's value at `time`: its track's value, else the node's stored value (raw: opacity is
 * not clamped here). null for an unknown node or channel, and for `path` without a track.
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {string} nodeId
 * @param {string} channel
 * @param {number} time
 * @returns {number | null}
 */
export function channelValue(doc, nodeId, channel, time) {
  const slot = SLOT[channel], scene = sceneOf(doc), k = scene.byId.get(nodeId);
  if (slot === undefined || k === undefined) return null;
  const track = tracksOf(doc).get(nodeId)?.[slot];
  return track && track.keys.length ? valueAt(track, time) : stored(scene.nodes[k], slot);
}

/**
 * Sorted unique times of the keys of all of a node's tracks.
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {string} nodeId
 * @returns {number[]}
 */
export function keyTimes(doc, nodeId) {
  const slots = tracksOf(doc).get(nodeId);
  if (!slots) return [];
  const times = [];
  for (const t of slots) if (t) for (const k of t.keys) times.push(k.time);
  times.sort((a, b) => a - b);
  return times.filter((t, i) => i === 0 || t !== times[i - 1]);
}

/**
 * The point at a fraction of a curve's arc length and the tangent's angle there in degrees.
 * Where the tangent is zero (a Bezier handle on its key) the direction of travel is the limit of
 * the tangent's direction there: that of the second derivative (reversed at a segment's end, where
 * the curve arrives), or of the third when that vanishes too. Exact to rounding, where a short
 * chord lost digits (its length is the square of its parameter step: 0.002° off on a straight
 * segment of 400 units).
 * @param {Curve} curve
 * @param {number} fraction of the length from the start (a closed curve wraps)
 * @returns {{ point: Point, angle: number }} angle: the direction of travel, degrees
 */
export function pathPoint(curve, fraction) {
  const { count, coef } = compile(curve);
  let f = fraction;
  if (curve.closed && count > 0) { if (f < 0 || f > 1) f -= Math.floor(f); } else f = f < 0 ? 0 : f > 1 ? 1 : f;
  if (!(f === f)) f = 0;
  const u = count === 0 ? 0 : uAtLength(curve, f * lengthTable(curve)[count]);
  const point = pointAt(curve, u);
  let [dx, dy] = tangentAt(curve, u);
  if (dx * dx + dy * dy < 1e-24 && count > 0) {
    // The segment and local t of u as evaluate.js locates them (u = 1: the last segment's end).
    const i = u >= 1 ? count - 1 : Math.min(count - 1, Math.floor(u * count)), t = u >= 1 ? 1 : u * count - i, o = 8 * i;
    const s = t === 1 ? -1 : 1;
    dx = s * (6 * coef[o] * t + 2 * coef[o + 1]); dy = s * (6 * coef[o + 4] * t + 2 * coef[o + 5]);
    if (dx * dx + dy * dy < 1e-24) { dx = coef[o]; dy = coef[o + 4]; }
  }
  return { point, angle: (Math.atan2(dy, dx) * 180) / Math.PI };
}

// A node's own channel values at `time` (path applied), as the entry poseAt returns, with its
// local matrix where the world matrix goes.
function localPose(doc, node, bound, time) {
  const pivot = node.pivot ?? ORIGIN;
  const translate = [value(node, bound, 0, time), value(node, bound, 1, time)];
  let rotate = value(node, bound, 2, time);
  const scale = [value(node, bound, 3, time), value(node, bound, 4, time)];
  const o = value(node, bound, 5, time), opacity = o < 0 ? 0 : o > 1 ? 1 : o;
  const path = bound === null ? null : bound[PATH];
  // A path that morphs (a shape track) is followed as it is at this time.
  const followed = path === null ? undefined : curveOf(doc, path.track.curve);
  const curve = followed && curveAt(doc, followed, time);
  if (curve && curve.keys?.length) {
    const { point, angle } = pathPoint(curve, evaluateAt(path.c, time, path.mode));
    const offset = path.track.offset ?? ORIGIN;
    translate[0] = point[0] - pivot[0] + offset[0];
    translate[1] = point[1] - pivot[1] + offset[1];
    if (path.track.orient) rotate += angle;
  }
  const entry = { translate, rotate, scale, opacity, matrix: compose(translate, rotate, scale, pivot), alpha: opacity, visible: !node.hidden };
  // Trim paths (doc/trim.js): only on a node that has them, stored or animated.
  if (node.trim || (bound !== null && (bound[TRIM_START] || bound[TRIM_END] || bound[TRIM_OFFSET]))) {
    entry.trim = { start: value(node, bound, TRIM_START, time), end: value(node, bound, TRIM_END, time), offset: value(node, bound, TRIM_OFFSET, time), mode: node.trim?.mode ?? 'individually' };
  }
  return entry;
}

function put(out, id, entry) {
  if (id === '__proto__') Object.defineProperty(out, id, { value: entry, enumerable: true, writable: true, configurable: true });
  else out[id] = entry;
}

// The time a pose is of, kept on it out of sight of its node ids (a symbol, not enumerable), so
// that what draws a pose draws every curve as it is at that time too (frame.js).
const POSE_TIME = Symbol('time');

/** The time poseAt made a pose for, or undefined. */
export const poseTime = (pose) => pose?.[POSE_TIME];

/**
 * Every node at `time`: { [nodeId]: { translate: [x, y], rotate, scale: [sx, sy], opacity,
 * matrix, alpha, visible } }, `matrix` the world matrix [a, b, c, d, e, f]; poseTime(pose) is `time`.
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {number} time
 * @returns {Record<string, NodePose>}
 */
export function poseAt(doc, time) {
  const scene = sceneOf(doc), { nodes, parent, order } = scene, bind = bindingsOf(doc, scene);
  const n = nodes.length, world = new Array(n), out = {};
  for (let q = 0; q < n; q++) {
    const k = order[q], node = nodes[k], p = parent[k];
    const entry = localPose(doc, node, bind[k], time);
    if (p >= 0) {
      const up = world[p];
      entry.matrix = multiply(up.matrix, entry.matrix);
      entry.alpha *= up.alpha;
      entry.visible = entry.visible && up.visible;
    }
    world[k] = entry;
    put(out, node.id, entry);
  }
  Object.defineProperty(out, POSE_TIME, { value: time });
  return out;
}

/**
 * Whether two poses (poseAt results) put every node in the same place with the same look: the
 * same node ids, matrices, alphas and visibility, exactly. An edit that changes no pose (a key of a
 * curve dragged, with no track reading it) then leaves the pose, and what is drawn from it, alone.
 */
export function samePose(a, b) {
  if (a === b) return true;
  if (!a || !b) return false;
  const ids = Object.keys(a);
  if (ids.length !== Object.keys(b).length) return false;
  for (const id of ids) {
    const p = a[id], q = Object.hasOwn(b, id) ? b[id] : null;
    if (!q || p.alpha !== q.alpha || p.visible !== q.visible || p.opacity !== q.opacity || p.rotate !== q.rotate) return false;
    for (let j = 0; j < 6; j++) if (p.matrix[j] !== q.matrix[j]) return false;
    if (p.translate[0] !== q.translate[0] || p.translate[1] !== q.translate[1] || p.scale[0] !== q.scale[0] || p.scale[1] !== q.scale[1]) return false;
    const x = p.trim, y = q.trim;
    if ((x || y) && (!x || !y || x.start !== y.start || x.end !== y.end || x.offset !== y.offset || x.mode !== y.mode)) return false;
  }
  return true;
}

/**
 * The world matrix of one node at `time` (its ancestors only are evaluated), or null.
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {string} nodeId
 * @param {number} time
 * @returns {Affine | null}
 */
export function worldMatrix(doc, nodeId, time) {
  const scene = sceneOf(doc), { nodes, byId, parent } = scene, bind = bindingsOf(doc, scene);
  let k = byId.get(nodeId);
  if (k === undefined) return null;
  const chain = [];
  for (; k >= 0; k = parent[k]) chain.push(k);
  let m = null;
  for (let q = chain.length - 1; q >= 0; q--) {
    const { matrix } = localPose(doc, nodes[chain[q]], bind[chain[q]], time);
    m = m ? multiply(m, matrix) : matrix;
  }
  return m;
}

/**
 * World positions [x, y] of a node's pivot at every frame time i / fps, i = 0..round(duration fps).
 * @param {import('../doc/types.js').SplineDocument} doc
 * @param {string} nodeId
 * @returns {Point[]}
 */
export function motionPath(doc, nodeId) {
  const { nodes, byId } = sceneOf(doc), k = byId.get(nodeId);
  if (k === undefined) return [];
  const pivot = nodes[k].pivot ?? ORIGIN;
  const fps = doc.animation?.fps ?? 30, frames = Math.round((doc.animation?.duration ?? 0) * fps);
  const out = new Array(frames + 1);
  for (let i = 0; i <= frames; i++) out[i] = apply(worldMatrix(doc, nodeId, i / fps), pivot);
  return out;
}
