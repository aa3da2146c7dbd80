// Track and key commands (src/doc/tracks.js): pure, deep-frozen inputs unchanged, unchanged
// tracks shared, every output valid; what each one does to keys, handles and slopes.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import {
  setKey, removeKeys, shiftKeys, setTrackType, setEasing, setTrackProps, removeTrack, copyKeys, pasteKeys,
  addPathTrack, reversePath, setAnimationProps, setSceneProps, trackById, trackOf, newTrackId, EASINGS, EASING_PRESETS,
} from '../../../src/doc/tracks.js';
import { fixture, run } from './scene-fixture.js';
import { approx, deepFreeze } from '../helpers.js';

/** The fixture with track t1 (node a, rotate) holding `keys` of `type`. */
function withT1(keys, type = 'bezier') {
  const d = structuredClone(fixture());
  d.animation.tracks[0] = { ...d.animation.tracks[0], type, keys };
  return deepFreeze(restore(d));
}
const keysOf = (doc, id = 't1') => trackById(doc, id).keys;
const times = (doc, id) => keysOf(doc, id).map((k) => k.time);
const slope = (p, q) => (q[1] - p[1]) / (q[0] - p[0]);

/** Value of a track at `time` inside its keys (an oracle written here, for hermite and bezier). */
function valueAt(track, time) {
  const keys = track.keys;
  let i = 0;
  while (i < keys.length - 2 && time > keys[i + 1].time) i++;
  const a = keys[i], b = keys[i + 1], h = b.time - a.time;
  if (track.type === 'hermite') {
    const s = (time - a.time) / h, s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * a.value + (s3 - 2 * s2 + s) * h * a.out + (-2 * s3 + 3 * s2) * b.value + (s3 - s2) * h * b.in;
  }
  const cubic = (p0, p1, p2, p3, u) => {
    const v = 1 - u;
    return v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 + u * u * u * p3;
  };
  let lo = 0, hi = 1;
  for (let k = 0; k < 80; k++) {
    const mid = (lo + hi) / 2;
    if (cubic(a.time, a.out[0], b.in[0], b.time, mid) < time) lo = mid; else hi = mid;
  }
  return cubic(a.value, a.out[1], b.in[1], b.value, (lo + hi) / 2);
}

describe('setKey', () => {
  test('a missing track is created, bezier by default, its one key with handles on itself', () => {
    const d = fixture();
    const out = run((x) => setKey(x, 'a', 'translate.x', 1.5, 20), d);
    const t = trackOf(out, 'a', 'translate.x');
    assert.deepEqual(t, { id: 't5', node: 'a', channel: 'translate.x', type: 'bezier', extrapolate: 'hold', keys: [{ time: 1.5, value: 20, in: [1.5, 20], out: [1.5, 20], continuity: 'C1' }] });
    d.animation.tracks.forEach((old, i) => assert.equal(out.animation.tracks[i], old, 'other tracks shared'));
    assert.equal(out.scene, d.scene);
    assert.equal(trackOf(run((x) => setKey(x, 'b', 'scale.y', 0, 2, { type: 'step' })), 'b', 'scale.y').type, 'step');
  });

  test('an inserted bezier key gets flat handles at a third of its spans; neighbours are clamped keeping their slopes', () => {
    const d = withT1([{ time: 0, value: 0, out: [3, 6] }, { time: 4, value: 10, in: [1, 4] }]);
    const out = run((x) => setKey(x, 'a', 'rotate', 3, 5), d);
    const [a, k, b] = keysOf(out);
    assert.deepEqual(k, { time: 3, value: 5, in: [2, 5], out: [10 / 3, 5], continuity: 'C1' });
    assert.equal(a.out[0], 3, 'out handle of key 0 was at 3, in its new span [0, 3]');
    approx(b.in, [3, 10 - 6 * (1 / 3)], 1e-12, 'in handle of key 2 shortened from time 1 back to 3');
    approx(slope(b.in, [4, 10]), slope([1, 4], [4, 10]), 1e-12, 'same slope');
  });

  test('a key made alone gets its flat handle when a neighbour is keyed: two keys in a row ease in and out alike', () => {
    const d = fixture();
    const one = run((x) => setKey(x, 'a', 'translate.x', 0, 0), d);
    const two = run((x) => setKey(x, 'a', 'translate.x', 1, 150), one);
    const [a, b] = trackOf(two, 'a', 'translate.x').keys;
    assert.deepEqual(a.out, [1 / 3, 0]);
    approx(b.in, [2 / 3, 150], 1e-15);
    assert.deepEqual(trackOf(one, 'a', 'translate.x').keys[0].out, [0, 0], 'the input is not changed');
  });

  test('the key at that time (within 1e-9) gets the value; handles move with it; a hermite key keeps its slopes', () => {
    const d = withT1([{ time: 0, value: 0, out: [0.3, 1] }, { time: 1, value: 2, in: [0.7, 2.5] }]);
    const out = run((x) => setKey(x, 'a', 'rotate', 1 + 5e-10, 3), d);
    assert.deepEqual(keysOf(out)[1], { time: 1, value: 3, in: [0.7, 3.5], out: [1, 3], continuity: 'C1' });
    assert.equal(keysOf(out)[0], keysOf(d)[0], 'the other key shared');
    assert.equal(setKey(d, 'a', 'rotate', 1, 2), d, 'the same value: no change');
    const h = withT1([{ time: 0, value: 0, out: 4 }], 'hermite');
    assert.deepEqual(keysOf(run((x) => setKey(x, 'a', 'rotate', 0, 9), h))[0], { time: 0, value: 9, in: 0, out: 4, continuity: 'C1' });
    const lin = run((x) => setKey(x, 'c', 'opacity', 0.5, 0.2));
    assert.deepEqual(keysOf(lin, 't3'), [{ time: 0, value: 0, continuity: 'C0' }, { time: 0.5, value: 0.2, continuity: 'C0' }, { time: 1, value: 1, continuity: 'C0' }], 'an existing track keeps its type');
  });

  test('bad arguments: RangeError', () => {
    const d = fixture();
    assert.throws(() => setKey(d, 'zz', 'rotate', 0, 0), /unknown node "zz"/);
    assert.throws(() => setKey(d, 'a', 'skew', 0, 0), /unknown channel "skew"/);
    assert.throws(() => setKey(d, 'a', 'path', 0, 0), /addPathTrack/);
    assert.throws(() => setKey(d, 'a', 'rotate', 3601, 0), RangeError);
    assert.throws(() => setKey(d, 'a', 'rotate', 0, NaN), RangeError);
    assert.throws(() => setKey(d, 'a', 'scale.x', 0, 1, { type: 'nurbs' }), RangeError);
  });
});

