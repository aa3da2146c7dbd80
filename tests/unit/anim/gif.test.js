// The GIF export's pure parts (src/anim/export/lzw.js, quantize.js, gif.js): LZW against an
// independent decoder written here (GIF89a Appendix F, variable code width, Clear and the full
// dictionary), the palette and the mapping against their definitions, and whole animations read
// back by a GIF decoder written here (blocks, disposal, transparency) and by ffmpeg: the frame
// count, the delays (centiseconds that add up to the duration), the loop, the pictures.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { lzwEncode, subBlocks } from '../../../src/anim/export/lzw.js';
import { createHistogram, addPixels, medianCut, nearest, createMapper, bayer } from '../../../src/anim/export/quantize.js';
import { createGifEncoder, gifDelays, tableBits } from '../../../src/anim/export/gif.js';
import { createGifWork } from '../../../src/anim/export/gif-work.js';
import { rng } from '../helpers.js';
import { probe, decodeErrors, ffmpegFrame } from '../../media.js';

// --- an independent LZW decoder ------------------------------------------------------------------
function lzwDecode(bytes, minCodeSize) {
  const clear = 1 << minCodeSize, end = clear + 1, out = [];
  let dict, next, size, prev;
  const reset = () => { dict = Array.from({ length: clear }, (_, i) => [i]); next = end + 1; size = minCodeSize + 1; prev = null; };
  reset();
  let acc = 0, bits = 0, p = 0;
  for (;;) {
    while (bits < size) {
      assert.ok(p < bytes.length, 'the code stream ends with End of Information');
      acc |= bytes[p++] << bits; bits += 8;
    }
    const code = acc & ((1 << size) - 1);
    acc >>>= size; bits -= size;
    if (code === clear) { reset(); continue; }
    if (code === end) break;
    let entry;
    if (code < next && dict[code]) entry = dict[code];
    else if (code === next && prev) entry = [...prev, prev[0]];
    else assert.fail(`code ${code} is neither in the dictionary nor the next one (${next})`);
    out.push(...entry);
    if (prev && next < 4096) {
      dict[next++] = [...prev, entry[0]];
      if (next === 1 << size && size < 12) size++;
    }
    prev = entry;
  }
  return out;
}
const unblock = (b, p) => { const out = []; for (let n = b[p++]; n; n = b[p++]) { out.push(...b.subarray(p, p + n)); p += n; } return { data: Uint8Array.from(out), end: p }; };

describe('LZW', () => {
  test('round trip through an independent decoder: empty, one index, runs, noise, every code size', () => {
    const random = rng(18);
    for (const mcs of [2, 3, 4, 5, 8]) {
      const cases = [[], [1], Array(5000).fill(mcs === 2 ? 3 : 7), Array.from({ length: 40000 }, () => Math.floor(random() * (1 << mcs))),
        Array.from({ length: 30000 }, (_, i) => Math.floor(i / 13) % (1 << mcs))];
      for (const c of cases) {
        const input = Uint8Array.from(c);
        assert.deepEqual(lzwDecode(lzwEncode(input, mcs), mcs), [...input], `code size ${mcs}, ${c.length} indices`);
      }
    }
  });
  test('the dictionary fills and restarts many times (Clear codes) and the decoder follows', () => {
    const random = rng(7), input = Uint8Array.from({ length: 300000 }, () => Math.floor(random() * 256));
    const bytes = lzwEncode(input, 8);
    const decoded = lzwDecode(bytes, 8);
    assert.equal(decoded.length, input.length);
    assert.ok(decoded.every((v, i) => v === input[i]));
  });
  test('an index the code size cannot hold is refused', () => {
    assert.throws(() => lzwEncode(Uint8Array.of(0, 4), 2), /does not fit/);
  });
  test('sub-blocks: at most 255 bytes each, then the 0 terminator', () => {
    for (const n of [0, 1, 255, 256, 1000]) {
      const data = Uint8Array.from({ length: n }, (_, i) => i & 255);
      const b = subBlocks(data);
      const { data: back, end } = unblock(b, 0);
      assert.deepEqual([...back], [...data]);
      assert.equal(end, b.length);
      for (let p = 0; b[p]; p += b[p] + 1) assert.ok(b[p] <= 255);
    }
  });
});

