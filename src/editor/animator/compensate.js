// Keeping a node's picture while what places it changes, at every time the tracks allow:
//   reparent   a new parent, as Blender's "keep transform" and After Effects' parenting do: the
//              local transform L(t) becomes C · L(t), C = inv(P_new(now)) · P_old(now) from the
//              two parents' world matrices at the playhead, keys included (AE converts every key
//              into the new parent's space with the parent as it is at the current time);
//   movePivot  a new pivot p' (AE's Pan Behind, which offsets every position key): translate
//              becomes t + (R(r) S(s) - I)(p' - p) at every time.
// With L = T(t) T(p) R(r) S(s) T(-p) and C = [C_lin | c]:
//   C L = T(C_lin (t + p) + c - p) · (C_lin R(r) S(s)) · T(-p), so
//   translate' = C_lin t + (c + C_lin p - p)              linear in the translate tracks;
//   C_lin = k R(θ) (a similarity):  rotate' = θ + r, scale' = k s; with a mirror F,
//            k R(θ) F R(r) S(s) = k R(θ - r) S(sx, -sy);
//   otherwise C_lin R(r) S(s) = R(ρ) [[n1, κ], [0, n2]] (QR): the skew κ cannot be held by a node
//            (said), ρ, n1 and n2 are kept; with r constant they are constants times the scale
//            tracks (exact), with r animated they are resampled.
// Each output channel is a plan: a linear combination of channels plus a constant, or a function
// of time; plans read the document as it was (resample.js says when that is exact). Pure.
import { setParent, setNodeProps, nodeById } from '../../doc/nodes.js';
import { poseAt, trackFor, valueAt } from '../../anim/index.js';
import { cosSin } from '../../anim/matrix.js';
import { invertAffine, multiplyAffine } from '../../splines/index.js';
import { sameStructure, combineTracks, resampleTrack, pieceTimes } from './resample.js';

const TOL = { 'translate.x': 1e-3, 'translate.y': 1e-3, rotate: 1e-3, 'scale.x': 1e-6, 'scale.y': 1e-6, opacity: 1e-6 };
const LABEL = { 'translate.x': 'Position x', 'translate.y': 'Position y', rotate: 'Rotation', 'scale.x': 'Scale x', 'scale.y': 'Scale y', opacity: 'Opacity' };
const deg = (rad) => (rad * 180) / Math.PI;
const wrap180 = (a) => a - 360 * Math.round(a / 360);

const stored = (node, ch) => ({
  'translate.x': node.translate[0], 'translate.y': node.translate[1], rotate: node.rotate,
  'scale.x': node.scale[0], 'scale.y': node.scale[1], opacity: node.opacity,
})[ch];
const animatedTrack = (doc, id, ch) => { const t = trackFor(doc, id, ch); return t && t.keys.length ? t : null; };

// One plan -> { value } (a constant: the stored value) or { track, added, worst, resampled }.
function runPlan(doc, node, plan, time) {
  const existing = animatedTrack(doc, node.id, plan.out);
  const as = { id: existing?.id, node: node.id, channel: plan.out };
  const outType = !existing || existing.type === 'bezier' ? 'bezier' : 'hermite';
  const duration = doc.animation.duration;
  const tol = TOL[plan.out];
  const sample = (f, tracks) => {
    let times = pieceTimes(tracks, duration);
    if (time > times[0] && time < times[times.length - 1] && !times.includes(time)) times = [...times, time].sort((a, b) => a - b);
    if (tracks.every((t) => t.type === 'step')) {
      return { track: { ...as, type: 'step', extrapolate: 'hold', keys: times.map((x) => ({ time: x, value: f(x) + 0, continuity: 'C0' })) }, added: 0, worst: 0, resampled: true };
    }
    const r = resampleTrack(f, times, { type: outType, tol, as });
    return { ...r, resampled: true };
  };
  if (plan.fn) {
    const deps = plan.deps.map((ch) => animatedTrack(doc, node.id, ch)).filter(Boolean);
    if (!deps.length) return { value: plan.fn(time) };
    return sample(plan.fn, deps);
  }
  let constant = plan.beta;
  const parts = [];
  for (const [ch, w] of plan.sources) {
    if (w === 0) continue;
    const t = animatedTrack(doc, node.id, ch);
    if (t) parts.push({ track: t, w }); else constant += w * stored(node, ch);
  }
  if (!parts.length) return { value: constant + 0 };
  if (parts.every((p) => sameStructure(p.track, parts[0].track))) return { track: combineTracks(parts, constant, as), added: 0, worst: 0 };
  return sample((x) => { let v = constant; for (const { track, w } of parts) v += w * valueAt(track, x); return v; }, parts.map((p) => p.track));
}

