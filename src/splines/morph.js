// Matching two outlines for a morph, pure. Both are taken to Bezier form first (exact from every
// basis: convert.js), then the one with fewer segments is subdivided exactly (de Casteljau: its
// shape does not change) until both have as many segments: each segment is cut into pieces of
// equal arc length, the pieces handed out where they are longest (the segment whose pieces are
// longest gets the next one), so the keys added are spread by arc length. Then the start key and
// the direction of the second are chosen to minimise the total travel of the keys,
//   travel = sum_i |a_i - b_sigma(i)|,
// over every rotation of a closed outline (and the reversal, where allowed). An open outline
// matched with a closed one is matched against the closed one cut open at its start key (a key
// doubled there: the same shape, drawn as an open curve that closes up). Every step is a plain
// list of operations ("ops") that can be made again on another curve of the same structure (the
// other shape keys of a curve that already changes shape).
//   subdivision:  { kind: 'split', cuts: [[segment, [t, ...]], ...] }   (t local, increasing)
//   rotation:     { kind: 'rotate', by: r }                             (closed: key r first)
//   reversal:     { kind: 'reverse' }
//   cut open:     { kind: 'cut', at: r }                                (closed -> open, key r doubled)
import { convert } from './convert.js';
import { toBeziers } from './bezier.js';
import { lengthTable, uAtLength } from './measure.js';
import { reverse as reverseCurve } from './edit.js';
import { classify } from './keys.js';
import { roundingOf } from './tolerance.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];

/** The curve in Bezier form (the same shape; a Bezier curve is returned as it is). */
export function bezierOf(curve) {
  return curve.type === 'bezier' ? curve : convert(curve, 'bezier').curve;
}

/** Segments of a curve (a closed one joins its last key to its first). */
export const segmentsOf = (curve) => (curve.keys.length < 2 ? 0 : curve.closed ? curve.keys.length : curve.keys.length - 1);

/**
 * Where to cut a Bezier curve so that it has `segments` segments: cuts [[segment, [t...]]], each
 * segment into pieces of equal arc length, pieces handed out to the segment whose pieces are
 * longest (ties: the earlier segment). [] when it has that many already.
 */
export function cutsFor(curve, segments) {
  const m = segmentsOf(curve), extra = segments - m;
  if (extra <= 0 || m === 0) return [];
  const table = lengthTable(curve), len = (i) => table[i + 1] - table[i];
  const pieces = new Int32Array(m).fill(1);
  // A max-heap of segments by the length of their pieces.
  const heap = Array.from({ length: m }, (_, i) => i);
  const key = (i) => len(i) / pieces[i];
  const better = (a, b) => key(a) > key(b) || (key(a) === key(b) && a < b);
  const down = (k) => {
    for (;;) {
      const l = 2 * k + 1, r = l + 1;
      let best = k;
      if (l < heap.length && better(heap[l], heap[best])) best = l;
      if (r < heap.length && better(heap[r], heap[best])) best = r;
      if (best === k) return;
      [heap[k], heap[best]] = [heap[best], heap[k]];
      k = best;
    }
  };
  for (let k = (heap.length >> 1) - 1; k >= 0; k--) down(k);
  for (let e = 0; e < extra; e++) { pieces[heap[0]]++; down(0); }
  const out = [];
  for (let i = 0; i < m; i++) {
    if (pieces[i] === 1) continue;
    const ts = [];
    for (let j = 1; j < pieces[i]; j++) {
      // The arc length j / pieces of the way along segment i, as the segment's own t.
      const u = uAtLength(curve, table[i] + (j / pieces[i]) * len(i));
      let t = u * m - i;
      if (!(t > (ts.length ? ts[ts.length - 1] : 0))) t = ts.length ? ts[ts.length - 1] + (1 - ts[ts.length - 1]) * 1e-9 : j / pieces[i];
      ts.push(Math.min(t, 1 - 1e-12));
    }
    out.push([i, ts]);
  }
  return out;
}

