// One clampHandles for the document's Bezier track commands and the graph editor (issue 19.2):
// the guarded copy, which never divides by a handle's zero time extent.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { clampHandles, clampHandle } from '../../../src/doc/handles.js';
import { setKey, setEasing } from '../../../src/doc/tracks.js';
import { createDocView } from '../../../src/editor/graph/project.js';
import { restore } from '../../../src/doc/restore.js';

const key = (time, value, inH, outH) => ({ time, value, in: inH, out: outH, continuity: 'C0' });
const slope = (k, h) => (h[1] - k.value) / (h[0] - k.time);

describe('clampHandles', () => {
  test('handles within their spans are kept, the array too', () => {
    const keys = [key(0, 0, [0, 0], [0.3, 1]), key(1, 2, [0.7, 2], [1, 2])];
    assert.equal(clampHandles(keys), keys);
  });

  test('a handle past its neighbour is shortened along itself onto the neighbour\'s time: its slope is kept', () => {
    const keys = [key(0, 0, [0, 0], [3, 6]), key(1, 2, [-1, 5], [1, 2]), key(2, 0, [2, 0], [2, 0])];
    const out = clampHandles(keys);
    assert.deepEqual(out[0].out, [1, 2]);
    assert.equal(slope(out[0], out[0].out), slope(keys[0], keys[0].out));
    assert.deepEqual(out[1].in, [0, 3.5]);
    assert.equal(slope(out[1], out[1].in), slope(keys[1], keys[1].in));
    assert.equal(out[2], keys[2], 'an untouched key is shared');
  });

  test('a value past the magnitude limit is brought to it along the handle', () => {
    const k = key(0, 0, [0, 0], [0.5, 4e9]);
    const [t, v] = clampHandles([k, key(1, 0, [1, 0], [1, 0])])[0].out;
    assert.equal(v, 1e9);
    assert.ok(Math.abs(t - 0.125) < 1e-12, `t ${t}`);
  });

  test('regression: a handle with no time extent towards the bound it crosses collapses onto the bound (no NaN)', () => {
    // Keys out of order in the middle of a drag: the out handle's span [1, 0.5] is empty.
    const k = key(1, 3, [1, 3], [1, 5]);
    const h = clampHandle(k, k.out, 1, 0.5);
    assert.ok(h.every(Number.isFinite), `finite: ${h}`);
    assert.deepEqual(h, [0.5, 3]);
    // The same drag with the handle's value far past the limit: brought to the limit in value,
    // it still lands on the bound in time (along itself it would be at 0.95, outside [1, 0.5]).
    const steep = key(1, 3, [1, 3], [1.2, 4e9]);
    const [t, v] = clampHandle(steep, steep.out, 1, 0.5);
    assert.equal(t, 0.5);
    assert.equal(Math.abs(v), 1e9);
  });

  test('the document commands and the graph editor clamp alike', () => {
    const doc = restore({
      format: 'spline-studio', version: 2, curves: [],
      scene: { nodes: [{ id: 'n', name: 'n' }] },
      animation: { duration: 4, fps: 10, tracks: [{ id: 't', node: 'n', channel: 'rotate', type: 'bezier', keys: [
        { time: 0, value: 0, in: [0, 0], out: [0.5, 1], continuity: 'C0' },
        { time: 1, value: 2, in: [0.5, 1], out: [1.5, 3], continuity: 'C0' },
        { time: 2, value: 0, in: [1.5, 1], out: [2, 0], continuity: 'C0' }] }] },
    });
    // The graph: drag the middle key's out handle far past the next key.
    const view = createDocView({ ids: () => ['t'], options: () => ({ snap: false }) });
    const seen = view.get(doc);
    const c = seen.curves[0];
    const dragged = { ...seen, curves: [{ ...c, keys: c.keys.map((k, i) => (i === 1 ? { ...k, out: [5, 10] } : k)) }] };
    const fromGraph = view.put(doc, dragged).animation.tracks[0].keys[1].out;
    const expected = clampHandles([doc.animation.tracks[0].keys[0], { ...doc.animation.tracks[0].keys[1], out: [5, 10] }, doc.animation.tracks[0].keys[2]])[1].out;
    assert.deepEqual(fromGraph, expected);
    // The commands: an easing whose handles stay in the span is untouched by the clamp.
    const eased = setEasing(doc, 't', [0], 'ease-in-out').animation.tracks[0].keys;
    assert.ok(eased[0].out[0] <= 1 && eased[1].in[0] >= 0);
    assert.ok(setKey(doc, 'n', 'rotate', 0.5, 1).animation.tracks[0].keys.every((k, i, ks) => i === 0 || k.in[0] >= ks[i - 1].time));
  });
});
