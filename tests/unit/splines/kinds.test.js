// The curve and track kinds are one table (src/splines/kinds.js); every consumer agrees with it:
// restore() and the scene reader accept exactly each type's continuities, the defaults are the
// table's, the toolbar and the timeline show its labels, and each kind's basis is bases.js's.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  CURVE_KINDS, TRACK_KINDS, CURVE_TYPES, TRACK_TYPES, CURVE_CONTINUITY, TRACK_CONTINUITY, CURVE_SMOOTH, TRACK_SMOOTH,
  curveKind, trackKind, hasHandles, continuityOptions, continuityShort,
} from '../../../src/splines/kinds.js';
import { BASES, BASIS_OF_TYPE, CURVE_TYPES as BASES_TYPES } from '../../../src/splines/bases.js';
import { makeKey, SMOOTH, HAS_HANDLES } from '../../../src/splines/keys.js';
import { structure, compile } from '../../../src/splines/segments.js';
import { setContinuity } from '../../../src/splines/edit.js';
import { convert } from '../../../src/splines/convert.js';
import { restore, DocumentError, CONTINUITY, DEFAULT_CONTINUITY, CURVE_TYPES as DOC_TYPES } from '../../../src/doc/restore.js';
import { TRACK_TYPES as SCENE_TYPES, TRACK_CONTINUITY as SCENE_CONTINUITY, DEFAULT_TRACK_CONTINUITY } from '../../../src/doc/scene.js';
import { documentKey } from '../../../src/doc/document.js';
import { continuityOptions as toolbarOptions, CONTINUITY_LABELS } from '../../../src/editor/panels/toolbar.js';
import { TRACK_TYPE_OPTIONS } from '../../../src/splines/kinds.js';
import { CURVE_TYPE as GRAPH_CURVE_TYPE } from '../../../src/editor/graph/project.js';
import { valueAt } from '../../../src/anim/tracks.js';

const ALL_CONTINUITIES = ['C0', 'G1', 'C1', 'C2'];
const doc = (curves) => ({ format: 'spline-studio', version: 2, curves });
const curve = (type, keys) => ({ id: 'c', type, keys });
const trackDoc = (type, keys) => ({
  format: 'spline-studio', version: 2, curves: [],
  scene: { nodes: [{ id: 'n', name: 'N' }] },
  animation: { duration: 5, fps: 30, tracks: [{ id: 't', node: 'n', channel: 'rotate', type, keys }] },
});

