// Drawing the graph: two canvases at devicePixelRatio. The base (redrawn when the document, the
// shown tracks or the view change): the page, the grid, every shown track's real function in its
// colour (exact Bezier and Hermite segments through the editor's drawCurve, linear and step
// traced from their keys, Catmull-Rom and B-spline sampled from valueAt, the extrapolation
// dashed), or the speed curve, and the rulers (time at the top in seconds and frames as on the
// timeline, values at the left). The overlay (redrawn on hover and with the playhead): the
// playhead, the editor's key markers and handles, the hover ring and the selection box.
import { drawCurve } from '../../splines/index.js';
import { worldToScreen, screenToWorld, gridStep } from '../camera.js';
import { worldTransform, COLORS } from '../canvas.js';
import { drawKeyMarkers, drawHandles } from '../render.js';
import { spaceOf } from '../hit.js';
import { handlePositions } from '../../splines/index.js';
import { rulerTicks } from '../timeline/timemap.js';
import { trackOfCurve, shownValueAt, SPEED_COLOR } from './project.js';
import { MARGINS } from './editor.js';
import { prepare } from '../timeline/draw.js';

const C = {
  page: '#ffffff', outside: 'rgba(15, 23, 42, 0.04)', grid: '#eef0f3', gridMajor: '#e2e6eb', zero: '#c7cdd6',
  ruler: '#fbfbfc', rulerLine: '#e5e7eb', text: '#6b7280', strong: '#374151', playhead: '#2563eb',
};
const FONT = '10.5px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// prepare(canvas, w, h, dpr): the timeline's, sizing a canvas to CSS size x dpr.
export { prepare };

const crisp = (v) => Math.round(v) + 0.5;
const tView = (cam) => ({ t0: cam.x, scale: cam.zoom, x0: 0 });

/** Digits after the point for labels of a value step. */
const digitsOf = (step) => Math.max(0, Math.min(10, -Math.floor(Math.log10(step) + 1e-9)));
const formatValue = (v, step) => { const s = v.toFixed(digitsOf(step)); return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s; };

/** The value grid's step for a camera (about 24-60 pixels apart). */
export const valueStep = (cam) => gridStep(Math.abs(cam.zoomY ?? cam.zoom) * 0.8);

function clipPlot(ctx, w, h) {
  ctx.beginPath();
  ctx.rect(MARGINS.left, MARGINS.top, w - MARGINS.left, h - MARGINS.top);
  ctx.clip();
}

/**
 * s: { width, height, dpr, fps, duration, curves: [curve], selectedId, speed: null | { points:
 * Float64Array [t, v, ...] }, unit } — the base layer.
 */
export function drawBase(canvas, ed, s) {
  const { width: w, height: h, dpr } = s, cam = ed.camera;
  const ctx = prepare(canvas, w, h, dpr);
  ctx.fillStyle = C.page; ctx.fillRect(0, 0, w, h);
  // Outside [0, duration]
  const x0 = worldToScreen(cam, [0, 0])[0], x1 = worldToScreen(cam, [s.duration, 0])[0];
  ctx.fillStyle = C.outside;
  if (x0 > 0) ctx.fillRect(0, 0, Math.min(w, x0), h);
  if (x1 < w) ctx.fillRect(Math.max(0, x1), 0, w - Math.max(0, x1), h);
  const ticks = rulerTicks(tView(cam), w, { fps: s.fps, duration: s.duration, minMajorPx: 70, minMinorPx: 10 });
  const vstep = valueStep(cam);
  const [, vTop] = screenToWorld(cam, [0, 0]), [, vBottom] = screenToWorld(cam, [0, h]);
  const vLo = Math.min(vTop, vBottom), vHi = Math.max(vTop, vBottom);
  const values = [];
  if ((vHi - vLo) / vstep < 400) for (let v = Math.ceil(vLo / vstep) * vstep; v <= vHi; v += vstep) values.push(Math.abs(v) < vstep * 1e-6 ? 0 : v);

  ctx.save();
  clipPlot(ctx, w, h);
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const t of ticks.minor) { const x = crisp(t.x); ctx.moveTo(x, 0); ctx.lineTo(x, h); }
  for (const v of values) { const y = crisp(worldToScreen(cam, [0, v])[1]); ctx.moveTo(0, y); ctx.lineTo(w, y); }
  ctx.strokeStyle = C.grid; ctx.stroke();
  ctx.beginPath();
  for (const t of ticks.major) { const x = crisp(t.x); ctx.moveTo(x, 0); ctx.lineTo(x, h); }
  ctx.strokeStyle = C.gridMajor; ctx.stroke();
  const yZero = worldToScreen(cam, [0, 0])[1];
  if (yZero >= 0 && yZero <= h) { ctx.beginPath(); ctx.moveTo(0, crisp(yZero)); ctx.lineTo(w, crisp(yZero)); ctx.strokeStyle = C.zero; ctx.stroke(); }

  if (s.speed) drawSpeed(ctx, ed, s);
  else {
    // The selected curve last, on top of the others.
    const order = s.curves.filter((c) => c.id !== s.selectedId).concat(s.curves.filter((c) => c.id === s.selectedId));
    for (const c of order) drawFunction(ctx, ed, c, { dpr, width: w, selected: c.id === s.selectedId, dim: s.selectedId && c.id !== s.selectedId });
  }
  ctx.restore();
  drawRulers(ctx, ed, { ...s, ticks, values, vstep });
  return { ticks, vstep };
}

