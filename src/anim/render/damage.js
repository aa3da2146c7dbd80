// Damage tracking for the Canvas2D back end: a frame is redrawn only where it differs from the
// last frame drawn on the same canvas. An item that changed (its matrix, alpha, curves or skip)
// damages its box in the old frame and in the new one; the damaged rectangles, rounded out to
// whole device pixels, become the clip, and every item that meets them is drawn again in order.
// Pixel-aligned rectangular clips cover a pixel fully or not at all, so the pixels inside are
// exactly those of a full redraw (the renderer test compares both). A change of canvas size,
// view, background or of the list of items redraws everything, and so does damage covering most
// of the canvas (clipping would cost more than it saves).
import { bounds } from '../../splines/index.js';

const boxes = new WeakMap(); // curve -> [x0, y0, x1, y1] in local units, stroke included
const AA = 2; // device pixels of antialiasing around a shape
const FULL = 0.6; // damage above this share of the canvas: redraw everything

function curveBox(c) {
  let b = boxes.get(c);
  if (!b) {
    const { min, max } = bounds(c), w = c.style.stroke !== 'none' ? (c.style.width || 0) / 2 : 0;
    b = [min[0] - w, min[1] - w, max[0] + w, max[1] + w];
    boxes.set(c, b);
  }
  return b;
}

/** Device-pixel box [x0, y0, x1, y1] of an item drawn with device matrix D = dpr · view. */
export function itemBox(item, D) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of item.curves) {
    if (c.hidden || !c.keys.length) continue;
    const b = curveBox(c);
    if (b[0] < x0) x0 = b[0];
    if (b[1] < y0) y0 = b[1];
    if (b[2] > x1) x1 = b[2];
    if (b[3] > y1) y1 = b[3];
  }
  if (x0 > x1) return null;
  const m = item.matrix ?? [1, 0, 0, 1, 0, 0];
  const a = D[0] * m[0] + D[2] * m[1], b = D[1] * m[0] + D[3] * m[1], c = D[0] * m[2] + D[2] * m[3];
  const d = D[1] * m[2] + D[3] * m[3], e = D[0] * m[4] + D[2] * m[5] + D[4], f = D[1] * m[4] + D[3] * m[5] + D[5];
  let X0 = Infinity, Y0 = Infinity, X1 = -Infinity, Y1 = -Infinity;
  for (const [x, y] of [[x0, y0], [x1, y0], [x0, y1], [x1, y1]]) {
    const X = a * x + c * y + e, Y = b * x + d * y + f;
    if (X < X0) X0 = X;
    if (Y < Y0) Y0 = Y;
    if (X > X1) X1 = X;
    if (Y > Y1) Y1 = Y;
  }
  return [X0 - AA, Y0 - AA, X1 + AA, Y1 + AA];
}

const sameMatrix = (p, q) => p === q || (!!p && !!q && p[0] === q[0] && p[1] === q[1] && p[2] === q[2] && p[3] === q[3] && p[4] === q[4] && p[5] === q[5]);

function sameItem(p, q) {
  if (p === q) return true;
  if (p.id !== q.id || p.fillRule !== q.fillRule || (p.alpha ?? 1) !== (q.alpha ?? 1) || p.skip !== q.skip) return false;
  if (!sameMatrix(p.matrix, q.matrix) || p.curves.length !== q.curves.length) return false;
  for (let i = 0; i < p.curves.length; i++) if (p.curves[i] !== q.curves[i]) return false;
  return true;
}

/**
 * What to redraw of `frame` after `last` (the state this returns): { state, clip } where clip is
 * null (everything), [] (nothing changed) or a list of whole-pixel rectangles [x, y, w, h].
 */
export function damage(last, frame, D, width, height) {
  const items = frame.items;
  const state = { width, height, background: frame.background ?? null, D, items, boxes: null };
  if (!last || last.width !== width || last.height !== height || last.background !== state.background
    || !sameMatrix(last.D, D) || last.items.length !== items.length) return { state, clip: null };
  const rects = [];
  const oldBoxes = last.boxes ?? last.items.map((it) => itemBox(it, D));
  const newBoxes = new Array(items.length);
  for (let i = 0; i < items.length; i++) {
    const p = last.items[i], q = items[i];
    if (p.id !== q.id) return { state, clip: null };
    if (sameItem(p, q)) { newBoxes[i] = oldBoxes[i]; continue; }
    newBoxes[i] = itemBox(q, D);
    if (oldBoxes[i]) rects.push(oldBoxes[i]);
    if (newBoxes[i]) rects.push(newBoxes[i]);
  }
  state.boxes = newBoxes;
  const clip = [];
  let area = 0;
  for (const [x0, y0, x1, y1] of rects) {
    const X0 = Math.max(0, Math.floor(x0)), Y0 = Math.max(0, Math.floor(y0));
    const X1 = Math.min(width, Math.ceil(x1)), Y1 = Math.min(height, Math.ceil(y1));
    if (X1 <= X0 || Y1 <= Y0) continue;
    clip.push([X0, Y0, X1 - X0, Y1 - Y0]);
    area += (X1 - X0) * (Y1 - Y0);
  }
  if (area > FULL * width * height) return { state, clip: null };
  state.clipBoxes = clip;
  return { state, clip };
}

/** Whether device box b meets any of the clip rectangles. */
export function meets(b, clip) {
  if (!b) return false;
  for (const [x, y, w, h] of clip) if (b[0] < x + w && b[2] > x && b[1] < y + h && b[3] > y) return true;
  return false;
}
