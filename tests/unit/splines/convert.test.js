// Changing a curve's kind: exact wherever the target can represent the shape (and `exact` says
// so), otherwise the least-squares closest fit (and `exact: false`).
import { test, describe } from 'node:test';
import { readFileSync } from 'node:fs';
import assert from 'node:assert/strict';
import { convert, convertSteps } from '../../../src/splines/convert.js';
import { fitRun } from '../../../src/splines/fit.js';
import { toBeziers } from '../../../src/splines/bezier.js';
import { pointAt } from '../../../src/splines/evaluate.js';
import { segmentCount } from '../../../src/splines/segments.js';
import { nearest } from '../../../src/splines/nearest.js';
import { shapeDistance } from '../../../src/splines/distance.js';
import { approx, rng, makeCurve, randomCurve, sizeOf, dist, between, CASES, TYPES } from '../helpers.js';

const positions = (c) => c.keys.map((k) => k.p);
/** Continuity labels of the joints (an open curve's end keys have no joint: their label is moot). */
const labels = (c) => c.keys.map((k) => k.continuity).filter((_, j, all) => c.closed || (j > 0 && j < all.length - 1));
/** The curve traced at n uniform u, flattened: for comparing shapes point by point. */
const trace = (c, n = 97) => Array.from({ length: n }, (_, k) => pointAt(c, k / (n - 1)));

/**
 * Squared L2 distance between two curves over their own uniform parameters, ∫ |A(v) - B(v)|^2 dv
 * (the quantity the fit minimises), by Gauss-Legendre on the merged segment breakpoints.
 */
function l2(a, b) {
  const x = [-0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831, 0.9061798459386640];
  const w = [0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891];
  const ma = segmentCount(a), mb = segmentCount(b), cuts = new Set([0, 1]);
  for (let k = 1; k < ma; k++) cuts.add(k / ma);
  for (let k = 1; k < mb; k++) cuts.add(k / mb);
  const v = [...cuts].sort((p, q) => p - q);
  let s = 0;
  for (let k = 0; k + 1 < v.length; k++) {
    const h = (v[k + 1] - v[k]) / 2;
    x.forEach((xi, q) => { const t = v[k] + h * (1 + xi); s += h * w[q] * dist(pointAt(a, t), pointAt(b, t)) ** 2; });
  }
  return s;
}

