// The Trim paths row of the inspector's Curve section (issue 17): Write on for the selected curves
// when no node is selected (text from Import font, Ctrl+A: each glyph's node is written on in
// turn). A selected node has its own Write on and trim fields in the Node section; this row then
// hides, so one Write on button shows at a time. Runs the editor action node.writeOn.
import { writeOnParts } from '../animator/writeon.js';

const h = (tag, props = {}, ...children) => {
  const el = Object.assign(document.createElement(tag), props);
  el.append(...children);
  return el;
};

export function mountTrimPanel(section, editor) {
  const button = h('button', { type: 'button', className: 'small', textContent: 'Write on', title: 'Draw the nodes of the selected curves on, one after another: each one’s trim end keyed from 0 to 1 over a second from the playhead' });
  button.setAttribute('aria-label', 'Write on');
  button.addEventListener('click', () => editor.run('node.writeOn'));
  const status = h('p', { className: 'hint' });
  const row = h('div', { className: 'trim-paths' }, h('h3', { textContent: 'Trim paths' }), h('div', { className: 'inline' }, button), status);
  row.setAttribute('role', 'group');
  row.setAttribute('aria-label', 'Trim paths');
  section.append(row);
  let sig = '';
  function sync() {
    const curves = editor.selectedCurves(), node = editor.selectedNode();
    const { ids, free } = node || !curves.length ? { ids: [], free: [] } : writeOnParts(editor.doc, { curveIds: curves.map((c) => c.id) });
    const text = ids.length
      ? `Write on draws ${ids.length === 1 ? 'the node' : `${ids.length} nodes`} of the selected curves on, one after another.`
      : free.length ? 'These curves are in no node: Make node (Ctrl+G) gives them trim paths.' : '';
    const next = JSON.stringify([!!node, curves.length, text]);
    if (next === sig) return;
    sig = next;
    row.hidden = !!node || !curves.length;
    button.disabled = !ids.length;
    status.textContent = text;
  }
  const off = editor.on((what) => { if (!what.preview && (what.doc || what.selection || what.node)) sync(); });
  sync();
  return { dispose() { off(); row.remove(); } };
}
