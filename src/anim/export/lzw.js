// The LZW compression of GIF image data (GIF89a, section 22 and Appendix F): variable-length codes
// from minCodeSize + 1 bits up to 12, least significant bit first; code 2^minCodeSize is Clear,
// the next one End of Information. The dictionary grows by one string per code written; when it
// is full (4096 codes) a Clear starts it again. Pure: indices in, bytes out (the code stream,
// before it is cut into the GIF's sub-blocks of at most 255 bytes, subBlocks()).
//
// The dictionary is a direct table over (prefix code, next index): 4096 x 256 entries, each
// holding generation << 12 | code, so a Clear is one increment of the generation, no refill. It is
// made once (4 MiB) and kept: a 720p GIF clears it thousands of times. As giflib does, code 4095
// is never assigned (some decoders mishandle a full table); the Clear comes at 4095 instead.

const LAST_CODE = 4094;
let table = null, generation = 0;

/** LZW-compress `indices` (values < 2^minCodeSize) for a GIF image: the code stream's bytes. */
export function lzwEncode(indices, minCodeSize) {
  if (!(minCodeSize >= 2 && minCodeSize <= 8)) throw new Error(`bad LZW code size ${minCodeSize}`);
  table ??= new Int32Array(4096 * 256);
  const clear = 1 << minCodeSize, end = clear + 1;
  let out = new Uint8Array(Math.max(64, indices.length >> 1));
  let at = 0, acc = 0, bits = 0;
  let size = minCodeSize + 1, next = end + 1;
  const write = (code) => {
    acc |= code << bits;
    bits += size;
    while (bits >= 8) {
      if (at >= out.length) { const o = new Uint8Array(out.length * 2); o.set(out); out = o; }
      out[at++] = acc & 255;
      acc >>>= 8;
      bits -= 8;
    }
  };
  const restart = () => {
    generation = (generation + 1) & 0x7ffff; // 19 bits + 12 bits of code fit an int32
    if (generation === 0) { table.fill(0); generation = 1; }
    size = minCodeSize + 1;
    next = end + 1;
  };
  restart();
  write(clear);
  if (indices.length) {
    let prefix = indices[0];
    if (prefix >= clear) throw new Error(`index ${prefix} does not fit ${minCodeSize}-bit codes`);
    const stamp = () => generation << 12;
    let g = stamp();
    for (let i = 1; i < indices.length; i++) {
      const k = indices[i];
      if (k >= clear) throw new Error(`index ${k} does not fit ${minCodeSize}-bit codes`);
      const slot = (prefix << 8) | k;
      const v = table[slot];
      if ((v & ~0xfff) === g) { prefix = v & 0xfff; continue; }
      write(prefix);
      if (next <= LAST_CODE) {
        // A decoder adds this string one code later, so the width grows when next passes 2^size.
        table[slot] = g | next;
        if (next === 1 << size && size < 12) size++;
        next++;
      } else {
        write(clear);
        restart();
        g = stamp();
      }
      prefix = k;
    }
    write(prefix);
  }
  write(end);
  if (bits > 0) { // the last partial byte
    if (at >= out.length) { const o = new Uint8Array(at + 1); o.set(out); out = o; }
    out[at++] = acc & 255;
  }
  return out.subarray(0, at);
}

/** Bytes as GIF data sub-blocks: a length byte (1..255) before each, and the 0 terminator. */
export function subBlocks(bytes) {
  const n = Math.ceil(bytes.length / 255);
  const out = new Uint8Array(bytes.length + n + 1);
  let p = 0;
  for (let i = 0; i < bytes.length; i += 255) {
    const len = Math.min(255, bytes.length - i);
    out[p++] = len;
    out.set(bytes.subarray(i, i + len), p);
    p += len;
  }
  out[p] = 0;
  return out;
}
