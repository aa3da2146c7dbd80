// The text and opentype.js's layout for the font benchmark (bench/fonts.bench.js and its workers).
import opentype from 'opentype.js';

const PANGRAM = 'The quick brown fox jumps over the lazy dog. AVATAR Today, WAVE 0123456789! ';
export const TEXT = PANGRAM.repeat(Math.ceil(1000 / PANGRAM.length)).slice(0, 1000);

/** opentype.js's Font.getPath loop (forEachGlyph) without GSUB: one Path of the text. */
export function otPath(font, text, size) {
  const path = new opentype.Path(), scale = size / font.unitsPerEm;
  const lookups = font.tables.gpos ? font.position.getKerningTables('latn') : null;
  const glyphs = [...text].map((ch) => font.charToGlyph(ch));
  let x = 0;
  for (let i = 0; i < glyphs.length; i++) {
    const g = glyphs[i];
    path.extend(g.getPath(x, 0, size));
    x += g.advanceWidth * scale;
    if (i + 1 < glyphs.length) {
      x += (lookups && lookups.length ? font.position.getKerningValue(lookups, g.index, glyphs[i + 1].index) : font.getKerningValue(g, glyphs[i + 1])) * scale;
    }
  }
  return path;
}

/** opentype.js's own getPath (kerning, no GSUB features), or the loop above where it throws. */
export function otLayout(font) {
  try {
    font.getPath('AVTo', 0, 0, 72, { kerning: true, features: [] });
    return { name: 'getPath', run: (f) => f.getPath(TEXT, 0, 0, 72, { kerning: true, features: [] }) };
  } catch {
    return { name: 'getPath loop without GSUB', run: (f) => otPath(f, TEXT, 72) };
  }
}
