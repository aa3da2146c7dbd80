// pointAt and tangentAt share one segment lookup (seek) and the record of the last curve asked
// about: interleaved questions about different curves, joints, the ends, u outside [0, 1] and NaN
// must each find the same segment and local t as locate(), and evaluate it by the Bernstein form.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pointAt, tangentAt } from '../../../src/splines/evaluate.js';
import { segmentCount, locate } from '../../../src/splines/segments.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { rng, randomCurve, CASES, bernstein, sizeOf } from '../helpers.js';

// dB/dt of a cubic Bezier by its Bernstein form.
const dBernstein = ([A, B, C, D], t) => {
  const s = 1 - t;
  return [0, 1].map((d) => 3 * (s * s * (B[d] - A[d]) + 2 * s * t * (C[d] - B[d]) + t * t * (D[d] - C[d])));
};

test('interleaved pointAt/tangentAt on several curves: the segment of locate(), the Bernstein point and d/du', () => {
  const rand = rng(811);
  const curves = CASES.map(({ type, closed }, k) => randomCurve(rand, type, { n: 3 + (k % 4), closed, id: `c${k}` }));
  const parts = curves.map((c) => toBeziers(c)), counts = curves.map((c) => segmentCount(c));
  const us = [-0.5, 0, 1e-17, 0.25, 0.5, 1 - 1e-16, 1, 1.5, NaN];
  for (let j = 0; j < 20; j++) us.push(rand());
  for (const c of curves) for (let i = 0; i <= segmentCount(c); i++) us.push(i / segmentCount(c));
  const out = [0, 0];
  for (let round = 0; round < 3; round++) for (const u of us) for (let k = 0; k < curves.length; k++) {
    // a different curve every call: the record of the last curve changes every time
    const c = curves[(k * 5 + round) % curves.length], idx = curves.indexOf(c), m = counts[idx];
    const [i, t] = locate(m, Number.isNaN(u) ? 0 : u), tol = 1e-12 * sizeOf(c);
    const p = bernstein(parts[idx][i], t), d = dBernstein(parts[idx][i], t);
    const a = pointAt(c, u), b = tangentAt(c, u, out);
    assert.ok(b === out, 'written into out');
    for (let e = 0; e < 2; e++) {
      assert.ok(Math.abs(a[e] - p[e]) <= tol, `point ${c.type} ${c.closed} u=${u}: ${a} vs ${p}`);
      assert.ok(Math.abs(b[e] - m * d[e]) <= 1e-11 * m * sizeOf(c), `tangent ${c.type} ${c.closed} u=${u}: ${b} vs ${d.map((x) => m * x)}`);
    }
  }
});
