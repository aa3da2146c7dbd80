// Per-curve triangles for WebGL2, cached by curve identity and by level of detail. Level L
// flattens with a local tolerance of tolPx / 2^L, right for any on-screen scale up to 2^L (the
// back end picks L from the largest stretch of the item's device matrix, with some slack so that
// a scale animation does not re-tessellate every frame).
import { flattenCurve, boxOf } from './flatten.js';
import { fanTriangles, directFan, strokeTriangles, dotTriangles, dedupe, dedupeFlags } from './tessellate.js';
import { arcLengths, cornersOf, dashPieces } from './dash.js';
import { runsWithout } from './paths.js';
import { paints } from './color.js';
import { capOf, joinOf, dashOf, dashOffsetOf } from '../../doc/paint.js';
import { unionBox } from '../../splines/bounds.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

// Bounded by size (splines/derivedcache.js): the history keeps earlier curves alive, not their triangles.
const cache = createDerivedCache();
const KEEP_LEVELS = 3;
// A dashed stroke of more dashes than this is drawn solid (a pattern far finer than the curve
// is long: Canvas2D would draw every dash; here it would be millions of triangles).
export const MAX_DASHES = 100000;
// Dash lengths are measured as Chromium measures them, to 0.5 device pixels (dash.js).
const MEASURE_PX = 0.5;

/** The level of detail for a largest device stretch s. */
export const levelFor = (s) => Math.max(-24, Math.min(24, Math.ceil(Math.log2(s > 0 ? s : 1))));

/** Whether geometry made at `level` is still right for stretch s: at most 1.5 x too coarse, 4 x too fine. */
export const levelFits = (level, s) => s <= 1.5 * 2 ** level && s >= 2 ** level / 4;

/**
 * { stroke, strokeCentres, strokeBox, flat, tol } of a curve at a level (strokeCentres: the
 * centre each stroke vertex is offset from, for hairlines: stroke.js), and through fillOf() its fill:
 * { contour, fan, direct, fillBox }. contour: the closed polyline (an open curve is closed
 * implicitly, as SVG fills it); fan: its fan triangles (for the stencil); direct: a tiling of it
 * when there is one (drawn without the stencil); stroke: stroke triangles with the curve's cap,
 * join and dash (null when the curve has no visible stroke).
 */
export function curveGeometry(curve, level, tolPx) {
  let levels = cache.get(curve);
  if (!levels) cache.set(curve, levels = new Map(), curve.keys.length);
  let g = levels.get(level);
  if (g) return g;
  const tol = tolPx / 2 ** level, flat = flattenCurve(curve, tol);
  g = { flat, tol, filled: false, contour: null, fan: null, direct: null, fillBox: null, stroke: null, strokeCentres: null, strokeBox: null, skipped: null, corners: null };
  const { style } = curve, { stroke, width } = style;
  if (stroke !== 'none' && width > 0 && paints(stroke) && flat.count >= 2) {
    // Where the join is styled: only at corner keys, and only matters for miter and bevel.
    g.corners = joinOf(style) === 'round' ? null : cornersOf(curve, flat);
    const centres = [];
    g.stroke = new Float32Array(strokeOf(curve, flat, g.corners, width / 2, tol, MEASURE_PX / 2 ** level, centres));
    g.strokeCentres = new Float32Array(centres);
    const cap = capOf(style), join = joinOf(style);
    g.strokeBox = pad(boxOf(flat.points), (width / 2) * (join === 'miter' ? 4 : cap === 'square' ? Math.SQRT2 : 1));
  }
  if (levels.size >= KEEP_LEVELS) levels.delete(levels.keys().next().value);
  levels.set(level, g);
  return g;
}

/** The curve's geometry with its fill fields made (once): contour, fan, direct, fillBox (null without area). */
export function fillOf(curve, level, tolPx) {
  const g = curveGeometry(curve, level, tolPx);
  if (g.filled) return g;
  g.filled = true;
  const { flat } = g;
  if (flat.count >= 3) {
    const contour = dedupeFlags(flat.points, 0, flat.count - 1, true, null).pts;
    if (contour.length >= 6) {
      g.contour = contour;
      g.fan = fanTriangles([contour]);
      g.direct = directFan(contour);
      g.fillBox = boxOf(contour);
    }
  }
  return g;
}

// The whole stroke: solid (closed curves closed), or dash by dash, each an open piece with caps.
function strokeOf(curve, flat, corners, h, tol, measureTol, centres) {
  const { style } = curve, pen = { cap: capOf(style), join: joinOf(style), corners: null, centres }, out = [];
  const dash = dashOf(style);
  const pieces = dash ? dashPieces(flat.points, arcLengths(curve, flat, measureTol), corners, curve.closed, dash, dashOffsetOf(style), MAX_DASHES) : null;
  if (!pieces) {
    const { pts, flags } = corners ? dedupeFlags(flat.points, 0, flat.count - 1, curve.closed, corners) : { pts: dedupe(flat.points, 0, flat.count - 1, curve.closed), flags: null };
    pen.corners = flags;
    return strokeTriangles(pts, curve.closed && pts.length >= 6, h, tol, out, pen);
  }
  for (const p of pieces) {
    const { pts, flags } = dedupeFlags(p.pts, 0, p.pts.length / 2 - 1, false, p.corners);
    if (pts.length === 2) dotTriangles(pts[0], pts[1], h, tol, pen.cap, out, centres);
    else { pen.corners = flags; strokeTriangles(pts, false, h, tol, out, pen); }
  }
  return out;
}

/**
 * { tris, centres }: stroke triangles of the curve without the segments in skip (open runs with
 * caps) and their vertices' centres; the last one is cached.
 */
export function skippedStroke(curve, level, tolPx, skip) {
  const g = curveGeometry(curve, level, tolPx);
  if (!g.stroke) return null;
  if (g.skipped?.skip === skip) return g.skipped;
  const { points, starts } = g.flat, out = [], centres = [], { style } = curve;
  const pen = { cap: capOf(style), join: joinOf(style), corners: null, centres };
  for (const [i, j] of runsWithout(starts.length - 1, skip)) {
    const { pts, flags } = g.corners ? dedupeFlags(points, starts[i], starts[j + 1], false, g.corners) : { pts: dedupe(points, starts[i], starts[j + 1], false), flags: null };
    pen.corners = flags;
    strokeTriangles(pts, false, style.width / 2, g.tol, out, pen);
  }
  g.skipped = { skip, tris: new Float32Array(out), centres: new Float32Array(centres) };
  return g.skipped;
}

const pad = (b, r) => [b[0] - r, b[1] - r, b[2] + r, b[3] + r];

/**
 * Union of this module's flat boxes [x0, y0, x1, y1] (nulls ignored), or null: the splines' one
 * union of boxes (splines/bounds.js), converted to and from its { min, max } shape.
 */
export function unionFlatBox(boxes) {
  const u = unionBox(boxes.map((b) => b && { min: [b[0], b[1]], max: [b[2], b[3]] }));
  return u && [u.min[0], u.min[1], u.max[0], u.max[1]];
}
