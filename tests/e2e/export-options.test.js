// The export options dialog with the real mouse and keyboard: files named after the opened file,
// Page = the scene rectangle, PNG at 2x and 3x (pixel sizes read from the file), a transparent
// background (alpha 0 away from the shapes), Selection = only the selected curve's box, the
// choices remembered, a scale past 16384 px refused with a message, Esc cancelling.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { clickWorld } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'export-options-')); });
after(async () => { await env?.close(); });

const square = (id, x, y, s, fill) => ({
  id, name: id, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: 'none', fill, width: 0 },
});
// A 400 x 300 page: a red square near its top left, a blue one lower right.
const DOC = {
  format: 'spline-studio', version: 2,
  curves: [square('red', 20, 20, 60, '#ff0000'), square('blue', 200, 150, 100, '#0000ff')],
  scene: { width: 400, height: 300, background: '#ffffff', nodes: [] },
};

async function openCat() {
  const page = await env.open();
  const path = join(dir, 'cat.spline.json');
  await writeFile(path, JSON.stringify(DOC));
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
  await page.waitForFunction(() => window.app.getDocument().curves.length === 2 && window.app.getDocument().scene.width === 400);
  return page;
}

const dialog = (page) => page.locator('dialog.export-options-dialog');
async function openOptions(page) {
  await page.getByRole('button', { name: 'Export options', exact: true }).click();
  await dialog(page).waitFor({ state: 'visible' });
}
const choose = (page, text) => dialog(page).locator('label', { hasText: text }).click();

/** Press (a key or a click) and take the download: { name, bytes }. */
async function take(page, press) {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 60000 }), press()]);
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { name: dl.suggestedFilename(), bytes: await readFile(path) };
}

/** Decode a PNG in the page: its size and the RGBA of the given pixels. */
const decode = (page, bytes, points = []) => page.evaluate(async ({ b64, points }) => {
  const img = new Image();
  img.src = `data:image/png;base64,${b64}`;
  await img.decode();
  const c = document.createElement('canvas');
  c.width = img.width; c.height = img.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(img, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let red = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] < 60 && d[i + 2] < 60 && d[i + 3] > 200) red++;
  return { w: img.width, h: img.height, red, at: points.map(([x, y]) => [...d.subarray((y * c.width + x) * 4, (y * c.width + x) * 4 + 4)]) };
}, { b64: bytes.toString('base64'), points });

test('Page PNG is the scene at 2x and then 3x, named after the opened file; the choices are remembered', async () => {
  const page = await openCat();
  await openOptions(page);
  await choose(page, 'PNG');
  await choose(page, 'Page');
  await dialog(page).getByRole('button', { name: '2x', exact: true }).click();
  assert.match(await dialog(page).locator('.size').textContent(), /^800 × 600 px$/);
  assert.equal(await dialog(page).locator('.file').textContent(), 'File: cat.png');
  const two = await take(page, () => dialog(page).getByRole('button', { name: 'Export', exact: true }).click());
  assert.equal(two.name, 'cat.png');
  // Page units (50, 50) are in the red square, (150, 100) on the white page.
  const a = await decode(page, two.bytes, [[100, 100], [300, 200]]);
  assert.deepEqual([a.w, a.h], [800, 600], 'the 400 x 300 page at 2 pixels per unit');
  assert.deepEqual(a.at[0], [255, 0, 0, 255]);
  assert.deepEqual(a.at[1], [255, 255, 255, 255], 'an opaque white background');
  assert.equal(await dialog(page).isVisible(), false, 'the dialog closed');

  // Reopened: PNG and 2x are remembered; a typed 3 and Enter export at 3x.
  await openOptions(page);
  assert.equal(await dialog(page).getByRole('radio', { name: 'PNG' }).isChecked(), true);
  assert.equal(await dialog(page).locator('input.scale').inputValue(), '2');
  await dialog(page).locator('input.scale').click({ clickCount: 3 });
  await page.keyboard.type('3');
  assert.match(await dialog(page).locator('.size').textContent(), /^1200 × 900 px$/);
  const three = await take(page, () => page.keyboard.press('Enter'));
  assert.equal(three.name, 'cat.png');
  const b = await decode(page, three.bytes);
  assert.deepEqual([b.w, b.h], [1200, 900]);
  // After a reload, too (localStorage).
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  await openOptions(page);
  assert.equal(await dialog(page).locator('input.scale').inputValue(), '3');
  await page.keyboard.press('Escape');
  assert.equal(await dialog(page).isVisible(), false, 'Esc closes the dialog');
  assert.deepEqual(page.errors, []);
});

