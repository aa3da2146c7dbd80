// Autosave: the document is written to browser storage about 300 ms after the last edit and at
// once when the page is hidden or closed (the app calls flush()). Never losing work means:
//  - a full storage (QuotaExceededError) is reported, not thrown; editing goes on and the next
//    edit tries again;
//  - a corrupt saved state never stops the app from booting: the bad text is kept under a backup
//    key and reported, and the app starts from the example instead;
//  - two tabs: every save carries a revision and the tab's id; a tab never overwrites a revision
//    it has not seen (another tab's newer work), it reports a conflict instead.
import { restore } from './restore.js';

export const AUTOSAVE_KEY = 'spline-studio:autosave';
export const BACKUP_PREFIX = 'spline-studio:backup:';

const randomId = () => Math.random().toString(36).slice(2, 10);

/**
 * storage: a Web Storage (localStorage) or anything with getItem/setItem/removeItem.
 * hooks: { onSaved(info), onError(kind, err), onConflict(info) }.
 */
export function createAutosave(storage, { delay = 300, hooks = {}, now = () => Date.now(), setTimer = setTimeout, clearTimer = clearTimeout } = {}) {
  const tab = randomId();
  let rev = 0, pending = null, timer = null, conflict = false, lastError = null;
  let last = null; // the last document scheduled, to write again when "keep mine" resolves a conflict
  let unreadable = false; // the stored record could not be read: it may be overwritten

  function read() {
    const raw = storage.getItem(AUTOSAVE_KEY);
    if (raw == null) return null;
    return { raw, record: JSON.parse(raw) };
  }

  /** The saved document: { doc, rev } or { doc: null, error, backupKey } or { doc: null }. */
  function load() {
    let raw = null;
    try {
      raw = storage.getItem(AUTOSAVE_KEY);
      if (raw == null) return { doc: null };
      const record = JSON.parse(raw);
      const doc = restore(record?.doc);
      rev = Number.isInteger(record.rev) ? record.rev : 0;
      last = doc;
      return { doc, rev, savedAt: record.savedAt ?? null };
    } catch (error) {
      unreadable = true;
      const backupKey = `${BACKUP_PREFIX}${now()}`;
      let kept = false;
      try { if (raw != null) { storage.setItem(backupKey, raw); kept = true; } } catch { /* no room for a backup */ }
      // Keep the bad text under the backup key only; the next save writes a good state.
      try { if (kept) storage.removeItem(AUTOSAVE_KEY); } catch { /* ignore */ }
      return { doc: null, error, backupKey: kept ? backupKey : null, raw };
    }
  }

  function flush() {
    if (timer) { clearTimer(timer); timer = null; }
    if (!pending) return true;
    let stored = null;
    try { stored = read()?.record ?? null; } catch { stored = null; }
    if (!unreadable && stored && stored.tab !== tab && Number(stored.rev) > rev) {
      conflict = true;
      hooks.onConflict?.({ theirs: stored });
      return false;
    }
    if (unreadable) rev = Math.max(rev, Number(stored?.rev) || 0);
    const record = { rev: rev + 1, tab, savedAt: now(), doc: pending };
    try {
      storage.setItem(AUTOSAVE_KEY, JSON.stringify(record));
    } catch (err) {
      lastError = err;
      hooks.onError?.(err?.name === 'QuotaExceededError' || err?.code === 22 ? 'quota' : 'write', err);
      return false;
    }
    rev = record.rev;
    pending = null;
    unreadable = false;
    lastError = null;
    conflict = false;
    hooks.onSaved?.({ rev, savedAt: record.savedAt });
    return true;
  }

  /** Note a new document; it is written `delay` ms after the last call. */
  function schedule(doc) {
    pending = doc;
    last = doc;
    if (conflict) return;
    if (timer) clearTimer(timer);
    timer = setTimer(flush, delay);
  }

  /** Another tab wrote (from the `storage` event): remember that its revision is newer. */
  function externalChange() {
    let stored = null;
    try { stored = read()?.record ?? null; } catch { return; }
    if (stored && stored.tab !== tab && Number(stored.rev) > rev) {
      conflict = true;
      hooks.onConflict?.({ theirs: stored });
    }
  }

  /** Resolve a conflict: 'mine' overwrites the other tab's state; 'theirs' adopts it (returns its doc). */
  function resolve(choice) {
    const stored = read()?.record ?? null;
    conflict = false;
    if (choice === 'theirs') {
      rev = Number(stored?.rev) || rev;
      pending = null;
      return stored ? restore(stored.doc) : null;
    }
    rev = Math.max(rev, Number(stored?.rev) || 0);
    // Keep mine: write this tab's document even if it had nothing new since its last save.
    pending ??= last;
    flush();
    return null;
  }

  return {
    tab, load, schedule, flush, externalChange, resolve,
    get unsaved() { return pending !== null; },
    get conflict() { return conflict; },
    get lastError() { return lastError; },
    get rev() { return rev; },
  };
}