/**
 * Runs `plans` for node `nodeId` against `from` (the document as it was) and writes the results
 * into `doc`: constants as the node's stored values (a track of that channel removed), tracks in
 * place of the channel's track (same id) or added. Returns { doc, notes }.
 */
function writePlans(from, doc, nodeId, plans, time) {
  const node = nodeById(from, nodeId);
  const results = plans.map((p) => ({ plan: p, r: runPlan(from, node, p, time) }));
  const tracks = doc.animation.tracks.slice();
  const used = new Set(tracks.map((t) => t.id));
  const fresh = () => { let k = 1; while (used.has(`t${k}`)) k++; used.add(`t${k}`); return `t${k}`; };
  const now = nodeById(doc, nodeId);
  const props = { translate: now.translate.slice(), scale: now.scale.slice() };
  const notes = [];
  for (const { plan, r } of results) {
    const at = tracks.findIndex((t) => t.node === nodeId && t.channel === plan.out);
    if (r.value !== undefined) {
      if (plan.out === 'translate.x') props.translate[0] = r.value;
      else if (plan.out === 'translate.y') props.translate[1] = r.value;
      else if (plan.out === 'scale.x') props.scale[0] = r.value;
      else if (plan.out === 'scale.y') props.scale[1] = r.value;
      else props[plan.out] = r.value;
      if (at >= 0) tracks.splice(at, 1);
      continue;
    }
    const track = { ...r.track, id: at >= 0 ? tracks[at].id : fresh(), node: nodeId, channel: plan.out };
    if (at >= 0) tracks[at] = track; else tracks.push(track);
    if (r.resampled) notes.push({ channel: plan.out, added: r.added, worst: r.worst, exact: r.worst <= TOL[plan.out] });
  }
  if (props.opacity !== undefined) props.opacity = Math.min(1, Math.max(0, props.opacity));
  let out = { ...doc, animation: { ...doc.animation, tracks } };
  out = setNodeProps(out, nodeId, props);
  return { doc: out, notes };
}

/** The rotation, scale (and opacity) plans for a constant linear map `L` applied to a node. */
function linearPlans(from, node, L, notes) {
  const [a, b, c, d] = L;
  const n1 = Math.hypot(a, b), n2 = Math.hypot(c, d), det = a * d - b * c;
  const similar = Math.abs(n1 - n2) <= 1e-12 * Math.max(n1, n2) && Math.abs(a * c + b * d) <= 1e-12 * n1 * n2;
  const rotating = !!animatedTrack(from, node.id, 'rotate');
  if (similar) {
    const theta = deg(Math.atan2(b, a)), mirror = det < 0;
    return [
      { out: 'rotate', sources: [['rotate', mirror ? -1 : 1]], beta: theta },
      { out: 'scale.x', sources: [['scale.x', n1]], beta: 0 },
      { out: 'scale.y', sources: [['scale.y', mirror ? -n1 : n1]], beta: 0 },
    ];
  }
  const qr = (r, sx, sy) => {
    const [cs, sn] = cosSin(r);
    const M = multiplyAffine(L, [cs * sx, sn * sx, -sn * sy, cs * sy, 0, 0]);
    const flip = sx < 0 ? -1 : 1, len = flip * Math.hypot(M[0], M[1]);
    const rho = deg(Math.atan2(flip * M[1], flip * M[0]));
    const m2 = Math.hypot(M[2], M[3]);
    const skew = len && m2 ? 90 - deg(Math.acos(Math.max(-1, Math.min(1, (M[0] * M[2] + M[1] * M[3]) / (Math.abs(len) * m2))))) : 0;
    return { rotate: r + wrap180(rho - r), sx: len, sy: (M[0] * M[3] - M[1] * M[2]) / (len || 1), skew };
  };
  const r0 = stored(node, 'rotate');
  if (!rotating) {
    // With r constant, N = L R(r0) is constant and N S(s) = R(ρ) [[n1 sx, ·], [0, n2 sy]].
    const q = qr(r0, 1, 1);
    if (Math.abs(q.skew) > 1e-9) notes.push({ skew: q.skew });
    return [
      { out: 'rotate', sources: [], beta: q.rotate },
      { out: 'scale.x', sources: [['scale.x', q.sx]], beta: 0 },
      { out: 'scale.y', sources: [['scale.y', q.sy]], beta: 0 },
    ];
  }
  const at = (x) => {
    const v = (ch) => { const t = animatedTrack(from, node.id, ch); return t ? valueAt(t, x) : stored(node, ch); };
    return qr(v('rotate'), v('scale.x'), v('scale.y'));
  };
  notes.push({ skewAnimated: true });
  const deps = ['rotate', 'scale.x', 'scale.y'];
  return [
    { out: 'rotate', fn: (x) => at(x).rotate, deps },
    { out: 'scale.x', fn: (x) => at(x).sx, deps },
    { out: 'scale.y', fn: (x) => at(x).sy, deps },
  ];
}

