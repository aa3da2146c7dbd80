// From the SVG walk's tree to curves and nodes (src/editor/svg/build.js), the geometry helpers
// (geometry.js), the safety checks that run before any parser (read.js) and the SVG writer
// (write.js), in node without a DOM.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { planImport, shapeCurves } from '../../../src/editor/svg/build.js';
import { parseTransform, viewBoxMatrix, decompose, multiply, applyMatrix, shapeToPath, parseLength } from '../../../src/editor/svg/geometry.js';
import { precheck, describeXmlError, MAX_SVG_CHARS, runSliced } from '../../../src/editor/svg/read.js';
import { writeSvg, localMatrix } from '../../../src/editor/svg/write.js';
import { restore } from '../../../src/doc/restore.js';

const EPS = 1e-12;
const near = (a, b, eps = EPS, what = '') => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= eps * Math.max(1, Math.abs(b[i])), `${what}[${i}]: ${v} vs ${b[i]}`));
const paint = (over = {}) => ({ fill: '#000000', stroke: 'none', fillRule: 'nonzero', width: 1, opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: 'butt', linejoin: 'miter', dash: null, dashOffset: 0, ...over });
const shape = (d, over = {}, matrix = [1, 0, 0, 1, 0, 0]) => ({ type: 'shape', name: null, d, matrix, paint: paint(over), tag: 'path' });
const group = (children, matrix = [1, 0, 0, 1, 0, 0], extra = {}) => ({ type: 'group', name: null, matrix, opacity: 1, children, ...extra });
const plan = (root, opts) => { const g = planImport(root, opts); let s; do s = g.next(); while (!s.done); return s.value; };

// A seeded generator for property cases.
function rng(seed) { return () => { seed = (seed * 1664525 + 1013904223) >>> 0; return seed / 2 ** 32; }; }

test('a path of two subpaths is one node filled with its fill-rule; one subpath is a free curve', () => {
  const ring = shape('M0 0H10V10H0Z M3 3H7V7H3Z', { fillRule: 'evenodd', fill: '#000080' });
  const dot = shape('M20 0H30V10H20Z');
  const { curves, nodes } = plan(group([ring, dot]));
  assert.equal(curves.length, 3);
  assert.equal(nodes.length, 1);
  assert.deepEqual(nodes[0].curves, [0, 1]);
  assert.equal(nodes[0].fillRule, 'evenodd');
  assert.ok(curves.every((c) => c.closed));
});

test('a single even-odd subpath is a compound node too (a self-crossing star keeps its hole)', () => {
  const { nodes } = plan(group([shape('M0 0L10 10L10 0L0 10Z', { fillRule: 'evenodd' })]));
  assert.equal(nodes.length, 1);
  assert.equal(nodes[0].fillRule, 'evenodd');
});

test('a filled open subpath stays one open curve with its fill and stroke (the renderers close it for the fill, as SVG does)', () => {
  const { curves } = shapeCurves(shape('M0 0C10 0 10 10 0 10', { stroke: '#ff0000', width: 2 }), [1, 0, 0, 1, 0, 0]);
  assert.equal(curves.length, 1);
  assert.equal(curves[0].closed, false);
  assert.equal(curves[0].style.fill, '#000000');
  assert.equal(curves[0].style.stroke, '#ff0000');
});

test('a shape that paints nothing is left out and counted', () => {
  const r = plan(group([shape('M0 0H24V24H0Z', { fill: 'none', stroke: 'none' }), shape('M1 1H2V2Z')]));
  assert.equal(r.curves.length, 1);
  assert.equal(r.stats.blank, 1);
});

test('groups: a translate-rotate-scale matrix becomes the node\'s channels, exactly (world matrix to 1e-12)', () => {
  const random = rng(7);
  for (let k = 0; k < 50; k++) {
    const a = (random() - 0.5) * 700, sx = 0.1 + random() * 5, sy = (random() < 0.3 ? -1 : 1) * (0.1 + random() * 5);
    const m = parseTransform(`translate(${random() * 400 - 200} ${random() * 400 - 200}) rotate(${a}) scale(${sx} ${sy})`);
    const { nodes, curves } = plan(group([group([shape(`M${random() * 50} 0H60V40H0Z`)], m)]), { mode: 'groups' });
    assert.equal(nodes.length, 1);
    const n = nodes[0];
    near(localMatrix(n), m, 1e-9, `case ${k}`);
    const b = curves[0].keys.map((q) => q.p);
    near(n.pivot, [(Math.min(...b.map((p) => p[0])) + 60) / 2, 20], 1e-9, 'the pivot is the centre of what the node holds');
    assert.deepEqual(curves[0].keys[1].p, [60, 0], 'curves stay in the node\'s own coordinates');
  }
});

