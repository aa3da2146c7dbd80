// Issue 10: "An import can make a document that cannot be opened again". Every command that adds
// curves, keys, nodes or tracks, and Editor.apply behind them, keeps the document within
// restore()'s LIMITS: an edit past one is refused with a message naming the count and the limit,
// and nothing changes. appendCurves keeps its ids and names as before, in one pass.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore, LIMITS } from '../../../src/doc/restore.js';
import { appendCurves, duplicateCurve, uniqueName, appendKey, LimitError, limitProblem } from '../../../src/doc/commands.js';
import { makeNode } from '../../../src/doc/nodes.js';
import { setKey, pasteKeys, copyKeys, addPathTrack } from '../../../src/doc/tracks.js';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { checkAnimation } from '../../../src/doc/scene.js';
import { deepFreeze } from '../helpers.js';

// Documents built in restore()'s normal form directly (restoring 10,000 curves on a loaded machine
// costs more than the tests); the first test checks that the form is the normal one.
const key = (p) => ({ p, in: p.slice(), out: p.slice(), continuity: 'C1' });
const curve = (i, name = `Curve ${i + 1}`) => ({
  id: `c${i + 1}`, name, type: 'bezier', closed: false, hidden: false,
  keys: [key([i, 0]), key([i, 10])], style: { stroke: '#1f2937', fill: 'none', width: 2 },
});
const EMPTY = { format: 'spline-studio', version: 3, curves: [], scene: { width: 1280, height: 720, background: '#ffffff', nodes: [] }, animation: { duration: 5, fps: 30, loop: true, tracks: [] } };
const docWith = (n, extra = {}) => ({ ...EMPTY, curves: Array.from({ length: n }, (_, i) => curve(i)), ...extra });
const full = docWith(LIMITS.maxCurves);
const nearlyFull = docWith(LIMITS.maxCurves - 10);
const imported = (n) => Array.from({ length: n }, (_, i) => ({ name: 'Path', keys: [{ p: [i, 1] }, { p: [i, 2] }] }));

/** An editor whose present document is `doc` itself (the constructor would restore a copy). */
function editorOn(doc) {
  const ed = new Editor({ validate: checkAnimation });
  ed.store.reset(doc);
  installEditActions(ed);
  const messages = [];
  ed.on((what) => { if (what.message) messages.push(what.message); });
  return { ed, messages };
}

describe('curves: at most 10,000', () => {
  test('the documents of these tests are in normal form', () => {
    const small = docWith(3);
    assert.deepEqual(restore(small), small);
  });

  test('appendCurves past the limit throws a LimitError that counts them, before any work', () => {
    assert.throws(() => appendCurves(nearlyFull, imported(20)), (err) => {
      assert.ok(err instanceof LimitError && err instanceof RangeError);
      assert.equal(err.message, 'This would make 10,010 curves; a document holds at most 10,000');
      assert.equal(err.reason, 'this would make 10,010 curves; a document holds at most 10,000');
      return true;
    });
    // Refused on the count alone: even curves restore() would reject are not looked at.
    assert.throws(() => appendCurves(nearlyFull, [...imported(10), { keys: 'not keys' }]), LimitError);
  });

  test('appendCurves up to the limit is accepted, and the result passes restore() unchanged', () => {
    const { doc, ids } = appendCurves(nearlyFull, imported(10));
    assert.equal(doc.curves.length, LIMITS.maxCurves);
    assert.equal(ids.length, 10);
    assert.equal(limitProblem(doc), null);
    assert.deepEqual(restore({ ...doc, curves: doc.curves.slice(-10) }).curves, doc.curves.slice(-10));
    assert.equal(nearlyFull.curves.length, LIMITS.maxCurves - 10, 'the input is not changed');
  });

  test('duplicate on a full document throws; one below the limit it makes the 10,000th', () => {
    assert.throws(() => duplicateCurve(full, 'c1'), LimitError);
    assert.throws(() => duplicateCurve(full, 'c1'), { message: 'This would make 10,001 curves; a document holds at most 10,000' });
    const one = docWith(LIMITS.maxCurves - 1);
    assert.equal(duplicateCurve(one, 'c1').doc.curves.length, LIMITS.maxCurves);
    assert.deepEqual(duplicateCurve(full, 'nope'), { doc: full, id: null }, 'an unknown curve is not an error');
  });

  test('Ctrl+D on a full document: a message, the document and its history unchanged', () => {
    const { ed, messages } = editorOn(full);
    const before = ed.doc;
    ed.select('c1');
    ed.run('duplicate');
    assert.equal(ed.doc, before);
    assert.equal(ed.history.past.length, 0);
    assert.equal(messages.at(-1).text, 'That edit was not made: this would make 10,001 curves; a document holds at most 10,000.');
    assert.equal(messages.at(-1).level, 'error');
  });

  test('Editor.apply refuses any document over the count, however it was made (a hand-built one)', () => {
    const { ed, messages } = editorOn(full);
    const over = { ...full, curves: [...full.curves, { ...full.curves[0], id: 'extra' }] };
    assert.equal(ed.apply(over, 'Import'), false);
    assert.equal(ed.doc, full);
    assert.match(messages.at(-1).text, /10,001 curves; a document holds at most 10,000/);
    // In a transaction the draft is shown, and the commit refuses it.
    ed.begin('drag');
    ed.apply(over);
    ed.commit();
    assert.equal(ed.doc, full);
    assert.equal(ed.history.past.length, 0);
  });

  test('limitProblem counts and never reads keys of curves it is not given', () => {
    assert.equal(limitProblem(full), null);
    assert.equal(limitProblem({ curves: { length: 10_001 } }), 'this would make 10,001 curves; a document holds at most 10,000');
    const trap = { get keys() { throw new Error('read'); } };
    assert.equal(limitProblem({ curves: [trap, trap] }), null);
  });
});

