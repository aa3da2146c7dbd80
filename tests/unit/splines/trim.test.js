// Trim paths against their definitions: the piece from arc length s0 to s1 is the curve itself
// there (every point at the same distance along both, to 1e-9 of the curve's size, by a dense
// brute-force arc length independent of measure.js), its length is s1 - s0 (also by the core's
// measure); the trim values mean what Lottie's trim modifier computes; "simultaneously" treats
// the curves as one path in order.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { trimIntervals, trimCurve, trimPath, subSegments, curveLength } from '../../../src/splines/trim.js';
import { length, pointAtLength } from '../../../src/splines/measure.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { approx, rng, between, randomCurve, CASES, bernstein, sizeOf } from '../helpers.js';

// ---- an independent arc length: composite Simpson on the speed of each Bezier segment --------
const N = 4000; // intervals per segment (even)
const speedOf = ([A, B, C, D], t) => {
  const u = 1 - t, a = 3 * u * u, b = 6 * u * t, c = 3 * t * t;
  const dx = a * (B[0] - A[0]) + b * (C[0] - B[0]) + c * (D[0] - C[0]);
  const dy = a * (B[1] - A[1]) + b * (C[1] - B[1]) + c * (D[1] - C[1]);
  return Math.hypot(dx, dy);
};
/** Cumulative brute-force length at every grid point of every segment: { segs, cum } (N + 1 per segment). */
function brute(segs) {
  const cum = [0];
  for (const seg of segs) {
    const h = 1 / N;
    for (let k = 0; k < N; k += 2) {
      const s = (h / 3) * (speedOf(seg, k * h) + 4 * speedOf(seg, (k + 1) * h) + speedOf(seg, (k + 2) * h));
      // The midpoint's share by Simpson on the half interval's own rule (good enough to place a point).
      const half = (h / 6) * (speedOf(seg, k * h) + 4 * speedOf(seg, (k + 0.5) * h) + speedOf(seg, (k + 1) * h));
      const last = cum[cum.length - 1];
      cum.push(last + half, last + s);
    }
  }
  return { segs, cum, total: cum[cum.length - 1] };
}
/** The brute-force point at arc length s: the grid cell, then Newton on the speed within it. */
function brutePoint({ segs, cum }, s) {
  let lo = 0, hi = cum.length - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (cum[m] <= s) lo = m; else hi = m; }
  const i = Math.min(segs.length - 1, Math.floor(lo / N)), k = lo - i * N, seg = segs[i];
  // Within one cell of width 1/N the speed is nearly constant: Simpson from the cell's start.
  let t = k / N, rest = s - cum[lo];
  for (let it = 0; it < 8; it++) {
    const a = k / N, m = (a + t) / 2;
    const L = ((t - a) / 6) * (speedOf(seg, a) + 4 * speedOf(seg, m) + speedOf(seg, t));
    t -= (L - rest) / speedOf(seg, t);
  }
  return bernstein(seg, Math.min(1, Math.max(0, t)));
}

describe('trim: the piece from s0 to s1 is the curve there', () => {
  for (const { type, closed, label } of CASES) {
    test(`${label}: same points at the same distance, length s1 - s0 (1e-9)`, () => {
      const rand = rng(17 + label.length);
      for (let r = 0; r < 3; r++) {
        const curve = randomCurve(rand, type, { n: 5, closed });
        const ref = brute(toBeziers(curve)), L = curveLength(curve), size = sizeOf(curve);
        approx(L, ref.total, 1e-9, 'length');
        let s0 = between(rand, 0, L), s1 = between(rand, 0, L);
        if (s0 > s1) [s0, s1] = [s1, s0];
        const segs = subSegments(curve, s0, s1);
        const piece = brute(segs);
        approx(piece.total, s1 - s0, 1e-9 * Math.max(1, L), 'piece length (brute force)');
        for (const f of [0, 0.1, 0.37, 0.5, 0.81, 1]) {
          approx(brutePoint(piece, f * piece.total), brutePoint(ref, s0 + f * (s1 - s0)), 1e-9 * size / Math.max(1, size), `point at ${f}`);
        }
        // Through the core's measure too: the ends are pointAtLength's points.
        approx(segs[0][0], pointAtLength(curve, s0), 1e-9 * size / Math.max(1, size), 'start');
        approx(segs[segs.length - 1][3], pointAtLength(curve, s1), 1e-9 * size / Math.max(1, size), 'end');
        const asCurve = trimCurve(curve, [[s0 / L, s1 / L]]);
        assert.equal(asCurve.length, 1);
        approx(length(asCurve[0]), s1 - s0, 1e-9 * Math.max(1, L), 'length (measure.js)');
      }
    });
  }
});

// Lottie's trim modifier (lottie-web 5.13 TrimModifier.processShapes), written out as a reference.
function lottieTrim(s, e, oDegrees) {
  let o = (oDegrees % 360) / 360;
  if (o < 0) o += 1;
  s = (s > 1 ? 1 : s < 0 ? 0 : s) + o; e = (e > 1 ? 1 : e < 0 ? 0 : e) + o;
  if (s > e) [s, e] = [e, s];
  return [s, e];
}
const covered = (intervals, x) => intervals.some(([a, b]) => x > a && x < b);

