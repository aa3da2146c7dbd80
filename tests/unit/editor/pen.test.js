// The Add point tool (pen) driven headlessly with synthetic pointer events: the state path and the
// document it leaves. Shapes are compared through Bezier control points computed here from the
// keys (bernstein() in the helpers), independently of the code under test.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { worldToScreen, screenToWorld } from '../../../src/editor/camera.js';
import { restore } from '../../../src/doc/restore.js';
import { segmentAt, pointAt, segmentCount } from '../../../src/splines/index.js';
import { editorWith, docOf } from './env.js';
import { approx, makeCurve, TYPES, bernstein, sizeOf } from '../helpers.js';

const EMPTY = docOf();

const setup = (doc = EMPTY, camera) => editorWith('pen', doc, camera);

function at(ed, type, w, mods = {}) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
}
const click = (ed, w, mods) => { at(ed, 'down', w, mods); at(ed, 'up', w, mods); };
function drag(ed, from, to, { steps = 4, release = true, ...mods } = {}) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= steps; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / steps, from[1] + (to[1] - from[1]) * k / steps], mods);
  if (release) at(ed, 'up', to, mods);
}
const undoDepth = (ed) => ed.history.past.length;
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const norm = (a) => Math.hypot(a[0], a[1]);

/** Bezier control points of every segment of a Bezier or Hermite curve, from its keys. */
function controlPoints(c) {
  const n = c.keys.length, m = c.closed ? n : n - 1, out = [];
  for (let i = 0; i < m; i++) {
    const a = c.keys[i], b = c.keys[(i + 1) % n];
    out.push(c.type === 'bezier'
      ? [a.p, a.out, b.in, b.p]
      : [a.p, [a.p[0] + a.out[0] / 3, a.p[1] + a.out[1] / 3], [b.p[0] - b.in[0] / 3, b.p[1] - b.in[1] / 3], b.p]);
  }
  return out;
}

/**
 * Check that `after` traces `before` exactly, given that a key was inserted at local t0 of segment
 * i: 200 samples per old segment, each compared with the same point of the split segments.
 */
function sameShapeAfterInsert(before, after, i, t0, tol) {
  const A = controlPoints(before), B = controlPoints(after);
  assert.equal(B.length, A.length + 1);
  for (let s = 0; s < A.length; s++) {
    for (let j = 0; j <= 200; j++) {
      const t = j / 200, p = bernstein(A[s], t);
      let q;
      if (s < i) q = bernstein(B[s], t);
      else if (s > i) q = bernstein(B[s + 1], t);
      else q = t <= t0 ? bernstein(B[i], t / t0) : bernstein(B[i + 1], (t - t0) / (1 - t0));
      approx(q, p, { abs: tol }, `segment ${s} at t = ${t}`);
    }
  }
}

const THREE = [[100, 100], [200, 100], [300, 150]];