describe('removeKeys, removeTrack', () => {
  test('removes keys; a track left without keys is removed; unknown refs are ignored', () => {
    const d = fixture();
    const out = run((x) => removeKeys(x, [{ trackId: 't1', index: 0 }, { trackId: 't3', index: 0 }, { trackId: 't3', index: 1 }, { trackId: 'zz', index: 0 }]), d);
    assert.deepEqual(times(out, 't1'), [1]);
    assert.equal(trackById(out, 't3'), null);
    assert.equal(trackById(out, 't2'), d.animation.tracks[1]);
    assert.equal(removeKeys(d, [{ trackId: 't1', index: 9 }]), d);
  });

  test('removeTrack', () => {
    const d = fixture();
    assert.deepEqual(run((x) => removeTrack(x, 't2')).animation.tracks.map((t) => t.id), ['t1', 't3', 't4']);
    assert.equal(removeTrack(d, 'zz'), d);
    assert.equal(newTrackId(d), 't5');
  });
});

describe('shiftKeys', () => {
  const four = () => withT1([0, 1, 2, 3].map((t) => ({ time: t, value: t * t, in: [t - 0.3, t * t], out: [t + 0.3, t * t] })));

  test('keys move in time with their handles; passing another key reorders them', () => {
    const out = run((x) => shiftKeys(x, [{ trackId: 't1', index: 1 }], 1.5), four());
    assert.deepEqual(times(out), [0, 2, 2.5, 3]);
    assert.deepEqual(keysOf(out)[2], { time: 2.5, value: 1, in: [2.2, 1], out: [2.8, 1], continuity: 'C1' });
  });

  test('a moved key landing on an unmoved key replaces it', () => {
    const out = run((x) => shiftKeys(x, [{ trackId: 't1', index: 0 }, { trackId: 't1', index: 1 }], 1), four());
    assert.deepEqual(keysOf(out).map((k) => [k.time, k.value]), [[1, 0], [2, 1], [3, 9]]);
  });

  test('handles are clamped into their new spans along their directions', () => {
    const d = withT1([{ time: 0, value: 0, out: [0.9, 9] }, { time: 1, value: 10, in: [0.1, 1] }, { time: 2, value: 0 }]);
    const out = run((x) => shiftKeys(x, [{ trackId: 't1', index: 1 }], -0.5), d);
    const [a, b] = keysOf(out);
    approx(a.out, [0.5, 5], 1e-12, 'shortened to the span [0, 0.5]');
    approx(b.in, [0, 0.5 - 9 * 0.5 / 0.9 + 9.5], 1e-12);
    approx(slope(b.in, [0.5, 10]), slope([0.1, 1], [1, 10]), 1e-12, 'the slope kept');
  });

  test('dt is limited so keys stay within ±3600 s; 0 changes nothing; several tracks at once', () => {
    const d = fixture();
    const out = run((x) => shiftKeys(x, [{ trackId: 't1', index: 1 }, { trackId: 't3', index: 0 }], 5000), d);
    assert.deepEqual(times(out, 't1'), [0, 3600]);
    assert.deepEqual(times(out, 't3'), [1, 3599]);
    assert.equal(shiftKeys(d, [{ trackId: 't1', index: 0 }], 0), d);
  });
});