describe('convert: exact changes of basis', () => {
  test('converting to the same type returns the curve itself, exactly', () => {
    const c = randomCurve(rng(91), 'bspline', { n: 4 });
    assert.deepEqual(convert(c, 'bspline'), { curve: c, exact: true });
  });
  test('bezier <-> hermite key for key: the same curve, the same continuity labels, and back again', () => {
    const rand = rng(92);
    for (const [from, to] of [['bezier', 'hermite'], ['hermite', 'bezier']]) for (const closed of [false, true]) {
      const c = randomCurve(rand, from, { n: 6, closed });
      const r = convert(c, to);
      assert.equal(r.exact, true);
      assert.equal(r.curve.type, to);
      assert.deepEqual(labels(r.curve), labels(c));
      approx(trace(r.curve), trace(c), 1e-12, `${from} -> ${to}`);
      const back = convert(r.curve, from).curve;
      approx(back.keys.map((k) => [k.p, k.in, k.out]), c.keys.map((k) => [k.p, k.in, k.out]), 1e-12, `${from} -> ${to} -> ${from}`);
    }
  });
  test('every type converts exactly to bezier and to hermite: the curve is the same at every u', () => {
    const rand = rng(93);
    for (const { type, closed, label } of CASES) for (const to of ['bezier', 'hermite']) {
      const c = randomCurve(rand, type, { n: 5, closed }), r = convert(c, to);
      assert.equal(r.exact, true, `${label} -> ${to}`);
      approx(trace(r.curve), trace(c), { abs: 1e-12 * sizeOf(c) }, `${label} -> ${to}`);
      approx(toBeziers(r.curve), toBeziers(c), { abs: 1e-12 * sizeOf(c) }, `${label} -> ${to}: the same Bezier pieces`);
    }
  });
  test('bspline -> bezier -> bspline gives the same keys back to 1e-12, exact: true, open and closed, corners too', () => {
    const rand = rng(94);
    for (const closed of [false, true]) for (let trial = 0; trial < 8; trial++) {
      const c = randomCurve(rand, 'bspline', { n: 3 + trial, closed });
      const bez = convert(c, 'bezier').curve, back = convert(bez, 'bspline');
      assert.equal(back.exact, true, `closed=${closed} #${trial}`);
      approx(positions(back.curve), positions(c), { abs: 1e-12 * sizeOf(c) }, `closed=${closed} #${trial} keys`);
      assert.deepEqual(labels(back.curve), labels(c), `closed=${closed} #${trial} labels`);
    }
  });
  test('catmull-rom -> hermite -> catmull-rom gives the same keys back, exact: true, open and closed, corners too', () => {
    const rand = rng(95);
    for (const closed of [false, true]) for (let trial = 0; trial < 8; trial++) {
      const c = randomCurve(rand, 'catmull-rom', { n: 3 + trial, closed });
      const back = convert(convert(c, 'hermite').curve, 'catmull-rom');
      assert.equal(back.exact, true, `closed=${closed} #${trial}`);
      approx(positions(back.curve), positions(c), { abs: 1e-12 * sizeOf(c) }, `closed=${closed} #${trial} keys`);
      assert.deepEqual(labels(back.curve), labels(c), `closed=${closed} #${trial} labels`);
    }
  });
  test('a one-key curve converts exactly to every type', () => {
    for (const from of TYPES) for (const to of TYPES) {
      const r = convert(randomCurve(rng(96), from, { n: 1 }), to);
      assert.equal(r.exact, true);
      assert.equal(r.curve.type, to);
      assert.equal(r.curve.keys.length, 1);
    }
  });
  test('an unknown target type is an error', () => {
    assert.throws(() => convert(randomCurve(rng(97), 'bezier', { n: 2 }), 'nurbs'), /unknown curve type "nurbs"/);
  });
});

