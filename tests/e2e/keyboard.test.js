// Keyboard-only use: a whole session without a mouse (create, step, move, joint, delete, undo,
// scrub, play), shortcuts on a non-Latin layout; Space and Enter belong to a focused control, the inspector keeps its field
// and arrow keys step it, a live region announces the selection, the Curves list is one tab stop
// with arrow keys inside, and the selected row is always scrolled into view.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { loadCurves, bezierKey, clickWorld, getDoc } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const S_CURVE = {
  id: 'c1', name: 'S', type: 'bezier', closed: false, hidden: false, style: { stroke: '#1f2937', fill: 'none', width: 2 },
  keys: [bezierKey([0, 0], [-30, 0], [30, 0], 'C0'), bezierKey([100, 50], [70, 50], [130, 50], 'G1'), bezierKey([200, 0], [170, 0], [230, 0], 'C1')],
};
const active = (page) => page.evaluate(() => { const a = document.activeElement; return a?.getAttribute('aria-label') || a?.id || a?.tagName; });

test('Space on a focused checkbox or button activates it and does not play; on the canvas it plays', async () => {
  const page = await env.open();
  await loadCurves(page, [S_CURVE]);
  await page.evaluate(() => window.app.select('c1', []));
  await page.getByRole('checkbox', { name: 'Closed' }).focus();
  await page.keyboard.press(' ');
  assert.equal((await getDoc(page)).curves[0].closed, true, 'Space ticks the focused checkbox');
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  const grid = page.getByRole('button', { name: 'Grid', exact: true });
  const g0 = await page.evaluate(() => window.app.getOptions().grid);
  await grid.focus();
  await page.keyboard.press(' ');
  assert.equal(await page.evaluate(() => window.app.getOptions().grid), !g0, 'Space presses the focused button');
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false, 'and does not play');
  await page.locator('#stage').focus();
  await page.keyboard.press(' ');
  assert.equal(await page.evaluate(() => window.app.isPlaying()), true, 'a tap of Space on the canvas plays');
  assert.deepEqual(page.errors, []);
});

test('Enter on a focused button activates it while a curve is being drawn', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await page.locator('#stage').focus();
  await page.keyboard.press('p');
  await clickWorld(page, [0, 0]);
  await clickWorld(page, [80, 40]);
  const g0 = await page.evaluate(() => window.app.getOptions().grid);
  await page.getByRole('button', { name: 'Grid', exact: true }).focus();
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => window.app.getOptions().grid), !g0, 'Enter pressed the button');
  assert.deepEqual(page.errors, []);
});

test('the inspector keeps focus in the field being edited; arrow keys step the field, not the key', async () => {
  const page = await env.open();
  await loadCurves(page, [S_CURVE]);
  await page.evaluate(() => window.app.select('c1', [1]));
  const x = page.getByRole('spinbutton', { name: 'Key x' });
  await x.click();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowUp');
  let k = (await getDoc(page)).curves[0].keys[1];
  assert.deepEqual(k.p, [112, 50], 'x stepped by 1, 1 and 10; y untouched');
  assert.equal(await active(page), 'Key x', 'focus stays in the field');
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [1]);
  await page.keyboard.press('ArrowDown');
  assert.deepEqual((await getDoc(page)).curves[0].keys[1].p, [111, 50]);
  // Typing a value and Enter: applied, the field keeps the focus; Tab goes on to y.
  await page.keyboard.press('Control+a');
  await page.keyboard.type('150');
  await page.keyboard.press('Enter');
  assert.deepEqual((await getDoc(page)).curves[0].keys[1].p, [150, 50]);
  assert.equal(await active(page), 'Key x');
  await page.keyboard.press('Tab');
  assert.equal(await active(page), 'Key y');
  await page.keyboard.type('-20');
  await page.keyboard.press('Tab');
  k = (await getDoc(page)).curves[0].keys[1];
  assert.deepEqual(k.p, [150, -20]);
  assert.equal(await active(page), 'Handle in x', 'Tab after an edit goes to the next field, not back to the page');
  assert.deepEqual(page.errors, []);
});

