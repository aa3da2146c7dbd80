// Drawing the timeline's two canvases, crisp at devicePixelRatio: the ruler (seconds and frames,
// ticks adapting to the zoom) and the key lanes (row bands, the frame grid, key diamonds, the box
// of a box selection). Both read a plain state object; no event handling here.
import { rulerTicks, timeToX, xToTime } from './timemap.js';
import { rowDiamonds, firstAtOrAfter, selectionState, refKey } from './model.js';
import { cycleTimes } from './cycles.js';

export const ROW_H = 22;
export const RULER_H = 26;

const C = {
  text: '#6b7280', strong: '#374151', tick: '#c4c9d1', minor: '#dde1e6', outside: 'rgba(15, 23, 42, 0.045)',
  grid: 'rgba(15, 23, 42, 0.055)', band: '#fafbfc', selRow: 'rgba(37, 99, 235, 0.07)',
  key: '#6b7280', keyNode: '#374151', keySel: '#2563eb', keySome: '#93b4f5', edge: '#ffffff',
  pastEnd: 'rgba(100, 116, 139, 0.10)', endLine: '#64748b',
  box: 'rgba(37, 99, 235, 0.10)', boxEdge: 'rgba(37, 99, 235, 0.7)',
  ghost: 'rgba(107, 114, 128, 0.32)', ghostDense: 'rgba(107, 114, 128, 0.16)',
};

/** Size a canvas backing store to CSS size x dpr; returns its 2-D context set to CSS pixels. */
export function prepare(canvas, width, height, dpr) {
  const w = Math.max(1, Math.round(width * dpr)), hh = Math.max(1, Math.round(height * dpr));
  if (canvas.width !== w || canvas.height !== hh) { canvas.width = w; canvas.height = hh; }
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return ctx;
}

/** Snap a CSS coordinate to the middle of a device pixel, for 1-pixel lines. */
const crisp = (v, dpr) => (Math.round(v * dpr - 0.5) + 0.5) / dpr;

function shadeOutside(ctx, s, height) {
  const x0 = timeToX(s.view, 0), x1 = timeToX(s.view, s.duration);
  ctx.fillStyle = C.outside;
  if (x0 > 0) ctx.fillRect(0, 0, x0, height);
  if (x1 < s.width) ctx.fillRect(x1, 0, s.width - x1, height);
}

/**
 * The end marker (issue 15, defect 11): the region past the duration shaded a little more and a
 * line at the duration, so keys past the end (pasted there, or left by a shorter duration) show
 * where they are and that they do not play. As After Effects' work-area end, or Blender's end frame.
 */
function drawEndMarker(ctx, s, height) {
  const x = timeToX(s.view, s.duration);
  if (x > s.width + 1) return;
  ctx.fillStyle = C.pastEnd;
  ctx.fillRect(Math.max(0, x), 0, s.width - Math.max(0, x), height);
  if (x < -1) return;
  ctx.fillStyle = C.endLine;
  ctx.fillRect(Math.round(x * s.dpr - 0.5) / s.dpr, 0, Math.max(1, Math.round(1.5 * s.dpr)) / s.dpr, height);
}

/** s: { view, width, dpr, fps, duration, tickEnd (ticks go on to it past the end, to read keys there) } */
export function drawRuler(canvas, s) {
  const ctx = prepare(canvas, s.width, RULER_H, s.dpr);
  shadeOutside(ctx, s, RULER_H);
  drawEndMarker(ctx, s, RULER_H);
  const { major, minor } = rulerTicks(s.view, s.width, { fps: s.fps, duration: Math.max(s.duration, s.tickEnd ?? 0) });
  ctx.beginPath();
  ctx.strokeStyle = C.minor;
  ctx.lineWidth = 1 / s.dpr * Math.max(1, Math.round(s.dpr));
  for (const t of minor) { const x = crisp(t.x, s.dpr); ctx.moveTo(x, RULER_H - 5); ctx.lineTo(x, RULER_H); }
  ctx.stroke();
  ctx.beginPath();
  ctx.strokeStyle = C.tick;
  for (const t of major) { const x = crisp(t.x, s.dpr); ctx.moveTo(x, RULER_H - 10); ctx.lineTo(x, RULER_H); }
  ctx.stroke();
  ctx.font = '10.5px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
  ctx.textBaseline = 'alphabetic';
  for (const t of major) {
    const whole = t.frame % s.fps === 0;
    ctx.fillStyle = whole ? C.strong : C.text;
    ctx.fillText(t.label, Math.round(t.x) + 3, 12);
  }
  return major;
}

/** A diamond of half-size r at (x, y). */
function diamond(ctx, x, y, r) {
  ctx.beginPath();
  ctx.moveTo(x, y - r); ctx.lineTo(x + r, y); ctx.lineTo(x, y + r); ctx.lineTo(x - r, y);
  ctx.closePath();
}

/**
 * s: { view, width, height, dpr, fps, duration, rows, scrollTop, selectedNodeId, selectedTrackId,
 *      selected (Set of refKey), box, majorTicks }. Returns the diamonds drawn, for hit testing:
 *      [{ x, y (content coordinates), time, refs, row }].
 */
