// parseFont: font file bytes -> a font object. TrueType and OpenType (glyf or CFF outlines), the
// first font of a .ttc, and WOFF 1. sfnt data is parsed synchronously; WOFF tables must be
// inflated by DecompressionStream, which is asynchronous, so for WOFF parseFont returns a Promise
// of the same object: callers that take any file write `await parseFont(buffer)` (or use
// loadFont, always async). Opening reads only the headers; outlines and kerning are read on first
// use, one glyph at a time, and kept.
//
// font: { unitsPerEm, ascender, descender, lineGap, numGlyphs, familyName, outlines: 'truetype' |
//         'cff', glyphIndex(char), glyph(index), glyphFor(char), hasChar(char), kerning(a, b) }
// glyph: { index, advance, curves, contours, template, missing } in font units, y up: curves are
//         closed Bezier curves (outline.js), contours the exact segments they come from.
import { fail, FontError } from './reader.js';
import { sniff, sfntTables, ttcTables, woffTables } from './sfnt.js';
import { parseCmap } from './cmap.js';
import { makeGlyf } from './glyf.js';
import { parseCff } from './cff.js';
import { makeKerning } from './kerning.js';
import { compileContours, placeTemplate } from './outline.js';

export { FontError };

/** The font in `data` (ArrayBuffer or typed array): the font, or a Promise of it for WOFF. */
export function parseFont(data) {
  const bytes = toBytes(data);
  const kind = sniff(bytes);
  if (kind === 'woff') return woffTables(bytes).then((d) => build(d.tables));
  return build((kind === 'ttc' ? ttcTables(bytes) : sfntTables(bytes)).tables);
}

/** Always a Promise of the font. */
export async function loadFont(data) { return parseFont(data); }

function toBytes(data) {
  if (data instanceof ArrayBuffer) return new Uint8Array(data);
  if (ArrayBuffer.isView(data)) return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  if (data && typeof data.byteLength === 'number' && typeof data.slice === 'function') return new Uint8Array(data);
  throw new TypeError('parseFont expects an ArrayBuffer or a typed array of the font file');
}

function required(tables, tag) {
  return tables.get(tag) ?? fail(`not a valid font: no ${tag.trim()} table`);
}

function build(tables) {
  const head = required(tables, 'head'), hhea = required(tables, 'hhea'), maxp = required(tables, 'maxp');
  if (head.u32(12) !== 0x5f0f3cf5) fail('not a valid font: the head table has a wrong magic number');
  const unitsPerEm = head.u16(18);
  if (unitsPerEm < 16 || unitsPerEm > 16384) fail(`not a valid font: ${unitsPerEm} units per em`);
  let numGlyphs = maxp.u16(4);
  const nMetrics = hhea.u16(34);
  const hmtx = required(tables, 'hmtx');
  if (nMetrics < 1 || nMetrics > numGlyphs) fail(`not a valid font: hhea lists ${nMetrics} metrics for ${numGlyphs} glyphs`);
  hmtx.need(0, 4 * nMetrics);
  const advanceOf = (g) => hmtx.u16(4 * Math.min(g, nMetrics - 1));

  let outlines, contoursOf, pointsOf = null;
  if (tables.has('glyf')) {
    const glyf = makeGlyf(tables.get('glyf'), required(tables, 'loca'), head.i16(50), numGlyphs);
    outlines = 'truetype';
    contoursOf = glyf.contours;
    pointsOf = glyf.points;
  } else if (tables.has('CFF ')) {
    const cff = parseCff(tables.get('CFF '));
    numGlyphs = Math.min(numGlyphs, cff.numGlyphs);
    outlines = 'cff';
    contoursOf = cff.contours;
  } else if (tables.has('CFF2')) fail('unsupported font: CFF2 (variable OpenType) outlines');
  else fail('unsupported font: no glyf or CFF outlines (a bitmap or colour-only font?)');

  const cmap = parseCmap(required(tables, 'cmap'), numGlyphs);
  let kern; // undefined until first asked: null when the font has no kerning
  const kernFn = () => {
    if (kern === undefined) kern = makeKerning(tables.get('GPOS'), tables.get('kern'));
    return kern;
  };
  const glyphs = new Map();
  const glyphIndex = (char) => {
    const code = typeof char === 'number' ? char : String(char).codePointAt(0);
    return code === undefined ? 0 : cmap(code);
  };
  const glyph = (g) => {
    let out = glyphs.get(g);
    if (!out) {
      if (!(g >= 0 && g < numGlyphs)) throw new RangeError(`no glyph ${g} in this font (it has ${numGlyphs})`);
      const contours = contoursOf(g), template = compileContours(contours);
      out = { index: g, advance: advanceOf(g), contours, template, missing: g === 0 };
      let curves = null; // font-unit curves, made when asked for (layout places the template)
      Object.defineProperty(out, 'curves', { enumerable: true, get: () => (curves ??= placeTemplate(template)) });
      glyphs.set(g, out);
    }
    return out;
  };
  const os2 = tables.get('OS/2');
  return {
    outlines,
    unitsPerEm,
    ascender: hhea.i16(4),
    descender: hhea.i16(6),
    lineGap: hhea.i16(8),
    capHeight: os2 && os2.length >= 90 && os2.u16(0) >= 2 ? os2.i16(88) : null,
    numGlyphs,
    familyName: familyName(tables.get('name')),
    glyphIndex,
    glyph,
    glyphFor: (char) => glyph(glyphIndex(char)),
    hasChar: (char) => glyphIndex(char) !== 0,
    /** Raw TrueType points of glyph g ({ xs, ys, on } per contour), null for CFF fonts. */
    points: pointsOf,
    /** Pair kerning in font units; a and b are characters or glyph indices. */
    kerning(a, b) {
      const k = kernFn();
      if (!k) return 0;
      return k(typeof a === 'number' ? a : glyphIndex(a), typeof b === 'number' ? b : glyphIndex(b));
    },
    get hasKerning() { return kernFn() !== null; },
  };
}

/** The family name (name ID 16, else 1), or ''. */
function familyName(t) {
  if (!t) return '';
  try {
    const n = t.u16(2), strings = t.u16(4);
    let best = null;
    for (let i = 0; i < n; i++) {
      const r = 6 + 12 * i;
      const platform = t.u16(r), encoding = t.u16(r + 2), id = t.u16(r + 6);
      if (id !== 1 && id !== 16) continue;
      const unicode = platform === 0 || (platform === 3 && (encoding === 1 || encoding === 10));
      if (!unicode && platform !== 1) continue;
      const score = (id === 16 ? 2 : 0) + (unicode ? 1 : 0);
      if (!best || score > best.score) best = { score, unicode, length: t.u16(r + 8), offset: strings + t.u16(r + 10) };
    }
    if (!best) return '';
    const s = t.slice(best.offset, best.length);
    let text = '';
    if (best.unicode) for (let i = 0; i + 1 < s.length; i += 2) text += String.fromCharCode(s.u16(i));
    else for (let i = 0; i < s.length; i++) text += String.fromCharCode(s.u8(i));
    return text.slice(0, 200);
  } catch (err) {
    if (err instanceof FontError) return '';
    throw err;
  }
}

