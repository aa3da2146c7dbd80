// Onion skin: ghosts of earlier frames (tinted red) and later frames (tinted green) UNDER the
// current frame, fading with their distance from the playhead, as in Blender's grease pencil,
// where a layer's onion skins are drawn with that layer, beneath its current drawing: the frame
// being edited keeps its own colours exactly wherever a ghost lies behind it, and a background
// drawn before the animated node (a wall, a pond) stays beneath its ghosts.
// withGhosts(frame, doc) returns the stage's frame with ghost items put in: each ghost is the
// node's item at the ghost's time (frameOf(doc, poseAt(doc, t))), tinted (its curves replaced by
// copies whose paints are mixed toward red or green, alpha kept) and faded (item alpha). The
// tint is the editor's alone, so the player's renderer carries no code for it; a copy is kept per
// curve object and side, so a back end's geometry cache (keyed by curve object) builds each once. The ghosts of a hierarchy (a node and its descendants: a fish and
// its tail) go together right before the first item of that hierarchy in the current frame,
// farthest first, so that nearer ghosts lie over farther ones and none over the hierarchy's own
// current frame. Alpha is per paint, as everywhere in the renderer (a ghost's stroke shows its
// own fill through it). Only nodes are ghosted (free curves never move); with a node selected,
// only it and its descendants. How many frames before and after, and their step: animator.onion.
import { poseAt } from '../../anim/index.js';
import { frameOf } from '../../anim/frame.js';
import { nodesByCurve } from '../../doc/nodes.js';
import { parseColor } from '../../anim/render/color.js';

const TINT = { [-1]: '#dc2626', 1: '#16a34a' };
const TINT_AMOUNT = 0.55; // how much of the tint a ghost's paint takes on (the rest is its own colour)
const NEAREST_ALPHA = 0.55, FARTHEST_ALPHA = 0.2; // the opacity of the ghosts next to the playhead, and of the last ones

/** The opacity of the k-th ghost of `reach` on one side: from NEAREST_ALPHA (k = 1) linearly down to FARTHEST_ALPHA (k = reach). */
export const ghostAlpha = (k, reach) => (reach > 1 ? NEAREST_ALPHA - ((NEAREST_ALPHA - FARTHEST_ALPHA) * (k - 1)) / (reach - 1) : NEAREST_ALPHA);

/** Colour s ('#rgb' ... '#rrggbbaa') mixed toward colour `toward` by k in [0, 1], its alpha kept, as '#rrggbbaa'; s itself when it is no colour ('none'). */
export function mixColor(s, toward, k) {
  const c = parseColor(s), t = parseColor(toward);
  if (!c || !t) return s;
  const hex = (v) => Math.round(Math.max(0, Math.min(1, v)) * 255).toString(16).padStart(2, '0');
  return `#${hex(c[0] + (t[0] - c[0]) * k)}${hex(c[1] + (t[1] - c[1]) * k)}${hex(c[2] + (t[2] - c[2]) * k)}${hex(c[3])}`;
}

const tinted = new WeakMap(); // curve -> { [side]: its ghost copy }
function ghostCurve(c, side) {
  let bySide = tinted.get(c);
  if (!bySide) tinted.set(c, (bySide = {}));
  const { style } = c;
  return (bySide[side] ??= { ...c, style: { ...style, fill: mixColor(style.fill, TINT[side], TINT_AMOUNT), stroke: mixColor(style.stroke, TINT[side], TINT_AMOUNT) } });
}

/**
 * For each node, the hierarchy its ghosts go with: the selected node for its subtree, else its top
 * ancestor. Each node's answer is remembered, so a chain of 10,000 nodes takes one walk up, not
 * one per node (10,000 x 10,000 steps); a cycle stops where it closes.
 */
function groupsOf(doc, selectedId) {
  const byId = new Map(doc.scene.nodes.map((n) => [n.id, n])), top = new Map();
  for (const n of doc.scene.nodes) {
    const path = [], on = new Set();
    let at = n, found;
    for (;;) {
      if (top.has(at.id)) { found = top.get(at.id); break; }
      path.push(at); on.add(at.id);
      const up = at.parent != null && byId.get(at.parent);
      if ((selectedId && at.id === selectedId) || !up || on.has(up.id)) { found = at.id; break; }
      at = up;
    }
    for (const m of path) top.set(m.id, found);
  }
  const group = new Map();
  for (const n of doc.scene.nodes) {
    const key = top.get(n.id);
    if (selectedId && key !== selectedId) continue; // outside the selected subtree: no ghosts
    group.set(n.id, key);
  }
  return group;
}

export function createOnion(animator, editor) {
  /** The frame with the onion skin's ghost items in it (the frame itself when there are none). */
  return function withGhosts(frame, doc) {
    const ghosts = animator.onionTimes();
    if (!ghosts.length || !doc.scene.nodes.length) return frame;
    const selected = editor.selectedNodeId && doc.scene.nodes.some((n) => n.id === editor.selectedNodeId) ? editor.selectedNodeId : null;
    const group = groupsOf(doc, selected);
    // Where each item stands in the drawing order: the index of its (first) curve.
    const rank = new Map(), nodeOf = nodesByCurve(doc);
    doc.curves.forEach((c, i) => { const id = nodeOf.get(c.id)?.id ?? c.id; if (!rank.has(id)) rank.set(id, i); });
    // Ghost items by hierarchy, farthest ghost first.
    const byGroup = new Map();
    for (const g of [...ghosts].reverse()) {
      const reach = g.side < 0 ? animator.onion.before : animator.onion.after;
      const alpha = ghostAlpha(g.k, reach);
      for (const it of frameOf(doc, poseAt(doc, g.time), frame.view).items) {
        const key = group.get(it.id);
        if (key === undefined) continue;
        if (!byGroup.has(key)) byGroup.set(key, []);
        byGroup.get(key).push({ ...it, curves: it.curves.map((c) => ghostCurve(c, g.side)), alpha: (it.alpha ?? 1) * alpha });
      }
    }
    if (!byGroup.size) return frame;
    // A hierarchy not in the current frame (hidden now) places its ghosts where it would be drawn.
    const present = new Set(), first = new Map();
    for (const it of frame.items) { const key = group.get(it.id); if (key !== undefined) present.add(key); }
    for (const [id, key] of group) first.set(key, Math.min(first.get(key) ?? Infinity, rank.get(id) ?? Infinity));
    const absent = [...byGroup.keys()].filter((key) => !present.has(key)).sort((a, b) => first.get(a) - first.get(b));
    const items = [], placed = new Set();
    const place = (key) => { if (!placed.has(key)) { placed.add(key); for (const g of byGroup.get(key)) items.push(g); } };
    let a = 0;
    for (const it of frame.items) {
      const r = rank.get(it.id) ?? Infinity, key = group.get(it.id);
      while (a < absent.length && first.get(absent[a]) < r) place(absent[a++]);
      if (key !== undefined && byGroup.has(key)) place(key);
      items.push(it);
    }
    while (a < absent.length) place(absent[a++]);
    return { ...frame, items };
  };
}
