// Issue 10, "Nothing injected", for SVG path data: a seeded fuzz of parsePathData (pure, so in node;
// tests/e2e/svgpath-oracle.test.js compares it with Chromium). 2,000 mutated `d` strings (implicit
// commands, arc flags, exponents, signs, junk characters, truncation, huge and tiny numbers, long
// runs): parsePathData never throws on a string, answers { curves, error } with every number
// finite, the curves either pass restore() or are refused with a DocumentError (what the import
// does with them), what it keeps before an error is what it reads from that prefix alone, and the
// curves written back as path data read again as the same keys. Each case is time-boxed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parsePathData, toPathData } from '../../../src/splines/svgpath.js';
import { restore, DocumentError } from '../../../src/doc/restore.js';
import { rng, pick } from '../helpers.js';

const HANG_MS = 5000; // a hang detector
const SEEDS = [
  'M10 10 a25,25 0 1125,25', 'M30 30a20,20 0 1020,0a20 20 0 10-20 0z', 'M0 50 A50 50 0 1 0 100 50 A50 50 0 1 0 0 50 Z',
  'M100 80 A60 30 30 1 0 130 110 a10 20 -45 0 1 -20 10', 'M0 0 A0 20 0 0 1 40 10 a10 0 0 1 1 10 10', 'M0 0 C0 20 20 20 20 0 S40 -20 40 0 s20 20 20 0',
  'M0 0 Q15 30 30 0 T60 0 t30 0 T120 0', 'M10 10 L40 10 L40 40 Z m5 5 l10 0 l0 10 z m-20 -20 h5 v5', 'M0 0 10 0 10 10 m5 5 10 0 0 10',
  'M.5.5 10-2 1e1-3e0 1e-7 20 L+30+30 .5e2 40', 'M5 5 H50 V20 h-10 v10 H5 z', 'M0,0L10,10,20,0Z', 'm0 0', 'M 1 1 Z Z Z',
];
const TOKENS = [' ', ',', '-', '+', '.', 'e', 'E', '0', '1', '9', '.5', '1e5', '1e-5', '1e308', '1e999', '-0', 'M', 'm', 'L', 'l', 'H', 'h', 'V', 'v', 'C', 'c',
  'S', 's', 'Q', 'q', 'T', 't', 'A', 'a', 'Z', 'z', 'x', '#', '\u00a0', '\n', '\t', 'NaN', 'Infinity', '1 1 0 1 1 5 5', '0 0 0 0 0 0 0', '9e8', '-9e8'];

function mutate(r) {
  let d = pick(r, SEEDS);
  const op = r();
  if (op < 0.15) return d.slice(0, Math.floor(r() * (d.length + 1)));
  if (op < 0.2) return `M0 0${' l1 1'.repeat(1 + Math.floor(r() * 500))}`;
  if (op < 0.25) return `M0 0 ${Array.from({ length: 200 }, () => pick(r, ['a', 'A'])).map((c) => `${c}${(r() * 50) | 0} ${(r() * 50) | 0} ${(r() * 360) | 0} ${r() < 0.5 ? 1 : 0}${r() < 0.5 ? 1 : 0}${(r() * 100) | 0} ${(r() * 100) | 0}`).join('')}`;
  for (let k = 0; k < 1 + Math.floor(r() * 6); k++) {
    const i = Math.floor(r() * (d.length + 1));
    const cut = r() < 0.5 ? 0 : 1 + Math.floor(r() * 3);
    d = d.slice(0, i) + pick(r, TOKENS) + d.slice(i + cut);
  }
  return d;
}

function numbersOf(curves) {
  const out = [];
  for (const c of curves) for (const k of c.keys) out.push(k.p[0], k.p[1], k.in[0], k.in[1], k.out[0], k.out[1]);
  return out;
}
// Messages are built only on failure: a template string per number would cost more than the parse.
const allFinite = (xs) => xs.every(Number.isFinite);