describe('convert: closest fits where the target cannot be exact', () => {
  const cases = [['bezier', 'bspline'], ['bezier', 'catmull-rom'], ['catmull-rom', 'bspline'], ['bspline', 'catmull-rom'], ['hermite', 'catmull-rom']];
  // The fit minimises the distance at equal parameter (v uniform over the segments of each curve),
  // not the distance between the shapes: on these scribbles (a few keys spread over the whole box)
  // the shapes differ by up to about a tenth of the size. The bound is that measured quality.
  test('report exact: false, stay near the source, and beat the naive keys (the source\'s own points)', () => {
    const rand = rng(98);
    for (const [from, to] of cases) for (const closed of [false, true]) for (let trial = 0; trial < 3; trial++) {
      const c = randomCurve(rand, from, { n: 6, closed, continuity: 'smooth' });
      const r = convert(c, to), label = `${from} -> ${to} ${closed ? 'closed' : 'open'} #${trial}`;
      assert.equal(r.exact, false, label);
      assert.equal(r.curve.type, to);
      const size = sizeOf(c);
      for (const p of trace(r.curve)) assert.ok(nearest(c, p).distance <= 0.15 * size, `${label}: strays ${nearest(c, p).distance}`);
      // The naive choice with the same number of keys: the source's key points.
      if (r.curve.keys.length === c.keys.length) {
        const naive = { ...r.curve, keys: c.keys.map((k) => ({ p: k.p, continuity: r.curve.keys[0].continuity })) };
        assert.ok(l2(r.curve, c) <= l2(naive, c), `${label}: fit ${l2(r.curve, c)} vs naive ${l2(naive, c)}`);
      }
    }
  });
  test('the fit at equal parameter is a least-squares optimum: moving any free key makes the L2 error larger', () => {
    const rand = rng(99);
    for (const [from, to] of cases) for (const closed of [false, true]) {
      const c = randomCurve(rand, from, { n: 5, closed, continuity: 'smooth' });
      // fitRun is the first try of convert(): keys as many as the target's own structure needs.
      const m = segmentCount(c), n = closed ? m : to === 'catmull-rom' ? m + 1 : m - 1;
      const fit = { type: to, closed, keys: fitRun(to, toBeziers(c), n, closed).points.map((p) => ({ p, continuity: to === 'bspline' ? 'C2' : 'C1' })) };
      const base = l2(fit, c);
      for (let k = 0; k < 6; k++) {
        // Open runs fix their end keys at the source's ends; every other key is free.
        const j = closed ? Math.floor(rand() * n) : 1 + Math.floor(rand() * (n - 2));
        const d = [between(rand, -1, 1), between(rand, -1, 1)];
        const moved = { ...fit, keys: fit.keys.map((key, i) => (i === j ? { ...key, p: [key.p[0] + d[0], key.p[1] + d[1]] } : key)) };
        assert.ok(l2(moved, c) >= base * (1 - 1e-12), `${from} -> ${to} ${closed}: key ${j} moved lowers ${base} to ${l2(moved, c)}`);
      }
    }
  });
  test('a single Bezier arch as a B-spline: the shape is kept within 1% of its size, ends exact', () => {
    const [A, B, C, D] = [[0, 0], [10, 30], [40, 30], [50, 0]];
    const c = makeCurve('bezier', [{ p: A, in: A, out: B, continuity: 'C1' }, { p: D, in: C, out: D, continuity: 'C1' }]);
    const r = convert(c, 'bspline');
    assert.equal(r.exact, false);
    approx(pointAt(r.curve, 0), A, 1e-12, 'starts at A');
    approx(pointAt(r.curve, 1), D, 1e-12, 'ends at D');
    for (let k = 0; k <= 100; k++) {
      assert.ok(nearest(c, pointAt(r.curve, k / 100)).distance < 0.01 * sizeOf(c), `fit to source at v=${k / 100}`);
      assert.ok(nearest(r.curve, pointAt(c, k / 100)).distance < 0.01 * sizeOf(c), `source to fit at u=${k / 100}`);
    }
    assert.ok(r.curve.keys.length <= 12, `a modest number of keys (${r.curve.keys.length})`);
  });

  test('regression: a Hermite S-curve converted to B-spline keeps its shape (it once moved by a fifth of its size)', () => {
    const keys = [[[0, 0], [300, 0]], [[100, 100], [0, 300]], [[200, 200], [300, 0]], [[300, 300], [0, 0]]].map(([p, r]) => ({ p, in: r, out: r, continuity: 'C1' }));
    const c = makeCurve('hermite', keys);
    const r = convert(c, 'bspline').curve;
    let worst = 0;
    for (let k = 0; k <= 200; k++) worst = Math.max(worst, nearest(r, pointAt(c, k / 200)).distance, nearest(c, pointAt(r, k / 200)).distance);
    assert.ok(worst < 0.015 * sizeOf(c), `shape distance ${worst} of size ${sizeOf(c)}`);
  });
});

