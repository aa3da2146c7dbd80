// What the timeline and the Nodes panel show, pure: the node hierarchy in display order, the
// timeline's rows (a node, then its tracks when open), the key diamonds of a row, hit testing of
// diamonds and boxes, and key references after a move. No DOM.

import { CHANNELS } from '../../doc/scene.js';
import { SAME_TIME } from '../../doc/tracks.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

/** Keys closer in time than SAME_TIME share a diamond on a node's row (as the doc commands do). */
export { SAME_TIME };

/** What the timeline calls each channel of the document (doc/scene.js CHANNELS), in its order. */
export const CHANNEL_LABELS = Object.freeze({
  'translate.x': 'Position x', 'translate.y': 'Position y', rotate: 'Rotation',
  'scale.x': 'Scale x', 'scale.y': 'Scale y', opacity: 'Opacity', path: 'Path', shape: 'Shape',
  'trim.start': 'Trim start', 'trim.end': 'Trim end', 'trim.offset': 'Trim offset',
  'fill.color': 'Fill colour', 'stroke.color': 'Stroke colour', 'stroke.width': 'Stroke width',
  'fill.opacity': 'Fill opacity', 'stroke.opacity': 'Stroke opacity', 'dash.offset': 'Dash offset',
});

/**
 * The nodes in display order: each root (in document order) followed by its subtree, children in
 * document order. [{ node, depth }]. A node in a parent cycle or with a missing parent shows as a
 * root, so every node appears once.
 */
export function nodeTree(doc) {
  const nodes = doc?.scene?.nodes ?? [];
  const ids = new Set(nodes.map((n) => n.id));
  const kids = new Map();
  for (const n of nodes) {
    const p = n.parent != null && ids.has(n.parent) && n.parent !== n.id ? n.parent : null;
    if (!kids.has(p)) kids.set(p, []);
    kids.get(p).push(n);
  }
  // Depth first with a stack of its own (not recursion): a chain of 10,000 nodes is valid and
  // would overflow the call stack at about 7,500 levels.
  const out = [], seen = new Set(), stack = [];
  const walk = (root) => {
    stack.push(root, 0);
    while (stack.length) {
      const depth = stack.pop(), n = stack.pop();
      if (seen.has(n.id)) continue;
      seen.add(n.id);
      out.push({ node: n, depth });
      const children = kids.get(n.id);
      if (children) for (let i = children.length - 1; i >= 0; i--) stack.push(children[i], depth + 1);
    }
  };
  for (const n of kids.get(null) ?? []) walk(n);
  for (const n of nodes) walk(n); // nodes only reachable through a cycle
  return out;
}

/**
 * How far a row at `depth` is indented, in levels: at most MAX_INDENT, so a chain of thousands of
 * nodes stays in the panel (14 px a level would put level 10,000 140,000 px to the right).
 */
export const MAX_INDENT = 6; // 84 px of the 230 px sidebar: a name still shows beside its buttons
export const indentOf = (depth) => (depth < MAX_INDENT ? depth : MAX_INDENT);

/** Whether node `parentId` (null: none) can be the parent of `id` without making a cycle. */
export function canParent(doc, id, parentId) {
  if (parentId == null) return true;
  if (parentId === id) return false;
  const byId = new Map((doc?.scene?.nodes ?? []).map((n) => [n.id, n]));
  if (!byId.has(parentId)) return false;
  const seen = new Set();
  for (let p = parentId; p != null && !seen.has(p); p = byId.get(p)?.parent ?? null) {
    if (p === id) return false;
    seen.add(p);
  }
  return true;
}

/** A node's tracks in channel order. */
export function tracksOfNode(doc, nodeId) {
  const tracks = (doc?.animation?.tracks ?? []).filter((t) => t.node === nodeId);
  return tracks.sort((a, b) => CHANNELS.indexOf(a.channel) - CHANNELS.indexOf(b.channel));
}

