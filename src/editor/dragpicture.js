// The picture of a rigid move (dragcache.js): every key of a curve moved by one offset, so the
// curve looks the same, only elsewhere. It is drawn once (render.js drawMoving: paint, outline,
// polygon, key markers) into a bitmap over the curve's box on screen, as far as MARGIN beyond the
// viewport, in whole device pixels; each frame the overlay draws the bitmap shifted by the
// offset, when that is a whole number of device pixels (a mouse moves by whole pixels). A shift
// that would show a part the bitmap cut off draws it anew where the curve is now.
import { bounds } from '../splines/index.js';
import { MITER_LIMIT } from '../doc/style.js';
import { spaceOf } from './hit.js';
import { drawMoving } from './render.js';
import { placement } from './dragcache.js';

// How far beyond the viewport the bitmap reaches, in CSS pixels: a drag within that needs no new
// one (at most (1280 + 512) x (800 + 512) x 4 bytes = 9.4 MB at dpr 1).
export const MARGIN = 256;

/**
 * The box on screen (CSS pixels) of all that drawMoving draws of a curve: the curve itself, its
 * keys (a B-spline's lie off it), its stroke's reach (a miter's too) and the key markers (8.3 px).
 */
export function screenBox(curve, sp) {
  const b = bounds(curve);
  let x0 = b.min[0], y0 = b.min[1], x1 = b.max[0], y1 = b.max[1];
  for (const k of curve.keys) {
    if (k.p[0] < x0) x0 = k.p[0];
    if (k.p[0] > x1) x1 = k.p[0];
    if (k.p[1] < y0) y0 = k.p[1];
    if (k.p[1] > y1) y1 = k.p[1];
  }
  const pts = [[x0, y0], [x1, y0], [x0, y1], [x1, y1]].map(sp.toScreen);
  const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
  // The largest stretch of the pen: the linear part's Frobenius norm bounds it.
  const [a, bb, c, d] = sp.matrix ?? [sp.scale, 0, 0, sp.scale];
  const pad = (curve.style?.width || 0) * Math.hypot(a, bb, c, d) * MITER_LIMIT / 2 + 12;
  return [Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) + pad, Math.max(...ys) + pad];
}

/**
 * Whether a picture of `region` (CSS pixels, where it was drawn) of a curve whose box was `box`,
 * shifted by (sx, sy) CSS pixels, holds all of that curve that a viewport of width x height shows.
 */
export function covers(region, box, sx, sy, width, height) {
  const x0 = Math.max(box[0], -sx), y0 = Math.max(box[1], -sy), x1 = Math.min(box[2], width - sx), y1 = Math.min(box[3], height - sy);
  return x1 <= x0 || y1 <= y0 || (x0 >= region[0] && y0 >= region[1] && x1 <= region[2] && y1 <= region[3]);
}

/**
 * The pictures of one view's editor: build(doc, dynamic, dpr) at a drag's start, place(draft,
 * dynamic, dpr) each frame, release() after. stats.pictures counts the bitmaps drawn.
 */
export function createDragPicture(editor, stats = {}) {
  let canvas = null, current = null;
  const spaceFor = (curve) => spaceOf(editor.camera, editor.matrixOf?.(curve.id) ?? null);

  function draw(doc, d, dpr) {
    const curve = doc.curves.find((c) => c.id === d.curveId);
    const { width, height } = editor.viewport, sp = spaceFor(curve), box = screenBox(curve, sp);
    const x = Math.floor(Math.max(box[0], -MARGIN) * dpr), y = Math.floor(Math.max(box[1], -MARGIN) * dpr);
    const w = Math.max(0, Math.ceil(Math.min(box[2], width + MARGIN) * dpr) - x);
    const h = Math.max(0, Math.ceil(Math.min(box[3], height + MARGIN) * dpr) - y);
    canvas ??= document.createElement('canvas');
    canvas.width = Math.max(1, w); canvas.height = Math.max(1, h); // also clears it
    if (w && h) {
      // The editor seen through a viewport whose corner is the bitmap's.
      const cam = editor.camera, zy = cam.zoomY ?? cam.zoom;
      const seen = Object.create(editor, {
        camera: { value: { ...cam, x: cam.x + x / dpr / cam.zoom, y: cam.y + y / dpr / zy } },
        viewport: { value: { width: w / dpr, height: h / dpr } },
      });
      drawMoving(canvas.getContext('2d'), seen, dpr, doc, d);
    }
    stats.pictures = (stats.pictures ?? 0) + 1;
    current = { id: d.curveId, x, y, region: [x / dpr, y / dpr, (x + w) / dpr, (y + h) / dpr], box, anchor: sp.toScreen(curve.keys[0].p) };
  }

  return {
    /** Draw the moving curve of `doc` (dynamic: dragcache.js's, with its segments). */
    build(doc, d, dpr) { draw(doc, d, dpr); },
    /**
     * Where the picture goes for the curve as it is in `draft`: { canvas, x, y } (device pixels
     * of its corner), or null when the move is not a whole number of pixels (drawn directly).
     */
    place(draft, d, dpr) {
      const curve = draft.curves.find((c) => c.id === current.id);
      let s = placement(current.anchor, spaceFor(curve).toScreen(curve.keys[0].p), dpr);
      if (!s) return null;
      const { width, height } = editor.viewport;
      if (!covers(current.region, current.box, s[0] / dpr, s[1] / dpr, width, height)) { draw(draft, { ...d, curve }, dpr); s = [0, 0]; }
      return { canvas, x: current.x + s[0], y: current.y + s[1] };
    },
    /** The drag is over: the bitmap's memory back (9 MB at 1280 x 800), the canvas kept. */
    release() { current = null; if (canvas) canvas.width = canvas.height = 1; },
  };
}
