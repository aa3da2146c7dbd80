// Fitting a shape, not a parametrisation: least squares of a uniform B-spline or Catmull-Rom curve
// to points sampled along a source, with parameter correction (as in Schneider's curve fitting).
// Each sample S_i has a parameter v_i on the fit, first spread evenly by arc length; the keys
// solving the normal equations of sum |T(v_i) - S_i|^2 are found, then every v_i takes one
// Newton step towards the point of the fit nearest to S_i, and the two alternate. The result
// follows the source's shape even where its own parameter runs unevenly (which a fit at equal
// parameter cannot); the deviation reported is the largest distance from a sample to the fit.
import { structure, compile } from './segments.js';
import { createNormalEquations } from './fit.js';
import { nearest } from './nearest.js';

/**
 * Fit `n` keys of `type` ('bspline' | 'catmull-rom') to `samples` ([x, y] in order along the
 * source; for an open fit the first and last are the ends, which the fit keeps exactly).
 * Returns { points, deviation }.
 */
export function fitShape(type, samples, n, closed, { iterations = 12 } = {}) {
  const continuity = type === 'bspline' ? 'C2' : 'C1';
  const proto = { type, closed, keys: Array.from({ length: n }, () => ({ p: [0, 0], continuity })) };
  const { basis, count: m, refs } = structure(proto);
  const N = samples.length;
  const v = Float64Array.from({ length: N }, (_, i) => (closed ? i / N : i / (N - 1)));
  const fixed = closed ? null : new Map([[0, samples[0]], [n - 1, samples[N - 1]]]);
  let points = null, curve = null;
  for (let iter = 0; iter <= iterations; iter++) {
    points = solve(basis, refs, m, n, samples, v, fixed, closed);
    curve = { type, closed, keys: points.map((p) => ({ p, continuity })) };
    if (iter < iterations) { correct(curve, m, samples, v, closed); correct(curve, m, samples, v, closed); }
  }
  // How far the shape is from the samples: each sample's distance to the nearest point of the fit.
  let deviation = 0;
  for (const s of samples) deviation = Math.max(deviation, nearest(curve, s).distance);
  return { points, deviation };
}

const seg = (v, m) => {
  const x = Math.min(Math.max(v, 0), 1) * m, sg = Math.min(Math.floor(x), m - 1);
  return [sg, x - sg];
};
const at = (c, o, t) => [((c[o] * t + c[o + 1]) * t + c[o + 2]) * t + c[o + 3], ((c[o + 4] * t + c[o + 5]) * t + c[o + 6]) * t + c[o + 7]];

function solve(basis, refs, m, n, samples, v, fixed, closed) {
  const normal = createNormalEquations(n);
  for (let i = 0; i < samples.length; i++) {
    const [sg, t] = seg(v[i], m);
    normal.add(basis, refs, sg, t, samples[i]);
  }
  // A light smoothness term on the keys' second differences keeps a fit with many keys from
  // rippling between the samples; its weight is small next to the samples each key sees.
  const w = SMOOTHING * samples.length / n;
  for (let j = closed ? 0 : 1; j < (closed ? n : n - 1); j++) normal.smooth((j - 1 + n) % n, j, (j + 1) % n, w);
  return normal.solve(fixed ?? undefined);
}

const SMOOTHING = 0.01;

// One Newton step per sample on f(v) = (T(v) - S) · T'(v), towards the nearest point of the fit.
function correct(curve, m, samples, v, closed) {
  const { coef } = compile(curve);
  const last = samples.length - 1;
  for (let i = 0; i < samples.length; i++) {
    // The first sample anchors the parameter (v = 0; on a closed fit this only fixes where u = 0
    // is); the last of an open fit is its end.
    if (i === 0 || (!closed && i === last)) continue;
    const [sg, t] = seg(v[i], m), o = 8 * sg;
    const [x, y] = at(coef, o, t);
    const dx = (3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2], dy = (3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6];
    const ex = x - samples[i][0], ey = y - samples[i][1];
    const f = ex * dx + ey * dy;
    const g = dx * dx + dy * dy + ex * (6 * coef[o] * t + 2 * coef[o + 1]) + ey * (6 * coef[o + 4] * t + 2 * coef[o + 5]);
    if (!(g > 0)) continue;
    let next = v[i] - f / g / m;
    // Keep the order of the samples: a parameter never passes its neighbours.
    const lo = v[i - 1], hi = i < last ? v[i + 1] : 1;
    v[i] = Math.min(Math.max(next, lo), hi);
  }
}
