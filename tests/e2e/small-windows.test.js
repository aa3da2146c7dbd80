// Small windows (issue 15.17): the main toolbar is one row with a More menu of what does not fit
// (keyboard: Enter opens it on its first control, arrows move, Esc closes back to the button;
// every item named); the timeline's header keeps to two rows with its labels (Duration, Key)
// and a More menu of the rest; the graph's toolbar is one row of controls that do not overprint;
// a splitter between the canvas and the timeline (mouse, touch, keyboard: role separator with
// aria-valuenow) gives the timeline or the graph more height, kept with the view on reload.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

async function openAt(width, height, { touch = false, example = 'fish' } = {}) {
  const ctx = await env.browser.newContext({ viewport: { width, height }, hasTouch: touch, isMobile: touch, deviceScaleFactor: 1 });
  const page = await env.open('', { context: ctx });
  if (example) {
    await page.evaluate(async (name) => { window.app.loadDocument(await (await fetch(`examples/${name}.json`)).json()); window.app.pause(); }, example);
  }
  return { ctx, page };
}

/** Boxes of the visible controls of `selector` (not those in a More menu): { name, box }. */
const controls = (page, selector) => page.evaluate((sel) => [...document.querySelector(sel).querySelectorAll('button, select, input')]
  .filter((el) => !el.closest('.more-panel, .menu-list, .tl-popover') && el.getClientRects().length)
  .map((el) => { const r = el.getBoundingClientRect(); return { name: el.getAttribute('aria-label') || el.textContent.trim(), box: [r.left, r.top, r.right, r.bottom] }; }), selector);
const overlapping = (list) => {
  const out = [];
  for (let i = 0; i < list.length; i++) for (let j = i + 1; j < list.length; j++) {
    const [a, b] = [list[i].box, list[j].box];
    if (a[0] < b[2] - 1 && b[0] < a[2] - 1 && a[1] < b[3] - 1 && b[1] < a[3] - 1) out.push(`${list[i].name} / ${list[j].name}`);
  }
  return out;
};
const rowsOf = (list) => { const mids = []; for (const c of list) { const m = (c.box[1] + c.box[3]) / 2; if (!mids.some((x) => Math.abs(x - m) < 10)) mids.push(m); } return mids.length; };

for (const [w, h, touch] of [[390, 844, true], [800, 600, false]]) {
  test(`${w} x ${h}: the toolbar is one row; its More menu names and runs the rest, by keyboard`, async () => {
    const { ctx, page } = await openAt(w, h, { touch });
    const bar = await page.locator('header.toolbar').boundingBox();
    assert.ok(bar.height <= 52, `one row: the toolbar is ${bar.height} px high`);
    const shown = await controls(page, 'header.toolbar');
    for (const c of shown) assert.ok(c.box[1] >= bar.y - 0.5 && c.box[3] <= bar.y + bar.height + 0.5 && c.box[2] <= w + 0.5, `${c.name} lies in the toolbar's row`);
    assert.deepEqual(overlapping(shown), []);
    for (const name of ['Undo', 'Curves', 'Inspector', 'Timeline']) assert.ok(shown.some((c) => c.name === name), `${name} stays on the toolbar`);
    const more = page.getByRole('button', { name: 'More', exact: true });
    assert.equal(await more.getAttribute('aria-expanded'), 'false');
    await more.focus();
    await page.keyboard.press('Enter');
    const menu = page.getByRole('toolbar', { name: 'More tools' });
    await menu.waitFor();
    assert.equal(await more.getAttribute('aria-expanded'), 'true');
    // Every item has its accessible name, and it is the text shown.
    for (const name of ['Export JSON', 'Grid', 'Fit all', 'Shortcuts']) {
      const item = menu.getByRole('button', { name, exact: true });
      assert.ok(await item.isVisible(), `${name} in More`);
      assert.equal(await item.evaluate((el) => getComputedStyle(el, '::after').content), `"${name}"`);
    }
    assert.ok(await menu.getByRole('combobox', { name: 'Renderer' }).isVisible());
    const first = await page.evaluate(() => document.activeElement.getAttribute('aria-label'));
    await page.keyboard.press('ArrowDown');
    const second = await page.evaluate(() => document.activeElement.getAttribute('aria-label'));
    assert.notEqual(first, second, 'ArrowDown moves to the next item');
    await page.keyboard.press('Escape');
    await menu.waitFor({ state: 'hidden' });
    assert.ok(await more.evaluate((el) => el === document.activeElement), 'Esc gives the focus back to More');
    // An item runs its action: Grid by keyboard.
    const grid = await page.evaluate(() => window.app.getOptions().grid);
    await page.keyboard.press('Enter');
    await menu.getByRole('button', { name: 'Grid', exact: true }).focus();
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => window.app.getOptions().grid), !grid, 'Grid toggled from the More menu');
    await menu.waitFor({ state: 'hidden' });
    // The Export animation menu opens from it.
    await (touch ? more.tap() : more.click());
    await menu.getByRole('button', { name: 'Export animation' }).click();
    assert.ok(await page.getByRole('menuitem', { name: 'Export video' }).isVisible());
    await page.keyboard.press('Escape');
    assert.deepEqual(page.errors, []);
    await ctx.close();
  });
}

