// Freehand strokes to Bezier keys: Schneider's algorithm ("An Algorithm for Automatically Fitting
// Digitized Curves", Graphics Gems, 1990) with a guaranteed maximum error.
//   1. Samples closer than a hair to the previous one are dropped (no zero chords).
//   2. Corners: where the stroke turns by more than `cornerAngle` degrees, measured between the
//      directions to the samples about `window` away on either side (so jitter does not count);
//      only the sharpest sample within a window is kept. Corners split the stroke into pieces.
//   3. Each piece: chord-length parameters u_i, then the least-squares cubic with its handles
//      along the tangents estimated at the piece's ends, Newton-Raphson reparametrisation, and a
//      split at the sample of largest error (sharing the tangent estimated there) until it fits;
//      among samples nearly as bad, the one nearest the middle (balanced halves). A closed loop
//      without corners is halved first at the sample farthest from its start.
//   4. A cubic is accepted only when every sample of its range lies within `tolerance` of it (the
//      parametric error |Q(u_i) - d_i| bounds the true distance; where it does not settle it, the
//      exact nearest point of nearest.js does), and the cubic stays within `tolerance` of the
//      stroke's polyline at dense points (no loops or overshoots between samples). A range of two
//      samples always fits: its handles shrink towards the chord until it does.
//   5. Smooth joints are tried with length-matched handles (C1: hOut = -hIn as stored, to 1e-12 of
//      the key's magnitude), with the neighbours' other handles refitted where they are free; when
//      that breaks the tolerance they keep aligned handles of free lengths (G1). Corners and the
//      ends of an open stroke are C0.
// A stroke ending within `closeDistance` of its start (0: never) becomes a closed curve.
import { nearest } from './nearest.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const scale = (a, k) => [a[0] * k, a[1] * k];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
const unit = (a) => { const l = Math.hypot(a[0], a[1]); return l > 0 ? [a[0] / l, a[1] / l] : [0, 0]; };

const bez = (b, t) => {
  const s = 1 - t, c0 = s * s * s, c1 = 3 * s * s * t, c2 = 3 * s * t * t, c3 = t * t * t;
  return [c0 * b[0][0] + c1 * b[1][0] + c2 * b[2][0] + c3 * b[3][0], c0 * b[0][1] + c1 * b[1][1] + c2 * b[2][1] + c3 * b[3][1]];
};
const bez1 = (b, t) => {
  const s = 1 - t, c0 = 3 * s * s, c1 = 6 * s * t, c2 = 3 * t * t;
  return [c0 * (b[1][0] - b[0][0]) + c1 * (b[2][0] - b[1][0]) + c2 * (b[3][0] - b[2][0]),
    c0 * (b[1][1] - b[0][1]) + c1 * (b[2][1] - b[1][1]) + c2 * (b[3][1] - b[2][1])];
};
const bez2 = (b, t) => {
  const s = 1 - t;
  return [6 * s * (b[2][0] - 2 * b[1][0] + b[0][0]) + 6 * t * (b[3][0] - 2 * b[2][0] + b[1][0]),
    6 * s * (b[2][1] - 2 * b[1][1] + b[0][1]) + 6 * t * (b[3][1] - 2 * b[2][1] + b[1][1])];
};

/** The one-segment Bezier curve of control points b, in the document's shape. */
const segmentCurve = (b) => ({
  type: 'bezier', closed: false,
  keys: [{ p: b[0], in: b[0], out: b[1], continuity: 'C0' }, { p: b[3], in: b[2], out: b[3], continuity: 'C0' }],
});

/** Distance from q to the segment a-b. */
function toChord(q, a, b) {
  const ab = sub(b, a), l2 = dot(ab, ab);
  const t = l2 > 0 ? Math.min(1, Math.max(0, dot(sub(q, a), ab) / l2)) : 0;
  return dist(q, add(a, scale(ab, t)));
}

/**
 * Fit a stroke. samples: [[x, y], ...] in document units; options { tolerance (> 0, required),
 * cornerAngle (degrees, default 60), window (default 4 tolerances), closeDistance (default 0) }.
 * Returns { keys: [{ p, in, out, continuity }], closed }: Bezier keys ready for a document.
 */
