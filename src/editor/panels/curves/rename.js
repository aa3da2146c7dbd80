// Renaming a curve in its row: the name button gives way to a text field. Enter (or leaving the
// field) keeps a valid name as one undo entry, Escape keeps the old one; an empty name is refused
// on the spot. Names are user input: they only reach the page through the field's value.
import { setCurveProps, curveById } from '../../../doc/commands.js';
import { h } from './dom.js';

const MAX_NAME = 200;

/** rows: the list's id -> row map. Returns { start(id), forget(id) } (forget: the row went away). */
export function renamer(ed, rows) {
  let editing = null; // { id, input, finished, done } while a name is being edited

  function start(id) {
    const row = rows.get(id), c = curveById(ed.doc, id);
    if (!row || !c) return;
    if (editing) { if (editing.id === id) { editing.input.focus(); return; } editing.done(false); }
    const input = h('input', { type: 'text', className: 'rename', value: c.name, maxLength: MAX_NAME, spellcheck: false });
    input.setAttribute('aria-label', 'Curve name');
    const state = { id, input, finished: false, done: null };
    state.done = (save) => {
      if (state.finished) return;
      const value = input.value.trim().slice(0, MAX_NAME);
      if (save && !value) {
        input.setAttribute('aria-invalid', 'true');
        input.title = 'A curve needs a name';
        input.classList.add('invalid');
        return false;
      }
      state.finished = true;
      if (editing === state) editing = null;
      const hadFocus = document.activeElement === input;
      input.remove();
      row.name.hidden = false;
      if (hadFocus) row.name.focus({ preventScroll: true });
      const cur = curveById(ed.doc, id);
      if (save && cur && value !== cur.name) ed.apply(setCurveProps(ed.doc, id, { name: value }), 'Rename curve');
      return true;
    };
    editing = state;
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') { e.preventDefault(); state.done(true); }
      else if (e.key === 'Escape') { e.preventDefault(); state.done(false); }
    });
    input.addEventListener('input', () => {
      if (input.value.trim()) { input.removeAttribute('aria-invalid'); input.classList.remove('invalid'); input.title = ''; }
    });
    // Leaving the field keeps a valid name and forgets an empty one.
    input.addEventListener('blur', () => { if (!state.done(true)) state.done(false); });
    row.name.hidden = true;
    row.name.after(input);
    input.focus();
    input.select();
  }

  function forget(id) {
    if (editing?.id === id) editing = null;
  }

  return { start, forget };
}
