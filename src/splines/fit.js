// Least-squares fitting of a B-spline or Catmull-Rom run to a chain of cubic Bezier pieces.
// Both curves are parametrised over v in [0, 1] (uniform per segment, each its own). The target
// is linear in its keys, T(v) = sum_j phi_j(v) K_j, so the keys minimising the integral of
// |T - S|^2 solve the normal equations  Gram · K = b,  Gram_jk = ∫ phi_j phi_k,  b_j = ∫ phi_j S.
// Every integrand is a polynomial of degree 6 between breakpoints of the two curves, so 4-point
// Gauss-Legendre on the merged breakpoints is exact. Fixed keys (run ends) move to the right side;
// the system is banded, symmetric positive definite and well conditioned (see createNormalEquations).
import { structure, compile } from './segments.js';
import { weights } from './bases.js';

const GL_X = [-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526];
const GL_W = [0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538];

function bezierPoint([A, B, C, D], t) {
  const s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return [a * A[0] + b * B[0] + c * C[0] + d * D[0], a * A[1] + b * B[1] + c * C[1] + d * D[1]];
}

/** The source chain at v in [0, 1]. */
export function chainPoint(pieces, v) {
  const s = pieces.length, x = v * s, k = Math.min(Math.floor(x), s - 1);
  return bezierPoint(pieces[k], Math.max(0, x - k));
}

// Quadrature nodes over v: for each target segment, split at source breakpoints. Packed arrays
// (a 10,000-key fit has some 80,000 nodes): segment, local t, v and weight of each.
function nodes(mT, mS) {
  const cap = 4 * (mT + mS + 1), sg = new Int32Array(cap), t = new Float64Array(cap), v = new Float64Array(cap), w = new Float64Array(cap);
  let count = 0;
  for (let g = 0; g < mT; g++) {
    const v0 = g / mT, v1 = (g + 1) / mT;
    let a = v0;
    for (let k = Math.floor(v0 * mS) + 1; ; k++) {
      const b = k / mS < v1 && k / mS > v0 ? k / mS : k / mS >= v1 ? v1 : null;
      if (b === null) continue;
      const h = (b - a) / 2;
      for (let q = 0; q < 4; q++) {
        const x = a + h * (1 + GL_X[q]);
        sg[count] = g; t[count] = (x - v0) * mT; v[count] = x; w[count] = h * GL_W[q]; count++;
      }
      if (b === v1) break;
      a = b;
    }
  }
  return { count, sg, t, v, w };
}

/**
 * Fit keys of a curve of `type` ('bspline' | 'catmull-rom') with `n` keys to the chain `pieces`.
 * `closed`: cyclic fit with all keys free; else keys 0 and n-1 are fixed at the chain's ends.
 * Returns { points, deviation } with the max distance between the fit and the chain at the nodes.
 */
export function fitRun(type, pieces, n, closed) {
  const steps = fitRunSteps(type, pieces, n, closed);
  for (;;) { const s = steps.next(); if (s.done) return s.value; }
}

const CHUNK = 20000; // quadrature nodes between two yields of fitRunSteps

/**
 * fitRun in steps: yields the fraction done every CHUNK nodes; returns what fitRun returns.
 * @returns {Generator<number, { points: number[][], deviation: number }>}
 */
export function* fitRunSteps(type, pieces, n, closed) {
  const keys = Array.from({ length: n }, () => ({ p: [0, 0], continuity: type === 'bspline' ? 'C2' : 'C1' }));
  const proto = { type, closed, keys };
  const { basis, count: mT, refs } = structure(proto);
  const mS = pieces.length;
  const fixed = new Map();
  if (!closed) {
    fixed.set(0, pieces[0][0]);
    fixed.set(n - 1, pieces[mS - 1][3]);
  }
  const normal = createNormalEquations(n);
  const N = nodes(mT, mS), SX = new Float64Array(N.count), SY = new Float64Array(N.count), S = [0, 0];
  for (let q = 0; q < N.count; q++) {
    chainPointInto(pieces, N.v[q], S); SX[q] = S[0]; SY[q] = S[1];
    normal.add(basis, refs, N.sg[q], N.t[q], S, N.w[q]);
    if (q % CHUNK === CHUNK - 1) yield (0.6 * q) / N.count;
  }
  const points = normal.solve(fixed);
  if (N.count > CHUNK) yield 0.6;
  // Deviation of the fit from the chain, at the quadrature nodes and the breakpoints.
  const { coef } = compile({ type, closed, keys: points.map((p) => ({ p, continuity: keys[0].continuity })) });
  let deviation = 0;
  for (let q = 0; q < N.count; q++) {
    const o = 8 * N.sg[q], t = N.t[q];
    const x = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], y = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
    const d = Math.hypot(x - SX[q], y - SY[q]);
    if (d > deviation) deviation = d;
    if (q % CHUNK === CHUNK - 1) yield 0.6 + (0.4 * q) / N.count;
  }
  for (let k = 0; k <= mS; k++) {
    const v = Math.min(k / mS, 1), xs = v * mT, sg = Math.min(Math.floor(xs), mT - 1), t = xs - sg, o = 8 * sg;
    chainPointInto(pieces, v, S);
    const x = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], y = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
    deviation = Math.max(deviation, Math.hypot(x - S[0], y - S[1]));
  }
  return { points, deviation };
}

