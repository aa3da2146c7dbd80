// An animated PNG (APNG 1.0, https://wiki.mozilla.org/APNG_Specification; PNG 3rd edition) built
// from the PNG files of each frame, re-chunked without decoding: the browser's own PNG encoder
// (canvas convertToBlob) does the filtering and deflate. Pure: PNG bytes in, byte chunks out.
//   signature, IHDR (the first frame's), the first frame's ancillary chunks (sRGB, gAMA, ...),
//   acTL (frame count, plays: 0 = for ever), then per frame fcTL (sequence number, region,
//   delay, dispose and blend) and its image data: the first frame as IDAT (so a viewer without
//   APNG shows it), the others as fdAT (sequence number + the IDAT data), then IEND.
// Sequence numbers run 0, 1, 2, ... over fcTL and fdAT together. Delays are the fraction
// delay_num / delay_den = 1 / fps exactly (integer rates). A frame may be a region (x, y, w, h)
// of the picture: drawn over the last one kept (dispose NONE) replacing its pixels, alpha
// included (blend SOURCE), so only the part that changed needs to be stored.
//   createApngWriter({ width, height, frames, fps, loop }) -> { add(png, region?), finish() }
import { crc32 } from './zip.js';

export const SIGNATURE = Uint8Array.of(137, 80, 78, 71, 13, 10, 26, 10);
const ascii = (s) => Uint8Array.from(s, (c) => c.charCodeAt(0));
const be32 = (v) => Uint8Array.of((v >>> 24) & 255, (v >>> 16) & 255, (v >>> 8) & 255, v & 255);
const be16 = (v) => Uint8Array.of((v >>> 8) & 255, v & 255);

function concat(list) {
  const out = new Uint8Array(list.reduce((s, b) => s + b.length, 0));
  let p = 0;
  for (const b of list) { out.set(b, p); p += b.length; }
  return out;
}

/** One PNG chunk: length, type, data, CRC-32 of type and data. */
export function chunk(type, ...data) {
  const body = concat([ascii(type), ...data]);
  return concat([be32(body.length - 4), body, be32(crc32(body))]);
}

/** The chunks of a PNG file: [{ type, data }], its signature and every CRC checked. */
export function readPng(bytes) {
  if (bytes.length < 8 || SIGNATURE.some((b, i) => bytes[i] !== b)) throw new Error('not a PNG file');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = [];
  for (let p = 8; p < bytes.length;) {
    if (p + 12 > bytes.length) throw new Error(`the PNG ends inside a chunk at byte ${p}`);
    const len = view.getUint32(p), end = p + 12 + len;
    if (end > bytes.length) throw new Error(`the PNG chunk at byte ${p} runs past the end`);
    const type = String.fromCharCode(...bytes.subarray(p + 4, p + 8));
    if (crc32(bytes.subarray(p + 4, p + 8 + len)) !== view.getUint32(p + 8 + len)) throw new Error(`bad CRC in the PNG chunk ${type}`);
    out.push({ type, data: bytes.subarray(p + 8, p + 8 + len) });
    p = end;
    if (type === 'IEND') break;
  }
  return out;
}

/** IHDR's fields. */
export function ihdrOf(chunks) {
  const ih = chunks[0]?.type === 'IHDR' ? chunks[0].data : null;
  if (!ih || ih.length !== 13) throw new Error('a PNG starts with IHDR');
  const v = new DataView(ih.buffer, ih.byteOffset, 13);
  return { width: v.getUint32(0), height: v.getUint32(4), depth: ih[8], colour: ih[9], interlace: ih[12], bytes: ih };
}

// Chunks that describe the picture as a whole and come before the image data: copied from frame 0.
const HEAD = new Set(['cHRM', 'gAMA', 'iCCP', 'sBIT', 'sRGB', 'cICP', 'pHYs']);

export function createApngWriter({ width, height, frames, fps, loop = true }) {
  if (!(Number.isInteger(fps) && fps > 0 && fps <= 0xffff)) throw new Error(`bad frame rate ${fps}`);
  if (!(frames > 0)) throw new Error('an animated PNG needs a frame');
  let seq = 0, index = 0, first = null;

  return {
    get count() { return index; },
    /** One frame's PNG (the whole picture, or `region` { x, y } of it at the PNG's size): its chunks. */
    add(png, { x = 0, y = 0 } = {}) {
      if (index >= frames) throw new Error(`the animated PNG was made for ${frames} frames`);
      const chunks = readPng(png), h = ihdrOf(chunks);
      if (h.interlace) throw new Error('an interlaced PNG cannot be a frame here');
      if (!(x >= 0 && y >= 0 && x + h.width <= width && y + h.height <= height)) throw new Error(`frame ${index} (${h.width} x ${h.height} at ${x}, ${y}) is outside the ${width} x ${height} picture`);
      if (index === 0 && (h.width !== width || h.height !== height || x || y)) throw new Error('the first frame is the whole picture');
      if (first && (h.depth !== first.depth || h.colour !== first.colour)) throw new Error(`frame ${index} is a different kind of PNG (bit depth ${h.depth}, colour type ${h.colour}) from the first`);
      const out = [];
      if (index === 0) {
        first = h;
        out.push(SIGNATURE, chunk('IHDR', h.bytes), ...chunks.filter((c) => HEAD.has(c.type)).map((c) => chunk(c.type, c.data)),
          chunk('acTL', be32(frames), be32(loop ? 0 : 1)));
      }
      // fcTL: sequence, width, height, x, y, delay 1 / fps, dispose NONE (0), blend SOURCE (0).
      out.push(chunk('fcTL', be32(seq++), be32(h.width), be32(h.height), be32(x), be32(y), be16(1), be16(fps), Uint8Array.of(0, 0)));
      for (const c of chunks) {
        if (c.type !== 'IDAT') continue;
        out.push(index === 0 ? chunk('IDAT', c.data) : chunk('fdAT', be32(seq++), c.data));
      }
      index++;
      return out;
    },
    /** IEND: the last chunk. */
    finish() {
      if (index !== frames) throw new Error(`the animated PNG has ${index} of its ${frames} frames`);
      return [chunk('IEND')];
    },
  };
}