/** Curve id -> its shape track (issue 17: a track of a curve's shape names the curve, not a node). */
function shapeTracks(doc) {
  const m = new Map();
  for (const t of doc?.animation?.tracks ?? []) if (t.channel === 'shape' && !m.has(t.curve)) m.set(t.curve, t);
  return m;
}

/**
 * The timeline's rows: [{ kind: 'node', id, node, depth, tracks, open } | { kind: 'track', id,
 * track, node, depth, curve? } | { kind: 'curve', id, curve, node, depth }]; a node's tracks follow
 * it when its id is in `open`, then a row per curve of it that has a shape track (a track row with
 * its `curve`) and the selected curve's (`curveId`) even without one, so that Key shape is there
 * to press. A node row's `tracks` hold its curves' shape tracks too (its diamonds show their keys).
 * Free curves (in no node) with a shape track, and the selected free curve, come last.
 */
export function timelineRows(doc, open, curveId = null) {
  const rows = [], shapes = shapeTracks(doc), byId = new Map((doc?.curves ?? []).map((c) => [c.id, c]));
  const curveRow = (c, node, depth) => {
    const t = shapes.get(c.id);
    if (t) rows.push({ kind: 'track', id: t.id, track: t, node, depth, curve: c });
    else if (c.id === curveId) rows.push({ kind: 'curve', id: `curve:${c.id}`, curve: c, node, depth });
  };
  const inNode = new Set();
  for (const { node, depth } of nodeTree(doc)) {
    const own = tracksOfNode(doc, node.id), curves = (node.shape?.curves ?? []).map((id) => byId.get(id)).filter(Boolean);
    for (const c of curves) inNode.add(c.id);
    const tracks = [...own, ...curves.map((c) => shapes.get(c.id)).filter(Boolean)];
    const selectedHere = curveId !== null && curves.some((c) => c.id === curveId);
    const isOpen = (tracks.length > 0 || selectedHere) && (open.has(node.id) || selectedHere);
    rows.push({ kind: 'node', id: node.id, node, depth, tracks, open: isOpen });
    if (!isOpen) continue;
    for (const track of own) rows.push({ kind: 'track', id: track.id, track, node, depth: depth + 1 });
    for (const c of curves) curveRow(c, node, depth + 1);
  }
  for (const c of doc?.curves ?? []) if (!inNode.has(c.id)) curveRow(c, null, 0);
  return rows;
}

/** The node a track belongs to: its node's id, or for a curve's track the node holding the curve (null: none). */
export function trackOwner(doc, track) {
  if (track.node !== undefined) return track.node;
  for (const n of doc?.scene?.nodes ?? []) if (n.shape?.curves.includes(track.curve)) return n.id;
  return null;
}

/**
 * The diamonds of a row: [{ time, refs: [{ trackId, index }] }] in time order. A track row has
 * one per key; a node row one per distinct key time of its tracks, holding every key there.
 * Cached per track (tracks are immutable), so a redraw does not rebuild them.
 */
// Bounded (splines/derivedcache.js): the history keeps earlier tracks alive, not their diamonds.
const trackCache = createDerivedCache(), nodeCache = createDerivedCache();
export function rowDiamonds(row) {
  if (row.kind === 'curve') return [];
  if (row.kind === 'track') {
    let d = trackCache.get(row.track);
    if (!d) { d = row.track.keys.map((k, index) => ({ time: k.time, refs: [{ trackId: row.track.id, index }] })); trackCache.set(row.track, d, d.length); }
    return d;
  }
  if (!row.tracks.length) return [];
  const hit = nodeCache.get(row.tracks[0]);
  if (hit && hit.tracks.length === row.tracks.length && hit.tracks.every((t, i) => t === row.tracks[i])) return hit.out;
  const all = [];
  for (const t of row.tracks) t.keys.forEach((k, index) => all.push({ time: k.time, ref: { trackId: t.id, index } }));
  all.sort((a, b) => a.time - b.time);
  const out = [];
  for (const { time, ref } of all) {
    const last = out[out.length - 1];
    if (last && time - last.time <= SAME_TIME) last.refs.push(ref);
    else out.push({ time, refs: [ref] });
  }
  nodeCache.set(row.tracks[0], { tracks: row.tracks.slice(), out }, out.length);
  return out;
}

