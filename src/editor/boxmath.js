// The pure geometry of several curves' box (multi.js binds it to the editor): affine maps about a
// point, boxes (upright, or in the frame of a turned box: world = F·local, F the rotation by the
// box's angle about the origin), align and distribute moves, the scale of a dragged handle, the
// angle swept by a rotate drag, and the world transform of a box drag. Plain numbers in and out.
// A transform W is given in world space; a curve of a scene node (world matrix M) is mapped by
// inv(M)·W·M so what is drawn moves by W (transformCurves; transformCurve maps a curve exactly).
import { bounds, transformCurve, multiplyAffine, invertAffine, applyAffine, applyLinear } from '../splines/index.js';
import { unionBox } from '../splines/bounds.js';
import { updateCurve } from '../doc/commands.js';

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

// --- the frame of a turned box -------------------------------------------------------------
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

/** Whether screen point [x, y] lies inside the convex quadrilateral q (four corners in order, either winding). */
export function insideQuad(q, [x, y]) {
  let sign = 0;
  for (let i = 0; i < 4; i++) {
    const [ax, ay] = q[i], [bx, by] = q[(i + 1) % 4];
    const cross = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    if (cross === 0) continue;
    if (sign === 0) sign = Math.sign(cross);
    else if (Math.sign(cross) !== sign) return false;
  }
  return true;
}
