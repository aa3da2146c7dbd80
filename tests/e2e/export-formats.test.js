// The Animation menu's other formats (issue 18), pressed with the real mouse and keyboard, the
// download taken and checked by other readers than ours: ffprobe and ffmpeg (MP4, GIF, APNG),
// unzip (dotLottie, sprite sheet) and Chromium's own ImageDecoder (GIF, APNG, the sheet's PNG).
// Frame counts and durations are exact, and decoded frames are compared with the renderer's
// own frames at i / fps: the same pixels for the lossless formats, the nearest palette colour of
// each pixel for GIF, closer to frame k than to k - 1 and k + 1 for H.264.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { frames, within } from './util.js';
import { probe, decodeErrors, ffmpegFrame, unzipTest, requireTool } from '../media.js';

let env, dir;
before(async () => {
  requireTool('ffprobe'); requireTool('ffmpeg'); requireTool('unzip');
  env = await setup();
  dir = await mkdtemp(join(tmpdir(), 'export-formats-'));
});
after(async () => { await env?.close(); if (dir) await rm(dir, { recursive: true, force: true }); });

async function openPage(t, options) {
  const page = await env.open('', options);
  t.after(() => page.close().catch(() => {}));
  return page;
}
async function openFish(page) {
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.some((n) => n.id === 'koi'));
  await page.evaluate(() => window.app.pause());
}
/** The menu item by the mouse; the dialog. */
async function openItem(page, item) {
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: item, exact: true }).click();
  await page.getByRole('dialog', { name: item }).waitFor({ state: 'visible' });
  return page.locator('dialog.export-dialog'); // the settings, then the progress (another title)
}
/** Choose a size (its "0.25×" label) and a frame rate in the dialog with the mouse. */
async function choose(dialog, { scale, fps, dither }) {
  if (scale) await dialog.locator('.sizes label', { hasText: `${scale}×` }).click();
  if (fps) await dialog.getByLabel('Frame rate').selectOption(String(fps));
  if (dither) await dialog.getByLabel('Dithering').selectOption(dither);
}
/** Press the dialog's export button and take the download: { path, name, bytes }. */
async function exportAndTake(page, dialog, button, { timeout = 240_000 } = {}) {
  const downloading = page.waitForEvent('download', { timeout });
  await dialog.getByRole('button', { name: button, exact: true }).click();
  const dl = await downloading;
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { path, name: dl.suggestedFilename(), bytes: new Uint8Array(await readFile(path)) };
}
const b64 = (bytes) => Buffer.from(bytes.buffer, bytes.byteOffset, bytes.length).toString('base64');
const unb64 = (s) => new Uint8Array(Buffer.from(s, 'base64'));

/** The renderer's frames `ks` of the open document at w x h and `fps` (the export's own drawing), RGBA. */
async function rendered(page, { width, height, fps, ks, background }) {
  const out = await page.evaluate(async ({ width, height, fps, ks, background }) => {
    const { renderFrames } = await import('/src/anim/export/frames.js');
    const { withFps } = await import('/src/anim/export/rate.js');
    let doc = withFps(window.app.getDocument(), fps);
    if (background) doc = { ...doc, scene: { ...doc.scene, background } };
    const want = new Set(ks), got = {};
    const canvas = new OffscreenCanvas(width, height);
    const ctx = canvas.getContext('2d', { willReadFrequently: true });
    for await (const { index } of renderFrames(doc, { width, height, canvas })) {
      if (!want.has(index)) continue;
      const px = ctx.getImageData(0, 0, width, height).data;
      let s = ''; for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
      got[index] = btoa(s);
      if (Object.keys(got).length === want.size) break;
    }
    return got;
  }, { width, height, fps, ks, background });
  return Object.fromEntries(Object.entries(out).map(([k, v]) => [k, unb64(v)]));
}

