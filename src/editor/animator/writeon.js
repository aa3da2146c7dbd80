// Write on (issue 17): the selected parts are drawn on with their trim paths, one after another,
// as a hand writes a word: trim end keyed 0 -> 1 over a second from the playhead (doc/trim.js
// writeOn), each part starting WRITE_ON_STAGGER later than the one before. One undo step.
// What the parts are, in drawing order:
//   - several curves selected (Ctrl+A on imported text): the nodes that hold them, one per glyph
//     (a font import makes a node per glyph); a selected curve in no node is named, as it has no
//     trim to key (Make node first);
//   - else a selected node with child nodes (a word node of letter nodes): the node's own curves
//     first, then every descendant that draws curves, in the Nodes list's order;
//   - else the selected node itself.
// After Effects writes letters on with one Trim Paths per letter's group, offset in time: the
// same, with each letter's node holding its trim.
import { writeOn, WRITE_ON_STAGGER, WRITE_ON_LENGTH } from '../../doc/trim.js';
import { nodeTree } from '../timeline/model.js';
import { actionsSince } from '../lifetime.js';

/** The ids of the nodes to write on for a selection, and the selected curves in no node: { ids, free }. */
export function writeOnParts(doc, { curveIds = [], nodeId = null } = {}) {
  const holder = new Map();
  for (const n of doc.scene.nodes) for (const c of n.shape.curves) holder.set(c, n.id);
  if (curveIds.length > 1) {
    const wanted = new Set(), free = [];
    for (const id of curveIds) { const n = holder.get(id); if (n) wanted.add(n); else free.push(id); }
    return { ids: nodeTree(doc).map((e) => e.node.id).filter((id) => wanted.has(id)), free };
  }
  if (!nodeId) return { ids: [], free: curveIds.filter((id) => !holder.has(id)) };
  const tree = nodeTree(doc), at = tree.findIndex((e) => e.node.id === nodeId);
  if (at < 0) return { ids: [], free: [] };
  const ids = [];
  // The node's subtree follows it in display order, deeper than it.
  for (let i = at; i < tree.length && (i === at || tree[i].depth > tree[at].depth); i++) {
    if (tree[i].node.shape.curves.length) ids.push(tree[i].node.id);
  }
  return { ids, free: [] };
}

export function installWriteOn(editor, animator) {
  const before = new Map(editor.actions);
  editor.defineAction('node.writeOn', () => {
    const selected = editor.selectedCurves().map((c) => c.id), node = editor.selectedNode();
    const { ids, free } = writeOnParts(editor.doc, { curveIds: selected, nodeId: node?.id ?? null });
    if (!ids.length) {
      editor.notify(free.length
        ? 'Write on draws a node on with its trim paths: make a node of the selected curves first (Ctrl+G), or select a node.'
        : 'Select a node (or the curves of imported text, Ctrl+A) to write it on.', 'info', { key: 'write-on' });
      return;
    }
    const time = animator.time;
    let doc;
    try { doc = writeOn(editor.doc, ids, time); } catch (err) {
      editor.notify(`Write on was not done: ${err.message}.`, 'error', { key: 'write-on' });
      return;
    }
    if (!editor.apply(doc, ids.length > 1 ? `Write on ${ids.length} parts` : 'Write on')) return;
    const end = time + (ids.length - 1) * WRITE_ON_STAGGER + WRITE_ON_LENGTH, s = (t) => `${Number(t.toFixed(2))} s`;
    const names = ids.length > 1 ? `${ids.length} parts, ${WRITE_ON_STAGGER} s apart,` : `“${doc.scene.nodes.find((n) => n.id === ids[0]).name}”`;
    const past = end > doc.animation.duration + 1e-9 ? ` The last key lies past the end (${s(doc.animation.duration)}): lengthen the animation to see it all.` : '';
    const left = free.length ? ` ${free.length} selected curve${free.length === 1 ? ' is' : 's are'} in no node and ${free.length === 1 ? 'was' : 'were'} left (Ctrl+G makes a node).` : '';
    editor.notify(`Write on: ${names} drawn from ${s(time)} to ${s(end)} (Trim end 0 to 1 in a second each).${past}${left}`, past || left ? 'warn' : 'info', { key: 'write-on' });
  });
  return { dispose: actionsSince(editor, before) };
}