test('2,000 mutated path data strings: curves and an error, never a throw; valid or refused as curves', () => {
  const r = rng(9191);
  const stats = { withError: 0, clean: 0, curves: 0, refusedByRestore: 0, slowest: 0 };
  for (let i = 0; i < 2000; i++) {
    const d = mutate(r);
    const label = `case ${i}: ${JSON.stringify(d.slice(0, 80))}`;
    const t0 = performance.now();
    const { curves, error } = parsePathData(d);
    const ms = performance.now() - t0;
    stats.slowest = Math.max(stats.slowest, ms);
    assert.ok(ms < HANG_MS, `${label}: ${ms.toFixed(0)} ms`);
    assert.ok(Array.isArray(curves), label);
    assert.ok(error === null || (typeof error === 'string' && error.length > 0 && error.length < 200), `${label}: error ${error}`);
    if (error) stats.withError++; else stats.clean++;
    stats.curves += curves.length;
    if (!allFinite(numbersOf(curves))) assert.fail(`${label}: a number that is not finite`);
    for (const c of curves) assert.ok(c.keys.length >= 1, label);

    if (curves.length) {
      // What the import does: the curves go through restore(), accepted as they are or refused with a message.
      let doc = null;
      try { doc = restore({ format: 'spline-studio', version: 2, curves }); } catch (e) {
        assert.ok(e instanceof DocumentError, `${label}: ${e.name}: ${e.message}`);
        stats.refusedByRestore++;
      }
      if (doc) {
        assert.deepEqual(doc.curves.map((c) => c.keys.length), curves.map((c) => c.keys.length), label);
        // Written back and read again: the same keys (to the printed precision of 6 decimals).
        const again = parsePathData(toPathData(doc.curves));
        assert.equal(again.error, null, `${label}: its own output has an error: ${again.error}`);
        assert.equal(again.curves.length, doc.curves.filter((c) => c.keys.length > 1 || c.closed).length, `${label}: curve count after a round trip`);
        const a = numbersOf(again.curves), b = numbersOf(doc.curves.filter((c) => c.keys.length > 1 || c.closed));
        assert.equal(a.length, b.length, `${label}: numbers after a round trip`);
        const k = a.findIndex((x, j) => !(Math.abs(x - b[j]) <= 1e-6 * Math.max(1, Math.abs(b[j])) + 1e-6));
        if (k >= 0) assert.fail(`${label}: number ${k}: ${a[k]} vs ${b[k]} after a round trip`);
      }
    }
    // On an error, the curves kept are those of the text before it (as browsers draw the prefix).
    const at = /at character (\d+)/.exec(error ?? '');
    if (at) {
      const prefix = parsePathData(d.slice(0, Number(at[1])));
      assert.equal(prefix.curves.length, curves.length, `${label}: the prefix before the error reads as the same curves`);
    }
  }
  console.log(`svgpath fuzz: ${JSON.stringify({ ...stats, slowest: `${stats.slowest.toFixed(1)} ms` })}`);
  assert.ok(stats.withError > 200 && stats.clean > 200, JSON.stringify(stats));
});

test('hostile path data: huge runs and numbers end in an error or curves, never a throw', () => {
  assert.throws(() => parsePathData(5), TypeError);
  const many = parsePathData(`M0 0${' l1 1'.repeat(1000)}`, { maxCommands: 500 });
  assert.match(many.error, /too many commands/);
  assert.ok(many.curves.length <= 1);
  for (const d of ['M1e999 0 L1 1', 'M0 0 L1e308 1e308 l1e308 1e308', 'M 0 0 A 1e308 1e308 0 1 1 1 1', `M0 0 L${'9'.repeat(400)} 1`]) {
    const { curves, error } = parsePathData(d);
    assert.ok(allFinite(numbersOf(curves)), d);
    assert.ok(error === null || typeof error === 'string');
  }
});
