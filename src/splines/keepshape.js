// Delete keys keeping the shape (Inkscape's Ctrl+Delete), pure: the curve passed in is never
// changed. Bezier/Hermite: the merged span gets the least-squares cubic of dense samples of the old
// span (Schneider's fit, parameters from the old parametrisation, so a key that subdivision
// inserted is removed exactly); the refitted handle keeps its direction at a smooth key and its
// other handle stays (C1 may become G1). B-spline/Catmull-Rom: least-squares refit of the kept
// neighbours, kept where it measures better than the plain removal.
import { structure, segmentBasis } from './segments.js';
import { segmentBezier } from './bezier.js';
import { chainPoint, createNormalEquations } from './fit.js';
import { handles, withHandles, classify, HAS_HANDLES } from './keys.js';
import { roundingOf } from './tolerance.js';
import { endTolerance } from './topology.js';
import { shapeDistance } from './distance.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const scale = (a, k) => [a[0] * k, a[1] * k];
const norm = (a) => Math.hypot(a[0], a[1]);
const copyKey = (k) => ({ ...k });

const SPAN_SAMPLES = 32; // samples per old segment of a span

/**
 * Delete keys `indices`, refitting each merged span: { curve, deviation, exact, refit }. Bezier and
 * Hermite: each run of deleted keys between two kept keys a, b becomes one segment whose inner
 * controls are the least-squares fit to SPAN_SAMPLES points per old segment, at the parameters the
 * old span gives them (each old segment gets the share of [0, 1] that makes the deleted key's
 * handles continuous: |hOut|/|hIn| is the ratio of the neighbouring shares, as subdivision leaves
 * it; chord length where a handle is missing), then three Newton reparametrisations. Where a or b
 * is smooth (G1/C1, not an open end), its handle keeps its direction and only its length is fitted;
 * its other handle is not touched, so a C1 key whose lengths now differ is labelled G1.
 * B-spline and Catmull-Rom: the keys are removed, then the two kept neighbours (not ends, not
 * corners) are refitted by least squares to the old shape of the segments they shape (fit.js's
 * normal equations, as insertKey does for the B-spline); the refit is kept only where it measures
 * better than the plain removal. deviation: distance.js's shape measure between the old and new
 * segments near the change (Bezier/Hermite: the old span and the new segment), SPAN_SAMPLES a piece.
 */
export function deleteKeepingShape(curve, indices) {
  const n = curve.keys.length, drop = new Set(indices.filter((i) => Number.isInteger(i) && i >= 0 && i < n));
  if (n - drop.size < 2) throw new Error('a curve needs two keys: delete the curve instead');
  if (!drop.size) return { curve, deviation: 0, exact: true, refit: 0 };
  const type = curve.type;
  const keys = curve.keys.map(copyKey);
  const spans = []; // [a, [deleted...], b] in old indices
  for (let a = 0; a < n; a++) {
    if (drop.has(a)) continue;
    let j = a + 1, run = [];
    while (curve.closed ? drop.has(j % n) : j < n && drop.has(j)) { run.push(j % n); j++; }
    if (run.length && (curve.closed || j < n)) spans.push([a, run, j % n]);
  }
  if (HAS_HANDLES(type)) {
    for (const [a, run, b] of spans) {
      const segs = [a, ...run].map((k) => segmentBezier(curve, k));
      const pts = samplesOf(segs, shares(curve, run, segs));
      const [P1, P2] = fitSpan(pts, segs[0][0], segs[segs.length - 1][3], direction(curve, a, 'out'), direction(curve, b, 'in'));
      keys[a] = refitHandle(type, keys[a], 'out', sub(P1, keys[a].p));
      keys[b] = refitHandle(type, keys[b], 'in', sub(P2, keys[b].p));
    }
  }
  const plain = { ...curve, keys: keys.filter((_, i) => !drop.has(i)) };
  const keptIndex = new Map(); let c = 0;
  for (let i = 0; i < n; i++) if (!drop.has(i)) keptIndex.set(i, c++);
  const d0 = measure(curve, plain, spans, keptIndex);
  if (HAS_HANDLES(type) || !spans.length) return { curve: plain, deviation: d0, exact: d0 <= endTolerance(curve), refit: HAS_HANDLES(type) ? spans.length : 0 };
  // B-spline / Catmull-Rom: the least-squares refit of the kept neighbours (as insertKey does for
  // the B-spline), kept only where it beats plain deletion as measured.
  let best = plain, bestD = d0, refit = 0;
  let fitted = plain;
  for (const span of spans) fitted = refitNeighbours(curve, fitted, span, keptIndex);
  if (fitted !== plain) {
    const d1 = measure(curve, fitted, spans, keptIndex);
    if (d1 < bestD) { best = fitted; bestD = d1; refit = spans.length; }
  }
  return { curve: best, deviation: bestD, exact: bestD <= endTolerance(curve), refit };
}