describe('setTrackType', () => {
  const bumpy = [{ time: 0, value: 0 }, { time: 1, value: 4, continuity: 'C0' }, { time: 3, value: 2 }, { time: 4, value: 6 }];

  test('linear -> bezier: times and values kept, Catmull-Rom-like slopes, smooth handles at thirds', () => {
    const out = run((x) => setTrackType(x, 't1', 'bezier'), withT1(bumpy, 'linear'));
    const keys = keysOf(out);
    assert.deepEqual(keys.map((k) => [k.time, k.value]), bumpy.map((k) => [k.time, k.value]));
    assert.deepEqual(keys.map((k) => k.continuity), ['C1', 'C1', 'C1', 'C1'], 'linear keys are C0 by necessity; the new curve is smooth');
    approx(slope([1, 4], keys[1].out), (2 - 0) / (3 - 0), 1e-12, 'slope through the neighbours');
    approx(slope(keys[1].in, [1, 4]), 2 / 3, 1e-12);
    approx(keys[1].out[0], 1 + 2 / 3, 1e-12, 'a third of the span');
    approx(slope([0, 0], keys[0].out), 4, 1e-12, 'an end takes the chord');
  });

  test('catmull-rom -> hermite: a C0 key keeps its corner with one-sided slopes', () => {
    const keys = keysOf(run((x) => setTrackType(x, 't1', 'hermite'), withT1(bumpy, 'catmull-rom')));
    assert.deepEqual(keys[1], { time: 1, value: 4, in: 4, out: -1, continuity: 'C0' });
    assert.deepEqual(keys[2], { time: 3, value: 2, in: 2 / 3, out: 2 / 3, continuity: 'C1' });
  });

  test('hermite -> bezier is exact; bezier -> hermite keeps the handle slopes', () => {
    const h = withT1([{ time: 0, value: 1, out: 3 }, { time: 2, value: -1, in: -2, out: 5, continuity: 'C0' }, { time: 2.5, value: 0, in: 1 }], 'hermite');
    const b = run((x) => setTrackType(x, 't1', 'bezier'), h);
    for (let k = 0; k <= 50; k++) {
      const t = 2.5 * k / 50;
      approx(valueAt(trackById(b, 't1'), t), valueAt(trackById(h, 't1'), t), 1e-9, `value at ${t}`);
    }
    assert.deepEqual(keysOf(b).map((k) => k.continuity), ['C1', 'C0', 'C1']);
    const back = run((x) => setTrackType(x, 't1', 'hermite'), b);
    keysOf(back).forEach((k, i) => {
      const o = keysOf(h)[i];
      if (i > 0) approx(k.in, o.in, 1e-9, `in of ${i}`);
      if (i < 2) approx(k.out, o.out, 1e-9, `out of ${i}`);
    });
  });

  test('to linear, step, bspline: handles dropped, continuity kept where allowed', () => {
    const d = withT1([{ time: 0, value: 0, continuity: 'C0' }, { time: 1, value: 1, continuity: 'G1' }]);
    assert.deepEqual(keysOf(run((x) => setTrackType(x, 't1', 'step'), d)), [{ time: 0, value: 0, continuity: 'C0' }, { time: 1, value: 1, continuity: 'C0' }]);
    assert.deepEqual(keysOf(run((x) => setTrackType(x, 't1', 'bspline'), d)).map((k) => k.continuity), ['C0', 'C2']);
    assert.deepEqual(keysOf(run((x) => setTrackType(x, 't1', 'catmull-rom'), d)).map((k) => k.continuity), ['C0', 'C1']);
  });

  test('the same type or an unknown track: no change; an unknown type: RangeError', () => {
    const d = fixture();
    assert.equal(setTrackType(d, 't1', 'bezier'), d);
    assert.equal(setTrackType(d, 'zz', 'step'), d);
    assert.throws(() => setTrackType(d, 't1', 'nurbs'), RangeError);
  });

  test('huge slopes are brought within the limits', () => {
    const d = withT1([{ time: 0, value: -1e9 }, { time: 1e-6, value: 1e9 }, { time: 3000, value: 1e9 }], 'linear');
    run((x) => setTrackType(setTrackType(x, 't1', 'hermite'), 't1', 'bezier'), d);
    run((x) => setTrackType(x, 't1', 'bezier'), d);
  });
});

describe('setEasing', () => {
  // Flat handles at a third of each span, as setKey makes them: every key smooth (slope 0).
  const three = () => withT1([{ time: 0, value: 0, out: [2 / 3, 0] }, { time: 2, value: 10, in: [4 / 3, 10], out: [7 / 3, 10] }, { time: 3, value: 0, in: [8 / 3, 0] }]);

  test('the presets are the CSS curves', () => {
    assert.deepEqual(EASINGS, { linear: [1 / 3, 1 / 3, 2 / 3, 2 / 3], 'ease-in': [0.42, 0, 1, 1], 'ease-out': [0, 0, 0.58, 1], 'ease-in-out': [0.42, 0, 0.58, 1] });
  });

  test('sets the handles of the segment that starts at each key, scaled to the segment', () => {
    const d = three();
    const out = run((x) => setEasing(x, 't1', [0], 'ease-in-out'), d);
    const [a, b, c] = keysOf(out);
    approx(a.out, [0.84, 0], 1e-12);
    approx(b.in, [2 - 0.84, 10], 1e-12);
    assert.deepEqual(b.out, [7 / 3, 10], 'the next segment untouched');
    assert.equal(c, keysOf(d)[2]);
    assert.equal(b.continuity, 'C1', 'flat on both sides: still smooth');
  });

  test('ease-in and ease-out; linear makes corners where slopes now differ', () => {
    const ein = keysOf(run((x) => setEasing(x, 't1', [1], 'ease-in'), three()));
    approx(ein[1].out, [2.42, 10], 1e-12);
    assert.deepEqual(ein[2].in, [3, 0], 'ease-in arrives with the handle on the key');
    const eout = keysOf(run((x) => setEasing(x, 't1', [0], 'ease-out'), three()));
    assert.deepEqual(eout[0].out, [0, 0]);
    assert.deepEqual(eout.map((k) => k.continuity), ['C1', 'C1', 'C1'], 'ease-out arrives flat at the flat key');
    assert.equal(ein[1].continuity, 'C1', 'ease-in leaves the flat key flat');
    assert.equal(ein[2].continuity, 'C1', 'an end key has one side only');
    approx(eout[1].in, [2 - 0.42 * 2, 10], 1e-12);
    const lin = keysOf(run((x) => setEasing(x, 't1', [0, 1, 2], 'linear'), three()));
    approx(lin[0].out, [2 / 3, 10 / 3], 1e-12);
    approx(lin[1].in, [4 / 3, 20 / 3], 1e-12);
    approx(lin[2].in, [2 + 2 / 3, 0 + 10 / 3], 1e-12);
    assert.deepEqual(lin.map((k) => k.continuity), ['C1', 'C0', 'C1'], 'the middle key is a corner now; ends stay');
    const track = { type: 'bezier', keys: lin };
    approx(valueAt(track, 0.5), 2.5, 1e-9, 'linear in time');
  });

  test('a non-bezier track or an unknown preset: RangeError; the last key starts no segment', () => {
    const d = three();
    assert.throws(() => setEasing(fixture(), 't3', [0], 'ease-in'), /bezier tracks/);
    assert.throws(() => setEasing(d, 't1', [0], 'bounce'), /unknown easing/);
    assert.throws(() => setEasing(d, 't1', [0], 'toString'), /unknown easing/);
    assert.equal(setEasing(d, 't1', [2, 7], 'ease-in'), d);
  });
});