test('a live region announces the selection', async () => {
  const page = await env.open();
  await loadCurves(page, [S_CURVE]);
  await page.locator('#stage').focus();
  await page.keyboard.press('v');
  await clickWorld(page, [100, 50]); // selects the curve
  await page.waitForFunction(() => /^Curve "S", Bezier, 3 keys$/.test(document.querySelector('#announce')?.textContent ?? ''));
  await clickWorld(page, [100, 50]); // then its key
  await page.waitForFunction(() => /key 2 of 3/i.test(document.querySelector('#announce')?.textContent ?? ''));
  assert.equal(await page.locator('#announce').textContent(), 'Key 2 of 3, Bezier, Aligned');
  assert.equal(await page.locator('#announce').getAttribute('aria-live'), 'polite');
  await page.evaluate(() => window.app.select('c1', [0, 2]));
  await page.waitForFunction(() => /2 keys/.test(document.querySelector('#announce').textContent));
  await page.evaluate(() => window.app.select('c1', []));
  await page.waitForFunction(() => /^Curve "S"/.test(document.querySelector('#announce').textContent));
  assert.deepEqual(page.errors, []);
});

const many = (n) => Array.from({ length: n }, (_, i) => ({ ...S_CURVE, id: `c${i}`, name: `Curve ${i}`,
  keys: S_CURVE.keys.map((k) => ({ ...k, p: [k.p[0], k.p[1] + i * 10], in: [k.in[0], k.in[1] + i * 10], out: [k.out[0], k.out[1] + i * 10] })) }));

test('the Curves list is one tab stop; arrow keys move inside it and select', async () => {
  const page = await env.open();
  await loadCurves(page, many(4));
  await page.getByRole('button', { name: 'Redo', exact: true }).focus(); // a control before the panel in tab order
  // Tab into the list lands on one row; the next Tab leaves the list.
  let inList = false;
  for (let i = 0; i < 40 && !inList; i++) {
    await page.keyboard.press('Tab');
    inList = await page.evaluate(() => !!document.activeElement.closest('.curves-list'));
  }
  assert.ok(inList, 'Tab reaches the list');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.curve-row').dataset.id), 'c3', 'the top row');
  await page.keyboard.press('ArrowDown');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.curve-row').dataset.id), 'c2');
  assert.equal(await page.evaluate(() => window.app.getSelection().curveId), 'c2', 'the focused row is selected');
  await page.keyboard.press('ArrowRight');
  assert.equal(await active(page), 'Hide', 'Right goes along the row');
  await page.keyboard.press('End');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.curve-row').dataset.id), 'c0');
  const doc0 = await getDoc(page);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => !!document.activeElement.closest('.curves-list')), false, 'one Tab leaves the list');
  await page.keyboard.press('Shift+Tab');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.curve-row')?.dataset.id), 'c0', 'Shift+Tab comes back to the same row');
  assert.deepEqual(await getDoc(page), doc0, 'arrow keys in the list never nudged keys');
  assert.deepEqual(page.errors, []);
});

test('the selected curve\'s row is scrolled into view, whichever way it was selected', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 700 } });
  await loadCurves(page, many(80));
  const list = page.locator('.curves-list');
  const inView = (id) => page.evaluate((cid) => {
    const l = document.querySelector('.curves-list').getBoundingClientRect();
    const r = document.querySelector(`.curve-row[data-id="${cid}"]`).getBoundingClientRect();
    return r.top >= l.top - 0.5 && r.bottom <= l.bottom + 0.5;
  }, id);
  for (const id of ['c0', 'c79', 'c40', 'c3']) {
    await page.evaluate((cid) => window.app.select(cid, []), id);
    await page.waitForFunction((cid) => document.querySelector(`.curve-row[data-id="${cid}"]`)?.classList.contains('selected'), id);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.ok(await inView(id), `row ${id} is in view`);
  }
  // A reorder moves the selected row to the other end of the list: it is followed.
  await page.evaluate(async () => {
    const { reorderCurve } = await import('/src/doc/commands.js');
    const ed = window.app.editor;
    ed.select('c79', []);
    ed.apply(reorderCurve(ed.doc, 'c79', 0), 'Reorder curves');
  });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.ok(await inView('c79'), 'the moved row is in view');
  // Clicking the curve on the canvas selects it: its row comes into view too.
  await clickWorld(page, [100, 50 + 5 * 10]);
  const sel = await page.evaluate(() => window.app.getSelection().curveId);
  assert.ok(sel);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.ok(await inView(sel), `row ${sel} is in view`);
  assert.ok(await list.isVisible());
  assert.deepEqual(page.errors, []);
});

