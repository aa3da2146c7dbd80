// Issue 20.6: a key added to a full track (200,000 keys, LIMITS.maxKeys) is refused with a notice
// that says why and with the count, never an uncaught exception; the document is unchanged. The
// same for a nudge of the node with Auto-key on, and for any action's refusal through Editor.run.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../../src/editor/editor.js';
import { Animator } from '../../../../src/editor/animator/animator.js';
import { installAnimActions } from '../../../../src/editor/animator/actions.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { restore } from '../../../../src/doc/restore.js';
import { LIMITS } from '../../../../src/limits.js';

const full = () => restore({
  format: 'spline-studio', version: 3,
  curves: [{ id: 'c1', type: 'bezier', keys: [{ p: [0, 0] }, { p: [10, 0] }] }],
  scene: { nodes: [{ id: 'n1', name: 'Spinner', shape: { curves: ['c1'] } }] },
  animation: {
    duration: 10, fps: 30,
    // Keys at 0, 1e-5, 2e-5, ... (1.99999 s at the last): time 5 s has no key.
    tracks: [{ id: 't1', node: 'n1', channel: 'rotate', type: 'linear', keys: Array.from({ length: LIMITS.maxKeys }, (_, i) => ({ time: i * 1e-5, value: i % 360 })) }],
  },
});

function setup() {
  const editor = new Editor({ doc: full(), validate: checkAnimation });
  const animator = new Animator(editor, { clock: () => 0 });
  installAnimActions(editor, animator);
  const said = [];
  editor.on((what) => { if (what.message) said.push(what.message); });
  editor.selectNode('n1');
  animator.setTime(5);
  return { editor, animator, said };
}

test('K on a full track: a notice with the count, the document unchanged, nothing thrown', () => {
  const { editor, animator, said } = setup();
  const before = editor.doc;
  assert.equal(animator.addKey(), false);
  assert.equal(editor.doc, before);
  const last = said.at(-1);
  assert.equal(last.level, 'error');
  assert.match(last.text, /^No key was added: this would make 200,001 keys in track "rotate"; a track holds at most 200,000\.$/);
  // Through the action (the K shortcut runs it), too.
  said.length = 0;
  assert.doesNotThrow(() => editor.run('anim.addKey'));
  assert.match(said.at(-1).text, /200,001 keys/);
  // A key at a time the track already has replaces it: allowed.
  animator.setTime(0);
  assert.equal(animator.addKey(), true);
  assert.equal(editor.doc.animation.tracks[0].keys.length, LIMITS.maxKeys);
});

test('Editor.run says any command refusal (a RangeError) instead of throwing; other errors still throw', () => {
  const editor = new Editor();
  const said = [];
  editor.on((what) => { if (what.message) said.push(what.message.text); });
  editor.defineAction('test.refuse', () => { throw new RangeError('this would make 10,001 curves; a document holds at most 10,000'); });
  editor.defineAction('test.bug', () => { throw new TypeError('x is undefined'); });
  assert.doesNotThrow(() => editor.run('test.refuse'));
  assert.deepEqual(said, ['That edit was not made: this would make 10,001 curves; a document holds at most 10,000.']);
  assert.throws(() => editor.run('test.bug'), TypeError);
});

test('dragging a node whose translate.x track is full, Auto-key on: one notice with the count, nothing moves', async () => {
  const { createTransformTool } = await import('../../../../src/editor/tools/transform.js');
  const { installEditActions } = await import('../../../../src/editor/actions.js');
  const sq = [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p, in: p, out: p, continuity: 'C0' }));
  const doc = restore({
    format: 'spline-studio', version: 3,
    curves: [{ id: 'c1', type: 'bezier', closed: true, keys: sq, style: { fill: '#000000' } }],
    scene: { nodes: [{ id: 'n1', name: 'Box', shape: { curves: ['c1'] } }] },
    animation: { duration: 10, fps: 30, tracks: [{ id: 't1', node: 'n1', channel: 'translate.x', type: 'linear', keys: Array.from({ length: LIMITS.maxKeys }, (_, i) => ({ time: i * 1e-5, value: 200 })) }] },
  });
  const ed = new Editor({ doc, validate: checkAnimation, width: 800, height: 600 });
  ed.setCamera({ x: -100, y: -50, zoom: 2 });
  installEditActions(ed);
  const animator = new Animator(ed, { clock: () => 0 });
  ed.addTool(createTransformTool(animator));
  ed.setTool('transform');
  ed.selectNode('n1');
  animator.setTime(5);
  animator.setAutoKey(true);
  const said = [];
  ed.on((what) => { if (what.message) said.push(what.message); });
  const before = ed.doc;
  const at = (w) => [(w[0] - ed.camera.x) * ed.camera.zoom, (w[1] - ed.camera.y) * ed.camera.zoom];
  const from = at([250, 50]);
  ed.pointerEvent('down', { screen: from, world: [250, 50], button: 0 });
  for (let i = 1; i <= 4; i++) ed.pointerEvent('move', { screen: [from[0] + 10 * i, from[1]], world: [250 + 5 * i, 50], button: 0 });
  ed.pointerEvent('up', { screen: [from[0] + 40, from[1]], world: [270, 50], button: 0 });
  assert.equal(ed.doc.animation.tracks[0].keys.length, LIMITS.maxKeys);
  assert.deepEqual(ed.doc.animation, before.animation);
  const refusals = said.filter((m) => /not moved/.test(m.text));
  assert.equal(refusals.length, 1, said.map((m) => m.text).join(' | '));
  assert.match(refusals[0].text, /this would make 200,001 keys in track "translate\.x"/);
});
