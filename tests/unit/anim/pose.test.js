// Poses of the scene: world matrices down a hierarchy, opacity and visibility, path tracks,
// motion paths, purity, and the channel helpers.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { poseAt, motionPath, worldMatrix, trackFor, channelValue, keyTimes, pathPoint, poseTime, CHANNELS } from '../../../src/anim/pose.js';
import * as anim from '../../../src/anim/index.js';
import { apply } from '../../../src/anim/matrix.js';
import { CHANNELS as DOC_CHANNELS } from '../../../src/doc/scene.js';
import { segmentLength, length, nearest, tangentAt, segmentCount, locate } from '../../../src/splines/index.js';
import { approx, deepFreeze, makeCurve } from '../helpers.js';

const node = (id, more = {}) => ({
  id, name: id, parent: null, hidden: false, shape: { curves: [], fillRule: null },
  pivot: [0, 0], translate: [0, 0], rotate: 0, scale: [1, 1], opacity: 1, ...more,
});
const linear = (id, nodeId, channel, pairs, more = {}) => ({
  id, node: nodeId, channel, type: 'linear', extrapolate: 'hold',
  keys: pairs.map(([time, value]) => ({ time, value, continuity: 'C0' })), ...more,
});
const docOf = (nodes, tracks = [], curves = [], { duration = 2, fps = 10 } = {}) => ({
  format: 'spline-studio', version: 2, curves,
  scene: { width: 1280, height: 720, background: '#ffffff', nodes },
  animation: { duration, fps, loop: true, tracks },
});

// Independent of the code under test: matrices written out, products.
const mul = (A, B) => [A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1], A[0] * B[2] + A[2] * B[3],
  A[1] * B[2] + A[3] * B[3], A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5]];
const T = (x, y) => [1, 0, 0, 1, x, y];
const S = (x, y) => [x, 0, 0, y, 0, 0];
const R = (deg) => { const a = (deg * Math.PI) / 180; return [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0]; };
const local = (t, deg, s, p) => [T(...t), T(...p), R(deg), S(...s), T(-p[0], -p[1])].reduce(mul);

// A three-level hierarchy, listed children first. Root: translate (100, 50), rotate animated
// 0 -> 180 over 2 s (90 at 1 s), scale 2. Child: pivot (10, 0), translate (5, 0), rotate 180.
// Grandchild: pivot (0, 1), translate (0, 3), scale (1, -1).
const hierarchy = () => docOf([
  node('grand', { parent: 'child', pivot: [0, 1], translate: [0, 3], scale: [1, -1], opacity: 1.5 }),
  node('child', { parent: 'root', pivot: [10, 0], translate: [5, 0], rotate: 180, opacity: 0.5 }),
  node('root', { translate: [100, 50], scale: [2, 2], opacity: 0.5 }),
], [linear('t1', 'root', 'rotate', [[0, 0], [2, 180]])]);