describe('setTrackProps, addPathTrack, setAnimationProps, setSceneProps', () => {
  test('setTrackProps: extrapolate; orient of a path track', () => {
    const out = run((x) => setTrackProps(setTrackProps(x, 't1', { extrapolate: 'pingpong' }), 't2', { orient: true, extrapolate: 'loop' }));
    assert.equal(trackById(out, 't1').extrapolate, 'pingpong');
    assert.equal(trackById(out, 't2').orient, true);
    assert.equal(trackById(out, 't2').extrapolate, 'loop');
    const d = fixture();
    assert.throws(() => setTrackProps(d, 't1', { orient: true }), /path tracks/);
    assert.throws(() => setTrackProps(d, 't1', { extrapolate: 'bounce' }), RangeError);
    assert.throws(() => setTrackProps(d, 't1', { speed: 2 }), RangeError);
  });

  test('addPathTrack: linear 0 -> 1 over the duration; replaces the node\'s path track, keeping its id', () => {
    const d = run((x) => setAnimationProps(x, { duration: 8 }));
    const out = run((x) => addPathTrack(x, 'a', 'c4', { orient: true }), d);
    assert.deepEqual(trackOf(out, 'a', 'path'), {
      id: 't5', node: 'a', channel: 'path', type: 'linear', extrapolate: 'hold', curve: 'c4', orient: true, offset: [0, 0],
      keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 8, value: 1, continuity: 'C0' }],
    });
    const again = run((x) => addPathTrack(x, 'b', 'c5'), d);
    assert.equal(trackOf(again, 'b', 'path').id, 't2');
    assert.equal(trackOf(again, 'b', 'path').curve, 'c5');
    assert.throws(() => addPathTrack(d, 'a', 'c9'), /unknown curve/);
    assert.throws(() => addPathTrack(d, 'zz', 'c1'), /unknown node/);
  });

  test('addPathTrack: an offset moves the path; a node cannot follow a curve of its own shape', () => {
    const out = run((x) => addPathTrack(x, 'a', 'c4', { offset: [12.5, -3] }));
    assert.deepEqual(trackOf(out, 'a', 'path').offset, [12.5, -3]);
    assert.throws(() => addPathTrack(fixture(), 'a', 'c1'), /its own shape/);
    assert.throws(() => addPathTrack(fixture(), 'a', 'c4', { offset: [NaN, 0] }), RangeError);
  });

  test('reversePath: v -> lo + hi - v at the same times; handles mirror, slopes change sign; twice is the identity', () => {
    const d = fixture();
    const out = run((x) => reversePath(x, 't2'), d);
    assert.deepEqual(keysOf(out, 't2').map((k) => [k.time, k.value]), [[0, 1], [1, 0]]);
    assert.deepEqual(run((x) => reversePath(reversePath(x, 't2'), 't2'), d), d);
    // A part of a path (0.2 -> 0.8, eased) is travelled back over the same part with the same easing.
    const bez = structuredClone(d);
    bez.animation.tracks[1] = { ...bez.animation.tracks[1], type: 'bezier', keys: [
      { time: 0, value: 0.2, in: [0, 0.2], out: [0.5, 0.2], continuity: 'C1' },
      { time: 2, value: 0.8, in: [1.2, 0.8], out: [2, 0.8], continuity: 'C1' }] };
    const eased = run((x) => reversePath(x, 't2'), deepFreeze(restore(bez)));
    approx(keysOf(eased, 't2').map((k) => [k.value, ...k.in, ...k.out]), [[0.8, 0, 0.8, 0.5, 0.8], [0.2, 1.2, 0.2, 2, 0.2]], 1e-12);
    const her = structuredClone(d);
    her.animation.tracks[1] = { ...her.animation.tracks[1], type: 'hermite', keys: [{ time: 0, value: 0, in: 0.5, out: 0.5 }, { time: 1, value: 1, in: 2, out: 2 }] };
    const turned = run((x) => reversePath(x, 't2'), deepFreeze(restore(her)));
    assert.deepEqual(keysOf(turned, 't2').map((k) => [k.value, k.in, k.out]), [[1, -0.5, -0.5], [0, -2, -2]]);
    assert.throws(() => reversePath(d, 't1'), /only a path track/);
    assert.equal(reversePath(d, 'nope'), d);
  });

  test('setAnimationProps: duration, fps, loop; keys past the duration stay', () => {
    const d = fixture();
    const out = run((x) => setAnimationProps(x, { duration: 0.5, fps: 60, loop: false }), d);
    assert.deepEqual({ ...out.animation, tracks: null }, { duration: 0.5, fps: 60, loop: false, tracks: null });
    assert.equal(out.animation.tracks, d.animation.tracks);
    for (const bad of [{ duration: 0 }, { duration: 3601 }, { fps: 29.97 }, { fps: 0 }, { speed: 1 }]) {
      assert.throws(() => setAnimationProps(d, bad), RangeError, JSON.stringify(bad));
    }
  });

  test('setSceneProps is also exported here', () => {
    assert.equal(run((x) => setSceneProps(x, { width: 640 })).scene.width, 640);
  });
});

