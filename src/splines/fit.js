// Least-squares fitting of a B-spline or Catmull-Rom run to a chain of cubic Bezier pieces.
// Both curves are parametrised over v in [0, 1] (uniform per segment, each its own). The target
// is linear in its keys, T(v) = sum_j phi_j(v) K_j, so the keys minimising the integral of
// |T - S|^2 solve the normal equations  Gram · K = b,  Gram_jk = ∫ phi_j phi_k,  b_j = ∫ phi_j S.
// Every integrand is a polynomial of degree 6 between breakpoints of the two curves, so 4-point
// Gauss-Legendre on the merged breakpoints is exact. Fixed keys (run ends) move to the right side;
// the system is sparse, symmetric positive definite and well conditioned: conjugate gradients.
import { structure } from './segments.js';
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

// Quadrature nodes over v: for each target segment, split at source breakpoints.
function* nodes(mT, mS) {
  for (let sg = 0; sg < mT; sg++) {
    const v0 = sg / mT, v1 = (sg + 1) / mT;
    const cuts = [v0];
    for (let k = Math.floor(v0 * mS) + 1; k / mS < v1; k++) if (k / mS > v0) cuts.push(k / mS);
    cuts.push(v1);
    for (let c = 0; c + 1 < cuts.length; c++) {
      const a = cuts[c], b = cuts[c + 1], h = (b - a) / 2;
      for (let q = 0; q < 4; q++) {
        const v = a + h * (1 + GL_X[q]);
        yield { sg, t: (v - v0) * mT, v, w: h * GL_W[q] };
      }
    }
  }
}

/**
 * Fit keys of a curve of `type` ('bspline' | 'catmull-rom') with `n` keys to the chain `pieces`.
 * `closed`: cyclic fit with all keys free; else keys 0 and n-1 are fixed at the chain's ends.
 * Returns { points, deviation } with the max distance between the fit and the chain at the nodes.
 */
export function fitRun(type, pieces, n, closed) {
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
  for (const { sg, t, v, w } of nodes(mT, mS)) normal.add(basis, refs, sg, t, chainPoint(pieces, v), w);
  const points = normal.solve(fixed);
  // Deviation of the fit from the chain, at the quadrature nodes and the breakpoints.
  const fitted = { type, closed, keys: points.map((p) => ({ p, continuity: keys[0].continuity })) };
  let deviation = 0;
  for (const { sg, t, v } of nodes(mT, mS)) deviation = Math.max(deviation, dist(evalSeg(fitted, sg, t, basis), chainPoint(pieces, v)));
  for (let k = 0; k <= mS; k++) deviation = Math.max(deviation, dist(evalV(fitted, basis, k / mS, mT), chainPoint(pieces, Math.min(k / mS, 1))));
  return { points, deviation };
}

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

function evalSeg(curve, sg, t, basis) {
  const { refs } = structure(curve);
  const w = weights(basis, t);
  let x = 0, y = 0;
  for (let l = 0; l < 4; l++) { const p = curve.keys[refs[4 * sg + l]].p; x += w[l] * p[0]; y += w[l] * p[1]; }
  return [x, y];
}

function evalV(curve, basis, v, mT) {
  const x = v * mT, sg = Math.min(Math.floor(x), mT - 1);
  return evalSeg(curve, sg, x - sg, basis);
}

/**
 * Normal equations of a least-squares fit of n keys: add(basis, refs, segment, t, S, w) adds the
 * condition "the fit at (segment, t) is S" with weight w; solve(fixed) moves the fixed keys
 * (Map of index -> point) to the right-hand side and returns every key's point.
 */
export function createNormalEquations(n) {
  const rows = Array.from({ length: n }, () => new Map());
  const bx = new Float64Array(n), by = new Float64Array(n);
  return {
    add(basis, refs, sg, t, S, w = 1) {
      const wt = weights(basis, t);
      // Gather weights per distinct key (a key may fill several slots of a window).
      const phi = new Map();
      for (let l = 0; l < 4; l++) { const j = refs[4 * sg + l]; phi.set(j, (phi.get(j) ?? 0) + wt[l]); }
      for (const [j, pj] of phi) {
        bx[j] += w * pj * S[0]; by[j] += w * pj * S[1];
        for (const [k, pk] of phi) rows[j].set(k, (rows[j].get(k) ?? 0) + w * pj * pk);
      }
    },
    /** Penalise the second difference K[a] - 2 K[b] + K[c] with weight w (a smoothness term). */
    smooth(a, b, c, w) {
      const d = [[a, 1], [b, -2], [c, 1]];
      for (const [j, pj] of d) for (const [k, pk] of d) rows[j].set(k, (rows[j].get(k) ?? 0) + w * pj * pk);
    },
    solve(fixed = new Map()) {
      // A key no condition reaches would make the system singular: hold it weakly at the origin.
      for (let j = 0; j < n; j++) if (!((rows[j].get(j) ?? 0) > 1e-12)) rows[j].set(j, (rows[j].get(j) ?? 0) + 1e-9);
      const free = [];
      for (let j = 0; j < n; j++) if (!fixed.has(j)) free.push(j);
      const index = new Map(free.map((j, i) => [j, i]));
      const A = free.map((j) => {
        const row = [];
        for (const [k, val] of rows[j]) {
          if (index.has(k)) row.push([index.get(k), val]);
          else { const f = fixed.get(k); bx[j] -= val * f[0]; by[j] -= val * f[1]; }
        }
        return row;
      });
      const sx = cg(A, free.map((j) => bx[j])), sy = cg(A, free.map((j) => by[j]));
      const points = new Array(n);
      for (const [j, p] of fixed) points[j] = [p[0], p[1]];
      free.forEach((j, i) => { points[j] = [sx[i], sy[i]]; });
      return points;
    },
  };
}

/** Jacobi-preconditioned conjugate gradients for a sparse SPD matrix given as rows of [col, val]. */
export function cg(A, b) {
  const n = b.length;
  const x = new Float64Array(n);
  if (n === 0) return x;
  const diag = A.map((row, i) => row.find(([c]) => c === i)?.[1] || 1);
  const mul = (v) => A.map((row) => row.reduce((s, [c, a]) => s + a * v[c], 0));
  const r = b.slice(), z = r.map((v, i) => v / diag[i]), p = z.slice();
  let rz = dot(r, z);
  const bnorm = Math.sqrt(dot(b, b)) || 1;
  for (let it = 0; it < 10 * n + 50; it++) {
    const Ap = mul(p);
    const alpha = rz / (dot(p, Ap) || 1e-300);
    for (let i = 0; i < n; i++) { x[i] += alpha * p[i]; r[i] -= alpha * Ap[i]; }
    if (Math.sqrt(dot(r, r)) <= 1e-16 * bnorm) break;
    for (let i = 0; i < n; i++) z[i] = r[i] / diag[i];
    const rz2 = dot(r, z);
    const beta = rz2 / rz;
    rz = rz2;
    for (let i = 0; i < n; i++) p[i] = z[i] + beta * p[i];
  }
  return x;
}

function dot(a, b) { let s = 0; for (let i = 0; i < a.length; i++) s += a[i] * b[i]; return s; }
