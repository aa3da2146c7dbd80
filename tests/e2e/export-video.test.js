// "Export video" (src/anim/export): through the Export animation menu with the real mouse and the
// keyboard, a WebM file downloads; Chromium's <video> plays it for the animation's duration, every
// written frame decodes (the player's count, and WebCodecs' VideoDecoder over the file's blocks,
// demuxed here), and the decoded frame k is the renderer's picture at k / fps, closer to it than
// to frames k - 1 and k + 1 (frame-exact, not real time). Cancel stops the encoder at once and no
// file is written; encoder errors leave a message and the document as it was; without
// VideoEncoder the MediaRecorder fallback warns and still writes a playable file.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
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

const FPS = 30, FRAMES = 180, DURATION = 6; // examples/fish.json: 6 s at 30 fps, looping
// Wait for `n` animation frames of the page: time for any frame-driven work to show, not a fixed sleep.
const frames = (page, n) => page.evaluate((n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);


async function openFish(page) {
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.some((n) => n.id === 'koi'));
  await page.evaluate(() => window.app.pause());
}

async function openExport(page, item = 'Export video') {
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: item }).click();
  const dialog = page.locator('dialog.export-dialog');
  await dialog.waitFor({ state: 'visible' });
  return dialog;
}

/** Bytes of a download, as base64 for the page. */
async function downloaded(download) {
  const path = await download.path();
  return (await readFile(path)).toString('base64');
}

