// The pure helpers of import and export that no other test reads (issue 7): documentToSvg's page
// and embedded document, parseImport's verdicts, rgbaToColor, parseColor against an independent
// HSL and hex reference, parseViewBox, resolvePaint without a DOM, countGroups, describeWarnings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { documentToSvg } from '../../../src/editor/files-export.js';
import { parseImport } from '../../../src/editor/files-import.js';
import { rgbaToColor, parseColor } from '../../../src/editor/svg/colors.js';
import { parseViewBox } from '../../../src/editor/svg/geometry.js';
import { resolvePaint } from '../../../src/editor/svg/paint.js';
import { countGroups, describeWarnings } from '../../../src/editor/svgimport.js';
import { restore, LIMITS } from '../../../src/doc/restore.js';
import { rng, makeCurve } from '../helpers.js';

const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const unxml = (s) => s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');

test('documentToSvg, area Content: the visible curves\' box grown by half their stroke width and a 10-unit margin', () => {
  const a = makeCurve('bezier', [[0, 0], [100, 50]].map(corner), { id: 'a' });
  a.style.width = 4;
  const hidden = { ...makeCurve('bezier', [[-500, -500], [900, 900]].map(corner), { id: 'h' }), hidden: true };
  const doc = restore({ format: 'spline-studio', version: 1, curves: [a, hidden] });
  const svg = documentToSvg(doc, null, { area: 'content' });
  assert.match(svg, /viewBox="-12 -12 124 74" width="124" height="74"/);
  // The document itself rides along in <metadata>, escaped, and reads back the same.
  const meta = /<metadata id="spline-studio" data-format="spline-studio">([^<]*)<\/metadata>/.exec(svg);
  assert.deepEqual(restore(unxml(meta[1])), doc);
  assert.equal((svg.match(/<path /g) ?? []).length, 1, 'the hidden curve is not drawn');
  // The page (the default area) is the scene rectangle, also for a document without nodes.
  assert.match(documentToSvg(doc), /viewBox="0 0 1280 720" width="1280" height="720"/);
  assert.match(documentToSvg(restore({ format: 'spline-studio', version: 1, curves: [] })), /viewBox="0 0 1280 720"/);
});

test('documentToSvg: an animation\'s page is its scene rectangle', () => {
  const a = makeCurve('bezier', [[0, 0], [1000, 50]].map(corner), { id: 'a' });
  const doc = restore({ format: 'spline-studio', version: 2, curves: [a], scene: { width: 640, height: 360, nodes: [{ id: 'n', name: 'N', shape: { curves: ['a'] } }] } });
  assert.match(documentToSvg(doc), /viewBox="0 0 640 360" width="640" height="360"/);
});

test('parseImport: SVG, a document, path data, and a clear message for everything else', () => {
  assert.equal(parseImport('\uFEFF  <svg/>').kind, 'svg');
  const d = parseImport(JSON.stringify({ format: 'spline-studio', version: 1, curves: [] }));
  assert.equal(d.kind, 'document');
  assert.equal(d.doc.curves.length, 0);
  const p = parseImport('M0 0 L10 0 M5 5 L6 6');
  assert.equal(p.kind, 'curves');
  assert.equal(p.curves.length, 2);
  assert.equal(p.warning, null);
  const cut = parseImport('M0 0 L10 0 L10 Q');
  assert.equal(cut.kind, 'curves');
  assert.match(cut.warning, /the part before it was kept/);
  assert.throws(() => parseImport('   '), /the file is empty/);
  assert.throws(() => parseImport('hello', 'notes.txt'), /notes.txt is not a Spline Studio document, an SVG file or SVG path data/);
  assert.throws(() => parseImport('M'), /Not valid SVG path data/);
  assert.throws(() => parseImport('{"format":"other"}'), (e) => e.name === 'DocumentError');
  assert.throws(() => parseImport(' '.repeat(LIMITS.maxInputBytes + 1), 'big.svg'), /big.svg is larger than/);
});

test('rgbaToColor: #rrggbb at alpha 1, #rrggbbaa below, none at 0; channels clamped and rounded', () => {
  assert.equal(rgbaToColor(255, 0, 16), '#ff0010');
  assert.equal(rgbaToColor(255, 0, 16, 0.5), '#ff001080');
  assert.equal(rgbaToColor(1, 2, 3, 0), 'none');
  assert.equal(rgbaToColor(1, 2, 3, NaN), 'none');
  assert.equal(rgbaToColor(300, -4, 127.5, 2), '#ff0080');
});

// Independent references: hex by hand, and HSL -> RGB by the chroma formula (not CSS's form).
const hx = (v) => Math.round(Math.min(255, Math.max(0, v))).toString(16).padStart(2, '0');
function hslRef(h, s, l) {
  const C = (1 - Math.abs(2 * l - 1)) * s, hp = h / 60, X = C * (1 - Math.abs((hp % 2) - 1)), m = l - C / 2;
  const [r, g, b] = hp < 1 ? [C, X, 0] : hp < 2 ? [X, C, 0] : hp < 3 ? [0, C, X] : hp < 4 ? [0, X, C] : hp < 5 ? [X, 0, C] : [C, 0, X];
  return [(r + m) * 255, (g + m) * 255, (b + m) * 255];
}