export function fitStroke(samples, { tolerance, cornerAngle = 60, window: win = 4 * tolerance, closeDistance = 0 } = {}) {
  if (!(tolerance > 0) || !Number.isFinite(tolerance)) throw new RangeError('fitStroke: tolerance must be a positive number');
  if (!Array.isArray(samples)) throw new TypeError('fitStroke: samples must be an array of [x, y] points');
  const pts = [];
  for (const s of samples) {
    if (!Array.isArray(s) || !Number.isFinite(s[0]) || !Number.isFinite(s[1])) throw new TypeError('fitStroke: every sample must be [x, y] with finite numbers');
    const last = pts[pts.length - 1];
    // Repeats (a pointer at rest) would make zero chords; a hair is far below any tolerance.
    if (!last || dist(last, s) > 1e-9 * (tolerance + Math.abs(s[0]) + Math.abs(s[1]))) pts.push([s[0], s[1]]);
  }
  if (pts.length === 0) return { keys: [], closed: false };
  const key = (p, i, o, continuity) => ({ p: p.slice(), in: i.slice(), out: o.slice(), continuity });
  if (pts.length === 1) return { keys: [key(pts[0], pts[0], pts[0], 'C0')], closed: false };
  const extent = Math.max(...pts.map((p) => dist(p, pts[0])));
  const closed = closeDistance > 0 && pts.length >= 4 && dist(pts[0], pts[pts.length - 1]) <= closeDistance && extent > 2 * closeDistance;
  // A closed stroke returns to its first sample: that repeat is the closing point, not a sample.
  if (closed && dist(pts[0], pts[pts.length - 1]) <= 1e-9 * (tolerance + Math.abs(pts[0][0]) + Math.abs(pts[0][1]))) pts.pop();
  if (pts.length === 2 && !closed) {
    const [a, b] = pts, third = scale(sub(b, a), 1 / 3);
    return { keys: [key(a, a, add(a, third), 'C0'), key(b, sub(b, third), b, 'C0')], closed: false };
  }
  const fitter = new Fitter(tolerance, win);
  return closed ? fitter.closed(pts, cornerAngle) : fitter.open(pts, cornerAngle);
}

class Fitter {
  constructor(tolerance, win) { this.tol = tolerance; this.win = Math.max(win, tolerance); }

  open(d, cornerAngle) {
    const corners = findCorners(d, false, this.win, cornerAngle);
    const cuts = [0, ...corners, d.length - 1];
    const joints = []; // per joint between pieces' segments: 'corner' | 'smooth'
    const segs = [];
    for (let k = 0; k + 1 < cuts.length; k++) {
      const a = cuts[k], b = cuts[k + 1];
      const piece = this.fit(d, a, b, this.endTangent(d, a, b, 1), this.endTangent(d, b, a, -1), true, true);
      if (segs.length) joints.push('corner');
      for (let j = 0; j < piece.length; j++) { if (j) joints.push('smooth'); segs.push(piece[j]); }
    }
    return { keys: this.keys(d, segs, joints, false), closed: false };
  }

  closed(pts, cornerAngle) {
    // The closing chord joins the last sample to the first, which is repeated at the end.
    const corners = findCorners(pts, true, this.win, cornerAngle);
    const n = pts.length;
    const start = corners.length ? corners[0] : 0;
    const d = [...pts.slice(start), ...pts.slice(0, start), pts[start]];
    const cuts = [...corners.map((c) => (c - start + n) % n), n];
    const segs = [], joints = [];
    if (!corners.length) {
      // No corner: the loop is smooth where it closes too, with one tangent for both ends.
      let f = 1, r = n - 1;
      while (f < n - 1 && dist(d[f], d[0]) < this.win) f++;
      while (r > 1 && dist(d[r], d[0]) < this.win) r--;
      const t = unit(sub(d[f], d[r]));
      // One cubic cannot close a loop: the loop is halved first at the sample farthest from the
      // start, so a round stroke gets balanced segments (which length-matched handles need).
      let mid = 1;
      for (let i = 1; i < n; i++) if (dist(d[i], d[0]) > dist(d[mid], d[0])) mid = i;
      const tc = unit(sub(d[this.reachIn(d, mid, -1, 0)], d[this.reachIn(d, mid, 1, n)]));
      const piece = mid > 0 && mid < n && (tc[0] || tc[1])
        ? [...this.fit(d, 0, mid, t, tc, false, false), ...this.fit(d, mid, n, scale(tc, -1), scale(t, -1), false, false)]
        : this.fit(d, 0, n, t, scale(t, -1), false, false);
      for (let j = 0; j < piece.length; j++) { if (j) joints.push('smooth'); segs.push(piece[j]); }
      joints.push('smooth');
    } else {
      for (let k = 0; k + 1 < cuts.length; k++) {
        const a = cuts[k], b = cuts[k + 1];
        const piece = this.fit(d, a, b, this.endTangent(d, a, b, 1), this.endTangent(d, b, a, -1), true, true);
        if (segs.length) joints.push('corner');
        for (let j = 0; j < piece.length; j++) { if (j) joints.push('smooth'); segs.push(piece[j]); }
      }
      joints.push('corner');
    }
    return { keys: this.keys(d, segs, joints, true), closed: true };
  }

