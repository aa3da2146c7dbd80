// Issue 20.1 in the browser: a valid chain of 10,000 nested nodes stored in autosave opens, shows
// in the Nodes panel (its deepest row selected and renamed with the mouse and keyboard), exports
// to SVG from the toolbar, autosaves and comes back after a reload. And a start that fails for
// any reason (here a stored drawing that breaks the canvas) offers the drawing as a download and a
// clean start that moves it aside, after which the app starts and offers it again.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { getDoc } from './util.js';
import { deepChainJson } from '../unit/editor/deep-chain.js';

const KEY = 'spline-studio:autosave';
let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-deep-')); });
after(async () => { await env?.close(); });

const record = (doc) => JSON.stringify({ rev: 3, tab: 'old', savedAt: 1, doc });

/** A page whose storage holds `raw` under the autosave key when the app starts again. */
async function bootWith(raw, { init } = {}) {
  const page = await env.open('', { init });
  await page.evaluate(([k, v]) => { localStorage.clear(); localStorage.setItem(k, v); }, [KEY, raw]);
  await page.reload();
  return page;
}

async function downloadVia(page, locator) {
  const [dl] = await Promise.all([page.waitForEvent('download'), locator.click()]);
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { name: dl.suggestedFilename(), text: await readFile(path, 'utf8') };
}

test('a 10,000-level node chain from autosave opens, shows, renames, exports SVG, autosaves and reloads', async () => {
  const page = await bootWith(record(deepChainJson()));
  // Started, or said it could not (what main did: "Maximum call stack size exceeded").
  await page.waitForFunction(() => window.app?.ready === true || /could not start/.test(document.body.textContent), null, { timeout: 120000 });
  assert.equal(await page.evaluate(() => window.app?.ready), true, await page.evaluate(() => document.body.textContent.match(/could not start.*/)?.[0]));
  // The panel fills its rows over a few frames (at most MAKE_PER_FRAME new rows a frame).
  await page.waitForFunction(() => document.querySelectorAll('#nodes-panel .node-row').length === 10_000, null, { timeout: 120000 });
  // The deepest row: in the panel (its indent bounded), selected and renamed for real.
  const deepest = page.locator('#nodes-panel .node-row[aria-label="Level 9999"] .name');
  await deepest.scrollIntoViewIfNeeded();
  const box = await deepest.boundingBox(), panel = await page.locator('#nodes-panel').boundingBox();
  assert.ok(box.x + box.width / 2 < panel.x + panel.width, `the deepest row's name is inside the panel (${box.x} in ${panel.x}+${panel.width})`);
  await deepest.click();
  await page.waitForFunction(() => window.app.getSelectedNode() === 'n9999');
  await page.keyboard.press('F2');
  const field = page.locator('input[aria-label="Node name"]');
  await field.fill('Deepest');
  await field.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes[9999].name === 'Deepest');
  // Saved for real: the status says so only once storage holds the edit.
  await page.waitForFunction(() => /Saved in this browser/.test(document.querySelector('#status').textContent), null, { timeout: 60000 });
  const stored = await page.evaluate((k) => JSON.parse(localStorage.getItem(k)).doc.scene.nodes[9999].name, KEY);
  assert.equal(stored, 'Deepest');

  // CSS locators by accessible name here: Playwright's role engine closes the page over 10,000 rows.
  const svg = await downloadVia(page, page.locator('button[aria-label="Export SVG"]'));
  assert.match(svg.name, /\.svg$/);
  assert.equal((svg.text.match(/<path /g) ?? []).length, 10, 'every curve of the chain');
  assert.equal((svg.text.match(/<g[ >]/g) ?? []).length, (svg.text.match(/<\/g>/g) ?? []).length);
  // The browser's own parser reads it (it refuses thousands of nested groups).
  const parsed = await page.evaluate((t) => {
    const d = new DOMParser().parseFromString(t, 'image/svg+xml');
    return { error: d.querySelector('parsererror')?.textContent ?? null, paths: d.querySelectorAll('path').length };
  }, svg.text);
  assert.deepEqual(parsed, { error: null, paths: 10 });
  assert.deepEqual(page.errors, []);

  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true, null, { timeout: 120000 });
  const doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length, 10_000);
  assert.equal(doc.scene.nodes[9999].name, 'Deepest');
  assert.equal(doc.scene.nodes[9999].parent, 'n9998');
  assert.deepEqual(page.errors, []);
});

// A stored drawing marked "Poison" breaks every canvas before the app starts (any fault at start
// would do): the start fails with its reason, and what the user can do is offered.
const poison = () => {
  if ((localStorage.getItem('spline-studio:autosave') ?? '').includes('Poison')) {
    HTMLCanvasElement.prototype.getContext = () => { throw new Error('poisoned canvas'); };
  }
};

test('a start that fails offers the stored drawing as a download and a clean start that keeps it aside', async () => {
  const mine = { format: 'spline-studio', version: 3, curves: [{ id: 'c1', name: 'Poison', type: 'bezier', keys: [{ p: [0, 0] }, { p: [100, 40] }] }] };
  const page = await bootWith(record(mine), { init: poison });
  const dialog = page.getByRole('alertdialog', { name: 'Spline Studio could not start' });
  await dialog.waitFor({ timeout: 60000 });
  assert.match(await dialog.textContent(), /poisoned canvas/);
  assert.match(await dialog.textContent(), /Your drawing is kept in this browser/);
  const dl = await downloadVia(page, dialog.getByRole('button', { name: 'Download the saved drawing' }));
  assert.deepEqual(JSON.parse(dl.text), mine, 'the document itself, to import again');

  await dialog.getByRole('button', { name: 'Start clean' }).click();
  await page.waitForFunction(() => window.app?.ready === true, null, { timeout: 60000 });
  // Moved aside, not lost: the start offers it again.
  const kept = await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('spline-studio:backup:')).map((k) => localStorage.getItem(k)));
  assert.equal(kept.length, 1);
  assert.deepEqual(JSON.parse(kept[0]).doc, mine);
  await page.locator('.toast').filter({ hasText: /kept aside in this browser earlier/ }).waitFor();
  const errors = page.errors.filter((e) => !/poisoned canvas/.test(e));
  assert.deepEqual(errors, []);
});
