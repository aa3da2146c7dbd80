// Every basis reaches the screen as its exact cubic Bezier form; de Casteljau and sub-segments.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { toBeziers, segmentBezier, deCasteljau, bezierPart } from '../../../src/splines/bezier.js';
import { segmentAt, pointAt } from '../../../src/splines/evaluate.js';
import { segmentCount } from '../../../src/splines/segments.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, bernstein, dist, CASES } from '../helpers.js';

describe('bezier: toBeziers is an exact change of basis', () => {
  test('toBeziers reproduces pointAt on every segment to 1e-12, for every type, open and closed', () => {
    const rand = rng(21);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 10; trial++) {
      const c = randomCurve(rand, type, { n: 1 + (trial % 6), closed }), size = sizeOf(c);
      const bez = toBeziers(c), m = segmentCount(c);
      assert.equal(bez.length, m, `${label}: one Bezier per segment`);
      bez.forEach((b, i) => {
        for (let k = 0; k <= 16; k++) {
          const t = k / 16;
          approx(bernstein(b, t), segmentAt(c, i, t).point, { abs: 1e-12 * size }, `${label} #${trial} segment ${i} t=${t}`);
          if (k % 4 === 1) approx(bernstein(b, t), pointAt(c, (i + t) / m), { abs: 1e-12 * size }, `${label} pointAt`);
        }
      });
    }
  });
  test('consecutive Bezier segments share their end points (D of one is A of the next)', () => {
    const rand = rng(22);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 6, closed }), bez = toBeziers(c);
      for (let i = 1; i < bez.length; i++) approx(bez[i][0], bez[i - 1][3], { abs: 1e-12 * sizeOf(c) }, `${label} joint ${i}`);
      if (closed) approx(bez[0][0], bez[bez.length - 1][3], { abs: 1e-12 * sizeOf(c) }, `${label} closing joint`);
    }
  });
  test('a bezier curve returns its own keys, as copies', () => {
    const c = randomCurve(rng(23), 'bezier', { n: 3 });
    const bez = toBeziers(c);
    assert.deepEqual(bez[1], [c.keys[1].p, c.keys[1].out, c.keys[2].in, c.keys[2].p]);
    bez[1][0][0] = 1e9;
    assert.notEqual(c.keys[1].p[0], 1e9, 'mutating the result leaves the curve alone');
  });
  test('hermite: B = P0 + R0/3 and C = P1 - R1/3', () => {
    const c = makeCurve('hermite', [{ p: [0, 0], in: [0, 0], out: [3, 6], continuity: 'C1' }, { p: [9, 0], in: [6, -3], out: [0, 0], continuity: 'C1' }]);
    approx(segmentBezier(c, 0), [[0, 0], [1, 2], [7, 1], [9, 0]], 1e-15);
  });
  test('catmull-rom: B + (C - A)/6 and C - (D - B)/6, with the end keys duplicated', () => {
    const c = makeCurve('catmull-rom', [[0, 0], [3, 3], [6, 0]].map((p) => ({ p, continuity: 'C1' })));
    approx(toBeziers(c), [[[0, 0], [0.5, 0.5], [2, 3], [3, 3]], [[3, 3], [4, 3], [5.5, 0.5], [6, 0]]], 1e-15);
  });
  test('bspline: the closed square (±3, ±3) has Bezier points (B0 + 4B1 + B2)/6, (4B1 + 2B2)/6, ...', () => {
    const c = makeCurve('bspline', [[-3, -3], [3, -3], [3, 3], [-3, 3]].map((p) => ({ p, continuity: 'C2' })), { closed: true });
    approx(toBeziers(c)[0], [[-2, -2], [-1, -3], [1, -3], [2, -2]], 1e-15);
  });
});

describe('bezier: B-spline corners', () => {
  test('regression: a tripled B-spline key gives exactly coincident Bezier points (a clean corner, not rounding noise)', () => {
    const rand = rng(25);
    for (let trial = 0; trial < 200; trial++) {
      const c = randomCurve(rand, 'bspline', { n: 5, closed: trial % 2 === 1, continuity: 'C0' });
      const bez = toBeziers(c);
      bez.forEach((b, i) => {
        const next = bez[(i + 1) % bez.length];
        const corner = c.keys.find((k) => dist(k.p, b[3]) < 1e-9);
        if (!corner || (!c.closed && i === bez.length - 1)) return;
        // Entering the corner: C = D; leaving it: A = B, bit for bit.
        assert.deepEqual(b[2], b[3], `trial ${trial}: piece ${i} arrives with C = D`);
        assert.deepEqual(next[1], next[0], `trial ${trial}: piece ${i + 1} leaves with B = A`);
        assert.deepEqual(b[3], corner.p, 'the corner is the key itself');
      });
    }
  });
});

describe('bezier: de Casteljau', () => {
  const rand = rng(24);
  const random = () => Array.from({ length: 4 }, () => [rand() * 20 - 10, rand() * 20 - 10]);
  test('the levels are the notes\' construction: P, Q, R, then S, T, then the point', () => {
    const [A, B, C, D] = [[0, 0], [0, 8], [8, 8], [8, 0]];
    const r = deCasteljau([A, B, C, D], 0.25);
    approx(r.level1, [[0, 2], [2, 8], [8, 6]], 0);
    approx(r.level2, [[0.5, 3.5], [3.5, 7.5]], 0);
    approx(r.point, [1.25, 4.5], 0);
  });
  test('the de Casteljau point is the Bernstein form A(1-t)^3 + 3B(1-t)^2 t + 3C(1-t)t^2 + Dt^3', () => {
    for (let k = 0; k < 50; k++) {
      const b = random(), t = rand();
      approx(deCasteljau(b, t).point, bernstein(b, t), 1e-13);
    }
  });
  test('the two halves trace the original: left(s) = B(t s), right(s) = B(t + (1 - t) s)', () => {
    for (let k = 0; k < 20; k++) {
      const b = random(), t = rand(), { left, right } = deCasteljau(b, t);
      for (const s of [0, 0.2, 0.5, 0.9, 1]) {
        approx(bernstein(left, s), bernstein(b, t * s), 1e-13, 'left');
        approx(bernstein(right, s), bernstein(b, t + (1 - t) * s), 1e-13, 'right');
      }
    }
  });
  test('bezierPart(b, t0, t1)(s) = B(t0 + (t1 - t0) s); the whole range is a copy', () => {
    for (let k = 0; k < 20; k++) {
      const b = random(), t0 = rand() * 0.5, t1 = 0.5 + rand() * 0.5;
      const part = bezierPart(b, t0, t1);
      for (const s of [0, 0.3, 0.7, 1]) approx(bernstein(part, s), bernstein(b, t0 + (t1 - t0) * s), 1e-12);
      approx(bernstein(bezierPart(b, 0, t1), 1), bernstein(b, t1), 1e-13);
      approx(bernstein(bezierPart(b, t0, 1), 0), bernstein(b, t0), 1e-13);
    }
    const b = random(), whole = bezierPart(b, 0, 1);
    assert.deepEqual(whole, b);
    assert.notEqual(whole[0], b[0]);
  });
});