test('groups: a skewed matrix cannot be node channels, so it is baked into the curves below', () => {
  const m = parseTransform('skewX(30) translate(5 5)');
  assert.equal(decompose(m), null);
  const { nodes, curves } = plan(group([group([shape('M0 0H10V10Z')], m)]), { mode: 'groups' });
  assert.deepEqual(nodes[0].scale, [1, 1]);
  assert.equal(nodes[0].rotate, 0);
  near(localMatrix(nodes[0]), [1, 0, 0, 1, 0, 0], EPS, 'identity node');
  near(curves[0].keys[2].p, applyMatrix(m, [10, 10]), EPS, 'baked');
});

test('groups: drawing order is kept when shapes follow a child node', () => {
  const g = group([shape('M0 0H1V1Z'), shape('M0 0H1V1Z M2 2H3V3Z'), shape('M5 5H6V6Z')], [1, 0, 0, 1, 10, 0], { name: 'Layer' });
  const { nodes, curves } = plan(group([g]), { mode: 'groups' });
  assert.deepEqual(nodes.map((n) => [n.name, n.parent, n.curves]), [['Layer', null, [0]], ['Path', 0, [1, 2]], ['Layer (shapes)', 0, [3]]]);
  assert.equal(curves.length, 4);
});

test('flat: every matrix and opacity is baked; stroke widths and dashes scale by sqrt|det|', () => {
  const inner = shape('M0 0H10V10Z', { stroke: '#000000', width: 2, dash: [1, 2], dashOffset: 1, opacity: 0.5 }, [2, 0, 0, 2, 0, 0]);
  const { nodes, curves } = plan(group([group([inner], [1, 0, 0, 4.5, 3, 0], { opacity: 0.5 })]), { mode: 'flat' });
  assert.equal(nodes.length, 0);
  const c = curves[0];
  near(c.keys[1].p, [23, 0], EPS, 'scaled and moved');
  near([c.style.width], [2 * Math.sqrt(2 * 2 * 4.5)], 1e-11, 'width');
  near(c.style.dash, [Math.sqrt(18), 2 * Math.sqrt(18)], 1e-11, 'dash');
  near([c.style.dashOffset], [Math.sqrt(18)], 1e-11, 'dash offset');
  assert.equal(c.style.opacity, 0.25);
});

test('room: shapes past the document\'s limit are left out whole and counted', () => {
  const shapes = Array.from({ length: 5 }, (_, i) => shape(`M${i} 0H${i + 1}V1Z`));
  shapes.splice(2, 0, shape('M0 0H1V1Z M2 2H3V3Z'));
  const r = plan(group(shapes), { room: { curves: 4, nodes: 10 } });
  assert.equal(r.curves.length, 4);
  assert.equal(r.stats.dropped, 3, 'the compound (2 curves) fills the room; the three after it are dropped');
  assert.equal(r.stats.shapes, 3);
});

