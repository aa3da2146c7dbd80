// A node's position animation as a path and back: After Effects' spatial path. Pure commands,
// doc -> { doc, ... }, throwing RangeError with a message for the person.
//   positionToPath: the translate.x / translate.y tracks become a new Bezier curve through the
//     positions at their key times (the pivot's path in the parent's space, fitted span by span
//     to the motion between the keys within `tolerance`) and a path track whose progress keys sit
//     at the key times at those positions' fractions of the curve's arc length. Between keys the
//     progress is a cubic in time (a Bezier segment, handles at the thirds of the span) fitted by
//     least squares to the distance travelled, so easing in the position tracks is kept as
//     closely as a cubic can; the largest distance between the old and the new motion at any
//     frame is reported. The position tracks are replaced (the node's stored translate stays).
//     For a child node the curve goes into a new node under the same parent with no transform
//     of its own (as a Blender path object parented beside the one that follows it), so it is
//     drawn where the motion is; a root node's curve is a free curve.
//   pathToPosition: a path track becomes translate.x / translate.y keys (and rotate keys when it
//     orients the node): at the path track's key times, linear, when that reproduces the motion
//     at every frame within `tolerance`; otherwise a key at every frame. Which one is reported.
import { trackOf, newTrackId, SAME_TIME } from '../../doc/tracks.js';
import { nodeById, makeNode } from '../../doc/nodes.js';
import { createCurve } from '../../doc/commands.js';
import { channelValue, pathPoint, valueAt } from '../../anim/index.js';
import { lengthTable } from '../../splines/index.js';
import { fitStroke } from '../../splines/sketch.js';

export const PATH_STYLE = Object.freeze({ stroke: '#7c3aed', fill: 'none', width: 1.5 });
const ALIGN_DEG = 3; // joints of the fitted path kinked by less than this become aligned (G1)

/** Sorted key times of the node's position tracks, keys within SAME_TIME as one. */
function positionTimes(doc, nodeId) {
  const times = [];
  for (const ch of ['translate.x', 'translate.y']) for (const k of trackOf(doc, nodeId, ch)?.keys ?? []) times.push(k.time);
  times.sort((a, b) => a - b);
  return times.filter((t, i) => i === 0 || t - times[i - 1] > SAME_TIME);
}

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** The node's pivot in its parent's space at `time`, from its own position channels. */
const pivotAt = (doc, node, time) => [channelValue(doc, node.id, 'translate.x', time) + node.pivot[0], channelValue(doc, node.id, 'translate.y', time) + node.pivot[1]];

/** `in` and `out` of a joint made exactly aligned (keeping their lengths) when nearly so. */
function alignJoint(key) {
  const a = [key.p[0] - key.in[0], key.p[1] - key.in[1]], b = [key.out[0] - key.p[0], key.out[1] - key.p[1]];
  const la = Math.hypot(...a), lb = Math.hypot(...b);
  if (!(la > 0 && lb > 0)) return { ...key, continuity: 'C0' };
  const turn = Math.abs(Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])) * 180 / Math.PI;
  if (turn > ALIGN_DEG) return { ...key, continuity: 'C0' };
  let d = [a[0] / la + b[0] / lb, a[1] / la + b[1] / lb];
  const l = Math.hypot(...d);
  d = [d[0] / l, d[1] / l];
  return { p: key.p, in: [key.p[0] - d[0] * la, key.p[1] - d[1] * la], out: [key.p[0] + d[0] * lb, key.p[1] + d[1] * lb], continuity: 'G1' };
}

/** Least-squares middle values (y1, y2) of a cubic Bezier in tau from y0 to y3 through samples [tau, y]. */
function fitCubic(y0, y3, samples) {
  let a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
  for (const [u, y] of samples) {
    const v = 1 - u, b0 = v * v * v, b1 = 3 * v * v * u, b2 = 3 * v * u * u, b3 = u * u * u;
    const rest = y - b0 * y0 - b3 * y3;
    a11 += b1 * b1; a12 += b1 * b2; a22 += b2 * b2; r1 += b1 * rest; r2 += b2 * rest;
  }
  const det = a11 * a22 - a12 * a12;
  if (!(Math.abs(det) > 1e-12 * Math.max(1, a11 * a22))) return [y0 + (y3 - y0) / 3, y0 + (2 * (y3 - y0)) / 3];
  return [(r1 * a22 - r2 * a12) / det, (a11 * r2 - a12 * r1) / det];
}

