// Curvature along a curve, its comb and its inflection points (issue 16). For a parametric curve
// B(t) the signed curvature is
//   kappa = cross(B', B'') / |B'|^3,   cross(a, b) = a.x b.y - a.y b.x,
// positive where the curve turns toward its left normal n = (-B'.y, B'.x) / |B'| (the centre of
// curvature is B + n / kappa). It does not depend on the parameter, so the same formula serves a
// curve (in its t) and a node's motion path (in time).
// A comb is the curve sampled with a "tooth" at each sample: from the point B along -n, of length
// kappa times a scale, so teeth stand on the convex side, away from the centre of curvature, as
// in Rhino's and Alias' curvature graphs; the line through the teeth's tips (the envelope) shows
// how curvature changes, and a jump in it at a joint is a joint that is not G2.
// Inflections of one cubic segment P(t) = a t^3 + b t^2 + c t + d are the roots in (0, 1) where
//   cross(P', P'') = -6 cross(a, b) t^2 + 6 cross(c, a) t + 2 cross(c, b)
// changes sign: a quadratic (the t^3 and t^4 terms cancel), solved in closed form with the
// cancellation-free formula (q = -(B + sign(B) sqrt(D)) / 2, roots q / A and C / q), which stays
// right as A goes to 0 (the far root leaves [0, 1], the near one tends to -C / B). A double root
// (D = 0) touches zero without a change of sign: no inflection. A straight segment (the quadratic
// is identically 0, or within rounding of it: STRAIGHT) has none. Pure: plain numbers and arrays in, new arrays out.
import { compile } from './segments.js';
/** @import { Affine, Bezier, Comb, Curve, Point } from './types.js' */

const cross = (ax, ay, bx, by) => ax * by - ay * bx;

/**
 * Signed curvature from the first and second derivatives (any parameter); NaN where B' = 0.
 * @param {Point} d1
 * @param {Point} d2
 * @returns {number}
 */
export function curvatureOf(d1, d2) {
  const s = Math.hypot(d1[0], d1[1]);
  if (!(s > 0)) return NaN;
  return cross(d1[0], d1[1], d2[0], d2[1]) / (s * s * s);
}

/**
 * Signed curvature of segment i of `curve` at local t.
 * @param {Curve} curve
 * @param {number} i
 * @param {number} t
 * @returns {number}
 */
export function curvatureAt(curve, i, t) {
  const { coef } = compile(curve), o = 8 * i;
  const d1x = (3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2], d1y = (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6];
  const d2x = 6 * coef[o] * t + 2 * coef[o + 1], d2y = 6 * coef[o + 4] * t + 2 * coef[o + 5];
  return curvatureOf([d1x, d1y], [d2x, d2y]);
}

/**
 * The coefficients [A, B, C] of cross(P', P'') = A t^2 + B t + C for a cubic with power
 * coefficients a, b, c ([x, y] each; P = a t^3 + b t^2 + c t + d).
 */
export function inflectionQuadratic(a, b, c) {
  return [-6 * cross(a[0], a[1], b[0], b[1]), 6 * cross(c[0], c[1], a[0], a[1]), 2 * cross(c[0], c[1], b[0], b[1])];
}

// A root this close to an end of the segment is the joint's (often a zero of the speed there, as
// at a B-spline's tripled end key), which the segment does not cross: left out.
const EDGE = 1e-9;

/** The roots in (EDGE, 1 - EDGE) of A t^2 + B t + C at which it changes sign, ascending. */
export function signChangeRoots(A, B, C) {
  if (A === 0 && B === 0) return [];
  const D = B * B - 4 * A * C;
  if (!(D > 0)) return [];
  const q = -0.5 * (B + (B < 0 ? -1 : 1) * Math.sqrt(D));
  const out = [];
  if (A !== 0) out.push(q / A);
  if (q !== 0) out.push(C / q);
  return out.filter((t) => t > EDGE && t < 1 - EDGE).sort((x, y) => x - y).filter((t, k, all) => k === 0 || t !== all[k - 1]);
}

/**
 * Inflections of the cubic Bezier [p0, p1, p2, p3]: local t in (0, 1), ascending.
 * @param {Bezier} bez
 * @returns {number[]}
 */
export function bezierInflections([p0, p1, p2, p3]) {
  // Power form of the Bezier: a = -p0 + 3p1 - 3p2 + p3, b = 3p0 - 6p1 + 3p2, c = 3(p1 - p0).
  const ax = -p0[0] + 3 * p1[0] - 3 * p2[0] + p3[0], ay = -p0[1] + 3 * p1[1] - 3 * p2[1] + p3[1];
  const bx = 3 * p0[0] - 6 * p1[0] + 3 * p2[0], by = 3 * p0[1] - 6 * p1[1] + 3 * p2[1];
  const cx = 3 * (p1[0] - p0[0]), cy = 3 * (p1[1] - p0[1]);
  return cubicInflections([ax, ay], [bx, by], [cx, cy]);
}

// Below this fraction of the size of its terms the quadratic is rounding noise: a straight piece
// (collinear control points, e.g. a B-spline's tripled corner key) whose cross products cancel.
const STRAIGHT = 1e-11;

