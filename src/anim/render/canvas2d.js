// The Canvas2D back end: one cached Path2D per curve (and per compound fill), then for every
// item setTransform(dpr · view · matrix), fill, stroke. Widths and dash lengths are in the item's
// local units, so the context's transform scales them as SVG does (non-uniform scales make
// elliptic pens).
//
// Paint order of an item (the same in every back end):
//   fillRule null: curve by curve, each filled curve's fill (nonzero; an open curve is closed
//                  implicitly for its fill, as in SVG) and then its stroke;
//   fillRule set:  the compound fill of the item's curves (the first filled curve's colour and
//                  fill opacity), then every curve's stroke in order.
// Alpha is per paint (globalAlpha = item alpha · opacity · fillOpacity or strokeOpacity), not a
// group layer: where an item's stroke overlaps its own fill, the fill shows through a translucent
// stroke (src/doc/style.js says why; the WebGL2 back end and the exports do the same).
// Caps, joins (miter limit 4, as SVG) and dashes (with their offset) are the curve's own.
// Only what can reach the canvas is drawn (canvas2d-far.js): a curve whose box (with its pen)
// misses the canvas is skipped, and a curve under an extreme transform (coordinates past 1e6 px, or a pen wider than
// twice the canvas's diagonal) is cut to the view first (canvas2d-far.js, farpath.js), so a node at
// scale 1e9 costs what the screen shows, not seconds of raster. (The player's own file loads those
// with its parts file, for documents with large scales: player-parts.js.)
import { curvePath, skipPath, compoundPath, compoundPaint } from './paths.js';
import { fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf, movesWhole, MITER_LIMIT } from '../../doc/paint.js';
import { paints } from './color.js';
import { sizeCanvas } from './size.js';
import { farItem } from './canvas2d-far.js';

export function createCanvas2D(canvas, { reason = 'Canvas2D' } = {}) {
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Canvas2D is not available on this canvas');
  let dpr = 1;
  const backend = {
    backend: 'canvas2d', canvas,
    info: { renderer: 'Canvas2D', software: false, reason }, // software: about GL; Canvas2D may rasterise on the CPU either way
    resize(widthCss, heightCss, ratio = 1) {
      dpr = ratio;
      sizeCanvas(canvas, widthCss, heightCss, ratio);
    },
    draw(frame) { drawFrame(ctx, frame, dpr); },
    readPixels(x, y, w, h) { return ctx.getImageData(x, y, w, h).data; },
    dispose() {},
  };
  return backend;
}

/** Draw a frame into any Canvas2D context whose canvas is in device pixels. */
export function drawFrame(ctx, frame, dpr = 1) {
  const { width, height } = ctx.canvas;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.globalCompositeOperation = 'source-over';
  // Cleared first: a translucent background (#rrggbbaa) must not pile up over the last frame.
  ctx.clearRect(0, 0, width, height);
  resetPen(ctx);
  if (frame.background) { ctx.fillStyle = frame.background; ctx.fillRect(0, 0, width, height); }
  ctx.miterLimit = MITER_LIMIT;
  const v = frame.view ?? [1, 0, 0, 1, 0, 0];
  // dpr · view, once per frame.
  const V0 = dpr * v[0], V1 = dpr * v[1], V2 = dpr * v[2], V3 = dpr * v[3], V4 = dpr * v[4], V5 = dpr * v[5];
  for (const item of frame.items) {
    const alpha = item.alpha ?? 1;
    if (!(alpha > 0)) continue;
    const m = item.matrix;
    const M = m
      ? [V0 * m[0] + V2 * m[1], V1 * m[0] + V3 * m[1], V0 * m[2] + V2 * m[3], V1 * m[2] + V3 * m[3], V0 * m[4] + V2 * m[5] + V4, V1 * m[4] + V3 * m[5] + V5]
      : [V0, V1, V2, V3, V4, V5];
    ctx.setTransform(M[0], M[1], M[2], M[3], M[4], M[5]);
    const a = alpha > 1 ? 1 : alpha;
    const skip = item.skip ?? null, curves = item.curves;
    // An item with a curve off the canvas or under an extreme transform is drawn by canvas2d-far.js.
    if (farItem(ctx, item, M, width, height, a, PAINT)) continue;
    if (item.fillRule) {
      const path = compoundPath(curves, skip), by = path && compoundPaint(curves);
      if (by) fillWith(ctx, path, by.style, a, item.fillRule);
      for (let i = 0; i < curves.length; i++) strokeCurve(ctx, curves[i], skip, a);
    } else {
      for (let i = 0; i < curves.length; i++) {
        const c = curves[i];
        if (c.hidden) continue;
        if (c.style.fill !== 'none' && c.keys.length >= 2 && !skip?.has(c.id)) fillWith(ctx, curvePath(c), c.style, a, 'nonzero');
        strokeCurve(ctx, c, skip, a);
      }
    }
  }
  ctx.globalAlpha = 1;
  resetPen(ctx);
}

// What canvas2d-far.js paints with: the same pen state as this module's own strokes.
const PAINT = { fillWith, strokeCurve, setPen, resetPen };

function fillWith(ctx, path, style, alpha, rule) {
  const k = alpha * fillAlpha(style);
  if (!(k > 0)) return;
  ctx.globalAlpha = k; ctx.fillStyle = style.fill;
  ctx.fill(path, rule);
}

// The pen last set on a context within a frame (cap, join, dash), so that a frame of strokes in one
// style sets each only once (a Canvas2D property set parses its string every time). drawFrame
// resets it first, so state left by other drawing on the same context never leaks in.
const pens = new WeakMap();

/** Set a context's pen from a style: width, cap, join, dash (lengths in the context's current units). */
function setPen(ctx, style) {
  let pen = pens.get(ctx);
  if (!pen) pens.set(ctx, pen = { cap: null, join: null, dash: null, offset: 0 });
  ctx.lineWidth = style.width;
  const cap = capOf(style), join = joinOf(style), dash = dashOf(style), offset = dash ? dashOffsetOf(style) : 0;
  if (cap !== pen.cap) ctx.lineCap = pen.cap = cap;
  if (join !== pen.join) ctx.lineJoin = pen.join = join;
  if (dash !== pen.dash) { ctx.setLineDash(dash ?? []); pen.dash = dash; }
  if (offset !== pen.offset) ctx.lineDashOffset = pen.offset = offset;
}

/** Forget the pen of a context (its dash is reset: the next setPen sets everything). */
function resetPen(ctx) {
  ctx.setLineDash([]); ctx.lineDashOffset = 0;
  pens.set(ctx, { cap: null, join: null, dash: null, offset: 0 });
}

function strokeCurve(ctx, c, skip, alpha) {
  const { style } = c, { stroke, width } = style;
  if (c.hidden || stroke === 'none' || !(width > 0) || !paints(stroke)) return;
  const s = skip?.get(c.id);
  if (s && movesWhole(c)) return; // drawn whole by the overlay during the drag
  const k = alpha * strokeAlpha(style);
  if (!(k > 0)) return;
  ctx.globalAlpha = k; ctx.strokeStyle = stroke; setPen(ctx, style);
  ctx.stroke(s ? skipPath(c, s) : curvePath(c));
}
