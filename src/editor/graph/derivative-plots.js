// Velocity and acceleration under the graph (issue 16, section 3): two strips beneath the value
// plot, sharing its time axis (the graph editor's camera: same x, same pan and zoom) with vertical
// axes of their own, fitted to what is in view (zero always in it), ticks and units per second
// and per second². Each shown track is drawn in its channel's colour from the exact one-sided
// derivatives (anim/derivatives.js), sampled once per pixel column with both sides of every key
// in view, one path per track and strip. Where the two sides of a key differ the line breaks,
// and a dashed tick joins the two values with an open dot at each: the key's jump, which the
// hover label names ("velocity jumps 6 -> 24 units/s: C0 in time"). Above the selected curve's
// keys, the class each has in time (C0, C1, C2), measured, not chosen. No peer draws these
// (After Effects' speed graph is |velocity| of a position, Blender plots values only); the
// layout follows Blender's stacked editors: one time axis, each region its own values.
import { screenToWorld, worldToScreen } from '../camera.js';
import { sampleDerivatives, keyContinuity, derivativeScale } from '../../anim/derivatives.js';
import { trackKind } from '../../splines/kinds.js';
import { trackOfCurve, normOfCurve } from './project.js';
import { MARGINS } from './editor.js';
import { prepare } from '../timeline/draw.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

const C = { page: '#ffffff', outside: 'rgba(15, 23, 42, 0.04)', grid: '#eef0f3', zero: '#c7cdd6', ruler: '#fbfbfc', rulerLine: '#e5e7eb', text: '#6b7280', strong: '#374151', warn: '#b45309' };
const FONT = '10.5px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
const CAPTION = 15, BOTTOM = 5; // room in each strip above and below its curves, px
/** The two strips, top to bottom: which derivative, its name and its unit's suffix. */
export const STRIPS = Object.freeze([
  Object.freeze({ key: 'velocity', name: 'velocity', per: '/s' }),
  Object.freeze({ key: 'acceleration', name: 'acceleration', per: '/s²' }),
]);
// Two sides of a key are the same within this much of their scale (the track's largest
// derivative of that order): a key whose handles were rounded on the way into the document is not
// called a jump, and a real jump small next to the track's motion elsewhere still is.
const REL = 1e-6;

// Per track object, bounded (splines/derivedcache.js: the undo history keeps earlier tracks alive,
// and what was derived from each must not follow them): its derivatives' scale, and each key's
// report, made when first asked for (only the keys in view are drawn).
const derived = createDerivedCache();
function entryOf(track) {
  let e = derived.get(track);
  if (!e) { e = { scale: derivativeScale(track), reports: new Array(track.keys.length) }; derived.set(track, e, track.keys.length); }
  return e;
}
/** The measured continuity of key `index` of a track (keyContinuity), cached per track object. */
export function keyReport(track, index) {
  if (!(index >= 0 && index < track.keys.length)) return null;
  const e = entryOf(track);
  return (e.reports[index] ??= keyContinuity(track, index, { rel: REL, scale: e.scale }));
}

/** The chosen continuity of a key as the toolbar names it ("Matching derivatives (C1)"). */
export function chosenName(track, index) {
  const kind = trackKind(track.type), id = track.keys[index]?.continuity ?? kind?.smooth;
  return kind?.continuities.find((c) => c.id === id)?.label ?? id ?? '';
}

/** `a` and `b` to `digits` places, more where that is needed to tell them apart (up to 9). */
function pair(a, b, digits) {
  const show = (v, d) => (Number.isFinite(v) ? String(Number(v.toFixed(d)) || 0) : v > 0 ? '∞' : v < 0 ? '-∞' : '?');
  let d = digits;
  while (d < 9 && show(a, d) === show(b, d) && a !== b) d++;
  return [show(a, d), show(b, d)];
}

const MEASURED = { jump: 'not continuous in time', C0: 'C0 in time', C1: 'C1 in time', C2: 'C2 in time' };

/**
 * The hover label of a key for one strip ('velocity' | 'acceleration', or null for the key
 * itself): "velocity jumps 6 -> 24 units/s: C0 in time", then what the person chose.
 * `unit` the value's unit ('' for none), `digits` the channel's precision, `factor` the display
 * scale (a normalized curve's 1 / half).
 */
