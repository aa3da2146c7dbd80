// The fixture fonts, opened by this module and by opentype.js (the independent reader the tests
// compare with). The fonts are real files the project did not make (tests/fixtures/fonts).
import { readFileSync } from 'node:fs';
import opentype from 'opentype.js';
import { parseFont } from '../../../src/fonts/index.js';

export const FONTS = {
  dejavu: 'DejaVuSans.ttf', // TrueType, glyf with composites, kern + GPOS
  nimbus: 'NimbusSans-Regular.otf', // OpenType CFF, GPOS kerning
  fira: 'fira-sans-latin-400-normal.woff', // WOFF 1 (TrueType inside), GPOS kerning
};

export function bytesOf(name) {
  const b = readFileSync(new URL(`../../fixtures/fonts/${FONTS[name] ?? name}`, import.meta.url));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
}

const cache = new Map();
/** { font, ot, bytes } for a fixture. */
export async function open(name) {
  if (!cache.has(name)) {
    const bytes = bytesOf(name);
    cache.set(name, { font: await parseFont(bytes), ot: opentype.parse(bytes.slice(0), { lowMemory: true }), bytes });
  }
  return cache.get(name);
}

/** opentype.js's pair kerning for Latin text (its own default reads only the DFLT script). */
export function otKerning(ot, a, b) {
  const left = ot.charToGlyph(a).index, right = ot.charToGlyph(b).index;
  const tables = ot.tables.gpos ? ot.position.getKerningTables('latn') : null;
  return tables && tables.length ? ot.position.getKerningValue(tables, left, right) : ot.getKerningValue(left, right);
}

/** opentype.js path commands -> subpaths of segments with their start points (x0, y0). */
export function subpaths(commands) {
  const out = [];
  let cur = null, x = 0, y = 0, sx = 0, sy = 0;
  for (const c of commands) {
    if (c.type === 'M') { cur = []; out.push(cur); x = sx = c.x; y = sy = c.y; continue; }
    if (c.type === 'Z') {
      if (x !== sx || y !== sy) cur.push({ type: 'L', x0: x, y0: y, x: sx, y: sy });
      x = sx; y = sy; continue;
    }
    cur.push({ ...c, x0: x, y0: y });
    x = c.x; y = c.y;
  }
  // A contour that is closed by its last drawn point needs no closing line.
  return out.map((segs) => segs.filter((s) => !(s.type === 'L' && s.x === s.x0 && s.y === s.y0)));
}
