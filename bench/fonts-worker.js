// One side of the font layout benchmark in its own thread (own heap), driven by
// bench/fonts.bench.js: { file, side } in workerData; each 'run' message lays out the text once
// and answers the nanoseconds it took. Own heaps keep one side's garbage (and opentype.js's
// eagerly parsed glyphs, ~100 MB for DejaVu) from being collected on the other side's time.
import { parentPort, workerData } from 'node:worker_threads';
import { readFileSync } from 'node:fs';
import opentype from 'opentype.js';
import { parseFont, textToCurves } from '../src/fonts/index.js';
import { otLayout, TEXT } from './fonts-layout.js';

const b = readFileSync(new URL(`../tests/fixtures/fonts/${workerData.file}`, import.meta.url));
const bytes = b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
let sinkValue = 0;
let run;
if (workerData.side === 'ours') {
  const font = parseFont(bytes);
  run = () => { for (const c of textToCurves(font, TEXT, { size: 72 })) sinkValue += c.keys.length; };
} else {
  const font = opentype.parse(bytes, { lowMemory: workerData.side === 'lowMemory' });
  const peer = otLayout(font);
  run = () => { sinkValue += peer.run(font).commands.length; };
}
for (let i = 0; i < 40; i++) run(); // JIT-optimised before timing
parentPort.on('message', (m) => {
  if (m === 'run') {
    const t0 = process.hrtime.bigint();
    run();
    parentPort.postMessage(Number(process.hrtime.bigint() - t0));
  } else parentPort.postMessage(Number.isFinite(sinkValue) ? 'finite' : 'bad');
});
