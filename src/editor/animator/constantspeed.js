// Constant speed (issue 16): re-time a node's motion so that it travels its motion path at one
// speed, exactly. Pure: doc in, doc out.
//   A path track (value: the fraction of its curve's arc length, so distance = |df| · length)
//   keeps its keys' values (clamped to [0, 1] on an open curve, where the node stops at the end)
//   and gets new times proportional to the distance travelled from the first key, its first and
//   last times kept, linear in between: the fraction then grows at one rate, and the node at one
//   speed along the arc length (src/splines measure.js). Keys that add no distance (a pause) go.
//   A position animation (translate.x / translate.y tracks) cannot be constant in speed as
//   tracks: a piecewise-cubic (x(t), y(t)) of constant speed is a straight line. So its motion
//   path becomes a curve, the exact Bezier pieces of the two tracks over their keyed span
//   (export/timeline-segments.js: every piece is a cubic in its parameter; a Bezier track in both
//   axes with the same handle times shares one parameter), and the node follows it with a linear
//   path track over the same span: the same path, at one speed. A pair of Bezier tracks whose
//   handle times differ has no common cubic parameter: those pieces are fitted (cubic Hermite
//   pieces with the exact slopes, halved until within 1e-9 of the path's size) and the result
//   says so. Stepped (held) motion jumps and has no speed: it is refused, as is a node that does
//   not move. Where the issue is silent this follows After Effects' "Rove across time", which
//   re-times position keys to a constant speed along the spatial path.
import { cover, splitPieceAtTime, piecesValue } from '../../anim/export/timeline-segments.js';
import { length as arcLength, classify, makeKey } from '../../splines/index.js';
import { newCurveId } from '../../doc/document.js';
import { newTrackId, trackOf } from '../../doc/tracks.js';
import { nodeById } from '../../doc/nodes.js';

const third = 1 / 3;
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];

/**
 * `doc` with node `nodeId` moving at constant speed: { doc, kind: 'path' | 'position', length,
 * span: [from, to], exact }. Throws a RangeError saying why when it cannot.
 */
export function constantSpeed(doc, nodeId) {
  const node = nodeById(doc, nodeId);
  if (!node) throw new RangeError(`there is no node ${JSON.stringify(nodeId)}`);
  const path = trackOf(doc, nodeId, 'path');
  if (path) return retimePath(doc, node, path);
  const tx = trackOf(doc, nodeId, 'translate.x'), ty = trackOf(doc, nodeId, 'translate.y');
  const moving = [tx, ty].filter((t) => t && t.keys.length >= 2);
  if (!moving.length) throw new RangeError(`"${node.name}" has no position animation to re-time (keys of Position x or y, or a path track)`);
  return retimePosition(doc, node, tx, ty, moving);
}

// ---- path tracks --------------------------------------------------------------------------

function retimePath(doc, node, track) {
  const curve = doc.curves.find((c) => c.id === track.curve);
  const L = curve ? arcLength(curve) : 0;
  if (!(L > 0)) throw new RangeError(`the path of "${node.name}" has no length to move along`);
  const keys = track.keys;
  if (keys.length < 2) throw new RangeError(`"${node.name}" has one path key: it does not move`);
  const clamp = (f) => (curve.closed ? f : Math.min(1, Math.max(0, f)));
  // Distances from the first key (in fractions of the path), pauses dropped.
  const kept = [{ value: clamp(keys[0].value), s: 0 }];
  for (let i = 1; i < keys.length; i++) {
    const v = clamp(keys[i].value), d = Math.abs(v - kept[kept.length - 1].value);
    if (d > 0) kept.push({ value: v, s: kept[kept.length - 1].s + d });
  }
  if (kept.length < 2) throw new RangeError(`"${node.name}" stays in one place on its path: there is no speed to make constant`);
  const t0 = keys[0].time, t1 = keys[keys.length - 1].time, total = kept[kept.length - 1].s;
  const out = kept.map(({ value, s }, i) => ({
    time: i === kept.length - 1 ? t1 : t0 + ((t1 - t0) * s) / total, value: value + 0, continuity: 'C0',
  }));
  const next = { ...track, type: 'linear', keys: out };
  delete next.timing; delete next.parameterization;
  return { doc: putTrack(doc, track.id, next), kind: 'path', length: total * L, span: [t0, t1], exact: true };
}

// ---- position (translate) tracks ------------------------------------------------------------

