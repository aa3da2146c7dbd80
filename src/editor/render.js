// Drawing the editor into Canvas2D contexts, one function per layer of view.js: the scene (grid,
// artboard and curves; redrawn when the document or the view changes, drawn once per drag without
// what the drag moves), the keys layer (the selected curve's outline, polygons and key markers;
// redrawn with the document and the selection) and the overlay (hover, handles, the math
// construction, the moving part of a drag, then the active tool's own overlay: machine.js;
// redrawn on pointer moves). Curves draw through the path protocol (drawCurve) in world
// coordinates; markers are placed in screen pixels so they stay crisp and the same size at any zoom.
import { drawCurve, drawSegments, handlePositions, HAS_HANDLES, toBeziers, segmentCount, multiplyAffine } from '../splines/index.js';
import { COLORS, worldTransform, drawSelectionBox } from './canvas.js';
import { gridLineStep, drawSnapGuide } from './snap.js';
import { worldToScreen, cameraMatrix } from './camera.js';
import { handleKeys, handleSides, spaceOf } from './hit.js';
import { drawConstruction } from './construction.js';
import { drawComb, drawCombMarks } from './comb.js';
import { drawArcDots } from './arcdots.js';
import { fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf, movesWhole, MITER_LIMIT } from '../doc/style.js';
import { nodesByCurve } from '../doc/nodes.js';
import { pageLabelSpot } from './pagelabel.js';
import { curvePath } from '../anim/render/paths.js';
import { drawMarkers, shapeOf, SHAPE } from './markers.js';

/** The page: background, grid, then the artboard (the scene rectangle: its colour and a thin frame). */
export function drawGrid(ctx, ed, dpr, doc = ed.doc) {
  const { width, height } = ed.viewport;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = COLORS.background;
  ctx.fillRect(0, 0, width, height);
  drawGridLines(ctx, ed);
  // A coloured page covers the grid (as in Figma): the animation is seen as it will play.
  drawArtboard(ctx, ed, dpr, doc);
}

// The lines are counted by index from the first on screen, never stepped by adding `step` to a
// world coordinate (at x = 1e18, x + step === x: that loop never ended), and never more of them
// than the screen has pixels.
function drawGridLines(ctx, ed) {
  const { width, height } = ed.viewport, cam = ed.camera;
  if (!ed.options.grid) return;
  const zoom = cam.zoom;
  if (!(zoom > 0) || !Number.isFinite(cam.x) || !Number.isFinite(cam.y) || !(width > 0) || !(height > 0)) return;
  const step = gridLineStep(zoom, ed.options.gridSize || 10); // the grid size setting, as snapping uses
  const ix0 = Math.floor(cam.x / step), ix1 = Math.floor((cam.x + width / zoom) / step);
  const iy0 = Math.floor(cam.y / step), iy1 = Math.floor((cam.y + height / zoom) / step);
  const most = Math.ceil(Math.max(width, height)) + 2;
  // Beyond 2^53 an index + 1 is the index again: nothing is drawn there (the camera never goes so far).
  if (![ix0, ix1, iy0, iy1].every(Number.isSafeInteger) || ix1 - ix0 > most || iy1 - iy0 > most) return;
  ctx.lineWidth = 1;
  for (const major of [false, true]) {
    ctx.beginPath();
    for (let i = ix0; i <= ix1; i++) {
      if ((i % 5 === 0) !== major) continue;
      const sx = Math.round((i * step - cam.x) * zoom) + 0.5;
      ctx.moveTo(sx, 0); ctx.lineTo(sx, height);
    }
    for (let i = iy0; i <= iy1; i++) {
      if ((i % 5 === 0) !== major) continue;
      const sy = Math.round((i * step - cam.y) * zoom) + 0.5;
      ctx.moveTo(0, sy); ctx.lineTo(width, sy);
    }
    ctx.strokeStyle = major ? COLORS.gridMajor : COLORS.grid;
    ctx.stroke();
  }
  const [ax, ay] = worldToScreen(cam, [0, 0]);
  ctx.beginPath();
  ctx.moveTo(Math.round(ax) + 0.5, 0); ctx.lineTo(Math.round(ax) + 0.5, height);
  ctx.moveTo(0, Math.round(ay) + 0.5); ctx.lineTo(width, Math.round(ay) + 0.5);
  ctx.strokeStyle = COLORS.axis;
  ctx.stroke();
}

