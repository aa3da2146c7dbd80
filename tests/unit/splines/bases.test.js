// Every characteristic matrix derived here from its defining constraints, independently of
// src/splines/bases.js, then compared. Convention: [a b c d]^T = M · G, P(t) = a t^3 + b t^2 + c t + d;
// column k of M holds the coefficients (highest power first) of the weight of G_k.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { BASES, CURVE_TYPES, BASIS_OF_TYPE, changeOfBasis, coefficients, weights, invert, multiply } from '../../../src/splines/bases.js';
import { pointAt } from '../../../src/splines/evaluate.js';
import { approx, rng, makeCurve } from '../helpers.js';

// ---- a small independent toolkit: polynomials (lowest power first) and a linear solver ----
const polyMul = (p, q) => {
  const out = new Array(p.length + q.length - 1).fill(0);
  p.forEach((a, i) => q.forEach((b, j) => { out[i + j] += a * b; }));
  return out;
};
const polyPow = (p, k) => (k === 0 ? [1] : polyMul(p, polyPow(p, k - 1)));
const binom = (n, k) => (k === 0 ? 1 : (binom(n, k - 1) * (n - k + 1)) / k);
/** Coefficients of p (lowest first) padded to degree d, highest power first. */
const highFirst = (p, d) => Array.from({ length: d + 1 }, (_, r) => p[d - r] ?? 0);

/** Inverse of an n x n matrix given as rows, by Gaussian elimination with partial pivoting. */
function inverseOf(rows) {
  const n = rows.length;
  const a = rows.map((r, i) => [...r, ...rows.map((_, j) => (i === j ? 1 : 0))]);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r][c]) > Math.abs(a[p][c])) p = r;
    [a[c], a[p]] = [a[p], a[c]];
    const piv = a[c][c];
    a[c] = a[c].map((v) => v / piv);
    for (let r = 0; r < n; r++) if (r !== c) { const f = a[r][c]; a[r] = a[r].map((v, k) => v - f * a[c][k]); }
  }
  return a.map((r) => r.slice(n));
}
const matMul = (x, y) => x.map((row) => y[0].map((_, c) => row.reduce((s, v, k) => s + v * y[k][c], 0)));
const flat = (rows) => rows.flat();
const rowsOf = (m, n) => Array.from({ length: n }, (_, r) => m.slice(r * n, r * n + n));
const identity = (n) => Array.from({ length: n * n }, (_, i) => (i % (n + 1) === 0 ? 1 : 0));

// Rows of the constraint system C · [a b c d]^T: the value and the derivative of the cubic at t.
const value = (t) => [t ** 3, t ** 2, t, 1];
const slope = (t) => [3 * t ** 2, 2 * t, 1, 0];

/** Hermite: the cubic with P(0) = P0, P(1) = P1, P'(0) = R0, P'(1) = R1 is C^-1 · G. */
const hermiteDerived = inverseOf([value(0), value(1), slope(0), slope(1)]);

/** Bernstein polynomials of degree d, expanded: column k is C(d,k) t^k (1-t)^(d-k). */
function bernsteinMatrix(d) {
  const cols = Array.from({ length: d + 1 }, (_, k) => highFirst(polyMul([binom(d, k)], polyMul(polyPow([0, 1], k), polyPow([1, -1], d - k))), d));
  return Array.from({ length: d + 1 }, (_, r) => cols.map((col) => col[r]));
}

/** Uniform B-spline basis of degree p on the integer knots, by the Cox-de Boor recursion. */
function coxDeBoor(i, p, x) {
  if (p === 0) return x >= i && x < i + 1 ? 1 : 0;
  return ((x - i) / p) * coxDeBoor(i, p - 1, x) + ((i + p + 1 - x) / p) * coxDeBoor(i + 1, p - 1, x);
}
/** On the knot span [3, 4] the four cubic basis functions N_0..N_3 weight B0..B3. */
const bsplineWeight = (k, t) => coxDeBoor(k, 3, 3 + t);

/** B-spline matrix: for each control point, the cubic through its weight at four t of the span. */
function bsplineDerived() {
  const ts = [0, 1 / 4, 1 / 2, 3 / 4];
  const V = inverseOf(ts.map(value));
  const cols = [0, 1, 2, 3].map((k) => matMul(V, ts.map((t) => [bsplineWeight(k, t)])).map((r) => r[0]));
  return [0, 1, 2, 3].map((r) => cols.map((c) => c[r]));
}

