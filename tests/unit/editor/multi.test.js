// Several curves at once (src/editor/multi.js): the pure transforms against their definitions to
// 1e-12, the curves' pictures against the transformed pictures (every basis), and the Select tool
// and actions on a headless editor (Shift-click, box, Ctrl+A, box drags, align, one undo step each).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { scaleAbout, rotateAbout, flipAbout, inSpace, alignDeltas, distributeDeltas, handleScale, sweptAngle, transformCurves, worldBox, unionBox, boxCentre, dragTransform, multiOf } from '../../../src/editor/multi.js';
import { boxHandles } from '../../../src/editor/multibox.js';
import { applyAffine, pointAt, bounds } from '../../../src/splines/index.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { editorWith, docOf } from './env.js';
import { approx, rng, between, randomCurve, TYPES, makeCurve } from '../helpers.js';

const rand = rng(7);
const randomPoint = () => [between(rand, -500, 500), between(rand, -500, 500)];

describe('multi: the transforms are their definitions', () => {
  test('scaleAbout(a, sx, sy) maps p to a + (sx (p - a)x, sy (p - a)y); a stays', () => {
    for (let n = 0; n < 50; n++) {
      const a = randomPoint(), p = randomPoint(), sx = between(rand, -3, 3), sy = between(rand, -3, 3);
      const m = scaleAbout(a, sx, sy);
      approx(applyAffine(m, p), [a[0] + sx * (p[0] - a[0]), a[1] + sy * (p[1] - a[1])], 1e-12);
      approx(applyAffine(m, a), a, 1e-12);
    }
  });

  test('rotateAbout(a, θ) is multiplication by e^{iθ} about a (complex numbers as the reference)', () => {
    for (let n = 0; n < 50; n++) {
      const a = randomPoint(), p = randomPoint(), t = between(rand, -7, 7);
      const [re, im] = [p[0] - a[0], p[1] - a[1]], [c, s] = [Math.cos(t), Math.sin(t)];
      approx(applyAffine(rotateAbout(a, t), p), [a[0] + re * c - im * s, a[1] + re * s + im * c], 1e-12);
    }
  });

  test('flipAbout mirrors about the box centre and maps the box onto itself', () => {
    const box = { min: [10, -20], max: [50, 40] };
    approx(applyAffine(flipAbout(box, 'horizontal'), [10, 5]), [50, 5], 1e-12);
    approx(applyAffine(flipAbout(box, 'horizontal'), [20, 7]), [40, 7], 1e-12);
    approx(applyAffine(flipAbout(box, 'vertical'), [13, -20]), [13, 40], 1e-12);
    approx(applyAffine(flipAbout(box, 'vertical'), [13, 0]), [13, 20], 1e-12);
  });

  test('inSpace(W, M) moves a node-space point so that its world point moves by W', () => {
    for (let n = 0; n < 30; n++) {
      const M = [between(rand, -2, 2), between(rand, -2, 2), between(rand, -2, 2), between(rand, -2, 2), between(rand, -99, 99), between(rand, -99, 99)];
      const W = rotateAbout(randomPoint(), between(rand, -3, 3));
      const p = randomPoint();
      approx(applyAffine(M, applyAffine(inSpace(W, M), p)), applyAffine(W, applyAffine(M, p)), 1e-9);
    }
    assert.deepEqual(inSpace([1, 2, 3, 4, 5, 6], null), [1, 2, 3, 4, 5, 6]);
    assert.throws(() => inSpace([1, 0, 0, 1, 1, 1], [0, 0, 0, 0, 0, 0]), /scale of 0/);
  });

  test('handleScale: the dragged corner follows the pointer, the opposite one stays', () => {
    const box = { min: [0, 0], max: [100, 50] };
    const { sx, sy, anchor } = handleScale(box, [1, 1], [20, -10]);
    approx([sx, sy], [1.2, 0.8], 1e-12);
    assert.deepEqual(anchor, [0, 0]);
    const m = scaleAbout(anchor, sx, sy);
    approx(applyAffine(m, [100, 50]), [120, 40], 1e-12);
    // The top-left corner: the anchor is the bottom-right.
    const tl = handleScale(box, [-1, -1], [10, 5]);
    approx(applyAffine(scaleAbout(tl.anchor, tl.sx, tl.sy), [0, 0]), [10, 5], 1e-12);
    approx(applyAffine(scaleAbout(tl.anchor, tl.sx, tl.sy), [100, 50]), [100, 50], 1e-12);
    // An edge scales one axis only.
    const e = handleScale(box, [1, 0], [50, 999]);
    approx([e.sx, e.sy], [1.5, 1], 1e-12);
    // Shift: both by the larger factor; Alt: about the centre (the far corner moves the other way).
    const u = handleScale(box, [1, 1], [100, 5], { uniform: true });
    approx([u.sx, u.sy], [2, 2], 1e-12);
    const c = handleScale(box, [1, 1], [10, 5], { fromCentre: true });
    approx(c.anchor, [50, 25], 1e-12);
    approx([c.sx, c.sy], [60 / 50, 30 / 25], 1e-12);
    approx(applyAffine(scaleAbout(c.anchor, c.sx, c.sy), [0, 0]), [-10, -5], 1e-12);
    // A box of zero height (a horizontal line) keeps its height rather than dividing by zero.
    const flat = handleScale({ min: [0, 5], max: [10, 5] }, [1, 1], [10, 10]);
    approx([flat.sx, flat.sy], [2, 1], 1e-12);
  });

  test('sweptAngle: the signed angle from one ray to the other, rounded to a step', () => {
    approx(sweptAngle([0, 0], [1, 0], [0, 1]), Math.PI / 2, 1e-12);
    approx(sweptAngle([0, 0], [1, 0], [0, -1]), -Math.PI / 2, 1e-12);
    approx(sweptAngle([0, 0], [-1, 0.001], [-1, -0.001]), 2 * Math.atan2(0.001, 1), 1e-12); // across ±π
    approx(sweptAngle([0, 0], [1, 0], [Math.cos(0.3), Math.sin(0.3)], Math.PI / 12), Math.PI / 12, 1e-12);
  });

  test('dragTransform: move, scale and rotate of a drag', () => {
    const box = { min: [0, 0], max: [100, 100] };
    approx(dragTransform({ kind: 'move', box, startWorld: [5, 5] }, [15, -5]), [1, 0, 0, 1, 10, -10], 1e-12);
    const s = dragTransform({ kind: 'scale', handle: [1, 1], box, startWorld: [100, 100] }, [150, 120]);
    approx(applyAffine(s, [100, 100]), [150, 120], 1e-12);
    approx(applyAffine(s, [0, 0]), [0, 0], 1e-12);
    const r = dragTransform({ kind: 'rotate', corner: [1, -1], box, startWorld: [110, -10] }, [110, 110], { shiftKey: true });
    approx(applyAffine(r, [100, 0]), [100, 100], 1e-12); // 90° about the centre (50, 50)
  });
});

