// Tests written against mutations of the editor that the rest of the suite let pass (issue 7,
// "Tests that would catch a broken editor"). Each names the mutation it catches; render layers
// are read through the recording context of ../helpers.js (whose arc and rect record too).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { worldToScreen, screenToWorld } from '../../../src/editor/camera.js';
import { hitTest, KEY_RADIUS } from '../../../src/editor/hit.js';
import { roundToView } from '../../../src/editor/snap.js';
import { drawKeysLayer, drawOverlay, drawScene, drawHandles, drawPolygon } from '../../../src/editor/render.js';
import { segmentsOfKey, toBeziers } from '../../../src/splines/index.js';
import { parseTransform, multiply, applyMatrix } from '../../../src/editor/svg/geometry.js';
import { planImport } from '../../../src/editor/svg/build.js';
import { writeSvg, localMatrix } from '../../../src/editor/svg/write.js';
import { restore } from '../../../src/doc/restore.js';
import { approx, makeCurve, RecordingContext } from '../helpers.js';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const line = (id, pts) => makeCurve('bezier', pts.map(corner), { id, name: id });

function setup(doc, camera = { x: 0, y: 0, zoom: 1 }) {
  const ed = new Editor({ doc, width: 800, height: 600 });
  ed.setCamera(camera);
  installEditActions(ed);
  const messages = [];
  ed.on((what) => { if (what.message) messages.push(what.message); });
  return { ed, messages };
}
const at = (ed, type, w, mods = {}) => ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
function drag(ed, from, to, mods = {}, steps = 4) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= steps; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / steps, from[1] + (to[1] - from[1]) * k / steps], mods);
  at(ed, 'up', to, mods);
}

describe('transactions', () => {
  // Mutation: begin() inside a transaction does not commit the one in progress.
  test('mutation nested begin: a begin() inside a transaction commits the first as its own undo step, and the second starts from it', () => {
    const { ed } = setup(docOf(line('a', [[0, 0], [10, 0]])));
    const original = ed.doc;
    const base1 = ed.begin('first');
    const docA = { ...base1, curves: [...base1.curves, line('b', [[0, 5], [10, 5]])] };
    ed.apply(docA);
    const base2 = ed.begin('second');
    assert.equal(base2, ed.history.present, 'the second transaction starts from the present');
    assert.deepEqual(base2.curves.map((c) => c.id), ['a', 'b'], 'which holds the first transaction\'s edit');
    assert.equal(ed.history.past.length, 1, 'the first transaction is one undo entry');
    ed.apply({ ...base2, curves: [...base2.curves, line('c', [[0, 9], [10, 9]])] });
    ed.commit();
    assert.deepEqual(ed.doc.curves.map((c) => c.id), ['a', 'b', 'c']);
    assert.equal(ed.history.past.length, 2);
    ed.undo();
    assert.deepEqual(ed.doc.curves.map((c) => c.id), ['a', 'b'], 'undo takes back the second only');
    ed.undo();
    assert.equal(ed.doc, original);
  });

  // Mutation: a refused commit keeps the selection made during the transaction.
  test('mutation refused commit: a transaction whose result is refused restores the selection it began with and changes nothing', () => {
    const { ed, messages } = setup(docOf(line('a', [[0, 0], [10, 0], [20, 0]]), line('b', [[0, 50], [10, 50]])));
    ed.select('a', [0]);
    const before = ed.doc;
    const base = ed.begin('Move key');
    ed.select('b', [1]);
    const bad = { ...base, curves: [{ ...base.curves[0], keys: [corner([2e9, 0]), ...base.curves[0].keys.slice(1)] }, base.curves[1]] };
    assert.equal(ed.apply(bad), true, 'previewed inside the transaction');
    ed.commit();
    assert.equal(ed.doc, before, 'the document is as before');
    assert.equal(ed.history.past.length, 0, 'no undo entry');
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0] }, 'the selection the drag began with');
    assert.match(messages.at(-1).text, /That edit was not made: .*1e9/);
    assert.equal(messages.at(-1).level, 'error');
  });

  test('refused drag with the Select tool: the curve dragged past the coordinate limit stays, selected, with a message', () => {
    // At the smallest zoom one screen pixel is 100 units: a key 60 units inside the limit goes past it.
    const { ed, messages } = setup(docOf(line('a', [[1e9 - 60, 0], [1e9 - 2000, 0]]), line('b', [[1e9 - 1000, 1000], [1e9 - 2000, 1000]])), { x: 1e9 - 40000, y: -30000, zoom: 0.01 });
    ed.select('b', [0]);
    const before = ed.doc;
    drag(ed, [1e9 - 60, 0], [1e9 + 940, 0]);
    assert.equal(ed.doc, before);
    // The press on the unselected curve's stroke selected it (keys are grabbed on a selected curve only).
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [] }, 'the curve pressed on is selected, as when the drag began');
    assert.match(messages.at(-1).text, /was not made/);
    // Its key, selected and dragged the same way, is refused the same way and stays selected.
    ed.select('a', [0]);
    drag(ed, [1e9 - 60, 0], [1e9 + 940, 0]);
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0] });
  });
});

