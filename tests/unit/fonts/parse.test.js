// parseFont against opentype.js on three real fonts (TrueType, CFF, WOFF): metrics, glyph counts,
// advances, contours and their points, kerning pairs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseFont, loadFont } from '../../../src/fonts/index.js';
import { open, otKerning, bytesOf, subpaths } from './oracle.js';

const NAMES = ['dejavu', 'nimbus', 'fira'];
const CHARS = [...'oA8gé', ...'AVTowkxyz019&@?ßÅñ'];
const PRINTABLE = Array.from({ length: 95 }, (_, i) => String.fromCharCode(32 + i));

for (const name of NAMES) {
  test(`${name}: unitsPerEm, ascender, descender, glyph count as opentype.js reads them`, async () => {
    const { font, ot } = await open(name);
    assert.equal(font.unitsPerEm, ot.unitsPerEm);
    assert.equal(font.ascender, ot.ascender);
    assert.equal(font.descender, ot.descender);
    assert.equal(font.numGlyphs, ot.numGlyphs);
    assert.equal(font.familyName, ot.names.fontFamily?.en ?? ot.names.windows?.fontFamily?.en);
  });

  test(`${name}: glyph indices and advances of every printable ASCII character and more`, async () => {
    const { font, ot } = await open(name);
    for (const ch of [...PRINTABLE, ...CHARS]) {
      const og = ot.charToGlyph(ch);
      assert.equal(font.glyphIndex(ch), og.index, `index of ${ch}`);
      assert.equal(font.glyphFor(ch).advance, og.advanceWidth, `advance of ${ch}`);
    }
    assert.equal(font.hasChar('\u{E123}'), false);
    assert.equal(font.glyphFor('\u{E123}').missing, true);
  });

  test(`${name}: contours of o, A, 8, g, é and more match opentype.js, point for point`, async () => {
    const { font, ot } = await open(name);
    for (const ch of CHARS) {
      if (!font.hasChar(ch)) continue;
      const og = ot.charToGlyph(ch);
      const ours = font.glyphFor(ch).curves;
      const theirs = subpaths(og.path.commands);
      assert.equal(ours.length, theirs.length, `contour count of ${ch}`);
      ours.forEach((curve, i) => {
        // Every segment of ours is a segment of theirs, with the same end points; lines are
        // lines, TrueType quadratics are the same curve (tests/unit/fonts/quadratic.test.js).
        // opentype.js may start a TrueType contour elsewhere on the loop: compare from its start.
        const segs = theirs[i];
        assert.equal(curve.keys.length, segs.length, `segments of contour ${i} of ${ch}`);
        const shift = curve.keys.findIndex((k) => k.p[0] === segs[0].x0 && k.p[1] === segs[0].y0);
        assert.ok(shift >= 0, `contour ${i} of ${ch} starts at a key`);
        const keys = [...curve.keys.slice(shift), ...curve.keys.slice(0, shift)];
        keys.forEach((k, j) => {
          const s = segs[j];
          assert.deepEqual(k.p, [s.x0, s.y0], `key ${j} of contour ${i} of ${ch}`);
          const next = keys[(j + 1) % keys.length];
          assert.deepEqual(next.p, [s.x, s.y]);
          if (s.type === 'C') { // CFF: control points taken as they are
            assert.deepEqual(k.out, [s.x1, s.y1]);
            assert.deepEqual(next.in, [s.x2, s.y2]);
          }
          if (s.type === 'L') { assert.deepEqual(k.out, k.p); assert.deepEqual(next.in, next.p); }
        });
      });
    }
  });
}

test('TrueType: on-curve points are keys, and the other keys are midpoints of two off-curve points', async () => {
  for (const name of ['dejavu', 'fira']) {
    const { font, ot } = await open(name);
    for (const ch of CHARS) {
      if (!font.hasChar(ch)) continue;
      const contours = ot.charToGlyph(ch).getContours();
      const curves = font.glyphFor(ch).curves;
      assert.equal(curves.length, contours.length, `${name} ${ch}`);
      contours.forEach((pts, i) => {
        const expected = [];
        pts.forEach((p, j) => {
          const q = pts[(j + 1) % pts.length];
          if (p.onCurve) expected.push([p.x, p.y]);
          if (!p.onCurve && !q.onCurve) expected.push([(p.x + q.x) / 2, (p.y + q.y) / 2]);
        });
        const keys = curves[i].keys.map((k) => k.p);
        const asText = (list) => list.map((p) => p.join(',')).sort();
        // Same points (keys drop repeated points, which draw nothing).
        assert.deepEqual([...new Set(asText(keys))], [...new Set(asText(expected))], `${name} ${ch} contour ${i}`);
      });
    }
  }
});