describe('kinds: the table', () => {
  test('curve types in document order, track types in menu order', () => {
    assert.deepEqual([...CURVE_TYPES], ['hermite', 'bezier', 'bspline', 'catmull-rom']);
    assert.deepEqual([...TRACK_TYPES], ['hermite', 'bezier', 'catmull-rom', 'bspline', 'linear', 'step']);
    // A curve kind is a track kind, but for the Bezier curve's curvature joint (G2: a shape's, not a
    // function of time's).
    for (const k of CURVE_KINDS) {
      const t = trackKind(k.type);
      if (k.type !== 'bezier') { assert.equal(t, k, `${k.type}: a curve kind is a track kind`); continue; }
      assert.deepEqual({ ...t, continuities: null, continuityIds: null }, { ...k, continuities: null, continuityIds: null });
      assert.deepEqual([...t.continuityIds, 'G2'], [...k.continuityIds]);
    }
    assert.deepEqual(curveKind('bezier').continuities.at(-1), { id: 'G2', label: 'Curvature (G2)', short: 'Curvature' });
  });
  test('continuities and labels, exactly as the UI shows them', () => {
    const table = Object.fromEntries(TRACK_KINDS.map((k) => [k.type, k.continuities.map((c) => [c.id, c.label, c.short])]));
    assert.deepEqual(table, {
      hermite: [['C0', 'Corner (C0)', 'Corner'], ['G1', 'Aligned (G1)', 'Aligned'], ['C1', 'Matching derivatives (C1)', 'Matching derivatives']],
      bezier: [['C0', 'Corner (C0)', 'Corner'], ['G1', 'Aligned (G1)', 'Aligned'], ['C1', 'Matching derivatives (C1)', 'Matching derivatives']],
      bspline: [['C0', 'Corner (C0)', 'Corner'], ['C2', 'Smooth (C2)', 'Smooth']],
      'catmull-rom': [['C0', 'Corner (C0)', 'Corner'], ['C1', 'Smooth (C1)', 'Smooth']],
      linear: [['C0', 'Corner (C0)', 'Corner']],
      step: [['C0', 'Corner (C0)', 'Corner']],
    });
    assert.deepEqual({ ...TRACK_SMOOTH }, { hermite: 'C1', bezier: 'C1', 'catmull-rom': 'C1', bspline: 'C2', linear: 'C0', step: 'C0' });
    assert.deepEqual(TRACK_KINDS.map((k) => k.label), ['Hermite', 'Bezier', 'Catmull-Rom', 'B-spline', 'Linear', 'Step']);
  });
  test('the smooth default is the last (smoothest) continuity of every kind', () => {
    for (const k of TRACK_KINDS) assert.equal(k.smooth, k.continuityIds.at(-1), k.type);
  });
  test('unknown types, prototype names included, have no kind', () => {
    for (const t of ['nurbs', '__proto__', 'toString', 'constructor', '', undefined, null, 3]) {
      assert.equal(curveKind(t), null, String(t));
      assert.equal(trackKind(t), null, String(t));
      assert.equal(hasHandles(t), false, String(t));
    }
    assert.equal(curveKind('linear'), null, 'linear is a track kind only');
    const c = { id: 'c', type: 'bezier', closed: false, keys: [{ p: [0, 0], in: [0, 0], out: [1, 0], continuity: 'C1' }, { p: [3, 0], in: [2, 0], out: [3, 0], continuity: 'C1' }] };
    for (const t of ['toString', '__proto__', 'linear']) assert.throws(() => convert(c, t), /unknown curve type/, `convert to ${t}`);
    assert.deepEqual(continuityOptions('nurbs'), []);
  });
  test('the table is frozen', () => {
    for (const k of TRACK_KINDS) {
      assert.ok(Object.isFrozen(k) && Object.isFrozen(k.continuities) && Object.isFrozen(k.continuityIds), k.type);
      for (const c of k.continuities) assert.ok(Object.isFrozen(c), `${k.type} ${c.id}`);
    }
    assert.ok(Object.isFrozen(CURVE_KINDS) && Object.isFrozen(TRACK_KINDS) && Object.isFrozen(CURVE_CONTINUITY));
  });
});

describe('kinds: each kind\'s basis is the one in bases.js', () => {
  test('BASIS_OF_TYPE and the bases\' own metadata come from the kinds', () => {
    assert.deepEqual([...BASES_TYPES], [...CURVE_TYPES]);
    for (const k of CURVE_KINDS) {
      const b = BASES[k.basis];
      assert.equal(BASIS_OF_TYPE[k.type], b, k.type);
      assert.equal(b.type, k.type);
      assert.equal(b.label, k.label);
      assert.equal(b.degree, k.degree);
      assert.equal(b.interpolating, k.interpolating);
      assert.equal(b.continuity, k.smooth);
      assert.deepEqual([...b.keyContinuity], [...k.continuityIds]);
    }
    for (const k of TRACK_KINDS.filter((x) => !curveKind(x.type))) assert.equal(k.basis, null, `${k.type} has no basis`);
  });
  test('a curve of each kind is evaluated with that basis: coefficients are M · G to 1e-12', () => {
    const pts = [[0, 0], [3, 7], [9, -2], [12, 5], [20, 1]];
    for (const k of CURVE_KINDS) {
      const c = restore(doc([curve(k.type, pts.map((p, i) => ({ p, in: [p[0] - 1, p[1] + i], out: [p[0] + 2, p[1] - i] })))])).curves[0];
      const s = structure(c);
      assert.equal(s.basis, BASES[k.basis], k.type);
      const { coef, count } = compile(c);
      const M = BASES[k.basis].matrix;
      for (let i = 0; i < count; i++) {
        // The geometry vector, by the definitions of segments.js's header.
        const a = c.keys[i], b = c.keys[(i + 1) % c.keys.length];
        const G = s.refs ? [0, 1, 2, 3].map((j) => c.keys[s.refs[4 * i + j]].p)
          : k.type === 'bezier' ? [a.p, a.out, b.in, b.p] : [a.p, b.p, a.out, b.in];
        for (let r = 0; r < 4; r++) for (let d = 0; d < 2; d++) {
          const want = M[4 * r] * G[0][d] + M[4 * r + 1] * G[1][d] + M[4 * r + 2] * G[2][d] + M[4 * r + 3] * G[3][d];
          assert.ok(Math.abs(coef[8 * i + 4 * d + r] - want) <= 1e-12 * Math.max(1, Math.abs(want)), `${k.type} segment ${i} row ${r}`);
        }
      }
    }
  });
});

