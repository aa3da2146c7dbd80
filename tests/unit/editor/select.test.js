// The Select tool driven headlessly: synthetic pointer events in, the state path and the document
// out. Positions are given in world coordinates and sent with their screen position from the
// camera, so the same tests hold whatever the camera (one group runs with world != screen).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { worldToScreen, screenToWorld } from '../../../src/editor/camera.js';
import { segmentAt, pointAt, handlePositions, nearest } from '../../../src/splines/index.js';
import { approx, makeCurve } from '../helpers.js';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });

/** An editor on `doc` with the camera set; `trace` records every state path it passes through. */
function setup(doc, camera = { x: 0, y: 0, zoom: 1 }) {
  const ed = new Editor({ doc, width: 800, height: 600 });
  ed.setCamera(camera);
  installEditActions(ed);
  const trace = [ed.toolPath()];
  ed.on(() => { const p = ed.toolPath(); if (p !== trace[trace.length - 1]) trace.push(p); });
  return { ed, trace };
}

/** One pointer event at world point w (its screen point from the camera). */
function at(ed, type, w, mods = {}) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
}

/** Press at `from`, move in `steps` equal steps to `to`, release (unless release: false). */
function drag(ed, from, to, { steps = 4, release = true, ...mods } = {}) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= steps; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / steps, from[1] + (to[1] - from[1]) * k / steps], mods);
  if (release) at(ed, 'up', to, mods);
}

const click = (ed, w, mods) => { at(ed, 'down', w, mods); at(ed, 'up', w, mods); };
const undoDepth = (ed) => ed.history.past.length;
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];
const norm = (a) => Math.hypot(a[0], a[1]);

// Three Bezier keys on a horizontal line, 100 apart; the middle one's handles are 50 long.
function bezierDoc(middle = 'C1') {
  const k1 = middle === 'G1'
    ? { p: [200, 100], in: [180, 80], out: [240, 140], continuity: 'G1' }
    : middle === 'C0'
      ? { p: [200, 100], in: [170, 60], out: [250, 100], continuity: 'C0' }
      : { p: [200, 100], in: [170, 60], out: [230, 140], continuity: 'C1' };
  return docOf(makeCurve('bezier', [
    { p: [100, 100], in: [70, 140], out: [130, 60], continuity: 'C1' },
    k1,
    { p: [300, 100], in: [270, 60], out: [330, 140], continuity: 'C1' },
  ]));
}

// d/dt of segment 0 at its end and of segment 1 at its start: the two sides of joint 1.
const joint = (c) => ({ left: segmentAt(c, 0, 1).d1, right: segmentAt(c, 1, 0).d1 });

