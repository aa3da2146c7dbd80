// Constant speed (issue 16): after the command the node's speed along its motion path is the
// same at every time (central differences of poseAt, compared to 1e-6 relative), the path is
// the one it moved along before, and what cannot have a speed is refused with the reason.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../../src/doc/restore.js';
import { poseAt } from '../../../../src/anim/index.js';
import { apply } from '../../../../src/anim/matrix.js';
import { nearest } from '../../../../src/splines/index.js';
import { constantSpeed } from '../../../../src/editor/animator/constantspeed.js';
import { rng, between } from '../../helpers.js';

const square = { id: 'c1', type: 'bezier', closed: true, keys: [[0, 0], [20, 0], [20, 20], [0, 20]].map((p) => ({ p, continuity: 'C0' })) };
const path = { id: 'p', type: 'catmull-rom', closed: false, keys: [[0, 0], [200, 50], [260, 220], [400, 120]].map((p) => ({ p })) };
function docWith(tracks, { parent = false } = {}) {
  const nodes = [{ id: 'n', name: 'Ball', shape: { curves: ['c1'] }, pivot: [10, 10], translate: [5, 7], ...(parent ? { parent: 'root' } : {}) }];
  if (parent) nodes.push({ id: 'root', name: 'Root', translate: [100, 0], rotate: 30 });
  return restore({ format: 'spline-studio', version: 3, curves: [square, path], scene: { nodes }, animation: { duration: 4, tracks } });
}
const at = (doc, t) => { const p = poseAt(doc, t).n; return [p.translate[0], p.translate[1]]; };
// Speeds (units per second) at n times inside [a, b], by central differences.
function speeds(doc, a, b, n = 200) {
  const h = 1e-5, out = [];
  for (let q = 1; q < n; q++) {
    const t = a + ((b - a) * q) / n, p = at(doc, t - h), r = at(doc, t + h);
    out.push(Math.hypot(r[0] - p[0], r[1] - p[1]) / (2 * h));
  }
  return out;
}
const spread = (xs) => (Math.max(...xs) - Math.min(...xs)) / Math.max(...xs);

describe('constant speed: a position animation', () => {
  const keysOf = (times, values, more = {}) => times.map((time, i) => ({ time, value: values[i], ...more }));
  const tracks = [
    { id: 'x', node: 'n', channel: 'translate.x', type: 'catmull-rom', keys: keysOf([0, 0.5, 2, 3], [0, 120, 200, 380]) },
    { id: 'y', node: 'n', channel: 'translate.y', type: 'hermite', keys: keysOf([0, 1.2, 3], [0, 150, 40], { in: 30, out: -20 }) },
  ];
  const before = docWith(tracks);
  test('the speed was not constant before, and is to 1e-6 after, over the keyed span', () => {
    assert.ok(spread(speeds(before, 0, 3)) > 0.1);
    const r = constantSpeed(before, 'n');
    assert.equal(r.kind, 'position');
    assert.equal(r.exact, true);
    assert.deepEqual(r.span, [0, 3]);
    const v = speeds(r.doc, 0, 3, 400);
    assert.ok(spread(v) < 1e-6, `speed from ${Math.min(...v)} to ${Math.max(...v)}`);
    assert.ok(Math.abs(v[0] - r.length / 3) < 1e-6 * v[0], 'the speed is the path length over the span');
  });
  test('the node moves along the same path: every position it had lies on the new one (1e-9), ends kept', () => {
    const { doc } = constantSpeed(before, 'n');
    const curve = doc.curves.at(-1), pivot = [10, 10];
    assert.equal(curve.hidden, true);
    for (let q = 0; q <= 300; q++) {
      const p = at(before, (3 * q) / 300), P = [p[0] + pivot[0], p[1] + pivot[1]];
      assert.ok(nearest(curve, P).distance < 1e-9 * 400, `time ${(3 * q) / 300}`);
    }
    assert.deepEqual(at(doc, 0), at(before, 0));
    const e = at(doc, 3), f = at(before, 3);
    assert.ok(Math.hypot(e[0] - f[0], e[1] - f[1]) < 1e-9);
    assert.equal(doc.animation.tracks.filter((t) => t.node === 'n').map((t) => t.channel).join(), 'path');
    assert.deepEqual(restore(doc), doc, 'a valid document in normal form');
  });
  test('a child node: the path is in the parent\'s space, as its translate was', () => {
    const b = docWith(tracks, { parent: true }), { doc } = constantSpeed(b, 'n');
    const world = (d, t) => apply(poseAt(d, t).n.matrix, [10, 10]);
    const p0 = world(b, 0), q0 = world(doc, 0);
    assert.ok(Math.hypot(p0[0] - q0[0], p0[1] - q0[1]) < 1e-9);
    assert.ok(spread(speeds(doc, 0, 3)) < 1e-6);
  });
  test('Bezier tracks: exact when both axes share their handle times; fitted within 1e-9 of the size otherwise', () => {
    const bz = (id, channel, values, hx) => ({ id, node: 'n', channel, type: 'bezier', keys: values.map((value, i) => ({
      time: i, value, in: [i - hx[i], value - 10], out: [i + hx[i], value + 10],
    })) });
    const same = docWith([bz('x', 'translate.x', [0, 100, 150], [0.3, 0.3, 0.3]), bz('y', 'translate.y', [0, 60, 200], [0.3, 0.3, 0.3])]);
    const r = constantSpeed(same, 'n');
    assert.equal(r.exact, true);
    assert.ok(spread(speeds(r.doc, 0, 2)) < 1e-6);
    const other = docWith([bz('x', 'translate.x', [0, 100, 150], [0.3, 0.3, 0.3]), bz('y', 'translate.y', [0, 60, 200], [0.1, 0.45, 0.2])]);
    const f = constantSpeed(other, 'n');
    assert.equal(f.exact, false);
    assert.ok(spread(speeds(f.doc, 0, 2)) < 1e-6);
    const curve = f.doc.curves.at(-1);
    for (let q = 0; q <= 100; q++) {
      const p = at(other, (2 * q) / 100);
      assert.ok(nearest(curve, [p[0] + 10, p[1] + 10]).distance < 1e-9 * 250, `time ${(2 * q) / 100}`);
    }
  });
});