describe('convert: corners survive', () => {
  const corner = () => makeCurve('bezier', [
    { p: [0, 0], in: [0, 0], out: [10, 10], continuity: 'C1' },
    { p: [40, 0], in: [30, 10], out: [50, 10], continuity: 'C0' },
    { p: [80, 0], in: [70, 10], out: [80, 0], continuity: 'C1' }]);
  test('a bezier corner becomes a C0 key exactly at the corner, in every type', () => {
    for (const to of ['bspline', 'catmull-rom', 'hermite']) {
      const r = convert(corner(), to).curve;
      const at = r.keys.findIndex((k) => k.continuity === 'C0');
      assert.ok(at > 0, `${to}: has a C0 key`);
      approx(r.keys[at].p, [40, 0], 1e-12, `${to}: at the corner`);
      approx(nearest(r, [40, 0]).distance, 0, 1e-9, `${to}: passes through the corner`);
    }
  });
  test('regression: a B-spline or Catmull-Rom C0 key is a C0 key of the bezier and hermite it converts to', () => {
    const rand = rng(100);
    for (const from of ['bspline', 'catmull-rom']) for (const to of ['bezier', 'hermite']) for (const closed of [false, true]) {
      const c = randomCurve(rand, from, { n: 6, closed, continuity: 'smooth' });
      const keys = c.keys.map((k, j) => (j === 2 ? { ...k, continuity: 'C0' } : k));
      const r = convert({ ...c, keys }, to).curve;
      const at = r.keys.findIndex((k) => dist(k.p, keys[2].p) < 1e-9 * sizeOf(c));
      assert.ok(at >= 0, `${from} -> ${to} ${closed}: a key at the corner`);
      assert.equal(r.keys[at].continuity, 'C0', `${from} -> ${to} ${closed}: the corner is labelled C0`);
    }
  });
  test('corners survive a round trip through bezier, and the smooth keys stay smooth', () => {
    const rand = rng(101);
    for (const type of ['bspline', 'catmull-rom']) for (const closed of [false, true]) {
      const c = randomCurve(rand, type, { n: 7, closed });
      const back = convert(convert(c, 'bezier').curve, type).curve;
      assert.deepEqual(labels(back), labels(c), `${type} ${closed}`);
    }
  });
});

describe('convert: closed curves keep their start', () => {
  test('regression: a closed curve converted with corners keeps key 0 first (not rotated to its first corner)', () => {
    const rand = rng(102);
    for (const type of ['bspline', 'catmull-rom']) {
      const c = randomCurve(rand, type, { n: 6, closed: true, continuity: 'smooth' });
      const keys = c.keys.map((k, j) => (j === 3 ? { ...k, continuity: 'C0' } : k));
      const curve = { ...c, keys };
      const back = convert(convert(curve, 'bezier').curve, type).curve;
      approx(positions(back), positions(curve), { abs: 1e-12 * sizeOf(c) }, type);
      approx(trace(back), trace(curve), { abs: 1e-12 * sizeOf(c) }, `${type}: the same P(u)`);
    }
  });
});