  /** The unit tangent at end a of the piece a..b, pointing into the piece. */
  endTangent(d, a, b, step) {
    let j = a;
    while (j !== b && dist(d[j], d[a]) < this.win) j += step;
    return unit(sub(d[j], d[a]));
  }

  /** Bezier segments { b: [P0, P1, P2, P3], range: [first, last], free1, free2 } through d[first] .. d[last] within the tolerance. */
  fit(d, first, last, t1, t2, free1, free2) {
    if (last - first === 1) return [{ b: this.twoPoints(d, first, last, t1, t2), range: [first, last], free1, free2 }];
    let u = chordParameters(d, first, last);
    let b = leastSquares(d, first, last, u, t1, t2, free1, free2);
    let [err, split] = maxError(d, first, last, b, u);
    if (err <= this.tol && this.hugs(d, first, last, b)) return [{ b, range: [first, last], free1, free2 }];
    // Schneider reparametrises only when the error is small (4 tolerances). A few passes beyond
    // that find the single cubic of a cleanly drawn arc more often; a far miss is split instead.
    const passes = err <= 4 * this.tol || last - first < 400 ? 20 : 0;
    for (let it = 0; it < passes; it++) {
      const u2 = reparametrise(d, first, last, b, u);
      const b2 = leastSquares(d, first, last, u2, t1, t2, free1, free2);
      const [e2, s2] = maxError(d, first, last, b2, u2);
      if (e2 > err && it > 0) break;
      const gain = err - e2;
      u = u2; b = b2; err = e2; split = s2;
      if (err <= this.tol || gain < 1e-3 * err) break;
    }
    // The parametric error only bounds the distance: the exact nearest points may settle it.
    // Newton has brought the parameters near the nearest points, so the parametric error is close
    // to the true one: only a near miss is worth the exact check.
    if (err <= 2 * this.tol && this.within(d, first, last, b, u) && this.hugs(d, first, last, b)) return [{ b, range: [first, last], free1, free2 }];
    split = Math.min(last - 1, Math.max(first + 1, split));
    const tc = unit(sub(d[this.reachIn(d, split, -1, first)], d[this.reachIn(d, split, 1, last)]));
    const centre = tc[0] || tc[1] ? tc : unit(sub(d[split - 1], d[split + 1]));
    return [...this.fit(d, first, split, t1, centre, free1, false), ...this.fit(d, split, last, scale(centre, -1), t2, false, free2)];
  }

  /** The sample a window away from i towards `bound` (never past it). */
  reachIn(d, i, step, bound) {
    let j = i;
    while (j !== bound && dist(d[j], d[i]) < this.win / 2) j += step;
    return j;
  }

  /** Two samples: handles along the tangents, shortened until the segment hugs the chord. */
  twoPoints(d, a, b, t1, t2) {
    const L = dist(d[a], d[b]) / 3;
    for (let k = 0; k < 60; k++) {
      const alpha = k === 59 ? 0 : L / 2 ** k;
      const seg = [d[a], add(d[a], scale(t1, alpha)), add(d[b], scale(t2, alpha)), d[b]];
      if (this.hugs(d, a, b, seg)) return seg;
    }
    return [d[a], d[a], d[b], d[b]];
  }

  /** Every sample of first..last within the tolerance of segment b (exact nearest points where needed). */
  within(d, first, last, b, u) {
    let curve = null;
    for (let i = first + 1; i < last; i++) {
      if (dist(bez(b, u[i - first]), d[i]) <= this.tol) continue;
      curve ??= segmentCurve(b);
      if (nearest(curve, d[i]).distance > this.tol) return false;
    }
    return true;
  }

  /** Segment b stays within the tolerance of the polyline d[first..last] at dense points. */
  hugs(d, first, last, b) {
    const m = Math.max(16, 6 * (last - first));
    let near = first; // the chord nearest the last point checked: a hint, every chord is tried when it fails
    for (let k = 1; k < m; k++) {
      const q = bez(b, k / m);
      if (toChord(q, d[near], d[near + 1]) <= this.tol) continue;
      if (near + 2 <= last && toChord(q, d[near + 1], d[near + 2]) <= this.tol) { near++; continue; }
      let best = Infinity;
      for (let i = first; i < last; i++) {
        const e = toChord(q, d[i], d[i + 1]);
        if (e < best) { best = e; near = i; }
      }
      if (best > this.tol) return false;
    }
    return true;
  }

