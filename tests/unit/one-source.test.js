// One source for each concept (issue 19, section 2): the copies that used to exist two or three
// times now derive from one module, and the lists that must cover another (labels of channels,
// colours of channels) cover exactly it. Identity (===) where a copy could otherwise drift.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { CHANNELS, TRACK_TYPES } from '../../src/doc/scene.js';
import { SAME_TIME as DOC_SAME_TIME, EASINGS, EASING_PRESETS } from '../../src/doc/tracks.js';
import { CHANNELS as POSE_CHANNELS } from '../../src/anim/pose.js';
import { SAME_TIME as TIMELINE_SAME_TIME, CHANNEL_LABELS, tracksOfNode } from '../../src/editor/timeline/model.js';
import { CHANNEL_COLORS } from '../../src/editor/graph/project.js';
import { TRACK_TYPE_OPTIONS, TRACK_KINDS } from '../../src/splines/kinds.js';
import { frameCount as clockFrames } from '../../src/anim/clock.js';
import { frameCount as exportFrames } from '../../src/anim/export/frames.js';
import { Animator } from '../../src/editor/animator/animator.js';
import { Editor } from '../../src/editor/editor.js';
import { restore } from '../../src/doc/restore.js';
import { checkAnimation } from '../../src/doc/scene.js';
import { CURVE_CHANNELS } from '../../src/doc/readshapes.js';

test('the channel list is the document\'s; the timeline names and the graph colours each channel, and nothing else', () => {
  assert.equal(POSE_CHANNELS, CHANNELS);
  // A node's channels and a curve's (shape keys: readshapes.js), each named and coloured once.
  const all = [...CHANNELS, ...CURVE_CHANNELS].sort();
  assert.deepEqual(Object.keys(CHANNEL_LABELS).sort(), all);
  assert.deepEqual(Object.keys(CHANNEL_COLORS).sort(), all);
  // The timeline lists a node's tracks in the channel order.
  const doc = restore({
    format: 'spline-studio', version: 2, curves: [],
    scene: { nodes: [{ id: 'n', name: 'n' }] },
    animation: { tracks: [...CHANNELS].filter((c) => c !== 'path').reverse().map((channel) => ({ node: 'n', channel, keys: [channel.endsWith('.color') ? { time: 0, color: '#ff0000' } : { time: 0, value: 1 }] })) },
  });
  assert.deepEqual(tracksOfNode(doc, 'n').map((t) => t.channel), CHANNELS.filter((c) => c !== 'path'));
});

test('one SAME_TIME: the document commands\' and the timeline\'s', () => {
  assert.equal(TIMELINE_SAME_TIME, DOC_SAME_TIME);
});

test('track types and easings: every menu\'s list is the table\'s', () => {
  assert.deepEqual(TRACK_TYPE_OPTIONS.map(([type]) => type), [...TRACK_TYPES]);
  assert.deepEqual(TRACK_TYPE_OPTIONS.map(([, label]) => label), TRACK_KINDS.map((k) => k.label));
  assert.deepEqual(Object.keys(EASINGS), EASING_PRESETS.map((e) => e.id));
  for (const e of EASING_PRESETS) assert.equal(EASINGS[e.id], e.bezier);
  assert.deepEqual(EASING_PRESETS.map((e) => e.label), ['Linear', 'Ease in', 'Ease out', 'Ease in-out']);
});

test('frameCount: the animator\'s and a non-looping export\'s are the playback clock\'s', () => {
  for (const [duration, fps] of [[6, 30], [4.5, 30], [0.1 * 3, 10], [1 / 3, 24], [2.05, 24]]) {
    const doc = restore({ format: 'spline-studio', version: 2, curves: [], animation: { duration, fps, loop: false, tracks: [] } });
    const animator = new Animator(new Editor({ doc, validate: checkAnimation }));
    assert.equal(animator.frameCount, clockFrames(duration, fps), `${duration} s at ${fps} fps`);
    assert.equal(exportFrames(doc.animation), clockFrames(duration, fps));
  }
});
