// Several curves at once: the selection of whole curves (editor.selection.curves), their bounding
// box, and the transforms of the lot (move, scale, rotate, flip, align, distribute), bound to an
// editor: the box's turn, the selection's box, the actions (one undo step each), the end of a box
// drag. The pure geometry is boxmath.js and the box's screen side (handles, hits, cursors, the
// overlay drawer) multibox.js; both are re-exported here, so importers need only this module.
import { removeCurve, duplicateCurve, curveById } from '../doc/commands.js';
import { screenToWorld } from './camera.js';
import {
  translation, scaleAbout, rotateAbout, flipAbout, worldBox, unionBox, boxCentre, alignDeltas, distributeDeltas,
  sweptAngle, transformCurves, inFrame, frameBox, frameToWorld,
} from './boxmath.js';
// The pure part (boxmath.js), re-exported: this module's importers keep their imports.
export * from './boxmath.js';

// --- the editor's side --------------------------------------------------------------------------
// The box of several curves may be turned (after a rotation, as in Figma and Illustrator): its
// frame is world = F·local with F the rotation by `angle` about the origin, and its box is the
// union of the curves' exact bounds in that frame. The turn is editor view state (not in the
// document): it lasts while the same curves stay selected and the rotation that made it is in
// the undo history (undone: the box is upright again), and resets on any other selection.

const turns = new WeakMap(); // editor -> { key: the curves' ids, marks: [{ doc, angle }] oldest first }
const watched = new WeakSet();
const keyOf = (ids) => ids.join('\u0000');

/**
 * The turn of the selected curves' box in radians (0: upright): the angle recorded with the
 * latest document of the undo history, up to the present, that a rotation made.
 */
export function turnOf(ed) {
  const t = turns.get(ed);
  if (!t || t.key !== keyOf(ed.selection.curves ?? [])) return 0;
  const h = ed.history;
  for (let i = t.marks.length - 1; i >= 0; i--) {
    const { doc, angle } = t.marks[i];
    if (h.present === doc || h.past.includes(doc)) return angle;
  }
  return 0;
}

/** The box of the selected curves is turned by `angle` (radians) from the present document on. */
export function setTurn(ed, angle) {
  const ids = ed.selection.curves ?? [];
  if (ids.length < 2) { turns.delete(ed); return; }
  let a = Math.atan2(Math.sin(angle), Math.cos(angle));
  if (Math.abs(a) < 1e-12) a = 0;
  const key = keyOf(ids), t = turns.get(ed);
  const marks = t?.key === key ? t.marks.filter((m) => m.doc !== ed.history.present).slice(-49) : [];
  turns.set(ed, { key, marks: [...marks, { doc: ed.history.present, angle: a }] });
  if (!watched.has(ed)) {
    watched.add(ed);
    ed.on((what) => { if (what.selection && turns.get(ed)?.key !== keyOf(ed.selection.curves ?? [])) turns.delete(ed); });
  }
}

/**
 * The selected curves (2 or more) that still exist, in document order: { curves, ids, boxes (each
 * curve's upright world box), frameBoxes (each in the box's frame), angle, box }. box is the union
 * in the frame, { min, max } and, when turned, its `angle`.
 */
export function multiOf(ed) {
  const ids = ed.selection.curves ?? [];
  if (ids.length < 2) return null;
  const set = new Set(ids);
  const curves = ed.doc.curves.filter((c) => set.has(c.id));
  if (curves.length < 2) return null;
  const boxes = curves.map((c) => worldBox(c, ed.matrixOf(c.id)));
  const angle = turnOf(ed);
  const frameBoxes = angle ? curves.map((c) => frameBox(c, ed.matrixOf(c.id), angle)) : boxes;
  const u = unionBox(frameBoxes);
  const box = u && (angle ? { ...u, angle } : u);
  return box && { curves, ids: curves.map((c) => c.id), boxes, frameBoxes, angle, box };
}

function notMulti(ed, what) {
  ed.notify(`${what}: select two or more curves first (Shift-click them, or Ctrl+A).`, 'info', { key: 'arrange-number' });
  return false;
}

/** Apply W (world) to the selected curves as one undo step. */
function applyToMulti(ed, W, label, perCurve = null) {
  const multi = multiOf(ed);
  if (!multi) return false;
  let doc;
  try { doc = transformCurves(ed.doc, multi.ids, W, (id) => ed.matrixOf(id), perCurve); } catch (err) {
    ed.notify(`That edit was not made: ${err.message}.`, 'error');
    return false;
  }
  return ed.apply(doc, label);
}

