// The transform gizmo's math, checked against the pose it produces: a move puts the pointer's
// delta on screen; a rotation about the pivot turns the pointer's angle; a corner scale lands the
// corner under the pointer; moving the pivot leaves the picture where it was. And editing a
// node's curves happens in the node's own space: a key dragged on screen lands under the pointer.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { Animator } from '../../../src/editor/animator/animator.js';
import { createTransformTool, gizmoOf, gizmoHit, dragValues } from '../../../src/editor/tools/transform.js';
import { checkAnimation } from '../../../src/doc/scene.js';
import { restore } from '../../../src/doc/restore.js';
import { poseAt } from '../../../src/anim/index.js';
import { apply } from '../../../src/anim/matrix.js';
import { approx } from '../helpers.js';

const square = (id, x, y, s) => ({
  id, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});

function setup({ rotate = 0, scale = [1, 1], parent = false } = {}) {
  const nodes = [{ id: 'n1', shape: { curves: ['c1'] }, pivot: [50, 50], translate: [200, 100], rotate, scale, parent: parent ? 'p' : null }];
  if (parent) nodes.push({ id: 'p', shape: { curves: [] }, translate: [10, 20], rotate: 90, scale: [2, 2] });
  const doc = restore({ format: 'spline-studio', version: 2, curves: [square('c1', 0, 0, 100)], scene: { nodes } });
  const ed = new Editor({ doc, validate: checkAnimation, width: 800, height: 600 });
  ed.setCamera({ x: -100, y: -50, zoom: 2 });
  installEditActions(ed);
  const animator = new Animator(ed, { clock: () => 0 });
  ed.addTool(createTransformTool(animator));
  ed.setTool('transform');
  ed.selectNode('n1');
  return { ed, animator };
}

const screenOf = (ed, local) => {
  const m = ed.pose.n1.matrix, w = apply(m, local);
  return [(w[0] - ed.camera.x) * ed.camera.zoom, (w[1] - ed.camera.y) * ed.camera.zoom];
};

function drag(ed, from, to, { altKey = false } = {}) {
  ed.pointerEvent('down', { screen: from, world: from, button: 0, altKey });
  for (let i = 1; i <= 4; i++) {
    const p = [from[0] + ((to[0] - from[0]) * i) / 4, from[1] + ((to[1] - from[1]) * i) / 4];
    ed.pointerEvent('move', { screen: p, world: p, button: 0, altKey });
  }
  ed.pointerEvent('up', { screen: to, world: to, button: 0, altKey });
}

describe('transform gizmo', () => {
  test('dragging the body moves the node: the grabbed point follows the pointer; one undo step', () => {
    const { ed } = setup({ rotate: 30, parent: true });
    const from = screenOf(ed, [50, 20]);
    const to = [from[0] + 40, from[1] - 24];
    assert.equal(gizmoHit(gizmoOf(ed), from).kind, 'move');
    drag(ed, from, to);
    approx(screenOf(ed, [50, 20]), to, 1e-9);
    ed.undo();
    approx(ed.doc.scene.nodes[0].translate, [200, 100]);
  });

  test('dragging the round handle turns the node about its pivot by the swept angle', () => {
    const { ed } = setup();
    const g = gizmoOf(ed);
    const pivot = g.pivot, from = g.rotate.s;
    const r = Math.hypot(from[0] - pivot[0], from[1] - pivot[1]);
    const to = [pivot[0] + r, pivot[1]]; // from straight up to the right: +90 degrees (y down)
    drag(ed, from, to);
    approx(ed.doc.scene.nodes[0].rotate, 90, 1e-9);
    approx(screenOf(ed, [50, 50]), pivot, 1e-9, 'the pivot stays put');
  });

  test('a corner handle puts that corner under the pointer (scale about the pivot)', () => {
    const { ed } = setup({ rotate: 20 });
    const corner = gizmoOf(ed).handles[2]; // local (100, 100)
    const to = [corner.s[0] + 30, corner.s[1] + 10];
    const v = dragValues(ed, ed.selectedNode(), ed.pose.n1, [1, 0, 0, 1, 0, 0], corner, corner.s, to, false);
    const doc = { ...ed.doc, scene: { ...ed.doc.scene, nodes: [{ ...ed.doc.scene.nodes[0], scale: [v.values['scale.x'], v.values['scale.y']] }] } };
    const m = poseAt(doc, 0).n1.matrix, w = apply(m, [100, 100]);
    approx([(w[0] + 100) * 2, (w[1] + 50) * 2], to, 1e-9);
  });

  test('Shift on a corner scales both axes by one factor', () => {
    const { ed } = setup();
    const corner = gizmoOf(ed).handles[2];
    const v = dragValues(ed, ed.selectedNode(), ed.pose.n1, [1, 0, 0, 1, 0, 0], corner, corner.s, [corner.s[0] + 50, corner.s[1] + 5], true);
    approx(v.values['scale.x'], v.values['scale.y'], 1e-12);
  });

  test('a plain drag on the pivot moves the node (the middle is where shapes are grabbed)', () => {
    const { ed } = setup();
    const g = gizmoOf(ed);
    assert.equal(gizmoHit(g, g.pivot).kind, 'move');
    assert.equal(gizmoHit(g, g.pivot, { altKey: true }).kind, 'pivot');
  });

  test('Alt-dragging the pivot leaves the picture in place', () => {
    const { ed } = setup({ rotate: 35, scale: [1.5, 0.5] });
    const before = [[0, 0], [100, 0], [100, 100]].map((p) => screenOf(ed, p));
    const g = gizmoOf(ed);
    drag(ed, g.pivot, [g.pivot[0] + 60, g.pivot[1] - 30], { altKey: true });
    const node = ed.doc.scene.nodes[0];
    assert.notDeepEqual(node.pivot, [50, 50]);
    approx([[0, 0], [100, 0], [100, 100]].map((p) => screenOf(ed, p)), before, 1e-9);
  });
});

