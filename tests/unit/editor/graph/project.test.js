// The graph editor's document view: tracks as curves over (time, value) and back. Round trips
// give back the same document; dragged keys are stopped before their neighbours (or sorted);
// Bezier handles stay in their spans; Hermite rates are slopes times the span; frame snapping.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { restore } from '../../../../src/doc/restore.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { pointAt } from '../../../../src/splines/index.js';
import { moveKeys, setHandle } from '../../../../src/doc/commands.js';
import { valueAt } from '../../../../src/anim/tracks.js';
import { projectTracks, putTracks, createDocView, orderTimes, trackOfCurve } from '../../../../src/editor/graph/project.js';
import { conversionMessage } from '../../../../src/editor/graph/conversion.js';
import { setTrackType } from '../../../../src/doc/tracks.js';

const square = { id: 'c1', type: 'bezier', closed: true, keys: [[0, 0], [10, 0], [10, 10]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) };
function animDoc(tracks) {
  return restore({
    format: 'spline-studio', version: 2, curves: [square],
    scene: { nodes: [{ id: 'n1', shape: { curves: ['c1'] } }] },
    animation: { duration: 4, fps: 30, tracks },
  });
}
const bez = { id: 'tb', node: 'n1', channel: 'translate.y', type: 'bezier', keys: [
  { time: 0, value: 0, in: [0, 0], out: [0.5, 0] },
  { time: 1.5, value: 100, in: [1, 100], out: [2, 100] },
  { time: 3, value: 0, in: [2.5, 0], out: [3, 0] },
] };
const her = { id: 'th', node: 'n1', channel: 'rotate', type: 'hermite', keys: [
  { time: 0, value: 0, in: 0, out: 10 }, { time: 1, value: 45, in: 30, out: 30 }, { time: 3, value: 0, in: -5, out: 0 },
] };
const lin = { id: 'tl', node: 'n1', channel: 'opacity', type: 'linear', keys: [{ time: 0, value: 1 }, { time: 2, value: 0.25 }] };
const stp = { id: 'ts', node: 'n1', channel: 'scale.x', type: 'step', keys: [{ time: 0, value: 1 }, { time: 1, value: 2 }, { time: 2, value: 1.5 }] };
const doc = animDoc([bez, her, lin, stp]);
const ids = ['tb', 'th', 'tl', 'ts'];
const view = (opts = {}) => createDocView({ ids: () => ids, options: () => opts });
const trackIn = (d, id) => d.animation.tracks.find((t) => t.id === id);
const curveIn = (p, id) => p.curves.find((c) => c.id === id);

describe('graph: projection', () => {
  test('one curve per shown track, in order; ids of no track skipped', () => {
    const p = projectTracks(doc, ['th', 'nope', 'tb']);
    assert.deepEqual(p.curves.map((c) => [c.id, c.type]), [['th', 'hermite'], ['tb', 'bezier']]);
    const b = curveIn(p, 'tb');
    assert.deepEqual(b.keys[1], { p: [1.5, 100], in: [1, 100], out: [2, 100], continuity: 'C1' });
    assert.equal(trackOfCurve(b), trackIn(doc, 'tb'));
  });

  test('linear and step tracks are curves of corner points; unchanged tracks keep their curve', () => {
    const p = projectTracks(doc, ids);
    for (const id of ['tl', 'ts']) {
      const c = curveIn(p, id);
      assert.equal(c.type, 'catmull-rom');
      assert.ok(c.keys.every((k) => k.continuity === 'C0' && !('in' in k)));
    }
    assert.equal(curveIn(projectTracks(doc, ['tl']), 'tl'), curveIn(p, 'tl'));
  });

  test('hermite slopes become rates [dt, slope dt] of the segment on each side, and the curve is the track', () => {
    const c = curveIn(projectTracks(doc, ['th']), 'th');
    assert.deepEqual(c.keys[1].in, [1, 30]);
    assert.deepEqual(c.keys[1].out, [2, 60]);
    assert.deepEqual(c.keys[0].out, [1, 10]);
    const track = trackIn(doc, 'th');
    for (let u = 0; u <= 1; u += 1 / 64) {
      const [t, v] = pointAt(c, u);
      assert.ok(Math.abs(v - valueAt(track, t)) < 1e-9, `u ${u}: ${v} vs ${valueAt(track, t)}`);
    }
  });
});

