// Autosave faults (issue 10, "Nothing lost"): saved states the app cannot read are kept, offered
// as a download and never overwritten; full storage warns, asks before leaving and still exports;
// closing the tab right after an edit loses nothing; an older tab never overwrites newer work;
// a document too large for browser storage is said to be when it is imported.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup, WAIT_MS } from './harness.js';
import { getDoc, loadCurves, clickWorld, nextFrame } from './util.js';
import { VERSION } from '../../src/doc/restore.js';

const KEY = 'spline-studio:autosave';
let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-autosave-')); });
after(async () => { await env?.close(); });

// A document of this version (an older one is migrated, and what migration drops is not a loss).
const good = (x = 0) => ({ format: 'spline-studio', version: VERSION, curves: [{ id: 'c1', name: 'Mine', type: 'bezier', closed: false, keys: [{ p: [x, 0] }, { p: [x + 100, 40] }] }] });
const record = (doc, extra = {}) => JSON.stringify({ rev: 3, tab: 'old', savedAt: 1, doc, ...extra });
const storedKeys = (page) => page.evaluate(() => Object.fromEntries(Object.keys(localStorage).filter((k) => k.startsWith('spline-studio:autosave') || k.startsWith('spline-studio:backup:')).map((k) => [k, localStorage.getItem(k)])));

/**
 * A fresh page whose storage holds `raw` under the autosave key, and nothing else, when the app
 * boots. The storage is set from a page of the server's origin that is not the app: an app page
 * reloaded within 150 ms of its boot writes its view on the way out (pagehide), which put the
 * example's framing into the storage set up here; the drawing then opened with world (50, 20)
 * under the other tab's conflict warning, where nudge() clicked the warning instead of the curve.
 */
async function bootWith(raw) {
  const page = await env.openBare('bench/anim.html'); // the harness's bare page: no app, no scripts
  await page.evaluate(([k, v]) => { localStorage.clear(); localStorage.setItem(k, v); }, [KEY, raw]);
  await page.goto(env.url);
  await page.waitForFunction(() => window.app?.ready === true, null, { timeout: 2 * WAIT_MS });
  return page;
}

async function downloadVia(page, locator) {
  const [dl] = await Promise.all([page.waitForEvent('download'), locator.click()]);
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { path, name: dl.suggestedFilename(), text: await readFile(path, 'utf8') };
}

/** Nudge the curve with the keyboard (a real edit), and wait until it is saved (or fails). */
async function nudge(page, at = [50, 20]) {
  await clickWorld(page, at);
  await page.keyboard.press('ArrowDown');
}

const UNREADABLE = [
  ['truncated JSON', () => record(good()).slice(0, 70), /not valid JSON/],
  ['NaN coordinates', () => record(good()).replace('[0,0]', '[NaN,0]'), /not valid JSON/],
  ['version 999', () => record({ ...good(), version: 999 }), /newer version of Spline Studio \(version 999\)/],
  ['over the curve limit', () => record({ format: 'spline-studio', version: 2, curves: Array.from({ length: 10001 }, (_, i) => ({ id: `c${i}`, type: 'bezier', keys: [{ p: [i, 0] }, { p: [i, 1] }] })) }), /10[, ]?000|limit|at most/i],
];

