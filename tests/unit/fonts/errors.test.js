// Bad and truncated font files: a clear FontError, quickly, never a hang or a stray exception.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseFont, FontError, textToCurves } from '../../../src/fonts/index.js';
import { bytesOf } from './oracle.js';

const CLEAR = /^(not a font file|not a valid font|not a valid WOFF file|truncated font: |unsupported font: |WOFF2 fonts are not supported)/;

/** Opens `bytes` and lays out some text: the font, or the FontError it throws. */
async function attempt(bytes) {
  try {
    const font = await parseFont(bytes);
    textToCurves(font, 'Aog8é&AVTo', { size: 40 });
    return font;
  } catch (err) {
    if (!(err instanceof FontError)) throw err;
    assert.match(err.message, CLEAR);
    return err;
  }
}

function rng(seed) {
  return () => { seed = (seed * 1664525 + 1013904223) >>> 0; return seed / 2 ** 32; };
}

test('empty, tiny and random data: "not a font file"', async () => {
  for (const bytes of [new ArrayBuffer(0), new Uint8Array([1, 2, 3]), new TextEncoder().encode('<svg xmlns="http://www.w3.org/2000/svg"></svg>')]) {
    assert.throws(() => parseFont(bytes), (e) => e instanceof FontError && /^not a font file/.test(e.message));
  }
  const r = rng(7), junk = new Uint8Array(5000).map(() => (r() * 256) | 0);
  assert.throws(() => parseFont(junk), /not a font file/);
  assert.throws(() => parseFont('a string'), TypeError);
});

test('WOFF2 is named, not misread', () => {
  const b = new Uint8Array(100);
  b.set([0x77, 0x4f, 0x46, 0x32]);
  assert.throws(() => parseFont(b), /WOFF2 fonts are not supported/);
});

test('a TrueType file cut in half: "truncated font: glyf table ends early"', () => {
  const b = new Uint8Array(bytesOf('dejavu'));
  assert.throws(() => parseFont(b.slice(0, b.length >> 1)), /truncated font: glyf table ends early/);
});

test('files cut at any length fail with a clear message or still work', async () => {
  for (const name of ['dejavu', 'nimbus', 'fira']) {
    const b = new Uint8Array(bytesOf(name));
    const results = [];
    for (const f of [0.001, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 0.9999]) results.push(await attempt(b.slice(0, Math.floor(b.length * f))));
    assert.ok(results.every((r) => r instanceof FontError), `${name}: every cut file is refused`);
  }
});

test('a glyf table shorter than loca says: "truncated font: glyf table ends early (glyph N)"', async () => {
  const b = new Uint8Array(bytesOf('dejavu'));
  const dv = new DataView(b.buffer);
  const n = dv.getUint16(4);
  for (let i = 0; i < n; i++) {
    const o = 12 + 16 * i;
    if (String.fromCharCode(...b.slice(o, o + 4)) === 'glyf') dv.setUint32(o + 12, 20000);
  }
  const font = parseFont(b);
  assert.throws(() => font.glyphFor('é'), /truncated font: glyf table ends early \(glyph \d+\)/);
});

test('a composite glyph that contains itself is refused, not followed forever', () => {
  const b = new Uint8Array(bytesOf('dejavu'));
  const font = parseFont(b.slice());
  const g = font.glyphIndex('é');
  // Find é's glyf record through the directory, head and loca, and point its first component at itself.
  const dv = new DataView(b.buffer);
  const tables = {};
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    tables[String.fromCharCode(...b.slice(o, o + 4))] = dv.getUint32(o + 8);
  }
  const long = dv.getInt16(tables.head + 50) === 1;
  const at = tables.glyf + (long ? dv.getUint32(tables.loca + 4 * g) : 2 * dv.getUint16(tables.loca + 2 * g));
  assert.ok(dv.getInt16(at) < 0, 'é is a composite');
  dv.setUint16(at + 12, g);
  assert.throws(() => parseFont(b).glyphFor('é'), /nests deeper than 16 levels/);
});

test('random corruption of any font ends in a font or a clear message, quickly', async () => {
  for (const name of ['dejavu', 'nimbus', 'fira']) {
    const clean = new Uint8Array(bytesOf(name));
    const r = rng(name.length * 97);
    let refused = 0;
    for (let k = 0; k < 12; k++) {
      const b = clean.slice();
      const hits = 1 + ((r() * 40) | 0);
      // Bytes near the start (headers, directory, small tables) matter most: bias towards them.
      for (let i = 0; i < hits; i++) b[Math.floor(b.length * r() ** 3)] = (r() * 256) | 0;
      if ((await attempt(b)) instanceof FontError) refused++;
    }
    assert.ok(refused > 0, `${name}: some corruptions are refused`);
  }
});