  /** Keys from consecutive segments; joints[j] is the kind of the joint after segment j. */
  keys(d, segs, joints, closed) {
    const n = segs.length, labels = new Array(closed ? n : n + 1).fill('C0');
    const done = new Set();
    for (let j = 0; j < (closed ? n : n - 1); j++) {
      if (joints[j] !== 'smooth') continue;
      const ki = (j + 1) % labels.length;
      // The right segment's far handle may be refitted only while its own joint is still to come.
      labels[ki] = this.smoothJoint(d, segs[j], segs[(j + 1) % n], !done.has((j + 2) % labels.length));
      done.add(ki);
    }
    const pt = (a) => [a[0] + 0, a[1] + 0]; // (+ 0 turns -0 into 0: the document's normal form)
    const keys = segs.map((s, i) => {
      const inH = i > 0 ? segs[i - 1].b[2] : closed ? segs[n - 1].b[2] : s.b[0];
      return { p: pt(s.b[0]), in: pt(inH), out: pt(s.b[1]), continuity: labels[i] };
    });
    if (!closed) { const s = segs[n - 1].b; keys.push({ p: pt(s[3]), in: pt(s[2]), out: pt(s[3]), continuity: 'C0' }); }
    return keys;
  }

  /**
   * The joint between segments left and right: 'C1' with length-matched handles (hOut = -hIn as
   * stored) when both neighbours still fit, refitting their other handles where they are free to
   * move; else 'G1' (the aligned handles of the fit). Updates left.b and right.b for C1.
   */
  smoothJoint(d, left, right, rightFree) {
    const p = left.b[3], hIn = sub(left.b[2], p), hOut = sub(right.b[1], p);
    const li = Math.hypot(hIn[0], hIn[1]), lo = Math.hypot(hOut[0], hOut[1]);
    if (!(li > 0 && lo > 0)) return 'C0';
    const dir = unit(sub(hOut, hIn));
    // Lengths between the two, nearest their mean first.
    const lengths = Array.from({ length: 9 }, (_, i) => li + ((lo - li) * i) / 8).sort((a, b) => Math.abs(a - (li + lo) / 2) - Math.abs(b - (li + lo) / 2));
    const far = unit(sub(right.b[2], right.b[3]));
    for (const refit of [false, true]) {
      for (const L of lengths) {
        const w = scale(dir, L), inP = sub(p, w), outP = add(p, w);
        // Rounding of p ± w: the stored handles must be symmetric to 1e-12 of the key's magnitude.
        const sym = Math.hypot(inP[0] - p[0] + (outP[0] - p[0]), inP[1] - p[1] + (outP[1] - p[1]));
        if (sym > 1e-12 * Math.max(1, Math.abs(p[0]), Math.abs(p[1]))) continue;
        let a = [left.b[0], left.b[1], inP, p], b = [p, outP, right.b[2], right.b[3]];
        if (refit) {
          if (left.free1) a = refitSegment(d, left.range, a, FREE, { fixed: inP });
          if (rightFree && (right.free2 || far[0] || far[1])) b = refitSegment(d, right.range, b, { fixed: outP }, right.free2 ? FREE : { dir: far });
          if (!a || !b) continue;
        }
        if (this.segmentFits(d, left.range, a) && this.segmentFits(d, right.range, b)) {
          left.b = a; right.b = b;
          return 'C1';
        }
      }
    }
    return 'G1';
  }

  segmentFits(d, [first, last], b) {
    const u = chordParameters(d, first, last);
    return this.within(d, first, last, b, reparametrise(d, first, last, b, u)) && this.hugs(d, first, last, b);
  }
}