/**
 * The scene's page (0, 0)-(width, height), what Page exports: in its background colour, with a
 * thin frame and its size in small grey type outside it: above its top-left corner, or below its
 * bottom-left one when there is no room or artwork lies there (pagelabel.js). Always drawn.
 */
function drawArtboard(ctx, ed, dpr, doc) {
  const sc = doc?.scene;
  if (!sc?.width || !sc?.height) return;
  const a = worldToScreen(ed.camera, [0, 0]), b = worldToScreen(ed.camera, [sc.width, sc.height]);
  const x = Math.round(Math.min(a[0], b[0])), y = Math.round(Math.min(a[1], b[1]));
  const w = Math.round(Math.abs(b[0] - a[0])), h = Math.round(Math.abs(b[1] - a[1]));
  if (sc.background && sc.background !== 'none' && sc.background.toLowerCase() !== '#ffffff') { ctx.fillStyle = sc.background; ctx.fillRect(x, y, w, h); }
  ctx.strokeStyle = COLORS.axis; ctx.lineWidth = 1; ctx.strokeRect(x + 0.5, y + 0.5, w, h);
  // The label only where the page is large enough on screen for it not to crowd the drawing (and
  // on contexts that draw text: a path recorder gets the frame alone).
  if (w < 80 || h < 40 || typeof ctx.fillText !== 'function') return;
  ctx.font = '11px system-ui, sans-serif';
  const text = `${sc.width} × ${sc.height}`;
  const spot = pageLabelSpot(ed, doc, { x, y, w, h }, Math.ceil(ctx.measureText?.(text).width ?? 6 * text.length), 12);
  if (!spot) return;
  ctx.fillStyle = COLORS.pageLabel ?? '#9aa3af';
  ctx.textBaseline = spot.baseline;
  ctx.fillText(text, spot.x, spot.y);
}

/**
 * Fill and stroke one curve in world coordinates; `skip` is a Set of segments left out of the
 * stroke (and, with it, the fill). Paint as the animator's renderer draws it (src/anim/render/
 * canvas2d.js): an open curve's fill is closed implicitly (SVG), alpha per paint (item alpha ·
 * opacity · fill or stroke opacity), the curve's cap, join (miter limit 4) and dash. The context's
 * alpha, dash and pen are put back afterwards.
 */
export function drawCurveShape(ctx, curve, skip = null, alpha = 1) {
  const { style } = curve, { fill } = style, path = skip ? null : cachedPath(ctx, curve);
  ctx.save();
  if (fill !== 'none' && curve.keys.length >= 2 && !skip) {
    const k = alpha * fillAlpha(style);
    if (k > 0) {
      ctx.globalAlpha = k; ctx.fillStyle = fill;
      if (path) ctx.fill(path, 'nonzero'); else { ctx.beginPath(); drawCurve(ctx, curve); ctx.fill('nonzero'); }
    }
  }
  if (skip) { ctx.beginPath(); drawRuns(ctx, curve, (i) => !skip.has(i)); strokePath(ctx, style, alpha); }
  else if (path) strokePath(ctx, style, alpha, path);
  else { ctx.beginPath(); drawCurve(ctx, curve); strokePath(ctx, style, alpha); }
  ctx.restore();
}

// On a canvas, the curve's Path2D as the Canvas2D renderer caches it (per curve object, so a
// 10,000-segment curve is traced once, not on every redraw); null on a recording context.
const cachedPath = (ctx, curve) => (typeof Path2D === 'function' && ctx.canvas ? curvePath(curve) : null);

