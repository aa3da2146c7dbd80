// One paint order (issue 19.2): the renderer's frames (frameOf) and the animation exporters' plan
// (scene-plan.js) draw the same curves in the same order, and neither carries a curve that has no
// segment (one key) or is hidden; a node is drawn where its first curve stands.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { frameOf } from '../../../src/anim/frame.js';
import { plan } from '../../../src/anim/export/scene-plan.js';
import { poseAt } from '../../../src/anim/pose.js';
import { paintOrder, painted } from '../../../src/anim/paint-order.js';

const curve = (id, n, extra = {}) => ({ id, type: 'bezier', keys: Array.from({ length: n }, (_, i) => ({ p: [i * 10, i], continuity: 'C0' })), ...extra });
const doc = restore({
  format: 'spline-studio', version: 2,
  curves: [curve('a', 2), curve('dot', 1), curve('n1', 3), curve('b', 2, { hidden: true }), curve('n2', 1), curve('c', 4), curve('n3', 2), curve('m', 1)],
  scene: { nodes: [{ id: 'N', name: 'N', shape: { curves: ['n1', 'n2', 'n3'] } }, { id: 'M', name: 'M', shape: { curves: ['m'] } }] },
  animation: { duration: 1, fps: 10, tracks: [] },
});

test('painted: shown with a segment', () => {
  assert.deepEqual(doc.curves.filter(painted).map((c) => c.id), ['a', 'n1', 'c', 'n3']);
});

test('frameOf and the exporters\' plan draw the same curves in the same order, without one-key or hidden curves', () => {
  const frame = frameOf(doc, poseAt(doc, 0), [1, 0, 0, 1, 0, 0]);
  const fromFrame = frame.items.map((it) => it.curves.map((c) => c.id));
  assert.deepEqual(fromFrame, [['a'], ['n1', 'n3'], ['c']], 'the node where its first curve stands; its one-key curve left out; M (only a dot) not drawn');
  const fromPlan = plan(doc).items.map((it) => it.curves.map((c) => c.id));
  assert.deepEqual(fromPlan.flat(), fromFrame.flat(), 'the same curves in the same order');
  assert.deepEqual(plan(doc).items.map((it) => it.kind), ['free', 'node', 'free']);
  assert.deepEqual(paintOrder(doc).map((it) => it.node?.id ?? null), [null, 'N', null]);
});