test('composite glyphs (é, ñ, ç, Ǻ in DejaVu; é in Fira) come out as their components placed', async () => {
  for (const [name, chars] of [['dejavu', 'éñçǺ'], ['fira', 'é']]) {
  const { font, ot } = await open(name);
  for (const ch of chars) {
    const og = ot.charToGlyph(ch);
    void og.path; // opentype.js reads a glyph's outline (and isComposite) on first use
    assert.ok(og.isComposite, `${ch} is composite in DejaVu Sans`);
    const curves = font.glyphFor(ch).curves;
    assert.equal(curves.length, og.getContours().length);
    const on = og.points.filter((p) => p.onCurve).map((p) => `${p.x},${p.y}`);
    const keys = new Set(curves.flatMap((c) => c.keys.map((k) => k.p.join(','))));
    for (const p of on) assert.ok(keys.has(p), `${ch}: on-curve point ${p} is a key`);
  }
  }
});

// opentype.js 2.0 reads no GPOS extension lookups (type 9), and Fira's kerning is all behind
// them: its pairs were read with fontTools 4 instead (the latn 'kern' lookups, first matching
// subtable of each, summed), every non-zero pair of SAMPLE.
const FIRA = Object.fromEntries('AV-14 AT-50 AY-49 A.4 A,4 VA-14 Vo-25 Va-40 Ve-25 V.-50 V,-50 Vy-10 Vv-10 Vr-10 TA-50 To-55 Ta-50 Te-55 T.-60 T,-60 Ty-40 Tv-40 Tr-30 Wo-10 Wa-30 We-10 W.-30 W,-30 Wr-5 YA-49 Yo-59 Ya-79 Ye-59 Y.-89 Y,-89 Yy-50 Yv-50 Yr-49 oa-10 o.-10 o,-10 oy-4 ov-4 aa-5 ay-15 av-15 ea-10 e.-10 e,-10 ey-4 ev-4 LV-78 LT-83 LW-40 LY-90 Lo-25 La-10 Le-25 Ly-69 Lv-69 Lr-10 PA-60 PV-20 PT-25 PW-10 PY-37 Po-30 Pa-55 Pe-30 P.-120 P,-120 Py-5 Pv-5 Pr-20 .A4 .V-50 .T-60 .W-30 .Y-89 .o-10 .e-10 .y-40 .v-40 ,A4 ,V-50 ,T-60 ,W-30 ,Y-89 ,o-10 ,e-10 ,y-40 ,v-40 yo-4 ya-16 ye-4 y.-40 y,-40 vo-4 va-16 ve-4 v.-40 v,-40 ro-30 ra-35 re-30 r.-80 r,-80'.split(' ').map((s) => [s.slice(0, 2), Number(s.slice(2))]));
const SAMPLE = 'AVTWYoaeLP.,yvr';

test('Fira (WOFF, kerning through extension lookups): every pair of a Latin sample as fontTools reads it', async () => {
  const { font } = await open('fira');
  for (const a of SAMPLE) for (const b of SAMPLE) assert.equal(font.kerning(a, b), FIRA[a + b] ?? 0, `${a}${b}`);
});

test('kerning pairs AV, To and every pair of a Latin sample equal opentype.js', async () => {
  for (const name of ['dejavu', 'nimbus']) {
    const { font, ot } = await open(name);
    assert.notEqual(font.kerning('A', 'V'), 0, `${name} kerns AV`);
    assert.ok(font.kerning('T', 'o') < 0, `${name} kerns To`);
    for (const a of SAMPLE) for (const b of SAMPLE) {
      assert.equal(font.kerning(a, b), otKerning(ot, a, b), `${name} ${a}${b}`);
    }
  }
});