describe('multi: align and distribute', () => {
  const boxes = [{ min: [0, 0], max: [10, 10] }, { min: [30, 5], max: [60, 25] }, { min: [-20, 40], max: [-5, 45] }];
  const moved = (d) => boxes.map((b, i) => ({ min: [b.min[0] + d[i][0], b.min[1] + d[i][1]], max: [b.max[0] + d[i][0], b.max[1] + d[i][1]] }));

  test('each alignment makes that edge or centre equal to the union box\'s, moving along one axis', () => {
    const u = unionBox(boxes);
    const read = {
      left: (b) => b.min[0], right: (b) => b.max[0], center: (b) => boxCentre(b)[0],
      top: (b) => b.min[1], bottom: (b) => b.max[1], middle: (b) => boxCentre(b)[1],
    };
    for (const mode of Object.keys(read)) {
      const d = alignDeltas(boxes, mode);
      const axis = ['left', 'right', 'center'].includes(mode) ? 0 : 1;
      for (const v of d) assert.equal(v[1 - axis], 0, `${mode} moves along one axis`);
      for (const b of moved(d)) approx(read[mode](b), read[mode](u), 1e-12, mode);
    }
    assert.throws(() => alignDeltas(boxes, 'diagonal'), /no alignment/);
  });

  test('distribute: equal gaps, the first and the last stay', () => {
    const row = [{ min: [0, 0], max: [10, 1] }, { min: [70, 0], max: [100, 1] }, { min: [15, 0], max: [20, 1] }, { min: [200, 0], max: [210, 1] }];
    const d = distributeDeltas(row, 'x');
    assert.deepEqual(d[0], [0, 0]); assert.deepEqual(d[3], [0, 0]);
    const after = row.map((b, i) => [b.min[0] + d[i][0], b.max[0] + d[i][0]]).sort((a, b) => a[0] - b[0]);
    const gaps = after.slice(1).map((b, i) => b[0] - after[i][1]);
    // Span 210, sizes 10 + 5 + 30 + 10 = 55: three gaps of 155 / 3.
    for (const g of gaps) approx(g, 155 / 3, 1e-12);
    assert.deepEqual(distributeDeltas(row.slice(0, 2), 'x'), [[0, 0], [0, 0]], 'two boxes stay');
    const dy = distributeDeltas(boxes, 'y');
    for (const v of dy) assert.equal(v[0], 0);
  });
});

