// The node operations of src/doc/pathops.js as editor actions (buttons and shortcuts call them):
//   path.break            Shift+B  break the selected curve at its one selected key
//   path.join             Shift+J  one curve with both end keys selected: close it;
//                                  two curves selected (Shift-click): join their nearest two ends
//   path.deleteKeepShape  Ctrl+Delete  delete the selected keys, refitting the span they leave
// Each is one undo step; a refusal says why and changes nothing.
import { breakAt, joinEnds, deleteKeepingShape } from '../doc/pathops.js';

const ends = (c) => [['start', c.keys[0].p], ['end', c.keys[c.keys.length - 1].p]];

/** What the node operations could do with the current selection: { break, join, deleteKeepShape }. */
export function pathOpsState(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  const multi = ed.selection.curves ?? [];
  const n = c?.keys.length ?? 0;
  const canBreak = !!c && keys.length === 1 && (c.closed || (keys[0] > 0 && keys[0] < n - 1));
  const bothEnds = !!c && !c.closed && n > 1 && keys.length === 2 && keys[0] === 0 && keys[1] === n - 1;
  const twoOpen = multi.length === 2 && ed.selectedCurves().every((x) => !x.closed && x.keys.length > 0);
  return { break: canBreak, join: bothEnds || twoOpen, deleteKeepShape: !!c && keys.length > 0 };
}

function refused(ed, err) {
  ed.notify(`That edit was not made: ${err.message}.`, 'error');
  return false;
}

export function breakSelected(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  if (!c || keys.length !== 1) { ed.notify('Break: select one key of a curve first (the curve breaks there).'); return false; }
  let r;
  try { r = breakAt(ed.doc, c.id, keys[0]); } catch (err) { return refused(ed, err); }
  if (!ed.apply(r.doc, 'Break curve')) return false;
  if (r.ids.length === 2) ed.select(r.ids[1], [0]); // the new curve's first key is the break point
  else ed.select(c.id, [0, c.keys.length]); // opened: the key is now both ends
  if (!r.exact) ed.notify('Broken; the segments beside that key changed a little (it is an end now).');
  return true;
}

export function joinSelected(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  let a, endA, b, endB;
  if (c && keys.length === 2 && keys[0] === 0 && keys[1] === c.keys.length - 1) {
    [a, endA, b, endB] = [c.id, 'end', c.id, 'start'];
  } else if ((ed.selection.curves ?? []).length === 2) {
    const [p, q] = ed.selectedCurves();
    let best = Infinity;
    for (const [ea, pa] of ends(p)) for (const [eb, pb] of ends(q)) {
      const d = Math.hypot(pa[0] - pb[0], pa[1] - pb[1]);
      if (d < best) { best = d; [a, endA, b, endB] = [p.id, ea, q.id, eb]; }
    }
  } else {
    ed.notify('Join: select both end keys of one open curve (to close it), or two open curves (their nearest ends join).');
    return false;
  }
  let r;
  try { r = joinEnds(ed.doc, a, endA, b, endB); } catch (err) { return refused(ed, err); }
  if (!ed.apply(r.doc, a === b ? 'Close curve' : 'Join curves')) return false;
  ed.select(a, []);
  if (r.converted) ed.notify(`The second curve was converted to the first one's type to join them${r.deviation ? ` (its shape moved by up to ${r.deviation.toPrecision(2)})` : ''}.`);
  return true;
}

export function deleteKeepingShapeSelected(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  if (!c || !keys.length) { ed.notify('Delete keeping shape: select keys of a curve first.'); return false; }
  let r;
  try { r = deleteKeepingShape(ed.doc, c.id, keys); } catch (err) { return refused(ed, err); }
  if (!ed.apply(r.doc, keys.length > 1 ? 'Delete keys, keep shape' : 'Delete key, keep shape')) return false;
  ed.select(r.removedCurve ? null : c.id, []);
  if (r.removedCurve) ed.notify(`"${c.name}" had too few keys left and was removed (Undo brings it back).`);
  else if (!r.exact) ed.notify(`Deleted; the shape moved by at most ${r.deviation.toPrecision(2)}.`, 'info', { key: 'keep-shape' });
  return true;
}

export function installPathActions(ed) {
  ed.defineAction('path.break', () => breakSelected(ed));
  ed.defineAction('path.join', () => joinSelected(ed));
  ed.defineAction('path.deleteKeepShape', () => deleteKeepingShapeSelected(ed));
}

/**
 * The inspector's row of node-operation buttons: { row, sync }; sync() enables each button when
 * the selection allows its action (its title says what to select otherwise).
 */
export function nodeOpsRow(ed) {
  const row = document.createElement('div');
  row.className = 'node-ops';
  const specs = [
    ['break', 'path.break', 'Break', 'Break the curve at the selected key (Shift+B). Select one key between the ends, or any key of a closed curve.'],
    ['join', 'path.join', 'Join', 'Join end keys (Shift+J): select both end keys of an open curve to close it, or Shift-click two open curves to join their nearest ends.'],
    ['deleteKeepShape', 'path.deleteKeepShape', 'Delete, keep shape', 'Delete the selected keys and refit the curve around them so its shape changes as little as possible (Ctrl+Delete).'],
  ];
  const buttons = specs.map(([key, action, text, title]) => {
    const b = Object.assign(document.createElement('button'), { type: 'button', className: 'small', textContent: text, title });
    b.dataset.action = action;
    b.addEventListener('click', () => ed.run(action));
    row.append(b);
    return [key, b];
  });
  const sync = () => {
    const state = pathOpsState(ed);
    for (const [key, b] of buttons) b.disabled = !state[key];
  };
  sync();
  return { row, sync };
}
