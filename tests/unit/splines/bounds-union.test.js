// The one union of boxes (splines/bounds.js unionBox), against a brute-force min/max over every
// corner, and as the box of a union of curves.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { bounds, unionBox } from '../../../src/splines/bounds.js';
import { rng, randomCurve, TYPES } from '../helpers.js';

/** Brute force: the least and greatest of each coordinate over every corner of every box. */
function bruteUnion(boxes) {
  const corners = boxes.filter(Boolean).flatMap((b) => [b.min, b.max, [b.min[0], b.max[1]], [b.max[0], b.min[1]]]);
  if (!corners.length) return null;
  const xs = corners.map((p) => p[0]), ys = corners.map((p) => p[1]);
  return { min: [xs.reduce((a, v) => (v < a ? v : a)), ys.reduce((a, v) => (v < a ? v : a))], max: [xs.reduce((a, v) => (v > a ? v : a)), ys.reduce((a, v) => (v > a ? v : a))] };
}

function randomBox(r) {
  const x = (r() - 0.5) * 2000, y = (r() - 0.5) * 2000;
  return { min: [x, y], max: [x + r() * 300, y + r() * 300] };
}

describe('bounds: unionBox', () => {
  test('an empty list, or only nulls, has no union: null', () => {
    assert.equal(unionBox([]), null);
    assert.equal(unionBox([null, undefined, null]), null);
  });

  test('one box is its own union, as a new object that shares no array with it', () => {
    const b = { min: [1, -2], max: [3, 4] };
    const u = unionBox([b]);
    assert.deepEqual(u, { min: [1, -2], max: [3, 4] });
    assert.notEqual(u, b);
    assert.notEqual(u.min, b.min);
    assert.notEqual(u.max, b.max);
  });

  test('nulls are skipped wherever they stand', () => {
    const a = { min: [0, 0], max: [1, 1] }, b = { min: [5, -3], max: [6, 0.5] };
    for (const list of [[null, a, b], [a, null, b], [a, b, undefined], [null, b, null, a, null]]) {
      assert.deepEqual(unionBox(list), { min: [0, -3], max: [6, 1] });
    }
  });

  test('many boxes: the union equals the brute-force min/max of every corner (seeded, nulls mixed in)', () => {
    const r = rng(7);
    for (let trial = 0; trial < 200; trial++) {
      const n = 1 + Math.floor(r() * 20);
      const boxes = Array.from({ length: n }, () => (r() < 0.2 ? null : randomBox(r)));
      assert.deepEqual(unionBox(boxes), bruteUnion(boxes), `trial ${trial}`);
    }
  });

  test('the union holds every box, and each of its four sides touches one of them', () => {
    const r = rng(11);
    const boxes = Array.from({ length: 50 }, () => randomBox(r));
    const u = unionBox(boxes);
    for (const b of boxes) assert.ok(u.min[0] <= b.min[0] && u.min[1] <= b.min[1] && u.max[0] >= b.max[0] && u.max[1] >= b.max[1]);
    assert.ok(boxes.some((b) => b.min[0] === u.min[0]) && boxes.some((b) => b.min[1] === u.min[1]));
    assert.ok(boxes.some((b) => b.max[0] === u.max[0]) && boxes.some((b) => b.max[1] === u.max[1]));
  });

  test('it takes any iterable, and does not change the boxes it is given', () => {
    const boxes = [{ min: [0, 0], max: [1, 2] }, { min: [-4, 1], max: [0.5, 9] }];
    const copy = structuredClone(boxes);
    function* each() { yield* boxes; }
    assert.deepEqual(unionBox(each()), { min: [-4, 0], max: [1, 9] });
    assert.deepEqual(unionBox(new Set(boxes)), { min: [-4, 0], max: [1, 9] });
    assert.deepEqual(boxes, copy);
  });

  test('a NaN corner makes the union NaN there (it is not silently dropped)', () => {
    const u = unionBox([{ min: [0, 0], max: [1, 1] }, { min: [NaN, 0], max: [2, 2] }]);
    assert.ok(Number.isNaN(u.min[0]));
    assert.deepEqual([u.min[1], u.max[0], u.max[1]], [0, 2, 2]);
  });

  test('the union of curves\' bounds is the brute-force box of their bounds, for every type', () => {
    const r = rng(5);
    const curves = TYPES.flatMap((type) => [randomCurve(r, type, { n: 5 }), randomCurve(r, type, { n: 2 })]);
    const boxes = curves.map((c) => bounds(c));
    assert.deepEqual(unionBox(boxes), bruteUnion(boxes));
  });
});