describe('multi: curves are transformed exactly', () => {
  for (const type of TYPES) {
    test(`${type}: the transformed curve's points are the affine images of the old ones`, () => {
      const c = randomCurve(rand, type, { n: 6 });
      const W = [1.3, -0.4, 0.7, 0.9, 12, -30];
      const doc = transformCurves(docOf(c), ['c1'], W);
      const t = doc.curves[0];
      for (const u of [0, 0.13, 0.5, 0.77, 1]) approx(pointAt(t, u), applyAffine(W, pointAt(c, u)), 1e-9, `u = ${u}`);
      if (type === 'hermite') approx(t.keys[2].in, [1.3 * c.keys[2].in[0] + 0.7 * c.keys[2].in[1], -0.4 * c.keys[2].in[0] + 0.9 * c.keys[2].in[1]], 1e-12, 'rates: linear part only');
    });
  }

  test('a node\'s curve is mapped in its space: what is drawn moves by W', () => {
    const c = randomCurve(rand, 'bezier', { n: 5 });
    const M = [0.5, 0.5, -0.5, 0.5, 100, 20], W = scaleAbout([3, 4], 2, -1);
    const t = transformCurves(docOf(c), ['c1'], W, () => M).curves[0];
    for (const u of [0, 0.3, 1]) approx(applyAffine(M, pointAt(t, u)), applyAffine(W, applyAffine(M, pointAt(c, u))), 1e-9);
  });

  test('worldBox is the exact box of the curve as drawn (against dense samples)', () => {
    const c = randomCurve(rand, 'catmull-rom', { n: 7 });
    const M = [0.8, 0.6, -0.6, 0.8, 5, 5];
    const b = worldBox(c, M);
    const pts = Array.from({ length: 4001 }, (_, i) => applyAffine(M, pointAt(c, i / 4000)));
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    approx([Math.min(...xs), Math.min(...ys)], b.min, 1e-3);
    approx([Math.max(...xs), Math.max(...ys)], b.max, 1e-3);
    assert.deepEqual(worldBox(c, null), bounds(c));
  });
});

// --- the editor ---------------------------------------------------------------------------------
const square = (id, x, y, s) => makeCurve('bezier', [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id, name: id, closed: true });
const threeSquares = () => docOf(square('a', 100, 100, 50), square('b', 300, 120, 40), square('c', 200, 300, 60));

