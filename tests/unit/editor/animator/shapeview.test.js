// The curve editor's view of shape keys (editor/animator/shapeview.js through a real Editor): it
// shows every keyed curve at the playhead; an edit there writes the shape key at the playhead
// (replacing one at that time, else adding one: the rule of every animated channel), a
// structural edit of the commands goes to every shape key, one its shape keys cannot follow is
// refused; undo takes each back in one step.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { approx } from '../../helpers.js';
import { Editor } from '../../../../src/editor/editor.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { restore } from '../../../../src/doc/restore.js';
import { createShapeView } from '../../../../src/editor/animator/shapeview.js';
import { setShapeKey, shapeTrackFor } from '../../../../src/doc/shapekeys.js';
import { moveKeys, insertKeyAt, setCurveProps } from '../../../../src/doc/commands.js';

function editorWith(time = { now: 0 }) {
  const doc = restore({ format: 'spline-studio', version: 3, curves: [
    { id: 'c1', type: 'bezier', keys: [{ p: [0, 0], out: [10, 0] }, { p: [30, 0], in: [20, 0] }] },
    { id: 'c2', type: 'bezier', keys: [{ p: [0, 50] }, { p: [30, 50] }] },
  ] });
  const ed = new Editor({ doc, validate: checkAnimation });
  const view = createShapeView(() => time.now);
  ed.setDocView(view);
  return { ed, view, time };
}
const store = (ed) => ed.history.present;
const shapes = (ed) => shapeTrackFor(store(ed), 'c1')?.keys.map((k) => [k.time, k.value, k.shape[1].p]) ?? null;

test('without shape keys the view is the document itself', () => {
  const { ed } = editorWith();
  assert.equal(ed.doc, store(ed));
  ed.apply(moveKeys(ed.doc, 'c1', [1], [0, 5]), 'move');
  assert.deepEqual(store(ed).curves[0].keys[1].p, [30, 5]);
  assert.equal(store(ed).animation.tracks.length, 0, 'no shape key without Key shape (Auto-key does not start them)');
});

test('an edit of a keyed curve at another time writes a shape key there; at a key\'s time it replaces that key', () => {
  const { ed, view, time } = editorWith();
  ed.apply(setShapeKey(ed.doc, 'c1', 0, ed.doc.curves[0].keys), 'Key shape');
  time.now = 1; ed.refreshView();
  ed.apply(moveKeys(ed.doc, 'c1', [1], [0, 20]), 'move');
  assert.deepEqual(shapes(ed), [[0, 0, [30, 0]], [1, 1, [30, 20]]]);
  assert.deepEqual(view.takeWrites(), { names: ['Curve 1'], time: 1 });
  // In between, the canvas shows the blend (the default track eases in and out: half way at 0.5 s).
  time.now = 0.5; ed.refreshView();
  approx(ed.doc.curves[0].keys[1].p, [30, 10], 1e-12);
  assert.notEqual(ed.doc, store(ed));
  // At 1 s again: the key there is replaced, none added.
  time.now = 1; ed.refreshView();
  ed.apply(moveKeys(ed.doc, 'c1', [1], [5, 0]), 'move');
  assert.deepEqual(shapes(ed), [[0, 0, [30, 0]], [1, 1, [35, 20]]]);
  assert.equal(view.takeWrites(), null);
  // Other fields pass through and keep the keyed shape.
  ed.apply(setCurveProps(ed.doc, 'c1', { style: { width: 7 } }), 'width');
  assert.equal(store(ed).curves[0].style.width, 7);
  assert.deepEqual(shapes(ed), [[0, 0, [30, 0]], [1, 1, [35, 20]]]);
  // One undo step each.
  ed.undo(); ed.undo();
  assert.deepEqual(shapes(ed), [[0, 0, [30, 0]], [1, 1, [30, 20]]]);
});

test('a drag at another time is one transaction: previewed, one shape key on commit, none after Esc', () => {
  const { ed, time } = editorWith();
  ed.apply(setShapeKey(ed.doc, 'c1', 0, ed.doc.curves[0].keys), 'Key shape');
  time.now = 2; ed.refreshView();
  const base = ed.begin('drag');
  for (const dy of [5, 10, 15]) ed.apply(moveKeys(base, 'c1', [0], [0, dy]));
  ed.cancel();
  assert.equal(shapes(ed).length, 1);
  const base2 = ed.begin('drag');
  for (const dy of [5, 10, 15]) ed.apply(moveKeys(base2, 'c1', [0], [0, dy]));
  ed.commit();
  assert.deepEqual(shapeTrackFor(store(ed), 'c1').keys.map((k) => [k.time, k.shape[0].p]), [[0, [0, 0]], [2, [0, 15]]]);
  assert.equal(ed.history.past.length, 2);
});

test('a key added on the canvas goes into every shape key; a structural change the shape keys did not follow is refused', () => {
  const { ed, time } = editorWith();
  ed.apply(setShapeKey(ed.doc, 'c1', 0, ed.doc.curves[0].keys), 'Key shape');
  time.now = 1; ed.refreshView();
  ed.apply(moveKeys(ed.doc, 'c1', [1], [0, 20]), 'move');
  time.now = 0.5; ed.refreshView();
  const r = insertKeyAt(ed.doc, 'c1', 0.5);
  assert.ok(ed.apply(r.doc, 'insert'));
  assert.deepEqual(shapeTrackFor(store(ed), 'c1').keys.map((k) => k.shape.length), [3, 3]);
  assert.equal(store(ed).curves[0].keys.length, 3);
  const messages = [];
  ed.on((w) => { if (w.message) messages.push(w.message.text); });
  const raw = { ...ed.doc, curves: ed.doc.curves.map((c) => (c.id === 'c1' ? { ...c, keys: c.keys.slice(0, 2) } : c)) };
  assert.equal(ed.apply(raw, 'cut'), false);
  assert.match(messages.at(-1), /That edit was not made: "Curve 1" has shape keys, and this edit changes its keys in a way its shape keys cannot follow/);
  assert.equal(store(ed).curves[0].keys.length, 3);
});
