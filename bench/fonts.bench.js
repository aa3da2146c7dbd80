// Font benchmark (npm run bench:fonts): parseFont and laying out 1,000 characters, against
// opentype.js on the same fonts in one run (issue 9, "Performance": at least as fast).
//  - parse: the file bytes to a font object that can answer for any glyph (opentype.js also in
//    its lowMemory mode, which, like ours, reads glyphs on demand).
//  - layout 1,000 characters, warm: a font already used once; ours textToCurves (document
//    curves: Bezier keys, y down), opentype.js the loop of its Font.getPath without the GSUB step
//    (getPath itself throws on DejaVu: its ccmp lookup type 6.2 is unsupported): charToGlyph,
//    Glyph.getPath at the pen, kerning from its Latin GPOS lookups (or kern pairs), one Path.
//  - cold: parse, then lay out the 1,000 characters once: what "Import font" does.
import { readFileSync } from 'node:fs';
import opentype from 'opentype.js';
import { parseFont, textToCurves } from '../src/fonts/index.js';
import { compare, fmtTime, table, sink, sinkReport, REPS } from './harness.js';

const FONTS = [['DejaVu Sans (TrueType, 760 KB)', 'DejaVuSans.ttf'], ['Nimbus Sans (CFF, 82 KB)', 'NimbusSans-Regular.otf']];
const PANGRAM = 'The quick brown fox jumps over the lazy dog. AVATAR Today, WAVE 0123456789! ';
const TEXT = PANGRAM.repeat(Math.ceil(1000 / PANGRAM.length)).slice(0, 1000);

/** opentype.js's Font.getPath loop (forEachGlyph) without GSUB: one Path of the text. */
function otPath(font, text, size) {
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

const bytesOf = (file) => {
  const b = readFileSync(new URL(`../tests/fixtures/fonts/${file}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
};
const count = (curves) => curves.reduce((n, c) => n + c.keys.length, 0);

const rows = [];
for (const [label, file] of FONTS) {
  const bytes = bytesOf(file);
  const parse = compare({
    ours: { run: () => { sink(parseFont(bytes).numGlyphs); return 1; } },
    opentype: { run: () => { sink(opentype.parse(bytes).numGlyphs); return 1; } },
    lowMemory: { run: () => { sink(opentype.parse(bytes, { lowMemory: true }).numGlyphs); return 1; } },
  });
  rows.push([label, 'parse', fmtTime(parse.ours), fmtTime(parse.opentype), (parse.opentype / parse.ours).toFixed(1) + 'x', fmtTime(parse.lowMemory), (parse.lowMemory / parse.ours).toFixed(1) + 'x']);

  const ours = parseFont(bytes), ot = opentype.parse(bytes), otLow = opentype.parse(bytes, { lowMemory: true });
  // Warm: both sides' code optimised by the JIT (a few layouts are not enough for that).
  for (let i = 0; i < 40; i++) {
    sink(count(textToCurves(ours, TEXT, { size: 72 })));
    sink(otPath(ot, TEXT, 72).commands.length);
    sink(otPath(otLow, TEXT, 72).commands.length);
  }
  const warm = compare({
    ours: { run: () => { sink(count(textToCurves(ours, TEXT, { size: 72 }))); return 1; } },
    opentype: { run: () => { sink(otPath(ot, TEXT, 72).commands.length); return 1; } },
    lowMemory: { run: () => { sink(otPath(otLow, TEXT, 72).commands.length); return 1; } },
  });
  rows.push([label, 'layout 1,000 characters (warm)', fmtTime(warm.ours), fmtTime(warm.opentype), (warm.opentype / warm.ours).toFixed(1) + 'x', fmtTime(warm.lowMemory), (warm.lowMemory / warm.ours).toFixed(1) + 'x']);

  const cold = compare({
    ours: { run: () => { sink(count(textToCurves(parseFont(bytes), TEXT, { size: 72 }))); return 1; } },
    opentype: { run: () => { sink(otPath(opentype.parse(bytes), TEXT, 72).commands.length); return 1; } },
    lowMemory: { run: () => { sink(otPath(opentype.parse(bytes, { lowMemory: true }), TEXT, 72).commands.length); return 1; } },
  }, Math.max(5, REPS >> 1));
  rows.push([label, 'parse + first layout of 1,000 (cold)', fmtTime(cold.ours), fmtTime(cold.opentype), (cold.opentype / cold.ours).toFixed(1) + 'x', fmtTime(cold.lowMemory), (cold.lowMemory / cold.ours).toFixed(1) + 'x']);
}

console.log(`Fonts: medians of ${REPS} runs (ratio = opentype.js time / ours; above 1 means ours is faster). Node ${process.version}.\n`);
console.log(table(['font', 'work', 'ours', 'opentype.js', 'ratio', 'opentype.js lowMemory', 'ratio'], rows));
console.log(`\n(sink: ${sinkReport()})`);
