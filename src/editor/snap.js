// Constraints on dragged positions: grid snapping and Shift's angle steps: 45 degrees for keys
// (moved along the axes and diagonals, as in Figma, Illustrator and Inkscape), 15 degrees for a
// handle's angle (finer, as Inkscape's default rotation snap).
import { nearest, bounds, pointAt, segmentCount, applyAffine, invertAffine } from '../splines/index.js';

const KEY_STEP = Math.PI / 4;
export const HANDLE_STEP = Math.PI / 12;

/** p rounded to the grid when snapping is on. */
export function snapToGrid(options, p) {
  if (!options.snap) return p;
  const g = options.gridSize || 10;
  return [Math.round(p[0] / g) * g, Math.round(p[1] / g) * g];
}

/** p moved onto the nearest ray from `origin` at a multiple of `step` (same distance). */
export function constrainAngle(origin, p, step = KEY_STEP) {
  const dx = p[0] - origin[0], dy = p[1] - origin[1];
  const r = Math.hypot(dx, dy);
  if (r === 0) return p;
  const a = Math.round(Math.atan2(dy, dx) / step) * step;
  return [origin[0] + r * Math.cos(a), origin[1] + r * Math.sin(a)];
}

/**
 * p rounded to a hundredth of a screen pixel at `zoom` (a power of ten in world units), so that
 * positions made with the mouse read well (100.25, not 100.2499998) with no visible effect.
 */
export function roundToView(p, zoom) {
  const step = Math.pow(10, Math.floor(Math.log10(0.01 / zoom)));
  const digits = Math.max(0, -Math.floor(Math.log10(step)));
  return [+(Math.round(p[0] / step) * step).toFixed(digits), +(Math.round(p[1] / step) * step).toFixed(digits)];
}

/**
 * The position a drag from `origin` to `p` lands on, with Shift (angle, in steps of `step`) and
 * grid snapping. A constrained position is left unrounded: its angle is exactly a multiple of step.
 */
export function dragTarget(editor, origin, p, shiftKey, step = KEY_STEP, snap = null) {
  if (snap) {
    if (!shiftKey) return snapDrag(editor, p, snap);
    snapDrag(editor, p, { ...snap, e: { ctrlKey: true } }); // Shift's angle: no object snap, no guide
  }
  return shiftKey ? constrainAngle(origin, p, step) : snapToGrid(editor.options, p);
}

const DRAG_THRESHOLD = 3;
export const movedBeyond = (a, b, px = DRAG_THRESHOLD) => Math.hypot(a[0] - b[0], a[1] - b[1]) > px;

// --- Snapping to the drawing: keys, segment midpoints, points on curves, then the grid ----------
// Compared in world space (a node's curve through its matrix at the playhead); the radius is in
// screen pixels (SNAP_RADIUS_PX) turned into world units by the zoom. Precedence: a key within the
// radius wins over a midpoint, a midpoint over a point on a curve, that over the grid; among
// targets of one kind the nearest wins. Candidate curves are prefiltered by a cached box (the
// curve's exact bounds joined with its keys, which a B-spline's may lie outside).

export const SNAP_RADIUS_PX = 8;
const SNAP_LABELS = Object.freeze({ key: 'key', midpoint: 'midpoint', curve: 'on curve', grid: 'grid' });

const localBoxes = new WeakMap(); // curve object -> [x0, y0, x1, y1] in its own space
const worldBoxes = new WeakMap(); // curve object -> { matrix, box } for the last matrix seen
const midpointCache = new WeakMap(); // curve object -> [[x, y], ...] in its own space

// The curve's exact bounds (the core's bounds: cheap once the curve is compiled, as drawing does)
// joined with its keys. Not boxOf: that builds the nearest-point tree, which only the few curves
// near the pointer need.
function localBox(curve) {
  let b = localBoxes.get(curve);
  if (b) return b;
  const e = bounds(curve);
  b = [e.min[0], e.min[1], e.max[0], e.max[1]];
  for (const k of curve.keys) {
    if (k.p[0] < b[0]) b[0] = k.p[0];
    if (k.p[0] > b[2]) b[2] = k.p[0];
    if (k.p[1] < b[1]) b[1] = k.p[1];
    if (k.p[1] > b[3]) b[3] = k.p[1];
  }
  localBoxes.set(curve, b);
  return b;
}

