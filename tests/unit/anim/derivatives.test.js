// Velocity and acceleration in time (issue 16, section 3): derivativesAt / velocityAt /
// accelerationAt against their definitions. Exact polynomials written down by hand (1e-12); dense
// central differences of valueAt away from keys and one-sided differences at keys, for every track
// type on unevenly spaced keys (1e-9 relative to the track's scale); extrapolation; the measured
// class of a key (keyContinuity) and the plot's samples (sampleDerivatives).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { valueAt } from '../../../src/anim/tracks.js';
import { velocityAt, accelerationAt, derivativesAt, keyContinuity, sampleDerivatives } from '../../../src/anim/derivatives.js';
import { approx, rng, between } from '../helpers.js';

const track = (type, keys, more = {}) => ({ id: 't', node: 'n', channel: 'rotate', type, keys, extrapolate: 'hold', ...more });
const key = (time, value, more = {}) => ({ time, value, ...more });

describe('derivatives: exact polynomials', () => {
  test('hermite: value -τ³/2 + τ²/2 + 3τ + 1 over [0, 2] has v = -3τ²/2 + τ + 3 and a = -3τ + 1', () => {
    const tr = track('hermite', [key(0, 1, { in: 0, out: 3 }), key(2, 5, { in: -1, out: 0 })]);
    for (const tau of [0, 0.1, 0.5, 1, 1.7, 2]) {
      approx(valueAt(tr, tau), -(tau ** 3) / 2 + tau ** 2 / 2 + 3 * tau + 1, 1e-12, `value at ${tau}`);
      approx(velocityAt(tr, tau, tau === 2 ? 'left' : 'right'), -1.5 * tau ** 2 + tau + 3, 1e-12, `v at ${tau}`);
      approx(accelerationAt(tr, tau, tau === 2 ? 'left' : 'right'), -3 * tau + 1, 1e-12, `a at ${tau}`);
    }
  });
  test('bezier with handles at thirds in time: y = 3τ - 3τ² + 2τ³/3, v = 3 - 6τ + 2τ², a = -6 + 4τ', () => {
    const tr = track('bezier', [key(0, 0, { in: [0, 0], out: [1, 3] }), key(3, 0, { in: [2, -3], out: [3, 0] })]);
    for (const tau of [0, 0.25, 1, 1.5, 2.9, 3]) {
      const side = tau === 3 ? 'left' : 'right';
      approx(valueAt(tr, tau), 3 * tau - 3 * tau ** 2 + (2 * tau ** 3) / 3, 1e-12, `value at ${tau}`);
      approx(velocityAt(tr, tau, side), 3 - 6 * tau + 2 * tau ** 2, 1e-12, `v at ${tau}`);
      approx(accelerationAt(tr, tau, side), -6 + 4 * tau, 1e-12, `a at ${tau}`);
    }
  });
  test('linear: the slope of each segment, the two slopes at a key; acceleration 0', () => {
    const tr = track('linear', [key(0, 0), key(1, 6), key(1.25, 12), key(3, 12)]);
    approx([velocityAt(tr, 0.5), velocityAt(tr, 1, 'left'), velocityAt(tr, 1, 'right'), velocityAt(tr, 1.25, 'right')], [6, 6, 24, 0], 1e-12);
    assert.equal(accelerationAt(tr, 0.3), 0);
  });
  test('step: no velocity anywhere, the value itself jumps at keys', () => {
    const tr = track('step', [key(0, 0), key(1, 5), key(2, 3)]);
    assert.deepEqual(derivativesAt(tr, 0.5), [0, 0]);
    assert.equal(keyContinuity(tr, 1).measured, 'jump');
    assert.deepEqual(keyContinuity(tr, 1).value, [0, 5]);
  });
  test('the issue\'s catmull-rom with timing "uniform": 6 then 24 units/s at 1 s, 40 then 10/1.75 at 1.25 s', () => {
    const keys = [key(0, 0), key(1, 4), key(1.25, 12), key(3, 24)];
    const tr = track('catmull-rom', keys, { timing: 'uniform' });
    approx([velocityAt(tr, 1, 'left'), velocityAt(tr, 1, 'right'), velocityAt(tr, 1.25, 'left'), velocityAt(tr, 1.25, 'right')], [6, 24, 40, 10 / 1.75], 1e-12);
    assert.equal(keyContinuity(tr, 1).measured, 'C0');
    // Smooth in time (the default timing): one velocity, the chord of the neighbours.
    const smooth = track('catmull-rom', keys);
    approx([velocityAt(smooth, 1, 'left'), velocityAt(smooth, 1, 'right')], [9.6, 9.6], 1e-12);
    assert.equal(keyContinuity(smooth, 1).measured, 'C1');
  });
  test('no keys: NaN; one key: a constant, 0 and 0', () => {
    assert.ok(Number.isNaN(velocityAt(track('linear', []), 1)));
    assert.deepEqual(derivativesAt(track('bezier', [key(1, 4, { in: [1, 4], out: [1, 4] })]), 1), [0, 0]);
  });
});

