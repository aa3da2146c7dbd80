// Position animation <-> path track (src/editor/animator/spatial.js, After Effects' spatial path):
// the motion at every frame is what it was (exactly where the shapes allow it, else within the
// error the command reports, which is checked here against poseAt of both documents), timing at
// the keys is kept, a child's path is drawn in its parent's space, and refusals say why.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../../src/doc/restore.js';
import { positionToPath, pathToPosition } from '../../../../src/editor/animator/spatial.js';
import { poseAt } from '../../../../src/anim/index.js';
import { apply } from '../../../../src/anim/matrix.js';
import { lengthTable, pointAt } from '../../../../src/splines/index.js';
import { trackOf } from '../../../../src/doc/tracks.js';
import { approx, deepFreeze } from '../../helpers.js';

const box = (id, x, y) => ({ id, type: 'bezier', closed: true, keys: [[x, y], [x + 20, y], [x + 20, y + 20], [x, y + 20]].map((p) => ({ p, continuity: 'C0' })) });
const lin = (id, node, channel, pairs, more = {}) => ({ id, node, channel, type: 'linear', keys: pairs.map(([time, value]) => ({ time, value })), ...more });

function docOf(tracks, { parent = false, curves = [] } = {}) {
  const nodes = [{ id: 'n', name: 'Ball', shape: { curves: ['c1'] }, pivot: [10, 10], ...(parent ? { parent: 'p' } : {}) }];
  if (parent) nodes.unshift({ id: 'p', name: 'Boat', shape: { curves: ['c2'] }, pivot: [0, 0] });
  return deepFreeze(restore({
    format: 'spline-studio', version: 2, curves: [box('c1', 0, 0), box('c2', 200, 200), ...curves],
    scene: { nodes }, animation: { duration: 3, fps: 10, loop: true, tracks },
  }));
}
const frames = (doc) => Array.from({ length: Math.round(doc.animation.duration * doc.animation.fps) + 1 }, (_, i) => i / doc.animation.fps);
const pivotWorld = (doc, t) => apply(poseAt(doc, t).n.matrix, [10, 10]);
const valid = (doc) => assert.deepEqual(restore(doc), doc, 'a valid document in normal form');

describe('positionToPath', () => {
  test('linear keys through an L: the curve passes the positions, progress keys at the arc-length fractions, the motion exact', () => {
    const doc = docOf([lin('tx', 'n', 'translate.x', [[0, 0], [1, 300], [3, 300]]), lin('ty', 'n', 'translate.y', [[0, 0], [1, 0], [3, 400]])]);
    const r = positionToPath(doc, 'n');
    valid(r.doc);
    assert.equal(trackOf(r.doc, 'n', 'translate.x'), null);
    assert.equal(trackOf(r.doc, 'n', 'translate.y'), null);
    const path = trackOf(r.doc, 'n', 'path'), curve = r.doc.curves.find((c) => c.id === r.curveId);
    assert.equal(r.nodeId, null, 'a root node\'s path is a free curve');
    assert.equal(curve.name, 'Path of Ball');
    assert.deepEqual(path.keys.map((k) => k.time), [0, 1, 3]);
    approx(path.keys.map((k) => k.value), [0, 300 / 700, 1], 1e-12);
    approx(pointAt(curve, 0), [10, 10]);
    approx(pointAt(curve, 1), [310, 410]);
    for (const t of frames(doc)) approx(pivotWorld(r.doc, t), pivotWorld(doc, t), 1e-9, `pivot at ${t}`);
    assert.ok(r.maxError < 1e-9, `reported ${r.maxError}`);
  });

  test('eased, curving motion: the reported error is the largest distance at a frame, and small', () => {
    const ease = { type: 'bezier', keys: [{ time: 0, value: 0, in: [0, 0], out: [1.2, 0] }, { time: 3, value: 300, in: [1.8, 300], out: [3, 300] }] };
    const doc = docOf([{ id: 'tx', node: 'n', channel: 'translate.x', ...ease }, lin('ty', 'n', 'translate.y', [[0, 0], [1.5, 200], [3, 0]])]);
    const r = positionToPath(doc, 'n');
    valid(r.doc);
    let worst = 0;
    for (const t of frames(doc)) { const a = pivotWorld(doc, t), b = pivotWorld(r.doc, t); worst = Math.max(worst, Math.hypot(a[0] - b[0], a[1] - b[1])); }
    approx(r.maxError, worst, 1e-9);
    assert.ok(worst < 2, `${worst} units from the old motion at the worst frame`);
    // Timing at the keys is exact: the node is at its key positions at the key times.
    for (const t of [0, 1.5, 3]) approx(pivotWorld(r.doc, t), pivotWorld(doc, t), 1e-9, `at key time ${t}`);
  });

  test('a child node: the curve goes into a new node under the same parent, so the world motion stays', () => {
    const doc = docOf([
      lin('tx', 'n', 'translate.x', [[0, 0], [3, 120]]), lin('ty', 'n', 'translate.y', [[0, 0], [3, 60]]),
      lin('pr', 'p', 'rotate', [[0, 0], [3, 90]]), lin('px', 'p', 'translate.x', [[0, 0], [3, 50]]),
    ], { parent: true });
    const r = positionToPath(doc, 'n');
    valid(r.doc);
    const holder = r.doc.scene.nodes.find((x) => x.id === r.nodeId);
    assert.equal(holder.parent, 'p');
    assert.deepEqual(holder.shape.curves, [r.curveId]);
    for (const t of frames(doc)) approx(pivotWorld(r.doc, t), pivotWorld(doc, t), 1e-9, `world pivot at ${t}`);
    // The curve is drawn where the node travels: its start under the holder's matrix is the start.
    approx(apply(poseAt(r.doc, 2).p.matrix, [10, 10]), apply(poseAt(r.doc, 2)[r.nodeId].matrix, [10, 10]), 1e-9);
  });

  test('refused with a reason: no keys, one key time, already on a path, resting in place', () => {
    assert.throws(() => positionToPath(docOf([]), 'n'), /two times at least.*none/);
    assert.throws(() => positionToPath(docOf([lin('tx', 'n', 'translate.x', [[1, 5]])]), 'n'), /two times at least.*one/);
    assert.throws(() => positionToPath(docOf([lin('tx', 'n', 'translate.x', [[0, 5], [2, 5]])]), 'n'), /stays in one place/);
    const along = docOf([lin('tx', 'n', 'translate.x', [[0, 0], [1, 9]]), lin('pp', 'n', 'path', [[0, 0], [1, 1]], { curve: 'c2' })]);
    assert.throws(() => positionToPath(along, 'n'), /already follows a path/);
    assert.throws(() => positionToPath(docOf([]), 'zz'), /unknown node/);
  });
});

