// The fallbacks: the 'kern' table where a font has no GPOS, and a Macintosh cmap (format 6) where
// it has no Unicode one. DejaVu Sans has both kinds; its other tables are hidden by renaming
// their tags (or platform IDs) in a copy, and the answers are compared with opentype.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseFont } from '../../../src/fonts/index.js';
import { open, bytesOf } from './oracle.js';

function directory(b) {
  const dv = new DataView(b.buffer), out = {};
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    out[String.fromCharCode(...b.slice(o, o + 4))] = { entry: o, offset: dv.getUint32(o + 8) };
  }
  return out;
}

test('without GPOS, kerning comes from the kern table (format 0): the pairs opentype.js reads', async () => {
  const { ot } = await open('dejavu');
  const b = new Uint8Array(bytesOf('dejavu'));
  b.set([88, 80, 79, 83], directory(b).GPOS.entry); // "XPOS": no longer a GPOS table
  const font = parseFont(b);
  let kerned = 0;
  for (const a of 'AVTWYLPoaey.,') for (const c of 'AVTWYLPoaey.,') {
    const k = ot.kerningPairs[`${ot.charToGlyph(a).index},${ot.charToGlyph(c).index}`] ?? 0;
    assert.equal(font.kerning(a, c), k, `${a}${c}`);
    if (k) kerned++;
  }
  assert.ok(kerned > 20, `${kerned} kerned pairs`);
});

test('with only the Macintosh cmap (format 6), ASCII maps to the glyphs opentype.js finds', async () => {
  const { ot } = await open('dejavu');
  const b = new Uint8Array(bytesOf('dejavu'));
  const dv = new DataView(b.buffer), cmap = directory(b).cmap.offset;
  for (let i = 0; i < dv.getUint16(cmap + 2); i++) {
    const r = cmap + 4 + 8 * i;
    if (dv.getUint16(r) !== 1) dv.setUint16(r, 7); // platform 7: not one we read
  }
  const font = parseFont(b);
  for (let c = 32; c < 127; c++) assert.equal(font.glyphIndex(String.fromCharCode(c)), ot.charToGlyph(String.fromCharCode(c)).index);
  assert.equal(font.glyphIndex('\u2603'), 0, 'beyond the Mac table: missing');
});