describe('kinds: restore accepts exactly the allowed continuities', () => {
  test('the document\'s lists are the table\'s', () => {
    assert.deepEqual([...DOC_TYPES], [...CURVE_TYPES]);
    assert.deepEqual(CONTINUITY, CURVE_CONTINUITY);
    assert.deepEqual(DEFAULT_CONTINUITY, CURVE_SMOOTH);
    assert.deepEqual([...SCENE_TYPES], [...TRACK_TYPES]);
    assert.deepEqual(SCENE_CONTINUITY, TRACK_CONTINUITY);
    assert.deepEqual(DEFAULT_TRACK_CONTINUITY, TRACK_SMOOTH);
  });
  for (const k of CURVE_KINDS) {
    test(`${k.type} curve: keeps ${k.continuityIds.join(', ')}, defaults to ${k.smooth}, refuses the rest`, () => {
      const keys = [...k.continuityIds.map((continuity, i) => ({ p: [i, 0], continuity })), { p: [9, 9] }];
      const out = restore(doc([curve(k.type, keys)])).curves[0].keys;
      assert.deepEqual(out.map((key) => key.continuity), [...k.continuityIds, k.smooth]);
      for (const key of out) assert.equal('in' in key && 'out' in key, hasHandles(k.type), `${k.type}: handles as the kind says`);
      const allowed = k.continuityIds.map((c) => `"${c}"`).join(', ');
      for (const bad of [...ALL_CONTINUITIES.filter((c) => !k.continuityIds.includes(c)), 'c1', 'smooth', null]) {
        assert.throws(() => restore(doc([curve(k.type, [{ p: [0, 0] }, { p: [1, 1], continuity: bad }])])),
          (e) => e instanceof DocumentError && e.message === `curves[0].keys[1].continuity: expected one of ${allowed} for a ${k.type} curve`, `${k.type} ${bad}`);
      }
    });
  }
  test('an unknown curve type is refused with the list of the table\'s types', () => {
    for (const type of ['linear', 'nurbs', '__proto__']) {
      assert.throws(() => restore(doc([curve(type, [{ p: [0, 0] }])])),
        { message: 'curves[0].type: expected one of "hermite", "bezier", "bspline", "catmull-rom"' }, type);
    }
  });
  for (const k of TRACK_KINDS) {
    test(`${k.type} track: keeps ${k.continuityIds.join(', ')}, defaults to ${k.smooth}, refuses the rest`, () => {
      const keys = [...k.continuityIds.map((continuity, i) => ({ time: i, value: 0, continuity })), { time: 4, value: 1 }];
      const out = restore(trackDoc(k.type, keys)).animation.tracks[0].keys;
      assert.deepEqual(out.map((key) => key.continuity), [...k.continuityIds, k.smooth]);
      for (const bad of ALL_CONTINUITIES.filter((c) => !k.continuityIds.includes(c))) {
        assert.throws(() => restore(trackDoc(k.type, [{ time: 0, value: 0, continuity: bad }])),
          (e) => e instanceof DocumentError && e.message.startsWith('animation.tracks[0].keys[0].continuity: expected')
            && e.message.endsWith(`for a ${k.type} track`) && k.continuityIds.every((c) => e.message.includes(`"${c}"`)), `${k.type} ${bad}`);
      }
    });
  }
});