function at(ed, type, w, mods = {}) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
}
function drag(ed, from, to, mods = {}) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= 4; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / 4, from[1] + (to[1] - from[1]) * k / 4], mods);
  at(ed, 'up', to, mods);
}
const click = (ed, w, mods) => { at(ed, 'down', w, mods); at(ed, 'up', w, mods); };
const keysOf = (ed, id) => ed.doc.curves.find((c) => c.id === id).keys.map((k) => k.p);

describe('multi: the Select tool and the actions', () => {
  test('Shift-click adds and removes whole curves; a plain click selects one alone', () => {
    const { ed } = editorWith('select', threeSquares());
    click(ed, [125, 100]); // a's top edge
    assert.equal(ed.selection.curveId, 'a');
    click(ed, [320, 120], { shiftKey: true });
    assert.deepEqual(ed.selection, { curveId: null, keys: [], curves: ['a', 'b'] });
    assert.deepEqual(ed.selectedCurves().map((c) => c.id), ['a', 'b']);
    click(ed, [230, 300], { shiftKey: true });
    assert.deepEqual(ed.selection.curves, ['a', 'b', 'c']);
    click(ed, [320, 120], { shiftKey: true });
    assert.deepEqual(ed.selection.curves, ['a', 'c']);
    // A Shift-press on a curve that wanders off is still a Shift-click: nothing moves.
    const keys = ed.doc.curves;
    drag(ed, [320, 120], [340, 150], { shiftKey: true });
    assert.equal(ed.doc.curves, keys);
    assert.deepEqual(ed.selection.curves, ['a', 'b', 'c']);
    click(ed, [320, 120], { shiftKey: true });
    click(ed, [230, 300]);
    assert.deepEqual(ed.selection, { curveId: 'c', keys: [] });
    ed.selectCurves(['a', 'b']);
    ed.toolKey({ key: 'Escape' });
    assert.deepEqual(ed.selection, { curveId: null, keys: [] }, 'Esc drops them');
  });

  test('Ctrl+A with nothing selected selects every visible curve; with a curve, its keys and then every curve', () => {
    const doc = threeSquares();
    doc.curves[2].hidden = true;
    const { ed } = editorWith('select', doc);
    ed.run('selectAll');
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
    ed.select('a', []);
    ed.run('selectAll');
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0, 1, 2, 3] });
    ed.run('selectAll');
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
  });

  test('a box with nothing selected selects the curves wholly inside it; one holding no whole curve picks keys', () => {
    const { ed } = editorWith('select', threeSquares());
    drag(ed, [50, 50], [360, 200]);
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
    drag(ed, [180, 250], [280, 380], { shiftKey: true });
    assert.deepEqual(ed.selection.curves, ['a', 'b', 'c'], 'Shift adds');
    ed.select(null);
    drag(ed, [90, 90], [130, 160]);
    assert.deepEqual(ed.selection, { curveId: 'a', keys: [0, 3] });
  });

  test('dragging a corner of the box scales every curve about the opposite corner, one undo step', () => {
    const { ed } = editorWith('select', threeSquares());
    ed.selectCurves(['a', 'b']);
    const multi = multiOf(ed);
    assert.deepEqual(multi.box, { min: [100, 100], max: [340, 160] });
    const before = { a: keysOf(ed, 'a'), b: keysOf(ed, 'b') };
    const depth = ed.history.past.length;
    drag(ed, [340, 160], [400, 190]);
    assert.equal(ed.history.past.length, depth + 1);
    const W = scaleAbout([100, 100], 300 / 240, 90 / 60);
    for (const id of ['a', 'b']) approx(keysOf(ed, id), before[id].map((p) => applyAffine(W, p)), 1e-12, id);
    assert.deepEqual(keysOf(ed, 'c'), [[200, 300], [260, 300], [260, 360], [200, 360]], 'c is not selected');
    ed.undo();
    assert.deepEqual(keysOf(ed, 'a'), before.a);
    assert.deepEqual(ed.selection.curves, ['a', 'b']);
  });

  test('dragging inside moves them all; outside a corner rotates (Shift 15° steps)', () => {
    const { ed } = editorWith('select', threeSquares());
    ed.selectCurves(['a', 'b']);
    const before = keysOf(ed, 'b');
    drag(ed, [200, 130], [230, 150]);
    approx(keysOf(ed, 'b'), before.map(([x, y]) => [x + 30, y + 20]), 1e-12);
    const box = multiOf(ed).box, c = boxCentre(box), corner = [box.max[0] + 10, box.min[1] - 10];
    const moved = keysOf(ed, 'a');
    // Sweep about 31° from the corner: Shift rounds it to 30°.
    const a0 = Math.atan2(corner[1] - c[1], corner[0] - c[0]), r = Math.hypot(corner[0] - c[0], corner[1] - c[1]);
    const a1 = a0 + (31 * Math.PI) / 180;
    drag(ed, corner, [c[0] + r * Math.cos(a1), c[1] + r * Math.sin(a1)], { shiftKey: true });
    approx(keysOf(ed, 'a'), moved.map((p) => applyAffine(rotateAbout(c, Math.PI / 6), p)), 1e-9);
  });

  test('align, distribute, flip, nudge, duplicate and delete: one undo step each', () => {
    const { ed } = editorWith('select', threeSquares());
    ed.selectCurves(['a', 'b', 'c']);
    const steps = [
      ['arrange.align', 'left'], ['arrange.distribute', 'y'], ['arrange.flip', 'horizontal'], ['nudge', 1, 0], ['duplicate'], ['delete'],
    ];
    for (const [name, ...args] of steps) {
      const depth = ed.history.past.length;
      ed.run(name, ...args);
      assert.equal(ed.history.past.length, depth + 1, name);
      if (name === 'arrange.align') for (const c of ed.selectedCurves()) assert.equal(worldBox(c).min[0], 100);
      if (name === 'duplicate') { assert.equal(ed.doc.curves.length, 6); assert.equal(ed.selection.curves.length, 3); }
    }
    assert.equal(ed.doc.curves.length, 3, 'the three copies deleted');
    assert.deepEqual(ed.selection, { curveId: null, keys: [] });
  });

  test('the box handles sit on the box as seen on screen (zoomed camera)', () => {
    const { ed } = editorWith('select', threeSquares(), { x: -50, y: -20, zoom: 2 });
    ed.selectCurves(['a', 'c']);
    const hs = boxHandles(ed, multiOf(ed).box);
    assert.equal(hs.length, 8);
    approx(hs.find((h) => h.handle[0] === -1 && h.handle[1] === -1).s, [(100 + 50) * 2, (100 + 20) * 2], 1e-12);
  });
});