describe('convert: repeated conversions do not grow the curve', () => {
  // The cat of examples/welcome.json (16 Bezier keys, closed, 7 corners), as it was when this was measured.
  const CAT = [[[248,92],[242.87,106.095],[258.324,106.745],"C0"],[[298,142],[288.101,132.101],[307.903,140.608],"C0"],[[330,136],[316,136],[344,136],"C1"],[[362,142],[352.097,140.608],[371.899,132.101],"C0"],[[412,92],[401.676,106.745],[417.13,106.095],"C0"],[[424,160],[419.341,142.613],[429.694,181.25],"G1"],[[438,228],[438,208],[438,248],"C1"],[[396,276],[414.126,267.548],[408.679,303.189],"C0"],[[440,378],[440,333],[440,423],"C1"],[[398,440],[428,440],[376,440],"G1"],[[330,435],[345.455,439.141],[314.545,439.141],"C0"],[[262,440],[284,440],[232,440],"G1"],[[220,378],[220,423],[220,333],"C1"],[[264,276],[251.321,303.189],[245.874,267.548],"C0"],[[222,228],[222,248],[222,208],"C1"],[[236,160],[230.306,181.25],[240.659,142.613],"G1"]];
  const cat = () => makeCurve('bezier', CAT.map(([p, i, o, continuity]) => ({ p, in: i, out: o, continuity })), { closed: true });
  /** Sampled Hausdorff distance between two curves. */
  const moved = (a, b, n = 400) => {
    let e = 0;
    for (let k = 0; k <= n; k++) e = Math.max(e, nearest(b, pointAt(a, k / n)).distance, nearest(a, pointAt(b, k / n)).distance);
    return e;
  };
  test('without the memory of a conversion (a reloaded document): ten conversions alternating B-spline and Catmull-Rom keep the cat under 2x its keys, and stop changing (16 -> 612 before)', () => {
    for (const order of [['bspline', 'catmull-rom'], ['catmull-rom', 'bspline']]) {
      const start = cat(), counts = [];
      let c = start;
      // structuredClone: a fresh document every step, as after a reload, so the fits decide.
      for (let k = 0; k < 10; k++) { c = convert(structuredClone(c), order[k % 2]).curve; counts.push(c.keys.length); }
      assert.ok(Math.max(...counts) <= 2 * start.keys.length, `${order}: ${counts}`);
      assert.ok(counts.slice(4).every((n) => n === counts[4]), `${order}: settled after four: ${counts}`);
      // The 1% promise holds for each step; ten steps drift to a little more (measured 1.1% and 1.4%).
      assert.ok(moved(start, c) <= 0.015 * sizeOf(start), `${order}: moved ${moved(start, c)} of ${sizeOf(start)}`);
    }
  });
  test('regression: the first B-spline fit of the cat keeps within 2x its keys (it had 45 for 16) and within 1% of its size', () => {
    const start = cat(), r = convert(start, 'bspline');
    assert.ok(r.curve.keys.length <= 32, `${r.curve.keys.length} keys`);
    assert.ok(moved(start, r.curve) <= 0.01 * sizeOf(start), `moved ${moved(start, r.curve)}`);
  });
  test('Bezier -> Catmull-Rom -> Bezier: one key per joint back, nothing doubled (it doubled), the shape within 1%', () => {
    const start = cat(), cr = convert(start, 'catmull-rom').curve, back = convert(structuredClone(cr), 'bezier');
    assert.equal(back.exact, true);
    assert.equal(back.curve.keys.length, cr.keys.length);
    assert.ok(cr.keys.length <= 1.25 * start.keys.length, `${cr.keys.length} keys`);
    assert.ok(moved(start, cr) <= 0.01 * sizeOf(start));
  });
  test('without the memory: on seeded smooth curves, ten alternating conversions never grow past 1.5x the count after the first two', () => {
    const rand = rng(110);
    for (const [a, b] of [['catmull-rom', 'bspline'], ['bezier', 'catmull-rom'], ['bspline', 'catmull-rom']]) for (const closed of [false, true]) {
      const c0 = randomCurve(rand, a, { n: 6, closed, continuity: 'smooth' }), counts = [];
      let c = c0;
      for (let k = 0; k < 10; k++) { c = convert(structuredClone(c), k % 2 ? a : b).curve; counts.push(c.keys.length); }
      assert.ok(Math.max(...counts) <= 1.5 * Math.max(counts[0], counts[1]), `${a} <-> ${b} ${closed}: ${counts}`);
    }
  });
});

