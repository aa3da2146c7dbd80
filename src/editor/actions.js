// The editor's actions by name (shortcuts, buttons and scripts call the same ones).
import { deleteSelectedKeys } from './tools/delete.js';
import { moveKeys, removeCurve, duplicateCurve, curveById } from '../doc/commands.js';
import { invertAffine, applyLinear } from '../splines/index.js';

export function installEditActions(ed) {
  for (const id of ['select', 'pen', 'delete', 'hand', 'draw']) ed.defineAction(`tool.${id}`, () => ed.setTool(id));
  ed.defineAction('undo', () => ed.undo());
  ed.defineAction('redo', () => ed.redo());
  ed.defineAction('delete', () => {
    if (deleteSelectedKeys(ed)) return;
    const c = ed.selectedCurve();
    if (c && ed.apply(removeCurve(ed.doc, c.id), 'Delete curve')) ed.select(null);
  });
  ed.defineAction('duplicate', () => {
    const c = ed.selectedCurve();
    if (!c) return;
    let r;
    try { r = duplicateCurve(ed.doc, c.id); } catch (err) {
      ed.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return;
    }
    if (ed.apply(r.doc, 'Duplicate curve')) ed.select(r.id, []);
  });
  ed.defineAction('selectAll', () => {
    const c = ed.selectedCurve() ?? ed.doc.curves.find((x) => !x.hidden);
    if (c) ed.select(c.id, c.keys.map((_, i) => i));
  });
  ed.defineAction('nudge', (dx, dy) => {
    const c = ed.selectedCurve();
    if (!c) return;
    const keys = ed.selection.keys.length ? ed.selection.keys : c.keys.map((_, i) => i);
    // Arrows move along the screen's axes: in a turned or scaled node, the step is mapped back
    // into the node's own space.
    const inv = ed.matrixOf(c.id) ? invertAffine(ed.matrixOf(c.id)) : null;
    const d = inv ? applyLinear(inv, [dx, dy]) : [dx, dy];
    ed.apply(moveKeys(ed.doc, c.id, keys, d), 'Nudge');
  });
  ed.defineAction('fit.all', () => ed.fitAll());
  ed.defineAction('fit.selection', () => ed.fitSelection());
  ed.defineAction('zoom.in', () => ed.zoomAt(1.25));
  ed.defineAction('zoom.out', () => ed.zoomAt(0.8));
  ed.defineAction('zoom.reset', () => ed.zoomAt(1 / ed.camera.zoom));
  ed.defineAction('toggle.math', () => ed.setOption('math', !ed.options.math));
  ed.defineAction('toggle.grid', () => ed.setOption('grid', !ed.options.grid));
  ed.defineAction('toggle.polygons', () => ed.setOption('polygons', !ed.options.polygons));
  ed.defineAction('toggle.snap', () => ed.setOption('snap', !ed.options.snap));
  ed.defineAction('select.curve', (id) => { if (curveById(ed.doc, id)) ed.select(id, []); });
}