test('the help lists every shortcut of the table and closes on a click on the backdrop', async () => {
  const page = await env.open();
  await page.locator('#stage').focus();
  await page.keyboard.press('?');
  const dialog = page.locator('dialog[open]');
  await dialog.waitFor();
  const text = (await dialog.locator('table').innerText()).replace(/\s+/g, ' ');
  const combos = await page.evaluate(async () => (await import('/src/editor/shortcuts.js')).SHORTCUTS.map((s) => s.combo));
  for (const c of combos) {
    const shown = c.replace(/Mod/g, 'Ctrl').replace(/\+(?=.)/g, ' + ');
    assert.ok(text.includes(shown), `"${shown}" is listed`);
  }
  const box = await dialog.boundingBox();
  await page.mouse.click(Math.max(4, box.x - 20), box.y + 10);
  await page.locator('dialog[open]').waitFor({ state: 'detached' });
  // A click inside it does not close it.
  await page.keyboard.press('?');
  await dialog.waitFor();
  await page.locator('dialog[open] table td').first().click();
  assert.equal(await page.locator('dialog[open]').count(), 1);
  await page.keyboard.press('Escape');
  assert.deepEqual(page.errors, []);
});

test('Tab and Shift+Tab with the canvas focused step through the keys of the selected curve, then leave', async () => {
  const page = await env.open();
  await loadCurves(page, [S_CURVE]);
  await page.evaluate(() => window.app.select('c1', []));
  await page.locator('#stage').focus();
  const keys = () => page.evaluate(() => window.app.getSelection().keys);
  await page.keyboard.press('Tab');
  assert.deepEqual(await keys(), [0]);
  await page.keyboard.press('Tab');
  assert.deepEqual(await keys(), [1]);
  assert.equal(await page.locator('#announce').textContent(), 'Key 2 of 3, Bezier, Aligned');
  await page.keyboard.press('Shift+Tab');
  assert.deepEqual(await keys(), [0]);
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.deepEqual(await keys(), [2]);
  assert.equal(await active(page), 'Drawing canvas');
  await page.keyboard.press('Tab');
  assert.notEqual(await active(page), 'Drawing canvas', 'past the last key Tab leaves the canvas');
  assert.deepEqual(await keys(), [2]);
  assert.deepEqual(page.errors, []);
});

/** Press Tab (or Shift+Tab) until the focused element matches `want` (its aria-label or id). */
async function tabTo(page, want, { shift = false, max = 80 } = {}) {
  for (let i = 0; i < max; i++) {
    if (want.test(String(await active(page)))) return;
    await page.keyboard.press(shift ? 'Shift+Tab' : 'Tab');
  }
  throw new Error(`Tab never reached ${want} (at ${await active(page)})`);
}
const announced = (page) => page.locator('#announce').textContent();

