// Pair kerning in font units: GPOS pair adjustment (lookup type 2, formats 1 and 2, also behind
// extension lookups, type 9) from the 'kern' feature, or every pair lookup when no feature is
// named 'kern'; else the 'kern' table (format 0 subtables, horizontal, not cross-stream). Only
// the first glyph's x advance is used, as a horizontal layout needs. Within one lookup the first
// subtable covering the pair decides; lookups add up.
import { fail } from './reader.js';

/** (left glyph, right glyph) -> kerning in font units, or null when the font has none. */
export function makeKerning(gpos, kern) {
  const lookups = gpos ? pairLookups(gpos) : [];
  if (lookups.length) {
    const cache = new Map();
    return (a, b) => {
      const key = a * 65536 + b;
      let v = cache.get(key);
      if (v === undefined) {
        v = 0;
        for (const subtables of lookups) {
          for (const s of subtables) { const r = s(a, b); if (r !== null) { v += r; break; } }
        }
        cache.set(key, v);
      }
      return v;
    };
  }
  return kern ? kernTable(kern) : null;
}

function kernTable(t) {
  const pairs = new Map();
  if (t.u16(0) !== 0) return null; // Apple's version 1 kern table: not read
  const n = t.u16(2);
  let o = 4;
  for (let i = 0; i < n; i++) {
    const length = t.u16(o + 2), coverage = t.u16(o + 4);
    const format = coverage >> 8, horizontal = coverage & 1, cross = coverage & 4, minimum = coverage & 2;
    if (format === 0 && horizontal && !cross && !minimum) {
      const np = t.u16(o + 6);
      t.need(o + 14, 6 * np);
      for (let k = 0; k < np; k++) {
        const p = o + 14 + 6 * k;
        const key = t.u16(p) * 65536 + t.u16(p + 2);
        pairs.set(key, (pairs.get(key) ?? 0) + t.i16(p + 4));
      }
    }
    if (length < 6) break;
    o += length;
    if (o >= t.length) break;
  }
  if (!pairs.size) return null;
  return (a, b) => pairs.get(a * 65536 + b) ?? 0;
}

/** Every pair-adjustment lookup to apply, each as its list of subtable functions. */
function pairLookups(t) {
  const major = t.u16(0);
  if (major !== 1) return [];
  const features = t.u16(6), lookupList = t.u16(8);
  const nLookups = t.u16(lookupList);
  const wanted = new Set();
  const nf = t.u16(features);
  for (let i = 0; i < nf; i++) {
    const r = features + 2 + 6 * i;
    if (t.tagAt(r) !== 'kern') continue;
    const f = features + t.u16(r + 4);
    const n = t.u16(f + 2);
    for (let k = 0; k < n; k++) wanted.add(t.u16(f + 4 + 2 * k));
  }
  const all = wanted.size === 0;
  const out = [];
  for (let i = 0; i < nLookups; i++) {
    if (!all && !wanted.has(i)) continue;
    const l = lookupList + t.u16(lookupList + 2 + 2 * i);
    const type = t.u16(l), n = t.u16(l + 4);
    const subs = [];
    for (let k = 0; k < n; k++) {
      let s = l + t.u16(l + 6 + 2 * k), st = type;
      if (type === 9) { // extension: the real subtable is a 32-bit offset away
        st = t.u16(s + 2);
        s += t.u32(s + 4);
      }
      if (st === 2) { const f = pairPos(t, s); if (f) subs.push(f); }
    }
    if (subs.length) out.push(subs);
  }
  return out;
}

const popcount = (v) => { let n = 0; for (; v; v &= v - 1) n++; return n; };

function pairPos(t, s) {
  const format = t.u16(s), cov = coverage(t, s + t.u16(s + 2));
  const vf1 = t.u16(s + 4), vf2 = t.u16(s + 6);
  const size1 = 2 * popcount(vf1), size2 = 2 * popcount(vf2);
  if (!(vf1 & 4)) return null; // no x advance on the first glyph: nothing for a horizontal layout
  const xAdv = 2 * popcount(vf1 & 3);
  if (format === 1) {
    const sets = t.u16(s + 8), rec = 2 + size1 + size2;
    return (a, b) => {
      const i = cov(a);
      if (i < 0 || i >= sets) return null;
      const ps = s + t.u16(s + 10 + 2 * i);
      let lo = 0, hi = t.u16(ps) - 1;
      while (lo <= hi) {
        const mid = (lo + hi) >> 1, r = ps + 2 + rec * mid, g = t.u16(r);
        if (g < b) lo = mid + 1; else if (g > b) hi = mid - 1; else return t.i16(r + 2 + xAdv);
      }
      return null;
    };
  }
  if (format === 2) {
    const cd1 = classDef(t, s + t.u16(s + 8)), cd2 = classDef(t, s + t.u16(s + 10));
    const n1 = t.u16(s + 12), n2 = t.u16(s + 14), rec = size1 + size2;
    t.need(s + 16, n1 * n2 * rec);
    return (a, b) => {
      if (cov(a) < 0) return null;
      const c1 = cd1(a), c2 = cd2(b);
      if (c1 >= n1 || c2 >= n2) return null;
      return t.i16(s + 16 + (c1 * n2 + c2) * rec + xAdv);
    };
  }
  return null;
}

/** Coverage table -> (glyph) -> coverage index or -1. */
function coverage(t, o) {
  const format = t.u16(o), n = t.u16(o + 2);
  if (format === 1) {
    t.need(o + 4, 2 * n);
    return (g) => {
      let lo = 0, hi = n - 1;
      while (lo <= hi) {
        const mid = (lo + hi) >> 1, v = t.u16(o + 4 + 2 * mid);
        if (v < g) lo = mid + 1; else if (v > g) hi = mid - 1; else return mid;
      }
      return -1;
    };
  }
  if (format === 2) {
    t.need(o + 4, 6 * n);
    return (g) => {
      let lo = 0, hi = n - 1;
      while (lo <= hi) {
        const mid = (lo + hi) >> 1, r = o + 4 + 6 * mid;
        if (t.u16(r + 2) < g) lo = mid + 1; else if (t.u16(r) > g) hi = mid - 1; else return t.u16(r + 4) + g - t.u16(r);
      }
      return -1;
    };
  }
  fail(`not a valid font: GPOS coverage format ${format}`);
}

/** ClassDef table -> (glyph) -> class (0 when unlisted). */
function classDef(t, o) {
  const format = t.u16(o);
  if (format === 1) {
    const first = t.u16(o + 2), n = t.u16(o + 4);
    t.need(o + 6, 2 * n);
    return (g) => (g >= first && g < first + n ? t.u16(o + 6 + 2 * (g - first)) : 0);
  }
  if (format === 2) {
    const n = t.u16(o + 2);
    t.need(o + 4, 6 * n);
    return (g) => {
      let lo = 0, hi = n - 1;
      while (lo <= hi) {
        const mid = (lo + hi) >> 1, r = o + 4 + 6 * mid;
        if (t.u16(r + 2) < g) lo = mid + 1; else if (t.u16(r) > g) hi = mid - 1; else return t.u16(r + 4);
      }
      return 0;
    };
  }
  fail(`not a valid font: GPOS class definition format ${format}`);
}
