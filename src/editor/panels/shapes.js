// The Shape keys row of the inspector's Curve section (issue 17): Key shape, Morph to... and
// Remove shape keys for the selected curve (Morph to also for a selected node), a line saying what
// the curve's shape track holds, and while a morph's markers show, what they mean and Done. The
// buttons run the editor actions (shape.key, shape.morphTo, shape.remove, shape.morphDone), so
// the keyboard and scripts reach the same code. Names via textContent.
import { shapeTrackFor } from '../../doc/shapekeys.js';
import { TRACK_KINDS } from '../../splines/kinds.js';

const h = (tag, props = {}, ...children) => {
  const el = Object.assign(document.createElement(tag), props);
  el.append(...children);
  return el;
};
const TYPE_LABEL = Object.fromEntries(TRACK_KINDS.map((k) => [k.type, k.label]));
const DIAMOND = '<svg class="ico" viewBox="0 0 20 20" aria-hidden="true"><path d="M10 3l7 7-7 7-7-7z" fill="none" stroke="currentColor" stroke-width="1.6" stroke-linejoin="round"/><path d="M10 7.5v5M7.5 10h5" stroke="currentColor" stroke-width="1.6"/></svg>';

function button(label, action, text, title, icon = '') {
  const b = h('button', { type: 'button', className: 'small' });
  b.dataset.action = action;
  b.setAttribute('aria-label', label);
  b.title = title;
  if (icon) b.insertAdjacentHTML('afterbegin', icon); // static markup, no user text
  b.append(text);
  return b;
}

export function mountShapePanel(section, editor, { morph }) {
  const key = button('Key shape', 'shape.key', 'Key shape', 'Store the curve\'s keys at the playhead as a shape key: edit it at another time to key another shape, and it changes shape in between', DIAMOND);
  const to = button('Morph to...', 'shape.morphTo', 'Morph to…', 'Give the selected curve (or node) shape keys that turn it into another outline you click: here at the playhead, there a second later');
  const remove = button('Remove shape keys', 'shape.remove', 'Remove', 'Remove the curve\'s shape keys: it keeps the shape it has at the playhead');
  const status = h('p', { className: 'hint shape-status' });
  const markers = h('p', { className: 'hint shape-markers' });
  const doneBtn = button('Done with the morph markers', 'shape.morphDone', 'Done', 'Hide the numbered markers of the morph');
  const markerRow = h('div', { className: 'shape-session', hidden: true }, markers, doneBtn);
  const row = h('div', { className: 'shape-keys' }, h('h3', { textContent: 'Shape keys' }), h('div', { className: 'inline' }, key, to, remove), status, markerRow);
  row.setAttribute('role', 'group');
  row.setAttribute('aria-label', 'Shape keys');
  section.append(row);

  let sig = '';
  function sync() {
    const c = editor.selectedCurve(), node = editor.selectedNode();
    const track = c ? shapeTrackFor(editor.doc, c.id) : null;
    const s = morph.session;
    const text = !c
      ? (node ? `Morph to... morphs the curves of “${node.name}” into another node's.` : 'Select a curve to key its shape.')
      : track
        ? `${track.keys.length} shape key${track.keys.length === 1 ? '' : 's'} (${TYPE_LABEL[track.type] ?? track.type} timing): an edit at the playhead keys the shape there.`
        : 'No shape keys: Key shape stores this shape at the playhead.';
    const next = JSON.stringify([!!c, !!node, !!track, text, !!s, s?.target, morph.picking]);
    if (next === sig) return;
    sig = next;
    key.disabled = !c;
    to.disabled = !c && !node;
    to.setAttribute('aria-pressed', String(morph.picking));
    remove.hidden = !track;
    status.textContent = text;
    markerRow.hidden = !s;
    if (s) markers.textContent = `Numbered markers: blue on the curve at the morph's start, orange on “${s.target}” at its end. Drag orange 1 to start the outline elsewhere.`;
  }
  const offs = [editor.on((what) => { if (!what.preview && (what.doc || what.selection || what.node || what.tool || what.picking)) sync(); }), morph.on(sync)];
  sync();
  return { dispose() { for (const off of offs) off(); } };
}
