// textToGlyphs / textToCurves: positions by advance and kerning as opentype.js lays them out,
// y flipped (baseline at y), scaled by size / unitsPerEm; every curve passes restore().
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { textToGlyphs, textToCurves } from '../../../src/fonts/index.js';
import { restore } from '../../../src/doc/restore.js';
import { open, otKerning } from './oracle.js';

const TEXT = 'AVATAR Today, Wolves & 8 owls.';

for (const [name, script] of [['dejavu', 'latn'], ['nimbus', undefined]]) {
  test(`${name}: glyph origins equal opentype.js's layout with kerning (no ligatures)`, async () => {
    const { font, ot } = await open(name);
    const theirs = [];
    if (script) { // opentype.js's own layout of DejaVu stops in its ccmp feature: add up its advances and kerning
      let x = 30;
      const chars = [...TEXT];
      chars.forEach((ch, i) => {
        const g = ot.charToGlyph(ch);
        theirs.push([g.index, x, 200]);
        x += (g.advanceWidth + (i + 1 < chars.length ? otKerning(ot, ch, chars[i + 1]) : 0)) * 96 / ot.unitsPerEm;
      });
    } else ot.forEachGlyph(TEXT, 30, 200, 96, { kerning: true, features: [] }, (g, x, y) => theirs.push([g.index, x, y]));
    const ours = textToGlyphs(font, TEXT, { size: 96, x: 30, y: 200 });
    assert.equal(ours.length, theirs.length);
    ours.forEach((g, i) => {
      assert.equal(g.index, theirs[i][0]);
      assert.ok(Math.abs(g.x - theirs[i][1]) < 1e-9, `${g.char}: x ${g.x} vs ${theirs[i][1]}`);
      assert.equal(g.y, 200);
    });
    assert.ok(ours.some((g, i) => i > 0 && Math.abs(g.x - ours[i - 1].x - ours[i - 1].advance) > 1), 'some pair is kerned');
  });
}

test('CFF: curves in document coordinates are the glyph path opentype.js draws (y down, baseline at y)', async () => {
  const { font, ot } = await open('nimbus');
  for (const ch of 'g8&') {
    const [g] = textToGlyphs(font, ch, { size: 50, x: 10, y: 70 });
    const cmds = ot.charToGlyph(ch).getPath(10, 70, 50).commands.filter((c) => c.type === 'C');
    const ours = g.curves.flatMap((c) => c.keys.map((k, i) => [k, c.keys[(i + 1) % c.keys.length]]))
      .filter(([k, n]) => !(k.out[0] === k.p[0] && k.out[1] === k.p[1] && n.in[0] === n.p[0] && n.in[1] === n.p[1]));
    assert.equal(ours.length, cmds.length, `cubic segments of ${ch}`);
    for (const [k, n] of ours) {
      const c = cmds.find((m) => Math.abs(m.x - n.p[0]) < 1e-9 && Math.abs(m.y - n.p[1]) < 1e-9 && Math.abs(m.x1 - k.out[0]) < 1e-9);
      assert.ok(c, `${ch}: a cubic ends at ${n.p}`);
      assert.ok(Math.abs(c.y1 - k.out[1]) < 1e-9 && Math.abs(c.x2 - n.in[0]) < 1e-9 && Math.abs(c.y2 - n.in[1]) < 1e-9);
    }
  }
});

test('every curve of a long text passes restore() unchanged', async () => {
  for (const name of ['dejavu', 'nimbus', 'fira']) {
    const { font } = await open(name);
    const curves = textToCurves(font, 'The quick brown fox jumps over 13 lazy dogs! é ñ ß @ & %', { size: 120, x: -400, y: 300 });
    assert.ok(curves.length > 40);
    const doc = { format: 'spline-studio', version: 2, curves: curves.map((c, i) => ({ id: `c${i + 1}`, name: `g${i}`, ...c, hidden: false, style: { stroke: 'none', fill: '#000000', width: 0 } })) };
    const back = restore(doc);
    assert.deepEqual(back.curves, doc.curves);
    for (const c of back.curves) {
      assert.equal(c.type, 'bezier');
      assert.equal(c.closed, true);
      assert.ok(c.keys.length >= 2);
    }
  }
});

test('counters wind against their outline: "o" has two contours of opposite orientation', async () => {
  for (const name of ['dejavu', 'nimbus', 'fira']) {
    const { font } = await open(name);
    const [g] = textToGlyphs(font, 'o', { size: 100 });
    const areas = g.curves.map((c) => c.keys.reduce((a, k, i) => {
      const n = c.keys[(i + 1) % c.keys.length];
      return a + k.p[0] * n.p[1] - n.p[0] * k.p[1];
    }, 0));
    assert.equal(areas.length, 2);
    assert.ok(areas[0] * areas[1] < 0, `${name}: ${areas}`);
  }
});

test('missing characters are reported and draw nothing; spaces take their advance; \\n starts a line', async () => {
  const { font } = await open('nimbus');
  const glyphs = textToGlyphs(font, 'a \u{E123}b\nc', { size: 100, x: 0, y: 100 });
  assert.deepEqual(glyphs.map((g) => g.char), ['a', ' ', '\u{E123}', 'b', 'c']);
  assert.deepEqual(glyphs.map((g) => g.missing), [false, false, true, false, false]);
  assert.equal(glyphs[1].curves.length, 0);
  assert.equal(glyphs[2].curves.length, 0);
  assert.equal(glyphs[4].x, 0);
  assert.equal(glyphs[4].y, 100 + (font.ascender - font.descender + font.lineGap) / 10);
  assert.ok(textToGlyphs(font, '\u{E123}', { notdef: true })[0].curves.length >= 0);
});

test('sizes that would put points beyond 1e9 are refused with a message; bad sizes too', async () => {
  const { font } = await open('dejavu');
  assert.throws(() => textToCurves(font, 'W', { size: 1e10 }), /too large/);
  assert.throws(() => textToCurves(font, 'W', { size: -3 }), /size must be a positive number/);
  assert.throws(() => textToCurves(font, 'W', { size: NaN }), /size must be a positive number/);
});
