// Curves moving between nodes keep their picture (issue 15.2): mapCurves maps keys exactly and
// scales widths and dashes by the map's area scale; addCurvesToNode releases them from their old
// node; reorderNodeCurve reorders within a node.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { mapCurves, addCurvesToNode, reorderNodeCurve, makeNode } from '../../../src/doc/nodes.js';
import { approx } from '../helpers.js';

const square = (id, x = 0, extra = {}) => ({
  id, type: 'bezier', closed: true, style: { stroke: '#000000', fill: 'none', width: 2, ...extra },
  keys: [[x, 0], [x + 10, 0], [x + 10, 10], [x, 10]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});
const doc0 = () => restore({
  format: 'spline-studio', version: 2,
  curves: [square('a'), square('b', 20, { dash: [4, 2], dashOffset: 1 }), square('c', 40), square('d', 60)],
  scene: { nodes: [{ id: 'n1', shape: { curves: ['b', 'd'] } }, { id: 'n2', shape: { curves: ['c'] } }] },
});

describe('curves between nodes', () => {
  test('mapCurves maps keys by the matrix and widths and dashes by its area scale', () => {
    const d = doc0();
    const out = mapCurves(d, ['b'], () => [2, 0, 0, 2, 5, 7]);
    const b = out.curves.find((c) => c.id === 'b');
    approx(b.keys.map((k) => k.p), [[45, 7], [65, 7], [65, 27], [45, 27]], 1e-12);
    assert.equal(b.style.width, 4);
    assert.deepEqual(b.style.dash, [8, 4]);
    assert.equal(b.style.dashOffset, 2);
    assert.equal(out.curves[0], d.curves[0], 'other curves shared');
    assert.deepEqual(restore(out), out);
  });

  test('addCurvesToNode appends in document order and takes curves out of their old node', () => {
    const out = addCurvesToNode(doc0(), 'n2', ['d', 'a', 'b']);
    assert.deepEqual(out.scene.nodes.find((n) => n.id === 'n2').shape.curves, ['c', 'a', 'b', 'd']);
    assert.deepEqual(out.scene.nodes.find((n) => n.id === 'n1').shape.curves, []);
    assert.deepEqual(restore(out), out);
    assert.throws(() => addCurvesToNode(doc0(), 'n2', ['zz']), /unknown curve/);
  });

  test('reorderNodeCurve moves a curve within its node', () => {
    const out = reorderNodeCurve(doc0(), 'n1', 'b', 1);
    assert.deepEqual(out.scene.nodes[0].shape.curves, ['d', 'b']);
    assert.equal(reorderNodeCurve(out, 'n1', 'b', 5).scene.nodes[0].shape.curves[1], 'b', 'clamped');
  });

  test('makeNode of curves from two nodes: its pivot is the centre of their box', () => {
    const r = makeNode(doc0(), ['a', 'c']);
    assert.deepEqual(r.doc.scene.nodes.at(-1).pivot, [25, 5]);
    assert.deepEqual(r.doc.scene.nodes.find((n) => n.id === 'n2').shape.curves, []);
  });
});
