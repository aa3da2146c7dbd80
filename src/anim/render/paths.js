// Path2D objects for the Canvas2D back end, cached by curve identity (curves are immutable).
// Compound fills are cached on their first curve, checked against the whole list of curves.
import { drawCurve, drawSegments } from '../../splines/path.js';
import { segmentCount } from '../../splines/segments.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

// Bounded by size (splines/derivedcache.js): the history keeps earlier curves alive, not their paths.
const paths = createDerivedCache(), skips = createDerivedCache(), compounds = createDerivedCache();

/** The whole curve as a Path2D (closed curves closed). */
export function curvePath(curve) {
  let p = paths.get(curve);
  if (!p) { p = new Path2D(); drawCurve(p, curve); paths.set(curve, p, curve.keys.length); }
  return p;
}

/**
 * Give `curve` the cached path of `from`, an earlier version of it whose every point moved by
 * [dx, dy] (a nudge or a drag of all its keys): a copy moved by the canvas, not a new trace of
 * every segment. Nothing happens when `curve` has a path already or `from` has none.
 */
export function shiftPath(curve, from, [dx, dy]) {
  if (paths.has(curve) || !paths.has(from)) return;
  const p = new Path2D();
  p.addPath(paths.get(from), { a: 1, b: 0, c: 0, d: 1, e: dx, f: dy });
  paths.set(curve, p, curve.keys.length);
}

/** The curve without the segments in `skip` (a Set of indices), as separate open runs. */
export function skipPath(curve, skip) {
  const last = skips.get(curve);
  if (last && last.skip === skip) return last.path;
  const p = new Path2D(), m = segmentCount(curve);
  for (const [i, j] of runsWithout(m, skip)) drawSegments(p, curve, i, j);
  skips.set(curve, { skip, path: p }, curve.keys.length);
  return p;
}

/** Runs [first, last] of segment indices 0..m-1 not in skip. */
export function runsWithout(m, skip) {
  const out = [];
  let i = 0;
  while (i < m) {
    if (skip.has(i)) { i++; continue; }
    let j = i;
    while (j + 1 < m && !skip.has(j + 1)) j++;
    out.push([i, j]);
    i = j + 1;
  }
  return out;
}

/**
 * The visible curves of a compound fill (all of them: a counter may have fill 'none'). Open
 * curves take part as in SVG: each is closed implicitly for the fill (its stroke stays open).
 */
export function compoundCurves(curves, skip = null) {
  const out = [];
  for (const c of curves) {
    if (c.hidden || c.keys.length < 2) continue;
    if (skip?.has(c.id)) return null; // a curve being dragged: the compound is left to the overlay
    out.push(c);
  }
  return out;
}

/** The curve whose paint the compound fills with: the first visible filled one (open or closed), or null. */
export function compoundPaint(curves) {
  for (const c of curves) if (!c.hidden && c.keys.length >= 2 && c.style.fill !== 'none') return c;
  return null;
}

/** The compound's colour: the first filled curve's fill, or null. */
const compoundColor = (curves) => compoundPaint(curves)?.style.fill ?? null;

/** One Path2D of every curve of a compound (open ones closed implicitly by the fill), or null when nothing fills. */
export function compoundPath(curves, skip = null) {
  if (!compoundColor(curves)) return null;
  const list = compoundCurves(curves, skip);
  if (!list || !list.length) return null;
  const rec = compounds.get(list[0]);
  if (rec && rec.list.length === list.length && rec.list.every((c, i) => c === list[i])) return rec.path;
  const p = new Path2D();
  for (const c of list) p.addPath(curvePath(c));
  compounds.set(list[0], { list, path: p });
  return p;
}
