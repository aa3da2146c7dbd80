// Several curves at once: the selection of whole curves (editor.selection.curves), their bounding
// box, and the transforms of the lot (move, scale, rotate, flip, align, distribute).
// The first part is pure (boxes and affine matrices in world space); the second binds it to an
// editor (the box's turn, the selection's box, the actions, the end of a box drag); the box's
// screen side (handles, hits, cursors, the overlay drawer) is multibox.js, re-exported here.
// A transform W is given in world space. A curve of a scene node lives in its node's space, whose
// world matrix is M: the curve's keys are mapped by inv(M)·W·M, so what is drawn moves by W.
// transformCurve (splines/affine.js) maps a curve exactly: points (keys, Bezier handles, B-spline
// and Catmull-Rom keys) by the affine map, Hermite rates by its linear part.
import { bounds, transformCurve, multiplyAffine, invertAffine, applyAffine, applyLinear } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { updateCurve, removeCurve, duplicateCurve, curveById } from '../doc/commands.js';
import { screenToWorld } from './camera.js';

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
// The box of several curves may be turned (after a rotation, as in Figma and Illustrator): its
// frame is world = F·local with F the rotation by `angle` about the origin, and its box is the
// union of the curves' exact bounds in that frame. The turn is editor view state (not in the
// document): it lasts while the same curves stay selected and the rotation that made it is in
// the undo history (undone: the box is upright again), and resets on any other selection.
export { HANDLE_PX, ROTATE_PX, boxHandles, boxCorners, boxHit, boxCursor, drawMultiBox } from './multibox.js';

const turns = new WeakMap(); // editor -> { key: the curves' ids, marks: [{ doc, angle }] oldest first }
const watched = new WeakSet();
const keyOf = (ids) => ids.join('\u0000');

/**
 * The turn of the selected curves' box in radians (0: upright): the angle recorded with the
 * latest document of the undo history, up to the present, that a rotation made.
 */
export function turnOf(ed) {
  const t = turns.get(ed);
  if (!t || t.key !== keyOf(ed.selection.curves ?? [])) return 0;
  const h = ed.history;
  for (let i = t.marks.length - 1; i >= 0; i--) {
    const { doc, angle } = t.marks[i];
    if (h.present === doc || h.past.includes(doc)) return angle;
  }
  return 0;
}

/** The box of the selected curves is turned by `angle` (radians) from the present document on. */
export function setTurn(ed, angle) {
  const ids = ed.selection.curves ?? [];
  if (ids.length < 2) { turns.delete(ed); return; }
  let a = Math.atan2(Math.sin(angle), Math.cos(angle));
  if (Math.abs(a) < 1e-12) a = 0;
  const key = keyOf(ids), t = turns.get(ed);
  const marks = t?.key === key ? t.marks.filter((m) => m.doc !== ed.history.present).slice(-49) : [];
  turns.set(ed, { key, marks: [...marks, { doc: ed.history.present, angle: a }] });
  if (!watched.has(ed)) {
    watched.add(ed);
    ed.on((what) => { if (what.selection && turns.get(ed)?.key !== keyOf(ed.selection.curves ?? [])) turns.delete(ed); });
  }
}

/** The frame matrix F of a turn: world = F·local. */
export const frameOf = (angle) => rotateAbout([0, 0], angle);

/** W given in the frame of a turn, in world: F·W·inv(F). */
export const inFrame = (W, angle) => (angle ? multiplyAffine(frameOf(angle), multiplyAffine(W, frameOf(-angle))) : W);

/** The exact box of a curve (world matrix M or null) in the frame turned by `angle`. */
export function frameBox(curve, M, angle) {
  if (!angle) return worldBox(curve, M);
  return worldBox(curve, M ? multiplyAffine(frameOf(-angle), M) : frameOf(-angle));
}

/** A point of a (turned) box's frame in world. */
export const frameToWorld = (box, p) => (box.angle ? applyAffine(frameOf(box.angle), p) : p);

/**
 * The selected curves (2 or more) that still exist, in document order: { curves, ids, boxes (each
 * curve's upright world box), frameBoxes (each in the box's frame), angle, box }. box is the union
 * in the frame, { min, max } and, when turned, its `angle`.
 */