test('parseColor: random rgb() and hsl() colours against independent references', () => {
  const rand = rng(99);
  for (let i = 0; i < 500; i++) {
    const r = Math.floor(rand() * 256), g = Math.floor(rand() * 256), b = Math.floor(rand() * 256), a = Math.round(rand() * 100) / 100;
    const want = a > 0 ? `#${hx(r)}${hx(g)}${hx(b)}${a < 1 ? hx(a * 255) : ''}` : 'none';
    assert.equal(parseColor(`rgba(${r}, ${g}, ${b}, ${a})`), want);
    assert.equal(parseColor(`rgb(${r} ${g} ${b} / ${a * 100}%)`), want);
    assert.equal(parseColor(`#${hx(r)}${hx(g)}${hx(b)}`.toUpperCase()), `#${hx(r)}${hx(g)}${hx(b)}`);
    const h = rand() * 360, s = rand(), l = rand();
    const [R, G, B] = hslRef(h, s, l);
    // Rounding at .5 may go either way between two exact formulas: compare channels to within one step.
    const got = parseColor(`hsl(${h}deg ${s * 100}% ${l * 100}%)`);
    const ch = [1, 3, 5].map((k) => parseInt(got.slice(k, k + 2), 16));
    [R, G, B].forEach((v, k) => assert.ok(Math.abs(ch[k] - v) <= 0.5 + 1e-9, `hsl(${h}, ${s}, ${l}) channel ${k}: ${ch[k]} vs ${v}`));
  }
});

test('parseViewBox: four numbers with positive size, by spaces or commas; anything else is none', () => {
  assert.deepEqual(parseViewBox('0 0 100 50'), [0, 0, 100, 50]);
  assert.deepEqual(parseViewBox(' -5,2.5 ,1e2   4 '), [-5, 2.5, 100, 4]);
  for (const bad of [null, '', '0 0 100', '0 0 100 50 1', '0 0 0 50', '0 0 100 -1', '0 0 a 1', '0 0 Infinity 1']) assert.equal(parseViewBox(bad), null, String(bad));
});

test('resolvePaint: none, a colour, currentColor, a pattern\'s fallback, a missing reference, each counted', () => {
  const warnings = new Map();
  const byId = new Map([['pat', { localName: 'pattern' }]]);
  const ctx = { byId, warnings, sheet: null };
  const style = { color: '#112233' };
  assert.equal(resolvePaint({ kind: 'none' }, style, ctx, 'fill'), 'none');
  assert.equal(resolvePaint({ kind: 'color', color: '#abcdef' }, style, ctx, 'fill'), '#abcdef');
  assert.equal(resolvePaint({ kind: 'current' }, style, ctx, 'stroke'), '#112233');
  assert.equal(resolvePaint({ kind: 'url', id: 'pat', fallback: { kind: 'color', color: '#00ff00' } }, style, ctx, 'fill'), '#00ff00');
  assert.equal(resolvePaint({ kind: 'url', id: 'nothing', fallback: null }, style, ctx, 'stroke'), 'none');
  assert.equal(resolvePaint({ kind: 'url', id: 'nothing', fallback: { kind: 'current' } }, style, ctx, 'stroke'), '#112233');
  assert.deepEqual(Object.fromEntries(warnings), { 'pattern-fill': 1, 'missingPaint-stroke': 2 });
  assert.equal(resolvePaint({ kind: 'bogus' }, style, ctx, 'fill'), 'none');
});

test('countGroups counts nested groups; describeWarnings names each kind with its count, in the person\'s words', () => {
  const g = (children) => ({ type: 'group', children }), s = { type: 'shape' };
  assert.equal(countGroups(g([s, g([s, g([])]), g([s])])), 3);
  assert.equal(countGroups(g([s, s])), 0);
  const w = new Map([['gradient-fill', 2], ['gradient-stroke', 1], ['text', 1], ['image', 3], ['mask', 1], ['useCycle', 2], ['hidden', 1]]);
  assert.deepEqual(describeWarnings(w, { blank: 1, badShapes: 2 }), [
    'gradient paint of 3 shapes replaced by its first colour',
    '1 text element skipped', '3 images skipped',
    'mask on 1 element ignored',
    '1 hidden element (display: none or visibility: hidden) left out',
    '2 <use>s that would repeat forever skipped',
    '1 shape that paint nothing (no fill, no stroke) left out',
    '2 shapes with unusable geometry skipped',
  ]);
  assert.deepEqual(describeWarnings(new Map([['gradient-stroke', 1]])), ['gradient stroke of 1 shape replaced by its first colour']);
  assert.deepEqual(describeWarnings(new Map()), []);
});
