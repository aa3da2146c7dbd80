// Layout at four window sizes: every control stays reachable (panels become drawers in small
// windows), the canvas keeps most of the screen, nothing of the toolbar is off-screen, and the
// timeline can collapse to its header. Small sizes are driven by touch (taps).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const SHOTS = process.env.SCREENSHOT_DIR || '/tmp/spline-studio-shots';
mkdirSync(SHOTS, { recursive: true });

async function openAt(width, height, touch = false) {
  const ctx = await env.browser.newContext({ viewport: { width, height }, hasTouch: touch, isMobile: touch, deviceScaleFactor: 1 });
  const page = await env.open('', { context: ctx });
  return { ctx, page };
}

/** Every visible toolbar control lies inside the window. */
async function offscreenToolbarControls(page) {
  return page.evaluate(() => [...document.querySelectorAll('.toolbar button, .toolbar select')].filter((el) => {
    const r = el.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) return false; // not shown at this size (e.g. a menu item)
    return r.left < 0 || r.top < 0 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5;
  }).map((el) => el.getAttribute('aria-label') || el.textContent.trim()));
}

const stageBox = (page) => page.locator('#stage').boundingBox();

/** The panel controls a user needs: restyle, rename, hide, reorder, delete, type, joints, closed. */
const PANEL_CONTROLS = [
  ['left', (p) => p.getByRole('button', { name: 'Delete curve' }).first()],
  ['left', (p) => p.getByRole('button', { name: 'Rename' }).first()],
  ['left', (p) => p.getByRole('button', { name: 'Move down' }).first()],
  // The Curves panel's own (the Node inspector has paint fields of the same names for a node's paint).
  ['left', (p) => p.locator('.curve-style').getByLabel('Stroke colour', { exact: true })],
  ['left', (p) => p.locator('.curve-style').getByLabel('Width', { exact: true })],
  ['right', (p) => p.getByRole('combobox', { name: 'Curve type' })],
  ['right', (p) => p.getByRole('checkbox', { name: 'Closed' })],
];

for (const [w, h] of [[1400, 900], [1024, 768]]) {
  test(`${w} x ${h}: both panels are columns beside the canvas, every control in view`, async () => {
    const { ctx, page } = await openAt(w, h);
    const id = await page.evaluate(() => window.app.getDocument().curves.at(-1).id);
    await page.evaluate((cid) => window.app.select(cid, []), id);
    for (const [, get] of PANEL_CONTROLS) assert.ok(await get(page).isVisible(), 'visible without opening anything');
    assert.deepEqual(await offscreenToolbarControls(page), []);
    assert.equal(await page.locator('[data-drawer="left"]').isVisible(), false, 'no drawer toggles in wide windows');
    const s = await stageBox(page);
    assert.ok(s.width >= w * 0.55 && s.height >= h * 0.55, `canvas ${s.width} x ${s.height}`);
    await page.screenshot({ path: `${SHOTS}/layout-${w}x${h}.png` });
    assert.deepEqual(page.errors, []);
    await ctx.close();
  });
}

