// The animator's actions by name (shortcuts, buttons and scripts call the same ones): make node,
// keys, playback, the transform tool.
import { makeNode } from '../doc/nodes.js';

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
  editor.defineAction('anim.addKey', () => animator.addKey());
  editor.defineAction('anim.toggle', () => animator.toggle());
  editor.defineAction('anim.home', () => animator.home());
  editor.defineAction('anim.end', () => animator.end());
  editor.defineAction('anim.autoKey', () => animator.setAutoKey(!animator.autoKey));
}