/** A Bezier curve cut at `cuts` (cutsFor's form): exact, the shape unchanged. New keys are C1 where their handles are, else G1. */
export function splitAt(curve, cuts) {
  if (!cuts.length) return curve;
  const keys = curve.keys, n = keys.length, at = new Map(cuts);
  const out = [];
  const m = segmentsOf(curve);
  // Each segment's run of keys: its start key (with its out handle cut), the new keys, then the
  // next segment starts at the end key (whose in handle the last piece sets).
  const ins = new Array(n).fill(null); // in handle of key k after its segment before was cut
  for (let i = 0; i < m; i++) {
    const a = keys[i], b = keys[(i + 1) % n];
    let A = a.p, B = a.out, C = b.in, D = b.p;
    const ts = at.get(i);
    const start = { ...a, p: a.p.slice(), in: (ins[i] ?? a.in).slice(), out: a.out.slice() };
    out.push(start);
    if (!ts) continue;
    let t0 = 0;
    for (const t of ts) {
      const s = (t - t0) / (1 - t0), r = 1 - s;
      const P = [r * A[0] + s * B[0], r * A[1] + s * B[1]], Q = [r * B[0] + s * C[0], r * B[1] + s * C[1]], R = [r * C[0] + s * D[0], r * C[1] + s * D[1]];
      const S = [r * P[0] + s * Q[0], r * P[1] + s * Q[1]], T = [r * Q[0] + s * R[0], r * Q[1] + s * R[1]];
      const X = [r * S[0] + s * T[0], r * S[1] + s * T[1]];
      out[out.length - 1].out = P; // the previous key's out handle: the left part's
      const hIn = sub(S, X), hOut = sub(T, X);
      const abs = roundingOf(Math.max(Math.abs(X[0]), Math.abs(X[1])));
      out.push({ p: X, in: S, out: T, continuity: classify(hIn, hOut, 1e-9, abs) === 'C1' ? 'C1' : 'G1' });
      A = X; B = T; C = R; t0 = t;
    }
    // The end key's in handle is the last piece's.
    ins[(i + 1) % n] = C;
  }
  if (!curve.closed) out.push({ ...keys[n - 1], p: keys[n - 1].p.slice(), in: (ins[n - 1] ?? keys[n - 1].in).slice(), out: keys[n - 1].out.slice() });
  else out[0].in = (ins[0] ?? keys[0].in).slice();
  return { ...curve, keys: out };
}

/** A closed curve whose key r comes first (the same shape). */
export function rotate(curve, r) {
  const n = curve.keys.length, k = ((r % n) + n) % n;
  return k === 0 ? curve : { ...curve, keys: [...curve.keys.slice(k), ...curve.keys.slice(0, k)] };
}

/** A closed Bezier curve cut open at key r: n + 1 keys, key r first and again last (the same shape). */
export function cutOpen(curve, r) {
  const c = rotate(curve, r), first = c.keys[0];
  const keys = [{ ...first, in: first.p.slice() }, ...c.keys.slice(1), { ...first, p: first.p.slice(), in: first.in.slice(), out: first.p.slice() }];
  return { ...c, closed: false, keys };
}

/** Makes op (see the header) on a Bezier curve. */
export function applyOp(curve, op) {
  if (op.kind === 'split') return splitAt(curve, op.cuts);
  if (op.kind === 'rotate') return rotate(curve, op.by);
  if (op.kind === 'reverse') return reverseCurve(curve);
  if (op.kind === 'cut') return cutOpen(curve, op.at);
  if (op.kind === 'bezier') return bezierOf(curve);
  throw new Error(`unknown morph operation ${op.kind}`);
}

export const applyOps = (curve, ops) => ops.reduce(applyOp, curve);

/** Total travel sum_i |a_i - b_i| of two key lists of the same length. */
export function travel(a, b) {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += Math.hypot(a[i].p[0] - b[i].p[0], a[i].p[1] - b[i].p[1]);
  return s;
}

/**
 * The rotation r and direction of b's keys (b.keys[(i + r) mod n], on b reversed when `reversed`)
 * that make the least travel from a's keys: { rotation, reversed, travel }. Closed outlines try
 * every rotation; `cut` tries every rotation of a closed b cut open there (against an open a);
 * `rotations: false` tries none. Ties keep the earlier candidate (no reversal, smaller r).
 */
export function bestStart(a, b, { rotations = true, reversal = true, cut = false } = {}) {
  const A = a.keys, n = A.length;
  const ax = new Float64Array(n), ay = new Float64Array(n);
  for (let i = 0; i < n; i++) { ax[i] = A[i].p[0]; ay[i] = A[i].p[1]; }
  let best = { rotation: 0, reversed: false, travel: Infinity };
  for (const reversed of reversal ? [false, true] : [false]) {
    const B = (reversed ? reverseCurve(b) : b).keys, m = B.length;
    const bx = new Float64Array(m), by = new Float64Array(m);
    for (let j = 0; j < m; j++) { bx[j] = B[j].p[0]; by[j] = B[j].p[1]; }
    const R = rotations || cut ? m : 1;
    for (let r = 0; r < R; r++) {
      // Key i of a against key (i + r) mod m of b (b cut open at r: keys r, ..., r - 1 and r again).
      let s = 0;
      for (let i = 0; i < n; i++) { const j = (i + r) % m; const dx = ax[i] - bx[j], dy = ay[i] - by[j]; s += Math.sqrt(dx * dx + dy * dy); if (s >= best.travel) break; }
      if (s < best.travel) best = { rotation: r, reversed, travel: s };
    }
  }
  return best;
}