/**
 * The node's local transform L(t) replaced by C · L(t) at every time (C a 2-D affine matrix), its
 * opacity multiplied by `alpha`: { doc, notes }. Notes: { channel, added, worst, exact } per
 * resampled channel, { skew } / { skewAnimated } where a skew was dropped, { path } when a path
 * track places the node under a turned or scaled change (its offset keeps the position at `time`
 * only), { clamped } for opacity past 1.
 */
export function applyToNode(doc, nodeId, C, { time = 0, alpha = 1, into = doc } = {}) {
  const node = nodeById(doc, nodeId);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
  const notes = [];
  const [a, b, c, d, e, f] = C, [px, py] = node.pivot;
  const plans = [];
  const path = animatedTrack(doc, nodeId, 'path');
  let offset = null;
  if (path) {
    // The path places the pivot (translate = point - pivot + offset, the curve read in the
    // parent's space): the offset takes the position's change at `time`. Exact at every time when
    // C only translates; otherwise the path itself is seen through the new parent (said).
    const [tx, ty] = poseAt(doc, time)[nodeId].translate, o = path.offset ?? [0, 0];
    offset = [o[0] + a * (tx + px) + c * (ty + py) + e - px - tx, o[1] + b * (tx + px) + d * (ty + py) + f - py - ty];
    if (!(a === 1 && b === 0 && c === 0 && d === 1)) notes.push({ path: true });
  } else {
    plans.push({ out: 'translate.x', sources: [['translate.x', a], ['translate.y', c]], beta: e + a * px + c * py - px });
    plans.push({ out: 'translate.y', sources: [['translate.x', b], ['translate.y', d]], beta: f + b * px + d * py - py });
  }
  plans.push(...linearPlans(doc, node, C, notes));
  if (alpha !== 1) {
    plans.push({ out: 'opacity', sources: [['opacity', alpha]], beta: 0 });
    const t = animatedTrack(doc, nodeId, 'opacity');
    if ((t ? Math.max(...t.keys.map((k) => k.value)) : node.opacity) * alpha > 1 + 1e-12) notes.push({ clamped: true });
  }
  const r = writePlans(doc, into, nodeId, plans, time);
  return { doc: offset ? withPathOffset(r.doc, nodeId, offset) : r.doc, notes: [...notes, ...r.notes] };
}

/** The document with node `nodeId`'s path track moved by `offset` (its `offset` replaced). */
function withPathOffset(doc, nodeId, offset) {
  const tracks = doc.animation.tracks.map((t) => (t.node === nodeId && t.channel === 'path' ? { ...t, offset: [offset[0] + 0, offset[1] + 0] } : t));
  return { ...doc, animation: { ...doc.animation, tracks } };
}

/**
 * Makes `parentId` (null: the top level) the parent of node `id`. keep: the node is drawn where it
 * is at `time` (its transform and keys recomputed, see applyToNode), else its own values are
 * kept and it moves with its new parent. Throws RangeError for a cycle or an unknown node.
 * Returns { doc, notes, kept } (kept false when keeping was asked but impossible: a parent
 * scaled to nothing, or hidden, at that time; notes say so).
 */
export function reparent(doc, id, parentId, { time = 0, keep = true } = {}) {
  const moved = setParent(doc, id, parentId ?? null);
  const node = nodeById(doc, id);
  if (moved === doc || !keep) return { doc: moved, notes: [], kept: false };
  const pose = poseAt(doc, time);
  const I = [1, 0, 0, 1, 0, 0];
  const from = node.parent && pose[node.parent] ? pose[node.parent] : { matrix: I, alpha: 1 };
  const to = parentId && pose[parentId] ? pose[parentId] : { matrix: I, alpha: 1 };
  const inv = invertAffine(to.matrix);
  if (!inv) return { doc: moved, notes: [{ singular: true }], kept: false };
  const alpha = to.alpha > 0 ? from.alpha / to.alpha : 1;
  const notes = to.alpha > 0 ? [] : [{ transparent: true }];
  const r = applyToNode(doc, id, multiplyAffine(inv, from.matrix), { time, alpha, into: moved });
  return { doc: r.doc, notes: [...notes, ...r.notes], kept: true };
}

