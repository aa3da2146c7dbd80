// The list of the Curves panel: every curve in drawing order (top of the list = drawn on top, so
// the last curve of doc.curves comes first), reconciled with the document on each render. A
// node's curves are listed together under a row of the node, where the node is drawn (items.js),
// so the list shows which node each curve is in.
//
// Cheap by construction: rows are keyed by curve id (node rows by node id) and only a row whose
// signature changed is touched, so focus and a double-click in progress survive a re-render;
// rows are made at most MAKE_PER_FRAME a frame; scrolling the selected row into view happens
// once a frame.
import { curveIndex } from '../../../doc/commands.js';
import { h } from './dom.js';
import { rowMaker, updateRow, rowSignature, nodeRowMaker, updateNodeRow } from './row.js';
import { rovingTabStop } from './keys.js';
import { drawingItems } from './items.js';

const MAKE_PER_FRAME = 500;

/**
 * The list section in `root` (root holds focus to keep across renders).
 * Returns { section, list, rows, stop, render, refreshRow(id), onRowGone }; rows: id -> row;
 * onRowGone(id) is called for each row removed because its curve went away.
 */
export function createCurveList(root, ed) {
  const count = h('span', { className: 'curves-count' });
  const head = h('div', { className: 'curves-head' }, h('h2', { textContent: 'Curves' }), count);
  const list = h('ul', { className: 'curves-list' });
  list.setAttribute('role', 'list');
  list.setAttribute('aria-label', 'Curves');
  const empty = h('p', { className: 'hint curves-empty', textContent: 'No curves yet: choose Add point (P) and click on the canvas.' });
  const section = h('section', { className: 'curves' }, head, list, empty);
  section.tabIndex = -1; // a place for focus to land when the last row goes away

  const rows = new Map(), nodeRows = new Map();
  const makeRow = rowMaker(), makeNodeRow = nodeRowMaker();
  const stop = rovingTabStop(list);
  const self = { section, list, rows, stop, render, refreshRow, onRowGone: () => {} };
  let lastCurves = null, lastNodes = null, lastNode, lastSelected, lastSelectedAt = -1, lastMany = '';
  let scrollFrame = 0, scrollTarget = null; // the row to bring into view at the next frame
  let fillFrame = 0; // a frame that goes on making the rows of a long list

  function render() {
    const doc = ed.doc, curves = doc.curves, selected = ed.selection.curveId;
    // Several curves selected (the Select tool's Shift-click or box): their rows are marked too.
    const many = ed.selection.curves?.length ? new Set(ed.selection.curves) : null;
    const manyKey = many ? ed.selection.curves.join('\n') : '';
    const nodes = doc.scene?.nodes ?? null, selNode = ed.selectedNodeId ?? null;
    if (curves === lastCurves && nodes === lastNodes && selNode === lastNode && selected === lastSelected && manyKey === lastMany) return;
    const selectionMoved = selected !== lastSelected;
    lastCurves = curves; lastNodes = nodes; lastNode = selNode; lastSelected = selected; lastMany = manyKey;

    const n = curves.length;
    if (count.textContent !== String(n)) {
      count.textContent = String(n);
      count.title = `${n} ${n === 1 ? 'curve' : 'curves'}`;
      empty.hidden = n > 0;
      list.hidden = n === 0;
    }

    const focused = root.contains(document.activeElement) ? document.activeElement : null;
    const focusedRow = focused?.closest('.curve-row');
    const focusedIndex = focusedRow ? [...list.children].indexOf(focusedRow) : -1;

    const seen = new Set(), seenNodes = new Set();
    const byId = new Map(curves.map((c) => [c.id, c]));
    let at = list.firstElementChild, selectedAt = -1, made = 0, later = false, shown = 0;
    const place = (li) => { shown++; if (li === at) at = at.nextElementSibling; else list.insertBefore(li, at); };
    const curveRow = (c, top, bottom, node) => {
      if (seen.has(c.id)) return; // ids are unique in a restored document; be safe anyway
      seen.add(c.id);
      let row = rows.get(c.id);
      if (!row) {
        // Rows are made at most MAKE_PER_FRAME a frame (the selected one always), so opening
        // 10,000 curves never blocks the page while the list fills in (issue 10).
        if (made >= MAKE_PER_FRAME && c.id !== selected) { later = true; return; }
        row = makeRow(c.id); rows.set(c.id, row); made++;
      }
      const on = c.id === selected || (many !== null && many.has(c.id));
      const sig = rowSignature(c, on, top, bottom, node);
      if (sig !== row.sig) { row.sig = sig; updateRow(row, c, on, top, bottom, node); }
      if (c.id === selected) selectedAt = shown;
      place(row.li);
    };
    const items = drawingItems(doc);
    for (let k = items.length - 1; k >= 0; k--) {
      const { node, ids } = items[k], top = k === items.length - 1, bottom = k === 0;
      if (!node) { curveRow(byId.get(ids[0]), top, bottom, null); continue; }
      seenNodes.add(node.id);
      let nr = nodeRows.get(node.id);
      if (!nr) { nr = makeNodeRow(node.id); nodeRows.set(node.id, nr); made++; }
      const sig = JSON.stringify([node.name, node.hidden, ids.length, node.id === selNode, top, bottom]);
      if (sig !== nr.sig) { nr.sig = sig; updateNodeRow(nr, node, ids.length, node.id === selNode, top, bottom); }
      place(nr.li);
      // Inside the node: its own order, the curve drawn last on top.
      for (let j = ids.length - 1; j >= 0; j--) curveRow(byId.get(ids[j]), j === ids.length - 1, j === 0, node);
    }
    if (later && !fillFrame) fillFrame = requestAnimationFrame(() => { fillFrame = 0; lastCurves = null; render(); });
    for (const [id, row] of rows) {
      if (seen.has(id)) continue;
      row.li.remove();
      rows.delete(id);
      self.onRowGone(id);
    }
    for (const [id, nr] of nodeRows) if (!seenNodes.has(id)) { nr.li.remove(); nodeRows.delete(id); }

    // Keep the keyboard where it was: moving a row in the DOM drops its focus, removing it loses it.
    if (focused && !root.contains(document.activeElement)) {
      if (focused.isConnected) focused.focus({ preventScroll: true });
      else if (focusedIndex >= 0) {
        const next = list.children[Math.min(focusedIndex, list.children.length - 1)];
        (next?.querySelector('.name') ?? section).focus({ preventScroll: true });
      }
    }
    // The selected row stays in view: when the selection changes, and when its row moves
    // (reordered, curves added or removed above it). Once a frame: scrollIntoView lays the page
    // out, and a script making 300 edits in one task spent 64% of its time in it.
    if (selected && (selectionMoved || selectedAt !== lastSelectedAt)) {
      scrollTarget = selected;
      if (!scrollFrame) {
        scrollFrame = requestAnimationFrame(() => {
          scrollFrame = 0;
          rows.get(scrollTarget)?.li.scrollIntoView?.({ block: 'nearest' });
        });
      }
    }
    lastSelectedAt = selectedAt;
    // The one tab stop: the selected row's name (unless the keyboard is in the list), else the first row's.
    const inList = list.contains(document.activeElement);
    const cur = stop.current;
    if (!cur || !cur.isConnected || cur.hidden || (selectionMoved && !inList)) {
      const row = (selected && rows.get(selected)) || null;
      stop.set((row ? row.name : list.firstElementChild?.querySelector('.name')) ?? null);
    }
  }

  /**
   * Redraw one row from the document as it is now, even during a preview (whose change events
   * render nothing); forgetting the signatures makes the next real change redraw it again.
   * False when the curve has no row.
   */
  function refreshRow(id) {
    const row = rows.get(id), i = curveIndex(ed.doc, id);
    if (!row || i < 0) return false;
    // The up and down buttons keep their state: only what a preview changes (the swatch) is redrawn.
    const top = row.up.getAttribute('aria-disabled') === 'true', bottom = row.down.getAttribute('aria-disabled') === 'true';
    updateRow(row, ed.doc.curves[i], id === ed.selection.curveId, top, bottom, ed.nodeOfCurve?.(id) ?? null);
    row.sig = '';
    lastCurves = null;
    return true;
  }

  return self;
}
