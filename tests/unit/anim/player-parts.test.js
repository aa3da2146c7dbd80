// Which documents the player loads its parts file for (src/anim/player-parts.js): shape keys, a
// path to follow, or a scale of 1,000 or more (set on a node or keyed), whose drawing is cut to the
// view by render/canvas2d-far.js and farpath.js, which live in the parts file.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { needsParts } from '../../../src/anim/player-parts.js';

const doc = (tracks = [], nodes = []) => ({ scene: { nodes }, animation: { tracks } });

test('shape and path tracks need the parts; plain tracks and scales under 1,000 do not', () => {
  assert.equal(needsParts(doc()), false);
  assert.equal(needsParts(doc([{ channel: 'rotate', keys: [{ value: 5000 }] }])), false);
  assert.equal(needsParts(doc([{ channel: 'shape', keys: [] }])), true);
  assert.equal(needsParts(doc([{ channel: 'path', keys: [] }])), true);
  assert.equal(needsParts(doc([], [{ scale: [999, -999] }])), false);
  assert.equal(needsParts(doc([{ channel: 'scale.x', keys: [{ value: 1 }, { value: -999.9 }] }])), false);
});

test('a scale of 1,000 or more, set or keyed, either axis, either sign, needs them', () => {
  assert.equal(needsParts(doc([], [{ scale: [1, 1] }, { scale: [1, 1000] }])), true);
  assert.equal(needsParts(doc([], [{ scale: [-1e9, 1] }])), true);
  assert.equal(needsParts(doc([{ channel: 'scale.y', keys: [{ value: 1 }, { value: -2e3 }] }])), true);
});