function chainPointInto(pieces, v, out) {
  const s = pieces.length, x = v * s, k = Math.min(Math.floor(x), s - 1), t = Math.max(0, x - k);
  const [A, B, C, D] = pieces[k], u = 1 - t, a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
  out[0] = a * A[0] + b * B[0] + c * C[0] + d * D[0]; out[1] = a * A[1] + b * B[1] + c * C[1] + d * D[1];
  return out;
}


/**
 * Normal equations of a least-squares fit of n keys: add(basis, refs, segment, t, S, w) adds the
 * condition "the fit at (segment, t) is S" with weight w; solve(fixed) moves the fixed keys
 * (Map of index -> point) to the right-hand side and returns every key's point.
 * A segment reads four consecutive keys (cyclically on a closed curve), so the matrix is a band
 * of half-width 3, stored as such (a dense matrix below 8 keys, where the cyclic band would fold
 * onto itself). Solved by banded Cholesky, O(n); a closed curve's band wraps round its corners:
 * Jacobi-preconditioned conjugate gradients on the band, O(n) an iteration.
 */
export function createNormalEquations(n) {
  const dense = n < 2 * BAND + 2, width = dense ? n : 2 * BAND + 1;
  const A = new Float64Array(n * width), bx = new Float64Array(n), by = new Float64Array(n);
  let wraps = false;
  const at = (j, k) => {
    if (dense) return j * n + k;
    let d = k - j;
    if (d > BAND) { d -= n; wraps = true; } else if (d < -BAND) { d += n; wraps = true; }
    if (d > BAND || d < -BAND) throw new Error(`normal equations: keys ${j} and ${k} are not within a segment's window`);
    return j * width + d + BAND;
  };
  const js = [0, 0, 0, 0], ps = [0, 0, 0, 0];
  return {
    add(basis, refs, sg, t, S, w = 1) {
      const wt = weights(basis, t);
      // Gather weights per distinct key (a key may fill several slots of a window).
      let m = 0;
      for (let l = 0; l < 4; l++) {
        const j = refs[4 * sg + l];
        let q = 0;
        while (q < m && js[q] !== j) q++;
        if (q === m) { js[m] = j; ps[m] = 0; m++; }
        ps[q] += wt[l];
      }
      for (let a = 0; a < m; a++) {
        const j = js[a], pj = w * ps[a];
        bx[j] += pj * S[0]; by[j] += pj * S[1];
        for (let b = 0; b < m; b++) A[at(j, js[b])] += pj * ps[b];
      }
    },
    /** Penalise the second difference K[a] - 2 K[b] + K[c] with weight w (a smoothness term). */
    smooth(a, b, c, w) {
      const d = [[a, 1], [b, -2], [c, 1]];
      for (const [j, pj] of d) for (const [k, pk] of d) A[at(j, k)] += w * pj * pk;
    },
    solve(fixed = new Map()) {
      // A key no condition reaches would make the system singular: hold it weakly at the origin.
      for (let j = 0; j < n; j++) { const o = at(j, j); if (!(A[o] > 1e-12)) A[o] += 1e-9; }
      // Fixed keys: their columns move to the right side, their rows become "K_j = f".
      const cols = (j, fn) => {
        if (dense) { for (let k = 0; k < n; k++) fn(k, j * n + k); return; }
        for (let d = -BAND; d <= BAND; d++) { const k = j + d; if (wraps ? true : k >= 0 && k < n) fn(((k % n) + n) % n, j * width + d + BAND); }
      };
      for (let j = 0; j < n; j++) {
        if (fixed.has(j)) continue;
        cols(j, (k, o) => { const f = fixed.get(k); if (f && A[o] !== 0) { bx[j] -= A[o] * f[0]; by[j] -= A[o] * f[1]; A[o] = 0; } });
      }
      for (const [j, f] of fixed) { cols(j, (k, o) => { A[o] = 0; }); A[at(j, j)] = 1; bx[j] = f[0]; by[j] = f[1]; }
      let sx, sy;
      if (dense) [sx, sy] = choleskySolve(A, n, n - 1, n, (j, k) => j * n + k, bx, by);
      else if (!wraps) [sx, sy] = choleskySolve(A, n, BAND, width, (j, k) => j * width + k - j + BAND, bx, by);
      else { const mul = bandMul(A, n, width); sx = cg(mul, A, n, width, bx); sy = cg(mul, A, n, width, by); }
      const points = new Array(n);
      for (let j = 0; j < n; j++) points[j] = [sx[j], sy[j]];
      for (const [j, p] of fixed) points[j] = [p[0], p[1]];
      return points;
    },
  };
}