/** Catmull-Rom: P(0) = B, P(1) = C, P'(0) = (C - A)/2, P'(1) = (D - B)/2, i.e. Hermite of T · G. */
const catmullRomT = [[0, 1, 0, 0], [0, 0, 1, 0], [-0.5, 0, 0.5, 0], [0, -0.5, 0, 0.5]];
const catmullRomDerived = matMul(hermiteDerived, catmullRomT);

describe('bases: each matrix follows from its defining constraints', () => {
  test('hermite: the cubic with P(0)=P0, P(1)=P1, P\'(0)=R0, P\'(1)=R1 is the inverse of the constraint system', () => {
    approx(BASES.hermite.matrix, flat(hermiteDerived), 1e-15, 'M_hermite');
    approx(BASES.hermite.matrix, [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0], 0, 'the notes\' printed matrix');
  });
  test('bezier: the columns are the Bernstein polynomials (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3 expanded', () => {
    approx(BASES.bezier.matrix, flat(bernsteinMatrix(3)), 0, 'M_bezier');
    approx(BASES.bezier.matrix, [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0], 0, 'the notes\' printed matrix');
  });
  test('bezier: repeated linear interpolation (de Casteljau, as in the notes) gives the same weights', () => {
    const lerp = (a, b, t) => a + (b - a) * t;
    for (const t of [0, 0.1, 0.25, 0.5, 0.8, 1]) {
      const unit = (k) => [0, 1, 2, 3].map((j) => (j === k ? 1 : 0));
      const w = [0, 1, 2, 3].map((k) => {
        const [A, B, C, D] = unit(k);
        const P = lerp(A, B, t), Q = lerp(B, C, t), R = lerp(C, D, t);
        return lerp(lerp(P, Q, t), lerp(Q, R, t), t);
      });
      approx(weights(BASES.bezier, t), w, 1e-15, `weights at t=${t}`);
    }
  });
  test('bspline: the weights are the uniform cubic B-spline basis of Cox-de Boor on a knot span', () => {
    for (let k = 0; k <= 100; k++) {
      const t = k / 100; // at t = 1 (knot 4) the neighbouring spans take over, continuously
      approx(weights(BASES.bspline, t), [0, 1, 2, 3].map((j) => bsplineWeight(j, t)), 1e-15, `weights at t=${t}`);
    }
    approx(BASES.bspline.matrix, flat(bsplineDerived()), 1e-14, 'M_bspline fitted through Cox-de Boor values');
    approx(BASES.bspline.matrix, [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0].map((v) => v / 6), 1e-16, 'M_bspline');
  });
  test('bspline: the basis is the box function convolved with itself four times', () => {
    // B(x) = (1/6) sum_k (-1)^k C(4,k) (x - k)_+^3, the closed form of box * box * box * box.
    const conv = (x) => [0, 1, 2, 3, 4].reduce((s, k) => s + (-1) ** k * binom(4, k) * Math.max(0, x - k) ** 3, 0) / 6;
    for (let k = 0; k <= 20; k++) {
      const t = k / 20;
      approx(weights(BASES.bspline, t), [conv(3 + t), conv(2 + t), conv(1 + t), conv(t)], 1e-13, `weights at t=${t}`);
    }
  });
  test('catmull-rom: P(0)=B, P(1)=C, P\'(0)=(C-A)/2, P\'(1)=(D-B)/2', () => {
    approx(BASES.catmullRom.matrix, flat(catmullRomDerived), 1e-15, 'M_catmullRom');
    approx(BASES.catmullRom.matrix, [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0], 0, 'the notes\' printed matrix');
  });
});

