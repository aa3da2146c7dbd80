// Arc length against the parameter (issue 16): s(t) of a segment and s(u) of a curve against an
// independent reference (Simpson's rule on the speed from the Bezier control points, 4,000
// panels), and the equal-length parameters against the lengths they promise.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { toBeziers, segmentLength, length, segmentCount } from '../../../src/splines/index.js';
import { segmentArcLengths, curveArcLengths, equalLengthParameters } from '../../../src/splines/arclength.js';
import { rng, randomCurve, TYPES, approx, sizeOf } from '../helpers.js';

function speed([A, B, C, D], t) {
  const s = 1 - t, d = [0, 1].map((k) => 3 * (s * s * (B[k] - A[k]) + 2 * s * t * (C[k] - B[k]) + t * t * (D[k] - C[k])));
  return Math.hypot(d[0], d[1]);
}
function simpson(bez, t0, t1, n = 4000) {
  const h = (t1 - t0) / n;
  let sum = speed(bez, t0) + speed(bez, t1);
  for (let k = 1; k < n; k++) sum += (k % 2 ? 4 : 2) * speed(bez, t0 + k * h);
  return (sum * h) / 3;
}

test('s(t) of a segment at t = k/n matches Simpson\'s rule on the Bezier speed', () => {
  const rand = rng(2);
  for (const type of TYPES) {
    const curve = randomCurve(rand, type, { n: 5, continuity: 'smooth' });
    toBeziers(curve).forEach((bez, i) => {
      const s = segmentArcLengths(curve, i, 8);
      assert.equal(s[0], 0);
      for (let k = 1; k <= 8; k++) approx(s[k], simpson(bez, 0, k / 8), { abs: 1e-7 * sizeOf(curve) }, `${type} seg ${i} k=${k}`);
      approx(s[8], segmentLength(curve, i), { rel: 1e-12 });
    });
  }
});

test('s(u) of a curve ends at its length and joins its segments\' lengths', () => {
  const rand = rng(3);
  for (const type of TYPES) {
    const curve = randomCurve(rand, type, { n: 6, continuity: 'smooth' });
    const m = segmentCount(curve), s = curveArcLengths(curve, 4 * m);
    approx(s[4 * m], length(curve), { rel: 1e-12 });
    let acc = 0;
    for (let i = 0; i < m; i++) { approx(s[4 * i], acc, { abs: 1e-10 * sizeOf(curve) }); acc += segmentLength(curve, i); }
    for (let k = 1; k < s.length; k++) assert.ok(s[k] >= s[k - 1]);
  }
});

test('equal-length parameters cut the segment into n pieces of one length, to 1e-10', () => {
  const rand = rng(4);
  for (const type of TYPES) {
    const curve = randomCurve(rand, type, { n: 5 });
    for (let i = 0; i < segmentCount(curve); i++) {
      const ts = equalLengthParameters(curve, i, 10), L = segmentLength(curve, i);
      assert.equal(ts[0], 0); assert.equal(ts[10], 1);
      for (let k = 1; k < 10; k++) approx(segmentLength(curve, i, 0, ts[k]), (k / 10) * L, { abs: 1e-10 * Math.max(L, 1) }, `${type} seg ${i} k=${k}`);
    }
  }
});
