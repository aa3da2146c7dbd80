// The transform gizmo (tool "transform", T). The animator is injected (createTransformTool), so
// the editor does not import it: it supplies poseAt(doc) at the playhead, channelsPlan() and
// pivotPlan(). On the selected node: drag its body to move, a corner to scale (Shift: uniform),
// an edge to scale one axis, the round handle to rotate (Shift: 15° steps), Alt-drag the
// crosshair to move the pivot. Every drag is one transaction; the channels are written at the
// playhead through the animator (an animated channel is keyed there; Ctrl or ⌘ held offsets its
// whole track instead, and the animator says so).
// A node's box holds its own curves and its descendants' (a group is framed as in Figma). On a
// small node, and always for a finger, the handles move outside the box and a press inside the
// box moves the node (Figma and Procreate keep handles off small selections): a finger's target
// is 44 px (Apple's minimum), a handle under the finger never hides the node.
// The math, with P the parent's world matrix and L = T(t)·T(p)·R(r)·S(s)·T(-p):
//   move:   t += inv(P)·Δworld (linear part);
//   rotate: r += the angle swept about the pivot's world position (sign flipped under a mirror);
//   scale:  in the frame Q = P·T(t)·T(p)·R(r) the handle sits at s ⊙ (c − p): s = inv(Q)·w / (c − p),
//           w the handle's world point at the press plus the pointer's travel (a handle drawn
//           off its corner does not jump to the pointer);
//   pivot:  p' = inv(M)·w and t' = t + (R·S − I)(p' − p), at every time (compensate.js).
//   idle -> pointing -> dragging -> idle
import { bounds, multiplyAffine, invertAffine, applyAffine, applyLinear } from '../../splines/index.js';
import { screenToWorld, cameraMatrix } from '../camera.js';
import { movedBeyond } from '../snap.js';
import { insideQuad } from '../boxmath.js';

const HANDLE_PX = 8; // a mouse's hit radius of a handle
const TOUCH_PX = 22; // a finger's: a 44 px target
const deg = (r) => (r * 180) / Math.PI;

const T = (x, y) => [1, 0, 0, 1, x, y];
const R = (d) => { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [c, s, -s, c, 0, 0]; };
const grow = (box, [x, y]) => (box ? { min: [Math.min(box.min[0], x), Math.min(box.min[1], y)], max: [Math.max(box.max[0], x), Math.max(box.max[1], y)] } : { min: [x, y], max: [x, y] });

/**
 * The local box of a node's curves and its descendants' (mapped into its space by the pose), a
 * small box about the pivot when there are none.
 */
function nodeBox(doc, node, pose) {
  const spaces = new Map([[node.id, null]]); // node id -> matrix into `node`'s space (null: itself)
  const inv = pose?.[node.id] ? invertAffine(pose[node.id].matrix) : null;
  if (inv) {
    // Descendants, parents before children (a pass per level; cycles are roots in the pose).
    let grew = true;
    while (grew) {
      grew = false;
      for (const n of doc.scene.nodes) {
        if (spaces.has(n.id) || !n.parent || !spaces.has(n.parent) || !pose[n.id]) continue;
        spaces.set(n.id, multiplyAffine(inv, pose[n.id].matrix));
        grew = true;
      }
    }
  }
  const owner = new Map();
  for (const n of doc.scene.nodes) if (spaces.has(n.id)) for (const id of n.shape.curves) owner.set(id, spaces.get(n.id));
  let box = null;
  for (const c of doc.curves) {
    if (!owner.has(c.id) || !c.keys.length || c.hidden) continue;
    const b = bounds(c), m = owner.get(c.id);
    if (!m) { box = grow(grow(box, b.min), b.max); continue; }
    for (const p of [[b.min[0], b.min[1]], [b.max[0], b.min[1]], [b.max[0], b.max[1]], [b.min[0], b.max[1]]]) box = grow(box, applyAffine(m, p));
  }
  if (!box) { const [x, y] = node.pivot; box = { min: [x - 20, y - 20], max: [x + 20, y + 20] }; }
  return box;
}

