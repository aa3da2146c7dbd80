// Construction clip (issue 16): the de Casteljau construction as nodes and tracks. At every frame
// time i / fps (what playback, scrubbing and every export show) the dots' world positions, the
// level 1 and level 2 lines and the traced curve (A, P, S, X) are the construction at t = time /
// seconds to 1e-9; the dots also between frames (exact cubic tracks); the result passes
// restore() unchanged and is one edit on top of the document; refusals say why.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { constructionClip } from '../../../../src/editor/animator/constructionclip.js';
import { restore } from '../../../../src/doc/restore.js';
import { poseAt } from '../../../../src/anim/index.js';
import { curveAt } from '../../../../src/anim/shapes.js';
import { approx } from '../../helpers.js';

const bez = [[10, 200], [60, 20], [240, 30], [300, 210]];
const base = () => restore({ format: 'spline-studio', version: 3, curves: [{ id: 'c1', name: 'Wave', type: 'bezier', keys: [
  { p: bez[0], in: bez[0], out: bez[1], continuity: 'C0' }, { p: bez[3], in: bez[2], out: bez[3], continuity: 'C0' }] }], animation: { duration: 2, fps: 30 } });

// The construction at t, computed here independently (lerps written out).
const L = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
function construction(t) {
  const [A, B, C, D] = bez, P = L(A, B, t), Q = L(B, C, t), R = L(C, D, t), S = L(P, Q, t), T = L(Q, R, t), X = L(S, T, t);
  return { A, P, Q, R, S, T, X };
}
const nodeNamed = (doc, name) => doc.scene.nodes.find((n) => n.name === name);
const world = (pose, node) => { const m = pose[node.id].matrix, p = node.pivot; return [m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]]; };
const curveOf = (doc, node) => doc.curves.find((c) => c.id === node.shape.curves[0]);

test('at frame times the dots, lines and traced curve are the construction at t, to 1e-9', () => {
  const { doc, seconds } = constructionClip(base(), bez);
  assert.equal(seconds, 3);
  for (const frame of [0, 1, 17, 45, 60, 89, 90, 120]) {
    const time = frame / 30, t = Math.min(1, time / seconds), c = construction(t), pose = poseAt(doc, time);
    for (const [name, p] of [['P', c.P], ['Q', c.Q], ['R', c.R], ['S', c.S], ['T', c.T], ['P(t)', c.X]]) approx(world(pose, nodeNamed(doc, name)), p, 1e-9, `${name} at frame ${frame}`);
    const keys = (name) => curveAt(doc, curveOf(doc, nodeNamed(doc, name)), time).keys;
    approx(keys('Level 1').map((k) => k.p), [c.P, c.Q, c.R], 1e-9, `level 1 at ${frame}`);
    approx(keys('Level 2').map((k) => k.p), [c.S, c.T], 1e-9, `level 2 at ${frame}`);
    const tr = keys('Traced curve');
    approx([tr[0].p, tr[0].out, tr[1].in, tr[1].p], [c.A, c.P, c.S, c.X], 1e-9, `traced curve at ${frame}`);
    approx(curveOf(doc, nodeNamed(doc, 'Control polygon')).keys.map((k) => k.p), bez, 0);
  }
});

test('the dots and the level 1 lines are exact between frames too', () => {
  const { doc, seconds } = constructionClip(base(), bez);
  for (const time of [0.0123, 0.5, 1.23456, 2.999]) {
    const c = construction(time / seconds), pose = poseAt(doc, time);
    for (const [name, p] of [['P', c.P], ['R', c.R], ['S', c.S], ['P(t)', c.X]]) approx(world(pose, nodeNamed(doc, name)), p, 1e-9, `${name} at ${time}`);
    approx(curveAt(doc, curveOf(doc, nodeNamed(doc, 'Level 1')), time).keys.map((k) => k.p), [c.P, c.Q, c.R], 1e-9);
  }
});

test('the clip is a valid document: restore() keeps it as it is; the duration grows to hold it', () => {
  const before = base(), { doc, nodeId } = constructionClip(before, bez);
  assert.deepEqual(restore(structuredClone(doc)), doc);
  assert.equal(doc.animation.duration, 3);
  assert.deepEqual(doc.curves.slice(0, 1), before.curves, 'the original curve is untouched');
  const group = doc.scene.nodes.find((n) => n.id === nodeId);
  assert.equal(group.name, 'Construction clip');
  assert.equal(doc.scene.nodes.filter((n) => n.parent === nodeId).length, 10);
  // A longer document keeps its duration; another frame rate keeps whole frames.
  const long = restore({ ...before, animation: { duration: 10, fps: 24 } });
  const r = constructionClip(long, bez, { seconds: 2.01 });
  assert.equal(r.doc.animation.duration, 10);
  assert.equal(r.seconds, 48 / 24);
});

test('refusals say why and leave the document alone', () => {
  const doc = base();
  assert.throws(() => constructionClip(doc, [[0, 0], [1, 1]]), /four finite control points/);
  assert.throws(() => constructionClip(doc, [[0, 0], [1, NaN], [2, 2], [3, 3]]), /four finite control points/);
  assert.deepEqual(doc, base());
});