describe('select: dragging keys', () => {
  test('dragging a key passes idle -> pointing -> dragging -> idle and moves it by the total delta', () => {
    const { ed, trace } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc.curves[0];
    drag(ed, [200, 100], [237, 81]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.dragging', 'select.idle']);
    const k = ed.doc.curves[0].keys[1];
    assert.deepEqual(k.p, [237, 81]);
    assert.deepEqual(k.in, [207, 41], 'the in handle travels with its key');
    assert.deepEqual(k.out, [267, 121], 'the out handle travels with its key');
    assert.equal(k.continuity, 'C1');
    assert.equal(ed.doc.curves[0].keys[0], before.keys[0], 'the other keys are the same objects');
    assert.equal(ed.doc.curves[0].keys[2], before.keys[2]);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1] });
  });

  test('each move recomputes from the snapshot: a zig-zag drag ends where a straight one does', () => {
    const straight = setup(bezierDoc()).ed, zigzag = setup(bezierDoc()).ed;
    straight.select('c1', []); zigzag.select('c1', []);
    drag(straight, [200, 100], [260, 130]);
    at(zigzag, 'down', [200, 100]);
    for (const w of [[210, 90], [150, 300], [400, -50], [199, 101], [260, 130]]) at(zigzag, 'move', w);
    at(zigzag, 'up', [260, 130]);
    assert.deepEqual(zigzag.doc, straight.doc);
    assert.deepEqual(zigzag.doc.curves[0].keys[1].p, [260, 130]);
  });

  test('a drag is one undo entry; undo restores the exact document, redo the dragged one', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc;
    drag(ed, [200, 100], [250, 150], { steps: 12 });
    const after = ed.doc;
    assert.equal(undoDepth(ed), 1);
    assert.equal(ed.undoLabel, 'Move key');
    ed.undo();
    assert.equal(ed.doc, before);
    ed.redo();
    assert.equal(ed.doc, after);
  });

  test('a press that moves no farther than the drag threshold is a click: no edit, no undo entry', () => {
    const { ed, trace } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc;
    at(ed, 'down', [200, 100]);
    at(ed, 'move', [202, 101]);
    assert.equal(ed.toolPath(), 'select.pointing');
    at(ed, 'up', [202, 101]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.idle']);
    assert.equal(ed.doc, before);
    assert.equal(undoDepth(ed), 0);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1] });
  });

  test('Escape during a drag restores the document exactly (same object) and the selection', () => {
    const { ed, trace } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc;
    drag(ed, [200, 100], [260, 40], { release: false });
    assert.notEqual(ed.doc, before);
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.toolPath(), 'select.idle');
    assert.equal(ed.doc, before);
    assert.equal(ed.inTransaction, false);
    assert.equal(undoDepth(ed), 0);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1] });
    at(ed, 'move', [300, 300]);
    at(ed, 'up', [300, 300]);
    assert.equal(ed.doc, before, 'moving and releasing after Escape changes nothing');
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.dragging', 'select.idle']);
  });

  test('pointer cancel during a drag restores the document (same object)', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc;
    drag(ed, [200, 100], [260, 40], { release: false });
    at(ed, 'cancel', [260, 40]);
    assert.equal(ed.toolPath(), 'select.idle');
    assert.equal(ed.doc, before);
    assert.equal(undoDepth(ed), 0);
  });

  test('Shift-click toggles keys in and out of the selection', () => {
    const { ed, trace } = setup(bezierDoc());
    ed.select('c1', [0]);
    click(ed, [200, 100], { shiftKey: true });
    assert.deepEqual(ed.selection.keys, [0, 1]);
    click(ed, [300, 100], { shiftKey: true });
    assert.deepEqual(ed.selection.keys, [0, 1, 2]);
    click(ed, [100, 100], { shiftKey: true });
    assert.deepEqual(ed.selection.keys, [1, 2]);
    assert.equal(ed.toolPath(), 'select.idle');
    assert.equal(trace.at(-1), 'select.idle');
    assert.equal(undoDepth(ed), 0);
  });

  test('regression: Shift pressed before a drag on a selected key constrains the drag, it does not deselect the key', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [1, 2]);
    drag(ed, [200, 100], [260, 108], { shiftKey: true });
    const c = ed.doc.curves[0];
    approx(c.keys[1].p, [200 + Math.hypot(60, 8), 100], 1e-9, 'moved along the 0 degree ray');
    approx(c.keys[2].p[1], 100, 1e-9, 'the other selected key moved with it');
    assert.deepEqual(ed.selection.keys, [1, 2]);
    click(ed, c.keys[1].p, { shiftKey: true });
    assert.deepEqual(ed.selection.keys, [2], 'a Shift-click without a drag still deselects');
  });

  test('a plain click on one key of a multiple selection selects just that key', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [0, 1, 2]);
    click(ed, [200, 100]);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1] });
  });

  test('dragging one of several selected keys moves all of them together, the rest stay the same objects', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [0, 2]);
    const before = ed.doc.curves[0];
    drag(ed, [100, 100], [110, 125]);
    const c = ed.doc.curves[0];
    assert.deepEqual(c.keys[0].p, [110, 125]);
    assert.deepEqual(c.keys[2].p, [310, 125]);
    assert.deepEqual(c.keys[2].in, [280, 85]);
    assert.equal(c.keys[1], before.keys[1]);
    assert.equal(ed.undoLabel, 'Move keys');
    assert.equal(undoDepth(ed), 1);
  });

  test('Shift constrains a key drag to 45 degree steps at the full distance', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    drag(ed, [200, 100], [250, 130], { shiftKey: true });
    const d = sub(ed.doc.curves[0].keys[1].p, [200, 100]);
    approx(norm(d), Math.hypot(50, 30), 1e-12, 'distance kept');
    approx(Math.atan2(d[1], d[0]), Math.PI / 4, 1e-12, 'angle rounded to 45 degrees');
    for (const [to, deg] of [[[200, 160], 90], [[140, 95], 180], [[230, 130], 45], [[252, 70], -45], [[250, 113], 0]]) {
      const t = setup(bezierDoc()).ed;
      t.select('c1', []);
      drag(t, [200, 100], to, { shiftKey: true });
      const e = sub(t.doc.curves[0].keys[1].p, [200, 100]);
      const angle = Math.atan2(e[1], e[0]) * 180 / Math.PI;
      approx(Math.abs(deg) === 180 ? Math.abs(angle) : angle, deg, 1e-9, `drag to ${to}`);
      approx(norm(e), norm(sub(to, [200, 100])), 1e-12, `distance of drag to ${to}`);
    }
  });

  test('with grid snapping on, the dragged key lands on the grid and its handles move with it', () => {
    const { ed } = setup(bezierDoc());
    ed.setOption('snap', true);
    assert.equal(ed.options.gridSize, 10);
    ed.select('c1', []);
    drag(ed, [200, 100], [213.4, 126.7]);
    const k = ed.doc.curves[0].keys[1];
    assert.deepEqual(k.p, [210, 130]);
    assert.deepEqual(k.in, [180, 90]);
    assert.deepEqual(k.out, [240, 170]);
  });

  test('with grid snapping off, the key follows the pointer exactly', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    drag(ed, [200, 100], [213.4, 126.7]);
    approx(ed.doc.curves[0].keys[1].p, [213.4, 126.7], 1e-12);
  });

  test('dragging the curve body passes pointing -> dragging and moves every key by the total delta', () => {
    const { ed, trace } = setup(bezierDoc());
    const before = ed.doc.curves[0];
    const on = pointAt(before, 0.25);
    drag(ed, on, [on[0] + 40, on[1] - 30]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.dragging', 'select.idle']);
    const c = ed.doc.curves[0];
    c.keys.forEach((k, i) => {
      const o = before.keys[i];
      approx(k.p, [o.p[0] + 40, o.p[1] - 30], 1e-12, `key ${i}`);
      approx(k.in, [o.in[0] + 40, o.in[1] - 30], 1e-12, `in ${i}`);
      approx(k.out, [o.out[0] + 40, o.out[1] - 30], 1e-12, `out ${i}`);
      assert.equal(k.continuity, o.continuity);
    });
    assert.equal(ed.selection.curveId, 'c1');
    assert.equal(undoDepth(ed), 1);
    assert.equal(ed.undoLabel, 'Move curve');
  });

  test('dragging the inside of a filled closed curve moves the whole curve', () => {
    const loop = { ...makeCurve('catmull-rom', [[400, 200], [600, 200], [600, 400], [400, 400]].map((p) => ({ p, continuity: 'C1' })), { closed: true }),
      style: { stroke: '#000000', fill: '#ff0000', width: 2 } };
    const { ed, trace } = setup(docOf(loop));
    drag(ed, [500, 300], [520, 310]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.dragging', 'select.idle']);
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[420, 210], [620, 210], [620, 410], [420, 410]]);
    assert.equal(undoDepth(ed), 1);
  });

  test('Ctrl+Z during a drag does not turn the rest of the drag into one undo entry per move', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    ed.run('nudge', 1, 0); // one earlier entry, so there is something to undo
    const depth = undoDepth(ed);
    drag(ed, [201, 100], [240, 120], { release: false });
    ed.run('undo');
    for (const w of [[250, 130], [260, 140], [270, 150]]) at(ed, 'move', w);
    at(ed, 'up', [270, 150]);
    assert.equal(ed.toolPath(), 'select.idle');
    assert.ok(undoDepth(ed) <= depth + 1, `${undoDepth(ed)} undo entries after the drag, ${depth} before it`);
  });
});

