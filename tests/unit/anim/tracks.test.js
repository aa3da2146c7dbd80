// Track values: every type against values worked by hand, the notes' catmullRom, Bezier tracks
// solved for time, Hermite slopes, extrapolation.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { valueAt, bezierParameter, extrapolateTime } from '../../../src/anim/tracks.js';
import { approx, rng, between, deepFreeze, bernstein } from '../helpers.js';

const track = (type, keys, extrapolate = 'hold') => ({ id: 't1', node: 'n1', channel: 'rotate', type, keys, extrapolate });
const key = (time, value, more = {}) => ({ time, value, continuity: 'C1', ...more });

// Exact derivatives of a cubic from four samples in one segment: Newton's forward (backward)
// differences with step h, which are exact for polynomials of degree 3.
function rightDerivatives(f, x, h) {
  const y = [0, 1, 2, 3].map((k) => f(x + k * h));
  const d1 = y[1] - y[0], d2 = y[2] - 2 * y[1] + y[0], d3 = y[3] - 3 * y[2] + 3 * y[1] - y[0];
  return [(d1 - d2 / 2 + d3 / 3) / h, (d2 - d3) / (h * h)];
}
function leftDerivatives(f, x, h) {
  const y = [0, 1, 2, 3].map((k) => f(x - k * h));
  const d1 = y[0] - y[1], d2 = y[0] - 2 * y[1] + y[2], d3 = y[0] - 3 * y[1] + 3 * y[2] - y[3];
  return [(d1 + d2 / 2 + d3 / 3) / h, (d2 + d3) / (h * h)];
}

describe('tracks: hermite', () => {
  // Keys (0, 0) out 0; (1, 10) in 20 out 20; (3, 4) in 0.
  const tr = track('hermite', [key(0, 0, { in: 0, out: 0 }), key(1, 10, { in: 20, out: 20 }), key(3, 4, { in: 0, out: 0 })]);
  test('values worked by hand', () => {
    // Segment 0, dt = 1: G = (0, 10, 0, 20). At t = 1/2 the basis weights are (1/2, 1/2, 1/8, -1/8):
    // 5 - 20/8 = 2.5.
    approx(valueAt(tr, 0.5), 2.5);
    // Segment 1, dt = 2: G = (10, 4, 40, 0). At t = 1/2: 5 + 2 + 40/8 = 12.
    approx(valueAt(tr, 2), 12);
    // t = 1/4 on segment 0: weights h00 = 27/32, h01 = 5/32, h10 = 9/64, h11 = -3/64: 50/32 - 60/64 = 0.625.
    approx(valueAt(tr, 0.25), 0.625);
    assert.equal(valueAt(tr, 0), 0);
    assert.equal(valueAt(tr, 1), 10);
    assert.equal(valueAt(tr, 3), 4);
  });
  test('in and out are slopes in value per second: the derivative at a key equals them on each side', () => {
    const rand = rng(11);
    for (let trial = 0; trial < 20; trial++) {
      const keys = [];
      let time = between(rand, -2, 2);
      for (let j = 0; j < 5; j++) {
        keys.push(key(time, between(rand, -50, 50), { in: between(rand, -30, 30), out: between(rand, -30, 30), continuity: 'C0' }));
        time += between(rand, 0.1, 3);
      }
      const t = track('hermite', keys), f = (x) => valueAt(t, x);
      for (let j = 0; j < keys.length; j++) {
        const k = keys[j];
        if (j > 0) approx(leftDerivatives(f, k.time, (k.time - keys[j - 1].time) / 4)[0], k.in, 1e-8, `in of key ${j}`);
        if (j < keys.length - 1) approx(rightDerivatives(f, k.time, (keys[j + 1].time - k.time) / 4)[0], k.out, 1e-8, `out of key ${j}`);
      }
    }
  });
});