export function keyLabel(track, index, { strip = null, unit = '', digits = 2, factor = 1 } = {}) {
  const r = keyReport(track, index);
  if (!r) return '';
  const chosen = chosenName(track, index), tail = `${MEASURED[r.measured]} (chosen: ${chosen})`;
  const part = (what, [l, rr], per, jumps) => {
    if (!jumps) return `${what} ${pair(l * factor, l * factor, digits)[0]} ${unit}${per} on both sides`;
    const [a, b] = pair(l * factor, rr * factor, digits);
    return `${what} jumps ${a} -> ${b} ${unit}${per}`;
  };
  if (r.measured === 'jump') { const [a, b] = pair(r.value[0] * factor, r.value[1] * factor, digits); return `value jumps ${a} -> ${b}${unit ? ` ${unit}` : ''}: ${tail}`; }
  const v = part('velocity', r.velocity, '/s', r.measured === 'C0');
  const a = part('acceleration', r.acceleration, '/s²', r.measured === 'C0' || r.measured === 'C1');
  // The key itself (hovered in the value plot): both, down to the first that jumps.
  const text = strip === 'velocity' ? v : strip === 'acceleration' ? a : r.measured === 'C0' ? v : `${v}; ${a}`;
  return `${text}: ${tail}`;
}

/** A tick step of 1, 2 or 5 times a power of ten, at least `span / count`. */
export function niceStep(span, count) {
  const raw = span / Math.max(1, count), p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10 * p;
}
const digitsOf = (step) => Math.max(0, Math.min(10, -Math.floor(Math.log10(step) + 1e-9)));
const formatTick = (v, step) => { const s = v.toFixed(digitsOf(step)); return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s; };

/** The vertical range of a strip: its finite samples and zero, padded; a flat strip spans ±1. */
function fitRange(lo, hi) {
  if (!(hi >= lo)) { lo = -1; hi = 1; }
  lo = Math.min(lo, 0); hi = Math.max(hi, 0);
  if (!(hi - lo > 1e-12 * Math.max(1, Math.abs(lo), Math.abs(hi)))) { const d = Math.max(1, Math.abs(hi)); lo -= d; hi += d; }
  const pad = (hi - lo) * 0.08;
  return [lo - (lo < 0 ? pad : 0), hi + (hi > 0 ? pad : 0)];
}

/**
 * Draw the strips on `canvas`. s: { width, height, dpr, duration, curves, selectedId, unit,
 * digits(track) }. Returns what the hover needs: { strips: [{ top, bottom, lo, hi }], marks:
 * [{ x, strip, curveId, index, y0, y1 }] } in CSS pixels of the canvas.
 */
