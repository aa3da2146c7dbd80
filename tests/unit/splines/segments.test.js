// From a curve to its segments: how many, which keys feed each, and where u lands.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { structure, segmentCount, geometry, compile, locate, segmentsOfKey } from '../../../src/splines/segments.js';
import { BASES } from '../../../src/splines/bases.js';
import { approx, rng, makeCurve, randomCurve, TYPES } from '../helpers.js';

const pts = (n) => Array.from({ length: n }, (_, j) => [10 * j, (j * j) % 7]);
const plain = (type, n, { closed = false, corners = [] } = {}) => makeCurve(type, pts(n).map((p, j) => (
  type === 'bezier' ? { p, in: [p[0] - 1, p[1]], out: [p[0] + 1, p[1]], continuity: corners.includes(j) ? 'C0' : 'C1' }
    : type === 'hermite' ? { p, in: [3, 0], out: [3, 0], continuity: corners.includes(j) ? 'C0' : 'C1' }
      : { p, continuity: corners.includes(j) ? 'C0' : type === 'bspline' ? 'C2' : 'C1' })), { closed });
const refsOf = (curve) => Array.from({ length: segmentCount(curve) }, (_, i) => Array.from(structure(curve).refs.slice(4 * i, 4 * i + 4)));

describe('segments: how many', () => {
  test('bezier, hermite and catmull-rom: n keys make n - 1 segments open, n closed', () => {
    for (const type of ['bezier', 'hermite', 'catmull-rom']) for (const n of [2, 3, 7]) {
      assert.equal(segmentCount(plain(type, n)), n - 1, `${type} open n=${n}`);
      assert.equal(segmentCount(plain(type, n, { closed: true })), n, `${type} closed n=${n}`);
    }
  });
  test('bspline: tripled ends make n + 1 segments open; closed n; each C0 key adds two', () => {
    for (const n of [2, 3, 7]) {
      assert.equal(segmentCount(plain('bspline', n)), n + 1, `open n=${n}`);
      assert.equal(segmentCount(plain('bspline', n, { closed: true })), n, `closed n=${n}`);
    }
    assert.equal(segmentCount(plain('bspline', 6, { corners: [2, 4] })), 7 + 4);
    assert.equal(segmentCount(plain('bspline', 6, { closed: true, corners: [0, 3] })), 6 + 4);
    // An open curve's end keys are tripled already; C0 there changes nothing.
    assert.equal(segmentCount(plain('bspline', 6, { corners: [0, 5] })), 7);
  });
  test('a curve with one key has no segments, open or closed', () => {
    for (const type of TYPES) for (const closed of [false, true]) assert.equal(segmentCount(plain(type, 1, { closed })), 0, type);
  });
  test('an unknown type is an error that names it', () => {
    assert.throws(() => segmentCount(makeCurve('nurbs', [{ p: [0, 0] }])), /unknown curve type "nurbs"/);
  });
});