describe('copyKeys and pasteKeys', () => {
  const source = () => withT1([{ time: 1, value: 0, out: [1.5, 2] }, { time: 2, value: 10, in: [1.5, 10] }, { time: 3, value: 5 }]);

  test('copyKeys: plain entries in time order, dt from the earliest key', () => {
    const d = source();
    const clip = copyKeys(d, [{ trackId: 't1', index: 2 }, { trackId: 't1', index: 0 }, { trackId: 't3', index: 1 }, { trackId: 't2', index: 0 }]);
    assert.deepEqual(clip.keys.map((e) => [e.node, e.channel, e.type, e.dt]), [
      ['b', 'path', 'linear', 0], ['a', 'rotate', 'bezier', 1], ['c', 'opacity', 'linear', 1], ['a', 'rotate', 'bezier', 3],
    ]);
    assert.equal(clip.keys[0].curve, 'c4');
    assert.deepEqual(clip.keys[1].key, keysOf(d)[0]);
    assert.notEqual(clip.keys[1].key, keysOf(d)[0], 'a copy');
    assert.deepEqual(JSON.parse(JSON.stringify(clip)), clip, 'plain JSON');
    assert.deepEqual(copyKeys(d, []), { keys: [] });
  });

  test('pasteKeys onto another node makes the tracks; handles move with their keys', () => {
    const d = source();
    const clip = copyKeys(d, [{ trackId: 't1', index: 0 }, { trackId: 't1', index: 1 }]);
    const out = run((x) => pasteKeys(x, clip, 10, { node: 'b' }), d);
    const t = trackOf(out, 'b', 'rotate');
    assert.equal(t.type, 'bezier');
    assert.deepEqual(t.keys, [
      { time: 10, value: 0, in: [10, 0], out: [10.5, 2], continuity: 'C1' },
      { time: 11, value: 10, in: [10.5, 10], out: [11, 10], continuity: 'C1' },
    ]);
  });

  test('pasting onto an existing track converts the keys to its type and replaces keys at the same time', () => {
    const d = source();
    const clip = copyKeys(d, [{ trackId: 't1', index: 0 }, { trackId: 't1', index: 1 }]);
    const lin = run((x) => setKey(setKey(x, 'c', 'rotate', 1, 7, { type: 'linear' }), 'c', 'rotate', 5, 7), d);
    const out = run((x) => pasteKeys(x, clip, 0, { node: 'c' }), lin);
    assert.deepEqual(trackOf(out, 'c', 'rotate').keys, [{ time: 0, value: 0, continuity: 'C0' }, { time: 1, value: 10, continuity: 'C0' }, { time: 5, value: 7, continuity: 'C0' }], 'linear keys; the one at 1 replaced');
    const h = run((x) => setTrackType(x, 't1', 'hermite'), d);
    const onH = keysOf(run((x) => pasteKeys(x, clip, 2.5), h));
    assert.deepEqual(onH.map((k) => k.time), [1, 2, 2.5, 3, 3.5]);
    assert.deepEqual(onH[2], { time: 2.5, value: 0, in: 0, out: 4, continuity: 'C1' }, 'slopes from the bezier handles');
  });

  test('a pasted bezier key in a tight spot has its neighbours\' and its own handles clamped', () => {
    const d = source();
    const clip = copyKeys(d, [{ trackId: 't1', index: 1 }]);
    const out = run((x) => pasteKeys(x, clip, 1.2), d);
    assert.deepEqual(times(out), [1, 1.2, 2, 3]);
  });

  test('path keys make a path track only where their curve exists', () => {
    const d = fixture();
    const clip = copyKeys(d, [{ trackId: 't2', index: 1 }]);
    const out = run((x) => pasteKeys(x, clip, 0.5, { node: 'a' }), d);
    assert.deepEqual(trackOf(out, 'a', 'path').curve, 'c4');
    const gone = { keys: [{ ...clip.keys[0], curve: 'c9' }] };
    assert.equal(trackOf(run((x) => pasteKeys(x, gone, 0, { node: 'a' }), d), 'a', 'path'), null);
  });

  test('bad clipboards and targets: RangeError', () => {
    const d = fixture();
    assert.throws(() => pasteKeys(d, null, 0), RangeError);
    assert.throws(() => pasteKeys(d, { keys: [{ node: 'a', channel: 'rotate', type: 'linear', dt: 0, key: { time: 0, value: NaN } }] }, 0), RangeError);
    assert.throws(() => pasteKeys(d, { keys: [{ node: 'a', channel: 'rotate', type: 'linear', dt: 0, key: { time: 0, value: 1 } }] }, 3601), RangeError);
    assert.throws(() => pasteKeys(d, copyKeys(d, [{ trackId: 't1', index: 0 }]), 0, { node: 'zz' }), /unknown node/);
  });
});

describe('every track command: frozen input unchanged, output valid, untouched tracks shared', () => {
  const COMMANDS = [
    ['setKey', (d) => setKey(d, 'a', 'rotate', 0.5, 3), ['t1']],
    ['removeKeys', (d) => removeKeys(d, [{ trackId: 't1', index: 1 }]), ['t1']],
    ['shiftKeys', (d) => shiftKeys(d, [{ trackId: 't1', index: 1 }], -2), ['t1']],
    ['setTrackType', (d) => setTrackType(d, 't3', 'bezier'), ['t3']],
    ['setEasing', (d) => setEasing(d, 't1', [0], 'ease-out'), ['t1']],
    ['setTrackProps', (d) => setTrackProps(d, 't4', { orient: true }), ['t4']],
    ['removeTrack', (d) => removeTrack(d, 't3'), ['t3']],
    ['pasteKeys', (d) => pasteKeys(d, copyKeys(d, [{ trackId: 't3', index: 1 }]), 4), ['t3']],
    ['addPathTrack', (d) => addPathTrack(d, 'c', 'c5'), ['t4']],
    ['setAnimationProps', (d) => setAnimationProps(d, { fps: 24 }), []],
  ];
  for (const [name, fn, changes] of COMMANDS) {
    test(name, () => {
      const d = fixture();
      const out = run(fn, d);
      assert.notEqual(out, d);
      assert.equal(out.curves, d.curves);
      assert.equal(out.scene, d.scene);
      for (const t of d.animation.tracks) if (!changes.includes(t.id)) assert.equal(trackById(out, t.id), t, `${t.id} shared`);
    });
  }
});