describe('tracks: bezier', () => {
  test('handles one third along make time linear in t: the value is the Bezier\'s y by hand', () => {
    // Keys (0, 0) out [1, 3], (3, 6) in [2, 6]: x(t) = 3t, y control values (0, 3, 6, 6).
    // At time 1.5, t = 1/2, Bernstein weights (1, 3, 3, 1) / 8: (0 + 9 + 18 + 6) / 8 = 4.125.
    const tr = track('bezier', [key(0, 0, { in: [0, 0], out: [1, 3] }), key(3, 6, { in: [2, 6], out: [3, 6] })]);
    approx(valueAt(tr, 1.5), 4.125);
    // At time 1, t = 1/3: weights (8, 12, 6, 1) / 27: (36 + 36 + 6) / 27 = 78 / 27.
    approx(valueAt(tr, 1), 78 / 27);
  });
  test('an ease in and out symmetric about its middle is 1/2 there, and slow at the ends', () => {
    const tr = track('bezier', [key(0, 0, { in: [0, 0], out: [0.9, 0] }), key(1, 1, { in: [0.1, 1], out: [1, 1] })]);
    approx(valueAt(tr, 0.5), 0.5, 1e-14);
    approx(valueAt(tr, 0.25) + valueAt(tr, 0.75), 1, 1e-14);
    assert.ok(valueAt(tr, 0.1) < 0.01 && valueAt(tr, 0.1) > 0);
  });
  test('x(t) = time to 1e-12 and the value is y(t), for random handles within their spans', () => {
    const rand = rng(5);
    for (let trial = 0; trial < 200; trial++) {
      const t0 = between(rand, -10, 10), t3 = t0 + between(rand, 0.01, 20);
      const x1 = between(rand, t0, t3), x2 = between(rand, t0, t3);
      const A = [t0, between(rand, -9, 9)], B = [x1, between(rand, -9, 9)], C = [x2, between(rand, -9, 9)], D = [t3, between(rand, -9, 9)];
      const tr = track('bezier', [key(A[0], A[1], { in: A, out: B }), key(D[0], D[1], { in: C, out: D })]);
      for (let q = 0; q < 10; q++) {
        const time = between(rand, t0, t3), t = bezierParameter(t0, x1, x2, t3, time);
        assert.ok(t >= 0 && t <= 1, `t = ${t}`);
        approx(bernstein([A, B, C, D], t)[0], time, 1e-12, 'x(t)');
        approx(valueAt(tr, time), bernstein([A, B, C, D], t)[1], 1e-12, 'y(t)');
      }
    }
  });
  test('the value lies between the values of the dense samples around its time (brute force)', () => {
    const rand = rng(6);
    const N = 20000;
    for (let trial = 0; trial < 20; trial++) {
      const A = [0, between(rand, -5, 5)], D = [2, between(rand, -5, 5)];
      const B = [between(rand, 0, 2), between(rand, -5, 5)], C = [between(rand, 0, 2), between(rand, -5, 5)];
      const tr = track('bezier', [key(0, A[1], { in: A, out: B }), key(2, D[1], { in: C, out: D })]);
      const xs = new Float64Array(N + 1), ys = new Float64Array(N + 1);
      for (let k = 0; k <= N; k++) [xs[k], ys[k]] = bernstein([A, B, C, D], k / N);
      for (let q = 0; q < 50; q++) {
        const time = between(rand, 0, 2);
        let k = 0;
        while (k < N - 1 && xs[k + 1] <= time) k++;
        // x is monotone, so the solution's t lies in [k / N, (k + 1) / N].
        const lo = Math.min(ys[k], ys[k + 1]), hi = Math.max(ys[k], ys[k + 1]), v = valueAt(tr, time);
        assert.ok(v >= lo - 1e-9 && v <= hi + 1e-9, `time ${time}: ${v} not in [${lo}, ${hi}]`);
      }
    }
  });
  test('a flat spot of x(t) (x\'(1/2) = 0) is still solved to 1e-12', () => {
    // x control times (0, 1, 0, 1): x(t) = 3t - 6t^2 + 4t^3, x'(t) = 3 (1 - 2t)^2.
    for (const time of [0.49, 0.4999, 0.5, 0.5000001, 0.51, 1e-9, 1 - 1e-9]) {
      const t = bezierParameter(0, 1, 0, 1, time);
      approx(3 * t - 6 * t * t + 4 * t * t * t, time, 1e-12, `x(t) at ${time}`);
    }
  });
  test('a handle past the segment\'s span is shortened along itself to the span', () => {
    // Out handle [2, 2] on the span [0, 1] from (0, 0): the same direction, ending at time 1: [1, 1].
    const long = track('bezier', [key(0, 0, { in: [0, 0], out: [2, 2] }), key(1, 5, { in: [0.5, 5], out: [1, 5] })]);
    const fit = track('bezier', [key(0, 0, { in: [0, 0], out: [1, 1] }), key(1, 5, { in: [0.5, 5], out: [1, 5] })]);
    for (const time of [0.1, 0.3, 0.7, 0.95]) approx(valueAt(long, time), valueAt(fit, time), 1e-13);
  });
  test('handles on their keys make a straight segment in time', () => {
    const tr = track('bezier', [key(1, 2, { in: [1, 2], out: [1, 2] }), key(3, 6, { in: [3, 6], out: [3, 6] })]);
    approx(valueAt(tr, 2), 4);
    approx(valueAt(tr, 1.5), 3, 1e-9); // both handles on keys: x(t) = 3t^2 - 2t^3 (scaled), y the same shape
  });
});