describe('pose: world matrices of a hierarchy', () => {
  test('equal the explicit products parent · T(translate) · T(pivot) · R · S · T(-pivot)', () => {
    const pose = poseAt(hierarchy(), 1);
    const root = local([100, 50], 90, [2, 2], [0, 0]);
    const child = mul(root, local([5, 0], 180, [1, 1], [10, 0]));
    const grand = mul(child, local([0, 3], 0, [1, -1], [0, 1]));
    approx(pose.root.matrix, root, 1e-12, 'root');
    approx(pose.child.matrix, child, 1e-12, 'child');
    approx(pose.grand.matrix, grand, 1e-12, 'grand');
  });
  test('transform points as worked by hand', () => {
    const pose = poseAt(hierarchy(), 1);
    // Root at 1 s (rotate 90): (1, 0) -> scale (2, 0) -> turn (x, y) -> (-y, x): (0, 2) -> (100, 52).
    approx(apply(pose.root.matrix, [1, 0]), [100, 52], 1e-12);
    // The child's pivot (10, 0) sits at translate + pivot = (15, 0) in root space -> (30, 0) ->
    // (0, 30) -> (100, 80).
    approx(apply(pose.child.matrix, [10, 0]), [100, 80], 1e-12);
    // (11, 0) is (1, 0) from the pivot; turned 180: (-1, 0), so (9, 0), plus (5, 0): (14, 0) in
    // root space -> (28, 0) -> (0, 28) -> (100, 78).
    approx(apply(pose.child.matrix, [11, 0]), [100, 78], 1e-12);
    // Grandchild (0, 2): (0, 1) from its pivot, mirrored to (0, -1), back at the pivot: (0, 0),
    // plus (0, 3): (0, 3) in the child. There: (-10, 3) from the child's pivot, turned 180:
    // (10, -3), so (20, -3), plus (5, 0): (25, -3) in the root -> (50, -6) -> (6, 50) -> (106, 100).
    approx(apply(pose.grand.matrix, [0, 2]), [106, 100], 1e-12);
  });
  test('channel values are reported as evaluated', () => {
    const pose = poseAt(hierarchy(), 0.5);
    approx(pose.root.rotate, 45);
    assert.deepEqual(pose.root.translate, [100, 50]);
    assert.deepEqual(pose.grand.scale, [1, -1]);
    assert.deepEqual(Object.keys(pose).sort(), ['child', 'grand', 'root']);
  });
  test('opacity is clamped; alpha multiplies down; a hidden node hides its subtree', () => {
    const doc = hierarchy();
    let pose = poseAt(doc, 0);
    assert.equal(pose.grand.opacity, 1);
    assert.equal(pose.child.alpha, 0.25);
    assert.equal(pose.grand.alpha, 0.25);
    assert.ok(pose.root.visible && pose.child.visible && pose.grand.visible);
    const nodes = doc.scene.nodes.map((n) => (n.id === 'child' ? { ...n, hidden: true } : n));
    pose = poseAt({ ...doc, scene: { ...doc.scene, nodes } }, 0);
    assert.deepEqual([pose.root.visible, pose.child.visible, pose.grand.visible], [true, false, false]);
    const faded = docOf([node('a', { opacity: -0.5 })], [linear('t1', 'a', 'opacity', [[0, 0.5], [1, 3]])]);
    assert.equal(poseAt(faded, 1).a.opacity, 1);
    assert.equal(poseAt(faded, 0).a.alpha, 0.5);
  });
  test('a Bezier opacity track that dips below 0 shows the node fully transparent there, never negative', () => {
    // Handles pulled down to -3 overshoot: the track's own value at 0.5 s is -2 (y of the Bezier
    // (1, -3, -3, 1) at s = 1/2, where x is symmetric); the pose clamps it to 0, its child too.
    const dip = { id: 't1', node: 'a', channel: 'opacity', type: 'bezier', extrapolate: 'hold', keys: [
      { time: 0, value: 1, in: [0, 1], out: [0.5, -3], continuity: 'C0' },
      { time: 1, value: 1, in: [0.5, -3], out: [1, 1], continuity: 'C0' }] };
    const doc = docOf([node('a'), node('b', { parent: 'a', opacity: 0.5 })], [dip]);
    approx(channelValue(doc, 'a', 'opacity', 0.5), -2, 1e-12);
    const pose = poseAt(doc, 0.5);
    assert.equal(pose.a.opacity, 0);
    assert.equal(pose.a.alpha, 0);
    assert.equal(pose.b.alpha, 0);
  });
  test('an edit that adds a node before an animated one keeps the animation on its node', () => {
    // Adding a node makes a new nodes array and shares the tracks array (as the commands do): the
    // tracks bound to node indexes for the old array must not be reused for the new one.
    const before = docOf([node('a')], [linear('t1', 'a', 'translate.x', [[0, 0], [1, 100]])]);
    approx(poseAt(before, 0.5).a.translate[0], 50, 1e-12);
    const after = { ...before, scene: { ...before.scene, nodes: [node('b'), ...before.scene.nodes] } };
    assert.equal(after.animation.tracks, before.animation.tracks);
    const pose = poseAt(after, 0.5);
    approx(pose.a.translate[0], 50, 1e-12);
    assert.equal(pose.b.translate[0], 0);
    approx(worldMatrix(after, 'a', 0.5), T(50, 0), 1e-12);
  });
  test('a missing parent and a parent cycle make roots, and do not hang', () => {
    const doc = docOf([
      node('a', { parent: 'b', translate: [1, 0] }), node('b', { parent: 'a', translate: [0, 1] }),
      node('c', { parent: 'a', translate: [10, 10] }), node('d', { parent: 'ghost', translate: [3, 4] }),
      node('e', { parent: 'e', translate: [5, 5] }),
    ]);
    const pose = poseAt(doc, 0);
    approx(pose.a.matrix, T(1, 0), 0);
    approx(pose.b.matrix, T(0, 1), 0);
    approx(pose.c.matrix, T(11, 10), 0);
    approx(pose.d.matrix, T(3, 4), 0);
    approx(pose.e.matrix, T(5, 5), 0);
  });
  test('a channel whose track has no keys keeps the node\'s value; a node id "__proto__" is an own key', () => {
    const doc = docOf([node('__proto__', { rotate: 30 })], [{ ...linear('t1', '__proto__', 'rotate', []), keys: [] }]);
    const pose = poseAt(doc, 1);
    assert.ok(Object.hasOwn(pose, '__proto__'));
    assert.equal(pose.__proto__.rotate, 30);
    assert.equal(Object.getPrototypeOf(pose), Object.prototype);
  });
  test('a long chain listed backwards is evaluated parents first', () => {
    const nodes = Array.from({ length: 500 }, (_, k) => node(`n${k}`, { parent: k ? `n${k - 1}` : null, translate: [1, 0] })).reverse();
    const pose = poseAt(docOf(nodes), 0);
    approx(pose.n499.matrix, T(500, 0), 1e-12);
    approx(worldMatrix(docOf(nodes), 'n499', 0), T(500, 0), 1e-12);
  });
});