/** Whether the pointer the person uses now is a finger (the last pointer event's, else the device's). */
export const fingerNow = (ed) => (ed.pointer?.pointerType ? ed.pointer.pointerType === 'touch' : !!ed.coarsePointer);

const unit = ([x, y]) => { const l = Math.hypot(x, y); return l > 1e-9 ? [x / l, y / l] : [0, 0]; };

/**
 * Screen geometry of the gizmo of the selected node, or null. touch: sized for a finger. On a
 * finger or a small box the handles sit outside the box (`outside`: then a press inside moves).
 */
export function gizmoOf(ed, { touch = fingerNow(ed) } = {}) {
  const node = ed.selectedNode();
  const pose = node && ed.pose?.[node.id];
  if (!node || !pose || !pose.visible) return null;
  const box = nodeBox(ed.doc, node, ed.pose);
  const S = multiplyAffine(cameraMatrix(ed.camera), pose.matrix);
  const at = (x, y) => applyAffine(S, [x, y]);
  const { min: [x0, y0], max: [x1, y1] } = box, xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  const corners = [at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)];
  const radius = touch ? TOUCH_PX : HANDLE_PX;
  // The box's own axes on screen (right, down) and its sides' lengths there.
  const wide = Math.hypot(corners[1][0] - corners[0][0], corners[1][1] - corners[0][1]);
  const tall = Math.hypot(corners[3][0] - corners[0][0], corners[3][1] - corners[0][1]);
  const ex = unit([corners[1][0] - corners[0][0], corners[1][1] - corners[0][1]]);
  const ey = unit([corners[3][0] - corners[0][0], corners[3][1] - corners[0][1]]);
  const outside = touch || Math.min(wide, tall) < 4 * radius;
  const push = (p, dx, dy) => {
    if (!outside) return p;
    const d = unit([dx * ex[0] + dy * ey[0], dx * ex[1] + dy * ey[1]]);
    return [p[0] + d[0] * radius, p[1] + d[1] * radius];
  };
  const specs = [
    { kind: 'scale', c: [x0, y0], axes: [1, 1], out: [-1, -1] }, { kind: 'scale', c: [x1, y0], axes: [1, 1], out: [1, -1] },
    { kind: 'scale', c: [x1, y1], axes: [1, 1], out: [1, 1] }, { kind: 'scale', c: [x0, y1], axes: [1, 1], out: [-1, 1] },
    { kind: 'scale', c: [xm, y0], axes: [0, 1], out: [0, -1] }, { kind: 'scale', c: [x1, ym], axes: [1, 0], out: [1, 0] },
    { kind: 'scale', c: [xm, y1], axes: [0, 1], out: [0, 1] }, { kind: 'scale', c: [x0, ym], axes: [1, 0], out: [-1, 0] },
  ];
  // Edge handles crowd the corner ones on a short side: they are left out there.
  const handles = specs
    .filter((h) => !outside || (h.axes[0] && h.axes[1]) || (h.axes[1] ? wide : tall) >= 4 * radius)
    .map(({ out, ...h }) => ({ ...h, s: push(at(...h.c), out[0], out[1]) }));
  // The rotate handle sits outside the top edge, along the box's own "up" on screen, clear of
  // the top edge's handle.
  const top = at(xm, y0), mid = at(xm, ym);
  const L = Math.hypot(top[0] - mid[0], top[1] - mid[1]);
  const [ux, uy] = L > 1e-9 ? [(top[0] - mid[0]) / L, (top[1] - mid[1]) / L] : [0, -1];
  const offset = 3 * radius + 4;
  const rot = [top[0] + ux * offset, top[1] + uy * offset];
  return { node, pose, box, corners, handles, rotate: { top, s: rot }, pivot: at(...node.pivot), radius, outside, touch };
}

