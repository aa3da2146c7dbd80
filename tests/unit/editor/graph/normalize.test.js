// Normalize (issue 15, defect 10): each track shown scaled into -1..1 (normalize.js), and the
// graph's document view (project.js) writing edits back in the track's own units, exactly where
// the edit did not touch a value. Edge auto-pan (autopan.js) with an injected frame clock.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../../src/doc/restore.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { pointAt } from '../../../../src/splines/index.js';
import { moveKeys, setHandle, setKeyPosition } from '../../../../src/doc/commands.js';
import { valueAt } from '../../../../src/anim/tracks.js';
import { normalization, toShown, toValue } from '../../../../src/editor/graph/normalize.js';
import { projectTracks, createDocView, normOfCurve, shownValueAt } from '../../../../src/editor/graph/project.js';
import { createAutoPan } from '../../../../src/editor/graph/autopan.js';

const square = { id: 'c1', type: 'bezier', closed: true, keys: [[0, 0], [10, 0], [10, 10]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) };
const bez = { id: 'tb', node: 'n1', channel: 'translate.x', type: 'bezier', keys: [
  { time: 0, value: -90, in: [0, -90], out: [0.5, -90] },
  { time: 1.5, value: 1370, in: [1, 1500], out: [2, 1240] },
  { time: 3, value: 200, in: [2.5, 200], out: [3, 200] },
] };
const her = { id: 'th', node: 'n1', channel: 'rotate', type: 'hermite', keys: [
  { time: 0, value: 0, in: 0, out: 10 }, { time: 1, value: 45, in: 30, out: 30 }, { time: 3, value: 0, in: -5, out: 0 },
] };
const lin = { id: 'tl', node: 'n1', channel: 'scale.x', type: 'linear', keys: [{ time: 0, value: 1 }, { time: 2, value: 1.2 }] };
const flat = { id: 'tf', node: 'n1', channel: 'opacity', type: 'linear', keys: [{ time: 0, value: 0.5 }, { time: 2, value: 0.5 }] };
const doc = restore({
  format: 'spline-studio', version: 2, curves: [square],
  scene: { nodes: [{ id: 'n1', shape: { curves: ['c1'] } }] },
  animation: { duration: 4, fps: 30, tracks: [bez, her, lin, flat] },
});
const trackIn = (d, id) => d.animation.tracks.find((t) => t.id === id);
const ids = ['tb', 'th', 'tl', 'tf'];
const normView = () => createDocView({ ids: () => ids, norm: normalization });

/** The function's range between its first and last keys, densely sampled (the definition). */
function range(track) {
  const a = track.keys[0].time, b = track.keys[track.keys.length - 1].time;
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i <= 20000; i++) { const v = valueAt(track, a + ((b - a) * i) / 20000); lo = Math.min(lo, v); hi = Math.max(hi, v); }
  return { lo, hi };
}

describe('normalization', () => {
  test('maps the function between the first and last keys onto -1..1 (to sampling accuracy)', () => {
    for (const id of ['tb', 'th', 'tl']) {
      const t = trackIn(doc, id), n = normalization(t), { lo, hi } = range(t);
      const tol = 2e-3 * (hi - lo);
      assert.ok(Math.abs(toShown(n, lo) + 1) * n.half < tol && Math.abs(toShown(n, hi) - 1) * n.half < tol, `${id}: ${lo}..${hi} -> ${toShown(n, lo)}..${toShown(n, hi)}`);
    }
    // Linear: the keys are the extremes, to rounding.
    const n = normalization(trackIn(doc, 'tl'));
    assert.ok(Math.abs(toShown(n, 1) + 1) < 1e-12 && Math.abs(toShown(n, 1.2) - 1) < 1e-12);
  });
  test('a flat track is shown at 0 with scale 1 (Blender: factor 1)', () => {
    const n = normalization(trackIn(doc, 'tf'));
    assert.deepEqual(n, { mid: 0.5, half: 1 });
    assert.equal(toShown(n, 0.5), 0);
  });
  test('toValue inverts toShown to rounding', () => {
    const n = normalization(trackIn(doc, 'tb'));
    for (const v of [-90, 0, 1370, 1234.5678]) assert.ok(Math.abs(toValue(n, toShown(n, v)) - v) <= 1e-12 * Math.max(1, Math.abs(v)));
    assert.equal(toShown(null, 5), 5);
  });
  test('cached per track object', () => assert.equal(normalization(trackIn(doc, 'th')), normalization(trackIn(doc, 'th'))));
});

