// Edits as pure functions curve -> curve: insertKey, split, setContinuity, reverse, and the moves.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { insertKey, split, setContinuity, reverse, deleteKey, moveKey, moveHandle, translateKey, translateKeys } from '../../../src/splines/edit.js';
import { pointAt, sample } from '../../../src/splines/evaluate.js';
import { segmentCount } from '../../../src/splines/segments.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { nearest } from '../../../src/splines/nearest.js';
import { length } from '../../../src/splines/measure.js';
import { handles } from '../../../src/splines/keys.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, deepFreeze, dist, pick, CASES, TYPES, ALLOWED } from '../helpers.js';
import { checkJoints } from './joints.js';

/** The largest distance from a dense sampling of `a` to the curve `b` (one side of Hausdorff). */
function farthest(a, b, count = 400) {
  const s = sample(a, count);
  let worst = 0;
  for (let k = 0; k < count; k++) worst = Math.max(worst, nearest(b, [s[2 * k], s[2 * k + 1]]).distance);
  return worst;
}
/** Whether two curves trace the same point set, to `tol` of the size of the first. */
function sameTrace(a, b, tol, label) {
  const size = sizeOf(a);
  const ab = farthest(a, b), ba = farthest(b, a);
  assert.ok(ab <= tol * size && ba <= tol * size, `${label}: traces differ by ${ab}, ${ba} (allowed ${tol * size})`);
}
/** A curve that joins two open curves end to start, for comparing split parts with the original. */
const union = (a, b) => ({ ...a, id: 'union', closed: false, keys: [...a.keys.slice(0, -1), { ...a.keys.at(-1), out: b.keys[0].out }, ...b.keys.slice(1)] });

