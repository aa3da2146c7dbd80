// Node commands (src/doc/nodes.js) and the curve commands' care for references (commands.js):
// pure, deep-frozen inputs unchanged, unchanged parts shared, every output valid.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  makeNode, removeNode, setNodeProps, setParent, reorderNode, nodeOfCurve, nodeById, newNodeId, detachCurves, setSceneProps,
} from '../../../src/doc/nodes.js';
import { removeCurve, duplicateCurve, deleteKeys, updateCurve, curveById, convertCurve } from '../../../src/doc/commands.js';
import { fixture, run } from './scene-fixture.js';

const ids = (list) => list.map((x) => x.id);

describe('nodes: lookups', () => {
  test('nodeById, nodeOfCurve, newNodeId', () => {
    const d = fixture();
    assert.equal(nodeById(d, 'b').name, 'B');
    assert.equal(nodeById(d, 'zz'), null);
    assert.equal(nodeOfCurve(d, 'c3').id, 'b');
    assert.equal(nodeOfCurve(d, 'c5'), null);
    assert.equal(newNodeId(d), 'n1');
  });
});

describe('makeNode', () => {
  test('a new node on top with the curves, pivot at the centre of their bounds, defaults', () => {
    const d = fixture();
    const { doc, id } = run((x) => makeNode(x, ['c5', 'c4']), d);
    assert.equal(id, 'n1');
    assert.deepEqual(doc.scene.nodes.at(-1), {
      id: 'n1', name: 'Node 4', parent: null, hidden: false, shape: { curves: ['c4', 'c5'], fillRule: null },
      pivot: [50, 1], translate: [0, 0], rotate: 0, scale: [1, 1], opacity: 1,
    }, 'curves in document order; bounds x 0..100, y 0..2');
    for (let i = 0; i < 3; i++) assert.equal(doc.scene.nodes[i], d.scene.nodes[i], 'other nodes shared');
    assert.equal(doc.animation, d.animation);
    assert.equal(doc.curves, d.curves);
  });

  test('curves move out of their previous node; name and parent options', () => {
    const { doc } = run((x) => makeNode(x, ['c2', 'c3'], { name: 'Group', parent: 'c' }));
    assert.deepEqual(nodeById(doc, 'a').shape.curves, ['c1']);
    assert.deepEqual(nodeById(doc, 'b').shape.curves, []);
    const n = nodeById(doc, 'n1');
    assert.equal(n.name, 'Group');
    assert.equal(n.parent, 'c');
    assert.deepEqual(n.pivot, [2.5, 17.5]);
  });

  test('no curves: pivot [0, 0]; a name in use is skipped; long names cut to 200', () => {
    const d = run((x) => setNodeProps(x, 'a', { name: 'Node 4' }));
    const { doc } = run((x) => makeNode(x, []), d);
    assert.equal(nodeById(doc, 'n1').name, 'Node 5');
    assert.deepEqual(nodeById(doc, 'n1').pivot, [0, 0]);
    assert.equal(nodeById(makeNode(d, [], { name: 'x'.repeat(300) }).doc, 'n1').name.length, 200);
  });

  test('unknown curves or parent: RangeError', () => {
    assert.throws(() => makeNode(fixture(), ['c9']), { name: 'RangeError', message: 'unknown curve "c9"' });
    assert.throws(() => makeNode(fixture(), [], { parent: 'zz' }), { name: 'RangeError', message: 'unknown parent node "zz"' });
  });
});

describe('removeNode', () => {
  test('removes the node, its tracks and its curves; children move up to its parent', () => {
    const d = fixture();
    const out = run((x) => removeNode(x, 'b'), d);
    assert.deepEqual(ids(out.scene.nodes), ['a', 'c']);
    assert.equal(nodeById(out, 'c').parent, 'a');
    assert.deepEqual(ids(out.animation.tracks), ['t1', 't3', 't4']);
    assert.deepEqual(ids(out.curves), ['c1', 'c2', 'c4', 'c5']);
    assert.equal(out.curves[0], d.curves[0], 'other curves shared');
  });

  test('its curves gone, path tracks of other nodes that follow them go too', () => {
    const out = run((x) => removeNode(x, 'a'));
    assert.deepEqual(ids(out.curves), ['c3', 'c4', 'c5']);
    assert.deepEqual(ids(out.animation.tracks), ['t2', 't3'], 't4 followed c1');
    assert.equal(nodeById(out, 'b').parent, null);
  });

  test('withCurves false: the curves stay, free', () => {
    const d = fixture();
    const out = run((x) => removeNode(x, 'a', { withCurves: false }), d);
    assert.equal(out.curves, d.curves);
    assert.equal(nodeOfCurve(out, 'c1'), null);
    assert.deepEqual(ids(out.animation.tracks), ['t2', 't3', 't4']);
  });

  test('an unknown node: the document itself', () => {
    const d = fixture();
    assert.equal(removeNode(d, 'zz'), d);
  });
});

