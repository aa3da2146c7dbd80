// The Canvas2D back end's items that are not drawn as they come (canvas2d.js asks first): an item
// with a curve whose box (with its pen's reach) misses the canvas, or under a transform that puts
// its coordinates past 1e6 px or makes its pen wider than twice the canvas's diagonal (reach.js). Such an item is drawn here, in the same paint order
// (fill then stroke per curve, or the compound fill then every stroke): curves off the canvas
// skipped, curves near it drawn as always, far ones cut to the view by farpath.js (fills and
// strokes in its re-centred frame, wide pens as their sweep).
// In the player's own file this module is a stand-in until the parts file is loaded (render
// items are drawn as Canvas2D draws them until then); scripts/build.js, player-parts.js.
import { place, penReach, OUT, NEAR, FAR, WIDE } from './reach.js';
import { farFrame, traceFarFill, framePieces, strokeRuns, traceRun, sweepPolygons, traceSweep, dashRuns } from './farpath.js';
import { curvePath, compoundPath, compoundPaint } from './paths.js';
import { strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf, MITER_LIMIT } from '../../doc/paint.js';
import { paints } from './color.js';

const stroked = (c) => c.style.stroke !== 'none' && c.style.width > 0;

/**
 * Draw `item` (device matrix M set on ctx, alpha a) if it is one of those; true when drawn here,
 * false when canvas2d.js draws it as usual. `paint`: canvas2d.js's fillWith, strokeCurve, setPen, resetPen.
 */
export function farItem(ctx, item, M, w, h, a, paint) {
  const curves = item.curves, skip = item.skip ?? null;
  if (skip) return false; // a drag in progress: the editor's overlay draws the dragged parts
  const diagonal = Math.hypot(w, h), sMax = Math.hypot(M[0], M[1], M[2], M[3]); // >= the largest stretch
  const plans = [];
  let plain = true;
  for (const c of curves) {
    if (c.hidden || c.keys.length < 1) { plans.push(null); continue; }
    // null: nothing to paint (no fill, no pen), which does not make the item special.
    const fill = c.keys.length >= 2 && c.style.fill !== 'none' ? place(c, 0, M, w, h) : null;
    const stroke = stroked(c) ? place(c, penReach(c.style), M, w, h) : null;
    const wide = stroke !== null && stroke !== OUT && (c.style.width / 2) * sMax > WIDE * diagonal;
    const p = { fill, stroke: wide ? FAR : stroke };
    if ((p.fill !== null && p.fill !== NEAR) || (p.stroke !== null && p.stroke !== NEAR)) plain = false; // off the canvas or far: drawn here
    plans.push(p);
  }
  if (plain) return false;
  let frame;
  const frameOf = () => (frame === undefined ? (frame = farFrame(M, w, h)) : frame);
  const strokeOf = (c, p) => {
    if (!p || p.stroke === null || p.stroke === OUT) return;
    if (p.stroke === NEAR) paint.strokeCurve(ctx, c, null, a);
    else strokeFar(ctx, c, a, frameOf(), M, diagonal, sMax, paint);
  };
  if (item.fillRule) {
    const by = compoundPaint(curves);
    if (by) {
      const list = curves.filter((c, i) => plans[i] && c.keys.length >= 2);
      const seen = list.map((c) => place(c, 0, M, w, h));
      if (seen.some((x) => x === FAR)) fillFar(ctx, list.filter((c, i) => seen[i] !== OUT), frameOf(), by.style, a, item.fillRule, M, paint);
      else if (seen.some((x) => x === NEAR)) { const path = compoundPath(curves); if (path) paint.fillWith(ctx, path, by.style, a, item.fillRule); }
    }
    curves.forEach((c, i) => strokeOf(c, plans[i]));
  } else {
    curves.forEach((c, i) => {
      const p = plans[i];
      if (!p) return;
      if (p.fill === NEAR) paint.fillWith(ctx, curvePath(c), c.style, a, 'nonzero');
      else if (p.fill === FAR) fillFar(ctx, [c], frameOf(), c.style, a, 'nonzero', M, paint);
      strokeOf(c, p);
    });
  }
  return true;
}

// A fill cut to the view, drawn in the frame's units (the context's transform set for them, then back).
function fillFar(ctx, list, frame, style, alpha, rule, M, paint) {
  if (!frame) return;
  const p = new Path2D();
  for (const c of list) traceFarFill(p, c, frame);
  ctx.setTransform(...frame.transform);
  paint.fillWith(ctx, p, style, alpha, rule);
  ctx.setTransform(M[0], M[1], M[2], M[3], M[4], M[5]);
}

// A stroke cut to the view: runs that Canvas2D strokes, or (a pen wider than the view many times
// over) the fill of its sweep.
function strokeFar(ctx, c, alpha, frame, M, diagonal, sMax, paint) {
  const { style } = c, { stroke } = style;
  if (!paints(stroke) || !frame || c.keys.length < 2) return;
  const k = alpha * strokeAlpha(style);
  if (!(k > 0)) return;
  const wide = (style.width / 2) * sMax > WIDE * diagonal;
  const pieces = framePieces(c, frame), reach = penReach(style) + 2 / frame.sMin;
  const dash = dashOf(style), offset = dash ? dashOffsetOf(style) : 0;
  ctx.setTransform(...frame.transform);
  ctx.globalAlpha = k;
  if (wide) {
    const r = style.width / 2, p = new Path2D();
    const runs = dash ? dashRuns(pieces, dash, offset, reach, frame) : [{ pieces, closed: c.closed }];
    for (const run of runs) traceSweep(p, sweepPolygons(run.pieces, run.closed, r, joinOf(style), capOf(style), frame, MITER_LIMIT), frame);
    ctx.fillStyle = stroke;
    ctx.fill(p, 'nonzero');
  } else {
    ctx.strokeStyle = stroke; paint.setPen(ctx, style);
    for (const run of strokeRuns(pieces, c.closed, reach, frame, { measure: !!dash })) {
      const p = new Path2D();
      traceRun(p, run);
      if (dash) ctx.lineDashOffset = offset + run.before;
      ctx.stroke(p);
    }
    if (dash) paint.resetPen(ctx); // the dash offset was changed behind the pen's back
  }
  ctx.setTransform(M[0], M[1], M[2], M[3], M[4], M[5]);
}