test('empty groups make no nodes; restore() accepts what the plan makes', () => {
  const { curves, nodes } = plan(group([group([group([])]), group([shape('M0 0H1V1Z M2 2H3V3Z', { fill: '#ff000080', fillOpacity: 0.5, linecap: 'square', linejoin: 'bevel', dash: [2, 1] })], [0, 1, -1, 0, 5, 5])]));
  assert.equal(nodes.length, 1, 'the group around one compound path is that one node');
  assert.equal(nodes[0].fillRule, 'nonzero');
  const ids = curves.map((_, i) => `c${i}`);
  const key = new Map(nodes.map((n, i) => [n.key, `n${i + 1}`]));
  const doc = restore({
    format: 'spline-studio', version: 2, curves: curves.map((c, i) => ({ ...c, id: ids[i] })),
    scene: { nodes: nodes.map((n) => ({ id: key.get(n.key), name: n.name ?? 'x', parent: n.parent === null ? null : key.get(n.parent), shape: { curves: n.curves.map((i) => ids[i]), fillRule: n.fillRule }, pivot: n.pivot, translate: n.translate, rotate: n.rotate, scale: n.scale, opacity: n.opacity })) },
  });
  assert.equal(doc.scene.nodes[0].rotate, 90);
  assert.deepEqual(doc.curves[0].style, { stroke: 'none', fill: '#ff000080', width: 1, fillOpacity: 0.5, linecap: 'square', linejoin: 'bevel', dash: [2, 1] });
});

test('transform lists compose left to right; an unreadable list is ignored whole, as browsers do', () => {
  const m = parseTransform('translate(10,20) rotate(90) scale(2, 3)');
  near(m, multiply(multiply([1, 0, 0, 1, 10, 20], [0, 1, -1, 0, 0, 0]), [2, 0, 0, 3, 0, 0]), EPS);
  near(parseTransform('rotate(90 10 10)'), [0, 1, -1, 0, 20, 0], EPS);
  near(parseTransform('matrix(1 2 3 4 5 6)'), [1, 2, 3, 4, 5, 6], EPS);
  for (const bad of ['translate(1 2', 'scale(a)', 'rotate(1 2)', 'translate(1) bogus(2)', 'matrix(1 2 3)']) assert.deepEqual(parseTransform(bad), [1, 0, 0, 1, 0, 0], bad);
});

test('viewBox into a viewport: meet, slice and none (SVG 2 section 8.2)', () => {
  near(viewBoxMatrix([0, 0, 24, 24], 0, 0, 48, 96), [2, 0, 0, 2, 0, 24], EPS, 'xMidYMid meet');
  near(viewBoxMatrix([0, 0, 24, 24], 0, 0, 48, 96, 'xMinYMax slice'), [4, 0, 0, 4, 0, 0], EPS, 'slice');
  near(viewBoxMatrix([10, 10, 24, 24], 0, 0, 48, 96, 'xMaxYMax meet'), [2, 0, 0, 2, -20, 28], EPS, 'xMaxYMax');
  near(viewBoxMatrix([0, 0, 24, 24], 5, 5, 48, 96, 'none'), [2, 0, 0, 4, 5, 5], EPS, 'none');
});

test('decompose: T R S with a mirrored axis; skew and singular matrices are refused', () => {
  const m = multiply(multiply([1, 0, 0, 1, 3, 4], [Math.cos(1), Math.sin(1), -Math.sin(1), Math.cos(1), 0, 0]), [2, 0, 0, -0.5, 0, 0]);
  const d = decompose(m);
  near([d.rotate, ...d.scale, ...d.translate], [(1 * 180) / Math.PI, 2, -0.5, 3, 4], 1e-12);
  assert.equal(decompose([0, 0, 0, 0, 1, 1]), null);
  assert.equal(decompose([1, 0, 0.5, 1, 0, 0]), null);
});

test('basic shapes as path data; lengths with units', () => {
  const e = (tag, attrs) => ({ localName: tag, getAttribute: (n) => attrs[n] ?? null });
  assert.equal(shapeToPath(e('rect', { x: '1', y: '2', width: '3', height: '4' })), 'M1 2H4V6H1Z');
  assert.equal(shapeToPath(e('rect', { width: '0', height: '4' })), null);
  assert.equal(shapeToPath(e('polygon', { points: '0,0 10,0 10,10 5' })), 'M0 0L10 0L10 10Z', 'an odd number is dropped');
  assert.equal(shapeToPath(e('line', { x1: '10%', x2: '1in' }), [200, 100]), 'M20 0L96 0');
  assert.equal(parseLength('2pt'), 8 / 3);
  assert.ok(Number.isNaN(parseLength('2furlongs')));
});

