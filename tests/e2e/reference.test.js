// The reference image with the real mouse and a real file: it shows under the curves, its opacity
// changes the pixels, a lock keeps it in place, undo and reload keep it, a PNG export leaves it out.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup } from './harness.js';
import { getDoc, loadCurves, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const bar = { id: 'bar', name: 'Bar', type: 'bezier', keys: [[-300, 0], [300, 0]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), style: { stroke: '#000000', fill: 'none', width: 8 } };

/** A PNG of w x h pixels of one colour, made by the browser: a Buffer. */
async function pngOf(page, w, h, colour) {
  const b64 = await page.evaluate(({ w, h, colour }) => {
    const c = document.createElement('canvas'); c.width = w; c.height = h;
    const ctx = c.getContext('2d'); ctx.fillStyle = colour; ctx.fillRect(0, 0, w, h);
    return c.toDataURL('image/png').split(',')[1];
  }, { w, h, colour });
  return Buffer.from(b64, 'base64');
}

/** RGBA of page pixels as seen on the screen (a screenshot, decoded by the browser). */
async function screenPixels(page, points) {
  const shot = (await page.screenshot()).toString('base64');
  return page.evaluate(async ({ shot, points }) => {
    const img = new Image(); img.src = `data:image/png;base64,${shot}`; await img.decode();
    const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d'); ctx.drawImage(img, 0, 0);
    return points.map(([x, y]) => Array.from(ctx.getImageData(Math.round(x), Math.round(y), 1, 1).data));
  }, { shot, points });
}

const page0 = (page, p) => page.evaluate((q) => window.app.worldToScreen(q), p);

async function chooseImage(page, file) {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Reference image…' }).click()]);
  await chooser.setFiles(file);
  await page.waitForFunction(() => !!window.app.getDocument().reference);
}

test('a chosen image shows under the curves at its aspect; opacity, move, undo, lock, reload', async () => {
  const page = await env.open();
  await loadCurves(page, [bar]);
  await centreView(page);
  await chooseImage(page, { name: 'red.png', mimeType: 'image/png', buffer: await pngOf(page, 200, 100, '#ff0000') });
  let r = (await getDoc(page)).reference;
  assert.deepEqual([r.x, r.y, r.width, r.height, r.opacity, r.locked, r.hidden], [-100, -50, 200, 100, 0.5, false, false], 'centred in the view at its natural size');
  assert.match(r.src, /^data:image\/png;base64,/);

  // Under the curves: the black bar covers it; elsewhere inside it is half red over the page.
  const inside = await page0(page, [-55, -25]), onBar = await page0(page, [-55, 0]), outside = await page0(page, [-155, -25]);
  let [a, b, c] = await screenPixels(page, [inside, onBar, outside]);
  assert.ok(a[0] > 200 && a[1] > 90 && a[1] < 170, `half red inside: ${a}`);
  assert.ok(b[0] < 60 && b[1] < 60, `the curve is drawn over it: ${b}`);
  assert.ok(c[1] > 200, `not outside: ${c}`);
  await page.screenshot({ path: '/tmp/reference-half.png' });

  // Opacity: the slider at its right end (a click there) makes it opaque; one undo entry.
  const past = await page.evaluate(() => window.app.undoDepth());
  const slider = page.getByRole('slider', { name: 'Reference image opacity' });
  const box = await slider.boundingBox();
  await page.mouse.click(box.x + box.width - 1, box.y + box.height / 2);
  assert.equal((await getDoc(page)).reference.opacity, 1);
  assert.equal(await page.evaluate(() => window.app.undoDepth()), past + 1);
  [a] = await screenPixels(page, [inside]);
  assert.ok(a[0] > 240 && a[1] < 20 && a[2] < 20, `opaque red: ${a}`);

  // Move / scale: drag the picture by (60, 40) screen pixels at 100%.
  await page.getByRole('button', { name: 'Move / scale' }).click();
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'reference.idle');
  await page.mouse.move(inside[0], inside[1]);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(inside[0] + 10 * i, inside[1] + (40 * i) / 6);
  await page.mouse.up();
  r = (await getDoc(page)).reference;
  assert.deepEqual([r.x, r.y, r.width, r.height], [-40, -10, 200, 100]);
  await page.screenshot({ path: '/tmp/reference-move.png' });
  // A corner: scale about the opposite one, keeping the aspect.
  const corner = await page0(page, [160, 90]);
  await page.mouse.move(corner[0], corner[1]);
  await page.mouse.down();
  await page.mouse.move(corner[0] + 50, corner[1] + 5);
  await page.mouse.move(corner[0] + 100, corner[1] + 10);
  await page.mouse.up();
  r = (await getDoc(page)).reference;
  assert.deepEqual([r.x, r.y, r.width, r.height], [-40, -10, 300, 150]);
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  r = (await getDoc(page)).reference;
  assert.deepEqual([r.x, r.y, r.width, r.height], [-100, -50, 200, 100], 'undo returns it');

  // Locked: the tool ends, Move / scale and the fields are disabled, and a drag moves nothing.
  await page.getByRole('checkbox', { name: 'Lock the reference image' }).check();
  assert.equal((await getDoc(page)).reference.locked, true);
  assert.equal(await page.evaluate(() => window.app.getTool()), 'select');
  assert.equal(await page.getByRole('button', { name: 'Move / scale' }).isDisabled(), true);
  assert.equal(await page.getByRole('spinbutton', { name: 'Reference image x' }).isDisabled(), true);
  await page.evaluate(() => window.app.setTool('reference'));
  await page.mouse.move(inside[0], inside[1]);
  await page.mouse.down();
  await page.mouse.move(inside[0] + 80, inside[1] + 80, { steps: 4 });
  await page.mouse.up();
  r = (await getDoc(page)).reference;
  assert.deepEqual([r.x, r.y], [-100, -50], 'a locked image does not move');

  // Unlocked again, the X field moves it.
  await page.getByRole('checkbox', { name: 'Lock the reference image' }).uncheck();
  await page.getByRole('spinbutton', { name: 'Reference image x' }).fill('25');
  await page.getByRole('spinbutton', { name: 'Reference image x' }).press('Enter');
  assert.equal((await getDoc(page)).reference.x, 25);

  // Hide, then reload: kept with the document.
  await page.getByRole('checkbox', { name: 'Hide the reference image' }).check();
  [a] = await screenPixels(page, [await page0(page, [60, -25])]);
  assert.ok(a[1] > 200, `hidden: ${a}`);
  await page.getByRole('checkbox', { name: 'Hide the reference image' }).uncheck();
  const kept = (await getDoc(page)).reference;
  await page.evaluate(() => window.app.flushAutosave());
  await page.reload();
  await page.waitForFunction(() => window.app && window.app.ready === true);
  assert.deepEqual((await getDoc(page)).reference, kept, 'reload keeps it');
  assert.equal(await page.locator('.reference-image').isVisible(), true);
  assert.deepEqual(page.errors, []);
});