describe('pose: purity', () => {
  test('a deep-frozen document is read, not changed; two calls give equal poses', () => {
    const curve = makeCurve('catmull-rom', [{ p: [0, 0], continuity: 'C1' }, { p: [50, 20], continuity: 'C1' }, { p: [100, 0], continuity: 'C1' }]);
    const doc = hierarchy();
    const frozen = deepFreeze({
      ...doc, curves: [curve],
      animation: { ...doc.animation, tracks: [...doc.animation.tracks, linear('t2', 'grand', 'path', [[0, 0], [2, 1]], { curve: 'c1', orient: true })] },
    });
    const before = JSON.stringify(frozen);
    const a = poseAt(frozen, 0.7), b = poseAt(frozen, 0.7);
    assert.deepEqual(a, b);
    assert.notEqual(a.root, b.root);
    assert.equal(JSON.stringify(frozen), before);
    assert.deepEqual(motionPath(frozen, 'grand'), motionPath(frozen, 'grand'));
    assert.equal(JSON.stringify(frozen), before);
  });
  test('changing a returned pose does not change the next one', () => {
    const doc = hierarchy();
    const a = poseAt(doc, 1);
    a.root.translate[0] = 999; a.root.matrix[4] = 999;
    const b = poseAt(doc, 1);
    assert.equal(b.root.translate[0], 100);
    approx(b.root.matrix[4], 100);
  });
});

// A straight path whose parameter runs at an uneven speed: handles at 90% and 99% of the way.
const line = makeCurve('bezier', [
  { p: [0, 0], in: [0, 0], out: [90, 0], continuity: 'C0' }, { p: [100, 0], in: [99, 0], out: [100, 0], continuity: 'C0' },
], { id: 'line' });
// A curved open path of two segments, and a closed one.
const arc = makeCurve('bezier', [
  { p: [0, 0], in: [0, 0], out: [10, -60], continuity: 'C0' },
  { p: [100, 0], in: [80, 40], out: [120, -40], continuity: 'C1' },
  { p: [200, 50], in: [150, 120], out: [200, 50], continuity: 'C0' },
], { id: 'arc' });
const loop = makeCurve('catmull-rom', [[0, 0], [100, 0], [120, 80], [10, 60]].map((p) => ({ p, continuity: 'C1' })), { id: 'loop', closed: true });

