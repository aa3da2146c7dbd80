// Shape tracks evaluated (src/anim/shapes.js) against their definition: key j holds shape S_j at
// value j; at value v the keys are (1 - w) S_j + w S_j+1 with j = clamp(floor(v), 0, S - 2), w = v - j,
// every coordinate; the value is the track's, so the morph eases as the track does. Continuity:
// a C1 joint in every shape is C1 at every blend (proved here on the blended curve's one-sided
// derivatives, to 1e-12).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { approx, rng, randomCurve, between } from '../helpers.js';
import { shapeKeysAtValue, shapeKeysAt, curveAt, shapeTrackOf } from '../../../src/anim/shapes.js';
import { valueAt, poseAt } from '../../../src/anim/index.js';
import { frameOf } from '../../../src/anim/frame.js';
import { restore } from '../../../src/doc/restore.js';
import { segmentBezier } from '../../../src/splines/index.js';

const coords = (keys) => keys.flatMap((k) => [...k.p, ...(k.in ?? []), ...(k.out ?? [])]);

/** A shape track of `shapes` (key lists) at times 0, 1, 2, ... of `type`. */
function trackOf(curveId, shapes, type = 'linear', extra = {}) {
  return {
    id: 't1', curve: curveId, channel: 'shape', type, extrapolate: 'hold', ...extra,
    keys: shapes.map((shape, j) => (type === 'bezier'
      ? { time: j, value: j, in: [j - 0.3, j], out: [j + 0.3, j], continuity: 'C1', shape }
      : { time: j, value: j, continuity: 'C0', shape })),
  };
}

test('at a shape key\'s value the curve is that shape exactly; between, every coordinate is (1 - w) a + w b; beyond the ends the end pair goes on', () => {
  const rand = rng(17);
  for (const type of ['bezier', 'hermite', 'bspline', 'catmull-rom']) {
    const shapes = [0, 1, 2].map(() => randomCurve(rand, type, { n: 7, closed: true }).keys);
    const track = trackOf('c1', shapes);
    for (let j = 0; j < 3; j++) assert.equal(shapeKeysAtValue(track, type, j), shapes[j], `${type}: value ${j} is shape ${j} itself`);
    for (let q = 0; q < 50; q++) {
      const v = between(rand, -0.5, 2.5), j = v <= 0 ? 0 : v >= 2 ? 1 : Math.floor(v), w = v - j;
      const want = coords(shapes[j]).map((a, i) => (1 - w) * a + w * coords(shapes[j + 1])[i]);
      approx(coords(shapeKeysAtValue(track, type, v)), want, 1e-12, `${type} at ${v}`);
    }
  }
});

test('the shape at a time is the blend at the track\'s value there: easing a morph is easing its track', () => {
  const rand = rng(3);
  const shapes = [randomCurve(rand, 'bezier', { n: 5 }).keys, randomCurve(rand, 'bezier', { n: 5 }).keys];
  const track = trackOf('c1', shapes, 'bezier');
  track.keys[0].out = [0.42, 0]; track.keys[1].in = [1 - 0.42, 1]; // CSS ease-in-out
  for (const time of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
    const v = valueAt(track, time);
    approx(coords(shapeKeysAt(track, 'bezier', time)), coords(shapeKeysAtValue(track, 'bezier', v)), 1e-15, `t ${time}`);
  }
  assert.ok(valueAt(track, 0.25) < 0.25, 'eased in: slow at first');
});

test('a C1 joint of every shape key stays C1 while morphing: the one-sided derivatives match at every blend, to 1e-12', () => {
  const rand = rng(41);
  for (const type of ['bezier', 'hermite']) {
    for (let trial = 0; trial < 20; trial++) {
      const shapes = [0, 1, 2].map(() => randomCurve(rand, type, { n: 6, continuity: 'smooth', size: 50 + 200 * rand() }).keys);
      const track = trackOf('c1', shapes);
      for (const v of [0.13, 0.5, 0.77, 1.25, 1.999, 2.4]) {
        const curve = { type, closed: false, keys: shapeKeysAtValue(track, type, v) };
        for (let i = 1; i < curve.keys.length - 1; i++) {
          // Derivative leaving the joint on segment i (3 (P1 - P0)) and arriving on segment i - 1 (3 (P3 - P2)).
          const a = segmentBezier(curve, i - 1), b = segmentBezier(curve, i);
          const arriving = [3 * (a[3][0] - a[2][0]), 3 * (a[3][1] - a[2][1])], leaving = [3 * (b[1][0] - b[0][0]), 3 * (b[1][1] - b[0][1])];
          approx(leaving, arriving, 1e-12, `${type} trial ${trial}, v ${v}, joint ${i}`);
        }
      }
    }
  }
});