/** The index of the first diamond at or after time t (diamonds in time order). */
export function firstAtOrAfter(diamonds, t) {
  let lo = 0, hi = diamonds.length;
  while (lo < hi) { const mid = (lo + hi) >> 1; if (diamonds[mid].time < t) lo = mid + 1; else hi = mid; }
  return lo;
}

export const refKey = (r) => `${r.trackId}#${r.index}`;

/** 'all' | 'some' | 'none': how many of a diamond's keys are in the selection (a Set of refKey). */
export function selectionState(refs, selected) {
  if (selected.size === 0) return 'none';
  let n = 0;
  for (const r of refs) if (selected.has(refKey(r))) n++;
  return n === 0 ? 'none' : n === refs.length ? 'all' : 'some';
}

/**
 * The item nearest to (x, y) within a diamond of radius r (|dx| + |dy| <= r), or null.
 * items: [{ x, y, ... }].
 */
export function hitDiamond(items, x, y, r) {
  let best = null, bestD = Infinity;
  for (const it of items) {
    const d = Math.abs(it.x - x) + Math.abs(it.y - y);
    if (d <= r && d < bestD) { best = it; bestD = d; }
  }
  return best;
}

/** Items whose centre is inside the box { x0, y0, x1, y1 } (corners in any order). */
export function itemsInBox(items, box) {
  const xa = Math.min(box.x0, box.x1), xb = Math.max(box.x0, box.x1);
  const ya = Math.min(box.y0, box.y1), yb = Math.max(box.y0, box.y1);
  return items.filter((it) => it.x >= xa && it.x <= xb && it.y >= ya && it.y <= yb);
}

/** refs with duplicates dropped; `toggle` adds the ones missing from `base`, or removes them all if all are in. */
export function toggleRefs(base, refs) {
  const keys = new Set(base.map(refKey));
  const allIn = refs.every((r) => keys.has(refKey(r)));
  if (allIn) { const drop = new Set(refs.map(refKey)); return base.filter((r) => !drop.has(refKey(r))); }
  return [...base, ...refs.filter((r) => !keys.has(refKey(r)))];
}

/**
 * References to the same keys after they moved by dt: each key of `refs` in `before` is looked up
 * at its new time in `after`. Keys that are gone (replaced, removed) are dropped.
 */
export function movedRefs(before, after, refs, dt) {
  const tracksB = new Map(before.animation.tracks.map((t) => [t.id, t]));
  const tracksA = new Map(after.animation.tracks.map((t) => [t.id, t]));
  const out = [];
  for (const r of refs) {
    const k = tracksB.get(r.trackId)?.keys[r.index];
    const t = tracksA.get(r.trackId);
    if (!k || !t) continue;
    const time = k.time + dt;
    const index = t.keys.findIndex((q) => Math.abs(q.time - time) <= 1e-7);
    if (index >= 0) out.push({ trackId: r.trackId, index });
  }
  return out;
}

/**
 * The dt of a key drag: the grabbed key (at `grabTime`) lands on the frame nearest to where the
 * pointer took it (`grabTime + raw`); no moved key goes before 0 (`minKeyTime` is the earliest).
 */
export function dragDelta(grabTime, raw, fps, minKeyTime) {
  let frame = Math.round((grabTime + raw) * fps);
  let dt = frame / fps - grabTime;
  while (minKeyTime + dt < -1e-9) { frame += 1; dt = frame / fps - grabTime; }
  return Math.abs(dt) < 1e-12 ? 0 : dt;
}
