// Tests written against mutations of the code that the rest of the suite let pass (issue 7, "Tests
// that would catch a broken editor"): each test names the mutation it catches.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { setContinuity, handles, pointAt, toBeziers, segmentsOfKey, segmentCount } from '../../../src/splines/index.js';
import { fitShape } from '../../../src/splines/fitshape.js';
import { approx, rng, randomCurve, CASES, between } from '../helpers.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];
const len = (a) => Math.hypot(a[0], a[1]);

// A corner made by three clicks: every handle of zero length (Bezier: in = out = p).
const clicked = (type, pts) => ({
  id: 'c', name: 'c', type, closed: false, hidden: false, style: { stroke: '#000000', fill: 'none', width: 1 },
  keys: pts.map((p) => (type === 'bezier' ? { p, in: p, out: p, continuity: 'C0' } : { p, in: [0, 0], out: [0, 0], continuity: 'C0' })),
});

// Mutation: setContinuity skips smoothHandles (a clicked corner made G1 or C1 keeps zero handles).
for (const type of ['bezier', 'hermite']) for (const c of ['G1', 'C1']) {
  test(`mutation smoothHandles: a clicked ${type} corner made ${c} gets handles along the neighbours' chord, a third of the way to each`, () => {
    const P = [[0, 0], [30, 0], [60, 40]];
    const out = setContinuity(clicked(type, P), 1, c);
    const [hIn, hOut] = handles(type, out.keys[1]);
    // handles() gives Bezier handle vectors (Hermite rates are 3x them).
    assert.ok(len(hIn) > 1 && len(hOut) > 1, `handles pulled out: in ${hIn}, out ${hOut}`);
    const chord = sub(P[2], P[0]);
    approx(cross(hOut, chord) / (len(hOut) * len(chord)), 0, 1e-12, 'out along the chord');
    assert.ok(dot(hOut, chord) > 0, 'out points towards the next key');
    approx(cross(hIn, hOut) / (len(hIn) * len(hOut)), 0, 1e-12, 'in and out collinear');
    assert.ok(dot(hIn, hOut) < 0, 'in points back');
    if (c === 'G1') {
      approx(len(hIn), len(sub(P[0], P[1])) / 3, 1e-12, 'in: a third of the way to the previous key');
      approx(len(hOut), len(sub(P[2], P[1])) / 3, 1e-12, 'out: a third of the way to the next key');
    } else approx(len(hIn), len(hOut), 1e-12, 'C1: equal lengths');
    assert.equal(out.keys[1].continuity, c);
  });
}

// Mutation: fitShape without its parameter correction (the Newton steps on each sample's v).
for (const type of ['bspline', 'catmull-rom']) {
  test(`mutation fitShape parameter correction: a ${type} fit of samples at an uneven parameter comes at least twice as close with the correction`, () => {
    const continuity = type === 'bspline' ? 'C2' : 'C1';
    const src = { type, closed: false, keys: [[0, 0], [40, 60], [100, 70], [150, 10], [200, 40], [260, 0]].map((p) => ({ p, continuity })) };
    const N = 80;
    // The source's own parameter, warped: the samples run ahead and behind an even spread.
    const samples = Array.from({ length: N }, (_, i) => { const s = i / (N - 1); return pointAt(src, s + 0.03 * Math.sin(2 * Math.PI * s)); });
    const plain = fitShape(type, samples, 6, false, { iterations: 0 });
    const corrected = fitShape(type, samples, 6, false);
    assert.ok(corrected.deviation < 0.5 * plain.deviation, `corrected ${corrected.deviation} vs uncorrected ${plain.deviation}`);
    // The deviation reported is the largest distance from a sample to the fit (checked by a dense scan).
    const fit = { type, closed: false, keys: corrected.points.map((p) => ({ p, continuity })) };
    const dense = Array.from({ length: 2001 }, (_, i) => pointAt(fit, i / 2000));
    const toChord = (s, a, b) => {
      const ab = sub(b, a), t = Math.max(0, Math.min(1, dot(sub(s, a), ab) / (dot(ab, ab) || 1)));
      return len(sub(s, [a[0] + t * ab[0], a[1] + t * ab[1]]));
    };
    const worst = Math.max(...samples.map((s) => { let m = Infinity; for (let i = 1; i < dense.length; i++) m = Math.min(m, toChord(s, dense[i - 1], dense[i])); return m; }));
    approx(corrected.deviation, worst, { abs: 0.01 }, 'deviation');
  });
}

// Mutation: fitShape without its smoothing term (w = 0): more keys than samples leave the normal
// equations singular and the keys ripple far off the samples.
for (const type of ['bspline', 'catmull-rom']) {
  test(`mutation fitShape smoothing: 12 ${type} keys fitted to 6 samples of a gentle zigzag stay in order and near the samples`, () => {
    const samples = Array.from({ length: 6 }, (_, i) => [i * 20, (i % 2) * 5]);
    const { points, deviation } = fitShape(type, samples, 12, false);
    assert.ok(deviation < 0.1, `deviation ${deviation}`);
    for (let j = 1; j < points.length; j++) assert.ok(points[j][0] > points[j - 1][0], `keys in order along x: ${points[j - 1][0]} then ${points[j][0]}`);
    for (const p of points) assert.ok(p[1] > -2 && p[1] < 7, `key ${p} within the zigzag's band`);
    for (let j = 1; j < points.length - 1; j++) {
      const d2 = len([points[j - 1][0] - 2 * points[j][0] + points[j + 1][0], points[j - 1][1] - 2 * points[j][1] + points[j + 1][1]]);
      assert.ok(d2 < 15, `second difference at key ${j}: ${d2}`);
    }
  });
}

// Mutation: segmentsOfKey leaves out a segment that reads key j (a drag redraws too few segments,
// leaving a stale piece of the curve on the cached scene). By definition: move key j (and its
// handles) and every segment whose Bezier changed must be in the list; and the list has no extra.
test('mutation segmentsOfKey: exactly the segments whose geometry changes when key j moves, every type, open and closed', () => {
  const rand = rng(7);
  for (const { type, closed, label } of CASES) for (let trial = 0; trial < 4; trial++) {
    const curve = randomCurve(rand, type, { n: 3 + trial * 2, closed });
    const before = toBeziers(curve);
    for (let j = 0; j < curve.keys.length; j++) {
      const d = [between(rand, 5, 20), between(rand, -20, -5)];
      const k = curve.keys[j];
      const moved = { ...k, p: [k.p[0] + d[0], k.p[1] + d[1]] };
      if (type === 'bezier') { moved.in = [k.in[0] + d[0], k.in[1] + d[1]]; moved.out = [k.out[0] + d[0], k.out[1] + d[1]]; }
      const after = toBeziers({ ...curve, keys: curve.keys.map((x, i) => (i === j ? moved : x)) });
      assert.equal(after.length, segmentCount(curve));
      const changed = [];
      after.forEach((b, s) => { if (b.some((pt, q) => pt[0] !== before[s][q][0] || pt[1] !== before[s][q][1])) changed.push(s); });
      assert.deepEqual(segmentsOfKey(curve, j), changed, `${label}, ${curve.keys.length} keys, key ${j}`);
    }
  }
});