describe('normalized projection', () => {
  test('curves are the tracks scaled: keys, Bezier handles, Hermite rates; the drawn function is the scaled track', () => {
    const p = projectTracks(doc, ids, { norm: normalization });
    for (const c of p.curves) {
      const t = trackIn(doc, c.id), n = normOfCurve(c);
      assert.deepEqual(n, normalization(t));
      c.keys.forEach((k, i) => assert.ok(Math.abs(k.p[1] - toShown(n, t.keys[i].value)) < 1e-12));
      if (c.type === 'hermite' || c.type === 'bezier') {
        for (let u = 0; u <= 1; u += 1 / 64) {
          const [time, v] = pointAt(c, u);
          assert.ok(Math.abs(v - toShown(n, valueAt(t, time))) < 1e-9, `${c.id} u ${u}`);
        }
      }
      for (const time of [0, 0.7, 1.9]) assert.ok(Math.abs(shownValueAt(c, time) - toShown(n, valueAt(t, time))) < 1e-12);
    }
    // The plain projection is another curve, not replaced by the normalized one.
    const plain = projectTracks(doc, ['tb']).curves[0];
    assert.equal(normOfCurve(plain), null);
    assert.equal(plain.keys[1].p[1], 1370);
    assert.equal(projectTracks(doc, ['tb'], { norm: normalization }).curves[0], p.curves[0]);
  });
  test('a round trip gives back the very same document', () => {
    const v = normView();
    assert.equal(v.put(doc, v.get(doc)), doc);
    assert.equal(v.put(doc, structuredClone(v.get(doc))), doc);
  });
  test('a key moved in value is written back in real units; what the edit did not touch stays exact', () => {
    const v = normView(), n = normalization(trackIn(doc, 'tb'));
    const out = v.put(doc, moveKeys(v.get(doc), 'tb', [1], [0, -0.5]));
    const k = trackIn(out, 'tb').keys[1], k0 = trackIn(doc, 'tb').keys[1];
    assert.ok(Math.abs(k.value - (k0.value - 0.5 * n.half)) < 1e-9, `${k.value}`);
    assert.ok(Math.abs(k.in[1] - (k0.in[1] - 0.5 * n.half)) < 1e-9 && Math.abs(k.out[1] - (k0.out[1] - 0.5 * n.half)) < 1e-9, 'handles along');
    assert.deepEqual(trackIn(out, 'tb').keys[0], trackIn(doc, 'tb').keys[0]);
    assert.equal(trackIn(out, 'th'), trackIn(doc, 'th'));
    // A move in time only keeps the value bit for bit (never through mid + shown * half).
    const t = v.put(doc, moveKeys(v.get(doc), 'tb', [1], [0.1, 0]));
    assert.equal(trackIn(t, 'tb').keys[1].value, k0.value);
    assert.deepEqual(trackIn(t, 'tb').keys[1].in.map((x, i) => (i ? x : null)), [null, k0.in[1]]);
    checkAnimation(out);
  });
  test('a Hermite rate edited while normalized is the real slope', () => {
    const v = normView(), n = normalization(trackIn(doc, 'th'));
    // The out rate of key 1 (shown) pulled to [0.5, 1] (handle at p + rate / 3): shown slope 2, real 2 * half.
    const c = v.get(doc).curves.find((x) => x.id === 'th'), p = c.keys[1].p;
    const out = v.put(doc, setHandle(v.get(doc), 'th', 1, 'out', [p[0] + 0.5 / 3, p[1] + 1 / 3]));
    const k = trackIn(out, 'th').keys[1];
    assert.ok(Math.abs(k.out - 2 * n.half) < 1e-9, `${k.out} vs ${2 * n.half}`);
  });
  test('setting a value on the plain projection is exact (the Value field while normalized)', () => {
    const plain = projectTracks(doc, ['tb']);
    const v = createDocView({ ids: () => ['tb'] });
    const out = v.put(doc, setKeyPosition(plain, 'tb', 1, [1.5, 123.456789]));
    assert.equal(trackIn(out, 'tb').keys[1].value, 123.456789);
  });
});

describe('edge auto-pan', () => {
  function rig() {
    const frames = [];
    const calls = { pan: [], move: [] };
    const state = { active: true };
    const ap = createAutoPan({
      bounds: () => ({ x0: 50, y0: 20, x1: 500, y1: 300 }), active: () => state.active,
      panBy: (d) => calls.pan.push(d), move: (s) => calls.move.push(s),
      frame: (f) => { frames.push(f); return frames.length; }, cancel: () => { frames.length = 0; },
    });
    const run = (t) => { const f = frames.shift(); if (f) f(t); };
    return { ap, calls, run, frames, state };
  }
  test('inside the plot: the point as it is, no panning', () => {
    const { ap, frames } = rig();
    assert.deepEqual(ap.track([100, 100]), [100, 100]);
    assert.equal(frames.length, 0);
  });
  test('past the top: the point stays at the edge and the view pans down each frame (content moves down), faster further out', () => {
    const { ap, calls, run } = rig();
    assert.deepEqual(ap.track([120, -30]), [120, 22]);
    run(1000); run(1016); run(1032);
    assert.equal(calls.pan.length, 3);
    assert.ok(calls.pan.every(([dx, dy]) => dx === 0 && dy > 0), JSON.stringify(calls.pan));
    assert.deepEqual(calls.move.at(-1), [120, 22], 'the drag is fed the edge point');
    const slow = calls.pan[2][1];
    ap.track([120, -200]);
    run(1048);
    assert.ok(calls.pan[3][1] > slow, 'further out, faster');
    ap.stop();
    run(1064);
    assert.equal(calls.pan.length, 4, 'stopped');
  });
  test('past the right edge: pans left; back inside, the loop ends by itself', () => {
    const { ap, calls, run, frames } = rig();
    ap.track([900, 100]);
    run(0); run(16);
    assert.ok(calls.pan.every(([dx, dy]) => dx < 0 && dy === 0));
    ap.track([300, 100]);
    run(32);
    assert.equal(frames.length, 0);
    assert.equal(ap.running, false);
  });
  test('a drag that ended (Esc) stops the panning though the pointer is still out', () => {
    const { ap, calls, run, state } = rig();
    ap.track([100, 500]);
    run(0);
    state.active = false;
    run(16); run(32);
    assert.equal(calls.pan.length, 1);
    assert.equal(ap.running, false);
  });
});
