// Affine matrices [a, b, c, d, e, f] in Canvas2D order: x' = a x + c y + e, y' = b x + d y + f.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { identity, multiply, invert, apply, translate, rotate, scale, compose, cosSin } from '../../../src/anim/matrix.js';
import { approx, rng, between } from '../helpers.js';

// Independent of the code under test: the product written out, and points mapped coordinate-wise.
const mul = (A, B) => [A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1], A[0] * B[2] + A[2] * B[3],
  A[1] * B[2] + A[3] * B[3], A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5]];
const map = (m, [x, y]) => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
const randomMatrix = (rand) => Array.from({ length: 6 }, () => between(rand, -3, 3));

describe('matrix: primitives', () => {
  test('identity maps every point to itself, and is a new array each time', () => {
    assert.deepEqual(identity(), [1, 0, 0, 1, 0, 0]);
    assert.notEqual(identity(), identity());
    assert.deepEqual(apply(identity(), [3, -4]), [3, -4]);
  });
  test('translate and scale', () => {
    assert.deepEqual(apply(translate(5, -2), [1, 1]), [6, -1]);
    assert.deepEqual(apply(scale(2, 3), [1, 1]), [2, 3]);
    assert.deepEqual(scale(4), [4, 0, 0, 4, 0, 0]);
  });
  test('R(deg) = [cos, sin, -sin, cos, 0, 0]; 90 degrees turns +x to +y (clockwise on screen, y down)', () => {
    assert.deepEqual(apply(rotate(90), [1, 0]), [0, 1]);
    assert.deepEqual(apply(rotate(90), [0, 1]), [-1, 0]);
    assert.deepEqual(apply(rotate(-90), [1, 0]), [0, -1]);
    assert.deepEqual(apply(rotate(180), [2, 3]), [-2, -3]);
    assert.deepEqual(apply(rotate(450), [1, 0]), [0, 1]);
    const rand = rng(7);
    for (let k = 0; k < 50; k++) {
      const deg = between(rand, -720, 720), a = (deg * Math.PI) / 180;
      approx(rotate(deg), [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0], 1e-14, `R(${deg})`);
    }
  });
  test('cosSin is exact at multiples of 90 degrees', () => {
    assert.deepEqual(cosSin(0), [1, 0]);
    assert.deepEqual(cosSin(90), [0, 1]);
    assert.deepEqual(cosSin(-270), [0, 1]);
    assert.deepEqual(cosSin(540), [-1, 0]);
    assert.deepEqual(cosSin(-90), [0, -1]);
  });
});

describe('matrix: products and inverses', () => {
  test('multiply(A, B) applies B first, then A', () => {
    const rand = rng(1);
    for (let k = 0; k < 50; k++) {
      const A = randomMatrix(rand), B = randomMatrix(rand), p = [between(rand, -5, 5), between(rand, -5, 5)];
      approx(multiply(A, B), mul(A, B), 1e-14, 'product');
      approx(apply(multiply(A, B), p), map(A, map(B, p)), 1e-12, 'point');
    }
    // T then R is not R then T: (1, 0) -> (11, 0) -> (0, 11), against (0, 1) -> (10, 1).
    assert.deepEqual(apply(multiply(rotate(90), translate(10, 0)), [1, 0]), [0, 11]);
    assert.deepEqual(apply(multiply(translate(10, 0), rotate(90)), [1, 0]), [10, 1]);
  });
  test('invert(m) · m is the identity; a singular matrix has no inverse (null)', () => {
    const rand = rng(2);
    for (let k = 0; k < 50; k++) {
      const m = randomMatrix(rand);
      approx(mul(invert(m), m), [1, 0, 0, 1, 0, 0], 1e-9, 'inverse');
    }
    assert.equal(invert(scale(0, 1)), null);
    assert.equal(invert([1, 2, 2, 4, 5, 6]), null);
    // By hand: T(3, 4) · S(2) maps x to 2x + (3, 4); its inverse maps y to (y - (3, 4)) / 2.
    approx(invert([2, 0, 0, 2, 3, 4]), [0.5, 0, 0, 0.5, -1.5, -2], 0);
  });
});

describe('matrix: a node\'s local matrix', () => {
  test('compose = T(translate) · T(pivot) · R(rotate) · S(scale) · T(-pivot), against the explicit product', () => {
    const rand = rng(3);
    for (let k = 0; k < 50; k++) {
      const t = [between(rand, -50, 50), between(rand, -50, 50)], p = [between(rand, -50, 50), between(rand, -50, 50)];
      const deg = between(rand, -360, 360), s = [between(rand, -2, 2), between(rand, -2, 2)], a = (deg * Math.PI) / 180;
      const R = [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0];
      const expected = [[1, 0, 0, 1, t[0], t[1]], [1, 0, 0, 1, p[0], p[1]], R, [s[0], 0, 0, s[1], 0, 0], [1, 0, 0, 1, -p[0], -p[1]]]
        .reduce(mul);
      approx(compose(t, deg, s, p), expected, 1e-12, 'compose');
    }
  });
  test('the pivot lands on pivot + translate, and turns and scales in place', () => {
    // Pivot (10, 0), rotate 90, scale 2, translate (1, 1): the pivot goes to (11, 1); the point
    // (11, 0), one unit right of the pivot, becomes two units below it: (11, 3).
    const m = compose([1, 1], 90, [2, 2], [10, 0]);
    approx(apply(m, [10, 0]), [11, 1], 1e-15);
    approx(apply(m, [11, 0]), [11, 3], 1e-15);
  });
  test('with no pivot, compose(t, 0, [1, 1]) is a pure translation', () => {
    assert.deepEqual(compose([7, -3], 0, [1, 1]), [1, 0, 0, 1, 7, -3]);
  });
});
