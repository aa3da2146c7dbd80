// Curvature-continuous ("G2") Bezier joints. At a key P with unit tangent T, in handle P - a T and
// out handle P + b T (aligned, as G1), the curvature of the segment arriving at P and of the one
// leaving it are, from B' and B'' of a cubic Bezier at its ends,
//   kappa_in  = (2/3) cross(T, Q1 - P) / a^2     Q1: the previous key's out handle (absolute)
//   kappa_out = (2/3) cross(T, R2 - P) / b^2     R2: the next key's in handle
// (the key's own inner control points cancel out of the cross products). They are equal when
//   b / a = sqrt(h_out / h_in),  h_in = cross(T, Q1 - P),  h_out = cross(T, R2 - P),
// which needs h_in and h_out of one sign: the curve bends the same way on both sides. Both zero
// (straight on both sides) is G2 at any lengths; one sign against the other (an inflection at the
// key) cannot be G2 with the tangent kept, and is refused with that reason. One length is free:
// a key made G2 keeps the sum of its handle lengths; a dragged handle keeps its own length; a key
// whose neighbour moved keeps the length on its far side. Neighbouring G2 keys share segments
// (each one's handle is in the other's formula), so a run of them is solved outward from the
// change, each key from handles already final (see keepCurvature). Pure: curves in, new curves out.
import { handles, withHandles, enforce } from './keys.js';

const cross = (a, b) => a[0] * b[1] - a[1] * b[0];
const norm = (a) => Math.hypot(a[0], a[1]);
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];

/** Why key j of a bezier curve cannot be G2 as it stands, or null when it can. */
export function curvatureProblem(curve, j) {
  const s = sides(curve, j);
  if (!s) return null;
  if (!s.T) return 'its handles are both retracted, so it has no tangent to keep';
  const { hIn, hOut } = s;
  if (hIn === 0 && hOut === 0) return null;
  if (hIn * hOut <= 0) return hIn === 0 || hOut === 0
    ? 'the curve is straight on one side of it and bent on the other'
    : 'the curve bends one way before it and the other way after it (an inflection)';
  return null;
}

// The quantities of the formula at key j: null for an end of an open curve (one side only).
function sides(curve, j) {
  const keys = curve.keys, n = keys.length;
  if (curve.type !== 'bezier' || n < 2 || (!curve.closed && (j === 0 || j === n - 1))) return null;
  if (curve.closed && n < 2) return null;
  const k = keys[j], prev = keys[(j - 1 + n) % n], next = keys[(j + 1) % n];
  const [vIn, vOut] = handles('bezier', k);
  const lo = norm(vOut), li = norm(vIn);
  const dir = lo > 0 ? [vOut[0] / lo, vOut[1] / lo] : li > 0 ? [-vIn[0] / li, -vIn[1] / li] : null;
  if (!dir) return { T: null };
  const P = k.p;
  return { T: dir, a: li, b: lo, hIn: cross(dir, [prev.out[0] - P[0], prev.out[1] - P[1]]), hOut: cross(dir, [next.in[0] - P[0], next.in[1] - P[1]]) };
}

/**
 * Key j with its handle lengths solved for equal curvature on both sides, keeping `keep`: 'in',
 * 'out' (that handle's length) or 'sum' (the two lengths' sum). The key is aligned first (its
 * out handle's direction, else its in handle's). Returns the new key, or null when it cannot be
 * made G2 (curvatureProblem says why) or is an open end.
 */
function solvedKey(curve, j, keep) {
  const s = sides(curve, j);
  if (!s || !s.T) return null;
  const { T, a, b, hIn, hOut } = s;
  let la = a, lb = b;
  if (hIn !== 0 || hOut !== 0) {
    if (!(hIn * hOut > 0)) return null;
    const r = Math.sqrt(hOut / hIn); // b / a
    if (keep === 'in') lb = r * a;
    else if (keep === 'out') la = b / r;
    else { const L = a + b; la = L / (1 + r); lb = (r * L) / (1 + r); }
  }
  const key = curve.keys[j];
  const solved = withHandles('bezier', key, [-T[0] * la, -T[1] * la], [T[0] * lb, T[1] * lb]);
  // The kept handle stays exactly where it is (not rebuilt from its length and direction).
  if (keep === 'out' && b > 0) solved.out = key.out;
  if (keep === 'in' && a > 0) solved.in = key.in;
  return solved;
}

