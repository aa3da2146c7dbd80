// Per-curve triangles for WebGL2, cached by curve identity and by level of detail. Level L
// flattens with a local tolerance of tolPx / 2^L, right for any on-screen scale up to 2^L (the
// back end picks L from the largest stretch of the item's device matrix, with some slack so that
// a scale animation does not re-tessellate every frame).
import { flattenCurve, boxOf } from './flatten.js';
import { fanTriangles, directFan, strokeTriangles, dedupe } from './tessellate.js';
import { runsWithout } from './paths.js';
import { paints } from './color.js';

const cache = new WeakMap();
const KEEP_LEVELS = 3;

/** The level of detail for a largest device stretch s. */
export const levelFor = (s) => Math.max(-24, Math.min(24, Math.ceil(Math.log2(s > 0 ? s : 1))));

/** Whether geometry made at `level` is still right for stretch s: at most 1.5 x too coarse, 4 x too fine. */
export const levelFits = (level, s) => s <= 1.5 * 2 ** level && s >= 2 ** level / 4;

/**
 * { contour, fan, direct, fillBox, stroke, strokeBox } of a curve at a level. contour: the
 * closed polyline (closed curves only); fan: its fan triangles (for the stencil); direct: a
 * tiling of it when there is one (drawn without the stencil); stroke: stroke triangles (null
 * when the curve has no visible stroke).
 */
export function curveGeometry(curve, level, tolPx) {
  let levels = cache.get(curve);
  if (!levels) cache.set(curve, levels = new Map());
  let g = levels.get(level);
  if (g) return g;
  const tol = tolPx / 2 ** level, flat = flattenCurve(curve, tol);
  g = { flat, tol, contour: null, fan: null, direct: null, fillBox: null, stroke: null, strokeBox: null, skipped: null };
  if (curve.closed && flat.count >= 3) {
    g.contour = dedupe(flat.points, 0, flat.count - 1, true);
    g.fan = fanTriangles([g.contour]);
    g.direct = directFan(g.contour);
    g.fillBox = boxOf(g.contour);
  }
  const { stroke, width } = curve.style;
  if (stroke !== 'none' && width > 0 && paints(stroke) && flat.count >= 2) {
    const pts = dedupe(flat.points, 0, flat.count - 1, curve.closed);
    g.stroke = new Float32Array(strokeTriangles(pts, curve.closed && pts.length >= 6, width / 2, tol));
    g.strokeBox = pad(boxOf(flat.points), width / 2);
  }
  if (levels.size >= KEEP_LEVELS) levels.delete(levels.keys().next().value);
  levels.set(level, g);
  return g;
}

/** Stroke triangles of the curve without the segments in skip (open runs with caps); the last one is cached. */
export function skippedStroke(curve, level, tolPx, skip) {
  const g = curveGeometry(curve, level, tolPx);
  if (!g.stroke) return null;
  if (g.skipped?.skip === skip) return g.skipped.tris;
  const { points, starts } = g.flat, out = [];
  for (const [i, j] of runsWithout(starts.length - 1, skip)) {
    strokeTriangles(dedupe(points, starts[i], starts[j + 1], false), false, curve.style.width / 2, g.tol, out);
  }
  const tris = new Float32Array(out);
  g.skipped = { skip, tris };
  return tris;
}

const pad = (b, r) => [b[0] - r, b[1] - r, b[2] + r, b[3] + r];

/** Union of boxes (nulls ignored), or null. */
export function unionBox(boxes) {
  let u = null;
  for (const b of boxes) {
    if (!b) continue;
    u = u ? [Math.min(u[0], b[0]), Math.min(u[1], b[1]), Math.max(u[2], b[2]), Math.max(u[3], b[3])] : b.slice();
  }
  return u;
}