/** Chromium's ImageDecoder on the file: frame count, repetitions, durations (µs) and frames `ks` as RGBA. */
async function imageDecoder(page, bytes, type, ks) {
  const r = await page.evaluate(async ({ data, type, ks }) => {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    const dec = new ImageDecoder({ data: bytes, type, colorSpaceConversion: 'none', preferAnimation: true });
    await dec.tracks.ready;
    await dec.completed;
    const track = dec.tracks.selectedTrack;
    const out = { frameCount: track.frameCount, repetitionCount: track.repetitionCount, animated: track.animated, durations: [], frames: {} };
    for (let i = 0; i < track.frameCount; i++) {
      const { image } = await dec.decode({ frameIndex: i });
      out.durations.push(image.duration);
      if (ks.includes(i)) {
        const c = new OffscreenCanvas(image.displayWidth, image.displayHeight).getContext('2d', { willReadFrequently: true });
        c.drawImage(image, 0, 0);
        const px = c.getImageData(0, 0, image.displayWidth, image.displayHeight).data;
        let s = ''; for (let j = 0; j < px.length; j += 0x8000) s += String.fromCharCode(...px.subarray(j, j + 0x8000));
        out.frames[i] = btoa(s);
      }
      image.close();
    }
    dec.close();
    return out;
  }, { data: b64(bytes), type, ks });
  r.frames = Object.fromEntries(Object.entries(r.frames).map(([k, v]) => [k, unb64(v)]));
  return r;
}

const mae = (a, b) => { let s = 0; for (let i = 0; i < a.length; i += 4) s += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]); return s / (a.length * 0.75); };
const topBoxes = (bytes) => { const out = []; const v = new DataView(bytes.buffer, bytes.byteOffset); for (let p = 0; p < bytes.length;) { const size = v.getUint32(p); out.push(String.fromCharCode(...bytes.subarray(p + 4, p + 8))); p += size; } return out; };
const toast = (page) => page.locator('#toasts').innerText();

test('Export MP4 with the mouse: H.264 in MP4 (moov first), 180 frames in 6 s that all decode, frame-exact', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  const dialog = await openItem(page, 'Export MP4');
  const text = await dialog.innerText();
  assert.match(text, /MP4 video \(H\.264, High profile\)/);
  assert.match(text, /fish\.mp4/);
  assert.match(text, /180 \(6 s, loops\)/);
  await choose(dialog, { scale: 0.5 });
  const { path, name, bytes } = await exportAndTake(page, dialog, 'Export MP4');
  assert.equal(name, 'fish.mp4');
  assert.deepEqual(topBoxes(bytes), ['ftyp', 'moov', 'mdat'], 'faststart: the index before the media');
  const p = probe(path, { packets: true });
  const v = p.streams[0];
  assert.equal(v.codec_name, 'h264');
  assert.deepEqual([v.width, v.height], [640, 360]);
  assert.equal(Number(v.nb_read_frames), 180);
  assert.equal(Number(v.duration), 6);
  assert.equal(v.time_base, '1/30000');
  assert.deepEqual(p.packets.map((k) => Number(k.pts)), Array.from({ length: 180 }, (_, i) => i * 1000), 'frame i at exactly i / 30 s');
  assert.ok(p.packets.every((k) => Number(k.duration) === 1000));
  assert.equal(decodeErrors(path), '', 'ffmpeg decodes every frame without an error');
  assert.match(await toast(page), /Exported fish\.mp4: 180 frames at 30 fps, 640 × 360, H\.264 in MP4/);
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before, 'the document is unchanged');
  // Frame k of the file is the renderer's frame k: nearer to it than to k - 1 and k + 1.
  const ks = [1, 62, 178];
  const ref = await rendered(page, { width: 640, height: 360, fps: 30, ks: ks.flatMap((k) => [k - 1, k, k + 1]) });
  for (const k of ks) {
    const got = ffmpegFrame(path, k, 640, 360);
    const [prev, same, next] = [k - 1, k, k + 1].map((j) => mae(got, ref[j]));
    assert.ok(same < prev && same < next && same < 4, `frame ${k}: error ${same.toFixed(2)} against ${prev.toFixed(2)} / ${next.toFixed(2)} for its neighbours`);
  }
  assert.deepEqual(page.errors, []);
});