describe('select: box select', () => {
  test('dragging on empty canvas passes pointing -> brushing and selects the keys inside the box', () => {
    const { ed, trace } = setup(bezierDoc());
    drag(ed, [50, 250], [250, 50]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.brushing', 'select.idle']);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [0, 1] });
    assert.equal(undoDepth(ed), 0);
  });

  test('Shift-box adds to the selected keys; a plain box replaces them', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [2]);
    drag(ed, [50, 250], [150, 50], { shiftKey: true });
    assert.deepEqual(ed.selection.keys, [0, 2]);
    drag(ed, [150, 250], [250, 50]);
    assert.deepEqual(ed.selection.keys, [1]);
  });

  test('a box around keys of another curve selects that curve and its keys', () => {
    const other = makeCurve('bspline', [{ p: [100, 400] }, { p: [200, 450] }, { p: [300, 400] }], { id: 'c2', name: 'Other' });
    const { ed } = setup(docOf(bezierDoc().curves[0], other));
    ed.select('c1', [0]);
    drag(ed, [150, 380], [350, 480]);
    assert.deepEqual(ed.selection, { curveId: 'c2', keys: [1, 2] });
  });

  test('a box around nothing clears the selection', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [1]);
    drag(ed, [500, 500], [600, 600]);
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
  });

  test('Escape while brushing ends the box without selecting', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [2]);
    drag(ed, [50, 250], [250, 50], { release: false });
    assert.equal(ed.toolPath(), 'select.brushing');
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.toolPath(), 'select.idle');
    at(ed, 'up', [250, 50]);
    assert.ok(!ed.selection.keys.includes(0) && !ed.selection.keys.includes(1), `selected ${ed.selection.keys}`);
  });

  test('Escape in idle first drops the selected keys, then the curve', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [0, 1]);
    ed.toolKey({ key: 'Escape' });
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [] });
    ed.toolKey({ key: 'Escape' });
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
  });
});