describe('convert: A -> B -> A gives A back (issue 7, defect 5)', () => {
  const WELCOME = (name) => JSON.parse(readFileSync(new URL('../../../examples/welcome.json', import.meta.url), 'utf8')).curves.find((c) => c.name === name);
  const CAT = () => WELCOME('Cat');
  const BODY = () => JSON.parse(readFileSync(new URL('../../../examples/cat.json', import.meta.url), 'utf8')).curves.find((c) => c.name === 'Body');
  // y = 40 sin(x / 40) through 7 keys, handles along the tangent a third of the way (G1 and C1).
  const WAVE = makeCurve('bezier', Array.from({ length: 7 }, (_, j) => {
    const x = 60 * j, y = 40 * Math.sin(x / 40), d = [20, 20 * Math.cos(x / 40)];
    return { p: [x, y], in: [x - d[0], y - d[1]], out: [x + d[0], y + d[1]], continuity: 'C1' };
  }));
  const SHAPES = [['the welcome cat', CAT()], ['the cat body', BODY()],
    ['an open wave', WAVE], ['the welcome tail', WELCOME('Tail')], ['the welcome cloud', WELCOME('Cloud')]];
  /** Sampled Hausdorff distance. */
  const moved = (a, b, n = 200) => {
    let e = 0;
    for (let k = 0; k <= n; k++) e = Math.max(e, nearest(b, pointAt(a, k / n)).distance, nearest(a, pointAt(b, k / n)).distance);
    return e;
  };
  // Each shape in each type: converted there, then cloned, so that it is a curve of its own kind
  // with no memory of where it came from.
  const asType = (c, type) => structuredClone(type === c.type ? c : convert(c, type).curve);
  test('all 12 ordered pairs of the four types: A -> B -> A returns A\'s keys, and exact says whether B was exact', () => {
    for (const [name, shape] of SHAPES) for (const A of TYPES) {
      const a = asType(shape, A);
      for (const B of TYPES) {
        if (B === A) continue;
        const b = convert(a, B), back = convert(b.curve, A);
        assert.equal(back.curve.type, A);
        assert.deepEqual(back.curve.keys, a.keys, `${name}: ${A} -> ${B} -> ${A}`);
        assert.ok(back.curve.keys.length <= a.keys.length);
        assert.equal(back.exact, b.exact, `${name}: ${A} -> ${B} -> ${A} exactness`);
        assert.ok(b.exact || moved(a, b.curve) <= 0.01 * sizeOf(a), `${name}: ${A} -> ${B} within 1% of the size: ${moved(a, b.curve) / sizeOf(a)}`);
      }
    }
  });
  test('ten alternating conversions: A\'s keys on every return, B\'s count never grows past the first conversion, the shape within 1% of its size', () => {
    // The cat, the body and the wave (the tail and the cloud have the 12 pairs above).
    for (const [name, shape] of SHAPES.slice(0, 3)) for (const A of TYPES) for (const B of TYPES) {
      if (B === A) continue;
      const a = asType(shape, A);
      let c = a, first = null;
      for (let k = 0; k < 10; k++) {
        c = convert(c, k % 2 ? A : B).curve;
        first ??= c.keys.length;
        // A's side: A's own keys. B's side: never more than the first conversion gave.
        const limit = k % 2 ? a.keys.length : first;
        assert.ok(c.keys.length <= limit && c.keys.length <= Math.max(1.5 * a.keys.length, first), `${name}: ${A} <-> ${B} step ${k}: ${c.keys.length} keys from ${a.keys.length}`);
        assert.ok(moved(a, c, 100) <= 0.01 * sizeOf(a), `${name}: ${A} <-> ${B} step ${k}: moved ${moved(a, c, 100)}`);
      }
      assert.deepEqual(c.keys, a.keys, `${name}: ${A} <-> ${B}: back to A after ten`);
    }
  });
  test('an edit forgets: B edited, then converted to A, is a conversion of the edited keys, not the old A', () => {
    const a = asType(CAT(), 'bezier'), b = convert(a, 'bspline').curve;
    const edited = { ...b, keys: b.keys.map((k, j) => (j === 2 ? { ...k, p: [k.p[0] + 5, k.p[1]] } : k)) };
    const back = convert(edited, 'bezier');
    assert.equal(back.restored, undefined);
    assert.equal(back.exact, true, 'B-spline to Bezier is exact');
    assert.ok(moved(edited, back.curve) <= 1e-9 * sizeOf(a));
    // A rename or a restyle is not an edit of the keys: the memory holds.
    assert.deepEqual(convert({ ...b, name: 'renamed' }, 'bezier').curve.keys, a.keys);
  });
});

