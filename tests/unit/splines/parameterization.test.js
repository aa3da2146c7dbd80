// Catmull-Rom parameterizations (issue 16, section 2) against their definition: Barry and
// Goldman's pyramid, evaluated here directly from the keys and knots spaced by |P_i+1 - P_i|^alpha
// (the end or corner rule: the missing neighbour is the key itself, one segment's interval away),
// compared with the compiled curve, its Bezier form and every question asked of it; uniform is
// the notes' matrix; centripetal makes no cusp and no loop where uniform does (Yuksel, Schaefer
// and Keyser 2011).
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  compile, pointAt, toBeziers, structure, convert, length, bounds, nearest, insertKey,
  curveToPathData, fromPathData, transformCurve,
} from '../../../src/splines/index.js';
import { segmentBasis } from '../../../src/splines/segments.js';
import { approx, rng, between, bernstein } from '../helpers.js';

const lerp = (a, b, t0, t1, t) => [((t1 - t) * a[0] + (t - t0) * b[0]) / (t1 - t0), ((t1 - t) * a[1] + (t - t0) * b[1]) / (t1 - t0)];
// The pyramid over knots k0 < k1 < k2 < k3 at a knot value t in [k1, k2].
function pyramid([P0, P1, P2, P3], [k0, k1, k2, k3], t) {
  const A1 = lerp(P0, P1, k0, k1, t), A2 = lerp(P1, P2, k1, k2, t), A3 = lerp(P2, P3, k2, k3, t);
  const B1 = lerp(A1, A2, k0, k2, t), B2 = lerp(A2, A3, k1, k3, t);
  return lerp(B1, B2, k1, k2, t);
}
const ALPHA = { uniform: 0, centripetal: 0.5, chordal: 1 };
const dist = (a, b) => Math.hypot(b[0] - a[0], b[1] - a[1]);
// Segment i of a curve by the definition: its four keys (the key itself where a neighbour is
// missing: an open end or a C0 key) and its knots.
function definition(curve, i) {
  const keys = curve.keys, n = keys.length, closed = curve.closed;
  const end = (j) => keys[j].continuity === 'C0' || (!closed && (j === 0 || j === n - 1));
  const b = i, c = (i + 1) % n;
  const P = [end(b) ? keys[b].p : keys[(b - 1 + n) % n].p, keys[b].p, keys[c].p, end(c) ? keys[c].p : keys[(c + 1) % n].p];
  const a = ALPHA[curve.parameterization ?? 'uniform'];
  const d1 = dist(P[1], P[2]) ** a;
  const d0 = end(b) ? d1 : dist(P[0], P[1]) ** a, d2 = end(c) ? d1 : dist(P[2], P[3]) ** a;
  return { P, knots: [0, d0, d0 + d1, d0 + d1 + d2] };
}
const at = (def, s) => pyramid(def.P, def.knots, def.knots[1] + s * (def.knots[2] - def.knots[1]));