const BAND = 3;

/** Solve A x = b for both right sides; A symmetric positive definite of half-bandwidth w. */
function choleskySolve(A, n, w, width, at, bx, by) {
  // L (lower, band w) in place of a copy: L[j][k] for j - w <= k <= j.
  const L = new Float64Array(A.length);
  for (let j = 0; j < n; j++) {
    for (let i = Math.max(0, j - w); i <= j; i++) {
      let s = A[at(j, i)];
      for (let k = Math.max(0, j - w, i - w); k < i; k++) s -= L[at(j, k)] * L[at(i, k)];
      L[at(j, i)] = i === j ? Math.sqrt(Math.max(s, 1e-300)) : s / L[at(i, i)];
    }
  }
  const sub = (b) => {
    const y = Float64Array.from(b);
    for (let j = 0; j < n; j++) { let s = y[j]; for (let k = Math.max(0, j - w); k < j; k++) s -= L[at(j, k)] * y[k]; y[j] = s / L[at(j, j)]; }
    for (let j = n - 1; j >= 0; j--) { let s = y[j]; for (let k = j + 1; k <= Math.min(n - 1, j + w); k++) s -= L[at(k, j)] * y[k]; y[j] = s / L[at(j, j)]; }
    return y;
  };
  return [sub(bx), sub(by)];
}

/** y = A v for the cyclic band. */
function bandMul(A, n, width) {
  return (v, y) => {
    for (let j = 0; j < n; j++) {
      let s = 0;
      const o = j * width;
      for (let d = -BAND; d <= BAND; d++) { let k = j + d; if (k < 0) k += n; else if (k >= n) k -= n; s += A[o + d + BAND] * v[k]; }
      y[j] = s;
    }
  };
}

/** Jacobi-preconditioned conjugate gradients on the band. */
function cg(mul, A, n, width, b) {
  const x = new Float64Array(n);
  if (n === 0) return x;
  const diag = new Float64Array(n);
  for (let j = 0; j < n; j++) diag[j] = A[j * width + BAND] || 1;
  const r = Float64Array.from(b), z = new Float64Array(n), p = new Float64Array(n), Ap = new Float64Array(n);
  for (let i = 0; i < n; i++) { z[i] = r[i] / diag[i]; p[i] = z[i]; }
  let rz = dot(r, z), best = Infinity, stalled = 0;
  const bnorm = Math.sqrt(dot(b, b)) || 1;
  for (let it = 0; it < 10 * n + 50; it++) {
    mul(p, Ap);
    const alpha = rz / (dot(p, Ap) || 1e-300);
    for (let i = 0; i < n; i++) { x[i] += alpha * p[i]; r[i] -= alpha * Ap[i]; }
    const rn = Math.sqrt(dot(r, r));
    if (rn <= 1e-16 * bnorm) break;
    // At the floor of rounding the residual stops falling: 20 steps without a new low end it.
    if (rn < best * 0.999) { best = rn; stalled = 0; } else if (++stalled > 20) break;
    for (let i = 0; i < n; i++) z[i] = r[i] / diag[i];
    const rz2 = dot(r, z);
    const beta = rz2 / rz;
    rz = rz2;
    for (let i = 0; i < n; i++) p[i] = z[i] + beta * p[i];
  }
  return x;
}

function dot(a, b) { let s = 0; for (let i = 0; i < a.length; i++) s += a[i] * b[i]; return s; }
