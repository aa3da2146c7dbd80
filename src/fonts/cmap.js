// cmap: character code -> glyph index. Formats 4 (BMP segments), 12 (full Unicode groups), 0 and
// 6 (byte and trimmed tables, for old Mac and symbol fonts). The subtable is read in place, by
// binary search, so opening a font costs nothing per character.
import { fail } from './reader.js';

// Preferred encodings, best first: [platform, encoding, formats].
const PREFERENCE = [[3, 10, [12]], [0, 6, [12]], [0, 4, [12]], [3, 1, [4]], [0, 3, [4]], [0, 2, [4]], [0, 1, [4]], [0, 0, [4]], [3, 0, [4, 12]], [1, 0, [0, 6, 4]]];

/** A function (code point) -> glyph index (0 when missing) for the best subtable of `t`. */
export function parseCmap(t, numGlyphs) {
  const n = t.u16(2);
  if (n > 1000) fail(`not a valid font: cmap lists ${n} subtables`);
  const records = [];
  for (let i = 0; i < n; i++) {
    const o = 4 + 8 * i;
    const offset = t.u32(o + 4);
    records.push({ platform: t.u16(o), encoding: t.u16(o + 2), offset, format: t.u16(offset) });
  }
  for (const [platform, encoding, formats] of PREFERENCE) {
    const r = records.find((x) => x.platform === platform && x.encoding === encoding && formats.includes(x.format));
    if (r) return lookup(t, r, numGlyphs);
  }
  const any = records.find((x) => [0, 4, 6, 12].includes(x.format));
  if (any) return lookup(t, any, numGlyphs);
  fail('unsupported font: no Unicode character map (cmap format 4 or 12)');
}

function lookup(t, r, numGlyphs) {
  const o = r.offset;
  const symbol = r.platform === 3 && r.encoding === 0;
  const clamp = (g) => (g < numGlyphs ? g : 0);
  let find;
  if (r.format === 4) find = format4(t, o);
  else if (r.format === 12) find = format12(t, o);
  else if (r.format === 0) { t.need(o + 6, 256); find = (c) => (c < 256 ? t.u8(o + 6 + c) : 0); }
  else {
    const first = t.u16(o + 6), count = t.u16(o + 8);
    t.need(o + 10, 2 * count);
    find = (c) => (c >= first && c < first + count ? t.u16(o + 10 + 2 * (c - first)) : 0);
  }
  // Symbol fonts map their characters to U+F000 + code: plain ASCII finds them there too.
  return symbol ? (c) => clamp(find(c) || (c < 256 ? find(0xf000 + c) : 0)) : (c) => clamp(find(c));
}

function format4(t, o) {
  const segX2 = t.u16(o + 6), seg = segX2 >> 1;
  const ends = o + 14, starts = ends + segX2 + 2, deltas = starts + segX2, ranges = deltas + segX2;
  t.need(ends, 4 * segX2 + 2);
  return (c) => {
    if (c > 0xffff) return 0;
    let lo = 0, hi = seg - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (t.u16(ends + 2 * mid) < c) lo = mid + 1; else hi = mid;
    }
    if (seg === 0 || t.u16(ends + 2 * lo) < c) return 0;
    const start = t.u16(starts + 2 * lo);
    if (c < start) return 0;
    const delta = t.u16(deltas + 2 * lo), range = t.u16(ranges + 2 * lo);
    if (range === 0) return (c + delta) & 0xffff;
    const at = ranges + 2 * lo + range + 2 * (c - start);
    if (at + 2 > t.length) return 0;
    const g = t.u16(at);
    return g === 0 ? 0 : (g + delta) & 0xffff;
  };
}

function format12(t, o) {
  const n = t.u32(o + 12);
  t.need(o + 16, 12 * n);
  return (c) => {
    let lo = 0, hi = n - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >>> 1, g = o + 16 + 12 * mid;
      if (t.u32(g + 4) < c) lo = mid + 1;
      else if (t.u32(g) > c) hi = mid - 1;
      else return t.u32(g + 8) + (c - t.u32(g));
    }
    return 0;
  };
}
