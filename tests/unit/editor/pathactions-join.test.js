// Join chooses its ends (src/editor/pathactions.js): click an end key of one curve, Shift-click an
// end key of another, and Join joins exactly those two ends (not the nearest pair); both end keys
// of one curve close it; keys that are not ends get a message and change nothing; two curves
// with no end keys chosen join at their nearest ends. On a headless editor with the Select tool.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { pickEnd, joinPlan, pathOpsState, endOfKey } from '../../../src/editor/pathactions.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { editorWith, docOf } from './env.js';
import { makeCurve } from '../helpers.js';

const k = (p) => ({ p, in: p, out: p, continuity: 'C0' });
// a: (100,100) -> (200,100); b: (210,110) -> (400,300). The nearest ends are a's end and b's start.
const twoLines = () => docOf(
  makeCurve('bezier', [k([100, 100]), k([150, 60]), k([200, 100])], { id: 'a', name: 'a' }),
  makeCurve('bezier', [k([210, 110]), k([300, 200]), k([400, 300])], { id: 'b', name: 'b' }),
);
function click(ed, w, mods = {}) {
  const e = { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods };
  ed.pointerEvent('down', e); ed.pointerEvent('up', e);
}
const points = (ed, id) => ed.doc.curves.find((c) => c.id === id).keys.map((x) => x.p);

describe('Join with chosen ends', () => {
  test('endOfKey names the ends of open curves only', () => {
    const c = twoLines().curves[0];
    assert.deepEqual([0, 1, 2].map((i) => endOfKey(c, i)), ['start', null, 'end']);
    assert.equal(endOfKey({ ...c, closed: true }, 0), null);
  });

  test('click a\'s start, Shift-click b\'s end: Join joins those two (not the nearest pair), one undo step', () => {
    const { ed } = editorWith('select', twoLines());
    click(ed, [125, 80]); // a's segment: a selected
    click(ed, [100, 100]); // its first key
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0] });
    click(ed, [403, 302], { shiftKey: true }); // b's last key (b is not selected: it is hit as a segment)
    assert.equal(ed.doc.curves.length, 2);
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
    assert.deepEqual(ed.selection.ends, [{ curveId: 'a', end: 'start' }, { curveId: 'b', end: 'end' }]);
    assert.deepEqual(joinPlan(ed).plan, ['a', 'start', 'b', 'end']);
    assert.equal(pathOpsState(ed).join, true);
    const depth = ed.history.past.length;
    ed.run('path.join');
    assert.equal(ed.history.past.length, depth + 1);
    assert.equal(ed.doc.curves.length, 1);
    // a backwards (its start last), then b backwards (its end first): the chosen ends meet.
    assert.deepEqual(points(ed, 'a'), [[200, 100], [150, 60], [100, 100], [400, 300], [300, 200], [210, 110]]);
    ed.undo();
    assert.deepEqual(points(ed, 'a'), [[100, 100], [150, 60], [200, 100]]);
    assert.equal(ed.doc.curves.length, 2);
  });

  test('with no end keys chosen, two curves still join at their nearest ends', () => {
    const { ed } = editorWith('select', twoLines());
    ed.selectCurves(['a', 'b']);
    assert.deepEqual(joinPlan(ed).plan, ['a', 'end', 'b', 'start']);
    ed.run('path.join');
    assert.deepEqual(points(ed, 'a'), [[100, 100], [150, 60], [200, 100], [210, 110], [300, 200], [400, 300]]);
  });

  test('keys that are not ends: a message naming them, nothing changes', () => {
    const { ed, messages } = editorWith('select', twoLines());
    ed.select('a', [1]);
    const doc = ed.doc;
    ed.run('path.join');
    assert.equal(ed.doc, doc);
    assert.match(messages.at(-1).text, /key 2 of "a" is not an end key/);
    assert.equal(pathOpsState(ed).join, false);
    ed.select('a', [0]);
    ed.run('path.join');
    assert.match(messages.at(-1).text, /one end key of "a" is selected; Shift-click an end key of another curve/);
    // A Shift-click on another curve away from its ends does not choose an end: it adds the curve.
    assert.equal(pickEnd(ed, { kind: 'segment', curveId: 'b' }, worldToScreen(ed.camera, [300, 200])), false);
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0] });
    click(ed, [255, 155], { shiftKey: true });
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
    assert.equal(ed.selection.ends, undefined);
    ed.select('a', [0, 2]);
    assert.deepEqual(joinPlan(ed).plan, ['a', 'end', 'a', 'start'], 'both ends of one curve: close it');
    ed.run('path.join');
    assert.equal(ed.doc.curves.find((c) => c.id === 'a').closed, true);
  });

  test('another selection forgets the chosen ends', () => {
    const { ed } = editorWith('select', twoLines());
    ed.select('a', [2]);
    assert.equal(pickEnd(ed, { kind: 'segment', curveId: 'b' }, worldToScreen(ed.camera, [210, 110])), true);
    assert.deepEqual(ed.selection.ends, [{ curveId: 'a', end: 'end' }, { curveId: 'b', end: 'start' }]);
    ed.selectCurves(['b', 'a']);
    assert.equal(ed.selection.ends, undefined);
    assert.deepEqual(joinPlan(ed).plan, ['a', 'end', 'b', 'start'], 'nearest again');
  });
});
