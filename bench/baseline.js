// The hand-written baseline: the practical limit of curve evaluation in V8. Every segment is
// packed as 8 numbers of power-form coefficients, x then y, highest power first,
//   [ax bx cx dx ay by cy dy],   P(t) = a t^3 + b t^2 + c t + d,
// and evaluated by Horner's rule with no objects, no closures and no cache lookups.
// Segment i covers u in [i/m, (i+1)/m]; u = 1 is t = 1 of the last segment.

/** Pack cubic Bezier segments [[p0, p1, p2, p3], ...] into power-form coefficients. */
export function packBeziers(beziers) {
  const m = beziers.length, coef = new Float64Array(8 * m);
  for (let i = 0; i < m; i++) {
    const [A, B, C, D] = beziers[i];
    for (let d = 0; d < 2; d++) {
      const o = 8 * i + 4 * d;
      coef[o] = -A[d] + 3 * B[d] - 3 * C[d] + D[d];
      coef[o + 1] = 3 * A[d] - 6 * B[d] + 3 * C[d];
      coef[o + 2] = -3 * A[d] + 3 * B[d];
      coef[o + 3] = A[d];
    }
  }
  return coef;
}

/**
 * (a) Segment-major sweep: `count` points at uniform u = k / (count - 1) into a Float64Array
 * x0, y0, x1, y1, ...; each segment's coefficients stay in registers while its points are swept.
 */
export function sweep(coef, m, count, out = new Float64Array(2 * count)) {
  const last = count - 1, scale = m / last;
  let k = 0;
  for (let i = 0; i < m; i++) {
    const o = 8 * i;
    const ax = coef[o], bx = coef[o + 1], cx = coef[o + 2], dx = coef[o + 3];
    const ay = coef[o + 4], by = coef[o + 5], cy = coef[o + 6], dy = coef[o + 7];
    const end = i === m - 1 ? last : Math.min(last, Math.ceil((i + 1) / scale) - 1);
    for (; k <= end; k++) {
      const t = k * scale - i;
      out[2 * k] = ((ax * t + bx) * t + cx) * t + dx;
      out[2 * k + 1] = ((ay * t + by) * t + cy) * t + dy;
    }
  }
  return out;
}

/** (b) Per-point lookup: locate the segment of u, then Horner. Returns a new [x, y]. */
export function pointAt(coef, m, u) {
  let i = 0, t = 0;
  if (u >= 1) { i = m - 1; t = 1; } else if (u > 0) {
    const x = u * m;
    i = Math.floor(x);
    t = x - i;
  }
  const o = 8 * i;
  return [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3],
    ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
}

/** (c) The same lookup writing into `out` (no allocation): the limit for `pointAt(curve, u, out)`. */
export function pointInto(coef, m, u, out) {
  let i = 0, t = 0;
  if (u >= 1) { i = m - 1; t = 1; } else if (u > 0) {
    const x = u * m;
    i = Math.floor(x);
    t = x - i;
  }
  const o = 8 * i;
  out[0] = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3];
  out[1] = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
  return out;
}

/** (d) dP/du written into `out`: the limit for `tangentAt(curve, u, out)`. */
export function tangentInto(coef, m, u, out) {
  let i = 0, t = 0;
  if (u >= 1) { i = m - 1; t = 1; } else if (u > 0) {
    const x = u * m;
    i = Math.floor(x);
    t = x - i;
  }
  const o = 8 * i;
  out[0] = m * ((3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2]);
  out[1] = m * ((3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6]);
  return out;
}