function retimePosition(doc, node, tx, ty, moving) {
  const from = Math.min(...moving.map((t) => t.keys[0].time)), to = Math.max(...moving.map((t) => t.keys[t.keys.length - 1].time));
  const stored = node.translate ?? [0, 0], pivot = node.pivot ?? [0, 0];
  // Each axis as exact pieces over [from, to] (a missing or one-key track: a constant).
  const axis = (t, k) => {
    if (!t || t.keys.length < 2) {
      const v = t ? t.keys[0].value : stored[k];
      return [{ t0: from, t1: to, v0: v, v1: v, x1: from + (to - from) * third, y1: v, x2: to - (to - from) * third, y2: v }];
    }
    const r = cover(t, from, to, { maxPieces: 400000 });
    if (!r) throw new RangeError(`the ${t.channel} track of "${node.name}" repeats too often to follow`);
    return r.pieces;
  };
  const px = axis(tx, 0), py = axis(ty, 1);
  for (const [pieces, t] of [[px, tx], [py, ty]]) {
    if (pieces.some((p) => p.hold)) throw new RangeError(`the ${t.channel} track of "${node.name}" steps (it jumps from key to key): a jump has no speed to make constant`);
  }
  // Every breakpoint of either axis: the pieces of both, cut to common intervals.
  const cuts = [...new Set([...px, ...py].flatMap((p) => [p.t0, p.t1]))].sort((a, b) => a - b);
  const bez = [];
  let exact = true, ix = 0, iy = 0;
  for (let c = 0; c + 1 < cuts.length; c++) {
    const u = cuts[c], v = cuts[c + 1];
    if (!(v > u)) continue;
    while (ix < px.length - 1 && px[ix].t1 <= u) ix++;
    while (iy < py.length - 1 && py[iy].t1 <= u) iy++;
    const a = within(px[ix], u, v), b = within(py[iy], u, v);
    const pieces = join2d(a, b, pivot);
    if (!pieces) { exact = false; bez.push(...fitted(px, py, u, v, pivot)); } else bez.push(pieces);
  }
  // Pauses (no distance) drop out of the path: at constant speed the node never stands still.
  const path = bez.filter((p) => p.some((q) => q[0] !== p[0][0] || q[1] !== p[0][1]));
  if (!path.length) throw new RangeError(`"${node.name}" does not move: there is no speed to make constant`);
  const curve = {
    id: newCurveId(doc), name: `${node.name} motion path`.slice(0, 200), type: 'bezier', closed: false, hidden: true,
    keys: chainKeys(path), style: { stroke: '#db2777', fill: 'none', width: 1 },
  };
  const L = arcLength(curve);
  if (!(L > 0)) throw new RangeError(`"${node.name}" does not move: there is no speed to make constant`);
  const track = {
    id: newTrackId(doc), node: node.id, channel: 'path', type: 'linear', extrapolate: 'hold', curve: curve.id, orient: false, offset: [0, 0],
    keys: [{ time: from, value: 0, continuity: 'C0' }, { time: to, value: 1, continuity: 'C0' }],
  };
  const tracks = doc.animation.tracks.filter((t) => t !== tx && t !== ty);
  tracks.push(track);
  return {
    doc: { ...doc, curves: [...doc.curves, curve], animation: { ...doc.animation, tracks } },
    kind: 'position', length: L, span: [from, to], exact, curveId: curve.id,
  };
}

/** The piece p cut to [u, v] (which lies within it). */
function within(p, u, v) {
  let q = p;
  if (q.t0 < u) q = splitPieceAtTime(q, u)[1];
  if (q.t1 > v) q = splitPieceAtTime(q, v)[0];
  return q;
}

const linearTime = (p) => {
  const h = p.t1 - p.t0;
  return Math.abs((p.x1 - p.t0) / h - third) < 1e-12 && Math.abs((p.x2 - p.t0) / h - 2 * third) < 1e-12;
};
const sameTime = (a, b) => Math.abs(a.x1 - b.x1) <= 1e-12 * Math.max(1, Math.abs(a.x1)) && Math.abs(a.x2 - b.x2) <= 1e-12 * Math.max(1, Math.abs(a.x2));

// The 2-D Bezier piece of two axis pieces over one interval when they share a cubic parameter
// (both linear in time, or the same time controls), else null.
function join2d(a, b, pivot) {
  if (!((linearTime(a) && linearTime(b)) || sameTime(a, b))) return null;
  return [[a.v0, b.v0], [a.y1, b.y1], [a.y2, b.y2], [a.v1, b.v1]].map(([x, y]) => [x + pivot[0], y + pivot[1]]);
}

// Cubic Hermite pieces in time through the exact values and slopes, halved until within 1e-9 of
// the path's size (or 2^12 pieces).
function fitted(px, py, u, v, pivot) {
  const at = (t) => [piecesValue(px, t) + pivot[0], piecesValue(py, t) + pivot[1]];
  const slope = (t, h) => { const a = at(t - h), b = at(t + h); return [(b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h)]; };
  const out = [];
  const size = Math.max(1, ...[u, (u + v) / 2, v].map((t) => Math.hypot(...at(t))));
  const piece = (a, b, depth) => {
    const h = b - a, P0 = at(a), P3 = at(b), e = h * 1e-6;
    const d0 = slope(a + e, e), d3 = slope(b - e, e);
    const bz = [P0, [P0[0] + (h * d0[0]) / 3, P0[1] + (h * d0[1]) / 3], [P3[0] - (h * d3[0]) / 3, P3[1] - (h * d3[1]) / 3], P3];
    let worst = 0;
    for (let q = 1; q < 8; q++) {
      const s = q / 8, m = 1 - s, w = [m * m * m, 3 * m * m * s, 3 * m * s * s, s * s * s], want = at(a + s * h);
      worst = Math.max(worst, Math.hypot(w.reduce((acc, k, i) => acc + k * bz[i][0], 0) - want[0], w.reduce((acc, k, i) => acc + k * bz[i][1], 0) - want[1]));
    }
    if (worst <= 1e-9 * size || depth >= 12) { out.push(bz); return; }
    piece(a, (a + b) / 2, depth + 1); piece((a + b) / 2, b, depth + 1);
  };
  piece(u, v, 0);
  return out;
}

/** Bezier keys through a chain of pieces (each starting where the last ended). */
function chainKeys(pieces) {
  const keys = [];
  pieces.forEach((b, j) => {
    const hOut = sub(b[1], b[0]), hIn = j > 0 ? sub(pieces[j - 1][2], b[0]) : [-hOut[0], -hOut[1]];
    keys.push(makeKey('bezier', b[0], hIn, hOut, j > 0 ? classify(hIn, hOut, 1e-9) : 'C1'));
  });
  const last = pieces[pieces.length - 1], hIn = sub(last[2], last[3]);
  keys.push(makeKey('bezier', last[3], hIn, [-hIn[0], -hIn[1]], 'C1'));
  return keys;
}

function putTrack(doc, id, next) {
  return { ...doc, animation: { ...doc.animation, tracks: doc.animation.tracks.map((t) => (t.id === id ? next : t)) } };
}
