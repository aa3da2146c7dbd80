// Keys and joints: handle vectors of Bezier and Hermite keys, enforcing and classifying a joint.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { handles, makeKey, withHandles, handlePositions, enforce, classify, SMOOTH, HAS_HANDLES } from '../../../src/splines/keys.js';
import { approx, rng } from '../helpers.js';

const norm = (a) => Math.hypot(a[0], a[1]);
const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];

describe('keys: handle vectors', () => {
  test('bezier handle vectors are in - p and out - p', () => {
    assert.deepEqual(handles('bezier', { p: [1, 2], in: [0, 0], out: [4, 6], continuity: 'C0' }), [[-1, -2], [3, 4]]);
  });
  test('hermite handle vectors are -R_in/3 and R_out/3 (the equivalent Bezier offsets)', () => {
    assert.deepEqual(handles('hermite', { p: [1, 2], in: [3, 6], out: [9, -3], continuity: 'C0' }), [[-1, -2], [3, -1]]);
  });
  test('keys without handles have zero handle vectors', () => {
    assert.deepEqual(handles('bspline', { p: [1, 2], continuity: 'C2' }), [[0, 0], [0, 0]]);
  });
  test('makeKey inverts handles, for both kinds with handles', () => {
    const rand = rng(31);
    for (const type of ['bezier', 'hermite']) for (let k = 0; k < 20; k++) {
      const p = [rand() * 10, rand() * 10], hIn = [rand() - 0.5, rand() - 0.5], hOut = [rand() - 0.5, rand() - 0.5];
      const key = makeKey(type, p, hIn, hOut, 'C0');
      approx(handles(type, key), [hIn, hOut], 1e-15, type);
      assert.equal(key.continuity, 'C0');
    }
  });
  test('makeKey defaults to the smoothest continuity of the type and zero handles', () => {
    assert.deepEqual(makeKey('bezier', [1, 2]), { p: [1, 2], in: [1, 2], out: [1, 2], continuity: 'C1' });
    assert.deepEqual(makeKey('hermite', [1, 2]), { p: [1, 2], in: [0, 0], out: [0, 0], continuity: 'C1' }, 'no -0 in the document');
    assert.deepEqual(makeKey('bspline', [1, 2]), { p: [1, 2], continuity: 'C2' });
    assert.deepEqual(makeKey('catmull-rom', [1, 2]), { p: [1, 2], continuity: 'C1' });
  });
  test('withHandles keeps p and continuity; handlePositions are p + the handle vectors', () => {
    const key = { p: [1, 1], in: [0, 0], out: [0, 0], continuity: 'G1' };
    const k2 = withHandles('hermite', key, [-1, 0], [2, 0]);
    assert.deepEqual(k2, { p: [1, 1], in: [3, 0], out: [6, 0], continuity: 'G1' });
    assert.deepEqual(handlePositions('hermite', k2), [[0, 1], [3, 1]]);
  });
  test('SMOOTH and HAS_HANDLES', () => {
    assert.deepEqual({ ...SMOOTH }, { bezier: 'C1', hermite: 'C1', 'catmull-rom': 'C1', bspline: 'C2' });
    assert.deepEqual(['bezier', 'hermite', 'bspline', 'catmull-rom'].map(HAS_HANDLES), [true, true, false, false]);
  });
});

