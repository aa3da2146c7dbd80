// Autosave: the document is written to browser storage about 300 ms after the last edit and at
// once when the page is hidden or closed (the app calls flush()). Never losing work means:
//  - a full storage (QuotaExceededError) is reported, not thrown; editing goes on and the next
//    edit tries again;
//  - a saved state this app cannot read (corrupt, over a limit, made by a newer version) or can
//    read only in part (unknown keys such as `__proto__` dropped) is never overwritten unless a
//    backup copy of it was written first. When the copy fits, the state moves to a backup key;
//    when it does not (a few MB: storage holds about 5 M characters in all), it stays where it is
//    and this tab saves into the next free slot (`spline-studio:autosave:2`, ...). load() reports
//    every such state with its raw text, so the app can offer it as a download;
//  - two tabs: every save carries a revision (a safe integer) and the tab's id; a tab never
//    overwrites a revision it has not seen (another tab's newer work), it reports a conflict.
// Slots: the first slot that holds a readable state is this tab's; with none, the first empty one.
import { restore, VERSION } from './restore.js';

export const AUTOSAVE_KEY = 'spline-studio:autosave';
export const BACKUP_PREFIX = 'spline-studio:backup:';
/** Chromium, Firefox and Safari hold about 5 Mi characters (keys and values) per origin. */
const STORAGE_CAPACITY = 5 * 1024 * 1024;
const MAX_SLOTS = 8;

export const slotKey = (i) => (i === 0 ? AUTOSAVE_KEY : `${AUTOSAVE_KEY}:${i + 1}`);
const randomId = () => Math.random().toString(36).slice(2, 10);
/** A revision as stored: a non-negative safe integer, else 0 (1e308 + 1 === 1e308 would never grow). */
export const safeRev = (r) => (Number.isSafeInteger(r) && r >= 0 ? r : 0);

const isQuota = (err) => err?.name === 'QuotaExceededError' || err?.name === 'NS_ERROR_DOM_QUOTA_REACHED' || err?.code === 22;

/**
 * The path of the first value of `raw` that `restored` left out (an unknown key such as
 * `__proto__`, an array item), or null. Values restore() normalised are not counted: only loss.
 */
export function droppedPath(raw, restored, path = '') {
  if (typeof raw !== 'object' || raw === null) return null;
  if (typeof restored !== 'object' || restored === null) return path || '(document)';
  if (Array.isArray(raw)) {
    if (!Array.isArray(restored) || restored.length < raw.length) return `${path}[${Array.isArray(restored) ? restored.length : 0}]`;
    for (let i = 0; i < raw.length; i++) { const p = droppedPath(raw[i], restored[i], `${path}[${i}]`); if (p) return p; }
    return null;
  }
  for (const k of Object.keys(raw)) {
    const p = path ? `${path}.${k}` : k;
    if (!Object.prototype.hasOwnProperty.call(restored, k)) return p;
    const q = droppedPath(raw[k], restored[k], p);
    if (q) return q;
  }
  return null;
}

/**
 * Reads one stored text: { status: 'ok', doc, rev, savedAt, tab } | { status: 'partial', doc, error }
 * | { status: 'bad', error }. 'partial': the document opens, but restore() left something out
 * (a document of this version holding a key or item that restore() did not keep).
 */
export function readRecord(raw) {
  let record;
  try { record = JSON.parse(raw); } catch (err) {
    return { status: 'bad', error: new Error(`the saved text is not valid JSON (${err.message})`) };
  }
  if (!record || typeof record !== 'object' || Array.isArray(record) || !Object.prototype.hasOwnProperty.call(record, 'doc')) {
    return { status: 'bad', error: new Error('the saved text holds no drawing') };
  }
  let doc;
  try { doc = restore(record.doc); } catch (error) { return { status: 'bad', error }; }
  // A document of this version is stored as restore() writes it: anything left out was not read.
  const dropped = record.doc?.version === VERSION ? droppedPath(record.doc, doc) : null;
  if (dropped) return { status: 'partial', doc, error: new Error(`only part of it could be read (${dropped} was left out)`) };
  return { status: 'ok', doc, rev: safeRev(record.rev), savedAt: Number.isFinite(record.savedAt) ? record.savedAt : null, tab: typeof record.tab === 'string' ? record.tab : null };
}

