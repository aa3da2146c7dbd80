// Freehand strokes to Bezier keys (Schneider's fit with a guaranteed maximum error), checked
// against an independent dense brute-force distance and the definitions of the joints.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { fitStroke } from '../../../src/splines/sketch.js';
import { rng, between, bernstein, dist } from '../helpers.js';

/** The Bezier segments [P0, P1, P2, P3] of fitted keys. */
function segmentsOf({ keys, closed }) {
  const out = [];
  const n = keys.length;
  for (let i = 0; i < (closed ? n : n - 1); i++) {
    const a = keys[i], b = keys[(i + 1) % n];
    out.push([a.p, a.out, b.in, b.p]);
  }
  return out;
}

/**
 * Distance from q to the segments, by brute force: 128 points per segment, then golden-section
 * refinement around the three best. Never below the true distance (it is a distance to a point of
 * the curve), so `<= tolerance` on it is a strict check.
 */
function bruteDistance(segs, q, per = 128) {
  const top = [[Infinity, 0, 0], [Infinity, 0, 0], [Infinity, 0, 0]];
  segs.forEach((b, i) => {
    for (let k = 0; k <= per; k++) {
      const e = dist(bernstein(b, k / per), q);
      if (e < top[2][0]) { top[2] = [e, i, k]; top.sort((x, y) => x[0] - y[0]); }
    }
  });
  let best = top[0][0];
  for (const [e, i, k] of top) {
    if (e === Infinity) continue;
    const b = segs[i], d = (t) => dist(bernstein(b, t), q);
    let lo = Math.max(0, (k - 1) / per), hi = Math.min(1, (k + 1) / per);
    for (let it = 0; it < 60; it++) {
      const a = lo + (hi - lo) * 0.381966, c = lo + (hi - lo) * 0.618034;
      if (d(a) < d(c)) hi = c; else lo = a;
    }
    best = Math.min(best, d((lo + hi) / 2));
  }
  return best;
}

const maxError = (fit, samples) => Math.max(...samples.map((q) => bruteDistance(segmentsOf(fit), q)));

/** The joint a key's handles make, by definition: C1 hOut = -hIn (to 1e-12 of the key's size), G1 aligned and opposite. */
function jointOf(k) {
  const hIn = [k.in[0] - k.p[0], k.in[1] - k.p[1]], hOut = [k.out[0] - k.p[0], k.out[1] - k.p[1]];
  const scale = Math.max(1, Math.abs(k.p[0]), Math.abs(k.p[1]));
  if (Math.hypot(hIn[0] + hOut[0], hIn[1] + hOut[1]) <= 1e-12 * scale) return 'C1';
  const li = Math.hypot(...hIn), lo = Math.hypot(...hOut);
  const cross = hIn[0] * hOut[1] - hIn[1] * hOut[0], dotp = hIn[0] * hOut[0] + hIn[1] * hOut[1];
  if (li > 0 && lo > 0 && Math.abs(cross) <= 1e-9 * li * lo && dotp < 0) return 'G1';
  return 'C0';
}

function assertLabelsTrue(fit, what) {
  fit.keys.forEach((k, i) => {
    if (k.continuity === 'C1') assert.equal(jointOf(k), 'C1', `${what}: key ${i} is labelled C1 but hIn + hOut = ${[k.in[0] + k.out[0] - 2 * k.p[0], k.in[1] + k.out[1] - 2 * k.p[1]]}`);
    if (k.continuity === 'G1') assert.ok(['G1', 'C1'].includes(jointOf(k)), `${what}: key ${i} is labelled G1 but its handles are not aligned`);
  });
}

