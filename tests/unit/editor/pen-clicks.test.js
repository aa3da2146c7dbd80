// Issue 7, item 1 and the pen's small items: while a curve is being drawn every click continues
// it; no document ever keeps a one-key curve from the pen; closing by a press or a drag on the
// first key (the drag shapes the closing tangent); Shift steps of 45 degrees for keys.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { worldToScreen } from '../../../src/editor/camera.js';
import { editorWith, docOf } from './env.js';
import { approx, makeCurve } from '../helpers.js';

function at(ed, type, w, mods = {}) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
}
const click = (ed, w, mods) => { at(ed, 'down', w, mods); at(ed, 'up', w, mods); };
function drag(ed, from, to, { steps = 4, ...mods } = {}) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= steps; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / steps, from[1] + (to[1] - from[1]) * k / steps], mods);
  at(ed, 'up', to, mods);
}
const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
// A straight horizontal curve at y = 200 from x = 100 to x = 500: the pen crosses it.
const other = () => makeCurve('bezier', [corner([100, 200]), corner([500, 200])], { id: 'other' });
const noStubs = (ed) => assert.deepEqual(ed.doc.curves.filter((c) => c.keys.length < 2).map((c) => c.id), [], 'no one-key curve');

describe('pen: every click continues the curve being drawn', () => {
  test('regression: a click on another curve\'s segment adds a key to the curve being drawn, not to that curve', () => {
    const { ed } = editorWith('pen', docOf(other()));
    click(ed, [300, 100]);
    const drawn = ed.selection.curveId;
    click(ed, [300, 200]); // on the other curve's segment
    const o = ed.doc.curves.find((c) => c.id === 'other');
    assert.equal(o.keys.length, 2, 'the other curve is untouched');
    const c = ed.doc.curves.find((x) => x.id === drawn);
    assert.deepEqual(c.keys.map((k) => k.p), [[300, 100], [300, 200]]);
    click(ed, [300, 300]);
    assert.equal(ed.doc.curves.find((x) => x.id === drawn).keys.length, 3, 'still drawing the same curve');
    noStubs(ed);
  });

  test('regression: the first click after a new curve\'s first key, on another curve, does not leave a one-key curve', () => {
    const { ed } = editorWith('pen', docOf(other()));
    click(ed, [300, 100]);
    click(ed, [100, 200]); // on the other curve's first key
    noStubs(ed);
    assert.equal(ed.doc.curves.length, 2);
    assert.equal(ed.doc.curves.find((c) => c.id === 'other').keys.length, 2);
  });

  test('a click on another curve\'s key while drawing continues the drawn curve', () => {
    const { ed } = editorWith('pen', docOf(other()));
    click(ed, [300, 100]);
    click(ed, [350, 120]);
    click(ed, [500, 200]);
    const drawn = ed.doc.curves.find((c) => c.id !== 'other');
    assert.deepEqual(drawn.keys.map((k) => k.p), [[300, 100], [350, 120], [500, 200]]);
  });

  test('selecting another curve from outside while drawing does not abandon the drawn one as a stub', () => {
    const { ed } = editorWith('pen', docOf(other()));
    click(ed, [300, 100]);
    const drawn = ed.selection.curveId;
    ed.run('select.curve', 'other');
    click(ed, [320, 50]);
    assert.equal(ed.doc.curves.find((c) => c.id === drawn).keys.length, 2);
    noStubs(ed);
  });

  test('without a curve being drawn, a click on a segment still inserts a key there', () => {
    const { ed } = editorWith('pen', docOf(other()));
    click(ed, [300, 200]);
    assert.equal(ed.doc.curves.length, 1);
    assert.equal(ed.doc.curves[0].keys.length, 3);
  });
});

describe('pen: closing on the first key', () => {
  test('a drag from the first key closes the curve and shapes the closing tangent (one undo entry)', () => {
    const { ed } = editorWith('pen');
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    click(ed, [200, 200]);
    const depth = ed.history.past.length;
    drag(ed, [100, 100], [100, 60]);
    const c = ed.doc.curves[0];
    assert.equal(c.closed, true);
    assert.equal(c.keys.length, 3, 'no key added');
    approx(c.keys[0].out, [100, 60], 1e-9, 'out handle where the drag ended');
    approx(c.keys[0].in, [100, 140], 1e-9, 'in handle mirrored: the closing segment is shaped');
    assert.equal(c.keys[0].continuity, 'C1');
    assert.equal(ed.history.past.length, depth + 1);
    assert.equal(ed.selection.curveId, null);
    assert.equal(ed.drawingCurveId(), null);
  });

  test('a press without a drag on the first key closes the curve, the key unchanged', () => {
    const { ed } = editorWith('pen');
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    click(ed, [200, 200]);
    const k0 = ed.doc.curves[0].keys[0];
    click(ed, [100, 100]);
    assert.equal(ed.doc.curves[0].closed, true);
    assert.deepEqual(ed.doc.curves[0].keys[0], k0);
  });
});

describe('pen: double-click', () => {
  test('regression: a double-click on the first key closes the curve and starts no new one', () => {
    const { ed } = editorWith('pen');
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    click(ed, [200, 200]);
    click(ed, [100, 100]);
    click(ed, [100, 100]);
    assert.equal(ed.doc.curves.length, 1);
    assert.equal(ed.doc.curves[0].closed, true);
    assert.equal(ed.drawingCurveId(), null);
    assert.deepEqual(ed.selection, { curveId: null, keys: [] }, 'done, as after Enter');
    at(ed, 'move', [300, 300]);
    click(ed, [300, 300]);
    assert.equal(ed.doc.curves.length, 2, 'a later click starts a new curve');
  });

  test('a double-click on the last key placed ends the curve and starts no new one', () => {
    const { ed } = editorWith('pen');
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    click(ed, [200, 100]);
    assert.equal(ed.doc.curves.length, 1);
    assert.equal(ed.doc.curves[0].keys.length, 2);
    assert.equal(ed.selection.curveId, null);
  });
});

describe('pen: Shift', () => {
  test('Shift puts a new key on a 45 degree ray from the last key', () => {
    const { ed } = editorWith('pen');
    click(ed, [100, 100]);
    click(ed, [200, 130], { shiftKey: true });
    const k = ed.doc.curves[0].keys[1].p;
    approx(k[1], 100, 1e-9, '17 degrees rounds to 0, not to 15');
  });
});
