// The plot of a basis' functions (the weights of G) over t in [0, 1], on a small canvas, with a
// dashed marker at t and a dot for each function's value there. Samples are cached per basis.
import { weights } from '../../../splines/index.js';
import { ROLE_COLORS } from './dom.js';

/** The plot's size in CSS pixels (the canvas is this times devicePixelRatio). */
export const PLOT_W = 250, PLOT_H = 130;

const plotCache = new Map();
function basisSamples(basis) {
  let s = plotCache.get(basis);
  if (s) return s;
  const N = 96, n = basis.size, values = Array.from({ length: n }, () => new Float64Array(N + 1));
  let lo = 0, hi = 1;
  for (let j = 0; j <= N; j++) {
    const w = weights(basis, j / N);
    for (let k = 0; k < n; k++) { values[k][j] = w[k]; lo = Math.min(lo, w[k]); hi = Math.max(hi, w[k]); }
  }
  const pad = 0.06 * (hi - lo);
  s = { N, values, lo: lo - pad, hi: hi + pad };
  plotCache.set(basis, s);
  return s;
}

export function drawPlot(canvas, basis, t) {
  const dpr = window.devicePixelRatio || 1;
  const W = Math.round(PLOT_W * dpr), H = Math.round(PLOT_H * dpr);
  if (canvas.width !== W || canvas.height !== H) { canvas.width = W; canvas.height = H; }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, W, H);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const { N, values, lo, hi } = basisSamples(basis);
  const L = 24, R = 8, T = 6, B = 16, w = PLOT_W - L - R, hgt = PLOT_H - T - B;
  const X = (u) => L + u * w, Y = (v) => T + ((hi - v) / (hi - lo)) * hgt;
  const crisp = (v) => Math.round(v * dpr) / dpr + 0.5 / dpr;
  ctx.font = '10px ui-monospace, SFMono-Regular, Menlo, Consolas, monospace';
  ctx.lineWidth = 1;
  // Frame: weight 0 and 1, t = 0, 0.5 and 1.
  ctx.strokeStyle = '#e5e7eb';
  ctx.beginPath();
  for (const v of [1]) { ctx.moveTo(L, crisp(Y(v))); ctx.lineTo(L + w, crisp(Y(v))); }
  for (const u of [0.5, 1]) { ctx.moveTo(crisp(X(u)), T); ctx.lineTo(crisp(X(u)), T + hgt); }
  ctx.stroke();
  ctx.strokeStyle = '#9ca3af';
  ctx.beginPath();
  ctx.moveTo(L, crisp(Y(0))); ctx.lineTo(L + w, crisp(Y(0)));
  ctx.moveTo(crisp(X(0)), T); ctx.lineTo(crisp(X(0)), T + hgt);
  ctx.stroke();
  ctx.fillStyle = '#6b7280';
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  ctx.fillText('0', L - 4, Y(0)); ctx.fillText('1', L - 4, Y(1));
  ctx.textAlign = 'center'; ctx.textBaseline = 'top';
  ctx.fillText('0', X(0), T + hgt + 3); ctx.fillText('0.5', X(0.5), T + hgt + 3); ctx.fillText('1', X(1), T + hgt + 3);
  ctx.font = 'italic 11px Georgia, "Times New Roman", serif';
  ctx.fillText('t', X(0.75), T + hgt + 2);
  // The basis functions.
  ctx.lineWidth = 1.75; ctx.lineJoin = 'round';
  values.forEach((vals, k) => {
    ctx.beginPath();
    for (let j = 0; j <= N; j++) { const x = X(j / N), y = Y(vals[j]); j ? ctx.lineTo(x, y) : ctx.moveTo(x, y); }
    ctx.strokeStyle = ROLE_COLORS[k % ROLE_COLORS.length];
    ctx.stroke();
  });
  // The marker at t and the value of each function there.
  const mx = crisp(X(t));
  ctx.strokeStyle = 'rgba(17, 24, 39, 0.55)'; ctx.lineWidth = 1;
  ctx.setLineDash([3, 2]);
  ctx.beginPath(); ctx.moveTo(mx, T); ctx.lineTo(mx, T + hgt); ctx.stroke();
  ctx.setLineDash([]);
  weights(basis, t).forEach((v, k) => {
    ctx.beginPath(); ctx.arc(X(t), Y(v), 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = ROLE_COLORS[k % ROLE_COLORS.length]; ctx.fill();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.25; ctx.stroke();
  });
}