/** Stroke `path` (else the context's current path) with a curve style's stroke paint and pen. */
function strokePath(ctx, style, alpha = 1, path = null) {
  const k = alpha * strokeAlpha(style);
  if (style.stroke === 'none' || !(style.width > 0) || !(k > 0)) return;
  const dash = dashOf(style);
  ctx.globalAlpha = k; ctx.strokeStyle = style.stroke; ctx.lineWidth = style.width;
  ctx.lineCap = capOf(style); ctx.lineJoin = joinOf(style); ctx.miterLimit = MITER_LIMIT;
  ctx.setLineDash(dash ?? []); ctx.lineDashOffset = dash ? dashOffsetOf(style) : 0;
  if (path) ctx.stroke(path); else ctx.stroke();
}

// Consecutive runs of the segments for which keep(i) holds, each as one open subpath.
function drawRuns(ctx, curve, keep) {
  const m = segmentCount(curve);
  let i = 0;
  while (i < m) {
    if (!keep(i)) { i++; continue; }
    let j = i;
    while (j + 1 < m && keep(j + 1)) j++;
    drawSegments(ctx, curve, i, j);
    i = j + 1;
  }
}

/**
 * The scene layer: grid and every visible curve. `dynamic` = { curveId, segments: Set } leaves
 * those segments (the whole curve when it moves whole: a fill or a dash) to the overlay during a drag.
 */
export function drawScene(ctx, ed, dpr, { doc = ed.doc, dynamic = null } = {}) {
  drawGrid(ctx, ed, dpr);
  worldTransform(ctx, ed.camera, dpr);
  for (const c of doc.curves) {
    if (c.hidden) continue;
    if (dynamic && c.id === dynamic.curveId) {
      if (movesWhole(c)) continue;
      drawCurveShape(ctx, c, dynamic.segments);
    } else drawCurveShape(ctx, c);
  }
}

/**
 * Key markers: the shape tells the joint's continuity (square corner, diamond aligned, circle
 * smooth). The unselected keys are one batch and the selected ones another (markers.js: thousands
 * of them are stamped from sprites, not stroked as a path).
 */
export function drawKeyMarkers(ctx, ed, curve, dpr, { skip = null, only = null } = {}) {
  if (!curve || curve.hidden) return;
  const { width, height } = ed.viewport, keys = curve.keys;
  const [a, b, c, d, e, f] = screenMatrix(ed, curve);
  const selected = new Uint8Array(keys.length);
  if (ed.selection.curveId === curve.id) for (const i of ed.selection.keys) selected[i] = 1;
  const items = [[], []]; // [unselected, selected]: x, y, shape of every marker on screen
  const n = only ? only.length : keys.length;
  for (let j = 0; j < n; j++) {
    const i = only ? only[j] : j;
    if (skip?.has(i)) continue;
    const [px, py] = keys[i].p, x = a * px + c * py + e, y = b * px + d * py + f;
    if (x >= -10 && y >= -10 && x <= width + 10 && y <= height + 10) items[selected[i]].push(x, y, shapeOf(keys[i].continuity));
  }
  // Thousands of keys on screen at once: plain dots, or the shapes would hide the curve.
  const dense = (items[0].length + items[1].length) / 3 > 1500;
  if (dense) for (let v = 2; v < items[0].length; v += 3) items[0][v] = SHAPE.dot;
  drawMarkers(ctx, [
    dense ? { fill: COLORS.accent, stroke: null, lineWidth: 1.5, r: 4, items: items[0] } : { fill: COLORS.key, stroke: COLORS.accent, lineWidth: 1.5, r: 4, items: items[0] },
    { fill: COLORS.accent, stroke: COLORS.accent, lineWidth: 1.5, r: 5, items: items[1] },
  ], dpr);
}

// World (or a node's local space) to CSS pixels of the screen, as [a, b, c, d, e, f].
function screenMatrix(ed, curve) {
  const m = ed.matrixOf?.(curve.id) ?? null, cam = cameraMatrix(ed.camera);
  return m ? multiplyAffine(cam, m) : cam;
}

