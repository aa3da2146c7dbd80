// Edits as pure commands doc -> doc: the input is never mutated (it is deep-frozen here, and
// compared with a copy afterwards), unchanged curves are the very same objects in the output
// (structural sharing keeps undo cheap), and the output is a valid document.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  curveById, updateCurve, addCurve, removeCurve, reorderCurve, setCurveProps, convertCurve, moveKeys, moveCurve,
  setKeyPosition, setHandle, setContinuityOf, insertKeyAt, appendKey, deleteKeys, reverseCurve, createCurve,
  duplicateCurve, appendCurves, shapeDistance,
} from '../../../src/doc/commands.js';
import { restore } from '../../../src/doc/restore.js';
import { pointAt } from '../../../src/splines/index.js';
import { approx, deepFreeze, rng, randomCurve, makeCurve, TYPES, sizeOf } from '../helpers.js';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });

/** A frozen valid document with one random curve of each type, ids c1..c4. */
function frozenDoc(seed = 1) {
  const rand = rng(seed);
  const curves = TYPES.map((type, i) => ({ ...randomCurve(rand, type, { n: 5, id: `c${i + 1}` }), name: `${type} curve` }));
  return deepFreeze(restore(docOf(...curves)));
}

const plain = (v) => JSON.parse(JSON.stringify(v));

/**
 * Every command, with the ids of the curves it may change (others must be shared) and whether
 * the curve list itself may differ in length or order.
 */
