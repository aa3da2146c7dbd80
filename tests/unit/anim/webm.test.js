// The WebM muxer of the video export (src/anim/export/webm.js, ebml.js). Vints and integers against
// hand-computed bytes (RFC 8794), then a whole file parsed back by a reader written here: every
// element's size ends inside its parent, the EBML header, Info, Tracks, Clusters, SimpleBlocks
// (flags, timecodes, payloads) and the SeekHead / Cues positions point at the right elements.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { vint, uint, float, string, master, parts, idBytes, sizeOf, encodeChunks, concat, readElements, readVint } from '../../../src/anim/export/ebml.js';
import { createWebmMuxer, colourElement, ID } from '../../../src/anim/export/webm.js';

const hex = (u8) => Array.from(u8, (b) => b.toString(16).padStart(2, '0')).join(' ');

// --- an independent EBML reader ---------------------------------------------------------------
function vintAt(b, p, id = false) {
  let len = 1;
  while (!(b[p] & (0x80 >> (len - 1)))) len++;
  let v = id ? b[p] : b[p] & (0xff >> len);
  for (let i = 1; i < len; i++) v = v * 256 + b[p + i];
  return [v, len];
}
const MASTERS = new Set([ID.EBML, ID.Segment, ID.SeekHead, ID.Seek, ID.Info, ID.Tracks, ID.TrackEntry, ID.Video, ID.Colour, ID.Cluster, ID.Cues, ID.CuePoint, ID.CueTrackPositions]);
function parse(b, start = 0, end = b.length) {
  const out = [];
  for (let p = start; p < end;) {
    const [id, il] = vintAt(b, p, true), [size, sl] = vintAt(b, p + il);
    const data = p + il + sl;
    assert.ok(data + size <= end, `element 0x${id.toString(16)} at ${p} ends inside its parent`);
    const el = { id, at: p, data, size, end: data + size };
    if (MASTERS.has(id)) el.children = parse(b, data, data + size);
    out.push(el);
    p = data + size;
  }
  assert.equal(out.length ? out[out.length - 1].end : start, end, 'children fill their parent exactly');
  return out;
}
const uintOf = (b, el) => { let v = 0; for (let i = el.data; i < el.end; i++) v = v * 256 + b[i]; return v; };
const strOf = (b, el) => new TextDecoder().decode(b.subarray(el.data, el.end));
const floatOf = (b, el) => new DataView(b.buffer, b.byteOffset + el.data, el.size).getFloat64(0);
const kid = (el, id) => el.children.find((c) => c.id === id);
const kids = (el, id) => el.children.filter((c) => c.id === id);

describe('EBML primitives', () => {
  test('vint sizes: shortest form, the all-ones value reserved for "unknown"', () => {
    const table = [[0, '80'], [1, '81'], [126, 'fe'], [127, '40 7f'], [16382, '7f fe'], [16383, '20 3f ff'], [2 ** 21 - 2, '3f ff fe'], [2 ** 21 - 1, '10 1f ff ff']];
    for (const [v, want] of table) assert.equal(hex(vint(v)), want, `vint(${v})`);
    assert.equal(hex(vint(5, 8)), '01 00 00 00 00 00 00 05', 'a fixed 8-byte size');
    assert.throws(() => vint(300, 1), /does not fit/);
    for (const [v] of table) assert.deepEqual(readVint(vint(v), 0), { value: v, length: vint(v).length, unknown: false });
  });
  test('IDs keep their marker bits; unsigned integers are minimal big-endian', () => {
    assert.equal(hex(idBytes(0x1A45DFA3)), '1a 45 df a3');
    assert.equal(hex(idBytes(0xA3)), 'a3');
    assert.equal(hex(concat(encodeChunks(uint(0xD7, 1)))), 'd7 81 01');
    assert.equal(hex(concat(encodeChunks(uint(0x2AD7B1, 1_000_000)))), '2a d7 b1 83 0f 42 40');
    assert.equal(hex(concat(encodeChunks(uint(0xE7, 0)))), 'e7 81 00');
    assert.equal(hex(concat(encodeChunks(uint(0x53AC, 3, 8)))), '53 ac 88 00 00 00 00 00 00 00 03');
    assert.equal(hex(concat(encodeChunks(string(0x4282, 'webm')))), '42 82 84 77 65 62 6d');
    assert.equal(hex(concat(encodeChunks(float(0x4489, 1)))), '44 89 88 3f f0 00 00 00 00 00 00');
  });
  test('sizeOf equals the encoded length; parts are written in order without copies', () => {
    const a = new Uint8Array(200).fill(7), b = Uint8Array.of(1, 2, 3);
    const el = master(0x1F43B675, [uint(0xE7, 40), parts(0xA3, [b, a])]);
    const chunks = encodeChunks(el);
    assert.equal(concat(chunks).length, sizeOf(el));
    assert.ok(chunks.includes(a), 'the payload is the same array');
    const top = readElements(concat(chunks));
    assert.equal(top.length, 1);
    const inner = readElements(concat(chunks), top[0].dataStart, top[0].end);
    assert.deepEqual(inner.map((e) => e.id), [0xE7, 0xA3]);
    assert.equal(inner[1].end - inner[1].dataStart, 203);
  });
});

