// The keyboard policy of the whole page: which key goes where. Tools first (Esc, Enter), then the
// shortcut table (shortcuts.js). Typing in a field keeps its keys; a focused dropdown keeps plain
// keys (they choose options) but lets Ctrl/Cmd shortcuts through, so Ctrl+Z works right after
// choosing a curve type; an open dialog keeps every key. Space: a tap plays or pauses (as in
// Blender and After Effects); held, it lends the hand tool to the canvas (Figma, Photoshop).
import { matchShortcut } from '../shortcuts.js';
import { lifetime } from '../lifetime.js';

/** Whether key event `e` is typing into the control `t` (the control keeps it). */
export const typing = (t, e) => t instanceof HTMLElement && (t.isContentEditable || t.tagName === 'TEXTAREA'
  || (t.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'range', 'color'].includes(t.type))
  || (t.tagName === 'SELECT' && !(e.ctrlKey || e.metaKey)));

export function installKeyboard({ editor, animator, stage, dialog }) {
  const life = lifetime();
  let spacePanned = false;
  const holdSpace = (held) => { editor.holdSpace(held); stage.classList.toggle('panning', held); };

  life.listen(window, 'keydown', (e) => {
    // A field that shows the document as it is (nothing typed since): Ctrl+Z / Ctrl+Y undo and
    // redo the document, as in Figma. The field is left first, so it shows the result.
    const t = e.target;
    if (!dialog.open && t instanceof HTMLInputElement && t.dataset.clean === 'true' && (e.ctrlKey || e.metaKey) && !e.altKey) {
      // The letter, else the key's place (Ctrl+Z on a Cyrillic or Greek layout types no z).
      let k = e.key.toLowerCase();
      if (!/^[a-z]$/.test(k) && /^Key[ZY]$/.test(e.code)) k = e.code.slice(3).toLowerCase();
      if (k === 'z' || k === 'y') {
        e.preventDefault();
        t.blur();
        editor.run(k === 'y' || e.shiftKey ? 'redo' : 'undo');
        return;
      }
    }
    if (dialog.open || typing(e.target, e)) return;
    if (e.key === ' ' || e.code === 'Space') {
      if (e.target instanceof HTMLElement && e.target.matches('button, [role="button"], input[type="checkbox"], summary')) return;
      if (!editor.spaceHeld) { holdSpace(true); spacePanned = false; }
      e.preventDefault();
      return;
    }
    // Tab / Shift+Tab with the canvas focused step through the keys of the selected curve
    // (Inkscape); past the last (or first) key, Tab leaves the canvas as usual.
    if (e.key === 'Tab' && e.target === stage && !e.ctrlKey && !e.metaKey && !e.altKey && editor.tool === 'select') {
      const c = editor.selectedCurve(), keys = editor.selection.keys;
      // With no curve selected, Tab selects the first visible one (its keys come next).
      const first = !c && !e.shiftKey ? editor.doc.curves.find((x) => !x.hidden && x.keys.length) : null;
      if (first) { e.preventDefault(); editor.select(first.id, []); return; }
      if (c && c.keys.length) {
        const step = e.shiftKey ? -1 : 1, n = c.keys.length;
        const next = keys.length ? keys[keys.length - 1] + step : (e.shiftKey ? n - 1 : 0);
        if (next >= 0 && next < n) { e.preventDefault(); editor.select(c.id, [next]); return; }
      }
    }
    // Enter on a focused control is that control's (a button presses even while a curve is drawn).
    if (e.key === 'Enter' && e.target instanceof HTMLElement && e.target !== stage
      && e.target.matches('button, [role="button"], [role="menuitem"], [role="tab"], a[href], summary, input[type="checkbox"], input[type="radio"]')) return;
    if (editor.toolKey(e)) { e.preventDefault(); return; }
    const s = matchShortcut(e);
    if (s) { e.preventDefault(); editor.run(s.action, ...(s.args ?? [])); }
  });
  // Space held and the view moved: its release is the end of a pan, not a tap.
  life.add(editor.on((what) => { if (what.camera && editor.spaceHeld) spacePanned = true; }));
  life.listen(window, 'keyup', (e) => {
    if (e.key === ' ' || e.code === 'Space') {
      const tap = editor.spaceHeld && !spacePanned;
      holdSpace(false);
      if (tap && !dialog.open && !typing(e.target, e)) animator.toggle();
    }
  });
  life.listen(window, 'blur', () => holdSpace(false));
  life.add(() => holdSpace(false));
  return { dispose: life.dispose };
}
