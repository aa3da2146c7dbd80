// Smaller editor behaviours (issue 7, defects 7 and 8) with the real mouse and keyboard: Ctrl+X
// cuts the selected curve (one undo restores it), Ctrl+V pastes it back into view, a paste after
// panning far away lands inside the visible area, and a pen click past the end of a curve adds no
// duplicate key.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, loadCurves } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
const square = (id, x, y, s) => ({
  id, name: id, type: 'bezier', closed: true, hidden: false, style,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
/** The visible world rectangle and the box of a curve's keys. */
const view = (page) => page.evaluate(() => {
  const e = window.app.editor, a = e.localAt(null, [0, 0]), z = e.localAt(null, [e.viewport.width, e.viewport.height]);
  return { min: [Math.min(a[0], z[0]), Math.min(a[1], z[1])], max: [Math.max(a[0], z[0]), Math.max(a[1], z[1])] };
});
const keyBox = (c) => ({
  min: [Math.min(...c.keys.map((k) => k.p[0])), Math.min(...c.keys.map((k) => k.p[1]))],
  max: [Math.max(...c.keys.map((k) => k.p[0])), Math.max(...c.keys.map((k) => k.p[1]))],
});
const inside = (b, v) => b.min[0] >= v.min[0] && b.max[0] <= v.max[0] && b.min[1] >= v.min[1] && b.max[1] <= v.max[1];

test('Ctrl+X cuts the selected curve, Ctrl+Z restores it, Ctrl+V pastes it back in view', { timeout: 180000 }, async () => {
  const page = await env.open();
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await loadCurves(page, [square('a', 100, 100, 80), square('b', 300, 100, 60)]);
  await page.evaluate(() => { window.app.setTool('select'); window.app.fitAll(); });
  await frame(page);

  await clickWorld(page, [140, 100]); // the top edge of square a
  assert.equal((await page.evaluate(() => window.app.getSelection())).curveId, 'a');
  const past = await page.evaluate(() => window.app.undoDepth());
  await page.keyboard.press('Control+X');
  await page.waitForFunction(() => !window.app.getDocument().curves.some((c) => c.id === 'a'), null, { timeout: 30000 });
  let doc = await getDoc(page);
  assert.deepEqual(doc.curves.map((c) => c.id), ['b'], 'the cut curve is gone, the other stays');
  assert.equal(await page.evaluate(() => window.app.undoDepth()), past + 1, 'the cut is one undo step');

  await page.keyboard.press('Control+Z');
  doc = await getDoc(page);
  assert.deepEqual(doc.curves.map((c) => c.id), ['a', 'b'], 'one undo brings the cut curve back');
  assert.deepEqual(doc.curves[0].keys.map((k) => k.p), [[100, 100], [180, 100], [180, 180], [100, 180]]);
  await page.keyboard.press('Control+Shift+Z'); // redo the cut: a is gone again
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), ['b']);

  // Paste: the clipboard holds the cut curve; its place is in view, so it lands where it was.
  await page.mouse.click(5, 5); // nothing to do with the clipboard: make sure the page has focus
  await page.keyboard.press('Control+V');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 2, null, { timeout: 30000 });
  doc = await getDoc(page);
  const back = doc.curves[1];
  assert.deepEqual(back.keys.map((k) => k.p), [[100, 100], [180, 100], [180, 180], [100, 180]], 'pasted where it was cut (its place is visible)');
  assert.equal((await page.evaluate(() => window.app.getSelection())).curveId, back.id, 'the pasted curve is selected');
  assert.deepEqual(page.errors, []);
});

