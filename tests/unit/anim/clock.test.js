// The playback clock's arithmetic, the player's and the app's (animator.js): frames i / fps, the
// time shown is floor(t * fps) / fps, playback is position + elapsed * speed, wrapping when looping
// and stopping at the end otherwise. The last tests run the app's Animator and the player's
// arithmetic on the same clock and compare them at every frame and at the exact end.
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
  test('an animation of no duration stays at 0: it has ended unless looping, and never wraps', () => {
    // Without the guard a loop would divide by the duration: wraps Infinity, position NaN.
    for (const duration of [0, -1, NaN]) {
      assert.deepEqual(advance(0, 1, { ...o, duration, loop: true }), { position: 0, wraps: 0, ended: false }, `${duration}, looping`);
      assert.deepEqual(advance(0, 1, { ...o, duration, loop: false }), { position: 0, wraps: 0, ended: true }, `${duration}, once`);
    }
  });
});

/**
 * The player's playback as player.js runs it on rAF timestamps (seconds here): anchored at play,
 * advance() from the anchor, re-anchored where a loop wraps, the time shown quantise()d, stopped
 * when advance() says ended.
 */
function playerTimes(clocks, { duration, fps, loop, speed }) {
  let start = { clock: clocks[0], position: 0 }, playing = true;
  const out = [];
  for (const ts of clocks) {
    if (!playing) { out.push({ time: out.at(-1).time, playing }); continue; }
    const r = advance(start.position, ts - start.clock, { speed, duration, loop });
    if (r.wraps) start = { clock: ts, position: r.position };
    if (r.ended) playing = false;
    out.push({ time: quantise(r.position, fps, duration), playing });
  }
  return out;
}

function animatorTimes(clocks, { duration, fps, loop, speed }) {
  const doc = restore({ format: 'spline-studio', version: 2, curves: [], animation: { duration, fps, loop, tracks: [] } });
  let now = clocks[0];
  const animator = new Animator(new Editor({ doc, validate: checkAnimation }), { clock: () => now });
  animator.setSpeed(speed);
  animator.play();
  return clocks.map((c) => { now = c; animator.tick(); return { time: animator.time, playing: animator.playing }; });
}

describe('one playback clock: the Animator and the player agree', () => {
  const cases = [
    { duration: 2, fps: 24, speed: 1 }, { duration: 2, fps: 24, speed: 2 }, { duration: 1.5, fps: 30, speed: 1.5 },
    { duration: 1 / 3, fps: 24, speed: 1 }, { duration: 0.1 * 3, fps: 10, speed: 1 },
  ];
  for (const c of cases) for (const loop of [true, false]) {
    test(`at every frame, at the exact end and past it: ${c.duration} s at ${c.fps} fps, speed ${c.speed}, ${loop ? 'looping' : 'not looping'}`, () => {
      const o = { ...c, loop };
      const t0 = 1000; // the clock reads from a non-zero start, as performance.now() does
      // Every frame time of the first three passes, once on the frame and once just after it,
      // then the end reached exactly (elapsed * speed === duration) and once more past it.
      const clocks = [t0];
      for (let i = 1; i <= 3 * frameCount(c.duration, c.fps); i++) clocks.push(t0 + i / c.fps / c.speed, t0 + (i + 0.5) / c.fps / c.speed);
      const a = animatorTimes(clocks, o), p = playerTimes(clocks, o);
      assert.deepEqual(a, p);
      // The exact end: looping shows frame 0 again (the end pose is the start's), else the end, stopped.
      const end = [0, c.duration / c.speed, c.duration / c.speed + 0.01];
      assert.equal(end[1] * c.speed, c.duration, 'the clock lands on the end exactly');
      const ae = animatorTimes(end, o), pe = playerTimes(end, o);
      assert.deepEqual(ae, pe, 'the same at the exact end');
      assert.deepEqual(ae[1], loop ? { time: 0, playing: true } : { time: quantise(c.duration, c.fps, c.duration), playing: false });
    });
  }
});