describe('edit: insertKey', () => {
  test('insertKey is exact for bezier and hermite: the same point set, exact: true, one more key at P(u)', () => {
    const rand = rng(71);
    for (const type of ['bezier', 'hermite']) for (const closed of [false, true]) for (let trial = 0; trial < 6; trial++) {
      const c = randomCurve(rand, type, { n: 2 + trial, closed }), u = trial === 5 ? 1 - 1e-3 : rand();
      const r = insertKey(c, u);
      assert.equal(r.exact, true);
      assert.equal(r.curve.keys.length, c.keys.length + 1);
      approx(r.curve.keys[r.index].p, pointAt(c, u), 1e-12, 'the new key is at P(u)');
      sameTrace(c, r.curve, 1e-12, `${type} ${closed} #${trial}`);
      approx(length(r.curve), length(c), { rel: 1e-10 }, 'same length');
    }
  });
  test('insertKey on a smooth curve: every joint stays G1, the new key is C1 only at t = 1/2, the neighbours keep their labels', () => {
    const rand = rng(72);
    for (const type of ['bezier', 'hermite']) for (const closed of [false, true]) for (let trial = 0; trial < 6; trial++) {
      const c = randomCurve(rand, type, { n: 4, closed, continuity: 'smooth' });
      const m = segmentCount(c), u = trial === 0 ? 1.5 / m : rand(), r = insertKey(c, u), t = u * m - Math.floor(u * m);
      const label = `${type} ${closed} #${trial}`;
      const aligned = { ...r.curve, keys: r.curve.keys.map((k) => ({ ...k, continuity: 'G1' })) };
      checkJoints(aligned, `${label}: G1 everywhere`);
      assert.equal(r.curve.keys[r.index].continuity, Math.abs(t - 0.5) < 1e-9 ? 'C1' : 'G1', `${label}: the new key`);
      // The neighbours' handles shrink by t and 1 - t; their labels are the user's and stay.
      assert.equal(r.curve.keys[r.index - 1].continuity, 'C1', label);
      assert.equal(r.curve.keys[(r.index + 1) % r.curve.keys.length].continuity, 'C1', label);
    }
  });
  test('insertKey for bspline and catmull-rom: segments far from u are unchanged exactly, and the change is small', () => {
    const rand = rng(73);
    for (const type of ['bspline', 'catmull-rom']) for (const closed of [false, true]) for (let trial = 0; trial < 6; trial++) {
      const c = randomCurve(rand, type, { n: 10, closed, continuity: 'smooth' });
      const m = segmentCount(c), i = 3 + (trial % 3), u = (i + 0.2 + 0.6 * rand()) / m;
      const r = insertKey(c, u);
      assert.equal(r.exact, false, 'the uniform bases cannot keep the shape');
      assert.equal(segmentCount(r.curve), m + 1);
      const before = toBeziers(c), after = toBeziers(r.curve);
      for (let k = 0; k < i - 2; k++) assert.deepEqual(after[k], before[k], `${type} ${closed}: segment ${k} before u`);
      for (let k = i + 3; k < m; k++) assert.deepEqual(after[k + 1], before[k], `${type} ${closed}: segment ${k} after u`);
      // Small: within a fraction of the neighbouring keys' spacing.
      const spacing = dist(c.keys[i].p, c.keys[i + 1].p) + dist(c.keys[i - 1].p, c.keys[i].p) + dist(c.keys[i + 1].p, c.keys[i + 2].p);
      const moved = Math.max(farthest(r.curve, c), farthest(c, r.curve));
      assert.ok(moved <= 0.25 * spacing, `${type} ${closed}: moved ${moved}, spacing ${spacing}`);
    }
  });
  test('insertKey next to the seam of a closed bspline or catmull-rom (first and last segments)', () => {
    const rand = rng(89);
    for (const type of ['bspline', 'catmull-rom']) for (const u of [0.01, 0.5 / 8, 0.99, 1 - 0.5 / 8]) {
      const c = randomCurve(rand, type, { n: 8, closed: true, continuity: 'smooth' }), r = insertKey(c, u);
      assert.equal(segmentCount(r.curve), segmentCount(c) + 1, `${type} u=${u}`);
      const moved = Math.max(farthest(r.curve, c), farthest(c, r.curve));
      assert.ok(Number.isFinite(moved) && moved <= 0.1 * sizeOf(c), `${type} u=${u}: moved ${moved}`);
      // Far from the seam (segments 3 and 4 of 8) nothing changes.
      const before = toBeziers(c), after = toBeziers(r.curve), shift = u < 0.5 ? 1 : 0;
      for (const k of [3, 4]) assert.deepEqual(after[k + shift], before[k], `${type} u=${u}: segment ${k}`);
    }
  });
  test('regression: insertKey commutes with rotating the keys of a closed curve (the seam is not special)', () => {
    const rand = rng(90);
    for (const type of ['bspline', 'catmull-rom']) for (const u of [0.01, 0.07, 0.5, 0.93, 0.99]) {
      const c = randomCurve(rand, type, { n: 8, closed: true, continuity: 'smooth' }), shift = 3;
      const rotated = { ...c, keys: [...c.keys.slice(shift), ...c.keys.slice(0, shift)] };
      const a = insertKey(c, u).curve, b = insertKey(rotated, (u * 8 - shift + 8) % 8 / 8).curve;
      // Undo the rotation: of the 9 rotations of b's keys, one must equal a's keys (insertion may
      // move the neighbours of the new key, so keys are matched by position, not identity).
      const rotations = b.keys.map((_, at) => [...b.keys.slice(at), ...b.keys.slice(0, at)]);
      const gap = (ks) => Math.max(...ks.map((k, j) => Math.hypot(k.p[0] - a.keys[j].p[0], k.p[1] - a.keys[j].p[1])));
      const best = rotations.reduce((x, y) => (gap(y) < gap(x) ? y : x));
      approx(best.map((k) => k.p), a.keys.map((k) => k.p), 1e-12, `${type} u=${u}`);
    }
  });
  test('catmull-rom: the inserted key lies between its neighbours, near the old curve (within the shape change)', () => {
    const c = randomCurve(rng(74), 'catmull-rom', { n: 5 });
    const r = insertKey(c, 0.3), X = r.curve.keys[r.index].p;
    assert.equal(r.index, 2);
    const moved = Math.max(farthest(r.curve, c), farthest(c, r.curve));
    assert.ok(nearest(c, X).distance <= moved + 1e-9, `key ${nearest(c, X).distance} from the old curve, shape moved ${moved}`);
  });
  // Independent measures on a dense sampling of the whole curve: chords that cross (a loop), and
  // the sharpest turn between consecutive chords (a cusp turns by nearly pi).
  const polylineOf = (c, count = 2000) => { const s = sample(c, count); return Array.from({ length: count }, (_, k) => [s[2 * k], s[2 * k + 1]]); };
  const cross = (a, b, c, d) => {
    const o = (p, q, r) => Math.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
    return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
  };
  const loops = (c) => {
    const P = polylineOf(c);
    let n = 0;
    for (let x = 0; x + 1 < P.length; x++) for (let y = x + 2; y + 1 < P.length; y++) if (cross(P[x], P[x + 1], P[y], P[y + 1])) n++;
    return n;
  };
  const sharpest = (c) => {
    const P = polylineOf(c);
    let worst = 0;
    for (let k = 1; k + 1 < P.length; k++) {
      const a = [P[k][0] - P[k - 1][0], P[k][1] - P[k - 1][1]], b = [P[k + 1][0] - P[k][0], P[k + 1][1] - P[k][1]];
      if (Math.hypot(...a) > 0 && Math.hypot(...b) > 0) worst = Math.max(worst, Math.abs(Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])));
    }
    return worst;
  };
  const HOOK = makeCurve('catmull-rom', [[0, 0], [100, 0], [200, 80], [300, 0], [400, 0]].map((p) => ({ p, continuity: 'C1' })));
  test('regression: a Catmull-Rom key inserted next to a key makes no loop or cusp (the key on the curve at u hooked it)', () => {
    for (const u of [0.49, 0.495, 0.26, 0.51, 0.74]) {
      const r = insertKey(HOOK, u);
      assert.equal(r.exact, false);
      assert.equal(loops(r.curve), 0, `u = ${u}: a loop`);
      assert.ok(sharpest(r.curve) <= 2 * sharpest(HOOK), `u = ${u}: turns by ${sharpest(r.curve)} where the old curve turned by ${sharpest(HOOK)}`);
      // What the old insertion did (the key on the curve at u) moved the shape more.
      const onCurve = { ...HOOK, keys: [...HOOK.keys.slice(0, r.index), { p: pointAt(HOOK, u), continuity: 'C1' }, ...HOOK.keys.slice(r.index)] };
      const moved = Math.max(farthest(r.curve, HOOK), farthest(HOOK, r.curve));
      const movedOnCurve = Math.max(farthest(onCurve, HOOK), farthest(HOOK, onCurve));
      assert.ok(moved < movedOnCurve, `u = ${u}: moved ${moved}, the key at P(u) moved it ${movedOnCurve}`);
      assert.ok(moved <= 0.05 * sizeOf(HOOK), `u = ${u}: moved ${moved}`);
    }
    // Near the peak, P(u) makes the loop.
    const at = 0.495, onCurve = { ...HOOK, keys: [...HOOK.keys.slice(0, 2), { p: pointAt(HOOK, at), continuity: 'C1' }, ...HOOK.keys.slice(2)] };
    assert.ok(loops(onCurve) > 0 || sharpest(onCurve) > 2 * sharpest(HOOK), 'the case reproduces the hook');
  });
  test('catmull-rom insertion minimises the largest change: no nearby place of the new key changes the shape less', () => {
    const rand = rng(75);
    for (const closed of [false, true]) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, 'catmull-rom', { n: 7, closed, continuity: 'smooth' });
      const r = insertKey(c, (2 + rand()) / segmentCount(c)), X = r.curve.keys[r.index].p;
      const moved = (cv) => Math.max(farthest(cv, c), farthest(c, cv));
      const here = moved(r.curve), h = 0.02 * dist(c.keys[2].p, c.keys[3].p);
      for (let a = 0; a < 8; a++) {
        const keys = r.curve.keys.slice();
        keys[r.index] = { ...keys[r.index], p: [X[0] + h * Math.cos(a * Math.PI / 4), X[1] + h * Math.sin(a * Math.PI / 4)] };
        const there = moved({ ...r.curve, keys });
        // The search measures 32 samples a segment; the check measures exactly (nearest): a little slack.
        assert.ok(here <= there * 1.02 + 1e-9 * sizeOf(c), `${closed} ${trial}: ${here} at the key, ${there} ${h} away`);
      }
    }
  });
  test('a one-key curve has nowhere to insert', () => {
    assert.throws(() => insertKey(randomCurve(rng(75), 'bezier', { n: 1 }), 0.5), /two keys/);
  });
});

