// Node operations (src/doc/pathops.js over src/splines/topology.js), checked against definitions:
// the Bernstein form of a cubic, dense brute-force distances, and restore() for validity.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createDocument, makeCurve } from '../../../src/doc/document.js';
import { restore } from '../../../src/doc/restore.js';
import { insertKey, pointAt, segmentBezier, segmentCount, handles, classify } from '../../../src/splines/index.js';
import { breakAt, joinEnds, deleteKeepingShape, bendSegment } from '../../../src/doc/pathops.js';
import * as topo from '../../../src/splines/topology.js';

const docOf = (...specs) => specs.reduce((d, s) => ({ ...d, curves: [...d.curves, makeCurve(d, s)] }), createDocument());
const bez = (keys, closed = false) => ({ type: 'bezier', closed, keys });
const wave = bez([
  { p: [0, 0], in: [-10, 5], out: [30, -40], continuity: 'C0' },
  { p: [100, 0], in: [70, -30], out: [130, 30], continuity: 'C1' },
  { p: [200, 50], in: [180, 80], out: [220, 20], continuity: 'G1' },
  { p: [300, 0], in: [280, 40], out: [320, -40], continuity: 'C0' },
]);
const bernstein = ([A, B, C, D], t) => {
  const s = 1 - t;
  return [0, 1].map((c) => s * s * s * A[c] + 3 * s * s * t * B[c] + 3 * s * t * t * C[c] + t * t * t * D[c]);
};
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
// Brute force: the largest distance from dense samples of one curve to a dense polyline of the other.
function bruteDistance(a, b, n = 2000) {
  const pb = Array.from({ length: n + 1 }, (_, k) => pointAt(b, k / n));
  let d = 0;
  for (let k = 0; k <= 400; k++) {
    const p = pointAt(a, k / 400);
    let best = Infinity;
    for (let j = 0; j < n; j++) {
      const q = pb[j], r = pb[j + 1], ex = r[0] - q[0], ey = r[1] - q[1], L = ex * ex + ey * ey;
      const s = L ? Math.max(0, Math.min(1, ((p[0] - q[0]) * ex + (p[1] - q[1]) * ey) / L)) : 0;
      best = Math.min(best, Math.hypot(q[0] + s * ex - p[0], q[1] + s * ey - p[1]));
    }
    d = Math.max(d, best);
  }
  return d;
}

test('breaking an open curve at a key gives two curves sharing that key, and joining them gives the curve back exactly', () => {
  const doc = docOf(wave);
  const id = doc.curves[0].id;
  const b = breakAt(doc, id, 2);
  assert.equal(b.doc.curves.length, 2);
  const [l, r] = b.doc.curves;
  assert.deepEqual(l.keys, doc.curves[0].keys.slice(0, 3));
  assert.deepEqual(r.keys, doc.curves[0].keys.slice(2));
  assert.notEqual(r.id, id);
  assert.deepEqual(restore(b.doc), b.doc);
  const j = joinEnds(b.doc, l.id, 'end', r.id, 'start');
  assert.equal(j.merged, true);
  assert.deepEqual(j.doc.curves, doc.curves);
  // Chosen the other way round (b's end to a's start, both reversed), the shape is the same.
  const j2 = joinEnds(b.doc, r.id, 'start', l.id, 'end');
  const c2 = j2.doc.curves[0];
  for (let k = 0; k <= 30; k++) assert.ok(dist(pointAt(c2, k / 30), pointAt(doc.curves[0], 1 - k / 30)) < 1e-12);
});

test('breaking a closed curve opens it at the key (both ends), and joining its ends closes it again', () => {
  const doc = docOf({ ...wave, closed: true });
  const id = doc.curves[0].id, before = doc.curves[0];
  const b = breakAt(doc, id, 1);
  const c = b.doc.curves[0];
  assert.equal(c.closed, false);
  assert.equal(c.keys.length, 5);
  assert.deepEqual(c.keys[0], before.keys[1]);
  assert.deepEqual(c.keys[4], before.keys[1]);
  // The same points: the opened curve from key 1 round to key 1.
  for (let k = 0; k <= 40; k++) {
    const u = k / 40;
    assert.ok(dist(pointAt(c, u), pointAt(before, (u + 1 / 4) % 1)) < 1e-12);
  }
  const j = joinEnds(b.doc, id, 'start', id, 'end');
  assert.equal(j.merged, true);
  const back = j.doc.curves[0];
  assert.equal(back.closed, true);
  assert.deepEqual([...back.keys.slice(3), ...back.keys.slice(0, 3)], before.keys);
});