describe('graph: put', () => {
  test('a round trip get -> put gives back the same document, also through a copy', () => {
    const v = view({ snap: true });
    assert.equal(v.put(doc, v.get(doc)), doc);
    assert.equal(v.put(doc, structuredClone(v.get(doc))), doc);
    const ball = restore(readFileSync(new URL('../../../../examples/ball.json', import.meta.url), 'utf8'));
    const all = createDocView({ ids: (d) => d.animation.tracks.map((t) => t.id), options: () => ({ snap: true }) });
    assert.equal(all.put(ball, structuredClone(all.get(ball))), ball);
  });

  test('a moved key: time and value from the curve, handles along; the document stays valid', () => {
    const v = view();
    const out = v.put(doc, moveKeys(v.get(doc), 'tb', [1], [0.25, -20]));
    const k = trackIn(out, 'tb').keys[1];
    assert.deepEqual(k, { time: 1.75, value: 80, in: [1.25, 80], out: [2.25, 80], continuity: 'C1' });
    assert.equal(trackIn(out, 'th'), trackIn(doc, 'th')); // untouched tracks shared
    checkAnimation(out);
  });

  test('a key dragged past its neighbour stops before it (keys moved together keep their spacing)', () => {
    const v = view();
    let out = v.put(doc, moveKeys(v.get(doc), 'tl', [0], [5, 0]));
    const keys = trackIn(out, 'tl').keys;
    assert.ok(keys[0].time < keys[1].time && keys[1].time === 2 && keys[0].time > 1.99, JSON.stringify(keys));
    out = v.put(doc, moveKeys(v.get(doc), 'ts', [0, 1], [3, 0]));
    const t = trackIn(out, 'ts').keys.map((k) => k.time);
    assert.ok(Math.abs(t[1] - t[0] - 1) < 1e-9 && t[1] < 2, JSON.stringify(t));
    checkAnimation(out);
  });

  test('keys moved by different amounts are sorted by time', () => {
    assert.deepEqual(orderTimes([3, 1.5, 2], [0, 1, 2]), [1.5, 2, 3]);
    assert.deepEqual(orderTimes([3, 1, 2], [0, 1, 2]), [0.9999, 1, 2]); // one key moved: stopped before its neighbour
    assert.deepEqual(orderTimes([0, 1.4, 2], [0, 1, 2], { snap: true, fps: 10 }), [0, 1.4, 2]);
  });

  test('a Bezier handle pulled past the next key is shortened back into its span, slope kept', () => {
    const v = view();
    const edited = setHandle(v.get(doc), 'tb', 0, 'out', [3, 60]);
    const k = trackIn(v.put(doc, edited), 'tb').keys[0];
    assert.equal(k.out[0], 1.5);
    assert.ok(Math.abs(k.out[1] / k.out[0] - 20) < 1e-9, JSON.stringify(k.out)); // 60 / 3
    const back = setHandle(v.get(doc), 'tb', 1, 'in', [-1, 50]);
    const k1 = trackIn(v.put(doc, back), 'tb').keys[1];
    assert.ok(k1.in[0] >= 0 && k1.in[0] <= 1.5, JSON.stringify(k1));
  });

  test('a Hermite rate becomes a slope: value / time of the rate', () => {
    const v = view();
    // The out rate of key 1 pulled to [0.5, 2] (its handle sits at p + rate / 3): slope 4.
    const edited = setHandle(v.get(doc), 'th', 1, 'out', [1 + 0.5 / 3, 45 + 2 / 3]);
    const k = trackIn(v.put(doc, edited), 'th').keys[1];
    assert.ok(Math.abs(k.out - 4) < 1e-9 && Math.abs(k.in - 4) < 1e-9, JSON.stringify(k)); // C1: the in side follows
    // Pointing back in time: as steep as allowed, never NaN.
    const steep = setHandle(v.get(doc), 'th', 0, 'out', [-0.1, 10]);
    const s = trackIn(v.put(doc, steep), 'th').keys[0].out;
    assert.ok(Number.isFinite(s) && s > 1e6, String(s));
  });

  test('frame snapping puts moved keys on whole frames, handles along; unmoved keys stay', () => {
    const snapped = view({ snap: true }), free = view({ snap: false });
    const ed = moveKeys(snapped.get(doc), 'tb', [1], [0.013, 0]);
    const k = trackIn(snapped.put(doc, ed), 'tb').keys[1];
    assert.equal(k.time, 1.5); // 1.513 s is nearest to frame 45
    assert.deepEqual(k.in, [1, 100]);
    assert.equal(trackIn(free.put(doc, ed), 'tb').keys[1].time, 1.513);
    const k2 = trackIn(snapped.put(doc, moveKeys(snapped.get(doc), 'tb', [1], [0.03, 0])), 'tb').keys[1];
    assert.ok(Math.abs(k2.time * 30 - Math.round(k2.time * 30)) < 1e-9 && Math.abs(k2.in[0] - (k2.time - 0.5)) < 1e-9, JSON.stringify(k2));
  });

  test('continuity the track type does not allow becomes its default; no keys left removes the track', () => {
    const v = view();
    const p = v.get(doc);
    const c = curveIn(p, 'tl');
    const edited = { ...p, curves: p.curves.map((x) => (x === c ? { ...c, keys: c.keys.map((k) => ({ ...k, continuity: 'C1' })) } : x)) };
    assert.ok(trackIn(v.put(doc, edited), 'tl').keys.every((k) => k.continuity === 'C0'));
    const gone = { ...p, curves: p.curves.map((x) => (x.id === 'ts' ? { ...x, keys: [] } : x)) };
    assert.equal(trackIn(v.put(doc, gone), 'ts'), undefined);
    assert.equal(putTracks(doc, p, p), doc);
  });
});

describe('graph: type conversion messages', () => {
  test('exact where it can be, else the closest fit with how far it moved', () => {
    const h = trackIn(doc, 'th');
    const asBezier = trackIn(setTrackType(doc, 'th', 'bezier'), 'th');
    assert.match(conversionMessage('Rotation', h, asBezier, 'Bezier'), /exactly the same/);
    const asSpline = trackIn(setTrackType(doc, 'th', 'bspline'), 'th');
    assert.match(conversionMessage('Rotation', h, asSpline, 'B-spline'), /closest fit.*moved by up to \d/);
  });
});
