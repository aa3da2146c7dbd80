// A start that failed, for any reason (a module that did not load, a stored drawing that breaks a
// panel, a bug): say why, and never leave the user stuck with their work locked in storage. The
// page offers each stored drawing as a download and a clean start, which first moves the stored
// drawings aside to backup keys (the next start then offers them with Open, Download and Delete,
// storage.js) so that starting clean never loses them. With no room for the copy, the clean
// start asks to delete them, after a download, in words. Plain DOM: nothing else may have loaded.
import { AUTOSAVE_KEY, BACKUP_PREFIX } from '../doc/storage.js';

/** The stored autosave slots, and with `backups` the copies kept aside: [{ key, raw }] (none when storage cannot be read). */
function storedDrawings(storage, backups = false) {
  const out = [];
  try {
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (key === AUTOSAVE_KEY || key?.startsWith(`${AUTOSAVE_KEY}:`) || (backups && key?.startsWith(BACKUP_PREFIX))) out.push({ key, raw: storage.getItem(key) ?? '' });
    }
  } catch { /* storage unavailable */ }
  return out.sort((a, b) => (a.key < b.key ? -1 : 1));
}

/** The document of a stored record as JSON text to import again (the raw text when it does not parse). */
function documentText(raw) {
  try {
    const r = JSON.parse(raw);
    if (r && typeof r === 'object' && r.doc && typeof r.doc === 'object') return JSON.stringify(r.doc);
  } catch { /* unreadable: the raw text is what there is */ }
  return raw;
}

function save(text, filename) {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = Object.assign(document.createElement('a'), { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * Moves every stored drawing to a backup key: true when all were moved (each copy read back
 * before its slot is removed), false when one did not fit (what was moved stays moved).
 */
export function moveStoredAside(storage, now = Date.now()) {
  for (const [i, { key, raw }] of storedDrawings(storage).entries()) {
    const backup = `${BACKUP_PREFIX}${now}-start-${i + 1}`;
    try {
      storage.setItem(backup, raw);
      if (storage.getItem(backup) !== raw) return false;
      storage.removeItem(key);
    } catch { return false; }
  }
  return true;
}

/** Shows the failure over whatever the page holds (once; a second failure only adds its reason). */
export function showStartFailure(err, storage = safeStorage(), { reload = () => location.reload() } = {}) {
  console.error(err);
  const reason = String(err?.message ?? err ?? 'unknown error');
  const old = document.getElementById('start-failure');
  if (old) { old.querySelector('.why').textContent += `; ${reason}`; return old; }
  const box = document.createElement('section');
  box.id = 'start-failure';
  box.className = 'start-failure';
  box.setAttribute('role', 'alertdialog');
  box.setAttribute('aria-labelledby', 'start-failure-title');
  const h = (tag, text, cls) => Object.assign(document.createElement(tag), { textContent: text, ...(cls ? { className: cls } : {}) });
  const title = h('h2', 'Spline Studio could not start');
  title.id = 'start-failure-title';
  const why = h('p', reason, 'why');
  const stored = storage ? storedDrawings(storage, true) : []; // a clean start that failed again still offers what it moved aside
  const chars = stored.reduce((n, s) => n + s.raw.length, 0);
  const text = h('p', stored.length
    ? `Your drawing is kept in this browser (${stored.length > 1 ? `${stored.length} drawings, ` : ''}${chars.toLocaleString('en')} characters). Download it to keep a copy, or start clean: the stored drawing is moved aside, and offered again after the start.`
    : 'No drawing is stored in this browser. Start clean to try again.');
  const row = document.createElement('div');
  row.className = 'actions';
  const button = (label, fn) => { const b = h('button', label); b.type = 'button'; b.addEventListener('click', fn); row.append(b); return b; };
  stored.forEach((s, i) => button(stored.length > 1 ? `Download saved drawing ${i + 1}` : 'Download the saved drawing', () => save(documentText(s.raw), `spline-studio-saved-drawing${i ? `-${i + 1}` : ''}.json`)));
  const clean = button('Start clean', () => {
    if (!storage || moveStoredAside(storage)) { reload(); return; }
    // No room to keep a copy: the only clean start deletes it, so ask in words first.
    text.textContent = 'There is no room in this browser to keep a copy of the stored drawing aside. Download it first; then Delete it and start clean removes it from this browser for good.';
    clean.remove();
    button('Delete it and start clean', () => {
      for (const s of storedDrawings(storage)) { try { storage.removeItem(s.key); } catch { /* gone */ } }
      reload();
    }).classList.add('danger');
  });
  box.append(title, why, text, row);
  document.body.append(box);
  row.querySelector('button')?.focus();
  return box;
}

function safeStorage() {
  try { return window.localStorage; } catch { return null; }
}