/** Inflections in (0, 1) of the cubic with power coefficients a, b, c (see the header). */
export function cubicInflections(a, b, c) {
  const [A, B, C] = inflectionQuadratic(a, b, c);
  const size = Math.hypot(...a) + Math.hypot(...b) + Math.hypot(...c);
  if (Math.max(Math.abs(A), Math.abs(B), Math.abs(C)) <= STRAIGHT * size * size) return [];
  return signChangeRoots(A, B, C);
}

/**
 * Every inflection of `curve`: [{ segment, t, point }] in curve order (point in the curve's space).
 * @param {Curve} curve
 * @returns {{ segment: number, t: number, point: Point }[]}
 */
export function inflections(curve) {
  const { count, coef } = compile(curve), out = [];
  for (let i = 0; i < count; i++) {
    const o = 8 * i;
    const A = [coef[o], coef[o + 4]], B = [coef[o + 1], coef[o + 5]], C = [coef[o + 2], coef[o + 6]];
    for (const t of cubicInflections(A, B, C)) {
      out.push({ segment: i, t, point: [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]] });
    }
  }
  return out;
}

/**
 * Samples of `curve` for its comb, `perSegment` + 1 per segment (both ends, so a joint appears
 * twice: once as each segment sees it, which is what shows a jump in curvature there), mapped
 * through the affine `matrix` (curvature is taken after the map: a node's scale changes it).
 * { count, x, y, nx, ny, k } (Float64Arrays: point, unit left normal, signed curvature; NaN
 * curvature where the speed is 0), and `segmentStart`: the index of each segment's first sample.
 * @param {Curve} curve
 * @param {number} [perSegment]
 * @param {Affine | null} [matrix]
 * @returns {Comb}
 */
export function combSamples(curve, perSegment = 24, matrix = null) {
  const { count: segs, coef } = compile(curve);
  const per = Math.max(1, Math.floor(perSegment)), n = segs * (per + 1);
  const x = new Float64Array(n), y = new Float64Array(n), nx = new Float64Array(n), ny = new Float64Array(n), k = new Float64Array(n);
  const m = matrix ?? [1, 0, 0, 1, 0, 0];
  const segmentStart = new Int32Array(segs);
  let j = 0;
  for (let i = 0; i < segs; i++) {
    const o = 8 * i;
    segmentStart[i] = j;
    for (let s = 0; s <= per; s++, j++) {
      const t = s / per;
      const px = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], py = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
      const ux = (3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2], uy = (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6];
      const vx = 6 * coef[o] * t + 2 * coef[o + 1], vy = 6 * coef[o + 4] * t + 2 * coef[o + 5];
      x[j] = m[0] * px + m[2] * py + m[4]; y[j] = m[1] * px + m[3] * py + m[5];
      put(j, m[0] * ux + m[2] * uy, m[1] * ux + m[3] * uy, m[0] * vx + m[2] * vy, m[1] * vx + m[3] * vy, nx, ny, k);
    }
  }
  return { count: n, x, y, nx, ny, k, segmentStart };
}

/**
 * The same record from samples of any curve given with its derivatives (a motion path in time):
 * points, d1 and d2 as arrays of [x, y].
 * @param {Point[]} points
 * @param {Point[]} d1
 * @param {Point[]} d2
 * @returns {Comb}
 */
export function combOfSamples(points, d1, d2) {
  const n = points.length;
  const x = new Float64Array(n), y = new Float64Array(n), nx = new Float64Array(n), ny = new Float64Array(n), k = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    x[j] = points[j][0]; y[j] = points[j][1];
    put(j, d1[j][0], d1[j][1], d2[j][0], d2[j][1], nx, ny, k);
  }
  return { count: n, x, y, nx, ny, k, segmentStart: Int32Array.of(0) };
}

function put(j, ux, uy, vx, vy, nx, ny, k) {
  const s = Math.hypot(ux, uy);
  if (s > 0) { nx[j] = -uy / s; ny[j] = ux / s; k[j] = cross(ux, uy, vx, vy) / (s * s * s); } else { nx[j] = 0; ny[j] = 0; k[j] = NaN; }
}

/**
 * The largest |curvature| of a comb's samples (0 when none is finite).
 * @param {Comb} comb
 * @returns {number}
 */
export function maxCurvature(comb) {
  let m = 0;
  for (let j = 0; j < comb.count; j++) { const v = Math.abs(comb.k[j]); if (v > m) m = v; }
  return m;
}

/**
 * The tips of the teeth for a scale (length per unit of curvature): [x0, y0, x1, y1, ...], each
 * tip = point - kappa * scale * n; a sample without curvature (speed 0) is its own point.
 * @param {Comb} comb
 * @param {number} scale
 * @returns {Float64Array}
 */
export function combTips(comb, scale) {
  const out = new Float64Array(2 * comb.count);
  for (let j = 0; j < comb.count; j++) {
    const f = Number.isFinite(comb.k[j]) ? -comb.k[j] * scale : 0;
    out[2 * j] = comb.x[j] + f * comb.nx[j]; out[2 * j + 1] = comb.y[j] + f * comb.ny[j];
  }
  return out;
}
