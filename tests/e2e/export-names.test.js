// The document's name (issue 15, defect 16): set from the opened example or file, shown in the
// toolbar and the title bar, renamed with the mouse or F2 (Enter commits, Esc cancels, one undo
// step), kept in the document, and every export (PNG, SVG, JSON, video, frames, Lottie, animated
// SVG) downloads under it. Real mouse and keyboard; the suggested names of the real downloads.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-names-')); });
after(async () => { await env?.close(); });

const nameButton = (page) => page.getByRole('button', { name: /^Document name/ });

/** The suggested name of the download that `act` starts. */
async function downloadName(page, act) {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 120000 }), act()]);
  return dl.suggestedFilename();
}
const button = (page, name) => () => page.getByRole('button', { name, exact: true }).click();
const menuItem = (page, name) => async () => {
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name }).click();
};
/** Video and frames: the settings dialog, then its Export button. */
const animExport = (page, name) => async () => {
  await menuItem(page, name)();
  const dialog = page.locator('dialog.export-dialog');
  await dialog.waitFor({ state: 'visible' });
  await dialog.getByRole('button', { name }).click();
};

/** A small animated document (2 frames of 64 x 64), quick to export as video and frames. */
const tiny = (extra = {}) => ({
  format: 'spline-studio', version: 2, ...extra,
  curves: [{ id: 'c1', type: 'bezier', keys: [{ p: [10, 10] }, { p: [50, 40] }], style: { stroke: '#000000', fill: 'none', width: 2 } }],
  scene: { width: 64, height: 64, nodes: [{ id: 'n1', name: 'N', curves: ['c1'] }] },
  animation: { duration: 0.2, fps: 5, tracks: [{ id: 't1', node: 'n1', channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 0.2, value: 10 }] }] },
});

test('an opened example names the document, the toolbar, the title and every export after it', async () => {
  const page = await env.open();
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction(() => window.app.getDocument().name === 'fish');
  await page.evaluate(() => window.app.pause());
  assert.equal(await nameButton(page).textContent(), 'fish');
  assert.equal(await page.title(), 'fish — Spline Studio');
  assert.equal(await downloadName(page, button(page, 'Export PNG')), 'fish.png');
  assert.equal(await downloadName(page, button(page, 'Export SVG')), 'fish.svg');
  assert.equal(await downloadName(page, button(page, 'Export JSON')), 'fish.spline.json');
  assert.equal(await downloadName(page, menuItem(page, 'Export Lottie')), 'fish.lottie.json');
  assert.equal(await downloadName(page, menuItem(page, 'Export animated SVG')), 'fish.animated.svg');
  assert.deepEqual(page.errors, []);
});

test('an opened "koi pond.spline.json" exports "koi pond.*" (video and frames too, not "animation"); a name inside the file wins', async () => {
  const page = await env.open();
  const path = join(dir, 'koi pond.spline.json');
  await writeFile(path, JSON.stringify(tiny()));
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
  await page.waitForFunction(() => window.app.getDocument().name === 'koi pond');
  assert.equal(await page.title(), 'koi pond — Spline Studio');
  assert.equal(await downloadName(page, animExport(page, 'Export video')), 'koi pond.webm');
  await page.waitForFunction(() => !document.querySelector('dialog[open]'));
  assert.equal(await downloadName(page, animExport(page, 'Export frames')), 'koi pond.zip');
  await page.waitForFunction(() => !document.querySelector('dialog[open]'));
  assert.equal(await downloadName(page, menuItem(page, 'Export Lottie')), 'koi pond.lottie.json');
  // The exported JSON carries the name: opened again under another file name, it keeps it.
  const other = join(dir, 'copy.spline.json');
  await writeFile(other, JSON.stringify(await getDoc(page)));
  const [chooser2] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser2.setFiles(other);
  await page.waitForFunction(() => document.querySelector('.toast')?.textContent.includes('Opened copy.spline.json'));
  assert.equal((await getDoc(page)).name, 'koi pond');
  assert.equal(await downloadName(page, button(page, 'Export PNG')), 'koi pond.png');
  assert.deepEqual(page.errors, []);
});

test('rename in the toolbar: click, type, Enter (one undo step); F2 then Esc cancels; exports follow', async () => {
  const page = await env.open();
  await page.evaluate((d) => window.app.loadDocument(d), tiny({ name: 'first' }));
  await page.waitForFunction(() => document.title === 'first — Spline Studio');
  await nameButton(page).click();
  const field = page.getByRole('textbox', { name: 'Document name' });
  await field.waitFor();
  assert.equal(await field.inputValue(), 'first');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('Sea bream');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().name === 'Sea bream');
  assert.equal(await nameButton(page).textContent(), 'Sea bream');
  assert.equal(await page.title(), 'Sea bream — Spline Studio');
  assert.equal(await downloadName(page, button(page, 'Export SVG')), 'Sea bream.svg');
  // F2 on the focused name, typing, then Esc: nothing changes.
  await nameButton(page).focus();
  await page.keyboard.press('F2');
  await field.waitFor();
  await page.keyboard.type('Nope');
  await page.keyboard.press('Escape');
  await nameButton(page).waitFor();
  assert.equal((await getDoc(page)).name, 'Sea bream');
  // One undo step takes the rename back (keys typed into the field were not shortcuts: the curve is still there).
  assert.equal((await getDoc(page)).curves.length, 1);
  await page.locator('#stage').focus();
  await page.keyboard.press('Control+Z');
  await page.waitForFunction(() => window.app.getDocument().name === 'first');
  assert.equal(await page.title(), 'first — Spline Studio');
  // An empty name is refused with a message.
  await nameButton(page).click();
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Enter');
  await page.locator('.toast', { hasText: 'keeps its name' }).waitFor();
  assert.equal((await getDoc(page)).name, 'first');
  assert.deepEqual(page.errors, []);
});

test('a new document is unnamed: "drawing" in the toolbar, the title and its exports', async () => {
  const page = await env.open();
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Discard and start new' }).click();
  await page.waitForFunction(() => window.app.getDocument().curves.length === 0);
  assert.equal((await getDoc(page)).name, undefined);
  assert.equal(await nameButton(page).textContent(), 'drawing');
  assert.equal(await page.title(), 'drawing — Spline Studio');
  assert.equal(await downloadName(page, button(page, 'Export JSON')), 'drawing.spline.json');
  assert.equal(await downloadName(page, menuItem(page, 'Export animated SVG')), 'drawing.animated.svg');
  assert.deepEqual(page.errors, []);
});