describe('edit: insertKey reports how far the shape moved', () => {
  test('deviation: 0 where insertion is exact (Bezier, Hermite); for B-spline and Catmull-Rom the shape measure of the change, within the moved region', () => {
    const rand = rng(91);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 6, closed, continuity: 'smooth' });
      const r = insertKey(c, 0.37);
      assert.equal(typeof r.deviation, 'number', label);
      if (type === 'bezier' || type === 'hermite') { assert.equal(r.deviation, 0, label); continue; }
      assert.equal(r.exact, false, label);
      // The whole curves, measured densely: the change is all in the region measured (to the
      // measure's sampling, 24 steps a segment there against about 110 here).
      const whole = Math.max(farthest(c, r.curve, 800), farthest(r.curve, c, 800));
      assert.ok(r.deviation > 0 && Math.abs(r.deviation - whole) <= 0.05 * whole, `${label}: ${r.deviation} vs ${whole}`);
    }
  });
});

describe('edit: split', () => {
  test('split bezier and hermite: the two parts together trace the original, lengths add up', () => {
    const rand = rng(76);
    for (const type of ['bezier', 'hermite']) for (const closed of [false, true]) for (let trial = 0; trial < 5; trial++) {
      const c = randomCurve(rand, type, { n: 4, closed }), u = rand();
      const [a, b] = split(c, u);
      assert.equal(a.closed, false);
      assert.equal(b.closed, false);
      approx(a.keys.at(-1).p, pointAt(c, u), 1e-12, 'the left part ends at P(u)');
      approx(b.keys[0].p, pointAt(c, u), 1e-12, 'the right part starts at P(u)');
      approx(pointAt(a, 0), pointAt(c, 0), 1e-12, 'the left part starts where the curve does');
      approx(pointAt(b, 1), pointAt(c, 1), 1e-12, 'the right part ends where the curve does');
      sameTrace(c, union(a, b), 1e-12, `${type} ${closed} u=${u}`);
      approx(length(a) + length(b), length(c), { rel: 1e-10 }, 'lengths add up');
      assert.notEqual(a.id, b.id);
    }
  });
  test('split at a joint adds no key; regression: split at u = 1 of a closed curve keeps the whole loop on the left', () => {
    const c = randomCurve(rng(77), 'bezier', { n: 4, closed: true });
    const [a, b] = split(c, 0.5);
    assert.equal(a.keys.length + b.keys.length, 4 + 2);
    const [whole] = split(c, 1);
    approx(length(whole), length(c), { rel: 1e-12 }, 'the left part of split(u = 1) is the whole curve');
    const [, rest] = split(c, 0);
    approx(length(rest), length(c), { rel: 1e-12 }, 'the right part of split(u = 0) is the whole curve');
  });
  // The uniform bases cannot be cut exactly (there is no knot to insert): each part is a
  // least-squares fit of its Bezier pieces, so only the ends are exact. The bounds below are the
  // measured quality of that global fit on these scribbles (segments a third of the size long),
  // not a guarantee of the math (a local split, keeping the keys away from u, would do better).
  test('split bspline and catmull-rom: the parts meet at P(u), keep their type and stay near the original', () => {
    const rand = rng(78);
    for (const type of ['bspline', 'catmull-rom']) for (const closed of [false, true]) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, type, { n: 8, closed, continuity: 'smooth' }), u = 0.2 + 0.6 * rand();
      const [a, b] = split(c, u);
      assert.equal(a.type, type);
      approx(pointAt(a, 1), pointAt(c, u), { abs: 1e-9 * sizeOf(c) }, `${type}: the left part ends at P(u)`);
      approx(pointAt(b, 0), pointAt(c, u), { abs: 1e-9 * sizeOf(c) }, `${type}: the right part starts at P(u)`);
      approx(pointAt(a, 0), pointAt(c, 0), { abs: 1e-9 * sizeOf(c) }, `${type}: the left part starts at P(0)`);
      approx(pointAt(b, 1), pointAt(c, 1), { abs: 1e-9 * sizeOf(c) }, `${type}: the right part ends at P(1)`);
      for (const part of [a, b]) assert.ok(farthest(part, c) <= 0.1 * sizeOf(c), `${type} ${closed}: a part strays ${farthest(part, c)}`);
      approx(length(a) + length(b), length(c), { rel: 0.15 }, `${type} ${closed}: lengths`);
    }
  });
});