export function multiOf(ed) {
  const ids = ed.selection.curves ?? [];
  if (ids.length < 2) return null;
  const set = new Set(ids);
  const curves = ed.doc.curves.filter((c) => set.has(c.id));
  if (curves.length < 2) return null;
  const boxes = curves.map((c) => worldBox(c, ed.matrixOf(c.id)));
  const angle = turnOf(ed);
  const frameBoxes = angle ? curves.map((c) => frameBox(c, ed.matrixOf(c.id), angle)) : boxes;
  const u = unionBox(frameBoxes);
  const box = u && (angle ? { ...u, angle } : u);
  return box && { curves, ids: curves.map((c) => c.id), boxes, frameBoxes, angle, box };
}

function notMulti(ed, what) {
  ed.notify(`${what}: select two or more curves first (Shift-click them, or Ctrl+A).`, 'info', { key: 'arrange-number' });
  return false;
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
  // A turned box flips along its own axes (the mirror is taken in its frame, which it keeps).
  flip(ed, direction) {
    const multi = multiOf(ed);
    return !!multi && applyToMulti(ed, inFrame(flipAbout(multi.box, direction), multi.angle), direction === 'horizontal' ? 'Flip horizontal' : 'Flip vertical');
  },
  /** Rotate by `degrees` (clockwise on screen) about the box's centre; the box keeps the turn. */
  rotate(ed, degrees) {
    const multi = multiOf(ed);
    if (!multi) return notMulti(ed, 'Rotate');
    const d = Number(degrees);
    if (!Number.isFinite(d) || Math.abs(d) > 360) { ed.notify(`Rotate: give an angle in degrees between -360 and 360, not "${degrees}".`, 'error', { key: 'arrange-number' }); return false; }
    if (d === 0) return true;
    const a = (d * Math.PI) / 180;
    if (!applyToMulti(ed, rotateAbout(frameToWorld(multi.box, boxCentre(multi.box)), a), `Rotate curves ${+d.toFixed(6)}°`)) return false;
    setTurn(ed, multi.angle + a);
    return true;
  },
  /** Scale by `percent` (100: unchanged) about the box's centre, both axes alike. */
  scale(ed, percent) {
    const multi = multiOf(ed);
    if (!multi) return notMulti(ed, 'Scale');
    const p = Number(percent);
    if (!Number.isFinite(p) || p < 1 || p > 10000) { ed.notify(`Scale: give a percentage from 1 to 10000, not "${percent}".`, 'error', { key: 'arrange-number' }); return false; }
    if (p === 100) return true;
    const c = frameToWorld(multi.box, boxCentre(multi.box));
    return applyToMulti(ed, scaleAbout(c, p / 100, p / 100), `Scale curves ${+p.toFixed(6)}%`);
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

/**
 * The world transform of a box drag: memory { kind, handle?, box, startWorld } and the pointer
 * now. A turned box (box.angle) scales in its own frame: the handle's opposite side stays.
 */
export function dragTransform(drag, world, { shiftKey = false, altKey = false } = {}) {
  const delta = [world[0] - drag.startWorld[0], world[1] - drag.startWorld[1]];
  const angle = drag.box.angle ?? 0;
  if (drag.kind === 'scale') {
    const local = angle ? applyLinear(frameOf(-angle), delta) : delta;
    const { sx, sy, anchor } = handleScale(drag.box, drag.handle, local, { uniform: shiftKey, fromCentre: altKey });
    return inFrame(scaleAbout(anchor, sx, sy), angle);
  }
  if (drag.kind === 'rotate') {
    const c = frameToWorld(drag.box, boxCentre(drag.box));
    return rotateAbout(c, sweptAngle(c, drag.startWorld, world, shiftKey ? Math.PI / 12 : 0));
  }
  return translation(delta);
}

/**
 * The end of a box drag (the Select tool's pointer-up): commit it, and after a rotation that was
 * made keep the box turned by the angle swept (the pointer at `e.screen`, Shift: 15° steps).
 */
export function endBoxDrag(ed, drag, e) {
  const before = ed.history.present;
  ed.commit();
  if (drag?.kind !== 'rotate' || ed.history.present === before || !e?.screen) return;
  const c = frameToWorld(drag.box, boxCentre(drag.box));
  const swept = sweptAngle(c, drag.startWorld, screenToWorld(ed.camera, e.screen), e.shiftKey ? Math.PI / 12 : 0);
  setTurn(ed, (drag.box.angle ?? 0) + swept);
  ed.emit({ overlay: true });
}