test('Export video: the menu, the dialog and its progress, then a WebM that plays frame-exact', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  const dialog = await openExport(page);
  const text = await dialog.innerText();
  assert.match(text, /30 fps/);
  assert.match(text, new RegExp(`${FRAMES} \\(6 s, loops\\)`));
  assert.match(text, /fish\.webm/);
  assert.match(text, /VP9/);
  const downloading = page.waitForEvent('download', { timeout: 120_000 });
  await dialog.getByRole('button', { name: 'Export video' }).click();
  const bar = dialog.getByRole('progressbar');
  await bar.waitFor();
  assert.equal(await bar.getAttribute('aria-valuemax'), String(FRAMES));
  await page.waitForFunction(() => +document.querySelector('.export-dialog [role="progressbar"]')?.getAttribute('aria-valuenow') > 0, null, { timeout: 60_000 });
  assert.match(await dialog.innerText(), /Frame \d+ of 180/);
  const download = await downloading;
  assert.equal(download.suggestedFilename(), 'fish.webm');
  assert.equal(await dialog.isVisible(), false, 'the dialog closes when the file is written');
  assert.match(await page.locator('#toasts').innerText(), /Exported fish\.webm: 180 frames, 1280 × 720, VP9/);
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before, 'the document is unchanged');
  const b64 = await downloaded(download);

  const r = await page.evaluate(async ({ b64, FPS }) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const v = document.createElement('video');
    v.muted = true;
    document.body.append(v);
    v.src = URL.createObjectURL(new Blob([bytes], { type: 'video/webm' }));
    await new Promise((ok, no) => { v.onloadeddata = ok; v.onerror = () => no(new Error(`the video does not load: ${v.error?.message}`)); });
    const out = { duration: v.duration, width: v.videoWidth, height: v.videoHeight };

    // Frame k, sought in the middle of its display time, against the renderer at k - 1, k, k + 1.
    const { createBackend } = await import('/src/anim/render/index.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const doc = window.app.getDocument();
    const be = createBackend(window.app.rendererBackend(), new OffscreenCanvas(1280, 720));
    be.resize(1280, 720, 1);
    const ref = (k) => { window.app.setTime(Math.max(0, k) / FPS); be.draw(frameOf(doc, window.app.getPose(), [1, 0, 0, 1, 0, 0], { background: doc.scene.background })); return be.readPixels(0, 0, 1280, 720).slice(); };
    const ctx = new OffscreenCanvas(1280, 720).getContext('2d', { willReadFrequently: true });
    const mae = (a, b) => { let s = 0; for (let i = 0; i < a.length; i += 4) s += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]); return s / (a.length * 0.75); };
    out.frames = {};
    for (const k of [1, 45, 110, 178]) {
      // On a loaded machine 'seeked' can come before the sought frame is the one drawImage draws
      // (the element still shows the last one): up to three seeks, the best match kept. A wrong
      // frame in the file fails all three.
      let best = null;
      for (let attempt = 0; attempt < 3 && !(best && best[1] < 2); attempt++) {
        if (attempt) { v.currentTime = 0; await new Promise((ok) => { v.onseeked = ok; }); }
        v.currentTime = (k + 0.5) / FPS;
        await new Promise((ok) => { v.onseeked = ok; });
        ctx.drawImage(v, 0, 0);
        const px = ctx.getImageData(0, 0, 1280, 720).data;
        const errs = [k - 1, k, k + 1].map((j) => mae(px, ref(j)));
        if (!best || errs[1] < best[1]) best = errs;
      }
      out.frames[k] = best;
    }

    // Playing at rate 1 from the start to the end, in a fresh element (seeks decode frames too).
    const p = document.createElement('video');
    p.muted = true;
    document.body.append(p);
    p.src = v.src;
    await new Promise((ok) => { p.onloadeddata = ok; });
    let shown = 0, lastMediaTime = -1, ordered = true;
    const onFrame = (now, m) => { shown++; if (m.mediaTime < lastMediaTime) ordered = false; lastMediaTime = m.mediaTime; p.requestVideoFrameCallback(onFrame); };
    p.requestVideoFrameCallback(onFrame);
    const t0 = performance.now();
    await p.play();
    await new Promise((ok) => { p.onended = ok; });
    out.playedMs = performance.now() - t0;
    out.shown = shown; out.ordered = ordered;
    out.totalVideoFrames = p.getVideoPlaybackQuality().totalVideoFrames;

    // WebCodecs: demux the file's SimpleBlocks (a walk written here) and decode every one.
    const vint = (p, id) => { let n = 1; while (!(bytes[p] & (0x80 >> (n - 1)))) n++; let x = id ? bytes[p] : bytes[p] & (0xff >> n); for (let i = 1; i < n; i++) x = x * 256 + bytes[p + i]; return [x, n]; };
    const blocks = [];
    const walk = (s, e, cluster) => {
      for (let p = s; p < e;) {
        const [id, il] = vint(p, true), [size, sl] = vint(p + il), d = p + il + sl;
        if (id === 0x18538067) walk(d, d + size);
        else if (id === 0x1F43B675) walk(d, d + size, { time: 0 });
        else if (id === 0xE7 && cluster) { cluster.time = 0; for (let i = d; i < d + size; i++) cluster.time = cluster.time * 256 + bytes[i]; }
        else if (id === 0xA3) blocks.push({ ms: cluster.time + new DataView(bytes.buffer, d + 1, 2).getInt16(0), key: (bytes[d + 3] & 0x80) !== 0, data: bytes.slice(d + 4, d + size) });
        p = d + size;
      }
    };
    walk(0, bytes.length);
    let decoded = 0, failure = null;
    const decoder = new VideoDecoder({ output: (f) => { decoded++; f.close(); }, error: (e) => { failure = e.message; } });
    decoder.configure({ codec: 'vp09.00.31.08', codedWidth: 1280, codedHeight: 720 });
    for (const b of blocks) decoder.decode(new EncodedVideoChunk({ type: b.key ? 'key' : 'delta', timestamp: b.ms * 1000, data: b.data }));
    await decoder.flush();
    out.blocks = blocks.length; out.decoded = decoded; out.failure = failure;
    out.keyframes = blocks.flatMap((b, i) => (b.key ? [i] : []));
    out.timesExact = blocks.every((b, i) => b.ms === Math.round((i * 1000) / FPS));
    return out;
  }, { b64, FPS });

  assert.ok(Math.abs(r.duration - DURATION) <= 1 / FPS, `duration ${r.duration} s, the animation's is ${DURATION} s`);
  assert.deepEqual([r.width, r.height], [1280, 720]);
  assert.equal(r.blocks, FRAMES, 'frames written');
  assert.equal(r.decoded, FRAMES, `VideoDecoder decodes every written frame${r.failure ? ` (${r.failure})` : ''}`);
  assert.equal(r.totalVideoFrames, FRAMES, 'the player decoded every frame while playing');
  assert.ok(r.shown > FRAMES / 2 && r.ordered, `frames were shown in order while playing (${r.shown})`);
  assert.ok(r.playedMs > (DURATION - 0.5) * 1000, `it played for about ${DURATION} s (${r.playedMs} ms)`);
  assert.deepEqual(r.keyframes, [0, 60, 120], 'a keyframe every 2 s');
  assert.ok(r.timesExact, 'block k is at round(k · 1000 / fps) ms');
  for (const [k, [prev, same, next]] of Object.entries(r.frames)) {
    assert.ok(same < 2, `frame ${k} is the renderer's picture at ${k}/${FPS} s to within compression (mean error ${same.toFixed(2)})`);
    assert.ok(same < prev - 0.2 && same < next - 0.2, `frame ${k} is nearer to time ${k}/${FPS} than to its neighbours (${prev.toFixed(2)} / ${same.toFixed(2)} / ${next.toFixed(2)})`);
  }
  assert.deepEqual(page.errors, []);
});

