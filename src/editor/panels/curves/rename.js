// Renaming a curve in its row (editor/rename.js, as the Nodes panel renames a node): Enter or
// leaving the field keeps a valid name as one undo entry, Escape keeps the old one, an empty name
// is refused on the spot.
import { setCurveProps, curveById } from '../../../doc/commands.js';
import { inlineRename } from '../../rename.js';

/** rows: the list's id -> row map. Returns { start(id), forget(id) } (forget: the row went away). */
export function renamer(ed, rows) {
  return inlineRename({
    label: 'Curve name', empty: 'A curve needs a name',
    rowOf: (id) => rows.get(id),
    nameOf: (id) => curveById(ed.doc, id)?.name ?? null,
    commit: (id, name) => ed.apply(setCurveProps(ed.doc, id, { name }), 'Rename curve'),
  });
}