describe('kinds: the other consumers agree', () => {
  test('keys.js: SMOOTH, HAS_HANDLES and makeKey\'s default', () => {
    assert.deepEqual({ ...SMOOTH }, { ...CURVE_SMOOTH });
    for (const k of CURVE_KINDS) {
      assert.equal(HAS_HANDLES(k.type), k.handles !== null, k.type);
      assert.equal(makeKey(k.type, [1, 2]).continuity, k.smooth, k.type);
      assert.equal(documentKey(k.type, [1, 2]).continuity, k.smooth, k.type);
      assert.deepEqual(makeKey(k.type, [1, 2]), documentKey(k.type, [1, 2]), `${k.type}: both key builders agree on a bare key`);
    }
    assert.deepEqual(CURVE_KINDS.filter((k) => k.handles).map((k) => [k.type, k.handles]), [['hermite', 'rates'], ['bezier', 'points']]);
  });
  test('documentKey refuses a continuity its type does not allow', () => {
    for (const k of CURVE_KINDS) {
      for (const c of ALL_CONTINUITIES) {
        if (k.continuityIds.includes(c)) assert.equal(documentKey(k.type, [0, 0], { continuity: c }).continuity, c);
        else assert.throws(() => documentKey(k.type, [0, 0], { continuity: c }), RangeError, `${k.type} ${c}`);
      }
    }
  });
  test('edit.js setContinuity accepts exactly the allowed continuities', () => {
    for (const k of CURVE_KINDS) {
      const c = restore(doc([curve(k.type, [{ p: [0, 0] }, { p: [5, 5] }, { p: [10, 0] }])])).curves[0];
      for (const x of ALL_CONTINUITIES) {
        if (k.continuityIds.includes(x)) assert.equal(setContinuity(c, 1, x).keys[1].continuity, x, `${k.type} ${x}`);
        else assert.throws(() => setContinuity(c, 1, x), new RegExp(`not one of ${k.continuityIds.join(', ')} for a ${k.type} curve`), `${k.type} ${x}`);
      }
    }
  });
  test('the toolbar\'s continuity menu is the table\'s, labels included', () => {
    for (const k of CURVE_KINDS) {
      assert.deepEqual(toolbarOptions(k.type), k.continuities.map((c) => [c.id, c.label]), k.type);
    }
    assert.deepEqual(toolbarOptions('bspline'), [['C0', 'Corner (C0)'], ['C2', 'Smooth (C2)']]);
    assert.deepEqual(toolbarOptions('catmull-rom'), [['C0', 'Corner (C0)'], ['C1', 'Smooth (C1)']]);
    assert.deepEqual(CONTINUITY_LABELS, { C0: 'Corner (C0)', G1: 'Aligned (G1)', C1: 'Matching derivatives (C1)', G2: 'Curvature (G2)' });
  });
  test('the timeline\'s track menu and the graph editor\'s names are the table\'s', () => {
    assert.deepEqual(TRACK_TYPE_OPTIONS, TRACK_KINDS.map((k) => [k.type, k.label]));
    assert.equal(continuityShort('catmull-rom', 'C1'), 'Smooth');
    assert.equal(continuityShort('bspline', 'C2'), 'Smooth');
    assert.equal(continuityShort('bezier', 'C1'), 'Matching derivatives');
    assert.equal(continuityShort('step', 'C0'), 'Corner');
    assert.equal(continuityShort('nurbs', 'C1'), 'C1', 'unknown: the id itself');
  });
  test('the graph edits each track kind as a curve kind that allows the track\'s continuities', () => {
    for (const k of TRACK_KINDS) {
      const as = GRAPH_CURVE_TYPE[k.type];
      assert.equal(as, k.editedAs, k.type);
      assert.ok(curveKind(as), `${k.type} is edited as a curve kind`);
      for (const c of k.continuityIds) assert.ok(curveKind(as).continuityIds.includes(c), `${k.type} ${c} survives the graph`);
    }
  });
  test('every track kind evaluates (linear is the chord, step holds), an unknown type is refused', () => {
    for (const k of TRACK_KINDS) {
      const track = restore(trackDoc(k.type, [{ time: 0, value: 0 }, { time: 2, value: 4 }])).animation.tracks[0];
      assert.equal(valueAt(track, 0), 0, k.type);
      assert.equal(valueAt(track, 2), 4, k.type);
    }
    const at = (type, time) => valueAt(restore(trackDoc(type, [{ time: 0, value: 0 }, { time: 2, value: 4 }])).animation.tracks[0], time);
    assert.equal(at('linear', 0.5), 1);
    assert.equal(at('step', 1.999), 0);
    assert.throws(() => valueAt({ type: 'toString', keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] }, 0.5), /unknown track type/);
  });
});