describe('bases: algebraic properties', () => {
  const all = Object.values(BASES);
  const pointBases = all.filter((b) => b.id !== 'hermite');
  test('row sums of M are [0,0,0,1] for the point bases (partition of unity)', () => {
    for (const b of pointBases) {
      const rows = rowsOf(b.matrix, b.size).map((r) => r.reduce((s, v) => s + v, 0));
      approx(rows, [...new Array(b.size - 1).fill(0), 1], 1e-15, `${b.id} row sums`);
    }
  });
  test('the weights of the point bases sum to 1 at every t', () => {
    const rand = rng(11);
    for (const b of pointBases) for (let k = 0; k < 50; k++) {
      const t = rand();
      approx(weights(b, t).reduce((s, v) => s + v, 0), 1, 1e-15, `${b.id} at t=${t}`);
    }
  });
  test('hermite: the position weights sum to 1 and the rate weights vanish at both ends', () => {
    for (const t of [0, 0.3, 0.5, 0.9, 1]) {
      const [w0, w1] = weights(BASES.hermite, t);
      approx(w0 + w1, 1, 1e-15, `t=${t}`);
    }
    approx(weights(BASES.hermite, 0), [1, 0, 0, 0], 0);
    approx(weights(BASES.hermite, 1), [0, 1, 0, 0], 0);
  });
  test('inverse · matrix = identity to 1e-15 for every basis', () => {
    for (const b of all) {
      approx(multiply(b.inverse, b.matrix, b.size), identity(b.size), 1e-15, `${b.id} M^-1 M`);
      approx(multiply(b.matrix, b.inverse, b.size), identity(b.size), 1e-15, `${b.id} M M^-1`);
    }
  });
  test('the stored inverse equals an independent inverse', () => {
    for (const b of all) approx(b.inverse, flat(inverseOf(rowsOf(b.matrix, b.size))), 1e-14, `${b.id} inverse`);
  });
  test('coefficients(M, g) evaluated by Horner equal the weighted sum of g', () => {
    const rand = rng(5);
    for (const b of all) for (let k = 0; k < 20; k++) {
      const g = Array.from({ length: b.size }, () => rand() * 200 - 100), t = rand();
      const c = coefficients(b, g);
      const horner = c.reduce((s, v) => s * t + v, 0);
      const sum = weights(b, t).reduce((s, w, i) => s + w * g[i], 0);
      approx(horner, sum, 1e-13, `${b.id}`);
    }
  });
  test('change of basis hermite -> bezier is B = P0 + R0/3, C = P1 - R1/3', () => {
    approx(changeOfBasis(BASES.hermite, BASES.bezier), [1, 0, 0, 0, 1, 0, 1 / 3, 0, 0, 1, 0, -1 / 3, 0, 1, 0, 0], 1e-16);
  });
  test('change of basis bspline -> bezier is [1 4 1 0; 0 4 2 0; 0 2 4 0; 0 1 4 1] / 6', () => {
    approx(changeOfBasis(BASES.bspline, BASES.bezier), [1, 4, 1, 0, 0, 4, 2, 0, 0, 2, 4, 0, 0, 1, 4, 1].map((v) => v / 6), 1e-16);
  });
  test('change of basis catmull-rom -> bezier is B + (C - A)/6 and C - (D - B)/6', () => {
    approx(changeOfBasis(BASES.catmullRom, BASES.bezier), [0, 1, 0, 0, -1 / 6, 1, 1 / 6, 0, 0, 1 / 6, 1, -1 / 6, 0, 0, 1, 0], 1e-16);
  });
  test('change of basis to itself is the identity, and A -> B -> A composes to it', () => {
    const cubic = [BASES.hermite, BASES.bezier, BASES.bspline, BASES.catmullRom];
    for (const a of cubic) {
      approx(changeOfBasis(a, a), identity(4), 1e-15, `${a.id} -> ${a.id}`);
      for (const b of cubic) approx(multiply(changeOfBasis(b, a), changeOfBasis(a, b)), identity(4), 1e-14, `${a.id} -> ${b.id} -> ${a.id}`);
    }
    assert.throws(() => changeOfBasis(BASES.bezier, { degree: 2, size: 3, inverse: identity(3) }), /same degree/);
  });
  test('invert reports a singular matrix and multiply is the matrix product', () => {
    assert.throws(() => invert([1, 2, 2, 4]), /singular/);
    approx(multiply([1, 2, 3, 4], [5, 6, 7, 8]), [19, 22, 43, 50], 0);
  });
});

describe('bases: metadata', () => {
  test('roles, interpolation and natural continuity of every basis (the cubic bases are all there are)', () => {
    assert.deepEqual(Object.keys(BASES), ['hermite', 'bezier', 'bspline', 'catmullRom']);
    const table = [
      ['hermite', ['P0', 'P1', 'R0', 'R1'], true, 'C1', ['C0', 'G1', 'C1']],
      ['bezier', ['A', 'B', 'C', 'D'], true, 'C1', ['C0', 'G1', 'C1', 'G2']],
      ['bspline', ['B0', 'B1', 'B2', 'B3'], false, 'C2', ['C0', 'C2']],
      ['catmullRom', ['A', 'B', 'C', 'D'], true, 'C1', ['C0', 'C1']],
    ];
    for (const [id, roles, interpolating, continuity, keyContinuity] of table) {
      const b = BASES[id];
      assert.deepEqual([...b.roles], roles, id);
      assert.equal(b.interpolating, interpolating, id);
      assert.equal(b.continuity, continuity, id);
      assert.deepEqual([...b.keyContinuity], keyContinuity, id);
      assert.equal(b.matrix.length, b.size * b.size, id);
      assert.ok(Object.isFrozen(b) && Object.isFrozen(b.matrix) && Object.isFrozen(b.inverse), `${id} is frozen`);
    }
  });
  test('curve types of the document map to their bases', () => {
    assert.deepEqual([...CURVE_TYPES], ['hermite', 'bezier', 'bspline', 'catmull-rom']);
    for (const type of CURVE_TYPES) assert.equal(BASIS_OF_TYPE[type].type, type);
  });
});