describe('select: handles and continuity', () => {
  test('dragging a handle passes pointing -> draggingHandle and is one undo entry', () => {
    const { ed, trace } = setup(bezierDoc());
    ed.select('c1', [1]);
    drag(ed, [230, 140], [250, 160]);
    assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.draggingHandle', 'select.idle']);
    assert.equal(undoDepth(ed), 1);
    assert.equal(ed.undoLabel, 'Move handle');
  });

  test('dragging a handle of a C1 joint mirrors the partner (derivatives equal to 1e-12)', () => {
    const { ed } = setup(bezierDoc('C1'));
    ed.select('c1', [1]);
    drag(ed, [230, 140], [263.7, 118.2]);
    const c = ed.doc.curves[0], k = c.keys[1];
    approx(k.out, [263.7, 118.2], 1e-12, 'the dragged handle is under the pointer');
    approx(k.in, [200 - 63.7, 100 - 18.2], 1e-12, 'the partner is mirrored');
    assert.equal(k.continuity, 'C1');
    const { left, right } = joint(c);
    approx(right, left, 1e-12, 'd/dt on both sides of the joint');
  });

  test('dragging the in handle of a C1 joint mirrors the out handle', () => {
    const { ed } = setup(bezierDoc('C1'));
    ed.select('c1', [1]);
    drag(ed, [170, 60], [150, 110]);
    const k = ed.doc.curves[0].keys[1];
    approx(k.in, [150, 110], 1e-12);
    approx(k.out, [250, 90], 1e-12);
  });

  test('dragging a handle of a G1 joint keeps the partner collinear with its own length', () => {
    const { ed } = setup(bezierDoc('G1'));
    ed.select('c1', [1]);
    const before = ed.doc.curves[0].keys[1];
    const inLength = norm(sub(before.in, before.p));
    drag(ed, [240, 140], [210, 160]);
    const c = ed.doc.curves[0], k = c.keys[1];
    approx(k.out, [210, 160], 1e-12);
    const hIn = sub(k.in, k.p), hOut = sub(k.out, k.p);
    approx(norm(hIn), inLength, 1e-12, 'the partner keeps its length');
    assert.ok(Math.abs(cross(hIn, hOut)) <= 1e-12 * norm(hIn) * norm(hOut), 'collinear');
    assert.ok(dot(hIn, hOut) < 0, 'on opposite sides of the key');
    assert.equal(k.continuity, 'G1');
    const { left, right } = joint(c);
    assert.ok(Math.abs(cross(left, right)) <= 1e-12 * norm(left) * norm(right) && dot(left, right) > 0, 'tangent directions agree');
  });

  test('a C0 joint moves only the dragged handle', () => {
    const { ed } = setup(bezierDoc('C0'));
    ed.select('c1', [1]);
    const before = ed.doc.curves[0].keys[1];
    drag(ed, [250, 100], [240, 150]);
    const k = ed.doc.curves[0].keys[1];
    assert.deepEqual(k.out, [240, 150]);
    assert.deepEqual(k.in, before.in);
  });

  test('Alt-drag breaks a C1 joint to C0: the partner stays where it was', () => {
    const { ed } = setup(bezierDoc('C1'));
    ed.select('c1', [1]);
    drag(ed, [230, 140], [260, 100], { altKey: true });
    const k = ed.doc.curves[0].keys[1];
    assert.equal(k.continuity, 'C0');
    assert.deepEqual(k.in, [170, 60]);
    assert.deepEqual(k.out, [260, 100]);
  });

  test('regression: Alt-drag on a key with one collapsed handle pulls out that handle; the other stays', () => {
    const doc = docOf(makeCurve('bezier', [
      { p: [100, 100], in: [100, 100], out: [130, 60], continuity: 'C0' },
      { p: [200, 100], in: [170, 60], out: [200, 100], continuity: 'C0' },
      { p: [300, 100], in: [270, 140], out: [300, 100], continuity: 'C0' },
    ]));
    const { ed } = setup(doc);
    ed.select('c1', [1]);
    drag(ed, [200, 100], [240, 130], { altKey: true });
    const k = ed.doc.curves[0].keys[1];
    assert.deepEqual(k.p, [200, 100], 'the key does not move');
    assert.deepEqual(k.out, [240, 130], 'the collapsed out handle follows the pointer');
    assert.deepEqual(k.in, [170, 60], 'the in handle stays');
    assert.equal(k.continuity, 'C0');
    assert.equal(ed.undoLabel, 'Pull handle');
  });

  test('Escape during a handle drag restores the document (same object)', () => {
    const { ed } = setup(bezierDoc('C1'));
    ed.select('c1', [1]);
    const before = ed.doc;
    drag(ed, [230, 140], [260, 100], { release: false, altKey: true });
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.doc, before);
    assert.equal(ed.toolPath(), 'select.idle');
  });

  test('Shift constrains a handle to 15 degree steps around its key', () => {
    const { ed } = setup(bezierDoc('C0'));
    ed.select('c1', [1]);
    drag(ed, [250, 100], [236, 151], { shiftKey: true });
    const k = ed.doc.curves[0].keys[1];
    const h = sub(k.out, k.p);
    approx(norm(h), Math.hypot(36, 51), 1e-12);
    const steps = Math.atan2(h[1], h[0]) / (Math.PI / 12);
    approx(steps, Math.round(steps), 1e-9, 'a whole number of 15 degree steps');
    assert.equal(Math.round(steps), 4, '60 degrees is the nearest step to atan2(51, 36)');
  });

  test('hermite: dragging a rate arrow of a C1 joint keeps the derivatives equal', () => {
    const doc = docOf(makeCurve('hermite', [
      { p: [100, 100], in: [90, 0], out: [90, 0], continuity: 'C1' },
      { p: [200, 100], in: [0, 150], out: [0, 150], continuity: 'C1' },
      { p: [300, 100], in: [90, 0], out: [90, 0], continuity: 'C1' },
    ]));
    const { ed } = setup(doc);
    ed.select('c1', [1]);
    const [, tip] = handlePositions('hermite', ed.doc.curves[0].keys[1]);
    approx(tip, [200, 150], 1e-12, 'the out arrow ends at p + R/3');
    drag(ed, tip, [230, 120]);
    const c = ed.doc.curves[0], k = c.keys[1];
    approx(k.out, [90, 60], 1e-12, 'R_out = 3 (handle - p)');
    approx(k.in, [90, 60], 1e-12, 'C1: R_in = R_out');
    const { left, right } = joint(c);
    approx(right, left, 1e-12);
  });
});