// Least squares of the segments the kept neighbours a, b of a deleted run shape (in `out`) to the
// old segments the run and its neighbours shaped, matched by fraction of the region; ends of an
// open curve and corners stay.
function refitNeighbours(curve, out, [a, run, b], keptIndex) {
  const N = out.keys.length;
  const free = new Set([keptIndex.get(a), keptIndex.get(b)].filter((j) => (out.closed || (j > 0 && j < N - 1)) && out.keys[j].continuity !== 'C0'));
  if (!free.size) return out;
  const touched = regionOf(out, free);
  const oldRegion = regionOf(curve, new Set([a, ...run, b]));
  if (!touched.length || !oldRegion.length) return out;
  const oldPieces = oldRegion.map((k) => segmentBezier(curve, k));
  const s = structure(out), normal = createNormalEquations(N);
  const Q = 24 * touched.length;
  for (let q = 0; q <= Q; q++) {
    const v = q / Q, x = v * touched.length, k = Math.min(Math.floor(x), touched.length - 1);
    // (A centripetal or chordal curve: each segment's matrix at its present knots, linearised.)
    normal.add(segmentBasis(out, touched[k]), s.refs, touched[k], x - k, chainPoint(oldPieces, v), q === 0 || q === Q ? 0.5 : 1);
  }
  const fixed = new Map();
  out.keys.forEach((key, j) => { if (!free.has(j)) fixed.set(j, key.p); });
  let points;
  try { points = normal.solve(fixed); } catch { return out; }
  const keys = out.keys.slice();
  for (const j of free) if (points[j] && Number.isFinite(points[j][0]) && Number.isFinite(points[j][1])) keys[j] = { ...keys[j], p: points[j] };
  return { ...out, keys };
}

// The segments (in order, a wrapped run starting after its gap) whose window holds a key of keysIn.
function regionOf(crv, keysIn) {
  const { refs, count } = structure(crv), list = [];
  for (let k = 0; k < count; k++) if ([0, 1, 2, 3].some((l) => keysIn.has(refs[4 * k + l]))) list.push(k);
  const gap = list.findIndex((k, j) => j > 0 && k !== list[j - 1] + 1);
  if (gap > 0) list.push(...list.splice(0, gap));
  return list;
}

// B-spline / Catmull-Rom: the shape measure between the old and new segments near the deleted
// runs (windows holding a key within two of a run's neighbours).
function measureWindows(curve, out, spans, keptIndex) {
  const n = curve.keys.length, N = out.keys.length;
  const near = (m, from, to, closed) => {
    const set = new Set();
    for (let j = from - 2; j <= to + 2; j++) { const jj = closed ? ((j % m) + m) % m : j; if (jj >= 0 && jj < m) set.add(jj); }
    return set;
  };
  const oldKeys = new Set(), newKeys = new Set();
  for (const [a, , b] of spans) {
    const bb = b < a ? b + n : b;
    for (const j of near(n, a, bb, curve.closed)) oldKeys.add(j);
    const ia = keptIndex.get(a), ib = keptIndex.get(b);
    for (const j of near(N, ia, ib < ia ? ib + N : ib, out.closed)) newKeys.add(j);
  }
  const oldSegs = regionOf(curve, oldKeys).map((k) => segmentBezier(curve, k));
  const newSegs = regionOf(out, newKeys).map((k) => segmentBezier(out, k));
  return shapeDistance(oldSegs, newSegs, { samples: SPAN_SAMPLES });
}

