// The small pieces of the issue-18 exports: the sprite sheet's grid and atlas (sprites.js), the
// dotLottie archive (dotlottie.js: a zip read back by `unzip -t` and by an independent reader, its
// manifest, and the Lottie JSON it holds), the export frame rates (rate.js) and the Blob store
// that long exports write into (blobstore.js).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { readFileSync, mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { sheetLayout, sheetProblem, sheetAtlas, cellOf, MAX_SHEET_SIDE } from '../../../src/anim/export/sprites.js';
import { exportDotLottie, dotLottieManifest, lottieId } from '../../../src/anim/export/dotlottie.js';
import { exportLottie } from '../../../src/anim/export/lottie.js';
import { rateChoices, withFps } from '../../../src/anim/export/rate.js';
import { createBlobStore } from '../../../src/anim/export/blobstore.js';
import { restore } from '../../../src/doc/restore.js';
import { unzipTest } from '../../media.js';

describe('sprite sheet', () => {
  test('the grid holds every frame, has no empty row, and is the squarest there is (brute force)', () => {
    for (const [n, w, h] of [[1, 10, 10], [2, 10, 10], [7, 10, 10], [180, 1280, 720], [136, 800, 600], [60, 320, 180], [3, 100, 10], [13, 7, 90]]) {
      const g = sheetLayout(n, w, h);
      assert.ok(g.columns * g.rows >= n && (g.rows - 1) * g.columns < n, `${n} frames: ${g.columns} x ${g.rows}`);
      assert.deepEqual([g.width, g.height], [g.columns * w, g.rows * h]);
      const aspect = (c) => { const r = Math.ceil(n / c); return Math.max(c * w, r * h) / Math.min(c * w, r * h); };
      for (let c = 1; c <= n; c++) assert.ok(aspect(g.columns) <= aspect(c) + 1e-12, `${n} frames of ${w} x ${h}: ${c} columns are not squarer`);
    }
  });
  test('a sheet over 16,384 pixels a side is refused with its size and what to do', () => {
    assert.equal(sheetProblem(sheetLayout(180, 1280, 720)), null, '12,800 x 12,960 fits');
    const big = sheetLayout(180, 2560, 1440);
    assert.ok(big.width > MAX_SHEET_SIDE);
    assert.match(sheetProblem(big), /25,600 × 25,920 pixels, larger than 16,384 a side: choose a smaller size or a lower frame rate/);
  });
  test('the atlas is TexturePacker\'s hash: every frame\'s rectangle, untrimmed, in the sheet, none overlapping', () => {
    const n = 11, w = 30, h = 20, layout = sheetLayout(n, w, h);
    const a = sheetAtlas({ count: n, w, h, layout, image: 'fish.png', name: 'fish', scale: 0.5 });
    const names = Object.keys(a.frames);
    assert.deepEqual(names, Array.from({ length: n }, (_, i) => `frame-${String(i).padStart(4, '0')}.png`));
    assert.deepEqual(a.animations, { fish: names });
    assert.deepEqual(a.meta, { app: 'Spline Studio', version: '1', image: 'fish.png', format: 'RGBA8888', size: { w: layout.width, h: layout.height }, scale: '0.5' });
    const seen = new Set();
    names.forEach((k, i) => {
      const f = a.frames[k];
      assert.deepEqual(f.frame, { ...cellOf(layout, i, w, h), w, h });
      assert.deepEqual([f.rotated, f.trimmed, f.spriteSourceSize, f.sourceSize], [false, false, { x: 0, y: 0, w, h }, { w, h }]);
      assert.ok(f.frame.x + w <= layout.width && f.frame.y + h <= layout.height);
      const key = `${f.frame.x},${f.frame.y}`;
      assert.ok(!seen.has(key)); seen.add(key);
      assert.equal(f.frame.x % w, 0); assert.equal(f.frame.y % h, 0);
    });
  });
});

// An independent zip reader (end record, central directory, local headers; stored and deflated).
function readZip(buf) {
  const end = buf.lastIndexOf(Buffer.from([0x50, 0x4b, 0x05, 0x06]));
  const count = buf.readUInt16LE(end + 10);
  let p = buf.readUInt32LE(end + 16);
  const out = {};
  for (let i = 0; i < count; i++) {
    const method = buf.readUInt16LE(p + 10), crc = buf.readUInt32LE(p + 16), csize = buf.readUInt32LE(p + 20), size = buf.readUInt32LE(p + 24);
    const nameLen = buf.readUInt16LE(p + 28), local = buf.readUInt32LE(p + 42);
    const name = buf.toString('utf8', p + 46, p + 46 + nameLen);
    const dataAt = local + 30 + buf.readUInt16LE(local + 26) + buf.readUInt16LE(local + 28);
    const raw = buf.subarray(dataAt, dataAt + csize);
    const data = method === 8 ? zlib.inflateRawSync(raw) : raw;
    assert.equal(data.length, size);
    assert.equal(zlib.crc32(data), crc, `${name}: CRC`);
    out[name] = { method, data };
    p += 46 + nameLen;
  }
  return out;
}

