// Curvature-continuous Bezier joints (issue 16, "G2 joints"): the curvature of the segment that
// arrives at a G2 key and of the one that leaves it, each from its own control points by the
// formula kappa = cross(B', B'') / |B'|^3 at the end, are equal to 1e-9 relative; the tangent is
// kept; neighbours moving, a handle dragged, keys inserted or deleted keep it so; an inflection
// is refused with the reason.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { setContinuity, moveHandle, moveKey, insertKey, deleteKey } from '../../../src/splines/index.js';
import { translateKeys } from '../../../src/splines/edit.js';
import { bendSegment } from '../../../src/splines/topology.js';
import { curvatureProblem } from '../../../src/splines/curvature.js';
import { restore } from '../../../src/doc/restore.js';
import { approx, rng, between } from '../helpers.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const len = (a) => Math.hypot(a[0], a[1]);

/** [kappa arriving, kappa leaving] at key j, from the control points of the two segments. */
function curvatures(curve, j) {
  const keys = curve.keys, n = keys.length, prev = keys[(j - 1 + n) % n], k = keys[j], next = keys[(j + 1) % n];
  // Arriving: (A, B, C, D) = (prev.p, prev.out, k.in, k.p) at t = 1: B' = 3(D - C), B'' = 6(D - 2C + B).
  const d1 = sub(k.p, k.in).map((v) => 3 * v), d2 = [0, 1].map((i) => 6 * (k.p[i] - 2 * k.in[i] + prev.out[i]));
  // Leaving: (k.p, k.out, next.in, next.p) at t = 0: B' = 3(B - A), B'' = 6(A - 2B + C).
  const e1 = sub(k.out, k.p).map((v) => 3 * v), e2 = [0, 1].map((i) => 6 * (k.p[i] - 2 * k.out[i] + next.in[i]));
  return [cross(d1, d2) / len(d1) ** 3, cross(e1, e2) / len(e1) ** 3];
}
function assertG2(curve, j, message = `key ${j}`) {
  const [a, b] = curvatures(curve, j);
  assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b)), `${message}: curvature ${a} arriving, ${b} leaving`);
  const k = curve.keys[j];
  assert.ok(Math.abs(cross(sub(k.p, k.in), sub(k.out, k.p))) <= 1e-12 * len(sub(k.p, k.in)) * len(sub(k.out, k.p)), `${message}: handles aligned`);
}

// A wave through random points: a smooth-ish curve that bends one way at every key it can.
function bezierCurve(rand, n, closed = false) {
  const keys = [];
  for (let j = 0; j < n; j++) {
    const a = (j / n) * 2 * Math.PI, r = 100 + between(rand, -20, 20);
    const p = closed ? [r * Math.cos(a), r * Math.sin(a)] : [60 * j, between(rand, -30, 30)];
    const t = closed ? [-Math.sin(a), Math.cos(a)] : [1, between(rand, -0.5, 0.5)];
    const li = between(rand, 10, 40), lo = between(rand, 10, 40);
    keys.push({ p, in: [p[0] - li * t[0], p[1] - li * t[1]], out: [p[0] + lo * t[0] + between(rand, -3, 3), p[1] + lo * t[1] + between(rand, -3, 3)], continuity: 'C0' });
  }
  return { id: 'c', name: 'c', type: 'bezier', closed, keys };
}

describe('G2: equal curvature on both sides of the key', () => {
  test('a key made G2 has the same curvature arriving and leaving (1e-9), its tangent and its handles\' total length kept', () => {
    const rand = rng(21);
    let made = 0, refused = 0;
    for (let trial = 0; trial < 200; trial++) {
      const closed = trial % 2 === 0;
      const c = bezierCurve(rand, 4 + (trial % 3), closed);
      const j = 1 + Math.floor(rand() * (c.keys.length - 2));
      const g1 = setContinuity(c, j, 'G1').keys[j];
      let out;
      try { out = setContinuity(c, j, 'G2'); } catch (e) {
        assert.match(e.message, /cannot have continuous curvature \(G2\): the curve (bends one way before it and the other way after it|is straight on one side)/);
        refused++;
        continue;
      }
      made++;
      const k = out.keys[j];
      assert.equal(k.continuity, 'G2');
      assert.deepEqual(k.p, c.keys[j].p);
      assertG2(out, j, `trial ${trial}`);
      const T = sub(g1.out, g1.p), T2 = sub(k.out, k.p);
      approx(T2.map((v) => v / len(T2)), T.map((v) => v / len(T)), 1e-12, 'tangent kept');
      approx(len(sub(k.in, k.p)) + len(sub(k.out, k.p)), len(sub(g1.in, g1.p)) + len(sub(g1.out, g1.p)), 1e-12, 'total length kept');
      for (let i = 0; i < c.keys.length; i++) if (i !== j) assert.equal(out.keys[i], c.keys[i], 'other keys untouched');
    }
    assert.ok(made > 100 && refused > 0, `${made} made, ${refused} refused`);
  });

  test('an inflection at the key is refused with the reason, and the curve is unchanged', () => {
    const s = { id: 'c', name: 'S', type: 'bezier', closed: false, keys: [
      { p: [0, 0], in: [0, 0], out: [30, -40], continuity: 'C0' },
      { p: [100, 0], in: [70, 0], out: [130, 0], continuity: 'C1' },
      { p: [200, 0], in: [170, 40], out: [200, 0], continuity: 'C0' },
    ] };
    assert.throws(() => setContinuity(s, 1, 'G2'), /key 2 cannot have continuous curvature \(G2\): the curve bends one way before it and the other way after it \(an inflection\)/);
  });
});

