// The Curves list in drawing order (issue 15.2): a node's curves are one item, listed under the
// node where its first curve stands; moving an item keeps each node's curves together.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { drawingItems, moveInDrawing } from '../../../src/editor/panels/curves/items.js';

const square = (id, x = 0, extra = {}) => ({
  id, type: 'bezier', closed: true, style: { stroke: '#000000', fill: 'none', width: 2, ...extra },
  keys: [[x, 0], [x + 10, 0], [x + 10, 10], [x, 10]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});
const doc0 = () => restore({
  format: 'spline-studio', version: 2,
  curves: [square('a'), square('b', 20, { dash: [4, 2], dashOffset: 1 }), square('c', 40), square('d', 60)],
  scene: { nodes: [{ id: 'n1', shape: { curves: ['b', 'd'] } }, { id: 'n2', shape: { curves: ['c'] } }] },
});

describe('the Curves list in drawing order', () => {
  test('a node is one item where its first curve stands; its curves in its own order', () => {
    const items = drawingItems(doc0()).map((it) => [it.node?.id ?? null, it.ids]);
    assert.deepEqual(items, [[null, ['a']], ['n1', ['b', 'd']], ['n2', ['c']]]);
  });

  test('moving an item swaps it with its neighbour and keeps each node\'s curves together', () => {
    const up = moveInDrawing(doc0(), 'a', +1);
    assert.deepEqual(up.curves.map((c) => c.id), ['b', 'd', 'a', 'c']);
    assert.deepEqual(drawingItems(up).map((it) => it.node?.id ?? it.ids[0]), ['n1', 'a', 'n2']);
    const node = moveInDrawing(doc0(), 'n2', -1);
    assert.deepEqual(drawingItems(node).map((it) => it.node?.id ?? it.ids[0]), ['a', 'n2', 'n1']);
    const d = doc0();
    assert.equal(moveInDrawing(d, 'n2', +1), d, 'the top item cannot go up');
    const inside = moveInDrawing(doc0(), 'b', +1);
    assert.deepEqual(inside.scene.nodes[0].shape.curves, ['d', 'b'], 'a curve in a node moves within it');
    assert.deepEqual(restore(up), up);
  });
});
