import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  fromPathData, parsePathData, toPathData, curveToPathData, formatNumber, classifyContinuity,
} from '../../../src/splines/svgpath.js';
import { toBeziers } from '../../../src/splines/bezier.js';

function approx(actual, expected, tol = 1e-9, path = 'value') {
  if (Array.isArray(expected)) {
    assert.ok(Array.isArray(actual), `${path}: expected an array, got ${JSON.stringify(actual)}`);
    assert.equal(actual.length, expected.length, `${path}: length`);
    expected.forEach((e, i) => approx(actual[i], e, tol, `${path}[${i}]`));
    return;
  }
  assert.ok(Math.abs(actual - expected) <= tol, `${path}: ${actual} is not within ${tol} of ${expected}`);
}

/** The Bezier segments of every curve of d: [[[A, B, C, D], ...], ...]. */
const beziersOf = (d) => fromPathData(d).map(toBeziers);
const positionsOf = (d) => fromPathData(d).map((c) => c.keys.map((k) => k.p));
const line = (a, b) => [a, [a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3],
  [a[0] + 2 * (b[0] - a[0]) / 3, a[1] + 2 * (b[1] - a[1]) / 3], b];
const K90 = (4 / 3) * Math.tan(Math.PI / 8);

describe('svgpath: every command, absolute and relative', () => {
  const cases = [
    ['M starts a subpath at its point', 'M10 20 L40 20', 'm10 20 l30 0', [[line([10, 20], [40, 20])]]],
    ['L becomes a cubic with handles at 1/3 and 2/3', 'M0 0 L30 0 L30 30', 'm0 0 l30 0 l0 30',
      [[line([0, 0], [30, 0]), line([30, 0], [30, 30])]]],
    ['H keeps y', 'M10 10 H40', 'M10 10 h30', [[line([10, 10], [40, 10])]]],
    ['V keeps x', 'M10 10 V40', 'M10 10 v30', [[line([10, 10], [10, 40])]]],
    ['C is kept as it is', 'M10 10 C20 0 40 0 50 10', 'm10 10 c10 -10 30 -10 40 0',
      [[[[10, 10], [20, 0], [40, 0], [50, 10]]]]],
    ['S reflects the second control point of C', 'M0 0 C0 10 10 10 10 0 S20 -10 20 0', 'M0 0 c0 10 10 10 10 0 s10 -10 10 0',
      [[[[0, 0], [0, 10], [10, 10], [10, 0]], [[10, 0], [10, -10], [20, -10], [20, 0]]]]],
    ['Q is elevated exactly to a cubic', 'M0 0 Q15 30 30 0', 'm0 0 q15 30 30 0',
      [[[[0, 0], [10, 20], [20, 20], [30, 0]]]]],
    ['T reflects the control point of Q', 'M0 0 Q15 30 30 0 T60 0', 'M0 0 q15 30 30 0 t30 0',
      [[[[0, 0], [10, 20], [20, 20], [30, 0]], [[30, 0], [40, -20], [50, -20], [60, 0]]]]],
    ['A quarter circle is one cubic with k = 4/3 tan(pi/8)', 'M0 50 A50 50 0 0 1 50 0', 'M0 50 a50 50 0 0 1 50 -50',
      [[[[0, 50], [0, 50 - 50 * K90], [50 - 50 * K90, 0], [50, 0]]]]],
    ['Z closes with a straight segment', 'M0 0 L10 0 L10 10 Z', 'm0 0 l10 0 l0 10 z',
      [[line([0, 0], [10, 0]), line([10, 0], [10, 10]), line([10, 10], [0, 0])]]],
  ];
  for (const [name, abs, rel, expected] of cases) {
    test(`${name} (absolute)`, () => approx(beziersOf(abs), expected, 1e-9));
    test(`${name} (relative)`, () => approx(beziersOf(rel), expected, 1e-9));
  }

  test('Z and z give closed curves, a path without Z an open one', () => {
    assert.deepEqual(fromPathData('M0 0 L10 0 L10 10 Z').map((c) => c.closed), [true]);
    assert.deepEqual(fromPathData('M0 0 L10 0 L10 10 z').map((c) => c.closed), [true]);
    assert.deepEqual(fromPathData('M0 0 L10 0 L10 10').map((c) => c.closed), [false]);
  });

  test('the first m is relative to the origin and later ones to the current point', () => {
    assert.deepEqual(positionsOf('m5 5 l5 0 m10 0 l5 0'), [[[5, 5], [10, 5]], [[20, 5], [25, 5]]]);
  });
});

