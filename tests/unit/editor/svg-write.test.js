// The SVG writer's output for readers other than this app (issue 7, Export): no zero-length `C`
// from B-spline corners (the shape unchanged), colour alpha as fill-opacity / stroke-opacity, read
// back by the importer's own style code to the same colour and alpha; the export areas and names.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { writeSvg, pathData, splitColor } from '../../../src/editor/svg/write.js';
import { computeStyle, INITIAL } from '../../../src/editor/svg/style.js';
import { shapeCurves } from '../../../src/editor/svg/build.js';
import { documentToSvg } from '../../../src/editor/files-export.js';
import { exportPlan, baseName, exportFileName, pngSize, curvesBox } from '../../../src/editor/files-plan.js';
import { toBeziers } from '../../../src/splines/index.js';
import { restore } from '../../../src/doc/restore.js';
import { fillAlpha, strokeAlpha } from '../../../src/doc/style.js';
import { makeCurve } from '../helpers.js';

const key = (p) => ({ p });
const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const BOX = { x: 0, y: 0, w: 100, h: 100 };
const cubics = (d) => [...d.matchAll(/C([^CZ]*)/g)].map((m) => m[1].trim().split(/\s+/).map(Number));

// A B-spline with a corner: the key at (100.7, 0.1) four times (a quadruple key gives a piece
// whose four points are that key), and the clamped ends (tripled by the curve's evaluation).
const cornered = () => makeCurve('bspline', [[0.1, 0.3], [100.7, 0.1], [100.7, 0.1], [100.7, 0.1], [100.7, 0.1], [100, 100], [0, 100]].map(key), { id: 'b' });

test('pathData: no C whose four points coincide, and every other piece written as toBeziers gives it', () => {
  const c = cornered();
  const all = toBeziers(c);
  const single = all.filter((b) => b.every((p) => p[0] === b[0][0] && p[1] === b[0][1]));
  assert.ok(single.length >= 1, 'the test curve has a single-point piece to drop');
  const d = pathData(c);
  const start = /^M(\S+) (\S+)/.exec(d).slice(1).map(Number);
  let at = start;
  for (const q of cubics(d)) {
    assert.equal(q.length, 6);
    const pts = [at, [q[0], q[1]], [q[2], q[3]], [q[4], q[5]]];
    assert.ok(!pts.every((p) => p[0] === pts[0][0] && p[1] === pts[0][1]), `a zero-length C at ${at}`);
    at = pts[3];
  }
  // The same shape: the kept pieces are toBeziers' others, in order, to the written precision, and
  // each dropped piece is the point where the piece before it ends (so nothing is lost).
  const kept = all.filter((b) => !single.includes(b));
  const written = cubics(d);
  assert.equal(written.length, kept.length);
  kept.forEach((b, i) => written[i].forEach((v, j) => assert.ok(Math.abs(v - b[1 + (j >> 1)][j & 1]) <= 5e-7, `piece ${i}[${j}]`)));
  for (const b of single) {
    const i = all.indexOf(b);
    assert.ok(i > 0, 'not the first piece');
    assert.deepEqual(all[i - 1][3], b[0], 'a point on the path already');
  }
});

test('pathData: a curve without single-point pieces is written whole; a closed one ends with Z', () => {
  const c = { ...makeCurve('bezier', [[0, 0], [10, 0], [10, 10]].map(corner), { id: 'q' }), closed: true };
  const d = pathData(c);
  assert.equal(cubics(d).length, toBeziers(c).length);
  assert.match(d, /Z$/);
});

test('splitColor: #rgb, #rgba, #rrggbb and #rrggbbaa to #rrggbb and alpha; none stays none', () => {
  assert.deepEqual(splitColor('#FF000080'), { color: '#ff0000', alpha: 128 / 255 });
  assert.deepEqual(splitColor('#f008'), { color: '#ff0000', alpha: 0x88 / 255 });
  assert.deepEqual(splitColor('#123456'), { color: '#123456', alpha: 1 });
  assert.deepEqual(splitColor('#abc'), { color: '#aabbcc', alpha: 1 });
  assert.deepEqual(splitColor('none'), { color: 'none', alpha: 1 });
});