// Mutation: setViewport stops keeping the centre (the camera is left as it was).
test('mutation resize centre: a new viewport keeps the world point at the centre of the view, at any zoom, with a separate zoomY', () => {
  for (const cam of [{ x: 10, y: -20, zoom: 1 }, { x: -333.5, y: 71.25, zoom: 2.5 }, { x: 5, y: 6, zoom: 0.4, zoomY: -3 }]) {
    const ed = new Editor({ doc: docOf(), width: 800, height: 600 });
    ed.setCamera(cam);
    const centre = screenToWorld(ed.camera, [400, 300]);
    for (const [w, h] of [[1000, 500], [321, 777], [800, 600], [1, 1]]) {
      ed.setViewport(w, h);
      approx(screenToWorld(ed.camera, [w / 2, h / 2]), centre, 1e-12, `centre after ${w}x${h} from ${JSON.stringify(cam)}`);
      assert.equal(ed.camera.zoom, cam.zoom, 'zoom unchanged');
      assert.equal(ed.camera.zoomY, cam.zoomY, 'zoomY unchanged');
    }
  }
});

describe('hit precedence (key versus handle)', () => {
  // Key 1 at (100, 100); key 0's out handle lies 4 px to its right, key 1's in handle 6 px left.
  const doc = docOf(makeCurve('bezier', [
    { p: [0, 100], in: [-20, 100], out: [104, 100], continuity: 'C0' },
    { p: [100, 100], in: [94, 100], out: [150, 60], continuity: 'C0' },
    { p: [200, 100], in: [180, 120], out: [220, 80], continuity: 'C0' },
  ], { id: 'a' }));
  const sel = { curveId: 'a', keys: [1] };
  const cam = { x: 0, y: 0, zoom: 1 };
  test('mutation: the key wins over a handle at the same distance, and over a farther one; a nearer handle wins', () => {
    assert.deepEqual(hitTest(doc, sel, cam, [100, 100]), { kind: 'key', curveId: 'a', index: 1 }, 'on the key');
    assert.deepEqual(hitTest(doc, sel, cam, [102, 100]), { kind: 'key', curveId: 'a', index: 1 }, 'equidistant from key and handle: the key');
    assert.deepEqual(hitTest(doc, sel, cam, [103, 100]), { kind: 'handle', curveId: 'a', index: 0, side: 'out' }, 'nearer the handle');
    assert.deepEqual(hitTest(doc, sel, cam, [104, 100]), { kind: 'handle', curveId: 'a', index: 0, side: 'out' }, 'on the handle');
    assert.deepEqual(hitTest(doc, sel, cam, [95, 100]), { kind: 'handle', curveId: 'a', index: 1, side: 'in' }, 'nearer the in handle');
    assert.deepEqual(hitTest(doc, sel, cam, [150, 60 + KEY_RADIUS]), { kind: 'handle', curveId: 'a', index: 1, side: 'out' }, 'at the edge of the radius');
    assert.deepEqual(hitTest(doc, { curveId: 'a', keys: [] }, cam, [104, 100]), { kind: 'key', curveId: 'a', index: 1 }, 'no key selected: no handles shown, the key is hit');
  });
  test('a handle lying exactly on a key: the key wins', () => {
    const d = docOf(makeCurve('bezier', [
      { p: [0, 0], in: [-10, 0], out: [50, 0], continuity: 'C0' },
      { p: [50, 0], in: [40, 0], out: [60, 10], continuity: 'C0' },
    ], { id: 'a' }));
    assert.deepEqual(hitTest(d, { curveId: 'a', keys: [0] }, cam, [50, 0]), { kind: 'key', curveId: 'a', index: 1 });
  });
});

