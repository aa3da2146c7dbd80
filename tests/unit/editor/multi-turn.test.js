// The turned box of several curves (multi.js, multibox.js): after a rotation the box keeps the
// turn (editor view state), scaling then happens in its frame (the opposite corner or side stays,
// to 1e-9), its handles sit at the turned positions, and the turn goes with a change of selection
// or the undo of the rotation. The keyboard path: arrange.rotate / arrange.scale, one undo step each.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { dragTransform, inFrame, frameOf, frameBox, rotateAbout, scaleAbout, multiOf, turnOf, setTurn, worldBox, boxCentre, multiActions } from '../../../src/editor/multi.js';
import { boxHandles, boxHit, boxCursor, boxCorners } from '../../../src/editor/multibox.js';
import { applyAffine, transformCurve } from '../../../src/splines/index.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { editorWith, docOf } from './env.js';
import { approx, rng, between, randomCurve, makeCurve } from '../helpers.js';

const rand = rng(11);
const deg = (d) => (d * Math.PI) / 180;
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];

describe('multi: the frame of a turned box', () => {
  test('inFrame(W, θ) is F·W·inv(F) with F the rotation by θ about the origin', () => {
    for (let n = 0; n < 30; n++) {
      const t = between(rand, -3, 3), W = [between(rand, -2, 2), between(rand, -2, 2), between(rand, -2, 2), between(rand, -2, 2), between(rand, -50, 50), between(rand, -50, 50)];
      const p = [between(rand, -99, 99), between(rand, -99, 99)];
      const F = frameOf(t), Finv = frameOf(-t);
      approx(applyAffine(inFrame(W, t), p), applyAffine(F, applyAffine(W, applyAffine(Finv, p))), 1e-9);
    }
    assert.deepEqual(inFrame([1, 2, 3, 4, 5, 6], 0), [1, 2, 3, 4, 5, 6]);
  });

  test('frameBox of a curve turned by θ, seen in the frame turned by θ, is the box of the curve before', () => {
    const c = randomCurve(rand, 'bezier', { n: 6 });
    const t = deg(37);
    approx(frameBox(transformCurve(c, frameOf(t)), null, t).min, worldBox(c).min, 1e-9);
    approx(frameBox(transformCurve(c, frameOf(t)), null, t).max, worldBox(c).max, 1e-9);
  });

  test('scale in a turned frame: each handle follows the pointer along the frame\'s axes, the opposite side stays', () => {
    for (let n = 0; n < 40; n++) {
      const angle = between(rand, -3, 3), F = frameOf(angle);
      const box = { min: [between(rand, -100, 0), between(rand, -100, 0)], max: [between(rand, 10, 100), between(rand, 10, 100)], angle };
      const c = boxCentre(box);
      for (const handle of [[1, 1], [-1, 1], [1, -1], [-1, -1], [1, 0], [0, -1]]) {
        const side = (k, h) => (h < 0 ? box.min[k] : h > 0 ? box.max[k] : c[k]);
        const local = [side(0, handle[0]), side(1, handle[1])], opposite = [side(0, -handle[0]), side(1, -handle[1])];
        const start = applyAffine(F, local), delta = [between(rand, -30, 30), between(rand, -30, 30)];
        const W = dragTransform({ kind: 'scale', handle, box, startWorld: start }, [start[0] + delta[0], start[1] + delta[1]]);
        approx(applyAffine(W, applyAffine(F, opposite)), applyAffine(F, opposite), 1e-9, `opposite of ${handle} stays`);
        // The dragged handle moved by the pointer's move along each scaled axis of the frame.
        const moved = applyAffine(W, start), axes = [[Math.cos(angle), Math.sin(angle)], [-Math.sin(angle), Math.cos(angle)]];
        for (let k = 0; k < 2; k++) {
          const expect = handle[k] ? dot(delta, axes[k]) : 0;
          approx(dot([moved[0] - start[0], moved[1] - start[1]], axes[k]), expect, 1e-9, `axis ${k} of ${handle}`);
        }
      }
    }
  });

  test('rotation of a turned box is about its centre in world', () => {
    const angle = deg(30), box = { min: [0, 0], max: [100, 40], angle };
    const c = applyAffine(frameOf(angle), [50, 20]);
    const r = dragTransform({ kind: 'rotate', corner: [1, -1], box, startWorld: [c[0] + 80, c[1]] }, [c[0], c[1] + 80]);
    approx(r, rotateAbout(c, Math.PI / 2), 1e-12);
  });
});

