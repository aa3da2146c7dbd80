// Shape tracks in the document (issue 17): restore() checks them (equal key counts and the curve's
// type per shape key, values 0, 1, 2, ..., a curve and no node, one per curve), and the commands
// keep every shape key of a curve in step with it: a key added or deleted in every shape at the
// same place (exact subdivision for Bezier and Hermite: every shape unchanged), the curve
// reversed, converted, opened or closed in every shape; track commands keep the values numbered.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { approx, rng, randomCurve } from '../helpers.js';
import { restore } from '../../../src/doc/restore.js';
import { checkAnimation } from '../../../src/doc/scene.js';
import { setShapeKey, shapeTrackFor, removeShapeTrack } from '../../../src/doc/shapekeys.js';
import { insertKeyAt, deleteKeys, reverseCurve, convertCurve, setCurveProps, duplicateCurve, removeCurve, appendKey } from '../../../src/doc/commands.js';
import { deleteKeepingShape, breakAt } from '../../../src/doc/pathops.js';
import { removeKeys, shiftKeys, setTrackType, copyKeys, pasteKeys } from '../../../src/doc/tracks.js';
import { pointAt } from '../../../src/splines/index.js';

const base = (curves, tracks = [], nodes = []) => ({ format: 'spline-studio', version: 3, curves, scene: { nodes }, animation: { duration: 5, tracks } });
const bezier = (id, pts) => ({ id, type: 'bezier', closed: false, keys: pts.map((p) => ({ p })) });

describe('restore() reads shape tracks and refuses bad ones with the path', () => {
  const curve = bezier('c1', [[0, 0], [10, 0], [20, 0]]);
  const shape = (dy) => [[0, dy], [10, dy], [20, dy]].map((p) => ({ p }));
  const track = (extra = {}) => ({ curve: 'c1', channel: 'shape', type: 'linear', keys: [{ time: 0, shape: shape(0) }, { time: 1, shape: shape(5) }], ...extra });
  test('a shape track in normal form: curve, no node, values the keys\' places, every shape key of the curve\'s type', () => {
    const doc = restore(base([curve], [track()]));
    const t = doc.animation.tracks[0];
    assert.deepEqual(Object.keys(t), ['id', 'curve', 'channel', 'type', 'extrapolate', 'keys']);
    assert.deepEqual(t.keys.map((k) => k.value), [0, 1]);
    assert.deepEqual(t.keys[1].shape[0], { p: [0, 5], in: [0, 5], out: [0, 5], continuity: 'C1' });
    assert.deepEqual(restore(doc), doc);
  });
  const cases = [
    ['a shape key with fewer keys than its curve', track({ keys: [{ time: 0, shape: shape(0).slice(0, 2) }] }), 'animation.tracks[0].keys[0].shape', '2 keys where curve "c1" has 3: every shape key of a curve has as many keys as the curve, of its type (bezier)'],
    ['a shape key with more keys', track({ keys: [{ time: 0, shape: shape(0) }, { time: 1, shape: [...shape(1), { p: [30, 1] }] }] }), 'animation.tracks[0].keys[1].shape', '4 keys where curve "c1" has 3: every shape key of a curve has as many keys as the curve, of its type (bezier)'],
    ['a key of another type', track({ keys: [{ time: 0, shape: [{ p: [0, 0] }, { p: [1, 0], continuity: 'C2' }, { p: [2, 0] }] }] }), 'animation.tracks[0].keys[0].shape[1].continuity', 'expected one of "C0", "G1", "C1", "G2" for a bezier curve'],
    ['no shape', track({ keys: [{ time: 0 }] }), 'animation.tracks[0].keys[0].shape', 'missing; expected the 3 keys of curve "c1" at this time'],
    ['a value that is not its place', track({ keys: [{ time: 0, value: 0, shape: shape(0) }, { time: 1, value: 3, shape: shape(1) }] }), 'animation.tracks[0].keys[1].value', "expected 1: a shape key's value is its place among the track's keys (0, 1, 2, …)"],
    ['a node', track({ node: 'n1' }), 'animation.tracks[0].node', 'a "shape" track animates a curve: it names its "curve", not a node'],
    ['no curve', track({ curve: undefined }), 'animation.tracks[0].curve', 'missing; expected a curve id; a shape track needs the id of the curve it animates'],
    ['an unknown curve', track({ curve: 'zz' }), 'animation.tracks[0].curve', 'unknown curve "zz"'],
  ];
  for (const [what, t, path, reason] of cases) {
    test(`${what}: ${path}`, () => {
      assert.throws(() => restore(base([curve], [t])), (e) => e.path === path && e.reason === reason, `${what}`);
    });
  }
  test('two shape tracks on one curve', () => {
    assert.throws(() => restore(base([curve], [track(), track()])), { path: 'animation.tracks[1].channel', message: 'animation.tracks[1].channel: curve "c1" already has a "shape" track (animation.tracks[0])' });
  });
  test('checkAnimation (the editor\'s check after an edit) reads the curves it is given', () => {
    const doc = restore(base([curve], [track()]));
    const fewer = { ...doc, curves: [{ ...doc.curves[0], keys: doc.curves[0].keys.slice(0, 2) }] };
    assert.throws(() => checkAnimation(fewer), { path: 'animation.tracks[0].keys[0].shape' });
  });
});

