// The document's name (issue 15, defect 16) in the toolbar and the title bar ("fish — Spline
// Studio"). A small element of its own (class "doc-name") after the brand: a button showing the
// name; a click on it, or F2 / Enter with it focused, turns it into a text field (as Figma's file
// name): Enter or leaving the field renames (one undo step, "Rename document"), Esc cancels. An
// empty name is refused with a message. The name is the document's own (doc/name.js), so undo,
// autosave and every export (files-plan.js exportFileName) follow it.
import { documentName, setDocumentName, normalName } from '../../doc/name.js';
import { LIMITS } from '../../limits.js';

const APP = 'Spline Studio';

export function mountDocName(toolbar, editor) {
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'doc-name';
  const input = document.createElement('input');
  input.type = 'text';
  input.className = 'doc-name doc-name-input';
  input.maxLength = LIMITS.maxNameLength;
  input.spellcheck = false;
  input.autocomplete = 'off';
  input.setAttribute('aria-label', 'Document name');
  input.hidden = true;
  const brand = toolbar.querySelector('.brand');
  if (brand) brand.after(button, input); else toolbar.prepend(button, input);

  let shown = null;
  function show() {
    const name = documentName(editor.doc);
    const unnamed = !editor.doc.name;
    if (name === shown && button.classList.contains('unnamed') === unnamed) return;
    shown = name;
    button.textContent = name;
    button.classList.toggle('unnamed', unnamed);
    button.setAttribute('aria-label', `Document name: ${name}`);
    button.title = `${unnamed ? 'This drawing has no name yet' : name}: click (or F2) to rename; exports are named after it`;
    document.title = `${name} — ${APP}`;
  }

  let editing = false;
  function start() {
    if (editing) return;
    editing = true;
    input.value = editor.doc.name ?? '';
    input.placeholder = documentName(editor.doc);
    input.style.width = `${Math.max(button.offsetWidth + 24, 120)}px`;
    button.hidden = true;
    input.hidden = false;
    input.focus();
    input.select();
  }
  function end(commit) {
    if (!editing) return;
    editing = false;
    const text = normalName(input.value);
    input.hidden = true;
    button.hidden = false;
    if (document.activeElement === input || document.activeElement === document.body) button.focus({ preventScroll: true });
    if (!commit || text === (editor.doc.name ?? '')) { show(); return; }
    if (!text) { editor.notify('The document keeps its name: a name needs at least one character.', 'warn', { key: 'doc-name' }); show(); return; }
    let next;
    try { next = setDocumentName(editor.doc, text); } catch (err) { editor.notify(`The document was not renamed: ${err.message}.`, 'error', { key: 'doc-name' }); show(); return; }
    editor.apply(next, 'Rename document');
    show();
  }

  button.addEventListener('click', start);
  button.addEventListener('keydown', (e) => { if (e.key === 'F2') { e.preventDefault(); e.stopPropagation(); start(); } });
  // The field's keys are its own (typing "V" or Delete must not reach the editor's shortcuts).
  input.addEventListener('keydown', (e) => {
    e.stopPropagation();
    if (e.key === 'Enter') { e.preventDefault(); end(true); }
    else if (e.key === 'Escape') { e.preventDefault(); end(false); }
  });
  input.addEventListener('blur', () => end(true));
  const off = editor.on((what) => { if (what.doc) show(); });
  show();
  // The name's own elements go with it; the toolbar outlives it.
  return { button, input, rename: start, dispose() { off(); button.remove(); input.remove(); } };
}