// --- the editor ---------------------------------------------------------------------------------
const square = (id, x, y, s) => makeCurve('bezier', [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id, name: id, closed: true });
const twoSquares = () => docOf(square('a', 100, 100, 50), square('b', 300, 120, 40), square('c', 200, 300, 60));
const keysOf = (ed, id) => ed.doc.curves.find((c) => c.id === id).keys.map((k) => k.p);
function at(ed, type, w, mods = {}) {
  ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false, ...mods });
}
function drag(ed, from, to, mods = {}) {
  at(ed, 'down', from, mods);
  for (let k = 1; k <= 4; k++) at(ed, 'move', [from[0] + (to[0] - from[0]) * k / 4, from[1] + (to[1] - from[1]) * k / 4], mods);
  at(ed, 'up', to, mods);
}
function turnedEditor() {
  const r = editorWith('select', twoSquares(), { x: -20, y: -30, zoom: 1.5 });
  r.ed.selectCurves(['a', 'b']);
  return r;
}

describe('multi: the box keeps a rotation', () => {
  test('arrange.rotate turns the curves about the box centre, one undo step, and the box keeps the turn', () => {
    const { ed } = turnedEditor();
    const box0 = multiOf(ed).box, c = boxCentre(box0), before = { a: keysOf(ed, 'a'), b: keysOf(ed, 'b') };
    const depth = ed.history.past.length;
    ed.run('arrange.rotate', 30);
    assert.equal(ed.history.past.length, depth + 1);
    for (const id of ['a', 'b']) approx(keysOf(ed, id), before[id].map((p) => applyAffine(rotateAbout(c, deg(30)), p)), 1e-9, id);
    approx(turnOf(ed), deg(30), 1e-12);
    const m = multiOf(ed);
    // The box is the upright box before the turn, turned with the curves.
    const R = rotateAbout(c, deg(30)), F = frameOf(m.angle);
    approx(applyAffine(F, m.box.min), applyAffine(R, box0.min), 1e-9, 'the box turned with the curves');
    approx(applyAffine(F, m.box.max), applyAffine(R, box0.max), 1e-9);
    // Its handles are the upright box's handles turned about the centre, on screen.
    const up = boxHandles(ed, box0), turned = boxHandles(ed, m.box);
    turned.forEach((h, i) => approx(h.s, worldToScreen(ed.camera, applyAffine(R, up[i].s.map((v, k) => v / 1.5 + (k ? -30 : -20)))), 1e-9, `handle ${h.handle}`));
    approx(boxCorners(ed, m.box)[0], worldToScreen(ed.camera, applyAffine(R, box0.min)), 1e-9);
    // A second rotation adds up; undo takes one back, then the other (the box upright again).
    ed.run('arrange.rotate', -45);
    approx(turnOf(ed), deg(-15), 1e-12);
    ed.undo();
    approx(turnOf(ed), deg(30), 1e-12, 'undo of the second rotation: the first turn');
    ed.undo();
    assert.equal(turnOf(ed), 0, 'both undone: upright');
    for (const id of ['a', 'b']) assert.deepEqual(keysOf(ed, id), before[id]);
    ed.redo();
    approx(turnOf(ed), deg(30), 1e-12, 'redo brings the turn back');
  });

  test('a drag on a corner of the turned box scales in its frame: the opposite corner stays (1e-9)', () => {
    const { ed } = turnedEditor();
    ed.run('arrange.rotate', 25);
    const m = multiOf(ed), F = frameOf(m.angle);
    const cornerW = applyAffine(F, m.box.max), oppositeW = applyAffine(F, m.box.min);
    const hit = boxHit(ed, m, worldToScreen(ed.camera, cornerW));
    assert.deepEqual({ kind: hit.kind, handle: hit.handle }, { kind: 'scale', handle: [1, 1] });
    assert.equal(boxCursor(hit), 'ns-resize', 'the corner\'s diagonal (45°) turned 25°: 70°, nearest to 90°');
    assert.equal(boxCursor(boxHit(ed, m, worldToScreen(ed.camera, applyAffine(F, [m.box.max[0], (m.box.min[1] + m.box.max[1]) / 2])))), 'nwse-resize', 'the right edge at 25°: nearest 45°');
    // Other curves' points, to check the map applied is the frame's scale.
    const pa = keysOf(ed, 'a');
    drag(ed, cornerW, [cornerW[0] + 30, cornerW[1] + 10]);
    const m2 = multiOf(ed);
    approx(applyAffine(frameOf(m2.angle), m2.box.min), oppositeW, 1e-9, 'the opposite corner stays');
    approx(m2.angle, deg(25), 1e-12, 'a scale keeps the turn');
    const local = [30 * Math.cos(deg(25)) + 10 * Math.sin(deg(25)), -30 * Math.sin(deg(25)) + 10 * Math.cos(deg(25))];
    const sx = (m.box.max[0] - m.box.min[0] + local[0]) / (m.box.max[0] - m.box.min[0]);
    const sy = (m.box.max[1] - m.box.min[1] + local[1]) / (m.box.max[1] - m.box.min[1]);
    const W = inFrame(scaleAbout(m.box.min, sx, sy), m.angle);
    approx(keysOf(ed, 'a'), pa.map((p) => applyAffine(W, p)), 1e-9, 'the keys: the frame\'s scale');
  });

  test('a rotate drag with the mouse leaves the box turned; selecting other curves makes it upright', () => {
    const { ed } = turnedEditor();
    const box = multiOf(ed).box, c = boxCentre(box), corner = [box.max[0] + 10, box.min[1] - 10];
    const a0 = Math.atan2(corner[1] - c[1], corner[0] - c[0]), r = Math.hypot(corner[0] - c[0], corner[1] - c[1]);
    drag(ed, corner, [c[0] + r * Math.cos(a0 + deg(31)), c[1] + r * Math.sin(a0 + deg(31))], { shiftKey: true });
    approx(turnOf(ed), deg(30), 1e-12, 'Shift: 15° steps');
    ed.selectCurves(['a', 'c']);
    assert.equal(turnOf(ed), 0, 'another selection: upright');
    ed.selectCurves(['a', 'b']);
    assert.equal(turnOf(ed), 0, 'the same curves again: still upright (the turn went with the selection)');
    // A rotate drag ended by Esc leaves no turn and no edit.
    const doc = ed.doc, b2 = multiOf(ed).box;
    assert.equal(boxHit(ed, multiOf(ed), worldToScreen(ed.camera, [b2.max[0] + 10, b2.min[1] - 10])).kind, 'rotate');
    at(ed, 'down', [b2.max[0] + 10, b2.min[1] - 10]);
    for (let k = 1; k <= 4; k++) at(ed, 'move', [c[0] + r * Math.cos(a0 + deg(10 * k)), c[1] + r * Math.sin(a0 + deg(10 * k))]);
    ed.toolKey({ key: 'Escape' });
    at(ed, 'up', [c[0] + r * Math.cos(a0 + deg(40)), c[1] + r * Math.sin(a0 + deg(40))]);
    assert.equal(ed.doc, doc);
    assert.equal(turnOf(ed), 0);
    setTurn(ed, deg(20));
    approx(turnOf(ed), deg(20), 1e-12);
  });

  test('arrange.scale scales about the box centre; bad numbers get a message and change nothing', () => {
    const { ed, messages } = turnedEditor();
    const c = boxCentre(multiOf(ed).box), before = keysOf(ed, 'b');
    const depth = ed.history.past.length;
    assert.equal(multiActions.scale(ed, 110), true);
    assert.equal(ed.history.past.length, depth + 1, 'one undo step');
    approx(keysOf(ed, 'b'), before.map((p) => applyAffine(scaleAbout(c, 1.1, 1.1), p)), 1e-9);
    const doc = ed.doc;
    for (const bad of ['abc', 0, -50, Infinity, 1e6]) assert.equal(multiActions.scale(ed, bad), false, String(bad));
    for (const bad of ['x', NaN, 400]) assert.equal(multiActions.rotate(ed, bad), false, String(bad));
    assert.equal(ed.doc, doc, 'the document is untouched');
    assert.match(messages.at(-1).text, /Rotate: give an angle in degrees between -360 and 360, not "400"/);
    ed.select('a', []);
    assert.equal(multiActions.rotate(ed, 15), false);
    assert.match(messages.at(-1).text, /two or more curves/);
  });
});