/** The world box of a target: its local box's corners through the matrix (kept while the matrix object is the same). */
function worldBoxOf(curve, matrix) {
  const b = localBox(curve);
  if (!matrix) return b;
  const w = worldBoxes.get(curve);
  if (w && w.matrix === matrix) return w.box;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of [[b[0], b[1]], [b[2], b[1]], [b[0], b[3]], [b[2], b[3]]]) {
    const p = applyAffine(matrix, [x, y]);
    if (p[0] < x0) x0 = p[0];
    if (p[0] > x1) x1 = p[0];
    if (p[1] < y0) y0 = p[1];
    if (p[1] > y1) y1 = p[1];
  }
  const box = [x0, y0, x1, y1];
  worldBoxes.set(curve, { matrix, box });
  return box;
}

/** The midpoints of a curve's segments: pointAt at u = (i + 1/2) / count, segment i's middle parameter. */
export function segmentMidpoints(curve) {
  let m = midpointCache.get(curve);
  if (m) return m;
  const n = curve.keys.length >= 2 ? segmentCount(curve) : 0;
  m = [];
  for (let i = 0; i < n; i++) m.push(pointAt(curve, (i + 0.5) / n));
  midpointCache.set(curve, m);
  return m;
}

/**
 * Where `point` (world) snaps. targets: [{ id, curve, matrix }] (matrix: the curve's world matrix
 * or null); exclude: Map curveId -> Set of key indices (or 'all'): an excluded curve's segments are
 * no targets (they move), nor are the listed keys (the moving ones); its other keys are. grid: snap
 * to the grid of gridSize when nothing nearer. Returns { point, kind, guide } with kind 'key' |
 * 'midpoint' | 'curve' | 'grid' | null (point unchanged) and guide { point, kind, label, curveId,
 * index?, u? } or null.
 */
export function snapPoint(point, { grid = false, gridSize = 10, targets = [], radiusWorld = 0, exclude = null } = {}) {
  const [x, y] = point, r = radiusWorld;
  let key = null, mid = null, on = null;
  if (r > 0) {
    for (const t of targets) {
      const { curve, matrix = null } = t;
      if (!curve?.keys?.length) continue;
      const b = worldBoxOf(curve, matrix);
      if (x < b[0] - r || x > b[2] + r || y < b[1] - r || y > b[3] + r) continue;
      const ex = exclude?.get(t.id);
      const toWorld = matrix ? (p) => applyAffine(matrix, p) : (p) => p;
      if (ex !== 'all') {
        curve.keys.forEach((k, index) => {
          if (ex?.has(index)) return;
          const p = toWorld(k.p), d = Math.hypot(p[0] - x, p[1] - y);
          if (d <= r && (!key || d < key.d)) key = { d, point: [p[0], p[1]], curveId: t.id, index };
        });
      }
      if (ex || key || curve.keys.length < 2) continue; // a key found beats any midpoint or curve point
      const mids = segmentMidpoints(curve);
      mids.forEach((q, i) => {
        const p = toWorld(q), d = Math.hypot(p[0] - x, p[1] - y);
        if (d <= r && (!mid || d < mid.d)) mid = { d, point: [p[0], p[1]], curveId: t.id, u: (i + 0.5) / mids.length };
      });
      if (mid) continue;
      // The nearest point in the curve's own space: exact for a free curve; through a node's
      // matrix it is exact when the matrix is a similarity (rotation, uniform scale).
      const inv = matrix ? invertAffine(matrix) : null;
      if (matrix && !inv) continue;
      const n = nearest(curve, inv ? applyAffine(inv, point) : point);
      const p = toWorld(n.point), d = Math.hypot(p[0] - x, p[1] - y);
      if (d <= r && (!on || d < on.d)) on = { d, point: [p[0], p[1]], curveId: t.id, u: n.u };
    }
  }
  const found = key ? ['key', key] : mid ? ['midpoint', mid] : on ? ['curve', on] : null;
  if (found) {
    const [kind, f] = found;
    const guide = { point: f.point, kind, label: SNAP_LABELS[kind], curveId: f.curveId };
    if (kind === 'key') guide.index = f.index; else guide.u = f.u;
    return { point: f.point, kind, guide };
  }
  if (grid && gridSize > 0) {
    const g = gridSize, p = [Math.round(x / g) * g, Math.round(y / g) * g];
    return { point: p, kind: 'grid', guide: null };
  }
  return { point: [x, y], kind: null, guide: null };
}

/** The snap targets of the editor's document: every visible curve, with its world matrix. */
function snapTargets(editor, doc = editor.doc) {
  const out = [];
  for (const c of doc.curves) {
    if (c.hidden || (editor.curveShown && !editor.curveShown(c.id))) continue;
    out.push({ id: c.id, curve: c, matrix: editor.matrixOf?.(c.id) ?? null });
  }
  return out;
}

/** The snap radius in world units at the editor's zoom (the smaller axis zoom: never less than 8 px). */
export function snapRadius(editor) {
  const c = editor.camera, z = Math.min(Math.abs(c.zoom), Math.abs(c.zoomY ?? c.zoom));
  return z > 0 ? SNAP_RADIUS_PX / z : 0;
}