test('DejaVu also has a kern table: its pairs are what GPOS says for Latin', async () => {
  const { ot, font } = await open('dejavu');
  for (const [a, b] of [['A', 'V'], ['T', 'o'], ['L', 'T'], ['V', 'a']]) {
    assert.equal(font.kerning(a, b), ot.kerningPairs[`${ot.charToGlyph(a).index},${ot.charToGlyph(b).index}`] ?? 0);
  }
});

test('sfnt fonts parse synchronously, WOFF through a Promise; loadFont is always a Promise', async () => {
  const ttf = parseFont(bytesOf('dejavu'));
  assert.equal(typeof ttf.glyphFor, 'function');
  const woff = parseFont(bytesOf('fira'));
  assert.ok(woff instanceof Promise);
  assert.equal((await woff).unitsPerEm, 1000);
  const otf = loadFont(new Uint8Array(bytesOf('nimbus')));
  assert.ok(otf instanceof Promise);
  assert.equal((await otf).outlines, 'cff');
});

test('a composite with a scaled component (ď in DejaVu Sans Mono Bold): the points opentype.js places', async () => {
  const { font, ot } = await open('DejaVuSansMono-Bold-subset.ttf');
  const og = ot.charToGlyph('ď');
  void og.path;
  assert.ok(og.isComposite);
  assert.ok(og.components.some((c) => c.xScale !== 1 || c.yScale !== 1), 'a component is scaled');
  const curves = font.glyphFor('ď').curves, contours = og.getContours();
  assert.equal(curves.length, contours.length);
  contours.forEach((pts, i) => {
    const keys = curves[i].keys.map((k) => k.p);
    for (const p of pts.filter((q) => q.onCurve)) {
      assert.ok(keys.some((k) => Math.abs(k[0] - p.x) < 1e-9 && Math.abs(k[1] - p.y) < 1e-9), `on-curve point ${p.x},${p.y} of contour ${i}`);
    }
  });
});

test('a composite placed by matching points: the accent\'s point lands on the base\'s point', async () => {
  const { ot } = await open('dejavu');
  const b = new Uint8Array(bytesOf('dejavu'));
  const dv = new DataView(b.buffer);
  const tables = {};
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    tables[String.fromCharCode(...b.slice(o, o + 4))] = dv.getUint32(o + 8);
  }
  const g = ot.charToGlyph('é').index;
  const long = dv.getInt16(tables.head + 50) === 1;
  const at = tables.glyf + (long ? dv.getUint32(tables.loca + 4 * g) : 2 * dv.getUint16(tables.loca + 2 * g));
  // The first component (e), then the second (acute): make the second one match points
  // (ARGS_ARE_XY_VALUES cleared): its point 2 lands on the glyph's point 5 so far (e's).
  let o = at + 10;
  const f1 = dv.getUint16(o);
  assert.equal(f1 & 0xc8, 0, 'the first component has no transform');
  o += 4 + (f1 & 1 ? 4 : 2);
  const f2 = dv.getUint16(o), accent = dv.getUint16(o + 2);
  dv.setUint16(o, f2 & ~2);
  if (f2 & 1) { dv.setUint16(o + 4, 5); dv.setUint16(o + 6, 2); } else { b[o + 4] = 5; b[o + 5] = 2; }
  const font = parseFont(b);
  const base = ot.charToGlyph('e'), acute = ot.glyphs.get(accent);
  void base.path; void acute.path;
  const p = base.points[5], q = acute.points[2];
  const expected = acute.points.filter((r) => r.onCurve).map((r) => [r.x + p.x - q.x, r.y + p.y - q.y].join(','));
  const keys = new Set(font.glyphFor('é').curves.flatMap((c) => c.keys.map((k) => k.p.join(','))));
  for (const e of expected) assert.ok(keys.has(e), `accent point ${e} placed by matching`);
  const raw = font.points(g);
  const flat = raw.flatMap((c) => Array.from(c.xs, (x, i) => [x, c.ys[i]]));
  assert.deepEqual(flat[base.points.length + 2], [p.x, p.y], 'point 2 of the accent is point 5 of the base');
});