describe('pathToPosition', () => {
  const line = { id: 'road', type: 'bezier', keys: [{ p: [0, 0], in: [0, 0], out: [100, 0] }, { p: [300, 0], in: [200, 0], out: [300, 0] }] };
  const arc = { id: 'arc', type: 'bezier', keys: [{ p: [0, 0], in: [0, 0], out: [0, -150] }, { p: [300, 0], in: [300, -150], out: [300, 0] }] };
  const along = (curve, more = {}, tracks = []) => docOf([lin('pp', 'n', 'path', [[0, 0], [3, 1]], { curve: curve.id, ...more }), ...tracks], { curves: [curve] });

  test('a straight path at constant speed: keys at the path\'s keys, linear, the same motion', () => {
    const doc = along(line, { offset: [5, -7] });
    const r = pathToPosition(doc, 'n');
    valid(r.doc);
    assert.equal(r.mode, 'keys');
    assert.equal(r.count, 2);
    assert.equal(trackOf(r.doc, 'n', 'path'), null);
    assert.deepEqual(trackOf(r.doc, 'n', 'translate.x').keys.map((k) => k.time), [0, 3]);
    for (const t of frames(doc)) approx(pivotWorld(r.doc, t), pivotWorld(doc, t), 1e-9, `pivot at ${t}`);
  });

  test('a curved path: a key at every frame, each frame exact; orient becomes rotate keys', () => {
    const doc = along(arc, { orient: true, extrapolate: 'loop' }, [lin('rr', 'n', 'rotate', [[0, 10], [3, 40]])]);
    const r = pathToPosition(doc, 'n');
    valid(r.doc);
    assert.equal(r.mode, 'frames');
    assert.equal(r.count, 31);
    assert.equal(r.rotated, true);
    for (const t of frames(doc)) {
      approx(pivotWorld(r.doc, t), pivotWorld(doc, t), 1e-9, `pivot at ${t}`);
      const d = poseAt(r.doc, t).n.rotate - poseAt(doc, t).n.rotate;
      approx(d - 360 * Math.round(d / 360), 0, 1e-9, `rotation at ${t}`);
    }
    const turns = trackOf(r.doc, 'n', 'rotate').keys.map((k) => k.value);
    for (let i = 1; i < turns.length; i++) assert.ok(Math.abs(turns[i] - turns[i - 1]) < 180, 'angles unwrapped');
  });

  test('position -> path -> position keeps every frame within the reported error', () => {
    const doc = docOf([lin('tx', 'n', 'translate.x', [[0, 0], [1, 80], [3, 20]]), lin('ty', 'n', 'translate.y', [[0, 0], [2, 90], [3, 30]])]);
    const a = positionToPath(doc, 'n'), b = pathToPosition(a.doc, 'n');
    valid(b.doc);
    for (const t of frames(doc)) {
      const p = pivotWorld(doc, t), q = pivotWorld(b.doc, t);
      assert.ok(Math.hypot(p[0] - q[0], p[1] - q[1]) <= a.maxError + 1e-9, `frame ${t}`);
    }
    const curve = a.doc.curves.find((c) => c.id === a.curveId);
    assert.ok(lengthTable(curve).at(-1) > 0);
  });

  test('refused when the node follows no path', () => {
    assert.throws(() => pathToPosition(docOf([]), 'n'), /follows no path/);
  });
});
