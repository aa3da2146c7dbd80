// The parameterization of a Catmull-Rom spline: where its knots lie (Barry and Goldman 1988;
// Yuksel, Schaefer and Keyser 2011). The segment from P1 to P2 is Barry and Goldman's pyramid over
// knots t0 < t1 < t2 < t3,
//   A_k = lerp(P_k-1, P_k) over [t_k-1, t_k]  (k = 1, 2, 3)
//   B_1 = lerp(A_1, A_2) over [t0, t2],  B_2 = lerp(A_2, A_3) over [t1, t3]
//   C   = lerp(B_1, B_2) over [t1, t2]
// which is a cubic in t. On [t1, t2], in the local s = (t - t1) / d1 in [0, 1], it is the Hermite
// segment (P1, P2, m1, m2) with the tangents
//   m1 = d1 ((P1 - P0) / d0 - (P2 - P0) / (d0 + d1) + (P2 - P1) / d1)
//   m2 = d1 ((P2 - P1) / d1 - (P3 - P1) / (d1 + d2) + (P3 - P2) / d2)
// where d0, d1, d2 are the knot intervals t1 - t0, t2 - t1, t3 - t2. So the segment is still a cubic
// (its matrix M_i = M_hermite · H(d0, d1, d2), see segmentMatrix) and converts to Bezier exactly:
// (P1, P1 + m1/3, P2 - m2/3, P2). The knots are spaced by |P_k+1 - P_k|^alpha:
//   uniform      alpha 0    every interval 1: m1 = (P2 - P0)/2, the notes' matrix exactly
//   centripetal  alpha 0.5  no cusp and no self-intersection within a segment (Yuksel et al.)
//   chordal      alpha 1    intervals are the chord lengths
// Ends and corners: the missing neighbour is the key itself (as for the uniform curve), and the
// interval to it is taken equal to the segment's own, so the tangent there is (P2 - P1)/2 in
// every parameterization. Coincident keys: an interval below TINY counts as TINY, so the segment
// between them shrinks to their point and the curve arrives and leaves there with zero speed
// (a corner), instead of dividing by zero. Pure; no imports.

export const PARAMETERIZATIONS = Object.freeze(['uniform', 'centripetal', 'chordal']);
export const DEFAULT_PARAMETERIZATION = 'uniform';
/** alpha of each parameterization. */
export const ALPHA = Object.freeze({ uniform: 0, centripetal: 0.5, chordal: 1 });
/** Labels for menus. */
export const PARAMETERIZATION_LABELS = Object.freeze({ uniform: 'Uniform', centripetal: 'Centripetal', chordal: 'Chordal' });

const TINY = 1e-12;

/** alpha of a parameterization name (an unknown or absent name is uniform). */
export const alphaOf = (name) => (Object.hasOwn(ALPHA, name ?? '') ? ALPHA[name] : 0);

/** The knot interval between two points (arrays of any dimension) for `alpha`. */
export function interval(p, q, alpha) {
  if (alpha === 0) return 1;
  let s = 0;
  for (let k = 0; k < p.length; k++) { const d = q[k] - p[k]; s += d * d; }
  const d = alpha === 1 ? Math.sqrt(s) : alpha === 0.5 ? Math.sqrt(Math.sqrt(s)) : Math.pow(s, alpha / 2);
  return d > TINY ? d : TINY;
}

/**
 * The knot intervals [d0, d1, d2] of a segment with geometry (P0, P1, P2, P3): `startCorner` when
 * P0 is P1 itself (an end or a C0 key), `endCorner` when P3 is P2 itself.
 */
export function intervals(P0, P1, P2, P3, alpha, startCorner = false, endCorner = false) {
  const d1 = interval(P1, P2, alpha);
  return [startCorner ? d1 : interval(P0, P1, alpha), d1, endCorner ? d1 : interval(P2, P3, alpha)];
}

/**
 * Weights of the tangents (in the local s) over the points: m1 = w[0] P0 + w[1] P1 + w[2] P2 and
 * m2 = w[3] P1 + w[4] P2 + w[5] P3 (see the header).
 */
export function tangentWeights(d0, d1, d2) {
  return [-(d1 * d1) / (d0 * (d0 + d1)), (d1 - d0) / d0, d0 / (d0 + d1),
    -d2 / (d1 + d2), (d2 - d1) / d2, (d1 * d1) / (d2 * (d1 + d2))];
}

/**
 * The 4 x 4 characteristic matrix (row-major, [a b c d]^T = M · G as in bases.js) of the segment
 * with knot intervals d0, d1, d2: M_hermite · H, H mapping (P0, P1, P2, P3) to (P1, P2, m1, m2).
 */
export function segmentMatrix(d0, d1, d2) {
  const [c0, c1, c2, e1, e2, e3] = tangentWeights(d0, d1, d2);
  return [
    c0, 2 + c1 + e1, -2 + c2 + e2, e3,
    -2 * c0, -3 - 2 * c1 - e1, 3 - 2 * c2 - e2, -e3,
    c0, c1, c2, 0,
    0, 1, 0, 0,
  ];
}

/**
 * The tangents [m1, m2] (local s) of a segment, points of any dimension in, arrays out. Written
 * with differences of the points (translation invariant: no cancellation far from the origin).
 * @param {number[]} P0
 * @param {number[]} P1
 * @param {number[]} P2
 * @param {number[]} P3
 * @param {number[]} intervals the knot intervals [d0, d1, d2]
 * @returns {[number[], number[]]}
 */
export function tangents(P0, P1, P2, P3, [d0, d1, d2]) {
  const a = d1 / d0, b = d1 / (d0 + d1), c = d1 / (d1 + d2), e = d1 / d2;
  const m1 = new Array(P1.length), m2 = new Array(P1.length);
  for (let k = 0; k < P1.length; k++) {
    const chord = P2[k] - P1[k];
    m1[k] = (P1[k] - P0[k]) * a - (P2[k] - P0[k]) * b + chord;
    m2[k] = chord - (P3[k] - P1[k]) * c + (P3[k] - P2[k]) * e;
  }
  return [m1, m2];
}