test('Export MP4 where the browser has no H.264 encoder: the dialog says WebM (VP9), and writes it', async (t) => {
  const page = await openPage(t, { init: () => {
    const real = VideoEncoder.isConfigSupported.bind(VideoEncoder);
    VideoEncoder.isConfigSupported = async (c) => (String(c.codec).startsWith('avc1') ? { supported: false, config: c } : real(c));
  } });
  await openFish(page);
  const dialog = await openItem(page, 'Export MP4');
  const text = await dialog.innerText();
  assert.match(text, /WebM video \(VP9\)/);
  assert.match(text, /no H\.264 encoder/);
  assert.match(text, /fish\.webm/);
  await choose(dialog, { scale: 0.5, fps: 10 });
  const { path, name } = await exportAndTake(page, dialog, 'Export MP4');
  assert.equal(name, 'fish.webm');
  const v = probe(path).streams[0];
  assert.equal(v.codec_name, 'vp9');
  assert.equal(Number(v.nb_read_frames), 60);
  assert.equal(decodeErrors(path), '');
});

/**
 * The GIF's colours, delays (cs) and loop count, read from the bytes. The colours are the global
 * table's entries before the transparent index (the table is padded to a power of 2 after it).
 */
function gifFacts(b) {
  const size = 2 << (b[10] & 7), table = b.subarray(13, 13 + 3 * size), delays = [];
  let loop = null, transparent = size, p = 13 + 3 * size;
  const skipBlocks = () => { while (b[p]) p += b[p] + 1; p++; };
  while (b[p] !== 0x3b) {
    assert.ok(p < b.length, 'the GIF ends with its trailer');
    if (b[p] === 0x21) {
      if (b[p + 1] === 0xf9) { delays.push(b[p + 4] | (b[p + 5] << 8)); transparent = b[p + 6]; }
      if (b[p + 1] === 0xff && String.fromCharCode(...b.subarray(p + 3, p + 14)) === 'NETSCAPE2.0') loop = b[p + 16] | (b[p + 17] << 8);
      p += 2;
      skipBlocks();
    } else {
      assert.equal(b[p], 0x2c, `an image at byte ${p}`);
      p += 10 + (b[p + 9] & 0x80 ? 3 * (2 << (b[p + 9] & 7)) : 0) + 1; // descriptor, local table, LZW code size
      skipBlocks();
    }
  }
  return { palette: table.subarray(0, 3 * transparent), delays, loop };
}
/** Every pixel of `got` is the palette colour nearest to the same pixel of `want` (ties either). */
function assertNearest(got, want, palette, what) {
  const n = palette.length / 3;
  let bad = 0;
  for (let i = 0; i < want.length; i += 4) {
    if (want[i + 3] < 128) { if (got[i + 3] !== 0) bad++; continue; }
    let best = Infinity;
    for (let k = 0; k < n; k++) best = Math.min(best, (palette[3 * k] - want[i]) ** 2 + (palette[3 * k + 1] - want[i + 1]) ** 2 + (palette[3 * k + 2] - want[i + 2]) ** 2);
    const d = (got[i] - want[i]) ** 2 + (got[i + 1] - want[i + 1]) ** 2 + (got[i + 2] - want[i + 2]) ** 2;
    if (got[i + 3] !== 255 || d !== best) bad++;
  }
  assert.equal(bad, 0, `${what}: ${bad} pixels are not the nearest palette colour`);
}

