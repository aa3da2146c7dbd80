// Dashes for the WebGL2 back end, pure: a flattened curve split by its dash pattern along arc
// length, as SVG's stroke-dasharray and stroke-dashoffset do. Arc length is measured as
// Chromium's Skia measures it for Canvas2D and SVG (SkContourMeasure): each cubic is halved until
// its inner control points are within `tol` (0.5 device pixels) of its chord's thirds, and the
// chords' lengths add up; it tends to the true length (cubicLength, Gauss-Legendre) as tol -> 0,
// and is about 0.2 % shorter on a circle at 0.5 px, which a long dashed curve would otherwise show
// as dashes drifting by a pixel. A point at length s lies on the chord of its flattening step, in
// proportion. The pattern starts at s = 0 shifted by the offset (a positive offset moves the
// pattern back along the curve). On a closed curve a dash that runs through the start continues
// into the first one (one piece, joined there), as Skia draws it.
import { toBeziers } from '../../splines/bezier.js';

// 8-point Gauss-Legendre nodes and weights on [0, 1].
const GX = [0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751, 0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681];
const GW = [0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810, 0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881];

/** Arc length of cubic [p0, p1, p2, p3] between t0 and t1. */
export function cubicLength([p0, p1, p2, p3], t0, t1) {
  let s = 0;
  for (let g = 0; g < 8; g++) {
    const t = t0 + (t1 - t0) * GX[g], u = 1 - t;
    const dx = 3 * (u * u * (p1[0] - p0[0]) + 2 * u * t * (p2[0] - p1[0]) + t * t * (p3[0] - p2[0]));
    const dy = 3 * (u * u * (p1[1] - p0[1]) + 2 * u * t * (p2[1] - p1[1]) + t * t * (p3[1] - p2[1]));
    s += GW[g] * Math.hypot(dx, dy);
  }
  return s * (t1 - t0);
}

/**
 * Skia's measure of a cubic: [t0, s0, t1, s1, ...] (t at the end of each chord and the length up
 * to it, from [0, 0]) of the midpoint subdivision at tolerance tol.
 */
export function measureCubic(p, tol, t0 = 0, t1 = 1, out = [0, 0], depth = 0) {
  const [p0, p1, p2, p3] = p;
  const far = (q, k) => Math.max(Math.abs(q[0] - (p0[0] + (p3[0] - p0[0]) * k)), Math.abs(q[1] - (p0[1] + (p3[1] - p0[1]) * k))) > tol;
  if (depth < 24 && (far(p1, 1 / 3) || far(p2, 2 / 3))) {
    const m = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    const a = m(p0, p1), b = m(p1, p2), c = m(p2, p3), d = m(a, b), e = m(b, c), f = m(d, e), tm = (t0 + t1) / 2;
    measureCubic([p0, a, d, f], tol, t0, tm, out, depth + 1);
    return measureCubic([f, e, c, p3], tol, tm, t1, out, depth + 1);
  }
  out.push(t1, out[out.length - 1] + Math.hypot(p3[0] - p0[0], p3[1] - p0[1]));
  return out;
}

/**
 * Cumulative arc length at every point of flattenCurve(curve)'s polyline (Float64Array of count),
 * by Skia's measure at tolerance tol (0: the true length).
 */
export function arcLengths(curve, flat, tol = 0) {
  const bez = toBeziers(curve), S = new Float64Array(flat.count);
  for (let i = 0; i < bez.length; i++) {
    const a = flat.starts[i], n = flat.starts[i + 1] - a, base = S[a];
    if (!(tol > 0)) {
      for (let j = 1; j <= n; j++) S[a + j] = S[a + j - 1] + cubicLength(bez[i], (j - 1) / n, j / n);
      continue;
    }
    const m = measureCubic(bez[i], tol);
    let k = 0; // chord [m[k], m[k + 2]] in t holds t_j
    for (let j = 1; j <= n; j++) {
      const t = j / n;
      while (k + 2 < m.length - 2 && m[k + 2] < t) k += 2;
      const ta = m[k], tb = m[k + 2], sa = m[k + 1], sb = m[k + 3];
      S[a + j] = base + (tb > ta ? sa + ((t - ta) / (tb - ta)) * (sb - sa) : sb);
    }
  }
  return S;
}

/**
 * Per point of the polyline, 1 where the curve has a corner (a key whose incoming and outgoing
 * tangents differ; a closed curve's start counts as a key), else 0.
 */