function randomCurve(rand, parameterization, { closed = false, n = 3 + Math.floor(rand() * 6), corners = true } = {}) {
  const keys = Array.from({ length: n }, () => ({ p: [between(rand, -100, 100), between(rand, -100, 100)], continuity: corners && rand() < 0.2 ? 'C0' : 'C1' }));
  return { id: 'c', name: 'c', type: 'catmull-rom', closed, keys, parameterization };
}
const segPoint = (coef, i, t) => {
  const o = 8 * i;
  return [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
};

describe('parameterization: centripetal and chordal are Barry and Goldman\'s pyramid', () => {
  for (const par of ['centripetal', 'chordal']) {
    test(`${par}: the compiled segments equal the pyramid over knots |P_i+1 - P_i|^alpha to 1e-12, open and closed, with corners`, () => {
      const rand = rng(par === 'chordal' ? 31 : 17);
      for (let trial = 0; trial < 60; trial++) {
        const curve = randomCurve(rand, par, { closed: trial % 3 === 0 });
        const { count, coef } = compile(curve);
        for (let i = 0; i < count; i++) {
          const def = definition(curve, i);
          for (let q = 0; q <= 16; q++) {
            const s = q / 16;
            approx(segPoint(coef, i, s), at(def, s), 1e-12, `trial ${trial} segment ${i} s ${s}`);
          }
        }
      }
    });
    test(`${par}: the Bezier form is the same cubic (every renderer and export draws it), ends exactly the keys`, () => {
      const rand = rng(5);
      for (let trial = 0; trial < 30; trial++) {
        const curve = randomCurve(rand, par, { closed: trial % 2 === 0 });
        toBeziers(curve).forEach((bz, i) => {
          const def = definition(curve, i);
          assert.deepEqual(bz[0], def.P[1]);
          assert.deepEqual(bz[3], def.P[2]);
          for (let q = 0; q <= 8; q++) approx(bernstein(bz, q / 8), at(def, q / 8), 1e-12, `segment ${i}`);
        });
      }
    });
  }
  test('the per-segment matrix (the Math panel\'s) times G gives the compiled coefficients', () => {
    const rand = rng(8);
    const curve = randomCurve(rand, 'centripetal', { n: 7 });
    const { coef } = compile(curve), st = structure(curve);
    for (let i = 0; i < st.count; i++) {
      const b = segmentBasis(curve, i), G = [0, 1, 2, 3].map((l) => curve.keys[st.refs[4 * i + l]].p);
      assert.match(b.label, /centripetal/);
      for (let r = 0; r < 4; r++) for (let k = 0; k < 2; k++) {
        const v = b.matrix.slice(4 * r, 4 * r + 4).reduce((s, m, l) => s + m * G[l][k], 0);
        approx(v, coef[8 * i + 4 * k + r], 1e-12, `segment ${i} row ${r}`);
      }
    }
  });
});

describe('parameterization: uniform is the notes\' matrix', () => {
  const NOTES = [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0];
  test('uniform (and absent) compile to M_catmullRom · G exactly, and to the uniform pyramid to 1e-12', () => {
    const rand = rng(3);
    for (let trial = 0; trial < 20; trial++) {
      const curve = randomCurve(rand, undefined, { closed: trial % 2 === 1 });
      const a = compile(curve).coef, b = compile({ ...curve, parameterization: 'uniform' }).coef;
      assert.deepEqual(Array.from(b), Array.from(a));
      const st = structure(curve);
      for (let i = 0; i < st.count; i++) {
        const G = [0, 1, 2, 3].map((l) => curve.keys[st.refs[4 * i + l]].p);
        for (let r = 0; r < 4; r++) for (let k = 0; k < 2; k++) {
          const v = NOTES.slice(4 * r, 4 * r + 4).reduce((s, m, l) => s + m * G[l][k], 0);
          assert.equal(a[8 * i + 4 * k + r], v, `segment ${i} row ${r}`);
        }
        const def = definition(curve, i);
        for (let q = 0; q <= 8; q++) approx(segPoint(a, i, q / 8), at(def, q / 8), 1e-12);
      }
      assert.equal(segmentBasis(curve, 0).matrix, st.basis.matrix);
    }
  });
});

describe('parameterization: centripetal makes no cusp and no loop (Yuksel, Schaefer and Keyser)', () => {
  // Uniform: P0 = (a, 1), P1 = (0, 0), P2 = (1, 0), P3 = (1 - a, 1) has dP/dt = 0 at t = 1/2 for
  // a = -5 (x' = 3/2 - (1 - a)/4, y' = 0 by symmetry): a cusp; for a = -7 it loops through itself.
  const curveOf = (a, parameterization) => ({ type: 'catmull-rom', closed: false, parameterization,
    keys: [[a, 1], [0, 0], [1, 0], [1 - a, 1]].map((p) => ({ p, continuity: 'C1' })) });
  const speed = (coef, o, t) => Math.hypot((3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2], (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6]);
  const minSpeed = (curve) => { const { coef } = compile(curve); let m = Infinity; for (let q = 0; q <= 4000; q++) m = Math.min(m, speed(coef, 8, q / 4000)); return m; };
  function selfCrossing(curve) {
    const { coef } = compile(curve), N = 400, pts = Array.from({ length: N + 1 }, (_, q) => segPoint(coef, 1, q / N));
    const side = (a, b, c) => (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    for (let i = 0; i < N; i++) for (let j = i + 2; j < N; j++) {
      const [a, b, c, d] = [pts[i], pts[i + 1], pts[j], pts[j + 1]];
      if (side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0) return true;
    }
    return false;
  }
  test('the cusp and the loop of the uniform curve: centripetal keeps moving and does not cross itself', () => {
    approx(speed(compile(curveOf(-5, 'uniform')).coef, 8, 0.5), 0, 1e-12, 'uniform cusp');
    assert.ok(selfCrossing(curveOf(-7, 'uniform')), 'the uniform curve loops');
    for (const a of [-5, -7, -12]) {
      assert.ok(minSpeed(curveOf(a, 'centripetal')) > 0.05, `centripetal speed, a = ${a}`);
      assert.ok(!selfCrossing(curveOf(a, 'centripetal')), `centripetal loop, a = ${a}`);
    }
  });
  test('random keys: uniform segments loop now and then, centripetal ones never', () => {
    const rand = rng(77);
    let uniformLoops = 0;
    for (let trial = 0; trial < 600; trial++) {
      const keys = Array.from({ length: 4 }, () => ({ p: [between(rand, 0, 10), between(rand, 0, 10)], continuity: 'C1' }));
      const c = { type: 'catmull-rom', closed: false, keys };
      if (selfCrossing(c)) uniformLoops++;
      const cc = { ...c, parameterization: 'centripetal' };
      assert.ok(!selfCrossing(cc), `trial ${trial}: centripetal crosses itself`);
      assert.ok(minSpeed(cc) > 0, `trial ${trial}: centripetal stops`);
    }
    assert.ok(uniformLoops > 0, 'the cases include loops of the uniform curve');
  });
});

describe('parameterization: every question sees the same curve', () => {
  const rand = rng(12);
  const curve = randomCurve(rand, 'centripetal', { n: 6, corners: false });
  const uniform = { ...curve, parameterization: undefined };
  test('it is a different shape from the uniform curve with the same keys', () => {
    let most = 0;
    for (let q = 0; q <= 50; q++) most = Math.max(most, dist(pointAt(curve, q / 50), pointAt(uniform, q / 50)));
    assert.ok(most > 0.5, `differs by ${most}`);
  });
  test('SVG path data, length, bounds and nearest are of its Bezier form', () => {
    const pieces = toBeziers(curve);
    const read = toBeziers(fromPathData(curveToPathData(curve, { precision: 9 }))[0]);
    approx(read, pieces, 1e-9, 'path data read back');
    approx(length(curve), length({ type: 'bezier', closed: false, keys: bezierKeys(pieces) }), 1e-9);
    const box = (b) => [...b.min, ...b.max];
    approx(box(bounds(curve)), box(bounds({ type: 'bezier', closed: false, keys: bezierKeys(pieces) })), 1e-12);
    const q = [10, 20], r = nearest(curve, q);
    approx(r.point, pointAt(curve, r.u), 1e-12);
    for (let k = 0; k <= 400; k++) assert.ok(dist(q, pointAt(curve, k / 400)) >= r.distance - 1e-9);
  });
  test('a similarity (turn, scale, move) maps it exactly; converting to Bezier and back restores its keys and parameterization', () => {
    const m = [0.6 * 2, 0.8 * 2, -0.8 * 2, 0.6 * 2, 5, -7];
    const moved = transformCurve(curve, m);
    for (let q = 0; q <= 20; q++) {
      const p = pointAt(curve, q / 20);
      approx(pointAt(moved, q / 20), [m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]], 1e-11);
    }
    const bz = convert(curve, 'bezier');
    assert.equal(bz.exact, true);
    assert.equal(bz.curve.parameterization, undefined);
    const back = convert(bz.curve, 'catmull-rom');
    assert.equal(back.curve.keys, curve.keys);
    assert.equal(back.curve.parameterization, 'centripetal');
  });
  test('inserting a key keeps the parameterization and the new key lies near the old curve', () => {
    const r = insertKey(curve, 0.45);
    assert.equal(r.curve.parameterization, 'centripetal');
    assert.equal(r.curve.keys.length, curve.keys.length + 1);
    assert.ok(r.deviation < 0.05 * 200, `deviation ${r.deviation}`);
  });
});

function bezierKeys(pieces) {
  const keys = pieces.map((b, j) => ({ p: b[0], in: j ? pieces[j - 1][2] : b[0], out: b[1], continuity: 'C0' }));
  const last = pieces[pieces.length - 1];
  keys.push({ p: last[3], in: last[2], out: last[3], continuity: 'C0' });
  return keys;
}