test('Export GIF with the keyboard: 90 frames at 15 fps, delays adding up to 6 s, looping, each pixel the nearest palette colour', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  await page.getByRole('button', { name: 'Export animation' }).focus();
  await page.keyboard.press('Enter'); // opens the menu on its first item
  const items = await page.getByRole('menuitem').allInnerTexts();
  for (let i = 0; i < items.indexOf('Export GIF'); i++) await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Enter');
  await page.getByRole('dialog', { name: 'Export GIF' }).waitFor({ state: 'visible' });
  const dialog = page.locator('dialog.export-dialog');
  assert.match(await dialog.innerText(), /fish\.gif/);
  await choose(dialog, { scale: 0.25, fps: 15 });
  assert.match(await dialog.innerText(), /90 \(6 s, loops\)/);
  await dialog.getByRole('button', { name: 'Export GIF' }).focus();
  const downloading = page.waitForEvent('download', { timeout: 240_000 });
  await page.keyboard.press('Enter');
  const dl = await downloading;
  assert.equal(dl.suggestedFilename(), 'fish.gif');
  const path = join(dir, 'keyboard.gif');
  await dl.saveAs(path);
  const bytes = new Uint8Array(await readFile(path));
  const { palette, delays, loop } = gifFacts(bytes);
  assert.equal(delays.length, 90);
  assert.equal(delays.reduce((s, d) => s + d, 0), 600, 'the delays add up to 6 s');
  assert.deepEqual(delays.slice(0, 6), [7, 6, 7, 7, 6, 7]);
  assert.equal(loop, 0, 'loops for ever');
  const s = probe(path).streams[0];
  assert.equal(s.codec_name, 'gif');
  assert.deepEqual([s.width, s.height], [320, 180]);
  assert.equal(Number(s.nb_read_frames), 90);
  assert.equal(Number(s.duration), 6);
  assert.equal(decodeErrors(path), '');
  const ks = [0, 44, 89];
  const dec = await imageDecoder(page, bytes, 'image/gif', ks);
  assert.equal(dec.frameCount, 90);
  assert.equal(dec.repetitionCount, Infinity);
  const ref = await rendered(page, { width: 320, height: 180, fps: 15, ks });
  for (const k of ks) {
    assertNearest(dec.frames[k], ref[k], palette, `ImageDecoder frame ${k}`);
    assertNearest(ffmpegFrame(path, k, 320, 180), ref[k], palette, `ffmpeg frame ${k}`);
  }
});

test('Export GIF of a scene without background: transparent where the frame is, with Floyd–Steinberg dithering', async (t) => {
  const page = await openPage(t);
  const src = JSON.parse(await readFile(new URL('../../examples/fish.json', import.meta.url), 'utf8'));
  src.scene.background = 'none';
  const file = join(dir, 'clear fish.json');
  await writeFile(file, JSON.stringify(src));
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(file);
  await page.waitForFunction(() => window.app.getDocument().scene.background === 'none');
  await page.evaluate(() => window.app.pause());
  const dialog = await openItem(page, 'Export GIF');
  assert.match(await dialog.innerText(), /transparent/);
  await choose(dialog, { scale: 0.25, fps: 10, dither: 'floyd-steinberg' });
  const { path, name, bytes } = await exportAndTake(page, dialog, 'Export GIF');
  assert.match(name, /\.gif$/);
  assert.equal(decodeErrors(path), '');
  assert.equal(Number(probe(path).streams[0].nb_read_frames), 60);
  const ks = [0, 31];
  const dec = await imageDecoder(page, bytes, 'image/gif', ks);
  assert.equal(dec.frameCount, 60);
  const ref = await rendered(page, { width: 320, height: 180, fps: 10, ks });
  for (const k of ks) {
    const got = dec.frames[k], want = ref[k];
    let clear = 0, wrong = 0;
    for (let i = 3; i < want.length; i += 4) {
      if (want[i] < 128) { clear++; if (got[i] !== 0) wrong++; } else if (got[i] !== 255) wrong++;
    }
    assert.ok(clear > 1000, 'most of the frame is clear');
    assert.equal(wrong, 0, `frame ${k}: transparent exactly where the rendered frame is less than half covered`);
    // Dithered: not every pixel is its nearest colour, but the picture is close.
    assert.ok(mae(got, want) < 12, `frame ${k} error ${mae(got, want).toFixed(2)}`);
  }
  assert.match(await toast(page), /transparent background/);
});