export function drawDerivatives(canvas, ed, s) {
  const { width: w, height: h, dpr } = s, cam = ed.camera, g = MARGINS;
  const ctx = prepare(canvas, w, h, dpr);
  ctx.fillStyle = C.page; ctx.fillRect(0, 0, w, h);
  const x0 = worldToScreen(cam, [0, 0])[0], x1 = worldToScreen(cam, [s.duration, 0])[0];
  ctx.fillStyle = C.outside;
  if (x0 > g.left) ctx.fillRect(g.left, 0, Math.min(w, x0) - g.left, h);
  if (x1 < w) ctx.fillRect(Math.max(g.left, x1), 0, w - Math.max(g.left, x1), h);
  const ta = screenToWorld(cam, [g.left, 0])[0], tb = screenToWorld(cam, [w, 0])[0];
  // A sample per pixel column (the keys' two sides come on top, exactly).
  const columns = Math.max(2, Math.ceil(w - g.left));
  // Samples first (the axes fit them), then each strip.
  const data = [];
  const lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  for (const c of s.curves) {
    const track = trackOfCurve(c);
    if (!track || !track.keys.length) continue;
    const norm = normOfCurve(c), factor = norm ? 1 / norm.half : 1;
    const d = sampleDerivatives(track, ta, tb, columns);
    const series = [d.velocity, d.acceleration];
    for (let k = 0; k < 2; k++) {
      const a = series[k];
      for (let i = 0; i < a.length; i++) { const v = a[i] * factor; if (Number.isFinite(v)) { if (v < lo[k]) lo[k] = v; if (v > hi[k]) hi[k] = v; } }
    }
    data.push({ c, track, factor, d, series });
  }
  const half = h / 2, strips = [];
  for (let k = 0; k < 2; k++) {
    const [a, b] = fitRange(lo[k], hi[k]), top = k * half, bottom = (k + 1) * half;
    strips.push({ top, bottom, lo: a, hi: b, y: (v) => bottom - BOTTOM - ((v - a) / (b - a)) * (bottom - BOTTOM - top - CAPTION) });
  }
  const marks = [];
  const order = data.filter((x) => x.c.id !== s.selectedId).concat(data.filter((x) => x.c.id === s.selectedId));
  for (let k = 0; k < 2; k++) {
    const st = strips[k];
    ctx.save();
    ctx.beginPath(); ctx.rect(g.left, st.top, w - g.left, st.bottom - st.top); ctx.clip();
    const step = niceStep(st.hi - st.lo, Math.max(1, (st.bottom - st.top - CAPTION) / 26));
    st.step = step;
    ctx.beginPath();
    for (let v = Math.ceil(st.lo / step) * step; v <= st.hi; v += step) { const y = Math.round(st.y(v)) + 0.5; ctx.moveTo(g.left, y); ctx.lineTo(w, y); }
    ctx.strokeStyle = C.grid; ctx.lineWidth = 1; ctx.stroke();
    const yz = Math.round(st.y(0)) + 0.5;
    ctx.beginPath(); ctx.moveTo(g.left, yz); ctx.lineTo(w, yz); ctx.strokeStyle = C.zero; ctx.stroke();
    for (const { c, d, series, factor, track } of order) {
      const a = series[k], times = d.times, br = d.breaks;
      const dim = s.selectedId && c.id !== s.selectedId;
      ctx.globalAlpha = dim ? 0.55 : 1;
      ctx.strokeStyle = c.style.stroke; ctx.lineWidth = c.id === s.selectedId ? 2 : 1.5; ctx.lineJoin = 'round';
      // One path per track: a jump at a key starts a new subpath (moveTo) instead of a line; a
      // point in line with its neighbours (to a tenth of a pixel) is left out, so the parts that
      // are straight in time (every acceleration but a Bezier track's, a linear track's
      // velocity, a held value's zero) cost a segment, not a point per column.
      ctx.beginPath();
      let b = 0, pen = false, ex = 0, ey = 0, px = 0, py = 0, pending = false;
      const clampY = (v) => Math.max(st.top - 10, Math.min(st.bottom + 10, st.y(v)));
      const flush = () => { if (pending) { ctx.lineTo(px, py); pending = false; } };
      for (let i = 0; i < a.length; i++) {
        const v = a[i] * factor;
        if (!Number.isFinite(v)) { flush(); pen = false; continue; }
        const x = (times[i] - cam.x) * cam.zoom, y = clampY(v);
        const jump = b < br.length && br[b] === i && a[i - 1] !== a[i];
        if (b < br.length && br[b] === i) b++;
        if (!pen || jump) { flush(); ctx.moveTo(x, y); pen = true; ex = x; ey = y; continue; }
        if (pending) {
          // Is the pending point within 0.1 px of the line from the last one drawn to this one?
          const dx = x - ex, dy = y - ey, cross = (px - ex) * dy - (py - ey) * dx;
          if (cross * cross <= 0.01 * (dx * dx + dy * dy)) { px = x; py = y; continue; }
          ctx.lineTo(px, py); ex = px; ey = py;
        }
        px = x; py = y; pending = true;
      }
      flush();
      ctx.stroke();
      // The jumps: a dashed tick from one side's value to the other's, and on the selected curve an
      // open dot at each (on every curve at once they would crowd a bouncing ball's keys).
      ctx.setLineDash([2, 2]); ctx.lineWidth = 1;
      ctx.beginPath();
      const dots = [];
      for (let i = 0; i < track.keys.length; i++) {
        const time = track.keys[i].time, x = (time - cam.x) * cam.zoom;
        if (x < g.left - 4 || x > w + 4) continue;
        const r = keyReport(track, i), [l, rr] = k === 0 ? r.velocity : r.acceleration;
        const jumps = k === 0 ? r.measured === 'C0' : r.measured === 'C0' || r.measured === 'C1';
        const y0 = Number.isFinite(l * factor) ? clampY(l * factor) : st.top, y1 = Number.isFinite(rr * factor) ? clampY(rr * factor) : st.bottom;
        marks.push({ x, strip: k, curveId: c.id, index: i, y0, y1, jumps });
        if (!jumps) continue;
        ctx.moveTo(Math.round(x) + 0.5, y0); ctx.lineTo(Math.round(x) + 0.5, y1);
        if (c.id === s.selectedId || s.curves.length === 1) dots.push([x, y0], [x, y1]);
      }
      ctx.stroke(); ctx.setLineDash([]);
      ctx.beginPath();
      for (const [x, y] of dots) { ctx.moveTo(x + 2.25, y); ctx.arc(x, y, 2.25, 0, 2 * Math.PI); }
      ctx.fillStyle = C.page; ctx.fill(); ctx.lineWidth = 1.25; ctx.stroke();
    }
    ctx.globalAlpha = 1;
    ctx.restore();
  }
  drawAxes(ctx, s, strips, w);
  drawClasses(ctx, s, strips[0], data, cam, w);
  return { strips, marks };
}

