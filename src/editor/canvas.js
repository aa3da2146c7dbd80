// Conventions shared by everything that draws on the editor's canvases: the palette, and the
// transform that lets paths be given in world coordinates (markers are placed in CSS pixels).

export const COLORS = {
  background: '#ffffff', grid: '#eef0f3', gridMajor: '#dde1e7', axis: '#c7cdd6',
  accent: '#2563eb', accentSoft: 'rgba(37, 99, 235, 0.25)', handle: '#64748b', rate: '#c2410c',
  key: '#ffffff', polygon: '#94a3b8', blue: '#2563eb', violet: '#7c3aed', red: '#dc2626', hover: 'rgba(37, 99, 235, 0.5)',
};

/** Transform the context so that paths are given in world coordinates. */
export function worldTransform(ctx, cam, dpr) {
  ctx.setTransform(dpr * cam.zoom, 0, 0, dpr * cam.zoom, -cam.x * cam.zoom * dpr, -cam.y * cam.zoom * dpr);
}
