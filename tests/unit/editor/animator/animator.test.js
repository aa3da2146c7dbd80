// The animator's playhead is evaluated from an injected clock, never stepped: time = start +
// elapsed * speed, quantised to the frame that would play; the end wraps when looping and stops
// otherwise. Writing channels at the playhead: Auto-key keys them, else static values are set and
// animated tracks are offset. One store serves every editor: an undo in one is an undo in all.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../../src/editor/editor.js';
import { Store } from '../../../../src/doc/store.js';
import { Animator } from '../../../../src/editor/animator/animator.js';
import { writeChannels, writeChannelsPlan, offsetTrack, keyChannels } from '../../../../src/editor/animator/keying.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { restore } from '../../../../src/doc/restore.js';
import { valueAt } from '../../../../src/anim/index.js';
import { approx } from '../../helpers.js';

const square = (id, x = 0, y = 0, s = 100) => ({
  id, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});

const animated = () => restore({
  format: 'spline-studio', version: 2,
  curves: [square('c1'), square('c2', 300, 0)],
  scene: { nodes: [{ id: 'n1', name: 'Box', shape: { curves: ['c1'], fillRule: null }, pivot: [50, 50] }] },
  animation: {
    duration: 2, fps: 10, loop: true,
    tracks: [{ id: 't1', node: 'n1', channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 200 }] }],
  },
});

function setup(doc = animated()) {
  let now = 100;
  const clock = () => now;
  const editor = new Editor({ doc, validate: checkAnimation });
  const animator = new Animator(editor, { clock });
  return { editor, animator, advance: (s) => { now += s; } };
}

describe('animator: playback from the clock', () => {
  test('playing reads the clock: time = elapsed * speed, quantised down to a frame', () => {
    const { animator, advance } = setup();
    animator.play();
    advance(0.37);
    assert.equal(animator.tick(), true);
    assert.equal(animator.time, 0.3, 'frame 3 of 10 fps');
    animator.setSpeed(2);
    advance(0.26);
    animator.tick();
    assert.equal(animator.time, 0.8, '0.3 + 0.26 * 2 = 0.82 -> frame 8');
  });

  test('a looping animation wraps at the end; a non-looping one stops on the last frame', () => {
    const { animator, editor, advance } = setup();
    animator.play();
    advance(2.55);
    animator.tick();
    assert.equal(animator.playing, true);
    approx(animator.time, 0.5, 1e-12);
    animator.pause();
    animator.setLoop(false);
    assert.equal(editor.doc.animation.loop, false);
    animator.setTime(1.5);
    animator.play();
    advance(5);
    animator.tick();
    assert.equal(animator.playing, false);
    assert.equal(animator.time, 2);
    animator.play();
    assert.equal(animator.time, 0, 'Play at the end of a non-looping animation starts again');
  });

  test('the pose follows the playhead: the node world matrix at time t', () => {
    const { animator, editor } = setup();
    animator.setTime(1);
    approx(editor.pose.n1.matrix, [1, 0, 0, 1, 100, 0]);
    approx(editor.matrixOf('c1'), [1, 0, 0, 1, 100, 0]);
    assert.equal(editor.matrixOf('c2'), null, 'a free curve has no matrix');
  });

  test('scrub and frame steps land on frames, within [0, duration]', () => {
    const { animator } = setup();
    animator.scrub(0.234);
    assert.equal(animator.time, 0.2);
    animator.stepFrames(3);
    approx(animator.time, 0.5, 1e-15);
    animator.stepFrames(-100);
    assert.equal(animator.time, 0);
    animator.end();
    assert.equal(animator.time, 2);
    animator.setTime(99);
    assert.equal(animator.time, 2);
  });
});

