// The fields issue 16 adds to the document (version 3): a Catmull-Rom curve's parameterization, a
// track's timing and parameterization. restore() keeps each only on the types it shapes and only
// when not its default, refuses unknown values with the path, and the commands that set them.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore, VERSION } from '../../../src/doc/restore.js';
import { setCurveProps, convertCurve } from '../../../src/doc/commands.js';
import { setTrackProps, setTrackType } from '../../../src/doc/tracks.js';
import { valueAt } from '../../../src/anim/tracks.js';

const doc = (fields) => ({ format: 'spline-studio', version: VERSION, ...fields });
const cr = (extra = {}) => ({ id: 'c', type: 'catmull-rom', keys: [{ p: [0, 0] }, { p: [10, 5] }, { p: [11, 5] }, { p: [30, 0] }], ...extra });
const withTrack = (track) => doc({ scene: { nodes: [{ id: 'n' }] }, animation: { tracks: [{ id: 't', node: 'n', channel: 'rotate', keys: [{ time: 0, value: 0 }, { time: 1, value: 4 }, { time: 1.25, value: 12 }, { time: 3, value: 24 }], ...track }] } });

describe('restore: parameterization of a Catmull-Rom curve', () => {
  test('kept when centripetal or chordal, right after the type; uniform and absent read as none', () => {
    for (const p of ['centripetal', 'chordal']) {
      const c = restore(doc({ curves: [cr({ parameterization: p })] })).curves[0];
      assert.equal(c.parameterization, p);
      assert.deepEqual(Object.keys(c).slice(0, 4), ['id', 'name', 'type', 'parameterization']);
    }
    assert.equal('parameterization' in restore(doc({ curves: [cr({ parameterization: 'uniform' })] })).curves[0], false);
    assert.equal('parameterization' in restore(doc({ curves: [cr()] })).curves[0], false);
  });
  test('dropped on other types; an unknown value is refused with the path', () => {
    const c = restore(doc({ curves: [{ type: 'bspline', parameterization: 'centripetal', keys: [{ p: [0, 0] }] }] })).curves[0];
    assert.equal('parameterization' in c, false);
    assert.throws(() => restore(doc({ curves: [cr({ parameterization: 'spiral' })] })),
      { message: 'curves[0].parameterization: expected one of "uniform", "centripetal", "chordal"' });
  });
  test('setCurveProps sets it (one edit), uniform removes it, and refuses it for other types', () => {
    const d = restore(doc({ curves: [cr(), { id: 'b', type: 'bezier', keys: [{ p: [0, 0] }] }] }));
    const c = setCurveProps(d, 'c', { parameterization: 'centripetal' });
    assert.equal(c.curves[0].parameterization, 'centripetal');
    assert.deepEqual(restore(c), c);
    assert.equal('parameterization' in setCurveProps(c, 'c', { parameterization: 'uniform' }).curves[0], false);
    assert.throws(() => setCurveProps(d, 'b', { parameterization: 'centripetal' }), /a parameterization is a setting of Catmull-Rom curves/);
    assert.throws(() => setCurveProps(d, 'c', { parameterization: 'wobbly' }), /expected one of uniform, centripetal, chordal/);
  });
  test('a conversion to another type drops it, and back restores it', () => {
    const d = setCurveProps(restore(doc({ curves: [cr()] })), 'c', { parameterization: 'chordal' });
    const b = convertCurve(d, 'c', 'bezier');
    assert.equal(b.exact, true);
    assert.equal('parameterization' in b.doc.curves[0], false);
    assert.deepEqual(restore(b.doc), b.doc);
    const back = convertCurve(b.doc, 'c', 'catmull-rom');
    assert.equal(back.doc.curves[0].parameterization, 'chordal');
  });
});

describe('restore: timing and parameterization of a track', () => {
  test('timing "uniform" is kept on catmull-rom and bspline tracks; "time" (the default) is not written', () => {
    for (const type of ['catmull-rom', 'bspline']) {
      assert.equal(restore(withTrack({ type, timing: 'uniform' })).animation.tracks[0].timing, 'uniform');
      assert.equal('timing' in restore(withTrack({ type, timing: 'time' })).animation.tracks[0], false);
    }
    assert.equal('timing' in restore(withTrack({ type: 'hermite', timing: 'uniform' })).animation.tracks[0], false, 'dropped on other types');
    assert.throws(() => restore(withTrack({ type: 'bspline', timing: 'even' })), { message: 'animation.tracks[0].timing: expected one of "time", "uniform" for a bspline track' });
  });
  test('parameterization is kept on catmull-rom tracks when not uniform', () => {
    assert.equal(restore(withTrack({ type: 'catmull-rom', parameterization: 'centripetal' })).animation.tracks[0].parameterization, 'centripetal');
    assert.equal('parameterization' in restore(withTrack({ type: 'bspline', parameterization: 'centripetal' })).animation.tracks[0], false);
    assert.throws(() => restore(withTrack({ type: 'catmull-rom', parameterization: 'x' })), /animation\.tracks\[0\]\.parameterization: expected one of "uniform", "centripetal", "chordal" for a catmull-rom track/);
  });
  test('a version 2 document with uneven Catmull-Rom keys moves smoothly now; timing "uniform" gives its old motion back', () => {
    const v2 = { ...withTrack({ type: 'catmull-rom' }), version: 2 };
    const now = restore(v2), old = setTrackProps(now, 't', { timing: 'uniform' });
    const t = now.animation.tracks[0], o = old.animation.tracks[0], h = 1e-6;
    const slope = (tr, x) => (valueAt(tr, x + h) - valueAt(tr, x - h)) / (2 * h);
    const rightOf = (tr, x) => (valueAt(tr, x + h) - valueAt(tr, x)) / h, leftOf = (tr, x) => (valueAt(tr, x) - valueAt(tr, x - h)) / h;
    assert.ok(Math.abs(rightOf(t, 1) - leftOf(t, 1)) < 1e-3, 'smooth at 1 s');
    assert.ok(Math.abs(rightOf(o, 1) - 24) < 1e-3 && Math.abs(leftOf(o, 1) - 6) < 1e-3, 'the old hitch: 6 then 24');
    assert.ok(Number.isFinite(slope(t, 2)));
  });
  test('setTrackProps sets and clears them; a type change drops what the new type does not have', () => {
    const d = restore(withTrack({ type: 'catmull-rom' }));
    const a = setTrackProps(d, 't', { timing: 'uniform', parameterization: 'chordal' });
    assert.deepEqual([a.animation.tracks[0].timing, a.animation.tracks[0].parameterization], ['uniform', 'chordal']);
    assert.deepEqual(restore(a), a);
    const b = setTrackProps(a, 't', { timing: 'time', parameterization: 'uniform' }).animation.tracks[0];
    assert.equal('timing' in b || 'parameterization' in b, false);
    const bs = setTrackType(a, 't', 'bspline').animation.tracks[0];
    assert.equal(bs.timing, 'uniform');
    assert.equal('parameterization' in bs, false);
    const hm = setTrackType(a, 't', 'hermite').animation.tracks[0];
    assert.equal('timing' in hm || 'parameterization' in hm, false);
    assert.throws(() => setTrackProps(setTrackType(d, 't', 'linear'), 't', { timing: 'uniform' }), /timing is a setting of Catmull-Rom and B-spline tracks/);
    assert.throws(() => setTrackProps(d, 't', { timing: 'soon' }), /timing: expected time, uniform/);
  });
});
