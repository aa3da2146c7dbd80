// Toasts for messages (info, warn, error) with optional action buttons, and a modal dialog for
// questions. All text goes in through textContent, never as HTML. Dialogs open through modal.js
// (focus stays inside, Esc cancels, focus returns on close).
import { openModal } from './modal.js';
export function mountToasts(root, ed) {
  function show(text, level = 'info', { actions = [], timeout = level === 'error' ? 12000 : 5000, sticky = false, key = null } = {}) {
    // A new information replaces the previous one, and a message replaces an earlier one about the
    // same thing (key); other warnings and errors stay until dismissed or timed out.
    for (const old of root.querySelectorAll('.toast')) {
      if ((level === 'info' && old.classList.contains('info')) || (key && old.dataset.key === key)) old.remove();
    }
    const el = document.createElement('div');
    if (key) el.dataset.key = key;
    el.className = `toast ${level}${actions.length ? ' with-actions' : ''}`;
    el.setAttribute('role', level === 'error' ? 'alert' : 'status');
    const msg = document.createElement('span');
    msg.className = 'msg';
    msg.textContent = text;
    el.append(msg);
    const close = () => el.remove();
    const row = document.createElement('div');
    row.className = 'actions';
    for (const [label, fn] of actions) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.addEventListener('click', () => { close(); fn(); });
      row.append(b);
    }
    const x = document.createElement('button');
    x.type = 'button'; x.textContent = '×'; x.setAttribute('aria-label', 'Dismiss');
    x.addEventListener('click', close);
    el.append(x);
    if (actions.length) el.append(row);
    root.append(el);
    while (root.children.length > 3) root.firstElementChild.remove();
    if (!sticky) setTimeout(close, timeout);
    return close;
  }
  const off = ed.on((what) => { if (what.message) show(what.message.text, what.message.level, what.message.options); });
  return { show, dispose() { off(); root.replaceChildren(); } };
}

/** Ask a question in a modal dialog: resolves to the value of the chosen button (or null). */
export function ask(dialog, { title, text, buttons }) {
  return new Promise((resolve) => {
    const h2 = document.createElement('h2'); h2.textContent = title;
    const p = document.createElement('p'); p.textContent = text;
    const row = document.createElement('div'); row.className = 'buttons';
    for (const { label, value, kind } of buttons) {
      const b = document.createElement('button');
      b.type = 'button'; b.textContent = label; if (kind) b.className = kind;
      b.addEventListener('click', () => { dialog.close(); resolve(value); });
      row.append(b);
    }
    dialog.replaceChildren(h2, p, row);
    dialog.onclose = () => resolve(null);
    openModal(dialog, { focus: row.lastElementChild });
  });
}

