// The MP4 writer of the video export (src/anim/export/mp4.js), read back by an ISO BMFF reader
// written here: boxes nest exactly, ftyp then moov before mdat (faststart), one frame lasts
// timescale / fps ticks exactly (stts), the sync samples (stss), the colour box, avcC as given, and
// every sample's bytes where stsc/stsz/stco say they are. Then real H.264: ffmpeg (libx264) encodes
// a test pattern (b-adapt=0: B-frames wherever allowed), the reader takes its samples, our writer muxes them (in presentation order, and
// with B-frames in decode order: ctts and an edit list), and ffprobe and ffmpeg read the result:
// codec h264, every frame decodes, the frame count and duration, and the same pictures.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { createMp4Muxer, colrBox } from '../../../src/anim/export/mp4.js';
import { avcLevel, avcCodec } from '../../../src/anim/export/video.js';
import { requireTool, probe, decodeErrors } from '../../media.js';

// --- an independent ISO BMFF reader ---------------------------------------------------------------
const CONTAINERS = new Set(['moov', 'trak', 'mdia', 'minf', 'dinf', 'stbl', 'edts']);
function readBoxes(b, start = 0, end = b.length) {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  const out = [];
  for (let p = start; p < end;) {
    let size = v.getUint32(p), head = 8;
    const type = String.fromCharCode(...b.subarray(p + 4, p + 8));
    if (size === 1) { size = Number(v.getBigUint64(p + 8)); head = 16; }
    if (size === 0) size = end - p;
    assert.ok(size >= head && p + size <= end, `box ${type} at ${p} (size ${size}) ends inside its parent`);
    const box = { type, at: p, size, data: p + head, end: p + size };
    if (CONTAINERS.has(type)) box.children = readBoxes(b, box.data, box.end);
    out.push(box);
    p += size;
  }
  assert.equal(out.length ? out[out.length - 1].end : start, end, 'boxes fill their parent exactly');
  return out;
}
const find = (boxes, path) => {
  let cur = { children: boxes };
  for (const t of path.split('/')) { cur = cur.children?.find((c) => c.type === t); if (!cur) return null; }
  return cur;
};
function reader(b) {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  return { u8: (p) => b[p], u16: (p) => v.getUint16(p), u32: (p) => v.getUint32(p), i32: (p) => v.getInt32(p), u64: (p) => Number(v.getBigUint64(p)) };
}
/** The track's tables from a file's bytes. */
function tables(b) {
  const top = readBoxes(b), r = reader(b);
  const stbl = find(top, 'moov/trak/mdia/minf/stbl');
  const full = (name) => { const x = stbl.children.find((c) => c.type === name); return x ? { ...x, version: r.u8(x.data), body: x.data + 4 } : null; };
  const list = (box, width) => { if (!box) return null; const n = r.u32(box.body); return Array.from({ length: n }, (_, i) => Array.from({ length: width }, (_, k) => r.u32(box.body + 4 + 4 * (width * i + k)))); };
  const mdhd = find(top, 'moov/trak/mdia/mdhd'), mv = r.u8(mdhd.data);
  const timescale = r.u32(mdhd.data + (mv ? 20 : 12)), duration = mv ? r.u64(mdhd.data + 24) : r.u32(mdhd.data + 16);
  const stsz = full('stsz'), n = r.u32(stsz.body + 4);
  const sizes = r.u32(stsz.body) ? Array(n).fill(r.u32(stsz.body)) : Array.from({ length: n }, (_, i) => r.u32(stsz.body + 8 + 4 * i));
  const co = full('stco') ?? full('co64'), wide = co.type === 'co64';
  const offsets = Array.from({ length: r.u32(co.body) }, (_, i) => (wide ? r.u64(co.body + 4 + 8 * i) : r.u32(co.body + 4 + 4 * i)));
  const stsc = list(full('stsc'), 3);
  // Sample -> byte offset, from the chunks.
  const at = [];
  for (let c = 0, s = 0; c < offsets.length; c++) {
    const run = [...stsc].reverse().find(([first]) => first <= c + 1);
    let p = offsets[c];
    for (let k = 0; k < run[1] && s < n; k++, s++) { at.push(p); p += sizes[s]; }
  }
  const stts = list(full('stts'), 2), ctts = full('ctts') ? list(full('ctts'), 2) : null, stss = full('stss') ? list(full('stss'), 1).map(([x]) => x) : null;
  const dts = []; // a sample's decode time: the sum of the durations before it
  let acc = 0;
  for (const [count, delta] of stts) for (let k = 0; k < count; k++) { dts.push(acc); acc += delta; }
  const cts = ctts ? ctts.flatMap(([count, off]) => Array(count).fill(off | 0)) : Array(n).fill(0);
  const elst = find(top, 'moov/trak/edts/elst');
  const mediaTime = elst ? (r.u8(elst.data) ? r.u64(elst.data + 16) : r.i32(elst.data + 12)) : 0;
  const entry = find(top, 'moov/trak/mdia/minf/stbl/stsd');
  const avc1At = entry.data + 8, avc1End = avc1At + r.u32(avc1At);
  const kids = readBoxes(b, avc1At + 8 + 78, avc1End);
  return { top, r, timescale, duration, sizes, at, stts, ctts, stss, dts, cts, mediaTime, elst, n,
    avc1: { type: String.fromCharCode(...b.subarray(avc1At + 4, avc1At + 8)), width: r.u16(avc1At + 8 + 24), height: r.u16(avc1At + 8 + 26), kids } };
}

