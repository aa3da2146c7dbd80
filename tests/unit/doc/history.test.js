// Undo as a stack of earlier documents: { past, present, future } of immutable documents, bounded
// by entry count and by the keys it holds; and the editor's use of it (one entry per edit, a
// transaction is one entry, undo cancels a transaction in progress).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { createHistory, push, undo, redo, canUndo, canRedo, undoLabel, redoLabel, keyCount, trackKeyCount } from '../../../src/doc/history.js';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { deepFreeze, makeCurve } from '../helpers.js';

/** A stand-in document: history only reads curves[].keys.length. */
const fake = (name, keys = 1) => ({ name, curves: [{ keys: new Array(keys) }] });

describe('history: the stack', () => {
  test('a new history has nothing to undo or redo', () => {
    const h = createHistory(fake('a'));
    assert.equal(canUndo(h), false);
    assert.equal(canRedo(h), false);
    assert.equal(undoLabel(h), null);
    assert.equal(redoLabel(h), null);
    assert.equal(undo(h), h);
    assert.equal(redo(h), h);
  });

  test('undo/redo chain: push a, b, c; undo twice; redo twice', () => {
    const [a, b, c] = ['a', 'b', 'c'].map((n) => fake(n));
    let h = createHistory(a);
    h = push(h, b, 'to b');
    h = push(h, c, 'to c');
    assert.equal(h.present, c);
    assert.equal(undoLabel(h), 'to c');
    h = undo(h);
    assert.equal(h.present, b);
    assert.equal(undoLabel(h), 'to b');
    assert.equal(redoLabel(h), 'to c');
    h = undo(h);
    assert.equal(h.present, a);
    assert.equal(canUndo(h), false);
    h = redo(h);
    assert.equal(h.present, b);
    h = redo(h);
    assert.equal(h.present, c);
    assert.equal(canRedo(h), false);
    assert.equal(undoLabel(h), 'to c');
  });

  test('a new edit after undo drops the redo future', () => {
    const [a, b, c, d] = ['a', 'b', 'c', 'd'].map((n) => fake(n));
    let h = push(push(createHistory(a), b), c);
    h = push(undo(h), d, 'to d');
    assert.equal(h.present, d);
    assert.equal(canRedo(h), false);
    assert.equal(undo(h).present, b);
  });

  test('pushing the present document again adds no entry', () => {
    const a = fake('a');
    const h = createHistory(a);
    assert.equal(push(h, a), h);
  });

  test('histories are values: push, undo and redo never change their argument', () => {
    const [a, b, c] = ['a', 'b', 'c'].map((n) => fake(n));
    const h0 = deepFreeze(push(push(createHistory(a), b, 'b'), c, 'c'));
    const h1 = undo(h0);
    deepFreeze(h1);
    redo(h1);
    push(h1, fake('d'));
    assert.equal(h0.present, c);
    assert.equal(h0.past.length, 2);
    assert.equal(h1.future.length, 1);
  });

  test('bounded by count: after 250 pushes the 200 most recent entries remain, oldest first dropped', () => {
    const docs = Array.from({ length: 251 }, (_, i) => fake(`d${i}`));
    let h = createHistory(docs[0]);
    for (let i = 1; i <= 250; i++) h = push(h, docs[i], `edit ${i}`);
    assert.equal(h.past.length, 200);
    assert.equal(h.labels.past.length, 200);
    assert.equal(h.past[0], docs[50]);
    assert.equal(h.labels.past[0], 'edit 51', 'labels stay with their entries');
    let steps = 0;
    while (canUndo(h)) { h = undo(h); steps++; }
    assert.equal(steps, 200);
    assert.equal(h.present, docs[50]);
  });

  test('bounded by keys held: documents of 600,000 keys keep only as many entries as fit in 2,000,000', () => {
    let h = createHistory(fake('d0', 600_000));
    for (let i = 1; i <= 10; i++) h = push(h, fake(`d${i}`, 600_000));
    // present 600k + two past entries 1.2M = 1.8M; a third would pass 2M.
    assert.equal(h.past.length, 2);
    assert.deepEqual(h.past.map((d) => d.name), ['d8', 'd9']);
  });

  test('even a document larger than the whole budget can be undone one step', () => {
    let h = createHistory(fake('small'));
    h = push(h, fake('huge', 3_000_000));
    h = push(h, fake('huger', 3_000_000));
    assert.equal(h.past.length, 1);
    assert.equal(undo(h).present.name, 'huge');
  });
});