test('the PNG export leaves the reference image out; Remove removes it, undoably', async () => {
  const page = await env.open();
  await loadCurves(page, [bar]);
  await centreView(page);
  await chooseImage(page, { name: 'red.png', mimeType: 'image/png', buffer: await pngOf(page, 400, 300, '#ff0000') });
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export PNG', exact: true }).click()]);
  const png = (await readFile(await dl.path())).toString('base64');
  const reds = await page.evaluate(async (b64) => {
    const img = new Image(); img.src = `data:image/png;base64,${b64}`; await img.decode();
    const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d'); ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let red = 0, dark = 0;
    for (let i = 0; i < d.length; i += 4) { if (d[i] > 150 && d[i + 1] < 120 && d[i + 3] > 0) red++; if (d[i] < 60 && d[i + 3] > 200) dark++; }
    return { red, dark };
  }, png);
  assert.equal(reds.red, 0, 'no pixel of the reference image in the export');
  assert.ok(reds.dark > 100, `the curve is in it: ${reds.dark} dark pixels`);
  await page.getByRole('button', { name: 'Remove', exact: true }).click();
  assert.equal((await getDoc(page)).reference, undefined);
  assert.equal(await page.locator('.reference-image').isVisible(), false);
  await page.keyboard.press('Control+z');
  assert.ok((await getDoc(page)).reference);
  assert.deepEqual(page.errors, []);
});

test('a file that is not an image is refused with a message; a too large one is offered a downscale that fits', async () => {
  const page = await env.open();
  await loadCurves(page, [bar]);
  await centreView(page);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Reference image…' }).click()]);
  await chooser.setFiles({ name: 'notes.png', mimeType: 'image/png', buffer: Buffer.from('not a picture') });
  await page.getByText('could not be read as an image').waitFor();
  assert.equal((await getDoc(page)).reference, undefined);
  // Noise does not compress: 1100 x 1100 random pixels are well over 3 MiB as a PNG data URL.
  const big = await page.evaluate(() => {
    const c = document.createElement('canvas'); c.width = 1100; c.height = 1100;
    const ctx = c.getContext('2d'), d = ctx.createImageData(1100, 1100);
    let s = 1;
    for (let i = 0; i < d.data.length; i++) { s ^= s << 13; s ^= s >>> 17; s ^= s << 5; s >>>= 0; d.data[i] = i % 4 === 3 ? 255 : s & 255; }
    ctx.putImageData(d, 0, 0);
    return c.toDataURL('image/png').split(',')[1];
  });
  assert.ok(big.length > 3 * 1024 * 1024, `${big.length} characters`);
  const [chooser2] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Reference image…' }).click()]);
  await chooser2.setFiles({ name: 'noise.png', mimeType: 'image/png', buffer: Buffer.from(big, 'base64') });
  await page.getByText('is too large for a reference image').waitFor();
  assert.equal((await getDoc(page)).reference, undefined, 'nothing added before the choice');
  await page.getByRole('button', { name: 'Downscale to fit' }).click();
  await page.getByText('downscaled from 1100 × 1100').waitFor();
  const r = (await getDoc(page)).reference;
  assert.ok(r.src.length <= 3 * 1024 * 1024, `${r.src.length} characters`);
  assert.ok(Math.abs(r.width / r.height - 1) < 1e-9, 'the aspect is kept');
  assert.deepEqual(page.errors, []);
});

test('with the WebGL2 renderer too, the image is under the curves', async () => {
  const page = await env.open('?renderer=webgl2');
  await loadCurves(page, [bar]);
  await centreView(page);
  await chooseImage(page, { name: 'red.png', mimeType: 'image/png', buffer: await pngOf(page, 200, 100, '#ff0000') });
  const [a, b] = await screenPixels(page, [await page0(page, [-55, -25]), await page0(page, [-55, 0])]);
  assert.ok(a[0] > 200 && a[1] > 90 && a[1] < 170, `half red inside: ${a}`);
  assert.ok(b[0] < 60 && b[1] < 60, `the curve is drawn over it: ${b}`);
  assert.deepEqual(page.errors, []);
});
