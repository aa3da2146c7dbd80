// The animated PNG writer (src/anim/export/apng.js): PNG frames made here (node's zlib, filter 0)
// re-chunked into an APNG, read back chunk by chunk: every CRC (node's zlib.crc32), IHDR first,
// acTL's frame count and plays, fcTL and fdAT sequence numbers 0, 1, 2, ... with no gap, delays
// 1 / fps exactly, the first frame as IDAT; then ffprobe's apng demuxer counts the frames and
// ffmpeg decodes each to the pictures we drew (lossless: exact).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createApngWriter, readPng, chunk } from '../../../src/anim/export/apng.js';
import { probe, decodeErrors, ffmpegFrame } from '../../media.js';

// A PNG of RGBA pixels, written independently: signature, IHDR, one IDAT, IEND.
function png(rgba, w, h) {
  const c = (type, data) => {
    const body = Buffer.concat([Buffer.from(type, 'latin1'), data]);
    const out = Buffer.alloc(body.length + 8);
    out.writeUInt32BE(data.length, 0);
    body.copy(out, 4);
    out.writeUInt32BE(zlib.crc32(body), body.length + 4);
    return out;
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4);
  ihdr.set([8, 6, 0, 0, 0], 8);
  const raw = Buffer.alloc(h * (1 + 4 * w));
  for (let y = 0; y < h; y++) Buffer.from(rgba.buffer, rgba.byteOffset + 4 * w * y, 4 * w).copy(raw, y * (1 + 4 * w) + 1);
  return new Uint8Array(Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), c('IHDR', ihdr), c('sRGB', Buffer.from([0])), c('IDAT', zlib.deflateSync(raw)), c('IEND', Buffer.alloc(0))]));
}
/** Frame i: a red square moving on blue, half transparent in the corner. */
function picture(i, w, h) {
  const px = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const o = 4 * (y * w + x), inSquare = x >= i * 2 && x < i * 2 + 5 && y >= 3 && y < 8;
    px.set(inSquare ? [220, 38, 38, 255] : x < 3 && y < 3 ? [0, 200, 0, 128] : [14, 116, 144, 255], o);
  }
  return px;
}
const crop = (px, w, { x, y, w: cw, h: ch }) => { const out = new Uint8Array(cw * ch * 4); for (let r = 0; r < ch; r++) out.set(px.subarray(4 * ((y + r) * w + x), 4 * ((y + r) * w + x + cw)), 4 * r * cw); return out; };

function chunksOf(bytes) {
  const b = Buffer.from(bytes.buffer, bytes.byteOffset, bytes.length);
  assert.deepEqual([...b.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10]);
  const out = [];
  for (let p = 8; p < b.length;) {
    const len = b.readUInt32BE(p), type = b.toString('latin1', p + 4, p + 8);
    assert.equal(b.readUInt32BE(p + 8 + len), zlib.crc32(b.subarray(p + 4, p + 8 + len)), `the CRC of ${type} at ${p}`);
    out.push({ type, data: b.subarray(p + 8, p + 8 + len) });
    p += 12 + len;
  }
  return out;
}

function writeApng({ n = 6, w = 24, h = 12, fps = 10, loop = true, regions = false } = {}) {
  const apng = createApngWriter({ width: w, height: h, frames: n, fps, loop });
  const parts = [];
  const pics = Array.from({ length: n }, (_, i) => picture(i, w, h));
  pics.forEach((px, i) => {
    // With regions: frame i > 0 is only the columns the square crossed.
    const box = regions && i > 0 ? { x: (i - 1) * 2, y: 3, w: 7, h: 5 } : { x: 0, y: 0, w, h };
    parts.push(...apng.add(png(crop(px, w, box), box.w, box.h), box));
  });
  parts.push(...apng.finish());
  return { bytes: Uint8Array.from(Buffer.concat(parts)), pics, w, h, n, fps };
}

describe('APNG writer', () => {
  test('IHDR, the first frame\'s sRGB, acTL, then fcTL + IDAT, fcTL + fdAT ..., IEND; every CRC right', () => {
    const { bytes } = writeApng();
    const types = chunksOf(bytes).map((c) => c.type);
    assert.deepEqual(types, ['IHDR', 'sRGB', 'acTL', 'fcTL', 'IDAT', ...Array(5).fill(['fcTL', 'fdAT']).flat(), 'IEND']);
  });
  test('acTL: the frame count and plays (0 = for ever, 1 = once); sequence numbers without a gap; delays 1 / fps', () => {
    for (const [loop, plays] of [[true, 0], [false, 1]]) {
      const { bytes, n, fps } = writeApng({ loop, fps: 24 });
      const cs = chunksOf(bytes);
      const ac = cs.find((c) => c.type === 'acTL').data;
      assert.deepEqual([ac.readUInt32BE(0), ac.readUInt32BE(4)], [n, plays]);
      const seqs = cs.filter((c) => c.type === 'fcTL' || c.type === 'fdAT').map((c) => c.data.readUInt32BE(0));
      assert.deepEqual(seqs, seqs.map((_, i) => i));
      for (const f of cs.filter((c) => c.type === 'fcTL')) {
        assert.deepEqual([f.data.readUInt16BE(20), f.data.readUInt16BE(22)], [1, fps], 'delay_num / delay_den = 1 / fps');
        assert.deepEqual([f.data[24], f.data[25]], [0, 0], 'dispose NONE, blend SOURCE');
      }
    }
  });
  test('regions: fcTL says where each frame goes, and the picture is that region', () => {
    const { bytes } = writeApng({ regions: true });
    const fc = chunksOf(bytes).filter((c) => c.type === 'fcTL').map((c) => [4, 8, 12, 16].map((o) => c.data.readUInt32BE(o)));
    assert.deepEqual(fc[0], [24, 12, 0, 0]);
    assert.deepEqual(fc[3], [7, 5, 4, 3]);
  });
  test('ffprobe reads it as apng with every frame; ffmpeg decodes each frame to the picture, exactly', () => {
    const dir = mkdtempSync(join(tmpdir(), 'apng-'));
    try {
      for (const regions of [false, true]) {
        const { bytes, pics, w, h, n } = writeApng({ regions, n: 8 });
        const file = join(dir, `r${regions}.png`);
        writeFileSync(file, bytes);
        assert.equal(decodeErrors(file), '');
        const p = probe(file);
        assert.equal(p.format.format_name, 'apng');
        assert.equal(p.streams[0].codec_name, 'apng');
        assert.equal(Number(p.streams[0].nb_read_frames), n);
        for (const k of [0, 3, n - 1]) assert.deepEqual([...ffmpegFrame(file, k, w, h)], [...pics[k]], `frame ${k}${regions ? ' (regions)' : ''}`);
      }
    } finally { rmSync(dir, { recursive: true, force: true }); }
  });
  test('refusals: not a PNG, a bad CRC, a frame outside the picture, too few frames', () => {
    assert.throws(() => readPng(Uint8Array.of(1, 2, 3)), /not a PNG/);
    const good = png(picture(0, 4, 4), 4, 4), bad = good.slice();
    bad[40] ^= 1;
    assert.throws(() => readPng(bad), /bad CRC/);
    const a = createApngWriter({ width: 4, height: 4, frames: 2, fps: 30 });
    a.add(good);
    assert.throws(() => a.add(good, { x: 1, y: 0 }), /outside/);
    assert.throws(() => a.finish(), /1 of its 2 frames/);
    assert.equal(chunk('IEND').length, 12);
  });
});