describe('svgpath: parser pitfalls of the field notes', () => {
  test('arc flags may touch the next number', () => {
    approx(beziersOf('m10 10 a25,25 0 1125,25'), beziersOf('m10 10 a25 25 0 1 1 25 25'), 0);
    approx(beziersOf('M0 0a25 25 0 1050 0'), beziersOf('M0 0 a 25 25 0 1 0 50 0'), 0);
    assert.equal(parsePathData('m10 10 a25,25 0 1125,25').error, null);
  });

  test('an arc flag that is not 0 or 1 is a syntax error', () => {
    const d = 'M0 0 A9 9 0 2 0 50 0';
    assert.equal(parsePathData(d).error, `unexpected "2" at character ${d.indexOf('2')}`);
  });

  test('extra coordinate pairs after M are implicit L, after m implicit l', () => {
    approx(beziersOf('M0 0 10 0 10 10'), beziersOf('M0 0 L10 0 L10 10'), 0);
    assert.deepEqual(positionsOf('m1 1 2 0 0 2'), [[[1, 1], [3, 1], [3, 3]]]);
    assert.deepEqual(positionsOf('M1 1 2 0 0 2'), [[[1, 1], [2, 0], [0, 2]]]);
  });

  test('other commands repeat without their letter', () => {
    assert.deepEqual(positionsOf('M0 0 L10 0 10 10 H0 -5 V20 30 l1 1 1 1'),
      [[[0, 0], [10, 0], [10, 10], [0, 10], [-5, 10], [-5, 20], [-5, 30], [-4, 31], [-3, 32]]]);
    approx(beziersOf('M0 0 C1 1 2 2 3 3 4 4 5 5 6 6'), beziersOf('M0 0 C1 1 2 2 3 3 C4 4 5 5 6 6'), 0);
    approx(beziersOf('M0 0 a5 5 0 0 1 10 0 5 5 0 0 1 10 0'), beziersOf('M0 0 a5 5 0 0 1 10 0 a5 5 0 0 1 10 0'), 0);
    approx(beziersOf('M0 0 q5 5 10 0 5 5 10 0'), beziersOf('M0 0 q5 5 10 0 q5 5 10 0'), 0);
  });

  test('repeated arguments may be separated by one comma, but not followed by a command', () => {
    assert.deepEqual(positionsOf('M0,0,10,0 ,10,10'), [[[0, 0], [10, 0], [10, 10]]]);
    assert.match(parsePathData('M0 0 L10 0, L5 5').error, /unexpected "L" at character 12/);
  });

  test('after Z the current point returns to the subpath start, so m is relative to it', () => {
    assert.deepEqual(positionsOf('M10 10 L20 10 L20 20 Z m5 5 l1 0'),
      [[[10, 10], [20, 10], [20, 20]], [[15, 15], [16, 15]]]);
  });

  test('a drawing command right after Z starts a new subpath at the subpath start', () => {
    const curves = fromPathData('M10 10 L20 10 L20 20 Z L30 30 z l5 0');
    assert.deepEqual(curves.map((c) => c.keys.map((k) => k.p)),
      [[[10, 10], [20, 10], [20, 20]], [[10, 10], [30, 30]], [[10, 10], [15, 10]]]);
    assert.deepEqual(curves.map((c) => c.closed), [true, true, false]);
  });

  test('S after anything but C or S uses the current point as its first control point', () => {
    approx(beziersOf('M0 0 L10 0 S20 10 30 0')[0][1], [[10, 0], [10, 0], [20, 10], [30, 0]], 0);
    approx(beziersOf('M0 0 Q5 5 10 0 S20 10 30 0')[0][1], [[10, 0], [10, 0], [20, 10], [30, 0]], 0);
    approx(beziersOf('M0 0 S20 10 30 0')[0][0], [[0, 0], [0, 0], [20, 10], [30, 0]], 0);
  });

  test('S after S reflects the previous S control point', () => {
    approx(beziersOf('M0 0 C0 10 10 10 10 0 S20 -10 20 0 S30 10 30 0')[0][2], [[20, 0], [20, 10], [30, 10], [30, 0]], 1e-12);
  });

  test('T after anything but Q or T uses the current point as its control point', () => {
    approx(beziersOf('M0 0 L10 0 T40 0')[0][1], [[10, 0], [10, 0], [20, 0], [40, 0]], 1e-12);
    approx(beziersOf('M0 0 C5 5 5 5 10 0 T40 0')[0][1], [[10, 0], [10, 0], [20, 0], [40, 0]], 1e-12);
  });

  test('T after T keeps reflecting', () => {
    // Controls: (10,10), then (30,-10), then (50,10).
    approx(beziersOf('M0 0 Q10 10 20 0 T40 0 T60 0')[0][2],
      [[40, 0], [40 + 20 / 3, 20 / 3], [60 - 20 / 3, 20 / 3], [60, 0]], 1e-12);
  });

  test('numbers: exponents, ".5.5", a minus as separator and a sign after e', () => {
    assert.deepEqual(positionsOf('M1e-7 0 L1E2 .5'), [[[1e-7, 0], [100, 0.5]]]);
    assert.deepEqual(positionsOf('M.5.5 1-2 1e-2-3 +4+5 6.e1 7'), [[[0.5, 0.5], [1, -2], [0.01, -3], [4, 5], [60, 7]]]);
    assert.deepEqual(positionsOf('M1.5.5L-.5-.5'), [[[1.5, 0.5], [-0.5, -0.5]]]);
  });

  test('a syntax error keeps everything parsed before it and reports where', () => {
    const d = 'M0 0 L10 0 L20 x 30';
    const { curves, error } = parsePathData(d);
    assert.equal(error, `unexpected "x" at character ${d.indexOf('x')}`);
    assert.deepEqual(curves.map((c) => c.keys.map((k) => k.p)), [[[0, 0], [10, 0]]]);
    assert.deepEqual(fromPathData(d).map((c) => c.keys.length), [2]);
  });

  test('an incomplete last command is dropped and reported as the end of data', () => {
    const d = 'M0 0 L10 0 C1 2 3';
    const { curves, error } = parsePathData(d);
    assert.equal(error, `unexpected end of data at character ${d.length}`);
    assert.deepEqual(curves.map((c) => c.keys.map((k) => k.p)), [[[0, 0], [10, 0]]]);
  });

  test('earlier subpaths survive an error in a later one', () => {
    const { curves, error } = parsePathData('M0 0 L10 0 Z M5 5 L6 6 Z 7');
    assert.match(error, /unexpected "7" at character 25/);
    assert.deepEqual(curves.map((c) => c.closed), [true, true]);
  });

  test('path data must start with a moveto', () => {
    const { curves, error } = parsePathData('  L10 10');
    assert.deepEqual(curves, []);
    assert.match(error, /must start with M or m, found "L" at character 2/);
    assert.match(parsePathData('10 10').error, /unexpected "1" at character 0/);
  });

  test('empty and blank path data give no curves and no error', () => {
    assert.deepEqual(parsePathData(''), { curves: [], error: null });
    assert.deepEqual(parsePathData(' \n\t'), { curves: [], error: null });
  });
});