// Five-point central differences: exact for polynomials up to degree 4 (first derivative) and 5
// (second), so on cubic segments only rounding remains; on Bezier tracks (not polynomial in
// time) the truncation error is of order h⁴.
function central(f, x, h) {
  const [m2, m1, p1, p2] = [f(x - 2 * h), f(x - h), f(x + h), f(x + 2 * h)], c = f(x);
  return [(m2 - 8 * m1 + 8 * p1 - p2) / (12 * h), (-m2 + 16 * m1 - 30 * c + 16 * p1 - p2) / (12 * h * h)];
}
// One-sided limits at x from one side: four samples of one segment (Newton's forward or backward
// differences, exact for degree 3).
function oneSided(f, x, h) {
  const y = [0, 1, 2, 3].map((k) => f(x + k * h));
  const d1 = y[1] - y[0], d2 = y[2] - 2 * y[1] + y[0], d3 = y[3] - 3 * y[2] + 3 * y[1] - y[0];
  return [(d1 - d2 / 2 + d3 / 3) / h, (d2 - d3) / (h * h)];
}

function randomTrack(rand, type, more = {}) {
  const n = 3 + Math.floor(rand() * 6), keys = [];
  let time = between(rand, -2, 2);
  const smooth = { 'catmull-rom': 'C1', bspline: 'C2', bezier: 'C1', hermite: 'C1' }[type];
  for (let j = 0; j < n; j++) {
    const k = key(time, between(rand, -100, 100));
    if (smooth) k.continuity = rand() < 0.2 ? 'C0' : smooth;
    if (type === 'hermite') { k.in = between(rand, -50, 50); k.out = rand() < 0.5 ? k.in : between(rand, -50, 50); }
    keys.push(k);
    time += Math.exp(between(rand, Math.log(0.1), Math.log(3)));
  }
  if (type === 'bezier') {
    for (let j = 0; j < n; j++) {
      const k = keys[j], before = j ? k.time - keys[j - 1].time : 1, after = j < n - 1 ? keys[j + 1].time - k.time : 1;
      k.in = [k.time - before * between(rand, 0.1, 0.6), k.value + between(rand, -60, 60)];
      k.out = [k.time + after * between(rand, 0.1, 0.6), k.value + between(rand, -60, 60)];
    }
  }
  return track(type, keys, more);
}
const KINDS = [
  ['hermite', {}], ['bezier', {}], ['linear', {}], ['step', {}],
  ['catmull-rom', {}], ['catmull-rom', { parameterization: 'centripetal' }], ['catmull-rom', { timing: 'uniform' }],
  ['bspline', {}], ['bspline', { timing: 'uniform' }],
];
const scaleOf = (tr) => {
  let v = 1, a = 1;
  const k = tr.keys;
  for (let i = 0; i < 200; i++) {
    const [x, y] = derivativesAt(tr, k[0].time + ((k.at(-1).time - k[0].time) * i) / 199, 'left');
    v = Math.max(v, Math.abs(x)); a = Math.max(a, Math.abs(y));
  }
  // A linear track's acceleration is 0: its differences' rounding is measured against the values.
  for (const key of k) a = Math.max(a, Math.abs(key.value));
  return [v, a];
};

