// The transform gizmo's geometry on screen, what is under the pointer, and its drawing (the
// transform tool, transform.js, drives it). A node's box holds its own curves and its
// descendants' (a group is framed as in Figma). On a small node, and always for a finger, the
// handles move outside the box and a press inside the box moves the node (Figma and Procreate
// keep handles off small selections): a finger's target is 44 px (Apple's minimum), so a handle
// under the finger never hides the node.
import { bounds, multiplyAffine, invertAffine, applyAffine } from '../../splines/index.js';
import { cameraMatrix } from '../camera.js';
import { insideQuad } from '../boxmath.js';
import { subtreeIds } from '../../doc/nodes.js';

const HANDLE_PX = 8; // a mouse's hit radius of a handle
const TOUCH_PX = 22; // a finger's: a 44 px target
const grow = (box, [x, y]) => (box ? { min: [Math.min(box.min[0], x), Math.min(box.min[1], y)], max: [Math.max(box.max[0], x), Math.max(box.max[1], y)] } : { min: [x, y], max: [x, y] });

/**
 * The local box of a node's curves and its descendants' (mapped into its space by the pose), a
 * small box about the pivot when there are none.
 */
function nodeBox(doc, node, pose) {
  const spaces = new Map([[node.id, null]]); // node id -> matrix into `node`'s space (null: itself)
  const inv = pose?.[node.id] ? invertAffine(pose[node.id].matrix) : null;
  if (inv) {
    // Descendants, parents before children (one walk: a pass per level is quadratic on a deep chain).
    for (const id of subtreeIds(doc, node.id)) if (id !== node.id && pose[id]) spaces.set(id, multiplyAffine(inv, pose[id].matrix));
  }
  const owner = new Map();
  for (const n of doc.scene.nodes) if (spaces.has(n.id)) for (const id of n.shape.curves) owner.set(id, spaces.get(n.id));
  let box = null;
  for (const c of doc.curves) {
    if (!owner.has(c.id) || !c.keys.length || c.hidden) continue;
    const b = bounds(c), m = owner.get(c.id);
    if (!m) { box = grow(grow(box, b.min), b.max); continue; }
    for (const p of [[b.min[0], b.min[1]], [b.max[0], b.min[1]], [b.max[0], b.max[1]], [b.min[0], b.max[1]]]) box = grow(box, applyAffine(m, p));
  }
  if (!box) { const [x, y] = node.pivot; box = { min: [x - 20, y - 20], max: [x + 20, y + 20] }; }
  return box;
}

/** Whether the pointer the person uses now is a finger (the last pointer event's, else the device's). */
export const fingerNow = (ed) => (ed.pointer?.pointerType ? ed.pointer.pointerType === 'touch' : !!ed.coarsePointer);

const unit = ([x, y]) => { const l = Math.hypot(x, y); return l > 1e-9 ? [x / l, y / l] : [0, 0]; };

/**
 * Screen geometry of the gizmo of the selected node, or null. touch: sized for a finger. On a
 * finger or a small box the handles sit outside the box (`outside`: then a press inside moves).
 */
