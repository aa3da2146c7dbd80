// Reference tool: move and scale the reference image on the canvas (chosen with "Move / scale"
// in the Reference image panel; no key). Drag inside the picture to move it, drag one of its
// corners to scale it about the opposite corner keeping its aspect (Shift: free aspect). Each
// drag is one transaction: Esc during it restores the start, release commits one undo entry.
// A locked or hidden image does not move (a message says why). Esc when idle goes back to Select.
//   idle -> moving | scaling -> idle
import { updateReference } from '../../doc/reference.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { COLORS } from '../canvas.js';

const GRAB = 8; // screen pixels around a corner
const CORNERS = [[0, 0], [1, 0], [1, 1], [0, 1]];

/** The corner (index into CORNERS) under a screen point, or -1. */
function cornerAt(ed, r, screen) {
  for (let i = 0; i < 4; i++) {
    const [fx, fy] = CORNERS[i];
    const [sx, sy] = worldToScreen(ed.camera, [r.x + fx * r.width, r.y + fy * r.height]);
    if (Math.abs(sx - screen[0]) <= GRAB && Math.abs(sy - screen[1]) <= GRAB) return i;
  }
  return -1;
}

const inside = (r, [x, y]) => x >= r.x && x <= r.x + r.width && y >= r.y && y <= r.y + r.height;

export const referenceTool = {
  id: 'reference', initial: 'idle',
  states: {
    idle: {
      down(ed, e, m) {
        if (e.button !== 0) return;
        const r = ed.doc.reference;
        if (!r) { ed.notify('There is no reference image: choose one in the Reference image panel.', 'info', { key: 'reference' }); return; }
        const corner = cornerAt(ed, r, e.screen), w = screenToWorld(ed.camera, e.screen);
        if (corner < 0 && !inside(r, w)) return;
        if (r.hidden) { ed.notify('The reference image is hidden: show it to move it.', 'info', { key: 'reference' }); return; }
        if (r.locked) { ed.notify('The reference image is locked: unlock it in the Reference image panel to move or scale it.', 'info', { key: 'reference' }); return; }
        m.start = w; m.ref = r; m.corner = corner;
        m.base = ed.begin(corner < 0 ? 'Move reference image' : 'Scale reference image');
        return corner < 0 ? 'moving' : 'scaling';
      },
      key(ed, e) {
        if (e.key !== 'Escape') return false;
        ed.setTool('select');
      },
    },
    moving: {
      move(ed, e, m) {
        const w = screenToWorld(ed.camera, e.screen);
        ed.apply(updateReference(m.base, { x: m.ref.x + w[0] - m.start[0], y: m.ref.y + w[1] - m.start[1] }));
      },
      up(ed) { ed.commit(); return 'idle'; },
      cancel(ed) { ed.cancel(); return 'idle'; },
      key(ed, e) { if (e.key !== 'Escape') return false; ed.cancel(); return 'idle'; },
      leave(ed) { ed.commit(); return 'idle'; },
    },
    scaling: {
      move(ed, e, m) {
        const r = m.ref, [fx, fy] = CORNERS[m.corner];
        // The opposite corner stays; the dragged one follows the pointer, never past the other.
        const ox = r.x + (1 - fx) * r.width, oy = r.y + (1 - fy) * r.height;
        const w = screenToWorld(ed.camera, e.screen);
        const dx = fx ? 1 : -1, dy = fy ? 1 : -1;
        let sx = Math.max(0.02, ((w[0] - ox) * dx) / r.width), sy = Math.max(0.02, ((w[1] - oy) * dy) / r.height);
        if (!e.shiftKey) sx = sy = Math.max(sx, sy);
        const width = r.width * sx, height = r.height * sy;
        ed.apply(updateReference(m.base, { x: fx ? ox : ox - width, y: fy ? oy : oy - height, width, height }));
      },
      up(ed) { ed.commit(); return 'idle'; },
      cancel(ed) { ed.cancel(); return 'idle'; },
      key(ed, e) { if (e.key !== 'Escape') return false; ed.cancel(); return 'idle'; },
      leave(ed) { ed.commit(); return 'idle'; },
    },
  },
};

/** Overlay drawer: the image's frame and corner handles while the Reference tool is active. */
export function drawReferenceFrame(ctx, ed, dpr) {
  const r = ed.doc.reference;
  if (ed.tool !== 'reference' || !r || r.hidden) return;
  const pts = CORNERS.map(([fx, fy]) => worldToScreen(ed.camera, [r.x + fx * r.width, r.y + fy * r.height]));
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath();
  pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
  ctx.closePath();
  ctx.setLineDash(r.locked ? [2, 3] : [6, 4]); ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1.5; ctx.stroke(); ctx.setLineDash([]);
  if (r.locked) return;
  for (const [x, y] of pts) {
    ctx.fillStyle = '#ffffff'; ctx.fillRect(x - 5, y - 5, 10, 10);
    ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1.5; ctx.strokeRect(x - 5, y - 5, 10, 10);
  }
}