test('continuity steps at a shape key: the blend takes the continuity of the shape at or before it', () => {
  const a = [{ p: [0, 0], continuity: 'C1' }, { p: [1, 0], continuity: 'C0' }], b = [{ p: [0, 1], continuity: 'C0' }, { p: [1, 1], continuity: 'C1' }];
  const track = trackOf('c1', [a, b]);
  assert.deepEqual(shapeKeysAtValue(track, 'catmull-rom', 0.9).map((k) => k.continuity), ['C1', 'C0']);
  assert.deepEqual(shapeKeysAtValue(track, 'catmull-rom', 1).map((k) => k.continuity), ['C0', 'C1']);
});

test('curveAt: the same object for the same time and for its own result; the curve itself without a shape track', () => {
  const doc = restore({
    format: 'spline-studio', version: 3,
    curves: [{ id: 'a', keys: [{ p: [0, 0] }, { p: [10, 0] }] }, { id: 'b', keys: [{ p: [0, 5] }, { p: [9, 5] }] }],
    animation: { tracks: [{ curve: 'a', channel: 'shape', type: 'linear', keys: [{ time: 0, shape: [{ p: [0, 0] }, { p: [10, 0] }] }, { time: 2, shape: [{ p: [0, 20] }, { p: [10, 20] }] }] }] },
  });
  const [a, b] = doc.curves;
  assert.equal(curveAt(doc, b, 1), b);
  assert.equal(curveAt(doc, a, undefined), a);
  const at1 = curveAt(doc, a, 1);
  assert.deepEqual(at1.keys.map((k) => k.p), [[0, 10], [10, 10]]);
  assert.equal(curveAt(doc, a, 1), at1, 'cached');
  assert.equal(curveAt(doc, at1, 1), at1, 'a result at its own time is itself');
  assert.notEqual(curveAt(doc, a, 1.5), at1);
  assert.equal(shapeTrackOf(doc, 'a'), doc.animation.tracks[0]);
  assert.equal(shapeTrackOf(doc, 'b'), null);
});

test('frameOf draws each curve at the time its pose was made for; a path track follows its curve as it is then', () => {
  const doc = restore({
    format: 'spline-studio', version: 3,
    curves: [{ id: 'road', type: 'bezier', keys: [{ p: [0, 0] }, { p: [100, 0] }] }, { id: 'dot', keys: [{ p: [0, 0] }, { p: [1, 0] }] }],
    scene: { nodes: [{ id: 'rider', shape: { curves: ['dot'] } }, { id: 'holder', shape: { curves: ['road'] } }] },
    animation: {
      duration: 2,
      tracks: [
        { curve: 'road', channel: 'shape', type: 'linear', keys: [{ time: 0, shape: [{ p: [0, 0] }, { p: [100, 0] }] }, { time: 2, shape: [{ p: [0, 40] }, { p: [100, 40] }] }] },
        { node: 'rider', channel: 'path', type: 'linear', curve: 'road', keys: [{ time: 0, value: 0.5 }, { time: 2, value: 0.5 }] },
      ],
    },
  });
  const frame = frameOf(doc, poseAt(doc, 1), [1, 0, 0, 1, 0, 0]);
  const road = frame.items.find((it) => it.id === 'holder').curves[0];
  assert.deepEqual(road.keys.map((k) => k.p), [[0, 20], [100, 20]]);
  // An explicit time wins over the pose's.
  assert.deepEqual(frameOf(doc, poseAt(doc, 1), [1, 0, 0, 1, 0, 0], { time: 2 }).items.find((it) => it.id === 'holder').curves[0].keys[0].p, [0, 40]);
  approx(poseAt(doc, 1).rider.translate, [50, 20], 1e-9, 'the rider is on the road as it is at 1 s');
});
