// What both animation exporters (Lottie, animated SVG) need to know about a document, decided
// once: the paint order of the scene (as frameOf draws it), which nodes are shown, and for every
// node and channel whether the value is a constant, exact pieces of cubic Bezier over the
// document's time, or samples at every frame (baked). Pure, no DOM.
//   plan(doc, { holdEnds, maxPieces }) -> { fps, duration, frames, items, nodes, channel(node, ch),
//     alpha(node), baked(ch of node), notes }
// Channels of a node: 'x', 'y' (translate, in the parent's space), 'rotate', 'sx', 'sy', the
// trim paths' 'ts', 'te', 'to' (start, end, offset: trimmed(node) says whether it has them) and
// 'alpha' (the product of the node's and its ancestors' clamped opacities: neither Lottie layers
// nor per-paint SVG opacities inherit opacity, so it is carried by each drawn node itself).
// A channel is { kind: 'static', value } | { kind: 'pieces', pieces, factor, offset } (value =
// factor * piece value + offset) | { kind: 'baked', samples (one per frame), reason }.
// shape(curve): a curve's shape track (shape-plan.js), null for a curve that does not change.
import { poseAt } from '../pose.js';
import { cover } from './timeline-segments.js';
import { shapeChannel } from './shape-plan.js';
import { paintOrder as drawingOrder } from '../paint-order.js';

const TRANSLATE = { x: 'translate.x', y: 'translate.y', rotate: 'rotate', sx: 'scale.x', sy: 'scale.y', ts: 'trim.start', te: 'trim.end', to: 'trim.offset' };
const TRIM_STORED = { ts: ['start', 0], te: ['end', 1], to: ['offset', 0] };

/**
 * Paint order of the document at any time (paint-order.js, as frameOf draws it):
 * [{ kind: 'node', node, curves } | { kind: 'free', curves }], consecutive free curves in one item.
 */
function paintOrder(doc) {
  const items = [];
  for (const { node, curves } of drawingOrder(doc)) {
    const last = items[items.length - 1];
    if (node) items.push({ kind: 'node', node, curves });
    else if (last && last.kind === 'free') last.curves.push(...curves);
    else items.push({ kind: 'free', curves: [...curves] });
  }
  return items;
}

const inRange = (pieces) => pieces.every((p) => [p.v0, p.v1, p.y1 ?? p.v0, p.y2 ?? p.v0].every((v) => v >= -1e-12 && v <= 1 + 1e-12));

