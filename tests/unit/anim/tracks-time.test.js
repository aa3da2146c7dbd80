// Smooth keys are smooth in time (issue 16, section 1): Catmull-Rom tracks are C1 and B-spline
// tracks C2 in time at every smooth key of unevenly spaced keys (one-sided derivatives in
// seconds, exact for cubics, compared to 1e-6), exactly as before where keys are evenly spaced,
// and timing "uniform" keeps version 2's motion. The exporters' exact pieces follow.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { valueAt } from '../../../src/anim/tracks.js';
import { cover, piecesValue } from '../../../src/anim/export/timeline-segments.js';
import { approx, rng, between } from '../helpers.js';

const track = (type, keys, more = {}) => ({ id: 't', node: 'n', channel: 'rotate', type, keys, extrapolate: 'hold', ...more });
const key = (time, value, continuity) => ({ time, value, ...(continuity ? { continuity } : {}) });

// First and second derivatives of a cubic from four samples of one segment (Newton's forward and
// backward differences: exact for degree 3), step h.
function right(f, x, h) {
  const y = [0, 1, 2, 3].map((k) => f(x + k * h));
  const d1 = y[1] - y[0], d2 = y[2] - 2 * y[1] + y[0], d3 = y[3] - 3 * y[2] + 3 * y[1] - y[0];
  return [(d1 - d2 / 2 + d3 / 3) / h, (d2 - d3) / (h * h)];
}
function left(f, x, h) {
  const y = [0, 1, 2, 3].map((k) => f(x - k * h));
  const d1 = y[0] - y[1], d2 = y[0] - 2 * y[1] + y[2], d3 = y[0] - 3 * y[1] + 3 * y[2] - y[3];
  return [(d1 + d2 / 2 + d3 / 3) / h, (d2 + d3) / (h * h)];
}
const sides = (tr, j) => {
  const k = tr.keys, f = (x) => valueAt(tr, x);
  return [left(f, k[j].time, (k[j].time - k[j - 1].time) / 4), right(f, k[j].time, (k[j + 1].time - k[j].time) / 4)];
};
function unevenKeys(rand, n, smooth) {
  const keys = [];
  let time = between(rand, -2, 2);
  for (let j = 0; j < n; j++) {
    keys.push(key(time, between(rand, -100, 100), rand() < 0.15 ? 'C0' : smooth));
    time += Math.exp(between(rand, Math.log(0.05), Math.log(4))); // spans from 0.05 s to 4 s
  }
  return keys;
}
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b)), `${what}: ${a} and ${b}`);

describe('smooth in time: the issue\'s track (keys at 0, 1, 1.25 and 3 s)', () => {
  const keys = [key(0, 0), key(1, 4), key(1.25, 12), key(3, 24)];
  test('version 2 hitched: 6 then 24 units/s at 1 s, 40 then 5.7 at 1.25 s (timing "uniform" keeps that)', () => {
    const old = track('catmull-rom', keys, { timing: 'uniform' });
    const [[l1], [r1]] = sides(old, 1), [[l2], [r2]] = sides(old, 2);
    approx([l1, r1, l2, r2], [6, 24, 40, 10 / 1.75], 1e-9);
  });
  test('now one velocity each: the chord of the neighbours, 12 / 1.25 and 20 / 2 units/s', () => {
    const tr = track('catmull-rom', keys);
    const [[l1], [r1]] = sides(tr, 1), [[l2], [r2]] = sides(tr, 2);
    approx([l1, r1, l2, r2], [9.6, 9.6, 10, 10], 1e-9);
    for (const k of keys) assert.equal(valueAt(tr, k.time), k.value, 'passes through its keys');
  });
});