describe('convert: B-spline corners in Bezier form (issue 7, defect 5)', () => {
  // Why the cat goes 28 <-> 46 keys after a reload: a C0 B-spline key is a control point taken
  // three times in a uniform B-spline (segments.js), so next to it lie two real pieces, straight
  // stubs from the corner a sixth of the way towards the neighbouring control points, with a
  // joint between each stub and its neighbour where the curve is C2 but not one cubic. An exact
  // Bezier form keeps them: n keys with k corners give n + 2k Bezier keys on a closed curve.
  test('a closed B-spline of n keys with k corners is n + 2k exact Bezier keys; each stub is straight from the corner', () => {
    const rand = rng(120);
    for (let trial = 0; trial < 6; trial++) {
      const c = randomCurve(rand, 'bspline', { n: 7, closed: true, continuity: 'C2' });
      const corners = [1, 4, ...(trial % 2 ? [5] : [])];
      const curve = { ...c, keys: c.keys.map((k, j) => (corners.includes(j) ? { ...k, continuity: 'C0' } : k)) };
      const bz = convert(structuredClone(curve), 'bezier');
      assert.equal(bz.exact, true);
      assert.equal(bz.curve.keys.length, 7 + 2 * corners.length, `trial ${trial}`);
      for (const j of corners) {
        const K = curve.keys[j].p, at = bz.curve.keys.findIndex((k) => dist(k.p, K) <= 1e-12 * sizeOf(curve));
        assert.ok(at >= 0, `corner ${j} is a Bezier key`);
        const n = bz.curve.keys.length, next = bz.curve.keys[(at + 1) % n].p, prev = bz.curve.keys[(at - 1 + n) % n].p;
        approx(next, [K[0] + (curve.keys[(j + 1) % 7].p[0] - K[0]) / 6, K[1] + (curve.keys[(j + 1) % 7].p[1] - K[1]) / 6], 1e-12 * sizeOf(curve), 'stub after');
        approx(prev, [K[0] + (curve.keys[(j + 6) % 7].p[0] - K[0]) / 6, K[1] + (curve.keys[(j + 6) % 7].p[1] - K[1]) / 6], 1e-12 * sizeOf(curve), 'stub before');
      }
    }
  });
  test('without the memory, ten alternating Bezier / B-spline conversions of the welcome cat stay within 1.5x its 16 keys and 1% of its size', { todo: 'open: 28 <-> 46 keys; needs B-spline fits whose corner stubs merge with their neighbours (see the report of issue 7, defect 5)' }, () => {
    const start = JSON.parse(readFileSync(new URL('../../../examples/welcome.json', import.meta.url), 'utf8')).curves.find((c) => c.name === 'Cat');
    let c = start;
    for (let k = 0; k < 10; k++) {
      c = convert(structuredClone(c), k % 2 ? 'bezier' : 'bspline').curve;
      assert.ok(c.keys.length <= 1.5 * start.keys.length, `step ${k}: ${c.keys.length} keys`);
      assert.ok(shapeDistance(start, c) <= 0.01 * sizeOf(start), `step ${k}: moved ${shapeDistance(start, c)}`);
    }
  });
});

describe('convertSteps: the same conversion in steps, for progress and cancel', () => {
  // A long wavy Bezier with a corner every 50 keys: several runs, one of them over 64 pieces.
  const long = () => makeCurve('bezier', Array.from({ length: 400 }, (_, j) => {
    const x = 10 * j, y = 20 * Math.sin(j / 5), d = [3, 1.2 * Math.cos(j / 5)];
    const corner = j % 50 === 0;
    return { p: [x, y], in: corner ? [x - 2, y + 4] : [x - d[0], y - d[1]], out: [x + d[0], y + d[1]], continuity: corner ? 'C0' : 'C1' };
  }));
  test('yields rising fractions in [0, 1) and returns what convert returns', () => {
    for (const type of ['bspline', 'catmull-rom']) {
      const c = long(), steps = convertSteps(structuredClone(c), type), seen = [];
      let s;
      while (!(s = steps.next()).done) seen.push(s.value);
      assert.ok(seen.length >= 3, `${type}: ${seen.length} steps`);
      assert.ok(seen.every((v, k) => v >= 0 && v < 1 && (k === 0 || v >= seen[k - 1])), `${type}: ${seen}`);
      assert.deepEqual(s.value.curve.keys, convert(structuredClone(c), type).curve.keys, type);
      assert.equal(s.value.exact, false);
    }
  });
  test('a cancelled conversion leaves nothing behind; an unknown type fails at the first step', () => {
    const c = long(), steps = convertSteps(c, 'bspline');
    steps.next();
    steps.return();
    assert.equal(convert(c, 'bspline').restored, undefined);
    assert.throws(() => convertSteps(c, 'nurbs').next(), /unknown curve type "nurbs"/);
  });
});

