// The Curves and Show math panels split by job (panels/curves/, panels/math/): the old modules
// still export every name they exported, as the very function of the module that does the job;
// and the pure parts (the math panel's number formatting, the Curves panel's colour parsing)
// against the notes' matrices and hand-written tables.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { approx } from '../helpers.js';
import * as curvesPanel from '../../../src/editor/panels/curves.js';
import * as mathPanel from '../../../src/editor/panels/math.js';
import { splitColour } from '../../../src/editor/panels/curves/colour.js';
import { fmt, matrixForm, polynomial, fixed4, pair, MINUS } from '../../../src/editor/panels/math/format.js';
import { ROLE_COLORS } from '../../../src/editor/panels/math/dom.js';
import { BASES } from '../../../src/splines/index.js';

describe('the split keeps the exports', () => {
  test('curves.js exports mountCurvesPanel and splitColour (the colour module\'s own)', () => {
    assert.deepEqual(Object.keys(curvesPanel).sort(), ['mountCurvesPanel', 'splitColour']);
    assert.equal(curvesPanel.splitColour, splitColour);
  });
  test('math.js exports mountMathPanel, fmt, matrixForm and ROLE_COLORS (the owners\' own)', () => {
    assert.deepEqual(Object.keys(mathPanel).sort(), ['ROLE_COLORS', 'fmt', 'matrixForm', 'mountMathPanel']);
    assert.equal(mathPanel.fmt, fmt);
    assert.equal(mathPanel.matrixForm, matrixForm);
    assert.equal(mathPanel.ROLE_COLORS, ROLE_COLORS);
  });
});

const num = (s) => Number(s.replace(MINUS, '-'));

describe('math panel: numbers as text', () => {
  test('fmt: at most 4 decimals, trailing zeros dropped, a real minus, never -0', () => {
    const table = [[0, '0'], [-0, '0'], [-0.00004, '0'], [1, '1'], [-1.5, `${MINUS}1.5`], [2 / 3, '0.6667'],
      [1234.50001, '1234.5'], [-1e-4, `${MINUS}0.0001`], [Infinity, 'Infinity'], [NaN, 'NaN']];
    for (const [v, s] of table) assert.equal(fmt(v), s, String(v));
  });
  test('fixed4 keeps exactly 4 decimals; pair writes a point', () => {
    assert.equal(fixed4(0.5), '0.5000');
    assert.equal(fixed4(-0.00001), '0.0000');
    assert.equal(fixed4(-1 / 3), `${MINUS}0.3333`);
    assert.equal(pair([1.25, -2]), `(1.25, ${MINUS}2)`);
  });
  // The matrices of the notes, as printed there: [a b c d]^T = M · G, rows a..d.
  const NOTES = {
    hermite: [null, [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0]],
    bezier: [null, [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0]],
    bspline: ['1/6', [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0]],
    catmullRom: [null, [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0]],
  };
  for (const [name, [factor, entries]] of Object.entries(NOTES)) {
    test(`matrixForm prints the ${name} matrix as the notes do, and factor × entries is M to 1e-12`, () => {
      const form = matrixForm(BASES[name].matrix);
      assert.equal(form.factor, factor);
      assert.deepEqual(form.entries.map(num), entries);
      const f = factor ? 1 / Number(factor.split('/')[1]) : 1;
      approx(form.entries.map((e) => f * num(e)), Array.from(BASES[name].matrix), 1e-12, name);
    });
  }
  test('matrixForm falls back to decimals when an entry is not a small fraction', () => {
    assert.deepEqual(matrixForm([Math.SQRT2, 1, 0, 0.5]), { factor: null, entries: ['1.4142', '1', '0', '0.5'] });
  });
  test('polynomial: the terms of a t³ + b t² + c t + d, signs between the terms', () => {
    assert.deepEqual(polynomial([7.7, -11.7, 5, -0.6]), ['7.7 t³', `${MINUS} 11.7 t²`, '+ 5 t', `${MINUS} 0.6`]);
    assert.deepEqual(polynomial([-1, 0, 0, 2]), [`${MINUS}1 t³`, '+ 0 t²', '+ 0 t', '+ 2']);
  });
});

describe('curves panel: splitColour', () => {
  test('every document colour form to what a colour input shows, and its alpha', () => {
    const table = [
      ['#abc', { hex: '#aabbcc', alpha: '' }], ['#abcd', { hex: '#aabbcc', alpha: 'dd' }],
      ['#A1B2C3', { hex: '#a1b2c3', alpha: '' }], ['#a1b2c380', { hex: '#a1b2c3', alpha: '80' }],
      [' #123456 ', { hex: '#123456', alpha: '' }], ['none', null], ['', null], [undefined, null],
      ['red', { hex: '#000000', alpha: '' }],
    ];
    for (const [v, want] of table) assert.deepEqual(splitColour(v), want, String(v));
  });
});
