// A small version-2 document shared by the node and track command tests, and `run`, which checks
// what every command promises: a deep-frozen input is left unchanged and the output is valid.
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { deepFreeze } from '../helpers.js';

const line = (id, [x0, y0], [x1, y1]) => ({ id, type: 'bezier', keys: [{ p: [x0, y0] }, { p: [x1, y1] }] });
const k2 = [{ time: 0, value: 0 }, { time: 1, value: 1 }];

/** Curves c1..c5; nodes a (c1, c2) > b (c3) > c; tracks on a, b (path along c4) and c (path along c1). */
export function fixture() {
  return deepFreeze(restore({
    format: 'spline-studio', version: 2,
    curves: [line('c1', [0, 0], [10, 0]), line('c2', [0, 20], [10, 40]), line('c3', [-5, -5], [5, 5]), line('c4', [0, 0], [100, 0]), line('c5', [1, 1], [2, 2])],
    scene: {
      nodes: [
        { id: 'a', name: 'A', shape: { curves: ['c1', 'c2'] } },
        { id: 'b', name: 'B', parent: 'a', shape: { curves: ['c3'] } },
        { id: 'c', name: 'C', parent: 'b' },
      ],
    },
    animation: {
      tracks: [
        { id: 't1', node: 'a', channel: 'rotate', keys: k2 },
        { id: 't2', node: 'b', channel: 'path', curve: 'c4', type: 'linear', keys: k2 },
        { id: 't3', node: 'c', channel: 'opacity', type: 'linear', keys: k2 },
        { id: 't4', node: 'c', channel: 'path', curve: 'c1', type: 'linear', keys: k2 },
      ],
    },
  }));
}

/** Runs a command on a deep-frozen document: the input is unchanged and the output valid. */
export function run(fn, doc = fixture()) {
  const before = structuredClone(doc);
  const out = fn(doc);
  assert.deepEqual(doc, before, 'the input is not mutated');
  const d = out.doc ?? out;
  assert.deepEqual(restore(d), d, 'the output is a valid document in normal form');
  return out;
}