/** One track's function: exact where it can be, sampled where it must. */
function drawFunction(ctx, ed, c, { dpr, width, selected, dim }) {
  const track = trackOfCurve(c);
  if (!track || !c.keys.length) return;
  const cam = ed.camera, keys = c.keys, n = keys.length;
  const first = keys[0].p[0], last = keys[n - 1].p[0];
  const [ta] = screenToWorld(cam, [0, 0]), [tb] = screenToWorld(cam, [width, 0]);
  const toS = (t, v) => worldToScreen(cam, [t, v]);
  const pxTime = 1.5 / cam.zoom;
  const sampled = (a, b) => {
    const pts = [];
    if (!(b > a)) return pts;
    const steps = Math.min(20000, Math.ceil((b - a) / pxTime));
    for (let i = 0; i <= steps; i++) { const t = a + ((b - a) * i) / steps; pts.push(toS(t, shownValueAt(c, t))); }
    return pts;
  };
  const line = (pts) => { pts.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); };
  ctx.save();
  ctx.globalAlpha = dim ? 0.55 : 1;
  ctx.strokeStyle = c.style.stroke;
  ctx.lineWidth = selected ? 2 : 1.5;
  ctx.lineJoin = 'round'; ctx.lineCap = 'round';
  ctx.beginPath();
  if (n > 1) {
    if (track.type === 'bezier' || track.type === 'hermite') {
      worldTransform(ctx, cam, dpr);
      drawCurve(ctx, c);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    } else if (track.type === 'linear') line(keys.map((k) => toS(k.p[0], k.p[1])));
    else if (track.type === 'step') {
      keys.forEach((k, i) => {
        const p = toS(k.p[0], k.p[1]);
        if (i === 0) ctx.moveTo(p[0], p[1]);
        else { const q = toS(k.p[0], keys[i - 1].p[1]); ctx.lineTo(q[0], q[1]); ctx.lineTo(p[0], p[1]); }
      });
    } else line(sampled(Math.max(first, ta), Math.min(last, tb)));
  }
  ctx.stroke();
  // Extrapolation, dashed: before the first key and after the last.
  ctx.beginPath();
  if (ta < first) {
    if (track.extrapolate === 'hold' || n < 2) { const p = toS(first, keys[0].p[1]); ctx.moveTo(0, p[1]); ctx.lineTo(p[0], p[1]); } else line(sampled(ta, first));
  }
  if (tb > last) {
    if (track.extrapolate === 'hold' || n < 2) { const p = toS(last, shownValueAt(c, last)); ctx.moveTo(p[0], p[1]); ctx.lineTo(width, p[1]); } else line(sampled(last, tb));
  }
  ctx.setLineDash([4, 4]); ctx.globalAlpha *= 0.6; ctx.lineWidth = 1.25;
  ctx.stroke();
  ctx.restore();
}

function drawSpeed(ctx, ed, s) {
  const pts = s.speed.points, cam = ed.camera;
  ctx.save();
  ctx.beginPath();
  for (let i = 0; i < pts.length; i += 2) {
    const [x, y] = worldToScreen(cam, [pts[i], pts[i + 1]]);
    if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y);
  }
  ctx.strokeStyle = SPEED_COLOR; ctx.lineWidth = 2; ctx.lineJoin = 'round'; ctx.stroke();
  // A light fill down to zero reads as "how fast" at a glance.
  if (pts.length >= 4) {
    const y0 = worldToScreen(cam, [0, 0])[1];
    ctx.lineTo(worldToScreen(cam, [pts[pts.length - 2], 0])[0], y0);
    ctx.lineTo(worldToScreen(cam, [pts[0], 0])[0], y0);
    ctx.closePath();
    ctx.fillStyle = 'rgba(219, 39, 119, 0.07)'; ctx.fill();
  }
  ctx.restore();
}

