// The transform gizmo (tool "transform", T). The animator is injected (createTransformTool), so
// the editor does not import it: it supplies poseAt(doc) at the playhead and channelsDoc().
// On the selected node: on the selected node, drag its body to move, a corner
// to scale (Shift: uniform), an edge to scale one axis, the round handle to rotate (Shift: 15°
// steps), Alt-drag the crosshair to move the pivot. Every drag is one transaction; the channels are
// written at the playhead through the animator (Auto-key decides keys or offsets).
// The math, with P the parent's world matrix and L = T(t)·T(p)·R(r)·S(s)·T(-p):
//   move:   t += inv(P)·Δworld (linear part);
//   rotate: r += the angle swept about the pivot's world position (sign flipped under a mirror);
//   scale:  in the frame Q = P·T(t)·T(p)·R(r) the handle sits at s ⊙ (c − p): s = inv(Q)·w / (c − p);
//   pivot:  p' = inv(M)·w and t' = t + (R·S − I)(p' − p), so the picture does not move.
//   idle -> pointing -> dragging -> idle
import { bounds, multiplyAffine, invertAffine, applyAffine, applyLinear } from '../../splines/index.js';
import { screenToWorld, cameraMatrix } from '../camera.js';
import { movedBeyond } from '../snap.js';
import { insideQuad } from '../boxmath.js';

const HANDLE_PX = 8;
const ROTATE_OFFSET_PX = 28;
const deg = (r) => (r * 180) / Math.PI;

const T = (x, y) => [1, 0, 0, 1, x, y];
const R = (d) => { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [c, s, -s, c, 0, 0]; };

/** The local box of a node's curves (a small box about the pivot when it has none). */
function nodeBox(doc, node) {
  let box = null;
  const ids = new Set(node.shape.curves);
  for (const c of doc.curves) {
    if (!ids.has(c.id) || !c.keys.length) continue;
    const b = bounds(c);
    box = box ? { min: [Math.min(box.min[0], b.min[0]), Math.min(box.min[1], b.min[1])], max: [Math.max(box.max[0], b.max[0]), Math.max(box.max[1], b.max[1])] } : b;
  }
  if (!box) { const [x, y] = node.pivot; box = { min: [x - 20, y - 20], max: [x + 20, y + 20] }; }
  return box;
}

/** Screen geometry of the gizmo of the selected node, or null. */
export function gizmoOf(ed) {
  const node = ed.selectedNode();
  const pose = node && ed.pose?.[node.id];
  if (!node || !pose || !pose.visible) return null;
  const box = nodeBox(ed.doc, node);
  const S = multiplyAffine(cameraMatrix(ed.camera), pose.matrix);
  const at = (x, y) => applyAffine(S, [x, y]);
  const { min: [x0, y0], max: [x1, y1] } = box, xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  const handles = [
    { kind: 'scale', c: [x0, y0], axes: [1, 1] }, { kind: 'scale', c: [x1, y0], axes: [1, 1] },
    { kind: 'scale', c: [x1, y1], axes: [1, 1] }, { kind: 'scale', c: [x0, y1], axes: [1, 1] },
    { kind: 'scale', c: [xm, y0], axes: [0, 1] }, { kind: 'scale', c: [x1, ym], axes: [1, 0] },
    { kind: 'scale', c: [xm, y1], axes: [0, 1] }, { kind: 'scale', c: [x0, ym], axes: [1, 0] },
  ].map((h) => ({ ...h, s: at(...h.c) }));
  const corners = [at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)];
  // The rotate handle sits outside the top edge, along the box's own "up" on screen.
  const top = at(xm, y0), mid = at(xm, ym);
  const L = Math.hypot(top[0] - mid[0], top[1] - mid[1]);
  const [ux, uy] = L > 1e-9 ? [(top[0] - mid[0]) / L, (top[1] - mid[1]) / L] : [0, -1];
  const rot = [top[0] + ux * ROTATE_OFFSET_PX, top[1] + uy * ROTATE_OFFSET_PX];
  return { node, pose, box, corners, handles, rotate: { top, s: rot }, pivot: at(...node.pivot) };
}

/**
 * What part of the gizmo is under a screen point: 'pivot' | 'rotate' | { scale handle } | 'move'
 * | null. The pivot usually sits in the middle, where a person grabs a shape to move it, so it is
 * taken only with Alt held (as After Effects keeps the anchor point to a tool of its own).
 */