describe('keys: enforce', () => {
  const rand = rng(32);
  const vec = () => [rand() * 10 - 5, rand() * 10 - 5];
  test('C0 and C2 leave the handles as they are', () => {
    const h = [vec(), vec()];
    assert.deepEqual(enforce('C0', ...h), h);
    assert.deepEqual(enforce('C2', ...h), h);
  });
  test('C1 mirrors: hOut = -hIn, with the mean length and the direction from hIn to hOut', () => {
    for (let k = 0; k < 20; k++) {
      const hIn = vec(), hOut = vec(), [a, b] = enforce('C1', hIn, hOut);
      approx(b, [-a[0], -a[1]], 1e-15, 'mirrored');
      approx(norm(b), (norm(hIn) + norm(hOut)) / 2, 1e-14, 'mean length');
      const d = [hOut[0] - hIn[0], hOut[1] - hIn[1]];
      approx(cross(b, d), 0, 1e-12);
      assert.ok(dot(b, d) > 0);
    }
  });
  test('C1 with keep = "out" (or "in") keeps that handle and mirrors it', () => {
    for (let k = 0; k < 20; k++) {
      const hIn = vec(), hOut = vec();
      approx(enforce('C1', hIn, hOut, 'out'), [[-hOut[0], -hOut[1]], hOut], 1e-14, 'keep out');
      approx(enforce('C1', hIn, hOut, 'in'), [hIn, [-hIn[0], -hIn[1]]], 1e-14, 'keep in');
    }
  });
  test('G1 aligns both handles and keeps both lengths', () => {
    for (let k = 0; k < 20; k++) {
      const hIn = vec(), hOut = vec();
      for (const keep of [null, 'in', 'out']) {
        const [a, b] = enforce('G1', hIn, hOut, keep);
        approx([norm(a), norm(b)], [norm(hIn), norm(hOut)], 1e-14, `lengths, keep ${keep}`);
        approx(cross(a, b), 0, 1e-12, `aligned, keep ${keep}`);
        assert.ok(dot(a, b) < 0, 'opposite sides of the key');
        if (keep === 'out') approx(b, hOut, 1e-14);
        if (keep === 'in') approx(a, hIn, 1e-14);
      }
    }
  });
  test('regression: C1 with a retracted kept handle retracts its partner too (the mirror of zero is zero)', () => {
    approx(enforce('C1', [3, 4], [0, 0], 'out'), [[0, 0], [0, 0]], 0);
    approx(enforce('C1', [0, 0], [3, 4], 'in'), [[0, 0], [0, 0]], 0);
  });
  test('regression: C1 and G1 on handles that point the same way (a cusp) still align them', () => {
    approx(enforce('C1', [1, 0], [1, 0]), [[-1, 0], [1, 0]], 0);
    approx(enforce('G1', [1, 0], [1, 0]), [[-1, 0], [1, 0]], 0);
    const [a, b] = enforce('G1', [2, 0], [1, 0]); // no cusp: the direction from hIn to hOut
    assert.ok(cross(a, b) === 0 && dot(a, b) < 0 && norm(a) === 2 && norm(b) === 1);
    approx(enforce('C1', [0, 0], [0, 0]), [[0, 0], [0, 0]], 0);
  });
});

describe('keys: classify', () => {
  test('mirrored handles are C1, aligned ones G1, anything else C0', () => {
    const table = [
      [[-1, 0], [1, 0], 'C1'], [[-2, 2], [2, -2], 'C1'], [[0, 0], [0, 0], 'C1'],
      [[-1, 0], [3, 0], 'G1'], [[1, 1], [-0.5, -0.5], 'G1'],
      [[-1, 0], [0, 1], 'C0'], [[1, 0], [1, 0], 'C0'], [[0, 0], [1, 0], 'C0'], [[-1, 0], [0, 0], 'C0'],
    ];
    for (const [hIn, hOut, kind] of table) assert.equal(classify(hIn, hOut), kind, `${hIn} ${hOut}`);
  });
  test('classify is relative to the handles\' size and has a tolerance', () => {
    assert.equal(classify([-1e6, 0], [1e6, 1e-4]), 'C1');
    assert.equal(classify([-1e-6, 0], [1e-6, 1e-8]), 'C0');
    assert.equal(classify([-1, 0], [1, 1e-6], 1e-3), 'C1');
  });
  test('classify(enforce(c, ...)) is c for random handles', () => {
    const rand = rng(33);
    for (let k = 0; k < 50; k++) {
      const h = [[rand() - 0.5, rand() - 0.5], [rand() - 0.5, rand() - 0.5]];
      assert.equal(classify(...enforce('C1', ...h)), 'C1');
      const g = enforce('G1', ...h), kind = classify(...g);
      assert.ok(kind === 'G1' || (kind === 'C1' && Math.abs(norm(g[0]) - norm(g[1])) < 1e-9), kind);
    }
  });
});
