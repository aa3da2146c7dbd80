// Autosave in the studio (issue 10): the autosave of doc/storage.js with what the person sees of
// it. A persistent warning while work is not saved, a notice with a download for every saved state
// that could not be read, a conflict offer for another tab's work, and a notice at once when a
// document is too large for browser storage. Every committed change is saved; the page's hide,
// close and blur flush it.
//   const saving = installAutosave(editor, { storage, toasts, warningHost, dialog, onChange });
//   saving.initial      the saved document to open (null: none could be read)
//   saving.watch()      from the document the editor shows now on, save every committed change
//   saving.status()     { text, state } for the status line (state: saved | pending | unsaved)
//   saving.flush(), saving.autosave, saving.dispose()
import { createAutosave } from '../../doc/storage.js';
import { download } from '../files.js';
import { ask, mountPersistentWarning } from '../panels/notices.js';
import { lifetime } from '../lifetime.js';

const mb = (n) => `${(n / 1e6).toFixed(1)} M`;

export function installAutosave(editor, { storage, toasts, warningHost, dialog, onChange = () => {} }) {
  const life = lifetime();
  const warning = mountPersistentWarning(warningHost);
  life.add(warning.dispose);
  let autosave = null, saveState = 'saved', lastSaved = null;
  let saveFault = null; // an error of the autosave listener itself, until the next save
  let tooLarge = null; // { chars, room } while the document is too large for browser storage
  const exportNow = ['Export JSON', () => editor.run('file.exportJson')];

  function status() {
    const text = !autosave ? 'Not saved: browser storage is unavailable' : saveState === 'saved' ? 'Saved in this browser' : saveState === 'pending' ? 'Saving…' : saveState === 'conflict' ? (autosave.unsaved ? 'Not saved: changed in another tab' : 'Saving paused: changed in another tab')
      : saveFault ? `Not saved: ${saveFault.message} — Export now` : 'Not saved: export now';
    const state = !autosave || saveState === 'error' || saveState === 'conflict' ? 'unsaved' : saveState;
    return { text, state };
  }

  function showUnsaved() {
    if (saveState === 'error') warning.show(autosave.lastError && /slot/.test(autosave.lastError.message)
      ? 'Not saved: browser storage holds only drawings this version cannot read — Export now'
      : tooLarge ? `Not saved: this drawing is too large for browser storage (${mb(tooLarge.chars)} characters, ${mb(tooLarge.room)} free) — Export now`
        : 'Not saved: storage is full — Export now', [exportNow]);
    else if (saveState === 'conflict') warning.show(`${autosave.unsaved ? 'Not saved: this' : 'This'} drawing was changed in another tab${autosave.unsaved ? '' : ' (this tab shows an older version)'}. Saving here is paused so that neither tab overwrites the other.`, [['Reload the newer version', () => adoptTheirs()], ['Keep mine', () => autosave.resolve('mine')]]);
    else warning.hide();
  }
  const changed = () => { onChange(); showUnsaved(); };

  function adoptTheirs() {
    const doc = autosave.resolve('theirs');
    if (doc) { editor.load(doc, 'Load from other tab'); lastSaved = editor.history.present; }
    saveState = 'saved'; changed();
  }

  // Every saved state that could not be read in full: what is true about it, and its raw text.
  function showKept(saved) {
    saved.kept.forEach((k, i) => {
      const reason = k.error?.message ?? 'unknown error';
      const where = k.backedUp ? 'A copy of it is kept in this browser' : 'It is kept and will not be overwritten';
      const text = k.earlier
        ? (k.status === 'ok' ? 'A saved drawing kept aside in this browser earlier can be opened now: Open it, Download it, or delete it.'
          : k.status === 'partial' ? `A saved drawing is kept aside in this browser: ${reason}. Open what can be read, Download it, or delete it.`
            : `A saved drawing that could not be read (${reason}) is kept in this browser: Download it, or delete it to free its room.`)
        : k.status === 'partial'
          ? `Your saved drawing was opened, but ${reason}. The original is kept and will not be overwritten: Download it.`
          : `Your saved drawing could not be read (${reason}). ${where}: Download it.${saved.doc ? '' : ' The example is shown instead.'}`;
      const open = k.earlier && k.status !== 'bad' ? [['Open it', () => {
        try { editor.load(JSON.parse(k.raw).doc, 'Open the kept drawing'); editor.fitAll(); } catch (err) { toasts.show(`The kept drawing could not be opened: ${err.message}`, 'error'); }
      }]] : [];
      toasts.show(text, k.earlier ? 'warn' : 'error', {
        sticky: true, key: `autosave-kept-${i}`,
        actions: [
          ...open,
          ['Download it', () => download(new Blob([k.raw], { type: 'application/json' }), `spline-studio-saved-drawing${i ? `-${i + 1}` : ''}.json`)],
          // Deleting it frees its room in storage; asked first, as it cannot be undone.
          ['Delete it…', async () => {
            const yes = await ask(dialog, { title: 'Delete the saved drawing?', text: `It is removed from this browser's storage for good (${mb(k.raw.length)} characters). Download it first to keep a copy.`, buttons: [{ label: 'Cancel', value: false }, { label: 'Delete it', value: true, kind: 'danger' }] });
            if (yes) { try { storage.removeItem(k.key); } catch { /* already gone */ } toasts.show('The saved drawing was deleted from this browser.', 'info'); }
          }],
        ],
      });
    });
  }

  let initial = null;
  if (storage) {
    autosave = createAutosave(storage, {
      hooks: {
        onSaved: () => { saveState = 'saved'; tooLarge = null; saveFault = null; changed(); },
        // The persistent warning says it (a toast could be dismissed or pushed out by others).
        onError: () => { saveState = 'error'; changed(); },
        onConflict: () => { saveState = 'conflict'; changed(); },
      },
    });
    const saved = autosave.load();
    if (saved.doc) initial = saved.doc;
    showKept(saved);
  }

  // A document too large for browser storage is said to be at once, when it is opened or imported.
  function checkFits() {
    if (!autosave) return;
    const f = autosave.fits(editor.doc);
    tooLarge = f.ok ? null : f;
    if (!f.ok) toasts.show(`This drawing is too large to be saved in this browser (${mb(f.chars)} characters; browser storage has room for about ${mb(f.room)}). Export JSON to keep it.`, 'warn', { sticky: true, key: 'autosave-too-large', actions: [exportNow] });
  }

  const flush = () => autosave?.flush() ?? false;

  function watch() {
    lastSaved = editor.history.present;
    life.add(editor.on((what) => {
      // The document itself (the store's), not the editor's view of it at the playhead.
      if (!autosave || !what.doc || what.preview) return;
      const doc = editor.history.present;
      if (doc === lastSaved) return;
      lastSaved = doc;
      // The status leaves "Saved" before anything that could fail: it never says so falsely.
      if (saveState !== 'error') saveState = autosave.conflict ? 'conflict' : 'pending';
      onChange();
      try {
        if (what.loaded) checkFits();
        autosave.schedule(doc);
        onChange(); // again: a conflict's text depends on whether this edit is now unsaved
      } catch (err) {
        saveFault = err; saveState = 'error'; changed();
        throw err; // Editor.emit reports it once
      }
      if (saveState === 'conflict') showUnsaved();
    }));
    checkFits();
    life.listen(document, 'visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
    life.listen(window, 'pagehide', flush);
    life.listen(window, 'blur', flush);
    life.listen(window, 'storage', (e) => { if (e.key && e.key.startsWith('spline-studio:autosave')) autosave?.externalChange(e.key); });
    life.listen(window, 'beforeunload', (e) => {
      if (autosave && !autosave.flush()) { e.preventDefault(); e.returnValue = ''; }
    });
    navigator.storage?.persist?.().catch(() => {});
  }

  return { initial, autosave, status, watch, flush, dispose: life.dispose };
}
