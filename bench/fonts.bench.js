// Font benchmark (npm run bench:fonts): parseFont and laying out 1,000 characters, against
// opentype.js on the same fonts in one run (issue 9, "Performance": at least as fast).
//  - parse: the file bytes to a font object that can answer for any glyph (opentype.js also in
//    its lowMemory mode, which, like ours, reads glyphs on demand). WOFF: ours awaited (tables
//    inflated by DecompressionStream), opentype.js with its own synchronous inflate.
//  - layout 1,000 characters, warm: fonts already used and the code JIT-optimised; ours
//    textToCurves (document curves: Bezier keys, y down), opentype.js its Font.getPath (kerning
//    on, no GSUB features) where it works, and where it throws (DejaVu: "substitutionType 62
//    lookupType 6 substFormat 2 is not yet supported", its ccmp feature) the same loop without
//    shaping (bench/fonts-layout.js). Each side runs in its own worker thread (own heap), timed
//    there, the runs interleaved: opentype.js's eager parse keeps ~100 MB of glyphs alive, whose
//    collection would otherwise fall on whichever side allocates next.
//  - cold: parse, then lay out the 1,000 characters once: what "Import font" does.
import { readFileSync } from 'node:fs';
import { Worker } from 'node:worker_threads';
import { once } from 'node:events';
import opentype from 'opentype.js';
import { parseFont, textToCurves } from '../src/fonts/index.js';
import { compare, fmtTime, table, sink, sinkReport, REPS, median } from './harness.js';
import { otLayout, TEXT } from './fonts-layout.js';

const FONTS = [['DejaVu Sans (TrueType, 760 KB)', 'DejaVuSans.ttf'], ['Nimbus Sans (CFF, 82 KB)', 'NimbusSans-Regular.otf']];

const bytesOf = (file) => {
  const b = readFileSync(new URL(`../tests/fixtures/fonts/${file}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
};
const count = (curves) => curves.reduce((n, c) => n + c.keys.length, 0);
const ratio = (theirs, ours) => `${(theirs / ours).toFixed(1)}x`;

/** Median ns of a layout per side, each side in its own worker, runs interleaved. */
async function warmLayout(file) {
  const sides = ['ours', 'opentype', 'lowMemory'];
  const workers = Object.fromEntries(sides.map((side) => [side, new Worker(new URL('./fonts-worker.js', import.meta.url), { workerData: { file, side } })]));
  const times = Object.fromEntries(sides.map((s) => [s, []]));
  for (let r = 0; r < REPS; r++) {
    for (const s of sides) {
      workers[s].postMessage('run');
      times[s].push((await once(workers[s], 'message'))[0]);
    }
  }
  for (const s of sides) {
    workers[s].postMessage('sink');
    sink((await once(workers[s], 'message'))[0] === 'finite' ? 1 : NaN);
    await workers[s].terminate();
  }
  return Object.fromEntries(sides.map((s) => [s, median(times[s])]));
}

const rows = [];
for (const [label, file] of FONTS) {
  const bytes = bytesOf(file);
  const peer = otLayout(opentype.parse(bytes, { lowMemory: true }));
  const parse = compare({
    ours: { run: () => { sink(parseFont(bytes).numGlyphs); return 1; } },
    opentype: { run: () => { sink(opentype.parse(bytes).numGlyphs); return 1; } },
    lowMemory: { run: () => { sink(opentype.parse(bytes, { lowMemory: true }).numGlyphs); return 1; } },
  });
  rows.push([label, 'parse', fmtTime(parse.ours), fmtTime(parse.opentype), ratio(parse.opentype, parse.ours), fmtTime(parse.lowMemory), ratio(parse.lowMemory, parse.ours)]);

  const warm = await warmLayout(file);
  rows.push([label, `layout 1,000 characters, warm (opentype.js: ${peer.name})`, fmtTime(warm.ours), fmtTime(warm.opentype), ratio(warm.opentype, warm.ours), fmtTime(warm.lowMemory), ratio(warm.lowMemory, warm.ours)]);

  const cold = compare({
    ours: { run: () => { sink(count(textToCurves(parseFont(bytes), TEXT, { size: 72 }))); return 1; } },
    opentype: { run: () => { sink(peer.run(opentype.parse(bytes)).commands.length); return 1; } },
    lowMemory: { run: () => { sink(peer.run(opentype.parse(bytes, { lowMemory: true })).commands.length); return 1; } },
  }, Math.max(5, REPS >> 1));
  rows.push([label, 'parse + first layout of 1,000, cold', fmtTime(cold.ours), fmtTime(cold.opentype), ratio(cold.opentype, cold.ours), fmtTime(cold.lowMemory), ratio(cold.lowMemory, cold.ours)]);
}

// WOFF: ours inflates through DecompressionStream (asynchronous), so it is timed by hand.
{
  const bytes = bytesOf('fira-sans-latin-400-normal.woff');
  const times = { ours: [], opentype: [], lowMemory: [] };
  for (let r = 0; r < REPS + 3; r++) {
    let t0 = process.hrtime.bigint();
    sink((await parseFont(bytes)).numGlyphs);
    const a = Number(process.hrtime.bigint() - t0);
    t0 = process.hrtime.bigint();
    sink(opentype.parse(bytes).numGlyphs);
    const b = Number(process.hrtime.bigint() - t0);
    t0 = process.hrtime.bigint();
    sink(opentype.parse(bytes, { lowMemory: true }).numGlyphs);
    const c = Number(process.hrtime.bigint() - t0);
    if (r >= 3) { times.ours.push(a); times.opentype.push(b); times.lowMemory.push(c); }
  }
  const [ours, ot, low] = ['ours', 'opentype', 'lowMemory'].map((k) => median(times[k]));
  rows.push(['Fira Sans latin (WOFF, 22 KB)', 'parse (ours awaited)', fmtTime(ours), fmtTime(ot), ratio(ot, ours), fmtTime(low), ratio(low, ours)]);
}

console.log(`Fonts: medians of ${REPS} runs (ratio = opentype.js time / ours; above 1 means ours is faster). Node ${process.version}.\n`);
console.log(table(['font', 'work', 'ours', 'opentype.js', 'ratio', 'opentype.js lowMemory', 'ratio'], rows));
console.log(`\n(sink: ${sinkReport()})`);