describe('constant speed: a path track', () => {
  test('keys keep their places on the path and get times in proportion to the distance between them: speed constant to 1e-6', () => {
    const rand = rng(3);
    for (let trial = 0; trial < 10; trial++) {
      const n = 3 + Math.floor(rand() * 5);
      let time = 0.2;
      const keys = Array.from({ length: n }, (_, i) => { const k = { time, value: i === 0 ? 0 : between(rand, 0, 1) }; time += between(rand, 0.1, 1); return k; });
      const doc = docWith([{ id: 'f', node: 'n', channel: 'path', curve: 'p', type: 'catmull-rom', keys }]);
      const r = constantSpeed(doc, 'n');
      const t = r.doc.animation.tracks[0];
      assert.equal(t.type, 'linear');
      assert.equal(t.keys[0].time, keys[0].time);
      assert.equal(t.keys.at(-1).time, keys.at(-1).time);
      const v = speeds(r.doc, keys[0].time, keys.at(-1).time, 300);
      assert.ok(spread(v) < 1e-6, `trial ${trial}: speed from ${Math.min(...v)} to ${Math.max(...v)}`);
      for (const k of t.keys) assert.ok(keys.some((o) => o.value === k.value), 'values kept');
    }
  });
  test('a path track that goes back and forth keeps one speed both ways', () => {
    const doc = docWith([{ id: 'f', node: 'n', channel: 'path', curve: 'p', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 1, value: 0.8 }, { time: 3, value: 0.3 }] }]);
    const r = constantSpeed(doc, 'n'), turn = 3 * (0.8 / 1.3); // 0.8 of the way there, 0.5 back
    assert.ok(Math.abs(r.doc.animation.tracks[0].keys[1].time - turn) < 1e-12);
    assert.ok(spread([...speeds(r.doc, 0, turn - 1e-3), ...speeds(r.doc, turn + 1e-3, 3)]) < 1e-6);
  });
});

describe('constant speed: refused with the reason', () => {
  test('no animation, a step track, no movement, an unknown node', () => {
    assert.throws(() => constantSpeed(docWith([]), 'n'), /"Ball" has no position animation to re-time/);
    assert.throws(() => constantSpeed(docWith([{ node: 'n', channel: 'translate.x', type: 'step', keys: [{ time: 0, value: 0 }, { time: 1, value: 5 }] }]), 'n'), /steps \(it jumps from key to key\)/);
    assert.throws(() => constantSpeed(docWith([{ node: 'n', channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 3 }, { time: 1, value: 3 }] }]), 'n'), /does not move/);
    assert.throws(() => constantSpeed(docWith([{ node: 'n', channel: 'path', curve: 'p', type: 'linear', keys: [{ time: 0, value: 0.5 }, { time: 1, value: 0.5 }] }]), 'n'), /stays in one place/);
    assert.throws(() => constantSpeed(docWith([]), 'zz'), /there is no node "zz"/);
  });
});