describe('multi: a turned box flips in its frame; curves of nodes', () => {
  test('Flip horizontal of a turned box swaps its left and right corners as drawn, and keeps the turn', () => {
    const { ed } = turnedEditor();
    ed.run('arrange.rotate', 40);
    const m = multiOf(ed), F = frameOf(m.angle);
    const corners = () => { const b = multiOf(ed).box; return [applyAffine(F, b.min), applyAffine(F, [b.max[0], b.min[1]])]; };
    const [c0, c1] = corners();
    const pa = keysOf(ed, 'a');
    ed.run('arrange.flip', 'horizontal');
    const [d0, d1] = corners();
    approx(d0, c0, 1e-9, 'the box is where it was');
    approx(d1, c1, 1e-9);
    approx(turnOf(ed), deg(40), 1e-12);
    // Each key mirrored across the frame's vertical axis through the centre.
    const c = applyAffine(F, boxCentre(m.box)), u = [Math.cos(m.angle), Math.sin(m.angle)];
    const mirror = (p) => { const t = dot([p[0] - c[0], p[1] - c[1]], u); return [p[0] - 2 * t * u[0], p[1] - 2 * t * u[1]]; };
    approx(keysOf(ed, 'a'), pa.map(mirror), 1e-9);
  });

  test('a curve of a turned and scaled node: its box in the frame is taken as drawn', () => {
    const doc = { ...twoSquares(), version: 2, scene: { nodes: [{ id: 'n', name: 'N', shape: { curves: ['b'] } }] } };
    const { ed } = editorWith('select', doc);
    const M = [0, 2, -2, 0, 500, 0];
    ed.setPose({ n: { matrix: M, visible: true, alpha: 1 } });
    ed.selectCurves(['a', 'b']);
    const c = boxCentre(multiOf(ed).box);
    const drawn = () => ed.doc.curves.find((x) => x.id === 'b').keys.map((key) => applyAffine(M, key.p));
    const before = drawn();
    ed.run('arrange.rotate', 30);
    approx(drawn(), before.map((p) => applyAffine(rotateAbout(c, deg(30)), p)), 1e-9, 'turned as drawn');
    const box = multiOf(ed).frameBoxes[1], pts = drawn().map((p) => applyAffine(frameOf(deg(-30)), p));
    approx(box.min, [Math.min(...pts.map((p) => p[0])), Math.min(...pts.map((p) => p[1]))], 1e-9, 'its box in the frame: its drawn corners');
    approx(box.max, [Math.max(...pts.map((p) => p[0])), Math.max(...pts.map((p) => p[1]))], 1e-9);
  });
});