/**
 * Matches outline b to outline a: { source, target, sourceOps, targetOps, closed, count, start,
 * notes }. source and target are Bezier curves of the same key count and closedness (source is a,
 * target b, each with its ops made); sourceOps make `source` from a (to be made on a's other
 * shape keys too). `start`: { rotation, reversed, travel } of the target. Options: reversal (try
 * the other direction; false keeps b's direction, as a nonzero compound's holes need), start (a
 * rotation to use instead of the best, e.g. the start point the person dragged), names for notes.
 */
export function matchOutlines(a, b, { reversal = true, start = null, names = ['the first', 'the second'] } = {}) {
  const notes = [];
  let A = bezierOf(a), B = bezierOf(b);
  const sourceOps = a.type === 'bezier' ? [] : [{ kind: 'bezier' }], targetOps = b.type === 'bezier' ? [] : [{ kind: 'bezier' }];
  if (a.type !== 'bezier') notes.push(`${names[0]} becomes Bezier (the same shape)`);
  // An open outline and a closed one: the closed one is cut open (at the start key chosen below).
  const cutTarget = !a.closed && !!b.closed, cutSource = !!a.closed && !b.closed;
  const mA = segmentsOf(A), mB = segmentsOf(B), M = Math.max(mA, mB);
  if (mA < M) { const cuts = cutsFor(A, M); A = splitAt(A, cuts); sourceOps.push({ kind: 'split', cuts }); notes.push(`${names[0]} gets ${M - mA} more keys (the same shape)`); }
  if (mB < M) { const cuts = cutsFor(B, M); B = splitAt(B, cuts); targetOps.push({ kind: 'split', cuts }); }
  if (cutSource) {
    // a closed, b open: a is cut open at the key nearest b's start (its shape stays; b keeps its direction choice).
    let k = 0, d = Infinity;
    A.keys.forEach((q, i) => { const e = Math.hypot(q.p[0] - B.keys[0].p[0], q.p[1] - B.keys[0].p[1]); if (e < d) { d = e; k = i; } });
    A = cutOpen(A, k); sourceOps.push({ kind: 'cut', at: k });
    notes.push(`${names[0]} is closed and ${names[1]} open: ${names[0]} is cut open at its key nearest the start of ${names[1]} (a doubled key there: the same shape, drawn open)`);
  }
  let s;
  if (start) s = { rotation: start.rotation ?? 0, reversed: !!start.reversed, travel: NaN };
  else if (cutTarget) s = bestStart(A, B, { cut: true, reversal });
  else s = bestStart(A, B, { rotations: !!B.closed, reversal });
  if (s.reversed) { B = reverseCurve(B); targetOps.push({ kind: 'reverse' }); }
  if (cutTarget) { B = cutOpen(B, s.rotation); targetOps.push({ kind: 'cut', at: s.rotation }); notes.push(`${names[0]} is open and ${names[1]} closed: ${names[1]} is cut open at its start point (marker 1), so the morph ends on an open curve that closes up there`); }
  else if (B.closed && s.rotation) { B = rotate(B, s.rotation); targetOps.push({ kind: 'rotate', by: s.rotation }); }
  if (!Number.isFinite(s.travel)) s.travel = travel(A.keys, B.keys);
  return { source: A, target: B, sourceOps, targetOps, closed: !!A.closed, count: A.keys.length, start: s, notes };
}

/** Signed area of a closed Bezier outline (positive clockwise on screen, y down), exact (Green's theorem on each cubic). */
export function signedArea(curve) {
  let s = 0;
  for (const [p0, p1, p2, p3] of closedPieces(curve)) {
    // Half the integral of x dy - y dx over a cubic Bezier, in its control points.
    const x0 = p0[0], y0 = p0[1], x1 = p1[0], y1 = p1[1], x2 = p2[0], y2 = p2[1], x3 = p3[0], y3 = p3[1];
    s += (6 * (x0 * y1 - x1 * y0) + 3 * (x0 * y2 - x2 * y0) + (x0 * y3 - x3 * y0)
      + 3 * (x1 * y2 - x2 * y1) + 3 * (x1 * y3 - x3 * y1) + 6 * (x2 * y3 - x3 * y2)) / 20;
  }
  return s;
}