// The notes' code, with t = 1 fixed (it reads K[n + 1] there): the last key.
function notesCatmullRom(K, t) {
  const n = K.length - 1;
  if (t >= 1) return K[n];
  const i = Math.floor(n * t), f = (n * t) % 1;
  const A = K[Math.max(0, i - 1)], B = K[i], C = K[i + 1], D = K[Math.min(n, i + 2)];
  return ((((-A + 3 * B - 3 * C + D) * f + (2 * A - 5 * B + 4 * C - D)) * f + (-A + C)) * f + 2 * B) / 2;
}

describe('tracks: catmull-rom', () => {
  test('values worked by hand: smooth in time, the end key standing in for its missing neighbour', () => {
    const tr = track('catmull-rom', [key(0, 0), key(1, 10), key(3, 4)]);
    // Key 1's slope is the chord of its neighbours, (4 - 0) / (3 - 0) = 4/3 per second, on both
    // sides. Segment 0 (dt 1) is the Hermite segment (0, 10, 5, 4/3): the end's rate (10 - 0)/2 in
    // t. At t = 1/2 the weights are (1/2, 1/2, 1/8, -1/8): 5 + 5/8 - 1/6 = 5 + 11/24.
    approx(valueAt(tr, 0.5), 5 + 11 / 24);
    // Segment 1 (dt 2): (10, 4, 2 · 4/3, (4 - 10)/2) at t = 1/2: 7 + 1/3 + 3/8 = 7 + 17/24.
    approx(valueAt(tr, 2), 7 + 17 / 24);
    assert.equal(valueAt(tr, 1), 10);
  });
  test('timing "uniform" is version 2\'s: each segment the notes\' basis in its own t', () => {
    const tr = { ...track('catmull-rom', [key(0, 0), key(1, 10), key(3, 4)]), timing: 'uniform' };
    // Segment 0: (A, B, C, D) = (0, 0, 10, 4), f = 1/2:
    // (2B + (C - A) f + (2A - 5B + 4C - D) f^2 + (-A + 3B - 3C + D) f^3) / 2 = (5 + 9 - 3.25) / 2 = 5.375.
    approx(valueAt(tr, 0.5), 5.375);
    // Segment 1: (0, 10, 4, 4), f = 1/2: (20 + 2 - 9.5 + 2.75) / 2 = 7.625.
    approx(valueAt(tr, 2), 7.625);
  });
  test('reproduces the notes\' catmullRom(K, t) to 1e-12 for evenly spaced keys, t = 1 included', () => {
    const rand = rng(9);
    for (let trial = 0; trial < 20; trial++) {
      const n = 2 + Math.floor(rand() * 8), start = between(rand, -5, 5), step = between(rand, 0.05, 3);
      const K = Array.from({ length: n }, () => between(rand, -100, 100));
      const tr = track('catmull-rom', K.map((v, j) => key(start + j * step, v)));
      const span = (n - 1) * step;
      for (let q = 0; q <= 200; q++) {
        const t = q === 200 ? 1 : rand();
        approx(valueAt(tr, start + t * span), notesCatmullRom(K, t), 1e-12, `n ${n}, t ${t}`);
      }
    }
  });
  test('a C0 key is a corner: each side uses the key itself as the missing neighbour', () => {
    const corner = track('catmull-rom', [key(0, 0), key(1, 10, { continuity: 'C0' }), key(2, 0)]);
    const smooth = track('catmull-rom', [key(0, 0), key(1, 10), key(2, 0)]);
    // Segment 0, f = 1/4. Corner: (0, 0, 10, 10): (10f + 30f^2 - 20f^3) / 2 = 2.03125.
    // Smooth: (0, 0, 10, 0): (10f + 40f^2 - 30f^3) / 2 = 2.265625.
    approx(valueAt(corner, 0.25), 2.03125);
    approx(valueAt(smooth, 0.25), 2.265625);
  });
  test('evenly spaced keys are C1 in time at smooth keys', () => {
    const tr = track('catmull-rom', [key(0, 1), key(0.5, 7), key(1, -3), key(1.5, 2)]), f = (x) => valueAt(tr, x);
    for (const x of [0.5, 1]) approx(leftDerivatives(f, x, 0.1)[0], rightDerivatives(f, x, 0.1)[0], 1e-9, `at ${x}`);
  });
});