// --- synthetic chunks ------------------------------------------------------------------------------
const AVCC = Uint8Array.of(1, 0x64, 0, 0x1f, 0xff, 0xe1, 0, 4, 0x67, 0x64, 0, 0x1f, 1, 0, 4, 0x68, 0xee, 0x3c, 0x80);
const chunkBytes = (i) => Uint8Array.from({ length: 20 + (i * 7) % 33 }, (_, k) => (i * 31 + k) & 255);

function muxSynthetic({ n, fps, keyEvery, order = null, colorSpace }) {
  const mux = createMp4Muxer({ width: 320, height: 180, fps });
  const seq = order ?? Array.from({ length: n }, (_, i) => i);
  seq.forEach((index, k) => mux.add({ data: chunkBytes(index), timestamp: Math.round((index * 1e6) / fps), keyframe: index % keyEvery === 0 },
    k === 0 ? { decoderConfig: { codec: 'avc1.64001f', description: AVCC.buffer.slice(0), ...(colorSpace ? { colorSpace } : {}) } } : undefined));
  const parts = mux.finish();
  return { bytes: new Uint8Array(Buffer.concat(parts.map((p) => Buffer.from(p.buffer, p.byteOffset, p.byteLength)))), seq };
}

describe('MP4 writer: the boxes', () => {
  test('ftyp, then moov before mdat (faststart), and nothing else at the top', () => {
    const { bytes } = muxSynthetic({ n: 10, fps: 30, keyEvery: 5 });
    assert.deepEqual(readBoxes(bytes).map((x) => x.type), ['ftyp', 'moov', 'mdat']);
    assert.equal(new TextDecoder().decode(bytes.subarray(8, 12)), 'isom');
  });
  test('every frame lasts timescale / fps: one stts run, timescale fps * 1000, duration n frames', () => {
    for (const fps of [1, 24, 25, 30, 60, 240]) {
      const n = 17;
      const t = tables(muxSynthetic({ n, fps, keyEvery: 4 }).bytes);
      assert.equal(t.timescale, fps * 1000);
      assert.deepEqual(t.stts, [[n, 1000]], `fps ${fps}`);
      assert.equal(t.duration, n * 1000);
      // frame i starts at i / fps seconds exactly
      t.dts.forEach((d, i) => assert.equal(d / t.timescale, i / fps));
    }
  });
  test('the sample entry: avc1 of the size, avcC as the encoder gave it, colr nclx, pasp 1:1', () => {
    const { bytes } = muxSynthetic({ n: 3, fps: 30, keyEvery: 30, colorSpace: { primaries: 'bt709', transfer: 'iec61966-2-1', matrix: 'bt709', fullRange: true } });
    const t = tables(bytes);
    assert.equal(t.avc1.type, 'avc1');
    assert.deepEqual([t.avc1.width, t.avc1.height], [320, 180]);
    assert.deepEqual(t.avc1.kids.map((k) => k.type), ['avcC', 'colr', 'pasp']);
    const [avcC, colr] = t.avc1.kids;
    assert.deepEqual([...bytes.subarray(avcC.data, avcC.end)], [...AVCC]);
    assert.equal(new TextDecoder().decode(bytes.subarray(colr.data, colr.data + 4)), 'nclx');
    assert.deepEqual([t.r.u16(colr.data + 4), t.r.u16(colr.data + 6), t.r.u16(colr.data + 8), t.r.u8(colr.data + 10)], [1, 13, 1, 0x80], 'BT.709 primaries, sRGB transfer, BT.709 matrix, full range');
    const tkhd = find(t.top, 'moov/trak/tkhd');
    assert.deepEqual([t.r.u32(tkhd.end - 8) / 65536, t.r.u32(tkhd.end - 4) / 65536], [320, 180]);
  });
  test('colr without a colour space from the encoder: BT.709, limited range', () => {
    const c = colrBox();
    assert.deepEqual([...c.subarray(12)], [0, 1, 0, 1, 0, 1, 0]);
  });
  test('stss lists the keyframes (1-based); every sample\'s bytes are where the tables say', () => {
    const n = 70, fps = 30;
    const t = tables(muxSynthetic({ n, fps, keyEvery: 12 }).bytes);
    assert.deepEqual(t.stss, [1, 13, 25, 37, 49, 61]);
    assert.equal(t.n, n);
    const { bytes } = muxSynthetic({ n, fps, keyEvery: 12 });
    for (let i = 0; i < n; i++) assert.deepEqual([...bytes.subarray(t.at[i], t.at[i] + t.sizes[i])], [...chunkBytes(i)], `sample ${i}`);
    assert.equal(t.ctts, null, 'no ctts for frames in presentation order');
    assert.equal(t.elst, null);
  });
  test('every frame a keyframe: no stss (all samples are sync)', () => {
    assert.equal(tables(muxSynthetic({ n: 5, fps: 10, keyEvery: 1 }).bytes).stss, null);
  });
  test('frames in decode order (B-frames): ctts offsets and an edit list give back the presentation order', () => {
    // I0 P3 B1 B2 P6 B4 B5 ...: the usual order with two B-frames.
    const order = [0, 3, 1, 2, 6, 4, 5, 9, 7, 8];
    const t = tables(muxSynthetic({ n: 10, fps: 25, keyEvery: 100, order }).bytes);
    assert.ok(t.ctts, 'ctts is written');
    const shown = t.dts.map((d, k) => (d + t.cts[k] - t.mediaTime) / 1000);
    assert.deepEqual(shown, order, 'dts + composition offset - edit list start = the frame each sample shows');
  });
  test('refusals: a first frame that is not a keyframe, a missing avcC, a gap in the frames', () => {
    const mux = createMp4Muxer({ width: 2, height: 2, fps: 30 });
    assert.throws(() => mux.add({ data: Uint8Array.of(1), timestamp: 0, keyframe: false }), /keyframe/);
    const m2 = createMp4Muxer({ width: 2, height: 2, fps: 30 });
    m2.add({ data: Uint8Array.of(1), timestamp: 0, keyframe: true });
    assert.throws(() => m2.finish(), /avcC/);
    const m3 = createMp4Muxer({ width: 2, height: 2, fps: 30 });
    m3.add({ data: Uint8Array.of(1), timestamp: 0, keyframe: true }, { decoderConfig: { description: AVCC } });
    m3.add({ data: Uint8Array.of(1), timestamp: Math.round(2e6 / 30), keyframe: false });
    assert.throws(() => m3.finish(), /not 0 \.\. 1 once each/);
    assert.throws(() => createMp4Muxer({ width: 2, height: 2, fps: 29.97 }), /integer/);
  });
});

