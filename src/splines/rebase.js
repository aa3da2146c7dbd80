// One segment in all four bases (issue 16, "the four bases side by side"). Curve kinds are data
// (bases.js): a segment with geometry G_from in basis M_from is the cubic M_from · G_from, and in
// basis `to` it has the geometry vector
//   G_to = (M_to^-1 · M_from) · G_from,
// the change of basis of the notes. Each of the four cubic bases spans every cubic, so one segment
// converts exactly into each of them: the same polynomial, the same points at every t. A
// centripetal or chordal Catmull-Rom segment has its own M (its knots, parameterization.js) and
// converts exactly too; but no fixed matrix takes a segment INTO such a basis, because its knots
// are distances between the very points being solved for, so its Catmull-Rom column is the uniform
// basis (the notes' matrix). What a single segment cannot show is the curve: neighbouring B-spline
// and Catmull-Rom segments share points of G, so a whole curve converts exactly to those kinds
// only when its joints already have their continuity (convert.js fits otherwise).
// Pure: numbers in, new arrays out.
import { BASES, changeOfBasis, multiply, coefficients } from './bases.js';
import { geometry, segmentBasis } from './segments.js';

/** The bases in the order the Math panel shows them. */
export const BASIS_ORDER = Object.freeze(['hermite', 'bezier', 'bspline', 'catmullRom']);

/** G' = C · G for a 4 x 4 row-major C and G a list of four [x, y]. */
export function applyChange(C, G) {
  const out = [];
  for (let r = 0; r < 4; r++) {
    let x = 0, y = 0;
    for (let k = 0; k < 4; k++) { x += C[4 * r + k] * G[k][0]; y += C[4 * r + k] * G[k][1]; }
    out.push([x, y]);
  }
  return out;
}

/** P(t) of geometry G in basis b: [t^3 t^2 t 1] · M · G. */
export function pointInBasis(b, G, t) {
  const cx = coefficients(b, G.map((p) => p[0])), cy = coefficients(b, G.map((p) => p[1]));
  return [((cx[0] * t + cx[1]) * t + cx[2]) * t + cx[3], ((cy[0] * t + cy[1]) * t + cy[2]) * t + cy[3]];
}

/**
 * Segment i of `curve` in every basis: { from, G, bases: [{ id, basis, matrix, G, own, deviation }] }.
 * `from` is the segment's own basis (segmentBasis), `matrix` M_to^-1 · M_from, `own` marks the
 * segment's own kind, `deviation` the largest distance between the two evaluations at 17 values of
 * t (rounding: the conversion is exact).
 */
export function segmentInBases(curve, i) {
  const from = segmentBasis(curve, i), G = geometry(curve, i).map((p) => [p[0], p[1]]);
  const samples = Array.from({ length: 17 }, (_, k) => pointInBasis(from, G, k / 16));
  const bases = BASIS_ORDER.map((id) => {
    const basis = BASES[id];
    // The standard bases' products are snapped to their exact rationals (bases.js); a
    // non-uniform segment's own matrix has no short form.
    const matrix = from.intervals ? multiply(basis.inverse, from.matrix, 4) : changeOfBasis(from, basis);
    for (let k = 0; k < 16; k++) matrix[k] += 0; // no -0 in what is printed
    const Gt = applyChange(matrix, G);
    let deviation = 0;
    samples.forEach((p, k) => { const q = pointInBasis(basis, Gt, k / 16); deviation = Math.max(deviation, Math.hypot(q[0] - p[0], q[1] - p[1])); });
    return { id, basis, matrix, G: Gt, own: basis.type === curve.type && !from.intervals, deviation };
  });
  return { from, G, bases };
}
