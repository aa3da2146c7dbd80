// Delete point tool: click a key to remove it (hovering a curve shows its keys); click a curve to
// select it. The curve stays valid: one left with fewer than two keys is removed.
import { deleteKeys } from '../../doc/commands.js';
import { hover } from './select.js';

export function deleteSelectedKeys(ed) {
  const c = ed.selectedCurve();
  if (!c) return false;
  if (!ed.selection.keys.length) return false;
  const { doc, removedCurve } = deleteKeys(ed.doc, c.id, ed.selection.keys);
  if (!ed.apply(doc, ed.selection.keys.length > 1 ? 'Delete keys' : 'Delete key')) return true; // refused: said so
  ed.select(removedCurve ? null : c.id, []);
  if (removedCurve) ed.notify(`"${c.name}" had too few keys left and was removed (Undo brings it back).`);
  return true;
}

export const deleteTool = {
  id: 'delete', initial: 'idle',
  states: {
    idle: {
      // Keys of any curve can be deleted with one click: hovering a curve shows its keys.
      move: (ed, e) => hover(ed, e, { anyKeys: true }),
      down(ed, e) {
        if (e.button !== 0) return;
        const hit = ed.hitTest(e.screen, { anyKeys: true });
        if (hit?.kind === 'key') {
          ed.select(hit.curveId, [hit.index]);
          deleteSelectedKeys(ed);
        } else if (hit) ed.select(hit.curveId, []);
        else ed.select(null);
      },
    },
  },
};
