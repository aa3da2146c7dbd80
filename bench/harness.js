// Timing and printing for the benchmarks. Each measurement is warmed up, then repeated; the
// sides of a comparison are interleaved (ours, theirs, ours, theirs, ...) so that both see the
// same machine load, and each side reports the median of its repetitions.

import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';

export const REPS = Number(process.env.BENCH_REPS) || 15;

// A young-generation collection before every timed repetition, so that the garbage of the setup
// (fresh objects) is not collected inside the timing; garbage made by the timed work itself is
// still collected, and paid for, where it falls. Not a full collection: that would also drop the
// maps (object shapes) nothing alive uses any more and deoptimise the code built for them
// ("weak objects"), so that every repetition of a peer would time a cold start.
setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc');
const WARM = 3;

/** A seeded random number generator in [0, 1) (mulberry32). */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export const median = (xs) => {
  const s = xs.slice().sort((a, b) => a - b), n = s.length;
  return n % 2 ? s[(n - 1) >> 1] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
};

// Results are folded into a sink that is printed at the end, so no work can be optimised away.
let sinkValue = 0;
export const sink = (v) => { sinkValue += typeof v === 'number' ? v : 1; };
export const sinkReport = () => Number.isFinite(sinkValue) ? 'finite' : String(sinkValue);

/**
 * Time named sides. Each side is { setup?, run }: setup() builds the inputs outside the timed
 * region (fresh objects for every repetition), run(input) does the timed work and returns the
 * number of operations it did. Returns { name: median nanoseconds per operation }.
 */
export function compare(sides, reps = REPS) {
  const names = Object.keys(sides), times = Object.fromEntries(names.map((n) => [n, []]));
  // The previous repetition's input stays alive until the next one has been timed, so that some
  // object of every shape stays alive through any collection (see above).
  const kept = new Map();
  const once = (side) => {
    const input = side.setup ? side.setup() : undefined;
    gc({ type: 'minor' });
    const t0 = process.hrtime.bigint();
    const ops = side.run(input);
    const ns = Number(process.hrtime.bigint() - t0) / ops;
    kept.set(side, input);
    return ns;
  };
  for (let w = 0; w < WARM; w++) for (const n of names) once(sides[n]);
  for (let r = 0; r < reps; r++) for (const n of names) times[n].push(once(sides[n]));
  return Object.fromEntries(names.map((n) => [n, median(times[n])]));
}

/** Median of `reps` single timings of fn() in nanoseconds, each with a fresh setup(). */
export function timeOnce(setup, fn, reps = REPS) {
  let kept = setup();
  fn(kept);
  const ts = [];
  for (let r = 0; r < reps; r++) {
    const input = setup();
    gc({ type: 'minor' });
    const t0 = process.hrtime.bigint();
    fn(input);
    ts.push(Number(process.hrtime.bigint() - t0));
    kept = input;
  }
  return median(ts);
}

export const fmtRate = (nsPerOp) => `${(1e3 / nsPerOp).toFixed(1)} M/s`;
export const fmtTime = (ns) => ns >= 1e6 ? `${(ns / 1e6).toFixed(2)} ms` : ns >= 1e3 ? `${(ns / 1e3).toFixed(2)} µs` : `${ns.toFixed(0)} ns`;
export const fmtErr = (e) => e === 0 ? '0' : e.toExponential(1);

/** A Markdown table with padded columns (readable in a terminal, pasteable in a README). */
export function table(header, rows) {
  const all = [header, ...rows].map((r) => r.map(String));
  const w = header.map((_, c) => Math.max(...all.map((r) => [...r[c]].length)));
  const line = (r) => `| ${r.map((s, c) => s + ' '.repeat(w[c] - [...s].length)).join(' | ')} |`;
  return [line(all[0]), `|${w.map((n) => '-'.repeat(n + 2)).join('|')}|`, ...all.slice(1).map(line)].join('\n');
}
