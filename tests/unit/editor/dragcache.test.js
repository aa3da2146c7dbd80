// The drag cache's reading of a transaction (src/editor/dragcache.js) and the rigid move's
// picture geometry (src/editor/dragpicture.js): which keys moved, when every key moved by one
// offset, the segments they shape, when a shifted bitmap is exact, and what it must cover.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { dynamicOf, rigidShift, withSegments, placement, MAX_MOVING } from '../../../src/editor/dragcache.js';
import { screenBox, covers } from '../../../src/editor/dragpicture.js';
import { spaceOf } from '../../../src/editor/hit.js';
import { translateKeys, translateKey } from '../../../src/splines/edit.js';
import { segmentCount, segmentsOfKey, sample } from '../../../src/splines/index.js';
import { makeCurve } from '../helpers.js';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves, scene: { nodes: [] }, animation: { tracks: [] } });
const keysOf = (type, n) => Array.from({ length: n }, (_, i) => {
  const p = [i * 3, Math.sin(i) * 5];
  return type === 'bezier' ? { p, in: [p[0] - 1, p[1]], out: [p[0] + 1, p[1] + 0.5], continuity: 'C0' }
    : type === 'hermite' ? { p, in: [2, 1], out: [2, 1], continuity: 'C1' } : { p };
});
const withCurve = (doc, i, curve) => ({ ...doc, curves: doc.curves.map((c, j) => (j === i ? curve : c)) });
const all = (c) => c.keys.map((_, i) => i);

test('one key moved: that key, no common offset; nothing moved: no curve', () => {
  const a = makeCurve('catmull-rom', keysOf('catmull-rom', 10), { id: 'a' }), b = makeCurve('bezier', keysOf('bezier', 4), { id: 'b' });
  const base = docOf(a, b);
  const d = dynamicOf(base, withCurve(base, 0, translateKeys(a, [3], [1, 2])));
  assert.equal(d.curveId, 'a');
  assert.deepEqual([...d.keys], [3]);
  assert.equal(d.shift, null);
  assert.equal(dynamicOf(base, base).curveId, null);
});

test('every key moved by one offset (with its Bezier handles) is a rigid move, of every kind', () => {
  for (const type of ['bezier', 'hermite', 'catmull-rom', 'bspline']) {
    const a = makeCurve(type, keysOf(type, 12), { id: 'a' }), base = docOf(a);
    // Each key's offset is its own sum's rounding of [0.1, -7.3]: one offset within 1e-9.
    assert.equal(dynamicOf(base, withCurve(base, 0, translateKeys(a, all(a), [0.1, -7.3]))).shift, null, 'rounding is not within tolerance 0');
    const d = dynamicOf(base, withCurve(base, 0, translateKeys(a, all(a), [0.1, -7.3])), () => 1e-9);
    assert.deepEqual(d.shift, [a.keys[0].p[0] + 0.1 - a.keys[0].p[0], a.keys[0].p[1] - 7.3 - a.keys[0].p[1]], type);
    assert.equal(d.keys.size, 12);
  }
});

test('not rigid: one key off by more than the tolerance, a Bezier handle left behind, a Hermite rate changed, a continuity changed', () => {
  const a = makeCurve('bezier', keysOf('bezier', 6), { id: 'a' });
  const moved = translateKeys(a, all(a), [5, 5]);
  const off = { ...moved, keys: moved.keys.map((k, i) => (i === 4 ? translateKey('bezier', k, [1e-3, 0]) : k)) };
  assert.equal(rigidShift(a, off, 1e-4), null);
  assert.deepEqual(rigidShift(a, off, 1e-2), [5, 5], 'within the tolerance');
  const handle = { ...moved, keys: moved.keys.map((k, i) => (i === 2 ? { ...k, out: a.keys[2].out } : k)) };
  assert.equal(rigidShift(a, handle), null);
  const cont = { ...moved, keys: moved.keys.map((k, i) => (i === 1 ? { ...k, continuity: 'G1' } : k)) };
  assert.equal(rigidShift(a, cont), null);
  const h = makeCurve('hermite', keysOf('hermite', 5), { id: 'h' }), hm = translateKeys(h, all(h), [1, 1]);
  assert.deepEqual(rigidShift(h, hm), [1, 1]);
  assert.equal(rigidShift(h, { ...hm, keys: hm.keys.map((k, i) => (i === 3 ? { ...k, out: [9, 9] } : k)) }), null);
});