test('a paste after panning far away lands inside the visible area; a second paste is offset', { timeout: 180000 }, async () => {
  const page = await env.open();
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await loadCurves(page, [square('a', 100, 100, 80)]);
  await page.evaluate(() => { window.app.setTool('select'); window.app.fitAll(); });
  await frame(page);
  await clickWorld(page, [140, 100]);
  await page.keyboard.press('Control+C');

  // Pan far away with the hand tool and the real mouse (several drags), so the square is out of view.
  await page.evaluate(() => window.app.setTool('hand'));
  const r = await page.evaluate(() => { const b = document.querySelector('#stage').getBoundingClientRect(); return [b.left, b.top, b.right, b.bottom]; });
  for (let i = 0; i < 6; i++) {
    await page.mouse.move(r[2] - 20, r[3] - 20); await page.mouse.down();
    await page.mouse.move(r[0] + 20, r[1] + 20, { steps: 8 }); await page.mouse.up();
  }
  const v = await view(page);
  assert.ok(!inside(keyBox((await getDoc(page)).curves[0]), v) && (v.min[0] > 180 || v.min[1] > 180), `the square is out of view: ${JSON.stringify(v)}`);

  await page.keyboard.press('Control+V');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 2, null, { timeout: 30000 });
  let doc = await getDoc(page);
  const p1 = keyBox(doc.curves[1]);
  assert.ok(inside(p1, v), `pasted inside the view ${JSON.stringify(v)}: ${JSON.stringify(p1)}`);
  // Centred (to the rounding step of the view's size).
  const cx = (v.min[0] + v.max[0]) / 2, cy = (v.min[1] + v.max[1]) / 2;
  assert.ok(Math.abs((p1.min[0] + p1.max[0]) / 2 - cx) <= 10 && Math.abs((p1.min[1] + p1.max[1]) / 2 - cy) <= 10, 'at the centre of the view');
  assert.equal(doc.curves[0].keys[0].p[0], 100, 'the original did not move');

  // A second paste: the first copy is there now, so the next one is offset beside it, still in view.
  await page.keyboard.press('Control+V');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 3, null, { timeout: 30000 });
  doc = await getDoc(page);
  const p2 = keyBox(doc.curves[2]);
  assert.deepEqual([p2.min[0] - p1.min[0], p2.min[1] - p1.min[1]], [10, 10], 'offset by 10 from the first copy');
  assert.ok(inside(p2, v));
  assert.deepEqual(page.errors, []);
});

test('Alt + drag inside a filled shape box-selects keys there; a plain drag inside moves the shape', { timeout: 180000 }, async () => {
  const page = await env.open();
  const filled = { ...square('f', 0, 0, 300), style: { stroke: '#1f2937', fill: '#93c5fd', width: 2 } };
  const inner = { ...square('k', 100, 100, 40) };
  inner.closed = false;
  await loadCurves(page, [filled, inner]);
  await page.evaluate(() => { window.app.setTool('select'); window.app.fitAll(); });
  await frame(page);
  // The press point is inside the fill and on nothing else.
  assert.equal(await page.evaluate(async () => {
    const [x, y] = window.app.worldToScreen([60, 60]); const r = document.querySelector('#overlay').getBoundingClientRect();
    return window.app.editor.hitTest([x - r.left, y - r.top])?.kind;
  }), 'fill');
  const before = await getDoc(page);
  const [x0, y0] = await page.evaluate(() => window.app.worldToScreen([60, 60]));
  const [x1, y1] = await page.evaluate(() => window.app.worldToScreen([160, 130]));
  await page.keyboard.down('Alt');
  await page.mouse.move(x0, y0); await page.mouse.down();
  await page.mouse.move(x1, y1, { steps: 8 }); await page.mouse.up();
  await page.keyboard.up('Alt');
  const sel = await page.evaluate(() => window.app.getSelection());
  assert.equal(sel.curveId, 'k', JSON.stringify(sel));
  assert.deepEqual(sel.keys, [0, 1], 'the keys at (100,100) and (140,100) are inside the box (the ones at y = 140 are not)');
  assert.deepEqual(await getDoc(page), before, 'nothing moved');

  // Without Alt the same drag moves the filled shape (its fill is what the press grabbed).
  await page.mouse.move(x0, y0); await page.mouse.down();
  await page.mouse.move(x1, y1, { steps: 8 }); await page.mouse.up();
  const after = await getDoc(page);
  assert.deepEqual(after.curves[0].keys[0].p, [100, 70], 'a plain drag moved the filled square by the drag');
  assert.deepEqual(page.errors, []);
});

test('the help lists copy, cut and paste', { timeout: 120000 }, async () => {
  const page = await env.open();
  await page.locator('#stage').focus();
  await page.keyboard.press('?');
  const dialog = page.locator('dialog[open]');
  await dialog.waitFor();
  const text = (await dialog.locator('table').innerText()).replace(/\s+/g, ' ');
  for (const k of ['Ctrl + C', 'Ctrl + X', 'Ctrl + V', 'Alt + drag on a fill']) assert.ok(text.includes(k), `${k} is listed`);
  await page.keyboard.press('Escape');
});

