// What the buttons of a Curves row do: select (Shift / Ctrl adds or removes), rename (also on a
// double-click of the name), hide / show, move up / down, delete; and of a node row: select the
// node, move it up / down. Each edit is one undo entry. Clicks are handled once, on the list, for
// every row. Up and down follow the drawing order (items.js): a free curve or a node passes the
// item above or below it, a curve inside a node moves within the node.
import { setCurveProps, removeCurve, curveById } from '../../../doc/commands.js';
import { moveInDrawing } from './items.js';

function move(ed, key, step) {
  const doc = moveInDrawing(ed.doc, key, step);
  if (doc !== ed.doc) ed.apply(doc, 'Reorder curves');
}

export function rowActions(list, ed, startRename) {
  list.addEventListener('click', (e) => {
    const nodeRow = e.target.closest('.curve-node');
    if (nodeRow) {
      const id = nodeRow.dataset.nodeRow, act = e.target.closest('button')?.dataset.act ?? 'node';
      if (!ed.doc.scene.nodes.some((n) => n.id === id)) return;
      if (act === 'node') { ed.select(null); ed.selectNode(id); } else if (act === 'up') move(ed, id, +1); else if (act === 'down') move(ed, id, -1);
      return;
    }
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