describe('derivatives: against the definition on random unevenly spaced tracks', () => {
  for (const [type, more] of KINDS) {
    const name = `${type}${Object.keys(more).length ? ` ${JSON.stringify(more)}` : ''}`;
    test(`${name}: central differences inside segments and one-sided limits at keys (1e-9 of the track's scale)`, () => {
      const rand = rng(name.length * 7 + 1);
      for (let trial = 0; trial < 25; trial++) {
        const tr = randomTrack(rand, type, more), k = tr.keys, f = (x) => valueAt(tr, x);
        const [sv, sa] = scaleOf(tr);
        const close = (got, want, scale, what) => assert.ok(Math.abs(got - want) <= 1e-9 * scale, `${name} trial ${trial} ${what}: ${got} vs ${want}`);
        for (let i = 0; i + 1 < k.length; i++) {
          const dt = k[i + 1].time - k[i].time;
          // Bezier tracks are not polynomials in time: a smaller step, and the difference's own
          // truncation error bounds what can be asked of it.
          const h = type === 'bezier' ? dt * 2e-4 : dt / 8;
          for (const u of [0.3, 0.5, 0.7]) {
            const x = k[i].time + u * dt, [v, a] = derivativesAt(tr, x), [cv, ca] = central(f, x, h);
            close(v, cv, sv, `v at ${x}`);
            if (type !== 'bezier') close(a, ca, sa, `a at ${x}`);
          }
          // (A step track's value jumps at its keys: its one-sided values are the exact tests'.)
          if (type === 'bezier' || type === 'step') continue;
          // One-sided at both ends of the segment: key i from the right, key i+1 from the left.
          const [rv, ra] = oneSided(f, k[i].time, dt / 4), [lv, la] = oneSided(f, k[i + 1].time, -dt / 4);
          close(velocityAt(tr, k[i].time, 'right'), rv, sv, `v right of key ${i}`);
          close(accelerationAt(tr, k[i].time, 'right'), ra, sa, `a right of key ${i}`);
          close(velocityAt(tr, k[i + 1].time, 'left'), lv, sv, `v left of key ${i + 1}`);
          close(accelerationAt(tr, k[i + 1].time, 'left'), la, sa, `a left of key ${i + 1}`);
        }
      }
    });
  }
  test('bezier: the one-sided value at a key is the limit of the velocity and acceleration from that side (1e-9)', () => {
    const rand = rng(91);
    for (let trial = 0; trial < 25; trial++) {
      const tr = randomTrack(rand, 'bezier'), k = tr.keys;
      const [sv, sa] = scaleOf(tr);
      for (let i = 1; i + 1 < k.length; i++) {
        const eps = 1e-9 * (k[i + 1].time - k[i].time);
        const [lv, la] = derivativesAt(tr, k[i].time, 'left'), [rv, ra] = derivativesAt(tr, k[i].time, 'right');
        const [nlv, nla] = derivativesAt(tr, k[i].time - eps), [nrv, nra] = derivativesAt(tr, k[i].time + eps);
        assert.ok(Math.abs(lv - nlv) <= 1e-6 * sv && Math.abs(rv - nrv) <= 1e-6 * sv, `trial ${trial} key ${i}: v ${lv} ${nlv} ${rv} ${nrv}`);
        assert.ok(Math.abs(la - nla) <= 1e-6 * sa && Math.abs(ra - nra) <= 1e-6 * sa, `trial ${trial} key ${i}: a`);
        // And the velocity at a key is the handle's slope on that side (a Bezier track's tangent).
        approx([lv, rv], [(k[i].value - k[i].in[1]) / (k[i].time - k[i].in[0]), (k[i].out[1] - k[i].value) / (k[i].out[0] - k[i].time)], 1e-9);
      }
    }
  });
});