// Mutation: roundToView returns its input, or rounds at the wrong step.
test('mutation roundToView: positions are rounded to a hundredth of a screen pixel at a power-of-ten step, and read well', () => {
  const cases = [
    [1, [100.2499998, -3.14159], [100.25, -3.14]],
    [2, [100.2499998, -3.14159], [100.25, -3.142]],
    [0.5, [1.234567, 7.005001], [1.23, 7.01]],
    [0.01, [1234.56, -0.4], [1235, 0]],
    [0.001, [1234.56, -5.01], [1230, -10]],
    [1000, [0.123456789, 1.00000049], [0.12346, 1]],
  ];
  for (const [zoom, p, want] of cases) {
    const r = roundToView(p, zoom);
    assert.deepEqual(r, want, `zoom ${zoom}: ${p}`);
    const step = Math.pow(10, Math.floor(Math.log10(0.01 / zoom)));
    for (let i = 0; i < 2; i++) {
      assert.ok(Math.abs(r[i] - p[i]) <= step / 2 + 1e-12 * Math.abs(p[i]), 'within half a step');
      assert.ok(Math.abs(r[i] - p[i]) * zoom <= 0.005 + 1e-12, 'within half a hundredth of a pixel');
      const decimals = (String(r[i]).split('.')[1] ?? '').length;
      assert.ok(decimals <= Math.max(0, -Math.log10(step)), `${r[i]} has no more decimals than the step`);
    }
  }
  assert.equal(Object.is(roundToView([-0.001, 0], 1)[0], -0) || roundToView([-0.001, 0], 1)[0] === 0, true);
});

describe('box select', () => {
  // Curve a (selected) has one key in the box; curve b, on top, has three.
  const doc = () => docOf(line('a', [[100, 100], [400, 400], [500, 400]]), line('b', [[120, 120], [140, 130], [160, 120], [600, 600]]));
  // A plain press on empty canvas clears the selection first; Shift keeps it, so the preference
  // shows with Shift: the box adds keys of the selected curve when it holds any of them.
  test('mutation: a Shift box adds keys of the selected curve when it holds any of them, though another curve has more', () => {
    const { ed } = setup(doc());
    ed.select('a', [2]);
    drag(ed, [50, 50], [200, 200], { shiftKey: true });
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0, 2] });
  });
  test('a Shift box with none of the selected curve\'s keys, or a plain box, takes the curve with the most keys in it; an empty box clears', () => {
    const { ed } = setup(doc());
    ed.select('a', [2]);
    drag(ed, [200, 110], [110, 200], { shiftKey: true });
    assert.deepEqual(ed.selection, { curveId: 'b', keys: [0, 1, 2] }, 'none of a\'s keys: b, whose keys replace the selection');
    ed.select('a', [2]);
    drag(ed, [50, 50], [200, 200]);
    assert.deepEqual(ed.selection, { curveId: 'b', keys: [0, 1, 2] }, 'plain box: the press cleared the selection, the most keys win');
    drag(ed, [700, 10], [790, 50]);
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
  });
});

