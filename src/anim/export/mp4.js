// An MP4 file (ISO/IEC 14496-12 base media format, 14496-15 for AVC) of one H.264 video track
// from WebCodecs. Pure: encoded chunks in, byte chunks out. Laid out at finish() with the index
// first ("faststart"), so a player or a browser can start before the last byte arrives:
//   ftyp  isom, compatible isom iso2 avc1 mp41
//   moov  mvhd (timescale, duration), trak: tkhd (size), [edts/elst], mdia: mdhd, hdlr 'vide',
//         minf: vmhd, dinf/dref, stbl:
//           stsd  one avc1 sample entry: width, height, avcC (the encoder's decoderConfig
//                 .description: an AVCDecoderConfigurationRecord, avc format, not Annex B),
//                 colr 'nclx' (what the encoder says it wrote: Chrome's canvas frames become
//                 full-range BT.709 YUV, and a player that guesses limited range clips the reds),
//                 pasp 1:1
//           stts  every sample lasts timescale / fps exactly: timescale = fps * 1000 (an integer
//                 fps, as documents have), so frame i starts at exactly i / fps seconds
//           ctts  composition offsets, only when the encoder reordered frames (B-frames); then an
//                 edit list starts the presentation at the first frame. Chrome's H.264 encoder
//                 gives frames in presentation order, and no ctts is written.
//           stss  the sync samples (keyframes), 1-based
//           stsc, stsz, stco (co64 past 4 GiB)  samples grouped in chunks of one second
//   mdat  the samples in decode order (a 64-bit size past 4 GiB)
// The samples' bytes are kept as given (Uint8Arrays or Blobs, whatever `store` holds) and are
// never copied into one buffer: finish() returns [header bytes, ...the samples' parts].
//   createMp4Muxer({ width, height, fps, store? }) -> { add(chunk, metadata?), finish(), count }

const enc = new TextEncoder();
const u8 = (...xs) => Uint8Array.from(xs);
const u16 = (v) => u8((v >>> 8) & 255, v & 255);
const u32 = (v) => u8((v >>> 24) & 255, (v >>> 16) & 255, (v >>> 8) & 255, v & 255);
const u64 = (v) => { const hi = Math.floor(v / 2 ** 32); return cat([u32(hi), u32(v - hi * 2 ** 32)]); };
const fourcc = (s) => enc.encode(s);

function cat(list) {
  const out = new Uint8Array(list.reduce((s, b) => s + b.length, 0));
  let p = 0;
  for (const b of list) { out.set(b, p); p += b.length; }
  return out;
}

/** A box: 32-bit size, type, then its payload (byte arrays and boxes, in order). */
export function box(type, ...payload) {
  const body = cat(payload.flat());
  return cat([u32(8 + body.length), fourcc(type), body]);
}
/** A full box: a box whose payload starts with version (8 bits) and flags (24 bits). */
export const fullBox = (type, version, flags, ...payload) => box(type, u8(version, (flags >>> 16) & 255, (flags >>> 8) & 255, flags & 255), ...payload);

// The unity matrix of mvhd and tkhd: 16.16 fixed point a, b, u / c, d, v / x, y, w (2.30).
const MATRIX = cat([0x00010000, 0, 0, 0, 0x00010000, 0, 0, 0, 0x40000000].map(u32));

// WebCodecs' VideoColorSpace names -> ITU-T H.273 code points (what colr 'nclx' holds).
const PRIMARIES = { bt709: 1, bt470bg: 5, smpte170m: 6, bt2020: 9, smpte432: 12 };
const TRANSFER = { bt709: 1, smpte170m: 6, linear: 8, 'iec61966-2-1': 13, pq: 16, hlg: 18 };
const MATRIXES = { rgb: 0, bt709: 1, bt470bg: 5, smpte170m: 6, 'bt2020-ncl': 9 };

/** colr 'nclx' of a VideoColorSpaceInit; what it does not say is BT.709, limited range. */
export function colrBox(cs = {}) {
  return box('colr', fourcc('nclx'), u16(PRIMARIES[cs?.primaries] ?? 1), u16(TRANSFER[cs?.transfer] ?? 1),
    u16(MATRIXES[cs?.matrix] ?? 1), u8(cs?.fullRange ? 0x80 : 0));
}