test('trimIntervals: what Lottie draws (start, end clamped; offset wraps; swapped when start > end)', () => {
  const values = [-0.2, 0, 0.1, 0.25, 0.5, 0.75, 0.9, 1, 1.3];
  for (const s of values) for (const e of values) for (const o of [-1.25, -0.3, 0, 0.2, 0.5, 0.95, 2.4]) {
    const [a, b] = lottieTrim(s, e, o * 360), got = trimIntervals(s, e, o);
    for (let x = 0.0005; x < 1; x += 0.01) {
      // Lottie's [a, b] taken around the path (b may pass 1).
      const want = b - a >= 1 || (x > a && x < b) || (x + 1 > a && x + 1 < b);
      if (Math.abs(x - a) < 1e-9 || Math.abs(x - b) < 1e-9 || Math.abs(x + 1 - b) < 1e-9) continue;
      assert.equal(covered(got, x), want, `start ${s}, end ${e}, offset ${o}: at ${x}`);
    }
  }
  assert.deepEqual(trimIntervals(0, 1, 0.3), [[0, 1]]);
  assert.deepEqual(trimIntervals(0.4, 0.4, 0), []);
  assert.deepEqual(trimIntervals(0.5, 0.9, 0.25), [[0.75, 1], [0, 0.9 + 0.25 - 1]]);
  assert.deepEqual(trimIntervals(NaN, Infinity, NaN), [[0, 1]]);
});

test('a wrapping trim: one piece through the start of a closed curve, two pieces of an open one', () => {
  const rand = rng(5);
  for (const closed of [true, false]) {
    const curve = randomCurve(rand, 'bezier', { n: 6, closed }), L = curveLength(curve);
    const pieces = trimCurve(curve, trimIntervals(0.6, 0.9, 0.3));
    assert.equal(pieces.length, closed ? 1 : 2);
    approx(pieces.reduce((x, p) => x + length(p), 0), 0.3 * L, 1e-9 * L, 'total length');
    approx(pieces[0].keys[0].p, pointAtLength(curve, 0.9 * L), 1e-9, 'starts at 0.9');
    const last = pieces[pieces.length - 1];
    approx(last.keys[last.keys.length - 1].p, pointAtLength(curve, 0.2 * L), 1e-9, 'ends at 0.2');
    assert.ok(pieces.every((p) => p.type === 'bezier' && !p.closed && p.id === curve.id && p.style === curve.style));
  }
});

test('whole and empty trims: the curve itself, and no piece', () => {
  const curve = randomCurve(rng(2), 'catmull-rom', { n: 5, closed: true });
  assert.equal(trimCurve(curve, trimIntervals(0, 1, 0.4))[0], curve);
  assert.deepEqual(trimCurve(curve, trimIntervals(0.3, 0.3, 0)), []);
  assert.deepEqual(trimPath([curve, curve], { start: 0.7, end: 0.7 }), [[], []]);
});

test('simultaneously: the curves in order as one path; individually: each on its own', () => {
  const rand = rng(9);
  const curves = [0, 1, 2].map((i) => randomCurve(rand, ['bezier', 'hermite', 'bspline'][i], { n: 4, closed: i === 1, id: `c${i}` }));
  const lengths = curves.map(curveLength), total = lengths[0] + lengths[1] + lengths[2];
  for (const [start, end, offset] of [[0, 0.5, 0], [0.2, 0.9, 0], [0.1, 0.4, 0.8], [0, 1, 0.5]]) {
    const per = trimPath(curves, { start, end, offset }, 'simultaneously');
    const got = per.map((ps) => ps.reduce((x, p) => x + length(p), 0));
    // The expected length of each curve: its share of the visible intervals of the whole path.
    const within = trimIntervals(start, end, offset);
    let before = 0;
    curves.forEach((c, k) => {
      const lo = before, hi = before + lengths[k];
      before = hi;
      const want = within.reduce((x, [a, b]) => x + Math.max(0, Math.min(b * total, hi) - Math.max(a * total, lo)), 0);
      approx(got[k], want, 1e-9 * total, `curve ${k} at ${start}, ${end}, ${offset}`);
    });
    const each = trimPath(curves, { start, end, offset }, 'individually');
    each.forEach((ps, k) => approx(ps.reduce((x, p) => x + length(p), 0), within.reduce((x, [a, b]) => x + (b - a), 0) * lengths[k], 1e-9 * total, `individually ${k}`));
  }
  // Half of the whole path ends inside the curve that holds its middle.
  const half = trimPath(curves, { start: 0, end: 0.5 }, 'simultaneously');
  const mid = pointAtLength(curves[lengths[0] > total / 2 ? 0 : lengths[0] + lengths[1] > total / 2 ? 1 : 2], total / 2 - (lengths[0] > total / 2 ? 0 : lengths[0] + lengths[1] > total / 2 ? lengths[0] : lengths[0] + lengths[1]));
  const lastPieces = half.filter((ps) => ps.length).pop(), lastPiece = lastPieces[lastPieces.length - 1];
  approx(lastPiece.keys[lastPiece.keys.length - 1].p, mid, 1e-9, 'the middle of the path');
});