for (const [what, make, reason] of UNREADABLE) {
  test(`a saved state with ${what} boots with a notice, is kept and offered as a download`, async () => {
    const raw = make();
    const page = await bootWith(raw);
    const alert = page.getByRole('alert').filter({ hasText: /Your saved drawing could not be read/ });
    await alert.waitFor();
    const text = await alert.textContent();
    assert.match(text, reason);
    assert.match(text, /kept/);
    assert.ok((await getDoc(page)).curves.length > 0, 'the example is shown');
    // The raw record is kept somewhere in storage, and offered as a .json download.
    const kept = Object.values(await storedKeys(page));
    assert.ok(kept.includes(raw), 'the raw record is in storage');
    const dl = await downloadVia(page, alert.getByRole('button', { name: 'Download it' }));
    assert.match(dl.name, /\.json$/);
    assert.equal(dl.text, raw);
    // An edit is saved without writing over it.
    await loadCurves(page, good(0).curves);
    await nudge(page);
    await page.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
    assert.ok(Object.values(await storedKeys(page)).includes(raw), 'still kept after a save');
    // At the next boot it is still reported (it takes room), with its download.
    await page.reload();
    await page.waitForFunction(() => window.app?.ready === true);
    const again = page.locator('.toast').filter({ hasText: /saved drawing .*(is kept in this browser|kept aside)/ });
    await again.waitFor();
    assert.equal((await downloadVia(page, again.getByRole('button', { name: 'Download it' }))).text, raw);
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
}

test('the issue 10 case: a 3.9 M-character newer-version state too big to copy stays in place; new work goes beside it and reopens', async () => {
  const big = { ...good(), version: 999, curves: Array.from({ length: 20 }, (_, i) => ({ ...good().curves[0], id: `b${i}`, name: 'n'.repeat(195_000) })) };
  const raw = record(big);
  assert.ok(raw.length > 3_900_000);
  const page = await bootWith(raw);
  const alert = page.getByRole('alert').filter({ hasText: /could not be read \(made by a newer version/ });
  await alert.waitFor();
  assert.match(await alert.textContent(), /It is kept and will not be overwritten: Download it/);
  await loadCurves(page, good(0).curves);
  await nudge(page);
  await page.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  const edited = await getDoc(page);
  const keys = await storedKeys(page);
  assert.equal(keys[KEY], raw, 'the unreadable state is where it was');
  assert.ok(keys[`${KEY}:2`], 'the new work is in the next slot');
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  assert.deepEqual(await getDoc(page), edited, 'the new work opens');
  const again = page.getByRole('alert').filter({ hasText: /newer version/ });
  await again.waitFor();
  assert.equal((await storedKeys(page))[KEY], raw);
  // Delete it… (asked first) frees its room; the new work still opens, with no notice.
  await again.getByRole('button', { name: 'Delete it…' }).click();
  await page.getByRole('dialog').getByRole('button', { name: 'Delete it', exact: true }).click();
  assert.equal((await storedKeys(page))[KEY], undefined);
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  assert.deepEqual(await getDoc(page), edited);
  assert.equal(await page.getByRole('alert').filter({ hasText: /saved drawing/ }).count(), 0);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a __proto__ key: the drawing opens with a notice that it was read in part, and the original is kept', async () => {
  const raw = record(good(5)).replace('{"format"', '{"__proto__":{"curves":[]},"format"');
  const page = await bootWith(raw);
  const alert = page.getByRole('alert').filter({ hasText: /only part of it could be read \(__proto__ was left out\)/ });
  await alert.waitFor();
  assert.equal((await getDoc(page)).curves[0].name, 'Mine', 'what could be read is shown');
  assert.equal(await page.evaluate(() => ({}).curves), undefined, 'no prototype was touched');
  const dl = await downloadVia(page, alert.getByRole('button', { name: 'Download it' }));
  assert.equal(dl.text, raw);
  assert.ok(Object.values(await storedKeys(page)).includes(raw));
  await page.context().close();
});

test('a stored revision of 1e308: a stale tab is told and cannot overwrite the newer save', async () => {
  const a = await bootWith(record(good(0), { rev: 1e308 }));
  const b = await env.open('', { context: a.context() });
  assert.deepEqual((await getDoc(b)).curves[0].keys[0].p, [0, 0]);
  await nudge(a);
  await a.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  const saved = JSON.parse(await a.evaluate((k) => localStorage.getItem(k), KEY));
  assert.ok(Number.isSafeInteger(saved.rev));
  // The other tab learns of it at once (the storage event), before it edits anything.
  const warning = b.locator('#save-warning');
  await warning.filter({ hasText: /^This drawing was changed in another tab \(this tab shows an older version\)/ }).waitFor();
  await nudge(b, [96, 38.4]); // the curve's far end: the warning covers the top of the view
  // The edit is handled (the status says it is not saved), and the save it would make is tried
  // now (what the debounce timer would do); it is refused.
  await b.waitForFunction(() => document.querySelector('#status').textContent.includes('Not saved: changed in another tab'));
  assert.equal(await b.evaluate(() => window.app.flushAutosave()), false, 'the stale tab\'s save is refused');
  assert.deepEqual(JSON.parse(await b.evaluate((k) => localStorage.getItem(k), KEY)).doc, saved.doc, 'the stale tab did not overwrite');
  // Reload the newer version: the other tab's document, and saving goes on.
  await warning.getByRole('button', { name: 'Reload the newer version' }).click();
  assert.deepEqual(await getDoc(b), saved.doc);
  assert.equal(await warning.isVisible(), false);
  await a.context().close();
});

test('two tabs on one stored document: the older tab never silently overwrites; Keep mine is a choice', async () => {
  const a = await env.open();
  await loadCurves(a, good(0).curves);
  await a.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  const b = await env.open('', { context: a.context() });
  assert.deepEqual((await getDoc(b)).curves, (await getDoc(a)).curves);
  await nudge(b);
  await b.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  const newer = await b.evaluate((k) => localStorage.getItem(k), KEY);
  await a.locator('#save-warning').filter({ hasText: /changed in another tab/ }).waitFor();
  assert.match(await a.locator('#status').textContent(), /Saving paused: changed in another tab/);
  await nudge(a); await nudge(a);
  assert.match(await a.locator('#status').textContent(), /Not saved: changed in another tab/);
  await a.locator('#save-warning').filter({ hasText: /^Not saved: this drawing was changed in another tab/ }).waitFor();
  await a.evaluate(() => window.app.flushAutosave());
  assert.equal(await a.evaluate((k) => localStorage.getItem(k), KEY), newer);
  await a.locator('#save-warning').getByRole('button', { name: 'Keep mine' }).click();
  await a.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  assert.deepEqual(JSON.parse(await a.evaluate((k) => localStorage.getItem(k), KEY)).doc, await getDoc(a));
  // Now b is the older one, and is told.
  await b.locator('#save-warning').filter({ hasText: /changed in another tab/ }).waitFor();
  await a.context().close();
});

// The autosave writes 300 ms after the last edit (the only 300 ms timer of the app: storage.js).
// In this page such timers are held, never run by themselves: the tab is then surely closed
// while the save is still pending, on any machine, instead of racing the 300 ms with round trips.
const HOLD_DEBOUNCED_SAVE = () => {
  const plain = window.setTimeout;
  window.setTimeout = function (fn, ms, ...rest) { return ms === 300 ? plain.call(window, () => {}, 2 ** 31 - 1) : plain.call(window, fn, ms, ...rest); };
};

test('closing the tab right after the last edit, before its save has run, loses nothing', async () => {
  const a = await env.open('', { init: HOLD_DEBOUNCED_SAVE });
  await loadCurves(a, good(0).curves);
  assert.equal(await a.evaluate(() => window.app.flushAutosave()), true, 'saved (what the debounce would do)');
  const ctx = a.context();
  await nudge(a);
  await a.keyboard.press('Shift+ArrowRight');
  // One round trip reads both, so the status is the one of the document read.
  const { edited, status } = await a.evaluate(() => ({ edited: window.app.getDocument(), status: document.querySelector('#status').textContent }));
  assert.match(status, /Saving/, 'the save of the last edit has not run yet');
  assert.notDeepEqual(JSON.parse(await a.evaluate((k) => localStorage.getItem(k), KEY)).doc, edited, 'what is stored is older than the edit');
  await a.close();
  const b = await env.open('', { context: ctx });
  assert.deepEqual(await getDoc(b), edited);
  await b.close();
});

/** Fill localStorage so that no more than about `room` characters fit. */
const fillStorage = (page, room = 200) => page.evaluate((room) => {
  let lo = 0, hi = 6e6;
  localStorage.removeItem('filler');
  while (hi - lo > 64) {
    const mid = Math.floor((lo + hi) / 2);
    try { localStorage.setItem('filler', 'f'.repeat(mid)); lo = mid; } catch { hi = mid; }
  }
  localStorage.setItem('filler', 'f'.repeat(Math.max(0, lo - room)));
}, room);

test('full storage: editing goes on, a persistent warning says so, leaving asks, Export JSON re-imports identically', async () => {
  const page = await env.open();
  await loadCurves(page, good(0).curves);
  await page.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  await page.evaluate((k) => localStorage.removeItem(k), KEY);
  await fillStorage(page, 100);
  await nudge(page);
  const warning = page.locator('#save-warning');
  await warning.filter({ hasText: 'Not saved: storage is full — Export now' }).waitFor();
  assert.equal(await warning.isVisible(), true);
  // Editing goes on, and the warning stays.
  const before = await getDoc(page);
  await page.keyboard.press('ArrowRight');
  assert.notDeepEqual(await getDoc(page), before);
  // The save of that edit is tried now (what the debounce timer would do), and fails.
  assert.equal(await page.evaluate(() => window.app.flushAutosave()), false, 'the save of the edit fails');
  assert.equal(await warning.isVisible(), true);
  assert.match(await page.locator('#status').textContent(), /Not saved/);
  // Export still works and re-imports identically in a fresh page.
  const doc = await getDoc(page);
  const dl = await downloadVia(page, warning.getByRole('button', { name: 'Export JSON' }));
  const fresh = await env.open();
  const [chooser] = await Promise.all([fresh.waitForEvent('filechooser'), fresh.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(dl.path);
  await fresh.waitForFunction((n) => window.app.getDocument().curves.length === n && window.app.getDocument().curves[0].name === 'Mine', doc.curves.length);
  // The same document, named after the file it was opened from (it had no name: issue 15.16).
  assert.deepEqual(await getDoc(fresh), { ...doc, name: dl.path.replace(/^.*\//, '').replace(/\.spline\.json$/, '') });
  // Leaving asks first (beforeunload).
  const dialog = page.waitForEvent('dialog', { timeout: 30000 });
  await page.close({ runBeforeUnload: true });
  const asked = await dialog;
  assert.equal(asked.type(), 'beforeunload');
  await asked.dismiss();
  // Room again: the next edit saves and the warning goes.
  await page.evaluate(() => localStorage.removeItem('filler'));
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved in this browser'));
  assert.equal(await warning.isVisible(), false);
  assert.deepEqual(page.errors, []);
  await page.context().close(); await fresh.context().close();
});

test('a document too large for browser storage is said to be when it is imported', async () => {
  const page = await env.open();
  const curves = Array.from({ length: 2000 }, (_, i) => ({ id: `c${i}`, name: `curve ${i}`, type: 'bezier', keys: Array.from({ length: 40 }, (_, j) => ({ p: [i + 0.123456789, j + 0.987654321], in: [-1.5, 0.25], out: [1.5, -0.25] })) }));
  const text = JSON.stringify({ format: 'spline-studio', version: 2, curves });
  assert.ok(text.length > 5.3e6, `${text.length} characters`);
  const path = join(dir, 'huge.json');
  await writeFile(path, text);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
  await page.locator('.toast').filter({ hasText: /too large to be saved in this browser/ }).waitFor({ timeout: 30000 });
  assert.equal((await getDoc(page)).curves.length, 2000);
  await page.locator('#save-warning').filter({ hasText: /too large for browser storage/ }).waitFor({ timeout: 30000 });
});

test('no false alarm: every example, edited in several ways, reopens in full and without a notice', async () => {
  const page = await env.open();
  for (const name of ['welcome', 'fish', 'ball', 'word', 'letters', 'bases', 'cat']) {
    await page.selectOption('#examples', name);
    await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name);
    await page.evaluate(() => window.app.pause());
    // Edits of several kinds: a nudge of a key, a joint, a duplicate, a node, a key of the animation.
    const c = (await getDoc(page)).curves[0];
    await page.evaluate((id) => window.app.select(id, [0]), c.id);
    await page.locator('#stage').focus();
    await page.keyboard.press('ArrowRight');
    await page.evaluate((id) => window.app.select(id, []), c.id);
    await page.keyboard.press('Control+d');
    await page.keyboard.press('Control+g');
    await page.keyboard.press('k');
    await page.evaluate(() => window.app.flushAutosave());
    const doc = await getDoc(page);
    const raw = await page.evaluate((k) => localStorage.getItem(k), KEY);
    const verdict = await page.evaluate(async (r) => { const { readRecord } = await import('/src/doc/storage.js'); const v = readRecord(r); return { status: v.status, error: v.error?.message ?? null }; }, raw);
    assert.deepEqual(verdict, { status: 'ok', error: null }, name);
    assert.deepEqual(JSON.parse(raw).doc, doc, `${name}: saved as shown`);
  }
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  // The notices about saved states are shown during boot, before app.ready; a frame later the page
  // has drawn them.
  await nextFrame(page);
  assert.equal(await page.getByRole('alert').filter({ hasText: /saved drawing/ }).count(), 0);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
