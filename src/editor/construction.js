// The math made visible on the canvas: the segment the "Show math" panel explains, and the
// de Casteljau construction of the notes on its Bezier form at the panel's t (level 1 in blue,
// level 2 in violet, the point of the curve in red).
import { drawSegments, segmentBezier, deCasteljau, segmentCount, structure } from '../splines/index.js';
import { spaceOf } from './hit.js';
import { COLORS, worldTransform } from './canvas.js';

/** The segment the math panel explains: the clicked one, else the one after the first selected key. */
export function mathSegment(ed) {
  const c = ed.selectedCurve();
  if (!c) return null;
  const m = segmentCount(c);
  if (m === 0) return null;
  let i = ed.selection.keys.length ? ed.selection.keys[0] : ed.mathSegment ?? 0;
  // For the kinds whose segments are windows over the keys (bspline, catmull-rom), the segment
  // "after key j" is the one whose window starts nearest to j.
  const { refs } = structure(c);
  if (refs && ed.selection.keys.length) {
    for (let s = 0; s < m; s++) if (refs[4 * s + 1] === i) { i = s; break; }
  }
  return { curve: c, index: Math.max(0, Math.min(m - 1, i)) };
}

/** de Casteljau construction of the notes at t on the math segment (its Bezier form). */
export function drawConstruction(ctx, ed, dpr) {
  const seg = mathSegment(ed);
  if (!seg) return;
  const cam = ed.camera, t = ed.mathT;
  const bez = segmentBezier(seg.curve, seg.index);
  const { level1, level2, point } = deCasteljau(bez, t);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const m = ed.matrixOf?.(seg.curve.id) ?? null;
  const S = spaceOf(cam, m).toScreen;
  const line = (pts, color, w = 1) => {
    ctx.beginPath(); pts.forEach((p, k) => { const [x, y] = S(p); k ? ctx.lineTo(x, y) : ctx.moveTo(x, y); });
    ctx.strokeStyle = color; ctx.lineWidth = w; ctx.stroke();
  };
  const dot = (p, color, r) => { const [x, y] = S(p); ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fillStyle = color; ctx.fill(); };
  // Highlight the segment itself.
  worldTransform(ctx, cam, dpr, m);
  ctx.beginPath(); drawSegments(ctx, seg.curve, seg.index, seg.index);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  // A wide soft band with the accent line along it: the explained segment reads at a glance.
  ctx.lineCap = 'round';
  ctx.strokeStyle = COLORS.accentSoft; ctx.lineWidth = 10; ctx.stroke();
  ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 2; ctx.stroke();
  ctx.lineCap = 'butt';
  line(bez, COLORS.polygon);
  line(level1, COLORS.blue); line(level2, COLORS.violet);
  for (const p of bez) dot(p, COLORS.polygon, 3);
  for (const p of level1) dot(p, COLORS.blue, 4);
  for (const p of level2) dot(p, COLORS.violet, 4);
  dot(point, COLORS.red, 5);
}
