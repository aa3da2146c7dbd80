// "Export frames" (src/anim/export): through the Export animation menu, one zip of PNG frames
// downloads; a real unzip accepts it (`unzip -t`, else `python3 -m zipfile -t`), it is read back
// here (stored entries frame-0000.png ..., CRC-32 by node's zlib), and frame k, decoded in the page,
// is the picture of the stage after window.app.setTime(k / fps): the same renderer at the same
// size, and the stage canvas itself where it shows the scene at zoom 1 (inside the line that frames
// the scene). Cancel stops at once.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import zlib from 'node:zlib';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** A fresh page, closed when the test ends (pages left open keep drawing on a 2-core machine). */
async function openPage(t) {
  const page = await env.open();
  t.after(() => page.close().catch(() => {}));
  return page;
}

const FPS = 30, FRAMES = 180;
// Wait for `n` animation frames of the page: time for any frame-driven work to show, not a fixed sleep.
const frames = (page, n) => page.evaluate((n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);


async function openFish(page) {
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.some((n) => n.id === 'koi'));
  await page.evaluate(() => window.app.pause());
}

async function openExport(page) {
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: 'Export frames' }).click();
  const dialog = page.locator('dialog.export-dialog');
  await dialog.waitFor({ state: 'visible' });
  return dialog;
}

/** A real unzip's verdict: { tool, output } (throws when the archive is refused). */
function testArchive(path) {
  if (existsSync('/usr/bin/unzip')) return { tool: 'unzip -t', output: execFileSync('/usr/bin/unzip', ['-t', path], { encoding: 'utf8' }) };
  return { tool: 'python3 -m zipfile -t', output: execFileSync('python3', ['-m', 'zipfile', '-t', path], { encoding: 'utf8' }) };
}

// The archive read back: end record -> central directory -> each local header and its data.
function readZip(buf) {
  const end = buf.length - 22;
  assert.equal(buf.readUInt32LE(end), 0x06054b50, 'the end record closes the file');
  const count = buf.readUInt16LE(end + 10), dirAt = buf.readUInt32LE(end + 16);
  const entries = [];
  for (let i = 0, p = dirAt; i < count; i++) {
    assert.equal(buf.readUInt32LE(p), 0x02014b50);
    const method = buf.readUInt16LE(p + 10), crc = buf.readUInt32LE(p + 16), size = buf.readUInt32LE(p + 24);
    const nameLen = buf.readUInt16LE(p + 28), local = buf.readUInt32LE(p + 42);
    const name = buf.subarray(p + 46, p + 46 + nameLen).toString('utf8');
    assert.equal(buf.readUInt32LE(local), 0x04034b50, `local header of ${name}`);
    const at = local + 30 + buf.readUInt16LE(local + 26) + buf.readUInt16LE(local + 28);
    entries.push({ name, method, crc, localCrc: buf.readUInt32LE(local + 14), data: buf.subarray(at, at + size) });
    p += 46 + nameLen + buf.readUInt16LE(p + 30) + buf.readUInt16LE(p + 32);
  }
  return entries;
}