describe('palette and mapping', () => {
  const picture = (colours, counts) => {
    const px = [];
    colours.forEach((c, k) => { for (let i = 0; i < counts[k]; i++) px.push(...c, 255); });
    return Uint8Array.from(px);
  };
  test('median cut keeps few flat colours exactly, and never gives more than asked', () => {
    const colours = [[14, 116, 144], [250, 250, 250], [77, 124, 15], [234, 88, 12], [0, 0, 0]];
    const h = addPixels(createHistogram(), picture(colours, [5000, 300, 700, 90, 20]));
    const pal = medianCut(h, 255);
    const got = Array.from({ length: pal.length / 3 }, (_, k) => [...pal.subarray(3 * k, 3 * k + 3)].join());
    assert.deepEqual(got.sort(), colours.map((c) => c.join()).sort());
    const random = rng(3), noise = Uint8Array.from({ length: 4 * 20000 }, (_, i) => (i % 4 === 3 ? 255 : Math.floor(random() * 256)));
    assert.ok(medianCut(addPixels(createHistogram(), noise), 16).length / 3 <= 16);
  });
  test('a flat fill keeps its exact colour among its anti-aliased neighbours in the same bin', () => {
    const h = addPixels(createHistogram(), picture([[100, 150, 200], [101, 151, 202], [103, 148, 199]], [8000, 60, 50]));
    const pal = medianCut(h, 1);
    assert.deepEqual([...pal], [100, 150, 200]);
  });
  test('nearest is the least squared RGB distance (brute force)', () => {
    const random = rng(9), pal = Uint8Array.from({ length: 3 * 37 }, () => Math.floor(random() * 256));
    for (let k = 0; k < 500; k++) {
      const c = [0, 0, 0].map(() => Math.floor(random() * 256));
      const d = (i) => (pal[3 * i] - c[0]) ** 2 + (pal[3 * i + 1] - c[1]) ** 2 + (pal[3 * i + 2] - c[2]) ** 2;
      const best = Math.min(...Array.from({ length: 37 }, (_, i) => d(i)));
      assert.equal(d(nearest(pal, ...c)), best);
    }
  });
  test('mapping: no dithering is the nearest entry; alpha < 128 is the transparent index', () => {
    const pal = Uint8Array.of(0, 0, 0, 255, 255, 255, 255, 0, 0);
    const m = createMapper(pal);
    const rgba = Uint8Array.of(10, 10, 10, 255, 250, 240, 255, 255, 200, 30, 20, 255, 200, 30, 20, 127, 90, 90, 90, 128);
    assert.deepEqual([...m.map(rgba, 5, 1, { transparent: 3 })], [0, 1, 2, 3, 0]);
  });
  test('the Bayer matrices hold every threshold once: B_2n from B_n', () => {
    for (const n of [2, 4, 8]) assert.deepEqual(bayer(n).flat().sort((a, b) => a - b), Array.from({ length: n * n }, (_, i) => i));
    assert.deepEqual(bayer(2), [[0, 2], [3, 1]]);
  });
  test('dithering a flat grey between black and white keeps its mean (ordered and Floyd-Steinberg)', () => {
    const pal = Uint8Array.of(0, 0, 0, 255, 255, 255), m = createMapper(pal), w = 64, h = 64;
    for (const [grey, dither] of [[64, 'ordered'], [128, 'ordered'], [64, 'floyd-steinberg'], [191, 'floyd-steinberg']]) {
      const rgba = new Uint8Array(w * h * 4).map((_, i) => (i % 4 === 3 ? 255 : grey));
      const out = m.map(rgba, w, h, { dither });
      const mean = (out.reduce((s, v) => s + v, 0) / out.length) * 255;
      assert.ok(Math.abs(mean - grey) < 8, `${dither} of ${grey}: mean ${mean.toFixed(1)}`);
      assert.deepEqual([...m.map(rgba, w, h)].every((v) => v === (grey > 127 ? 1 : 0)), true, 'without dithering: one entry');
    }
  });
});