/** Arc length from the start to the curve's point nearest to q (on the curve: exact sub-arcs). */
function lengthTo(curve, q) {
  const { u } = nearest(curve, q), [i, t] = locate(segmentCount(curve), u);
  let s = 0;
  for (let k = 0; k < i; k++) s += segmentLength(curve, k);
  return s + segmentLength(curve, i, 0, t);
}

describe('pose: path tracks', () => {
  const pathDoc = (curve, more = {}, nodeMore = {}, extra = []) => docOf(
    [node('n', { pivot: [5, 5], rotate: 10, ...nodeMore })],
    [linear('p', 'n', 'path', [[0, 0], [2, 1]], { curve: curve.id, orient: false, ...more }), ...extra],
    [curve], { duration: 2, fps: 10 },
  );
  test('the pivot travels a straight path at constant speed, though its parameter does not', () => {
    const doc = pathDoc(line);
    for (const time of [0, 0.3, 1, 1.37, 2]) {
      const pose = poseAt(doc, time);
      // Fraction time / 2 of a length-100 line: the pivot at (50 time, 0); translate = that - pivot.
      approx(pose.n.translate, [50 * time - 5, -5], 1e-9, `translate at ${time}`);
      approx(apply(pose.n.matrix, [5, 5]), [50 * time, 0], 1e-9, `pivot at ${time}`);
      assert.equal(pose.n.rotate, 10);
    }
  });
  test('an offset moves the path: the pivot travels the curve plus the offset, orient unchanged by it', () => {
    const plain = pathDoc(arc, { orient: true }), moved = pathDoc(arc, { orient: true, offset: [30, -12] });
    for (const time of [0, 0.45, 1.3, 2]) {
      const a = poseAt(plain, time).n, b = poseAt(moved, time).n;
      approx(b.translate, [a.translate[0] + 30, a.translate[1] - 12], 1e-12, `translate at ${time}`);
      assert.equal(b.rotate, a.rotate);
    }
  });
  test('equal times cover equal arc lengths on a curved path (to 1e-9 of the length)', () => {
    const doc = pathDoc(arc), L = length(arc), N = 20;
    const s = Array.from({ length: N + 1 }, (_, k) => lengthTo(arc, apply(poseAt(doc, (2 * k) / N).n.matrix, [5, 5])));
    for (let k = 0; k <= N; k++) approx(s[k], (L * k) / N, { abs: 1e-9 * L }, `arc length at frame ${k}`);
  });
  test('orient adds the tangent\'s angle (atan2, y down) to rotate', () => {
    const doc = pathDoc(arc, { orient: true });
    for (const time of [0.2, 0.9, 1.5]) {
      const pose = poseAt(doc, time), q = apply(pose.n.matrix, [5, 5]);
      const [dx, dy] = tangentAt(arc, nearest(arc, q).u);
      approx(pose.n.rotate, 10 + (Math.atan2(dy, dx) * 180) / Math.PI, 1e-7, `rotate at ${time}`);
      // The direction of travel, by finite differences of the position.
      const a = poseAt(doc, time - 1e-6).n.translate, b = poseAt(doc, time + 1e-6).n.translate;
      approx(pose.n.rotate - 10, (Math.atan2(b[1] - a[1], b[0] - a[0]) * 180) / Math.PI, 1e-4, `direction at ${time}`);
    }
    // At the start of `line` the tangent is (90, 0) * 3: 0 degrees; along `arc`'s first handle,
    // (10, -60): atan2(-60, 10), pointing up the screen.
    approx(poseAt(pathDoc(line, { orient: true }), 0).n.rotate, 10);
    approx(poseAt(doc, 0).n.rotate, 10 + (Math.atan2(-60, 10) * 180) / Math.PI, 1e-12);
  });
  test('where the tangent is zero (handles on their keys) the angle is the direction of travel, to rounding', () => {
    // Corners drawn by clicks: straight segments whose handles sit on their keys, so the tangent
    // vanishes at every key. The angle at the start, at the joint (the segment leaving it) and at
    // the end is the segment's own direction (a short chord was 0.002 degrees off here).
    const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
    const road = makeCurve('bezier', [[150, 600], [550, 450], [950, 600]].map(corner), { id: 'road' });
    const up = (Math.atan2(-150, 400) * 180) / Math.PI, down = -up;
    for (const [f, want] of [[0, up], [0.25, up], [0.5, down], [0.75, down], [1, down]]) approx(pathPoint(road, f).angle, want, 1e-12, `angle at ${f}`);
    // A curved segment with its first handle on its key leaves towards the second handle, and
    // with its second handle on the end key arrives from the first handle's side.
    const bend = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C0' }, { p: [100, 100], in: [100, 0], out: [100, 100], continuity: 'C0' }], { id: 'bend' });
    approx(pathPoint(bend, 0).angle, 0, 1e-12, 'leaves along +x, to (100, 0)');
    approx(pathPoint(bend, 1).angle, 90, 1e-12, 'arrives along +y, from (100, 0)');
    const hook = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [30, 40], continuity: 'C0' }, { p: [100, 0], in: [100, 0], out: [100, 0], continuity: 'C0' }], { id: 'hook' });
    approx(pathPoint(hook, 1).angle, (Math.atan2(-40, 70) * 180) / Math.PI, 1e-12, 'arrives along (100, 0) - (30, 40)');
    // Both handles on the first key: the tangent and the second derivative vanish there, and the
    // segment leaves along its third derivative, straight towards the end key (100, 50).
    const dart = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C0' }, { p: [100, 50], in: [0, 0], out: [100, 50], continuity: 'C0' }], { id: 'dart' });
    approx(pathPoint(dart, 0).angle, (Math.atan2(50, 100) * 180) / Math.PI, 1e-12, 'leaves towards (100, 50)');
  });
  test('fractions outside [0, 1] clamp on an open curve and wrap on a closed one', () => {
    const over = (curve) => pathDoc(curve, { type: 'linear', keys: [{ time: 0, value: 1.25, continuity: 'C0' }, { time: 1, value: -0.25, continuity: 'C0' }] });
    approx(poseAt(over(arc), 0).n.translate, [195, 45], 1e-9); // the end (200, 50) - pivot
    approx(poseAt(over(arc), 1).n.translate, [-5, -5], 1e-9); // the start
    const quarter = pathPoint(loop, 0.25).point, threeQuarters = pathPoint(loop, 0.75).point;
    approx(poseAt(over(loop), 0).n.translate, [quarter[0] - 5, quarter[1] - 5], 1e-9);
    approx(poseAt(over(loop), 1).n.translate, [threeQuarters[0] - 5, threeQuarters[1] - 5], 1e-9);
    approx(lengthTo(loop, quarter), length(loop) / 4, { abs: 1e-9 * length(loop) });
  });
  test('a path track overrides translate tracks; its points are in the parent\'s space', () => {
    const extra = [linear('tx', 'n', 'translate.x', [[0, 500], [2, 600]])];
    const doc = pathDoc(line, {}, { parent: 'p0' }, extra);
    const withParent = { ...doc, scene: { ...doc.scene, nodes: [...doc.scene.nodes, node('p0', { translate: [0, 100], rotate: 90 })] } };
    const pose = poseAt(withParent, 1);
    approx(pose.n.translate, [45, -5], 1e-9);
    // The path's point (50, 0) in the parent, turned 90 and moved by (0, 100): (0, 150).
    approx(apply(pose.n.matrix, [5, 5]), [0, 150], 1e-9);
  });
});