export function cornersOf(curve, flat) {
  const bez = toBeziers(curve), m = bez.length, out = new Uint8Array(flat.count);
  const at = (i) => {
    const a = tangentEnd(bez[(i - 1 + m) % m]), b = tangentStart(bez[i % m]);
    const la = Math.hypot(a[0], a[1]), lb = Math.hypot(b[0], b[1]);
    return la > 0 && lb > 0 && (a[0] * b[0] + a[1] * b[1]) / (la * lb) < 1 - 1e-9 ? 1 : 0;
  };
  for (let i = 1; i < m; i++) out[flat.starts[i]] = at(i);
  if (curve.closed && m) out[0] = out[flat.count - 1] = at(0);
  return out;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const nonzero = (v) => v[0] !== 0 || v[1] !== 0;
function tangentStart([p0, p1, p2, p3]) {
  for (const q of [p1, p2, p3]) { const d = sub(q, p0); if (nonzero(d)) return d; }
  return [0, 0];
}
function tangentEnd([p0, p1, p2, p3]) {
  for (const q of [p2, p1, p0]) { const d = sub(p3, q); if (nonzero(d)) return d; }
  return [0, 0];
}

/** The pattern's state at s = 0: { index, left } (the entry in force and how much of it is left). */
export function dashStart(dash, offset) {
  let P = 0;
  for (const v of dash) P += v;
  let pos = ((offset % P) + P) % P, index = 0;
  while (pos >= dash[index] && !(dash[index] === 0 && pos === 0)) {
    pos -= dash[index];
    index = (index + 1) % dash.length;
    if (pos < 0) pos = 0;
  }
  return { index, left: dash[index] - pos };
}

/**
 * The "on" intervals [s0, s1] of a pattern over [0, L], in order, at most `max` (null past it).
 * Zero-length dashes give s0 === s1.
 */
export function dashIntervals(L, dash, offset, max = 100000) {
  const out = [];
  let { index, left } = dashStart(dash, offset), s = 0;
  for (;;) {
    if (index % 2 === 0) {
      if (out.length >= max) return null;
      out.push([s, Math.min(L, s + left)]);
    }
    s += left;
    if (s >= L) break;
    index = (index + 1) % dash.length;
    left = dash[index];
  }
  return out;
}

/**
 * The dashes of a polyline (flat points `pts` with cumulative lengths S and corner flags): a list
 * of { pts, corners, s0, s1 } (s0 === s1: a zero-length dash, caps only). A closed polyline
 * comes with its start repeated at the end. null: more dashes than `max`.
 */
export function dashPieces(pts, S, corners, closed, dash, offset, max = 100000) {
  const n = S.length, L = S[n - 1];
  if (!(L > 0)) return [];
  const spans = dashIntervals(L, dash, offset, max);
  if (!spans) return null;
  const pieces = [];
  let j = 0; // the step [j, j + 1] that holds the current s
  const point = (s) => {
    while (j < n - 2 && S[j + 1] < s) j++;
    const d = S[j + 1] - S[j], t = d > 0 ? Math.min(1, Math.max(0, (s - S[j]) / d)) : 0;
    const x0 = pts[2 * j], y0 = pts[2 * j + 1], x1 = pts[2 * j + 2], y1 = pts[2 * j + 3];
    return [x0 + (x1 - x0) * t, y0 + (y1 - y0) * t];
  };
  for (const [s0, s1] of spans) {
    const a = point(s0), p = [a[0], a[1]], c = [0];
    const first = j;
    let k = first + 1;
    while (k < n && S[k] < s1) { if (S[k] > s0) { p.push(pts[2 * k], pts[2 * k + 1]); c.push(corners ? corners[k] : 1); } k++; }
    const b = point(s1);
    p.push(b[0], b[1]); c.push(0);
    pieces.push({ pts: p, corners: c, s0, s1 });
  }
  if (closed && pieces.length > 1) {
    const f = pieces[0], l = pieces[pieces.length - 1];
    if (f.s0 === 0 && l.s1 === L && f.s1 > 0 && l.s1 > l.s0) {
      // One dash through the start: the last piece runs on into the first, joined at the start.
      const p = l.pts.concat(f.pts.slice(2)), c = l.corners.slice(0, -1).concat([corners ? corners[0] : 1], f.corners.slice(1));
      pieces[pieces.length - 1] = { pts: p, corners: c, s0: l.s0, s1: f.s1 + L };
      pieces.shift();
    }
  }
  return pieces;
}