describe('delays', () => {
  test('centiseconds that add up to the duration exactly, none under 2 cs up to 50 fps', () => {
    assert.deepEqual(gifDelays(6, 30), [3, 4, 3, 3, 4, 3]);
    assert.deepEqual(gifDelays(4, 15), [7, 6, 7, 7]);
    for (const fps of [1, 7, 10, 12, 15, 20, 24, 25, 29, 30, 33, 48, 50]) {
      for (const n of [1, 2, 13, 180]) {
        const d = gifDelays(n, fps);
        assert.equal(d.reduce((s, x) => s + x, 0), Math.round((n * 100) / fps), `${n} frames at ${fps} fps`);
        assert.ok(d.every((x) => x >= 2), `${fps} fps: no delay under 2 cs`);
        // each frame starts within half a centisecond of i / fps
        let t = 0;
        d.forEach((x, i) => { assert.ok(Math.abs(t - (i * 100) / fps) <= 0.5 + 1e-9); t += x; });
      }
    }
  });
});

// --- an independent GIF decoder (global table only, as ours writes) --------------------------------
function decodeGif(b) {
  assert.equal(new TextDecoder().decode(b.subarray(0, 6)), 'GIF89a');
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const W = v.getUint16(6, true), H = v.getUint16(8, true), packed = b[10];
  assert.ok(packed & 0x80, 'a global colour table');
  const tableSize = 2 << (packed & 7);
  const table = b.subarray(13, 13 + 3 * tableSize);
  let p = 13 + 3 * tableSize, loop = null, gce = null;
  const canvas = new Uint8Array(W * H * 4); // starts transparent
  const frames = [];
  for (;;) {
    const tag = b[p++];
    if (tag === 0x3b) break;
    if (tag === 0x21) {
      const label = b[p++];
      if (label === 0xf9) {
        assert.equal(b[p], 4);
        gce = { disposal: (b[p + 1] >> 2) & 7, transparent: b[p + 1] & 1, delay: v.getUint16(p + 2, true), index: b[p + 4] };
        assert.equal(b[p + 5], 0);
        p += 6;
      } else if (label === 0xff) {
        const id = new TextDecoder().decode(b.subarray(p + 1, p + 12));
        const { data, end } = unblock(b, p + 12);
        if (id === 'NETSCAPE2.0') { assert.equal(data[0], 1); loop = data[1] | (data[2] << 8); }
        p = end;
      } else p = unblock(b, p).end;
      continue;
    }
    assert.equal(tag, 0x2c, `an image descriptor at byte ${p - 1}`);
    const x = v.getUint16(p, true), y = v.getUint16(p + 2, true), w = v.getUint16(p + 4, true), h = v.getUint16(p + 6, true);
    assert.equal(b[p + 8] & 0x80, 0, 'no local table');
    const mcs = b[p + 9];
    const { data, end } = unblock(b, p + 10);
    p = end;
    const idx = lzwDecode(data, mcs);
    assert.equal(idx.length, w * h, 'the image has w x h pixels');
    assert.ok(x + w <= W && y + h <= H, 'the frame lies inside the screen');
    const before = canvas.slice();
    for (let r = 0; r < h; r++) {
      for (let c = 0; c < w; c++) {
        const k = idx[r * w + c];
        if (gce?.transparent && k === gce.index) continue;
        const o = ((y + r) * W + x + c) * 4;
        canvas.set([table[3 * k], table[3 * k + 1], table[3 * k + 2], 255], o);
      }
    }
    frames.push({ rgba: canvas.slice(), delay: gce.delay, disposal: gce.disposal, rect: { x, y, w, h } });
    if (gce.disposal === 2) for (let r = 0; r < h; r++) canvas.fill(0, ((y + r) * W + x) * 4, ((y + r) * W + x + w) * 4);
    if (gce.disposal === 3) canvas.set(before);
    gce = null;
  }
  return { W, H, loop, frames, table };
}

