// Snapping beyond the grid (snap.js): precedence key > midpoint > curve > grid, the radius in screen
// pixels at any zoom, the moving keys left out, midpoints against de Casteljau at t = 1/2, the
// nearest curve point against a dense brute force, node curves through their matrix, and the
// Select and Pen tools driven headlessly (Ctrl places freely; the guide lives as long as the drag).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { pointAt, segmentCount } from '../../../src/splines/index.js';
import { snapPoint, snapRadius, segmentMidpoints, gridLineStep, parseGridSize, SNAP_RADIUS_PX } from '../../../src/editor/snap.js';
import { approx, makeCurve } from '../helpers.js';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
const bez = (p, inn = p, out = p, continuity = 'C0') => ({ p, in: inn, out, continuity });
/** A straight Bezier line a -> b (handles on the line, a third of the way). */
const line = (id, a, b) => makeCurve('bezier', [
  bez(a, a, [a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3]),
  bez(b, [a[0] + 2 * (b[0] - a[0]) / 3, a[1] + 2 * (b[1] - a[1]) / 3], b),
], { id, name: id });
const targets = (...curves) => curves.map((c) => ({ id: c.id, curve: c, matrix: null }));

describe('snapPoint: precedence and radius', () => {
  const A = line('a', [0, 0], [100, 0]);
  test('a key within the radius beats a nearer midpoint, a midpoint beats a nearer curve point', () => {
    const B = makeCurve('bezier', [bez([55, 5]), bez([300, 300])], { id: 'b' });
    let r = snapPoint([50, 3], { targets: targets(A, B), radiusWorld: 8, grid: true, gridSize: 10 });
    assert.equal(r.kind, 'key');
    assert.deepEqual(r.point, [55, 5]);
    assert.deepEqual({ ...r.guide, point: undefined }, { point: undefined, kind: 'key', label: 'key', curveId: 'b', index: 0 });
    r = snapPoint([52, 3], { targets: targets(A), radiusWorld: 8 });
    assert.equal(r.kind, 'midpoint');
    approx(r.point, [50, 0], 1e-12);
    assert.equal(r.guide.label, 'midpoint');
    r = snapPoint([30, 3], { targets: targets(A), radiusWorld: 8 });
    assert.equal(r.kind, 'curve');
    approx(r.point, [30, 0], 1e-9);
    assert.equal(r.guide.label, 'on curve');
  });
  test('nothing within the radius: the grid when on, else the point unchanged', () => {
    assert.deepEqual(snapPoint([33, 24], { targets: targets(A), radiusWorld: 8, grid: true, gridSize: 10 }), { point: [30, 20], kind: 'grid', guide: null });
    assert.deepEqual(snapPoint([33, 24], { targets: targets(A), radiusWorld: 8, grid: true, gridSize: 25 }).point, [25, 25]);
    assert.deepEqual(snapPoint([33, 24], { targets: targets(A), radiusWorld: 8 }), { point: [33, 24], kind: null, guide: null });
  });
  test('the nearest of one kind wins', () => {
    const B = makeCurve('bezier', [bez([4, 4]), bez([2, -1])], { id: 'b' });
    const r = snapPoint([1, 0], { targets: targets(A, B), radiusWorld: 8 });
    assert.deepEqual(r.point, [0, 0]);
    assert.equal(r.guide.curveId, 'a');
  });
  test('the radius is SNAP_RADIUS_PX screen pixels at every zoom', () => {
    for (const zoom of [0.25, 1, 3, 40]) {
      const ed = { camera: { x: 0, y: 0, zoom } };
      const rad = snapRadius(ed);
      approx(rad * zoom, SNAP_RADIUS_PX, 1e-12);
      const key = [200, 0];
      const at = (px) => snapPoint([key[0] + px / zoom, 0.5 / zoom], { targets: targets(line('k', key, [400, 400])), radiusWorld: rad }).kind;
      assert.equal(at(7), 'key', `7 px at zoom ${zoom}`);
      assert.notEqual(at(9), 'key', `9 px at zoom ${zoom}`);
    }
    // Anisotropic zoom: the smaller axis zoom, so the radius is never under 8 px on screen.
    approx(snapRadius({ camera: { x: 0, y: 0, zoom: 2, zoomY: 4 } }), 4, 1e-12);
  });
});

describe('snapPoint: what is left out', () => {
  const C = makeCurve('bezier', [bez([0, 0], [0, 0], [30, 0]), bez([100, 0], [70, 0], [130, 0]), bez([200, 0], [170, 0], [200, 0])], { id: 'c' });
  test('the moving keys are no targets; the curve\'s other keys are; its segments are not', () => {
    const ex = new Map([['c', new Set([1])]]);
    assert.equal(snapPoint([101, 1], { targets: targets(C), radiusWorld: 8, exclude: ex }).kind, null);
    assert.equal(snapPoint([51, 1], { targets: targets(C), radiusWorld: 8, exclude: ex }).kind, null, 'no midpoint of a moving curve');
    assert.equal(snapPoint([31, 1], { targets: targets(C), radiusWorld: 8, exclude: ex }).kind, null, 'no point on a moving curve');
    const r = snapPoint([198, 2], { targets: targets(C), radiusWorld: 8, exclude: ex });
    assert.equal(r.kind, 'key');
    assert.deepEqual(r.point, [200, 0]);
    assert.equal(r.guide.index, 2);
  });
  test("'all' leaves out the whole curve", () => {
    assert.equal(snapPoint([198, 2], { targets: targets(C), radiusWorld: 8, exclude: new Map([['c', 'all']]) }).kind, null);
  });
});