describe('fitStroke', () => {
  test('samples of a cubic are recovered by one segment within the tolerance, both ways', () => {
    const cubic = [[0, 0], [40, -120], [160, 120], [200, 0]];
    const samples = Array.from({ length: 101 }, (_, i) => bernstein(cubic, i / 100));
    const fit = fitStroke(samples, { tolerance: 0.25 });
    assert.equal(fit.closed, false);
    assert.equal(fit.keys.length, 2, 'one segment');
    assert.deepEqual(fit.keys[0].p, [0, 0]);
    assert.deepEqual(fit.keys[1].p, [200, 0]);
    assert.ok(maxError(fit, samples) <= 0.25);
    // And the fitted curve is near the cubic everywhere (not only at the samples).
    const dense = Array.from({ length: 201 }, (_, i) => bernstein(segmentsOf(fit)[0], i / 200));
    const back = Math.max(...dense.map((q) => bruteDistance([cubic], q)));
    assert.ok(back <= 0.25, `fitted curve strays ${back} from the cubic`);
  });

  test('a sampled circle becomes a closed smooth curve within the tolerance', () => {
    const samples = Array.from({ length: 120 }, (_, i) => [300 + 80 * Math.cos((i / 120) * 2 * Math.PI), 200 + 80 * Math.sin((i / 120) * 2 * Math.PI)]);
    samples.push([300 + 80, 200.4]); // ends near where it began
    const fit = fitStroke(samples, { tolerance: 0.5, closeDistance: 3 });
    assert.equal(fit.closed, true);
    assert.ok(fit.keys.length >= 3 && fit.keys.length <= 8, `${fit.keys.length} keys`);
    assert.ok(fit.keys.every((k) => k.continuity !== 'C0'), `no corner on a circle: ${fit.keys.map((k) => k.continuity)}`);
    assert.ok(maxError(fit, samples) <= 0.5);
    assertLabelsTrue(fit, 'circle');
  });

  test('a square stroke gives exactly four corners (C0), at the corners', () => {
    const corners = [[0, 0], [100, 0], [100, 100], [0, 100]];
    const samples = [];
    for (let k = 0; k < 4; k++) {
      const a = corners[k], b = corners[(k + 1) % 4];
      for (let i = 0; i < 25; i++) samples.push([a[0] + ((b[0] - a[0]) * i) / 25, a[1] + ((b[1] - a[1]) * i) / 25]);
    }
    // Start in the middle of an edge, as a hand does, and come back to it.
    const stroke = [...samples.slice(12), ...samples.slice(0, 13)];
    const fit = fitStroke(stroke, { tolerance: 1, closeDistance: 4 });
    assert.equal(fit.closed, true);
    assert.equal(fit.keys.filter((k) => k.continuity === 'C0').length, 4);
    assert.equal(fit.keys.length, 4, `straight edges need no more keys: ${fit.keys.map((k) => k.p)}`);
    for (const c of corners) assert.ok(fit.keys.some((k) => dist(k.p, c) < 1e-9), `a key at ${c}`);
    assert.ok(maxError(fit, stroke) <= 1);
    // Ending near the first sample (not on it) closes the same square.
    const exact = fitStroke([...stroke.slice(0, -1), [stroke[0][0] - 1.5, stroke[0][1] + 0.5]], { tolerance: 1, closeDistance: 4 });
    assert.equal(exact.closed, true);
    assert.equal(exact.keys.length, 4);
    assert.ok(exact.keys.every((k) => k.continuity === 'C0'));
  });

  test('an open zigzag has a corner at each turn and C0 ends', () => {
    const turns = [[0, 0], [60, 80], [120, 0], [180, 80]];
    const samples = [];
    for (let k = 0; k < 3; k++) for (let i = 0; i < 30; i++) samples.push([turns[k][0] + (60 * i) / 30, turns[k][1] + ((turns[k + 1][1] - turns[k][1]) * i) / 30]);
    samples.push(turns[3]);
    const fit = fitStroke(samples, { tolerance: 0.5 });
    assert.equal(fit.closed, false);
    assert.deepEqual(fit.keys.map((k) => k.continuity), ['C0', 'C0', 'C0', 'C0']);
    assert.ok(maxError(fit, samples) <= 0.5);
  });

  test('jitter and repeated samples on a straight stroke make no corner and one segment', () => {
    const rand = rng(7);
    const samples = [];
    for (let i = 0; i <= 100; i++) {
      const p = [i * 3, 50 + between(rand, -0.3, 0.3)];
      samples.push(p, p.slice(), p.slice()); // a pointer reporting the same place again
    }
    const fit = fitStroke(samples, { tolerance: 1 });
    assert.equal(fit.keys.length, 2);
    assert.ok(maxError(fit, samples) <= 1);
  });

  test('one sample gives one key, two give a straight segment, no sample gives none', () => {
    assert.deepEqual(fitStroke([], { tolerance: 1 }), { keys: [], closed: false });
    assert.deepEqual(fitStroke([[3, 4], [3, 4]], { tolerance: 1 }).keys, [{ p: [3, 4], in: [3, 4], out: [3, 4], continuity: 'C0' }]);
    const two = fitStroke([[0, 0], [30, 0]], { tolerance: 1 });
    assert.deepEqual(two.keys.map((k) => [k.p, k.in, k.out]), [[[0, 0], [0, 0], [10, 0]], [[30, 0], [20, 0], [30, 0]]]);
  });

  test('bad input is refused with a message', () => {
    assert.throws(() => fitStroke([[0, 0]], { tolerance: 0 }), /tolerance/);
    assert.throws(() => fitStroke([[0, NaN]], { tolerance: 1 }), /finite/);
    assert.throws(() => fitStroke('nope', { tolerance: 1 }), /array/);
  });

  test('the maximum error never exceeds the tolerance and every label is true (seeded random strokes)', () => {
    const rand = rng(2026);
    let keys = 0, c1 = 0, smooth = 0;
    for (let s = 0; s < 16; s++) {
      const tolerance = between(rand, 0.3, 3);
      const samples = [];
      let p = [between(rand, -500, 500), between(rand, -500, 500)], heading = between(rand, 0, 2 * Math.PI), turn = 0;
      const n = 20 + Math.floor(rand() * 180);
      for (let i = 0; i < n; i++) {
        if (rand() < 0.04) heading += between(rand, -2.8, 2.8); // a sharp turn
        turn += between(rand, -0.05, 0.05);
        heading += turn;
        const step = between(rand, 0.5, 12);
        p = [p[0] + step * Math.cos(heading), p[1] + step * Math.sin(heading)];
        const q = [p[0] + between(rand, -0.4, 0.4) * tolerance, p[1] + between(rand, -0.4, 0.4) * tolerance];
        samples.push(q);
        if (rand() < 0.05) samples.push(q.slice());
      }
      const closeDistance = rand() < 0.3 ? dist(samples[0], samples[samples.length - 1]) + 1 : 0;
      const fit = fitStroke(samples, { tolerance, closeDistance });
      const err = maxError(fit, samples);
      assert.ok(err <= tolerance, `stroke ${s}: max error ${err} > tolerance ${tolerance}`);
      assertLabelsTrue(fit, `stroke ${s}`);
      keys += fit.keys.length;
      for (const k of fit.keys) { if (k.continuity === 'C1') c1++; if (k.continuity !== 'C0') smooth++; }
    }
    assert.ok(keys > 30, `${keys} keys in all`);
    assert.ok(c1 > smooth / 2, `most smooth joints are length-matched: ${c1} of ${smooth}`);
  });
});