/** The avc1 sample entry (14496-15 5.4.2.1): a VisualSampleEntry with avcC, colr and pasp. */
function avc1Entry(width, height, avcC, colorSpace) {
  const compressor = new Uint8Array(32); // a Pascal string: length, then the name
  const name = enc.encode('Spline Studio H.264');
  compressor[0] = name.length; compressor.set(name, 1);
  return box('avc1',
    new Uint8Array(6), u16(1), // reserved, data_reference_index
    u16(0), u16(0), new Uint8Array(12), // pre_defined, reserved, pre_defined[3]
    u16(width), u16(height), u32(0x00480000), u32(0x00480000), // 72 dpi
    u32(0), u16(1), compressor, u16(0x0018), u16(0xffff), // frame_count 1, depth 24, pre_defined -1
    box('avcC', avcC), colrBox(colorSpace), box('pasp', u32(1), u32(1)));
}

const bytesOf = (d) => (ArrayBuffer.isView(d) ? new Uint8Array(d.buffer, d.byteOffset, d.byteLength).slice() : new Uint8Array(d).slice());
const sizeOf = (part) => (typeof part.byteLength === 'number' ? part.byteLength : part.size);

/** Runs of equal values: [[count, value], ...]. */
function runs(values) {
  const out = [];
  for (const v of values) {
    const last = out[out.length - 1];
    if (last && last[1] === v) last[0]++; else out.push([1, v]);
  }
  return out;
}

/** The default store: the parts as they come (video.js passes one that packs them into Blobs). */
function arrayStore() {
  const parts = [];
  return { push(data) { parts.push(data); }, parts: () => parts };
}