/**
 * What part of the gizmo is under a screen point: 'pivot' | 'rotate' | { scale handle } | 'move'
 * | null. The pivot usually sits in the middle, where a person grabs a shape to move it, so it is
 * taken only with Alt held (as After Effects keeps the anchor point to a tool of its own). When
 * the handles sit outside the box (a finger, a small node), a press inside the box moves.
 */
export function gizmoHit(g, s, { altKey = false } = {}) {
  if (!g) return null;
  const near = (p) => Math.hypot(p[0] - s[0], p[1] - s[1]) <= g.radius;
  if (altKey && near(g.pivot)) return { kind: 'pivot' };
  const inside = insideQuad(g.corners, s);
  if (inside && g.outside) return { kind: 'move' };
  if (near(g.rotate.s)) return { kind: 'rotate' };
  // The nearest handle within reach.
  let best = null, bestD = Infinity;
  for (const h of g.handles) {
    const d = Math.hypot(h.s[0] - s[0], h.s[1] - s[1]);
    if (d <= g.radius && d < bestD) { best = h; bestD = d; }
  }
  if (best) return best;
  if (inside) return { kind: 'move' };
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
    // Where the handle's corner was at the press, moved as far as the pointer has.
    const c0 = applyAffine(pose.matrix, hit.c), w = [c0[0] + wb[0] - wa[0], c0[1] + wb[1] - wa[1]];
    const q = applyAffine(invQ, w), v = [hit.c[0] - px, hit.c[1] - py];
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
          const plan = animator.channelsPlan(ed.doc, node.id, { 'translate.x': pose.translate[0] + d[0], 'translate.y': pose.translate[1] + d[1] });
          if (ed.apply(plan.doc, 'Nudge node')) animator.sayWrite?.(plan);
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
          if (r.pivot) {
            // The pivot moves, the picture stays at every time (AE's Pan Behind offsets every key).
            m.plan = null;
            m.pivot = animator.pivotPlan(m.base, m.node.id, r.pivot);
            ed.apply(m.pivot.doc);
            return;
          }
          // Ctrl or ⌘ held: offset the animated tracks whole instead of keying them here.
          m.plan = animator.channelsPlan(m.base, m.node.id, r.values, { offset: !!(e.ctrlKey || e.metaKey) });
          ed.apply(m.plan.doc);
        },
        up(ed, e, m) {
          const before = ed.history.present;
          ed.commit();
          if (ed.history.present !== before) {
            if (m.plan) animator.sayWrite?.(m.plan);
            if (m.pivot) animator.sayPivot?.(m.pivot);
          }
          m.plan = m.pivot = null;
          return 'idle';
        },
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
  const half = g.touch ? 6 : 4; // a finger's handles are drawn larger, as they are hit
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath();
  g.corners.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.closePath();
  ctx.moveTo(g.rotate.top[0], g.rotate.top[1]); ctx.lineTo(g.rotate.s[0], g.rotate.s[1]);
  ctx.strokeStyle = ACCENT; ctx.lineWidth = 1; ctx.stroke();
  for (const h of g.handles) {
    ctx.beginPath(); ctx.rect(h.s[0] - half, h.s[1] - half, 2 * half, 2 * half);
    ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.lineWidth = 1.5; ctx.stroke();
  }
  ctx.beginPath(); ctx.arc(g.rotate.s[0], g.rotate.s[1], half + 1, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff'; ctx.fill(); ctx.strokeStyle = ACCENT; ctx.stroke();
  const [x, y] = g.pivot;
  ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI);
  ctx.moveTo(x - 9, y); ctx.lineTo(x + 9, y); ctx.moveTo(x, y - 9); ctx.lineTo(x, y + 9);
  ctx.strokeStyle = '#dc2626'; ctx.lineWidth = 1.5; ctx.stroke();
}