describe('history: what an entry costs', () => {
  // A document of one huge track (and a small curve), the track's keys an array of `n` slots.
  const trackDoc = (name, keys) => ({ name, curves: [{ keys: new Array(3) }], animation: { tracks: [{ channel: 'rotate', keys }] } });

  test('track keys count: 600,000-key tracks, each version new, keep two past entries as curves would', () => {
    let h = createHistory(trackDoc('d0', new Array(600_000)));
    for (let i = 1; i <= 10; i++) h = push(h, trackDoc(`d${i}`, new Array(600_000)));
    assert.equal(h.past.length, 2, 'before, track keys were not counted and all 10 were kept');
    assert.deepEqual(h.past.map((d) => d.name), ['d8', 'd9']);
  });

  test('shape keys count whole: a shape key holds its curve\'s keys', () => {
    const shapeKeys = () => Array.from({ length: 4 }, () => ({ shape: new Array(150_000) }));
    const doc = (name) => ({ name, curves: [], animation: { tracks: [{ channel: 'shape', keys: shapeKeys() }] } });
    let h = createHistory(doc('d0'));
    for (let i = 1; i <= 10; i++) h = push(h, doc(`d${i}`));
    assert.equal(h.past.length, 2);
  });

  test('what the next entry shares costs nothing: edits of a small curve beside a huge shared track keep every entry', () => {
    const huge = new Array(1_500_000);
    let h = createHistory(trackDoc('d0', huge));
    for (let i = 1; i <= 150; i++) h = push(h, trackDoc(`d${i}`, huge));
    assert.equal(h.past.length, 150, 'the shared track is counted once, in the present');
  });

  test('keyCount and trackKeyCount read curves, tracks and shape keys', () => {
    const d = { curves: [{ keys: new Array(5) }], animation: { tracks: [{ channel: 'x', keys: new Array(7) }, { channel: 'shape', keys: [{ shape: new Array(5) }, { shape: new Array(5) }] }] } };
    assert.equal(keyCount(d), 5 + 7 + 2 + 10);
    assert.equal(trackKeyCount(d), 7 + 12);
  });
});

describe('history: bounds and labels at their edges', () => {
  // Stand-in documents of given key arrays (curves' keys): what two documents share is an array.
  const doc = (name, ...arrays) => ({ name, curves: arrays.map((keys) => ({ keys })) });
  const keys = (n) => new Array(n);
  const undoAll = (h) => { const seen = []; while (canUndo(h)) { h = undo(h); seen.push(h.present.name); } return seen; };

  test('a history made with its own bounds keeps them through pushes, undos and redos', () => {
    let h = createHistory(fake('d0'), { maxEntries: 3 });
    for (let i = 1; i <= 5; i++) h = push(h, fake(`d${i}`));
    assert.deepEqual(h.past.map((d) => d.name), ['d2', 'd3', 'd4']);
    h = redo(undo(h));
    h = push(h, fake('d6'));
    assert.deepEqual(h.past.map((d) => d.name), ['d3', 'd4', 'd5']);
  });

  test('an edit pushed without a label is called "edit"; a new edit leaves nothing to redo', () => {
    const [a, b, c] = ['a', 'b', 'c'].map((n) => fake(n));
    const h = push(undo(push(createHistory(a), b, 'to b')), c);
    assert.equal(undoLabel(h), 'edit');
    assert.equal(redoLabel(h), null);
  });

  test('undo walks the labels back one at a time; redo keeps what it passed undoable', () => {
    const [a, b, c, d] = ['a', 'b', 'c', 'd'].map((n) => fake(n));
    let h = push(push(push(createHistory(a), b, 'one'), c, 'two'), d, 'three');
    h = undo(h);
    assert.deepEqual([undoLabel(h), redoLabel(h)], ['two', 'three']);
    h = redo(undo(h));
    assert.equal(h.present, c);
    assert.deepEqual(undoAll(h), ['b', 'a'], 'the redone steps undo again');
  });

  test('a history exactly at its key budget keeps every entry', () => {
    // Three documents of 5 keys, nothing shared: 15 keys in all, the budget.
    let h = createHistory(doc('d1', keys(5)), { maxKeys: 15 });
    h = push(push(h, doc('d2', keys(5))), doc('d3', keys(5)));
    assert.deepEqual(h.past.map((d) => d.name), ['d1', 'd2']);
  });

  test('an entry costs what its next entry does not share, not what the present does not', () => {
    // a and b share their 10 keys; c has 10 others. Held: c 10 + b 10 + a 0 = 20 of 25.
    const shared = keys(10);
    let h = createHistory(doc('a', shared), { maxKeys: 25 });
    h = push(push(h, doc('b', shared)), doc('c', keys(10)));
    assert.deepEqual(undoAll(h), ['b', 'a']);
  });

  test('after undo and a different edit, an entry costs what the new next entry does not share', () => {
    // a's 10 keys: not shared by b (a cost of 10), then shared by c and d (a cost of 0).
    const mine = keys(10);
    let h = createHistory(doc('a', mine), { maxKeys: 18 });
    h = push(h, doc('b', keys(10)));
    h = push(undo(h), doc('c', mine));
    h = push(h, doc('d', mine));
    assert.deepEqual(undoAll(h), ['c', 'a'], 'd 10 + c 0 + a 0 fits in 18');
  });

  test('documents missing parts count what they have: no curves, no animation, a shape key without its shape', () => {
    const tracksOnly = { animation: { tracks: [{ channel: 'x', keys: keys(2) }, { channel: 'shape', keys: [{}] }] } };
    assert.equal(keyCount(tracksOnly), 3);
    assert.equal(trackKeyCount(tracksOnly), 3);
    assert.equal(keyCount({ curves: [{ keys: keys(4) }] }), 4);
  });
});