describe('render layers through the recording context', () => {
  const shapesOf = (ops, kind) => ops.filter((o) => o.op === kind).flatMap((o) => RecordingContext.shapes(o).map((s) => ({ ...s, style: o.style })));
  const mixed = () => docOf(makeCurve('bezier', [
    { p: [100, 100], in: [100, 100], out: [100, 100], continuity: 'C0' },
    { p: [200, 100], in: [170, 80], out: [260, 140], continuity: 'G1' },
    { p: [300, 100], in: [270, 60], out: [330, 140], continuity: 'C1' },
    { p: [400, 100], in: [370, 100], out: [400, 100], continuity: 'C0' },
  ], { id: 'a' }));

  // Mutation: corner keys (C0) drawn as circles; also diamonds for G1 and circles for C1.
  test('mutation key markers: corners are squares, aligned keys diamonds, smooth keys circles, at their screen positions; selected ones larger', () => {
    const { ed } = setup(mixed(), { x: 50, y: 20, zoom: 2 });
    ed.select('a', [1]);
    const ctx = new RecordingContext();
    drawKeysLayer(ctx, ed, 1);
    const markers = shapesOf(ctx.ops, 'fill');
    const at = (p) => worldToScreen(ed.camera, p);
    const want = [['rect', [100, 100], 8], ['diamond', [200, 100], 2 * 5 * 1.35], ['circle', [300, 100], 8], ['rect', [400, 100], 8]];
    assert.equal(markers.length, 4, `four markers: ${markers.map((m) => m.kind)}`);
    for (const [kind, p, size] of want) {
      const m = markers.find((s) => Math.hypot(s.centre[0] - at(p)[0], s.centre[1] - at(p)[1]) < 1e-9);
      assert.ok(m, `a marker at ${at(p)}`);
      assert.equal(m.kind, kind, `the key at ${p} is a ${kind}`);
      approx(m.size[0], size, 1e-12, `size of the ${kind} at ${p}`);
    }
    // The selected key is filled with the accent, the others with the key colour.
    const sel = markers.find((m) => m.kind === 'diamond');
    assert.notEqual(sel.style, markers.find((m) => m.kind === 'circle').style);
    // The selected curve is outlined in world coordinates under the camera's transform.
    const outline = ctx.ops.find((o) => o.op === 'stroke' && o.path.some((e) => e[0] === 'C'));
    assert.ok(outline, 'the outline is stroked');
    assert.deepEqual(outline.path[0], ['M', 100, 100]);
  });

  test('handles: a line from the key and a circle at each shown handle of the selected key and its neighbours', () => {
    const { ed } = setup(mixed());
    ed.select('a', [1]);
    const ctx = new RecordingContext();
    drawHandles(ctx, ed, ed.selectedCurve(), 1);
    const lines = shapesOf(ctx.ops, 'stroke').filter((s) => s.kind === 'line').map((s) => s.points);
    const dots = shapesOf(ctx.ops, 'fill').filter((s) => s.kind === 'circle').map((s) => s.centre);
    // Keys 0, 1, 2 have handles drawn: key 0 has none of length > 0 (and is an open end on the in side).
    const want = [[[200, 100], [170, 80]], [[200, 100], [260, 140]], [[300, 100], [270, 60]], [[300, 100], [330, 140]]];
    assert.deepEqual(lines, want);
    assert.deepEqual(dots, want.map((l) => l[1]));
  });

  test('polygons: a B-spline\'s control polygon through its keys, dashed, with the curve selected; all polygons with the option on', () => {
    const bs = makeCurve('bspline', [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p, continuity: 'C2' })), { id: 'b' });
    const { ed } = setup(docOf(bs, line('l', [[0, 200], [50, 250]])));
    ed.select('b', []);
    const ctx = new RecordingContext();
    drawKeysLayer(ctx, ed, 1);
    const dashed = ctx.ops.filter((o) => o.op === 'stroke' && o.dash.length);
    assert.equal(dashed.length, 1);
    assert.deepEqual(dashed[0].path, [['M', 0, 0], ['L', 100, 0], ['L', 100, 100], ['L', 0, 100]]);
    ed.select(null);
    ed.options.polygons = true;
    const all = new RecordingContext();
    drawKeysLayer(all, ed, 1);
    const polys = all.ops.filter((o) => o.op === 'stroke' && o.dash.length);
    assert.equal(polys.length, 2, 'one polygon per curve');
    assert.deepEqual(polys[1].path, [['M', 0, 200], ['L', 0, 200], ['L', 50, 250], ['L', 50, 250]], 'a Bezier\'s control points');
    const direct = new RecordingContext();
    drawPolygon(direct, ed, bs, 1);
    assert.deepEqual(direct.ops[0].path, dashed[0].path);
  });

  test('overlay: a ring at the hovered key, the selection box, and nothing when idle', () => {
    const { ed } = setup(mixed());
    const idle = new RecordingContext();
    drawOverlay(idle, ed, 1);
    assert.deepEqual(idle.ops.map((o) => o.op), ['clearRect']);
    ed.select('a', []);
    at(ed, 'move', [300, 100]);
    assert.equal(ed.hover?.kind, 'key');
    const ctx = new RecordingContext();
    drawOverlay(ctx, ed, 1, { box: [[10, 20], [60, 5]] });
    const ring = shapesOf(ctx.ops, 'stroke').find((s) => s.kind === 'circle');
    assert.deepEqual(ring.centre, [300, 100]);
    assert.equal(ring.size[0], 16);
    const fillBox = ctx.ops.find((o) => o.op === 'fillRect'), strokeBox = ctx.ops.find((o) => o.op === 'strokeRect');
    assert.deepEqual(fillBox.path, [['R', 10, 5, 50, 15]]);
    assert.deepEqual(strokeBox.path, [['R', 10.5, 5.5, 50, 15]]);
  });

  // Mutation: a drag redraws too few segments (the scene cache leaves out the moving segments,
  // the overlay must draw every one of them). Scene + overlay together draw every segment once.
  test('mutation dynamic segments: during a key drag the scene and the overlay together draw every segment of the curve exactly once', () => {
    for (const type of ['bezier', 'bspline', 'catmull-rom']) for (const closed of [false, true]) {
      const cont = type === 'bspline' ? 'C2' : type === 'catmull-rom' ? 'C1' : 'C0';
      const pts = [[0, 0], [100, 0], [200, 50], [300, 0], [400, 80], [500, 0]];
      const c = makeCurve(type, pts.map((p) => (type === 'bezier' ? corner(p) : { p, continuity: cont })), { id: 'a', closed });
      const { ed } = setup(docOf(c));
      ed.select('a', [2]);
      for (const j of [0, 2, 5]) {
        const segments = new Set(segmentsOfKey(c, j));
        const scene = new RecordingContext(), over = new RecordingContext();
        drawScene(scene, ed, 1, { dynamic: { curveId: 'a', segments, keys: new Set([j]) } });
        drawOverlay(over, ed, 1, { dynamic: { curveId: 'a', segments, keys: new Set([j]) } });
        const cubics = (ops) => ops.filter((o) => o.op === 'stroke').flatMap((o) => {
          const out = []; let pen = null;
          for (const e of o.path) {
            if (e[0] === 'M') pen = [e[1], e[2]];
            if (e[0] === 'C') { out.push([pen, [e[1], e[2]], [e[3], e[4]], [e[5], e[6]]].flat().map((v) => +v.toFixed(9)).join(',')); pen = [e[5], e[6]]; }
          }
          return out;
        });
        const drawn = [...cubics(scene.ops), ...cubics(over.ops)].sort();
        const all = toBeziers(c).map((b) => b.flat().map((v) => +v.toFixed(9)).join(',')).sort();
        assert.deepEqual(drawn, all, `${type} ${closed ? 'closed' : 'open'}, key ${j}`);
      }
    }
  });
});