describe('pen: drawing', () => {
  test('click, click, click draws an open curve of three keys, one undo entry each', () => {
    const { ed, trace } = setup();
    for (const [n, w] of THREE.entries()) {
      click(ed, w);
      assert.equal(undoDepth(ed), n + 1, `after click ${n + 1}`);
      assert.equal(ed.toolPath(), 'pen.idle');
    }
    assert.deepEqual(trace, ['pen.idle', 'pen.pulling', 'pen.idle', 'pen.pulling', 'pen.idle', 'pen.pulling', 'pen.idle']);
    assert.equal(ed.doc.curves.length, 1);
    const c = ed.doc.curves[0];
    assert.equal(c.closed, false);
    assert.equal(c.type, 'bezier');
    assert.deepEqual(c.keys.map((k) => k.p), THREE);
    assert.deepEqual(ed.selection, { curveId: c.id, keys: [2] });
    assert.deepEqual(restore(ed.doc), ed.doc, 'the document is in normal form');
    ed.undo(); assert.equal(ed.doc.curves[0].keys.length, 2);
    ed.undo(); assert.equal(ed.doc.curves[0].keys.length, 1);
    ed.undo(); assert.equal(ed.doc.curves.length, 0);
  });

  test('a click without a pull makes a corner: C0 with handles retracted onto the key', () => {
    const { ed } = setup();
    THREE.forEach((w) => click(ed, w));
    for (const k of ed.doc.curves[0].keys) {
      assert.equal(k.continuity, 'C0');
      assert.deepEqual(k.in, k.p);
      assert.deepEqual(k.out, k.p);
    }
  });

  test('press and drag pulls out a mirrored Bezier handle (C1)', () => {
    const { ed, trace } = setup();
    drag(ed, [100, 100], [140, 130]);
    assert.deepEqual(trace, ['pen.idle', 'pen.pulling', 'pen.idle']);
    const k = ed.doc.curves[0].keys[0];
    assert.equal(k.continuity, 'C1');
    assert.deepEqual(k.out, [140, 130], 'the out handle is where the pointer was released');
    assert.deepEqual(k.in, [60, 70], 'the in handle is its mirror image');
    assert.equal(undoDepth(ed), 1, 'adding a key and pulling its handle is one undo entry');
  });

  test('a pulled middle key is a C1 joint: derivatives on both sides equal to 1e-12', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    drag(ed, [200, 100], [247.3, 61.9]);
    click(ed, [300, 150]);
    const c = ed.doc.curves[0];
    approx(segmentAt(c, 1, 0).d1, segmentAt(c, 0, 1).d1, 1e-12);
    assert.equal(undoDepth(ed), 3);
  });

  test('hermite: press and drag pulls out equal rates, R = 3 (pointer - key)', () => {
    const { ed } = setup();
    ed.setOption('newType', 'hermite');
    drag(ed, [100, 100], [130, 140]);
    const k = ed.doc.curves[0].keys[0];
    approx(k.out, [90, 120], 1e-12);
    approx(k.in, [90, 120], 1e-12);
    assert.equal(k.continuity, 'C1');
  });

  for (const type of ['bspline', 'catmull-rom']) {
    test(`${type}: press and drag places the key where the pointer is released`, () => {
      const { ed } = setup();
      ed.setOption('newType', type);
      click(ed, [100, 100]);
      drag(ed, [200, 100], [215, 130]);
      const c = ed.doc.curves[0];
      assert.deepEqual(c.keys.map((k) => k.p), [[100, 100], [215, 130]]);
      assert.equal(undoDepth(ed), 2);
    });
  }

  test('Shift constrains a new key to 45 degree steps from the previous key', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    click(ed, [200, 160], { shiftKey: true });
    const d = sub(ed.doc.curves[0].keys[1].p, [100, 100]);
    approx(norm(d), Math.hypot(100, 60), 1e-12);
    approx(Math.atan2(d[1], d[0]), Math.PI / 4, 1e-12);
  });

  test('with grid snapping on, new keys land on the grid', () => {
    const { ed } = setup();
    ed.setOption('snap', true);
    click(ed, [101.7, 98.2]);
    click(ed, [196, 134.9]);
    assert.deepEqual(ed.doc.curves[0].keys.map((k) => k.p), [[100, 100], [200, 130]]);
  });

  test('Escape while pulling takes the new key back: same document, no undo entry', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    const before = ed.doc, selection = ed.selection;
    drag(ed, [200, 100], [240, 140], { release: false });
    assert.equal(ed.toolPath(), 'pen.pulling');
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.toolPath(), 'pen.idle');
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, selection);
    assert.equal(undoDepth(ed), 1);
  });

  test('pointer cancel while pulling takes the new key back', () => {
    const { ed } = setup();
    const before = ed.doc;
    drag(ed, [200, 100], [240, 140], { release: false });
    at(ed, 'cancel', [240, 140]);
    assert.equal(ed.toolPath(), 'pen.idle');
    assert.equal(ed.doc, before);
    assert.equal(ed.doc.curves.length, 0);
  });

  test('with the first key selected, a click adds the key before it, and a pull sets its in handle', () => {
    const doc = docOf(makeCurve('bezier', [
      { p: [100, 100], in: [100, 100], out: [100, 100], continuity: 'C0' },
      { p: [200, 100], in: [200, 100], out: [200, 100], continuity: 'C0' },
    ]));
    const { ed } = setup(doc);
    ed.select('c1', [0]);
    drag(ed, [0, 100], [-20, 130]);
    const c = ed.doc.curves[0];
    assert.deepEqual(c.keys.map((k) => k.p), [[0, 100], [100, 100], [200, 100]]);
    assert.deepEqual(c.keys[0].in, [-20, 130], 'dragging away from the curve pulls the handle that points away');
    assert.deepEqual(c.keys[0].out, [20, 70]);
    assert.deepEqual(ed.selection, { curveId: 'c1', keys: [0] });
  });

  test('with a camera where world != screen, the key goes to screenToWorld of the click', () => {
    const camera = { x: -100, y: 40, zoom: 2 };
    const { ed } = setup(EMPTY, camera);
    const screen = [300, 200];
    const w = screenToWorld(camera, screen);
    assert.deepEqual(w, [50, 140]);
    ed.pointerEvent('down', { screen, world: w, button: 0 });
    ed.pointerEvent('up', { screen, world: w, button: 0 });
    assert.deepEqual(ed.doc.curves[0].keys[0].p, [50, 140]);
  });

  test('the drag threshold is in screen pixels: at zoom 4 a 1-unit move already pulls a handle', () => {
    const { ed } = setup(EMPTY, { x: 0, y: 0, zoom: 4 });
    at(ed, 'down', [100, 100]);
    at(ed, 'move', [101, 100]);
    at(ed, 'up', [101, 100]);
    const k = ed.doc.curves[0].keys[0];
    assert.equal(k.continuity, 'C1');
    assert.deepEqual(k.out, [101, 100]);
  });
});