describe('edit: setContinuity', () => {
  test('every joint holds its new label, measured numerically, on seeded random curves open and closed', () => {
    const rand = rng(79);
    let joints = 0;
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 10; trial++) {
      let c = randomCurve(rand, type, { n: 3 + (trial % 5), closed, continuity: 'C0' });
      for (let j = 0; j < c.keys.length; j++) c = setContinuity(c, j, pick(rand, ALLOWED[type]));
      joints += checkJoints(c, `${label} #${trial}`);
    }
    assert.ok(joints > 200, `${joints} joints`);
  });
  test('C0 leaves the handles alone; G1 keeps both lengths; C1 mirrors with the mean length', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [1, 0], continuity: 'C1' },
      { p: [4, 0], in: [4, -2], out: [5, 0], continuity: 'C0' },
      { p: [8, 0], in: [7, 0], out: [8, 0], continuity: 'C1' }]);
    assert.deepEqual(setContinuity(c, 1, 'C0').keys[1], c.keys[1]);
    const g = handles('bezier', setContinuity(c, 1, 'G1').keys[1]);
    approx(g.map((h) => Math.hypot(...h)), [2, 1], 1e-15);
    const s = handles('bezier', setContinuity(c, 1, 'C1').keys[1]);
    approx(s[1], [-s[0][0], -s[0][1]], 1e-15);
    approx(Math.hypot(...s[1]), 1.5, 1e-15);
    assert.equal(setContinuity(c, 1, 'G1').keys[1].continuity, 'G1');
  });
  test('catmull-rom C0 breaks the curve at the key (it still passes through it); bspline C0 pulls the curve onto it', () => {
    const cr = setContinuity(randomCurve(rng(80), 'catmull-rom', { n: 5, continuity: 'smooth' }), 2, 'C0');
    approx(pointAt(cr, 0.5), cr.keys[2].p, 1e-13);
    const bs = randomCurve(rng(81), 'bspline', { n: 5, continuity: 'smooth' });
    assert.ok(nearest(bs, bs.keys[2].p).distance > 1e-3, 'a C2 key is off the curve');
    approx(nearest(setContinuity(bs, 2, 'C0'), bs.keys[2].p).distance, 0, 1e-9, 'a C0 key is on it');
  });
  test('a continuity the type does not have is an error', () => {
    assert.throws(() => setContinuity(randomCurve(rng(82), 'bspline', { n: 3 }), 1, 'C1'), /not one of C0, C2/);
    assert.throws(() => setContinuity(randomCurve(rng(82), 'catmull-rom', { n: 3 }), 1, 'G1'), /not one of C0, C1/);
    assert.throws(() => setContinuity(randomCurve(rng(82), 'bezier', { n: 3 }), 1, 'C2'), /not one of C0, G1, C1/);
  });
});

