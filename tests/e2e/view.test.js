// The view: pan, zoom around the cursor, pinch, fit, resize and crisp canvases at any pixel ratio.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { toPage } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const camera = (page) => page.evaluate(() => ({ ...window.app.getCamera() }));
const stageCentre = async (page) => {
  const box = await page.locator('#overlay').boundingBox();
  return [box.x + box.width / 2, box.y + box.height / 2];
};

test('Ctrl+wheel zooms around the cursor: the point under it stays put', async () => {
  const page = await env.open();
  const [x, y] = await stageCentre(page);
  const at = [x + 120, y - 80];
  const world = await page.evaluate((p) => window.app.screenToWorld(p), at);
  const z0 = (await camera(page)).zoom;
  await page.mouse.move(...at);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -200);
  await page.keyboard.up('Control');
  await page.waitForFunction((z) => window.app.getCamera().zoom > z, z0);
  const back = await toPage(page, world);
  assert.ok(Math.hypot(back[0] - at[0], back[1] - at[1]) < 1e-6, `the world point stays under the cursor (${back} vs ${at})`);
  assert.equal(await page.evaluate(() => window.visualViewport.scale), 1, 'the page itself did not zoom');
});

test('the wheel, Space+drag and a middle-button drag pan the view', async () => {
  const page = await env.open();
  const [x, y] = await stageCentre(page);
  let c0 = await camera(page);
  await page.mouse.move(x, y);
  await page.mouse.wheel(0, 100);
  await page.waitForFunction((cy) => window.app.getCamera().y !== cy, c0.y);
  let c1 = await camera(page);
  assert.ok(Math.abs((c1.y - c0.y) * c1.zoom - 100) < 1e-6, 'wheel pans by its delta');

  const before = await page.evaluate(() => window.app.getDocument());
  c0 = await camera(page);
  await page.keyboard.down(' ');
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 50, y + 30, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up(' ');
  c1 = await camera(page);
  assert.ok(Math.abs((c0.x - c1.x) * c1.zoom - 50) < 1e-6 && Math.abs((c0.y - c1.y) * c1.zoom - 30) < 1e-6, 'Space+drag pans');

  c0 = c1;
  await page.mouse.move(x, y);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(x - 40, y + 20, { steps: 4 });
  await page.mouse.up({ button: 'middle' });
  c1 = await camera(page);
  assert.ok(Math.abs((c1.x - c0.x) * c1.zoom - 40) < 1e-6, 'middle drag pans');
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before, 'panning never edits');
});

test('+ and - zoom, Shift+1 fits everything, Shift+2 fits the selection', async () => {
  const page = await env.open();
  const z0 = (await camera(page)).zoom;
  await page.locator('#stage').focus();
  await page.keyboard.press('+');
  assert.ok(Math.abs((await camera(page)).zoom / z0 - 1.25) < 1e-9);
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await page.keyboard.press('Shift+1');
  const inView = await page.evaluate(async () => {
    const S = await import('/src/splines/index.js');
    const r = document.querySelector('#overlay').getBoundingClientRect();
    return window.app.getDocument().curves.every((c) => {
      const b = S.bounds(c);
      return [b.min, b.max].every((p) => { const [x, y] = window.app.worldToScreen(p); return x >= r.left && x <= r.right && y >= r.top && y <= r.bottom; });
    });
  });
  assert.ok(inView, 'every curve is inside the canvas after Shift+1');
  const id = await page.evaluate(() => window.app.getDocument().curves[0].id);
  await page.evaluate((cid) => window.app.select(cid, []), id);
  const zAll = (await camera(page)).zoom;
  await page.keyboard.press('Shift+2');
  assert.ok((await camera(page)).zoom >= zAll, 'fitting one curve zooms in at least as far as fitting all');
});

test('two-finger pinch on a touch screen zooms, and cancels the first finger\'s edit', async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, hasTouch: true });
  const page = await env.open('', { context: ctx });
  const before = await page.evaluate(() => window.app.getDocument());
  const z0 = (await camera(page)).zoom;
  const [x, y] = await stageCentre(page);
  const cdp = await ctx.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([px, py], id) => ({ x: px, y: py, id })) });
  await touch('touchStart', [[x - 30, y]]);
  await touch('touchStart', [[x - 30, y], [x + 30, y]]);
  for (let k = 1; k <= 5; k++) await touch('touchMove', [[x - 30 - 10 * k, y], [x + 30 + 10 * k, y]]);
  await touch('touchEnd', []);
  const z1 = (await camera(page)).zoom;
  assert.ok(Math.abs(z1 / z0 - 160 / 60) < 0.02, `pinch zoom follows the fingers (${z1 / z0})`);
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before, 'a pinch never edits the document');
  await ctx.close();
});