describe('track commands at their edges', () => {
  const source = () => withT1([{ time: 1, value: 0, out: [1.5, 2] }, { time: 2, value: 10, in: [1.5, 10] }, { time: 3, value: 5 }]);

  test('a key pasted within 1e-9 s of another, on either side, replaces it', () => {
    const d = source();
    const clip = copyKeys(d, [{ trackId: 't1', index: 0 }]);
    for (const at of [2 + 5e-10, 2 - 5e-10]) {
      const out = run((x) => pasteKeys(x, clip, at), d);
      assert.deepEqual(times(out), [1, at, 3], `pasted at 2 ${at > 2 ? '+' : '-'} 0.5 ns`);
      assert.equal(keysOf(out)[1].value, 0);
    }
  });

  test('Bezier keys pasted into a Hermite track keep the slopes of both their handles', () => {
    const d = withT1([
      { time: 1, value: 0, in: [1, 0], out: [1.5, 0], continuity: 'C0' },
      { time: 2, value: 10, in: [1.75, 9], out: [2.5, 11], continuity: 'C0' },
      { time: 3, value: 5, in: [2.5, 5], out: [3, 5], continuity: 'C0' },
    ]);
    const clip = copyKeys(d, [{ trackId: 't1', index: 1 }]);
    const hermite = run((x) => setTrackType(x, 't1', 'hermite'), d);
    const pasted = keysOf(run((x) => pasteKeys(x, clip, 5), hermite)).find((k) => k.time === 5);
    assert.equal(pasted.in, 4, 'in: (10 - 9) / (2 - 1.75)');
    assert.equal(pasted.out, 2, 'out: (11 - 10) / (2.5 - 2)');
  });

  test('a pasted key that makes a track makes one that holds its ends, as setKey does', () => {
    const d = source();
    const out = run((x) => pasteKeys(x, copyKeys(x, [{ trackId: 't1', index: 0 }, { trackId: 't1', index: 1 }]), 0, { node: 'b' }), d);
    assert.equal(trackOf(out, 'b', 'rotate').extrapolate, 'hold');
  });

  test('keys of two nodes pasted onto one node at one time make one key there: the later entry\'s', () => {
    const d = run((x) => setKey(x, 'b', 'rotate', 1, 7), source());
    const clip = copyKeys(d, [{ trackId: 't1', index: 0 }, { trackId: trackOf(d, 'b', 'rotate').id, index: 0 }]);
    assert.deepEqual(clip.keys.map((e) => [e.node, e.dt]), [['a', 0], ['b', 0]]);
    const keys = trackOf(run((x) => pasteKeys(x, clip, 5, { node: 'c' }), d), 'c', 'rotate').keys;
    assert.deepEqual(keys.map((k) => [k.time, k.value]), [[5, 7]]);
  });

  test('following another curve keeps the path track\'s extrapolation: a looping path still loops', () => {
    const looped = run((x) => setTrackProps(x, 't2', { extrapolate: 'loop' }));
    const out = run((x) => addPathTrack(x, 'b', 'c5'), looped);
    const t = trackOf(out, 'b', 'path');
    assert.deepEqual([t.id, t.curve, t.extrapolate], ['t2', 'c5', 'loop']);
  });

  test('a key reference past a track\'s last key is ignored, as other stale references are', () => {
    const d = source();
    const stale = [{ trackId: 't1', index: 3 }];
    assert.equal(shiftKeys(d, stale, 1), d);
    assert.equal(removeKeys(d, stale), d);
    assert.deepEqual(copyKeys(d, stale), { keys: [] });
  });

  test('a Bezier key set near the magnitude limit has its handles brought within it along themselves', () => {
    const d = withT1([
      { time: 0, value: 0, in: [0, 0], out: [0.5, 4e8], continuity: 'C0' },
      { time: 1, value: 0, in: [0.5, 0], out: [1, 0], continuity: 'C0' },
    ]);
    const k = keysOf(run((x) => setKey(x, 'a', 'rotate', 0, 8e8), d))[0];
    assert.equal(k.value, 8e8);
    assert.deepEqual(k.out, [0.25, 1e9], 'the handle (0.5, 1.2e9) shortened to the limit');
    assert.equal(slope([k.time, k.value], k.out), 8e8, 'its slope kept');
  });
});

