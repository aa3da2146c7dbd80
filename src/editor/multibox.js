// The box of several selected curves on screen (multi.js computes it): its eight handles, what a
// press on it would do, the cursor that says so, and the overlay drawer. A turned box (box.angle,
// after a rotation) is drawn turned, handles and all: every point is taken in the box's frame
// (frameToWorld) and then to the screen, so hits and pixels agree with the transforms. The end
// keys chosen for Join (pathactions.js) are drawn with it.
import { drawCurve, applyAffine } from '../splines/index.js';
import { worldToScreen } from './camera.js';
import { worldTransform, COLORS } from './canvas.js';
import { multiOf } from './multi.js';
import { boxCentre, frameToWorld, insideQuad } from './boxmath.js';
import { chosenEndPoints } from './pathactions.js';

export const HANDLE_PX = 5; // half the side of a handle square
export const ROTATE_PX = 22; // the rotate zone reaches this far outside a corner
const BLUE = '#2563eb';

const screenOf = (ed, box, p) => worldToScreen(ed.camera, frameToWorld(box, p));

/** The screen positions of the box's eight handles: { handle: [hx, hy], s: [x, y] }. */
export function boxHandles(ed, box) {
  const out = [], c = boxCentre(box);
  for (const hy of [-1, 0, 1]) for (const hx of [-1, 0, 1]) {
    if (!hx && !hy) continue;
    const p = [hx < 0 ? box.min[0] : hx > 0 ? box.max[0] : c[0], hy < 0 ? box.min[1] : hy > 0 ? box.max[1] : c[1]];
    out.push({ handle: [hx, hy], s: screenOf(ed, box, p) });
  }
  return out;
}

/** The box's corners on screen, in order around it: (min, min), (max, min), (max, max), (min, max). */
export function boxCorners(ed, box) {
  const { min: [x0, y0], max: [x1, y1] } = box;
  return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map((p) => screenOf(ed, box, p));
}

// The screen directions of the frame's x and y axes (unit vectors; the camera does not turn).
const axesOf = (box) => {
  const a = box.angle ?? 0, c = Math.cos(a), s = Math.sin(a);
  return [[c, s], [-s, c]];
};

/**
 * What of the multi-selection's box is under a screen point: { kind: 'scale', handle, dir } for a
 * handle (dir: the screen angle it drags along), { kind: 'rotate', corner } just
 * outside a corner, { kind: 'move' } inside the box, or null.
 */
export function boxHit(ed, multi, s) {
  if (!multi) return null;
  const box = multi.box, hs = boxHandles(ed, box), [u, v] = axesOf(box);
  for (const h of hs) {
    const d = [s[0] - h.s[0], s[1] - h.s[1]];
    if (Math.abs(d[0] * u[0] + d[1] * u[1]) <= HANDLE_PX + 2 && Math.abs(d[0] * v[0] + d[1] * v[1]) <= HANDLE_PX + 2) {
      // Its direction on screen: the frame's axis (an edge) or diagonal (a corner), whatever the box's proportions.
      const [hx, hy] = h.handle;
      return { kind: 'scale', handle: h.handle, dir: Math.atan2(hx * u[1] + hy * v[1], hx * u[0] + hy * v[0]) };
    }
  }
  if (insideQuad(boxCorners(ed, box), s)) return { kind: 'move' };
  for (const h of hs) {
    if (!h.handle[0] || !h.handle[1]) continue;
    if (Math.hypot(h.s[0] - s[0], h.s[1] - s[1]) <= ROTATE_PX) return { kind: 'rotate', corner: h.handle };
  }
  return null;
}

/** The CSS cursor for a box hit: a scale handle's resize cursor points the way it drags on screen. */
export function boxCursor(hit) {
  if (!hit) return null;
  if (hit.kind === 'move') return 'move';
  if (hit.kind === 'rotate') return 'alias';
  if (hit.dir === undefined) {
    const [hx, hy] = hit.handle;
    return !hx ? 'ns-resize' : !hy ? 'ew-resize' : hx === hy ? 'nwse-resize' : 'nesw-resize';
  }
  // The direction modulo 180°, to the nearest 45°: 0 ew, 45 nwse (y down), 90 ns, 135 nesw.
  const octant = ((Math.round(hit.dir / (Math.PI / 4)) % 4) + 4) % 4;
  return ['ew-resize', 'nwse-resize', 'ns-resize', 'nesw-resize'][octant];
}

// A closed polygon through screen points; upright (axis-aligned) ones on whole pixels + 0.5 so
// their 1 px lines are crisp.
function polygon(ctx, pts, crisp) {
  ctx.beginPath();
  pts.forEach(([x, y], i) => {
    const p = crisp ? [Math.round(x) + 0.5, Math.round(y) + 0.5] : [x, y];
    if (i) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]);
  });
  ctx.closePath();
}

/** The overlay drawer: the selected curves outlined, their box and its handles (turned with it). */
export function drawMultiBox(ctx, ed, dpr) {
  const multi = multiOf(ed);
  if (!multi) return;
  // The selected curves in the accent colour, over their own strokes.
  for (const c of multi.curves) {
    if (c.hidden) continue;
    worldTransform(ctx, ed.camera, dpr, ed.matrixOf(c.id));
    ctx.beginPath(); drawCurve(ctx, c);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1.5; ctx.stroke();
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const crisp = !multi.angle;
  ctx.strokeStyle = BLUE; ctx.lineWidth = 1;
  ctx.setLineDash([4, 3]);
  polygon(ctx, boxCorners(ed, multi.box), crisp); ctx.stroke();
  ctx.setLineDash([]);
  // Each selected curve's own box (in the same frame), faint, so one sees which curves are in it.
  ctx.strokeStyle = 'rgba(37, 99, 235, 0.45)';
  for (const b of multi.frameBoxes) {
    if (!b) continue;
    polygon(ctx, boxCorners(ed, { ...b, angle: multi.angle }), crisp); ctx.stroke();
  }
  // The handles: squares turned with the box.
  const [u, v] = axesOf(multi.box), r = HANDLE_PX;
  ctx.fillStyle = '#ffffff'; ctx.strokeStyle = BLUE;
  for (const h of boxHandles(ed, multi.box)) {
    const [x, y] = crisp ? [Math.round(h.s[0]) + 0.5, Math.round(h.s[1]) + 0.5] : h.s;
    const pts = [[-r, -r], [r, -r], [r, r], [-r, r]].map(([a, b]) => [x + a * u[0] + b * v[0], y + a * u[1] + b * v[1]]);
    polygon(ctx, pts, false);
    ctx.fill(); ctx.stroke();
  }
  // The end keys chosen for Join (one of each curve): filled squares in the accent colour.
  for (const { curveId, p } of chosenEndPoints(ed)) {
    const M = ed.matrixOf(curveId);
    const [x, y] = worldToScreen(ed.camera, M ? applyAffine(M, p) : p);
    ctx.beginPath(); ctx.rect(x - 5, y - 5, 10, 10);
    ctx.fillStyle = COLORS.accent; ctx.fill();
    ctx.strokeStyle = '#ffffff'; ctx.lineWidth = 1.5; ctx.stroke();
  }
}