describe('tracks: bspline', () => {
  const tr = track('bspline', [key(0, 0, { continuity: 'C2' }), key(1, 10, { continuity: 'C2' }), key(3, 4, { continuity: 'C2' })]);
  test('values worked by hand: knots at the key times, reflected beyond the ends', () => {
    // Knots 0, 1, 3 (intervals 1, 2), mirrored past the ends: 1, 1, 2 | 2, 1; control values
    // -10 (= 2·0 - 10), 0, 10, 4, -2 (= 2·4 - 10). Segment 0's Bezier values (Farin):
    // b1 = ((1 + 2)·0 + 1·10) / 4 = 5/2, b2 = (2·0 + 2·10) / 4 = 5, b0 = 0; segment 1's
    // b1 = ((2 + 2)·10 + 1·4) / 5 = 44/5, b2 = (2·10 + 3·4) / 5 = 32/5, b3 = 4; the joint
    // b3 = b0' = (2·5 + 1·44/5) / 3 = 94/15.
    approx(valueAt(tr, 1), 94 / 15);
    // At t = 1/2: (b0 + 3 b1 + 3 b2 + b3) / 8.
    approx(valueAt(tr, 0.5), (0 + 7.5 + 15 + 94 / 15) / 8);
    approx(valueAt(tr, 2), (94 / 15 + 3 * 44 / 5 + 3 * 32 / 5 + 4) / 8);
  });
  test('timing "uniform" is version 2\'s uniform windows', () => {
    const u = { ...tr, timing: 'uniform' };
    // Segment 0: window (2*0 - 10, 0, 10, 4) = (-10, 0, 10, 4). At t = 1/2 the weights are
    // (1, 23, 23, 1) / 48: (-10 + 230 + 4) / 48 = 14/3. At t = 1: (0 + 40 + 4) / 6 = 22/3.
    approx(valueAt(u, 0.5), 14 / 3);
    approx(valueAt(u, 1), 22 / 3);
    // Segment 1: window (0, 10, 4, 2*4 - 10) = (0, 10, 4, -2), t = 1/2: (230 + 92 - 2) / 48 = 20/3.
    approx(valueAt(u, 2), 20 / 3);
  });
  test('starts at the first key\'s value and ends at the last\'s, exactly', () => {
    assert.equal(valueAt(tr, 0), 0);
    assert.equal(valueAt(tr, 3), 4);
    const rand = rng(4);
    for (let trial = 0; trial < 20; trial++) {
      const keys = Array.from({ length: 2 + Math.floor(rand() * 6) }, (_, j) => key(j + rand() * 0.5, between(rand, -10, 10), { continuity: 'C2' }));
      const t = track('bspline', keys);
      assert.equal(valueAt(t, keys[0].time), keys[0].value);
      assert.equal(valueAt(t, keys.at(-1).time), keys.at(-1).value);
    }
  });
  test('passes through a C0 key, with a corner there', () => {
    const c = track('bspline', [key(0, 0, { continuity: 'C2' }), key(1, 6, { continuity: 'C0' }), key(2, 0, { continuity: 'C2' }), key(3, 6, { continuity: 'C2' })]);
    approx(valueAt(c, 1), 6, 1e-15);
    const f = (x) => valueAt(c, x);
    // Segment 0 is the window (-6, 0, 6, 12): a straight line, slope 6. Segment 1 is (12, 6, 0, 2):
    // slope at t = 0 is (B2 - B0) / 2 = -6.
    approx(leftDerivatives(f, 1, 0.1)[0], 6, 1e-9);
    approx(rightDerivatives(f, 1, 0.1)[0], -6, 1e-9);
  });
  test('two keys make a straight line', () => {
    const line = track('bspline', [key(1, 2, { continuity: 'C2' }), key(3, 8, { continuity: 'C2' })]);
    for (const x of [1, 1.3, 2, 2.9, 3]) approx(valueAt(line, x), 2 + 3 * (x - 1), 1e-14);
  });
  test('C2 across smooth keys (evenly spaced): first and second derivatives agree on both sides', () => {
    const rand = rng(8);
    const keys = Array.from({ length: 7 }, (_, j) => key(0.5 * j, between(rand, -10, 10), { continuity: 'C2' }));
    const t = track('bspline', keys), f = (x) => valueAt(t, x);
    for (let j = 1; j < 6; j++) {
      const [l1, l2] = leftDerivatives(f, keys[j].time, 0.1), [r1, r2] = rightDerivatives(f, keys[j].time, 0.1);
      approx(l1, r1, 1e-8, `first derivative at key ${j}`);
      approx(l2, r2, 1e-7, `second derivative at key ${j}`);
    }
    // And not merely continuous: the value at a smooth key is (v_j-1 + 4 v_j + v_j+1) / 6.
    approx(valueAt(t, 1), (keys[1].value + 4 * keys[2].value + keys[3].value) / 6, 1e-13);
  });
});