function measure(curve, out, spans, keptIndex) {
  if (!HAS_HANDLES(curve.type)) return measureWindows(curve, out, spans, keptIndex);
  // Bezier / Hermite: only the merged segments changed (a deleted open end changes nothing else).
  const newSegs = spans.map(([a]) => segmentBezier(out, keptIndex.get(a)));
  const oldSegs = spans.flatMap(([a, run]) => [a, ...run].map((k) => segmentBezier(curve, k)));
  return shapeDistance(oldSegs, newSegs, { samples: SPAN_SAMPLES });
}

// Shares of the span's parameter for its old segments [a, ...run]: at a deleted key the ratio of
// the next share to the previous is |hOut| / |hIn| (exact for a key subdivision inserted).
function shares(curve, run, segs) {
  const w = [1];
  run.forEach((k, j) => {
    const [hIn, hOut] = handles(curve.type, curve.keys[k]);
    const li = norm(hIn), lo = norm(hOut);
    const chord = (s) => norm(sub(s[3], s[0])) || 1;
    w.push(li > 0 && lo > 0 ? w[j] * lo / li : w[j] * chord(segs[j + 1]) / chord(segs[j]));
  });
  const total = w.reduce((s, x) => s + x, 0);
  return w.map((x) => x / total);
}

/** [[point, t]]: SPAN_SAMPLES points per old segment with their parameter over the whole span. */
function samplesOf(segs, share) {
  const pts = [];
  let t0 = 0;
  segs.forEach((seg, j) => {
    for (let q = j === 0 ? 0 : 1; q <= SPAN_SAMPLES; q++) pts.push([bezierPoint(seg, q / SPAN_SAMPLES), t0 + share[j] * q / SPAN_SAMPLES]);
    t0 += share[j];
  });
  pts[pts.length - 1][1] = 1;
  return pts;
}

// The unit direction the handle `side` of key i must keep (a smooth key with a neighbour on its
// other side), or null (free).
function direction(curve, i, side) {
  const n = curve.keys.length, key = curve.keys[i];
  const interior = curve.closed || (i > 0 && i < n - 1);
  if (!interior || key.continuity === 'C0' || key.continuity === 'C2') return null;
  const [hIn, hOut] = handles(curve.type, key);
  const h = side === 'out' ? hOut : hIn, L = norm(h);
  if (L > 0) return scale(h, 1 / L);
  const o = side === 'out' ? hIn : hOut, Lo = norm(o);
  return Lo > 0 ? scale(o, -1 / Lo) : null;
}

// A refitted handle keeps its direction at a smooth key (the fit is tangent-constrained), so G1
// holds as it is; a C1 key whose new length differs from its other handle's becomes G1, since
// mirroring the length would reshape the segment on the other side (the shape is what counts).
function refitHandle(type, key, side, h) {
  let [hIn, hOut] = handles(type, key);
  if (side === 'out') hOut = h; else hIn = h;
  const abs = roundingOf(Math.max(Math.abs(key.p[0]), Math.abs(key.p[1])));
  const continuity = key.continuity === 'C1' && classify(hIn, hOut, 1e-9, abs) !== 'C1' ? 'G1' : key.continuity;
  return { ...withHandles(type, key, hIn, hOut), continuity };
}


/**
 * Least squares of the cubic A, P1, P2, D to points pts = [[p, t]], with three Newton steps on the
 * parameters (Schneider 1990). dA / dD: unit directions P1 - A and P2 - D must keep, or null.
 */