export function drawLanes(canvas, s) {
  const ctx = prepare(canvas, s.width, s.height, s.dpr);
  const first = Math.max(0, Math.floor(s.scrollTop / ROW_H));
  const last = Math.min(s.rows.length - 1, Math.floor((s.scrollTop + s.height) / ROW_H));
  // Row bands: track rows lighter, the selected node's and track's rows tinted.
  for (let i = first; i <= last; i++) {
    const row = s.rows[i], y = i * ROW_H - s.scrollTop;
    const sel = row.kind === 'node' ? row.id === s.selectedNodeId && !s.selectedTrackId : row.id === s.selectedTrackId;
    if (sel) { ctx.fillStyle = C.selRow; ctx.fillRect(0, y, s.width, ROW_H); }
    else if (row.kind !== 'node') { ctx.fillStyle = C.band; ctx.fillRect(0, y, s.width, ROW_H); }
    ctx.fillStyle = '#eef0f3';
    ctx.fillRect(0, y + ROW_H - 1, s.width, 1);
  }
  shadeOutside(ctx, s, s.height);
  drawEndMarker(ctx, s, s.height);
  // The grid at the ruler's major ticks.
  ctx.beginPath();
  ctx.strokeStyle = C.grid;
  ctx.lineWidth = 1;
  for (const t of s.majorTicks ?? []) { const x = crisp(t.x, s.dpr); ctx.moveTo(x, 0); ctx.lineTo(x, s.height); }
  ctx.stroke();

  const items = [];
  for (let i = first; i <= last; i++) {
    const row = s.rows[i];
    const cy = i * ROW_H + ROW_H / 2;
    const y = cy - s.scrollTop;
    const r = row.kind === 'node' ? 6 : 5;
    const all = rowDiamonds(row);
    const tEnd = xToTime(s.view, s.width + r + 1);
    if (row.kind === 'track') drawCycles(ctx, s, row.track, y, r - 1, xToTime(s.view, -r - 1), tEnd);
    // A diamond on the same device pixel as the one before, in the same state, would paint the
    // same pixels again: it is skipped (still hit-testable). A 100,000-key track zoomed out drew
    // every diamond, 2.6 s a redraw; now at most one per pixel column.
    let lastPx = NaN, lastState = null;
    for (let k = firstAtOrAfter(all, xToTime(s.view, -r - 1)); k < all.length && all[k].time <= tEnd; k++) {
      const d = all[k];
      const x = timeToX(s.view, d.time);
      const state = selectionState(d.refs, s.selected);
      const px = Math.round(x * s.dpr) / s.dpr, py = Math.round(y * s.dpr) / s.dpr;
      items.push({ x, y: cy, time: d.time, refs: d.refs, row, selected: state });
      if (px === lastPx && state === lastState) continue;
      lastPx = px; lastState = state;
      diamond(ctx, px, py, r + 1);
      ctx.fillStyle = C.edge;
      ctx.fill();
      diamond(ctx, px, py, r);
      ctx.fillStyle = state === 'all' ? C.keySel : state === 'some' ? C.keySome : row.kind === 'node' ? C.keyNode : C.key;
      ctx.fill();
    }
  }
  if (s.box) {
    const x = Math.min(s.box.x0, s.box.x1), w = Math.abs(s.box.x1 - s.box.x0);
    const y = Math.min(s.box.y0, s.box.y1) - s.scrollTop, hh = Math.abs(s.box.y1 - s.box.y0);
    ctx.fillStyle = C.box;
    ctx.fillRect(x, y, w, hh);
    ctx.strokeStyle = C.boxEdge;
    ctx.strokeRect(crisp(x, s.dpr), crisp(y, s.dpr), Math.round(w), Math.round(hh));
  }
  return items;
}

/** A track's keys repeated by its extrapolation, faint, past its keyed span (cycles.js). */
function drawCycles(ctx, s, track, y, r, t0, t1) {
  const times = cycleTimes(track, t0, t1);
  if (times === null) {
    // Repeats too short to show key by key: a faint band along the row outside the keyed span.
    const a = timeToX(s.view, track.keys[0].time), b = timeToX(s.view, track.keys[track.keys.length - 1].time);
    ctx.fillStyle = C.ghostDense;
    if (a > 0) ctx.fillRect(0, y - 2, a, 4);
    if (b < s.width) ctx.fillRect(b, y - 2, s.width - b, 4);
    return;
  }
  if (!times.length) return;
  ctx.beginPath();
  for (const t of times) {
    const x = Math.round(timeToX(s.view, t) * s.dpr) / s.dpr, py = Math.round(y * s.dpr) / s.dpr;
    ctx.moveTo(x, py - r); ctx.lineTo(x + r, py); ctx.lineTo(x, py + r); ctx.lineTo(x - r, py); ctx.closePath();
  }
  ctx.fillStyle = C.ghost;
  ctx.fill();
}

export { refKey };
