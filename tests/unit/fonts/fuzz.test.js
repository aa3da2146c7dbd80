// Issue 10, "Nothing injected", for font files: a seeded fuzz of parseFont and textToCurves over
// the fixture fonts (TrueType, CFF, CID-keyed CFF, WOFF). Truncated files, flipped bytes, table
// directories pointing anywhere, tables filled with noise or swapped: each either opens and lays
// text out as curves that a document accepts (restore() takes them unchanged, every number finite)
// or fails with a FontError; nothing else is thrown and no case runs away (a hang bound).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { parseFont, FontError, textToCurves } from '../../../src/fonts/index.js';
import { restore, DocumentError } from '../../../src/doc/restore.js';
import { rng, pick } from '../helpers.js';

const HANG_MS = 5000; // a hang detector: every case here takes milliseconds
const FILES = ['DejaVuSansMono-Bold-subset.ttf', 'NotoSansCJKjp-subset.otf', 'NimbusSans-Regular.otf', 'fira-sans-latin-400-normal.woff'];
const FONTS = FILES.map((f) => new Uint8Array(readFileSync(new URL(`../../fixtures/fonts/${f}`, import.meta.url))));
const TEXT = 'Aog8é&AVTo 日本';

/** The sfnt table records of `b` (offset 12, 16 bytes each), or [] when it is not an sfnt. */
function tables(b) {
  const v = new DataView(b.buffer, b.byteOffset, b.byteLength);
  if (b.length < 12) return [];
  const n = v.getUint16(4);
  const out = [];
  for (let i = 0; i < n && 12 + 16 * (i + 1) <= b.length; i++) out.push({ at: 12 + 16 * i, offset: v.getUint32(12 + 16 * i + 8), length: v.getUint32(12 + 16 * i + 12) });
  return out;
}

function mutate(src, r) {
  const b = src.slice();
  const v = new DataView(b.buffer);
  const recs = src[0] === 0x77 ? [] : tables(b); // WOFF's directory differs: byte damage only
  const op = r();
  if (op < 0.2) return b.slice(0, Math.floor(r() * b.length));
  if (op < 0.45) { for (let k = 0; k < 1 + r() * 20; k++) b[Math.floor(r() * b.length)] = (r() * 256) | 0; return b; }
  if (op < 0.55) { for (let k = 0; k < 1 + r() * 8; k++) b[Math.floor(r() * Math.min(b.length, 400))] ^= 1 << ((r() * 8) | 0); return b; } // the headers
  if (recs.length && op < 0.7) {
    const t = pick(r, recs);
    v.setUint32(t.at + (r() < 0.5 ? 8 : 12), pick(r, [0, 1, 0xffffffff, b.length, b.length - 1, (r() * b.length) | 0, t.length * 2]) >>> 0);
    return b;
  }
  if (recs.length && op < 0.85) {
    const t = pick(r, recs);
    for (let i = t.offset; i < Math.min(b.length, t.offset + t.length); i++) b[i] = (r() * 256) | 0;
    return b;
  }
  if (recs.length >= 2) {
    const [x, y] = [pick(r, recs), pick(r, recs)];
    v.setUint32(x.at + 8, y.offset); v.setUint32(x.at + 12, y.length);
    return b;
  }
  b[Math.floor(r() * b.length)] ^= 0xff;
  return b;
}

async function attempt(bytes) {
  try {
    const font = await parseFont(bytes);
    const curves = textToCurves(font, TEXT, { size: 48 });
    return { font, curves };
  } catch (err) {
    return { err };
  }
}

test('600 damaged font files: a font whose text makes valid curves, or a FontError', async () => {
  const r = rng(4242);
  const stats = { opened: 0, refused: 0, curves: 0, slowest: 0 };
  for (let i = 0; i < 600; i++) {
    const which = i % FONTS.length;
    const t0 = performance.now();
    const { curves, err } = await attempt(mutate(FONTS[which], r));
    const ms = performance.now() - t0;
    stats.slowest = Math.max(stats.slowest, ms);
    assert.ok(ms < HANG_MS, `case ${i} (${FILES[which]}): ${ms.toFixed(0)} ms`);
    if (err) {
      assert.ok(err instanceof FontError, `case ${i} (${FILES[which]}): ${err?.name}: ${err?.message}\n${err?.stack}`);
      assert.ok(err.message.length > 0 && err.message.length < 500, `case ${i}: message "${err.message.slice(0, 80)}"`);
      stats.refused++;
      continue;
    }
    stats.opened++;
    assert.ok(Array.isArray(curves), `case ${i}: curves`);
    stats.curves += curves.length;
    // The curves go into a document as they are: restore() accepts them unchanged, or refuses
    // them with a message (a damaged font may put a point past 1e9): never anything else.
    if (!curves.length) continue;
    let doc;
    try { doc = restore({ format: 'spline-studio', version: 2, curves: curves.slice(0, 200).map((c, k) => ({ ...c, id: `g${k}` })) }); } catch (e) {
      assert.ok(e instanceof DocumentError, `case ${i}: ${e.name}: ${e.message}`);
      continue;
    }
    for (const c of doc.curves) for (const k of c.keys) for (const x of [...k.p, ...(k.in ?? []), ...(k.out ?? [])]) assert.ok(Number.isFinite(x));
  }
  console.log(`font fuzz: ${JSON.stringify({ ...stats, slowest: `${stats.slowest.toFixed(1)} ms` })}`);
  assert.ok(stats.opened > 30 && stats.refused > 100, JSON.stringify(stats));
});

test('the undamaged fonts lay the text out as curves restore() takes unchanged', async () => {
  for (const [i, bytes] of FONTS.entries()) {
    const { curves, err } = await attempt(bytes);
    assert.equal(err, undefined, `${FILES[i]}: ${err?.message}`);
    assert.ok(curves.length > 0, FILES[i]);
    const doc = restore({ format: 'spline-studio', version: 2, curves: curves.map((c, k) => ({ ...c, id: `g${k}` })) });
    assert.equal(doc.curves.length, curves.length);
  }
});
