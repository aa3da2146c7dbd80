// Arc length. s is distance along the curve; u is the global parameter; t is local to a segment.
// The speed |P'(t)| of a cubic is the square root of a quartic: smooth, except near cusps where it
// touches zero. Each segment is integrated by adaptive Gauss-Kronrod (7, 15) with the QUADPACK
// error heuristic, so smooth segments take 15 evaluations. A cusp (speed 0) is a kink, and a
// near-cusp a sharp valley, that the nodes of one rule can straddle unseen, fooling its error
// estimate: so each segment is first split at the local minima of its speed.
import { compile, coefficientsOf, locate, derived } from './segments.js';
import { quadraticRoots01 } from './bounds.js';
/** @import { Curve, Point } from './types.js' */

const XK = [0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440,
  0.586087235467691130, 0.405845151377397167, 0.207784955007898468, 0];
const WK = [0.022935322010529225, 0.063092092629978553, 0.104790010322250184, 0.140653259715525919,
  0.169004726639267903, 0.190350578064785410, 0.204432940075298892, 0.209482141084727828];
const WG = [0.129484966168869693, 0.279705391489276668, 0.381830050505118945, 0.417959183673469388];

const REL_TOL = 1e-13;
const MAX_DEPTH = 40;

function speed(coef, o, t) {
  const dx = (3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2];
  const dy = (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6];
  return Math.sqrt(dx * dx + dy * dy);
}

// Integral of the speed of the segment at coef[o..] over [t0, t1], to `tol` absolute. Adaptive:
// an interval whose Kronrod estimate is not good enough is halved, each half getting half the
// tolerance. Iterative with the derivative's coefficients in locals: this is the hot loop.
function integrate(coef, o, t0, t1, tol) {
  const ax = 3 * coef[o], bx = 2 * coef[o + 1], cx = coef[o + 2];
  const ay = 3 * coef[o + 4], by = 2 * coef[o + 5], cy = coef[o + 6];
  // The whole interval first, without the stack: a rough tolerance is usually met at once.
  const whole = kronrod(ax, bx, cx, ay, by, cy, t0, t1, tol);
  if (whole === whole) return whole;
  let total = 0;
  const h = 0.5 * (t1 - t0), c = t0 + h;
  const stack = [c, t1, tol / 2, 1, t0, c, tol / 2, 1];
  while (stack.length) {
    const depth = stack.pop(), tl = stack.pop(), hi = stack.pop(), lo = stack.pop();
    // At the depth limit the estimate is taken whatever its error.
    const k = kronrod(ax, bx, cx, ay, by, cy, lo, hi, depth >= MAX_DEPTH ? Infinity : tl);
    if (k === k || depth >= MAX_DEPTH) { total += k; continue; }
    const m = lo + 0.5 * (hi - lo);
    stack.push(m, hi, tl / 2, depth + 1, lo, m, tl / 2, depth + 1);
  }
  return total;
}

// One Gauss-Kronrod (7, 15) estimate over [lo, hi] of the speed with derivative coefficients
// (ax t + bx) t + cx, (ay t + by) t + cy: the integral if its error estimate is within tl (or the
// interval is below rounding), else NaN.
function kronrod(ax, bx, cx, ay, by, cy, lo, hi, tl) {
  const h = 0.5 * (hi - lo), c = lo + h;
  let dx = (ax * c + bx) * c + cx, dy = (ay * c + by) * c + cy;
  const fc = Math.sqrt(dx * dx + dy * dy);
  let k = WK[7] * fc, g = WG[3] * fc;
  for (let j = 0; j < 7; j++) {
    const tm = c - h * XK[j], tp = c + h * XK[j];
    dx = (ax * tm + bx) * tm + cx; dy = (ay * tm + by) * tm + cy;
    let f = Math.sqrt(dx * dx + dy * dy);
    dx = (ax * tp + bx) * tp + cx; dy = (ay * tp + by) * tp + cy;
    f += Math.sqrt(dx * dx + dy * dy);
    k += WK[j] * f;
    if (j & 1) g += WG[j >> 1] * f;
  }
  k *= h; g *= h;
  const diff = Math.abs(k - g);
  // QUADPACK: the Kronrod result is far better than |K - G|; (200 |K-G| / |K|)^1.5 estimates it.
  // That estimate falls below |K - G| itself when the two agree closely, which near a cusp can be
  // chance (both off by 1e-9 relative): so the estimate is never taken below |K - G|.
  let err = diff;
  if (k > 0) { const r = Math.min(1, 200 * diff / k); err = Math.max(diff, k * r * Math.sqrt(r)); }
  return err <= tl || h < 1e-15 ? k : NaN;
}