describe('setNodeProps', () => {
  test('sets each property; fillRule goes into the shape; other nodes shared', () => {
    const d = fixture();
    const out = run((x) => setNodeProps(x, 'b', { name: 'Wheel', hidden: true, pivot: [1, 2], translate: [3, -4], rotate: 45, scale: [2, 0.5], opacity: 0.25, fillRule: 'evenodd' }), d);
    assert.deepEqual(nodeById(out, 'b'), {
      id: 'b', name: 'Wheel', parent: 'a', hidden: true, shape: { curves: ['c3'], fillRule: 'evenodd' },
      pivot: [1, 2], translate: [3, -4], rotate: 45, scale: [2, 0.5], opacity: 0.25,
    });
    assert.equal(out.scene.nodes[0], d.scene.nodes[0]);
    assert.equal(out.curves, d.curves);
    assert.equal(out.animation, d.animation);
  });

  test('opacity is clamped to [0, 1]; -0 becomes 0; fillRule null', () => {
    const out = run((x) => setNodeProps(setNodeProps(x, 'a', { fillRule: 'nonzero' }), 'a', { opacity: 7, rotate: -0, fillRule: null }));
    assert.equal(nodeById(out, 'a').opacity, 1);
    assert.ok(Object.is(nodeById(out, 'a').rotate, 0));
    assert.equal(nodeById(out, 'a').shape.fillRule, null);
    assert.equal(nodeById(setNodeProps(fixture(), 'a', { opacity: -1 }), 'a').opacity, 0);
  });

  test('bad values and unknown properties: RangeError', () => {
    const d = fixture();
    assert.throws(() => setNodeProps(d, 'a', { rotate: NaN }), RangeError);
    assert.throws(() => setNodeProps(d, 'a', { translate: [1] }), RangeError);
    assert.throws(() => setNodeProps(d, 'a', { scale: [1, 2e9] }), RangeError);
    assert.throws(() => setNodeProps(d, 'a', { fillRule: 'odd' }), RangeError);
    assert.throws(() => setNodeProps(d, 'a', { rotation: 5 }), /unknown node property "rotation"/);
    assert.equal(setNodeProps(d, 'zz', { name: 'x' }), d);
  });
});

describe('setParent', () => {
  test('re-parents a node; null makes it top level', () => {
    const out = run((x) => setParent(x, 'c', 'a'));
    assert.equal(nodeById(out, 'c').parent, 'a');
    assert.equal(nodeById(run((x) => setParent(x, 'b', null)), 'b').parent, null);
    const d = fixture();
    assert.equal(setParent(d, 'b', 'a'), d, 'the same parent: no change');
  });

  test('a cycle or an unknown id: RangeError with a clear message', () => {
    const d = fixture();
    assert.throws(() => setParent(d, 'a', 'c'), { name: 'RangeError', message: 'node "A" cannot go inside "C", which is inside it' });
    assert.throws(() => setParent(d, 'a', 'a'), { name: 'RangeError', message: 'node "A" cannot be its own parent' });
    assert.throws(() => setParent(d, 'zz', null), { name: 'RangeError', message: 'unknown node "zz"' });
    assert.throws(() => setParent(d, 'a', 'zz'), { name: 'RangeError', message: 'unknown parent node "zz"' });
  });
});

describe('reorderNode, setSceneProps', () => {
  test('reorderNode moves a node in the list and clamps', () => {
    const d = fixture();
    assert.deepEqual(ids(run((x) => reorderNode(x, 'a', 2)).scene.nodes), ['b', 'c', 'a']);
    assert.deepEqual(ids(run((x) => reorderNode(x, 'c', -4)).scene.nodes), ['c', 'a', 'b']);
    assert.equal(reorderNode(d, 'b', 1), d);
    assert.equal(reorderNode(d, 'zz', 0), d);
  });

  test('setSceneProps sets width, height and background (lower case); checks them', () => {
    const d = fixture();
    const out = run((x) => setSceneProps(x, { width: 1920, height: 1080, background: '#FFAA00' }), d);
    assert.deepEqual({ ...out.scene, nodes: null }, { width: 1920, height: 1080, background: '#ffaa00', nodes: null });
    assert.equal(out.scene.nodes, d.scene.nodes);
    assert.equal(run((x) => setSceneProps(x, { background: 'none' })).scene.background, 'none');
    for (const bad of [{ width: 0 }, { height: 16385 }, { width: 10.5 }, { background: 'red' }, { depth: 3 }]) {
      assert.throws(() => setSceneProps(d, bad), RangeError, JSON.stringify(bad));
    }
  });
});

describe('curve commands keep references valid', () => {
  test('removeCurve takes the curve out of its node and removes path tracks that follow it', () => {
    const d = fixture();
    const out = run((x) => removeCurve(x, 'c1'), d);
    assert.deepEqual(nodeById(out, 'a').shape.curves, ['c2']);
    assert.deepEqual(ids(out.animation.tracks), ['t1', 't2', 't3']);
    assert.equal(out.scene.nodes[1], d.scene.nodes[1]);
    const free = run((x) => removeCurve(x, 'c5'), d);
    assert.equal(free.scene, d.scene, 'a free curve: scene shared');
    assert.equal(free.animation, d.animation);
  });

  test('deleteKeys down to one key and updateCurve returning null clean up too', () => {
    assert.deepEqual(ids(run((x) => deleteKeys(x, 'c4', [0]).doc).animation.tracks), ['t1', 't3', 't4']);
    assert.deepEqual(nodeById(run((x) => updateCurve(x, 'c3', () => null)), 'b').shape.curves, []);
  });

  test('duplicateCurve of a node\'s curve puts the copy in the same node, after the original', () => {
    const { doc, id } = run((x) => duplicateCurve(x, 'c1'));
    assert.deepEqual(nodeById(doc, 'a').shape.curves, ['c1', id, 'c2']);
    const free = run((x) => duplicateCurve(x, 'c5'));
    assert.equal(nodeOfCurve(free.doc, free.id), null);
  });

  test('convertCurve keeps the id, so nodes and path tracks still refer to it', () => {
    const out = run((x) => convertCurve(x, 'c1', 'bspline').doc);
    assert.equal(curveById(out, 'c1').type, 'bspline');
    assert.equal(nodeOfCurve(out, 'c1').id, 'a');
  });

  test('detachCurves of curves nothing refers to returns the document itself', () => {
    const d = fixture();
    assert.equal(detachCurves(d, ['c5']), d);
  });
});