describe('editing a node curve in its own space', () => {
  test('a key dragged with Select lands, on screen, under the pointer', () => {
    const { ed } = setup({ rotate: 45, scale: [2, 1], parent: true });
    ed.setTool('select');
    ed.select('c1', [2]);
    const from = screenOf(ed, [100, 100]);
    const to = [from[0] - 33, from[1] + 21];
    drag(ed, from, to);
    const k = ed.doc.curves[0].keys[2].p;
    approx(screenOf(ed, k), to, 1e-4, "within rounding to a hundredth of a pixel");
  });
});

describe('hit testing nodes', () => {
  test('a curve is hit where its node draws it, and not at all while the node is hidden', () => {
    const { ed } = setup({ rotate: 90 });
    const onEdge = screenOf(ed, [50, 0]);
    assert.equal(ed.hitTest(onEdge, { keys: false })?.curveId, 'c1');
    assert.equal(ed.hitTest([(50 + 100) * 2, (0 + 50) * 2], { keys: false }), null, 'not where the untransformed curve would be');
    const doc = { ...ed.doc, scene: { ...ed.doc.scene, nodes: [{ ...ed.doc.scene.nodes[0], hidden: true }] } };
    ed.apply(doc, 'Hide');
    assert.equal(ed.hitTest(onEdge, { keys: false }), null);
  });
});

describe('adding a curve to a node', () => {
  test('the curve stays where it is on screen: its keys go into the node space', async () => {
    const { installAnimActions } = await import('../../../src/editor/animator/actions.js');
    const { ed, animator } = setup({ rotate: 30, scale: [2, 1] });
    installAnimActions(ed, animator);
    const free = { id: 'c2', type: 'hermite', keys: [{ p: [400, 400], in: [10, 0], out: [10, 0] }, { p: [500, 450], in: [0, 20], out: [0, 20] }] };
    ed.apply({ ...ed.doc, curves: [...ed.doc.curves, restore({ format: 'spline-studio', version: 2, curves: [free] }).curves[0]] }, 'Add');
    const { pointAt } = await import('../../../src/splines/index.js');
    const before = [0, 0.3, 0.7, 1].map((u) => pointAt(ed.doc.curves[1], u));
    ed.selectNode('n1');
    ed.select('c2', []);
    ed.selectNode('n1');
    ed.run('node.addCurve');
    assert.deepEqual(ed.doc.scene.nodes[0].shape.curves, ['c1', 'c2']);
    const m = ed.pose.n1.matrix;
    approx([0, 0.3, 0.7, 1].map((u) => apply(m, pointAt(ed.doc.curves[1], u))), before, 1e-9);
  });
});

describe('review fixes', () => {
  test('arrows nudge a node curve\'s keys along the screen axes, however the node is turned', () => {
    const { ed } = setup({ rotate: 30, scale: [1.5, 0.8] });
    ed.setTool('select');
    ed.select('c1', [2]);
    const before = screenOf(ed, ed.doc.curves[0].keys[2].p);
    ed.run('nudge', 1, 0);
    const after = screenOf(ed, ed.doc.curves[0].keys[2].p);
    approx([after[0] - before[0], after[1] - before[1]], [2, 0], 1e-9, 'one unit right is zoom 2 pixels right');
  });

  test('with the Transform tool, arrows move the selected node; Delete removes the node', async () => {
    const { installAnimActions } = await import('../../../src/editor/animator/actions.js');
    const { ed, animator } = setup({ parent: true });
    installAnimActions(ed, animator);
    const pivot = gizmoOf(ed).pivot;
    assert.notEqual(ed.toolKey({ key: 'ArrowRight', shiftKey: true }), false);
    approx(gizmoOf(ed).pivot, [pivot[0] + 20, pivot[1]], 1e-9, '10 world units right at zoom 2');
    ed.run('delete');
    assert.deepEqual(ed.doc.scene.nodes.map((n) => n.id), ['p']);
    assert.equal(ed.doc.curves.length, 0, 'its curve went with it');
  });

  test('a node on a path track refuses position edits with a message', () => {
    const { ed, animator } = setup();
    const messages = [];
    ed.on((w) => { if (w.message) messages.push(w.message.text); });
    const path = { id: 'path', type: 'bezier', keys: [{ p: [0, 0], in: [0, 0], out: [0, 0] }, { p: [300, 0], in: [300, 0], out: [300, 0] }] };
    const doc = restore({ ...ed.doc, curves: [...ed.doc.curves, path], animation: { ...ed.doc.animation, tracks: [{ id: 't1', node: 'n1', channel: 'path', type: 'linear', curve: 'path', keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] }] } });
    ed.apply(doc, 'Path');
    const before = ed.doc;
    animator.setChannels('n1', { 'translate.x': 500 });
    assert.equal(ed.doc, before);
    assert.match(messages.at(-1), /follows a path/);
  });
});
