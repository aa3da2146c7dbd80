// The ghost keys the timeline draws past a track's keyed span (src/editor/timeline/cycles.js) sit
// where the extrapolation of src/anim/tracks.js repeats the keys: checked against valueAt itself.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { cycleTimes } from '../../../../src/editor/timeline/cycles.js';
import { valueAt } from '../../../../src/anim/index.js';
import { approx } from '../../helpers.js';

const track = (extrapolate, keys = [[1, 0], [1.5, 10], [3, 4]]) => ({ type: 'linear', extrapolate, keys: keys.map(([time, value]) => ({ time, value, continuity: 'C0' })) });

test('loop: the keys again at t + kP, before and after, never on a real key, seams once', () => {
  approx(cycleTimes(track('loop'), -3, 7.5), [-3, -2.5, -1, -0.5, 3.5, 5, 5.5, 7, 7.5], 1e-12);
});

test('pingpong: odd repeats run backwards', () => {
  approx(cycleTimes(track('pingpong'), -3, 7.5), [-3, -2.5, -1, 0.5, 4.5, 5, 5.5, 7], 1e-12);
});

test('every ghost key carries the value of a key (the extrapolation repeats the keys there)', () => {
  for (const mode of ['loop', 'pingpong']) {
    const t = track(mode), values = new Set(t.keys.map((k) => k.value));
    for (const time of cycleTimes(t, -20, 20)) assert.ok(values.has(Math.round(valueAt(t, time) * 1e9) / 1e9), `${mode} at ${time}: ${valueAt(t, time)}`);
  }
});

test('hold, a single key or a zero span draw nothing; too many to show is null', () => {
  assert.deepEqual(cycleTimes(track('hold'), -10, 10), []);
  assert.deepEqual(cycleTimes(track('loop', [[1, 0]]), -10, 10), []);
  assert.deepEqual(cycleTimes(track('loop'), 5, 5), []);
  assert.equal(cycleTimes(track('loop', [[0, 0], [0.001, 1]]), 0, 100), null);
});