describe('WebM muxer', () => {
  // 3 s at 30 fps, a keyframe every second: frame i is i + 1 bytes of value i.
  const fps = 30, n = 90;
  const mux = createWebmMuxer({ codec: 'V_VP9', width: 640, height: 360, fps });
  for (let i = 0; i < n; i++) mux.add({ data: new Uint8Array(i + 1).fill(i), timestamp: Math.round((i * 1e6) / fps), keyframe: i % 30 === 0 });
  const file = concat(mux.finish());
  const top = parse(file);

  test('an EBML header for DocType webm, then one Segment that ends the file', () => {
    assert.deepEqual(top.map((e) => e.id), [ID.EBML, ID.Segment]);
    const h = top[0];
    assert.equal(strOf(file, kid(h, ID.DocType)), 'webm');
    assert.equal(uintOf(file, kid(h, ID.EBMLVersion)), 1);
    assert.equal(uintOf(file, kid(h, ID.DocTypeReadVersion)), 2);
    assert.equal(top[1].end, file.length);
  });
  test('Info: millisecond timecodes and the duration; Tracks: one VP9 video track', () => {
    const seg = top[1], info = kid(seg, ID.Info);
    assert.equal(uintOf(file, kid(info, ID.TimecodeScale)), 1_000_000);
    assert.equal(floatOf(file, kid(info, ID.Duration)), 3000);
    const t = kid(kid(seg, ID.Tracks), ID.TrackEntry);
    assert.equal(uintOf(file, kid(t, ID.TrackNumber)), 1);
    assert.equal(uintOf(file, kid(t, ID.TrackType)), 1);
    assert.equal(strOf(file, kid(t, ID.CodecID)), 'V_VP9');
    assert.equal(uintOf(file, kid(t, ID.DefaultDuration)), 33_333_333);
    const v = kid(t, ID.Video);
    assert.equal(uintOf(file, kid(v, ID.PixelWidth)), 640);
    assert.equal(uintOf(file, kid(v, ID.PixelHeight)), 360);
  });
  test('a Cluster per keyframe; SimpleBlocks carry track 1, relative timecodes, keyframe flags, the frames', () => {
    const clusters = kids(top[1], ID.Cluster);
    assert.equal(clusters.length, 3);
    let i = 0;
    for (const c of clusters) {
      const tc = uintOf(file, kid(c, ID.Timecode));
      assert.equal(tc, Math.round((i * 1000) / fps));
      for (const blk of kids(c, ID.SimpleBlock)) {
        assert.equal(file[blk.data], 0x81, 'track number 1');
        const rel = new DataView(file.buffer, blk.data + 1, 2).getInt16(0);
        assert.equal(tc + rel, Math.round((i * 1000) / fps), `timecode of frame ${i}`);
        assert.equal(file[blk.data + 3], i % 30 === 0 ? 0x80 : 0, `flags of frame ${i}`);
        const payload = file.subarray(blk.data + 4, blk.end);
        assert.equal(payload.length, i + 1);
        assert.ok(payload.every((x) => x === i));
        i++;
      }
    }
    assert.equal(i, n, 'every frame written once');
  });
  test('SeekHead and Cues point at their elements (positions from the Segment data start)', () => {
    const seg = top[1], base = seg.data;
    const seeks = kids(kid(seg, ID.SeekHead), ID.Seek);
    assert.equal(seeks.length, 3);
    for (const s of seeks) {
      const idEl = kid(s, ID.SeekID);
      const id = uintOf(file, idEl), pos = uintOf(file, kid(s, ID.SeekPosition));
      const target = seg.children.find((e) => e.at === base + pos);
      assert.ok(target, `an element at ${pos}`);
      assert.equal(target.id, id);
    }
    const cues = kids(kid(seg, ID.Cues), ID.CuePoint);
    const clusters = kids(seg, ID.Cluster);
    assert.equal(cues.length, clusters.length);
    cues.forEach((cp, k) => {
      const pos = uintOf(file, kid(kid(cp, ID.CueTrackPositions), ID.CueClusterPosition));
      assert.equal(clusters[k].at, base + pos);
      assert.equal(uintOf(file, kid(cp, ID.CueTime)), uintOf(file, kid(clusters[k], ID.Timecode)));
      assert.equal(uintOf(file, kid(kid(cp, ID.CueTrackPositions), ID.CueTrack)), 1);
    });
  });
  test("the encoder's colour space becomes Video > Colour (H.273 code points): Chrome's full-range BT.709", () => {
    const m = createWebmMuxer({ codec: 'V_VP9', width: 4, height: 4, fps: 30 });
    const colorSpace = { fullRange: true, matrix: 'bt709', primaries: 'bt709', transfer: 'iec61966-2-1' };
    m.add({ data: Uint8Array.of(1), timestamp: 0, keyframe: true }, { decoderConfig: { codec: 'vp09.00.10.08', colorSpace } });
    const f = concat(m.finish());
    const video = kid(kid(kid(parse(f)[1], ID.Tracks), ID.TrackEntry), ID.Video);
    const colour = kid(video, ID.Colour);
    assert.ok(colour, 'a Colour element');
    assert.equal(uintOf(f, kid(colour, ID.MatrixCoefficients)), 1);
    assert.equal(uintOf(f, kid(colour, ID.Range)), 2, 'full range');
    assert.equal(uintOf(f, kid(colour, ID.TransferCharacteristics)), 13, 'sRGB');
    assert.equal(uintOf(f, kid(colour, ID.Primaries)), 1);
    assert.equal(colourElement(null), null);
    assert.equal(colourElement({ matrix: 'nonsense' }), null, 'nothing known: no element');
    assert.equal(kid(kid(kid(kid(top[1], ID.Tracks), ID.TrackEntry), ID.Video), ID.Colour), undefined, 'no colour space given: none written');
  });
  test('a long run without keyframes opens a new cluster before the 16-bit timecode overflows', () => {
    const m = createWebmMuxer({ codec: 'V_VP8', width: 2, height: 2, fps: 1 });
    for (let i = 0; i < 70; i++) m.add({ data: Uint8Array.of(i), timestamp: i * 1e6, keyframe: i === 0 });
    const f = concat(m.finish());
    const seg = parse(f)[1];
    assert.equal(strOf(f, kid(kid(kid(seg, ID.Tracks), ID.TrackEntry), ID.CodecID)), 'V_VP8');
    const cl = kids(seg, ID.Cluster);
    assert.equal(cl.length, 3);
    for (const c of cl) for (const blk of kids(c, ID.SimpleBlock)) assert.ok(new DataView(f.buffer, blk.data + 1, 2).getInt16(0) >= 0);
  });
  test('refuses what a WebM file cannot hold', () => {
    assert.throws(() => createWebmMuxer({ codec: 'V_MPEG4/ISO/AVC', width: 2, height: 2, fps: 30 }), /VP8 or VP9/);
    const m = createWebmMuxer({ codec: 'V_VP9', width: 2, height: 2, fps: 30 });
    assert.throws(() => m.add({ data: Uint8Array.of(0), timestamp: 0, keyframe: false }), /keyframe/);
    m.add({ data: Uint8Array.of(0), timestamp: 0, keyframe: true });
    assert.throws(() => m.add({ data: Uint8Array.of(0), timestamp: 0, keyframe: false }), /increase/);
    assert.throws(() => createWebmMuxer({ codec: 'V_VP9', width: 2, height: 2, fps: 30 }).finish(), /no frames/);
  });
});
