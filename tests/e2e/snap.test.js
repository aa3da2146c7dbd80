// Snapping beyond the grid with the real mouse and keyboard: with the magnet on, a dragged key lands
// exactly on another curve's key (the guide's pixels show on the overlay while dragging and go on
// release), near a segment's middle on the midpoint; Ctrl held places it freely; the grid size field
// moves where grid snaps land, refuses bad values, and survives a reload.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, dragWorld, clickWorld, loadCurves, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const line = (id, a, b) => ({
  id, name: id, type: 'bezier', closed: false,
  keys: [
    { p: a, in: a, out: [a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3], continuity: 'C0' },
    { p: b, in: [a[0] + 2 * (b[0] - a[0]) / 3, a[1] + 2 * (b[1] - a[1]) / 3], out: b, continuity: 'C0' },
  ],
  style: { stroke: '#1f2937', fill: 'none', width: 2 },
});

const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

/** Overlay pixels of the guide's colour (#db2777, within a tolerance for antialiasing). */
const guidePixels = (page) => page.evaluate(() => {
  const c = document.querySelector('#overlay'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 200 && Math.abs(d[i] - 219) < 30 && Math.abs(d[i + 1] - 39) < 30 && Math.abs(d[i + 2] - 119) < 30) n++;
  return n;
});

async function openTwoLines() {
  const page = await env.open();
  await loadCurves(page, [line('c1', [-150, -50], [-50, -50]), line('c2', [50, 50], [150, 50])]);
  await centreView(page);
  const snap = page.getByRole('button', { name: 'Snap to grid', exact: true });
  if ((await snap.getAttribute('aria-pressed')) !== 'true') await snap.click();
  assert.equal(await snap.getAttribute('aria-pressed'), 'true');
  await clickWorld(page, [-100, -50]); // select c1
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), 'c1');
  return page;
}
const keyOf = async (page, ci, ki) => (await getDoc(page)).curves[ci].keys[ki].p;

test('a key dragged near another curve\'s key lands exactly on it; the guide shows while dragging', async () => {
  const page = await openTwoLines();
  await frame(page);
  assert.equal(await guidePixels(page), 0, 'no guide before the drag');
  await dragWorld(page, [-50, -50], [53, 47], { release: false });
  await frame(page);
  const during = await guidePixels(page);
  assert.ok(during > 30, `guide pixels while dragging: ${during}`);
  assert.equal(await page.evaluate(() => window.app.editor.snapGuide?.label), 'key');
  await page.mouse.up();
  assert.deepEqual(await keyOf(page, 0, 1), [50, 50]);
  await frame(page);
  assert.equal(await guidePixels(page), 0, 'the guide goes with the drag');
  assert.deepEqual(page.errors, []);
});

test('near a segment\'s middle the key lands on the midpoint; with Ctrl held it does not snap', async () => {
  const page = await openTwoLines();
  await dragWorld(page, [-50, -50], [102, 46], { release: false });
  await frame(page);
  assert.equal(await page.evaluate(() => window.app.editor.snapGuide?.label), 'midpoint');
  assert.ok(await guidePixels(page) > 20);
  await page.mouse.up();
  const mid = await keyOf(page, 0, 1);
  assert.ok(Math.abs(mid[0] - 100) < 1e-12 && Math.abs(mid[1] - 50) < 1e-12, `midpoint ${mid}`);
  await page.keyboard.press('Control+z');
  assert.deepEqual(await keyOf(page, 0, 1), [-50, -50]);

  await dragWorld(page, [-50, -50], [52.3, 47.6], { modifiers: ['Control'], release: false });
  await frame(page);
  assert.equal(await guidePixels(page), 0, 'no guide with Ctrl');
  await page.mouse.up();
  await page.keyboard.up('Control');
  const free = await keyOf(page, 0, 1);
  assert.ok(Math.hypot(free[0] - 52.3, free[1] - 47.6) < 1, `follows the pointer: ${free}`);
  assert.ok(free[0] !== 50 && free[1] !== 50, 'not on the key or the grid');
  assert.deepEqual(page.errors, []);
});

test('the grid size field moves grid snaps, refuses bad values, and survives a reload', async () => {
  const page = await openTwoLines();
  await dragWorld(page, [-50, -50], [37, -87]);
  assert.deepEqual(await keyOf(page, 0, 1), [40, -90], 'grid of 10');
  await page.keyboard.press('Control+z');
  const field = page.getByRole('spinbutton', { name: 'Grid size' });
  assert.equal(await field.inputValue(), '10');
  await field.fill('25');
  await field.press('Enter');
  assert.equal(await page.evaluate(() => window.app.getOptions().gridSize), 25);
  await clickWorld(page, [-100, -50]);
  await dragWorld(page, [-50, -50], [37, -87]);
  assert.deepEqual(await keyOf(page, 0, 1), [25, -75], 'grid of 25');

  await field.fill('-5');
  await field.press('Enter');
  assert.equal(await page.evaluate(() => window.app.getOptions().gridSize), 25, 'a bad size is refused');
  assert.equal(await field.inputValue(), '25');
  await page.getByText(/Grid size must be between/).first().waitFor();

  // The view prefs are written 150 ms after a change: wait for the stored value, not a sleep.
  await page.waitForFunction(() => JSON.parse(localStorage.getItem('spline-studio:view') ?? '{}').gridSize === 25);
  await page.reload();
  await page.waitForFunction(() => window.app && window.app.ready === true);
  assert.equal(await page.evaluate(() => window.app.getOptions().gridSize), 25);
  assert.equal(await page.getByRole('spinbutton', { name: 'Grid size' }).inputValue(), '25');
  assert.equal(await page.evaluate(() => JSON.parse(localStorage.getItem('spline-studio:view')).gridSize), 25);
  assert.deepEqual(page.errors, []);
});