export function gizmoHit(g, s, { altKey = false } = {}) {
  if (!g) return null;
  const near = (p) => Math.hypot(p[0] - s[0], p[1] - s[1]) <= HANDLE_PX;
  if (altKey && near(g.pivot)) return { kind: 'pivot' };
  if (near(g.rotate.s)) return { kind: 'rotate' };
  for (const h of g.handles) if (near(h.s)) return h;
  if (insideQuad(g.corners, s)) return { kind: 'move' };
  return null;
}

/** The channel values (and pivot) after dragging part `hit` from screen a to screen b. */
export function dragValues(ed, node, pose, parentMatrix, hit, a, b, shiftKey) {
  const wa = screenToWorld(ed.camera, a), wb = screenToWorld(ed.camera, b);
  const P = parentMatrix, invP = invertAffine(P);
  const [tx, ty] = pose.translate, r = pose.rotate, [sx, sy] = pose.scale, [px, py] = node.pivot;
  if (!invP) return null;
  if (hit.kind === 'move') {
    let d = applyLinear(invP, [wb[0] - wa[0], wb[1] - wa[1]]);
    if (shiftKey) d = Math.abs(d[0]) >= Math.abs(d[1]) ? [d[0], 0] : [0, d[1]];
    return { values: { 'translate.x': tx + d[0], 'translate.y': ty + d[1] } };
  }
  if (hit.kind === 'rotate') {
    const c = applyAffine(P, [tx + px, ty + py]);
    const mirror = P[0] * P[3] - P[1] * P[2] < 0 ? -1 : 1;
    let da = deg(Math.atan2(wb[1] - c[1], wb[0] - c[0]) - Math.atan2(wa[1] - c[1], wa[0] - c[0]));
    if (da > 180) da -= 360; else if (da < -180) da += 360;
    let rot = r + mirror * da;
    if (shiftKey) rot = Math.round(rot / 15) * 15;
    return { values: { rotate: rot } };
  }
  if (hit.kind === 'scale') {
    const Q = multiplyAffine(P, multiplyAffine(T(tx + px, ty + py), R(r)));
    const invQ = invertAffine(Q);
    if (!invQ) return null;
    const q = applyAffine(invQ, wb), v = [hit.c[0] - px, hit.c[1] - py];
    let nx = hit.axes[0] && Math.abs(v[0]) > 1e-12 ? q[0] / v[0] : sx;
    let ny = hit.axes[1] && Math.abs(v[1]) > 1e-12 ? q[1] / v[1] : sy;
    if (shiftKey) {
      // Uniform: one factor for both axes, the projection of the pointer on the handle's ray.
      const h = [sx * v[0], sy * v[1]], hh = h[0] * h[0] + h[1] * h[1];
      const f = hh > 0 ? (q[0] * h[0] + q[1] * h[1]) / hh : 1;
      nx = sx * f; ny = sy * f;
    }
    return { values: { 'scale.x': nx, 'scale.y': ny } };
  }
  if (hit.kind === 'pivot') {
    const invM = invertAffine(pose.matrix);
    if (!invM) return null;
    const p2 = applyAffine(invM, wb);
    const RS = multiplyAffine(R(r), [sx, 0, 0, sy, 0, 0]);
    const d = [p2[0] - px, p2[1] - py], rs = applyLinear(RS, d);
    return { pivot: p2, values: { 'translate.x': tx + rs[0] - d[0], 'translate.y': ty + rs[1] - d[1] } };
  }
  return null;
}