export function gizmoOf(ed, { touch = fingerNow(ed) } = {}) {
  const node = ed.selectedNode();
  const pose = node && ed.pose?.[node.id];
  if (!node || !pose || !pose.visible) return null;
  const box = nodeBox(ed.doc, node, ed.pose);
  const S = multiplyAffine(cameraMatrix(ed.camera), pose.matrix);
  const at = (x, y) => applyAffine(S, [x, y]);
  const { min: [x0, y0], max: [x1, y1] } = box, xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  const corners = [at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)];
  const radius = touch ? TOUCH_PX : HANDLE_PX;
  // The box's own axes on screen (right, down) and its sides' lengths there.
  const wide = Math.hypot(corners[1][0] - corners[0][0], corners[1][1] - corners[0][1]);
  const tall = Math.hypot(corners[3][0] - corners[0][0], corners[3][1] - corners[0][1]);
  const ex = unit([corners[1][0] - corners[0][0], corners[1][1] - corners[0][1]]);
  const ey = unit([corners[3][0] - corners[0][0], corners[3][1] - corners[0][1]]);
  const outside = touch || Math.min(wide, tall) < 4 * radius;
  const push = (p, dx, dy) => {
    if (!outside) return p;
    const d = unit([dx * ex[0] + dy * ey[0], dx * ex[1] + dy * ey[1]]);
    return [p[0] + d[0] * radius, p[1] + d[1] * radius];
  };
  const specs = [
    { kind: 'scale', c: [x0, y0], axes: [1, 1], out: [-1, -1] }, { kind: 'scale', c: [x1, y0], axes: [1, 1], out: [1, -1] },
    { kind: 'scale', c: [x1, y1], axes: [1, 1], out: [1, 1] }, { kind: 'scale', c: [x0, y1], axes: [1, 1], out: [-1, 1] },
    { kind: 'scale', c: [xm, y0], axes: [0, 1], out: [0, -1] }, { kind: 'scale', c: [x1, ym], axes: [1, 0], out: [1, 0] },
    { kind: 'scale', c: [xm, y1], axes: [0, 1], out: [0, 1] }, { kind: 'scale', c: [x0, ym], axes: [1, 0], out: [-1, 0] },
  ];
  // Edge handles crowd the corner ones on a short side: they are left out there.
  const handles = specs
    .filter((h) => !outside || (h.axes[0] && h.axes[1]) || (h.axes[1] ? wide : tall) >= 4 * radius)
    .map(({ out, ...h }) => ({ ...h, s: push(at(...h.c), out[0], out[1]) }));
  // The rotate handle sits outside the top edge, along the box's own "up" on screen, clear of
  // the top edge's handle.
  const top = at(xm, y0), mid = at(xm, ym);
  const L = Math.hypot(top[0] - mid[0], top[1] - mid[1]);
  const [ux, uy] = L > 1e-9 ? [(top[0] - mid[0]) / L, (top[1] - mid[1]) / L] : [0, -1];
  const offset = 3 * radius + 4;
  const rot = [top[0] + ux * offset, top[1] + uy * offset];
  return { node, pose, box, corners, handles, rotate: { top, s: rot }, pivot: at(...node.pivot), radius, outside, touch };
}

/**
 * What part of the gizmo is under a screen point: 'pivot' | 'rotate' | { scale handle } | 'move'
 * | null. The pivot usually sits in the middle, where a person grabs a shape to move it, so it is
 * taken only with Alt held (as After Effects keeps the anchor point to a tool of its own). When
 * the handles sit outside the box (a finger, a small node), a press inside the box moves.
 */
export function gizmoHit(g, s, { altKey = false } = {}) {
  if (!g) return null;
  const near = (p) => Math.hypot(p[0] - s[0], p[1] - s[1]) <= g.radius;
  if (altKey && near(g.pivot)) return { kind: 'pivot' };
  const inside = insideQuad(g.corners, s);
  if (inside && g.outside) return { kind: 'move' };
  if (near(g.rotate.s)) return { kind: 'rotate' };
  // The nearest handle within reach.
  let best = null, bestD = Infinity;
  for (const h of g.handles) {
    const d = Math.hypot(h.s[0] - s[0], h.s[1] - s[1]);
    if (d <= g.radius && d < bestD) { best = h; bestD = d; }
  }
  if (best) return best;
  if (inside) return { kind: 'move' };
  return null;
}

const ACCENT = '#2563eb';

/** Overlay drawer: the gizmo of the selected node (only with the transform tool). */
export function drawGizmo(ctx, ed, dpr) {
  if (ed.tool !== 'transform') return;
  const g = gizmoOf(ed);
  if (!g) return;
  const half = g.touch ? 6 : 4; // a finger's handles are drawn larger, as they are hit
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath();
  g.corners.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.closePath();
  ctx.moveTo(g.rotate.top[0], g.rotate.top[1]); ctx.lineTo(g.rotate.s[0], g.rotate.s[1]);
  ctx.strokeStyle = ACCENT; ctx.lineWidth = 1; ctx.stroke();
  for (const h of g.handles) {
    ctx.beginPath(); ctx.rect(h.s[0] - half, h.s[1] - half, 2 * half, 2 * half);
    ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.lineWidth = 1.5; ctx.stroke();
  }
  ctx.beginPath(); ctx.arc(g.rotate.s[0], g.rotate.s[1], half + 1, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.stroke();
  const [x, y] = g.pivot;
  ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI);
  ctx.moveTo(x - 9, y); ctx.lineTo(x + 9, y); ctx.moveTo(x, y - 9); ctx.lineTo(x, y + 9);
  ctx.strokeStyle = '#dc2626'; ctx.lineWidth = 1.5; ctx.stroke();
}
