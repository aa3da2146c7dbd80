// Several curves at once: the selection of whole curves (editor.selection.curves), their bounding
// box, and the transforms of the lot (move, scale, rotate, flip, align, distribute).
// The first part is pure (boxes and affine matrices in world space); the second binds it to an
// editor (actions, the box's screen handles, the overlay drawer).
// A transform W is given in world space. A curve of a scene node lives in its node's space, whose
// world matrix is M: the curve's keys are mapped by inv(M)·W·M, so what is drawn moves by W.
// transformCurve (splines/affine.js) maps a curve exactly: points (keys, Bezier handles, B-spline
// and Catmull-Rom keys) by the affine map, Hermite rates by its linear part.
import { bounds, transformCurve, multiplyAffine, invertAffine, drawCurve } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { updateCurve, removeCurve, duplicateCurve, curveById } from '../doc/commands.js';
import { worldToScreen } from './camera.js';
import { worldTransform, COLORS } from './canvas.js';

// --- pure -------------------------------------------------------------------------------------
export const translation = ([dx, dy]) => [1, 0, 0, 1, dx, dy];

/** Scale by (sx, sy) about the point a: a stays where it is. */
export const scaleAbout = ([ax, ay], sx, sy) => [sx, 0, 0, sy, ax - sx * ax, ay - sy * ay];

/** Rotation by `angle` radians about the point a (y down: positive turns clockwise on screen). */
export function rotateAbout([ax, ay], angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return [c, s, -s, c, ax - c * ax + s * ay, ay - s * ax - c * ay];
}

/** The mirror of a box about its centre: 'horizontal' swaps left and right, 'vertical' top and bottom. */
export function flipAbout(box, direction) {
  const c = boxCentre(box);
  return direction === 'horizontal' ? scaleAbout(c, -1, 1) : scaleAbout(c, 1, -1);
}

/** W seen in the space whose world matrix is M: inv(M)·W·M (W itself for world space). */
export function inSpace(W, M) {
  if (!M) return W;
  const inv = invertAffine(M);
  if (!inv) throw new Error('a node with a scale of 0 cannot be transformed');
  return multiplyAffine(inv, multiplyAffine(W, M));
}

/** The exact world box of a curve whose world matrix is M (null: world space), or null if empty. */
export function worldBox(curve, M = null) {
  if (!curve.keys.length) return null;
  return bounds(M ? transformCurve(curve, M) : curve);
}

// The union of boxes is the splines' one (re-exported: this module's importers keep their import).
export { unionBox };