describe('tracks: linear and step', () => {
  const keys = [key(0, 0, { continuity: 'C0' }), key(2, 10, { continuity: 'C0' }), key(3, 4, { continuity: 'C0' })];
  test('linear interpolates between keys', () => {
    const tr = track('linear', keys);
    approx(valueAt(tr, 1), 5);
    approx(valueAt(tr, 2.5), 7);
    assert.equal(valueAt(tr, 2), 10);
    assert.equal(valueAt(tr, 3), 4);
  });
  test('step holds the previous key\'s value; at a key time, that key\'s', () => {
    const tr = track('step', keys);
    assert.equal(valueAt(tr, 1.999), 0);
    assert.equal(valueAt(tr, 2), 10);
    assert.equal(valueAt(tr, 2.5), 10);
    assert.equal(valueAt(tr, 3), 4);
    assert.equal(valueAt(tr, 9), 4);
    assert.equal(valueAt(tr, -1), 0);
  });
});

describe('tracks: extrapolation', () => {
  // Linear keys (1, 0), (3, 10): period 2; value at time x within is 5 (x - 1).
  const keys = [key(1, 0), key(3, 10)];
  test('hold: the end values', () => {
    const tr = track('linear', keys, 'hold');
    assert.equal(valueAt(tr, 0), 0);
    assert.equal(valueAt(tr, 5), 10);
  });
  test('loop: time wrapped periodically', () => {
    const tr = track('linear', keys, 'loop');
    approx(valueAt(tr, 3.5), 2.5); // 3.5 -> 1.5
    approx(valueAt(tr, 0.5), 7.5); // 0.5 -> 2.5
    approx(valueAt(tr, 5), 0); // 5 -> 1: the loop restarts
    approx(valueAt(tr, -8.25), 3.75); // -8.25 + 10 = 1.75
    const h = track('hermite', [key(0, 1, { in: 2, out: 2 }), key(1, 4, { in: -1, out: -1 }), key(2.5, 0, { in: 3, out: 3 })], 'loop');
    for (const x of [0.1, 0.7, 1.9, 2.4]) for (const k of [-3, -1, 1, 4]) approx(valueAt(h, x + 2.5 * k), valueAt(h, x), 1e-12);
  });
  test('pingpong: reflected back and forth', () => {
    const tr = track('linear', keys, 'pingpong');
    approx(valueAt(tr, 3.5), 7.5); // 3.5 -> 2.5 on the way back
    approx(valueAt(tr, 0.5), 2.5); // 0.5 -> 1.5
    approx(valueAt(tr, 5), 0); // back at the start
    approx(valueAt(tr, 7), 10); // at the end again
    const c = track('catmull-rom', [key(0, 1), key(1, 4), key(2.5, 0)], 'pingpong');
    for (const d of [0.1, 0.9, 2]) {
      approx(valueAt(c, 2.5 + d), valueAt(c, 2.5 - d), 1e-12, 'mirror at the end');
      approx(valueAt(c, -d), valueAt(c, d), 1e-12, 'mirror at the start');
    }
  });
  test('extrapolateTime maps into [first, last]', () => {
    assert.equal(extrapolateTime(4, 1, 3, 'loop'), 2);
    assert.equal(extrapolateTime(4, 1, 3, 'pingpong'), 2);
    assert.equal(extrapolateTime(4.5, 1, 3, 'pingpong'), 1.5);
    assert.equal(extrapolateTime(-4, 1, 3, 'hold'), 1);
    assert.equal(extrapolateTime(2.2, 1, 3, 'loop'), 2.2);
  });
  test('one key is a constant in every mode', () => {
    for (const mode of ['hold', 'loop', 'pingpong']) for (const type of ['hermite', 'bezier', 'bspline', 'catmull-rom', 'linear', 'step']) {
      const tr = track(type, [key(2, 7, { in: type === 'bezier' ? [2, 7] : 1, out: type === 'bezier' ? [2, 7] : 1 })], mode);
      for (const x of [-5, 2, 3, 100]) assert.equal(valueAt(tr, x), 7, `${type} ${mode} at ${x}`);
    }
  });
});