test('a transparent PNG has alpha 0 away from the shapes; Page SVG is the scene rect without a background rect', async () => {
  const page = await openCat();
  await openOptions(page);
  await choose(page, 'PNG');
  await dialog(page).getByRole('button', { name: '1x', exact: true }).click();
  await choose(page, 'Transparent background');
  const png = await take(page, () => page.keyboard.press('Enter'));
  const r = await decode(page, png.bytes, [[150, 100], [5, 5], [395, 295], [50, 50], [250, 200]]);
  assert.deepEqual([r.w, r.h], [400, 300]);
  for (const p of r.at.slice(0, 3)) assert.equal(p[3], 0, 'transparent away from the shapes');
  assert.deepEqual(r.at[3], [255, 0, 0, 255]);
  assert.deepEqual(r.at[4], [0, 0, 255, 255]);

  await openOptions(page);
  assert.equal(await dialog(page).getByRole('checkbox', { name: 'Transparent background' }).isChecked(), true, 'remembered');
  await choose(page, 'SVG');
  assert.equal(await dialog(page).locator('input.scale').isVisible(), false, 'no scale for SVG');
  const svg = await take(page, () => page.keyboard.press('Enter'));
  assert.equal(svg.name, 'cat.svg');
  const text = svg.bytes.toString('utf8');
  assert.match(text, /viewBox="0 0 400 300" width="400" height="300"/);
  assert.doesNotMatch(text, /data-background/);
  assert.match(text, /<metadata id="spline-studio"/, 'the whole page reopens losslessly');
  // Opaque again: the background rect is written.
  await openOptions(page);
  await choose(page, 'Transparent background');
  const opaque = await take(page, () => page.keyboard.press('Enter'));
  assert.match(opaque.bytes.toString('utf8'), /<rect data-background="scene" x="0" y="0" width="400" height="300" fill="#ffffff"\/>/);
  assert.deepEqual(page.errors, []);
});

test('Selection exports only the selected curve\'s box; too large a scale is refused with a message', async () => {
  const page = await openCat();
  await openOptions(page);
  assert.equal(await dialog(page).getByRole('radio', { name: /Selection/ }).isChecked(), false);
  assert.match(await dialog(page).locator('label', { hasText: 'Selection' }).textContent(), /none selected/);
  await choose(page, 'Selection');
  assert.match(await dialog(page).locator('.size').textContent(), /Nothing to export/);
  assert.equal(await dialog(page).getByRole('button', { name: 'Export', exact: true }).isDisabled(), true);
  await page.keyboard.press('Escape');

  await clickWorld(page, [250, 200]); // the blue square
  await page.waitForFunction(() => window.app.editor.selectedCurves().map((c) => c.id).join() === 'blue');
  await openOptions(page);
  await choose(page, 'PNG');
  await choose(page, 'Selection');
  await dialog(page).getByRole('button', { name: '3x', exact: true }).click();
  assert.equal(await dialog(page).locator('.file').textContent(), 'File: cat-selection.png');
  // The blue square's box (200..300) with a 10-unit margin: 120 units a side.
  assert.match(await dialog(page).locator('.size').textContent(), /^360 × 360 px$/);
  const png = await take(page, () => page.keyboard.press('Enter'));
  assert.equal(png.name, 'cat-selection.png');
  const r = await decode(page, png.bytes, [[180, 180], [10, 10]]);
  assert.deepEqual([r.w, r.h], [360, 360]);
  assert.deepEqual(r.at[0], [0, 0, 255, 255], 'the selected square');
  assert.deepEqual(r.at[1], [255, 255, 255, 255], 'its margin');
  assert.equal(r.red, 0, 'nothing of the other curve');

  await openOptions(page);
  await choose(page, 'SVG');
  const svg = await take(page, () => page.keyboard.press('Enter'));
  assert.equal(svg.name, 'cat-selection.svg');
  const text = svg.bytes.toString('utf8');
  assert.match(text, /viewBox="190 140 120 120"/);
  assert.equal((text.match(/<path /g) ?? []).length, 1);
  assert.match(text, /<path id="blue"/);
  assert.doesNotMatch(text, /<metadata/, 'a part of the drawing does not pretend to be the document');

  // 16384 px a side at most: a scale of 200 on the 120-unit box is 24000 px.
  await openOptions(page);
  await choose(page, 'PNG');
  await dialog(page).locator('input.scale').click({ clickCount: 3 });
  await page.keyboard.type('200');
  assert.match(await dialog(page).locator('.size').textContent(), /24000 × 24000 px is too large: at most 16,384 px a side/);
  assert.equal(await dialog(page).getByRole('button', { name: 'Export', exact: true }).isDisabled(), true);
  await page.keyboard.press('Enter');
  assert.equal(await dialog(page).isVisible(), true, 'Enter does not export a refused size');
  await page.keyboard.press('Escape');
  assert.equal(await dialog(page).isVisible(), false);
  // The refused scale was not remembered.
  assert.equal(JSON.parse(await page.evaluate(() => localStorage.getItem('spline-studio:export'))).scale, 3);
  assert.deepEqual(page.errors, []);
});

test('exports are named after an example, and "drawing" after New', async () => {
  const page = await env.open();
  await page.locator('#examples').selectOption('cat');
  await page.waitForFunction(() => /Example opened/.test(document.querySelector('#toasts')?.textContent ?? ''));
  const svg = await take(page, () => page.getByRole('button', { name: 'Export SVG', exact: true }).click());
  assert.equal(svg.name, 'cat.svg');
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Discard and start new' }).click();
  const json = await take(page, () => page.keyboard.press('Control+s'));
  assert.equal(json.name, 'drawing.spline.json');
});
