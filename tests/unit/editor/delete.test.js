// Deleting keys: the Delete point tool driven by synthetic clicks, and the Delete action (the
// Delete / Backspace keys). The curve stays valid; neighbours keep their handles and continuity;
// a curve left with fewer than two keys is removed, undoably.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { worldToScreen } from '../../../src/editor/camera.js';
import { restore } from '../../../src/doc/restore.js';
import { editorWith, docOf } from './env.js';
import { makeCurve, TYPES } from '../helpers.js';


const setup = (doc, camera) => editorWith('delete', doc, camera);

function click(ed, w, mods = {}) {
  const e = { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods };
  ed.pointerEvent('down', e);
  ed.pointerEvent('up', e);
}
const undoDepth = (ed) => ed.history.past.length;

// Four Bezier keys, one of each continuity and a C1 end, with handles that agree with the labels.
const mixed = () => docOf(makeCurve('bezier', [
  { p: [100, 100], in: [70, 130], out: [130, 70], continuity: 'C1' },
  { p: [200, 100], in: [180, 80], out: [240, 140], continuity: 'G1' },
  { p: [300, 100], in: [280, 60], out: [330, 110], continuity: 'C0' },
  { p: [400, 100], in: [370, 70], out: [430, 130], continuity: 'C1' },
]));

const keysOf = (n) => Array.from({ length: n }, (_, i) => ({ p: [100 + 100 * i, 100 + (i % 2) * 60] }));

describe('delete tool', () => {
  test('one click on a key of any visible curve removes that key (no need to select the curve first)', () => {
    const { ed, trace } = setup(mixed());
    assert.equal(ed.selection.curveId, null);
    click(ed, [300, 100]);
    const c = ed.doc.curves[0];
    assert.deepEqual(c.keys.map((k) => k.p), [[100, 100], [200, 100], [400, 100]]);
    assert.equal(undoDepth(ed), 1);
    assert.equal(ed.undoLabel, 'Delete key');
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [] });
    assert.deepEqual(trace, ['delete.idle']);
  });

  test('the neighbours of a deleted key keep their handles and continuity (the same key objects)', () => {
    const { ed } = setup(mixed());
    ed.select('c1', []);
    const before = ed.doc.curves[0];
    click(ed, [300, 100]);
    const c = ed.doc.curves[0];
    assert.equal(c.keys[0], before.keys[0]);
    assert.equal(c.keys[1], before.keys[1]);
    assert.equal(c.keys[2], before.keys[3]);
    assert.deepEqual(c.keys.map((k) => k.continuity), ['C1', 'G1', 'C1']);
    assert.deepEqual(restore(ed.doc), ed.doc, 'the document stays valid');
  });

  test('undo brings the deleted key back: the document before, as the same object', () => {
    const { ed } = setup(mixed());
    ed.select('c1', []);
    const before = ed.doc;
    click(ed, [200, 100]);
    ed.undo();
    assert.equal(ed.doc, before);
  });

  for (const type of TYPES) {
    test(`${type}: deleting down to one key removes the curve, undoably`, () => {
      const doc = docOf(makeCurve(type, keysOf(3)), makeCurve(type, keysOf(2).map((k) => ({ p: [k.p[0], k.p[1] + 300] })), { id: 'c2', name: 'Other' }));
      const { ed, messages } = setup(doc);
      const other = ed.doc.curves[1];
      ed.select('c1', []);
      click(ed, [200, 160]);
      assert.equal(ed.doc.curves[0].keys.length, 2);
      const twoKeys = ed.doc;
      ed.select('c1', []);
      click(ed, [100, 100]);
      assert.deepEqual(ed.doc.curves.map((c) => c.id), ['c2'], 'the curve is gone');
      assert.equal(ed.doc.curves[0], other, 'the other curve is untouched');
      assert.deepEqual(ed.selection, { curveId: null, keys: [] });
      assert.equal(messages.length, 1);
      assert.match(messages[0].text, /Undo/);
      ed.undo();
      assert.equal(ed.doc, twoKeys, 'undo brings it back');
    });
  }

  test('a closed curve stays closed when one of its keys is deleted', () => {
    const doc = docOf(makeCurve('catmull-rom', keysOf(4), { closed: true }));
    const { ed } = setup(doc);
    ed.select('c1', []);
    click(ed, [200, 160]);
    assert.equal(ed.doc.curves[0].closed, true);
    assert.equal(ed.doc.curves[0].keys.length, 3);
  });

  test('clicking a curve away from its keys selects it and changes nothing', () => {
    const doc = docOf(makeCurve('bezier', keysOf(3)), makeCurve('bezier', keysOf(3).map((k) => ({ p: [k.p[0], k.p[1] + 300] })), { id: 'c2' }));
    const { ed } = setup(doc);
    ed.select('c1', []);
    const before = ed.doc;
    click(ed, [150, 430]); // the middle of c2's first (straight) segment
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: 'c2', keys: [] });
  });

  test('clicking empty canvas clears the selection and changes nothing', () => {
    const { ed } = setup(mixed());
    ed.select('c1', [1]);
    const before = ed.doc;
    click(ed, [600, 500]);
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
  });

  test('a key is hit within the same screen radius at another zoom and pan', () => {
    const { ed } = setup(mixed(), { x: 150, y: 50, zoom: 4 });
    ed.select('c1', []);
    click(ed, [302.5, 100]); // 10 px from the key on screen: a miss
    assert.equal(ed.doc.curves[0].keys.length, 4);
    click(ed, [301.5, 100.5]); // 6.3 px from the key on screen: a hit
    assert.equal(ed.doc.curves[0].keys.length, 3);
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p[0]), [100, 200, 400]);
  });
});

describe('delete action (Delete / Backspace)', () => {
  test('removes every selected key as one undo entry', () => {
    const { ed } = setup(mixed());
    ed.setTool('select');
    ed.select('c1', [1, 2]);
    ed.run('delete');
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[100, 100], [400, 100]]);
    assert.equal(undoDepth(ed), 1);
    assert.equal(ed.undoLabel, 'Delete keys');
  });

  test('with a curve but no keys selected, removes the curve', () => {
    const { ed } = setup(mixed());
    ed.select('c1', []);
    const before = ed.doc;
    ed.run('delete');
    assert.equal(ed.doc.curves.length, 0);
    ed.undo();
    assert.equal(ed.doc, before);
  });

  test('with nothing selected, does nothing', () => {
    const { ed } = setup(mixed());
    const before = ed.doc;
    ed.run('delete');
    assert.equal(ed.doc, before);
    assert.equal(undoDepth(ed), 0);
  });

  test('selecting every key but one removes the curve', () => {
    const { ed } = setup(mixed());
    ed.select('c1', [0, 1, 3]);
    ed.run('delete');
    assert.equal(ed.doc.curves.length, 0);
  });
});