describe('animator: writing channels at the playhead', () => {
  test('without Auto-key a static channel is stored on the node; an animated one is keyed at the playhead', () => {
    const doc = animated();
    const a = writeChannels(doc, 'n1', { rotate: 30 }, { time: 1 });
    assert.equal(a.scene.nodes[0].rotate, 30);
    assert.equal(a.animation.tracks.length, 1, 'no track made');
    const b = writeChannelsPlan(doc, 'n1', { 'translate.x': 150 }, { time: 1 });
    assert.deepEqual(b.doc.animation.tracks[0].keys.map((k) => [k.time, k.value]), [[0, 0], [1, 150], [2, 200]], 'issue 15.4: the other keys stay where they were');
    assert.deepEqual(b.added, ['translate.x'], 'reported: a key where the track had none');
    assert.deepEqual(restore(b.doc), b.doc);
  });

  test('offset (Ctrl while dragging) moves an animated track whole, and says so', () => {
    const b = writeChannelsPlan(animated(), 'n1', { 'translate.x': 150 }, { time: 1, offset: true });
    assert.deepEqual(b.doc.animation.tracks[0].keys.map((k) => k.value), [50, 250], 'value at 1 s was 100: +50 everywhere');
    assert.deepEqual(b.offset, ['translate.x']);
    const c = writeChannelsPlan(animated(), 'n1', { rotate: 10 }, { time: 1, offset: true });
    assert.equal(c.doc.scene.nodes[0].rotate, 10, 'a static channel is stored either way');
  });

  test('a key at the playhead is replaced, not added', () => {
    const b = writeChannelsPlan(animated(), 'n1', { 'translate.x': 20 }, { time: 2 });
    assert.deepEqual(b.doc.animation.tracks[0].keys.map((k) => [k.time, k.value]), [[0, 0], [2, 20]]);
    assert.deepEqual(b.added, []);
  });

  test('with Auto-key, a change keys the channel at the playhead (making its track)', () => {
    const doc = animated();
    const a = writeChannels(doc, 'n1', { rotate: 45, 'translate.x': 10 }, { time: 1, autoKey: true });
    const rot = a.animation.tracks.find((t) => t.channel === 'rotate');
    assert.deepEqual(rot.keys.map((k) => [k.time, k.value]), [[1, 45]]);
    const tx = a.animation.tracks.find((t) => t.channel === 'translate.x');
    assert.deepEqual(tx.keys.map((k) => [k.time, k.value]), [[0, 0], [1, 10], [2, 200]]);
    assert.equal(valueAt(tx, 1), 10);
    assert.deepEqual(restore(a), a);
  });

  test('an unchanged channel gets no key and no offset', () => {
    const doc = animated();
    assert.equal(writeChannels(doc, 'n1', { 'translate.x': 100, rotate: 0 }, { time: 1 }), doc);
  });

  test('offsetTrack moves bezier handles with their keys', () => {
    const doc = restore({
      format: 'spline-studio', version: 2, curves: [square('c1')],
      scene: { nodes: [{ id: 'n1', shape: { curves: ['c1'] } }] },
      animation: { tracks: [{ id: 't1', node: 'n1', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0, out: [0.5, 0] }, { time: 2, value: 90, in: [1.5, 90] }] }] },
    });
    const out = offsetTrack(doc, 't1', 10);
    assert.deepEqual(out.animation.tracks[0].keys.map((k) => [k.value, k.in[1], k.out[1]]), [[10, 10, 10], [100, 100, 100]]);
  });

  test('K keys the animated channels and those away from rest; Shift+K keys all; nothing moves', () => {
    const { animator, editor } = setup();
    animator.setTime(1);
    editor.selectNode('n1');
    assert.equal(animator.addKey(), true);
    assert.deepEqual(editor.doc.animation.tracks.map((t) => t.channel), ['translate.x'], 'issue 15.14: no flat tracks of channels at rest');
    editor.undo();
    editor.apply(writeChannels(editor.doc, 'n1', { rotate: 30, 'scale.y': 2 }, { time: 1 }), 'set');
    assert.equal(animator.addKey(), true);
    assert.deepEqual(editor.doc.animation.tracks.map((t) => t.channel).sort(), ['rotate', 'scale.y', 'translate.x']);
    const before = editor.pose.n1.matrix.slice();
    assert.equal(animator.addKey({ all: true }), true);
    assert.deepEqual(editor.doc.animation.tracks.map((t) => t.channel).sort(), ['opacity', 'rotate', 'scale.x', 'scale.y', 'translate.x', 'translate.y']);
    animator.setTime(1);
    approx(editor.pose.n1.matrix, before, 1e-12, 'keying changes nothing on screen');
  });

  test('K on a node at rest with nothing animated keys nothing and says why', () => {
    const doc = restore({ format: 'spline-studio', version: 2, curves: [square('c1')], scene: { nodes: [{ id: 'n1', name: 'Box', shape: { curves: ['c1'] } }] } });
    const { animator, editor } = setup(doc);
    const said = [];
    editor.on((w) => { if (w.message) said.push(w.message.text); });
    editor.selectNode('n1');
    assert.equal(animator.addKey(), false);
    assert.equal(editor.doc.animation.tracks.length, 0);
    assert.match(said.join(' '), /Nothing to key.*Shift\+K/);
    assert.deepEqual(keyChannels(doc, 'n1', 0).channels, []);
    assert.equal(keyChannels(doc, 'n1', 0, { all: true }).channels.length, 6);
  });
});

