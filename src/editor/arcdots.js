// Arc length dots on the canvas (issue 16): along the segment the Math panel explains, DOTS + 1
// dots at equal steps of its parameter t (filled) and as many at equal steps of its arc length s
// (rings), in two colours with the panel's legend. Where the curve's speed varies, the filled
// dots bunch up where it is slow and spread where it is fast, while the rings stay evenly spaced:
// the difference between getPoint(t) and getPointAt(u) of three.js, made visible.
import { equalLengthParameters, segmentAt } from '../splines/index.js';
import { spaceOf } from './hit.js';
import { mathSegment } from './construction.js';

export const DOTS = 10;
export const ARC_DOT_COLORS = Object.freeze({ t: '#d97706', s: '#059669' });

// One slot: the explained segment (a WeakMap by curve would keep every version the history holds).
let last = { curve: null, index: -1, ts: null };
function lengthParameters(curve, i) {
  if (last.curve !== curve || last.index !== i) last = { curve, index: i, ts: equalLengthParameters(curve, i, DOTS) };
  return last.ts;
}

/** The dots of the explained segment in the curve's space: { t: [[x, y]...], s: [[x, y]...] }, or null. */
export function arcDots(ed) {
  const seg = mathSegment(ed);
  if (!seg) return null;
  const { curve, index } = seg, ts = lengthParameters(curve, index);
  const at = (t) => segmentAt(curve, index, t).point;
  return { curve, t: Array.from({ length: DOTS + 1 }, (_, k) => at(k / DOTS)), s: Array.from(ts, at) };
}

export function drawArcDots(ctx, ed, dpr) {
  const dots = arcDots(ed);
  if (!dots) return;
  const S = spaceOf(ed.camera, ed.matrixOf?.(dots.curve.id) ?? null).toScreen;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  // Rings first (larger), then the filled dots inside them where the two agree (at the ends).
  for (const p of dots.s) {
    const [x, y] = S(p);
    ctx.beginPath(); ctx.arc(x, y, 6, 0, 2 * Math.PI);
    ctx.strokeStyle = ARC_DOT_COLORS.s; ctx.lineWidth = 2.25; ctx.stroke();
  }
  for (const p of dots.t) {
    const [x, y] = S(p);
    ctx.beginPath(); ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = ARC_DOT_COLORS.t; ctx.fill();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1; ctx.stroke();
  }
}
