// The node operations of src/doc/pathops.js as editor actions (buttons and shortcuts call them):
//   path.break            Shift+B  break the selected curve at its one selected key
//   path.join             Shift+J  one curve with both end keys selected: close it;
//                                  an end key of each of two curves (click one, Shift-click the
//                                  other: selection.ends): join exactly those ends;
//                                  two curves selected with no end keys: join their nearest ends
//   path.deleteKeepShape  Ctrl+Delete  delete the selected keys, refitting the span they leave
// Each is one undo step; a refusal says why and changes nothing.
import { breakAt, joinEnds, deleteKeepingShape } from '../doc/pathops.js';
import { applyAffine } from '../splines/index.js';
import { worldToScreen } from './camera.js';
import { KEY_RADIUS } from './hit.js';
import { actionsSince } from './lifetime.js';

const ends = (c) => [['start', c.keys[0].p], ['end', c.keys[c.keys.length - 1].p]];

/** Which end of open curve c key i is: 'start' | 'end', or null (a key between, or a closed curve). */
export function endOfKey(c, i) {
  if (!c || c.closed || c.keys.length < 2) return null;
  return i === 0 ? 'start' : i === c.keys.length - 1 ? 'end' : null;
}

/** The two chosen ends of the selection (selection.ends, both still ends of open curves), or null. */
function chosenEnds(ed) {
  const picked = ed.selection.ends;
  if (!picked || picked.length !== 2 || (ed.selection.curves ?? []).length !== 2) return null;
  const out = picked.map(({ curveId, end }) => ({ curve: ed.doc.curves.find((c) => c.id === curveId), end }));
  return out.every(({ curve }) => curve && !curve.closed && curve.keys.length > 1) ? out : null;
}

/**
 * A Shift-click at screen point s on another curve (`hit`: its key, segment or fill) while one end
 * key of an open curve is selected: when s is on an end key of that other curve (within the
 * key's hit radius, as drawn), the two curves are selected with those two ends chosen
 * (selection.ends) for Join. Returns false, changing nothing, in any other case.
 */
export function pickEnd(ed, hit, s) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  if (!c || keys.length !== 1 || !hit?.curveId || hit.curveId === c.id || !endOfKey(c, keys[0])) return false;
  const other = ed.doc.curves.find((x) => x.id === hit.curveId);
  if (!endOfKey(other, 0)) return false;
  let index = hit.kind === 'key' ? hit.index : -1;
  if (index < 0 && s) {
    const M = ed.matrixOf(other.id), n = other.keys.length;
    const d = (i) => { const q = worldToScreen(ed.camera, M ? applyAffine(M, other.keys[i].p) : other.keys[i].p); return Math.hypot(q[0] - s[0], q[1] - s[1]); };
    const best = d(0) <= d(n - 1) ? 0 : n - 1;
    if (d(best) <= KEY_RADIUS) index = best;
  }
  const e1 = endOfKey(c, keys[0]), e2 = endOfKey(other, index);
  if (!e2) return false;
  ed.selectCurves([c.id, other.id]);
  ed.selection = { ...ed.selection, ends: [{ curveId: c.id, end: e1 }, { curveId: other.id, end: e2 }] };
  ed.emit({ selection: true });
  return true;
}

/** The chosen end keys in world space, for the overlay: [{ curveId, end, p }]. */
export function chosenEndPoints(ed) {
  return (chosenEnds(ed) ?? []).map(({ curve, end }) => ({ curveId: curve.id, end, p: (end === 'start' ? curve.keys[0] : curve.keys[curve.keys.length - 1]).p }));
}

/** What the node operations could do with the current selection: { break, join, deleteKeepShape }. */
export function pathOpsState(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  const n = c?.keys.length ?? 0;
  const canBreak = !!c && keys.length === 1 && (c.closed || (keys[0] > 0 && keys[0] < n - 1));
  const twoOpen = (ed.selection.curves ?? []).length === 2 && ed.selectedCurves().every((x) => !x.closed && x.keys.length > 0);
  const plan = joinPlan(ed).plan;
  return { break: canBreak, join: !!plan && (plan[0] === plan[2] || twoOpen), deleteKeepShape: !!c && keys.length > 0 };
}

function refused(ed, err) {
  ed.notify(`That edit was not made: ${err.message}.`, 'error');
  return false;
}

function breakSelected(ed) {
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

const JOIN_HELP = 'select both end keys of one open curve (to close it), or click an end key of one curve and Shift-click an end key of another (those ends join), or Shift-click two open curves (their nearest ends join)';

/** The ends Join would join: [a, endA, b, endB], or a message saying why there are none. */
export function joinPlan(ed) {
  const c = ed.selectedCurve(), keys = ed.selection.keys;
  if (c && keys.length) {
    const n = c.keys.length;
    if (c.closed) return { message: `Join: "${c.name}" is closed, so it has no end keys to join.` };
    if (keys.length === 2 && keys[0] === 0 && keys[1] === n - 1) return { plan: [c.id, 'end', c.id, 'start'] };
    const inner = keys.filter((i) => !endOfKey(c, i));
    if (inner.length) return { message: `Join: ${inner.length > 1 ? 'keys' : 'key'} ${inner.map((i) => i + 1).join(', ')} of "${c.name}" ${inner.length > 1 ? 'are not end keys' : 'is not an end key'}; ${JOIN_HELP}.` };
    if (keys.length === 1) return { message: `Join: one end key of "${c.name}" is selected; Shift-click an end key of another curve to join the two there, or select its other end too to close it.` };
  }
  const picked = chosenEnds(ed);
  if (picked) return { plan: [picked[0].curve.id, picked[0].end, picked[1].curve.id, picked[1].end] };
  if ((ed.selection.curves ?? []).length === 2) {
    const [p, q] = ed.selectedCurves();
    let best = Infinity, plan = null;
    for (const [ea, pa] of ends(p)) for (const [eb, pb] of ends(q)) {
      const d = Math.hypot(pa[0] - pb[0], pa[1] - pb[1]);
      if (d < best) { best = d; plan = [p.id, ea, q.id, eb]; }
    }
    return { plan };
  }
  return { message: `Join: ${JOIN_HELP}.` };
}

function joinSelected(ed) {
  const { plan, message } = joinPlan(ed);
  if (!plan) { ed.notify(message); return false; }
  const [a, endA, b, endB] = plan;
  let r;
  try { r = joinEnds(ed.doc, a, endA, b, endB); } catch (err) { return refused(ed, err); }
  if (!ed.apply(r.doc, a === b ? 'Close curve' : 'Join curves')) return false;
  ed.select(a, []);
  if (r.converted) ed.notify(`The second curve was converted to the first one's type to join them${r.deviation ? ` (its shape moved by up to ${r.deviation.toPrecision(2)})` : ''}.`);
  return true;
}

function deleteKeepingShapeSelected(ed) {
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
  const before = new Map(ed.actions);
  ed.defineAction('path.break', () => breakSelected(ed));
  ed.defineAction('path.join', () => joinSelected(ed));
  ed.defineAction('path.deleteKeepShape', () => deleteKeepingShapeSelected(ed));
  return { dispose: actionsSince(ed, before) };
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
    ['join', 'path.join', 'Join', 'Join end keys (Shift+J): select both end keys of an open curve to close it; click an end key of one curve and Shift-click an end key of another to join those ends; or Shift-click two open curves to join their nearest ends.'],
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