/**
 * The curve with its G2 keys near `changed` (indices of keys that moved or whose handles changed)
 * solved again, exactly, in one pass. A run of consecutive G2 keys couples through its segments
 * (the curvature at a key reads the next key's in handle and the previous key's out handle), so
 * each run is solved outward from a pivot: the first changed key of the run keeps `keep[j]`
 * ('in', 'out'; default 'sum'); the keys after it keep their in handle and solve their out handle,
 * the keys before it keep their out handle and solve their in handle, each in closed form from
 * handles already final. A run touched only from outside keeps, at each touched end, the handle
 * away from the change, so nothing beyond it moves. A closed curve that is G2 all round is a ring:
 * every key's split of its total handle length is solved together (ringSolve). Keys that cannot be G2 as the curve now stands keep
 * their handles (aligned) until an edit makes it possible again.
 */
export function keepCurvature(curve, changed, keep = {}) {
  if (curve.type !== 'bezier') return curve;
  const n = curve.keys.length;
  if (n < 3) return curve;
  const closed = !!curve.closed;
  const wrap = (j) => (closed ? ((j % n) + n) % n : j);
  const moved = new Set();
  for (const j of changed) { const k = wrap(j); if (k >= 0 && k < n) moved.add(k); }
  if (!moved.size) return curve;
  const isG2 = (j) => curve.keys[j].continuity === 'G2' && (closed || (j > 0 && j < n - 1));
  // The common case first, in O(changed): no G2 key among the changed keys and their neighbours.
  let near = false;
  for (const j of moved) if (isG2(j) || (wrap(j - 1) >= 0 && isG2(wrap(j - 1))) || (wrap(j + 1) < n && isG2(wrap(j + 1)))) { near = true; break; }
  if (!near) return curve;
  let out = curve;
  const solve = (j, side) => {
    const key = solvedKey(out, j, side);
    if (!key) return 0;
    const old = out.keys[j];
    const d = Math.max(norm([key.in[0] - old.in[0], key.in[1] - old.in[1]]), norm([key.out[0] - old.out[0], key.out[1] - old.out[1]]));
    if (d === 0) return 0;
    const ks = out.keys.slice();
    ks[j] = key;
    out = { ...out, keys: ks };
    return d / Math.max(norm(sub(old.in, old.p)), norm(sub(old.out, old.p)), 1e-300);
  };
  for (const run of runsOf(n, closed, isG2)) {
    const ring = closed && run.length === n;
    const pivotAt = run.findIndex((j) => moved.has(j));
    if (pivotAt < 0) {
      // Touched from outside only: each touched end keeps its handle away from the change.
      const first = run[0], last = run[run.length - 1];
      const left = moved.has(wrap(first - 1)), right = moved.has(wrap(last + 1));
      if (run.length === 1) { if (left || right) solve(first, left && right ? 'sum' : left ? 'out' : 'in'); continue; }
      if (left) solve(first, 'out');
      if (right) solve(last, 'in');
      continue;
    }
    if (!ring) {
      solve(run[pivotAt], keep[run[pivotAt]] ?? 'sum');
      for (let q = pivotAt + 1; q < run.length; q++) solve(run[q], 'in');
      for (let q = pivotAt - 1; q >= 0; q--) solve(run[q], 'out');
      continue;
    }
    // A ring: every key's split at once, each keeping its total length (ringSolve); a dragged
    // handle's key keeps that handle, solved first, and stays out of the ring's unknowns.
    out = ringSolve(out, run[pivotAt], keep[run[pivotAt]] ?? 'sum') ?? out;
  }
  return out;
}