/** The gizmo tool for an Editor, writing through `animator`. */
export function createTransformTool(animator) {
  const parentMatrixOf = (pose, node) => (node.parent && pose[node.parent]?.matrix) || [1, 0, 0, 1, 0, 0];
  return {
    id: 'transform', initial: 'idle',
    states: {
      idle: {
        move(ed, e, m) {
          const hit = gizmoHit(gizmoOf(ed), e.screen, e);
          const key = hit ? hit.kind + (hit.c ? hit.c.join() : '') : null;
          if (key !== m.hoverKey) { m.hoverKey = key; m.hover = hit; ed.emit({ overlay: true }); }
        },
        // Arrows move the selected node by 1 (Shift: 10) along the screen's axes.
        key(ed, e) {
          const step = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
          const node = ed.selectedNode(), pose = node && ed.pose?.[node.id];
          if (!step || !pose || e.ctrlKey || e.metaKey || e.altKey) return false;
          const k = e.shiftKey ? 10 : 1;
          const inv = invertAffine(parentMatrixOf(ed.pose, node));
          if (!inv) return false;
          const d = applyLinear(inv, [step[0] * k, step[1] * k]);
          ed.apply(animator.channelsDoc(ed.doc, node.id, { 'translate.x': pose.translate[0] + d[0], 'translate.y': pose.translate[1] + d[1] }), 'Nudge node');
          return undefined;
        },
        down(ed, e, m) {
          if (e.button !== 0) return;
          let hit = gizmoHit(gizmoOf(ed), e.screen, e);
          if (!hit) {
            // Pick the node under the pointer (its curves or its box), else deselect.
            const h = ed.hitTest(e.screen, { keys: false });
            const node = h?.curveId ? ed.nodeOfCurve(h.curveId) : null;
            if (!node) {
              ed.selectNode(null);
              if (h?.curveId) ed.notify('That curve is not in a node: select it and use Make node (Ctrl+G) to animate it.', 'info', { key: 'gizmo' });
              return;
            }
            ed.selectNode(node.id);
            hit = { kind: 'move' };
          }
          m.hit = hit; m.start = e.screen;
          return 'pointing';
        },
      },
      pointing: {
        move(ed, e, m) { if (movedBeyond(e.screen, m.start)) return 'dragging'; },
        up: () => 'idle',
        cancel: () => 'idle',
        key: (ed, e) => (e.key === 'Escape' ? 'idle' : false),
      },
      dragging: {
        enter(ed, e, m) {
          const node = ed.selectedNode();
          const labels = { move: 'Move node', rotate: 'Rotate node', scale: 'Scale node', pivot: 'Move pivot' };
          m.base = ed.begin(labels[m.hit.kind]);
          m.node = node;
          m.pose = animator.poseAt(m.base);
          this.move(ed, e, m); // (this: the dragging state, as the machine calls it)
        },
        move(ed, e, m) {
          const p = m.pose[m.node.id];
          if (!p) return;
          const r = dragValues(ed, m.node, p, parentMatrixOf(m.pose, m.node), m.hit, m.start, e.screen, e.shiftKey);
          if (!r) return;
          let doc = m.base;
          if (r.pivot) {
            const nodes = doc.scene.nodes.map((n) => (n.id === m.node.id ? { ...n, pivot: r.pivot } : n));
            doc = { ...doc, scene: { ...doc.scene, nodes } };
          }
          ed.apply(animator.channelsDoc(doc, m.node.id, r.values));
        },
        up(ed) { ed.commit(); return 'idle'; },
        cancel(ed) { ed.cancel(); return 'idle'; },
        key(ed, e) { if (e.key !== 'Escape') return false; ed.cancel(); return 'idle'; },
        leave(ed) { ed.cancel(); return 'idle'; },
      },
    },
  };
}

const ACCENT = '#2563eb';

/** Overlay drawer: the gizmo of the selected node (only with the transform tool). */
export function drawGizmo(ctx, ed, dpr) {
  if (ed.tool !== 'transform') return;
  const g = gizmoOf(ed);
  if (!g) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath();
  g.corners.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.closePath();
  ctx.moveTo(g.rotate.top[0], g.rotate.top[1]); ctx.lineTo(g.rotate.s[0], g.rotate.s[1]);
  ctx.strokeStyle = ACCENT; ctx.lineWidth = 1; ctx.stroke();
  for (const h of g.handles) {
    ctx.beginPath(); ctx.rect(h.s[0] - 4, h.s[1] - 4, 8, 8);
    ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.lineWidth = 1.5; ctx.stroke();
  }
  ctx.beginPath(); ctx.arc(g.rotate.s[0], g.rotate.s[1], 5, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.stroke();
  const [x, y] = g.pivot;
  ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI);
  ctx.moveTo(x - 9, y); ctx.lineTo(x + 9, y); ctx.moveTo(x, y - 9); ctx.lineTo(x, y + 9);
  ctx.strokeStyle = '#dc2626'; ctx.lineWidth = 1.5; ctx.stroke();
}