// A scale for the tolerance of one segment: the mean speed at t = 0, 1/2 and 1.
function segmentScale(coef, o) {
  return (speed(coef, o, 0) + speed(coef, o, 0.5) + speed(coef, o, 1)) / 3 + 1e-300;
}

// Local minima of the speed inside (t0, t1): where g = P' · P'' (a cubic, half the derivative of
// |P'|^2) turns from - to +. g is monotone between the roots of g'; each bracket is refined by
// safeguarded Newton.
function speedMinima(coef, o, t0, t1) {
  return speedMinimaOf(coef[o], coef[o + 1], coef[o + 2], coef[o + 4], coef[o + 5], coef[o + 6], t0, t1, 1e-14);
}

// The same from the cubic's coefficients (t^3, t^2, t of x, then of y), Newton to `stepTol`.
function speedMinimaOf(ax, bx, cx, ay, by, cy, t0, t1, stepTol) {
  const g3 = 18 * (ax * ax + ay * ay), g2 = 18 * (ax * bx + ay * by);
  const g1 = 4 * (bx * bx + by * by) + 6 * (ax * cx + ay * cy), g0 = 2 * (bx * cx + by * cy);
  const out = [];
  // Brackets between t0, the roots of g' inside (t0, t1) in order, and t1.
  const roots = quadraticRoots01(3 * g3, 2 * g2, g1);
  let r0 = roots.length > 0 ? roots[0] : NaN, r1 = roots.length > 1 ? roots[1] : NaN;
  if (r1 < r0) { const x = r0; r0 = r1; r1 = x; }
  let a = t0;
  for (const cut of [r0, r1, t1]) {
    if (!(cut > a && cut <= t1)) continue;
    let lo = a, hi = cut;
    a = cut;
    if (!(((g3 * lo + g2) * lo + g1) * lo + g0 < 0 && ((g3 * hi + g2) * hi + g1) * hi + g0 > 0)) continue;
    let t = 0.5 * (lo + hi);
    for (let iter = 0; iter < 100; iter++) {
      const v = ((g3 * t + g2) * t + g1) * t + g0;
      if (v < 0) lo = t; else if (v > 0) hi = t; else break;
      const d = (3 * g3 * t + 2 * g2) * t + g1;
      let next = d > 0 ? t - v / d : NaN;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const step = Math.abs(next - t);
      t = next;
      if (step < stepTol) break;
    }
    out.push(t);
  }
  return out;
}

// Integral of the speed over [t0, t1], split at the speed's minima, to `tol` absolute.
function piecewise(coef, o, t0, t1, tol) {
  if (!(t1 > t0)) return 0;
  let total = 0, a = t0;
  const minima = speedMinima(coef, o, t0, t1);
  for (let k = 0; k <= minima.length; k++) {
    const b = k < minima.length ? minima[k] : t1;
    total += integrate(coef, o, a, b, tol * (b - a) / (t1 - t0));
    a = b;
  }
  return total;
}

/**
 * Length of segment i over local [t0, t1].
 * @param {Curve} curve
 * @param {number} i
 * @param {number} [t0]
 * @param {number} [t1]
 * @returns {number}
 */
export function segmentLength(curve, i, t0 = 0, t1 = 1) {
  const { coef } = compile(curve);
  const o = 8 * i;
  return piecewise(coef, o, t0, t1, REL_TOL * segmentScale(coef, o) * (t1 - t0));
}

/**
 * Total arc length of the curve. By default exact to about 1e-13 of each segment's size (the
 * tested promise is 1e-10 relative, even near cusps); `tolerance` trades accuracy for speed when
 * a rough length will do (e.g. 1e-6 for level of detail). From 1e-3 on, the length is one
 * 6-point Gauss-Legendre rule on each piece between the speed's minima, without error control:
 * its largest relative error over 1,000 random and 1,000 near-cusp segments is 6.9e-4 and 4.9e-4
 * (bench/core.bench.js measures it every run; bezier-js's 24-point rule: 2.5e-3 and 3.7e-3).
 * @param {Curve} curve
 * @param {{ tolerance?: number }} [options]
 * @returns {number}
 */
export function length(curve, { tolerance = REL_TOL } = {}) {
  if (tolerance >= ROUGH) return roughLength(curve);
  // coefficientsOf: a one-off question about a small Bezier curve does not cache its coefficients.
  const { count, coef } = coefficientsOf(curve);
  let total = 0;
  for (let i = 0; i < count; i++) {
    const o = 8 * i;
    total += piecewise(coef, o, 0, 1, tolerance * segmentScale(coef, o));
  }
  return total;
}

