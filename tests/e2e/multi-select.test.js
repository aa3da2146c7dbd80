// Several curves at once with the real mouse and keyboard: Shift-click two curves, their bounding
// box drawn on the overlay, a corner dragged scales the keys exactly as the affine map says (a
// Bezier square and a Hermite curve, whose rates scale by the linear part), Ctrl+Z restores them,
// the Arrange section's Align left makes the boxes' lefts equal, Delete, Ctrl+A, a box of whole curves.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { setup } from './harness.js';
import { getDoc, toPage, clickWorld, loadCurves } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
const square = (id, x, y, s) => ({
  id, name: id, type: 'bezier', closed: true, hidden: false, style,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});
const hermite = {
  id: 'h', name: 'h', type: 'hermite', closed: false, hidden: false, style,
  keys: [{ p: [300, 150], in: [60, -40], out: [60, -40], continuity: 'C1' }, { p: [420, 170], in: [80, 30], out: [80, 30], continuity: 'C1' }],
};
const curves = [square('a', 100, 100, 80), hermite, square('c', 150, 300, 60)];

/** The multi-selection's box (world) and each selected curve's box, read in the page. */
const boxes = (page) => page.evaluate(async () => {
  const M = await import('/src/editor/multi.js');
  const m = M.multiOf(window.app.editor);
  return m && { box: m.box, ids: m.ids, boxes: m.boxes };
});
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