// A moving 4 x 4 square of colour 1 on colour 0 (opaque), or on nothing (transparent).
function squares(n, W, H, { transparent = false } = {}) {
  return Array.from({ length: n }, (_, i) => {
    const out = new Uint8Array(W * H).fill(transparent ? 3 : 0);
    const x0 = (i * 3) % (W - 4);
    for (let r = 2; r < 6; r++) for (let c = x0; c < x0 + 4; c++) out[r * W + c] = 1 + (i % 2);
    return out;
  });
}
const PAL = Uint8Array.of(14, 116, 144, 250, 204, 21, 220, 38, 38);
const expectRgba = (indices, T) => { const out = new Uint8Array(indices.length * 4); indices.forEach((k, i) => { if (k !== T) out.set([PAL[3 * k], PAL[3 * k + 1], PAL[3 * k + 2], 255], 4 * i); }); return out; };

function writeGif(frames, options) {
  const enc = createGifEncoder(options);
  const parts = frames.flatMap((f) => enc.add(f));
  parts.push(...enc.finish());
  return { bytes: Uint8Array.from(Buffer.concat(parts)), T: enc.transparentIndex };
}

describe('GIF files', () => {
  const W = 40, H = 8;
  test('opaque: frames left in place, each the box of what changed, an unchanged frame one pixel', () => {
    const frames = squares(8, W, H);
    frames[5] = frames[4].slice(); // frame 5 = frame 4
    const { bytes, T } = writeGif(frames, { width: W, height: H, palette: PAL, fps: 30 });
    assert.equal(T, 3);
    const gif = decodeGif(bytes);
    assert.equal(gif.loop, 0, 'NETSCAPE2.0: loop for ever');
    assert.equal(tableBits(4), 2);
    assert.equal(gif.table.length, 12, 'the table is padded to a power of 2');
    assert.equal(gif.frames.length, 8);
    gif.frames.forEach((f, i) => assert.deepEqual([...f.rgba], [...expectRgba(frames[i])], `frame ${i}`));
    assert.deepEqual(gif.frames[0].rect, { x: 0, y: 0, w: W, h: H });
    assert.deepEqual(gif.frames[1].rect, { x: 0, y: 2, w: 7, h: 4 }, 'frame 1: the square moved 3 pixels');
    assert.deepEqual(gif.frames[5].rect, { x: 0, y: 0, w: 1, h: 1 }, 'an unchanged frame is one transparent pixel');
    assert.ok(gif.frames.every((f) => f.disposal === 1));
    assert.deepEqual(gif.frames.map((f) => f.delay), gifDelays(8, 30));
  });
  test('transparent: every frame cleared (disposal 2) and drawn in the box of its opaque pixels', () => {
    const frames = squares(6, W, H, { transparent: true });
    const { bytes, T } = writeGif(frames, { width: W, height: H, palette: PAL, fps: 25, transparent: true, loop: false });
    const gif = decodeGif(bytes);
    assert.equal(gif.loop, null, 'plays once: no NETSCAPE2.0 block');
    gif.frames.forEach((f, i) => {
      assert.deepEqual([...f.rgba], [...expectRgba(frames[i], T)], `frame ${i}`);
      assert.equal(f.disposal, 2);
      assert.deepEqual([f.rect.y, f.rect.w, f.rect.h], [2, 4, 4]);
    });
  });
  test('ffmpeg decodes every frame to the same pictures, with the frame count and the duration', () => {
    const dir = mkdtempSync(join(tmpdir(), 'gif-'));
    try {
      for (const transparent of [false, true]) {
        const frames = squares(12, W, H, { transparent });
        const { bytes, T } = writeGif(frames, { width: W, height: H, palette: PAL, fps: 12, transparent });
        const file = join(dir, `t${transparent}.gif`);
        writeFileSync(file, bytes);
        assert.equal(decodeErrors(file), '');
        const s = probe(file).streams[0];
        assert.equal(Number(s.nb_read_frames), 12);
        assert.equal(Number(s.duration), 1, '12 frames at 12 fps: 1 s (100 cs)');
        for (const k of [0, 1, 7, 11]) {
          const got = ffmpegFrame(file, k, W, H), want = expectRgba(frames[k], transparent ? T : -1);
          for (let i = 0; i < W * H; i++) {
            if (transparent && want[4 * i + 3] === 0) assert.equal(got[4 * i + 3], 0, `frame ${k} pixel ${i} is clear`);
            else assert.deepEqual([...got.subarray(4 * i, 4 * i + 4)], [...want.subarray(4 * i, 4 * i + 4)], `frame ${k} pixel ${i}`);
          }
        }
      }
    } finally { rmSync(dir, { recursive: true, force: true }); }
  });
  test('refusals: more than 255 colours, more than 50 fps, a frame of the wrong size', () => {
    assert.throws(() => createGifEncoder({ width: 2, height: 2, palette: new Uint8Array(256 * 3), fps: 30 }), /255/);
    assert.throws(() => createGifEncoder({ width: 2, height: 2, palette: PAL, fps: 60 }), /50 frames/);
    assert.throws(() => createGifEncoder({ width: 2, height: 2, palette: PAL, fps: 30 }).add(new Uint8Array(3)), /4 pixels/);
  });
});