// Regression tests for the misprints of the class notes (seed-spline-notes.txt).
describe('bases: the notes\' misprints stay fixed', () => {
  test('notes misprint: the printed R0 polynomial t^3-3t^2+t is not the Hermite R0 basis t^3-2t^2+t', () => {
    const printed = (t) => t ** 3 - 3 * t ** 2 + t;
    // An R0 weight must vanish at t = 1 and have zero slope there; the printed one moves P(1).
    assert.equal(printed(1), -1);
    const column = rowsOf(BASES.hermite.matrix, 4).map((r) => r[2]);
    approx(column, [1, -2, 1, 0], 0, 'R0 column of M_hermite');
    approx(column, highFirst([0, 1, -2, 1], 3), 0, 't^3 - 2t^2 + t');
    for (const t of [0.25, 0.5, 0.75]) approx(weights(BASES.hermite, t)[2], t ** 3 - 2 * t ** 2 + t, 1e-16, `R0(${t})`);
    approx(weights(BASES.hermite, 1)[2], 0, 0, 'R0(1)');
  });
  test('notes misprint: the printed first B-spline row -3 3 -3 1 is wrong (it is -1 3 -3 1)', () => {
    const printed = [-3, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0].map((v) => v / 6);
    const sumAt = (m, t) => weights({ size: 4, matrix: m }, t).reduce((s, v) => s + v, 0);
    approx(sumAt(printed, 1), 4 / 6, 1e-15, 'printed weights at t = 1 do not sum to 1');
    approx(sumAt(BASES.bspline.matrix, 1), 1, 1e-15);
    approx(rowsOf(BASES.bspline.matrix, 4)[0].map((v) => 6 * v), [-1, 3, -3, 1], 1e-14);
    assert.notDeepEqual(rowsOf(flat(bsplineDerived()), 4)[0].map((v) => Math.round(6 * v)), [-3, 3, -3, 1]);
  });
  test('notes misprint: the regrouped Bezier polynomial ends in "+ D"; its constant term is A', () => {
    approx(rowsOf(BASES.bezier.matrix, 4)[3], [1, 0, 0, 0], 0, 'd = A');
    const curve = makeCurve('bezier', [{ p: [1, 1], in: [1, 1], out: [2, 3], continuity: 'C1' }, { p: [7, 1], in: [5, 3], out: [7, 1], continuity: 'C1' }]);
    approx(pointAt(curve, 0), [1, 1], 0, 'P(0) = A');
  });
  test('notes misprint: the sample catmullRom code reads K[n+1] at t = 1 and yields NaN; pointAt gives the last key', () => {
    // The notes' code, verbatim but for Math.*: scalar keys, n segments, i = floor(n t).
    const { floor, max, min } = Math;
    const catmullRom = (K, t) => {
      const n = K.length - 1, i = floor(n * t), f = (n * t) % 1;
      const A = K[max(0, i - 1)], B = K[i], C = K[i + 1], D = K[min(n, i + 2)];
      return ((((-A + 3 * B - 3 * C + D) * f + (2 * A - 5 * B + 4 * C - D)) * f + (-A + C)) * f + 2 * B) / 2;
    };
    const K = [0, 3, -1, 4, 2];
    const curve = makeCurve('catmull-rom', K.map((x) => ({ p: [x, 0], continuity: 'C1' })));
    // Below t = 1 the notes' code and pointAt agree (the end conditions are the same) ...
    for (let k = 0; k < 40; k++) approx(pointAt(curve, k / 40)[0], catmullRom(K, k / 40), 1e-14, `t=${k / 40}`);
    // ... at t = 1 the notes read C = K[n + 1], which does not exist.
    assert.ok(Number.isNaN(catmullRom(K, 1)), 'the notes\' code is NaN at t = 1');
    assert.deepEqual(pointAt(curve, 1), [2, 0], 'pointAt(curve, 1) is the last key');
  });
});