test('Export animated PNG: 60 frames of 1/10 s each, looping, every frame exactly the renderer\'s (ImageDecoder and ffmpeg)', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const dialog = await openItem(page, 'Export animated PNG');
  assert.match(await dialog.innerText(), /fish\.animated\.png/);
  await choose(dialog, { scale: 0.25, fps: 10 });
  const { path, name, bytes } = await exportAndTake(page, dialog, 'Export animated PNG');
  assert.equal(name, 'fish.animated.png');
  // acTL and the fcTL delays, read from the chunks.
  const v = new DataView(bytes.buffer, bytes.byteOffset);
  const fctl = [];
  let actl = null;
  for (let p = 8; p < bytes.length;) {
    const len = v.getUint32(p), type = String.fromCharCode(...bytes.subarray(p + 4, p + 8));
    if (type === 'acTL') actl = [v.getUint32(p + 8), v.getUint32(p + 12)];
    if (type === 'fcTL') fctl.push([v.getUint32(p + 8), v.getUint16(p + 28), v.getUint16(p + 30)]);
    p += 12 + len;
  }
  assert.deepEqual(actl, [60, 0], '60 frames, played for ever');
  assert.equal(fctl.length, 60);
  assert.ok(fctl.every(([, num, den]) => num === 1 && den === 10), 'every delay is 1/10 s exactly');
  const ks = [0, 29, 59];
  const dec = await imageDecoder(page, bytes, 'image/png', ks);
  assert.equal(dec.frameCount, 60);
  assert.equal(dec.animated, true);
  assert.equal(dec.repetitionCount, Infinity);
  assert.ok(dec.durations.every((d) => d === 100_000), 'ImageDecoder: every frame lasts 100 ms');
  const ref = await rendered(page, { width: 320, height: 180, fps: 10, ks });
  const p = probe(path);
  assert.equal(p.streams[0].codec_name, 'apng');
  assert.equal(Number(p.streams[0].nb_read_frames), 60);
  assert.equal(decodeErrors(path), '');
  for (const k of ks) {
    assert.equal(mae(dec.frames[k], ref[k]), 0, `ImageDecoder frame ${k} is the rendered frame`);
    assert.equal(mae(ffmpegFrame(path, k, 320, 180), ref[k]), 0, `ffmpeg frame ${k} is the rendered frame`);
  }
});