test('Cancel stops the encoder at once: no download, a message, the document unchanged', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  await page.evaluate(() => {
    window.encodes = 0;
    const encode = VideoEncoder.prototype.encode;
    VideoEncoder.prototype.encode = function (...a) { window.encodes++; return encode.apply(this, a); };
  });
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  let downloads = 0;
  page.on('download', () => downloads++);
  const dialog = await openExport(page);
  await dialog.locator('label', { hasText: '2×' }).click(); // 2560 x 1440: slow enough to stop midway
  await dialog.getByRole('button', { name: 'Export video' }).click();
  await page.waitForFunction(() => window.encodes >= 5, null, { timeout: 60_000 });
  const valueAtCancel = Number(await dialog.getByRole('progressbar').getAttribute('aria-valuenow'));
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  const atCancel = await page.evaluate(() => window.encodes);
  // The export has ended (its message is up); then frames in which a stray encode would show.
  await page.waitForFunction(() => /Export cancelled/.test(document.querySelector('#toasts')?.innerText ?? ''));
  await frames(page, 30);
  const later = await page.evaluate(() => window.encodes);
  assert.ok(later - atCancel <= 1, `at most the frame being drawn is encoded after Cancel (${atCancel} -> ${later})`);
  assert.ok(valueAtCancel < FRAMES, 'it was stopped midway');
  assert.equal(downloads, 0, 'no file is written');
  assert.equal(await dialog.isVisible(), false);
  assert.match(await page.locator('#toasts').innerText(), /Export cancelled: no file was written/);
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before);
  assert.deepEqual(page.errors, []);
});

test('the keyboard alone: menu, Export (focused), Esc cancels; keys in the dialog do not reach the editor', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  let downloads = 0;
  page.on('download', () => downloads++);
  await page.getByRole('button', { name: 'Export animation' }).focus();
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Export video');
  await page.keyboard.press('Enter');
  const dialog = page.locator('dialog.export-dialog');
  await dialog.waitFor({ state: 'visible' });
  assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Export video', 'the Export button has the focus');
  await page.keyboard.press('Control+z'); // would undo the example's opening, were it to reach the editor
  await page.keyboard.press('Delete');
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => +document.querySelector('.export-dialog [role="progressbar"]')?.getAttribute('aria-valuenow') >= 2, null, { timeout: 60_000 });
  assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Cancel', 'Cancel has the focus while exporting');
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => /Export cancelled/.test(document.querySelector('#toasts')?.innerText ?? '') && !document.querySelector('dialog.export-dialog')?.open);
  await frames(page, 30); // a download started after all would have come by now
  assert.equal(downloads, 0);
  assert.equal(await dialog.isVisible(), false);
  assert.match(await page.locator('#toasts').innerText(), /Export cancelled/);
  assert.equal(await page.evaluate(() => window.app.getDocument().animation.tracks.length), 6, 'the example is still open');
  assert.deepEqual(page.errors, []);
});

test('an encoder that refuses the size: a clear message, no file, the document unchanged', async (t) => {
  const page = await openPage(t);
  await openFish(page);
  await page.evaluate(() => { VideoEncoder.isConfigSupported = async (config) => ({ supported: false, config }); });
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  let downloads = 0;
  page.on('download', () => downloads++);
  const dialog = await openExport(page);
  await dialog.getByRole('button', { name: 'Export video' }).click();
  await page.locator('.toast.error').waitFor();
  assert.match(await page.locator('.toast.error').innerText(), /could not be exported: this browser cannot encode 1280 × 720 video as VP9 or VP8\. The document is unchanged\./);
  assert.equal(downloads, 0);
  assert.equal(await dialog.isVisible(), false);
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before);
});

test('without VideoEncoder: MediaRecorder records in real time, with a warning, and the file plays', async (t) => {
  const page = await openPage(t);
  await page.evaluate(() => { delete window.VideoEncoder; });
  await openFish(page);
  const dialog = await openExport(page);
  assert.match(await dialog.innerText(), /frames may drop/);
  await dialog.locator('label', { hasText: '0.5×' }).click();
  const downloading = page.waitForEvent('download', { timeout: 60_000 });
  await dialog.getByRole('button', { name: 'Export video' }).click();
  const download = await downloading;
  assert.equal(download.suggestedFilename(), 'fish.webm');
  assert.match(await page.locator('.toast.warn').innerText(), /Recorded in real time: frames may have dropped/);
  const b64 = await downloaded(download);
  const r = await page.evaluate(async (b64) => {
    const v = document.createElement('video');
    v.muted = true;
    v.src = URL.createObjectURL(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'video/webm' }));
    await new Promise((ok, no) => { v.onloadeddata = ok; v.onerror = () => no(new Error(v.error?.message)); });
    return { width: v.videoWidth, height: v.videoHeight };
  }, b64);
  assert.deepEqual(r, { width: 640, height: 360 });
  assert.deepEqual(page.errors, []);
});