/**
 * A closed curve that is G2 at every key: every key keeps the sum L_j of its handle lengths (key
 * `fixed` keeps its `side` handle instead, when that is 'in' or 'out') and the splits are solved
 * together. With T_j the unit tangent, b_j the out length, a_j = L_j - b_j the in length, the
 * condition at key j is
 *   F_j = b_j^2 (alpha_j + beta_j b_j-1) - a_j^2 (gamma_j - delta_j a_j+1) = 0,
 *   alpha_j = cross(T_j, P_j-1 - P_j), beta_j = cross(T_j, T_j-1),
 *   gamma_j = cross(T_j, P_j+1 - P_j), delta_j = cross(T_j, T_j+1)
 * (the previous key's out handle is P_j-1 + b_j-1 T_j-1, the next key's in handle P_j+1 -
 * a_j+1 T_j+1). Newton's method on the cyclic tridiagonal system (dense elimination: rings of
 * up to RING keys), each step halved until it lowers the sum of squared scaled residuals and
 * keeps every length positive and every key bending one way. Returns the curve, or null when it
 * does not converge to rounding (the handles then stay as they were).
 */
const RING = 256;
export function ringSolve(curve, fixed = -1, side = 'sum') {
  const keys = curve.keys, n = keys.length;
  if (n > RING) return null;
  const T = [], L = [], b = [];
  for (let j = 0; j < n; j++) {
    const [vIn, vOut] = handles('bezier', keys[j]), lo = norm(vOut), li = norm(vIn);
    if (!(lo > 0) || !(li > 0)) return null;
    T.push([vOut[0] / lo, vOut[1] / lo]); L.push(li + lo); b.push(lo);
  }
  const P = keys.map((k) => k.p), prev = (j) => (j - 1 + n) % n, next = (j) => (j + 1) % n;
  const alpha = P.map((p, j) => cross(T[j], sub(P[prev(j)], p))), beta = T.map((t, j) => cross(t, T[prev(j)]));
  const gamma = P.map((p, j) => cross(T[j], sub(P[next(j)], p))), delta = T.map((t, j) => cross(t, T[next(j)]));
  const scale = L.map((l, j) => l * l * (Math.abs(alpha[j]) + Math.abs(gamma[j])) || 1);
  // The unknown of each key is u_j: its out length b_j (a_j = L_j - u_j), or, where a handle is
  // kept, the other length. db[j], da[j]: the derivatives of b_j and a_j by u_j.
  const a0 = L.map((l, j) => l - b[j]), b0 = b.slice();
  const db = L.map(() => 1), da = L.map(() => -1);
  if (fixed >= 0 && side === 'out') { db[fixed] = 0; da[fixed] = 1; b[fixed] = a0[fixed]; }
  if (fixed >= 0 && side === 'in') { da[fixed] = 0; }
  const bOf = (u, j) => (db[j] === 0 ? b0[j] : u[j]);
  const aOf = (u, j) => (da[j] === 0 ? a0[j] : da[j] === 1 ? u[j] : L[j] - u[j]);
  const evaluate = (us) => {
    let worst = 0, merit = 0;
    const F = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const bj = bOf(us, j), a = aOf(us, j), hin = alpha[j] + beta[j] * bOf(us, prev(j)), hout = gamma[j] - delta[j] * aOf(us, next(j));
      if (!(bj > 0 && a > 0) || !(hin * hout > 0 || (hin === 0 && hout === 0))) return null;
      F[j] = bj * bj * hin - a * a * hout;
      const e = Math.abs(F[j]) / scale[j];
      worst = Math.max(worst, e);
      merit += e * e;
    }
    return { F, worst, merit };
  };
  let r = evaluate(b);
  if (!r) return null;
  for (let it = 0; it < 60 && r.worst > 1e-15; it++) {
    const J = new Float64Array(n * n), rhs = Float64Array.from(r.F, (f) => -f);
    for (let j = 0; j < n; j++) {
      const bj = bOf(b, j), a = aOf(b, j), hin = alpha[j] + beta[j] * bOf(b, prev(j)), hout = gamma[j] - delta[j] * aOf(b, next(j));
      J[j * n + prev(j)] += bj * bj * beta[j] * db[prev(j)];
      J[j * n + j] += 2 * bj * hin * db[j] - 2 * a * hout * da[j];
      J[j * n + next(j)] += a * a * delta[j] * da[next(j)];
    }
    const step = solveDense(J, rhs, n);
    if (!step) return null;
    let t = 1, nb = null, nr = null;
    for (let half = 0; half < 40; half++, t /= 2) {
      nb = b.map((v, j) => v + t * step[j]);
      nr = evaluate(nb);
      if (nr && nr.merit < r.merit) break;
      nr = null;
    }
    if (!nr) return null;
    for (let j = 0; j < n; j++) b[j] = nb[j];
    r = nr;
  }
  if (r.worst > 1e-12) return null;
  return { ...curve, keys: keys.map((k, j) => {
    const key = withHandles('bezier', k, [-T[j][0] * aOf(b, j), -T[j][1] * aOf(b, j)], [T[j][0] * bOf(b, j), T[j][1] * bOf(b, j)]);
    if (j === fixed && side === 'out') key.out = k.out; // the kept handle exactly where it was
    if (j === fixed && side === 'in') key.in = k.in;
    return key;
  }) };
}