describe('pose: motion paths', () => {
  test('the pivot\'s world position at every frame i / fps, i = 0..round(duration fps)', () => {
    const doc = docOf([node('n', { pivot: [2, 0], parent: 'p' }), node('p', { translate: [10, 0] })],
      [linear('a', 'n', 'translate.y', [[0, 0], [1, 30]]), linear('b', 'n', 'rotate', [[0, 0], [1, 90]])], [], { duration: 1.04, fps: 5 });
    const path = motionPath(doc, 'n');
    assert.equal(path.length, 6); // round(5.2) + 1
    // Frame i at time i / 5: pivot (2, 0) + translate (0, 30 t), then + (10, 0): (12, 6 i), rotation aside.
    path.forEach((p, i) => approx(p, [12, 6 * Math.min(i, 5)], 1e-12, `frame ${i}`));
    const pose = poseAt(doc, 0.6);
    approx(path[3], apply(pose.n.matrix, [2, 0]), 1e-12);
    assert.deepEqual(motionPath(doc, 'nobody'), []);
  });
  test('a last frame that ends past the middle of a frame gets its dot: the trail reaches the end', () => {
    // 0.25 s at 10 fps is 2.5 frames: dots at 0, 0.1, 0.2 and 0.3 (round(2.5) = 3), the last one
    // the end's position (the track holds past its last key), not a trail stopping at 0.2.
    const doc = docOf([node('n')], [linear('a', 'n', 'translate.x', [[0, 0], [0.25, 25]])], [], { duration: 0.25, fps: 10 });
    const path = motionPath(doc, 'n');
    assert.equal(path.length, 4);
    approx(path[3], [25, 0], 1e-12);
  });
});