describe('smooth in time: random unevenly spaced tracks', () => {
  for (const parameterization of ['uniform', 'centripetal', 'chordal']) {
    test(`catmull-rom (${parameterization}): velocity equal on both sides of every smooth key (1e-6), through every key`, () => {
      const rand = rng(parameterization.length);
      for (let trial = 0; trial < 40; trial++) {
        const keys = unevenKeys(rand, 3 + Math.floor(rand() * 8), 'C1');
        const tr = track('catmull-rom', keys, parameterization === 'uniform' ? {} : { parameterization });
        for (let j = 0; j < keys.length; j++) assert.equal(valueAt(tr, keys[j].time), keys[j].value);
        for (let j = 1; j < keys.length - 1; j++) {
          if (keys[j].continuity === 'C0') continue;
          const [[l], [r]] = sides(tr, j);
          near(l, r, 1e-6, `trial ${trial}, key ${j}`);
        }
      }
    });
  }
  test('bspline: velocity and acceleration equal on both sides of every smooth key (1e-6); ends and C0 keys reached exactly', () => {
    const rand = rng(33);
    for (let trial = 0; trial < 40; trial++) {
      const keys = unevenKeys(rand, 3 + Math.floor(rand() * 8), 'C2');
      const tr = track('bspline', keys);
      assert.equal(valueAt(tr, keys[0].time), keys[0].value);
      assert.equal(valueAt(tr, keys.at(-1).time), keys.at(-1).value);
      for (let j = 1; j < keys.length - 1; j++) {
        if (keys[j].continuity === 'C0') { approx(valueAt(tr, keys[j].time), keys[j].value, 1e-13); continue; }
        const [[l1, l2], [r1, r2]] = sides(tr, j);
        near(l1, r1, 1e-6, `trial ${trial}, key ${j}, velocity`);
        near(l2, r2, 1e-6, `trial ${trial}, key ${j}, acceleration`);
      }
    }
  });
  test('what the test measures: version 2\'s timing breaks both on the same tracks', () => {
    const rand = rng(2);
    const keys = unevenKeys(rand, 6, 'C1').map((k) => ({ ...k, continuity: 'C1' }));
    const [[l], [r]] = sides(track('catmull-rom', keys, { timing: 'uniform' }), 2);
    assert.ok(Math.abs(l - r) > 1e-3 * Math.max(Math.abs(l), Math.abs(r)), `${l} vs ${r}`);
    const b = keys.map((k) => ({ ...k, continuity: 'C2' }));
    const [[l1], [r1]] = sides(track('bspline', b, { timing: 'uniform' }), 2);
    assert.ok(Math.abs(l1 - r1) > 1e-3 * Math.max(Math.abs(l1), Math.abs(r1)), `${l1} vs ${r1}`);
  });
});

describe('smooth in time: evenly spaced keys move exactly as before', () => {
  test('catmull-rom and bspline: the same values as timing "uniform" (version 2) to 1e-12', () => {
    const rand = rng(10);
    for (let trial = 0; trial < 30; trial++) {
      const n = 2 + Math.floor(rand() * 8), start = between(rand, -5, 5), step = between(rand, 0.05, 3);
      for (const [type, smooth] of [['catmull-rom', 'C1'], ['bspline', 'C2']]) {
        const keys = Array.from({ length: n }, (_, j) => key(start + j * step, between(rand, -100, 100), rand() < 0.2 ? 'C0' : smooth));
        const now = track(type, keys), old = track(type, keys, { timing: 'uniform' });
        for (let q = 0; q <= 60; q++) {
          const x = start + ((n - 1) * step * q) / 60;
          approx(valueAt(now, x), valueAt(old, x), 1e-12, `${type} n ${n} at ${x}`);
        }
      }
    }
  });
});

describe('smooth in time: the parameterization of Catmull-Rom tracks', () => {
  test('the slope at a smooth key is the direction of the Barry-Goldman tangent of the points (time, value)', () => {
    const rand = rng(61);
    for (const [name, alpha] of [['centripetal', 0.5], ['chordal', 1]]) {
      for (let trial = 0; trial < 20; trial++) {
        const keys = unevenKeys(rand, 5, 'C1').map((k) => ({ ...k, continuity: 'C1' }));
        const tr = track('catmull-rom', keys, { parameterization: name });
        for (let j = 1; j < 4; j++) {
          const P = [keys[j - 1], keys[j], keys[j + 1]].map((k) => [k.time, k.value]);
          const d0 = Math.hypot(P[1][0] - P[0][0], P[1][1] - P[0][1]) ** alpha, d1 = Math.hypot(P[2][0] - P[1][0], P[2][1] - P[1][1]) ** alpha;
          // The pyramid's derivative at t1: (P1 - P0)/d0 - (P2 - P0)/(d0 + d1) + (P2 - P1)/d1.
          const m = [0, 1].map((c) => (P[1][c] - P[0][c]) / d0 - (P[2][c] - P[0][c]) / (d0 + d1) + (P[2][c] - P[1][c]) / d1);
          const [[l], [r]] = sides(tr, j);
          approx([l, r], [m[1] / m[0], m[1] / m[0]], 1e-7, `${name} trial ${trial} key ${j}`);
        }
      }
    }
  });
});

describe('smooth in time: the exporters\' exact pieces follow', () => {
  test('Bezier pieces of uneven catmull-rom and bspline tracks give valueAt to 1e-12', () => {
    const rand = rng(14);
    for (let trial = 0; trial < 20; trial++) {
      for (const [type, smooth, more] of [['catmull-rom', 'C1', {}], ['catmull-rom', 'C1', { parameterization: 'centripetal' }], ['bspline', 'C2', {}], ['bspline', 'C2', { timing: 'uniform' }]]) {
        const keys = unevenKeys(rand, 6, smooth), tr = track(type, keys, more);
        const from = keys[0].time, to = keys.at(-1).time, { pieces } = cover(tr, from, to);
        for (let q = 0; q <= 100; q++) {
          const x = from + ((to - from) * q) / 100;
          approx(piecesValue(pieces, x), valueAt(tr, x), 1e-11, `${type} ${JSON.stringify(more)} at ${x}`);
        }
      }
    }
  });
});