/** Dense samples of a curve, for "the shape is unchanged". */
const samples = (c, n = 64) => Array.from({ length: n + 1 }, (_, i) => pointAt(c, i / n));

describe('every shape key follows the structural edits of its curve', () => {
  const rand = rng(5);
  const keyed = (type, closed) => {
    const c = { ...randomCurve(rand, type, { n: 5, closed }), name: 'Curve' };
    let doc = restore(base([c]));
    doc = setShapeKey(doc, c.id, 0, doc.curves[0].keys);
    const other = randomCurve(rand, type, { n: 5, closed }).keys;
    doc = setShapeKey(doc, c.id, 1, other);
    return restore(doc);
  };
  for (const type of ['bezier', 'hermite']) {
    test(`${type}: adding a key point adds it in every shape key at the same place, by exact subdivision (every shape unchanged to 1e-12)`, () => {
      const doc = keyed(type, true), t = shapeTrackFor(doc, 'c1');
      const r = insertKeyAt(doc, 'c1', 0.37);
      assert.equal(r.exact, true);
      assert.equal(r.deviation, 0);
      const after = shapeTrackFor(r.doc, 'c1');
      assert.equal(r.doc.curves[0].keys.length, 6);
      after.keys.forEach((k, j) => {
        assert.equal(k.shape.length, 6, `shape ${j}`);
        const before = { ...doc.curves[0], keys: t.keys[j].shape }, now = { ...doc.curves[0], keys: k.shape };
        // The same points: the new key splits segment 1 at the same t, so u maps piecewise linearly;
        // compare at the old keys' points and at the new key's point instead of at equal u.
        approx(now.keys.filter((_, i) => i !== r.index).map((q) => q.p), before.keys.map((q) => q.p), 1e-12, `shape ${j} keys`);
        approx(now.keys[r.index].p, pointAt(before, 0.37), 1e-12, `shape ${j}: the new key on the old curve`);
        // Every point of the old shape is on the new one at the same place of its segment.
        for (let q = 1; q < 8; q++) {
          const u = q / 8, m = 5, seg = Math.floor(u * m), t = u * m - seg;
          if (seg !== 1) approx(pointAt(now, (seg + (seg > 1 ? 1 : 0) + t) / 6), pointAt(before, u), 1e-9, `shape ${j} at u ${u}`);
        }
      });
      checkAnimation(restore(r.doc));
    });
  }
  test('Catmull-Rom: a key added in every shape key, the closest fit, and how far any shape moved is said', () => {
    const doc = keyed('catmull-rom', false);
    const r = insertKeyAt(doc, 'c1', 0.37);
    assert.equal(r.refused, false);
    assert.ok(shapeTrackFor(r.doc, 'c1').keys.every((k) => k.shape.length === 6));
    assert.ok(r.deviation >= 0 && Number.isFinite(r.deviation));
    assert.equal(r.exact, r.deviation === 0, JSON.stringify([r.exact, r.deviation]));
  });
  test('deleting keys deletes them in every shape key; delete keeping shape refits each shape', () => {
    const doc = keyed('bezier', false);
    const { doc: out } = deleteKeys(doc, 'c1', [1, 3]);
    assert.ok(shapeTrackFor(out, 'c1').keys.every((k, j) => k.shape.length === 3 && k.shape[1].p === shapeTrackFor(doc, 'c1').keys[j].shape[2].p));
    const kept = deleteKeepingShape(doc, 'c1', [2]);
    assert.ok(shapeTrackFor(kept.doc, 'c1').keys.every((k) => k.shape.length === 4));
    checkAnimation(restore(kept.doc));
  });
  test('reverse, convert and open/close make the same edit in every shape key', () => {
    const doc = keyed('bezier', true);
    const rev = reverseCurve(doc, 'c1');
    shapeTrackFor(rev, 'c1').keys.forEach((k, j) => approx(samples({ ...rev.curves[0], keys: k.shape }).reverse(), samples({ ...doc.curves[0], keys: shapeTrackFor(doc, 'c1').keys[j].shape }), 1e-9, `shape ${j} reversed`));
    const toHermite = convertCurve(doc, 'c1', 'hermite');
    assert.equal(toHermite.exact, true);
    shapeTrackFor(toHermite.doc, 'c1').keys.forEach((k, j) => approx(samples({ ...toHermite.doc.curves[0], keys: k.shape }), samples({ ...doc.curves[0], keys: shapeTrackFor(doc, 'c1').keys[j].shape }), 1e-9, `shape ${j} converted`));
    const open = setCurveProps(doc, 'c1', { closed: false });
    checkAnimation(restore(open));
    assert.equal(open.curves[0].closed, false);
  });
  test('appending a key (the pen at an end) adds it to every shape where it stands from that shape\'s end', () => {
    const doc = keyed('bezier', false);
    const end = doc.curves[0].keys[4];
    const key = { p: [end.p[0] + 10, end.p[1]], in: [end.p[0] + 10, end.p[1]], out: [end.p[0] + 10, end.p[1]], continuity: 'C0' };
    const { doc: out } = appendKey(doc, 'c1', key);
    shapeTrackFor(out, 'c1').keys.forEach((k) => approx([k.shape[5].p[0] - k.shape[4].p[0], k.shape[5].p[1] - k.shape[4].p[1]], [10, 0], 1e-12));
  });
  test('break and join are refused on a curve with shape keys, saying why', () => {
    const doc = keyed('bezier', false);
    assert.throws(() => breakAt(doc, 'c1', 2), /has shape keys: breaking it would give its shape keys different keys/);
  });
  test('removing a curve removes its shape track; a duplicate gets a copy, offset as the curve is', () => {
    const doc = keyed('bezier', false);
    assert.equal(shapeTrackFor(removeCurve(doc, 'c1'), 'c1'), null);
    assert.equal(removeCurve(doc, 'c1').animation.tracks.length, 0);
    const { doc: dup, id } = duplicateCurve(doc, 'c1', [10, 0]);
    const copy = shapeTrackFor(dup, id);
    assert.equal(copy.keys.length, 2);
    approx(copy.keys[1].shape[0].p, [shapeTrackFor(doc, 'c1').keys[1].shape[0].p[0] + 10, shapeTrackFor(doc, 'c1').keys[1].shape[0].p[1]], 1e-12);
    checkAnimation(restore(dup));
  });
  test('Remove shape keys: the curve keeps the shape it is given (its shape at the playhead)', () => {
    const doc = keyed('bezier', false), shape = shapeTrackFor(doc, 'c1').keys[1].shape;
    const out = removeShapeTrack(doc, 'c1', shape);
    assert.equal(out.animation.tracks.length, 0);
    assert.deepEqual(out.curves[0].keys, shape);
  });
});