const ROUGH = 1e-3;
// The 6-point Gauss-Legendre rule on [0, 1]: nodes (1 -+ x) / 2 and weights w / 2 of the rule on [-1, 1].
const GL6_X = [0.9324695142031521, 0.6612093864662645, 0.2386191860831969];
const GL6_HW = [0.1713244923791704, 0.3607615730481386, 0.4679139345726910];
// (Marked pure so that a bundle without the rough length, the player's, leaves them out.)
const GL6_T = /* @__PURE__ */ Float64Array.from([...GL6_X.map((x) => 0.5 * (1 - x)), ...GL6_X.map((x) => 0.5 * (1 + x))]);
const GL6_W = /* @__PURE__ */ Float64Array.from([...GL6_HW, ...GL6_HW].map((w) => 0.5 * w));

// The rough length: Bezier and Hermite segments straight from their keys (no coefficients are
// compiled or cached for a one-off question), the others from the compiled form.
function roughLength(curve) {
  const keys = curve.keys, n = keys.length, type = curve.type;
  if (type !== 'bezier' && type !== 'hermite') {
    const { count, coef } = compile(curve);
    let total = 0;
    for (let i = 0; i < count; i++) {
      const o = 8 * i;
      total += roughSegment(coef[o], coef[o + 1], coef[o + 2], coef[o + 4], coef[o + 5], coef[o + 6]);
    }
    return total;
  }
  const count = n < 2 ? 0 : curve.closed ? n : n - 1;
  let total = 0;
  for (let i = 0; i < count; i++) {
    const ka = keys[i], kb = keys[i + 1 === n ? 0 : i + 1];
    let ax, bx, cx, ay, by, cy;
    if (type === 'bezier') {
      const A = ka.p, B = ka.out, C = kb.in, D = kb.p;
      ax = -A[0] + 3 * B[0] - 3 * C[0] + D[0]; bx = 3 * A[0] - 6 * B[0] + 3 * C[0]; cx = 3 * (B[0] - A[0]);
      ay = -A[1] + 3 * B[1] - 3 * C[1] + D[1]; by = 3 * A[1] - 6 * B[1] + 3 * C[1]; cy = 3 * (B[1] - A[1]);
    } else {
      const P0 = ka.p, P1 = kb.p, R0 = ka.out, R1 = kb.in;
      ax = 2 * P0[0] - 2 * P1[0] + R0[0] + R1[0]; bx = -3 * P0[0] + 3 * P1[0] - 2 * R0[0] - R1[0]; cx = R0[0];
      ay = 2 * P0[1] - 2 * P1[1] + R0[1] + R1[1]; by = -3 * P0[1] + 3 * P1[1] - 2 * R0[1] - R1[1]; cy = R0[1];
    }
    total += roughSegment(ax, bx, cx, ay, by, cy);
  }
  return total;
}

// One segment, from its cubic's coefficients: three pieces, each by 6-point Gauss-Legendre, cut
// at the speed's minima inside (0, 1). The speed is sqrt(q) with q = |P'|^2 a quartic; its minima
// are where g = q' / 2 (a cubic with g3 >= 0) rises through 0. With r0 <= r1 the roots of g', g
// rises and is concave before r0, falls between, and rises and is convex after r1 (no real roots:
// r0 = r1 = the inflection point). So a minimum can only lie in [0, min(r0, 1)] (g(0) < 0 < g there)
// or in [max(r1, 0), 1] (g < 0 there < g(1)), and there Halley's iteration from 0 (resp. 1)
// converges fast without leaving the bracket. A root at e = s (the inflection point) is taken by the
// first bracket. A cut off by 1e-3 would cost little (errors on the bench's segments within 10% of
// those of an exact cut).
function roughSegment(ax, bx, cx, ay, by, cy) {
  const g3 = 18 * (ax * ax + ay * ay), g2 = 18 * (ax * bx + ay * by);
  const g1 = 4 * (bx * bx + by * by) + 6 * (ax * cx + ay * cy), g0 = 2 * (bx * cx + by * cy);
  // Roots of g' = qa t^2 + qb t + g1; with none, sq = 0 gives the inflection point twice. The plain
  // formula's cancellation (qa tiny against qb) only moves a bracket's end: g' has the sign it
  // needs there to rounding. With qa = 0 (g linear) any r0 = r1 serves. Branch-free on purpose:
  // the shapes of random segments make every test here a coin toss for the branch predictor.
  const qa = 3 * g3, qb = 2 * g2, disc = qb * qb - 4 * qa * g1;
  const sq = Math.sqrt(0.5 * (disc + Math.abs(disc))), inv = g3 > 0 ? 0.5 / qa : 0;
  const r0 = g3 > 0 ? (-qb - sq) * inv : 0.5, r1 = g3 > 0 ? (sq - qb) * inv : 0.5;
  const e = r0 < 1 ? r0 : 1, s = r1 > 0 ? r1 : 0, g01 = g3 + g2 + g1 + g0;
  const ge = ((g3 * e + g2) * e + g1) * e + g0, gs = ((g3 * s + g2) * s + g1) * s + g0;
  const has0 = +(r0 > 0) & +(g0 < 0) & +(ge >= 0), has1 = +(r1 < 1) & +(g01 > 0) & +(gs < 0); // 0 or 1
  // Both iterations side by side (independent: their latencies overlap), until the steps of those
  // with a root to find are below 1e-2 (convergence is cubic: the cut is then good to about 1e-6).
  // Usually two or three steps; a root at or near g's inflection point takes a few more.
  let u = 0, w = 1;
  for (let k = 0; k < 16; k++) {
    const v = ((g3 * u + g2) * u + g1) * u + g0, d = (qa * u + qb) * u + g1, dd = 2 * qa * u + qb;
    const V = ((g3 * w + g2) * w + g1) * w + g0, D = (qa * w + qb) * w + g1, DD = 2 * qa * w + qb;
    const du = 2 * v * d / (2 * d * d - v * dd), dw = 2 * V * D / (2 * D * D - V * DD);
    u -= du; w -= dw;
    if (!(has0 * Math.abs(du) >= 1e-2) && !(has1 * Math.abs(dw) >= 1e-2)) break;
  }
  u = u > 0 ? (u < e ? u : e) : 0; // also NaN (0 / 0 at an exact root) to the bracket's end
  w = w < 1 ? (w > s ? w : s) : 1;
  const dax = 3 * ax, dbx = 2 * bx, day = 3 * ay, dby = 2 * by;
  if (has0 & has1) {
    return gl6(dax, dbx, cx, day, dby, cy, 0, u) + gl6(dax, dbx, cx, day, dby, cy, u, w) +
      gl6(dax, dbx, cx, day, dby, cy, w, 1);
  }
  if (!(has0 | has1)) return gl6(dax, dbx, cx, day, dby, cy, 0, 1);
  const m = has0 ? u : w;
  return gl6(dax, dbx, cx, day, dby, cy, 0, m) + gl6(dax, dbx, cx, day, dby, cy, m, 1);
}