describe('edit: reverse', () => {
  test('reversing the keys reverses the curve: P_rev(u) = P(1 - u), every type, open and closed, corners too', () => {
    const rand = rng(83);
    for (const { type, closed, label } of CASES) for (let trial = 0; trial < 8; trial++) {
      const c = randomCurve(rand, type, { n: 1 + trial, closed }), r = reverse(c), size = sizeOf(c);
      for (let k = 0; k <= 40; k++) approx(pointAt(r, k / 40), pointAt(c, 1 - k / 40), { abs: 1e-12 * size }, `${label} n=${1 + trial} u=${k / 40}`);
    }
  });
  test('regression: a closed B-spline whose first key is a corner reverses too (segment 0 starts on the corner)', () => {
    const c = makeCurve('bspline', [[0, 0], [4, 0], [4, 4], [0, 4]].map((p, j) => ({ p, continuity: j === 0 ? 'C0' : 'C2' })), { closed: true });
    const r = reverse(c);
    for (let k = 0; k <= 20; k++) approx(pointAt(r, k / 20), pointAt(c, 1 - k / 20), 1e-13, `u=${k / 20}`);
  });
  test('reversing twice gives the curve back', () => {
    const rand = rng(84);
    for (const { type, closed, label } of CASES) {
      const c = randomCurve(rand, type, { n: 5, closed });
      approx(reverse(reverse(c)).keys.map((k) => [k.p, k.in ?? k.p, k.out ?? k.p]), c.keys.map((k) => [k.p, k.in ?? k.p, k.out ?? k.p]), 1e-15, label);
    }
  });
});

