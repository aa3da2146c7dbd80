// Toasts for messages (info, warn, error) with optional action buttons, and a modal dialog for
// questions. All text goes in through textContent, never as HTML.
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
  ed.on((what) => { if (what.message) show(what.message.text, what.message.level, what.message.options); });
  return { show };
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
    dialog.showModal();
    row.lastElementChild?.focus();
  });
}

/** Show the shortcut table. */
export function showShortcuts(dialog, shortcuts) {
  const h2 = document.createElement('h2'); h2.textContent = 'Keyboard shortcuts';
  const table = document.createElement('table');
  for (const s of shortcuts.filter((x) => x.label)) {
    const tr = table.insertRow();
    const k = document.createElement('kbd'); k.textContent = s.combo.replace('Mod', navigator.platform.includes('Mac') ? '⌘' : 'Ctrl');
    tr.insertCell().append(k);
    tr.insertCell().textContent = s.label;
  }
  const extra = [['Space + drag', 'Pan'], ['Ctrl + wheel, pinch', 'Zoom around the cursor'], ['Shift while dragging', '15° steps'], ['Alt + drag a handle', 'Break the joint (corner)'], ['Alt + drag a corner key', 'Pull out smooth handles'], ['Enter / Esc', 'End the curve being drawn; Esc cancels a drag']];
  for (const [k, v] of extra) { const tr = table.insertRow(); const kb = document.createElement('kbd'); kb.textContent = k; tr.insertCell().append(kb); tr.insertCell().textContent = v; }
  const row = document.createElement('div'); row.className = 'buttons';
  const b = document.createElement('button'); b.type = 'button'; b.textContent = 'Close'; b.className = 'primary';
  b.addEventListener('click', () => dialog.close());
  row.append(b);
  dialog.replaceChildren(h2, table, row);
  dialog.onclose = null;
  dialog.showModal();
}