export function plan(doc, { holdEnds = true, maxPieces = null, onProgress = null } = {}) {
  const fps = doc.animation?.fps ?? 30, duration = doc.animation?.duration ?? 5;
  const frames = Math.max(1, Math.ceil(duration * fps - 1e-9));
  const limit = maxPieces ?? Math.max(64, 4 * (frames + 1));
  const nodes = doc.scene?.nodes ?? [];
  const byId = new Map(nodes.map((n) => [n.id, n]));
  const tracks = new Map();
  for (const t of doc.animation?.tracks ?? []) {
    const key = `${t.node}\u0000${t.channel}`;
    if (!tracks.has(key) && t.keys.length) tracks.set(key, t);
  }
  const track = (node, channel) => tracks.get(`${node.id}\u0000${channel}`) ?? null;
  const notes = [];
  // Parents as poseAt sees them (a missing parent makes a root, and so does every node of a
  // cycle), and whether a node and all its ancestors are shown: found once for all nodes, in one
  // walk up per chain and without recursion. Asked per node, a chain of 10,000 nodes (valid)
  // took 10,000 x 10,000 steps (6 s to plan, 31 s for the animated SVG).
  const up = new Map(), isShown = new Map(), state = new Map(), walk = [];
  for (const node of nodes) {
    let j = node;
    while (j && !state.has(j)) {
      state.set(j, 1); walk.push(j);
      const p = byId.get(j.parent);
      up.set(j, p && p !== j ? p : null);
      j = up.get(j);
    }
    if (j && state.get(j) === 1) for (let q = walk.length - 1; ; q--) { up.set(walk[q], null); if (walk[q] === j) break; }
    while (walk.length) {
      const q = walk.pop();
      state.set(q, 2);
      isShown.set(q, !q.hidden && (up.get(q) ? isShown.get(up.get(q)) : true));
    }
  }
  const parentOf = (node) => up.get(node) ?? null;
  /** Ancestors, the node first. */
  const chainOf = (node) => {
    const out = [];
    for (let n = node; n; n = parentOf(n)) out.push(n);
    return out;
  };
  const shown = (node) => isShown.get(node) ?? false;

  let poses = null;
  // onProgress(frames posed, frames + 1): a long export's baking is mostly these poses (the first
  // baked channel poses every frame; the others reuse them).
  let posed = 0;
  const pose = (i) => {
    poses ??= [];
    if (poses[i] === undefined) {
      poses[i] = poseAt(doc, i / fps);
      if (onProgress && ++posed % 500 === 0) onProgress(posed, frames + 1);
    }
    return poses[i];
  };
  const sample = (f) => Array.from({ length: frames + 1 }, (_, i) => f(i));
  const bake = (node, reason, f) => ({ kind: 'baked', samples: sample((i) => f(pose(i)[node.id])), reason });

  // A track as pieces over [0, duration], or null (unrolling too long).
  const piecesOf = (t, name, node, label) => {
    const r = cover(t, 0, duration, { holdEnds, maxPieces: limit });
    if (r && r.copies > 1) notes.push(`${node.name}: ${label} ${t.extrapolate} extrapolation unrolled into ${r.copies} copies of its keys (exact)`);
    return r ? r.pieces : null;
  };

  const cache = new Map();
  function channel(node, ch) {
    const key = `${node.id}\u0000${ch}`;
    if (cache.has(key)) return cache.get(key);
    let out;
    const path = track(node, 'path');
    const pathCurve = path ? doc.curves.find((c) => c.id === path.curve && c.keys.length) : null;
    if (ch === 'alpha') out = alphaChannel(node);
    else if (pathCurve && (ch === 'x' || ch === 'y' || (ch === 'rotate' && path.orient))) {
      const k = ch === 'x' ? 0 : 1;
      out = ch === 'rotate'
        ? unwrap(bake(node, 'path', (p) => p.rotate))
        : bake(node, 'path', (p) => p.translate[k]);
    } else {
      const t = track(node, TRANSLATE[ch]);
      const stored = ch in TRIM_STORED ? node.trim?.[TRIM_STORED[ch][0]] ?? TRIM_STORED[ch][1]
        : { x: node.translate[0], y: node.translate[1], rotate: node.rotate, sx: node.scale[0], sy: node.scale[1] }[ch];
      if (!t) out = { kind: 'static', value: stored };
      else if (t.keys.length === 1) out = { kind: 'static', value: t.keys[0].value };
      else {
        const pieces = piecesOf(t, ch, node, TRANSLATE[ch]);
        if (pieces) out = { kind: 'pieces', pieces, factor: 1, offset: 0, track: t };
        else {
          out = bake(node, 'extrapolation', (p) => ({ x: p.translate[0], y: p.translate[1], rotate: p.rotate, sx: p.scale[0], sy: p.scale[1], ts: p.trim?.start, te: p.trim?.end, to: p.trim?.offset }[ch]));
          notes.push(`${node.name}: ${TRANSLATE[ch]} ${t.extrapolate} over ${duration} s baked to ${frames + 1} keyframes (its keys span too short a time to unroll)`);
        }
      }
    }
    cache.set(key, out);
    return out;
  }

  function alphaChannel(node) {
    const chain = chainOf(node);
    let constant = 1;
    const animated = [];
    for (const n of chain) {
      const t = track(n, 'opacity');
      if (!t || t.keys.length === 1) {
        const v = t ? t.keys[0].value : n.opacity;
        constant *= v < 0 ? 0 : v > 1 ? 1 : v;
      } else animated.push({ n, t });
    }
    if (!animated.length) return { kind: 'static', value: constant };
    if (animated.length === 1) {
      const { n, t } = animated[0];
      const pieces = cover(t, 0, duration, { holdEnds, maxPieces: limit });
      if (pieces && inRange(pieces.pieces)) {
        if (pieces.copies > 1) notes.push(`${node.name}: opacity ${t.extrapolate} extrapolation unrolled into ${pieces.copies} copies of its keys (exact)`);
        return { kind: 'pieces', pieces: pieces.pieces, factor: constant, offset: 0, track: t, from: n };
      }
      const why = pieces ? `${n === node ? 'its' : `${n.name}’s`} opacity leaves 0 to 1 and is clamped` : 'its opacity track repeats too often to unroll';
      notes.push(`${node.name}: opacity baked to ${frames + 1} keyframes (${why})`);
      return bake(node, 'alpha', (p) => p.alpha);
    }
    notes.push(`${node.name}: opacity baked to ${frames + 1} keyframes (the opacities of ${animated.map(({ n }) => n.name).join(' and ')} multiply)`);
    return bake(node, 'alpha', (p) => p.alpha);
  }

  // Shape tracks: one channel per curve, noted where baked or unrolled.
  const shapes = new Map();
  function shape(curve) {
    if (shapes.has(curve.id)) return shapes.get(curve.id);
    const ch = shapeChannel(doc, curve, { duration, fps, frames, holdEnds, maxPieces: limit });
    if (ch?.kind === 'baked') notes.push(`${curve.name}: shape baked to ${frames + 1} keyframes (${ch.reason})`);
    else if (ch?.kind === 'pieces' && ch.copies > 1) notes.push(`${curve.name}: shape ${ch.track.extrapolate} extrapolation unrolled into ${ch.copies} copies of its keys (exact)`);
    shapes.set(curve.id, ch);
    return ch;
  }

  const items = paintOrder(doc).filter((it) => it.kind === 'free' || shown(it.node));
  const shownNodes = nodes.filter(shown);
  // Path tracks: one note per node.
  for (const node of shownNodes) {
    const path = track(node, 'path');
    if (path && doc.curves.some((c) => c.id === path.curve && c.keys.length)) {
      notes.push(`${node.name}: path track baked to ${frames + 1} keyframes of position${path.orient ? ' and rotation' : ''}`);
    }
  }
  // Trim paths: whether a node has them (stored or animated), as pose.js decides.
  const trimmed = (node) => !!(node.trim || track(node, 'trim.start') || track(node, 'trim.end') || track(node, 'trim.offset'));
  return { fps, duration, frames, items, nodes: shownNodes, channel, shape, parentOf, track, trimmed, notes, pose };
}

// Angles sampled from atan2 jump by 360 at the back of the turn: make the samples continuous.
function unwrap(ch) {
  const s = ch.samples;
  for (let i = 1; i < s.length; i++) {
    const d = s[i] - s[i - 1];
    if (Math.abs(d) > 180) s[i] -= 360 * Math.round(d / 360);
  }
  return ch;
}

/** Colour '#rgb' / '#rgba' / '#rrggbb' / '#rrggbbaa' -> [r, g, b, a] in [0, 1], null for 'none'. */
export function rgba(s) {
  const m = typeof s === 'string' ? /^#([0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i.exec(s.trim()) : null;
  if (!m) return null;
  let h = m[1];
  if (h.length <= 4) h = [...h].map((x) => x + x).join('');
  if (h.length === 6) h += 'ff';
  return [0, 2, 4, 6].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);
}