describe('H.264 levels and codec strings', () => {
  test('the level a size and rate need (H.264 Table A-1)', () => {
    const table = [[640, 360, 30, 30], [1280, 720, 30, 31], [1280, 720, 60, 32], [1920, 1080, 30, 40], [1920, 1080, 60, 42], [3840, 2160, 30, 51], [176, 144, 15, 10], [176, 144, 30, 11]];
    for (const [w, h, fps, level] of table) assert.equal(avcLevel(w, h, fps), level, `${w}x${h}@${fps}`);
    assert.equal(avcCodec(1920, 1080, 30, '6400'), 'avc1.640028');
    assert.equal(avcCodec(1280, 720, 30, '4200'), 'avc1.42001f');
    assert.equal(avcLevel(20000, 16, 30), null, 'wider than any level allows');
  });
});

// --- real H.264 through ffmpeg ---------------------------------------------------------------------
function x264(dir, { bframes }) {
  requireTool('ffmpeg');
  const src = join(dir, `x264-b${bframes}.mp4`);
  try {
    execFileSync('ffmpeg', ['-v', 'error', '-y', '-f', 'lavfi', '-i', 'testsrc=size=160x120:rate=30', '-frames:v', '45', '-c:v', 'libx264', '-g', '15', '-bf', String(bframes), ...(bframes ? ['-x264-params', 'b-adapt=0'] : []), '-pix_fmt', 'yuv420p', src]);
  } catch (err) {
    throw new Error(`ffmpeg could not encode H.264 with libx264 (the Debian ffmpeg package has it): ${err.message}`);
  }
  return src;
}