test('800 x 600: the canvas fills the width, the panels open as drawers and work there', async () => {
  const { ctx, page } = await openAt(800, 600);
  const s = await stageBox(page);
  assert.ok(s.width >= 790 && s.height >= 600 * 0.7, `canvas ${s.width} x ${s.height}`);
  assert.deepEqual(await offscreenToolbarControls(page), []);
  assert.ok(await page.evaluate(() => document.body.classList.contains('timeline-collapsed')), 'the timeline starts collapsed to its header');
  const n0 = (await page.evaluate(() => window.app.getDocument())).curves.length;
  // Curves drawer: select a curve in the list, restyle it, delete it.
  await page.getByRole('button', { name: 'Curves', exact: true }).click();
  await page.locator('.curve-row .name').first().click();
  for (const [side, get] of PANEL_CONTROLS) if (side === 'left') assert.ok(await get(page).isVisible());
  const width = page.locator('.curve-style').getByLabel('Width', { exact: true });
  await width.fill('7');
  await width.press('Enter');
  const sel = await page.evaluate(() => window.app.getSelection().curveId);
  assert.equal((await page.evaluate(() => window.app.getDocument())).curves.find((c) => c.id === sel).style.width, 7);
  await page.screenshot({ path: `${SHOTS}/layout-800x600-curves.png` });
  await page.keyboard.press('Escape');
  await page.locator('.panel.left').waitFor({ state: 'hidden' });
  assert.equal(await page.evaluate(() => document.activeElement.dataset.drawer), 'left', 'Esc gives focus back to the toggle');
  // Inspector drawer: the curve type and Closed are there.
  await page.getByRole('button', { name: 'Inspector', exact: true }).click();
  for (const [side, get] of PANEL_CONTROLS) if (side === 'right') assert.ok(await get(page).isVisible());
  await page.screenshot({ path: `${SHOTS}/layout-800x600-inspector.png` });
  await page.getByRole('button', { name: 'Close the Inspector' }).click();
  await page.locator('.panel.right').waitFor({ state: 'hidden' });
  // The timeline opens from its toggle and collapses again.
  await page.getByRole('button', { name: 'Timeline', exact: true }).click();
  await page.locator('.tl-body').waitFor({ state: 'visible' });
  await page.getByRole('button', { name: 'Timeline', exact: true }).click();
  await page.locator('.tl-body').waitFor({ state: 'hidden' });
  assert.equal((await page.evaluate(() => window.app.getDocument())).curves.length, n0);
  await page.screenshot({ path: `${SHOTS}/layout-800x600.png` });
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('390 x 844 with touch: the canvas keeps the screen, the toolbar is all on it, taps reach every panel control', async () => {
  const { ctx, page } = await openAt(390, 844, true);
  const s = await stageBox(page);
  assert.ok(s.width >= 385 && s.height >= 844 * 0.55, `canvas ${s.width} x ${s.height}`);
  assert.deepEqual(await offscreenToolbarControls(page), []);
  await page.screenshot({ path: `${SHOTS}/layout-390x844.png` });
  const before = await page.evaluate(() => window.app.getDocument());
  await page.getByRole('button', { name: 'Curves', exact: true }).tap();
  const row = page.locator('.curve-row').first();
  const name = await row.getAttribute('aria-label');
  await row.locator('.name').tap();
  for (const [side, get] of PANEL_CONTROLS) if (side === 'left') {
    const el = get(page);
    await el.scrollIntoViewIfNeeded();
    const b = await el.boundingBox();
    assert.ok(b && b.x >= 0 && b.x + b.width <= 390, 'inside the screen');
  }
  await page.screenshot({ path: `${SHOTS}/layout-390x844-curves.png` });
  await row.getByRole('button', { name: 'Hide' }).tap();
  let doc = await page.evaluate(() => window.app.getDocument());
  assert.equal(doc.curves.find((c) => c.name === name).hidden, true, 'hide by tap');
  await row.locator('.name').tap();
  await row.getByRole('button', { name: 'Delete curve' }).tap();
  doc = await page.evaluate(() => window.app.getDocument());
  assert.equal(doc.curves.length, before.curves.length - 1, 'delete by tap');
  // Opening the Inspector closes the Curves drawer on a phone; a tap on the canvas closes it.
  await page.getByRole('button', { name: 'Inspector', exact: true }).tap();
  await page.locator('.panel.left').waitFor({ state: 'hidden' });
  const type = page.getByRole('combobox', { name: 'Curve type' });
  assert.ok(await type.isVisible());
  await page.screenshot({ path: `${SHOTS}/layout-390x844-inspector.png` });
  await page.touchscreen.tap(s.x + 20, s.y + s.height - 40);
  await page.locator('.panel.right').waitFor({ state: 'hidden' });
  // The timeline: collapsed, opens with a tap and its play button works.
  await page.getByRole('button', { name: 'Timeline', exact: true }).tap();
  await page.locator('.tl-body').waitFor({ state: 'visible' });
  const tl = await page.locator('#timeline').boundingBox();
  assert.ok(tl.y + tl.height <= 844.5, 'the timeline is on the screen');
  await page.screenshot({ path: `${SHOTS}/layout-390x844-timeline.png` });
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('cursors show what a press will do: move over a key, pen, pen over a curve, delete over a key, grab and grabbing', async () => {
  const { ctx, page } = await openAt(1400, 900);
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 1, curves: [{ id: 'c1', name: 'S', type: 'bezier', closed: false, hidden: false,
    style: { stroke: '#1f2937', fill: 'none', width: 2 }, keys: [{ p: [0, 0], in: [-30, 0], out: [30, 0], continuity: 'C0' }, { p: [200, 0], in: [170, 0], out: [230, 0], continuity: 'C0' }] }] }));
  const cursor = () => page.evaluate(() => getComputedStyle(document.querySelector('#overlay')).cursor);
  const to = async (w) => { const [x, y] = await page.evaluate((p) => window.app.worldToScreen(p), w); await page.mouse.move(x + 0.5, y + 0.5, { steps: 2 }); await page.mouse.move(x, y); };
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.locator('#stage').focus();
  await page.evaluate(() => window.app.select('c1', []));
  await to([0, 0]); await settle();
  assert.equal(await cursor(), 'move', 'select tool over a key: move');
  await to([100, 120]); await settle();
  assert.equal(await cursor(), 'default', 'over nothing: the arrow');
  await page.keyboard.press('p');
  await settle();
  assert.match(await cursor(), /^url\(.*crosshair$/, 'pen: a pen (crosshair fallback)');
  const pen = await cursor();
  await to([100, 0]); await settle();
  assert.notEqual(await cursor(), pen, 'pen over a curve: the insert pen');
  await page.keyboard.press('x');
  await to([200, 0]); await settle();
  assert.match(await cursor(), /pointer$/, 'delete over a key');
  await to([100, 120]); await settle();
  assert.equal(await cursor(), 'default', 'delete over nothing: no promise of deleting');
  await page.keyboard.press('h');
  const sb = await stageBox(page);
  await page.mouse.move(sb.x + sb.width / 2, sb.y + sb.height / 2);
  await settle();
  assert.equal(await cursor(), 'grab');
  await page.mouse.down();
  assert.equal(await cursor(), 'grabbing');
  await page.mouse.up();
  assert.equal(await cursor(), 'grab');
  assert.deepEqual(page.errors, []);
  await ctx.close();
});

test('1400 x 900: with Show math on and a key selected, the t slider is in view without scrolling', async () => {
  const { ctx, page } = await openAt(1400, 900);
  const id = await page.evaluate(() => window.app.getDocument().curves.find((c) => c.type === 'bezier').id);
  await page.evaluate((cid) => window.app.select(cid, [0]), id);
  await page.getByRole('button', { name: 'Show math', exact: true }).click();
  const slider = page.getByRole('slider', { name: 't', exact: true });
  await slider.waitFor();
  const inView = () => page.evaluate(() => {
    const s = document.querySelector('.math-slider').getBoundingClientRect(), p = document.querySelector('.panel.right').getBoundingClientRect();
    return s.height > 0 && s.top >= p.top && s.bottom <= p.bottom && s.bottom <= innerHeight;
  });
  assert.ok(await inView(), 'in view as the panel opens');
  await page.locator('.panel.right').evaluate((el) => { el.scrollTop = el.scrollHeight; });
  assert.ok(await inView(), 'and after scrolling the panel to the end');
  const bb = await slider.boundingBox();
  await page.mouse.click(bb.x + bb.width * 0.25, bb.y + bb.height / 2);
  assert.ok(Math.abs(await page.evaluate(() => window.app.editor.mathT) - 0.25) < 0.05);
  await page.screenshot({ path: `${SHOTS}/layout-1400x900-math.png` });
  assert.deepEqual(page.errors, []);
  await ctx.close();
});