function fitSpan(pts, A, D, dA, dD) {
  let P = solveControls(pts, A, D, dA, dD);
  for (let it = 0; it < 3; it++) {
    const bez = [A, P[0], P[1], D];
    pts = pts.map(([p, t], j) => (j === 0 || j === pts.length - 1 ? [p, t] : [p, newton(bez, p, t)]));
    P = solveControls(pts, A, D, dA, dD);
  }
  return P;
}

function solveControls(pts, A, D, dA, dD) {
  // Unknowns: P1 free (x, y) or A + alpha dA; P2 free or D + beta dD. Rows: x and y of each point.
  const cols = [];
  if (dA) cols.push((b1) => [b1 * dA[0], b1 * dA[1]]); else cols.push((b1) => [b1, 0], (b1) => [0, b1]);
  const nA = cols.length;
  if (dD) cols.push((b1, b2) => [b2 * dD[0], b2 * dD[1]]); else cols.push((b1, b2) => [b2, 0], (b1, b2) => [0, b2]);
  const k = cols.length, M = Array.from({ length: k }, () => new Array(k).fill(0)), r = new Array(k).fill(0);
  for (const [p, t] of pts) {
    const s = 1 - t, b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    // Fixed part: b0 A + b3 D, plus the anchors of the constrained handles (A in P1, D in P2).
    const fx = b0 * A[0] + b3 * D[0] + (dA ? b1 * A[0] : 0) + (dD ? b2 * D[0] : 0);
    const fy = b0 * A[1] + b3 * D[1] + (dA ? b1 * A[1] : 0) + (dD ? b2 * D[1] : 0);
    const rowVals = cols.map((c, j) => (j < nA ? c(b1, 0) : c(0, b2)));
    const ex = p[0] - fx, ey = p[1] - fy;
    for (let i = 0; i < k; i++) {
      r[i] += rowVals[i][0] * ex + rowVals[i][1] * ey;
      for (let j = 0; j < k; j++) M[i][j] += rowVals[i][0] * rowVals[j][0] + rowVals[i][1] * rowVals[j][1];
    }
  }
  const x = solve(M, r);
  const P1 = dA ? add(A, scale(dA, x[0])) : [x[0], x[1]];
  const P2 = dD ? add(D, scale(dD, x[nA])) : [x[nA], x[nA + 1]];
  return [P1, P2];
}

function solve(M, r) {
  const k = r.length, a = M.map((row, i) => [...row, r[i]]);
  for (let c = 0; c < k; c++) {
    let p = c;
    for (let i = c + 1; i < k; i++) if (Math.abs(a[i][c]) > Math.abs(a[p][c])) p = i;
    [a[c], a[p]] = [a[p], a[c]];
    if (Math.abs(a[c][c]) < 1e-300) throw new Error('the span is too short to refit');
    for (let i = 0; i < k; i++) {
      if (i === c) continue;
      const f = a[i][c] / a[c][c];
      for (let j = c; j <= k; j++) a[i][j] -= f * a[c][j];
    }
  }
  return a.map((row, i) => row[k] / row[i]);
}

function newton(bez, p, t) {
  const [A, B, C, D] = bez, s = 1 - t;
  const q = bezierPoint(bez, t);
  const d1 = [0, 1].map((c) => 3 * (s * s * (B[c] - A[c]) + 2 * s * t * (C[c] - B[c]) + t * t * (D[c] - C[c])));
  const d2 = [0, 1].map((c) => 6 * (s * (C[c] - 2 * B[c] + A[c]) + t * (D[c] - 2 * C[c] + B[c])));
  const e = sub(q, p);
  const num = e[0] * d1[0] + e[1] * d1[1], den = d1[0] * d1[0] + d1[1] * d1[1] + e[0] * d2[0] + e[1] * d2[1];
  if (!(Math.abs(den) > 0)) return t;
  return Math.min(1, Math.max(0, t - num / den));
}

export function bezierPoint([A, B, C, D], t) {
  const s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return [a * A[0] + b * B[0] + c * C[0] + d * D[0], a * A[1] + b * B[1] + c * C[1] + d * D[1]];
}