function drawAxes(ctx, s, strips, w) {
  const g = MARGINS;
  ctx.font = FONT;
  ctx.fillStyle = C.ruler; ctx.fillRect(0, 0, g.left, strips[1].bottom);
  ctx.fillStyle = C.rulerLine; ctx.fillRect(g.left - 1, 0, 1, strips[1].bottom);
  strips.forEach((st, k) => {
    if (k) { ctx.fillStyle = '#d7dbe1'; ctx.fillRect(0, Math.round(st.top), w, 1); }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    let lastY = -Infinity;
    for (let v = Math.ceil(st.lo / st.step) * st.step; v <= st.hi; v += st.step) {
      const y = st.y(Math.abs(v) < st.step * 1e-6 ? 0 : v);
      if (y < st.top + CAPTION + 2 || y > st.bottom - 3 || Math.abs(y - lastY) < 13) continue;
      lastY = y;
      ctx.fillStyle = Math.abs(v) < st.step * 1e-6 ? C.strong : C.text;
      ctx.fillText(formatTick(Math.abs(v) < st.step * 1e-6 ? 0 : v, st.step), g.left - 6, y);
      ctx.fillStyle = C.rulerLine; ctx.fillRect(g.left - 4, Math.round(y), 3, 1);
    }
    // The caption, top left in the strip: what it shows and its unit.
    const text = `${STRIPS[k].name} (${s.unit ? s.unit : ''}${STRIPS[k].per})`;
    ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
    const tw = ctx.measureText(text).width;
    ctx.fillStyle = 'rgba(255, 255, 255, 0.85)'; ctx.fillRect(g.left + 2, st.top + 2, tw + 8, CAPTION - 3);
    ctx.fillStyle = C.strong; ctx.fillText(text, g.left + 6, st.top + 2 + (CAPTION - 3) / 2);
    st.captionRight = g.left + 10 + tw;
  });
}

// The measured class of each key of the selected curve (or of the only one), in the velocity
// strip's caption row, where keys are far enough apart to label; amber where it is less smooth
// in time than what was chosen.
function drawClasses(ctx, s, st, data, cam, w) {
  const one = data.find((x) => x.c.id === s.selectedId) ?? (data.length === 1 ? data[0] : null);
  if (!one) return;
  const order = { jump: -1, C0: 0, G1: 0, C1: 1, C2: 2 };
  ctx.font = FONT; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  let last = -Infinity;
  one.track.keys.forEach((k, i) => {
    const x = (k.time - cam.x) * cam.zoom;
    if (x < st.captionRight + 10 || x > w - 10 || x - last < 26) return;
    last = x;
    const r = keyReport(one.track, i), chosen = k.continuity ?? trackKind(one.track.type)?.smooth;
    const text = r.measured === 'jump' ? '—' : r.measured;
    const end = i === 0 || i === one.track.keys.length - 1;
    ctx.fillStyle = !end && order[r.measured] < (order[chosen] ?? 0) ? C.warn : C.text;
    ctx.fillText(text, x, st.top + 2 + (CAPTION - 3) / 2);
  });
}

/** The mark under a point of the strips canvas: the key of a shown curve within 6 px in time, in the strip under the point (jumps first, the selected curve first). */
export function markAt(result, [x, y], selectedId = null) {
  if (!result) return null;
  const k = result.strips.findIndex((st) => y >= st.top && y < st.bottom);
  if (k < 0) return null;
  let best = null, bestScore = Infinity;
  for (const m of result.marks) {
    if (m.strip !== k) continue;
    const dx = Math.abs(m.x - x);
    if (dx > 6) continue;
    const score = dx + (m.jumps ? 0 : 4) + (m.curveId === selectedId ? 0 : 2) + Math.min(Math.abs(y - m.y0), Math.abs(y - m.y1)) / 40;
    if (score < bestScore) { bestScore = score; best = m; }
  }
  return best;
}