test('1280 x 800 and 1400 x 900: everything fits, no More menu', async () => {
  for (const [w, h] of [[1280, 800], [1400, 900]]) {
    const { ctx, page } = await openAt(w, h);
    assert.equal(await page.getByRole('button', { name: 'More', exact: true }).isVisible(), false, `${w}: no More`);
    assert.equal(await page.getByRole('button', { name: 'More timeline controls' }).isVisible(), false, `${w}: no More in the timeline`);
    assert.ok((await page.locator('header.toolbar').boundingBox()).height <= 48);
    await ctx.close();
  }
});

test('390 x 844: the timeline header keeps to two rows with its labels, names are readable, the rest is in its More menu', async () => {
  const { ctx, page } = await openAt(390, 844, { touch: true });
  await page.getByRole('button', { name: 'Timeline', exact: true }).tap();
  await page.locator('.tl-body').waitFor();
  const shown = await controls(page, '#timeline .tl-header');
  assert.ok(rowsOf(shown) <= 2, `${rowsOf(shown)} rows`);
  assert.deepEqual(overlapping(shown), []);
  for (const name of ['Play', 'Add key', 'Auto-key', 'Onion skin', 'Graph']) assert.ok(shown.some((c) => c.name === name), `${name} in the header`);
  assert.equal(await page.locator('#timeline .tl-header').getByRole('button', { name: 'Add key' }).innerText(), 'Key', 'the Key label is shown');
  const more = page.getByRole('button', { name: 'More timeline controls' });
  await more.tap();
  const menu = page.getByRole('toolbar', { name: 'More timeline controls' });
  for (const name of ['Track type', 'Easing', 'Playback speed']) assert.ok(await menu.getByRole('combobox', { name }).isVisible(), `${name} in More`);
  assert.ok(await menu.getByRole('textbox', { name: 'Duration' }).isVisible());
  assert.ok(await menu.getByText('Duration', { exact: true }).isVisible(), 'with its label');
  await page.keyboard.press('Escape');
  // The names of the rows are not cut ("Po..."), and the key rows show more than two rows.
  await page.evaluate(() => window.app.selectNode('koi'));
  const label = page.locator('#timeline .tl-name.track .tl-label').first();
  await label.waitFor();
  assert.ok(await label.evaluate((el) => el.scrollWidth <= el.clientWidth + 1), `"${await label.innerText()}" is not cut`);
  const rows = await page.evaluate(() => Math.floor(document.querySelector('#timeline .tl-scroll').clientHeight / 22));
  assert.ok(rows >= 4, `${rows} rows of keys shown`);
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('800 x 600: Duration and Key labels and the graph toolbar do not overprint; the graph toolbar is one row with a More menu', async () => {
  const { ctx, page } = await openAt(800, 600);
  await page.getByRole('button', { name: 'Timeline', exact: true }).click();
  await page.evaluate(() => window.app.selectNode('koi'));
  const header = page.locator('#timeline .tl-header');
  assert.ok(await header.getByText('Duration', { exact: true }).isVisible(), 'the Duration label is shown');
  assert.equal(await header.getByRole('button', { name: 'Add key' }).innerText(), 'Key');
  const shown = await controls(page, '#timeline .tl-header');
  assert.deepEqual(overlapping(shown), []);
  assert.ok(rowsOf(shown) <= 2);
  const caption = await header.getByText('Duration', { exact: true }).boundingBox(), field = await header.getByRole('textbox', { name: 'Duration' }).boundingBox();
  assert.ok(caption.x + caption.width <= field.x + 0.5, 'the Duration label stands before its field');
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  await page.getByRole('region', { name: 'Graph' }).waitFor();
  await page.waitForFunction(() => document.querySelector('.gr-bar').clientWidth > 0);
  const bar = await controls(page, '.gr-bar');
  assert.deepEqual(overlapping(bar), [], 'no control of the graph toolbar overprints another');
  assert.equal(rowsOf(bar), 1);
  const barBox = await page.locator('.gr-bar').boundingBox();
  for (const c of bar) assert.ok(c.box[2] <= barBox.x + barBox.width + 0.5, `${c.name} is inside the graph toolbar`);
  const more = page.getByRole('button', { name: 'More graph controls' });
  await more.click();
  assert.ok(await page.getByRole('toolbar', { name: 'More graph controls' }).getByRole('textbox', { name: 'Key value' }).isVisible(), 'Key value in More');
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('the splitter: mouse and keyboard give the timeline and the graph more height, each its own, kept on reload', async () => {
  const { ctx, page } = await openAt(1280, 800);
  const split = page.getByRole('separator', { name: 'Timeline height' });
  const tlHeight = () => page.evaluate(() => document.querySelector('#timeline').offsetHeight);
  const h0 = await tlHeight();
  assert.equal(Number(await split.getAttribute('aria-valuenow')), h0);
  const b = await split.boundingBox();
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2 - 25 * k);
  await page.mouse.up();
  const h1 = await tlHeight();
  assert.ok(Math.abs(h1 - (h0 + 150)) <= 1, `dragged 150 px up: ${h0} -> ${h1}`);
  assert.equal(Number(await split.getAttribute('aria-valuenow')), h1);
  await split.focus();
  await page.keyboard.press('ArrowUp');
  assert.equal(await tlHeight(), h1 + 16);
  await page.keyboard.press('Shift+ArrowDown');
  assert.equal(await tlHeight(), h1 + 16 - 64);
  await page.keyboard.press('End');
  const max = Number(await split.getAttribute('aria-valuemax'));
  assert.equal(await tlHeight(), max);
  const stage = await page.locator('#stage').boundingBox();
  assert.ok(stage.height >= 119, `the canvas keeps room: ${stage.height}`);
  await page.keyboard.press('Home');
  assert.equal(await tlHeight(), Number(await split.getAttribute('aria-valuemin')));
  await page.keyboard.press('PageUp');
  await page.keyboard.press('PageUp');
  const lanes = await tlHeight();
  // The graph keeps a height of its own.
  await page.evaluate(() => window.app.selectNode('koi'));
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  const g0 = await tlHeight();
  await split.focus();
  for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowUp');
  const g1 = await tlHeight();
  assert.equal(g1, g0 + 80);
  assert.equal(Number(await split.getAttribute('aria-valuenow')), g1);
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  assert.equal(await tlHeight(), lanes, 'the key rows keep theirs');
  // Kept with the view.
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  assert.equal(await tlHeight(), lanes);
  await page.evaluate(() => { const n = window.app.getDocument().scene.nodes[0]; if (n) window.app.selectNode(n.id); });
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  assert.equal(await tlHeight(), g1);
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('the splitter with touch (390 x 844): a finger drags it', async () => {
  const { ctx, page } = await openAt(390, 844, { touch: true });
  await page.getByRole('button', { name: 'Timeline', exact: true }).tap();
  const split = page.getByRole('separator', { name: 'Timeline height' });
  await split.waitFor();
  const h0 = await page.evaluate(() => document.querySelector('#timeline').offsetHeight);
  const b = await split.boundingBox(), x = b.x + b.width / 2, y = b.y + b.height / 2;
  const cdp = await ctx.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([px, py], id) => ({ x: px, y: py, id })) });
  await touch('touchStart', [[x, y]]);
  for (let k = 1; k <= 5; k++) await touch('touchMove', [[x, y - 40 * k]]);
  await touch('touchEnd', []);
  const h1 = await page.evaluate(() => document.querySelector('#timeline').offsetHeight);
  assert.ok(Math.abs(h1 - (h0 + 200)) <= 1, `a finger dragged it 200 px up: ${h0} -> ${h1}`);
  assert.equal(Number(await split.getAttribute('aria-valuenow')), h1);
  assert.deepEqual(page.errors, []);
  await ctx.close();
});
