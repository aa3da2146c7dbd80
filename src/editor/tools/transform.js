// The transform gizmo (tool "transform", T). The animator is injected (createTransformTool), so
// the editor does not import it: it supplies poseAt(doc) at the playhead, channelsPlan() and
// pivotPlan(). On the selected node: drag its body to move, a corner to scale (Shift: uniform),
// an edge to scale one axis, the round handle to rotate (Shift: 15° steps), Alt-drag the
// crosshair to move the pivot. Every drag is one transaction; the channels are written at the
// playhead through the animator (an animated channel is keyed there; Ctrl or ⌘ held offsets its
// whole track instead, and the animator says so).
// The gizmo's geometry, hit testing and drawing are gizmo.js's (a group's box holds its
// children; small nodes and fingers get handles outside the box).
// The math, with P the parent's world matrix and L = T(t)·T(p)·R(r)·S(s)·T(-p):
//   move:   t += inv(P)·Δworld (linear part);
//   rotate: r += the angle swept about the pivot's world position (sign flipped under a mirror);
//   scale:  in the frame Q = P·T(t)·T(p)·R(r) the handle sits at s ⊙ (c − p): s = inv(Q)·w / (c − p),
//           w the handle's world point at the press plus the pointer's travel (a handle drawn
//           off its corner does not jump to the pointer);
//   pivot:  p' = inv(M)·w and t' = t + (R·S − I)(p' − p), at every time (compensate.js).
//   idle -> pointing -> dragging -> idle
import { multiplyAffine, invertAffine, applyAffine, applyLinear } from '../../splines/index.js';
import { screenToWorld } from '../camera.js';
import { movedBeyond } from '../snap.js';
import { gizmoOf, gizmoHit } from './gizmo.js';

export { gizmoOf, gizmoHit, drawGizmo, fingerNow } from './gizmo.js';

const deg = (r) => (r * 180) / Math.PI;
const T = (x, y) => [1, 0, 0, 1, x, y];
const R = (d) => { const a = (d * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a); return [c, s, -s, c, 0, 0]; };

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
          let plan;
          try { plan = animator.channelsPlan(ed.doc, node.id, { 'translate.x': pose.translate[0] + d[0], 'translate.y': pose.translate[1] + d[1] }); } catch (err) {
            if (!(err instanceof RangeError)) throw err;
            ed.notify(`The node was not moved: ${err.message}.`, 'error', { key: 'keying' });
            return undefined;
          }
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
          m.refused = false;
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
          let plan;
          try { plan = animator.channelsPlan(m.base, m.node.id, r.values, { offset: !!(e.ctrlKey || e.metaKey) }); } catch (err) {
            // A refused key (a full track): the drag stays where it was, said once per drag.
            if (!(err instanceof RangeError)) throw err;
            if (!m.refused) ed.notify(`The node was not moved: ${err.message}.`, 'error', { key: 'keying' });
            m.refused = true;
            return;
          }
          m.plan = plan;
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