describe('svgpath: subpaths to curves', () => {
  test('a lone M yields no curve', () => {
    assert.deepEqual(fromPathData('M10 10'), []);
    assert.deepEqual(positionsOf('M10 10 M20 20 L30 30 M40 40'), [[[20, 20], [30, 30]]]);
    assert.deepEqual(fromPathData('M0 0 Z'), []);
  });

  test('Z on a subpath that already ends at its start does not duplicate the closing key', () => {
    const [c] = fromPathData('M0 0 L10 0 L10 10 L0 0 Z');
    assert.equal(c.closed, true);
    assert.deepEqual(c.keys.map((k) => k.p), [[0, 0], [10, 0], [10, 10]]);
    approx(c.keys[0].in, [10 / 3, 10 / 3], 1e-12);
    approx(toBeziers(c), [line([0, 0], [10, 0]), line([10, 0], [10, 10]), line([10, 10], [0, 0])], 1e-12);
  });

  test('Z on a subpath ending elsewhere adds a straight closing segment', () => {
    const [c] = fromPathData('M0 0 C0 10 10 10 10 0 Z');
    assert.equal(c.keys.length, 2);
    approx(toBeziers(c)[1], line([10, 0], [0, 0]), 1e-12);
  });

  test('a one-segment loop keeps two keys and a zero-length closing segment', () => {
    const [c] = fromPathData('M0 0 C20 20 -20 20 0 0 Z');
    assert.equal(c.closed, true);
    approx(toBeziers(c), [[[0, 0], [20, 20], [-20, 20], [0, 0]], [[0, 0], [0, 0], [0, 0], [0, 0]]], 0);
  });

  test('open ends mirror their other handle', () => {
    const [c] = fromPathData('M0 0 C10 5 20 5 30 0');
    assert.deepEqual(c.keys[0].in, [-10, -5]);
    assert.deepEqual(c.keys[1].out, [40, -5]);
  });

  test('curves get ids, names, type and style', () => {
    const curves = fromPathData('M0 0 L1 1 M2 2 L3 3');
    assert.deepEqual(curves.map((c) => [c.id, c.name, c.type]), [['path-1', 'Path 1', 'bezier'], ['path-2', 'Path 2', 'bezier']]);
    assert.deepEqual(curves[0].style, { stroke: '#1f2937', fill: 'none', width: 2 });
    assert.notEqual(curves[0].style, curves[1].style);
    assert.deepEqual(fromPathData('M0 0 L1 1', { idPrefix: 'svg-' }).map((c) => c.id), ['svg-1']);
  });

  test('continuity: symmetric handles are C1, collinear ones G1, others C0', () => {
    const key = (inn, out) => classifyContinuity({ p: [0, 0], in: inn, out });
    assert.equal(key([-1, -2], [1, 2]), 'C1');
    assert.equal(key([-1, -2], [2, 4]), 'G1');
    assert.equal(key([-1, -2], [2, 3]), 'C0');
    assert.equal(key([1, 2], [2, 4]), 'C0', 'same side is a cusp');
    assert.equal(key([0, 0], [2, 4]), 'C0', 'one zero handle');
    assert.equal(key([0, 0], [0, 0]), 'C1', 'two zero handles match');
    assert.equal(key([-1e6, 0], [1e6 + 1e-4, 0]), 'C1', 'equal within 1e-9 relative');
  });

  test('continuity of imported joints follows their handles', () => {
    const [c] = fromPathData('M0 0 C0 10 10 10 10 0 S20 -10 20 0 C25 5 25 10 30 10 C40 10 40 0 40 0 L50 0');
    assert.deepEqual(c.keys.map((k) => k.continuity), ['C1', 'C1', 'C0', 'G1', 'C0', 'C1']);
  });

  test('a full circle from two arcs is closed with four C1 keys', () => {
    const [c] = fromPathData('M0 50 A50 50 0 1 0 100 50 A50 50 0 1 0 0 50 Z');
    assert.equal(c.closed, true);
    assert.equal(c.keys.length, 4);
    assert.deepEqual(c.keys.map((k) => k.continuity), ['C1', 'C1', 'C1', 'C1']);
    approx(c.keys.map((k) => k.p), [[0, 50], [50, 100], [100, 50], [50, 0]], 1e-12);
    for (const bez of toBeziers(c)) for (let t = 0; t <= 1; t += 0.05) {
      const [x, y] = evalBezier(bez, t);
      assert.ok(Math.abs(Math.hypot(x - 50, y - 50) / 50 - 1) <= 2.73e-4);
    }
  });

  test('maxCommands bounds the work with a clear error and keeps the prefix', () => {
    const { curves, error } = parsePathData(`M0 0${' L1 1'.repeat(20)}`, { maxCommands: 10 });
    assert.match(error, /too many commands: more than 10/);
    assert.equal(curves[0].keys.length, 10);
  });

  test('hostile input: wrong type throws, numbers out of range are syntax errors', () => {
    assert.throws(() => fromPathData(42), TypeError);
    assert.match(parsePathData('M0 0 L1e400 0').error, /number out of range at character 6/);
  });
});