/**
 * The node's position tracks as a path track along a new curve. Returns { doc, curveId, nodeId:
 * the node holding the curve or null, keys: position key times, curveKeys, maxError }.
 */
export function positionToPath(doc, nodeId, { tolerance = 0.1 } = {}) {
  const node = nodeById(doc, nodeId);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
  if (trackOf(doc, nodeId, 'path')) throw new RangeError(`"${node.name}" already follows a path (Path to position turns it back into position keys)`);
  const times = positionTimes(doc, nodeId);
  if (times.length < 2) throw new RangeError(`"${node.name}" needs position keys at two times at least to make a path (it has ${times.length ? 'one' : 'none'})`);
  const fps = doc.animation.fps;
  // Each span between key times, sampled densely (4 samples a frame, 8 to 400 a span) and fitted.
  const keys = [], keyIndex = [], spans = [];
  const start = pivotAt(doc, node, times[0]);
  keys.push({ p: start, in: start.slice(), out: start.slice(), continuity: 'C0' });
  keyIndex.push(0);
  for (let i = 0; i + 1 < times.length; i++) {
    const t0 = times[i], t1 = times[i + 1];
    const m = Math.max(8, Math.min(400, Math.ceil((t1 - t0) * fps * 4)));
    const samples = [];
    for (let j = 0; j <= m; j++) samples.push(pivotAt(doc, node, t0 + ((t1 - t0) * j) / m));
    samples[0] = keys[keys.length - 1].p; // the key of the span before: the spans meet exactly
    // Distance travelled along the samples, for the progress fit.
    const run = [0];
    for (let j = 1; j <= m; j++) run.push(run[j - 1] + dist(samples[j - 1], samples[j]));
    spans.push({ t0, t1, m, run });
    const fit = run[m] > tolerance * 1e-6 ? fitStroke(samples, { tolerance }).keys : [];
    if (fit.length < 2) { keyIndex.push(keys.length - 1); continue; } // the node rests: no new key
    const last = keys[keys.length - 1];
    keys[keys.length - 1] = { ...last, out: fit[0].out };
    for (let j = 1; j < fit.length; j++) keys.push(fit[j]);
    keys[keys.length - 1] = { ...keys[keys.length - 1], p: samples[m] };
    keyIndex.push(keys.length - 1);
  }
  if (keys.length < 2) throw new RangeError(`"${node.name}" stays in one place between its position keys: there is no path to make`);
  for (const i of keyIndex.slice(1, -1)) keys[i] = alignJoint(keys[i]);
  const made = createCurve(doc, { type: 'bezier', name: `Path of ${node.name}`, keys, style: PATH_STYLE });
  let out = made.doc, holder = null;
  const curve = out.curves.find((c) => c.id === made.id);
  if (node.parent) {
    const r = makeNode(out, [made.id], { name: `Path of ${node.name}`, parent: node.parent });
    out = r.doc; holder = r.id;
  }
  // Progress: the fraction of arc length at each key's position, a fitted cubic between.
  const table = lengthTable(curve), total = table[table.length - 1];
  const f = keyIndex.map((k) => table[k] / total);
  const pk = times.map((time, i) => ({ time, value: f[i], in: [time, f[i]], out: [time, f[i]], continuity: 'C0' }));
  spans.forEach((s, i) => {
    const h = s.t1 - s.t0, a = f[i], b = f[i + 1], len = s.run[s.m];
    const samples = s.run.map((r, j) => [j / s.m, len > 0 ? a + ((b - a) * r) / len : a]);
    const [y1, y2] = len > 0 ? fitCubic(a, b, samples) : [a, a];
    pk[i].out = [s.t0 + h / 3, y1];
    pk[i + 1].in = [s.t1 - h / 3, y2];
  });
  const tx = trackOf(doc, nodeId, 'translate.x'), ty = trackOf(doc, nodeId, 'translate.y');
  const modes = [tx, ty].filter(Boolean).map((t) => t.extrapolate);
  const track = {
    id: newTrackId(out), node: nodeId, channel: 'path', type: 'bezier', extrapolate: modes.every((m) => m === modes[0]) ? modes[0] : 'hold',
    curve: made.id, orient: false, offset: [0, 0], keys: pk,
  };
  const tracks = out.animation.tracks.filter((t) => t !== tx && t !== ty);
  tracks.push(track);
  out = { ...out, animation: { ...out.animation, tracks } };
  // How far the new motion is from the old, at every frame of the keyed span.
  let maxError = 0;
  for (let i = Math.ceil(times[0] * fps - 1e-9); i / fps <= times[times.length - 1] + 1e-9; i++) {
    const t = i / fps, was = pivotAt(doc, node, t), now = pathPoint(curve, valueAt(track, t)).point;
    maxError = Math.max(maxError, dist(was, now));
  }
  return { doc: out, curveId: made.id, nodeId: holder, keys: times.length, curveKeys: keys.length, maxError };
}