describe('track commands: every refusal says why, and the bounds are inclusive', () => {
  const d = () => fixture();
  const catmull = () => run((x) => setTrackType(x, 't1', 'catmull-rom'));

  test('refused times, values, channels, types and properties name what was wrong', () => {
    const x = d();
    assert.throws(() => setKey(x, 'a', 'rotate', NaN, 0), /^RangeError: time: expected seconds from -3600 to 3600, got NaN$/);
    assert.throws(() => setKey(x, 'a', 'rotate', '1', 0), /time: expected seconds/);
    assert.throws(() => setKey(x, 'a', 'rotate', 0, NaN), /value: expected a finite number/);
    assert.throws(() => setKey(x, 'a', 'shape', 0, 0), /make it with setShapeKey/);
    assert.throws(() => setKey(x, 'a', 'skew', 0, 0), /expected translate\.x, translate\.y, rotate, scale\.x, scale\.y, opacity, path/);
    assert.throws(() => setKey(x, 'a', 'scale.x', 0, 1, { type: 'nurbs' }), /unknown track type "nurbs"/);
    assert.throws(() => setTrackType(x, 't1', 'nurbs'), /unknown track type "nurbs" \(expected hermite, bezier, catmull-rom, bspline, linear, step\)/);
    assert.throws(() => shiftKeys(x, [{ trackId: 't1', index: 0 }], NaN), /dt: expected a finite number/);
    assert.throws(() => setEasing(x, 't1', [0], 'bounce'), /expected linear, ease-in, ease-out, ease-in-out/);
    assert.throws(() => setTrackProps(x, 't1', { extrapolate: 'bounce' }), /extrapolate: expected hold, loop, pingpong/);
    assert.throws(() => setTrackProps(x, 't1', { speed: 2 }), /unknown track property "speed" \(expected extrapolate, orient, timing, parameterization\)/);
    assert.throws(() => setTrackProps(x, 't1', { timing: 'uniform' }), /timing is a setting of Catmull-Rom and B-spline tracks; this track is bezier/);
    assert.throws(() => setTrackProps(x, 't1', { parameterization: 'chordal' }), /parameterization is a setting of Catmull-Rom tracks; this track is bezier/);
    assert.throws(() => setTrackProps(catmull(), 't1', { timing: 'fast' }), /timing: expected time, uniform/);
    assert.throws(() => setTrackProps(catmull(), 't1', { parameterization: 'x' }), /parameterization: expected uniform, centripetal, chordal/);
    assert.throws(() => addPathTrack(x, 'a', 'c4', { offset: [NaN, 0] }), /offset: expected a finite number/);
    assert.throws(() => setAnimationProps(x, { duration: 0 }), /duration: expected seconds above 0 and at most 3600/);
    assert.throws(() => setAnimationProps(x, { duration: '2' }), /duration: expected/);
    assert.throws(() => setAnimationProps(x, { fps: 241 }), /fps: expected an integer from 1 to 240/);
    assert.throws(() => setAnimationProps(x, { speed: 1 }), /unknown animation property "speed" \(expected duration, fps, loop\)/);
  });

  test('refused clipboards name what was wrong', () => {
    const x = d();
    const entry = (more, key) => ({ node: 'a', channel: 'rotate', type: 'linear', dt: 0, key: { time: 0, value: 1, ...key }, ...more });
    assert.throws(() => pasteKeys(x, null, 0), /not a clipboard of keys \(expected \{ keys: \[\.\.\.\] \}\)/);
    assert.throws(() => pasteKeys(x, { keys: [entry({ node: 'zz' })] }, 0), /unknown node "zz"/);
    assert.throws(() => pasteKeys(x, { keys: [entry({}, { value: NaN })] }, 0), /value of a pasted key: expected/);
    assert.throws(() => pasteKeys(x, { keys: [entry({ dt: NaN })] }, 0), /dt: expected/);
    assert.throws(() => pasteKeys(x, { keys: [entry({ dt: 3000 })] }, 3000), /time of a pasted key: expected seconds/);
    assert.throws(() => pasteKeys(x, { keys: [entry({ type: 'bezier' }, { in: null })] }, 0), /handle: expected/);
    assert.throws(() => pasteKeys(x, { keys: [entry({ type: 'bezier' }, { in: [0, 0], out: null })] }, 0), /handle: expected/);
  });

  test('the limits themselves are allowed: time ±3600, duration 3600, fps 1 and 240', () => {
    const x = d();
    assert.deepEqual(times(run((y) => setKey(y, 'a', 'rotate', 3600, 5), x)), [0, 1, 3600]);
    assert.deepEqual(times(run((y) => shiftKeys(y, [{ trackId: 't1', index: 0 }], -5000), x)), [-3600, 1], 'a shift stops at -3600');
    assert.deepEqual(times(run((y) => shiftKeys(y, [{ trackId: 't1', index: 1 }], 5000), x)), [0, 3600], 'and at 3600');
    assert.deepEqual(times(run((y) => shiftKeys(y, [{ trackId: 't1', index: 1 }], -5000), x)), [-3600, 0], 'the key at 1 s stops at -3600 too');
    assert.equal(run((y) => setAnimationProps(y, { duration: 3600 }), x).animation.duration, 3600);
    assert.equal(run((y) => setAnimationProps(y, { fps: 1 }), x).animation.fps, 1);
    assert.equal(run((y) => setAnimationProps(y, { fps: 240 }), x).animation.fps, 240);
    const same = run((y) => setAnimationProps(y, { duration: undefined, fps: undefined }), x);
    assert.deepEqual(same.animation, x.animation, 'undefined properties are left alone');
    assert.deepEqual(setTrackProps(x, 't1', { extrapolate: undefined }).animation.tracks[0], x.animation.tracks[0]);
    assert.equal(Object.is(keysOf(run((y) => setKey(y, 'a', 'rotate', -0, 3), x))[0].time, 0), true, 'time -0 is 0');
  });

  test('commands on a track that is not there change nothing', () => {
    const x = d();
    assert.equal(setEasing(x, 'nope', [0], 'ease-in'), x);
    assert.equal(setTrackProps(x, 'nope', { extrapolate: 'loop' }), x);
    assert.equal(setTrackType(x, 'nope', 'linear'), x);
  });

  test('timing and parameterization: set on the tracks that have them, the default removes the field, a type change drops what the new type lacks', () => {
    const c = catmull();
    const uniform = run((x) => setTrackProps(x, 't1', { timing: 'uniform', parameterization: 'centripetal' }), c);
    assert.deepEqual([trackById(uniform, 't1').timing, trackById(uniform, 't1').parameterization], ['uniform', 'centripetal']);
    const back = trackById(run((x) => setTrackProps(x, 't1', { timing: 'time', parameterization: 'uniform' }), uniform), 't1');
    assert.deepEqual(['timing' in back, 'parameterization' in back], [false, false]);
    const bs = trackById(run((x) => setTrackType(x, 't1', 'bspline'), uniform), 't1');
    assert.deepEqual([bs.timing, 'parameterization' in bs], ['uniform', false]);
    const bz = trackById(run((x) => setTrackType(x, 't1', 'bezier'), uniform), 't1');
    assert.deepEqual(['timing' in bz, 'parameterization' in bz], [false, false]);
    const cr = trackById(run((x) => setTrackType(x, 't1', 'catmull-rom'), run((x) => setTrackType(x, 't1', 'bspline'), uniform)), 't1');
    assert.equal(cr.timing, 'uniform', 'B-spline to Catmull-Rom keeps the timing');
  });

  test('the easing menu\'s labels', () => {
    assert.deepEqual(EASING_PRESETS.map((e) => [e.id, e.label]), [['linear', 'Linear'], ['ease-in', 'Ease in'], ['ease-out', 'Ease out'], ['ease-in-out', 'Ease in-out']]);
  });

  test('setEasing skips indices that start no segment; the ends never become corners', () => {
    const x = withT1([{ time: 0, value: 0 }, { time: 1, value: 10 }, { time: 2, value: 0 }]);
    assert.equal(setEasing(x, 't1', [-1, 0.5, 2, 7], 'ease-in'), x);
    const out = keysOf(run((y) => setEasing(y, 't1', [0, 1], 'ease-in'), x));
    assert.equal(out[0].continuity, 'C1', 'the first key');
    assert.equal(out[2].continuity, 'C1', 'the last key');
    assert.equal(out[1].continuity, 'C0', 'ease-in arrives from its first handle (its own lies on the key) and leaves flat: a corner');
  });

  test('a new Hermite track from setKey has flat slopes', () => {
    const k = keysOf(run((x) => setKey(x, 'a', 'scale.x', 0, 2, { type: 'hermite' })), trackOf(run((x) => setKey(x, 'a', 'scale.x', 0, 2, { type: 'hermite' })), 'a', 'scale.x').id);
    assert.deepEqual(k, [{ time: 0, value: 2, in: 0, out: 0, continuity: 'C1' }]);
  });

  test('pasted keys take each track\'s kind: linear into Bezier gets flat handles, into Hermite flat slopes; Hermite into Hermite keeps its slopes; a continuity the type has is kept', () => {
    const x = d();
    const lin = { keys: [{ node: 'a', channel: 'rotate', type: 'linear', dt: 0, key: { time: 0, value: 4, continuity: 'C0' } }] };
    const onBezier = keysOf(run((y) => pasteKeys(y, lin, 0.5), x)).find((k) => k.time === 0.5);
    assert.deepEqual(onBezier, { time: 0.5, value: 4, in: [0.5 - 0.5 / 3, 4], out: [0.5 + 0.5 / 3, 4], continuity: 'C0' });
    const h = run((y) => setTrackType(y, 't1', 'hermite'), x);
    assert.deepEqual(keysOf(run((y) => pasteKeys(y, lin, 0.5), h)).find((k) => k.time === 0.5), { time: 0.5, value: 4, in: 0, out: 0, continuity: 'C0' });
    const her = { keys: [{ node: 'a', channel: 'rotate', type: 'hermite', dt: 0, key: { time: 0, value: 4, in: 3, out: -2, continuity: 'G1' } }] };
    assert.deepEqual(keysOf(run((y) => pasteKeys(y, her, 0.5), h)).find((k) => k.time === 0.5), { time: 0.5, value: 4, in: 3, out: -2, continuity: 'G1' });
    const odd = { keys: [{ ...lin.keys[0], key: { ...lin.keys[0].key, continuity: 'C2' } }] };
    assert.equal(keysOf(run((y) => pasteKeys(y, odd, 0.5), h)).find((k) => k.time === 0.5).continuity, 'C1', 'C2 is not a Hermite continuity: the default');
  });

  test('a hand-made clipboard out of time order pastes in time order; new tracks take the first free ids', () => {
    const x = d();
    const e = (channel, dt, value) => ({ node: 'b', channel, type: 'linear', dt, key: { time: dt, value, continuity: 'C0' } });
    const out = run((y) => pasteKeys(y, { keys: [e('rotate', 2, 20), e('rotate', 1, 10), e('scale.x', 0, 1)] }, 0), x);
    assert.deepEqual(trackOf(out, 'b', 'rotate').keys.map((k) => [k.time, k.value]), [[1, 10], [2, 20]]);
    assert.deepEqual([trackOf(out, 'b', 'rotate').id, trackOf(out, 'b', 'scale.x').id], ['t5', 't6']);
    const path = run((y) => pasteKeys(y, copyKeys(y, [{ trackId: 't2', index: 1 }]), 0.5, { node: 'a' }), x);
    const t = trackOf(path, 'a', 'path');
    assert.deepEqual([t.orient, t.offset], [false, [0, 0]]);
    assert.equal(addPathTrack(x, 'a', 'c4').animation.tracks.at(-1).orient, false, 'addPathTrack: no orient unless asked');
  });

  test('a paste that changes nothing gives the same document back (no undo step)', () => {
    const x = d();
    const gone = { keys: [{ node: 'a', channel: 'path', type: 'linear', curve: 'c9', dt: 0, key: { time: 0, value: 0, continuity: 'C0' } }] };
    assert.equal(pasteKeys(x, gone, 0), x);
  });

  test('reversing a Hermite path with flat slopes keeps them 0, not -0', () => {
    const her = structuredClone(fixture());
    her.animation.tracks[1] = { ...her.animation.tracks[1], type: 'hermite', keys: [{ time: 0, value: 0, in: 0, out: 0 }, { time: 1, value: 1, in: 0, out: 0 }] };
    const turned = run((x) => reversePath(x, 't2'), deepFreeze(restore(her)));
    for (const k of keysOf(turned, 't2')) assert.ok(Object.is(k.in, 0) && Object.is(k.out, 0), JSON.stringify(k));
  });

  test('Bezier to Hermite: a handle of no length takes its slope from the next control point of its segment', () => {
    const x = withT1([
      { time: 0, value: 0, in: [0, 0], out: [0.5, 1.5], continuity: 'C0' },
      { time: 1, value: 2, in: [1, 2], out: [1, 2], continuity: 'C0' },
      { time: 2, value: 0, in: [1.5, 0], out: [2, 0], continuity: 'C0' },
    ]);
    const k = keysOf(run((y) => setTrackType(y, 't1', 'hermite'), x))[1];
    assert.deepEqual([k.in, k.out], [1, -4], 'in: from (0.5, 1.5); out: towards (1.5, 0)');
  });
});
