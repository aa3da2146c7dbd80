// The motion path of the selected node on the canvas: the path its pivot travels over the whole
// animation, with a dot per frame (their spacing shows the speed) and the current frame marked.
// Drawn on the editor's overlay (fn(ctx, editor, dpr)), in screen pixels.
import { motionPath } from '../../anim/index.js';

const cache = new WeakMap(); // doc -> Map(nodeId -> points)

function pathOf(doc, nodeId) {
  let m = cache.get(doc);
  if (!m) cache.set(doc, m = new Map());
  let pts = m.get(nodeId);
  if (!pts) m.set(nodeId, pts = motionPath(doc, nodeId));
  return pts;
}

export function createTrailDrawer(animator) {
  return function drawTrail(ctx, ed, dpr) {
    const node = ed.selectedNode();
    if (!node || !ed.doc.animation.tracks.some((t) => t.node === node.id)) return;
    const pts = pathOf(ed.doc, node.id);
    if (pts.length < 2) return;
    const cam = ed.camera, zy = cam.zoomY ?? cam.zoom;
    const S = pts.map((p) => [(p[0] - cam.x) * cam.zoom, (p[1] - cam.y) * zy]);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    S.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.strokeStyle = 'rgba(124, 58, 237, 0.55)'; ctx.lineWidth = 1; ctx.stroke();
    ctx.beginPath();
    for (const [x, y] of S) { ctx.moveTo(x + 1.8, y); ctx.arc(x, y, 1.8, 0, 2 * Math.PI); }
    ctx.fillStyle = 'rgba(124, 58, 237, 0.8)'; ctx.fill();
    const i = Math.max(0, Math.min(S.length - 1, animator.frame));
    ctx.beginPath(); ctx.arc(S[i][0], S[i][1], 4, 0, 2 * Math.PI);
    ctx.fillStyle = '#7c3aed'; ctx.fill(); ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.5; ctx.stroke();
  };
}
