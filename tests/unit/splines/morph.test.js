// Matching outlines for a morph (src/splines/morph.js) against definitions: subdivision keeps
// every shape exactly (each new piece is the old segment over its sub-interval, de Casteljau);
// pieces of a segment have equal arc length; the start key and direction chosen minimise the
// travel sum |a_i - b_sigma(i)| against a brute force over every rotation and both directions; a
// closed outline cut open is the same shape; contours pair by area and place (the Hungarian
// method against a brute force over permutations).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { approx, rng, randomCurve, between, bernstein } from '../helpers.js';
import {
  bezierOf, cutsFor, splitAt, bestStart, matchOutlines, cutOpen, rotate, travel, signedArea, pairContours, hungarian, segmentsOf,
} from '../../../src/splines/morph.js';
import { startAt } from '../../../src/splines/restart.js';
import { toBeziers, segmentLength, reverse } from '../../../src/splines/index.js';

const ring = (rand, n, r, [cx, cy] = [0, 0]) => {
  const keys = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n, rr = r * (0.7 + 0.6 * rand()), p = [cx + rr * Math.cos(a), cy + rr * Math.sin(a)], h = 0.3 * rr;
    keys.push({ p, in: [p[0] + h * Math.sin(a), p[1] - h * Math.cos(a)], out: [p[0] - h * Math.sin(a), p[1] + h * Math.cos(a)], continuity: 'C1' });
  }
  return { id: 'r', type: 'bezier', closed: true, keys };
};

test('subdivision keeps every shape exactly: each new piece is the old segment over its sub-interval (to 1e-12)', () => {
  const rand = rng(8);
  for (const closed of [false, true]) {
    for (const type of ['bezier', 'hermite', 'bspline', 'catmull-rom']) {
      const c = bezierOf(randomCurve(rand, type, { n: 6, closed }));
      const m = segmentsOf(c), target = m + 7;
      const cuts = cutsFor(c, target), out = splitAt(c, cuts);
      assert.equal(segmentsOf(out), target, `${type} ${closed}`);
      const old = toBeziers(c), now = toBeziers(out), at = new Map(cuts);
      let k = 0;
      for (let i = 0; i < m; i++) {
        const ts = [0, ...(at.get(i) ?? []), 1];
        for (let j = 0; j + 1 < ts.length; j++, k++) {
          for (const s of [0, 0.25, 0.5, 0.9, 1]) {
            approx(bernstein(now[k], s), bernstein(old[i], ts[j] + s * (ts[j + 1] - ts[j])), 1e-12, `${type} closed ${closed}: segment ${i} piece ${j} at ${s}`);
          }
        }
      }
      assert.equal(k, target);
    }
  }
});

test('the keys added are spread by arc length: a segment cut in k pieces gives k pieces of equal length, longer segments get more', () => {
  const rand = rng(2);
  const c = bezierOf(randomCurve(rand, 'bezier', { n: 5, closed: true, continuity: 'smooth' }));
  const cuts = cutsFor(c, 23), out = splitAt(c, cuts);
  const lengths = toBeziers(out).map((_, i) => segmentLength(out, i));
  let k = 0;
  const at = new Map(cuts), per = [];
  for (let i = 0; i < 5; i++) {
    const n = (at.get(i)?.length ?? 0) + 1, pieces = lengths.slice(k, k + n);
    for (const L of pieces) approx(L, pieces[0], 1e-9, `segment ${i}`);
    per.push([segmentLength(c, i), pieces[0]]);
    k += n;
  }
  // Handing pieces to the segment whose pieces are longest leaves no piece more than twice another.
  const all = per.map(([, p]) => p);
  assert.ok(Math.max(...all) <= 2 * Math.min(...all) + 1e-9, JSON.stringify(per));
});

test('the start key and direction minimise the total travel: the same as a brute force over every rotation and both directions', () => {
  const rand = rng(13);
  for (let trial = 0; trial < 25; trial++) {
    const n = 3 + Math.floor(rand() * 12);
    const a = ring(rand, n, 100, [between(rand, -20, 20), 0]), b = ring(rand, n, 80, [0, between(rand, -30, 30)]);
    const best = bestStart(a, b);
    let brute = Infinity, arg = null;
    for (const reversed of [false, true]) {
      const B = reversed ? reverse(b) : b;
      for (let r = 0; r < n; r++) {
        const s = travel(a.keys, rotate(B, r).keys);
        if (s < brute - 1e-12) { brute = s; arg = { r, reversed }; }
      }
    }
    approx(best.travel, brute, 1e-12, `trial ${trial}`);
    approx(travel(a.keys, rotate(best.reversed ? reverse(b) : b, best.rotation).keys), brute, 1e-12, `trial ${trial}: ${JSON.stringify(arg)}`);
  }
});

