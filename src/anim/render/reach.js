// Where a curve falls on the canvas under a device matrix, for the Canvas2D back end: OUT (its
// exact box, grown by the pen's reach, misses the canvas: not drawn), NEAR (drawn as always) or
// FAR (coordinates past FAR_PX from the canvas: cut to the view first, canvas2d-far.js). The box
// is the curve's exact bounds (splines/bounds.js), kept in its derived record.
import { bounds } from '../../splines/bounds.js';
import { derived } from '../../splines/segments.js';
import { MITER_LIMIT, joinOf, capOf } from '../../doc/paint.js';

export const OUT = 0, NEAR = 1, FAR = 2;
/** Device coordinates beyond this many pixels from the canvas go through the far path. */
export const FAR_PX = 1e6;
/** A device stroke wider than this many canvas diagonals is drawn as its sweep, not by Canvas2D. */
export const WIDE = 2;

function boxOf(curve) {
  const r = derived(curve);
  if (!r.box) { const { min, max } = bounds(curve); r.box = [min[0], min[1], max[0], max[1]]; }
  return r.box;
}

/** How far past its curve a stroke paints, in its own units: half the width, times the miter's or square cap's reach. */
export function penReach(style) {
  const join = joinOf(style), cap = capOf(style);
  return (style.width / 2) * (join === 'miter' ? MITER_LIMIT : cap === 'square' ? Math.SQRT2 : 1);
}

/** Where curve c, with `pad` local units around it, falls under device matrix M on a w x h canvas. */
export function place(c, pad, M, w, h) {
  if (!c.keys.length) return NEAR; // nothing to bound: Canvas2D draws nothing either
  const box = boxOf(c), [a, b, cc, d, e, f] = M;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let k = 0; k < 4; k++) {
    const x = k & 1 ? box[2] + pad : box[0] - pad, y = k & 2 ? box[3] + pad : box[1] - pad;
    const X = a * x + cc * y + e, Y = b * x + d * y + f;
    if (X < x0) x0 = X; if (X > x1) x1 = X; if (Y < y0) y0 = Y; if (Y > y1) y1 = Y;
  }
  if (!(x0 === x0 && y0 === y0 && x1 === x1 && y1 === y1)) return NEAR; // NaN: leave it to Canvas2D
  if (!(x1 >= 0 && y1 >= 0 && x0 <= w && y0 <= h)) return OUT;
  return x0 < -FAR_PX || y0 < -FAR_PX || x1 > w + FAR_PX || y1 > h + FAR_PX ? FAR : NEAR;
}
