// The path-context protocol: curves draw through moveTo / bezierCurveTo / closePath, and the
// recorder turns the calls into text. Expected strings are worked by hand from the bases.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { drawCurve, drawSegments, PathRecorder } from '../../../src/splines/path.js';
import { makeCurve } from '../helpers.js';

const draw = (curve) => { const r = new PathRecorder(); drawCurve(r, curve); return r.toString(); };

describe('path: drawCurve into a PathRecorder', () => {
  test('bezier: one C per segment, the keys as they are', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [0, 0], out: [1, 2], continuity: 'C1' },
      { p: [4, 0], in: [3, 2], out: [5, -2], continuity: 'C1' },
      { p: [8, 0], in: [7, -2], out: [8, 0], continuity: 'C1' }]);
    assert.equal(draw(c), 'M0,0 C1,2 3,2 4,0 C5,-2 7,-2 8,0');
  });
  test('a closed bezier draws its closing segment and then Z', () => {
    const c = makeCurve('bezier', [
      { p: [0, 0], in: [-1, 1], out: [1, -1], continuity: 'C1' },
      { p: [4, 0], in: [3, -1], out: [5, 1], continuity: 'C1' }], { closed: true });
    assert.equal(draw(c), 'M0,0 C1,-1 3,-1 4,0 C5,1 -1,1 0,0 Z');
  });
  test('hermite: B = P0 + R0/3, C = P1 - R1/3', () => {
    const c = makeCurve('hermite', [
      { p: [0, 0], in: [0, 0], out: [3, 6], continuity: 'C1' },
      { p: [9, 0], in: [6, -3], out: [6, -3], continuity: 'C1' },
      { p: [9, 9], in: [0, 3], out: [0, 0], continuity: 'C1' }]);
    assert.equal(draw(c), 'M0,0 C1,2 7,1 9,0 C11,-1 9,8 9,9');
  });
  test('catmull-rom through (0,0), (3,3), (6,0): B + (C - A)/6, C - (D - B)/6, ends duplicated', () => {
    const c = makeCurve('catmull-rom', [[0, 0], [3, 3], [6, 0]].map((p) => ({ p, continuity: 'C1' })));
    assert.equal(draw(c), 'M0,0 C0.5,0.5 2,3 3,3 C4,3 5.5,0.5 6,0');
  });
  test('bspline: the closed square (±3, ±3) draws as four Beziers from (-2, -2)', () => {
    const c = makeCurve('bspline', [[-3, -3], [3, -3], [3, 3], [-3, 3]].map((p) => ({ p, continuity: 'C2' })), { closed: true });
    assert.equal(draw(c), 'M-2,-2 C-1,-3 1,-3 2,-2 C3,-1 3,1 2,2 C1,3 -1,3 -2,2 C-3,1 -3,-1 -2,-2 Z');
  });
  test('bspline: an open run from (0,0) to (6,0) with tripled ends starts and ends on its keys', () => {
    const c = makeCurve('bspline', [[0, 0], [6, 0]].map((p) => ({ p, continuity: 'C2' })));
    // Windows (0,0,0,6), (0,0,6,6), (0,6,6,6): the pieces of a straight line.
    assert.equal(draw(c), 'M0,0 C0,0 0,0 1,0 C2,0 4,0 5,0 C6,0 6,0 6,0');
  });
  test('a one-key curve is a lone moveTo; no keys draw nothing', () => {
    assert.equal(draw(makeCurve('bezier', [{ p: [2, 3], in: [2, 3], out: [2, 3], continuity: 'C1' }])), 'M2,3');
    assert.equal(draw(makeCurve('bspline', [])), '');
  });
  test('drawSegments traces a range of segments as one run', () => {
    const c = makeCurve('catmull-rom', [[0, 0], [3, 3], [6, 0]].map((p) => ({ p, continuity: 'C1' })));
    const r = new PathRecorder();
    drawSegments(r, c, 1, 1);
    assert.equal(r.toString(), 'M3,3 C4,3 5.5,0.5 6,0');
  });
});

describe('path: the recorder', () => {
  test('records every call of the protocol, rounding to 6 digits and writing -0 as 0', () => {
    const r = new PathRecorder();
    r.moveTo(-0, 1 / 3);
    r.lineTo(2, -1e-9);
    r.quadraticCurveTo(1, 2, 3, 4);
    r.bezierCurveTo(1, 2, 3, 4, 5, 6);
    r.closePath();
    assert.equal(r.toString(), 'M0,0.333333 L2,0 Q1,2 3,4 C1,2 3,4 5,6 Z');
  });
  test('the number of digits is a choice', () => {
    const r = new PathRecorder(2);
    r.moveTo(Math.PI, Math.E);
    assert.equal(r.toString(), 'M3.14,2.72');
  });
});
