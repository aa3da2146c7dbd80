// The player's clock arithmetic, the app's (animator.js): frames i / fps, the time shown is
// floor(t * fps) / fps, playback is position + elapsed * speed, wrapping when looping and stopping
// at the end otherwise. The last test runs the app's Animator on the same clock and compares.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { quantise, advance, frameCount } from '../../../src/anim/clock.js';
import { Animator } from '../../../src/editor/animator/animator.js';
import { Editor } from '../../../src/editor/editor.js';
import { checkAnimation } from '../../../src/doc/scene.js';
import { restore } from '../../../src/doc/restore.js';

describe('player: frame quantisation', () => {
  test('frameCount counts 0 .. duration inclusive, robust to rounding', () => {
    assert.equal(frameCount(6, 30), 181);
    assert.equal(frameCount(4.5, 30), 136);
    assert.equal(frameCount(0.1 * 3, 10), 4, '0.30000000000000004 s at 10 fps: frames 0..3');
    assert.equal(frameCount(1 / 3, 24), 9);
  });
  test('quantise gives the frame showing: floor, clamped to [0, duration], exact at frame times', () => {
    assert.equal(quantise(0.033, 30, 6), 0);
    assert.equal(quantise(0.049, 30, 6), 1 / 30);
    assert.equal(quantise(1 / 30, 30, 6), 1 / 30);
    assert.equal(quantise(0.999, 30, 6), 29 / 30);
    for (let i = 0; i <= 180; i++) assert.equal(quantise(i / 30, 30, 6), i / 30, `frame ${i}`);
    assert.equal(quantise(-1, 30, 6), 0);
    assert.equal(quantise(NaN, 30, 6), 0);
    assert.equal(quantise(99, 30, 6), 6);
    assert.equal(quantise(4.5, 30, 4.5), 4.5);
    assert.equal(quantise(0.35, 10, 1 / 3), 0.3, 'a duration between frames: its last whole frame');
  });
});

describe('player: advance', () => {
  const o = { speed: 1, duration: 2, loop: true };
  test('position + elapsed * speed before the end; negative elapsed (rAF before play) counts as 0', () => {
    assert.deepEqual(advance(0.5, 1, o), { position: 1.5, wraps: 0, ended: false });
    assert.deepEqual(advance(0.5, 0.5, { ...o, speed: 2 }), { position: 1.5, wraps: 0, ended: false });
    assert.deepEqual(advance(0.5, -0.01, o), { position: 0.5, wraps: 0, ended: false });
  });
  test('looping wraps into [0, duration) and counts the wraps', () => {
    assert.deepEqual(advance(1.5, 1, o), { position: 0.5, wraps: 1, ended: false });
    assert.deepEqual(advance(0, 2, o), { position: 0, wraps: 1, ended: false });
    assert.deepEqual(advance(1, 4.25, o), { position: 1.25, wraps: 2, ended: false });
  });
  test('not looping: stops at the end', () => {
    assert.deepEqual(advance(1.5, 1, { ...o, loop: false }), { position: 2, wraps: 0, ended: true });
    assert.deepEqual(advance(1.5, 0.49, { ...o, loop: false }).ended, false);
  });
  test('the same frames as the app\'s Animator on the same clock (speed 1.5, looping and not)', () => {
    for (const loop of [true, false]) {
      const doc = restore({ format: 'spline-studio', version: 2, curves: [], animation: { duration: 2, fps: 24, loop, tracks: [] } });
      let now = 10;
      const animator = new Animator(new Editor({ doc, validate: checkAnimation }), { clock: () => now });
      animator.setSpeed(1.5);
      animator.play();
      const t0 = now;
      for (let k = 1; k <= 200; k++) {
        now = t0 + k * 0.0137;
        animator.tick();
        const r = advance(0, now - t0, { speed: 1.5, duration: 2, loop });
        // The animator wraps with % d from its start; ours too (one wrap count from position 0).
        assert.equal(quantise(r.position, 24, 2), animator.time, `loop ${loop}, clock +${(now - t0).toFixed(4)} s`);
        if (r.ended) { assert.equal(animator.playing, false); break; }
      }
    }
  });
});