describe('pose: channel helpers', () => {
  const doc = docOf([node('n', { translate: [3, 4], scale: [2, 5], opacity: 0.25 })], [
    linear('a', 'n', 'rotate', [[0, 0], [2, 90]]),
    { ...linear('b', 'n', 'translate.x', [[0.5, 1], [3, 2]]), type: 'step' },
    linear('c', 'n', 'path', [[0.5, 0], [1, 1]], { curve: 'line', orient: false }),
  ], [line]);
  test('CHANNELS lists the channels in order', () => {
    assert.deepEqual(CHANNELS, ['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y', 'opacity', 'path', 'trim.start', 'trim.end', 'trim.offset', 'fill.color', 'stroke.color', 'stroke.width', 'fill.opacity', 'stroke.opacity', 'dash.offset']);
    assert.ok(Object.isFrozen(CHANNELS));
  });
  test('trackFor finds the track of a channel, or null', () => {
    assert.equal(trackFor(doc, 'n', 'rotate').id, 'a');
    assert.equal(trackFor(doc, 'n', 'path').id, 'c');
    assert.equal(trackFor(doc, 'n', 'scale.x'), null);
    assert.equal(trackFor(doc, 'm', 'rotate'), null);
    assert.equal(trackFor(doc, 'n', 'skew'), null);
  });
  test('channelValue: the track\'s value, else the node\'s stored value', () => {
    approx(channelValue(doc, 'n', 'rotate', 1), 45);
    assert.equal(channelValue(doc, 'n', 'translate.x', 1), 1);
    assert.equal(channelValue(doc, 'n', 'translate.y', 1), 4);
    assert.equal(channelValue(doc, 'n', 'scale.x', 1), 2);
    assert.equal(channelValue(doc, 'n', 'scale.y', 1), 5);
    assert.equal(channelValue(doc, 'n', 'opacity', 1), 0.25);
    approx(channelValue(doc, 'n', 'path', 0.75), 0.5);
    assert.equal(channelValue(doc, 'm', 'rotate', 1), null);
  });
  test('keyTimes: the sorted unique key times of all of a node\'s tracks', () => {
    assert.deepEqual(keyTimes(doc, 'n'), [0, 0.5, 1, 2, 3]);
    assert.deepEqual(keyTimes(doc, 'm'), []);
  });
  test('index.js exports the contract: evaluation only (the matrices are matrix.js\'s), the document\'s channels', () => {
    assert.deepEqual(Object.keys(anim).sort(), ['CHANNELS', 'channelValue', 'extrapolateTime', 'keyTimes', 'motionPath', 'pathPoint', 'poseAt', 'trackFor', 'valueAt', 'worldMatrix']);
    assert.equal(anim.CHANNELS, DOC_CHANNELS, 'one channel list: the document\'s (doc/scene.js)');
    assert.equal(CHANNELS, DOC_CHANNELS);
  });
});