test('matchOutlines: both outlines get one key count, the first keeps its shape, the second is its own outline, started where travel is least', () => {
  const rand = rng(21);
  const a = randomCurve(rand, 'catmull-rom', { n: 6, closed: true }), b = ring(rand, 11, 90);
  const m = matchOutlines(a, b);
  assert.equal(m.source.keys.length, 11);
  assert.equal(m.target.keys.length, 11);
  assert.equal(m.source.type, 'bezier');
  assert.ok(m.notes.some((n) => /becomes Bezier/.test(n)) && m.notes.some((n) => /5 more keys/.test(n)));
  // The target is b, started elsewhere (possibly the other way round): its keys are b's.
  const bk = new Set(b.keys.map((k) => k.p.join(',')));
  assert.ok(m.target.keys.every((k) => bk.has(k.p.join(','))));
  approx(m.start.travel, travel(m.source.keys, m.target.keys), 1e-12);
});

test('open to closed: the closed one is cut open at its start key, the same shape, a key doubled there', () => {
  const rand = rng(4);
  const closed = ring(rand, 6, 70), open = bezierOf(randomCurve(rand, 'bezier', { n: 4 }));
  const cut = cutOpen(closed, 2);
  assert.equal(cut.closed, false);
  assert.equal(cut.keys.length, 7);
  const was = toBeziers(rotate(closed, 2)), now = toBeziers(cut);
  for (let i = 0; i < 6; i++) approx(now[i], was[i], 0, `segment ${i}`);
  const m = matchOutlines(open, closed);
  assert.equal(m.target.closed, false);
  assert.equal(m.target.keys.length, m.source.keys.length);
  assert.deepEqual(m.target.keys[0].p, m.target.keys.at(-1).p);
  assert.ok(m.notes.some((n) => /cut open at its start point/.test(n)));
  // Starting the cut outline elsewhere gives the same shape started there.
  const moved = startAt(m.target, 3, { cut: true });
  assert.equal(moved.keys.length, m.target.keys.length);
  assert.deepEqual(moved.keys[0].p, m.target.keys[3].p);
});

test('signed area: exact for straight outlines, a Bezier circle within its known error, clockwise (y down) positive', () => {
  const square = { type: 'bezier', closed: true, keys: [[0, 0], [10, 0], [10, 10], [0, 10]].map((p) => ({ p, in: p, out: p })) };
  approx(signedArea(square), 100, 1e-12);
  approx(signedArea(reverse(square)), -100, 1e-12);
  const k = 0.5522847498, r = 50;
  const circle = { type: 'bezier', closed: true, keys: [[1, 0], [0, 1], [-1, 0], [0, -1]].map(([x, y]) => ({ p: [r * x, r * y], in: [r * (x + k * y), r * (y - k * x)], out: [r * (x - k * y), r * (y + k * x)] })) };
  approx(signedArea(circle), Math.PI * r * r, 3e-4 * Math.PI * r * r);
});

test('contours pair by area and place ("O" to "8"), the assignment of least cost (brute force), unpaired ones named', () => {
  const circle = (cx, cy, r) => ({ type: 'bezier', closed: true, keys: [[1, 0], [0, 1], [-1, 0], [0, -1]].map(([x, y]) => ({ p: [cx + r * x, cy + r * y], in: [cx + r * (x + 0.55 * y), cy + r * (y - 0.55 * x)], out: [cx + r * (x - 0.55 * y), cy + r * (y + 0.55 * x)] })) });
  const O = [circle(0, 0, 100), circle(0, 0, 50)];
  const eight = [circle(0, 0, 110), circle(0, -45, 35), circle(0, 50, 45)];
  const { pairs, onlyA, onlyB } = pairContours(O, eight);
  assert.deepEqual(pairs, [[0, 0], [1, 2]]);
  assert.deepEqual(onlyA, []);
  assert.deepEqual(onlyB, [1]);
  const rand = rng(9);
  for (let trial = 0; trial < 30; trial++) {
    const rows = 1 + Math.floor(rand() * 5), cols = 1 + Math.floor(rand() * 5);
    const cost = Array.from({ length: rows }, () => Array.from({ length: cols }, () => rand()));
    const got = hungarian(cost), score = (a) => a.reduce((s, j, i) => s + (j >= 0 ? cost[i][j] : 0), 0);
    assert.equal(got.filter((j) => j >= 0).length, Math.min(rows, cols));
    let best = Infinity;
    const perm = (i, used, s) => {
      if (i === rows) { if (used.size === Math.min(rows, cols)) best = Math.min(best, s); return; }
      if (rows - i > cols - used.size) perm(i + 1, used, s); // leave row i out
      for (let j = 0; j < cols; j++) if (!used.has(j)) { used.add(j); perm(i + 1, used, s + cost[i][j]); used.delete(j); }
    };
    perm(0, new Set(), 0);
    approx(score(got), best, 1e-12, `trial ${trial}`);
  }
});
