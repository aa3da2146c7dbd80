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
import { deCasteljau } from './bezier.js';

/**
 * Fit `n` keys of `type` ('bspline' | 'catmull-rom') to `samples` ([x, y] in order along the
 * source; for an open fit the first and last are the ends, which the fit keeps exactly).
 * `params`: the samples' starting parameters on the fit (default: evenly spread).
 * Returns { points, deviation }.
 */
export function fitShape(type, samples, n, closed, { iterations = 12, params = null } = {}) {
  const continuity = type === 'bspline' ? 'C2' : 'C1';
  const proto = { type, closed, keys: Array.from({ length: n }, () => ({ p: [0, 0], continuity })) };
  const { basis, count: m, refs } = structure(proto);
  const N = samples.length;
  const v = params ? Float64Array.from(params) : Float64Array.from({ length: N }, (_, i) => (closed ? i / N : i / (N - 1)));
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

const SMOOTHING = 0.001;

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

const PER_PIECE = 8;

/**
 * Fit a chain of Bezier pieces ([[A, B, C, D], ...], in order; `closed`: cyclic) with `n` keys of
 * `type`, adding keys only where the fit strays more than `target` from the chain. The samples
 * are taken at the chain's own parameter (PER_PIECE a piece, its joints among them) and the fit
 * starts there, so that with as many keys as the source has, key j starts at the source's joint j.
 * Where the fit strays (either way: a sample far from the fit, or a point of the fit far from
 * the chain), those pieces are halved, which gives them more of the fit's parameter, and one key
 * is added for each; `rounds` times at most. If that does not reach `target`, a short chain is
 * fitted with evenly spread keys, one more at a time, until within `limit`. Returns { points, deviation }, deviation the larger
 * of the two sampled one-sided distances (a sampled Hausdorff distance).
 */
export function fitChain(type, chain, n, closed, target, { rounds = chain.length <= 8 ? 8 : 4, limit = target } = {}) {
  let pieces = chain, best = null;
  const step = Math.ceil(chain.length / 4), n0 = n;
  const attempt = (ps, k) => {
    // At least PER_PIECE samples for every piece of the chain and every segment of the fit.
    const per = Math.max(PER_PIECE, Math.ceil((PER_PIECE * (k + 2)) / ps.length));
    const { samples, params, pieceOf } = sampleChain(ps, closed, per);
    // Long chains: fewer parameter corrections (each is a solve as large as the curve).
    const iterations = k > 2000 ? 3 : k > 300 ? 6 : 12;
    const { points } = fitShape(type, samples, k, closed, { params, iterations });
    return { points, ...strays(type, points, closed, ps, samples, pieceOf) };
  };
  for (let round = 0; ; round++) {
    const { points, deviation, error } = attempt(pieces, n);
    if (!best || deviation < best.deviation) best = { points, deviation };
    if (deviation <= target) return best;
    if (round >= rounds) {
      // Halving where the fit strays did not reach the target (near a B-spline corner, whose
      // first segment is straight, it can even stray more): on a short run, the same keys spread
      // evenly, one more at a time, until within `limit`, up to twice as many as asked for.
      for (let k = n0 + 1; best.deviation > limit && k <= 2 * n0 + 2 && chain.length <= 64; k++) {
        const r = attempt(chain, k);
        if (r.deviation < best.deviation) best = { points: r.points, deviation: r.deviation };
      }
      return best;
    }
    // Halve the worst pieces, a quarter of the chain's at most a round, so keys go where needed.
    const worst = [...error.keys()].filter((j) => error[j] > target).sort((a, b) => error[b] - error[a]);
    const split = new Set(worst.slice(0, step));
    pieces = pieces.flatMap((b, j) => (split.has(j) ? halves(b) : [b]));
    n += split.size;
  }
}

function halves(b) {
  const { left, right } = deCasteljau(b, 0.5);
  return [left, right];
}

// `per` samples a piece, evenly spaced by arc length within the piece (a polyline of 32 chords
// measures it), each at parameter (j + its fraction of the piece's length) / s on the fit.
function sampleChain(pieces, closed, per) {
  const s = pieces.length, samples = [], params = [], pieceOf = [], cum = new Float64Array(33);
  for (let j = 0; j < s; j++) {
    let prev = pieces[j][0];
    for (let k = 1; k <= 32; k++) {
      const p = bezierPoint(pieces[j], k / 32);
      cum[k] = cum[k - 1] + Math.hypot(p[0] - prev[0], p[1] - prev[1]);
      prev = p;
    }
    const L = cum[32];
    let c = 0;
    for (let k = 0; k < per; k++) {
      const want = (L * k) / per;
      while (c < 31 && cum[c + 1] < want) c++;
      const f = L > 0 ? (k === 0 ? 0 : (c + (want - cum[c]) / (cum[c + 1] - cum[c] || 1)) / 32) : k / per;
      samples.push(bezierPoint(pieces[j], f)); params.push((j + k / per) / s); pieceOf.push(j);
    }
  }
  if (!closed) { samples.push(pieces[s - 1][3].slice()); params.push(1); pieceOf.push(s - 1); }
  return { samples, params, pieceOf };
}

// Both one-sided distances between the fit and the chain, sampled: the largest, and the largest
// seen on each piece of the chain.
function strays(type, points, closed, pieces, samples, pieceOf) {
  const continuity = type === 'bspline' ? 'C2' : 'C1';
  const fit = { type, closed, keys: points.map((p) => ({ p, continuity })) };
  const chain = chainCurve(pieces, closed), s = pieces.length;
  const error = new Float64Array(s);
  for (let i = 0; i < samples.length; i++) {
    const d = nearest(fit, samples[i]).distance, j = pieceOf[i];
    if (d > error[j]) error[j] = d;
  }
  const { count, coef } = compile(fit);
  for (let sg = 0; sg < count; sg++) for (let k = 0; k < PER_PIECE; k++) {
    const q = nearest(chain, at(coef, 8 * sg, (k + 0.5) / PER_PIECE)), j = Math.min(Math.floor(q.u * s), s - 1);
    if (q.distance > error[j]) error[j] = q.distance;
  }
  let deviation = 0;
  for (let j = 0; j < s; j++) if (error[j] > deviation) deviation = error[j];
  return { deviation, error };
}

/** A Bezier curve object of a chain of pieces (every joint C0: the pieces as they are). */
function chainCurve(pieces, closed = false) {
  const s = pieces.length;
  const keys = pieces.map((b, j) => ({ p: b[0], in: j ? pieces[j - 1][2] : closed ? pieces[s - 1][2] : b[0], out: b[1], continuity: 'C0' }));
  if (!closed) keys.push({ p: pieces[s - 1][3], in: pieces[s - 1][2], out: pieces[s - 1][3], continuity: 'C0' });
  return { type: 'bezier', closed, keys };
}

function bezierPoint([A, B, C, D], t) {
  const s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return [a * A[0] + b * B[0] + c * C[0] + d * D[0], a * A[1] + b * B[1] + c * C[1] + d * D[1]];
}
