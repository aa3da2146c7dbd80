// Add point tool (P). Click on empty canvas appends a key to the selected open curve (or prepends,
// when its first key is the one selected) or starts a new curve of the chosen type; press and drag
// pulls out the tangent (Bezier handles, Hermite rates) as a pen tool does. While a curve is being
// drawn every click continues it, on another curve too; otherwise a click on a curve inserts a key
// there keeping the shape. A press on the first key closes the curve (a drag from it shapes the
// closing tangent); a second click on the key just placed (a double-click), Enter or Esc ends it.
// From the keyboard, A adds a key (see keyboardKey).
// A curve the pen leaves with one key is removed. Adding a key and pulling its tangent is one undo
// entry. Its overlay is the dashed rubber band from the end it continues to the pointer; the curve
// being drawn is what drawingCurveId answers (machine.js).
//   idle -> pulling -> idle
import { appendKey, createCurve, insertKeyAt, setHandle, setKeyPosition, setCurveProps, setContinuityOf, curveById, removeCurve, updateCurve } from '../../doc/commands.js';
import { makeKey, HAS_HANDLES } from '../../splines/index.js';
import { snapToGrid, snapDrag, constrainAngle, movedBeyond, HANDLE_STEP } from '../snap.js';
import { hover } from './select.js';
import { spaceOf } from '../hit.js';
import { COLORS } from '../canvas.js';

/** The document with key `index` of curve `id` flagged `continuity`, handles untouched. */
const setContinuityFlag = (doc, id, index, continuity) => updateCurve(doc, id, (c) => ({
  ...c, keys: c.keys.map((k, i) => (i === index ? { ...k, continuity } : k)),
}));

/**
 * The open curve the pen continues, and at which end: { curve, atStart } or null. It is the
 * curve being drawn (in the pen's memory m), or any open curve whose first or last key is the one
 * selected.
 */
function continuation(ed, m) {
  // While a curve is being drawn every click continues it, whatever else is selected or hit.
  const drawn = m.drawingId ? ed.doc.curves.find((x) => x.id === m.drawingId) : null;
  if (drawn && !drawn.closed) return { curve: drawn, atStart: !!m.drawingAtStart && drawn.keys.length > 1 };
  const c = ed.selectedCurve();
  if (!c || c.closed || c.hidden) return null;
  const keys = ed.selection.keys, last = c.keys.length - 1;
  const atStart = keys.length === 1 && keys[0] === 0 && last > 0;
  if (!(keys.length === 1 && (keys[0] === last || atStart))) return null;
  return { curve: c, atStart };
}

// End the curve being drawn; one the pen started that still has a single key is removed.
function finish(ed, m) {
  const c = m.drawingId ? ed.doc.curves.find((x) => x.id === m.drawingId) : null;
  m.drawingId = null;
  m.drawingAtStart = false;
  if (!c) return false;
  if (c.keys.length < 2) {
    // A curve of one key is taken back: by undoing its creation when that was the last edit, so
    // that no undo step can bring back a curve with a single key.
    const before = ed.history.past[ed.history.past.length - 1];
    if (ed.doc === ed.history.present && before && !before.curves.some((x) => x.id === c.id)) ed.undoDiscarding();
    else ed.apply(removeCurve(ed.doc, c.id), 'Remove unfinished curve');
  }
  // Deselect: the curve is done, and the toolbar's Type now means the type of the next curve.
  ed.select(null);
  return true;
}

// A (with the canvas focused): add a key from the keyboard, as a click without a pull would: the
// next key of the curve being drawn (or continued), one grid step of about 40 screen pixels past
// its end along the screen's x axis, or the first key of a new curve at the centre of the view.
// The arrow keys then move it, Enter ends the curve.
const KEY_STEP_PX = 40;
function keyboardKey(ed, m) {
  const cont = continuation(ed, m);
  let doc, id, index;
  if (cont) {
    const end = cont.curve.keys[cont.atStart ? 0 : cont.curve.keys.length - 1].p;
    const step = (cont.atStart ? -KEY_STEP_PX : KEY_STEP_PX) / ed.camera.zoom;
    id = cont.curve.id;
    ({ doc, index } = appendKey(ed.doc, id, makeKey(cont.curve.type, snapToGrid(ed.options, [end[0] + step, end[1]])), cont.atStart));
  } else {
    const { width, height } = ed.viewport;
    ({ doc, id } = createCurve(ed.doc, { type: ed.options.newType, keys: [{ p: snapToGrid(ed.options, ed.localAt(null, [width / 2, height / 2])) }] }));
    index = 0;
  }
  if (HAS_HANDLES(curveById(doc, id).type)) doc = setContinuityOf(doc, id, [index], 'C0');
  if (ed.apply(doc, 'Add key') === false) return;
  ed.select(id, [index]);
  m.drawingId = id;
  m.drawingAtStart = !!cont?.atStart;
  ed.notify(cont ? `Key ${index + 1} added: arrows move it, A adds the next, Enter ends the curve.` : 'Curve started: arrows move the key, A adds the next, Enter ends the curve.', 'info', { key: 'pen-keyboard' });
  return undefined;
}