describe('SVG transforms (import) and their export', () => {
  const rot = (deg) => { const a = (deg * Math.PI) / 180; return (p) => [Math.cos(a) * p[0] - Math.sin(a) * p[1], Math.sin(a) * p[0] + Math.cos(a) * p[1]]; };
  // Mutation: rotate(a, cx, cy) ignores its centre.
  test('mutation rotate centre: rotate(a cx cy) turns about (cx, cy): the centre is fixed, other points turn by a around it', () => {
    for (const [a, cx, cy] of [[30, 7, -3], [-145, 120.5, 40], [90, 0, 55]]) {
      const m = parseTransform(`rotate(${a} ${cx} ${cy})`);
      approx(applyMatrix(m, [cx, cy]), [cx, cy], 1e-12, 'the centre stays');
      for (const p of [[0, 0], [10, 20], [-50, 3]]) {
        const r = rot(a)([p[0] - cx, p[1] - cy]);
        approx(applyMatrix(m, p), [r[0] + cx, r[1] + cy], 1e-12, `rotate(${a} ${cx} ${cy}) of ${p}`);
      }
      approx(parseTransform(`rotate(${a},${cx},${cy})`), m, 1e-15, 'commas');
      approx(parseTransform(`translate(${cx} ${cy}) rotate(${a}) translate(${-cx} ${-cy})`), m, 1e-12, 'as its definition');
    }
  });

  // Mutation: nested transforms composed in the wrong order (parent after child).
  const paint = { fill: '#000000', stroke: 'none', fillRule: 'nonzero', width: 1, opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: 'butt', linejoin: 'miter', dash: null, dashOffset: 0 };
  const shape = (d, matrix = [1, 0, 0, 1, 0, 0]) => ({ type: 'shape', name: null, d, matrix, paint, tag: 'path' });
  const group = (children, matrix) => ({ type: 'group', name: null, matrix, opacity: 1, children });
  const plan = (root, opts) => { const g = planImport(root, opts); let s; do s = g.next(); while (!s.done); return s.value; };
  const T = parseTransform('translate(100 0)'), S = parseTransform('scale(2)'), R = parseTransform('rotate(90)');
  // <g translate(100,0)><g scale(2)><path rotate(90) d="M1 0 L3 0"/></g></g>: (1, 0) -> (0, 1) -> (0, 2) -> (100, 2).
  const tree = () => group([group([group([shape('M1 0 L3 0', R)], S)], T)], [1, 0, 0, 1, 0, 0]);
  test('mutation nested order: flattened, an outer translate applies after an inner scale after the shape\'s rotate', () => {
    const { curves } = plan(tree(), { mode: 'flat' });
    assert.equal(curves.length, 1);
    approx(curves[0].keys.map((k) => k.p), [[100, 2], [100, 6]], 1e-12, 'flat: keys in world space');
  });
  test('mutation nested order: as groups, each node\'s world matrix is its parent\'s times its own', () => {
    const { curves, nodes } = plan(tree(), { mode: 'groups' });
    // The world matrix of the curve's node chain times the curve's own keys gives the same points.
    const byKey = new Map(nodes.map((n) => [n.key, n]));
    const owner = nodes.find((n) => n.curves.includes(0));
    let m = [1, 0, 0, 1, 0, 0];
    for (let n = owner; n; n = n.parent === null ? null : byKey.get(n.parent)) m = multiply(n.matrix, m);
    approx(curves[0].keys.map((k) => applyMatrix(m, k.p)), [[100, 2], [100, 6]], 1e-12, 'groups: world points');
    const lists = parseTransform('translate(100 0) scale(2) rotate(90)');
    approx(lists, multiply(multiply(T, S), R), 1e-12, 'a transform list composes the same way, left to right');
    approx(applyMatrix(lists, [1, 0]), [100, 2], 1e-12);
  });

  test('mutation nested order: a skew that cannot be node channels is carried down and applied after the inner groups\' own matrices', () => {
    const K = parseTransform('skewX(30)'), TS = parseTransform('translate(4 10) scale(2 3)');
    const root = group([group([group([shape('M1 0 L0 1')], TS)], K)], [1, 0, 0, 1, 0, 0]);
    const { curves, nodes } = plan(root, { mode: 'groups' });
    const byKey = new Map(nodes.map((n) => [n.key, n]));
    const owner = nodes.find((n) => n.curves.includes(0));
    let m = [1, 0, 0, 1, 0, 0];
    for (let n = owner; n; n = n.parent === null ? null : byKey.get(n.parent)) m = multiply(n.matrix, m);
    const world = multiply(K, TS);
    approx(curves[0].keys.map((k) => applyMatrix(m, k.p)), [applyMatrix(world, [1, 0]), applyMatrix(world, [0, 1])], 1e-12);
  });

  test('export then import: the nested <g> transforms written for nodes, read back by parseTransform and composed, give every node\'s world matrix', () => {
    const sq = (id, x) => ({ id, name: id, type: 'bezier', closed: true, style: { stroke: '#000000', fill: 'none', width: 1 }, keys: [[x, x], [x + 5, x], [x + 5, x + 5]].map(corner) });
    const doc = restore({
      format: 'spline-studio', version: 2, curves: [sq('a', 0), sq('b', 10), sq('c', 20)],
      scene: { nodes: [
        { id: 'p', name: 'P', translate: [30, -4], rotate: 20, scale: [2, 1.5], pivot: [3, 1], shape: { curves: ['a'] } },
        { id: 'q', name: 'Q', parent: 'p', translate: [-7, 9], rotate: -65, scale: [0.5, 3], shape: { curves: ['b'] } },
        { id: 'r', name: 'R', parent: 'q', rotate: 200, pivot: [11, -2], shape: { curves: ['c'] } },
      ] },
    });
    const svg = writeSvg(doc, { x: 0, y: 0, w: 100, h: 100 });
    const stack = [[1, 0, 0, 1, 0, 0]], seen = {};
    for (const tag of svg.matchAll(/<g data-node="(\w+)"(?: transform="([^"]*)")?[^>]*>|<\/g>/g)) {
      if (tag[0] === '</g>') { stack.pop(); continue; }
      const world = multiply(stack.at(-1), parseTransform(tag[2] ?? ''));
      seen[tag[1]] = world;
      stack.push(world);
    }
    const L = Object.fromEntries(doc.scene.nodes.map((n) => [n.id, localMatrix(n)]));
    approx(seen.p, L.p, 1e-5, 'p');
    approx(seen.q, multiply(L.p, L.q), 1e-5, 'q');
    approx(seen.r, multiply(multiply(L.p, L.q), L.r), 1e-5, 'r');
  });
});
