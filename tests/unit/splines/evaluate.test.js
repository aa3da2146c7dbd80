// Evaluation over u: endpoint and interpolation properties per basis, continuity measured at every
// kind of joint, u = 1, clamping, sampling, one-key curves.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { pointAt, tangentAt, curvatureVectorAt, segmentAt, sample } from '../../../src/splines/evaluate.js';
import { segmentCount, structure } from '../../../src/splines/segments.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, CASES, TYPES, dist } from '../helpers.js';
import { checkJoints } from './joints.js';

const scaled = (a, k) => [a[0] * k, a[1] * k];

describe('evaluate: endpoints and interpolation', () => {
  test('bezier: P(0)=A and P(1)=D on every segment, P\'(0)=3(B-A) and P\'(1)=3(D-C)', () => {
    const c = randomCurve(rng(1), 'bezier', { n: 5 });
    for (let i = 0; i < 4; i++) {
      const a = c.keys[i], b = c.keys[i + 1];
      approx(segmentAt(c, i, 0).point, a.p, 1e-13, `A of segment ${i}`);
      approx(segmentAt(c, i, 1).point, b.p, 1e-13, `D of segment ${i}`);
      approx(segmentAt(c, i, 0).d1, [3 * (a.out[0] - a.p[0]), 3 * (a.out[1] - a.p[1])], 1e-13);
      approx(segmentAt(c, i, 1).d1, [3 * (b.p[0] - b.in[0]), 3 * (b.p[1] - b.in[1])], 1e-13);
    }
  });
  test('hermite: P(0)=P0, P(1)=P1, P\'(0)=R0, P\'(1)=R1 on every segment', () => {
    const c = randomCurve(rng(2), 'hermite', { n: 5, closed: true });
    for (let i = 0; i < 5; i++) {
      const a = c.keys[i], b = c.keys[(i + 1) % 5];
      approx(segmentAt(c, i, 0).point, a.p, 1e-13);
      approx(segmentAt(c, i, 1).point, b.p, 1e-13);
      approx(segmentAt(c, i, 0).d1, a.out, 1e-13);
      approx(segmentAt(c, i, 1).d1, b.in, 1e-13);
    }
  });
  test('catmull-rom passes through every key, with tangent (next - previous)/2 in t', () => {
    for (const closed of [false, true]) {
      const c = randomCurve(rng(3), 'catmull-rom', { n: 7, closed, continuity: 'smooth' });
      const K = c.keys.map((k) => k.p), n = K.length, m = segmentCount(c);
      for (let j = 0; j < n; j++) {
        approx(pointAt(c, j / m), K[j], 1e-13, `key ${j}`);
        if (closed || (j > 0 && j < n - 1)) {
          const prev = K[(j - 1 + n) % n], next = K[(j + 1) % n];
          approx(tangentAt(c, j / m), scaled([next[0] - prev[0], next[1] - prev[1]], m / 2), 1e-12, `tangent at key ${j}`);
        }
      }
    }
  });
  test('catmull-rom passes through its C0 keys too', () => {
    const c = randomCurve(rng(4), 'catmull-rom', { n: 8, continuity: 'C0' });
    c.keys.forEach((k, j) => approx(pointAt(c, j / 7), k.p, 1e-13, `key ${j}`));
  });
  test('bspline passes through its end keys (tripled ends) and through its C0 keys', () => {
    const rand = rng(5);
    for (let trial = 0; trial < 10; trial++) {
      const c = randomCurve(rand, 'bspline', { n: 7 });
      approx(pointAt(c, 0), c.keys[0].p, 1e-13, 'P(0) is the first key');
      approx(pointAt(c, 1), c.keys[6].p, 1e-13, 'P(1) is the last key');
      const { refs, count } = structure(c);
      c.keys.forEach((k, j) => {
        if (k.continuity !== 'C0' || j === 6) return; // the last key is P(1)
        // The segment whose window is (j, j, j, x) starts on key j.
        const i = Array.from({ length: count }, (_, s) => s).find((s) => refs[4 * s] === j && refs[4 * s + 1] === j && refs[4 * s + 2] === j);
        approx(segmentAt(c, i, 0).point, k.p, 1e-13, `C0 key ${j}`);
      });
    }
  });
  test('bspline: a C0 key is a corner along the control polygon (arrives from the previous key, leaves to the next)', () => {
    const c = makeCurve('bspline', [[0, 0], [6, 0], [6, 6], [12, 6]].map((p, j) => ({ p, continuity: j === 1 ? 'C0' : 'C2' })));
    // Windows (0,1,1,1) and (1,1,1,2) are straight pieces into and out of the corner at (6, 0).
    const { count } = structure(c);
    const into = Array.from({ length: count }, (_, i) => segmentAt(c, i, 1).point).findIndex((p) => p[0] === 6 && p[1] === 0);
    for (const t of [0, 0.3, 0.7]) {
      const p = segmentAt(c, into, t).point, q = segmentAt(c, into + 1, 1 - t).point;
      approx(p[1], 0, 1e-15, 'arrives along y = 0');
      approx(q[0], 6, 1e-14, 'leaves along x = 6');
    }
  });
  test('P(1) is the last key of an open curve (every type); a closed curve ends where it starts', () => {
    const rand = rng(6);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed });
      if (closed) approx(pointAt(c, 1), pointAt(c, 0), 1e-13, `${label}: P(1) = P(0)`);
      else approx(pointAt(c, 1), c.keys[4].p, 1e-13, `${label}: P(1) is the last key`);
      if (closed && type !== 'bspline') approx(pointAt(c, 1), c.keys[0].p, 1e-13, `${label}: P(1) is the first key`);
    }
  });
});