describe('midpoints', () => {
  test('each segment middle is de Casteljau at t = 1/2, to 1e-12 (open and closed)', () => {
    for (const closed of [false, true]) {
      const keys = [bez([0, 0], [-20, 10], [40, -30]), bez([120, 20], [90, -40], [150, 80]), bez([60, 140], [130, 160], [10, 120])];
      const c = makeCurve('bezier', keys, { closed });
      const mids = segmentMidpoints(c);
      assert.equal(mids.length, closed ? 3 : 2);
      mids.forEach((m, i) => {
        const a = keys[i], b = keys[(i + 1) % keys.length];
        const ref = [0, 1].map((d) => (a.p[d] + 3 * a.out[d] + 3 * b.in[d] + b.p[d]) / 8);
        approx(m, ref, 1e-12, `segment ${i} closed=${closed}`);
        const r = snapPoint([ref[0] + 1, ref[1] - 1], { targets: targets(c), radiusWorld: 4 });
        assert.equal(r.kind, 'midpoint');
        approx(r.point, ref, 1e-12);
        approx(r.guide.u, (i + 0.5) / mids.length, 0);
      });
    }
  });
});

describe('nearest point on a curve', () => {
  test('matches a dense brute force on a wavy curve', () => {
    const keys = [];
    for (let i = 0; i < 6; i++) keys.push(bez([i * 60, (i % 2) * 50], [i * 60 - 25, (i % 2) * 50 + (i % 2 ? 30 : -30)], [i * 60 + 25, (i % 2) * 50 + (i % 2 ? -30 : 30)], 'C1'));
    const c = makeCurve('bezier', keys);
    const N = 20000, samples = [];
    for (let k = 0; k <= N; k++) samples.push(pointAt(c, k / N));
    const m = segmentCount(c);
    let checked = 0;
    for (let s = 0; s < m; s++) for (const f of [0.2, 0.31, 0.7, 0.83]) {
      const p = pointAt(c, (s + f) / m), q = [p[0] + 2.5, p[1] - 3];
      const r = snapPoint(q, { targets: targets(c), radiusWorld: 8 });
      if (r.kind !== 'curve') continue;
      checked++;
      const ours = Math.hypot(r.point[0] - q[0], r.point[1] - q[1]);
      const brute = Math.min(...samples.map((x) => Math.hypot(x[0] - q[0], x[1] - q[1])));
      assert.ok(ours <= brute + 1e-9, `ours ${ours} vs brute ${brute}`);
      assert.ok(brute - ours < 1e-3, `brute force within its sampling of ours: ${brute - ours}`);
      approx(pointAt(c, r.guide.u), r.point, 1e-9);
    }
    assert.ok(checked >= 10, `${checked} curve snaps checked`);
  });
  test('a node curve is compared where it is drawn (through its matrix)', () => {
    const A = line('a', [0, 0], [100, 0]);
    const t = [{ id: 'a', curve: A, matrix: [0, 1, -1, 0, 500, 0] }]; // rotated 90°, moved by 500
    let r = snapPoint([501, 99], { targets: t, radiusWorld: 8 });
    assert.equal(r.kind, 'key');
    approx(r.point, [500, 100], 1e-12);
    r = snapPoint([503, 30], { targets: t, radiusWorld: 8 });
    assert.equal(r.kind, 'curve');
    approx(r.point, [500, 30], 1e-9);
  });
  test('thousands of far curves are skipped by their boxes and change nothing', () => {
    const many = [];
    for (let i = 0; i < 3000; i++) many.push(line(`f${i}`, [1000 + i * 3, 1000], [1000 + i * 3, 1100]));
    const A = line('a', [0, 0], [100, 0]);
    const r = snapPoint([30, 3], { targets: targets(...many, A), radiusWorld: 8 });
    assert.equal(r.kind, 'curve');
    assert.equal(r.guide.curveId, 'a');
  });
});