test('Shift-click two curves, scale by a corner, undo, align left, delete, Ctrl+A', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, curves);
  await page.evaluate(() => window.app.setTool('select'));

  // Shift-click: the square's top edge, then the Hermite curve at one of its keys' positions.
  await clickWorld(page, [140, 100]);
  await clickWorld(page, [300, 150], { modifiers: ['Shift'] });
  let sel = await page.evaluate(() => window.app.getSelection());
  assert.deepEqual(sel.curves, ['a', 'h'], JSON.stringify(sel));
  await frame(page);

  // The box is drawn: the white square of its bottom-right handle with a blue border.
  const mb = await boxes(page);
  const corner = [mb.box.max[0], mb.box.max[1]];
  // Whole pixels: the browser reports the pointer on whole pixels, and the affine below is read from them.
  const [cx, cy] = (await toPage(page, corner)).map(Math.round);
  const px = await page.evaluate(([x, y]) => {
    const cv = document.querySelector('#overlay'), r = cv.getBoundingClientRect(), k = cv.width / r.width;
    const g = cv.getContext('2d');
    const at = (dx, dy) => [...g.getImageData(Math.round((x - r.left + dx) * k), Math.round((y - r.top + dy) * k), 1, 1).data];
    return { centre: at(0, 0), edge: at(5, 0), away: at(14, 14) };
  }, [cx, cy]);
  assert.ok(px.centre[3] > 200 && px.centre[0] > 240 && px.centre[2] > 240, `handle fill white: ${px.centre}`);
  assert.ok(px.edge[3] > 100 && px.edge[2] > px.edge[0] + 60, `handle border blue: ${px.edge}`);
  assert.equal(px.away[3], 0, 'nothing drawn beside the handle');
  const shots = '/tmp/multi-select-shots';
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: `${shots}/box.png` });

  // Drag the bottom-right corner: every key scales about the top-left corner by the pointer's move.
  const before = await getDoc(page);
  const to = [cx + 60, cy + 45];
  await page.mouse.move(cx, cy);
  assert.equal(await page.evaluate(() => document.querySelector('#overlay').style.cursor), 'nwse-resize', 'the corner\'s cursor');
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(cx + (to[0] - cx) * i / 8, cy + (to[1] - cy) * i / 8);
  await page.mouse.up();
  const [w0, w1] = await page.evaluate(([a, b]) => [window.app.screenToWorld(a), window.app.screenToWorld(b)], [[cx, cy], to]);
  const { min, max } = mb.box;
  const sx = (max[0] + (w1[0] - w0[0]) - min[0]) / (max[0] - min[0]), sy = (max[1] + (w1[1] - w0[1]) - min[1]) / (max[1] - min[1]);
  const W = (p) => [min[0] + sx * (p[0] - min[0]), min[1] + sy * (p[1] - min[1])];
  const after = await getDoc(page);
  const A = after.curves.find((c) => c.id === 'a'), B = before.curves.find((c) => c.id === 'a');
  A.keys.forEach((k, i) => { const e = W(B.keys[i].p); close(k.p[0], e[0], 1e-9, `a key ${i} x`); close(k.p[1], e[1], 1e-9, `a key ${i} y`); });
  const H = after.curves.find((c) => c.id === 'h'), H0 = before.curves.find((c) => c.id === 'h');
  H.keys.forEach((k, i) => {
    const e = W(H0.keys[i].p);
    close(k.p[0], e[0], 1e-9, `h key ${i} x`); close(k.p[1], e[1], 1e-9, `h key ${i} y`);
    close(k.out[0], sx * H0.keys[i].out[0], 1e-9, `h rate ${i} x (linear part only)`);
    close(k.out[1], sy * H0.keys[i].out[1], 1e-9, `h rate ${i} y`);
  });
  assert.deepEqual(after.curves.find((c) => c.id === 'c'), before.curves.find((c) => c.id === 'c'), 'the unselected square stays');
  assert.ok(sx > 1.1 && sy > 1.1, `the drag scaled (${sx}, ${sy})`);

  // Ctrl+Z: one step restores both curves.
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).curves, before.curves);

  // Add the third square; the Arrange section shows; Align left makes the lefts equal.
  await clickWorld(page, [180, 300], { modifiers: ['Shift'] });
  sel = await page.evaluate(() => window.app.getSelection());
  assert.deepEqual(sel.curves, ['a', 'h', 'c']);
  assert.equal(await page.isVisible('section.arrange'), true);
  await frame(page);
  await page.screenshot({ path: `${shots}/arrange.png` });
  await page.click('section.arrange button[aria-label="Align left edges"]');
  const aligned = await boxes(page);
  for (const b of aligned.boxes) close(b.min[0], 100, 1e-9, 'left edge');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).curves, before.curves, 'align is one undo step');

  // Delete removes the three; Ctrl+Z brings them back.
  await page.keyboard.press('Delete');
  assert.equal((await getDoc(page)).curves.length, 0);
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves.length, 3);

  // Nothing selected (a click on empty canvas), Ctrl+A selects every curve; the section hides at one.
  await clickWorld(page, [600, 500]);
  assert.equal(await page.isVisible('section.arrange'), false);
  await page.keyboard.press('Control+a');
  sel = await page.evaluate(() => window.app.getSelection());
  assert.deepEqual(sel.curves, ['a', 'h', 'c']);

  // Esc, then a box drawn around the two squares (not the Hermite curve) selects those two.
  await page.keyboard.press('Escape');
  const [bx0, by0] = await toPage(page, [90, 90]), [bx1, by1] = await toPage(page, [240, 380]);
  await page.mouse.move(bx0, by0);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(bx0 + (bx1 - bx0) * i / 6, by0 + (by1 - by0) * i / 6);
  await page.mouse.up();
  sel = await page.evaluate(() => window.app.getSelection());
  assert.deepEqual(sel.curves, ['a', 'c']);
  assert.deepEqual(page.errors, []);
});

test('the Curves panel marks every selected curve, and Shift-click on rows adds and removes curves', { timeout: 120000 }, async () => {
  const page = await env.open();
  await loadCurves(page, curves);
  const row = (id) => page.locator(`#curves-panel .curve-row[data-id="${id}"]`);
  await row('a').locator('button').first().click();
  await row('c').locator('button').first().click({ modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'c']);
  await page.waitForFunction(() => ['a', 'c'].every((id) => document.querySelector(`.curve-row[data-id="${id}"]`).classList.contains('selected')));
  assert.equal(await row('h').evaluate((li) => li.classList.contains('selected')), false);
  await row('h').locator('button').first().click({ modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'h', 'c']);
  await row('a').locator('button').first().click({ modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['h', 'c']);
  await page.waitForFunction(() => !document.querySelector('.curve-row[data-id="a"]').classList.contains('selected'));
  assert.deepEqual(page.errors, []);
});