test('a pen click on a curve\'s key or just past its end adds no duplicate key', { timeout: 180000 }, async () => {
  const page = await env.open();
  const open = { ...square('o', 100, 100, 200) };
  open.closed = false;
  await loadCurves(page, [open]);
  await page.evaluate(() => { window.app.fitAll(); window.app.setTool('pen'); });
  await frame(page);
  const before = await getDoc(page);
  await clickWorld(page, [300, 100]); // on key 1
  let doc = await getDoc(page);
  assert.equal(doc.curves.length, 1, 'no new curve');
  assert.equal(doc.curves[0].keys.length, 4, 'no key inserted on a key');
  await page.keyboard.press('Escape');
  await page.keyboard.press('Escape');
  // Just past the last key (100, 300) along the curve's end, within the hit distance of the curve.
  const z = await page.evaluate(() => window.app.getCamera().zoom);
  await clickWorld(page, [100, 300 + 2 / z]);
  doc = await getDoc(page);
  assert.equal(doc.curves.length, 1, 'the click was on the curve (no new curve started)');
  const o = doc.curves.find((c) => c.id === 'o');
  assert.ok(o.keys.length <= 5, 'at most one key');
  for (let i = 1; i < o.keys.length; i++) {
    const a = o.keys[i - 1].p, b = o.keys[i].p;
    assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) > 1e-9, `keys ${i - 1} and ${i} are not the same point`);
  }
  assert.deepEqual(before.curves[0].keys.slice(0, 4).map((k) => k.p), o.keys.slice(0, 4).map((k) => k.p));
  assert.deepEqual(page.errors, []);
});

// Checks in the browser of items fixed earlier (their unit tests are in tests/unit/editor/select.test.js).
test('Shift held before a drag of selected keys constrains it (45° steps) and keeps the selection', { timeout: 180000 }, async () => {
  const page = await env.open();
  const open = { ...square('o', 100, 100, 200) };
  open.closed = false;
  await loadCurves(page, [open]);
  await page.evaluate(() => { const e = window.app; e.setOption('snap', false); e.setTool('select'); e.fitAll(); e.select('o', [0, 1]); });
  await frame(page);
  const [x0, y0] = await page.evaluate(() => window.app.worldToScreen([300, 100]));
  await page.keyboard.down('Shift');
  await page.mouse.move(x0, y0); await page.mouse.down();
  await page.mouse.move(x0 + 60, y0 + 8, { steps: 6 }); await page.mouse.up();
  await page.keyboard.up('Shift');
  const c = (await getDoc(page)).curves[0];
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [0, 1], 'still both keys selected');
  assert.equal(c.keys[1].p[1], 100, 'constrained to the horizontal');
  assert.ok(c.keys[1].p[0] > 300, 'moved right');
  assert.equal(c.keys[0].p[1], 100, 'the other selected key moved with it, on the same line');
  assert.equal(c.keys[0].p[0] - 100, c.keys[1].p[0] - 300);
});

test('Alt + drag on a key with one collapsed handle pulls out that handle', { timeout: 180000 }, async () => {
  const page = await env.open();
  const c = { id: 'b', name: 'b', type: 'bezier', closed: false, hidden: false, style,
    keys: [{ p: [100, 100], in: [100, 100], out: [130, 60], continuity: 'C0' }, { p: [200, 100], in: [170, 60], out: [200, 100], continuity: 'C0' }, { p: [300, 100], in: [270, 140], out: [300, 100], continuity: 'C0' }] };
  await loadCurves(page, [c]);
  await page.evaluate(() => { const e = window.app; e.setOption('snap', false); e.setTool('select'); e.fitAll(); e.select('b', [1]); });
  await frame(page);
  const [x0, y0] = await page.evaluate(() => window.app.worldToScreen([200, 100]));
  const [x1, y1] = await page.evaluate(() => window.app.worldToScreen([240, 130]));
  await page.keyboard.down('Alt');
  await page.mouse.move(x0, y0); await page.mouse.down();
  await page.mouse.move(x1, y1, { steps: 6 }); await page.mouse.up();
  await page.keyboard.up('Alt');
  const k = (await getDoc(page)).curves[0].keys[1];
  assert.deepEqual(k.p, [200, 100], 'the key stays');
  assert.deepEqual(k.in, [170, 60], 'its in handle stays');
  assert.ok(Math.hypot(k.out[0] - 240, k.out[1] - 130) < 1, `the out handle follows the pointer: ${k.out}`);
});

test('the row buttons of a hidden curve take real clicks', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, [square('a', 0, 0, 50), square('b', 100, 0, 50)]);
  await page.evaluate(() => window.app.editor.apply({ ...window.app.getShownDocument(), curves: window.app.getShownDocument().curves.map((c) => (c.id === 'a' ? { ...c, hidden: true } : c)) }, 'hide'));
  await frame(page);
  const row = page.locator('.curve-row.is-hidden').first();
  await row.waitFor();
  await row.hover();
  // Move up (the list shows the top of the stack first; the hidden curve is the bottom one): a real
  // click at the button's centre, so whatever painted over it would take the click.
  const down = row.locator('button[data-act="up"]');
  const box = await down.boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForFunction(() => window.app.getDocument().curves.map((c) => c.id).join() === 'b,a', null, { timeout: 30000 });
  const vis = page.locator('.curve-row.is-hidden button[data-act="visibility"]');
  const vb = await vis.boundingBox();
  await page.mouse.click(vb.x + vb.width / 2, vb.y + vb.height / 2);
  await page.waitForFunction(() => window.app.getDocument().curves.every((c) => !c.hidden), null, { timeout: 30000 });
  assert.deepEqual(page.errors, []);
});