function evalBezier([a, b, c, d], t) {
  const s = 1 - t;
  const w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  return [0, 1].map((i) => w[0] * a[i] + w[1] * b[i] + w[2] * c[i] + w[3] * d[i]);
}

describe('svgpath: arcs against the true ellipse', () => {
  // The k = 4/3 tan(δ/4) cubic of a unit-circle arc of angle δ passes through the arc's ends and
  // middle and bulges outward in between, most at t = (3 ± √3)/6, where
  // r² - 1 = 4/27 sin⁶(δ/4) / cos²(δ/4).
  const bound = (delta) => Math.sqrt(1 + (4 / 27) * Math.sin(delta / 4) ** 6 / Math.cos(delta / 4) ** 2) - 1;
  const T_WORST = (3 - Math.sqrt(3)) / 6;
  const samples = [...Array.from({ length: 65 }, (_, i) => i / 64), T_WORST, 1 - T_WORST];

  test('the radial error of a 90 degree piece is about 2.7e-4', () => {
    approx(bound(Math.PI / 2), 2.7253e-4, 1e-7);
  });

  const E = { cx: 100, cy: 80, rx: 60, ry: 30, phi: 30 };
  const rad = (deg) => deg * Math.PI / 180;
  const onEllipse = (theta) => {
    const c = Math.cos(rad(E.phi)), s = Math.sin(rad(E.phi));
    const x = E.rx * Math.cos(theta), y = E.ry * Math.sin(theta);
    return [E.cx + c * x - s * y, E.cy + s * x + c * y];
  };
  /** Position on the unit circle of the ellipse's own frame. */
  const toUnit = ([x, y]) => {
    const c = Math.cos(rad(E.phi)), s = Math.sin(rad(E.phi)), dx = x - E.cx, dy = y - E.cy;
    return [(c * dx + s * dy) / E.rx, (-s * dx + c * dy) / E.ry];
  };

  for (const [from, to] of [[10, 70], [0, 90], [-20, 115], [200, 470], [350, 150], [45, -300]]) {
    test(`an arc from ${from} to ${to} degrees lies on its ellipse within the bound`, () => {
      const sweep = to > from ? 1 : 0, large = Math.abs(to - from) > 180 ? 1 : 0;
      const [sx, sy] = onEllipse(rad(from)), [ex, ey] = onEllipse(rad(to));
      const [c] = fromPathData(`M${sx} ${sy} A${E.rx} ${E.ry} ${E.phi} ${large} ${sweep} ${ex} ${ey}`);
      const beziers = toBeziers(c), n = Math.ceil(Math.abs(to - from) / 90 - 1e-9);
      assert.equal(beziers.length, n, 'pieces of at most 90 degrees');
      const limit = bound(rad(Math.abs(to - from) / n));
      assert.ok(limit <= 2.73e-4);
      beziers.forEach((bez, j) => {
        let worst = 0;
        for (const t of samples) {
          const r = Math.hypot(...toUnit(evalBezier(bez, t))) - 1;
          assert.ok(r >= -1e-12 && r <= limit + 1e-12, `piece ${j}, t=${t}: radial error ${r} > ${limit}`);
          worst = Math.max(worst, r);
        }
        approx(worst, limit, 1e-12, 'the largest error is the known bound');
        approx(Math.hypot(...toUnit(evalBezier(bez, 0.5))), 1, 1e-12, 'the middle is on the ellipse');
        approx(bez[0], onEllipse(rad(from + (j * (to - from)) / n)), 1e-9);
      });
      approx(beziers[n - 1][3], [ex, ey], 0);
    });
  }

  test('radii too small are scaled up until the arc reaches the end point', () => {
    const [c] = fromPathData('M0 0 A1 1 0 0 1 100 0');
    const beziers = toBeziers(c);
    assert.equal(beziers.length, 2);
    approx(beziers[0][3], [50, -50], 1e-9);
    for (const bez of beziers) for (let t = 0; t <= 1; t += 0.125) {
      assert.ok(Math.abs(Math.hypot(...evalBezier(bez, t).map((v, i) => v - [50, 0][i])) / 50 - 1) <= 2.73e-4);
    }
  });

  test('an arc with rx or ry = 0 is a straight line', () => {
    approx(beziersOf('M0 0 A0 10 0 0 1 30 0'), [[line([0, 0], [30, 0])]], 1e-12);
    approx(beziersOf('M0 0 a10 0 0 1 1 0 30'), [[line([0, 0], [0, 30])]], 1e-12);
  });

  test('an arc to its own start point draws nothing', () => {
    approx(beziersOf('M0 0 A10 10 0 1 1 0 0 L30 0'), [[line([0, 0], [30, 0])]], 1e-12);
  });

  test('negative radii are taken as their absolute value', () => {
    approx(beziersOf('M0 50 A-50 -50 0 0 1 50 0'), beziersOf('M0 50 A50 50 0 0 1 50 0'), 0);
  });
});