/**
 * storage: a Web Storage (localStorage) or anything with getItem/setItem/removeItem.
 * hooks: { onSaved(info), onError(kind, err), onConflict(info) }.
 */
export function createAutosave(storage, { delay = 300, hooks = {}, now = () => Date.now(), setTimer = setTimeout, clearTimer = clearTimeout, capacity = STORAGE_CAPACITY } = {}) {
  const tab = randomId();
  let rev = 0, pending = null, timer = null, conflict = false, lastError = null;
  let last = null; // the last document scheduled, to write again when "keep mine" resolves a conflict
  let slot = 0; // the index of the key this tab saves to
  let kept = []; // the unreadable states found at load: never written over by this tab

  const key = () => slotKey(slot);
  const get = (k) => { try { return storage.getItem(k); } catch { return null; } };

  /** The record in this tab's slot, as far as its revision and tab go (null: none or unreadable). */
  function stored() {
    const raw = get(key());
    if (raw == null) return null;
    try {
      const r = JSON.parse(raw);
      return r && typeof r === 'object' ? r : { rev: 0 };
    } catch { return { rev: 0, unreadable: true }; }
  }

  /**
   * The saved document: { doc, rev, savedAt, kept } (doc null when nothing readable was saved).
   * kept: [{ key, raw, error, status, backedUp, newer, earlier }] for every state that could not
   * be read in full: its raw text is in storage under `key` (a backup key when backedUp; earlier:
   * a copy made at an earlier boot, still there).
   */
  function load() {
    kept = [];
    let found = null, firstEmpty = -1;
    const partials = [];
    for (let i = 0; i < MAX_SLOTS; i++) {
      const k = slotKey(i), raw = get(k);
      if (raw == null) { if (firstEmpty < 0) firstEmpty = i; continue; }
      const r = readRecord(raw);
      if (r.status === 'ok') { if (!found) found = { i, ...r }; continue; }
      // A state this tab cannot read in full: copy it to a backup key (then its slot is free), or
      // when the copy does not fit, leave it where it is. Either way it is never written over.
      const backupKey = `${BACKUP_PREFIX}${now()}${i ? `-${i + 1}` : ''}`;
      let backedUp = false;
      try { storage.setItem(backupKey, raw); backedUp = storage.getItem(backupKey) === raw; } catch { /* no room for a copy */ }
      if (backedUp) { try { storage.removeItem(k); if (firstEmpty < 0 || i < firstEmpty) firstEmpty = i; } catch { backedUp = false; } }
      const entry = { key: backedUp ? backupKey : k, raw, error: r.error, status: r.status, backedUp, newer: r.error?.kind === 'newer' };
      kept.push(entry);
      if (r.status === 'partial') partials.push({ i, r, entry });
    }
    // Copies kept at an earlier boot are reported again (until deleted): they take room in storage.
    for (const k of listKeys()) {
      if (!k.startsWith(BACKUP_PREFIX) || kept.some((e) => e.key === k)) continue;
      const raw = get(k);
      if (raw == null) continue;
      const r = readRecord(raw);
      kept.push({ key: k, raw, error: r.error ?? null, status: r.status, backedUp: true, earlier: true, newer: r.error?.kind === 'newer' });
    }
    // The first state kept aside is also given as { error, backupKey, raw } (backupKey null: in place).
    const first = kept.length ? { error: kept[0].error, backupKey: kept[0].backedUp ? kept[0].key : null, raw: kept[0].raw } : {};
    if (found) {
      slot = found.i; rev = found.rev; last = found.doc;
      return { doc: found.doc, rev, savedAt: found.savedAt, kept, ...first };
    }
    slot = firstEmpty >= 0 ? firstEmpty : MAX_SLOTS; // every slot taken: saving fails with a message
    rev = 0;
    // Nothing read in full: a partly read drawing is shown (its original is kept, see above).
    const partial = partials[0];
    if (partial) { last = partial.r.doc; return { doc: partial.r.doc, rev: 0, savedAt: null, kept, partial: true, ...first }; }
    return { doc: null, kept, ...first };
  }

  function flush() {
    if (timer) { clearTimer(timer); timer = null; }
    if (!pending) return true;
    if (slot >= MAX_SLOTS) {
      lastError = new Error('every autosave slot holds a drawing this app cannot read');
      hooks.onError?.('slots', lastError);
      return false;
    }
    const s = stored();
    if (s && s.tab !== tab && safeRev(s.rev) > rev) {
      conflict = true;
      hooks.onConflict?.({ theirs: s });
      return false;
    }
    const record = { rev: rev + 1, tab, savedAt: now(), doc: pending };
    try {
      storage.setItem(key(), JSON.stringify(record));
    } catch (err) {
      lastError = err;
      hooks.onError?.(isQuota(err) ? 'quota' : 'write', err);
      return false;
    }
    rev = record.rev;
    pending = null;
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

  /** Another tab wrote (from the `storage` event, key = the key it wrote): is its revision newer? */
  function externalChange(changedKey = key()) {
    if (changedKey !== key()) return;
    const s = stored();
    if (s && s.tab !== tab && safeRev(s.rev) > rev) {
      conflict = true;
      hooks.onConflict?.({ theirs: s });
    }
  }

  /** Resolve a conflict: 'mine' overwrites the other tab's state; 'theirs' adopts it (returns its doc). */
  function resolve(choice) {
    const raw = get(key());
    const r = raw == null ? null : readRecord(raw);
    const s = stored();
    conflict = false;
    if (choice === 'theirs') {
      rev = Math.max(rev, safeRev(s?.rev));
      pending = null;
      return r && r.status !== 'bad' ? r.doc : null;
    }
    rev = Math.max(rev, safeRev(s?.rev));
    // Keep mine: write this tab's document even if it had nothing new since its last save.
    pending ??= last;
    flush();
    return null;
  }

  /** Every key in storage (none when it cannot be listed). */
  function listKeys() {
    const out = [];
    try {
      const count = storage.length;
      if (!Number.isInteger(count)) return out;
      for (let i = 0; i < count; i++) { const k = storage.key(i); if (k != null) out.push(k); }
    } catch { /* not listable */ }
    return out;
  }

  /** Characters used in storage by keys other than this tab's slot (0 when it cannot be listed). */
  function usedByOthers() {
    let n = 0;
    try {
      const count = storage.length;
      if (!Number.isInteger(count)) return 0;
      for (let i = 0; i < count; i++) {
        const k = storage.key(i);
        if (k == null || k === key()) continue;
        n += k.length + (storage.getItem(k)?.length ?? 0);
      }
    } catch { return 0; }
    return n;
  }

  /**
   * Whether a document can be autosaved here: { ok, chars, room } (characters of its record and
   * of the room left). A document over `room` is kept only by exporting it.
   */
  function fits(doc) {
    const chars = JSON.stringify({ rev: rev + 1, tab, savedAt: now(), doc }).length + key().length;
    const room = Math.max(0, capacity - usedByOthers());
    return { ok: chars <= room, chars, room };
  }

  return {
    tab, load, schedule, flush, externalChange, resolve, fits,
    get unsaved() { return pending !== null; },
    get conflict() { return conflict; },
    get lastError() { return lastError; },
    get rev() { return rev; },
    /** The key this tab saves to. */
    get key() { return key(); },
    get kept() { return kept.slice(); },
  };
}
