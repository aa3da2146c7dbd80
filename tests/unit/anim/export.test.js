// The export's pure rules (src/anim/export): how many frames, at what size, in which VP9 level,
// under which file name.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { frameCount, outputSize, backgroundOf } from '../../../src/anim/export/frames.js';
import { frameName } from '../../../src/anim/export/sequence.js';
import { vp9Codec, bitrateFor } from '../../../src/anim/export/video.js';
import { timeLeft } from '../../../src/editor/export/dialog.js';

describe('export: frames', () => {
  test('a looping animation leaves out the end frame (it is frame 0 again): n / fps = duration', () => {
    assert.equal(frameCount({ duration: 6, fps: 30, loop: true }), 180);
    assert.equal(frameCount({ duration: 2.5, fps: 24, loop: true }), 60);
    assert.equal(frameCount({ duration: 1 / 3, fps: 30, loop: true }), 10);
    assert.equal(frameCount({ duration: 0.01, fps: 30, loop: true }), 1, 'at least one frame');
  });
  test('a non-looping animation ends on its end pose: frames 0 .. floor(duration · fps)', () => {
    assert.equal(frameCount({ duration: 6, fps: 30, loop: false }), 181);
    assert.equal(frameCount({ duration: 0.1, fps: 30, loop: false }), 4, '0.1 · 30 = 3.0000000000000004');
    assert.equal(frameCount({ duration: 1.01, fps: 10, loop: false }), 11, 'the last frame, 1 s, is within the duration');
  });
  test('every frame time i / fps is within the duration', () => {
    for (const loop of [true, false]) {
      for (const [duration, fps] of [[6, 30], [2.5, 24], [1.01, 10], [0.7, 60], [3.35, 12]]) {
        const n = frameCount({ duration, fps, loop });
        assert.ok((n - 1) / fps <= duration + 1e-9, `${duration} s at ${fps} fps, loop ${loop}`);
      }
    }
  });
  test('output sizes: a multiple of the scene, whole pixels, even for 4:2:0 video', () => {
    const scene = { width: 1280, height: 720 };
    assert.deepEqual(outputSize(scene, 1), { width: 1280, height: 720 });
    assert.deepEqual(outputSize(scene, 0.5), { width: 640, height: 360 });
    assert.deepEqual(outputSize(scene, 2), { width: 2560, height: 1440 });
    assert.deepEqual(outputSize({ width: 801, height: 451 }, 1), { width: 801, height: 451 });
    assert.deepEqual(outputSize({ width: 801, height: 451 }, 1, { even: true }), { width: 802, height: 452 });
    assert.deepEqual(outputSize({ width: 1, height: 1 }, 0.5, { even: true }), { width: 2, height: 2 });
  });
  test('the background: the scene\'s, none for "none", white when absent', () => {
    assert.equal(backgroundOf({ background: '#0e7490' }), '#0e7490');
    assert.equal(backgroundOf({ background: 'none' }), null);
    assert.equal(backgroundOf({}), '#ffffff');
  });
  test('frame names sort in order: frame-0000.png, wider past 9999 frames', () => {
    assert.equal(frameName(0, 180), 'frame-0000.png');
    assert.equal(frameName(179, 180), 'frame-0179.png');
    assert.equal(frameName(7, 20000), 'frame-00007.png');
  });
});

describe('export: video', () => {
  test('the VP9 level fits the picture size and rate', () => {
    assert.equal(vp9Codec(640, 360, 30), 'vp09.00.21.08');
    assert.equal(vp9Codec(1280, 720, 30), 'vp09.00.31.08');
    assert.equal(vp9Codec(1920, 1080, 30), 'vp09.00.40.08');
    assert.equal(vp9Codec(1920, 1080, 60), 'vp09.00.41.08');
    assert.equal(vp9Codec(2560, 1440, 30), 'vp09.00.50.08');
    assert.equal(vp9Codec(160, 90, 24), 'vp09.00.10.08');
  });
  test('bit rate: about 0.1 bit per pixel and frame, at least 500 kbit/s', () => {
    assert.equal(bitrateFor(1280, 720, 30), 2_764_800);
    assert.equal(bitrateFor(64, 64, 30), 500_000);
  });
});

describe('export: names and messages', () => {
  test('time left reads as seconds, then minutes and seconds', () => {
    assert.equal(timeLeft(400), 'About 1 s left');
    assert.equal(timeLeft(12_400), 'About 12 s left');
    assert.equal(timeLeft(65_000), 'About 1 min 5 s left');
    assert.equal(timeLeft(NaN), '');
  });
});
