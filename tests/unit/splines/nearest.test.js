// Nearest point on a curve, against a dense brute-force search.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { nearest } from '../../../src/splines/nearest.js';
import { pointAt } from '../../../src/splines/evaluate.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, bernstein, dist, CASES, between } from '../helpers.js';

/**
 * Brute force: `per` samples on every segment's Bezier form, then golden-section refinement of the
 * squared distance around the best sample of each segment. Returns { u, distance }.
 */
function bruteNearest(curve, q, per = 20000) {
  const bez = toBeziers(curve), m = bez.length;
  let best = { u: 0, distance: Infinity };
  bez.forEach((b, i) => {
    const d2 = (t) => { const p = bernstein(b, t); return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2; };
    let bk = 0, bv = Infinity;
    for (let k = 0; k <= per; k++) { const v = d2(k / per); if (v < bv) { bv = v; bk = k; } }
    let lo = Math.max(0, (bk - 1) / per), hi = Math.min(1, (bk + 1) / per);
    for (let it = 0; it < 80; it++) {
      const a = lo + (hi - lo) * 0.381966, c = lo + (hi - lo) * 0.618034;
      if (d2(a) < d2(c)) hi = c; else lo = a;
    }
    const t = (lo + hi) / 2, v = Math.min(d2(t), bv);
    if (Math.sqrt(v) < best.distance) best = { u: (i + t) / m, distance: Math.sqrt(v) };
  });
  return best;
}

function check(curve, q, label, per) {
  const size = sizeOf(curve), r = nearest(curve, q), b = bruteNearest(curve, q, per);
  approx(r.distance, b.distance, { abs: 1e-9 * size }, `${label}: distance to ${q}`);
  approx(r.point, pointAt(curve, r.u), { abs: 1e-12 * size }, `${label}: point is pointAt(u)`);
  approx(r.distance, dist(r.point, q), { abs: 1e-12 * size }, `${label}: distance is |point - q|`);
  assert.ok(r.u >= 0 && r.u <= 1, `${label}: u in [0, 1]`);
}

describe('nearest: against a dense brute-force search', () => {
  test('seeded random curves and query points, every type, open and closed, to 1e-9 of the size', () => {
    const rand = rng(51);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, type, { n: 5, closed });
      for (let k = 0; k < 12; k++) {
        // Queries near the curve (where local minima crowd together) and far from it.
        const near = pointAt(c, rand()), spread = k < 8 ? 10 : 200;
        const q = [near[0] + between(rand, -spread, spread), near[1] + between(rand, -spread, spread)];
        check(c, q, `${label} #${trial}`);
      }
    }
  });
  test('queries at the centres of curvature of tight turns, where the squared distance has close minima', () => {
    const rand = rng(52);
    // A narrow hairpin and a small loop: many close stationary points of the distance.
    const hairpin = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [100, 1], continuity: 'C0' }, { p: [0, 2], in: [100, 1], out: [0, 2], continuity: 'C0' }]);
    const loop = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [60, 40], continuity: 'C0' }, { p: [10, 0], in: [-50, 40], out: [10, 0], continuity: 'C0' }]);
    for (const [c, name] of [[hairpin, 'hairpin'], [loop, 'loop']]) for (let k = 0; k < 60; k++) {
      const p = pointAt(c, rand());
      check(c, [p[0] + between(rand, -3, 3), p[1] + between(rand, -3, 3)], name);
    }
  });
  test('a 2,000-segment curve', () => {
    const rand = rng(53);
    const c = randomCurve(rand, 'catmull-rom', { n: 2001, size: 1000 });
    for (let k = 0; k < 8; k++) check(c, [between(rand, -1000, 1000), between(rand, -1000, 1000)], `query ${k}`, 1000);
  });
});

describe('nearest: exact cases', () => {
  test('a point on the curve is at distance 0 (regression: a fixed grid of f missed minima near stalls and tight turns)', () => {
    const rand = rng(54);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, type, { n: 4, closed });
      for (let k = 0; k < 50; k++) {
        const u = rand(), r = nearest(c, pointAt(c, u));
        approx(r.distance, 0, { abs: 1e-9 * sizeOf(c) }, `${label} #${trial} u=${u}`);
      }
    }
  });
  test('queries around the stalled corners of B-splines (C0 keys, where P\' vanishes)', () => {
    const rand = rng(57);
    for (const closed of [false, true]) for (let trial = 0; trial < 4; trial++) {
      const c = randomCurve(rand, 'bspline', { n: 5, closed, continuity: 'C0' });
      for (const k of c.keys) for (let j = 0; j < 5; j++) check(c, [k.p[0] + between(rand, -5, 5), k.p[1] + between(rand, -5, 5)], `bspline ${closed} #${trial}`, 5000);
    }
  });
  test('the keys of an interpolating curve are on it', () => {
    const c = randomCurve(rng(55), 'catmull-rom', { n: 6 });
    c.keys.forEach((k, j) => { const r = nearest(c, k.p); approx(r.distance, 0, 1e-9, `key ${j}`); approx(r.u, j / 5, 1e-9); });
  });
  test('the foot of a perpendicular to a straight segment', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [1, 0], continuity: 'C0' }, { p: [10, 0], in: [9, 0], out: [10, 0], continuity: 'C0' }]);
    const r = nearest(c, [4, 3]);
    approx(r.point, [4, 0], 1e-12);
    approx(r.distance, 3, 1e-12);
    approx(nearest(c, [-5, 0]).point, [0, 0], 0, 'beyond the start: the start');
    approx(nearest(c, [15, 1]).u, 1, 0, 'beyond the end: u = 1');
  });
  test('a one-key curve: the key', () => {
    const c = randomCurve(rng(56), 'bspline', { n: 1 });
    const r = nearest(c, [c.keys[0].p[0] + 3, c.keys[0].p[1] + 4]);
    assert.deepEqual(r, { u: 0, point: c.keys[0].p, distance: 5 });
  });
});