describe('multi: curves of scene nodes', () => {
  test('a node\'s curve moves, scales and aligns as drawn (its keys change in the node\'s space)', () => {
    const doc = { ...threeSquares(), version: 2, scene: { nodes: [{ id: 'n', name: 'N', shape: { curves: ['b'] } }] } };
    const { ed } = editorWith('select', doc);
    // The node drawn turned 90° and doubled, moved to (500, 0): world = M · local.
    const M = [0, 2, -2, 0, 500, 0];
    ed.setPose({ n: { matrix: M, visible: true, alpha: 1 } });
    ed.selectCurves(['a', 'b']);
    const drawn = () => ed.doc.curves.find((c) => c.id === 'b').keys.map((k) => applyAffine(M, k.p));
    const before = drawn();
    ed.run('nudge', 10, 0);
    approx(drawn(), before.map(([x, y]) => [x + 10, y]), 1e-12, 'nudged along the screen');
    ed.run('arrange.align', 'top');
    const boxes = multiOf(ed).boxes;
    approx(boxes[0].min[1], boxes[1].min[1], 1e-12, 'tops equal as drawn');
    const box = multiOf(ed).box, pre = drawn();
    ed.run('arrange.flip', 'vertical');
    approx(drawn(), pre.map(([x, y]) => [x, box.min[1] + box.max[1] - y]), 1e-9, 'flipped as drawn');
  });
});
