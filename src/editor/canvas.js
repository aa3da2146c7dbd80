// Conventions shared by everything that draws on the editor's canvases: the palette, and the
// transform that lets paths be given in world coordinates (markers are placed in CSS pixels).
import { worldToScreen } from './camera.js';

export const COLORS = {
  background: '#ffffff', grid: '#eef0f3', gridMajor: '#dde1e7', axis: '#c7cdd6',
  accent: '#2563eb', accentSoft: 'rgba(37, 99, 235, 0.25)', handle: '#64748b', rate: '#c2410c',
  key: '#ffffff', polygon: '#94a3b8', blue: '#2563eb', violet: '#7c3aed', red: '#dc2626', hover: 'rgba(37, 99, 235, 0.5)',
};

/** Transform the context so that paths are given in world coordinates (or, with a node's world matrix m, in its local ones). */
export function worldTransform(ctx, cam, dpr, m = null) {
  const zy = cam.zoomY ?? cam.zoom;
  ctx.setTransform(dpr * cam.zoom, 0, 0, dpr * zy, -cam.x * cam.zoom * dpr, -cam.y * zy * dpr);
  if (m) ctx.transform(m[0], m[1], m[2], m[3], m[4], m[5]);
}

/** A selection box given by two world corners, drawn in screen pixels: a faint fill, a crisp 1 px frame. */
export function drawSelectionBox(ctx, cam, dpr, [p, q]) {
  const a = worldToScreen(cam, p), b = worldToScreen(cam, q);
  const x = Math.min(a[0], b[0]), y = Math.min(a[1], b[1]), w = Math.abs(b[0] - a[0]), h = Math.abs(b[1] - a[1]);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = 'rgba(37, 99, 235, 0.08)'; ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1;
  ctx.fillRect(x, y, w, h);
  ctx.strokeRect(x + 0.5, y + 0.5, w, h);
}
