// The animator's actions by name (shortcuts, buttons and scripts call the same ones): make node,
// add curves to a node, parent, pivot, keys, playback, the transform tool.
// Curves and nodes that change space keep their picture at the playhead, as Figma's grouping and
// Blender's "keep transform" do: a curve taken from another node is mapped by that node's world
// matrix (it no longer follows that node's animation: said), a reparented node is recomputed by
// compensate.js.
import { makeNode, nodeById, removeNode, addCurvesToNode, mapCurves } from '../../doc/nodes.js';
import { invertAffine, multiplyAffine } from '../../splines/index.js';
import { reparent, movePivot, describeNotes } from './compensate.js';
import { constantSpeed } from './constantspeed.js';
import { actionsSince } from '../lifetime.js';

const IDENTITY = [1, 0, 0, 1, 0, 0];
const plural = (n, one, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;

export function installAnimActions(editor, animator) {
  const before = new Map(editor.actions);
  const worldOf = (nodeId) => editor.pose?.[nodeId]?.matrix ?? IDENTITY;
  const at = () => `${Number(animator.time.toFixed(2))} s`;
  // "2 curves left “Ball”": the nodes that curves of `ids` leave for `target` (null: a new node).
  const leaving = (ids, target = null) => {
    const from = new Map();
    for (const id of ids) {
      const n = editor.nodeOfCurve(id);
      if (n && n.id !== target) from.set(n.name, (from.get(n.name) ?? 0) + 1);
    }
    return [...from].map(([name, k]) => `${plural(k, 'curve')} left “${name}”`).join(', ');
  };

  editor.defineAction('tool.transform', () => editor.setTool('transform'));
  // Make node (Ctrl+G): every selected curve into one new node, its pivot at their centre.
  editor.defineAction('node.make', (ids) => {
    const list = ids ?? editor.selectedCurves().map((c) => c.id);
    if (!list.length) { editor.notify('Select curves first: Make node (Ctrl+G) puts the selected curves into one node you can animate.'); return; }
    const left = leaving(list);
    const maps = (id) => { const n = editor.nodeOfCurve(id); return n ? worldOf(n.id) : null; };
    let r;
    try { r = makeNode(mapCurves(editor.doc, list, maps), list); } catch (err) { editor.notify(`No node was made: ${err.message}`, 'error'); return; }
    if (!editor.apply(r.doc, list.length > 1 ? `Make node of ${list.length} curves` : 'Make node')) return;
    editor.select(null);
    editor.selectNode(r.id);
    editor.setTool('transform');
    const made = `Node made of ${plural(list.length, 'curve')}`;
    const moved = left ? ` (${left}, keeping their place at ${at()}; they no longer follow its animation)` : '';
    editor.notify(`${made}${moved}: drag to move it, a corner scales, the round handle rotates, Alt-drag the red cross moves the pivot. V edits its curves.`, 'info', { key: 'node' });
  });
  // Put the selected curves into the selected node, where they are on screen now: each is mapped
  // from its space (its node's world matrix at the playhead, or the page) into the node's.
  editor.defineAction('node.addCurve', () => {
    const node = editor.selectedNode();
    const curves = node ? editor.selectedCurves().filter((c) => editor.nodeOfCurve(c.id)?.id !== node.id) : [];
    if (!node || !curves.length) { editor.notify('Select a node, then the curves to add to it (Shift-click them, or drag a box with the Select tool).'); return; }
    const inv = invertAffine(worldOf(node.id));
    if (!inv) { editor.notify('That node is scaled to nothing at this time: curves cannot be placed in it.', 'error'); return; }
    const ids = curves.map((c) => c.id), left = leaving(ids, node.id);
    const maps = (id) => { const n = editor.nodeOfCurve(id); return n ? multiplyAffine(inv, worldOf(n.id)) : inv; };
    let doc;
    try { doc = addCurvesToNode(editor.doc, node.id, ids, maps); } catch (err) { editor.notify(`Nothing was added: ${err.message}.`, 'error'); return; }
    const label = ids.length > 1 ? `Add ${ids.length} curves to “${node.name}”` : `Add “${curves[0].name}” to “${node.name}”`;
    if (!editor.apply(doc, label)) return;
    editor.selectNode(node.id);
    editor.notify(`${label}, where ${ids.length > 1 ? 'they are' : 'it is'} on screen${left ? ` (${left} and no longer follow its animation)` : ''}.`, 'info', { key: 'node' });
  });
  // Parent (the Parent select, a row dropped in the Nodes list): keep = the node keeps its place
  // on screen at the playhead, its transform and keys recomputed (compensate.js).
  editor.defineAction('node.parent', (id, parentId, { keep = true } = {}) => {
    const n = nodeById(editor.doc, id), p = parentId ? nodeById(editor.doc, parentId) : null;
    if (!n || (n.parent ?? null) === (parentId ?? null)) return;
    let r;
    try { r = reparent(editor.doc, id, parentId ?? null, { time: animator.time, keep }); } catch (err) {
      editor.notify(`Not parented: ${err.message}.`, 'error', { key: 'parent' });
      return;
    }
    const label = p ? `Put “${n.name}” inside “${p.name}”` : `Move “${n.name}” to the top level`;
    if (!editor.apply(r.doc, label)) return;
    const said = describeNotes(r.notes);
    const where = p ? `inside “${p.name}”` : 'at the top level';
    const text = r.kept
      ? `“${n.name}” is ${where} and stays where it was at ${at()}${said ? `. ${said}` : ''} (Alt while dropping a row, or Keep place off, parents without this.)`
      : `“${n.name}” is ${where} with its own values kept, so it moves with ${p ? 'its new parent' : 'the page'}${said ? `. ${said}` : '.'}`;
    editor.notify(text, r.notes.length ? 'warn' : 'info', { key: 'parent' });
  });
  // Move a node's pivot (its own coordinates) keeping its motion at every time (compensate.js).
  editor.defineAction('node.pivot', (id, pivot) => {
    const n = nodeById(editor.doc, id);
    if (!n) return;
    let r;
    try { r = movePivot(editor.doc, id, pivot, { time: animator.time }); } catch (err) {
      editor.notify(`The pivot was not moved: ${err.message}.`, 'error', { key: 'pivot' });
      return;
    }
    if (editor.apply(r.doc, 'Move pivot')) animator.sayPivot(r);
  });
  // Delete with the Transform tool, or with a node selected and no curve: the node goes (with its
  // curves and tracks; its children move up to its parent), as deleting a layer does.
  const deleteCurveOrKeys = editor.actions.get('delete');
  editor.defineAction('delete', () => {
    const node = editor.selectedNode();
    if (node && (editor.tool === 'transform' || !editor.selection.curveId)) {
      editor.apply(removeNode(editor.doc, node.id), `Delete node "${node.name}"`);
      editor.selectNode(null);
      editor.select(null);
      return;
    }
    deleteCurveOrKeys?.();
  });
  // Constant speed (issue 16): the selected node's position animation or path track re-timed so
  // it travels its motion path at one speed (constantspeed.js); one undo step.
  editor.defineAction('node.constantSpeed', () => {
    const node = editor.selectedNode();
    if (!node) { editor.notify('Select a node whose position is animated first: Constant speed re-times its motion.'); return; }
    let r;
    try { r = constantSpeed(editor.doc, node.id); } catch (err) {
      editor.notify(`Constant speed was not applied: ${err.message}.`, 'error', { key: 'constant-speed' });
      return;
    }
    if (!editor.apply(r.doc, 'Constant speed')) return;
    editor.selectNode(node.id);
    const speed = r.length / (r.span[1] - r.span[0]);
    const how = r.kind === 'path'
      ? 'its path keys are re-timed by the distance between them'
      : `it now follows its motion path (a hidden curve, "${node.name} motion path") with a path track${r.exact ? '' : '; the path is fitted within 1e-9 of its size where its Bezier tracks had different handle times'}`;
    editor.notify(`"${node.name}" moves at a constant ${speed.toPrecision(4)} units/s from ${r.span[0]} s to ${r.span[1]} s: ${how}. Undo restores it.`, 'info', { key: 'constant-speed' });
  });
  editor.defineAction('anim.addKey', () => animator.addKey());
  editor.defineAction('anim.addKeyAll', () => animator.addKey({ all: true }));
  editor.defineAction('anim.prevKey', () => animator.prevKey());
  editor.defineAction('anim.nextKey', () => animator.nextKey());
  editor.defineAction('anim.onion', () => animator.setOnion({ on: !animator.onion.on }));
  editor.defineAction('anim.autoKey', () => animator.setAutoKey(!animator.autoKey));
  editor.defineAction('anim.toggle', () => animator.toggle());
  editor.defineAction('anim.home', () => animator.home());
  editor.defineAction('anim.end', () => animator.end());
  editor.defineAction('anim.autoKey', () => animator.setAutoKey(!animator.autoKey));
  return { dispose: actionsSince(editor, before) };
}
