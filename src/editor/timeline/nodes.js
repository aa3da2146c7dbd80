// The Nodes panel (left sidebar, under Curves): the scene's nodes as a hierarchy, with Make node
// (Ctrl+G), select, rename (double-click or F2), hide, delete, parent by dragging a row onto
// another (onto empty space: top level; the node keeps its place on screen, Alt: it does not); the selected node's fields (nodeprops.js) go in the
// inspector (propsRoot), or below the list.
// Rows are keyed by id and touched only when what they show changed; names via textContent.
import { setNodeProps, removeNode } from '../../doc/nodes.js';
import { h, iconButton, applyCommand } from './dom.js';
import { nodeTree, canParent, indentOf, MAX_INDENT } from './model.js';
import { buildNodeProps } from './nodeprops.js';
import { inlineRename } from '../rename.js';
import { lifetime } from '../lifetime.js';

/** propsRoot: where the selected node's fields go (the inspector); default, under the list. */
export function mountNodesPanel(root, { editor, animator, propsRoot = null }) {
  const life = lifetime();
  const count = h('span', { className: 'nodes-count' });
  const make = h('button', { type: 'button', className: 'small nodes-make', textContent: 'Make node', title: 'Make a node of the selected curves (Ctrl+G)' });
  make.setAttribute('aria-label', 'Make node');
  const head = h('div', { className: 'nodes-head' }, h('h2', { textContent: 'Nodes' }), count, make);
  const list = h('ul', { className: 'nodes-list' });
  list.setAttribute('role', 'list');
  list.setAttribute('aria-label', 'Nodes');
  const empty = h('p', { className: 'hint nodes-empty', textContent: 'No nodes yet: select curves and choose Make node (Ctrl+G) to move, turn and animate them together.' });
  const dropHint = h('p', { className: 'hint nodes-drop', hidden: true, textContent: 'Drop on a node to put it inside; on empty space for the top level.' });
  const section = h('section', { className: 'nodes' }, head, list, dropHint, empty);
  section.setAttribute('aria-label', 'Nodes');
  section.tabIndex = -1;
  const props = buildNodeProps({ editor, animator, inspector: !!propsRoot });
  root.classList.add('nodes-panel');
  if (propsRoot) { root.replaceChildren(section); propsRoot.replaceChildren(props.el); } else root.replaceChildren(section, props.el);

  make.addEventListener('click', () => editor.run('node.make'));
  // Enter and Space belong to the focused control, not to the canvas or playback.
  life.listen(root, 'keydown', (e) => {
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('button, input, select')) e.stopPropagation();
  });

  const rows = new Map(); // id -> { li, name, vis, del, sig }
  const nodeOf = (id) => editor.doc.scene.nodes.find((n) => n.id === id) ?? null;

  function makeRow(id) {
    const li = h('li', { className: 'node-row' });
    li.dataset.id = id;
    const name = h('button', { type: 'button', className: 'name' });
    name.dataset.act = 'select';
    const vis = iconButton('Hide', 'eye', { className: 'icon vis' });
    vis.dataset.act = 'visibility';
    const del = iconButton('Delete node', 'trash', { className: 'icon danger', title: 'Delete the node and its curves (Ctrl+Z brings them back)' });
    del.dataset.act = 'delete';
    const mark = h('span', { className: 'keyed-mark', textContent: '◆', title: 'Animated' });
    mark.setAttribute('aria-hidden', 'true');
    li.append(name, mark, vis, del);
    return { li, name, mark, vis, del, sig: '' };
  }

  function updateRow(r, n, depth, selected, keyed) {
    r.li.style.setProperty('--depth', String(indentOf(depth)));
    r.li.classList.toggle('selected', selected);
    r.li.classList.toggle('is-hidden', n.hidden);
    r.li.setAttribute('aria-label', n.name);
    if (selected) r.name.setAttribute('aria-current', 'true'); else r.name.removeAttribute('aria-current');
    r.name.textContent = n.name;
    r.name.title = `${n.name}${keyed ? ' (animated)' : ''}${depth > MAX_INDENT ? ` (level ${depth + 1})` : ''}\nClick to select, double-click (or F2) to rename, drag onto another node to parent`;
    r.mark.hidden = !keyed;
    r.vis.setAttribute('aria-label', n.hidden ? 'Show' : 'Hide');
    r.vis.setAttribute('aria-pressed', String(n.hidden));
    r.vis.title = n.hidden ? 'Show node' : 'Hide node';
  }

  let lastNodes = null, lastTracks = null, lastSel;
  let fillFrame = 0;
  const MAKE_PER_FRAME = 400;
  function render() {
    const doc = editor.doc, sel = editor.selectedNodeId;
    if (doc.scene.nodes === lastNodes && doc.animation.tracks === lastTracks && sel === lastSel) return;
    lastNodes = doc.scene.nodes; lastTracks = doc.animation.tracks; lastSel = sel;
    const tree = nodeTree(doc);
    count.textContent = tree.length ? String(tree.length) : '';
    empty.hidden = tree.length > 0;
    list.hidden = tree.length === 0;
    const keyed = new Set(doc.animation.tracks.filter((t) => t.keys.length).map((t) => t.node));
    const focused = root.contains(document.activeElement) ? document.activeElement : null;
    const seen = new Set();
    let at = list.firstElementChild, made = 0, later = false;
    for (const { node: n, depth } of tree) {
      seen.add(n.id);
      let r = rows.get(n.id);
      if (!r) {
        // At most MAKE_PER_FRAME new rows a frame (the selected one always): an import of
        // thousands of groups fills the list over a few frames instead of blocking the page.
        if (made >= MAKE_PER_FRAME && n.id !== sel) { later = true; continue; }
        r = makeRow(n.id); rows.set(n.id, r); made++;
      }
      const sig = JSON.stringify([n.name, n.hidden, depth, n.id === sel, keyed.has(n.id)]);
      if (sig !== r.sig) { r.sig = sig; updateRow(r, n, depth, n.id === sel, keyed.has(n.id)); }
      if (r.li === at) at = at.nextElementSibling;
      else list.insertBefore(r.li, at);
    }
    if (later && !fillFrame) fillFrame = requestAnimationFrame(() => { fillFrame = 0; lastNodes = null; render(); });
    for (const [id, r] of rows) if (!seen.has(id)) { r.li.remove(); rows.delete(id); rename.forget(id); }
    if (focused && !root.contains(document.activeElement)) {
      if (focused.isConnected) focused.focus({ preventScroll: true }); else section.focus({ preventScroll: true });
    }
    if (sel) rows.get(sel)?.li.scrollIntoView?.({ block: 'nearest' });
  }

  // --- row actions ----------------------------------------------------------------------------
  let suppressClick = false;
  list.addEventListener('click', (e) => {
    if (suppressClick) { suppressClick = false; return; }
    const id = e.target.closest('.node-row')?.dataset.id;
    const n = id && nodeOf(id);
    if (!n) return;
    const act = e.target.closest('button')?.dataset.act ?? (e.target.closest('input') ? 'none' : 'select');
    if (act === 'select') { editor.selectNode(id); props.el.scrollIntoView?.({ block: 'nearest' }); }
    else if (act === 'visibility') applyCommand(editor, (d) => setNodeProps(d, id, { hidden: !n.hidden }), n.hidden ? 'Show node' : 'Hide node');
    else if (act === 'delete') {
      if (applyCommand(editor, (d) => removeNode(d, id), 'Delete node') && editor.selectedNodeId === id) editor.selectNode(null);
    }
  });
  list.addEventListener('dblclick', (e) => {
    const name = e.target.closest('.name');
    if (name) startRename(name.closest('.node-row').dataset.id);
  });
  list.addEventListener('keydown', (e) => {
    const name = e.target.closest('.name');
    if (!name) return;
    const id = name.closest('.node-row').dataset.id;
    if (e.key === 'F2') { e.preventDefault(); e.stopPropagation(); startRename(id); }
    else if ((e.key === 'ArrowUp' || e.key === 'ArrowDown') && !(e.ctrlKey || e.metaKey || e.altKey)) {
      // Up and Down move between rows (and do not nudge the canvas selection).
      e.preventDefault();
      e.stopPropagation();
      const li = name.closest('.node-row');
      const next = e.key === 'ArrowUp' ? li.previousElementSibling : li.nextElementSibling;
      next?.querySelector('.name:not([hidden])')?.focus();
    }
    else if ((e.key === 'Delete' || e.key === 'Backspace') && !(e.ctrlKey || e.metaKey)) {
      // Delete on a focused row deletes that node (not the canvas selection).
      e.preventDefault();
      e.stopPropagation();
      if (applyCommand(editor, (d) => removeNode(d, id), 'Delete node') && editor.selectedNodeId === id) editor.selectNode(null);
    }
  });

  const rename = inlineRename({
    label: 'Node name', empty: 'A node needs a name',
    rowOf: (id) => rows.get(id),
    nameOf: (id) => nodeOf(id)?.name ?? null,
    commit: (id, name) => applyCommand(editor, (d) => setNodeProps(d, id, { name }), 'Rename node'),
  });
  const startRename = rename.start;

  // --- parent by dragging a row onto another ---------------------------------------------------
  let drag = null;
  list.addEventListener('pointerdown', (e) => {
    const row = e.target.closest('.node-row');
    if (!row || e.button !== 0 || rename.editing || e.target.closest('button:not(.name), input')) return;
    drag = { id: row.dataset.id, x: e.clientX, y: e.clientY, pointer: e.pointerId, active: false, target: undefined };
  });
  life.listen(window, 'pointermove', (e) => {
    if (!drag || e.pointerId !== drag.pointer) return;
    if (!drag.active) {
      if (Math.hypot(e.clientX - drag.x, e.clientY - drag.y) < 5) return;
      drag.active = true;
      rows.get(drag.id)?.li.classList.add('dragging');
      root.classList.add('parenting');
      dropHint.hidden = false;
    }
    setTarget(targetAt(e.clientX, e.clientY));
  });
  life.listen(window, 'pointerup', (e) => {
    if (!drag || e.pointerId !== drag.pointer) return;
    const d = drag;
    endDrag();
    if (!d.active) return;
    suppressClick = true;
    setTimeout(() => { suppressClick = false; }, 0);
    if (d.target === undefined) return;
    const n = nodeOf(d.id);
    if (!n || n.parent === d.target) return;
    // The node keeps its place on screen (Blender's keep transform); Alt while dropping parents
    // it as it is, so that it moves with its new parent (the Keep place checkbox flips both).
    editor.run('node.parent', d.id, d.target, { keep: animator.parentKeepsPlace !== e.altKey });
  });
  life.listen(window, 'pointercancel', () => endDrag());
  life.listen(window, 'keydown', (e) => { if (drag?.active && e.key === 'Escape') { e.stopPropagation(); endDrag(); } }, true);

  /** The parent a drop at (x, y) would set: a node id, null (top level), or undefined (none). */
  function targetAt(x, y) {
    const el = document.elementFromPoint(x, y);
    const row = el?.closest?.('.node-row');
    if (row && list.contains(row)) return row.dataset.id === drag.id ? undefined : row.dataset.id;
    if (el && section.contains(el)) return null;
    return undefined;
  }
  function setTarget(t) {
    if (t === drag.target) return;
    for (const r of rows.values()) r.li.classList.remove('drop-target', 'drop-invalid');
    list.classList.toggle('drop-root', t === null);
    drag.target = t;
    if (t) rows.get(t)?.li.classList.add(canParent(editor.doc, drag.id, t) ? 'drop-target' : 'drop-invalid');
  }
  function endDrag() {
    if (!drag) return;
    for (const r of rows.values()) r.li.classList.remove('drop-target', 'drop-invalid', 'dragging');
    list.classList.remove('drop-root');
    root.classList.remove('parenting');
    dropHint.hidden = true;
    drag = null;
  }

  life.add(editor.on((what) => {
    if (what.doc || what.selection) render();
    props.sync(what);
  }));
  life.add(animator.on((what) => props.sync(what)));
  life.add(() => { endDrag(); section.remove(); props.el.remove(); root.classList.remove('nodes-panel'); });
  render();
  props.sync({ doc: true, selection: true });
  return { render, dispose: life.dispose };
}
