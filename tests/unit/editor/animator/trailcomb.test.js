// The motion path's curvature comb (issue 16): for a node moving along an S in time, the
// curvature at each sample (from central differences of its world position) matches the exact
// kappa = cross(v, a) / |v|^3 of its tracks' polynomials, and the one inflection is found where
// cross(v, a) changes sign; a straight motion has no teeth and no inflection.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { motionComb } from '../../../../src/editor/animator/trailcomb.js';
import { combOfSamples } from '../../../../src/splines/index.js';
import { restore } from '../../../../src/doc/restore.js';

// x(s) = 300 s, y(s) = 600 s (2s - 1)(s - 1) with s = time / 2: odd about s = 1/2, the point (150, 0).
const doc = (ySlope) => restore({
  format: 'spline-studio', version: 3,
  curves: [{ id: 'c', type: 'bezier', keys: [{ p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C0' }, { p: [1, 0], in: [1, 0], out: [1, 0], continuity: 'C0' }] }],
  scene: { nodes: [{ id: 'n', shape: { curves: ['c'] } }] },
  animation: { duration: 2, fps: 30, tracks: [
    { id: 't1', node: 'n', channel: 'translate.x', type: 'hermite', keys: [{ time: 0, value: 0, in: 150, out: 150, continuity: 'C1' }, { time: 2, value: 300, in: 150, out: 150, continuity: 'C1' }] },
    { id: 't2', node: 'n', channel: 'translate.y', type: 'hermite', keys: [{ time: 0, value: 0, in: ySlope, out: ySlope, continuity: 'C1' }, { time: 2, value: 0, in: ySlope, out: ySlope, continuity: 'C1' }] },
  ] },
});

test('curvature of the motion path in time matches the tracks\' polynomials; the inflection is at (150, 0)', () => {
  const d = doc(300), node = d.scene.nodes[0];
  const { points, d1, d2, marks } = motionComb(d, node);
  const comb = combOfSamples(points, d1, d2);
  for (let j = 0; j < comb.count; j++) {
    const time = (j / (comb.count - 1)) * 2, s = time / 2;
    // dx/dtime = 150, dy/dtime = 300 (6 s^2 - 6 s + 1), d2y = 150 (12 s - 6), d2x = 0.
    const vx = 150, vy = 300 * (6 * s * s - 6 * s + 1), ay = 150 * (12 * s - 6);
    const want = (vx * ay) / Math.hypot(vx, vy) ** 3;
    assert.ok(Math.abs(comb.k[j] - want) <= 1e-5 * Math.abs(want) + 1e-9, `sample ${j}: ${comb.k[j]} vs ${want}`);
  }
  assert.equal(marks.length, 1);
  assert.ok(Math.hypot(marks[0][0] - 150, marks[0][1]) < 1e-6, `inflection at ${marks[0]}`);
});

test('a straight motion has no curvature and no inflection', () => {
  const d = doc(0), node = d.scene.nodes[0];
  const { points, d1, d2, marks } = motionComb(d, node);
  const comb = combOfSamples(points, d1, d2);
  assert.deepEqual(marks, []);
  for (let j = 0; j < comb.count; j++) assert.equal(comb.k[j], 0);
});