describe('segments: which keys feed each segment', () => {
  test('bezier segment i is (keys[i].p, keys[i].out, keys[i+1].in, keys[i+1].p), closing back to key 0', () => {
    const c = plain('bezier', 3, { closed: true });
    const k = c.keys;
    assert.deepEqual(geometry(c, 0), [k[0].p, k[0].out, k[1].in, k[1].p]);
    assert.deepEqual(geometry(c, 2), [k[2].p, k[2].out, k[0].in, k[0].p]);
  });
  test('hermite segment i is (P0, P1, R0, R1) = (keys[i].p, keys[i+1].p, keys[i].out, keys[i+1].in)', () => {
    const c = plain('hermite', 3);
    const k = c.keys;
    assert.deepEqual(geometry(c, 1), [k[1].p, k[2].p, k[1].out, k[2].in]);
  });
  test('catmull-rom duplicates the end keys of an open curve, as the notes\' code does', () => {
    assert.deepEqual(refsOf(plain('catmull-rom', 4)), [[0, 0, 1, 2], [0, 1, 2, 3], [1, 2, 3, 3]]);
  });
  test('catmull-rom wraps around a closed curve', () => {
    assert.deepEqual(refsOf(plain('catmull-rom', 3, { closed: true })), [[2, 0, 1, 2], [0, 1, 2, 0], [1, 2, 0, 1]]);
  });
  test('catmull-rom is broken at a C0 key: each side treats it as an end', () => {
    assert.deepEqual(refsOf(plain('catmull-rom', 5, { corners: [2] })), [[0, 0, 1, 2], [0, 1, 2, 2], [2, 2, 3, 4], [2, 3, 4, 4]]);
  });
  test('bspline windows slide over the control sequence with tripled ends and tripled C0 keys', () => {
    assert.deepEqual(refsOf(plain('bspline', 3)), [[0, 0, 0, 1], [0, 0, 1, 2], [0, 1, 2, 2], [1, 2, 2, 2]]);
    assert.deepEqual(refsOf(plain('bspline', 4, { corners: [1] })),
      [[0, 0, 0, 1], [0, 0, 1, 1], [0, 1, 1, 1], [1, 1, 1, 2], [1, 1, 2, 3], [1, 2, 3, 3], [2, 3, 3, 3]]);
  });
  test('closed bspline: segment 0 is centred on key 0 (its window starts one control point early)', () => {
    assert.deepEqual(refsOf(plain('bspline', 4, { closed: true })), [[3, 0, 1, 2], [0, 1, 2, 3], [1, 2, 3, 0], [2, 3, 0, 1]]);
  });
  test('closed bspline with a corner at key 0: segment 0 starts on the corner (the middle copy of the tripled key)', () => {
    const c = plain('bspline', 4, { closed: true, corners: [0] });
    assert.deepEqual(refsOf(c), [[0, 0, 0, 1], [0, 0, 1, 2], [0, 1, 2, 3], [1, 2, 3, 0], [2, 3, 0, 0], [3, 0, 0, 0]]);
  });
  test('segmentsOfKey lists exactly the segments whose geometry reads the key', () => {
    const rand = rng(3);
    for (const type of TYPES) for (const closed of [false, true]) {
      const c = randomCurve(rand, type, { n: 6, closed });
      for (let j = 0; j < 6; j++) {
        const moved = { ...c, keys: c.keys.map((k, i) => (i === j ? { ...k, p: [k.p[0] + 1, k.p[1]] } : k)) };
        const changed = [];
        for (let i = 0; i < segmentCount(c); i++) {
          const a = compile(c).coef.slice(8 * i, 8 * i + 8), b = compile(moved).coef.slice(8 * i, 8 * i + 8);
          if (a.some((v, r) => v !== b[r])) changed.push(i);
        }
        assert.deepEqual(segmentsOfKey(c, j), changed, `${type} ${closed ? 'closed' : 'open'} key ${j}`);
      }
    }
  });
});

describe('segments: compiled coefficients and locate', () => {
  test('compile packs M · G per segment, x then y, highest power first', () => {
    const c = plain('bezier', 3);
    const { coef, count } = compile(c);
    assert.equal(coef.length, 8 * count);
    const M = BASES.bezier.matrix;
    for (let i = 0; i < count; i++) {
      const G = geometry(c, i);
      for (let r = 0; r < 4; r++) for (let d = 0; d < 2; d++) {
        approx(coef[8 * i + 4 * d + r], M.slice(4 * r, 4 * r + 4).reduce((s, m, k) => s + m * G[k][d], 0), 1e-13);
      }
    }
  });
  test('compile is cached by curve identity', () => {
    const c = plain('catmull-rom', 4);
    assert.equal(compile(c), compile(c));
    assert.notEqual(compile(c), compile({ ...c }));
  });
  test('locate: segment i covers [i/m, (i+1)/m]; u = 1 is t = 1 of the last segment', () => {
    const table = [
      [4, 0, [0, 0]], [4, 0.25, [1, 0]], [4, 0.5, [2, 0]], [4, 0.625, [2, 0.5]], [4, 1, [3, 1]],
      [1, 0.5, [0, 0.5]], [1, 1, [0, 1]], [3, 1 - 1e-17, [2, 1]],
    ];
    for (const [m, u, expected] of table) approx(locate(m, u), expected, 1e-15, `locate(${m}, ${u})`);
  });
  test('locate clamps u outside [0, 1] and maps NaN to the start', () => {
    assert.deepEqual(locate(5, -0.5), [0, 0]);
    assert.deepEqual(locate(5, 7), [4, 1]);
    assert.deepEqual(locate(5, NaN), [0, 0]);
    assert.deepEqual(locate(5, Infinity), [4, 1]);
  });
});