// As in Inkscape's node tool: a plain drag on a segment of the curve already selected bends it.
describe('select: a drag on a segment of the selected curve bends it', () => {
  // Segment 0 of bezierDoc at t = 0.5: (P0 + 3 P1 + 3 P2 + P3) / 8 = (150, 70).
  const mid = [150, 70];

  test('idle -> pointing -> dragging -> idle; the pressed point moves by the drag, the keys stay, one undo entry', () => {
    for (const camera of [{ x: 0, y: 0, zoom: 1 }, { x: -100, y: 40, zoom: 2 }]) {
      const { ed, trace } = setup(bezierDoc(), camera);
      ed.select('c1', []);
      const before = ed.doc.curves[0];
      const u = nearest(before, mid).u;
      approx(pointAt(before, u), mid, 1e-9, 'the press is on the curve');
      trace.length = 0; trace.push(ed.toolPath());
      drag(ed, mid, [165, 95]);
      assert.deepEqual(trace, ['select.idle', 'select.pointing', 'select.dragging', 'select.idle']);
      const c = ed.doc.curves[0];
      approx(pointAt(c, u), [165, 95], 1e-9, 'B(t) of the pressed point is where the pointer let go');
      assert.deepEqual(c.keys.map((k) => k.p), before.keys.map((k) => k.p), 'no key moved');
      assert.equal(c.keys[2], before.keys[2], 'the key past the segment is the same object');
      approx(c.keys[0].out, [130 + 15 * 4 / 3, 60 + 25 * 4 / 3], 1e-9, 'least-norm bend at t = 1/2: each inner control point moves by 4/3 delta');
      assert.equal(undoDepth(ed), 1);
      assert.equal(ed.undoLabel, 'Bend segment');
      assert.deepEqual(ed.selection, { curveId: 'c1', keys: [] });
      ed.undo();
      assert.deepEqual(ed.doc.curves[0], before);
    }
  });

  test('a click without a drag changes nothing and keeps the curve selected; Esc during the drag restores the curve', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', []);
    const before = ed.doc;
    click(ed, mid);
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [] });
    assert.equal(ed.mathSegment, 0, 'the click still picks the segment the math panel explains');
    drag(ed, mid, [170, 120], { release: false });
    assert.equal(ed.toolPath(), 'select.dragging');
    assert.notEqual(ed.doc, before);
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.toolPath(), 'select.idle');
    assert.equal(ed.doc, before);
    at(ed, 'up', [170, 120]);
    assert.equal(ed.doc, before);
    assert.equal(undoDepth(ed), 0);
  });

  test('a drag on a segment of a curve not selected (none, or another) still moves that curve whole', () => {
    const other = makeCurve('bezier', [
      { p: [100, 300], in: [100, 300], out: [150, 300], continuity: 'C0' },
      { p: [300, 300], in: [250, 300], out: [300, 300], continuity: 'C0' },
    ], { id: 'c2', name: 'Curve 2' });
    const doc = bezierDoc();
    for (const selected of [null, 'c1']) {
      const { ed } = setup(docOf(doc.curves[0], other));
      ed.select(selected, []);
      drag(ed, [200, 300], [230, 340]);
      assert.deepEqual(ed.doc.curves[1].keys.map((k) => k.p), [[130, 340], [330, 340]], `selected: ${selected}`);
      assert.equal(ed.doc.curves[0], ed.history.past[0].curves[0], 'the other curve is untouched');
      assert.equal(ed.undoLabel, 'Move curve');
      assert.equal(ed.selection.curveId, 'c2');
    }
  });

  test('with keys of the curve selected, a drag on its segment bends it too; a drag on a key still moves the key', () => {
    const { ed } = setup(bezierDoc());
    ed.select('c1', [1]);
    drag(ed, mid, [150, 40]);
    assert.equal(ed.undoLabel, 'Bend segment');
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [200, 100]);
    drag(ed, [200, 100], [210, 110]);
    assert.equal(ed.undoLabel, 'Move key');
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [210, 110]);
  });
});

describe('select: with a camera where world != screen', () => {
  const camera = { x: -100, y: 40, zoom: 2 };

  test('the key moves by the screen delta divided by the zoom', () => {
    const { ed } = setup(bezierDoc(), camera);
    ed.select('c1', []);
    const s0 = worldToScreen(camera, [200, 100]);
    assert.notDeepEqual(s0, [200, 100]);
    const s1 = [s0[0] + 40, s0[1] - 20];
    drag(ed, screenToWorld(camera, s0), screenToWorld(camera, s1));
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [220, 90]);
  });

  test('the drag threshold is in screen pixels: 2 world units at zoom 2 start a drag', () => {
    const { ed } = setup(bezierDoc(), camera);
    ed.select('c1', []);
    at(ed, 'down', [200, 100]);
    at(ed, 'move', [202, 100]);
    assert.equal(ed.toolPath(), 'select.dragging');
    at(ed, 'up', [202, 100]);
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [202, 100]);
  });

  test('box select uses world coordinates', () => {
    const { ed } = setup(bezierDoc(), camera);
    drag(ed, [150, 250], [350, 50]);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [1, 2] });
  });
});