// The rubber band: from the end the next click continues to the pointer, while nothing is under it.
function overlay(ctx, ed, dpr, m, state) {
  if (state !== 'idle' || !ed.pointer || ed.hover) return;
  const cont = continuation(ed, m);
  if (!cont) return;
  const k = cont.curve.keys[cont.atStart ? 0 : cont.curve.keys.length - 1];
  const a = spaceOf(ed.camera, ed.matrixOf?.(cont.curve.id) ?? null).toScreen(k.p), b = ed.pointer.screen;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
  ctx.setLineDash([5, 4]); ctx.strokeStyle = COLORS.accent; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
}

export const penTool = {
  id: 'pen', initial: 'idle',
  overlay,
  drawingCurveId: (ed, m) => m.drawingId ?? null,
  // A curve of the old document is not being drawn, nor was one just closed.
  reset(ed, m) { m.drawingId = null; m.drawingAtStart = false; m.justClosed = null; },
  states: {
    idle: {
      move(ed, e, m) {
        if (m.justClosed && movedBeyond(e.screen, m.justClosed.screen, 8)) m.justClosed = null;
        hover(ed, e);
        if (continuation(ed, m)) ed.emit({ overlay: true }); // the dashed preview follows the pointer
      },
      down(ed, e, m) {
        if (e.button !== 0) return;
        const hit = ed.hitTest(e.screen);
        // The second click of a double-click that closed the curve on its first key is part of
        // the close: it does not start a new curve there.
        const closedNow = m.justClosed;
        m.justClosed = null;
        if (closedNow && hit && hit.curveId === closedNow.id && !movedBeyond(e.screen, closedNow.screen, 8)) return;
        const cont = continuation(ed, m);
        const drawing = !!cont && cont.curve.id === m.drawingId;
        if (hit?.kind === 'key' && cont && hit.curveId === cont.curve.id) {
          const last = cont.curve.keys.length - 1;
          const end = cont.atStart ? 0 : last, other = cont.atStart ? last : 0;
          if (cont.curve.keys.length >= 2 && hit.index === other) {
            // Closing: a press on the other end key closes the curve; a drag from it shapes the
            // closing tangent there (one undo entry with the close).
            const base = ed.begin('Close curve');
            const doc = setCurveProps(base, cont.curve.id, { closed: true });
            m.doc = doc; m.id = cont.curve.id; m.index = hit.index; m.p = cont.curve.keys[hit.index].p; m.start = e;
            m.side = cont.atStart ? 'in' : 'out'; m.closing = true;
            ed.apply(doc);
            return 'pulling';
          }
          // A second click on the key just placed (a double-click) ends the curve, as Enter does.
          if (m.drawingId === cont.curve.id && hit.index === end) { finish(ed, m); return; }
          if (m.drawingId !== cont.curve.id) { ed.select(hit.curveId, [hit.index]); return; }
        }
        if (hit?.kind === 'segment' && !drawing) {
          const r = insertKeyAt(ed.doc, hit.curveId, hit.u);
          if (r.refused) { ed.select(hit.curveId, [r.index]); return; }
          if (ed.apply(r.doc, 'Insert key') === false) return;
          ed.select(hit.curveId, [r.index]);
          if (!r.exact) ed.notify('Key inserted by closest fit: a uniform B-spline or Catmull-Rom curve cannot keep its shape exactly.');
          return;
        }
        // Append or start a new curve, inside one transaction with the tangent pull that may follow.
        const base = ed.begin('Add key');
        // A new curve is free, in world coordinates, whatever node's curve was selected.
        // Snapping (snap.js): to keys, midpoints, curves (not the growing curve's own segments), the grid.
        let p = snapDrag(ed, cont ? e.world : ed.localAt(null, e.screen), { curveId: cont?.curve.id ?? null, exclude: cont ? new Map([[cont.curve.id, new Set()]]) : null, e });
        let doc, id, index;
        if (cont) {
          const ref = cont.curve.keys[cont.atStart ? 0 : cont.curve.keys.length - 1].p;
          if (e.shiftKey) p = constrainAngle(ref, e.world);
          id = cont.curve.id;
          ({ doc, index } = appendKey(base, id, makeKey(cont.curve.type, p), cont.atStart));
        } else {
          ({ doc, id } = createCurve(base, { type: ed.options.newType, keys: [{ p }] }));
          index = 0;
        }
        m.doc = doc; m.id = id; m.index = index; m.p = p; m.start = e;
        m.side = cont?.atStart ? 'in' : 'out';
        ed.apply(doc);
        ed.select(id, [index]);
        return 'pulling';
      },
      key(ed, e, m) {
        if ((e.key === 'a' || e.key === 'A' || e.code === 'KeyA') && !e.ctrlKey && !e.metaKey && !e.altKey) return keyboardKey(ed, m);
        if (e.key !== 'Enter' && e.key !== 'Escape') return false;
        if (finish(ed, m)) return;
        if (e.key === 'Escape' && ed.selection.curveId) { ed.select(null); return; }
        return false;
      },
      leave(ed, e, m) { finish(ed, m); },
    },
    pulling: {
      move(ed, e, m) {
        if (!m.pulled && !movedBeyond(e.screen, m.start.screen)) return;
        m.pulled = true;
        const c = curveById(m.doc, m.id);
        const q = e.shiftKey ? constrainAngle(m.p, e.world, HANDLE_STEP) : e.world;
        if (HAS_HANDLES(c.type)) {
          // Dragging sets the direction of travel: the out handle (the in handle when prepending).
          const h = m.side === 'out' ? q : [2 * m.p[0] - q[0], 2 * m.p[1] - q[1]];
          // Closing with a drag makes the key where the curve closes smooth, so the pull shapes
          // the closing segment too (its in handle mirrors the out one), as Illustrator's pen does.
          const doc = m.closing ? setContinuityFlag(m.doc, m.id, m.index, 'C1') : m.doc;
          ed.apply(setHandle(doc, m.id, m.index, 'out', h));
        } else if (!m.closing) {
          ed.apply(setKeyPosition(m.doc, m.id, m.index, snapDrag(ed, q, { curveId: m.id, exclude: new Map([[m.id, new Set([m.index])]]), e })));
        }
      },
      up(ed, e, m) {
        // The transaction's base is the present until the commit: unchanged after it, the commit
        // was refused (a message said why, the selection is back as it was). Nothing of this press
        // exists then, so nothing of it is selected or continued (m.id may be a curve never made).
        const base = ed.history.present;
        // A click without a pull makes a corner, as a pen tool does; a pull makes a smooth key.
        if (!m.closing && !m.pulled && HAS_HANDLES(curveById(m.doc, m.id).type)) ed.apply(setContinuityOf(m.doc, m.id, [m.index], 'C0'));
        ed.commit();
        m.pulled = false;
        if (ed.history.present === base) {
          m.closing = false;
          if (!ed.doc.curves.some((c) => c.id === m.drawingId)) m.drawingId = null;
          return 'idle';
        }
        if (m.closing) {
          m.justClosed = { id: m.id, screen: e.screen };
          // Done, as after Enter: deselect, so the toolbar's Type sets the next curve's type.
          ed.select(null);
          m.drawingId = null; m.drawingAtStart = false; m.closing = false;
          return 'idle';
        }
        ed.select(m.id, [m.index]);
        m.drawingId = m.id;
        m.drawingAtStart = m.side === 'in';
        return 'idle';
      },
      cancel(ed, e, m) { ed.cancel(); m.pulled = false; m.closing = false; return 'idle'; },
      key(ed, e, m) {
        if (e.key !== 'Escape') return false;
        ed.cancel(); m.pulled = false; m.closing = false;
        if (!ed.doc.curves.some((c) => c.id === m.drawingId)) m.drawingId = null;
        return 'idle';
      },
      leave(ed, e, m) {
        const closing = m.closing;
        ed.commit(); m.pulled = false; m.closing = false;
        if (closing) { m.drawingId = null; ed.select(null); } else { m.drawingId = m.id; finish(ed, m); }
        return 'idle';
      },
    },
  },
};