describe('edit: moves and deletion', () => {
  test('moveKey moves a Bezier key with its handles; Hermite rates are relative already', () => {
    const b = randomCurve(rng(85), 'bezier', { n: 3 }), k = b.keys[1];
    const m = moveKey(b, 1, [k.p[0] + 2, k.p[1] - 1]).keys[1];
    approx(m.in, [k.in[0] + 2, k.in[1] - 1], 1e-14);
    approx(m.out, [k.out[0] + 2, k.out[1] - 1], 1e-14);
    const h = randomCurve(rng(86), 'hermite', { n: 3 });
    assert.deepEqual(moveKey(h, 1, [5, 5]).keys[1], { ...h.keys[1], p: [5, 5] });
  });
  test('translateKey: p moves by d in every type; Bezier handles (points) move with it; Hermite rates and continuity stay', () => {
    const rand = rng(88), d = [3.5, -2.25];
    for (const type of TYPES) {
      const c = randomCurve(rand, type, { n: 4 }), k = c.keys[2], m = translateKey(type, k, d);
      assert.deepEqual(m.p, [k.p[0] + 3.5, k.p[1] - 2.25], type);
      assert.equal(m.continuity, k.continuity);
      if (type === 'bezier') {
        assert.deepEqual(m.in, [k.in[0] + 3.5, k.in[1] - 2.25]);
        assert.deepEqual(m.out, [k.out[0] + 3.5, k.out[1] - 2.25]);
      } else if (type === 'hermite') {
        assert.deepEqual([m.in, m.out], [k.in, k.out], 'rates are relative');
      } else assert.deepEqual(Object.keys(m).sort(), ['continuity', 'p'], `${type}: no handle fields appear`);
    }
  });
  test('translateKeys: the shape of a whole curve translated is the old shape translated (every type); other keys are shared untouched', () => {
    const rand = rng(89), d = [-7, 11];
    for (const { type, closed, label } of CASES) {
      const c = deepFreeze(randomCurve(rand, type, { n: 5, closed }));
      const all = translateKeys(c, c.keys.map((_, i) => i), d);
      for (let q = 0; q <= 40; q++) {
        const p = pointAt(c, q / 40), m = pointAt(all, q / 40);
        approx(m, [p[0] - 7, p[1] + 11], 1e-12 * sizeOf(c), `${label} u ${q / 40}`);
      }
      const some = translateKeys(c, [1, 3, 99], d);
      assert.equal(some.keys[0], c.keys[0]);
      assert.equal(some.keys[2], c.keys[2]);
      assert.deepEqual(some.keys[1], translateKey(type, c.keys[1], d));
    }
  });
  test('moveHandle: the partner follows the joint (C1 mirrored, G1 aligned with its own length, C0 free)', () => {
    const key = (continuity) => makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [1, 0], continuity: 'C1' },
      { p: [4, 0], in: [3, 0], out: [6, 0], continuity }, { p: [8, 0], in: [7, 0], out: [8, 0], continuity: 'C1' }]);
    approx(handles('bezier', moveHandle(key('C1'), 1, 'out', [4, 3]).keys[1]), [[0, -3], [0, 3]], 1e-15, 'C1');
    approx(handles('bezier', moveHandle(key('G1'), 1, 'out', [4, 3]).keys[1]), [[0, -1], [0, 3]], 1e-15, 'G1');
    approx(handles('bezier', moveHandle(key('C0'), 1, 'out', [4, 3]).keys[1]), [[-1, 0], [0, 3]], 1e-15, 'C0');
    const broken = moveHandle(key('C1'), 1, 'in', [4, 3], { breakJoint: true }).keys[1];
    assert.equal(broken.continuity, 'C0');
    approx(handles('bezier', broken), [[0, 3], [2, 0]], 1e-15, 'Alt-drag breaks the joint');
  });
  test('moveHandle works on Hermite rates through the same handle vectors', () => {
    const c = makeCurve('hermite', [{ p: [0, 0], in: [3, 0], out: [3, 0], continuity: 'C1' }, { p: [4, 0], in: [3, 0], out: [3, 0], continuity: 'C1' }]);
    const k = moveHandle(c, 1, 'out', [4, 2]).keys[1];
    approx([k.in, k.out], [[0, 6], [0, 6]], 1e-15);
  });
  test('deleteKey removes one key and keeps the others as they are', () => {
    const c = randomCurve(rng(87), 'catmull-rom', { n: 4 });
    assert.deepEqual(deleteKey(c, 1).keys, [c.keys[0], c.keys[2], c.keys[3]]);
  });
});

describe('edit: purity', () => {
  test('no edit mutates its argument', () => {
    const rand = rng(88);
    for (const type of TYPES) {
      const c = deepFreeze(randomCurve(rand, type, { n: 5 }));
      const before = JSON.stringify(c);
      insertKey(c, 0.4); split(c, 0.6); setContinuity(c, 2, 'C0'); reverse(c); deleteKey(c, 1);
      moveKey(c, 1, [0, 0]);
      if (type === 'bezier' || type === 'hermite') moveHandle(c, 2, 'in', [1, 1]);
      assert.equal(JSON.stringify(c), before, type);
    }
  });
});
