// High-precision references for the accuracy columns, computed from the Bezier control points
// directly (Bernstein form), independently of the power-form coefficients the core uses.
//   length   adaptive Gauss-Legendre (20 points), interval halving until the estimate changes
//            by less than 1e-14 of the length, the interval
//            first cut at every minimum of the speed (roots of P'·P''), where a near-cusp is;
//   nearest  2048 samples, then golden-section search around every sampled local minimum;
//   bounds   2048 samples per coordinate, then golden-section search around the extremes.
// Golden section converges on the value of the minimum to rounding even where it is flat.

const GL = gaussLegendre(20);

// Nodes on [-1, 1] and weights of the n-point Gauss-Legendre rule, by Newton on P_n.
function gaussLegendre(n) {
  const x = [], w = [];
  for (let i = 0; i < n; i++) {
    let z = Math.cos(Math.PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (let it = 0; it < 100; it++) {
      let p0 = 1, p1 = z;
      for (let k = 2; k <= n; k++) [p0, p1] = [p1, ((2 * k - 1) * z * p1 - (k - 1) * p0) / k];
      dp = n * (z * p1 - p0) / (z * z - 1);
      const dz = p1 / dp;
      z -= dz;
      if (Math.abs(dz) < 1e-17) break;
    }
    x.push(z); w.push(2 / ((1 - z * z) * dp * dp));
  }
  return { x, w };
}

/** One coordinate (d = 0 for x, 1 for y) of P(t) of a cubic Bezier [A, B, C, D], by de Casteljau. */
export function bez1(b, d, t) {
  const s = 1 - t, q0 = s * b[0][d] + t * b[1][d], q1 = s * b[1][d] + t * b[2][d], q2 = s * b[2][d] + t * b[3][d];
  return s * (s * q0 + t * q1) + t * (s * q1 + t * q2);
}

/** P(t) of a cubic Bezier as [x, y]. */
export const bez = (b, t) => [bez1(b, 0, t), bez1(b, 1, t)];

// P'(t) / 3 and P''(t) / 6 in Bernstein form.
function d1(b, t) {
  const s = 1 - t, [A, B, C, D] = b;
  return [0, 1].map((d) => s * s * (B[d] - A[d]) + 2 * s * t * (C[d] - B[d]) + t * t * (D[d] - C[d]));
}
function d2(b, t) {
  const s = 1 - t, [A, B, C, D] = b;
  return [0, 1].map((d) => s * (C[d] - 2 * B[d] + A[d]) + t * (D[d] - 2 * C[d] + B[d]));
}
const speed = (b, t) => { const v = d1(b, t); return 3 * Math.hypot(v[0], v[1]); };

/** Size of a segment: the diagonal of the bounding box of its control points. */
export function size(b) {
  const xs = b.map((p) => p[0]), ys = b.map((p) => p[1]);
  return Math.hypot(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
}

// Roots in (0, 1) of a smooth f: sign changes on a grid, then bisection to the last bit.
function roots01(f, grid = 256) {
  const out = [];
  let a = 0, fa = f(0);
  for (let k = 1; k <= grid; k++) {
    const b = k / grid, fb = f(b);
    if ((fa < 0) !== (fb < 0)) {
      let lo = a, hi = b, flo = fa;
      for (let it = 0; it < 200 && hi - lo > 0; it++) {
        const mid = 0.5 * (lo + hi);
        if (mid === lo || mid === hi) break;
        const fm = f(mid);
        if ((fm < 0) === (flo < 0)) { lo = mid; flo = fm; } else hi = mid;
      }
      out.push(0.5 * (lo + hi));
    }
    a = b; fa = fb;
  }
  return out;
}

function glRule(b, a, c) {
  const h = 0.5 * (c - a), m = a + h;
  let s = 0;
  for (let i = 0; i < GL.x.length; i++) s += GL.w[i] * speed(b, m + h * GL.x[i]);
  return s * h;
}

// |halves - whole| estimates the error of `whole`; the halves' own error is smaller by about
// 2^-40 (20-point rule), so stopping at 1e-14 of the total leaves the sum exact to rounding.
function adapt(b, a, c, whole, tol, depth) {
  const m = 0.5 * (a + c), l = glRule(b, a, m), r = glRule(b, m, c), sum = l + r;
  if (Math.abs(sum - whole) <= tol || depth >= 50) return sum;
  return adapt(b, a, m, l, tol, depth + 1) + adapt(b, m, c, r, tol, depth + 1);
}

/** Reference arc length of a cubic Bezier. */
export function refLength(b) {
  const cuts = [0, ...roots01((t) => { const v = d1(b, t), w = d2(b, t); return v[0] * w[0] + v[1] * w[1]; }), 1];
  const tol = 1e-14 * glRule(b, 0, 1);
  let total = 0;
  for (let k = 0; k + 1 < cuts.length; k++) total += adapt(b, cuts[k], cuts[k + 1], glRule(b, cuts[k], cuts[k + 1]), tol, 0);
  return total;
}

// Minimum of f on [a, c] by golden section (f unimodal there); returns the least value seen.
function golden(f, a, c) {
  const g = (Math.sqrt(5) - 1) / 2;
  let x1 = c - g * (c - a), x2 = a + g * (c - a), f1 = f(x1), f2 = f(x2);
  let best = Math.min(f(a), f(c), f1, f2);
  for (let it = 0; it < 120 && c - a > 1e-17; it++) {
    if (f1 < f2) { c = x2; x2 = x1; f2 = f1; x1 = c - g * (c - a); f1 = f(x1); best = Math.min(best, f1); } else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (c - a); f2 = f(x2); best = Math.min(best, f2); }
  }
  return best;
}

// Global minimum over [0, 1] of a smooth f: dense samples, then refine every sampled local minimum.
function minimise(f, n = 2048) {
  const v = new Float64Array(n + 1);
  let best = Infinity;
  for (let k = 0; k <= n; k++) { v[k] = f(k / n); if (v[k] < best) best = v[k]; }
  for (let k = 0; k <= n; k++) {
    if ((k > 0 && v[k - 1] < v[k]) || (k < n && v[k + 1] < v[k])) continue;
    best = Math.min(best, golden(f, Math.max(0, (k - 1) / n), Math.min(1, (k + 1) / n)));
  }
  return best;
}

/** Reference distance from q to a cubic Bezier. */
export function refDistance(b, q) {
  return Math.sqrt(minimise((t) => (bez1(b, 0, t) - q[0]) ** 2 + (bez1(b, 1, t) - q[1]) ** 2));
}

/** Reference bounds of a cubic Bezier: [xmin, ymin, xmax, ymax]. */
export function refBounds(b) {
  return [minimise((t) => bez1(b, 0, t)), minimise((t) => bez1(b, 1, t)),
    -minimise((t) => -bez1(b, 0, t)), -minimise((t) => -bez1(b, 1, t))];
}
