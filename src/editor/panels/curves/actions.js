// What the buttons of a Curves row do: select (Shift / Ctrl adds or removes), rename (also on a
// double-click of the name), hide / show, move up / down, delete. Each edit is one undo entry.
// Clicks are handled once, on the list, for every row.
import { setCurveProps, reorderCurve, removeCurve, curveIndex, curveById } from '../../../doc/commands.js';

/** Up in the list is later in doc.curves (drawn on top). */
function move(ed, id, step) {
  const i = curveIndex(ed.doc, id);
  const to = i + step;
  if (i < 0 || to < 0 || to >= ed.doc.curves.length) return;
  ed.apply(reorderCurve(ed.doc, id, to), 'Reorder curves');
}

export function rowActions(list, ed, startRename) {
  list.addEventListener('click', (e) => {
    const li = e.target.closest('.curve-row');
    const id = li?.dataset.id;
    if (!id || !curveById(ed.doc, id)) return;
    const act = e.target.closest('button')?.dataset.act ?? (e.target.closest('input') ? 'none' : 'select');
    if (act === 'select' && (e.shiftKey || e.ctrlKey || e.metaKey) && ed.selectCurves) {
      // Shift / Ctrl-click a row adds it to the selection or takes it out, as on the canvas.
      const now = ed.selection.curves ?? (ed.selection.curveId ? [ed.selection.curveId] : []);
      ed.selectCurves(now.includes(id) ? now.filter((x) => x !== id) : [...now, id]);
    } else if (act === 'select') ed.select(id, []);
    else if (act === 'rename') startRename(id);
    else if (act === 'visibility') {
      const c = curveById(ed.doc, id);
      ed.apply(setCurveProps(ed.doc, id, { hidden: !c.hidden }), c.hidden ? 'Show curve' : 'Hide curve');
      // A hidden curve cannot be edited on the canvas, so it stops being the selection.
      if (!c.hidden && ed.selection.curveId === id) ed.select(null);
    } else if (act === 'up') move(ed, id, +1);
    else if (act === 'down') move(ed, id, -1);
    else if (act === 'delete') {
      const wasSelected = ed.selection.curveId === id;
      ed.apply(removeCurve(ed.doc, id), 'Delete curve');
      if (wasSelected) ed.select(null);
    }
  });
  list.addEventListener('dblclick', (e) => {
    const name = e.target.closest('.name');
    if (name) startRename(name.closest('.curve-row').dataset.id);
  });
}