test('before any parser: entity declarations are refused, and files over the size limit', () => {
  const bomb = '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]><svg xmlns="http://www.w3.org/2000/svg"><text>&b;</text></svg>';
  assert.throws(() => precheck(bomb), /declares XML entities/);
  assert.throws(() => precheck('<!doctype svg [ <!entity x SYSTEM "file:///etc/passwd"> ]><svg/>'), /declares XML entities/);
  assert.doesNotThrow(() => precheck('<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd"><svg/>'));
  assert.throws(() => precheck('x'.repeat(MAX_SVG_CHARS + 1)), /larger than the SVG limit of 16 MiB/);
});

test('malformed XML is described by line and column, never in the parser\'s words', () => {
  const text = '<svg xmlns="http://www.w3.org/2000/svg">\n  <path d="M0 0"/>\n  <g><path d="M1 1"></g>\n</svg>';
  const chromium = 'This page contains the following errors:error on line 3 at column 24: Opening and ending tag mismatch: path line 0 and g\nBelow is a rendering of the page up to the first error.';
  const m = describeXmlError(chromium, text);
  assert.equal(m, 'it is not well-formed XML: the error is at line 3, column 24 (near "<g><path d="M1 1"></g>")');
  assert.doesNotMatch(m, /This page|mismatch|rendering/);
  assert.equal(describeXmlError('garbled', text), 'it is not well-formed XML');
});

test('runSliced yields to the event loop between slices and can be cancelled', async () => {
  let turns = 0;
  const timer = setInterval(() => turns++, 0);
  function* slow() { for (let i = 0; i < 40; i++) { const t = Date.now(); while (Date.now() - t < 2); yield i; } return 'done'; }
  assert.equal(await runSliced(slow(), { budget: 5 }), 'done');
  clearInterval(timer);
  assert.ok(turns > 0, 'timers ran during the work');
  const ctrl = new AbortController();
  await assert.rejects(runSliced(slow(), { budget: 1, signal: ctrl.signal, progress: () => ctrl.abort() }), (e) => e.cancelled === true);
});

test('SVG export: a compound node is one <path> with its fill-rule; nodes nest as <g> with their own matrices; paint as attributes', () => {
  const sq = (id, x, w) => ({ id, name: id, type: 'bezier', closed: true, style: { stroke: '#ff0000', fill: '#00ff00', width: 2, opacity: 0.5, dash: [3, 1], linecap: 'butt' }, keys: [[x, x], [x + w, x], [x + w, x + w], [x, x + w]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
  const doc = restore({
    format: 'spline-studio', version: 2, curves: [sq('outer', 0, 10), sq('hole', 3, 4), sq('free', 20, 5)],
    scene: { nodes: [
      { id: 'p', name: 'Parent', translate: [5, 0], scale: [2, 2] },
      { id: 'k', name: 'Ring', parent: 'p', rotate: 90, pivot: [5, 5], opacity: 0.5, shape: { curves: ['outer', 'hole'], fillRule: 'evenodd' } },
    ] },
  });
  const svg = writeSvg(doc, { x: 0, y: 0, w: 100, h: 100 });
  const paths = svg.match(/<path [^>]*>/g);
  assert.equal(paths.length, 2, 'the ring is one path, the free curve another');
  assert.match(paths[0], /fill-rule="evenodd"/);
  assert.match(paths[0], /data-curves="outer hole"/);
  assert.equal(paths[0].match(/d="([^"]*)"/)[1].split('M').length - 1, 2, 'both subpaths in one d');
  assert.match(paths[1], /stroke-dasharray="3 1" .*opacity="0.5"/);
  assert.match(paths[1], /stroke-linecap="butt"/);
  const gs = [...svg.matchAll(/<g data-node="(\w+)"(?: transform="matrix\(([^)]*)\)")?(?: opacity="([^"]*)")?>/g)];
  assert.deepEqual(gs.map((g) => g[1]), ['p', 'k']);
  near(gs[0][2].split(' ').map(Number), localMatrix(doc.scene.nodes[0]), 1e-6, 'parent');
  near(gs[1][2].split(' ').map(Number), localMatrix(doc.scene.nodes[1]), 1e-6, 'child, relative to its parent');
  assert.equal(gs[1][3], '0.5');
  assert.ok(svg.indexOf('data-node="k"') < svg.indexOf('</g>'), 'the child is inside the parent');
});