// The attributes of the first <path> of an SVG as the importer's style code computes them.
function readPaint(svg) {
  const tag = /<path ([^>]*)>/.exec(svg)[1];
  const spec = new Map([...tag.matchAll(/([a-z-]+)="([^"]*)"/g)].map((m) => [m[1], m[2]]));
  return { spec, style: computeStyle(spec, INITIAL, 100) };
}

test('#rrggbbaa is written as #rrggbb plus fill-opacity / stroke-opacity (times the style\'s own), and reads back the same', () => {
  const c = makeCurve('bezier', [[0, 0], [50, 0], [50, 50]].map(corner), { id: 'a' });
  c.closed = true;
  c.style = { ...c.style, fill: '#ff000080', fillOpacity: 0.5, stroke: '#00ff00cc', width: 2, strokeOpacity: 1, opacity: 1 };
  const doc = restore({ format: 'spline-studio', version: 2, curves: [c] });
  const svg = writeSvg(doc, BOX, null, { metadata: false });
  assert.doesNotMatch(svg, /#[0-9a-f]{8}"/i, 'no 8-digit colour in the file');
  const { spec, style } = readPaint(svg);
  assert.equal(spec.get('fill'), '#ff0000');
  assert.equal(spec.get('stroke'), '#00ff00');
  assert.equal(Number(spec.get('fill-opacity')), +(0.5 * 128 / 255).toFixed(6));
  assert.equal(Number(spec.get('stroke-opacity')), +(0xcc / 255).toFixed(6));
  // Read back: the same colour, and the alpha the app draws with (colour alpha x opacities).
  const s = doc.curves[0].style;
  const want = { fill: splitColor(s.fill).alpha * fillAlpha(s), stroke: splitColor(s.stroke).alpha * strokeAlpha(s) };
  assert.equal(style.fill.kind, 'color');
  assert.equal(splitColor(style.fill.color).color, '#ff0000');
  assert.equal(splitColor(style.stroke.color).color, '#00ff00');
  assert.ok(Math.abs(splitColor(style.fill.color).alpha * style.fillOpacity * style.opacity - want.fill) < 1e-6);
  assert.ok(Math.abs(splitColor(style.stroke.color).alpha * style.strokeOpacity * style.opacity - want.stroke) < 1e-6);
  // And on to a curve, as the import builds it (walk.js's paint from the computed style).
  const paint = { fill: style.fill.color, stroke: style.stroke.color, fillRule: style.fillRule, width: style.strokeWidth, opacity: style.opacity, fillOpacity: style.fillOpacity, strokeOpacity: style.strokeOpacity, linecap: style.linecap, linejoin: style.linejoin, dash: style.dash, dashOffset: style.dashOffset };
  const d = /<path [^>]*d="([^"]*)"/.exec(svg)[1];
  const got = shapeCurves({ type: 'shape', name: null, d, matrix: [1, 0, 0, 1, 0, 0], paint, tag: 'path' }, [1, 0, 0, 1, 0, 0]).curves[0].style;
  assert.equal(splitColor(got.fill).color, '#ff0000');
  assert.equal(splitColor(got.stroke).color, '#00ff00');
  assert.ok(Math.abs(splitColor(got.fill).alpha * fillAlpha(got) - want.fill) < 1e-6, 'the fill alpha read back');
  assert.ok(Math.abs(splitColor(got.stroke).alpha * strokeAlpha(got) - want.stroke) < 1e-6, 'the stroke alpha read back');
});

test('an opaque colour gets no opacity attribute; a background with alpha gets fill-opacity; transparent: no rect', () => {
  const c = makeCurve('bezier', [[0, 0], [50, 0]].map(corner), { id: 'a' });
  const doc = restore({ format: 'spline-studio', version: 2, curves: [c], scene: { background: '#0000ff40' } });
  const svg = writeSvg(doc, BOX);
  assert.doesNotMatch(readPaint(svg).spec.has('stroke-opacity') ? 'x' : '', /x/);
  assert.match(svg, /<rect data-background="scene" x="0" y="0" width="100" height="100" fill="#0000ff" fill-opacity="0.25098"\/>/);
  assert.doesNotMatch(writeSvg(doc, BOX, null, { background: null }), /<rect/);
});

test('export areas: Page is the scene rect with or without nodes, Content the padded box, Selection its curves only', () => {
  const a = makeCurve('bezier', [[0, 0], [100, 50]].map(corner), { id: 'a' });
  a.style.width = 4;
  const b = makeCurve('bezier', [[500, 500], [600, 520]].map(corner), { id: 'b' });
  const doc = restore({ format: 'spline-studio', version: 2, curves: [a, b], scene: { width: 640, height: 360 } });
  assert.deepEqual(exportPlan(doc).box, { x: 0, y: 0, w: 640, h: 360 });
  assert.match(documentToSvg(doc), /viewBox="0 0 640 360" width="640" height="360"/);
  const bw = b.style.width / 2;
  assert.deepEqual(exportPlan(doc, { area: 'content' }).box, { x: -12, y: -12, w: 600 + bw + 22, h: 520 + bw + 22 });
  const sel = documentToSvg(doc, null, { area: 'selection', only: ['a'] });
  assert.match(sel, /viewBox="-12 -12 124 74"/);
  assert.deepEqual([...sel.matchAll(/<path id="([^"]+)"/g)].map((m) => m[1]), ['a']);
  assert.doesNotMatch(sel, /<metadata/);
  assert.throws(() => exportPlan(doc, { area: 'selection', only: [] }), /nothing visible is selected/);
  assert.throws(() => exportPlan(restore({ format: 'spline-studio', version: 1, curves: [] }), { area: 'content' }), /no visible curves/);
  assert.equal(curvesBox([]), null);
});

test('names and sizes: after the file (folders and .spline.json / .json / .svg dropped), "drawing" without one', () => {
  assert.equal(baseName('/home/x/cat.spline.json'), 'cat');
  assert.equal(baseName('C:\\art\\cat.SVG'), 'cat');
  assert.equal(baseName('cat.json'), 'cat');
  assert.equal(baseName(''), 'drawing');
  assert.equal(baseName(null), 'drawing');
  assert.equal(exportFileName({ name: 'cat' }, 'png'), 'cat.png');
  assert.equal(exportFileName({ name: 'cat' }, 'svg', { area: 'selection' }), 'cat-selection.svg');
  assert.equal(exportFileName({ name: 'cat' }, 'png', { area: 'content' }), 'cat-content.png');
  assert.deepEqual(pngSize({ w: 400, h: 300 }, 3), [1200, 900]);
  assert.deepEqual(pngSize({ w: 100.2, h: 0.1 }, 1), [101, 1]);
});