describe('keys: at most 200,000 per curve and per track', () => {
  const big = { ...EMPTY, curves: [{ ...curve(0), id: 'big', name: 'Big', type: 'catmull-rom', keys: Array.from({ length: LIMITS.maxKeys }, (_, i) => ({ p: [i, 0], continuity: 'C1' })) }] };

  test('a key added to a full curve is refused by the editor with the count', () => {
    const { ed, messages } = editorOn(big);
    const { doc } = appendKey(ed.doc, 'big', { p: [0, 1], continuity: 'C1' });
    assert.equal(ed.apply(doc, 'Add key'), false);
    assert.equal(ed.doc, big);
    assert.equal(messages.at(-1).text, 'That edit was not made: this would make 200,001 keys in curve "Big"; a curve holds at most 200,000.');
  });

  test('setKey on a full track and pasteKeys past the limit throw with the count', () => {
    const base = restore({ ...docWith(1), scene: { nodes: [{ id: 'n1', shape: { curves: ['c1'] } }] } });
    const keys = Array.from({ length: LIMITS.maxKeys }, (_, i) => ({ time: i / 100, value: 0 }));
    const doc = { ...base, animation: { ...base.animation, tracks: [{ id: 't1', node: 'n1', channel: 'rotate', type: 'linear', extrapolate: 'hold', keys: keys.map((k) => ({ ...k, continuity: 'C0' })) }] } };
    assert.throws(() => setKey(doc, 'n1', 'rotate', -1, 5), { message: 'this would make 200,001 keys in track "rotate"; a track holds at most 200,000' });
    const clip = copyKeys(doc, [0, 1, 2].map((index) => ({ trackId: 't1', index })));
    assert.throws(() => pasteKeys(doc, clip, -10), /200,003 keys in track "rotate"/);
    assert.equal(setKey(doc, 'n1', 'rotate', 0, 5).animation.tracks[0].keys.length, LIMITS.maxKeys, 'replacing a key is fine');
  });
});

