// Select tool (V): click keys, handles and curves; Shift-click toggles keys; drag moves keys,
// handles or a whole curve as one transaction; a drag on a segment of the curve already selected
// (as in Inkscape's node tool), or Alt-drag on any segment, bends it (bend.js); drag on empty
// canvas draws a selection box (the tool's overlay).
// Several curves (multi.js): Shift-click a curve adds or removes it; a box drawn with no curve
// selected selects the curves wholly inside it; with 2+ curves selected their bounding box moves
// (inside), scales (a handle; Shift: proportions, Alt: from the centre) and rotates (just outside
// a corner; Shift: 15° steps), each drag one transaction.
//   idle -> pointing -> dragging | draggingHandle | brushing | transforming -> idle
import { keysInBox } from '../hit.js';
import { screenToWorld } from '../camera.js';
import { moveKeys, setHandle, curveById, updateCurve } from '../../doc/commands.js';
import { dragTarget, movedBeyond, HANDLE_STEP } from '../snap.js';
import { segmentCount, HAS_HANDLES, handles } from '../../splines/index.js';
import { multiOf, dragTransform, transformCurves, worldBox, endBoxDrag } from '../multi.js';
import { boxHit, boxCursor } from '../multibox.js';
import { bendingState } from './bend.js';
import { pickEnd } from '../pathactions.js';
import { drawSelectionBox } from '../canvas.js';

/** The document with key `index` of curve `id` flagged `continuity`, handles untouched. */
const setContinuityFlag = (doc, id, index, continuity) => updateCurve(doc, id, (c) => ({
  ...c, keys: c.keys.map((k, i) => (i === index ? { ...k, continuity } : k)),
}));

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];

export function hover(ed, e, options) {
  // Over the box of several selected curves the cursor tells what a drag would do.
  if (ed.tool === 'select') {
    const cursor = boxCursor(boxHit(ed, multiOf(ed), e.screen));
    if (cursor !== (ed.cursor ?? null)) { ed.cursor = cursor; ed.emit({ cursor: true }); }
  }
  const hit = ed.hitTest(e.screen, options);
  const key = JSON.stringify(hit && { ...hit, point: undefined, u: undefined });
  if (key !== ed.hoverKey) { ed.hover = hit; ed.hoverKey = key; ed.emit({ overlay: true }); }
}

function escape(ed, e) {
  if (e.key !== 'Escape') return false;
  ed.cancel();
  return 'idle';
}