export function createMp4Muxer({ width, height, fps, store = arrayStore() }) {
  if (!(Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0 && width <= 0xffff && height <= 0xffff)) throw new Error(`bad video size ${width} x ${height}`);
  if (!(Number.isInteger(fps) && fps > 0)) throw new Error(`bad frame rate ${fps}: an integer number of frames per second`);
  const timescale = fps * 1000, delta = 1000; // one frame = 1000 ticks: i / fps is exact
  const samples = []; // { size, key, index } in decode order; index = the frame it shows
  let avcC = null, colorSpace = null;

  return {
    timescale,
    get count() { return samples.length; },
    /**
     * One EncodedVideoChunk's fields ({ data: bytes or a Blob, kept as given, timestamp in µs,
     * keyframe }) and its metadata (the first one carries decoderConfig).
     */
    add({ data, timestamp, keyframe }, metadata = null) {
      const config = metadata?.decoderConfig;
      if (config?.description) avcC = bytesOf(config.description);
      if (config?.colorSpace) colorSpace = { ...config.colorSpace };
      if (!samples.length && !keyframe) throw new Error('the first frame of an MP4 file must be a keyframe');
      // Timestamps are round(i * 1e6 / fps) µs: the frame index comes back exactly.
      const index = Math.round((timestamp * fps) / 1e6);
      const size = sizeOf(data);
      if (!(size > 0)) throw new Error('an empty video frame');
      samples.push({ size, key: !!keyframe, index });
      store.push(data);
    },
    /** The file: [ftyp + moov + the mdat header, ...the samples' parts]. */
    finish() {
      const n = samples.length;
      if (!n) throw new Error('no frames to write');
      if (!avcC) throw new Error('the encoder gave no avcC (decoderConfig.description): was it configured with avc: { format: "avc" }?');
      const shown = samples.map((s) => s.index).sort((a, b) => a - b);
      if (shown.some((v, i) => v !== i)) throw new Error(`the frames are not 0 .. ${n - 1} once each`);
      // Decode order k shows frame index_k: offsets (index_k - k) frames, shifted to be >= 0.
      const shift = Math.max(0, ...samples.map((s, k) => k - s.index));
      const offsets = samples.map((s, k) => (s.index - k + shift) * delta);
      const reordered = offsets.some((o) => o !== shift * delta);
      const duration = n * delta;
      const perChunk = fps; // one second of frames per chunk
      const chunkCount = Math.ceil(n / perChunk);
      const mediaBytes = samples.reduce((s, x) => s + x.size, 0);
      const big = mediaBytes + 16 > 0xffffffff;
      const v1 = duration > 0xffffffff;
      const dur = (d) => (v1 ? u64(d) : u32(d));

      const ftyp = box('ftyp', fourcc('isom'), u32(0x200), fourcc('isom'), fourcc('iso2'), fourcc('avc1'), fourcc('mp41'));
      const mdatHeader = big ? cat([u32(1), fourcc('mdat'), u64(16 + mediaBytes)]) : cat([u32(8 + mediaBytes), fourcc('mdat')]);
      const moovWith = (firstOffset) => {
        const chunkOffsets = [];
        let at = firstOffset;
        for (let c = 0; c < chunkCount; c++) {
          chunkOffsets.push(at);
          for (let k = c * perChunk; k < Math.min(n, (c + 1) * perChunk); k++) at += samples[k].size;
        }
        const stscRuns = [[1, Math.min(perChunk, n)]];
        const lastSize = n - (chunkCount - 1) * perChunk;
        if (chunkCount > 1 && lastSize !== perChunk) stscRuns.push([chunkCount, lastSize]);
        const keys = samples.flatMap((s, k) => (s.key ? [k + 1] : []));
        const stbl = box('stbl',
          fullBox('stsd', 0, 0, u32(1), avc1Entry(width, height, avcC, colorSpace)),
          fullBox('stts', 0, 0, u32(1), u32(n), u32(delta)),
          reordered ? [fullBox('ctts', 0, 0, ...(() => { const r = runs(offsets); return [u32(r.length), ...r.flatMap(([c, o]) => [u32(c), u32(o)])]; })())] : [],
          keys.length < n ? [fullBox('stss', 0, 0, u32(keys.length), ...keys.map(u32))] : [],
          fullBox('stsc', 0, 0, u32(stscRuns.length), ...stscRuns.flatMap(([first, count]) => [u32(first), u32(count), u32(1)])),
          fullBox('stsz', 0, 0, u32(0), u32(n), ...samples.map((s) => u32(s.size))),
          big ? fullBox('co64', 0, 0, u32(chunkCount), ...chunkOffsets.map(u64)) : fullBox('stco', 0, 0, u32(chunkCount), ...chunkOffsets.map(u32)));
        const minf = box('minf', fullBox('vmhd', 0, 1, u16(0), u16(0), u16(0), u16(0)),
          box('dinf', fullBox('dref', 0, 0, u32(1), fullBox('url ', 0, 1))), stbl);
        const mdia = box('mdia',
          fullBox('mdhd', v1 ? 1 : 0, 0, dur(0), dur(0), u32(timescale), dur(duration), u16(0x55c4), u16(0)), // language 'und'
          fullBox('hdlr', 0, 0, u32(0), fourcc('vide'), new Uint8Array(12), enc.encode('VideoHandler\0')),
          minf);
        // With reordering, the media starts `shift` frames in: the edit list skips them.
        const edts = reordered && shift ? [box('edts', fullBox('elst', v1 ? 1 : 0, 0, u32(1), dur(duration), v1 ? u64(shift * delta) : u32(shift * delta), u16(1), u16(0)))] : [];
        const trak = box('trak',
          fullBox('tkhd', v1 ? 1 : 0, 3, dur(0), dur(0), u32(1), u32(0), dur(duration), // enabled, in movie; track 1
            new Uint8Array(8), u16(0), u16(0), u16(0), u16(0), MATRIX, u32(width * 65536), u32(height * 65536)),
          edts, mdia);
        const mvhd = fullBox('mvhd', v1 ? 1 : 0, 0, dur(0), dur(0), u32(timescale), dur(duration),
          u32(0x00010000), u16(0x0100), new Uint8Array(10), MATRIX, new Uint8Array(24), u32(2)); // rate 1, volume 1, next track 2
        return box('moov', mvhd, trak);
      };
      // The offsets depend on the moov's own size, which does not depend on them: measure, then write.
      const moovSize = moovWith(0).length;
      const moov = moovWith(ftyp.length + moovSize + mdatHeader.length);
      return [cat([ftyp, moov, mdatHeader]), ...store.parts()];
    },
  };
}
