// The table directory of a font file: TrueType / OpenType (sfnt), the first font of a TrueType
// collection, and WOFF 1 (tables deflated with zlib, inflated by DecompressionStream('deflate'),
// so WOFF is the one asynchronous case). Returns Map(tag -> Table).
import { fail, table, FontError } from './reader.js';

const SFNT_VERSIONS = new Set([0x00010000, 0x4f54544f /* OTTO */, 0x74727565 /* true */]);
const MAX_TABLES = 512;

/** The kind of font data in `bytes`: 'sfnt', 'woff', or a message-bearing error. */
export function sniff(bytes) {
  if (bytes.byteLength < 12) fail('not a font file (too short to be one)');
  const head = table(bytes, 0, 12, 'file header');
  const sig = head.u32(0);
  if (SFNT_VERSIONS.has(sig)) return 'sfnt';
  if (sig === 0x74746366 /* ttcf */) return 'ttc';
  if (sig === 0x774f4646 /* wOFF */) return 'woff';
  if (sig === 0x774f4632 /* wOF2 */) fail('WOFF2 fonts are not supported (their tables need Brotli): use the .woff, .ttf or .otf file');
  fail('not a font file (no TrueType, OpenType or WOFF signature)');
}

/** Tables of an sfnt font starting at `start` of `bytes`. */
export function sfntTables(bytes, start = 0) {
  const dir = table(bytes, start, Math.min(12, bytes.byteLength - start), 'table directory');
  const n = dir.u16(4);
  if (n === 0 || n > MAX_TABLES) fail(`not a font file (${n} tables)`);
  const d = table(bytes, start, 12 + 16 * n, 'table directory');
  const tables = new Map();
  for (let i = 0; i < n; i++) {
    const o = 12 + 16 * i;
    const tag = d.tagAt(o), offset = d.u32(o + 8), length = d.u32(o + 12);
    if (offset + length > bytes.byteLength) fail(`truncated font: ${tag.trim()} table ends early (the file is cut short)`);
    tables.set(tag, table(bytes, offset, length, tag.trim()));
  }
  return { flavor: dir.u32(0), tables };
}

/** The first font of a TrueType collection. */
export function ttcTables(bytes) {
  const h = table(bytes, 0, Math.min(16, bytes.byteLength), 'collection header');
  if (h.u32(8) < 1) fail('not a font file (an empty font collection)');
  return sfntTables(bytes, h.u32(12));
}

/** Tables of a WOFF 1 font (a Promise: inflating is asynchronous in browsers). */
export async function woffTables(bytes) {
  const h = table(bytes, 0, Math.min(44, bytes.byteLength), 'WOFF header');
  h.need(0, 44);
  const flavor = h.u32(4), n = h.u16(12);
  if (n === 0 || n > MAX_TABLES) fail(`not a font file (${n} WOFF tables)`);
  const d = table(bytes, 44, 20 * n, 'WOFF directory');
  const entries = [];
  for (let i = 0; i < n; i++) {
    const o = 20 * i;
    const tag = d.tagAt(o), offset = d.u32(o + 4), compLength = d.u32(o + 8), origLength = d.u32(o + 12);
    if (offset + compLength > bytes.byteLength) fail(`truncated font: ${tag.trim()} table ends early (the file is cut short)`);
    if (compLength > origLength) fail(`not a valid WOFF file: ${tag.trim()} table larger compressed than inflated`);
    if (origLength > 64 * 1024 * 1024) fail(`not a valid WOFF file: ${tag.trim()} table of ${origLength} bytes`);
    entries.push({ tag, offset, compLength, origLength });
  }
  const tables = new Map();
  await Promise.all(entries.map(async (e) => {
    const raw = bytes.subarray(e.offset, e.offset + e.compLength);
    let data = raw;
    if (e.compLength < e.origLength) {
      data = await inflate(raw, e.tag.trim(), e.origLength);
    }
    tables.set(e.tag, table(data, 0, data.byteLength, e.tag.trim()));
  }));
  return { flavor, tables };
}

// One zlib stream -> exactly `size` bytes (more is refused as it arrives: no inflation bomb).
async function inflate(bytes, tag, size) {
  if (typeof DecompressionStream !== 'function') fail('this browser cannot read WOFF fonts (no DecompressionStream): use the .ttf or .otf file');
  const out = new Uint8Array(size);
  let at = 0;
  try {
    const ds = new DecompressionStream('deflate');
    const writer = ds.writable.getWriter();
    writer.write(bytes).catch(() => {}); // a failure also rejects the read below, which reports it
    writer.close().catch(() => {});
    const reader = ds.readable.getReader();
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      if (at + value.byteLength > size) {
        reader.cancel().catch(() => {});
        fail(`not a valid WOFF file: the ${tag} table inflates to more than its ${size} bytes`);
      }
      out.set(value, at);
      at += value.byteLength;
    }
  } catch (err) {
    if (err instanceof FontError) throw err;
    throw new FontError(`not a valid WOFF file: the ${tag} table does not inflate (${err.message})`);
  }
  if (at !== size) fail(`not a valid WOFF file: ${tag} table inflates to ${at} bytes, not ${size}`);
  return out;
}