test('a CFF charstring of reserved operators fails clearly', async () => {
  const b = new Uint8Array(bytesOf('nimbus'));
  const dv = new DataView(b.buffer);
  let cff = 0;
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    if (String.fromCharCode(...b.slice(o, o + 4)) === 'CFF ') cff = dv.getUint32(o + 8);
  }
  // Every byte of the charstring of "A" replaced with operator 0 (reserved).
  const font = parseFont(b.slice());
  const A = font.glyphIndex('A');
  const probe = b.slice();
  const garbage = findCharstring(probe, cff, A);
  probe.fill(0, garbage.start, garbage.end);
  assert.throws(() => parseFont(probe).glyph(A), /not a valid font: CFF charstring operator 0/);
});

// The byte range of charstring `g` in the CFF table at `cff` (a reader of its own, from the spec).
function findCharstring(b, cff, g) {
  const dv = new DataView(b.buffer);
  const index = (o) => {
    const count = dv.getUint16(o);
    if (!count) return { next: o + 2, at: () => 0 };
    const size = b[o + 2];
    const off = (i) => { let v = 0; for (let k = 0; k < size; k++) v = v * 256 + b[o + 3 + i * size + k]; return v; };
    const base = o + 3 + (count + 1) * size - 1;
    return { next: base + off(count), at: (i) => base + off(i) };
  };
  const names = index(cff + b[cff + 2]), tops = index(names.next);
  // Top DICT: find operator 17 (CharStrings) with a 29 (int32) or 28 / small operand before it.
  let o = tops.at(0), end = tops.at(1), last = 0;
  while (o < end) {
    const v = b[o];
    if (v === 17) break;
    if (v === 28) { last = dv.getInt16(o + 1); o += 3; } else if (v === 29) { last = dv.getInt32(o + 1); o += 5; }
    else if (v >= 32 && v <= 246) { last = v - 139; o++; } else if (v >= 247 && v <= 250) { last = (v - 247) * 256 + b[o + 1] + 108; o += 2; }
    else if (v >= 251 && v <= 254) { last = -(v - 251) * 256 - b[o + 1] - 108; o += 2; } else if (v === 30) { o++; while ((b[o] & 15) !== 15 && (b[o] >> 4) !== 15) o++; o++; } else o += v === 12 ? 2 : 1;
  }
  const cs = index(cff + last);
  return { start: cs.at(g), end: cs.at(g + 1) };
}

test('a WOFF table whose deflate data is damaged: "not a valid WOFF file: the glyf table does not inflate"', async () => {
  const b = new Uint8Array(bytesOf('fira'));
  const dv = new DataView(b.buffer);
  for (let i = 0; i < dv.getUint16(12); i++) {
    const o = 44 + 20 * i;
    if (String.fromCharCode(...b.slice(o, o + 4)) !== 'glyf') continue;
    const at = dv.getUint32(o + 4), len = dv.getUint32(o + 8);
    b.fill(0xff, at + 2, at + Math.min(len, 200)); // the zlib header kept, the stream after it broken
  }
  await assert.rejects(async () => parseFont(b), /not a valid WOFF file: the glyf table (does not inflate|inflates to)/);
});

test('CFF subroutines that call themselves stop at the nesting limit with a message', async () => {
  const { readIndex, readDict } = await import('../../../src/fonts/cff.js');
  const { table } = await import('../../../src/fonts/reader.js');
  const b = new Uint8Array(bytesOf('nimbus'));
  const dv = new DataView(b.buffer);
  let at = 0, len = 0;
  for (let i = 0; i < dv.getUint16(4); i++) {
    const o = 12 + 16 * i;
    if (String.fromCharCode(...b.slice(o, o + 4)) === 'CFF ') { at = dv.getUint32(o + 8); len = dv.getUint32(o + 12); }
  }
  // Locate the charstrings and the local subrs (the parser's own INDEX and DICT readers, used
  // only to find bytes; the code under test is the interpreter's depth guard).
  const t = table(b, at, len, 'CFF');
  const names = readIndex(t, t.u8(2)), tops = readIndex(t, names.next);
  const top = readDict(t, tops.start(0), tops.end(0));
  const cs = readIndex(t, top.get(17)[0]);
  const [size, offset] = top.get(18);
  const subrs = readIndex(t, offset + readDict(t, offset, offset + size).get(19)[0]);
  const bias = subrs.count < 1240 ? 107 : subrs.count < 33900 ? 1131 : 32768;
  const call0 = [28, ((-bias) >> 8) & 0xff, -bias & 0xff, 10]; // -bias callsubr: local subr 0
  assert.ok(subrs.end(0) - subrs.start(0) >= 4);
  b.set(call0, at + subrs.start(0)); // subr 0 calls subr 0 ...
  const font = parseFont(b);
  const A = font.glyphIndex('A');
  b.set(call0, at + cs.start(A)); // ... and "A" starts by calling it
  assert.throws(() => parseFont(b).glyph(A), /not a valid font: CFF subroutines nest deeper than 10/);
});