describe('tracks: purity', () => {
  test('valueAt reads a frozen track without changing it, and repeats itself', () => {
    for (const type of ['hermite', 'bezier', 'bspline', 'catmull-rom', 'linear', 'step']) {
      const keys = [0, 1, 2.5, 4].map((t, j) => key(t, j * j - 2 * j, type === 'bezier'
        ? { in: [t - 0.2, j], out: [t + 0.3, j] } : { in: 1.5, out: -0.5 }));
      const tr = deepFreeze(track(type, keys, 'pingpong'));
      const before = JSON.stringify(tr);
      const a = [-1, 0.3, 1.7, 3.2, 6].map((x) => valueAt(tr, x)), b = [-1, 0.3, 1.7, 3.2, 6].map((x) => valueAt(tr, x));
      assert.deepEqual(a, b, type);
      assert.equal(JSON.stringify(tr), before, type);
      assert.ok(a.every(Number.isFinite), type);
    }
  });
  test('a change of type with the same keys is not served from the cache', () => {
    const keys = [key(0, 0), key(1, 10), key(2, 0)];
    approx(valueAt(track('linear', keys), 0.5), 5);
    assert.equal(valueAt(track('step', keys), 0.5), 0);
  });
  test('an unknown type is an error that names it', () => {
    assert.throws(() => valueAt(track('smooth', [key(0, 0), key(1, 1)]), 0.5), /unknown track type "smooth"/);
  });
});
