// A CID-keyed CFF font (FDArray + FDSelect, each font DICT with its own Private DICT): a subset of
// Noto Sans CJK JP. Outlines and advances against opentype.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, subpaths } from './oracle.js';

test('CID-keyed CFF: every glyph of 永字八法漢字AVTo has the outline and advance opentype.js reads', async () => {
  const { font, ot } = await open('NotoSansCJKjp-subset.otf');
  assert.equal(font.outlines, 'cff');
  assert.equal(font.numGlyphs, ot.numGlyphs);
  assert.equal(font.familyName, 'Noto Sans CJK JP');
  let segments = 0;
  for (const ch of '永字八法漢字AVTo') {
    const og = ot.charToGlyph(ch);
    assert.ok(og.index > 0, `${ch} is in the subset`);
    assert.equal(font.glyphIndex(ch), og.index);
    assert.equal(font.glyphFor(ch).advance, og.advanceWidth);
    const ours = font.glyphFor(ch).curves, theirs = subpaths(og.path.commands);
    assert.equal(ours.length, theirs.length, `contours of ${ch}`);
    ours.forEach((curve, i) => {
      assert.equal(curve.keys.length, theirs[i].length, `${ch} contour ${i}`);
      curve.keys.forEach((k, j) => {
        const s = theirs[i][j], next = curve.keys[(j + 1) % curve.keys.length];
        assert.deepEqual(k.p, [s.x0, s.y0]);
        assert.deepEqual(next.p, [s.x, s.y]);
        if (s.type === 'C') { assert.deepEqual(k.out, [s.x1, s.y1]); assert.deepEqual(next.in, [s.x2, s.y2]); }
        segments++;
      });
    });
  }
  assert.ok(segments > 100);
});