export const selectTool = {
  id: 'select', initial: 'idle',
  // The box being drawn (brushing), in world coordinates.
  overlay(ctx, ed, dpr, m, state) { if (state === 'brushing' && m.box) drawSelectionBox(ctx, ed.camera, dpr, m.box); },
  states: {
    idle: {
      move: hover,
      down(ed, e, m) {
        if (e.button !== 0) return;
        // Alt over the inside of a filled shape starts a box select there (Figma), not a move.
        const under = ed.hitTest(e.screen);
        const hit = e.altKey && under?.kind === 'fill' ? null : under;
        m.start = e; m.hit = hit; m.wasSelected = false; m.boxDrag = null; m.curvePick = null;
        // A press on a segment of the one curve selected before it: a drag from there bends it.
        // (An editor with plainDragBends false, the graph view, bends on Alt-drag only.)
        m.onSelected = ed.plainDragBends !== false && hit?.kind === 'segment' && hit.curveId === ed.selection.curveId && !ed.selection.curves?.length;
        m.hadCurve = !!ed.selection.curveId;
        const multi = multiOf(ed);
        // Several curves: their box's handles and rotate zones first, Shift-click toggles a curve,
        // a press inside the box (or on one of them) moves them all.
        if (multi) {
          const bh = boxHit(ed, multi, e.screen);
          const onCurve = hit && (hit.kind === 'segment' || hit.kind === 'fill');
          if (onCurve && e.shiftKey) { m.curvePick = hit.curveId; return 'pointing'; }
          if (bh && (bh.kind !== 'move' || !onCurve || multi.ids.includes(hit.curveId))) {
            m.boxDrag = { ...bh, ids: multi.ids };
            if (onCurve && bh.kind === 'move') m.curvePick = hit.curveId;
            return 'pointing';
          }
        }
        if (!hit) { if (!e.shiftKey) ed.select(null); return 'pointing'; }
        // Shift-click on an end key of another curve, one end key selected: those two ends, for Join.
        if (e.shiftKey && pickEnd(ed, hit, e.screen)) { m.hit = null; m.toggled = true; return 'pointing'; }
        // Shift-click on another curve than the selected one: the two (or more) together.
        if (e.shiftKey && (hit.kind === 'segment' || hit.kind === 'fill')) {
          const ids = ed.selectedCurves().map((c) => c.id);
          if (ids.includes(hit.curveId)) ed.selectCurves(ids.filter((id) => id !== hit.curveId));
          else ed.selectCurves([...ids, hit.curveId]);
          m.hit = null; m.toggled = true;
          return 'pointing';
        }
        if (hit.kind === 'key') {
          const keys = ed.selection.keys;
          m.wasSelected = keys.includes(hit.index);
          // Shift on a selected key takes it out of the selection on release, not on press: a
          // Shift-drag from it moves the selection constrained (Figma, Illustrator).
          if (e.shiftKey && !m.wasSelected) ed.select(hit.curveId, [...keys, hit.index]);
          else if (!m.wasSelected) ed.select(hit.curveId, [hit.index]);
        } else if (hit.kind === 'segment' || hit.kind === 'fill') {
          if (hit.kind === 'segment') ed.mathSegment = segmentIndex(ed, hit);
          if (ed.selection.curveId !== hit.curveId) ed.select(hit.curveId, []);
          else ed.emit({ selection: true });
        }
        return 'pointing';
      },
      key(ed, e) {
        if (e.key === 'Escape' && ed.selection.curves?.length) { ed.select(null); return; }
        if (e.key === 'Escape' && (ed.selection.curveId || ed.selection.keys.length)) {
          ed.select(ed.selection.keys.length ? ed.selection.curveId : null, []);
          return;
        }
        return false;
      },
    },
    pointing: {
      move(ed, e, m) {
        if (!movedBeyond(e.screen, m.start.screen)) return;
        if (m.boxDrag) return 'transforming';
        if (m.toggled || m.curvePick) return; // a Shift-click on a curve adds or removes it; no drag
        const hit = m.hit;
        if (!hit) return 'brushing';
        if (hit.kind === 'handle') return 'draggingHandle';
        // A drag on a segment of the selected curve, or Alt-drag on any segment, bends it: a drag of
        // its own kind (bend.js), ended as any drag. A segment of another curve moves that curve.
        m.bending = hit.kind === 'segment' && !!(m.onSelected || e.altKey || m.start.altKey);
        if (m.bending) return 'dragging';
        // Alt-drag on a Bezier or Hermite key without handles (a clicked corner) pulls them out,
        // smooth and mirrored; on a key with one collapsed handle it pulls out that one, the key a
        // corner (its other handle stays); a key with both keeps them (Alt-drag a handle to break it).
        const c = hit.kind === 'key' ? curveById(ed.doc, hit.curveId) : null;
        if (c && e.altKey && HAS_HANDLES(c.type)) {
          const collapsed = handles(c.type, c.keys[hit.index]).map((h) => h[0] === 0 && h[1] === 0);
          if (collapsed[0] || collapsed[1]) {
            const one = collapsed[0] !== collapsed[1];
            m.hit = { kind: 'handle', curveId: hit.curveId, index: hit.index, side: collapsed[1] ? 'out' : 'in', pull: !one, pullOne: one };
            return 'draggingHandle';
          }
        }
        return 'dragging';
      },
      up(ed, e, m) {
        m.toggled = false;
        // A click (no drag) on a curve of several selected: Shift takes it out, else it alone.
        if (m.curvePick) {
          const ids = ed.selection.curves ?? [];
          if (m.start.shiftKey) ed.selectCurves(ids.includes(m.curvePick) ? ids.filter((id) => id !== m.curvePick) : [...ids, m.curvePick]);
          else ed.select(m.curvePick, []);
          return 'idle';
        }
        // A plain click on one key of a multiple selection selects just that key; a Shift-click
        // on a selected key deselects it.
        if (m.hit?.kind === 'key' && m.wasSelected) {
          if (m.start.shiftKey) ed.select(m.hit.curveId, ed.selection.keys.filter((i) => i !== m.hit.index));
          else ed.select(m.hit.curveId, [m.hit.index]);
        }
        return 'idle';
      },
      cancel: (ed, e, m) => { m.toggled = false; return 'idle'; },
      key: (ed, e, m) => { if (e.key !== 'Escape') return false; m.toggled = false; return 'idle'; },
    },
    // The box of several curves dragged: W (world) from the press to the pointer, applied to the
    // curves as they were at the press, each in its node's space.
    transforming: {
      enter(ed, e, m) {
        const multi = multiOf(ed);
        const labels = { move: 'Move curves', scale: 'Scale curves', rotate: 'Rotate curves' };
        m.base = ed.begin(labels[m.boxDrag.kind]);
        m.boxDrag = { ...m.boxDrag, box: multi.box, startWorld: screenToWorld(ed.camera, m.start.screen) };
        selectTool.states.transforming.move(ed, e, m);
      },
      move(ed, e, m) {
        const drag = m.boxDrag;
        let world = screenToWorld(ed.camera, e.screen);
        if (drag.kind === 'move') {
          // The grabbed point snaps (keys, midpoints, curves, the grid; Shift: 45° steps), as a dragged key does.
          world = dragTarget(ed, drag.startWorld, world, e.shiftKey, undefined, { exclude: new Map(drag.ids.map((id) => [id, 'all'])), e });
        }
        const W = dragTransform(drag, world, { shiftKey: drag.kind !== 'move' && e.shiftKey, altKey: e.altKey });
        try { ed.apply(transformCurves(m.base, drag.ids, W, (id) => ed.matrixOf(id))); } catch (err) {
          ed.notify(`That edit was not made: ${err.message}.`, 'error', { key: 'multi-transform' });
        }
      },
      up(ed, e, m) { m.curvePick = null; endBoxDrag(ed, m.boxDrag, e); return 'idle'; }, // commits; a rotation leaves the box turned
      cancel(ed, e, m) { m.curvePick = null; ed.cancel(); return 'idle'; },
      key(ed, e, m) { if (e.key !== 'Escape') return false; m.curvePick = null; ed.cancel(); return 'idle'; },
      leave(ed, e, m) { m.curvePick = null; ed.cancel(); return 'idle'; },
    },
    dragging: {
      enter(ed, e, m) {
        if (m.bending) return bendingState.enter(ed, e, m);
        const hit = m.hit;
        m.curveId = hit.curveId;
        // The press may have selected this curve: its position is read again in the curve's space.
        m.start = { ...m.start, world: ed.localAt(hit.curveId, m.start.screen) };
        const curve = curveById(ed.doc, hit.curveId);
        m.indices = hit.kind === 'key' ? ed.selection.keys.slice() : curve.keys.map((_, i) => i);
        m.anchor = hit.kind === 'key' ? curve.keys[hit.index].p : hit.point ?? m.start.world;
        m.base = ed.begin(hit.kind === 'key' ? (m.indices.length > 1 ? 'Move keys' : 'Move key') : 'Move curve');
        m.snap = { curveId: m.curveId, exclude: new Map([[m.curveId, hit.kind === 'key' ? new Set(m.indices) : 'all']]) }; // snap.js
        selectTool.states.dragging.move(ed, e, m);
      },
      move(ed, e, m) {
        if (m.bending) return bendingState.move(ed, e, m);
        const target = dragTarget(ed, m.anchor, add(m.anchor, sub(e.world, m.start.world)), e.shiftKey, undefined, { ...m.snap, e });
        ed.apply(moveKeys(m.base, m.curveId, m.indices, sub(target, m.anchor)));
      },
      up(ed) { ed.commit(); return 'idle'; },
      cancel(ed) { ed.cancel(); return 'idle'; },
      key: escape,
      leave(ed) { ed.cancel(); return 'idle'; },
    },
    draggingHandle: {
      enter(ed, e, m) {
        m.base = ed.begin(m.hit.pull ? 'Pull handles' : m.hit.pullOne ? 'Pull handle' : 'Move handle');
        if (m.hit.pull) m.base = setContinuityFlag(m.base, m.hit.curveId, m.hit.index, 'C1');
        selectTool.states.draggingHandle.move(ed, e, m);
      },
      move(ed, e, m) {
        const { curveId, index, side, pull, pullOne } = m.hit;
        const key = curveById(m.base, curveId).keys[index];
        const pos = dragTarget(ed, key.p, e.world, e.shiftKey, HANDLE_STEP);
        ed.apply(setHandle(m.base, curveId, index, side, pos, { breakJoint: pullOne || (!pull && !!e.altKey) }));
      },
      up(ed) { ed.commit(); return 'idle'; },
      cancel(ed) { ed.cancel(); return 'idle'; },
      key: escape,
      leave(ed) { ed.cancel(); return 'idle'; },
    },
    // The box is in world coordinates; keys of a node's curves are compared where they are drawn.
    brushing: {
      enter(ed, e, m) { m.box = [screenToWorld(ed.camera, m.start.screen), screenToWorld(ed.camera, e.screen)]; ed.emit({ overlay: true }); },
      move(ed, e, m) { m.box = [screenToWorld(ed.camera, m.start.screen), screenToWorld(ed.camera, e.screen)]; ed.emit({ overlay: true }); },
      up(ed, e, m) {
        const box = [...m.box[0], ...m.box[1]];
        m.box = null;
        // With no curve selected at the press a box around whole curves selects those curves (Shift
        // adds them to the curves already selected); a box that holds no whole curve picks keys.
        if (!m.hadCurve) {
          const [x0, x1] = [Math.min(box[0], box[2]), Math.max(box[0], box[2])], [y0, y1] = [Math.min(box[1], box[3]), Math.max(box[1], box[3])];
          const inside = ed.doc.curves.filter((c) => {
            if (c.hidden || !ed.curveShown(c.id)) return false;
            const b = worldBox(c, ed.matrixOf(c.id));
            return b && b.min[0] >= x0 && b.max[0] <= x1 && b.min[1] >= y0 && b.max[1] <= y1;
          }).map((c) => c.id);
          if (inside.length) {
            const before = e.shiftKey ? ed.selectedCurves().map((c) => c.id) : [];
            ed.selectCurves([...before, ...inside]);
            return 'idle';
          }
        }
        // Keys are selected in one curve at a time: the selected curve if the box holds any of its
        // keys, else the curve with the most keys in the box (the top-most of equals).
        const selected = ed.selectedCurve();
        let best = null;
        if (selected && !selected.hidden) {
          const keys = keysInBox(selected, box, ed.matrixOf(selected.id));
          if (keys.length) best = { c: selected, keys };
        }
        if (!best) for (const c of [...ed.doc.curves].reverse()) {
          if (c.hidden) continue;
          const keys = keysInBox(c, box, ed.matrixOf(c.id));
          if (keys.length > (best?.keys.length ?? 0)) best = { c, keys };
        }
        if (best) ed.select(best.c.id, [...(e.shiftKey && best.c === selected ? ed.selection.keys : []), ...best.keys]);
        else if (!e.shiftKey) ed.select(null);
        return 'idle';
      },
      cancel(ed, e, m) { m.box = null; return 'idle'; },
      key(ed, e, m) { if (e.key !== 'Escape') return false; m.box = null; return 'idle'; },
      leave(ed, e, m) { m.box = null; return 'idle'; },
    },
  },
};

/** The segment index under a segment hit (for the math panel). */
function segmentIndex(ed, hit) {
  const c = curveById(ed.doc, hit.curveId);
  const m = segmentCount(c);
  return Math.min(m - 1, Math.floor(hit.u * m));
}
