// Onion skin: ghosts of earlier frames (tinted red) and later frames (tinted green) over the
// scene (an opaque backdrop would hide them underneath), fading with their distance from the playhead, as in Blender's grease pencil and Toon Boom.
// Each ghost is the real frame at its time (frameOf(doc, poseAt(doc, t))) drawn by the renderer's
// Canvas2D back end into a scratch canvas, tinted there (source-atop keeps its shape and shading),
// then laid on the page layer with an alpha. Only nodes are ghosted (free curves never move), and
// with a node selected, only it and its children.
import { poseAt } from '../../anim/index.js';
import { frameOf } from '../../anim/frame.js';
import { createBackend } from '../../anim/render/index.js';

const TINT = { [-1]: '#dc2626', 1: '#16a34a' };

/** Ids of a node and its descendants. */
function subtree(doc, id) {
  const out = new Set([id]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const n of doc.scene.nodes) if (n.parent && out.has(n.parent) && !out.has(n.id)) { out.add(n.id); grew = true; }
  }
  return out;
}

export function createOnionDrawer(animator, editor) {
  let scratch = null, backend = null;
  return function drawOnion(ctx, doc, view, width, height, dpr) {
    const ghosts = animator.onionTimes();
    if (!ghosts.length || !doc.scene.nodes.length) return;
    const w = Math.max(1, Math.round(width * dpr)), h = Math.max(1, Math.round(height * dpr));
    if (!scratch) {
      scratch = document.createElement('canvas');
      backend = createBackend('canvas2d', scratch);
    }
    if (scratch.width !== w || scratch.height !== h) backend.resize(width, height, dpr);
    const sel = editor.selectedNodeId && doc.scene.nodes.some((n) => n.id === editor.selectedNodeId) ? subtree(doc, editor.selectedNodeId) : null;
    const nodeIds = new Set(doc.scene.nodes.map((n) => n.id));
    const sctx = scratch.getContext('2d');
    // The caller draws behind what its layer holds (destination-over): nearest ghosts first, so
    // they lie over the farther ones.
    for (const g of ghosts) {
      const frame = frameOf(doc, poseAt(doc, g.time), view);
      frame.items = frame.items.filter((it) => nodeIds.has(it.id) && (!sel || sel.has(it.id)));
      if (!frame.items.length) continue;
      backend.draw(frame);
      sctx.save();
      sctx.setTransform(1, 0, 0, 1, 0, 0);
      sctx.globalCompositeOperation = 'source-atop';
      sctx.globalAlpha = 0.55;
      sctx.fillStyle = TINT[g.side];
      sctx.fillRect(0, 0, w, h);
      sctx.restore();
      const reach = g.side < 0 ? animator.onion.before : animator.onion.after;
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.globalAlpha = 0.4 * (1 - (g.k - 1) / (reach + 1));
      ctx.drawImage(scratch, 0, 0);
      ctx.restore();
    }
  };
}