const COMMANDS = [
  ['updateCurve (rename via fn)', (d) => updateCurve(d, 'c2', (c) => ({ ...c, name: 'x' })), ['c2']],
  ['addCurve', (d) => addCurve(d, makeCurve('bezier', [{ p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C1' }], { id: 'c9' }), 1), []],
  ['removeCurve', (d) => removeCurve(d, 'c3'), ['c3']],
  ['reorderCurve', (d) => reorderCurve(d, 'c1', 3), []],
  ['setCurveProps', (d) => setCurveProps(d, 'c2', { name: 'Renamed', hidden: true, closed: true, style: { stroke: '#ff0000' } }), ['c2']],
  ['convertCurve bezier -> hermite', (d) => convertCurve(d, 'c1', 'hermite').doc, ['c1']],
  ['convertCurve catmull-rom -> bspline', (d) => convertCurve(d, 'c4', 'bspline').doc, ['c4']],
  ['moveKeys', (d) => moveKeys(d, 'c1', [0, 2], [5, -7]), ['c1']],
  ['moveCurve', (d) => moveCurve(d, 'c2', [3, 4]), ['c2']],
  ['setKeyPosition', (d) => setKeyPosition(d, 'c3', 1, [1, 2]), ['c3']],
  ['setHandle', (d) => setHandle(d, 'c1', 2, 'out', [50, 50]), ['c1']],
  ['setHandle with breakJoint', (d) => setHandle(d, 'c2', 2, 'in', [50, 50], { breakJoint: true }), ['c2']],
  ['setContinuityOf', (d) => setContinuityOf(d, 'c1', [1, 2, 3], 'C1'), ['c1']],
  ['insertKeyAt bezier', (d) => insertKeyAt(d, 'c1', 0.37).doc, ['c1']],
  ['insertKeyAt bspline', (d) => insertKeyAt(d, 'c3', 0.61).doc, ['c3']],
  ['appendKey', (d) => appendKey(d, 'c4', { p: [9, 9], continuity: 'C1' }).doc, ['c4']],
  ['appendKey at start', (d) => appendKey(d, 'c3', { p: [9, 9], continuity: 'C2' }, true).doc, ['c3']],
  ['deleteKeys', (d) => deleteKeys(d, 'c2', [1, 3]).doc, ['c2']],
  ['deleteKeys down to one key', (d) => deleteKeys(d, 'c2', [0, 1, 2, 3]).doc, ['c2']],
  ['reverseCurve', (d) => reverseCurve(d, 'c1'), ['c1']],
  ['createCurve', (d) => createCurve(d, { type: 'hermite', keys: [[0, 0], [10, 0]] }).doc, []],
  ['duplicateCurve', (d) => duplicateCurve(d, 'c2').doc, []],
  ['appendCurves', (d) => appendCurves(d, [d.curves[0], makeCurve('bspline', [{ p: [0, 0], continuity: 'C2' }], { id: 'new' })]).doc, []],
];

describe('commands: purity and structural sharing', () => {
  for (const [name, run, changes] of COMMANDS) {
    test(`${name}: the frozen input is unchanged, unchanged curves are the same objects, the output is valid`, () => {
      const doc = frozenDoc();
      const copy = plain(doc);
      const out = run(doc);
      assert.deepEqual(plain(doc), copy, 'the input is not mutated');
      assert.notEqual(out, doc, 'a change gives a new document');
      for (const c of doc.curves) {
        const o = curveById(out, c.id);
        if (!changes.includes(c.id)) assert.equal(o, c, `${c.id} is shared`);
      }
      // Valid and in normal form (through JSON, which does not tell -0 from 0).
      assert.deepEqual(restore(plain(out)), plain(out));
    });
  }

  test('the keys a command does not touch are shared too', () => {
    const doc = frozenDoc();
    const out = moveKeys(doc, 'c1', [1], [1, 1]);
    const a = doc.curves[0].keys, b = out.curves[0].keys;
    for (const i of [0, 2, 3, 4]) assert.equal(b[i], a[i], `key ${i}`);
    assert.notEqual(b[1], a[1]);
    const del = deleteKeys(doc, 'c4', [2]).doc.curves[3].keys;
    assert.deepEqual(del.map((k) => doc.curves[3].keys.indexOf(k)), [0, 1, 3, 4]);
  });

  for (const [name, run] of [
    ['updateCurve', (d) => updateCurve(d, 'nope', () => null)],
    ['removeCurve', (d) => removeCurve(d, 'nope')],
    ['reorderCurve', (d) => reorderCurve(d, 'nope', 0)],
    ['setCurveProps', (d) => setCurveProps(d, 'nope', { name: 'x' })],
    ['moveKeys', (d) => moveKeys(d, 'nope', [0], [1, 1])],
    ['moveCurve', (d) => moveCurve(d, 'nope', [1, 1])],
    ['deleteKeys', (d) => deleteKeys(d, 'nope', [0]).doc],
    ['reverseCurve', (d) => reverseCurve(d, 'nope')],
    ['duplicateCurve', (d) => duplicateCurve(d, 'nope').doc],
    ['convertCurve', (d) => convertCurve(d, 'nope', 'bezier').doc],
    ['appendKey', (d) => appendKey(d, 'nope', { p: [0, 0], continuity: 'C1' }).doc],
    ['reorderCurve to its own place', (d) => reorderCurve(d, 'c2', 1)],
    ['convertCurve to its own type', (d) => convertCurve(d, 'c3', 'bspline').doc],
    ['updateCurve returning the same curve', (d) => updateCurve(d, 'c1', (c) => c)],
  ]) {
    test(`${name}: nothing to change returns the input document itself`, () => {
      const doc = frozenDoc();
      assert.equal(run(doc), doc);
    });
  }
});

describe('commands: what they do', () => {
  test('moveKeys: Bezier handles travel with their keys; Hermite rates are relative and stay', () => {
    const doc = frozenDoc();
    const bz = moveKeys(doc, 'c1', [2], [5, -7]).curves[0].keys[2], bz0 = doc.curves[0].keys[2];
    assert.deepEqual(bz.p, [bz0.p[0] + 5, bz0.p[1] - 7]);
    assert.deepEqual(bz.in, [bz0.in[0] + 5, bz0.in[1] - 7]);
    assert.deepEqual(bz.out, [bz0.out[0] + 5, bz0.out[1] - 7]);
    const hm = moveKeys(doc, 'c2', [2], [5, -7]).curves[1].keys[2], hm0 = doc.curves[1].keys[2];
    assert.deepEqual(hm.p, [hm0.p[0] + 5, hm0.p[1] - 7]);
    assert.deepEqual(hm.in, hm0.in);
    assert.deepEqual(hm.out, hm0.out);
  });

  test('moveCurve translates the shape: P_moved(u) = P(u) + delta', () => {
    const doc = frozenDoc();
    for (const c of doc.curves) {
      const moved = curveById(moveCurve(doc, c.id, [12.5, -3]), c.id);
      for (let k = 0; k <= 16; k++) {
        const p = pointAt(c, k / 16);
        approx(pointAt(moved, k / 16), [p[0] + 12.5, p[1] - 3], 1e-12 * sizeOf(c), `${c.type} at u = ${k / 16}`);
      }
    }
  });

  test('moveKeys ignores indices past the end', () => {
    const doc = frozenDoc();
    const out = moveKeys(doc, 'c1', [99], [1, 1]);
    assert.deepEqual(out.curves[0].keys, doc.curves[0].keys);
  });

  test('setCurveProps: names are strings of at most 200 characters; style is merged; flags are booleans', () => {
    const doc = frozenDoc();
    const c = curveById(setCurveProps(doc, 'c1', { name: 'x'.repeat(500), hidden: 1, style: { width: 7 } }), 'c1');
    assert.equal(c.name.length, 200);
    assert.equal(c.hidden, true);
    assert.deepEqual(c.style, { ...doc.curves[0].style, width: 7 });
    assert.equal(curveById(setCurveProps(doc, 'c1', { name: 42 }), 'c1').name, '42');
    assert.equal(curveById(setCurveProps(doc, 'c1', { name: '<b>bold</b>' }), 'c1').name, '<b>bold</b>', 'names are kept as text');
  });

  test('reorderCurve moves a curve in the drawing order and clamps the target', () => {
    const doc = frozenDoc();
    assert.deepEqual(reorderCurve(doc, 'c1', 2).curves.map((c) => c.id), ['c2', 'c3', 'c1', 'c4']);
    assert.deepEqual(reorderCurve(doc, 'c1', 99).curves.map((c) => c.id), ['c2', 'c3', 'c4', 'c1']);
    assert.deepEqual(reorderCurve(doc, 'c4', -5).curves.map((c) => c.id), ['c4', 'c1', 'c2', 'c3']);
  });

  test('deleteKeys: a curve left with fewer than two keys is removed and says so', () => {
    const doc = frozenDoc();
    const r = deleteKeys(doc, 'c3', [0, 1, 2, 3]);
    assert.equal(r.removedCurve, true);
    assert.deepEqual(r.doc.curves.map((c) => c.id), ['c1', 'c2', 'c4']);
    const kept = deleteKeys(doc, 'c3', [0, 1, 2]);
    assert.equal(kept.removedCurve, false);
    assert.equal(kept.doc.curves[2].keys.length, 2);
  });

  test('deleteKeys keeps the continuity of every remaining key', () => {
    const doc = frozenDoc(5);
    for (const c of doc.curves) {
      const out = curveById(deleteKeys(doc, c.id, [2]).doc, c.id);
      assert.deepEqual(out.keys.map((k) => k.continuity), c.keys.filter((_, i) => i !== 2).map((k) => k.continuity));
    }
  });

  test('appendKey returns the index of the new key: the end, or 0 at the start', () => {
    const doc = frozenDoc();
    const end = appendKey(doc, 'c4', { p: [9, 9], continuity: 'C1' });
    assert.equal(end.index, 5);
    assert.deepEqual(end.doc.curves[3].keys[5].p, [9, 9]);
    const start = appendKey(doc, 'c4', { p: [8, 8], continuity: 'C1' }, true);
    assert.equal(start.index, 0);
    assert.deepEqual(start.doc.curves[3].keys[0].p, [8, 8]);
  });

  test('insertKeyAt is exact for Bezier and Hermite and returns the new index', () => {
    const doc = frozenDoc();
    for (const id of ['c1', 'c2']) {
      const r = insertKeyAt(doc, id, 0.6);
      assert.equal(r.exact, true);
      assert.equal(r.index, 3, '0.6 of four segments is in segment 2');
      approx(curveById(r.doc, id).keys[3].p, pointAt(curveById(doc, id), 0.6), 1e-12 * sizeOf(curveById(doc, id)));
      assert.equal(r.deviation, 0);
    }
  });

  test('insertKeyAt into a B-spline reports how far the shape moved: shapeDistance of the two curves', () => {
    const doc = frozenDoc(), r = insertKeyAt(doc, 'c3', 0.61), before = curveById(doc, 'c3'), after = curveById(r.doc, 'c3');
    assert.equal(r.exact, false);
    const whole = shapeDistance(before, after, { samples: 64 });
    assert.ok(r.deviation > 0 && Math.abs(r.deviation - whole) <= 0.05 * whole, `${r.deviation} vs ${whole}`);
  });

  test('duplicateCurve: the copy is the shape translated by the offset, every type (handles travel with Bezier keys)', () => {
    const doc = frozenDoc();
    for (const c of doc.curves) {
      const { doc: next, id } = duplicateCurve(doc, c.id, [4, -6]), copy = curveById(next, id);
      for (let k = 0; k <= 16; k++) {
        const p = pointAt(c, k / 16);
        approx(pointAt(copy, k / 16), [p[0] + 4, p[1] - 6], 1e-12 * sizeOf(c), `${c.type} at u = ${k / 16}`);
      }
    }
  });

  test('regression: insertKeyAt on a key or past the end inserts no duplicate: the same document, refused, the key\'s index', () => {
    const doc = frozenDoc();
    for (const [id, u, want] of [['c1', 1, 4], ['c1', 0, 0], ['c2', 0.5, 2], ['c4', 0.75 + 1e-16, 3]]) {
      const r = insertKeyAt(doc, id, u);
      assert.equal(r.refused, true, `${id} u=${u}`);
      assert.equal(r.doc, doc, `${id} u=${u}: nothing changed`);
      assert.equal(r.index, want, `${id} u=${u}`);
    }
    assert.equal(insertKeyAt(doc, 'c1', 0.6).refused, false);
  });

  test('convertCurve: Bezier <-> Hermite is exact with deviation 0; an inexact change reports how far it moved', () => {
    const doc = frozenDoc();
    const h = convertCurve(doc, 'c1', 'hermite');
    assert.equal(h.exact, true);
    assert.equal(h.deviation, 0);
    assert.equal(curveById(h.doc, 'c1').type, 'hermite');
    const b = convertCurve(doc, 'c1', 'bspline');
    assert.equal(curveById(b.doc, 'c1').type, 'bspline');
    if (!b.exact) assert.ok(b.deviation > 0);
    else assert.equal(b.deviation, 0);
  });

  test('reverseCurve twice gives the curve back', () => {
    const doc = frozenDoc();
    for (const c of doc.curves) {
      const twice = curveById(reverseCurve(reverseCurve(doc, c.id), c.id), c.id);
      approx(twice.keys.map((k) => k.p), c.keys.map((k) => k.p), 1e-12, c.type);
    }
  });

  test('createCurve gives a fresh id and name', () => {
    const doc = frozenDoc();
    const { doc: out, id } = createCurve(doc, { type: 'bspline', keys: [[0, 0]] });
    assert.equal(id, 'c5');
    const c = curveById(out, id);
    assert.equal(c.name, 'Curve 5');
    assert.equal(c.type, 'bspline');
    assert.equal(out.curves.at(-1), c, 'new curves go on top');
  });

  test('duplicateCurve places an offset copy with a new id right above the original', () => {
    const doc = frozenDoc();
    const { doc: out, id } = duplicateCurve(doc, 'c2');
    assert.deepEqual(out.curves.map((c) => c.id), ['c1', 'c2', id, 'c3', 'c4']);
    const copy = curveById(out, id), orig = doc.curves[1];
    assert.equal(copy.name, `${orig.name} copy`);
    copy.keys.forEach((k, i) => assert.deepEqual(k.p, [orig.keys[i].p[0] + 10, orig.keys[i].p[1] + 10]));
  });

  test('appendCurves gives fresh ids only to curves whose id is taken', () => {
    const doc = frozenDoc();
    const { doc: out, ids } = appendCurves(doc, [{ ...doc.curves[0] }, { ...doc.curves[1], id: 'mine' }]);
    assert.equal(ids.length, 2);
    assert.notEqual(ids[0], 'c1');
    assert.equal(ids[1], 'mine');
    assert.equal(new Set(out.curves.map((c) => c.id)).size, out.curves.length, 'ids are unique');
  });

  test('setHandle with breakJoint makes a corner and leaves the partner handle', () => {
    const doc = deepFreeze(restore(docOf(makeCurve('bezier', [
      { p: [0, 0], in: [-10, 0], out: [10, 0], continuity: 'C1' },
      { p: [100, 0], in: [90, -10], out: [110, 10], continuity: 'C1' },
    ]))));
    const k = setHandle(doc, 'c1', 1, 'in', [80, 30], { breakJoint: true }).curves[0].keys[1];
    assert.equal(k.continuity, 'C0');
    assert.deepEqual(k.in, [80, 30]);
    assert.deepEqual(k.out, [110, 10]);
    const m = setHandle(doc, 'c1', 1, 'in', [80, 30]).curves[0].keys[1];
    assert.equal(m.continuity, 'C1');
    approx(m.out, [120, -30], 1e-12, 'C1 mirrors');
  });
});

describe('commands: issue 7 small items', () => {
  test('regression: a continuity change stores no float noise (60, not 59.99999999999999)', () => {
    // A Hermite key set to C0 went through Bezier form and back: in [118, 135] came back as
    // [117.99999999999999, 135].
    const doc = docOf(makeCurve('hermite', [
      { p: [0, 0], in: [10, 0], out: [10, 0], continuity: 'C1' },
      { p: [82, 100], in: [118, 135], out: [153, 118], continuity: 'C1' },
      { p: [200, 0], in: [10, 0], out: [10, 0], continuity: 'C1' },
    ]));
    const k = setContinuityOf(doc, 'c1', [1], 'C0').curves[0].keys[1];
    assert.deepEqual([k.in, k.out], [[118, 135], [153, 118]]);
    const rand = rng(7);
    for (let s = 0; s < 200; s++) {
      const keys = [0, 1, 2].map(() => ({ p: [Math.round(rand() * 400), Math.round(rand() * 400)], in: [Math.round(rand() * 90), Math.round(rand() * 90)], out: [Math.round(rand() * 90), Math.round(rand() * 90)], continuity: 'C0' }));
      for (const cont of ['C0', 'G1', 'C1']) {
        const c = setContinuityOf(docOf(makeCurve('hermite', keys)), 'c1', [1], cont).curves[0];
        for (const v of [...c.keys[1].in, ...c.keys[1].out]) {
          const r = +v.toPrecision(12);
          assert.ok(v === r || Math.abs(v - r) > 8 * Number.EPSILON * Math.abs(v), `${cont}: ${v} is noise around ${r}`);
        }
      }
    }
  });

  test('regression: closing an open Hermite curve gives its smooth first key a real in rate (no cusp)', () => {
    const doc = docOf(makeCurve('hermite', [
      { p: [0, 0], in: [0, 0], out: [90, 30], continuity: 'C1' },
      { p: [100, 0], in: [60, 0], out: [60, 0], continuity: 'C1' },
      { p: [100, 100], in: [-30, 60], out: [0, 0], continuity: 'G1' },
      { p: [0, 100], in: [-60, 0], out: [-60, 0], continuity: 'C0' },
    ]));
    const closed = setCurveProps(doc, 'c1', { closed: true }), c = closed.curves[0];
    assert.deepEqual(c.keys[0].in, [90, 30], 'C1: in rate = out rate');
    const open = setCurveProps(docOf(makeCurve('hermite', [
      { p: [0, 0], in: [0, 0], out: [0, 0], continuity: 'C1' },
      { p: [100, 0], in: [60, 0], out: [60, 0], continuity: 'C1' },
      { p: [50, 80], in: [-30, 60], out: [0, 0], continuity: 'C1' },
    ])), 'c1', { closed: true }).curves[0];
    assert.deepEqual(open.keys[0].in, [25, -40], 'no rate: the Catmull-Rom rate of its neighbours');
    assert.deepEqual(open.keys[0].out, [25, -40]);
    assert.deepEqual(open.keys[2].out, [-30, 60], 'the last key: out rate = in rate');
    assert.deepEqual(c.keys[3], doc.curves[0].keys[3], 'a corner keeps its rates');
    assert.equal(setCurveProps(closed, 'c1', { closed: true }).curves[0].keys, c.keys, 'already closed: rates untouched');
  });
});