test('joining ends that do not meet adds a segment between them; ends of another type are converted', () => {
  const doc = docOf(bez([[0, 0], [10, 0]]), bez([[50, 0], [60, 10]]), { type: 'catmull-rom', keys: [[100, 0], [110, 5], [120, 0]] });
  const [a, b, cr] = doc.curves.map((c) => c.id);
  const j = joinEnds(doc, a, 'end', b, 'end');
  assert.equal(j.merged, false);
  const c = j.doc.curves[0];
  assert.deepEqual(c.keys.map((k) => k.p), [[0, 0], [10, 0], [60, 10], [50, 0]]);
  assert.equal(j.doc.curves.length, 2);
  const k = joinEnds(doc, a, 'start', cr, 'start');
  assert.equal(k.converted, true);
  assert.equal(k.doc.curves.find((x) => x.id === a).type, 'bezier');
  assert.deepEqual(restore(k.doc), k.doc);
  assert.throws(() => joinEnds(doc, a, 'end', a, 'end'), /both ends/);
  assert.throws(() => joinEnds(doc, a, 'middle', b, 'end'), /"start" or "end"/);
});

test('closing a Hermite curve across a gap gives its end rates (no cusp under a smooth label)', () => {
  const doc = docOf({ type: 'hermite', keys: [{ p: [0, 0], out: [30, 0] }, { p: [50, 50], in: [0, 30], out: [0, 30] }, { p: [0, 80], in: [-30, 0] }] });
  const j = joinEnds(doc, doc.curves[0].id, 'end', doc.curves[0].id, 'start');
  const c = j.doc.curves[0];
  assert.equal(c.closed, true);
  assert.equal(j.merged, false);
  assert.notDeepEqual(c.keys[0].in, [0, 0]);
});

test('bending moves B(t) by exactly delta, keeps the ends, and the smooth neighbours keep their labels', () => {
  const doc = docOf(wave);
  const id = doc.curves[0].id;
  for (const [i, t] of [[0, 0.3], [1, 0.5], [1, 0.9], [2, 0.12]]) {
    const delta = [7.5, -12.25];
    const before = segmentBezier(doc.curves[0], i);
    const after = bendSegment(doc, id, i, t, delta).doc.curves[0];
    const seg = segmentBezier(after, i);
    const p0 = bernstein(before, t), p1 = bernstein(seg, t);
    assert.ok(Math.abs(p1[0] - p0[0] - delta[0]) < 1e-12 && Math.abs(p1[1] - p0[1] - delta[1]) < 1e-12, `segment ${i} at ${t}`);
    assert.deepEqual(seg[0], before[0]);
    assert.deepEqual(seg[3], before[3]);
    after.keys.forEach((k, j) => {
      if (j === 0 || j === after.keys.length - 1 || k.continuity === 'C0') return;
      const [hIn, hOut] = handles('bezier', k);
      const c = classify(hIn, hOut, 1e-9, 1e-9);
      assert.ok(k.continuity === 'C1' ? c === 'C1' : c === 'C1' || c === 'G1', `key ${j} ${k.continuity} is ${c}`);
    });
  }
  assert.throws(() => bendSegment(doc, id, 0, 0, [1, 1]), /between its ends/);
});

test('bending Hermite, B-spline and Catmull-Rom segments moves the point by exactly delta', () => {
  const pts = [[0, 0], [50, 80], [120, -20], [200, 40], [260, 0]];
  for (const spec of [{ type: 'hermite', keys: pts.map((p) => ({ p, in: [60, 10], out: [60, 10] })) },
    { type: 'bspline', keys: pts }, { type: 'catmull-rom', keys: pts }, { type: 'bspline', keys: pts, closed: true }]) {
    const doc = docOf(spec);
    const c0 = doc.curves[0], m = segmentCount(c0);
    for (let i = 0; i < m; i++) {
      const t = 0.37, delta = [-4, 9];
      const c1 = bendSegment(doc, c0.id, i, t, delta).doc.curves[0];
      const p0 = pointAt(c0, (i + t) / m), p1 = pointAt(c1, (i + t) / m);
      assert.ok(dist([p1[0] - p0[0], p1[1] - p0[1]], delta) < 1e-12, `${spec.type} segment ${i}`);
    }
  }
});

test('bending by the least-norm rule: the control points move along delta with weights b_j / (b1^2 + b2^2)', () => {
  const c = makeCurve(createDocument(), bez([{ p: [0, 0], out: [10, 20] }, { p: [100, 0], in: [90, 20] }]));
  const t = 0.25, d = [3, 4];
  const out = topo.bendSegment(c, 0, t, d).curve;
  const b1 = 3 * 0.75 * 0.75 * 0.25, b2 = 3 * 0.75 * 0.25 * 0.25, q = b1 * b1 + b2 * b2;
  assert.ok(dist(out.keys[0].out, [10 + 3 * b1 / q, 20 + 4 * b1 / q]) < 1e-12);
  assert.ok(dist(out.keys[1].in, [90 + 3 * b2 / q, 20 + 4 * b2 / q]) < 1e-12);
});

