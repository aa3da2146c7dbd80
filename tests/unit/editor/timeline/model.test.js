// The timeline's model helpers: hierarchy order, cycle checks, rows, diamonds, hit testing,
// selection toggles, references after a move and the frame-snapped drag delta.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  nodeTree, canParent, timelineRows, rowDiamonds, firstAtOrAfter, selectionState, hitDiamond, itemsInBox,
  toggleRefs, movedRefs, dragDelta, refKey,
} from '../../../../src/editor/timeline/model.js';

const node = (id, parent = null) => ({ id, name: id.toUpperCase(), parent });
const doc = (nodes, tracks = []) => ({ scene: { nodes }, animation: { tracks } });
const tr = (id, nodeId, channel, times) => ({ id, node: nodeId, channel, type: 'linear', keys: times.map((time) => ({ time, value: 0 })) });

test('nodeTree lists parents before their children, depth first, in document order', () => {
  const d = doc([node('c', 'b'), node('a'), node('b', 'a'), node('d'), node('e', 'a')]);
  assert.deepEqual(nodeTree(d).map(({ node: n, depth }) => `${n.id}${depth}`), ['a0', 'b1', 'c2', 'e1', 'd0']);
  // A cycle or a missing parent still shows every node once.
  const bad = doc([node('x', 'y'), node('y', 'x'), node('z', 'gone')]);
  assert.deepEqual(nodeTree(bad).map(({ node: n }) => n.id).sort(), ['x', 'y', 'z']);
});

test('canParent refuses cycles', () => {
  const d = doc([node('a'), node('b', 'a'), node('c', 'b'), node('d')]);
  assert.equal(canParent(d, 'a', 'c'), false, 'a grandchild cannot become the parent');
  assert.equal(canParent(d, 'a', 'a'), false);
  assert.equal(canParent(d, 'c', 'a'), true);
  assert.equal(canParent(d, 'a', 'd'), true);
  assert.equal(canParent(d, 'a', null), true);
  assert.equal(canParent(d, 'a', 'missing'), false);
});

test('rows: a node, then its tracks in channel order when open; node diamonds join keys at one time', () => {
  const d = doc([node('a'), node('b', 'a')], [tr('t1', 'a', 'rotate', [0, 1]), tr('t2', 'a', 'translate.x', [1, 2]), tr('t3', 'b', 'opacity', [0.5])]);
  const closed = timelineRows(d, new Set());
  assert.deepEqual(closed.map((r) => r.id), ['a', 'b']);
  const rows = timelineRows(d, new Set(['a']));
  assert.deepEqual(rows.map((r) => `${r.kind}:${r.id}`), ['node:a', 'track:t2', 'track:t1', 'node:b']);
  assert.equal(rows[1].depth, 1);
  const dia = rowDiamonds(rows[0]);
  assert.deepEqual(dia.map((x) => x.time), [0, 1, 2]);
  assert.deepEqual(dia[1].refs.map(refKey).sort(), ['t1#1', 't2#0']);
  assert.equal(rowDiamonds(rows[0]), dia, 'cached while the tracks are the same objects');
  assert.deepEqual(rowDiamonds(rows[2]).map((x) => refKey(x.refs[0])), ['t1#0', 't1#1']);
  assert.equal(firstAtOrAfter(dia, 0.5), 1);
  assert.equal(firstAtOrAfter(dia, 5), 3);
  assert.equal(selectionState(dia[1].refs, new Set(['t1#1'])), 'some');
  assert.equal(selectionState(dia[1].refs, new Set(['t1#1', 't2#0'])), 'all');
  assert.equal(selectionState(dia[1].refs, new Set()), 'none');
});

test('hit testing takes the nearest diamond within the radius; boxes take centres inside', () => {
  const items = [{ x: 10, y: 10, id: 1 }, { x: 16, y: 10, id: 2 }, { x: 50, y: 30, id: 3 }];
  assert.equal(hitDiamond(items, 12, 10, 8).id, 1);
  assert.equal(hitDiamond(items, 14, 10, 8).id, 2);
  assert.equal(hitDiamond(items, 30, 20, 8), null);
  assert.equal(hitDiamond(items, 55, 34, 8), null, 'a diamond, not a square: |dx| + |dy| > r');
  assert.deepEqual(itemsInBox(items, { x0: 60, y0: 40, x1: 12, y1: 5 }).map((i) => i.id), [2, 3]);
});

test('toggleRefs adds what is missing, or removes all when all are in', () => {
  const a = { trackId: 't', index: 0 }, b = { trackId: 't', index: 1 };
  assert.deepEqual(toggleRefs([a], [b]), [a, b]);
  assert.deepEqual(toggleRefs([a, b], [b]), [a]);
  assert.deepEqual(toggleRefs([a], [a, b]), [a, b]);
});

test('movedRefs follows keys to their new indices; dragDelta snaps the grabbed key to frames', () => {
  const before = doc([node('a')], [tr('t1', 'a', 'rotate', [0, 1, 2])]);
  const after = doc([node('a')], [tr('t1', 'a', 'rotate', [0, 2, 2.5])]); // key 1 moved by 1.5 past key 2
  assert.deepEqual(movedRefs(before, after, [{ trackId: 't1', index: 1 }], 1.5), [{ trackId: 't1', index: 2 }]);
  assert.deepEqual(dragDelta(0.5, 0.37, 30, 0.5), 26 / 30 - 0.5);
  assert.ok(Math.abs(dragDelta(0.5, 0.37, 30, 0.5) * 30 - 11) < 1e-9, 'whole frames for a key on a frame');
  assert.equal(dragDelta(1, -5, 30, 0.2), 24 / 30 - 1, 'the earliest key stops at 0');
  assert.ok(dragDelta(1, -5, 30, 0.2) + 0.2 >= 0);
  assert.equal(dragDelta(1, 0.01, 30, 1), 0);
  // A key off the frame grid lands on one.
  const dt = dragDelta(0.51, 0.2, 30, 0.51);
  assert.ok(Math.abs((0.51 + dt) * 30 - Math.round((0.51 + dt) * 30)) < 1e-9);
});
