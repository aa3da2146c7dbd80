// The curvature comb on the canvas (issue 16): for the selected curve, teeth along the normal of
// length kappa times a scale, the envelope through their tips, and the curve's inflection points
// (src/splines/comb.js has the math). The comb is computed in screen pixels (the curve mapped by
// the camera and its node's matrix, curvature taken after the map) and its scale is chosen so
// that the longest tooth is COMB_FRACTION of the view's shorter side: zooming keeps it readable,
// and the picture shows where curvature is large, not how large in world units (Rhino and Alias
// scale their curvature graphs by hand; a view-relative scale needs no setting).
// drawCombOf also draws a node's motion path comb (animator/trailcomb.js).
import { combSamples, combTips, maxCurvature, inflections, segmentCount } from '../splines/index.js';
import { spaceOf } from './hit.js';

export const COMB_FRACTION = 0.12;
export const COMB_COLORS = Object.freeze({ teeth: 'rgba(13, 148, 136, 0.45)', envelope: '#0d9488', inflection: '#ea580c' });
const MAX_SAMPLES = 4000; // teeth over the whole curve, however many segments it has

// One slot: only the selected curve has a comb, and a per-curve WeakMap would keep a comb for every
// version of it that the undo history holds (splines/derivedcache.js says why that is a leak).
let last = { curve: null, A: [], comb: null, marks: [] };
const same = (a, b) => a.length === b.length && a.every((v, k) => v === b[k]);

/** The comb of `curve` in screen pixels under the local-to-screen matrix A, and its inflections there. */
export function screenComb(curve, A) {
  if (last.curve === curve && same(last.A, A)) return last;
  const segs = segmentCount(curve);
  const per = Math.max(2, Math.min(24, Math.floor(MAX_SAMPLES / Math.max(1, segs))));
  const comb = combSamples(curve, per, A);
  const marks = inflections(curve).map(({ point: [x, y] }) => [A[0] * x + A[2] * y + A[4], A[1] * x + A[3] * y + A[5]]);
  last = { curve, A: A.slice(), comb, marks };
  return last;
}

/** The scale (pixels per unit of curvature) that makes the longest tooth COMB_FRACTION of the view. */
// Curvature below this (per pixel: a radius of ten million pixels) is rounding on a straight piece.
const FLAT_PX = 1e-7;
export function combScale(comb, viewport) {
  const k = maxCurvature(comb);
  return k > FLAT_PX ? (COMB_FRACTION * Math.min(viewport.width, viewport.height)) / k : 0;
}

/** Teeth, envelope and (unless `marks` is null) inflection marks of a screen-space comb. */
export function drawCombOf(ctx, comb, marks, viewport, dpr) {
  const scale = combScale(comb, viewport);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  if (scale > 0) {
    const tips = combTips(comb, scale);
    ctx.beginPath();
    for (let j = 0; j < comb.count; j++) { ctx.moveTo(comb.x[j], comb.y[j]); ctx.lineTo(tips[2 * j], tips[2 * j + 1]); }
    ctx.strokeStyle = COMB_COLORS.teeth; ctx.lineWidth = 1; ctx.stroke();
    ctx.beginPath();
    for (let j = 0; j < comb.count; j++) j ? ctx.lineTo(tips[2 * j], tips[2 * j + 1]) : ctx.moveTo(tips[0], tips[1]);
    ctx.strokeStyle = COMB_COLORS.envelope; ctx.lineWidth = 1.5; ctx.lineJoin = 'round'; ctx.stroke();
  }
  if (marks) drawInflectionMarks(ctx, marks, dpr);
}

/** Rings at inflection points (screen pixels). */
export function drawInflectionMarks(ctx, marks, dpr) {
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  for (const [x, y] of marks) {
    ctx.beginPath(); ctx.arc(x, y, 4.5, 0, 2 * Math.PI);
    ctx.fillStyle = '#fff'; ctx.fill();
    ctx.strokeStyle = COMB_COLORS.inflection; ctx.lineWidth = 2; ctx.stroke();
  }
}

function combOfSelected(ed, curve) {
  if (!curve || segmentCount(curve) === 0) return null;
  const { matrix } = spaceOf(ed.camera, ed.matrixOf?.(curve.id) ?? null);
  const zy = ed.camera.zoomY ?? ed.camera.zoom;
  return screenComb(curve, matrix ?? [ed.camera.zoom, 0, 0, zy, -ed.camera.x * ed.camera.zoom, -ed.camera.y * zy]);
}

/**
 * The selected curve's comb (the overlay calls this while Show math and Curvature comb are on,
 * under the construction), and its inflection marks (drawCombMarks, over the construction's
 * highlight of the explained segment, so they stay visible on it).
 */
export function drawComb(ctx, ed, curve, dpr) {
  const c = combOfSelected(ed, curve);
  if (c) drawCombOf(ctx, c.comb, null, ed.viewport, dpr);
}
export function drawCombMarks(ctx, ed, curve, dpr) {
  const c = combOfSelected(ed, curve);
  if (c) drawInflectionMarks(ctx, c.marks, dpr);
}