/** The actions on a multi-selection; each is one undo step. Returns true when it applied. */
export const multiActions = {
  align(ed, mode) {
    const multi = multiOf(ed);
    if (!multi) return false;
    const d = alignDeltas(multi.boxes, mode);
    return applyToMulti(ed, null, `Align ${mode}`, d.map(translation));
  },
  distribute(ed, axis) {
    const multi = multiOf(ed);
    if (!multi) return false;
    const d = distributeDeltas(multi.boxes, axis);
    return applyToMulti(ed, null, axis === 'x' ? 'Distribute horizontally' : 'Distribute vertically', d.map(translation));
  },
  // A turned box flips along its own axes (the mirror is taken in its frame, which it keeps).
  flip(ed, direction) {
    const multi = multiOf(ed);
    return !!multi && applyToMulti(ed, inFrame(flipAbout(multi.box, direction), multi.angle), direction === 'horizontal' ? 'Flip horizontal' : 'Flip vertical');
  },
  /** Rotate by `degrees` (clockwise on screen) about the box's centre; the box keeps the turn. */
  rotate(ed, degrees) {
    const multi = multiOf(ed);
    if (!multi) return notMulti(ed, 'Rotate');
    const d = Number(degrees);
    if (!Number.isFinite(d) || Math.abs(d) > 360) { ed.notify(`Rotate: give an angle in degrees between -360 and 360, not "${degrees}".`, 'error', { key: 'arrange-number' }); return false; }
    if (d === 0) return true;
    const a = (d * Math.PI) / 180;
    if (!applyToMulti(ed, rotateAbout(frameToWorld(multi.box, boxCentre(multi.box)), a), `Rotate curves ${+d.toFixed(6)}°`)) return false;
    setTurn(ed, multi.angle + a);
    return true;
  },
  /** Scale by `percent` (100: unchanged) about the box's centre, both axes alike. */
  scale(ed, percent) {
    const multi = multiOf(ed);
    if (!multi) return notMulti(ed, 'Scale');
    const p = Number(percent);
    if (!Number.isFinite(p) || p < 1 || p > 10000) { ed.notify(`Scale: give a percentage from 1 to 10000, not "${percent}".`, 'error', { key: 'arrange-number' }); return false; }
    if (p === 100) return true;
    const c = frameToWorld(multi.box, boxCentre(multi.box));
    return applyToMulti(ed, scaleAbout(c, p / 100, p / 100), `Scale curves ${+p.toFixed(6)}%`);
  },
  nudge(ed, dx, dy) { return applyToMulti(ed, translation([dx, dy]), 'Nudge curves'); },
  delete(ed) {
    const multi = multiOf(ed);
    if (!multi) return false;
    let doc = ed.doc;
    for (const id of multi.ids) doc = removeCurve(doc, id);
    if (!ed.apply(doc, `Delete ${multi.ids.length} curves`)) return false;
    ed.select(null);
    return true;
  },
  duplicate(ed) {
    const multi = multiOf(ed);
    if (!multi) return false;
    let doc = ed.doc;
    const ids = [];
    try {
      for (const id of multi.ids) { const r = duplicateCurve(doc, id); doc = r.doc; ids.push(r.id); }
    } catch (err) {
      ed.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return false;
    }
    if (!ed.apply(doc, `Duplicate ${ids.length} curves`)) return false;
    ed.selectCurves(ids);
    return true;
  },
  /** Ctrl+A: every visible curve that is drawn now (a single curve: all its keys). */
  selectAllCurves(ed) {
    const ids = ed.doc.curves.filter((c) => !c.hidden && ed.curveShown(c.id)).map((c) => c.id);
    if (ids.length === 1) { const c = curveById(ed.doc, ids[0]); ed.select(c.id, c.keys.map((_, i) => i)); } else ed.selectCurves(ids);
  },
};

/**
 * The end of a box drag (the Select tool's pointer-up): commit it, and after a rotation that was
 * made keep the box turned by the angle swept (the pointer at `e.screen`, Shift: 15° steps).
 */
export function endBoxDrag(ed, drag, e) {
  const before = ed.history.present;
  ed.commit();
  if (drag?.kind !== 'rotate' || ed.history.present === before || !e?.screen) return;
  const c = frameToWorld(drag.box, boxCentre(drag.box));
  const swept = sweptAngle(c, drag.startWorld, screenToWorld(ed.camera, e.screen), e.shiftKey ? Math.PI / 12 : 0);
  setTurn(ed, (drag.box.angle ?? 0) + swept);
  ed.emit({ overlay: true });
}