test('Export frames: a zip of PNGs that unzip accepts, and frame k is the stage at k / fps', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const dialog = await openExport(page);
  const text = await dialog.innerText();
  assert.match(text, /PNG images in one zip/);
  assert.match(text, /fish\.zip/);
  assert.match(text, /180 \(6 s, loops\)/);
  const downloading = page.waitForEvent('download', { timeout: 180_000 });
  await dialog.getByRole('button', { name: 'Export frames' }).click();
  await page.waitForFunction(() => +document.querySelector('.export-dialog [role="progressbar"]')?.getAttribute('aria-valuenow') > 0, null, { timeout: 60_000 });
  const download = await downloading;
  assert.equal(download.suggestedFilename(), 'fish.zip');
  assert.match(await page.locator('#toasts').innerText(), /Exported fish\.zip: 180 PNG frames, 1280 × 720/);
  const path = await download.path();

  const { tool, output } = testArchive(path);
  if (tool === 'unzip -t') {
    assert.match(output, /No errors detected in compressed data/, output.slice(-300));
    assert.equal((output.match(/ OK\n/g) ?? []).length, FRAMES, `${tool} tests every entry`);
  }
  const entries = readZip(await readFile(path));
  assert.deepEqual(entries.map((e) => e.name), Array.from({ length: FRAMES }, (_, k) => `frame-${String(k).padStart(4, '0')}.png`));
  for (const e of entries) {
    assert.equal(e.method, 0, `${e.name} is stored`);
    assert.equal(e.crc, zlib.crc32(e.data), `${e.name}: the CRC-32 of its data`);
    assert.equal(e.localCrc, e.crc);
    assert.equal(e.data.subarray(1, 4).toString('latin1'), 'PNG');
  }

  const picks = [0, 1, 12, 168, 179]; // the koi is in the stage's view at these (it swims out of it mid-loop)
  const r = await page.evaluate(async ({ pngs, FPS }) => {
    const { createBackend } = await import('/src/anim/render/index.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const doc = window.app.getDocument();
    const be = createBackend(window.app.rendererBackend(), new OffscreenCanvas(1280, 720));
    be.resize(1280, 720, 1);
    // The stage at zoom 1 with world (0, 0) at its top-left: it shows the scene's top-left part.
    window.app.setCamera({ x: 0, y: 0, zoom: 1 });
    const view = window.app.getViewport();
    const sw = Math.min(1280, Math.floor(view.width)), sh = Math.min(720, Math.floor(view.height));
    const out = {};
    for (const [k, b64] of Object.entries(pngs)) {
      const bmp = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }));
      const ctx = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d', { willReadFrequently: true });
      ctx.drawImage(bmp, 0, 0);
      const png = ctx.getImageData(0, 0, bmp.width, bmp.height).data;
      window.app.setTime(k / FPS);
      be.draw(frameOf(doc, window.app.getPose(), [1, 0, 0, 1, 0, 0], { background: doc.scene.background }));
      const same = be.readPixels(0, 0, 1280, 720);
      let worstRenderer = 0;
      for (let i = 0; i < png.length; i++) worstRenderer = Math.max(worstRenderer, Math.abs(png[i] - same[i]));
      // The stage composites two layers (the grid layer with the scene's background, then the
      // renderer's transparent canvas), so antialiased edges of translucent paint differ by a few
      // levels: count the values off by more than 2 against the stage at k, and at a neighbour.
      // The stage frames the scene with a 1-pixel line: two pixels in from its edge.
      const off = (stage) => {
        let n = 0;
        for (let y = 2; y < sh; y++) {
          for (let x = 2; x < sw; x++) {
            const a = 4 * (y * 1280 + x), b = 4 * (y * sw + x);
            for (let c = 0; c < 4; c++) if (Math.abs(png[a + c] - stage[b + c]) > 2) n++;
          }
        }
        return n;
      };
      const offStage = off(window.app.stagePixels(0, 0, sw, sh));
      const time = window.app.getTime();
      const j = +k === 179 ? 178 : +k + 1;
      window.app.setTime(j / FPS);
      const offNeighbour = off(window.app.stagePixels(0, 0, sw, sh));
      out[k] = { size: [bmp.width, bmp.height], worstRenderer, offStage, offNeighbour, neighbour: j, time, values: 4 * (sw - 2) * (sh - 2) };
    }
    return { out, stageSize: [sw, sh] };
  }, { pngs: Object.fromEntries(picks.map((k) => [k, entries[k].data.toString('base64')])), FPS });

  assert.ok(r.stageSize[0] >= 400 && r.stageSize[1] >= 300, `the stage shows a good part of the scene (${r.stageSize})`);
  for (const k of picks) {
    const f = r.out[k];
    assert.deepEqual(f.size, [1280, 720]);
    assert.ok(f.worstRenderer <= 1, `frame ${k} = the renderer at ${k}/${FPS} s, same size (largest difference ${f.worstRenderer})`);
    assert.equal(f.time, k / FPS);
    assert.ok(f.offStage < f.values * 0.002, `frame ${k} = the stage after setTime(${k}/${FPS}) (${f.offStage} of ${f.values} values off by more than 2)`);
    assert.ok(f.offStage * 5 < f.offNeighbour, `frame ${k} is nearer the stage at ${k} than at ${f.neighbour} (${f.offStage} vs ${f.offNeighbour} values off)`);
  }
  assert.deepEqual(page.errors, []);
});

test('Export frames at 0.5x: half-size PNGs; Cancel stops the PNG encoding at once and writes nothing', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  await page.evaluate(() => {
    window.pngs = 0;
    const convert = OffscreenCanvas.prototype.convertToBlob;
    OffscreenCanvas.prototype.convertToBlob = function (...a) { window.pngs++; return convert.apply(this, a); };
  });
  let dialog = await openExport(page);
  await dialog.locator('label', { hasText: '0.5×' }).click();
  const downloading = page.waitForEvent('download', { timeout: 120_000 });
  await dialog.getByRole('button', { name: 'Export frames' }).click();
  const download = await downloading;
  const entries = readZip(await readFile(await download.path()));
  assert.equal(entries.length, FRAMES);
  const buf = entries[0].data;
  assert.deepEqual([buf.readUInt32BE(16), buf.readUInt32BE(20)], [640, 360], 'the PNG header says 640 x 360');

  let downloads = 0;
  page.on('download', () => downloads++);
  await page.evaluate(() => { window.pngs = 0; });
  dialog = await openExport(page);
  assert.equal(await dialog.locator('input[value="0.5"]').isChecked(), true, 'the size chosen last time is kept');
  await dialog.locator('label', { hasText: '2×' }).click();
  await dialog.getByRole('button', { name: 'Export frames' }).click();
  await page.waitForFunction(() => window.pngs >= 5, null, { timeout: 60_000 });
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  const atCancel = await page.evaluate(() => window.pngs);
  // The export has ended (its message is up); then frames in which a stray encode would show.
  await page.waitForFunction(() => /Export cancelled/.test(document.querySelector('#toasts')?.innerText ?? ''));
  await frames(page, 30);
  const later = await page.evaluate(() => window.pngs);
  assert.ok(later - atCancel <= 1, `PNG encoding stops (${atCancel} -> ${later})`);
  assert.ok(atCancel < FRAMES);
  assert.equal(downloads, 0, 'no file is written');
  assert.match(await page.locator('#toasts').innerText(), /Export cancelled: no file was written/);
  assert.deepEqual(page.errors, []);
});