/**
 * A dragged point `p` in the space of curve `curveId` (null: world) snapped when snapping is on and
 * neither Ctrl nor Cmd is held (event `e`): to the drawing, else the grid. Sets editor.snapGuide
 * (world) for the overlay, null when nothing was snapped to an object. Returns the point in the
 * same space as p.
 */
export function snapDrag(editor, p, { curveId = null, exclude = null, e = null } = {}) {
  const setGuide = (g) => {
    if ((editor.snapGuide ?? null) === g) return;
    editor.snapGuide = g;
    editor.emit?.({ overlay: true });
  };
  if (!editor.options.snap || e?.ctrlKey || e?.metaKey) { setGuide(null); return p; }
  const matrix = curveId ? editor.matrixOf?.(curveId) ?? null : null;
  const inv = matrix ? invertAffine(matrix) : null;
  const world = matrix && inv ? applyAffine(matrix, p) : p;
  const r = snapPoint(world, { grid: true, gridSize: editor.options.gridSize || 10, targets: snapTargets(editor), radiusWorld: snapRadius(editor), exclude });
  setGuide(r.guide);
  return matrix && inv ? applyAffine(inv, r.point) : r.point;
}

/**
 * The drawn grid's spacing for a grid of `size` world units at `zoom`: size x 10^k x (1, 2 or 5),
 * the smallest at least minPx screen pixels apart. Every multiple of size is on a line whenever the
 * step is at most size (zoomed in, lines subdivide it), so grid snaps always land on drawn lines.
 */
export function gridLineStep(zoom, size = 10, minPx = 10) {
  if (!(zoom > 0) || !(size > 0)) return size;
  const target = minPx / zoom / size;
  let p = Math.pow(10, Math.floor(Math.log10(target)));
  for (;;) {
    for (const m of [1, 2, 5]) if (m * p >= target * (1 - 1e-12)) return m * p * size;
    p *= 10;
  }
}

const GUIDE_COLOR = '#db2777';

/** The snap guide on the overlay: a marker at the snapped point, its label, and for a key dashed alignment lines. */
export function drawSnapGuide(ctx, ed, dpr) {
  const g = ed.snapGuide;
  if (!g) return;
  const c = ed.camera, zy = c.zoomY ?? c.zoom;
  const x = (g.point[0] - c.x) * c.zoom, y = (g.point[1] - c.y) * zy;
  if (!Number.isFinite(x) || !Number.isFinite(y)) return;
  const { width, height } = ed.viewport;
  ctx.save();
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.strokeStyle = GUIDE_COLOR; ctx.fillStyle = GUIDE_COLOR; ctx.lineWidth = 1;
  if (g.kind === 'key') {
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(0, Math.round(y) + 0.5); ctx.lineTo(width, Math.round(y) + 0.5);
    ctx.moveTo(Math.round(x) + 0.5, 0); ctx.lineTo(Math.round(x) + 0.5, height);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  ctx.lineWidth = 2;
  ctx.beginPath();
  if (g.kind === 'key') ctx.rect(x - 6, y - 6, 12, 12);
  else if (g.kind === 'midpoint') { ctx.moveTo(x, y - 7); ctx.lineTo(x + 7, y); ctx.lineTo(x, y + 7); ctx.lineTo(x - 7, y); ctx.closePath(); }
  else { ctx.moveTo(x - 6, y - 6); ctx.lineTo(x + 6, y + 6); ctx.moveTo(x + 6, y - 6); ctx.lineTo(x - 6, y + 6); }
  ctx.stroke();
  ctx.font = '11px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  const w = ctx.measureText(g.label).width;
  ctx.fillStyle = 'rgba(255, 255, 255, 0.9)';
  ctx.fillRect(x + 9, y - 24, w + 8, 16);
  ctx.fillStyle = GUIDE_COLOR;
  ctx.fillText(g.label, x + 13, y - 10);
  ctx.restore();
}

const GRID_SIZE_MIN = 0.001, GRID_SIZE_MAX = 100000;

/** A grid size typed by the user: { value } or { error } (a clear message; the setting is kept). */
export function parseGridSize(text) {
  const s = String(text ?? '').trim();
  const v = s === '' ? NaN : Number(s);
  if (!Number.isFinite(v)) return { error: `Grid size "${s}" is not a number` };
  if (v < GRID_SIZE_MIN || v > GRID_SIZE_MAX) return { error: `Grid size must be between ${GRID_SIZE_MIN} and ${GRID_SIZE_MAX} (got ${v})` };
  return { value: v };
}
