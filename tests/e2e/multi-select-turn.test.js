// The box of several curves keeps a rotation, with the real mouse and keyboard: rotate by the zone
// outside a corner, the box's handles are then drawn at the turned positions read from
// window.app (pixels of the overlay), a corner drag scales in the turned frame (the opposite
// corner stays), Escape-free keyboard path: > and < scale by 10%, Alt+] and Alt+[ rotate by 15°,
// the Arrange section's Rotate and Scale fields apply with Enter; one undo step each.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { setup } from './harness.js';
import { getDoc, toPage, clickWorld, loadCurves, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
const square = (id, x, y, s) => ({
  id, name: id, type: 'bezier', closed: true, hidden: false, style,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});
const curves = [square('a', 100, 100, 80), square('b', 260, 140, 50)];
const shots = '/tmp/multi-select-shots';
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const closeP = (p, q, tol, what) => { close(p[0], q[0], tol, `${what} x`); close(p[1], q[1], tol, `${what} y`); };

/** The box as the app has it: turn, frame box, world corners, handles on the page. */
const state = (page) => page.evaluate(async () => {
  const M = await import('/src/editor/multi.js');
  const ed = window.app.editor, m = M.multiOf(ed);
  if (!m) return null;
  const F = M.frameOf(m.angle), S = await import('/src/splines/index.js');
  const world = (p) => S.applyAffine(F, p);
  const { min, max } = m.box;
  return {
    angle: M.turnOf(ed), box: m.box,
    corners: [[min[0], min[1]], [max[0], min[1]], [max[0], max[1]], [min[0], max[1]]].map(world),
    depth: ed.history.past.length,
  };
});
/** Overlay pixels (RGBA) at page points. */
const pixels = (page, pts) => page.evaluate((ps) => {
  const cv = document.querySelector('#overlay'), r = cv.getBoundingClientRect(), k = cv.width / r.width, g = cv.getContext('2d');
  return ps.map(([x, y]) => [...g.getImageData(Math.round((x - r.left) * k), Math.round((y - r.top) * k), 1, 1).data]);
}, pts);
const white = (px) => px[3] > 200 && px[0] > 235 && px[1] > 235 && px[2] > 235;
const keysOf = (doc, id) => doc.curves.find((c) => c.id === id).keys.map((k) => k.p);
const rotate = (c, a) => ([x, y]) => [c[0] + Math.cos(a) * (x - c[0]) - Math.sin(a) * (y - c[1]), c[1] + Math.sin(a) * (x - c[0]) + Math.cos(a) * (y - c[1])];

test('rotate by the corner zone: the box stays turned, its handles drawn there; a corner drag scales in its frame', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, curves);
  // A camera that keeps the turned box on the canvas, clear of the tool palette.
  await page.evaluate(() => { window.app.setCamera({ x: -20, y: 0, zoom: 1.5 }); window.app.setTool('select'); });
  await clickWorld(page, [140, 100]);
  await clickWorld(page, [285, 140], { modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'b']);
  const s0 = await state(page);
  assert.equal(s0.angle, 0);
  const before = await getDoc(page);
  const centre = [(s0.box.min[0] + s0.box.max[0]) / 2, (s0.box.min[1] + s0.box.max[1]) / 2];

  // Press just outside the top-right corner and sweep about 40° clockwise around the centre.
  const [tx, ty] = await toPage(page, [s0.box.max[0], s0.box.min[1]]);
  const [cx, cy] = await toPage(page, centre);
  const from = [Math.round(tx + 9), Math.round(ty - 9)];
  await page.mouse.move(from[0], from[1]);
  assert.equal(await page.evaluate(() => document.querySelector('#overlay').style.cursor), 'alias', 'the rotate cursor outside a corner');
  await page.mouse.down();
  const r = Math.hypot(from[0] - cx, from[1] - cy), a0 = Math.atan2(from[1] - cy, from[0] - cx);
  let to = from;
  for (let i = 1; i <= 10; i++) {
    const a = a0 + (40 * Math.PI / 180) * i / 10;
    to = [Math.round(cx + r * Math.cos(a)), Math.round(cy + r * Math.sin(a))];
    await page.mouse.move(to[0], to[1]);
  }
  await page.mouse.up();
  await nextFrame(page);

  // The angle swept, from the pointer's whole-pixel positions in world: the curves turned by it
  // about the centre, and the box keeps that turn.
  const [w0, w1] = await page.evaluate(([a, b]) => [window.app.screenToWorld(a), window.app.screenToWorld(b)], [from, to]);
  let swept = Math.atan2(w1[1] - centre[1], w1[0] - centre[0]) - Math.atan2(w0[1] - centre[1], w0[0] - centre[0]);
  swept = Math.atan2(Math.sin(swept), Math.cos(swept));
  const s1 = await state(page);
  close(s1.angle, swept, 1e-12, 'the box keeps the angle swept');
  assert.ok(s1.angle > 0.6 && s1.angle < 0.8, `about 40°: ${s1.angle}`);
  assert.equal(s1.depth, s0.depth + 1, 'one undo step');
  const after = await getDoc(page);
  for (const id of ['a', 'b']) keysOf(after, id).forEach((p, i) => closeP(p, rotate(centre, swept)(keysOf(before, id)[i]), 1e-9, `${id} key ${i}`));
  // The turned box's corners are the upright box's corners turned with the curves.
  const upright = [[s0.box.min[0], s0.box.min[1]], [s0.box.max[0], s0.box.min[1]], [s0.box.max[0], s0.box.max[1]], [s0.box.min[0], s0.box.max[1]]];
  s1.corners.forEach((p, i) => closeP(p, rotate(centre, swept)(upright[i]), 1e-9, `corner ${i}`));

  // Pixels: a white handle at each turned corner; none where the upright box's corners were.
  mkdirSync(shots, { recursive: true });
  await page.screenshot({ path: `${shots}/turned-box.png` });
  const turnedPx = await pixels(page, await Promise.all(s1.corners.map((p) => toPage(page, p))));
  turnedPx.forEach((px, i) => assert.ok(white(px), `a white handle at turned corner ${i}: ${px}`));
  const uprightPx = await pixels(page, await Promise.all(upright.map((p) => toPage(page, p))));
  uprightPx.forEach((px, i) => assert.ok(!white(px), `no handle at upright corner ${i}: ${px}`));

  // Drag the (max, max) corner handle: the scale is taken in the turned frame, so the opposite
  // (min, min) corner stays where it is and the box keeps its turn.
  const [hx, hy] = (await toPage(page, s1.corners[2])).map(Math.round);
  await page.mouse.move(hx, hy);
  const cursor = await page.evaluate(() => document.querySelector('#overlay').style.cursor);
  assert.ok(/resize$/.test(cursor), `a resize cursor on the turned handle: ${cursor}`);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(hx + 40 * i / 8, hy + 25 * i / 8);
  await page.mouse.up();
  await nextFrame(page);
  const s2 = await state(page);
  close(s2.angle, s1.angle, 1e-12, 'the turn stays after a scale');
  closeP(s2.corners[0], s1.corners[0], 1e-9, 'the opposite corner stays');
  assert.ok(Math.hypot(s2.corners[2][0] - s1.corners[2][0], s2.corners[2][1] - s1.corners[2][1]) > 20, 'the dragged corner moved');
  // The box grew along its own axes: its sides stay at right angles (a scale in the frame).
  const e1 = [s2.corners[1][0] - s2.corners[0][0], s2.corners[1][1] - s2.corners[0][1]], e2 = [s2.corners[3][0] - s2.corners[0][0], s2.corners[3][1] - s2.corners[0][1]];
  close(e1[0] * e2[0] + e1[1] * e2[1], 0, 1e-6, 'sides at right angles');
  const scaledPx = await pixels(page, [await toPage(page, s2.corners[2])]);
  assert.ok(white(scaledPx[0]), `the handle follows the corner: ${scaledPx[0]}`);

  // Another selection (one curve, then the two again): the box is upright.
  const onA = await page.evaluate(async () => { const S = await import('/src/splines/index.js'); return S.pointAt(window.app.getDocument().curves[0], 0.1); });
  const onB = await page.evaluate(async () => { const S = await import('/src/splines/index.js'); return S.pointAt(window.app.getDocument().curves[1], 0.1); });
  await page.mouse.click(5, 300); // empty canvas: nothing selected
  await clickWorld(page, onA);
  await clickWorld(page, onB, { modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'b']);
  assert.equal((await state(page)).angle, 0, 'upright after another selection');
  assert.deepEqual(page.errors, []);
});

