// Issue 7, item 8: Editor.apply's refusal is observable (false, with a message, nothing changed)
// and its callers do not report success; validation checks only the keys an edit changed.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { editorWith, docOf } from './env.js';
import { makeCurve } from '../helpers.js';
import { moveKeys, setCurveProps } from '../../../src/doc/commands.js';

const line = () => docOf(makeCurve('bezier', [[0, 0], [100, 0], [200, 50]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id: 'c1' }));

describe('Editor.apply: refusals are observable', () => {
  test('regression: an edit past the 1e9 limit returns false, says why, and changes nothing', () => {
    const { ed, messages } = editorWith('select', line());
    const before = ed.doc;
    assert.equal(ed.apply(moveKeys(ed.doc, 'c1', [1], [2e9, 0]), 'Nudge'), false);
    assert.equal(ed.doc, before);
    assert.equal(ed.history.past.length, 0);
    assert.match(messages.at(-1).text, /not made/);
  });

  test('an accepted edit returns true; the same document returns true and adds no undo entry', () => {
    const { ed } = editorWith('select', line());
    assert.equal(ed.apply(ed.doc), true);
    assert.equal(ed.history.past.length, 0);
    assert.equal(ed.apply(moveKeys(ed.doc, 'c1', [1], [5, 0]), 'Nudge'), true);
    assert.equal(ed.history.past.length, 1);
  });

  test('a refused nudge or duplicate through the actions leaves the selection and the document as they were', () => {
    const { ed } = editorWith('select', docOf(makeCurve('bezier', [[0, 0], [999999999, 0]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id: 'c1' })));
    ed.select('c1', [1]);
    const before = ed.doc;
    ed.run('nudge', 10, 0);
    ed.run('duplicate');
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1] });
  });

  test('a change of a curve field (not its keys) is still checked on the whole curve', () => {
    const { ed } = editorWith('select', line());
    const bad = setCurveProps(ed.doc, 'c1', {});
    bad.curves[0] = { ...bad.curves[0], type: 'nope' };
    assert.equal(ed.apply(bad), false);
  });
});

describe('Editor.valid: only what an edit changed is checked', () => {
  test('regression: a nudge of one key of a 200,000-key curve reads that key, not the whole curve', () => {
    const keys = [];
    for (let i = 0; i < 200_000; i++) keys.push({ p: [i, 0] });
    const { ed } = editorWith('select', docOf({ id: 'big', type: 'catmull-rom', keys }));
    // Count the reads of every key's position in the present document.
    let reads = 0;
    for (const k of ed.doc.curves[0].keys) {
      const p = k.p;
      Object.defineProperty(k, 'p', { get() { reads++; return p; }, enumerable: true });
    }
    ed.select('big', [7]);
    ed.run('nudge', 1, 0);
    assert.deepEqual(ed.doc.curves[0].keys[7].p, [8, 0]);
    assert.ok(reads < 10, `read ${reads} key positions`);
  });

  test('a moved key that is invalid is found among unchanged ones (appended and inserted keys too)', () => {
    const { ed } = editorWith('select', line());
    const c = ed.doc.curves[0];
    const bad = { p: [NaN, 0], in: [0, 0], out: [0, 0], continuity: 'C0' };
    assert.equal(ed.apply({ ...ed.doc, curves: [{ ...c, keys: [...c.keys.slice(0, 2), bad, c.keys[2]] }] }), false);
    assert.equal(ed.apply({ ...ed.doc, curves: [{ ...c, keys: [c.keys[0], bad, c.keys[2]] }] }), false);
    for (const p of [['1', 0], [Infinity, 0], [0, -1.5e9], [0]]) {
      assert.equal(ed.apply({ ...ed.doc, curves: [{ ...c, keys: [c.keys[0], { ...c.keys[1], p }, c.keys[2]] }] }), false, `p = ${p}`);
    }
    assert.equal(ed.apply({ ...ed.doc, curves: [{ ...c, keys: [c.keys[0], { ...c.keys[1], continuity: 'C2' }, c.keys[2]] }] }), false, 'C2 on a Bezier key');
    assert.equal(ed.doc.curves[0], c);
  });
});
