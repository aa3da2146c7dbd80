// The editor's actions by name (shortcuts, buttons and scripts call the same ones).
import { deleteSelectedKeys } from './tools/delete.js';
import { moveKeys, removeCurve, duplicateCurve, curveById } from '../doc/commands.js';
import { invertAffine, applyLinear } from '../splines/index.js';
import { multiActions, multiOf } from './multi.js';
import { installPathActions } from './pathactions.js';
import { actionsSince } from './lifetime.js';

export function installEditActions(ed) {
  const before = new Map(ed.actions);
  for (const id of ['select', 'pen', 'delete', 'hand', 'draw']) ed.defineAction(`tool.${id}`, () => ed.setTool(id));
  ed.defineAction('undo', () => ed.undo());
  ed.defineAction('redo', () => ed.redo());
  ed.defineAction('delete', () => {
    if (multiActions.delete(ed)) return;
    if (deleteSelectedKeys(ed)) return;
    const c = ed.selectedCurve();
    if (c && ed.apply(removeCurve(ed.doc, c.id), 'Delete curve')) ed.select(null);
  });
  ed.defineAction('duplicate', () => {
    if (multiOf(ed)) { multiActions.duplicate(ed); return; }
    const c = ed.selectedCurve();
    if (!c) return;
    let r;
    try { r = duplicateCurve(ed.doc, c.id); } catch (err) {
      ed.notify(`That edit was not made: ${err.reason ?? err.message}.`, 'error');
      return;
    }
    if (ed.apply(r.doc, 'Duplicate curve')) ed.select(r.id, []);
  });
  // Ctrl+A: all keys of the selected curve; with none selected, or all its keys already, every curve.
  ed.defineAction('selectAll', () => {
    const c = ed.selectedCurve();
    if (c && ed.selection.keys.length < c.keys.length) ed.select(c.id, c.keys.map((_, i) => i));
    else multiActions.selectAllCurves(ed);
  });
  ed.defineAction('arrange.align', (mode) => multiActions.align(ed, mode));
  ed.defineAction('arrange.distribute', (axis) => multiActions.distribute(ed, axis));
  ed.defineAction('arrange.flip', (direction) => multiActions.flip(ed, direction));
  ed.defineAction('arrange.rotate', (degrees) => multiActions.rotate(ed, degrees));
  ed.defineAction('arrange.scale', (percent) => multiActions.scale(ed, percent));
  ed.defineAction('nudge', (dx, dy) => {
    if (multiOf(ed)) { multiActions.nudge(ed, dx, dy); return; }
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
  installPathActions(ed); // path.break, path.join, path.deleteKeepShape
  ed.defineAction('select.curve', (id) => { if (curveById(ed.doc, id)) ed.select(id, []); });
  return { dispose: actionsSince(ed, before) };
}