describe('samePose', () => {
  test('equal poses of one document at one time are the same; any changed field or node is not', async () => {
    const { samePose } = await import('../../../src/anim/pose.js');
    const { fixture } = await import('../doc/scene-fixture.js');
    const pose = poseAt(fixture(), 0.5), twin = poseAt(fixture(), 0.5);
    assert.ok(Object.keys(pose).length >= 2);
    assert.notEqual(pose, twin);
    assert.equal(samePose(pose, twin), true);
    assert.equal(samePose(pose, pose), true);
    assert.equal(samePose(null, pose), false);
    const id = Object.keys(pose)[0];
    for (const change of [
      (p) => { p[id].matrix[4] += 1e-12; }, (p) => { p[id].alpha = 0.5; }, (p) => { p[id].visible = !p[id].visible; },
      (p) => { p[id].translate[1] += 1; }, (p) => { p[id].scale[0] = 2; }, (p) => { p[id].rotate += 1; },
      (p) => { p[id].opacity = 0.25; }, (p) => { p[id].translate[0] += 1; }, (p) => { p[id].scale[1] = 2; },
      (p) => { delete p[id]; }, (p) => { p.extra = structuredClone(p[id]); }, (p) => { p[id].trim = { start: 0, end: 0.5, offset: 0, mode: "individually" }; },
    ]) {
      const q = structuredClone(pose);
      change(q);
      assert.equal(samePose(pose, q), false, String(change));
    }
  });
});

describe('pose: what callers rely on besides the matrices', () => {
  test('a pose knows its time; the __proto__ node is an ordinary own, enumerable, writable key', () => {
    const doc = docOf([node('__proto__', { rotate: 30 }), node('b')]);
    const pose = poseAt(doc, 0.7);
    assert.equal(poseTime(pose), 0.7);
    assert.equal(poseTime(undefined), undefined);
    assert.deepEqual(Object.keys(pose).sort(), ['__proto__', 'b']);
    const d = Object.getOwnPropertyDescriptor(pose, '__proto__');
    assert.deepEqual([d.enumerable, d.writable, d.configurable], [true, true, true]);
  });
  test('keyTimes lists a time two tracks share once', () => {
    const doc = docOf([node('n')], [linear('a', 'n', 'rotate', [[0, 0], [1, 90]]), linear('b', 'n', 'translate.x', [[0, 0], [1, 5], [2, 6]])]);
    assert.deepEqual(keyTimes(doc, 'n'), [0, 1, 2]);
  });
  test('the first track of a channel is the one played; a node without tracks shows its own values', () => {
    const doc = docOf([node('n'), node('m', { rotate: 12 })], [linear('a', 'n', 'rotate', [[0, 10], [1, 10]]), linear('b', 'n', 'rotate', [[0, 99], [1, 99]])]);
    assert.equal(poseAt(doc, 0.5).n.rotate, 10);
    assert.equal(channelValue(doc, 'n', 'rotate', 0.5), 10);
    assert.equal(trackFor(doc, 'n', 'rotate').id, 'a');
    assert.equal(channelValue(doc, 'm', 'rotate', 0.5), 12);
    assert.equal(channelValue(doc, 'nobody', 'rotate', 0.5), null);
  });
  test('a path track without orient leaves the node\'s rotation alone', () => {
    const curve = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [30, 40], continuity: 'C0' }, { p: [100, 0], in: [70, 40], out: [100, 0], continuity: 'C0' }], { id: 'arch' });
    const doc = docOf([node('n', { rotate: 10 })], [linear('p', 'n', 'path', [[0, 0], [2, 1]], { curve: 'arch', orient: false })], [curve]);
    assert.equal(poseAt(doc, 0.5).n.rotate, 10);
  });
  test('pathPoint of a fraction that is not a number is the start; of a one-key curve, the key, facing +x', () => {
    const curve = makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [30, 40], continuity: 'C0' }, { p: [100, 0], in: [70, 40], out: [100, 0], continuity: 'C0' }]);
    assert.deepEqual(pathPoint(curve, NaN), pathPoint(curve, 0));
    const dot = makeCurve('bezier', [{ p: [7, 8], in: [7, 8], out: [7, 8], continuity: 'C0' }]);
    assert.deepEqual(pathPoint(dot, 0.5), { point: [7, 8], angle: 0 });
  });
  test('a document with no scene or no animation poses nothing, and does not throw', () => {
    for (const doc of [undefined, {}, { scene: {} }, { scene: { nodes: [] }, animation: {} }]) {
      assert.deepEqual(poseAt(doc, 0), {}, JSON.stringify(doc));
      assert.equal(worldMatrix(doc, 'n', 0), null);
    }
  });
});