/** Corner sample indices, increasing (closed strokes: cyclic neighbours). */
function findCorners(d, closed, win, cornerAngle) {
  const n = d.length, limit = (cornerAngle * Math.PI) / 180;
  const at = (i) => d[((i % n) + n) % n];
  const cand = [];
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); i++) {
    let a = i, b = i, ok = false;
    for (let k = 0; k < n; k++) { a--; if (!closed && a < 0) break; if (dist(at(a), d[i]) >= win) { ok = true; break; } }
    if (!ok) continue;
    ok = false;
    for (let k = 0; k < n; k++) { b++; if (!closed && b >= n) break; if (dist(at(b), d[i]) >= win) { ok = true; break; } }
    if (!ok) continue;
    const u = unit(sub(d[i], at(a))), v = unit(sub(at(b), d[i]));
    const turn = Math.acos(Math.max(-1, Math.min(1, dot(u, v))));
    if (turn >= limit) cand.push([turn, i]);
  }
  cand.sort((x, y) => y[0] - x[0]);
  const kept = [];
  for (const [, i] of cand) if (kept.every((j) => dist(d[i], d[j]) >= win)) kept.push(i);
  return kept.sort((x, y) => x - y);
}

function chordParameters(d, first, last) {
  const u = [0];
  for (let i = first + 1; i <= last; i++) u.push(u[u.length - 1] + dist(d[i], d[i - 1]));
  const total = u[u.length - 1];
  return u.map((v) => v / total);
}

/**
 * Schneider's least squares for the inner control points: a handle with a tangent (t1 at d[first],
 * t2 at d[last]) has only its length free; a free end (null: a corner or an end of the stroke,
 * where nothing else shares the tangent) has both coordinates free.
 */
function leastSquares(d, first, last, u, t1, t2, free1, free2) {
  const P0 = d[first], P3 = d[last];
  // Unknowns: [x1, y1] or [alpha1], then [x2, y2] or [alpha2]. Each sample adds one row for x and
  // one for y; ax[j], ay[j] are the weights of unknown j in them.
  const n1 = free1 ? 2 : 1, m = n1 + (free2 ? 2 : 1);
  const N = Array.from({ length: m }, () => new Float64Array(m + 1));
  const ax = new Float64Array(m), ay = new Float64Array(m);
  for (let i = first; i <= last; i++) {
    const t = u[i - first], s = 1 - t;
    const b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    // The fixed part: P0 and P3, and where a handle has a tangent, its base point.
    const w0 = b0 + (free1 ? 0 : b1), w3 = b3 + (free2 ? 0 : b2);
    const rx = d[i][0] - w0 * P0[0] - w3 * P3[0], ry = d[i][1] - w0 * P0[1] - w3 * P3[1];
    if (free1) { ax[0] = b1; ay[0] = 0; ax[1] = 0; ay[1] = b1; } else { ax[0] = b1 * t1[0]; ay[0] = b1 * t1[1]; }
    if (free2) { ax[n1] = b2; ay[n1] = 0; ax[n1 + 1] = 0; ay[n1 + 1] = b2; } else { ax[n1] = b2 * t2[0]; ay[n1] = b2 * t2[1]; }
    for (let j = 0; j < m; j++) {
      const row = N[j];
      for (let k = 0; k < m; k++) row[k] += ax[j] * ax[k] + ay[j] * ay[k];
      row[m] += ax[j] * rx + ay[j] * ry;
    }
  }
  const z = solve(N);
  const seg = dist(P0, P3), eps = 1e-6 * seg;
  let P1, P2;
  if (z && z.every(Number.isFinite)) {
    P1 = free1 ? [z[0], z[1]] : add(P0, scale(t1, z[0]));
    P2 = free2 ? [z[n1], z[n1 + 1]] : add(P3, scale(t2, z[n1]));
  }
  // Degenerate or backwards handles: Wu and Barsky's heuristic, a third of the chord.
  if (!P1 || (!free1 && !(z[0] > eps)) || (!free2 && !(z[n1] > eps))) {
    P1 = add(P0, scale(t1, seg / 3)); P2 = add(P3, scale(t2, seg / 3));
  }
  return [P0, P1, P2, P3];
}

const FREE = { free: true };

/**
 * Segment b of samples d[first..last] with its inner control points refitted by least squares,
 * each end given as { fixed: point }, { dir: unit tangent } (its length free, kept positive) or
 * FREE; the parameters follow by Newton passes. null when there is no such fit.
 */
function refitSegment(d, [first, last], b, s1, s2) {
  let u = reparametrise(d, first, last, b, chordParameters(d, first, last));
  let out = b;
  for (let pass = 0; pass < 3; pass++) {
    out = solveHandles(d, first, last, u, out[0], out[3], s1, s2);
    if (!out) return null;
    u = reparametrise(d, first, last, out, u);
  }
  return out;
}