describe('nodes and tracks', () => {
  test('makeNode on a scene of 10,000 nodes throws with the count', () => {
    const node = restore({ ...docWith(1), scene: { nodes: [{ id: 'n1' }] } }).scene.nodes[0];
    const doc = docWith(1, { scene: { ...EMPTY.scene, nodes: Array.from({ length: LIMITS.maxNodes }, (_, i) => ({ ...node, id: `n${i + 1}` })) } });
    assert.throws(() => makeNode(doc, ['c1']), { name: 'RangeError', message: 'this would make 10,001 nodes; a scene holds at most 10,000' });
    const fewer = { ...doc, scene: { ...doc.scene, nodes: doc.scene.nodes.slice(1) } };
    assert.equal(makeNode(fewer, ['c1']).doc.scene.nodes.length, LIMITS.maxNodes);
  });

  test('a new track past 70,000 is refused by setKey, addPathTrack and pasteKeys', () => {
    const base = restore({ ...docWith(1), scene: { nodes: [{ id: 'n1' }, { id: 'n2' }] } });
    const filler = Array.from({ length: LIMITS.maxTracks }, (_, i) => ({ id: `f${i}`, node: 'n2', channel: 'rotate', type: 'linear', keys: [] }));
    const doc = { ...base, animation: { ...base.animation, tracks: filler } };
    const message = 'this would make 70,001 tracks; an animation holds at most 70,000';
    assert.throws(() => setKey(doc, 'n1', 'rotate', 0, 1), { message });
    assert.throws(() => addPathTrack(doc, 'n1', 'c1'), { message });
    const clip = { keys: [{ node: 'n1', channel: 'opacity', type: 'linear', dt: 0, key: { time: 0, value: 1, continuity: 'C0' } }] };
    assert.throws(() => pasteKeys(doc, clip, 0), { message });
  });

  test('the editor refuses a hand-built scene over the node count before reading it', () => {
    const { ed, messages } = editorOn(docWith(1));
    const nodes = Array.from({ length: LIMITS.maxNodes + 1 }, (_, i) => ({ id: `n${i}` }));
    assert.equal(ed.apply({ ...ed.doc, scene: { ...ed.doc.scene, nodes } }), false);
    assert.match(messages.at(-1).text, /10,001 nodes; a scene holds at most 10,000/);
  });
});

describe('appendCurves: the same ids and names as before, in one pass', () => {
  test('colliding and bad ids get the first free c<n>; good ones are kept', () => {
    const doc = deepFreeze(docWith(3)); // c1, c2, c3
    const { doc: out, ids } = appendCurves(doc, [
      { id: 'c2', keys: [{ p: [0, 0] }] }, { id: 'mine', keys: [{ p: [0, 0] }] }, { id: '', keys: [{ p: [0, 0] }] },
      { id: 'x'.repeat(65), keys: [{ p: [0, 0] }] }, { id: 'mine', keys: [{ p: [0, 0] }] }, { id: 'c5', keys: [{ p: [0, 0] }] },
    ]);
    assert.deepEqual(ids, ['c4', 'mine', 'c5', 'c6', 'c7', 'c8']);
    assert.deepEqual(out.curves.map((c) => c.id), ['c1', 'c2', 'c3', ...ids]);
    assert.deepEqual(restore(out), out);
  });

  test('names in use get the next free number, counting on from a number they carry', () => {
    const doc = docWith(0, { curves: [{ name: 'Path' }, { name: 'Path 2' }, { name: 'Leaf 7' }].map((c, i) => ({ ...c, keys: [{ p: [i, 0] }] })) });
    const names = ['Path', 'Path', 'Path', 'Leaf 7', 'Leaf 7', 'Leaf', 'Path 2'];
    const { doc: out } = appendCurves(doc, names.map((name) => ({ name, keys: [{ p: [0, 0] }] })));
    assert.deepEqual(out.curves.slice(3).map((c) => c.name), ['Path 1', 'Path 3', 'Path 4', 'Leaf 8', 'Leaf 9', 'Leaf', 'Path 5']);
    assert.equal(uniqueName(out, 'Path'), 'Path 6');
    assert.equal(uniqueName(out, 'New'), 'New');
    const long = 'n'.repeat(200);
    const twice = appendCurves(docWith(0), [{ name: long, keys: [{ p: [0, 0] }] }, { name: long, keys: [{ p: [0, 0] }] }]).doc;
    assert.deepEqual(twice.curves.map((c) => c.name.length), [200, 200]);
    assert.equal(twice.curves[1].name, `${'n'.repeat(198)} 1`);
  });

  test('10,000 curves named alike get 10,000 distinct names', () => {
    const { doc } = appendCurves(docWith(0), imported(LIMITS.maxCurves));
    assert.equal(new Set(doc.curves.map((c) => c.name)).size, LIMITS.maxCurves);
    assert.equal(doc.curves.at(-1).name, 'Path 9999');
  });
});