/** Show the shortcut table: every combination of the table, grouped by what it does. */
export function showShortcuts(dialog, shortcuts) {
  const mac = /Mac|iPhone|iPad/.test(navigator.platform);
  const keyText = (combo) => combo.replace(/Mod/g, mac ? '⌘' : 'Ctrl').replace(/\+(?=.)/g, ' + ');
  const h2 = document.createElement('h2'); h2.textContent = 'Keyboard shortcuts';
  const table = document.createElement('table');
  // One row per action and arguments (Delete and Backspace, Ctrl+Shift+Z and Ctrl+Y share a row);
  // a row takes the first label given, so combinations listed without one are shown too.
  const rows = new Map();
  for (const s of shortcuts) {
    const id = `${s.action}:${JSON.stringify(s.args ?? [])}`;
    let r = rows.get(id);
    if (!r) { r = { combos: [], label: '' }; rows.set(id, r); }
    r.combos.push(s.combo);
    if (!r.label && s.label) r.label = s.label;
  }
  const nudgeWord = (args) => `Nudge ${args[0] < 0 ? 'left' : args[0] > 0 ? 'right' : args[1] < 0 ? 'up' : 'down'} by ${Math.abs(args[0] || args[1])}`;
  const addRow = (keys, text) => {
    const tr = table.insertRow();
    const cell = tr.insertCell();
    keys.forEach((k, i) => {
      if (i) cell.append(' ');
      const kb = document.createElement('kbd'); kb.textContent = k; cell.append(kb);
    });
    tr.insertCell().textContent = text;
  };
  for (const [id, r] of rows) {
    const args = JSON.parse(id.slice(id.indexOf(':') + 1));
    const label = r.label || (r.combos.some((c) => c.includes('Arrow')) ? nudgeWord(args) : id.slice(0, id.indexOf(':')));
    addRow(r.combos.map(keyText), label);
  }
  const mod = mac ? '⌘' : 'Ctrl';
  const extra = [
    [['Space + drag'], 'Pan'], [['Ctrl + wheel', 'pinch'], 'Zoom around the cursor'], [['Wheel'], 'Pan'],
    [['Shift while dragging'], 'Constrain: 45° steps for keys, 15° for handles'],
    [['Alt + drag a handle'], 'Break the joint (corner)'], [['Alt + drag a corner key'], 'Pull out smooth handles'],
    [['Alt + drag on a fill'], 'Box select from inside a filled shape (it does not move)'],
    [['Drag a segment of the selected curve', 'Alt + drag any segment'], 'Bend that segment (the grabbed point follows the pointer; Esc cancels)'],
    [['Click an end key, Shift + click an end key of another curve'], 'Choose the two ends that Join (Shift + J) joins'],
    [[`${mod} + held while dragging`], 'Place freely (no snapping)'],
    [[`${mod} + C`, `${mod} + X`, `${mod} + V`], 'Copy, cut, paste the selected curves (a paste whose place is out of view lands at its centre)'],
    [['Enter', 'Esc'], 'End the curve being drawn; Esc cancels a drag, or the pick of Follow path'],
    [['Drag a dot-key of the motion path'], 'Move that position key, in the parent\'s space (Esc cancels); a click takes the playhead to it'],
    [['Arrow keys in a number field'], 'Step the value (Shift: 10, Alt: 0.1)'],
    [['Arrow keys in the Curves list'], 'Move between curves (select) and along a row'],
    [['F2', 'double-click'], 'Rename the curve of the focused row'],
    [['Tab', 'Shift + Tab'], 'On the canvas: the next / previous key of the selected curve (with none selected, Tab selects the first curve); elsewhere: the next control (Space or Enter presses it)'],
    [['A (Add point tool)'], 'Add a key from the keyboard: a new curve at the centre, then each next key to the right; arrows move it, Enter ends'],
    [['Alt + drag the pivot (Transform)'], 'Move the pivot, keeping the picture in place at every time'],
    [[`${mod} + drag (Transform)`], 'Offset an animated channel\'s whole track instead of keying it at the playhead'],
    [['Alt while dropping a node row'], 'Parent without keeping the node\'s place on screen'],
    // The timeline (timeline/lanekeys.js): arrows move inside the key lanes, After Effects' modifiers.
    [['Left', 'Right (key lanes)'], 'The previous / next key of the row: selected, the playhead on it (Shift adds it to the selection)'],
    [['Up', 'Down (key lanes)'], 'The row above / below; its key at the playhead is selected'],
    [['Alt + Left', 'Alt + Right (key lanes)'], 'Move the selected keys a frame earlier / later (Shift: 10 frames)'],
    [[`${mod} + Left`, `${mod} + Right`, 'Page Up', 'Page Down (key lanes)'], 'The playhead a frame back / forward (Shift: 10 frames)'],
    [['Left', 'Right (Time slider, timeline buttons)'], 'The playhead a frame back / forward (Shift: 10 frames)'],
    [[`${mod} + A (timeline)`], 'Select the keys of the focused row; again: every key'],
    [['Delete', `${mod} + C`, `${mod} + V (timeline)`], 'Delete, copy the selected keys, paste them at the playhead'],
    [['F2 (document name)', 'click'], 'Rename the document: Enter keeps the name, Esc cancels'],
  ];
  for (const [k, v] of extra) addRow(k, v);
  const hint = document.createElement('p'); hint.className = 'hint'; hint.textContent = 'Esc or a click outside closes this list.';
  const row = document.createElement('div'); row.className = 'buttons';
  const b = document.createElement('button'); b.type = 'button'; b.textContent = 'Close'; b.className = 'primary';
  b.addEventListener('click', () => dialog.close());
  row.append(b);
  dialog.replaceChildren(h2, table, hint, row);
  dialog.classList.add('shortcuts');
  // A click on the backdrop (outside the dialog's box) closes it, as in Figma.
  const onBackdrop = (e) => {
    const r = dialog.getBoundingClientRect();
    if (e.target === dialog && (e.clientX < r.left || e.clientX > r.right || e.clientY < r.top || e.clientY > r.bottom)) dialog.close();
  };
  dialog.addEventListener('click', onBackdrop);
  dialog.onclose = () => { dialog.removeEventListener('click', onBackdrop); dialog.classList.remove('shortcuts'); dialog.onclose = null; };
  openModal(dialog, { focus: b });
  dialog.scrollTop = 0; // the list opens at its title
}

/**
 * A warning that stays on screen while it holds (not a toast: it cannot be dismissed or pushed
 * out), e.g. "Not saved: storage is full — Export now". show(text, actions) / hide() / dispose().
 */
export function mountPersistentWarning(host) {
  const el = document.createElement('div');
  el.className = 'persistent-warning';
  el.id = 'save-warning';
  el.setAttribute('role', 'alert');
  el.hidden = true;
  host.append(el);
  let shown = '';
  return {
    show(text, actions = []) {
      const id = JSON.stringify([text, actions.map((a) => a[0])]);
      el.hidden = false;
      if (id === shown) return; // the same warning again: not re-announced
      shown = id;
      const msg = document.createElement('span');
      msg.textContent = text;
      const buttons = actions.map(([label, fn]) => {
        const b = document.createElement('button');
        b.type = 'button'; b.textContent = label;
        b.addEventListener('click', fn);
        return b;
      });
      el.replaceChildren(msg, ...buttons);
    },
    hide() { el.hidden = true; shown = ''; el.replaceChildren(); },
    get shown() { return !el.hidden; },
    el,
    dispose() { el.remove(); },
  };
}
