// Morph to... as a command (src/doc/morph.js): the first curve keeps its shape at the morph's time
// (exactly: Bezier form and subdivision change no shape), reaches the second's outline (mapped
// into its space) a second later, every shape key it already had reshaped alike; a node's
// contours pair by area and place, a contour without a partner grows from a point.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { approx, rng, randomCurve } from '../helpers.js';
import { restore } from '../../../src/doc/restore.js';
import { checkAnimation } from '../../../src/doc/scene.js';
import { morphCurve, morphNode } from '../../../src/doc/morph.js';
import { setShapeKey, shapeTrackFor } from '../../../src/doc/shapekeys.js';
import { curveAt } from '../../../src/anim/shapes.js';
import { pointAt, nearest, applyAffine } from '../../../src/splines/index.js';

const doc0 = (curves, nodes = []) => restore({ format: 'spline-studio', version: 3, curves, scene: { nodes }, animation: { duration: 5, tracks: [] } });
/** Largest distance from samples of a to the curve b (one side of a Hausdorff distance). */
const off = (a, b) => Math.max(...Array.from({ length: 201 }, (_, i) => nearest(b, pointAt(a, i / 200)).distance));

test('a curve morphs into another: its own shape at the time, the other\'s outline a second later, the other hidden, one valid document', () => {
  const rand = rng(12);
  const a = { ...randomCurve(rand, 'catmull-rom', { n: 5, closed: true, id: 'a' }), name: 'A' };
  const b = { ...randomCurve(rand, 'hermite', { n: 9, closed: true, id: 'b' }), name: 'B' };
  const doc = doc0([a, b]);
  const map = [1, 0, 0, 1, 30, -10];
  const r = morphCurve(doc, 'a', doc.curves[1], { time: 2, duration: 1, map, hide: 'b' });
  const out = restore(r.doc);
  checkAnimation(out);
  const at2 = curveAt(out, out.curves[0], 2), at3 = curveAt(out, out.curves[0], 3);
  assert.equal(at2.type, 'bezier');
  assert.equal(at2.keys.length, 9);
  assert.ok(off(at2, doc.curves[0]) < 1e-9 && off(doc.curves[0], at2) < 1e-9, 'the first keeps its shape');
  const moved = { ...doc.curves[1], keys: doc.curves[1].keys.map((k) => ({ ...k, p: applyAffine(map, k.p) })) };
  assert.ok(off(at3, moved) < 1e-9 && off(moved, at3) < 1e-9, 'and reaches the other\'s outline, in its space');
  assert.equal(out.curves[1].hidden, true);
  assert.equal(r.info.count, 9);
  assert.equal(r.info.markers.source.length, 9);
  assert.deepEqual(shapeTrackFor(out, 'a').keys.map((k) => k.time), [2, 3]);
});

test('a curve that already changes shape is reshaped in every shape key; a morph past the end lengthens the animation and says so', () => {
  const rand = rng(30);
  const a = { ...randomCurve(rand, 'bezier', { n: 4, closed: true, id: 'a' }), name: 'A' };
  let doc = doc0([a, { ...randomCurve(rand, 'bezier', { n: 10, closed: true, id: 'b' }), name: 'B' }]);
  doc = setShapeKey(doc, 'a', 0, doc.curves[0].keys);
  const other = randomCurve(rand, 'bezier', { n: 4, closed: true }).keys;
  doc = setShapeKey(doc, 'a', 1, other);
  const r = morphCurve(doc, 'a', doc.curves[1], { time: 4.5, shown: curveAt(doc, doc.curves[0], 4.5) });
  const t = shapeTrackFor(r.doc, 'a');
  assert.deepEqual(t.keys.map((k) => k.time), [0, 1, 4.5, 5.5]);
  assert.ok(t.keys.every((k) => k.shape.length === 10));
  // The earlier shape keys kept their shapes (subdivision), now with ten keys each.
  assert.ok(off({ ...r.doc.curves[0], keys: t.keys[1].shape }, { ...a, keys: other }) < 1e-9);
  assert.equal(r.doc.animation.duration, 5.5);
  assert.ok(r.info.notes.some((n) => /now 5.5 s long/.test(n)));
  checkAnimation(restore(r.doc));
});

test('open into closed: the closed outline is cut open at its start and the morph says so', () => {
  const rand = rng(6);
  const doc = doc0([{ ...randomCurve(rand, 'bezier', { n: 4, id: 'a' }), name: 'Line' }, { ...randomCurve(rand, 'bezier', { n: 5, closed: true, id: 'b' }), name: 'Ring' }]);
  const r = morphCurve(doc, 'a', doc.curves[1]);
  assert.equal(r.doc.curves[0].closed, false);
  assert.ok(r.info.cut);
  assert.ok(r.info.notes.some((n) => /cut open at its start point/.test(n)), r.info.notes.join(' / '));
});

test('a node morphs into another node\'s contours: "O" to "8", the second hole growing from a point', () => {
  const circle = (id, cx, cy, r, rev = false) => {
    const keys = [[1, 0], [0, 1], [-1, 0], [0, -1]].map(([x, y]) => ({ p: [cx + r * x, cy + r * y], in: [cx + r * (x + 0.55 * y), cy + r * (y - 0.55 * x)], out: [cx + r * (x - 0.55 * y), cy + r * (y + 0.55 * x)], continuity: 'C1' }));
    if (rev) { keys.reverse(); for (const k of keys) [k.in, k.out] = [k.out, k.in]; }
    return { id, name: id, type: 'bezier', closed: true, keys, style: { fill: '#3366ff' } };
  };
  const curves = [circle('o', 0, 0, 100), circle('o-hole', 0, 0, 50, true), circle('e', 300, 0, 110), circle('e-top', 300, -45, 35, true), circle('e-bottom', 300, 50, 45, true)];
  const doc = doc0(curves, [{ id: 'O', shape: { curves: ['o', 'o-hole'], fillRule: 'nonzero' } }, { id: '8', shape: { curves: ['e', 'e-top', 'e-bottom'], fillRule: 'nonzero' } }]);
  const targets = doc.curves.slice(2);
  const r = morphNode(doc, 'O', targets, { map: [1, 0, 0, 1, -300, 0], hide: targets.map((c) => c.id) });
  const out = restore(r.doc);
  checkAnimation(out);
  assert.deepEqual(r.info.pairs, [['o', 0], ['o-hole', 2]]);
  assert.equal(r.info.grown.length, 1);
  assert.ok(r.info.notes.some((n) => /2 contours and the other node 3/.test(n) && /grows from a point/.test(n)), r.info.notes.join(' / '));
  const node = out.scene.nodes.find((n) => n.id === 'O');
  assert.equal(node.shape.curves.length, 3);
  const grown = out.curves.find((c) => c.id === r.info.grown[0]);
  const start = curveAt(out, grown, 0), end = curveAt(out, grown, 1);
  assert.ok(start.keys.every((k) => Math.hypot(k.p[0] - start.keys[0].p[0], k.p[1] - start.keys[0].p[1]) < 1e-9), 'a point at first');
  approx(end.keys.map((k) => k.p), targets[1].keys.map((k) => [k.p[0] - 300, k.p[1]]), 1e-9);
  // Holes stay holes: a nonzero compound keeps each contour's direction.
  const hole = curveAt(out, out.curves.find((c) => c.id === 'o-hole'), 1);
  approx(hole.keys.map((k) => k.p).sort((p, q) => p[0] - q[0] || p[1] - q[1]), targets[2].keys.map((k) => [k.p[0] - 300, k.p[1]]).sort((p, q) => p[0] - q[0] || p[1] - q[1]), 1e-9);
});