describe('shape keys as track keys', () => {
  const doc0 = () => {
    let d = restore(base([bezier('c1', [[0, 0], [10, 0]])]));
    for (const [t, y] of [[0, 0], [1, 10], [2, 20]]) d = setShapeKey(d, 'c1', t, [{ p: [0, y], in: [0, y], out: [0, y], continuity: 'C1' }, { p: [10, y], in: [10, y], out: [10, y], continuity: 'C1' }]);
    return d;
  };
  test('setShapeKey adds in time order and renumbers, replaces at the same time, and new Bezier keys ease in and out', () => {
    let d = doc0();
    d = setShapeKey(d, 'c1', 0.5, d.curves[0].keys);
    const t = shapeTrackFor(d, 'c1');
    assert.deepEqual(t.keys.map((k) => [k.time, k.value]), [[0, 0], [0.5, 1], [1, 2], [2, 3]]);
    assert.deepEqual(t.keys[1].in, [0.5 - 0.5 / 3, 1]);
    assert.deepEqual(t.keys[1].out, [0.5 + 0.5 / 3, 1]);
    const same = setShapeKey(d, 'c1', 1, d.curves[0].keys);
    assert.equal(shapeTrackFor(same, 'c1').keys.length, 4);
    checkAnimation(restore(d));
    assert.throws(() => setShapeKey(d, 'c1', 3, [{ p: [0, 0], in: [0, 0], out: [0, 0] }]), /has its 2 keys/);
  });
  test('deleting, moving and converting shape keys keeps their values their places and their shapes', () => {
    const d = doc0(), t = shapeTrackFor(d, 'c1');
    const removed = shapeTrackFor(removeKeys(d, [{ trackId: t.id, index: 0 }]), 'c1');
    assert.deepEqual(removed.keys.map((k) => [k.time, k.value, k.shape[0].p[1]]), [[1, 0, 10], [2, 1, 20]]);
    const moved = shapeTrackFor(shiftKeys(d, [{ trackId: t.id, index: 0 }], 1.5), 'c1');
    assert.deepEqual(moved.keys.map((k) => [k.time, k.value, k.shape[0].p[1]]), [[1, 0, 10], [1.5, 1, 0], [2, 2, 20]]);
    checkAnimation({ ...d, animation: { ...d.animation, tracks: [moved] } });
    const linear = shapeTrackFor(setTrackType(d, t.id, 'catmull-rom'), 'c1');
    assert.ok(linear.keys.every((k, j) => k.shape === t.keys[j].shape && k.value === j));
  });
  test('copy and paste of shape keys lands on their curve', () => {
    const d = doc0(), t = shapeTrackFor(d, 'c1');
    const clip = copyKeys(d, [{ trackId: t.id, index: 2 }]);
    const out = pasteKeys(d, clip, 3);
    assert.deepEqual(shapeTrackFor(out, 'c1').keys.map((k) => [k.time, k.value, k.shape[0].p[1]]), [[0, 0, 0], [1, 1, 10], [2, 2, 20], [3, 3, 20]]);
  });
});