/** x with A x = y (A n x n row-major, destroyed), by elimination with partial pivoting; null if singular. */
function solveDense(A, y, n) {
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(A[r * n + c]) > Math.abs(A[p * n + c])) p = r;
    if (!(Math.abs(A[p * n + c]) > 0)) return null;
    if (p !== c) { for (let k = 0; k < n; k++) { const t = A[c * n + k]; A[c * n + k] = A[p * n + k]; A[p * n + k] = t; } const t = y[c]; y[c] = y[p]; y[p] = t; }
    for (let r = c + 1; r < n; r++) {
      const f = A[r * n + c] / A[c * n + c];
      if (f === 0) continue;
      for (let k = c; k < n; k++) A[r * n + k] -= f * A[c * n + k];
      y[r] -= f * y[c];
    }
  }
  const x = new Float64Array(n);
  for (let r = n - 1; r >= 0; r--) {
    let s = y[r];
    for (let k = r + 1; k < n; k++) s -= A[r * n + k] * x[k];
    x[r] = s / A[r * n + r];
  }
  return x;
}

// Maximal runs of consecutive keys for which isG2 holds, each in curve order; on a closed curve a
// run may wrap past the last key, and a curve that is G2 all round is one run of every key.
function runsOf(n, closed, isG2) {
  const runs = [];
  let start = 0;
  if (closed) {
    start = -1;
    for (let j = 0; j < n; j++) if (!isG2(j)) { start = j; break; }
    if (start < 0) return [Array.from({ length: n }, (_, j) => j)];
  }
  let run = [];
  for (let q = 0; q < n; q++) {
    const j = (start + q) % n;
    if (isG2(j)) run.push(j);
    else if (run.length) { runs.push(run); run = []; }
  }
  if (run.length) runs.push(run);
  return runs;
}

/**
 * Key j made G2: aligned (as G1), then its lengths solved keeping their sum, and its G2
 * neighbours solved again. Throws an Error saying why when it cannot be.
 */
export function makeG2(curve, j) {
  const keys = curve.keys.slice(), key = keys[j];
  const [hIn, hOut] = enforce('G1', ...handles('bezier', key));
  keys[j] = { ...withHandles('bezier', key, hIn, hOut), continuity: 'G2' };
  const aligned = { ...curve, keys };
  const why = curvatureProblem(aligned, j);
  if (why) throw new Error(`key ${j + 1} cannot have continuous curvature (G2): ${why}`);
  return keepCurvature(aligned, [j]);
}