describe('animator: copy and paste keys', () => {
  test('pasted keys land at the playhead and become the selection', () => {
    const { animator, editor } = setup();
    const t1 = editor.doc.animation.tracks[0];
    animator.selectKeys([{ trackId: t1.id, index: 1 }]);
    assert.equal(animator.copyKeys(), true);
    animator.setTime(1);
    editor.selectNode('n1');
    assert.equal(animator.pasteKeys(), true);
    const keys = editor.doc.animation.tracks[0].keys;
    assert.deepEqual(keys.map((k) => [k.time, k.value]), [[0, 0], [1, 200], [2, 200]]);
    assert.deepEqual(animator.keySelection, [{ trackId: t1.id, index: 1 }]);
  });
});

describe('store: one history for every editor', () => {
  test('an edit made in one editor is seen, and undone, in another', () => {
    const store = new Store(animated());
    const a = new Editor({ store, validate: checkAnimation }), b = new Editor({ store, validate: checkAnimation });
    const heard = [];
    b.on((what) => { if (what.doc) heard.push(what); });
    const next = { ...a.doc, curves: a.doc.curves.slice(0, 1) };
    // Removing c2 (free) keeps the scene valid.
    a.apply(next, 'Remove');
    assert.equal(b.doc, next);
    assert.equal(heard.length, 1);
    b.undo();
    assert.equal(a.doc.curves.length, 2);
  });

  test('an edit that breaks a node reference is refused with a message, the document unchanged', () => {
    const { editor } = setup();
    const messages = [];
    editor.on((w) => { if (w.message) messages.push(w.message.text); });
    const before = editor.doc;
    editor.apply({ ...before, curves: before.curves.slice(1) }, 'Remove c1 behind the node');
    assert.equal(editor.doc, before);
    assert.match(messages[0], /not made/);
  });
});

describe('animator: the pose is announced only when it changes', () => {
  // The view drops its cached drag layers on a pose change; a key drag that moves no node must not
  // cause one on every frame (it did: 10,000-key drags redrew everything, 1.3 -> 11.7 ms a frame).
  const poseEmits = (editor) => { const seen = { n: 0 }; editor.on((w) => { if (w.pose) seen.n++; }); return seen; };
  test('moving a key of a curve no track reads: no pose announced, the same pose object kept', async () => {
    const { editor } = setup();
    const { moveKeys } = await import('../../../../src/doc/commands.js');
    const before = editor.pose, seen = poseEmits(editor);
    for (const id of ['c1', 'c2']) editor.apply(moveKeys(editor.doc, id, [1], [5, 3]), 'move');
    assert.equal(seen.n, 0);
    assert.equal(editor.pose, before);
  });
  test('a track edit that moves the node announces the new pose', () => {
    const { editor } = setup();
    const seen = poseEmits(editor), before = editor.pose;
    const doc = editor.doc, track = doc.animation.tracks[0];
    const keys = [{ ...track.keys[0], value: 40 }, track.keys[1]];
    editor.apply({ ...doc, animation: { ...doc.animation, tracks: [{ ...track, keys }] } }, 'key value');
    assert.equal(seen.n, 1);
    assert.equal(editor.pose.n1.translate[0], 40);
    assert.notEqual(editor.pose, before);
  });
  test('editing the curve a path track follows moves its node: the pose is announced', async () => {
    const { moveKeys } = await import('../../../../src/doc/commands.js');
    const base = animated();
    const doc = restore({ ...base, animation: { ...base.animation, tracks: [{ id: 'tp', node: 'n1', channel: 'path', type: 'linear', curve: 'c2', keys: [{ time: 0, value: 0 }, { time: 2, value: 1 }] }] } });
    const { editor } = setup(doc);
    const seen = poseEmits(editor), x0 = editor.pose.n1.matrix[4];
    editor.apply(moveKeys(editor.doc, 'c2', [0, 1, 2, 3], [7, 0]), 'move path');
    assert.equal(seen.n, 1);
    approx(editor.pose.n1.matrix[4], x0 + 7, 1e-9);
  });
});