test('keyboard only: create a curve, step through its keys, move them, change a joint, delete, undo, scrub and play', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  await page.evaluate(() => document.activeElement?.blur());
  await tabTo(page, /^Drawing canvas$/);
  // Create: P, then A adds keys (the first at the view's centre, each next one to its right);
  // the arrows move the key just added; Enter ends the curve.
  await page.keyboard.press('p');
  await page.keyboard.press('a');
  await page.keyboard.press('a');
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('a');
  await page.keyboard.press('Enter');
  let doc = await getDoc(page);
  assert.equal(doc.curves.length, 1);
  const made = doc.curves[0];
  assert.equal(made.keys.length, 3);
  const zoom = await page.evaluate(() => window.app.getCamera().zoom);
  const [k0, k1, k2] = made.keys.map((k) => k.p);
  assert.ok(Math.abs(k1[0] - k0[0] - 40 / zoom) < 1e-9 && Math.abs(k1[1] - (k0[1] - 10)) < 1e-9, `the second key: 40 px right, nudged up 10 (${k0} -> ${k1})`);
  assert.ok(Math.abs(k2[0] - k1[0] - 40 / zoom) < 1e-9 && k2[1] === k1[1]);
  // Step through the keys with Tab: the first Tab selects the curve, then its keys one by one.
  await page.keyboard.press('v');
  await page.keyboard.press('Tab');
  assert.match(await announced(page), /^Curve ".*", Bezier, 3 keys$/);
  await page.keyboard.press('Tab');
  assert.match(await announced(page), /^Key 1 of 3/);
  await page.keyboard.press('Tab');
  assert.match(await announced(page), /^Key 2 of 3/);
  // Move it with the arrows.
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowDown');
  doc = await getDoc(page);
  assert.deepEqual(doc.curves[0].keys[1].p, [k1[0] + 2, k1[1] + 10]);
  // And with the numeric fields: Tab out of the canvas (past the last key) on to Key x.
  await page.keyboard.press('Tab');
  assert.match(await announced(page), /^Key 3 of 3/);
  await tabTo(page, /^Key x$/);
  await page.keyboard.press('Control+a');
  await page.keyboard.type('123');
  await page.keyboard.press('Enter');
  doc = await getDoc(page);
  assert.equal(doc.curves[0].keys[2].p[0], 123);
  // The joint of the selected key: the Continuity list, changed with the arrow keys.
  await tabTo(page, /^Continuity$/, { shift: true });
  assert.equal(doc.curves[0].keys[2].continuity, 'C0');
  await page.keyboard.press('ArrowDown');
  doc = await getDoc(page);
  assert.notEqual(doc.curves[0].keys[2].continuity, 'C0', 'the joint changed');
  const joint = doc.curves[0].keys[2].continuity;
  // Back on the canvas: Delete removes the key, Ctrl+Z brings it back.
  await tabTo(page, /^Drawing canvas$/);
  const sel = await page.evaluate(() => window.app.getSelection().keys);
  assert.equal(sel.length, 1);
  await page.keyboard.press('Delete');
  assert.equal((await getDoc(page)).curves[0].keys.length, 2);
  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.equal(doc.curves[0].keys.length, 3);
  assert.equal(doc.curves[0].keys[2].continuity, joint);
  // The timeline: End, Home, Space plays and pauses; the Time slider scrubs with the arrows.
  await page.keyboard.press('End');
  assert.equal(await page.evaluate(() => window.app.getTime()), await page.evaluate(() => window.app.animator.duration));
  await page.keyboard.press('Home');
  assert.equal(await page.evaluate(() => window.app.getTime()), 0);
  await page.keyboard.press(' ');
  await page.waitForFunction(() => window.app.isPlaying());
  await page.keyboard.press(' ');
  await page.waitForFunction(() => !window.app.isPlaying());
  await page.keyboard.press('Home');
  await tabTo(page, /^Time$/);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.ok(await page.evaluate(() => window.app.getTime()) > 0, 'the slider scrubbed');
  assert.deepEqual(page.errors, []);
});

test('shortcuts on a non-Latin layout: Ctrl + the key at Z (я on a Russian layout) undoes, Ctrl+Shift+я redoes', async () => {
  const page = await env.open();
  await loadCurves(page, [S_CURVE]);
  await page.evaluate(() => window.app.select('c1', [1]));
  await page.locator('#stage').focus();
  const before = await getDoc(page);
  await page.keyboard.press('ArrowRight');
  const moved = await getDoc(page);
  assert.notDeepEqual(moved, before);
  const cdp = await page.context().newCDPSession(page);
  // A real key event as a Russian layout sends it: key 'я', code 'KeyZ'; Ctrl = 2, Shift = 8.
  const press = async (modifiers, key) => {
    for (const type of ['rawKeyDown', 'keyUp']) await cdp.send('Input.dispatchKeyEvent', { type, key, code: 'KeyZ', windowsVirtualKeyCode: 90, modifiers });
  };
  await press(2, 'я');
  assert.deepEqual(await getDoc(page), before, 'Ctrl+я undid the nudge');
  await press(2 | 8, 'Я');
  assert.deepEqual(await getDoc(page), moved, 'Ctrl+Shift+Я redid it');
  // A Greek layout puts ζ at KeyZ: the same, by code.
  await press(2, 'ζ');
  assert.deepEqual(await getDoc(page), before);
  assert.deepEqual(page.errors, []);
});