describe('derivatives: extrapolation', () => {
  const keys = [key(0, 0, { in: 0, out: 2 }), key(1, 3, { in: 1, out: 1 }), key(3, 1, { in: -4, out: 0 })];
  test('hold: 0 and 0 outside the keys, and on the outer side of the end keys', () => {
    const tr = track('hermite', keys);
    assert.deepEqual(derivativesAt(tr, -1), [0, 0]);
    assert.deepEqual(derivativesAt(tr, 3, 'right'), [0, 0]);
    assert.deepEqual(derivativesAt(tr, 0, 'left'), [0, 0]);
    approx(velocityAt(tr, 0, 'right'), 2, 1e-12);
    assert.equal(keyContinuity(tr, 0).measured, 'C0');
  });
  test('loop: the derivatives repeat with the period; at the seam the last key\'s left meets the first key\'s right', () => {
    const tr = track('hermite', keys, { extrapolate: 'loop' });
    for (const x of [0.4, 1.6, 2.9]) approx(derivativesAt(tr, x + 3 * 2), derivativesAt(tr, x), 1e-12);
    approx(velocityAt(tr, 3, 'right'), 2, 1e-12);
    approx(velocityAt(tr, 0, 'left'), -4, 1e-12);
    approx(velocityAt(tr, 6, 'left'), -4, 1e-12);
  });
  test('pingpong: on the way back the velocity changes sign and the acceleration does not', () => {
    const tr = track('hermite', keys, { extrapolate: 'pingpong' });
    for (const x of [0.4, 1.6, 2.9]) {
      const [v, a] = derivativesAt(tr, x), [bv, ba] = derivativesAt(tr, 6 - x);
      approx([bv, ba], [-v, a], 1e-12);
    }
    approx([velocityAt(tr, 3, 'left'), velocityAt(tr, 3, 'right')], [-4, 4], 1e-12);
    approx([velocityAt(tr, 0, 'left'), velocityAt(tr, 0, 'right')], [-2, 2], 1e-12);
    approx([velocityAt(tr, 6, 'left'), velocityAt(tr, 6, 'right')], [-2, 2], 1e-12);
  });
});

describe('derivatives: measured class of a key', () => {
  test('catmull-rom smooth keys on uneven times are C1 (not C2), its corners C0; bspline smooth keys C2', () => {
    const keys = [key(0, 0, { continuity: 'C1' }), key(1, 4, { continuity: 'C1' }), key(1.25, 12, { continuity: 'C0' }), key(3, 24, { continuity: 'C1' }), key(3.5, 2, { continuity: 'C1' })];
    const cr = track('catmull-rom', keys);
    assert.deepEqual([1, 2, 3].map((i) => keyContinuity(cr, i).measured), ['C1', 'C0', 'C1']);
    const bs = track('bspline', keys.map((k) => ({ ...k, continuity: k.continuity === 'C1' ? 'C2' : k.continuity })));
    assert.deepEqual([1, 2, 3].map((i) => keyContinuity(bs, i).measured), ['C2', 'C0', 'C2']);
  });
  test('a linear track is C0 at keys where the slope changes, C2 where it does not', () => {
    const tr = track('linear', [key(0, 0), key(1, 6), key(2, 12), key(3, 0)]);
    assert.deepEqual([1, 2].map((i) => keyContinuity(tr, i).measured), ['C2', 'C0']);
  });
  test('the two sides are reported as measured: velocity [6, 24] at the issue\'s key', () => {
    const tr = track('catmull-rom', [key(0, 0), key(1, 4), key(1.25, 12), key(3, 24)], { timing: 'uniform' });
    const r = keyContinuity(tr, 1);
    approx(r.velocity, [6, 24], 1e-12);
    approx(r.value, [4, 4], 0);
  });
});

describe('derivatives: the plot\'s samples', () => {
  test('every key inside the window is sampled on both sides, a break before its right side, in time order', () => {
    const tr = track('linear', [key(0, 0), key(1, 6), key(1.25, 12), key(3, 12)]);
    const s = sampleDerivatives(tr, -0.5, 3.5, 40);
    for (let i = 1; i < s.times.length; i++) assert.ok(s.times[i] >= s.times[i - 1], 'sorted');
    assert.equal(s.breaks.length, 4); // 0, 1, 1.25 and 3 are inside the window
    for (const b of s.breaks) assert.equal(s.times[b], s.times[b - 1]);
    const at = (time) => s.breaks.find((b) => s.times[b] === time);
    approx([s.velocity[at(1) - 1], s.velocity[at(1)]], [6, 24], 1e-12);
    approx([s.velocity[at(3) - 1], s.velocity[at(3)]], [0, 0], 1e-12);
    approx(s.velocity[0], 0, 0);
  });
});