describe('svgpath: export', () => {
  test('formatNumber prints fixed precision without trailing zeros, exponents or -0', () => {
    const table = [
      [0, 6, '0'], [-0, 6, '0'], [-1e-9, 6, '0'], [1e-7, 6, '0'], [1e-7, 8, '0.0000001'],
      [123.4560001, 3, '123.456'], [10, 6, '10'], [100, 0, '100'], [-3.14159, 2, '-3.14'],
      [2.5e-5, 6, '0.000025'], [1e21, 6, '1000000000000000000000'], [-1234567.125, 2, '-1234567.13'],
    ];
    for (const [x, p, s] of table) assert.equal(formatNumber(x, p), s, `formatNumber(${x}, ${p})`);
    assert.throws(() => formatNumber(NaN), RangeError);
  });

  test('toPathData writes absolute M, C and Z per curve', () => {
    const curves = fromPathData('M0 0 L30 0 L30 30 Z m5 5 q5 5 10 0');
    assert.equal(toPathData(curves),
      'M0 0 C10 0 20 0 30 0 C30 10 30 20 30 30 C20 20 10 10 0 0 Z M5 5 C8.333333 8.333333 11.666667 8.333333 15 5');
    assert.equal(toPathData(curves, { precision: 2 }).split(' ').at(-5), '8.33');
  });

  test('toPathData never prints an exponent or -0', () => {
    const curves = fromPathData('M-1e-9 1e-12 L-0.0000001 1e-30 L1e-7 -3e-8 A1e-3 1e-3 0 0 1 -1e-9 -1e-9');
    const d = toPathData(curves);
    assert.doesNotMatch(d, /e|-0(?![.\d])/);
    assert.match(d, /^M0 0 C/);
  });

  test('curves with fewer than two keys are skipped', () => {
    const one = { id: 'a', type: 'bezier', closed: true, keys: [{ p: [1, 1], in: [1, 1], out: [1, 1] }] };
    assert.equal(curveToPathData(one), '');
    assert.equal(toPathData([one, ...fromPathData('M0 0 L3 0')]), 'M0 0 C1 0 2 0 3 0');
  });

  test('other curve types are written through their exact Bezier form', () => {
    const hermite = { type: 'hermite', closed: false, keys: [{ p: [0, 0], in: [30, 0], out: [30, 0] }, { p: [30, 0], in: [30, 0], out: [30, 0] }] };
    assert.equal(curveToPathData(hermite), 'M0 0 C10 0 20 0 30 0');
  });

  const roundTrips = [
    'M10 10 L40 10 L40 40 Z',
    'm10 10 a25,25 0 1125,25',
    'M0 50 A50 50 0 1 0 100 50 A50 50 0 1 0 0 50 Z',
    'M0 0 C0 10 10 10 10 0 S20 -10 20 0 Q25 10 30 0 T40 0 t10 0',
    'M10 10 L20 10 L20 20 Z m5 5 l1 0 h3 v-4 z L3 3',
    'M100 80 A60 30 30 1 0 130 110 a10 20 -45 0 1 -20 10',
    'M0 0 C20 20 -20 20 0 0 Z',
    'M.5.5 1-2 1e-2-3',
  ];
  for (const d of roundTrips) {
    test(`round trip keeps the keys: ${d}`, () => {
      const first = fromPathData(d), again = fromPathData(toPathData(first));
      assert.deepEqual(again.map((c) => [c.closed, c.keys.length]), first.map((c) => [c.closed, c.keys.length]));
      const pick = (cs) => cs.map((c) => c.keys.map((k) => [k.p, k.in, k.out]));
      approx(pick(again), pick(first), 1e-6);
    });
  }
});

test('regression: absurd arc radii and coordinates give a line or an error, never NaN or nothing', () => {
  const flat = parsePathData('M0 0 A1 1e-200 0 0 1 10 0');
  assert.equal(flat.error, null);
  assert.deepEqual(flat.curves[0].keys.map((k) => k.p), [[0, 0], [10, 0]]);
  for (const d of ['M0 0 A1e200 1e200 0 0 1 10 0', 'M0 0 L1e308 0 L-1e308 0']) {
    const r = parsePathData(d);
    assert.match(r.error, /number out of range/);
    for (const c of r.curves) for (const k of c.keys) for (const v of [...k.p, ...k.in, ...k.out]) assert.ok(Number.isFinite(v));
  }
});
