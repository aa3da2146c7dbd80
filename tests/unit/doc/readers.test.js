// One rule of id assignment (issue 19.2) for curves (restore.js), nodes and tracks (scene.js):
// explicit ids first, then the least free `${prefix}n` for each missing one.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readIds, DocumentError } from '../../../src/doc/readers.js';
import { restore } from '../../../src/doc/restore.js';

test('readIds: explicit ids kept, missing ones the least free prefix + n, never an explicit one', () => {
  assert.deepEqual(readIds([{ id: 'c2' }, {}, {}, { id: 'c1x' }], 'curves', 'c'), ['c2', 'c1', 'c3', 'c1x']);
  assert.throws(() => readIds([{ id: 'a' }, { id: 'a' }], 'nodes', 'n', 'node'), (e) => e instanceof DocumentError && /nodes\[1\]\.id: duplicate node id "a"/.test(e.message));
  assert.throws(() => readIds([{ id: '' }], 'tracks', 't', 'track'), /tracks\[0\]\.id: expected a non-empty string/);
  assert.throws(() => readIds([3], 'curves', 'c'), /curves\[0\]: expected an object/);
});

test('curves, nodes and tracks of a document get their ids by that one rule', () => {
  const curve = (extra) => ({ type: 'bezier', keys: [{ p: [0, 0] }, { p: [1, 1] }], ...extra });
  const doc = restore({
    format: 'spline-studio', version: 2,
    curves: [curve({ id: 'c2' }), curve({}), curve({})],
    scene: { nodes: [{ id: 'n2', name: 'a', shape: { curves: ['c2'] } }, { name: 'b' }, { name: 'c' }] },
    animation: { tracks: [{ node: 'n2', channel: 'rotate', keys: [{ time: 0, value: 0 }] }, { id: 't1', node: 'n2', channel: 'opacity', keys: [{ time: 0, value: 1 }] }] },
  });
  assert.deepEqual(doc.curves.map((c) => c.id), ['c2', 'c1', 'c3']);
  assert.deepEqual(doc.scene.nodes.map((n) => n.id), ['n2', 'n1', 'n3']);
  assert.deepEqual(doc.animation.tracks.map((t) => t.id), ['t2', 't1']);
  assert.throws(() => restore({ format: 'spline-studio', version: 2, curves: [curve({ id: 'x' }), curve({ id: 'x' })] }), /curves\[1\]\.id: duplicate id "x"/);
});
