// Renaming a row's name in place (the Curves list, the Nodes panel): the name button gives way to
// a text field. Enter (or leaving the field) keeps a valid name as one undo entry, Escape keeps the
// old one; an empty name is refused on the spot (aria-invalid, and the field says why). Names are
// user input: they only reach the page through the field's value. One name is edited at a time:
// starting another ends the first without keeping it, as Figma's layer list does.
//   inlineRename({ label, empty, rowOf, nameOf, commit, maxLength }) -> { start(id), forget(id), editing }
//   rowOf(id) -> { name: the name button } | undefined; nameOf(id) -> the name now, or null (gone);
//   commit(id, name) keeps a changed name; label is the field's accessible name ("Curve name");
//   empty the refusal of an empty name ("A curve needs a name"); forget(id): the row went away.
import { h } from './dom.js';

export const MAX_NAME = 200;

export function inlineRename({ label, empty, rowOf, nameOf, commit, maxLength = MAX_NAME }) {
  let editing = null; // { id, input, finished, done(save) } while a name is being edited

  function start(id) {
    const row = rowOf(id), name = nameOf(id);
    if (!row || name === null) return;
    if (editing) { if (editing.id === id) { editing.input.focus(); return; } editing.done(false); }
    const input = h('input', { type: 'text', className: 'rename', value: name, maxLength, spellcheck: false });
    input.setAttribute('aria-label', label);
    const state = { id, input, finished: false, done: null };
    state.done = (save) => {
      if (state.finished) return true;
      const value = input.value.trim().slice(0, maxLength);
      if (save && !value) {
        input.setAttribute('aria-invalid', 'true');
        input.title = empty;
        input.classList.add('invalid');
        return false;
      }
      state.finished = true;
      if (editing === state) editing = null;
      const hadFocus = document.activeElement === input;
      input.remove();
      row.name.hidden = false;
      if (hadFocus) row.name.focus({ preventScroll: true });
      const now = nameOf(id);
      if (save && now !== null && value !== now) commit(id, value);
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

  return { start, forget, get editing() { return editing; } };
}