describe('pen: ending and closing', () => {
  test('clicking the first key closes the curve, as one undo entry', () => {
    const { ed } = setup();
    THREE.forEach((w) => click(ed, w));
    const open = ed.doc;
    click(ed, [100, 100]);
    const c = ed.doc.curves[0];
    assert.equal(c.closed, true);
    assert.equal(c.keys.length, 3, 'closing adds no key');
    assert.equal(undoDepth(ed), 4);
    assert.equal(ed.undoLabel, 'Close curve');
    assert.equal(ed.toolPath(), 'pen.idle');
    ed.undo();
    assert.equal(ed.doc, open);
  });

  test('after closing, the next click starts a new curve', () => {
    const { ed } = setup();
    THREE.forEach((w) => click(ed, w));
    click(ed, [100, 100]);
    click(ed, [500, 400]);
    assert.equal(ed.doc.curves.length, 2);
    assert.equal(ed.doc.curves[0].keys.length, 3);
    assert.deepEqual(ed.doc.curves[1].keys.map((k) => k.p), [[500, 400]]);
  });

  for (const key of ['Enter', 'Escape']) {
    test(`${key} ends the curve; it keeps its keys and stays open`, () => {
      const { ed } = setup();
      click(ed, [100, 100]);
      click(ed, [200, 100]);
      const before = ed.doc;
      ed.toolKey({ key });
      assert.equal(ed.doc, before);
      assert.equal(ed.toolPath(), 'pen.idle');
      assert.deepEqual(ed.selection.keys, []);
    });

    test(`${key}: a one-key curve is removed`, () => {
      const { ed } = setup();
      click(ed, [100, 100]);
      ed.toolKey({ key });
      assert.equal(ed.doc.curves.length, 0);
      assert.deepEqual(ed.selection, { curveId: null, keys: [] });
      assert.equal(ed.canRedo, false);
      ed.undo();
      assert.equal(ed.doc.curves.length, 0, 'no undo step brings back a curve of one key');
    });
  }

  test('after Enter the next click starts a new curve instead of extending the ended one', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    ed.toolKey({ key: 'Enter' });
    click(ed, [500, 400]);
    assert.equal(ed.doc.curves.length, 2, 'a second curve');
    assert.equal(ed.doc.curves[0].keys.length, 2, 'the ended curve is unchanged');
  });

  test('clicking the last key again (a double-click) adds no key and ends the curve, as Enter does', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    const before = ed.doc;
    click(ed, [200, 100]);
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
    assert.equal(ed.drawingCurveId(), null);
    click(ed, [300, 300]);
    assert.equal(ed.doc.curves.length, 2, 'the next click starts a new curve');
  });

  test('when drawing from the first key backwards, clicking the last key closes the curve', () => {
    const doc = docOf(makeCurve('bezier', [[100, 100], [200, 100], [300, 150]].map((p) => ({ p, in: p, out: p, continuity: 'C0' }))));
    const { ed } = setup(doc);
    ed.select('c1', [0]);
    click(ed, [0, 50]);
    assert.equal(ed.doc.curves[0].keys.length, 4);
    click(ed, [300, 150]);
    assert.equal(ed.doc.curves[0].closed, true);
    assert.equal(ed.doc.curves[0].keys.length, 4);
  });

  test('switching tools ends the curve: a one-key curve is removed', () => {
    const { ed } = setup();
    click(ed, [100, 100]);
    ed.setTool('select');
    assert.equal(ed.doc.curves.length, 0);
  });
});