/** The centroid of an outline's samples (16 a piece): where it is, for pairing contours. */
export function centroidOf(curve) {
  let x = 0, y = 0, k = 0;
  for (const [p0, p1, p2, p3] of closedPieces(curve)) {
    for (let q = 0; q < 16; q++) {
      const t = q / 16, s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
      x += a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0]; y += a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]; k++;
    }
  }
  return k ? [x / k, y / k] : [curve.keys[0]?.p[0] ?? 0, curve.keys[0]?.p[1] ?? 0];
}

// The Bezier pieces of an outline, an open one closed by a straight segment (as a fill closes it).
function closedPieces(curve) {
  const pieces = toBeziers(curve);
  if (!curve.closed && curve.keys.length >= 2) {
    const a = curve.keys[curve.keys.length - 1].p, b = curve.keys[0].p;
    pieces.push([a, [a[0] + (b[0] - a[0]) / 3, a[1] + (b[1] - a[1]) / 3], [a[0] + 2 * (b[0] - a[0]) / 3, a[1] + 2 * (b[1] - a[1]) / 3], b]);
  }
  return pieces;
}

/**
 * Pairs the contours of two compound shapes (letters with holes: "O" to "8") by area and place:
 * the assignment of least total cost |area_i - area_j| / S^2 + |c_i - c_j| / S (S the size of
 * both), found exactly (Hungarian method). Returns { pairs: [[i, j]], onlyA: [i], onlyB: [j] }.
 */
export function pairContours(as, bs) {
  const fa = as.map((c) => ({ area: Math.abs(signedArea(c)), at: centroidOf(c) }));
  const fb = bs.map((c) => ({ area: Math.abs(signedArea(c)), at: centroidOf(c) }));
  const all = [...fa, ...fb];
  const S = Math.sqrt(Math.max(1e-12, all.reduce((m, f) => Math.max(m, f.area), 0))) || 1;
  const cost = fa.map((p) => fb.map((q) => Math.abs(p.area - q.area) / (S * S) + Math.hypot(p.at[0] - q.at[0], p.at[1] - q.at[1]) / S));
  const assign = hungarian(cost);
  const pairs = [], usedB = new Set();
  assign.forEach((j, i) => { if (j >= 0) { pairs.push([i, j]); usedB.add(j); } });
  return { pairs, onlyA: assign.map((j, i) => (j < 0 ? i : -1)).filter((i) => i >= 0), onlyB: bs.map((_, j) => j).filter((j) => !usedB.has(j)) };
}

/** The least-cost assignment of rows to columns of a rectangular cost matrix: row -> column, or -1. */
export function hungarian(cost) {
  const rows = cost.length, cols = rows ? cost[0].length : 0, n = Math.max(rows, cols);
  if (!rows || !cols) return new Array(rows).fill(-1);
  const big = 1 + cost.flat().reduce((m, v) => Math.max(m, v), 0) * 2;
  const c = (i, j) => (i < rows && j < cols ? cost[i][j] : big);
  // Jonker-Volgenant style potentials (the classic O(n^3) Hungarian algorithm), 1-based.
  const u = new Float64Array(n + 1), v = new Float64Array(n + 1), p = new Int32Array(n + 1), way = new Int32Array(n + 1);
  for (let i = 1; i <= n; i++) {
    p[0] = i;
    let j0 = 0;
    const minv = new Float64Array(n + 1).fill(Infinity), used = new Uint8Array(n + 1);
    do {
      used[j0] = 1;
      const i0 = p[j0];
      let delta = Infinity, j1 = 0;
      for (let j = 1; j <= n; j++) {
        if (used[j]) continue;
        const cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) { minv[j] = cur; way[j] = j0; }
        if (minv[j] < delta) { delta = minv[j]; j1 = j; }
      }
      for (let j = 0; j <= n; j++) {
        if (used[j]) { u[p[j]] += delta; v[j] -= delta; } else minv[j] -= delta;
      }
      j0 = j1;
    } while (p[j0] !== 0);
    do { const j1 = way[j0]; p[j0] = p[j1]; j0 = j1; } while (j0);
  }
  const out = new Array(rows).fill(-1);
  for (let j = 1; j <= n; j++) if (p[j] - 1 < rows && j - 1 < cols) out[p[j] - 1] = j - 1;
  return out;
}