describe('grid size', () => {
  test('the drawn grid step: multiples of the size are on lines, at least 10 px apart', () => {
    for (const size of [10, 7, 0.5, 250]) for (const zoom of [0.01, 0.3, 1, 2.5, 80]) {
      const step = gridLineStep(zoom, size);
      assert.ok(step * zoom >= 10 - 1e-9, `size ${size} zoom ${zoom}: ${step * zoom} px`);
      assert.ok(step * zoom < 50.0001, `not too sparse: ${step * zoom} px`);
      const ratio = step <= size ? size / step : step / size;
      approx(ratio, Math.round(ratio), 1e-9, `size ${size} zoom ${zoom} step ${step}`);
    }
  });
  test('parseGridSize accepts positive numbers in range and explains the rest', () => {
    assert.deepEqual(parseGridSize('25'), { value: 25 });
    assert.deepEqual(parseGridSize(' 0.5 '), { value: 0.5 });
    for (const bad of ['', 'abc', '0', '-3', 'Infinity', '1e9']) assert.match(parseGridSize(bad).error, /Grid size/);
  });
});

// --- the tools ------------------------------------------------------------------------------------
function setup(doc, camera = { x: 0, y: 0, zoom: 1 }) {
  const ed = new Editor({ doc, width: 800, height: 600 });
  ed.setCamera(camera);
  installEditActions(ed);
  return ed;
}
const at = (ed, type, w, mods = {}) => ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
function drag(ed, from, to, mods = {}, release = true) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= 4; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / 4, from[1] + (to[1] - from[1]) * k / 4], mods);
  if (release) at(ed, 'up', to, mods);
}
const twoCurves = () => docOf(line('c1', [100, 100], [200, 100]), line('c2', [300, 300], [400, 300]));

describe('tools', () => {
  test('a dragged key lands exactly on another curve\'s key; the guide shows while dragging and goes on release', () => {
    const ed = setup(twoCurves(), { x: 0, y: 0, zoom: 2 });
    ed.setOption('snap', true);
    ed.select('c1', []);
    drag(ed, [200, 100], [302.1, 298.6], {}, false); // 2.5 world units = 5 px at zoom 2
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [300, 300]);
    assert.equal(ed.snapGuide?.kind, 'key');
    at(ed, 'up', [302.1, 298.6]);
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [300, 300]);
    assert.equal(ed.snapGuide, null);
  });
  test('Ctrl (or Cmd) held: no snapping at all, not even to the grid', () => {
    for (const mod of ['ctrlKey', 'metaKey']) {
      const ed = setup(twoCurves(), { x: 0, y: 0, zoom: 2 });
      ed.setOption('snap', true);
      ed.select('c1', []);
      drag(ed, [200, 100], [302.1, 298.6], { [mod]: true });
      approx(ed.doc.curves[0].keys[1].p, [302.1, 298.6], 1e-12);
      assert.equal(ed.snapGuide, null);
    }
  });
  test('with snapping off nothing snaps', () => {
    const ed = setup(twoCurves());
    ed.select('c1', []);
    drag(ed, [200, 100], [302.1, 298.6]);
    approx(ed.doc.curves[0].keys[1].p, [302.1, 298.6], 1e-12);
  });
  test('a key dragged near a segment middle lands on the midpoint; grid size moves the grid snaps', () => {
    const ed = setup(twoCurves());
    ed.setOption('snap', true);
    ed.select('c1', []);
    drag(ed, [200, 100], [352, 296]);
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [350, 300]);
    ed.undo();
    ed.setOption('gridSize', 25);
    ed.select('c1', []);
    drag(ed, [200, 100], [237, 163]);
    assert.deepEqual(ed.doc.curves[0].keys[1].p, [225, 175]);
  });
  test('a whole-curve drag snaps the grabbed point; several curves moved snap theirs', () => {
    const ed = setup(twoCurves());
    ed.setOption('snap', true);
    drag(ed, [150, 100], [296, 303]); // grabbed at the line's middle, dropped near c2's key 0
    const c1 = ed.doc.curves[0];
    approx(pointAt(c1, 0.5), [300, 300], 1e-12);
    approx(c1.keys[0].p, [250, 300], 1e-12);
    ed.undo();
    const doc3 = docOf(line('c1', [100, 100], [200, 100]), line('c2', [100, 150], [200, 150]), makeCurve('bezier', [bez([500, 500]), bez([600, 520])], { id: 'c3' }));
    const ed3 = setup(doc3);
    ed3.setOption('snap', true);
    ed3.selectCurves(['c1', 'c2']);
    drag(ed3, [130, 100], [503, 497]); // grab c1 (inside the box, off its handles), drop near c3's first key
    approx(ed3.doc.curves[0].keys[0].p, [470, 500], 1e-12);
    approx(ed3.doc.curves[1].keys[0].p, [470, 550], 1e-12);
    assert.deepEqual(ed3.doc.curves[2].keys[0].p, [500, 500]);
  });
  test('the pen: a new key lands on another curve\'s key', () => {
    const ed = setup(twoCurves());
    ed.setOption('snap', true);
    ed.run('tool.pen');
    // 7.5 px beyond c2's end: past the curve's hit tolerance (a click on a curve inserts a key) but inside the snap radius.
    at(ed, 'down', [407.5, 300]); at(ed, 'up', [407.5, 300]);
    const added = ed.doc.curves[ed.doc.curves.length - 1];
    assert.equal(ed.doc.curves.length, 3);
    assert.deepEqual(added.keys[0].p, [400, 300]);
  });
});