describe('evaluate: the global parameter u', () => {
  test('u = 1 is never NaN, for every type and every key count', () => {
    const rand = rng(7);
    for (const { type, closed, label } of CASES) for (let n = 1; n <= 5; n++) {
      const c = randomCurve(rand, type, { n, closed });
      for (const f of [pointAt, tangentAt, curvatureVectorAt]) {
        const v = f(c, 1);
        assert.ok(Number.isFinite(v[0]) && Number.isFinite(v[1]), `${label} n=${n} ${f.name}(1) = ${v}`);
      }
    }
  });
  test('u = 1 is the end of the last segment', () => {
    const rand = rng(8);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 4, closed }), m = segmentCount(c);
      approx(pointAt(c, 1), segmentAt(c, m - 1, 1).point, 1e-15, label);
      approx(tangentAt(c, 1), scaled(segmentAt(c, m - 1, 1).d1, m), 1e-15, label);
    }
  });
  test('u outside [0, 1] is clamped', () => {
    const c = randomCurve(rng(9), 'catmull-rom', { n: 4 });
    for (const f of [pointAt, tangentAt, curvatureVectorAt]) {
      assert.deepEqual(f(c, -0.25), f(c, 0), f.name);
      assert.deepEqual(f(c, -Infinity), f(c, 0), f.name);
      assert.deepEqual(f(c, 1.5), f(c, 1), f.name);
      assert.deepEqual(f(c, Infinity), f(c, 1), f.name);
    }
  });
  test('segment i covers [i/m, (i+1)/m]: pointAt((i + t)/m) is segment i at t', () => {
    const rand = rng(10);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed }), m = segmentCount(c);
      for (let i = 0; i < m; i++) for (const t of [0.125, 0.5, 0.875]) approx(pointAt(c, (i + t) / m), segmentAt(c, i, t).point, 1e-12, `${label} segment ${i}`);
    }
  });
  test('tangentAt is d/du and curvatureVectorAt is d²/du² (central differences)', () => {
    const rand = rng(11);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 4, closed }), m = segmentCount(c), h = 1e-5;
      for (let k = 0; k < 10; k++) {
        const i = Math.floor(rand() * m), u = (i + 0.1 + 0.8 * rand()) / m;
        const p = (v) => pointAt(c, v), d = tangentAt(c, u);
        const fd = [(p(u + h)[0] - p(u - h)[0]) / (2 * h), (p(u + h)[1] - p(u - h)[1]) / (2 * h)];
        approx(d, fd, { rel: 1e-6 }, `${label} d/du`);
        const dd = [(tangentAt(c, u + h)[0] - tangentAt(c, u - h)[0]) / (2 * h), (tangentAt(c, u + h)[1] - tangentAt(c, u - h)[1]) / (2 * h)];
        approx(curvatureVectorAt(c, u), dd, { rel: 1e-6 }, `${label} d²/du²`);
      }
    }
  });
});

