// Text -> document curves: glyphs side by side by advance width plus pair kerning, scaled by
// size / unitsPerEm, y flipped to the document's (y down) with the baseline at y; '\n' starts a
// new line (ascender - descender + lineGap below). Each glyph's curves are closed Bezier curves
// (outline.js) in document coordinates; fill them together with the nonzero rule so counters
// are holes.
import { LIMITS } from '../limits.js';
import { placeTemplate } from './outline.js';

/**
 * [{ char, index, missing, x, y, advance, curves }] for every character of `text` (x, y: the
 * glyph's origin on the baseline; advance in document units). Whitespace and missing glyphs have
 * their place (missing ones draw the font's .notdef box, as browsers do, only with
 * `notdef: true`; otherwise no curves).
 */
export function textToGlyphs(font, text, { size = 72, x = 0, y = 0, kerning = true, notdef = false } = {}) {
  if (!(Number.isFinite(size) && size > 0)) throw new RangeError(`size must be a positive number, not ${size}`);
  if (!Number.isFinite(x) || !Number.isFinite(y)) throw new RangeError('x and y must be finite numbers');
  const scale = size / font.unitsPerEm;
  const lineStep = (font.ascender - font.descender + font.lineGap) * scale;
  const out = [];
  let penX = x, penY = y, prev = -1;
  for (const char of String(text)) {
    if (char === '\n') { penX = x; penY += lineStep; prev = -1; continue; }
    if (char === '\r') continue;
    const index = font.glyphIndex(char);
    const g = font.glyph(index);
    if (kerning && prev >= 0) penX += font.kerning(prev, index) * scale;
    const draw = index !== 0 || notdef;
    let curves = NONE;
    if (draw && g.template.contours.length) {
      checkBounds(g.template, scale, penX, penY);
      curves = placeTemplate(g.template, scale, -scale, penX, penY);
    }
    out.push({ char, index, missing: index === 0 && !isSpace(char), x: penX, y: penY, advance: g.advance * scale, curves });
    penX += g.advance * scale;
    prev = index;
  }
  return out;
}

/** The curves of textToGlyphs, flat, in text order. */
export function textToCurves(font, text, options) {
  const out = [];
  for (const g of textToGlyphs(font, text, options)) for (const c of g.curves) out.push(c);
  return out;
}

const NONE = Object.freeze([]);
const isSpace = (char) => /\s/.test(char);

// Every point of a template lies in its bounds, so the bounds decide the 1e9 limit of restore().
function checkBounds(t, scale, x, y) {
  const m = LIMITS.maxMagnitude;
  const xs = [x + t.min[0] * scale, x + t.max[0] * scale], ys = [y - t.min[1] * scale, y - t.max[1] * scale];
  for (const v of [...xs, ...ys]) {
    if (!(v <= m && v >= -m)) throw new RangeError(`the text is too large: a point lies beyond ${m} (use a smaller size or position)`);
  }
}