/**
 * Moves node `id`'s pivot to `pivot` (its own coordinates) without moving its picture at any time
 * where that is possible: translate' = t + (R(r) S(s) - I)(p' - p), exact (an offset, or a linear
 * combination of its tracks) while the rotation is not animated, resampled within 0.001 units
 * when it is. Returns { doc, notes } (notes as applyToNode's).
 */
export function movePivot(doc, id, pivot, { time = 0 } = {}) {
  const node = nodeById(doc, id);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(id)}`);
  const dx = pivot[0] - node.pivot[0], dy = pivot[1] - node.pivot[1];
  const moved = setNodeProps(doc, id, { pivot });
  if (dx === 0 && dy === 0) return { doc: moved, notes: [] };
  const path = animatedTrack(doc, id, 'path');
  if (path) {
    // translate = point - p + offset: the offset takes R S (p' - p), a constant unless the node
    // turns or scales over time (its rotation, its scale or orient-to-path animated): then it is
    // kept at `time` and said.
    const pose = poseAt(doc, time)[id];
    const [cs, sn] = cosSin(pose.rotate), [sx, sy] = pose.scale, o = path.offset ?? [0, 0];
    const offset = [o[0] + cs * sx * dx - sn * sy * dy, o[1] + sn * sx * dx + cs * sy * dy];
    const turning = path.orient || ['rotate', 'scale.x', 'scale.y'].some((ch) => animatedTrack(doc, id, ch));
    return { doc: withPathOffset(moved, id, offset), notes: turning ? [{ pathTurns: true }] : [] };
  }
  let plans;
  if (!animatedTrack(doc, id, 'rotate')) {
    const [cs, sn] = cosSin(node.rotate);
    plans = [
      { out: 'translate.x', sources: [['translate.x', 1], ['scale.x', cs * dx], ['scale.y', -sn * dy]], beta: -dx },
      { out: 'translate.y', sources: [['translate.y', 1], ['scale.x', sn * dx], ['scale.y', cs * dy]], beta: -dy },
    ];
  } else {
    const v = (ch, x) => { const t = animatedTrack(doc, id, ch); return t ? valueAt(t, x) : stored(node, ch); };
    const dOf = (x) => {
      const [cs, sn] = cosSin(v('rotate', x)), sx = v('scale.x', x), sy = v('scale.y', x);
      return [(cs * sx - 1) * dx - sn * sy * dy, sn * sx * dx + (cs * sy - 1) * dy];
    };
    const deps = ['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y'];
    plans = [
      { out: 'translate.x', fn: (x) => v('translate.x', x) + dOf(x)[0], deps },
      { out: 'translate.y', fn: (x) => v('translate.y', x) + dOf(x)[1], deps },
    ];
  }
  return writePlans(doc, moved, id, plans, time);
}

const fmt = (v, digits = 3) => String(Number(v.toFixed(digits)));

/** A sentence for the person about what could not be kept exactly ('' when everything was). */
export function describeNotes(notes) {
  const out = [];
  const resampled = notes.filter((n) => n.channel);
  const added = resampled.reduce((s, n) => s + n.added, 0);
  const rough = resampled.filter((n) => !n.exact);
  if (added) out.push(`${added} key${added > 1 ? 's were' : ' was'} added to ${[...new Set(resampled.filter((n) => n.added).map((n) => LABEL[n.channel]))].join(', ')} to keep the motion`);
  if (rough.length) out.push(`between keys ${rough.map((n) => `${LABEL[n.channel]} may differ by up to ${fmt(n.worst)}`).join(', ')}`);
  for (const n of notes) {
    if (n.skew) out.push(`a skew of ${fmt(n.skew, 1)}° (the parent's uneven scale on the turned node) cannot be held by a node: its position, rotation and area were kept`);
    if (n.skewAnimated) out.push('the parent\'s uneven scale and the node\'s animated rotation were resampled; any skew they make is dropped');
    if (n.path) out.push('the node follows a path, which is read in the new parent\'s space: it is kept in place at this time, and at other times follows the path where the new parent puts it');
    if (n.pathTurns) out.push('the node follows a path and turns or scales over time: its path\'s offset keeps the picture at this time only');
    if (n.clamped) out.push('its opacity would pass 1 and was capped, so it looks more transparent than before');
    if (n.transparent) out.push('the new parent is fully transparent, so the node is not seen');
    if (n.singular) out.push('the new parent is scaled to nothing at this time, so the node could not keep its place');
  }
  return out.length ? `${out.join('; ')}.`.replace(/^./, (ch) => ch.toUpperCase()) : '';
}
