// The pen after a refused commit (a helper's review): a key past restore()'s coordinate limit is
// refused when the press ends; the pen must not then select or continue the curve of that press
// (for a new curve, one that was never made).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { worldToScreen } from '../../../src/editor/camera.js';
import { editorWith, docOf } from './env.js';

function at(ed, type, w) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false });
}
const click = (ed, w) => { at(ed, 'down', w); at(ed, 'up', w); };
const FAR = 3e9; // past the coordinate limit

test('a refused first key: nothing selected, nothing being drawn, the next click starts a fresh curve', () => {
  const { ed, messages } = editorWith('pen', docOf(), { x: FAR, y: 0, zoom: 1 });
  click(ed, [FAR + 100, 100]);
  assert.deepEqual(ed.doc.curves, [], 'no curve was made');
  assert.ok(messages.some((m) => /not made/.test(m.text ?? m)), JSON.stringify(messages));
  assert.equal(ed.selection.curveId, null, 'the curve that was never made is not selected');
  assert.equal(ed.machines.pen.memory.drawingId, null, 'and not being drawn');
  assert.equal(ed.history.past.length, 0, 'no undo step');
  ed.setCamera({ x: 0, y: 0, zoom: 1 });
  click(ed, [100, 100]);
  click(ed, [200, 100]);
  assert.equal(ed.doc.curves.length, 1);
  assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[100, 100], [200, 100]]);
});

test('a refused key while drawing: the curve keeps its keys, its end stays selected, drawing continues', () => {
  const { ed } = editorWith('pen', docOf(), { x: 0, y: 0, zoom: 1 });
  click(ed, [100, 100]);
  click(ed, [200, 100]);
  const id = ed.selection.curveId;
  const past = ed.history.past.length;
  at(ed, 'down', [300, 100]);
  // Pulled far out: the handle lands past the limit, so the commit is refused.
  at(ed, 'move', [FAR, 100]);
  at(ed, 'up', [FAR, 100]);
  const c = ed.doc.curves.find((x) => x.id === id);
  assert.equal(c.keys.length, 2, 'the refused key is not there');
  assert.equal(ed.history.past.length, past, 'no undo step');
  assert.deepEqual(ed.selection, { curveId: id, keys: [1] }, 'the end key stays selected (not index 2 of a key never made)');
  assert.equal(ed.machines.pen.memory.drawingId, id, 'still drawing that curve');
  click(ed, [300, 150]);
  assert.deepEqual(ed.doc.curves.find((x) => x.id === id).keys.map((k) => k.p), [[100, 100], [200, 100], [300, 150]]);
});