test('canvases are backed at devicePixelRatio and follow the window size', async () => {
  const page = await env.open('', { deviceScaleFactor: 2 });
  const sizes = () => page.evaluate(() => [...document.querySelectorAll('.stage canvas')].map((c) => {
    const r = c.getBoundingClientRect();
    return [c.width, c.height, r.width, r.height];
  }));
  for (const [w, h, cw, ch] of await sizes()) assert.ok(w === Math.round(cw * 2) && h === Math.round(ch * 2), `backing ${w}x${h} for css ${cw}x${ch}`);
  await page.setViewportSize({ width: 1000, height: 700 });
  await page.waitForFunction(() => { const c = document.querySelector('#scene'); return c.width === Math.round(c.getBoundingClientRect().width * 2); });
  const [[w, , cw]] = await sizes();
  assert.equal(w, Math.round(cw * 2));
  assert.equal(await page.evaluate(() => window.app.getViewport().width), cw);
  assert.deepEqual(page.errors, []);
});

test('the view (zoom, pan, grid, snap) survives a reload', async () => {
  const page = await env.open();
  const [x, y] = await stageCentre(page);
  await page.mouse.move(x, y);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -300);
  await page.keyboard.up('Control');
  await page.mouse.wheel(0, 120);
  await page.getByRole('button', { name: 'Grid', exact: true }).click();
  await page.getByRole('button', { name: 'Snap to grid', exact: true }).click();
  const centre = await page.evaluate((p) => window.app.screenToWorld(p), [x, y]);
  const c0 = await camera(page);
  const o0 = await page.evaluate(() => ({ grid: window.app.getOptions().grid, snap: window.app.getOptions().snap }));
  // The last change is written 150 ms after it (or on pagehide): wait until what is stored is
  // the view as it is now.
  await page.waitForFunction(() => {
    const v = JSON.parse(localStorage.getItem('spline-studio:view') ?? 'null'), c = window.app.getCamera(), o = window.app.getOptions();
    return v && v.zoom === c.zoom && v.grid === !!o.grid && v.snap === !!o.snap && Math.abs(v.cx - (c.x + window.app.getViewport().width / 2 / c.zoom)) < 1e-9;
  });
  await page.reload();
  await page.waitForFunction(() => window.app && window.app.ready === true);
  const c1 = await camera(page);
  assert.ok(Math.abs(c1.zoom - c0.zoom) < 1e-9, `zoom ${c1.zoom} vs ${c0.zoom}`);
  const back = await page.evaluate((p) => window.app.screenToWorld(p), [x, y]);
  assert.ok(Math.hypot(back[0] - centre[0], back[1] - centre[1]) < 1e-6, 'the same world point at the centre');
  assert.deepEqual(await page.evaluate(() => ({ grid: window.app.getOptions().grid, snap: window.app.getOptions().snap })), o0);
  assert.equal(await page.getByRole('button', { name: 'Snap to grid', exact: true }).getAttribute('aria-pressed'), String(o0.snap));
  assert.deepEqual(page.errors, []);
});

test('a two-finger pinch zooms around its midpoint: the world point under the fingers stays under them as they move', async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, hasTouch: true });
  const page = await env.open('', { context: ctx });
  const box = await page.locator('#overlay').boundingBox();
  // Off centre, so that a zoom about the canvas centre (or the first finger) would fail.
  const a0 = [box.x + box.width * 0.25, box.y + box.height * 0.3], b0 = [a0[0] + 80, a0[1] + 60];
  const mid0 = [(a0[0] + b0[0]) / 2, (a0[1] + b0[1]) / 2];
  const world = await page.evaluate((p) => window.app.screenToWorld(p), mid0);
  const z0 = (await camera(page)).zoom;
  const cdp = await ctx.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([px, py], id) => ({ x: px, y: py, id })) });
  await touch('touchStart', [a0]);
  await touch('touchStart', [a0, b0]);
  // Spread to twice the distance while the midpoint moves by (+50, +30).
  let a = a0, b = b0;
  for (let k = 1; k <= 5; k++) {
    const s = 1 + k / 5, shift = [10 * k, 6 * k];
    a = [mid0[0] + shift[0] - 40 * s, mid0[1] + shift[1] - 30 * s];
    b = [mid0[0] + shift[0] + 40 * s, mid0[1] + shift[1] + 30 * s];
    await touch('touchMove', [a, b]);
  }
  const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  // Under load the last move may be handled a frame later: wait for the camera to settle there
  // (the assertions below still decide).
  await page.waitForFunction((z) => Math.abs(window.app.getCamera().zoom / z - 2) < 0.02, z0).catch(() => {});
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
  const z1 = (await camera(page)).zoom;
  assert.ok(Math.abs(z1 / z0 - 2) < 0.02, `zoom follows the spread (${z1 / z0})`);
  const back = await toPage(page, world);
  assert.ok(Math.hypot(back[0] - mid[0], back[1] - mid[1]) < 1.5, `the point under the midpoint moved with it (${back} vs ${mid})`);
  await touch('touchEnd', []);
  await ctx.close();
});