test('pen: switching tools does not remove a one-key curve the pen did not draw', () => {
  const doc = docOf(makeCurve('bezier', [{ p: [10, 10], in: [10, 10], out: [10, 10], continuity: 'C1' }]));
  const { ed } = setup(doc);
  ed.setTool('select');
  ed.select('c1', []);
  ed.setTool('pen');
  ed.setTool('select');
  assert.deepEqual(ed.doc.curves.map((c) => c.id), ['c1']);
});

describe('pen: new curve type', () => {
  for (const type of TYPES) {
    test(`a new curve uses ed.options.newType (${type}) and its keys have that type's fields`, () => {
      const { ed } = setup();
      ed.setOption('newType', type);
      THREE.forEach((w) => click(ed, w));
      const c = ed.doc.curves[0];
      assert.equal(c.type, type);
      assert.deepEqual(c.keys.map((k) => k.p), THREE);
      const fields = type === 'bezier' || type === 'hermite' ? ['continuity', 'in', 'out', 'p'] : ['continuity', 'p'];
      for (const k of c.keys) assert.deepEqual(Object.keys(k).sort(), fields);
      // Compared through JSON, which writes -0 as 0 (see the next test for -0 itself).
      assert.deepEqual(restore(ed.doc), JSON.parse(JSON.stringify(ed.doc)), 'valid and in normal form');
    });
  }

  test('hermite: keys added by clicks hold no -0 rates, so the document equals restore() of itself', () => {
    const { ed } = setup();
    ed.setOption('newType', 'hermite');
    THREE.forEach((w) => click(ed, w));
    for (const [i, k] of ed.doc.curves[0].keys.entries()) {
      for (const v of [...k.in, ...k.out]) assert.ok(!Object.is(v, -0), `key ${i} has a -0 rate`);
    }
    assert.deepEqual(restore(ed.doc), ed.doc);
  });
});