test('by keyboard: > and < scale by 10%, Alt+] / Alt+[ rotate by 15°, the Rotate and Scale fields apply with Enter', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, curves);
  await page.evaluate(() => window.app.setTool('select'));
  await page.mouse.click(5, 300); // focus the canvas, nothing selected
  await page.keyboard.press('Control+a');
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'b']);
  const s0 = await state(page), doc0 = await getDoc(page);
  const c = [(s0.box.min[0] + s0.box.max[0]) / 2, (s0.box.min[1] + s0.box.max[1]) / 2];
  const scaleAbout = (k) => ([x, y]) => [c[0] + k * (x - c[0]), c[1] + k * (y - c[1])];

  await page.keyboard.press('>');
  let doc = await getDoc(page);
  keysOf(doc, 'b').forEach((p, i) => closeP(p, scaleAbout(1.1)(keysOf(doc0, 'b')[i]), 1e-9, `> b key ${i}`));
  assert.equal((await state(page)).depth, s0.depth + 1, '> is one undo step');
  await page.keyboard.press('<');
  doc = await getDoc(page);
  keysOf(doc, 'b').forEach((p, i) => closeP(p, keysOf(doc0, 'b')[i], 1e-9, `< undoes > b key ${i}`));

  await page.keyboard.press('Alt+BracketRight');
  doc = await getDoc(page);
  keysOf(doc, 'a').forEach((p, i) => closeP(p, rotate(c, Math.PI / 12)(keysOf(doc0, 'a')[i]), 1e-9, `Alt+] a key ${i}`));
  close((await state(page)).angle, Math.PI / 12, 1e-12, 'the box turned 15°');
  const depth = (await state(page)).depth;
  assert.equal(depth, s0.depth + 3);

  // The Rotate field: type -45, Enter: the curves turn back 45° about the (turned) box's centre.
  const rotateField = page.locator('.arrange input[aria-label^="Rotate"]');
  await rotateField.click();
  await page.keyboard.press('Control+a');
  await page.keyboard.type('-45');
  await page.keyboard.press('Enter');
  const s1 = await state(page);
  close(s1.angle, Math.PI / 12 - Math.PI / 4, 1e-12, 'the turn adds up: 15° - 45°');
  assert.equal(s1.depth, depth + 1, 'one undo step');
  doc = await getDoc(page);
  keysOf(doc, 'a').forEach((p, i) => closeP(p, rotate(c, -Math.PI / 6)(keysOf(doc0, 'a')[i]), 1e-9, `-45 a key ${i}`));

  // The Scale field, by Tab from the Rotate field's button: 50 (%), Enter.
  await page.keyboard.press('Tab'); // Rotate button
  await page.keyboard.press('Tab'); // Scale field
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Scale by percent');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('50');
  await page.keyboard.press('Enter');
  assert.equal((await state(page)).depth, depth + 2);
  const doc2 = await getDoc(page);
  keysOf(doc2, 'a').forEach((p, i) => closeP(p, scaleAbout(0.5)(keysOf(doc, 'a')[i]), 1e-9, `50% a key ${i}`));

  // Not a number: a clear message, nothing changes.
  await page.keyboard.press('Control+a');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => [...document.querySelectorAll('.toast')].some((t) => /Scale: type a percentage/.test(t.textContent)));
  assert.deepEqual(await getDoc(page), doc2);
  await page.keyboard.type('0');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => [...document.querySelectorAll('.toast')].some((t) => /percentage from 1 to 10000, not "0"/.test(t.textContent)));
  assert.deepEqual(await getDoc(page), doc2);

  await page.screenshot({ path: `${shots}/arrange-fields.png` });
  // Undo twice (the scale, the -45° rotation): the box is back at its 15° turn; three more: as loaded, upright.
  await page.evaluate(() => document.activeElement.blur()); // Ctrl+Z in a field is the field's
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  close((await state(page)).angle, Math.PI / 12, 1e-12, 'undo brings back the turn of that step');
  for (let i = 0; i < 3; i++) await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).curves.map((x) => x.keys), doc0.curves.map((x) => x.keys));
  assert.equal((await state(page)).angle, 0, 'all undone: upright');
  assert.deepEqual(page.errors, []);
});