describe('dotLottie', () => {
  const fish = restore(readFileSync(new URL('../../../examples/fish.json', import.meta.url), 'utf8'));
  const deflateRaw = async (b) => new Uint8Array(zlib.deflateRawSync(b));
  test('a zip of manifest.json and animations/<id>.json, deflated, that unzip -t accepts', async () => {
    const { chunks, id } = await exportDotLottie(fish, { name: 'fish', deflateRaw });
    const buf = Buffer.concat(chunks);
    const entries = readZip(buf);
    assert.deepEqual(Object.keys(entries), ['manifest.json', 'animations/fish.json']);
    assert.equal(id, 'fish');
    assert.equal(entries['animations/fish.json'].method, 8, 'the animation is deflated (the spec asks for Deflate)');
    const dir = mkdtempSync(join(tmpdir(), 'lottie-'));
    try {
      const file = join(dir, 'fish.lottie');
      writeFileSync(file, buf);
      const r = unzipTest(file);
      assert.ok(r.ok, r.text);
    } finally { rmSync(dir, { recursive: true, force: true }); }
  });
  test('the manifest lists the animation (dotLottie 1: version, generator, animations[{ id, ... }]) and the JSON is the Lottie export', async () => {
    const { chunks } = await exportDotLottie(fish, { name: 'fish', deflateRaw });
    const entries = readZip(Buffer.concat(chunks));
    const manifest = JSON.parse(entries['manifest.json'].data.toString('utf8'));
    assert.deepEqual(manifest, dotLottieManifest({ id: 'fish', loop: true }));
    assert.equal(manifest.version, '1.0');
    assert.equal(manifest.generator, 'Spline Studio');
    assert.deepEqual(manifest.animations.map((a) => [a.id, a.loop, a.speed]), [['fish', true, 1]]);
    assert.equal(manifest.activeAnimationId, 'fish');
    assert.equal(entries['animations/fish.json'].data.toString('utf8'), JSON.stringify(exportLottie(fish).json));
  });
  test('without a deflate the entries are stored; ids keep only letters, digits, - and _', async () => {
    const { chunks } = await exportDotLottie(fish, { name: 'Koi pond: été', deflateRaw: async () => null });
    const entries = readZip(Buffer.concat(chunks));
    assert.deepEqual(Object.keys(entries), ['manifest.json', 'animations/Koi_pond_ete.json']);
    assert.ok(Object.values(entries).every((e) => e.method === 0));
    assert.equal(lottieId('../..'), 'animation');
    assert.equal(lottieId(''), 'animation');
  });
});

describe('export frame rates', () => {
  test('the document\'s rate first, then the usual ones below it; a GIF at most 50', () => {
    assert.deepEqual(rateChoices(30), [30, 25, 24, 20, 15, 12, 10]);
    assert.deepEqual(rateChoices(60, { max: 50 }), [50, 30, 25, 24, 20, 15, 12, 10]);
    assert.deepEqual(rateChoices(8), [8]);
    assert.deepEqual(rateChoices(240, { max: 50 })[0], 50);
  });
  test('withFps changes the rate only: the same scene, tracks and duration', () => {
    const d = restore(readFileSync(new URL('../../../examples/ball.json', import.meta.url), 'utf8'));
    const at15 = withFps(d, 15);
    assert.equal(at15.animation.fps, 15);
    assert.equal(at15.animation.duration, d.animation.duration);
    assert.equal(at15.scene, d.scene);
    assert.equal(at15.animation.tracks, d.animation.tracks);
    assert.equal(withFps(d, d.animation.fps), d);
  });
});

describe('Blob store', () => {
  test('parts come back in order, packed into Blobs of about the batch size', async () => {
    const store = createBlobStore({ batch: 100 });
    const parts = Array.from({ length: 25 }, (_, i) => Uint8Array.from({ length: 10 + i }, () => i));
    for (const p of parts) store.push(p);
    const out = store.parts();
    assert.ok(out.length < parts.length && out.length >= 5, `${out.length} blobs`);
    assert.equal(store.size, parts.reduce((s, p) => s + p.length, 0));
    const joined = new Uint8Array(await new Blob(out).arrayBuffer());
    assert.deepEqual([...joined], parts.flatMap((p) => [...p]));
  });
});