describe('G2: kept when neighbours move', () => {
  const rand = rng(5);
  // Five keys bending the same way: keys 1, 2 and 3 G2 (a run solved together).
  const arc = { id: 'c', name: 'arc', type: 'bezier', closed: false, keys: Array.from({ length: 5 }, (_, j) => {
    const a = Math.PI * (0.9 - 0.2 * j), p = [100 * Math.cos(a), -100 * Math.sin(a)], t = [Math.sin(a), Math.cos(a)];
    const li = 15 + 10 * rand(), lo = 15 + 10 * rand();
    return { p, in: [p[0] - li * t[0], p[1] - li * t[1]], out: [p[0] + lo * t[0], p[1] + lo * t[1]], continuity: 'C1' };
  }) };
  let g2 = arc;
  for (const j of [1, 2, 3]) g2 = setContinuity(g2, j, 'G2');
  const all = (c, what) => { for (const j of [1, 2, 3]) assertG2(c, j, `${what}, key ${j}`); };

  test('a run of three G2 keys is G2 at every one of them', () => all(g2, 'made'));
  // G2 where the moved curve allows it (curvatureProblem: no inflection at the key); most do.
  const wherePossible = (c, what) => {
    let ok = 0;
    for (const j of [1, 2, 3]) if (!curvatureProblem(c, j)) { assertG2(c, j, `${what}, key ${j}`); ok++; }
    return ok;
  };
  test('moving a key (with its handles), the keys beside it stay G2', () => {
    let checked = 0;
    for (let trial = 0; trial < 40; trial++) {
      const j = Math.floor(rand() * 5), d = [between(rand, -4, 4), between(rand, -4, 4)];
      checked += wherePossible(translateKeys(g2, [j], d), `key ${j} moved by ${d}`);
      checked += wherePossible(moveKey(g2, j, [g2.keys[j].p[0] + d[0], g2.keys[j].p[1] + d[1]]), `moveKey ${j}`);
    }
    assert.ok(checked > 0.8 * 240, `${checked} of 240 checked`);
  });
  test('dragging a G2 key\'s handle keeps that handle where it was put and solves the other', () => {
    const k = g2.keys[2], pos = [k.out[0] + 3, k.out[1] - 2];
    const out = moveHandle(g2, 2, 'out', pos);
    approx(out.keys[2].out, pos, 1e-13, 'the dragged handle');
    all(out, 'handle dragged');
    all(moveHandle(g2, 0, 'out', [g2.keys[0].out[0] + 5, g2.keys[0].out[1] + 5]), 'the end key\'s handle dragged');
  });
  test('bending a segment, inserting and deleting keys keep the G2 keys G2', () => {
    assert.ok(wherePossible(bendSegment(g2, 1, 0.4, [0.5, 1]).curve, 'bent') >= 2);
    const ins = insertKey(g2, 0.3).curve; // subdivision keeps the shape: the curvature too
    for (const j of ins.keys.keys()) if (ins.keys[j].continuity === 'G2') assertG2(ins, j, `after insertion, key ${j}`);
    const del = deleteKey(g2, 4);
    for (const j of [1, 2]) assertG2(del, j, `after deleting the last key, key ${j}`);
  });
  test('without the solve the test would see it: a moved neighbour breaks plain aligned (G1) handles', () => {
    const moved = { ...g2, keys: g2.keys.map((k, j) => (j === 1 ? { ...k, p: [k.p[0] + 2, k.p[1] + 3], in: [k.in[0] + 2, k.in[1] + 3], out: [k.out[0] + 2, k.out[1] + 3] } : k)) };
    assert.equal(curvatureProblem(moved, 2), null);
    assert.throws(() => assertG2(moved, 2));
  });
});

describe('G2 all round a closed curve (a ring of coupled joints)', () => {
  test('every key G2, then a key moved: every key has equal curvature on both sides', () => {
    const rand = rng(44);
    let c = bezierCurve(rand, 6, true);
    for (let j = 0; j < 6; j++) c = setContinuity(c, j, 'G2');
    for (let j = 0; j < 6; j++) assertG2(c, j, `made, key ${j}`);
    const moved = translateKeys(c, [2], [1.5, -2]);
    for (let j = 0; j < 6; j++) assertG2(moved, j, `moved, key ${j}`);
    const k = c.keys[3], pos = [k.out[0] + 2, k.out[1] + 1];
    const dragged = moveHandle(c, 3, 'out', pos);
    approx(dragged.keys[3].out, pos, 1e-13, 'the dragged handle stays');
    for (let j = 0; j < 6; j++) assertG2(dragged, j, `handle dragged, key ${j}`);
  });
});

describe('G2 in the document', () => {
  test('restore keeps G2 on Bezier curve keys and refuses it elsewhere (tracks included)', () => {
    const doc = (type, keyExtra = {}) => ({ format: 'spline-studio', version: 3, curves: [{ type, keys: [{ p: [0, 0], ...keyExtra }, { p: [1, 1], continuity: 'G2', ...keyExtra }] }] });
    assert.equal(restore(doc('bezier')).curves[0].keys[1].continuity, 'G2');
    assert.throws(() => restore(doc('hermite')), /continuity: expected one of "C0", "G1", "C1" for a hermite curve/);
    const track = { format: 'spline-studio', version: 3, scene: { nodes: [{ id: 'n' }] }, animation: { tracks: [{ node: 'n', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0, continuity: 'G2' }] }] } };
    assert.throws(() => restore(track), /continuity: expected one of "C0", "G1", "C1" for a bezier track/);
  });
});