function solveHandles(d, first, last, u, P0, P3, s1, s2) {
  const cols1 = s1.free ? 2 : s1.dir ? 1 : 0, m = cols1 + (s2.free ? 2 : s2.dir ? 1 : 0);
  const N = Array.from({ length: m }, () => new Float64Array(m + 1));
  const ax = new Float64Array(m), ay = new Float64Array(m);
  for (let i = first; i <= last; i++) {
    const t = u[i - first], s = 1 - t;
    const b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
    const k1 = s1.fixed ?? P0, k2 = s2.fixed ?? P3; // a tangent handle is its end point plus alpha dir
    let rx = d[i][0] - b0 * P0[0] - b3 * P3[0], ry = d[i][1] - b0 * P0[1] - b3 * P3[1];
    if (!s1.free) { rx -= b1 * k1[0]; ry -= b1 * k1[1]; }
    if (!s2.free) { rx -= b2 * k2[0]; ry -= b2 * k2[1]; }
    if (s1.free) { ax[0] = b1; ay[0] = 0; ax[1] = 0; ay[1] = b1; } else if (s1.dir) { ax[0] = b1 * s1.dir[0]; ay[0] = b1 * s1.dir[1]; }
    if (s2.free) { ax[cols1] = b2; ay[cols1] = 0; ax[cols1 + 1] = 0; ay[cols1 + 1] = b2; } else if (s2.dir) { ax[cols1] = b2 * s2.dir[0]; ay[cols1] = b2 * s2.dir[1]; }
    for (let j = 0; j < m; j++) {
      const row = N[j];
      for (let k = 0; k < m; k++) row[k] += ax[j] * ax[k] + ay[j] * ay[k];
      row[m] += ax[j] * rx + ay[j] * ry;
    }
  }
  const z = m ? solve(N) : [];
  if (!z || !z.every(Number.isFinite)) return null;
  const end = (spec, at, base) => (spec.fixed ? spec.fixed : spec.dir ? (z[at] > 0 ? add(base, scale(spec.dir, z[at])) : null) : [z[at], z[at + 1]]);
  const P1 = end(s1, 0, P0), P2 = end(s2, cols1, P3);
  return P1 && P2 ? [P0, P1, P2, P3] : null;
}

/** Gaussian elimination with partial pivoting on an augmented m x (m + 1) matrix; null if singular. */
function solve(A) {
  const m = A.length, M = A.map((r) => Array.from(r));
  let big = 0;
  for (const r of M) for (let k = 0; k < m; k++) big = Math.max(big, Math.abs(r[k]));
  for (let c = 0; c < m; c++) {
    let p = c;
    for (let r = c + 1; r < m; r++) if (Math.abs(M[r][c]) > Math.abs(M[p][c])) p = r;
    if (!(Math.abs(M[p][c]) > 1e-12 * big)) return null;
    [M[c], M[p]] = [M[p], M[c]];
    for (let r = c + 1; r < m; r++) {
      const f = M[r][c] / M[c][c];
      for (let k = c; k <= m; k++) M[r][k] -= f * M[c][k];
    }
  }
  const z = new Array(m);
  for (let r = m - 1; r >= 0; r--) {
    let v = M[r][m];
    for (let k = r + 1; k < m; k++) v -= M[r][k] * z[k];
    z[r] = v / M[r][r];
  }
  return z;
}

/**
 * The largest parametric error and where to split: at the worst sample, or, among samples nearly
 * as bad (80%), the one nearest the middle of the range, so that near-equal error peaks (a round
 * stroke) give balanced halves.
 */
function maxError(d, first, last, b, u) {
  let err = 0, worst = (first + last) >> 1;
  const e = new Float64Array(last - first + 1);
  for (let i = first + 1; i < last; i++) {
    e[i - first] = dist(bez(b, u[i - first]), d[i]);
    if (e[i - first] > err) { err = e[i - first]; worst = i; }
  }
  let split = worst;
  for (let i = first + 1; i < last; i++) {
    if (e[i - first] >= 0.8 * err && Math.abs(u[i - first] - 0.5) < Math.abs(u[split - first] - 0.5)) split = i;
  }
  return [err, split];
}

/** One Newton-Raphson step on each parameter towards the nearest point of the segment. */
function reparametrise(d, first, last, b, u) {
  return u.map((t, k) => {
    const q = d[first + k], diff = sub(bez(b, t), q), d1 = bez1(b, t), d2 = bez2(b, t);
    const den = dot(d1, d1) + dot(diff, d2);
    const next = den !== 0 ? t - dot(diff, d1) / den : t;
    return Number.isFinite(next) ? Math.min(1, Math.max(0, next)) : t;
  });
}