/** The node's translate (and orient's rotation) from its path track at `time`. */
function pathPose(doc, node, path, curve, time) {
  const { point, angle } = pathPoint(curve, valueAt(path, time));
  const rotate = path.orient ? channelValue(doc, node.id, 'rotate', time) + angle : null;
  const [ox, oy] = path.offset ?? [0, 0];
  return { x: point[0] - node.pivot[0] + ox, y: point[1] - node.pivot[1] + oy, rotate };
}

/** Linear keys of one channel at `times` with `values` (angles unwrapped to run continuously). */
function linearKeys(times, values, unwrap = false) {
  const out = [];
  for (let i = 0; i < times.length; i++) {
    let v = values[i];
    if (unwrap && i > 0) v += 360 * Math.round((out[i - 1].value - v) / 360);
    out.push({ time: times[i], value: v + 0, continuity: 'C0' });
  }
  return out;
}

/**
 * The node's path track as position keys. Returns { doc, mode: 'keys' | 'frames', count (keys
 * per channel), rotated (orient became rotate keys), maxError (at the frames, document units) }.
 */
export function pathToPosition(doc, nodeId, { tolerance = 0.05 } = {}) {
  const node = nodeById(doc, nodeId);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
  const path = trackOf(doc, nodeId, 'path');
  if (!path) throw new RangeError(`"${node.name}" follows no path`);
  const curve = doc.curves.find((c) => c.id === path.curve);
  const { fps, duration } = doc.animation, frames = Math.round(duration * fps);
  const frameTimes = Array.from({ length: frames + 1 }, (_, i) => i / fps);
  const truth = frameTimes.map((t) => pathPose(doc, node, path, curve, t));
  // Keys at the path's own key times, if linear keys there reproduce every frame.
  const keyTimes = path.keys.map((k) => k.time);
  const at = keyTimes.map((t) => pathPose(doc, node, path, curve, t));
  const trial = (values, unwrap = false) => ({ type: 'linear', extrapolate: path.extrapolate, keys: linearKeys(keyTimes, values, unwrap) });
  const cand = { x: trial(at.map((p) => p.x)), y: trial(at.map((p) => p.y)), rotate: path.orient ? trial(at.map((p) => p.rotate), true) : null };
  let worst = 0, worstTurn = 0;
  truth.forEach((p, i) => {
    const t = frameTimes[i];
    worst = Math.max(worst, Math.hypot(valueAt(cand.x, t) - p.x, valueAt(cand.y, t) - p.y));
    if (cand.rotate) { const d = valueAt(cand.rotate, t) - p.rotate; worstTurn = Math.max(worstTurn, Math.abs(d - 360 * Math.round(d / 360))); }
  });
  const fits = keyTimes.length >= 1 && worst <= tolerance && worstTurn <= tolerance;
  const times = fits ? keyTimes : frameTimes;
  const poses = fits ? at : truth;
  const mode = fits ? 'keys' : 'frames';
  const channels = [['translate.x', poses.map((p) => p.x), false], ['translate.y', poses.map((p) => p.y), false]];
  if (path.orient) channels.push(['rotate', poses.map((p) => p.rotate), true]);
  let out = { ...doc, animation: { ...doc.animation, tracks: doc.animation.tracks.filter((t) => t !== path) } };
  for (const [channel, values, unwrap] of channels) {
    const old = trackOf(out, nodeId, channel);
    const track = { id: old?.id ?? newTrackId(out), node: nodeId, channel, type: 'linear', extrapolate: fits ? path.extrapolate : 'hold', keys: linearKeys(times, values, unwrap) };
    const tracks = old ? out.animation.tracks.map((t) => (t === old ? track : t)) : [...out.animation.tracks, track];
    out = { ...out, animation: { ...out.animation, tracks } };
  }
  return { doc: out, mode, count: times.length, rotated: !!path.orient, maxError: fits ? worst : 0 };
}
