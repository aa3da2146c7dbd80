// The keyboard in the Curves list. The list is one tab stop (roving tabindex: only the current
// control has tabindex 0). Up/Down (Home/End) go from row to row in the same column and select
// that curve (or node, on a node's row); Left/Right go along the controls of a row; F2 on a name renames it.

// The controls of a row in order, for the arrow keys (a name hidden by a rename is skipped).
const rowControls = (li) => [...li.querySelectorAll('button')].filter((x) => !x.hidden);

/** The one tab stop of a list: { current, set(el) }; focusing a row's control makes it current. */
export function rovingTabStop(list) {
  const stop = {
    current: null,
    set(el) {
      if (stop.current === el) return;
      if (stop.current) stop.current.tabIndex = -1;
      stop.current = el;
      if (el) el.tabIndex = 0;
    },
  };
  list.addEventListener('focusin', (e) => {
    const b = e.target.closest('button');
    if (b && b.closest('.curve-row, .curve-node')) stop.set(b);
  });
  return stop;
}

/** Arrow keys, Home, End and F2 on the list; startRename(id) opens a row's name for editing. */
export function listKeys(list, ed, stop, startRename) {
  list.addEventListener('keydown', (e) => {
    const name = e.target.closest('.name');
    if (name && e.key === 'F2' && name.closest('.curve-row')) { e.preventDefault(); startRename(name.closest('.curve-row').dataset.id); return; }
    const b = e.target.closest('button'), li = b?.closest('.curve-row, .curve-node');
    if (!b || !li || e.ctrlKey || e.metaKey || e.altKey) return;
    const cols = rowControls(li), col = Math.max(0, cols.indexOf(b));
    let row = null, target = null;
    if (e.key === 'ArrowDown') row = li.nextElementSibling;
    else if (e.key === 'ArrowUp') row = li.previousElementSibling;
    else if (e.key === 'Home') row = list.firstElementChild;
    else if (e.key === 'End') row = list.lastElementChild;
    else if (e.key === 'ArrowRight') target = cols[Math.min(col + 1, cols.length - 1)];
    else if (e.key === 'ArrowLeft') target = cols[Math.max(col - 1, 0)];
    else return;
    e.preventDefault();
    e.stopPropagation();
    if (row) {
      const rc = rowControls(row);
      target = rc[Math.min(col, rc.length - 1)];
      if (row.dataset.id && ed.selection.curveId !== row.dataset.id) ed.select(row.dataset.id, []);
      else if (row.dataset.nodeRow && ed.selectedNodeId !== row.dataset.nodeRow) { ed.select(null); ed.selectNode(row.dataset.nodeRow); }
    }
    if (target) { stop.set(target); target.focus(); target.scrollIntoView?.({ block: 'nearest' }); }
  });
}
