// The Curves panel: every curve of the document in drawing order, with select, rename, hide/show,
// reorder and delete per row, and below it the stroke, fill and width of the selected curve.
// This module wires the parts in curves/ together:
//   list.js    the list, reconciled with the document by curve id (rows made in chunks)
//   row.js     one row's DOM, filling it in, and its signature
//   keys.js    the roving tab stop and the arrow keys
//   actions.js what a row's buttons do
//   rename.js  the name field
//   style.js   the Style section
// Change events with `preview` (drag frames) are ignored.
import { createCurveList } from './curves/list.js';
import { listKeys } from './curves/keys.js';
import { rowActions } from './curves/actions.js';
import { renamer } from './curves/rename.js';
import { styleSection } from './curves/style.js';
import { lifetime } from '../lifetime.js';

export { splitColour } from './curves/colour.js';

export function mountCurvesPanel(root, ed) {
  const life = lifetime();
  const list = createCurveList(root, ed);
  const rename = renamer(ed, list.rows);
  list.onRowGone = rename.forget;
  const style = styleSection(ed, list.refreshRow);
  root.replaceChildren(list.section, style.section);

  // Keyboard: Enter and Space belong to the focused control, not to the canvas tools (the app's
  // window handler would otherwise end a pen curve on Enter or start panning on Space).
  life.listen(root, 'keydown', (e) => {
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('button, input, select')) e.stopPropagation();
  });
  rowActions(list.list, ed, rename.start);
  listKeys(list.list, ed, list.stop, rename.start);

  life.add(ed.on((what) => {
    if (what.preview) return;
    if (what.doc || what.selection) { list.render(); style.sync(); }
  }));
  life.add(() => root.replaceChildren());
  list.render();
  style.sync();
  return { dispose: life.dispose };
}