// The export's GIF work (gif-work.js) on RGBA frames: a first pass of colours at half size, then
// every frame. Few colours, each in its own 5-bit bin, so the palette holds them exactly and the
// decoded frames must equal the input to the byte.
describe('GIF work: RGBA frames to a file', () => {
  const W = 24, H = 10, COLOURS = [[14, 116, 144], [250, 204, 21], [220, 38, 38], [30, 30, 30]];
  const rgbaFrames = (n, w, h, { clear = false } = {}) => Array.from({ length: n }, (_, i) => {
    const out = new Uint8Array(w * h * 4);
    for (let p = 0; p < w * h; p++) {
      const x = p % w, y = (p / w) | 0;
      const inSquare = x >= (i * 2) % (w - 4) && x < ((i * 2) % (w - 4)) + 4 && y >= 2 && y < 6;
      if (inSquare) out.set([...COLOURS[1 + (i % 3)], 255], 4 * p);
      else if (!clear) out.set([...COLOURS[0], 255], 4 * p);
    }
    return out;
  });
  const run = (frames, small, options) => {
    const work = createGifWork({ width: W, height: H, fps: 20, ...options });
    for (const f of small) work.colours(f);
    const pal = work.palette();
    const parts = frames.flatMap((f) => work.frame(f));
    parts.push(...work.finish());
    return { pal, gif: decodeGif(Uint8Array.from(Buffer.concat(parts))) };
  };
  test('opaque: the palette of the colours seen, every frame decoded exactly, delays of 1/20 s', () => {
    const frames = rgbaFrames(9, W, H);
    const { pal, gif } = run(frames, rgbaFrames(9, W / 2, H / 2), {});
    assert.deepEqual(pal, { colours: 4, transparent: false });
    assert.equal(gif.frames.length, 9);
    gif.frames.forEach((f, i) => assert.deepEqual([...f.rgba], [...frames[i]], `frame ${i}`));
    assert.deepEqual(gif.frames.map((f) => f.delay), gifDelays(9, 20));
    assert.equal(gif.loop, 0);
  });
  test('transparent pixels make a transparent GIF; a scene said to be transparent is one even when opaque', () => {
    const frames = rgbaFrames(5, W, H, { clear: true });
    const { pal, gif } = run(frames, rgbaFrames(5, W / 2, H / 2, { clear: true }), { loop: false });
    assert.equal(pal.transparent, true);
    assert.equal(gif.loop, null);
    gif.frames.forEach((f, i) => assert.deepEqual([...f.rgba], [...frames[i]], `frame ${i}: clear stays clear`));
    const opaque = run(rgbaFrames(3, W, H), rgbaFrames(3, W / 2, H / 2), { transparent: true });
    assert.equal(opaque.pal.transparent, true);
    assert.ok(opaque.gif.frames.every((f) => f.disposal === 2));
  });
});