function drawRulers(ctx, ed, s) {
  const { width: w, height: h, ticks, values, vstep } = s, cam = ed.camera, g = MARGINS;
  ctx.font = FONT;
  // Values, left
  ctx.fillStyle = C.ruler; ctx.fillRect(0, 0, g.left, h);
  ctx.fillStyle = C.rulerLine; ctx.fillRect(g.left - 1, 0, 1, h);
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  let lastY = Infinity;
  for (const v of values) {
    const y = worldToScreen(cam, [0, v])[1];
    if (y < g.top + 6 || y > h - 4 || Math.abs(y - lastY) < 14) continue;
    lastY = y;
    ctx.fillStyle = v === 0 ? C.strong : C.text;
    ctx.fillText(formatValue(v, vstep), g.left - 6, y);
    ctx.fillStyle = C.rulerLine; ctx.fillRect(g.left - 4, Math.round(y), 3, 1);
  }
  // Time, top
  ctx.fillStyle = C.ruler; ctx.fillRect(0, 0, w, g.top);
  ctx.fillStyle = C.rulerLine; ctx.fillRect(0, g.top - 1, w, 1);
  ctx.textAlign = 'left'; ctx.textBaseline = 'alphabetic';
  ctx.beginPath();
  for (const t of ticks.minor) { if (t.x < g.left) continue; const x = crisp(t.x); ctx.moveTo(x, g.top - 4); ctx.lineTo(x, g.top); }
  for (const t of ticks.major) { if (t.x < g.left) continue; const x = crisp(t.x); ctx.moveTo(x, g.top - 9); ctx.lineTo(x, g.top); }
  ctx.strokeStyle = '#c4c9d1'; ctx.lineWidth = 1; ctx.stroke();
  for (const t of ticks.major) {
    if (t.x < g.left) continue;
    ctx.fillStyle = t.frame % s.fps === 0 ? C.strong : C.text;
    ctx.fillText(t.label, Math.round(t.x) + 3, 11);
  }
  // The corner: the unit of the values.
  ctx.fillStyle = C.ruler; ctx.fillRect(0, 0, g.left - 1, g.top - 1);
  ctx.fillStyle = C.text; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  ctx.fillText(s.unit ?? '', (g.left - 1) / 2, g.top / 2);
}

/** s: { width, height, dpr, time, box, speed } — the overlay layer. */
export function drawOver(canvas, ed, s) {
  const { width: w, height: h, dpr } = s, cam = ed.camera, g = MARGINS;
  const ctx = prepare(canvas, w, h, dpr);
  ctx.save();
  clipPlot(ctx, w, h);
  const px = worldToScreen(cam, [s.time, 0])[0];
  if (px >= g.left - 1 && px <= w + 1) {
    ctx.fillStyle = C.playhead; ctx.fillRect(Math.round(px), g.top, 1, h - g.top);
  }
  if (!s.speed) {
    const doc = ed.doc, sel = ed.selectedCurve();
    for (const c of doc.curves) if (c !== sel) drawKeyMarkers(ctx, ed, c, dpr);
    if (sel) { drawHandles(ctx, ed, sel, dpr); drawKeyMarkers(ctx, ed, sel, dpr); }
    const hover = ed.hover;
    if (hover?.kind === 'key' || hover?.kind === 'handle') {
      const c = doc.curves.find((x) => x.id === hover.curveId), k = c?.keys[hover.index];
      if (k) {
        const pos = hover.kind === 'key' ? k.p : handlePositions(c.type, k)[hover.side === 'in' ? 0 : 1];
        const [x, y] = spaceOf(cam, null).toScreen(pos);
        ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
        ctx.beginPath(); ctx.arc(x, y, 8, 0, 2 * Math.PI); ctx.strokeStyle = COLORS.hover; ctx.lineWidth = 2; ctx.stroke();
      }
    } else if (hover?.kind === 'segment' && hover.curveId !== sel?.id) {
      const c = doc.curves.find((x) => x.id === hover.curveId);
      if (c) { ctx.setTransform(dpr, 0, 0, dpr, 0, 0); drawFunction(ctx, ed, c, { dpr, width: w, selected: true, dim: false }); }
    }
  }
  // What the editor's tool draws over the graph (the select tool's box while brushing).
  ed.toolOverlay(ctx, dpr);
  ctx.restore();
  // The playhead's head on the time ruler.
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  if (px >= g.left - 6 && px <= w + 6) {
    ctx.beginPath();
    ctx.moveTo(px - 5, 3); ctx.lineTo(px + 5, 3); ctx.lineTo(px + 5, g.top - 8); ctx.lineTo(px, g.top - 2); ctx.lineTo(px - 5, g.top - 8); ctx.closePath();
    ctx.fillStyle = C.playhead; ctx.fill();
  }
}