describe('evaluate: sample', () => {
  test('sample(curve, count) has count points and equals pointAt at uniform u to 1e-12', () => {
    const rand = rng(12);
    for (const { type, closed, label } of CASES) for (const n of [2, 3, 6]) {
      const c = randomCurve(rand, type, { n, closed }), size = sizeOf(c);
      for (const count of [1, 2, 3, 7, 10, 64, 101, 1000]) {
        const s = sample(c, count);
        assert.ok(s instanceof Float64Array, 'a Float64Array');
        assert.equal(s.length, 2 * count, `${label} count=${count}`);
        for (let k = 0; k < count; k++) {
          const u = count === 1 ? 0 : k / (count - 1);
          approx([s[2 * k], s[2 * k + 1]], pointAt(c, u), { abs: 1e-12 * size }, `${label} n=${n} count=${count} k=${k}`);
        }
      }
    }
  });
  test('sample ends exactly at P(0) and P(1)', () => {
    const c = randomCurve(rng(13), 'bezier', { n: 7 });
    const s = sample(c, 33);
    approx([s[0], s[1]], c.keys[0].p, 1e-13);
    approx([s[64], s[65]], c.keys[6].p, 1e-13);
  });
  test('sample with count 0 is empty, and writes into a given buffer', () => {
    const c = randomCurve(rng(14), 'hermite', { n: 3 });
    assert.equal(sample(c, 0).length, 0);
    const out = new Float64Array(20);
    assert.equal(sample(c, 10, out), out);
    approx(Array.from(out.slice(18)), pointAt(c, 1), 1e-13);
  });
});

describe('evaluate: one-key curves', () => {
  test('a one-key curve is its key: point, sample; its tangent is zero', () => {
    for (const type of TYPES) for (const closed of [false, true]) {
      const c = randomCurve(rng(15), type, { n: 1, closed });
      for (const u of [0, 0.5, 1]) {
        assert.deepEqual(pointAt(c, u), c.keys[0].p, type);
        assert.deepEqual(tangentAt(c, u), [0, 0], type);
      }
      assert.deepEqual(Array.from(sample(c, 3)), [...c.keys[0].p, ...c.keys[0].p, ...c.keys[0].p], type);
    }
  });
});

describe('evaluate: continuity at every kind of joint', () => {
  test('C0 keys meet, G1 keys have parallel tangents, C1 keys equal d/du to 1e-12, B-splines are C2 (seeded random curves)', () => {
    const rand = rng(16);
    let counted = 0;
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 20; trial++) {
      counted += checkJoints(randomCurve(rand, type, { n: 2 + (trial % 7), closed }), `${label} #${trial}`);
    }
    assert.ok(counted > 500, `checked ${counted} joints`);
  });
  test('a C0 corner may really differ: the one-sided tangents of a corner are not parallel', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [1, 0], continuity: 'C1' },
      { p: [3, 0], in: [2, 0], out: [3, 1], continuity: 'C0' },
      { p: [3, 3], in: [3, 2], out: [3, 3], continuity: 'C1' }]);
    assert.equal(checkJoints(c, 'corner'), 1);
    approx(segmentAt(c, 0, 1).d1, [3, 0], 0);
    approx(segmentAt(c, 1, 0).d1, [0, 3], 0);
    assert.ok(dist(segmentAt(c, 0, 1).d1, segmentAt(c, 1, 0).d1) > 1);
  });
});

describe('evaluate: into a given array', () => {
  test('pointAt(curve, u, out) and tangentAt(curve, u, out) write P(u) and dP/du into out and return it, every type, open and closed', () => {
    const rand = rng(401);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed }), other = randomCurve(rand, type, { n: 4, closed });
      const out = [7, 7], tan = [7, 7];
      for (let k = 0; k <= 20; k++) {
        const u = k / 20;
        assert.equal(pointAt(c, u, out), out, `${label}: returns out`);
        assert.deepEqual(out, pointAt(c, u), `${label} P(${u})`);
        assert.equal(tangentAt(c, u, tan), tan);
        assert.deepEqual(tan, tangentAt(c, u), `${label} P'(${u})`);
        // Alternating curves: the remembered compiled form is the asked curve's.
        assert.deepEqual(pointAt(other, u, out), pointAt(other, u), `${label}: another curve between`);
      }
      assert.notEqual(pointAt(c, 0.5), pointAt(c, 0.5), 'without out: a new array each call');
    }
  });
  test('a one-key curve writes its point (and a zero tangent) into out', () => {
    const c = makeCurve('catmull-rom', [{ p: [3, 4], continuity: 'C1' }]);
    assert.deepEqual(pointAt(c, 0.3, [0, 0]), [3, 4]);
    assert.deepEqual(tangentAt(c, 0.3, [9, 9]), [0, 0]);
  });
});