test('Ctrl+X on two Shift-selected curves cuts both as one undo step; Ctrl+V brings both back, selected', { timeout: 180000 }, async () => {
  const page = await env.open();
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await loadCurves(page, [square('a', 100, 100, 80), square('b', 300, 100, 60), square('c', 100, 300, 40)]);
  await page.evaluate(() => { window.app.setTool('select'); window.app.fitAll(); });
  await frame(page);
  await clickWorld(page, [140, 100]);
  await clickWorld(page, [330, 100], { modifiers: ['Shift'] });
  assert.deepEqual((await page.evaluate(() => window.app.getSelection())).curves, ['a', 'b']);
  await page.keyboard.press('Control+X');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 1, null, { timeout: 30000 });
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), ['c']);
  await page.keyboard.press('Control+Z');
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), ['a', 'b', 'c'], 'one undo restores both');
  await page.keyboard.press('Control+Shift+Z');
  await page.keyboard.press('Control+V');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 3, null, { timeout: 30000 });
  const doc = await getDoc(page);
  assert.deepEqual(doc.curves.slice(1).map((c) => c.keys[0].p), [[100, 100], [300, 100]], 'both back in place (in view)');
  assert.equal((await page.evaluate(() => window.app.getSelection())).curves?.length, 2, 'both pasted curves selected');
  assert.deepEqual(page.errors, []);
});

test('the Closed checkbox gives an open Hermite curve\'s first key a real rate; Continuity C0 stores no float noise', { timeout: 180000 }, async () => {
  const page = await env.open();
  const h = { id: 'h', name: 'h', type: 'hermite', closed: false, hidden: false, style, keys: [
    { p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C1' },
    { p: [82, 100], in: [118, 135], out: [153, 118], continuity: 'C1' },
    { p: [200, 0], in: [10, 0], out: [10, 0], continuity: 'C1' },
  ] };
  await loadCurves(page, [h]);
  await page.evaluate(() => { window.app.setTool('select'); window.app.fitAll(); window.app.select('h', []); });
  await frame(page);
  await page.locator('#closed').click();
  let c = (await getDoc(page)).curves[0];
  assert.equal(c.closed, true);
  assert.ok(Math.hypot(...c.keys[0].in) > 1 && Math.hypot(...c.keys[0].out) > 1, `the first key has a rate: ${JSON.stringify(c.keys[0])}`);
  assert.deepEqual(c.keys[0].in, c.keys[0].out, 'smooth (C1): in rate = out rate, no cusp under the marker');
  // Key 1 to C0 through the Continuity dropdown: its rates stay the round numbers they were.
  await page.evaluate(() => window.app.select('h', [1]));
  await frame(page);
  await page.locator('#continuity').selectOption('C0');
  c = (await getDoc(page)).curves[0];
  assert.equal(c.keys[1].continuity, 'C0');
  assert.deepEqual([c.keys[1].in, c.keys[1].out], [[118, 135], [153, 118]]);
  assert.deepEqual(page.errors, []);
});

test('pen: a double-click on the first key closes the curve and starts no new one; a double-click on the last key ends it', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await page.evaluate(() => { const e = window.app; e.setOption('snap', false); e.setCamera({ x: -100, y: -100, zoom: 1 }); e.setTool('pen'); });
  await frame(page);
  for (const p of [[0, 0], [200, 0], [200, 200]]) await clickWorld(page, p);
  const [x, y] = await page.evaluate(() => window.app.worldToScreen([0, 0]));
  await page.mouse.dblclick(x, y);
  let doc = await getDoc(page);
  assert.equal(doc.curves.length, 1, 'no new curve from the second click');
  assert.equal(doc.curves[0].closed, true);
  assert.equal(doc.curves[0].keys.length, 3);

  // A second curve ended by a double-click on its last key.
  for (const p of [[400, 0], [500, 100]]) await clickWorld(page, p);
  const [x2, y2] = await page.evaluate(() => window.app.worldToScreen([600, 0]));
  await page.mouse.dblclick(x2, y2);
  doc = await getDoc(page);
  assert.equal(doc.curves.length, 2);
  assert.deepEqual(doc.curves[1].keys.map((k) => k.p), [[400, 0], [500, 100], [600, 0]]);
  assert.equal(doc.curves[1].closed, false);
  await clickWorld(page, [300, 250]);
  assert.equal((await getDoc(page)).curves.length, 3, 'the next click starts a new curve: the last one was ended');
  assert.deepEqual(page.errors, []);
});