describe('multi: the keyboard path', () => {
  test('< and > scale by 10% (inverse of each other), Alt+[ and Alt+] rotate by 15°; [ and ] stay the animator\'s', async () => {
    const { matchShortcut } = await import('../../../src/editor/shortcuts.js');
    const m = (key, code, mods = {}) => { const s = matchShortcut({ key, code, ...mods }); return s && [s.action, ...(s.args ?? [])]; };
    assert.deepEqual(m('>', 'Period', { shiftKey: true }), ['arrange.scale', 110]);
    assert.deepEqual(m('<', 'Comma', { shiftKey: true }), ['arrange.scale', 100 / 1.1]);
    assert.deepEqual(m('[', 'BracketLeft', { altKey: true }), ['arrange.rotate', -15]);
    assert.deepEqual(m('“', 'BracketLeft', { altKey: true }), ['arrange.rotate', -15], 'macOS Option+[ types “: the code decides');
    assert.deepEqual(m(']', 'BracketRight', { altKey: true }), ['arrange.rotate', 15]);
    assert.deepEqual(m('[', 'BracketLeft'), ['anim.prevKey']);
    assert.deepEqual(m(']', 'BracketRight'), ['anim.nextKey']);
    const { ed } = turnedEditor();
    const before = keysOf(ed, 'a');
    ed.run('arrange.scale', 110);
    ed.run('arrange.scale', 100 / 1.1);
    approx(keysOf(ed, 'a'), before, 1e-9, '> then < gives the curves back');
  });
});
