// The animator's actions by name (shortcuts, buttons and scripts call the same ones): make node,
// keys, playback, the transform tool.
import { makeNode, nodeById, removeNode } from '../../doc/nodes.js';
import { invertAffine, transformCurve } from '../../splines/index.js';
import { constantSpeed } from './constantspeed.js';

export function installAnimActions(editor, animator) {
  editor.defineAction('tool.transform', () => editor.setTool('transform'));
  editor.defineAction('node.make', (ids) => {
    const list = ids ?? (editor.selection.curveId ? [editor.selection.curveId] : []);
    if (!list.length) { editor.notify('Select a curve first: Make node (Ctrl+G) turns the selected curve into a node you can animate.'); return; }
    const taken = list.map((id) => editor.nodeOfCurve(id)).find(Boolean);
    let r;
    try { r = makeNode(editor.doc, list); } catch (err) { editor.notify(`No node was made: ${err.message}`, 'error'); return; }
    editor.apply(r.doc, 'Make node');
    editor.selectNode(r.id);
    editor.setTool('transform');
    editor.notify(`${taken ? 'The curve moved to a new node' : 'Node made'}: drag to move it, a corner scales, the round handle rotates, Alt-drag the red cross moves the pivot. V edits its curves.`, 'info', { key: 'node' });
  });
  // Put the selected free curve into the selected node, where it is on screen now: its keys are
  // mapped into the node's space by the inverse of the node's world matrix at the playhead.
  editor.defineAction('node.addCurve', () => {
    const node = editor.selectedNode(), curve = editor.selectedCurve();
    if (!node || !curve) { editor.notify('Select a node, then a curve to add to it.'); return; }
    if (editor.nodeOfCurve(curve.id)) { editor.notify(`"${curve.name}" is already in a node.`); return; }
    const inv = invertAffine(editor.pose?.[node.id]?.matrix ?? [1, 0, 0, 1, 0, 0]);
    if (!inv) { editor.notify('That node is scaled to nothing at this time: a curve cannot be placed in it.', 'error'); return; }
    const doc = editor.doc, moved = transformCurve(curve, inv);
    const nodes = doc.scene.nodes.map((n) => (n.id !== node.id ? n : { ...n, shape: { ...n.shape, curves: [...n.shape.curves, curve.id] } }));
    editor.apply({ ...doc, curves: doc.curves.map((c) => (c.id === curve.id ? moved : c)), scene: { ...doc.scene, nodes } }, `Add "${curve.name}" to node`);
    editor.selectNode(nodeById(editor.doc, node.id)?.id ?? null);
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
  editor.defineAction('anim.prevKey', () => animator.prevKey());
  editor.defineAction('anim.nextKey', () => animator.nextKey());
  editor.defineAction('anim.onion', () => animator.setOnion({ on: !animator.onion.on }));
  editor.defineAction('anim.toggle', () => animator.toggle());
  editor.defineAction('anim.home', () => animator.home());
  editor.defineAction('anim.end', () => animator.end());
  editor.defineAction('anim.autoKey', () => animator.setAutoKey(!animator.autoKey));
}