/** ffmpeg's MP4 -> its samples as WebCodecs would give them, then through our writer. */
function remux(src, out) {
  const b = new Uint8Array(readFileSync(src));
  const t = tables(b);
  const avcC = t.avc1.kids.find((k) => k.type === 'avcC');
  const mux = createMp4Muxer({ width: 160, height: 120, fps: 30 });
  const keys = new Set(t.stss ?? []);
  for (let k = 0; k < t.n; k++) {
    const ticks = t.dts[k] + t.cts[k] - t.mediaTime, index = Math.round((ticks * 30) / t.timescale);
    mux.add({ data: b.slice(t.at[k], t.at[k] + t.sizes[k]), timestamp: Math.round((index * 1e6) / 30), keyframe: !t.stss || keys.has(k + 1) },
      k === 0 ? { decoderConfig: { description: b.slice(avcC.data, avcC.end) } } : undefined);
  }
  writeFileSync(out, Buffer.concat(mux.finish()));
  return t;
}

// The decoded planes themselves (YUV 4:2:0), so no colour conversion (which follows colr) differs.
const rawFrames = (file) => execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'rawvideo', '-pix_fmt', 'yuv420p', '-'], { maxBuffer: 64 * 1024 * 1024 });

describe('MP4 writer: real H.264 read back by ffprobe and ffmpeg', () => {
  for (const bframes of [0, 2]) {
    test(`${bframes ? 'with B-frames (ctts, edit list)' : 'without B-frames'}: h264, 45 frames, 1.5 s, every frame decodes to the same pictures`, () => {
      const dir = mkdtempSync(join(tmpdir(), 'mp4-'));
      try {
        const src = x264(dir, { bframes }), ours = join(dir, 'ours.mp4');
        const t = remux(src, ours);
        if (bframes) assert.ok(t.ctts, 'the source has reordered frames');
        const p = probe(ours);
        const v = p.streams[0];
        assert.equal(v.codec_name, 'h264');
        assert.deepEqual([v.width, v.height], [160, 120]);
        assert.equal(Number(v.nb_read_frames), 45, 'every frame decodes and is counted');
        assert.equal(Number(v.duration), 1.5);
        assert.equal(v.r_frame_rate, '30/1');
        assert.equal(decodeErrors(ours), '', 'ffmpeg decodes every frame without an error');
        const mine = tables(new Uint8Array(readFileSync(ours)));
        assert.equal(mine.ctts !== null, bframes > 0, 'ctts exactly when frames are reordered');
        assert.deepEqual(readBoxes(new Uint8Array(readFileSync(ours))).map((x) => x.type), ['ftyp', 'moov', 'mdat']);
        assert.ok(rawFrames(ours).equals(rawFrames(src)), 'the same decoded pictures in the same order as ffmpeg\'s own file');
      } finally { rmSync(dir, { recursive: true, force: true }); }
    });
  }
});