// 6-point Gauss-Legendre of the speed over [a, b], the derivative (dax t + dbx) t + cx, ....
function gl6(dax, dbx, cx, day, dby, cy, a, b) {
  const h = b - a;
  let sum = 0;
  for (let j = 0; j < 6; j++) {
    const t = a + h * GL6_T[j];
    const dx = (dax * t + dbx) * t + cx, dy = (day * t + dby) * t + cy;
    sum += GL6_W[j] * Math.sqrt(dx * dx + dy * dy);
  }
  return h * sum;
}

/**
 * Cumulative length at the end of each segment: table[i] = length of segments 0..i-1.
 * @param {Curve} curve
 * @returns {Float64Array}
 */
export function lengthTable(curve) {
  const record = derived(curve);
  let table = record.lengths;
  if (table) return table;
  const { count } = compile(curve);
  table = new Float64Array(count + 1);
  for (let i = 0; i < count; i++) table[i + 1] = table[i] + segmentLength(curve, i);
  record.lengths = table;
  return table;
}

/**
 * The global parameter u at which the arc length from the start equals s (clamped to [0, L]).
 * @param {Curve} curve
 * @param {number} s
 * @returns {number}
 */
export function uAtLength(curve, s) {
  const { count, coef } = compile(curve);
  if (count === 0) return 0;
  const table = lengthTable(curve);
  const total = table[count];
  if (!(s > 0)) return 0;
  if (s >= total) return 1;
  let lo = 0, hi = count; // find i with table[i] <= s < table[i+1]
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (table[mid] <= s) lo = mid; else hi = mid; }
  const i = lo, o = 8 * i, target = s - table[i], segLen = table[i + 1] - table[i];
  if (segLen <= 0) return i / count;
  // Safeguarded Newton on F(t) = length(0, t) - target, F' = speed.
  let a = 0, b = 1, t = target / segLen, Ft = segmentLength(curve, i, 0, t) - target;
  for (let iter = 0; iter < 60; iter++) {
    if (Ft > 0) b = t; else a = t;
    const v = speed(coef, o, t);
    let next = v > 0 ? t - Ft / v : NaN;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const step = next - t;
    Ft += next > t ? segmentLength(curve, i, t, next) : -segmentLength(curve, i, next, t);
    t = next;
    if (Math.abs(step) < 1e-15 || Math.abs(Ft) <= 1e-13 * total) break;
  }
  return (i + t) / count;
}

/**
 * The point at arc length s from the start.
 * @param {Curve} curve
 * @param {number} s
 * @returns {Point}
 */
export function pointAtLength(curve, s) {
  const { count, coef, first } = compile(curve);
  if (count === 0) return [first[0], first[1]];
  const [i, t] = locate(count, uAtLength(curve, s));
  const o = 8 * i;
  return [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3],
    ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
}