export const boxCentre = (b) => [(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2];

/**
 * The move of each box that aligns it on the boxes' union: 'left' | 'center' | 'right' (x) or
 * 'top' | 'middle' | 'bottom' (y). Returns [dx, dy] per box (null boxes: [0, 0]).
 */
export function alignDeltas(boxes, mode) {
  const u = unionBox(boxes);
  if (!u) return boxes.map(() => [0, 0]);
  const uc = boxCentre(u);
  const goal = {
    left: (b) => [u.min[0] - b.min[0], 0], right: (b) => [u.max[0] - b.max[0], 0], center: (b) => [uc[0] - boxCentre(b)[0], 0],
    top: (b) => [0, u.min[1] - b.min[1]], bottom: (b) => [0, u.max[1] - b.max[1]], middle: (b) => [0, uc[1] - boxCentre(b)[1]],
  }[mode];
  if (!goal) throw new Error(`no alignment "${mode}"`);
  return boxes.map((b) => (b ? goal(b) : [0, 0]));
}

/**
 * The moves that make the gaps between the boxes equal along 'x' or 'y' (Figma's distribute):
 * ordered by their leading edge, the first and the last stay, the others are spaced evenly
 * between them. Fewer than 3 boxes: nothing moves.
 */
export function distributeDeltas(boxes, axis) {
  const k = axis === 'x' ? 0 : axis === 'y' ? 1 : -1;
  if (k < 0) throw new Error(`no axis "${axis}"`);
  const out = boxes.map(() => [0, 0]);
  const order = boxes.map((b, i) => i).filter((i) => boxes[i]).sort((i, j) => boxes[i].min[k] - boxes[j].min[k] || i - j);
  if (order.length < 3) return out;
  const first = boxes[order[0]], last = boxes[order[order.length - 1]];
  const sizes = order.reduce((s, i) => s + (boxes[i].max[k] - boxes[i].min[k]), 0);
  const gap = (last.max[k] - first.min[k] - sizes) / (order.length - 1);
  let at = first.max[k] + gap;
  for (let n = 1; n < order.length - 1; n++) {
    const b = boxes[order[n]];
    out[order[n]][k] = at - b.min[k];
    at += b.max[k] - b.min[k] + gap;
  }
  return out;
}

/**
 * The scale of a box dragged by one of its handles. `handle` is [hx, hy] in {-1, 0, 1} (-1: the
 * min side, 1: the max side, 0: that axis is not scaled), `delta` the pointer's move in world.
 * The anchor is the opposite side (or the centre with `fromCentre`); `uniform` keeps the
 * proportions (the larger of the two factors, in size, for both). Returns { sx, sy, anchor }.
 */
export function handleScale(box, handle, delta, { uniform = false, fromCentre = false } = {}) {
  const c = boxCentre(box);
  const side = (k) => (handle[k] < 0 ? box.min[k] : handle[k] > 0 ? box.max[k] : c[k]);
  const opposite = (k) => (fromCentre ? c[k] : handle[k] < 0 ? box.max[k] : handle[k] > 0 ? box.min[k] : c[k]);
  const anchor = [opposite(0), opposite(1)];
  const factor = (k) => {
    if (!handle[k]) return null;
    const span = side(k) - anchor[k];
    return span === 0 ? 1 : (side(k) + delta[k] - anchor[k]) / span;
  };
  let sx = factor(0), sy = factor(1);
  if (uniform) {
    const s = sx === null ? sy : sy === null ? sx : Math.abs(sx) >= Math.abs(sy) ? sx : sy;
    sx = s; sy = s;
  }
  return { sx: sx ?? 1, sy: sy ?? 1, anchor };
}

/** The angle swept from `from` to `to` about centre c, in radians; `step` (radians) rounds it. */
export function sweptAngle(c, from, to, step = 0) {
  let a = Math.atan2(to[1] - c[1], to[0] - c[0]) - Math.atan2(from[1] - c[1], from[0] - c[0]);
  a = Math.atan2(Math.sin(a), Math.cos(a));
  return step ? Math.round(a / step) * step : a;
}

/**
 * The document with curves `ids` mapped by the world transform W, each in its own space
 * (matrixOf(id): its world matrix or null), or by `perCurve[i]` when given (a W per curve).
 */
export function transformCurves(doc, ids, W, matrixOf = () => null, perCurve = null) {
  let out = doc;
  ids.forEach((id, i) => {
    const Wi = perCurve ? perCurve[i] : W;
    if (Wi[0] === 1 && Wi[1] === 0 && Wi[2] === 0 && Wi[3] === 1 && Wi[4] === 0 && Wi[5] === 0) return;
    const L = inSpace(Wi, matrixOf(id));
    out = updateCurve(out, id, (c) => transformCurve(c, L));
  });
  return out;
}

// --- the editor's side --------------------------------------------------------------------------
export const HANDLE_PX = 5; // half the side of a handle square
export const ROTATE_PX = 22; // the rotate zone reaches this far outside a corner

/** The selected curves (2 or more) that still exist, in document order, with their world boxes. */
export function multiOf(ed) {
  const ids = ed.selection.curves ?? [];
  if (ids.length < 2) return null;
  const set = new Set(ids);
  const curves = ed.doc.curves.filter((c) => set.has(c.id));
  if (curves.length < 2) return null;
  const boxes = curves.map((c) => worldBox(c, ed.matrixOf(c.id)));
  const box = unionBox(boxes);
  return box && { curves, ids: curves.map((c) => c.id), boxes, box };
}

/** The screen positions of the box's eight handles: { handle: [hx, hy], s: [x, y] }. */
export function boxHandles(ed, box) {
  const out = [];
  for (const hy of [-1, 0, 1]) for (const hx of [-1, 0, 1]) {
    if (!hx && !hy) continue;
    const c = boxCentre(box);
    const w = [hx < 0 ? box.min[0] : hx > 0 ? box.max[0] : c[0], hy < 0 ? box.min[1] : hy > 0 ? box.max[1] : c[1]];
    out.push({ handle: [hx, hy], s: worldToScreen(ed.camera, w) });
  }
  return out;
}

/**
 * What of the multi-selection's box is under a screen point: { kind: 'scale', handle } for a
 * handle, { kind: 'rotate', corner } just outside a corner, { kind: 'move' } inside the box,
 * or null.
 */
export function boxHit(ed, multi, s) {
  if (!multi) return null;
  const hs = boxHandles(ed, multi.box);
  for (const h of hs) if (Math.abs(h.s[0] - s[0]) <= HANDLE_PX + 2 && Math.abs(h.s[1] - s[1]) <= HANDLE_PX + 2) return { kind: 'scale', handle: h.handle };
  const a = worldToScreen(ed.camera, multi.box.min), b = worldToScreen(ed.camera, multi.box.max);
  const x0 = Math.min(a[0], b[0]), x1 = Math.max(a[0], b[0]), y0 = Math.min(a[1], b[1]), y1 = Math.max(a[1], b[1]);
  const inside = s[0] >= x0 && s[0] <= x1 && s[1] >= y0 && s[1] <= y1;
  if (inside) return { kind: 'move' };
  for (const h of hs) {
    if (!h.handle[0] || !h.handle[1]) continue;
    const d = Math.hypot(h.s[0] - s[0], h.s[1] - s[1]);
    if (d <= ROTATE_PX) return { kind: 'rotate', corner: h.handle };
  }
  return null;
}

/** The CSS cursor for a box hit. */
export function boxCursor(hit) {
  if (!hit) return null;
  if (hit.kind === 'move') return 'move';
  if (hit.kind === 'rotate') return 'alias';
  const [hx, hy] = hit.handle;
  if (!hx) return 'ns-resize';
  if (!hy) return 'ew-resize';
  return hx === hy ? 'nwse-resize' : 'nesw-resize';
}

/** The overlay drawer: the selected curves outlined, their box and its handles. */
export function drawMultiBox(ctx, ed, dpr) {
  const multi = multiOf(ed);
  if (!multi) return;
  // The selected curves in the accent colour, over their own strokes.
  for (const c of multi.curves) {
    if (c.hidden) continue;
    worldTransform(ctx, ed.camera, dpr, ed.matrixOf(c.id));
    ctx.beginPath(); drawCurve(ctx, c);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1.5; ctx.stroke();
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const a = worldToScreen(ed.camera, multi.box.min), b = worldToScreen(ed.camera, multi.box.max);
  ctx.strokeStyle = '#2563eb'; ctx.lineWidth = 1;
  ctx.setLineDash([4, 3]);
  ctx.strokeRect(Math.round(Math.min(a[0], b[0])) + 0.5, Math.round(Math.min(a[1], b[1])) + 0.5, Math.round(Math.abs(b[0] - a[0])), Math.round(Math.abs(b[1] - a[1])));
  ctx.setLineDash([]);
  // Each selected curve's own box, faint, so one sees which curves are in the selection.
  ctx.strokeStyle = 'rgba(37, 99, 235, 0.45)';
  for (const bx of multi.boxes) {
    if (!bx) continue;
    const p = worldToScreen(ed.camera, bx.min), q = worldToScreen(ed.camera, bx.max);
    ctx.strokeRect(Math.round(Math.min(p[0], q[0])) + 0.5, Math.round(Math.min(p[1], q[1])) + 0.5, Math.round(Math.abs(q[0] - p[0])), Math.round(Math.abs(q[1] - p[1])));
  }
  ctx.fillStyle = '#ffffff'; ctx.strokeStyle = '#2563eb';
  for (const h of boxHandles(ed, multi.box)) {
    const x = Math.round(h.s[0]) + 0.5, y = Math.round(h.s[1]) + 0.5;
    ctx.fillRect(x - HANDLE_PX, y - HANDLE_PX, 2 * HANDLE_PX, 2 * HANDLE_PX);
    ctx.strokeRect(x - HANDLE_PX, y - HANDLE_PX, 2 * HANDLE_PX, 2 * HANDLE_PX);
  }
}

/** Apply W (world) to the selected curves as one undo step. */
function applyToMulti(ed, W, label, perCurve = null) {
  const multi = multiOf(ed);
  if (!multi) return false;
  let doc;
  try { doc = transformCurves(ed.doc, multi.ids, W, (id) => ed.matrixOf(id), perCurve); } catch (err) {
    ed.notify(`That edit was not made: ${err.message}.`, 'error');
    return false;
  }
  return ed.apply(doc, label);
}

/** The actions on a multi-selection; each is one undo step. Returns true when it applied. */
export const multiActions = {
  align(ed, mode) {
    const multi = multiOf(ed);
    if (!multi) return false;
    const d = alignDeltas(multi.boxes, mode);
    return applyToMulti(ed, null, `Align ${mode}`, d.map(translation));
  },
  distribute(ed, axis) {
    const multi = multiOf(ed);
    if (!multi) return false;
    const d = distributeDeltas(multi.boxes, axis);
    return applyToMulti(ed, null, axis === 'x' ? 'Distribute horizontally' : 'Distribute vertically', d.map(translation));
  },
  flip(ed, direction) {
    const multi = multiOf(ed);
    return !!multi && applyToMulti(ed, flipAbout(multi.box, direction), direction === 'horizontal' ? 'Flip horizontal' : 'Flip vertical');
  },
  nudge(ed, dx, dy) { return applyToMulti(ed, translation([dx, dy]), 'Nudge curves'); },
  delete(ed) {
    const multi = multiOf(ed);
    if (!multi) return false;
    let doc = ed.doc;
    for (const id of multi.ids) doc = removeCurve(doc, id);
    if (!ed.apply(doc, `Delete ${multi.ids.length} curves`)) return false;
    ed.select(null);
    return true;
  },
  duplicate(ed) {
    const multi = multiOf(ed);
    if (!multi) return false;
    let doc = ed.doc;
    const ids = [];
    try {
      for (const id of multi.ids) { const r = duplicateCurve(doc, id); doc = r.doc; ids.push(r.id); }
    } catch (err) {
      ed.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return false;
    }
    if (!ed.apply(doc, `Duplicate ${ids.length} curves`)) return false;
    ed.selectCurves(ids);
    return true;
  },
  /** Ctrl+A: every visible curve that is drawn now (a single curve: all its keys). */
  selectAllCurves(ed) {
    const ids = ed.doc.curves.filter((c) => !c.hidden && ed.curveShown(c.id)).map((c) => c.id);
    if (ids.length === 1) { const c = curveById(ed.doc, ids[0]); ed.select(c.id, c.keys.map((_, i) => i)); } else ed.selectCurves(ids);
  },
};

/** The world transform of a box drag: memory { kind, handle?, box, startWorld } and the pointer now. */
export function dragTransform(drag, world, { shiftKey = false, altKey = false } = {}) {
  const delta = [world[0] - drag.startWorld[0], world[1] - drag.startWorld[1]];
  if (drag.kind === 'scale') {
    const { sx, sy, anchor } = handleScale(drag.box, drag.handle, delta, { uniform: shiftKey, fromCentre: altKey });
    return scaleAbout(anchor, sx, sy);
  }
  if (drag.kind === 'rotate') {
    const c = boxCentre(drag.box);
    return rotateAbout(c, sweptAngle(c, drag.startWorld, world, shiftKey ? Math.PI / 12 : 0));
  }
  return translation(delta);
}