test('more than MAX_MOVING keys: cached only when rigid; a style change is never cached', () => {
  const n = MAX_MOVING + 50, a = makeCurve('catmull-rom', keysOf('catmull-rom', n), { id: 'a' }), base = docOf(a);
  assert.ok(dynamicOf(base, withCurve(base, 0, translateKeys(a, all(a), [2, 0]))).shift);
  const bent = translateKeys(translateKeys(a, all(a), [2, 0]), [7], [0, 1]);
  assert.equal(dynamicOf(base, withCurve(base, 0, bent)), null);
  assert.equal(dynamicOf(base, withCurve(base, 0, { ...a, style: { ...a.style, width: 9 } })), null);
});

test('withSegments: the segments the moved keys shape; every key moved is every segment, open or closed', () => {
  for (const closed of [false, true]) {
    const a = makeCurve('bspline', keysOf('bspline', 30), { id: 'a', closed }), base = docOf(a);
    const one = withSegments(dynamicOf(base, withCurve(base, 0, translateKeys(a, [4, 5], [1, 0]))));
    assert.deepEqual([...one.segments].sort((x, y) => x - y), [...new Set([...segmentsOfKey(one.curve, 4), ...segmentsOfKey(one.curve, 5)])].sort((x, y) => x - y));
    const every = withSegments(dynamicOf(base, withCurve(base, 0, translateKeys(a, all(a), [1, 0]))));
    assert.equal(every.segments.size, segmentCount(a));
  }
});

test('placement: a shift within 1/64 device pixel of a whole number of pixels is that number; any other is not drawn shifted', () => {
  assert.deepEqual(placement([10.2, 5], [13.2 + 0.004, 4], 1), [3, -1]);
  assert.deepEqual(placement([10, 5], [11.5, 5.5], 2), [3, 1], 'half CSS pixels are whole device pixels at dpr 2');
  assert.equal(placement([10, 5], [10.3, 5], 1), null);
  assert.equal(placement([10, 5], [10, 5.02], 1), null);
  assert.equal(placement([10, 5], [NaN, 5], 1), null);
});

test('screenBox holds the whole curve, its keys and the reach of its pen and markers, in a node\'s turned space too', () => {
  const a = makeCurve('catmull-rom', keysOf('catmull-rom', 20), { id: 'a' });
  a.style = { ...a.style, width: 4 };
  for (const [cam, m] of [[{ x: -5, y: -40, zoom: 3 }, null], [{ x: 0, y: 0, zoom: 0.5 }, [Math.cos(0.7) * 2, Math.sin(0.7) * 2, -Math.sin(0.7), Math.cos(0.7), 100, 50]]]) {
    const sp = spaceOf(cam, m), box = screenBox(a, sp);
    const pts = [...a.keys.map((k) => k.p)];
    const s = sample(a, 2000);
    for (let i = 0; i < s.length; i += 2) pts.push([s[i], s[i + 1]]);
    for (const p of pts) {
      const [x, y] = sp.toScreen(p);
      assert.ok(x - 12 >= box[0] && y - 12 >= box[1] && x + 12 <= box[2] && y + 12 <= box[3], `${p} -> ${x},${y} in ${box}`);
    }
  }
});

test('covers: a picture of the whole curve covers any shift; one cut off at the margin covers only shifts that do not bring the cut part on screen', () => {
  const box = [100, 100, 300, 200];
  assert.ok(covers(box, box, 5000, -300, 800, 600));
  // A curve wider than the screen, drawn out to 256 px beyond its left and right edges.
  const wide = [-1000, 100, 2000, 200], region = [-256, 100, 800 + 256, 200];
  assert.ok(covers(region, wide, 200, 0, 800, 600));
  assert.ok(covers(region, wide, -256, 0, 800, 600));
  assert.equal(covers(region, wide, 300, 0, 800, 600), false);
  assert.equal(covers(region, wide, -257, 0, 800, 600), false);
  assert.ok(covers(region, wide, 0, 1000, 800, 600), 'shifted off screen: nothing to cover');
});

test('a curve of a trimmed node is not cached: the stage draws its trim pieces while it moves (issue 17)', () => {
  const a = makeCurve('bezier', keysOf('bezier', 4), { id: 'a' });
  const node = { id: 'n', name: 'n', shape: { curves: ['a'], fillRule: null } };
  const moved = (doc) => dynamicOf(doc, withCurve(doc, 0, translateKeys(a, [1], [1, 2])));
  assert.equal(moved({ ...docOf(a), scene: { nodes: [node] } }).curveId, 'a');
  assert.equal(moved({ ...docOf(a), scene: { nodes: [{ ...node, trim: { start: 0, end: 0.5, offset: 0, mode: 'individually' } }] } }), null);
  assert.equal(moved({ ...docOf(a), scene: { nodes: [node] }, animation: { tracks: [{ id: 't', node: 'n', channel: 'trim.end', keys: [] }] } }), null);
});