describe('pen: inserting on a segment', () => {
  const wavy = (type) => docOf(makeCurve(type, type === 'bezier'
    ? [
      { p: [100, 300], in: [60, 340], out: [140, 200], continuity: 'C0' },
      { p: [300, 250], in: [250, 350], out: [350, 150], continuity: 'C1' },
      { p: [500, 300], in: [460, 200], out: [540, 400], continuity: 'C1' },
    ]
    : [
      { p: [100, 300], in: [120, -300], out: [120, -300], continuity: 'C0' },
      { p: [300, 250], in: [150, -300], out: [150, -300], continuity: 'C1' },
      { p: [500, 300], in: [120, 300], out: [120, 300], continuity: 'C1' },
    ]));

  for (const [type, u] of [['bezier', 0.3], ['bezier', 0.81], ['hermite', 0.2], ['hermite', 0.66]]) {
    test(`${type}: clicking on a segment at u = ${u} inserts a key without changing the shape (dense samples within 1e-9)`, () => {
      const { ed, trace, messages } = setup(wavy(type));
      const before = ed.doc.curves[0];
      const w = pointAt(before, u);
      click(ed, w);
      const after = ed.doc.curves[0];
      assert.equal(after.keys.length, 4);
      const i = Math.floor(u * 2), index = i + 1;
      assert.deepEqual(ed.selection, { curveId: 'c1', keys: [index] });
      approx(after.keys[index].p, w, { abs: 1e-6 }, 'the new key is where the click was');
      // Local parameter of the split, read back from the de Casteljau construction.
      const [A, B] = controlPoints(before)[i], [A2, B2] = controlPoints(after)[i];
      const t0 = norm(sub(B2, A2)) / norm(sub(B, A));
      approx(t0, u * 2 - i, { abs: 1e-6 }, 'split near the clicked parameter');
      sameShapeAfterInsert(before, after, i, t0, 1e-9 * sizeOf(before));
      assert.equal(undoDepth(ed), 1);
      assert.equal(ed.undoLabel, 'Insert key');
      assert.deepEqual(messages, [], 'an exact insert needs no notice');
      assert.equal(trace.at(-1), 'pen.idle');
      assert.equal(after.keys[0].continuity, before.keys[0].continuity, 'neighbours keep their continuity');
      assert.equal(after.keys[index + 1].continuity, before.keys[i + 1].continuity);
    });
  }

  for (const type of ['bezier', 'hermite']) {
    test(`${type}: inserting on the closing segment of a closed curve keeps the shape`, () => {
      const doc = wavy(type);
      doc.curves[0].closed = true;
      const { ed } = setup(doc);
      const before = ed.doc.curves[0];
      const u = 2.4 / 3; // segment 2 runs from the last key back to the first
      click(ed, pointAt(before, u));
      const after = ed.doc.curves[0];
      assert.equal(after.keys.length, 4);
      assert.deepEqual(ed.selection.keys, [3]);
      const [A, B] = controlPoints(before)[2], [A2, B2] = controlPoints(after)[2];
      const t0 = norm(sub(B2, A2)) / norm(sub(B, A));
      approx(t0, 0.4, { abs: 1e-6 });
      sameShapeAfterInsert(before, after, 2, t0, 1e-9 * sizeOf(before));
    });
  }

  for (const type of ['bspline', 'catmull-rom']) {
    test(`${type}: clicking on a segment inserts a key by closest fit, says so, and leaves far segments alone`, () => {
      const pts = [[0, 0], [100, 80], [200, -40], [300, 60], [400, -20], [500, 90], [600, 0], [700, 50]];
      const doc = docOf(makeCurve(type, pts.map((p) => ({ p, continuity: type === 'bspline' ? 'C2' : 'C1' }))));
      const { ed, messages } = setup(doc);
      const before = ed.doc.curves[0];
      const m = segmentCount(before);
      const u = 3.5 / m; // the middle of segment 3
      click(ed, pointAt(before, u));
      const after = ed.doc.curves[0];
      assert.equal(after.keys.length, pts.length + 1);
      assert.equal(messages.length, 1);
      assert.match(messages[0].text, /closest fit/);
      const m2 = segmentCount(after);
      assert.equal(m2, m + 1);
      // Segment 0 and the last segment are far from the new key: the same points at the same t.
      for (let j = 0; j <= 20; j++) {
        const t = j / 20;
        approx(pointAt(after, t / m2), pointAt(before, t / m), 1e-12, `first segment at t = ${t}`);
        approx(pointAt(after, (m2 - 1 + t) / m2), pointAt(before, (m - 1 + t) / m), 1e-12, `last segment at t = ${t}`);
      }
      assert.equal(undoDepth(ed), 1);
    });
  }

  // Issue 7, defect 4: a Catmull-Rom key goes where the shape changes least (not exactly at the
  // click), so it lies off the old curve by no more than the shape moved, in the clicked segment.
  test('catmull-rom: the inserted key lies within the shape change of the old curve, in the clicked segment', () => {
    const pts = [[0, 0], [100, 80], [200, -40], [300, 60], [400, -20]];
    const doc = docOf(makeCurve('catmull-rom', pts.map((p) => ({ p, continuity: 'C1' }))));
    const { ed } = setup(doc);
    const before = ed.doc.curves[0];
    const w = pointAt(before, 0.4);
    click(ed, w);
    const after = ed.doc.curves[0];
    assert.equal(after.keys.length, before.keys.length + 1);
    const dense = (c) => Array.from({ length: 4001 }, (_, j) => pointAt(c, j / 4000));
    const A = dense(before), B = dense(after);
    const dist = (p, S) => Math.min(...S.map((q) => Math.hypot(p[0] - q[0], p[1] - q[1])));
    const moved = Math.max(...B.filter((_, j) => j % 8 === 0).map((p) => dist(p, A)));
    const step = 500 / 4000; // sampling error bound: the curve is well under 500 units long per 4000 samples
    assert.ok(dist(after.keys[2].p, A) <= moved + step, `key ${dist(after.keys[2].p, A)} off the old curve, shape moved ${moved}`);
    assert.ok(after.keys[2].p[0] > pts[1][0] && after.keys[2].p[0] < pts[2][0], 'in the clicked segment');
  });
});

test('regression: after a curve is finished, undo never leaves it with one key (undo skips that state)', () => {
  const { ed } = setup();
  click(ed, [100, 100]);
  click(ed, [200, 100]);
  ed.toolKey({ key: 'Enter' });
  ed.undo();
  assert.equal(ed.doc.curves.length, 0, 'the second and the first key go together');
  ed.redo();
  assert.equal(ed.doc.curves[0].keys.length, 2, 'and come back together');
});