test('Export sprite sheet: sizes too large are not offered; a zip of the sheet and its hash atlas, each cell the rendered frame', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const dialog = await openItem(page, 'Export sprite sheet');
  assert.equal(await dialog.locator('input[value="2"]').isDisabled(), true, '2x at 30 fps would pass 16,384 px');
  assert.match(await dialog.innerText(), /larger than 16,384 pixels a side/);
  await choose(dialog, { scale: 0.25, fps: 10 });
  assert.match(await dialog.innerText(), /fish\.sprites\.zip \(fish\.png and fish\.json\)/);
  const { path, name, bytes } = await exportAndTake(page, dialog, 'Export sprite sheet');
  assert.equal(name, 'fish.sprites.zip');
  const z = unzipTest(path);
  assert.ok(z.ok, z.text);
  assert.match(z.text, /fish\.png/);
  assert.match(z.text, /fish\.json/);
  const r = await page.evaluate(async (data) => {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    // The zip's stored entries, by name (local headers in order).
    const v = new DataView(bytes.buffer), files = {};
    for (let p = 0; v.getUint32(p, true) === 0x04034b50;) {
      const size = v.getUint32(p + 18, true), n = v.getUint16(p + 26, true), x = v.getUint16(p + 28, true);
      files[new TextDecoder().decode(bytes.subarray(p + 30, p + 30 + n))] = bytes.subarray(p + 30 + n + x, p + 30 + n + x + size);
      p += 30 + n + x + size;
    }
    const atlas = JSON.parse(new TextDecoder().decode(files['fish.json']));
    const bmp = await createImageBitmap(new Blob([files['fish.png']], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d', { willReadFrequently: true });
    c.drawImage(bmp, 0, 0);
    const cells = {};
    for (const k of [0, 33, 59]) {
      const f = atlas.frames[`frame-${String(k).padStart(4, '0')}.png`].frame;
      const px = c.getImageData(f.x, f.y, f.w, f.h).data;
      let s = ''; for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
      cells[k] = btoa(s);
    }
    return { atlas, size: [bmp.width, bmp.height], cells };
  }, b64(bytes));
  assert.equal(Object.keys(r.atlas.frames).length, 60);
  assert.deepEqual(r.atlas.meta.size, { w: r.size[0], h: r.size[1] });
  assert.equal(r.atlas.meta.image, 'fish.png');
  assert.equal(r.atlas.meta.format, 'RGBA8888');
  assert.ok(Math.max(...r.size) <= 16384);
  for (const f of Object.values(r.atlas.frames)) assert.deepEqual([f.frame.w, f.frame.h, f.rotated, f.trimmed], [320, 180, false, false]);
  const ref = await rendered(page, { width: 320, height: 180, fps: 10, ks: [0, 33, 59] });
  for (const k of [0, 33, 59]) assert.equal(mae(unb64(r.cells[k]), ref[k]), 0, `cell ${k} is the rendered frame`);
});

test('Export dotLottie: fish.lottie, a zip that unzip accepts, its manifest and the Lottie export inside', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  await page.getByRole('button', { name: 'Export animation' }).click();
  const downloading = page.waitForEvent('download');
  await page.getByRole('menuitem', { name: 'Export dotLottie', exact: true }).click();
  const dl = await downloading;
  assert.equal(dl.suggestedFilename(), 'fish.lottie');
  const path = join(dir, 'fish.lottie');
  await dl.saveAs(path);
  const z = unzipTest(path);
  assert.ok(z.ok, z.text);
  const bytes = new Uint8Array(await readFile(path));
  const r = await page.evaluate(async (data) => {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    const v = new DataView(bytes.buffer), files = {};
    for (let p = 0; v.getUint32(p, true) === 0x04034b50;) {
      const method = v.getUint16(p + 8, true), csize = v.getUint32(p + 18, true), n = v.getUint16(p + 26, true), x = v.getUint16(p + 28, true);
      const raw = bytes.subarray(p + 30 + n + x, p + 30 + n + x + csize);
      const data = method === 8 ? new Uint8Array(await new Response(new Blob([raw]).stream().pipeThrough(new DecompressionStream('deflate-raw'))).arrayBuffer()) : raw;
      files[new TextDecoder().decode(bytes.subarray(p + 30, p + 30 + n))] = new TextDecoder().decode(data);
      p += 30 + n + x + csize;
    }
    const { exportLottie } = await import('/src/anim/export/lottie.js');
    return { files, expected: JSON.stringify(exportLottie(window.app.getDocument()).json) };
  }, b64(bytes));
  assert.deepEqual(Object.keys(r.files).sort(), ['animations/fish.json', 'manifest.json']);
  const manifest = JSON.parse(r.files['manifest.json']);
  assert.equal(manifest.version, '1.0');
  assert.equal(manifest.generator, 'Spline Studio');
  assert.deepEqual(manifest.animations.map((a) => a.id), ['fish']);
  assert.equal(r.files['animations/fish.json'], r.expected);
  assert.match(await toast(page), /fish\.lottie/);
});

test('A long GIF export shows its progress and Cancel stops it: no file, a message, the dialog gone', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  const dialog = await openItem(page, 'Export GIF');
  await choose(dialog, { scale: 1, fps: 30 }); // 180 frames of 1280 x 720: long on purpose
  await dialog.getByRole('button', { name: 'Export GIF' }).click();
  const bar = dialog.getByRole('progressbar');
  await bar.waitFor();
  assert.equal(await bar.getAttribute('aria-valuemax'), '180');
  await page.waitForFunction(() => +document.querySelector('.export-dialog [role="progressbar"]')?.getAttribute('aria-valuenow') > 0, null, { timeout: 120_000 });
  assert.match(await dialog.innerText(), /(Colours: frame|Frame) \d+ of 180/);
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await within(page.waitForFunction(() => /Export cancelled: no file was written/.test(document.querySelector('#toasts')?.innerText ?? '')), 60_000, 'the cancel message');
  assert.equal(await dialog.isVisible(), false);
  await frames(page, 4);
  assert.equal(downloads.length, 0, 'no file was written');
  assert.deepEqual(page.errors, []);
});