/**
 * Stroke a curve's outline with the context's pen in CSS pixels. On a canvas the curve's cached
 * Path2D (the Canvas2D renderer's, usually built already this frame) is mapped to the screen, so
 * a 10,000-segment curve is not converted and traced again; a recording context gets the path.
 */
function strokeOutline(ctx, ed, curve, dpr) {
  if (typeof Path2D === 'function' && ctx.canvas) {
    const [a, b, c, d, e, f] = screenMatrix(ed, curve), p = new Path2D();
    p.addPath(curvePath(curve), { a, b, c, d, e, f });
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.stroke(p);
    return;
  }
  worldTransform(ctx, ed.camera, dpr, ed.matrixOf?.(curve.id)); ctx.beginPath(); drawCurve(ctx, curve);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0); ctx.stroke();
}

/** Handles (Bezier) or rate arrows (Hermite) of the keys around the selection. */
export function drawHandles(ctx, ed, curve, dpr) {
  if (!curve || !HAS_HANDLES(curve.type) || curve.hidden) return;
  const isRate = curve.type === 'hermite';
  const toScreen = spaceOf(ed.camera, ed.matrixOf?.(curve.id) ?? null).toScreen;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const color = isRate ? COLORS.rate : COLORS.handle;
  for (const i of handleKeys(curve, ed.selection.keys)) {
    const k = curve.keys[i], [hin, hout] = handlePositions(curve.type, k);
    const p = toScreen(k.p);
    for (const side of handleSides(curve, i)) {
      const h = toScreen(side === 'in' ? hin : hout);
      ctx.beginPath(); ctx.moveTo(p[0], p[1]); ctx.lineTo(h[0], h[1]);
      ctx.strokeStyle = color; ctx.lineWidth = 1; ctx.stroke();
      if (isRate) arrowHead(ctx, side === 'out' ? p : h, side === 'out' ? h : p, color);
      ctx.beginPath(); ctx.arc(h[0], h[1], 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.stroke();
    }
  }
}

// Rates point along the direction of travel: the in-rate arrives at the key, the out-rate leaves.
function arrowHead(ctx, from, to, color) {
  const dx = to[0] - from[0], dy = to[1] - from[1], L = Math.hypot(dx, dy);
  if (L < 12) return;
  const ux = dx / L, uy = dy / L, mx = from[0] + dx * 0.6, my = from[1] + dy * 0.6;
  ctx.beginPath();
  ctx.moveTo(mx + ux * 5, my + uy * 5);
  ctx.lineTo(mx - ux * 4 - uy * 4, my - uy * 4 + ux * 4);
  ctx.lineTo(mx - ux * 4 + uy * 4, my - uy * 4 - ux * 4);
  ctx.closePath(); ctx.fillStyle = color; ctx.fill();
}

/** Control polygon: keys for B-spline and Catmull-Rom, the Bezier control points otherwise. */
export function drawPolygon(ctx, ed, curve, dpr) {
  worldTransform(ctx, ed.camera, dpr, ed.matrixOf?.(curve.id));
  ctx.beginPath();
  if (HAS_HANDLES(curve.type)) {
    for (const [a, b, c, d] of toBeziers(curve)) { ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.lineTo(c[0], c[1]); ctx.lineTo(d[0], d[1]); }
  } else {
    curve.keys.forEach((k, i) => (i ? ctx.lineTo(k.p[0], k.p[1]) : ctx.moveTo(k.p[0], k.p[1])));
    if (curve.closed) ctx.closePath();
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.setLineDash([4, 3]); ctx.strokeStyle = COLORS.polygon; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
}

/**
 * The keys layer: the selected curve's outline, control polygons and key markers. It changes with
 * the document and the selection, not on hover; during a drag it is drawn once without the
 * moving keys, which the overlay draws.
 */
export function drawKeysLayer(ctx, ed, dpr, { doc = ed.doc, dynamic = null } = {}) {
  const { width, height } = ed.viewport;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  const id = ed.selection.curveId;
  // With the Transform tool the gizmo is the selection: a selected curve's outline and keys (a
  // background the size of the page, say) are not drawn under it.
  const curve = id && ed.tool !== 'transform' ? doc.curves.find((c) => c.id === id) : null;
  if (curve && !curve.hidden && ed.curveShown?.(curve.id) !== false) {
    if (!dynamic) {
      // The selected curve, outlined thinly so it reads as selected whatever its own style.
      ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1; strokeOutline(ctx, ed, curve, dpr);
      // A B-spline's keys are off the curve: its control polygon is always shown when selected.
      if (ed.options.polygons || curve.type === 'bspline') drawPolygon(ctx, ed, curve, dpr);
    }
    drawKeyMarkers(ctx, ed, curve, dpr, { skip: dynamic?.keys ?? null });
  } else if (ed.options.polygons) {
    for (const c of doc.curves) if (!c.hidden) drawPolygon(ctx, ed, c, dpr);
  }
}

/**
 * The overlay layer: during a drag the moving segments and keys, then hover, handles, the math
 * construction, the snap guide, the editor's extra overlays, and last what the editor's tool draws
 * (`ed.toolOverlay`: the pen's rubber band, the select box, the stroke being drawn). `box` (two
 * world corners) draws a selection box for a caller that keeps one itself.
 */
export function drawOverlay(ctx, ed, dpr, { dynamic = null, box = null } = {}) {
  const { width, height } = ed.viewport;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  const doc = ed.doc, curve = ed.tool === 'transform' ? null : ed.selectedCurve(); // the gizmo alone (see drawKeysLayer)
  // A rigid move (view.js): the moving curve, its polygon and its markers as one shifted bitmap.
  // Its markers then lie under the hover ring and the handles; with more keys moving than
  // handles are shown for, there are none.
  if (dynamic?.picture) {
    const { canvas, x, y } = dynamic.picture;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(canvas, x, y);
  } else if (dynamic) {
    const c = doc.curves.find((x) => x.id === dynamic.curveId);
    if (c && !c.hidden) drawMovingCurve(ctx, ed, dpr, doc, c, dynamic);
  }
  const hover = ed.hover;
  if (hover && (hover.kind === 'segment' || hover.kind === 'fill') && hover.curveId !== curve?.id) {
    const c = doc.curves.find((x) => x.id === hover.curveId);
    if (c) { ctx.strokeStyle = COLORS.hover; ctx.lineWidth = 2; strokeOutline(ctx, ed, c, dpr); }
  }
  if (ed.tool === 'delete' && hover?.curveId && hover.curveId !== curve?.id) {
    drawKeyMarkers(ctx, ed, doc.curves.find((x) => x.id === hover.curveId), dpr);
  }
  if (curve && !curve.hidden) {
    drawHandles(ctx, ed, curve, dpr);
    if (dynamic?.keys?.size && !dynamic.picture) drawKeyMarkers(ctx, ed, curve, dpr, { only: [...dynamic.keys] });
    // The math panel's canvas views (issue 16): the comb under the construction, dots over it.
    if (ed.options.math && ed.options.comb) drawComb(ctx, ed, curve, dpr);
    if (ed.options.math) drawConstruction(ctx, ed, dpr);
    if (ed.options.math && ed.options.comb) drawCombMarks(ctx, ed, curve, dpr);
    if (ed.options.math && ed.options.arcDots) drawArcDots(ctx, ed, dpr);
  }
  if (hover?.kind === 'key' || hover?.kind === 'handle') {
    const c = doc.curves.find((x) => x.id === hover.curveId);
    const k = c?.keys[hover.index];
    if (k) {
      const pos = hover.kind === 'key' ? k.p : handlePositions(c.type, k)[hover.side === 'in' ? 0 : 1];
      const [x, y] = spaceOf(ed.camera, ed.matrixOf?.(c.id) ?? null).toScreen(pos);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.beginPath(); ctx.arc(x, y, 8, 0, 2 * Math.PI); ctx.strokeStyle = COLORS.hover; ctx.lineWidth = 2; ctx.stroke();
    }
  }
  drawSnapGuide(ctx, ed, dpr);
  for (const draw of ed.overlays ?? []) { ctx.save(); draw(ctx, ed, dpr); ctx.restore(); }
  if (box) drawSelectionBox(ctx, ed.camera, dpr, box);
  if (ed.toolOverlay) { ctx.save(); ed.toolOverlay(ctx, dpr); ctx.restore(); }
}

/**
 * What the overlay draws of a moving curve of `doc` (dynamic: { curveId, segments, keys }): its
 * paint, its control polygon and, selected, its key markers. view.js draws it once into a bitmap
 * for a rigid move.
 */
export function drawMoving(ctx, ed, dpr, doc, dynamic) {
  const c = doc.curves.find((x) => x.id === dynamic.curveId);
  if (!c || c.hidden) return;
  drawMovingCurve(ctx, ed, dpr, doc, c, dynamic);
  if (shownSelected(ed, c)) drawKeyMarkers(ctx, ed, c, dpr, { only: [...dynamic.keys] });
}

// Whether c is drawn as the selected curve (with the Transform tool the gizmo alone is).
const shownSelected = (ed, c) => ed.tool !== 'transform' && c.id === ed.selection.curveId;

// The moving segments of c; moving whole and selected, also its outline (the keys layer's, left
// out of that layer during the drag); its polygon when it is shown.
function drawMovingCurve(ctx, ed, dpr, doc, c, dynamic) {
  const selected = shownSelected(ed, c);
  worldTransform(ctx, ed.camera, dpr, ed.matrixOf?.(c.id));
  drawDynamic(ctx, ed, doc, c, dynamic.segments);
  if (selected && dynamic.keys.size === c.keys.length) { ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1; strokeOutline(ctx, ed, c, dpr); }
  if ((ed.options.polygons || c.type === 'bspline') && selected) drawPolygon(ctx, ed, c, dpr);
}

/**
 * The curve being dragged, over the scene that was drawn without it: whole when it moves whole
 * (a fill or a dash: style.js movesWhole), else only its moving segments. In a node with a fill
 * rule the scene leaves out the node's compound fill during the drag, so it is drawn here (from
 * the node's curves as they are now) under the curve's stroke. Alpha: the node's at the playhead.
 */
function drawDynamic(ctx, ed, doc, c, segments) {
  const node = nodesByCurve(doc).get(c.id) ?? null, p = node && ed.pose?.[node.id];
  const alpha = p ? Math.max(0, Math.min(1, p.alpha ?? 1)) : 1;
  if (node?.shape.fillRule) {
    const byId = new Map(doc.curves.map((x) => [x.id, x]));
    const curves = node.shape.curves.map((id) => byId.get(id)).filter((x) => x && !x.hidden && x.keys.length >= 2);
    const by = curves.find((x) => x.style.fill !== 'none');
    const k = by ? alpha * fillAlpha(by.style) : 0;
    if (k > 0) {
      ctx.save(); ctx.beginPath();
      for (const x of curves) drawCurve(ctx, x);
      ctx.globalAlpha = k; ctx.fillStyle = by.style.fill; ctx.fill(node.shape.fillRule);
      ctx.restore();
    }
    strokeMoving(ctx, c, movesWhole(c) ? null : segments, alpha);
    return;
  }
  if (movesWhole(c)) { drawCurveShape(ctx, c, null, alpha); return; }
  strokeMoving(ctx, c, segments, alpha);
}

// The stroke of a moving curve's segments (null: all); all of them are its cached path (a drag
// of every key), which also joins a closed curve where it closes, as the scene draws it.
function strokeMoving(ctx, c, segments, alpha) {
  const path = !segments || segments.size >= segmentCount(c) ? cachedPath(ctx, c) : null;
  ctx.save();
  if (path) strokePath(ctx, c.style, alpha, path);
  else {
    ctx.beginPath();
    if (segments) drawRuns(ctx, c, (i) => segments.has(i)); else drawCurve(ctx, c);
    strokePath(ctx, c.style, alpha);
  }
  ctx.restore();
}