describe('history: in the editor', () => {
  const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
  const setup = () => {
    const ed = new Editor({ doc: docOf(makeCurve('catmull-rom', [{ p: [0, 0] }, { p: [100, 0] }, { p: [200, 50] }])) });
    installEditActions(ed);
    ed.select('c1', [0]);
    return ed;
  };

  test('each edit is one entry; undo and redo walk the same documents back and forth', () => {
    const ed = setup();
    const docs = [ed.doc];
    for (let i = 0; i < 5; i++) { ed.run('nudge', 1, 0); docs.push(ed.doc); }
    for (let i = 4; i >= 0; i--) { ed.undo(); assert.equal(ed.doc, docs[i]); }
    assert.equal(ed.canUndo, false);
    for (let i = 1; i <= 5; i++) { ed.redo(); assert.equal(ed.doc, docs[i]); }
    assert.equal(ed.canRedo, false);
  });

  test('a transaction is one entry however many previews it shows', () => {
    const ed = setup();
    const before = ed.doc;
    ed.begin('Many moves');
    for (let i = 1; i <= 30; i++) ed.apply({ ...before, curves: before.curves.map((c) => ({ ...c, name: `n${i}` })) });
    assert.equal(ed.history.past.length, 0, 'nothing is pushed during the transaction');
    ed.commit();
    assert.equal(ed.history.past.length, 1);
    assert.equal(ed.doc.curves[0].name, 'n30');
    assert.equal(ed.undoLabel, 'Many moves');
    ed.undo();
    assert.equal(ed.doc, before);
  });

  test('a transaction that changed nothing adds no entry', () => {
    const ed = setup();
    ed.begin('Nothing');
    ed.commit();
    assert.equal(ed.canUndo, false);
  });

  test('undo during a transaction only cancels it (the edit in progress is what it takes back)', () => {
    const ed = setup();
    ed.run('nudge', 5, 0);
    const nudged = ed.doc;
    ed.begin('Drag');
    ed.apply({ ...nudged, curves: [] });
    ed.undo();
    assert.equal(ed.inTransaction, false);
    assert.equal(ed.doc, nudged, 'the drag is gone, the nudge before it stays');
    ed.undo();
    assert.deepEqual(ed.doc.curves[0].keys[0].p, [0, 0]);
    ed.redo();
    assert.equal(ed.doc, nudged, 'the cancelled preview never entered the history');
  });

  test('undo drops selected keys that no longer exist', () => {
    const ed = setup();
    ed.setTool('pen');
    ed.select('c1', [2]);
    const w = [300, 50];
    ed.pointerEvent('down', { screen: w, world: w, button: 0 });
    ed.pointerEvent('up', { screen: w, world: w, button: 0 });
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [3] });
    ed.undo();
    assert.equal(ed.doc.curves[0].keys.length, 3);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [] });
  });

  test('load() is undoable; with resetHistory it starts a fresh history', () => {
    const ed = setup();
    const before = ed.doc;
    ed.load(docOf(makeCurve('bspline', [{ p: [1, 1] }, { p: [2, 2] }])));
    assert.equal(ed.doc.curves[0].type, 'bspline');
    ed.undo();
    assert.equal(ed.doc, before);
    ed.load(docOf(), 'New', { resetHistory: true });
    assert.equal(ed.canUndo, false);
  });
});