test('deleting the key that subdivision inserted gives the original curve back (1e-9)', () => {
  const doc = docOf(wave);
  const original = doc.curves[0];
  for (const u of [0.1, 0.45, 0.8]) {
    const { curve, index } = insertKey(original, u);
    const d = { ...doc, curves: [curve] };
    const r = deleteKeepingShape(d, curve.id, [index]);
    const back = r.doc.curves[0];
    assert.equal(back.keys.length, original.keys.length);
    back.keys.forEach((k, j) => {
      for (const f of ['p', 'in', 'out']) assert.ok(dist(k[f], original.keys[j][f]) < 1e-9, `u ${u} key ${j} ${f}: ${k[f]} vs ${original.keys[j][f]}`);
      assert.equal(k.continuity, original.keys[j].continuity);
    });
    assert.ok(r.deviation < 1e-9);
    assert.ok(bruteDistance(back, original) < 1e-9);
  }
  // Two keys inserted into the same segment, both deleted at once.
  let c = insertKey(original, 0.1).curve;
  const i1 = 1;
  c = insertKey(c, 0.1 * (4 / 5) + 0.05).curve;
  const r = deleteKeepingShape({ ...doc, curves: [c] }, c.id, [i1, i1 + 1]);
  assert.ok(bruteDistance(r.doc.curves[0], original) < 1e-9);
});

test('deleting a real key keeps the shape close: the reported deviation matches brute force and is small', () => {
  // A gentle arc sampled with 5 keys (smooth): deleting the middle one should barely move it.
  const R = 100, keys = [];
  for (let j = 0; j <= 4; j++) {
    const a = (Math.PI / 2) * j / 4, k = (4 / 3) * Math.tan(Math.PI / 32) * R;
    const p = [R * Math.cos(a), R * Math.sin(a)], tan = [-Math.sin(a), Math.cos(a)];
    keys.push({ p, in: [p[0] - k * tan[0], p[1] - k * tan[1]], out: [p[0] + k * tan[0], p[1] + k * tan[1]], continuity: 'C1' });
  }
  const doc = docOf(bez(keys));
  const r = deleteKeepingShape(doc, doc.curves[0].id, [2]);
  const brute = Math.max(bruteDistance(r.doc.curves[0], doc.curves[0]), bruteDistance(doc.curves[0], r.doc.curves[0]));
  assert.ok(brute < 0.05, `brute ${brute}`);
  assert.ok(Math.abs(r.deviation - brute) < 0.01, `reported ${r.deviation} brute ${brute}`);
  // The kept smooth neighbours keep their tangent directions (the span's ends are tangent-fixed).
  const k1 = r.doc.curves[0].keys[1], o1 = doc.curves[0].keys[1];
  const cross = (k1.out[0] - k1.p[0]) * (o1.out[1] - o1.p[1]) - (k1.out[1] - k1.p[1]) * (o1.out[0] - o1.p[0]);
  assert.ok(Math.abs(cross) < 1e-9);
  // Its other handle is untouched (the neighbouring segment keeps its shape): C1 became G1.
  assert.deepEqual(k1.in, o1.in);
  assert.equal(k1.continuity, 'G1');
  assert.equal(classify(...handles('bezier', k1)), 'G1');
  // Plain deletion (the neighbours' handles as they were) is much worse.
  const plain = { ...doc.curves[0], keys: doc.curves[0].keys.filter((_, j) => j !== 2) };
  assert.ok(bruteDistance(doc.curves[0], plain) > 10 * brute);
});

test('deleting keys of B-spline and Catmull-Rom curves reports the change; too few keys left removes the curve', () => {
  const pts = [[0, 0], [50, 80], [120, -20], [200, 40], [260, 0]];
  for (const type of ['bspline', 'catmull-rom']) {
    const doc = docOf({ type, keys: pts });
    const r = deleteKeepingShape(doc, doc.curves[0].id, [2]);
    assert.equal(r.doc.curves[0].keys.length, 4);
    const both = (a, b) => Math.max(bruteDistance(a, b), bruteDistance(b, a));
    const brute = both(doc.curves[0], r.doc.curves[0]);
    assert.ok(Math.abs(r.deviation - brute) <= 0.02 * brute + 0.05, `${type}: reported ${r.deviation}, brute ${brute}`);
    // The neighbours' least-squares refit beats removing the key alone.
    const plain = { ...doc.curves[0], keys: doc.curves[0].keys.filter((_, j) => j !== 2) };
    assert.ok(brute < both(doc.curves[0], plain), `${type}: ${brute} vs plain ${both(doc.curves[0], plain)}`);
  }
  const doc = docOf(wave);
  const r = deleteKeepingShape(doc, doc.curves[0].id, [0, 1, 2]);
  assert.equal(r.removedCurve, true);
  assert.equal(r.doc.curves.length, 0);
});

test('bad arguments throw a RangeError with a message and leave the document alone', () => {
  const doc = docOf(wave);
  const before = JSON.stringify(doc);
  assert.throws(() => breakAt(doc, doc.curves[0].id, 0), /end of the curve already/);
  assert.throws(() => breakAt(doc, doc.curves[0].id, 9), /no key 9/);
  assert.throws(() => breakAt(doc, 'nope', 1), /no curve/);
  assert.throws(() => bendSegment(doc, doc.curves[0].id, 7, 0.5, [1, 1]), /no segment 7/);
  assert.equal(JSON.stringify(doc), before);
});
