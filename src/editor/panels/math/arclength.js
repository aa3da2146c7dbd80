// Arc length in the Math panel (issue 16): s(t) along the explained segment and s(u) along the
// whole curve (splines/arclength.js, exact to the arc-length measure), each as a fraction of its
// length over its parameter, on one small plot with the diagonal of constant speed dashed: where
// a line runs above the diagonal the curve is fast there, below it slow. The marker is at the
// slider's t on the segment and at the same point's u = (i + t) / m on the curve; the values at t
// are written out below. Samples are cached per curve and segment; the plot is redrawn only when
// they, t or the pixel ratio change.
import { segmentArcLengths, curveArcLengths, segmentCount, segmentLength, lengthTable } from '../../../splines/index.js';
import { h, setText } from './dom.js';
import { fmt } from './format.js';
import { PLOT_W } from './plot.js';

const PLOT_H = 110, N = 64;
export const ARC_COLORS = Object.freeze({ segment: '#2563eb', curve: '#0d9488' });

export function mathArcLength() {
  const canvas = h('canvas', { className: 'math-plot math-arc-plot' });
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Plot of arc length s over the parameter: s(t) of the segment and s(u) of the curve, each as a fraction of its length, with the diagonal of constant speed');
  canvas.style.width = `${PLOT_W}px`; canvas.style.height = `${PLOT_H}px`;
  const key = (color, text) => { const sw = h('span', { className: 'math-swatch', ariaHidden: 'true' }); sw.style.background = color; return h('span', { className: 'math-arc-key' }, sw, text); };
  const legend = h('p', { className: 'math-note math-arc-legend' }, key(ARC_COLORS.segment, 's(t) / L segment'), key(ARC_COLORS.curve, 's(u) / L curve'));
  const segValue = h('span', { className: 'math-num' }), curveValue = h('span', { className: 'math-num' });
  const values = h('p', { className: 'math-point math-arc-values' }, 'Segment: s(t) = ', segValue, h('br'), 'Curve: s(u) = ', curveValue);
  let samples = { curve: null, index: -1, seg: null, all: null };
  let drawn = { seg: null, t: NaN, dpr: 0 };

  function update(curve, index, t) {
    if (samples.curve !== curve || samples.index !== index) {
      samples = { curve, index, seg: segmentArcLengths(curve, index, N), all: curveArcLengths(curve, 2 * N) };
    }
    const table = lengthTable(curve), m = segmentCount(curve), L = table[m], Ls = table[index + 1] - table[index];
    const s = segmentLength(curve, index, 0, t), u = (index + t) / m, su = table[index] + s;
    const f2 = (v) => fmt(Math.round(v * 100) / 100); // lengths to 2 decimals: the line fits the panel
    setText(segValue, `${f2(s)} of ${f2(Ls)} (${Ls > 0 ? Math.round((100 * s) / Ls) : 0}%)`);
    setText(curveValue, `${f2(su)} of ${f2(L)} at u = ${u.toFixed(3)}`);
    segValue.dataset.value = String(s); curveValue.dataset.value = String(su);
    const dpr = window.devicePixelRatio || 1;
    if (drawn.seg !== samples.seg || drawn.t !== t || drawn.dpr !== dpr) { draw(samples, t, u, dpr); drawn = { seg: samples.seg, t, dpr }; }
  }

  function draw({ seg, all }, t, u, dpr) {
    const W = Math.round(PLOT_W * dpr), H = Math.round(PLOT_H * dpr);
    if (canvas.width !== W || canvas.height !== H) { canvas.width = W; canvas.height = H; }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0); ctx.clearRect(0, 0, W, H); ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const Lp = 24, R = 8, T = 6, B = 16, w = PLOT_W - Lp - R, hh = PLOT_H - T - B;
    const X = (p) => Lp + p * w, Y = (f) => T + (1 - f) * hh;
    ctx.font = '10px ui-monospace, SFMono-Regular, Menlo, Consolas, monospace';
    ctx.strokeStyle = '#9ca3af'; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(1), Y(0)); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(0), Y(1)); ctx.stroke();
    ctx.strokeStyle = '#cbd5e1'; ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(1), Y(1)); ctx.stroke(); ctx.setLineDash([]);
    ctx.fillStyle = '#6b7280'; ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    ctx.fillText('0', Lp - 4, Y(0)); ctx.fillText('1', Lp - 4, Y(1));
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    ctx.fillText('0', X(0), T + hh + 3); ctx.fillText('1', X(1), T + hh + 3);
    ctx.font = 'italic 11px Georgia, "Times New Roman", serif'; ctx.fillText('t, u', X(0.5), T + hh + 2);
    const line = (vals, color) => {
      const total = vals[vals.length - 1] || 1;
      ctx.beginPath();
      for (let k = 0; k < vals.length; k++) { const x = X(k / (vals.length - 1)), y = Y(vals[k] / total); k ? ctx.lineTo(x, y) : ctx.moveTo(x, y); }
      ctx.strokeStyle = color; ctx.lineWidth = 1.75; ctx.stroke();
      return total;
    };
    const Ls = line(seg, ARC_COLORS.segment), L = line(all, ARC_COLORS.curve);
    // Markers at t (segment) and u (curve), interpolated in the samples.
    const at = (vals, p) => { const x = p * (vals.length - 1), k = Math.min(vals.length - 2, Math.floor(x)), f = x - k; return vals[k] + f * (vals[k + 1] - vals[k]); };
    const dot = (p, f, color) => { ctx.beginPath(); ctx.arc(X(p), Y(f), 3.5, 0, 2 * Math.PI); ctx.fillStyle = color; ctx.fill(); ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.25; ctx.stroke(); };
    dot(t, at(seg, t) / Ls, ARC_COLORS.segment);
    dot(u, at(all, u) / L, ARC_COLORS.curve);
  }

  return { elements: [canvas, legend, values], update };
}
