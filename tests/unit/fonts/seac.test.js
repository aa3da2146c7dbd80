// The accented-character form of CFF endchar (seac: [width] adx ady bchar achar endchar): the
// base glyph plus the accent moved by (adx, ady), base and accent found through StandardEncoding
// and the font's charset. Nimbus Sans draws its accented letters itself, so a copy has the
// charstring of "é" rewritten in that form; the expected outline is opentype.js's "e" plus its
// "acute" moved.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseFont } from '../../../src/fonts/index.js';
import { readIndex, readDict, standardSid } from '../../../src/fonts/cff.js';
import { table } from '../../../src/fonts/reader.js';
import { open, bytesOf, subpaths } from './oracle.js';

// Type 2 operands, shortest form: one byte for -107..107, two for 108..1131 and -1131..-108.
const num = (v) => (Math.abs(v) <= 107 ? [v + 139] : v > 0 ? [247 + ((v - 108) >> 8), (v - 108) & 0xff] : [251 + ((-v - 108) >> 8), (-v - 108) & 0xff]);

test('seac: é drawn as e plus acute at (adx, ady), with a width before the arguments', async () => {
  const { ot } = await open('nimbus');
  const b = new Uint8Array(bytesOf('nimbus'));
  const dv = new DataView(b.buffer);
  let at = 0, len = 0;
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    if (String.fromCharCode(...b.slice(o, o + 4)) === 'CFF ') { at = dv.getUint32(o + 8); len = dv.getUint32(o + 12); }
  }
  const t = table(b, at, len, 'CFF');
  const names = readIndex(t, t.u8(2)), tops = readIndex(t, names.next);
  const cs = readIndex(t, readDict(t, tops.start(0), tops.end(0)).get(17)[0]);
  const eacute = ot.charToGlyph('é').index;
  const adx = 37, ady = -12;
  // width, adx, ady, bchar ("e" = 101), achar ("acute" = 194 in StandardEncoding), endchar
  const seac = [...num(556), ...num(adx), ...num(ady), ...num(101), ...num(194), 14];
  assert.ok(cs.end(eacute) - cs.start(eacute) >= seac.length);
  assert.equal(standardSid(194), 125);
  b.set(seac, at + cs.start(eacute));
  const font = parseFont(b);
  const curves = font.glyphFor('é').curves;
  const e = subpaths(ot.charToGlyph('e').path.commands);
  const acute = subpaths(ot.charToGlyph('\u00b4').path.commands); // U+00B4 is the glyph "acute"
  assert.equal(curves.length, e.length + acute.length);
  const expected = [...e, ...acute.map((segs) => segs.map((s) => ({ ...s, x0: s.x0 + adx, y0: s.y0 + ady, x: s.x + adx, y: s.y + ady })))];
  curves.forEach((c, i) => {
    assert.equal(c.keys.length, expected[i].length, `contour ${i}`);
    c.keys.forEach((k, j) => assert.deepEqual(k.p, [expected[i][j].x0, expected[i][j].y0], `contour ${i} key ${j}`));
  });
});
