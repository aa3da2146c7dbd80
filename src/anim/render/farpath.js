// What of a curve the screen can show, when its transform is extreme (issue 20, defect 3: a node
// at scale 1e9 took ~4 s a frame: its 2-unit stroke was ~2e9 px wide, and Skia strokes, then clips).
// Canvas2D keeps paths in float32 and strokes before it clips, so a huge picture is both slow
// and wrong by whole pixels (float32 at 1e9 px is 64 px apart). Here, in float64 and before the
// raster, a curve becomes only what can reach the view:
// - The frame: the curve's own units re-centred on the view's centre (y = x - c, c the local
//   point under the canvas centre), drawn with the device matrix's linear part and the canvas
//   centre as translation. Near the view, y is small, so float32 holds it to far below a pixel,
//   and non-uniform scales keep their elliptic pens (the pen is round in these units).
// - Fills: pieces (halves by de Casteljau) whose control hull misses the view become their chord
//   (the chord lies in the hull, so the loop it closes with the piece winds around no point of the
//   view: every winding number in the view is kept, for both fill rules); the rest are kept as
//   Bezier pieces no bigger than a few views; then the contour is clipped to a box around the view
//   by Sutherland-Hodgman (which keeps winding numbers inside the box), so no coordinate is far.
// - Strokes up to twice the view's diagonal: pieces farther from the view than the pen (and its
//   miter) reaches are left out, splitting the path into runs that Canvas2D strokes; a dashed
//   run starts at the dash phase of the arc length before it.
// - Wider strokes: drawn as the fill of the pen's sweep, made here: the curve flattened (to a
//   quarter pixel, for the curve and for its offsets) and each flat piece's sweep of normals as two
//   quadrilaterals (split where the normals cross, inside a tight bend), plus the joins at corners
//   and the caps at open ends, all wound the same way, clipped to the box, filled nonzero: their
//   union. Joins and caps: round (the pen's disk), bevel, miter (limit 4, as SVG), butt, square.
//   Where one of them holds the whole view, the view is filled and the rest skipped.
// Pure: numbers in, path-context calls out (moveTo / lineTo / bezierCurveTo / closePath).
import { toBeziers } from '../../splines/bezier.js';

const MARGIN_PX = 2, FLAT_PX = 0.25, MAX_DEPTH = 64;

/**
 * The frame of device matrix M = [a b c d e f] for a canvas w x h: { c (local point under the
 * centre), transform (for setTransform: linear part, centre), box (the view, in re-centred local
 * units, with a margin), big (the box the geometry is clipped to), sMax, sMin (the linear part's
 * singular values: device px per local unit) }, or null when M is singular.
 */
export function farFrame(M, w, h) {
  const [a, b, c, d, e, f] = M, det = a * d - b * c;
  if (!(Math.abs(det) > 0) || !Number.isFinite(det)) return null;
  const inv = (X, Y) => [(d * (X - e) - c * (Y - f)) / det, (-b * (X - e) + a * (Y - f)) / det];
  const cx = w / 2, cy = h / 2, centre = inv(cx, cy);
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [X, Y] of [[-MARGIN_PX, -MARGIN_PX], [w + MARGIN_PX, -MARGIN_PX], [-MARGIN_PX, h + MARGIN_PX], [w + MARGIN_PX, h + MARGIN_PX]]) {
    // Through the linear part alone (no large numbers subtracted): the corner from the centre.
    const u = (d * (X - cx) - c * (Y - cy)) / det, v = (-b * (X - cx) + a * (Y - cy)) / det;
    if (u < x0) x0 = u; if (u > x1) x1 = u; if (v < y0) y0 = v; if (v > y1) y1 = v;
  }
  // Singular values of [[a c], [b d]] (columns are the images of the unit axes).
  const p = a * a + b * b + c * c + d * d, q = Math.sqrt(Math.max(0, p * p - 4 * det * det));
  const sMax = Math.sqrt((p + q) / 2), sMin = Math.abs(det) / sMax;
  const box = { x0, y0, x1, y1 };
  const size = Math.max(x1 - x0, y1 - y0);
  return { c: centre, transform: [a, b, c, d, cx, cy], box, big: grow(box, 4 * size), size, sMax, sMin, diagonalPx: Math.hypot(w, h) };
}

const grow = (b, m) => ({ x0: b.x0 - m, y0: b.y0 - m, x1: b.x1 + m, y1: b.y1 + m });

/** The curve's Bezier pieces in the frame's units: [[a, b, c, d], ...] of [x, y]. */
export function framePieces(curve, frame) {
  const [cx, cy] = frame.c;
  return toBeziers(curve).map((seg) => seg.map(([x, y]) => [x - cx, y - cy]));
}

function hullBox(P) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of P) { if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y; }
  return { x0, y0, x1, y1 };
}
const disjoint = (a, b, pad = 0) => a.x1 < b.x0 - pad || a.x0 > b.x1 + pad || a.y1 < b.y0 - pad || a.y0 > b.y1 + pad;
const extent = (b) => Math.max(b.x1 - b.x0, b.y1 - b.y0);
const mid = (p, q) => [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2];

/** De Casteljau at 1/2: the two halves of a cubic. */
function halves([a, b, c, d]) {
  const ab = mid(a, b), bc = mid(b, c), cd = mid(c, d), abc = mid(ab, bc), bcd = mid(bc, cd), m = mid(abc, bcd);
  return [[a, ab, abc, m], [m, bcd, cd, d]];
}

// --- fills -------------------------------------------------------------------------------------

/**
 * The contour of `pieces` (closed implicitly, as a fill closes it) as what the view can show: a
 * cyclic list of vertices [{ p, cubic: [b, c] | null }], each with the edge that arrives at it
 * from the one before (the first's from the last), clipped to frame.big.
 */
export function fillContour(pieces, frame) {
  if (!pieces.length) return null;
  const verts = [];
  const push = (P, depth) => {
    const hb = hullBox(P);
    if (disjoint(hb, frame.box)) { verts.push({ p: P[3], cubic: null }); return; }
    if (extent(hb) <= 4 * frame.size || depth >= MAX_DEPTH) { verts.push({ p: P[3], cubic: [P[1], P[2]] }); return; }
    const [l, r] = halves(P);
    push(l, depth + 1); push(r, depth + 1);
  };
  for (const P of pieces) push(P, 0);
  const start = pieces[0][0], end = verts[verts.length - 1].p;
  if (end[0] !== start[0] || end[1] !== start[1]) verts.push({ p: start, cubic: null }); // the fill's closing line
  return clipContour(verts, frame.big);
}

/**
 * Sutherland-Hodgman of a closed contour (cyclic vertices, see fillContour) against box b. Cubic
 * edges lie inside b (kept only near the view, a few views at most) and pass through; lines are
 * clipped, and runs outside become runs along the box's edges, which keeps the winding number of
 * every point inside the box.
 */
export function clipContour(verts, b) {
  const planes = [
    [(p) => p[0] >= b.x0, (p, q) => at(p, q, (b.x0 - p[0]) / (q[0] - p[0]))],
    [(p) => p[0] <= b.x1, (p, q) => at(p, q, (b.x1 - p[0]) / (q[0] - p[0]))],
    [(p) => p[1] >= b.y0, (p, q) => at(p, q, (b.y0 - p[1]) / (q[1] - p[1]))],
    [(p) => p[1] <= b.y1, (p, q) => at(p, q, (b.y1 - p[1]) / (q[1] - p[1]))],
  ];
  let pts = verts;
  for (const [inside, cut] of planes) {
    if (pts.length < 2) return [];
    const out = [];
    for (let i = 0; i < pts.length; i++) {
      const cur = pts[i], prev = pts[(i + pts.length - 1) % pts.length];
      if (cur.cubic) { out.push(cur); continue; } // inside by construction
      const ci = inside(cur.p), pi = inside(prev.p);
      if (ci) {
        if (!pi) out.push({ p: cut(prev.p, cur.p), cubic: null });
        out.push(cur);
      } else if (pi) out.push({ p: cut(prev.p, cur.p), cubic: null });
    }
    pts = out;
  }
  return pts;
}

const at = (p, q, t) => [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t];

/** Trace a clipped contour (cyclic vertex list) into a path context, closed. */
export function traceContour(ctx, pts) {
  if (!pts || pts.length < 2) return;
  const n = pts.length, first = pts[0];
  ctx.moveTo(first.p[0], first.p[1]);
  for (let i = 1; i <= n; i++) {
    const v = pts[i % n];
    if (v.cubic) ctx.bezierCurveTo(v.cubic[0][0], v.cubic[0][1], v.cubic[1][0], v.cubic[1][1], v.p[0], v.p[1]);
    else if (i < n) ctx.lineTo(v.p[0], v.p[1]);
  }
  ctx.closePath();
}

/** A curve's fill as the view shows it, traced into ctx (in the frame's units). */
export function traceFarFill(ctx, curve, frame) {
  traceContour(ctx, fillContour(framePieces(curve, frame), frame));
}

// --- strokes up to WIDE view diagonals ---------------------------------------------------------

// Arc length of a cubic by 16-point Gauss-Legendre on halves until two estimates agree (used for
// the dash phase of what is left out; exactness to a small fraction of a dash is enough).
const GL_X = [-0.9894009349916499, -0.9445750230732326, -0.8656312023878318, -0.7554044083550030, -0.6178762444026438, -0.4580167776572274, -0.2816035507792589, -0.0950125098376374];
const GL_W = [0.0271524594117541, 0.0622535239386479, 0.0951585116824928, 0.1246289712555339, 0.1495959888165767, 0.1691565193950025, 0.1826034150449236, 0.1894506104550685];
/** @param {number[][]} P the cubic's four control points */
function glLength([a, b, c, d]) {
  let s = 0;
  for (let i = 0; i < 8; i++) {
    for (const sign of [-1, 1]) {
      const t = (1 + sign * GL_X[i]) / 2, u = 1 - t;
      const dx = 3 * (u * u * (b[0] - a[0]) + 2 * u * t * (c[0] - b[0]) + t * t * (d[0] - c[0]));
      const dy = 3 * (u * u * (b[1] - a[1]) + 2 * u * t * (c[1] - b[1]) + t * t * (d[1] - c[1]));
      s += GL_W[i] * Math.hypot(dx, dy);
    }
  }
  return s / 2;
}
export function cubicLength(P, depth = 0) {
  const whole = glLength(P), [l, r] = halves(P), parts = glLength(l) + glLength(r);
  if (depth >= 12 || Math.abs(whole - parts) <= 1e-9 * Math.max(1, parts)) return parts;
  return cubicLength(l, depth + 1) + cubicLength(r, depth + 1);
}

/**
 * The runs of a stroked curve that the view can show: [{ pieces, before, closed }] (before: the
 * arc length of the curve ahead of the run, for a dash's phase; measured when `measure`).
 * `reach`: how far from the curve the pen paints (half width times the miter's or cap's factor),
 * in the frame's units. A curve that keeps every piece is one run, closed if it is. A closed
 * curve's run across its start is kept whole (its join there), unless it is dashed: the dash
 * pattern starts again at the start, so the run is cut there.
 */
export function strokeRuns(pieces, closed, reach, frame, { measure = false } = {}) {
  const keep = []; // { P | null (left out), len, start (a piece of the curve's own starts here) }
  let dropped = false;
  const visit = (P, depth, first) => {
    const hb = hullBox(P);
    if (disjoint(hb, frame.box, reach)) { dropped = true; keep.push({ P: null, len: measure ? cubicLength(P) : 0, first }); return; }
    if (extent(hb) <= 4 * frame.size || depth >= MAX_DEPTH) { keep.push({ P, len: measure ? cubicLength(P) : 0, first }); return; }
    const [l, r] = halves(P);
    visit(l, depth + 1, first); visit(r, depth + 1, false);
  };
  pieces.forEach((P, i) => visit(P, 0, i === 0));
  if (!dropped) return [{ pieces: keep.map((k) => k.P), before: 0, closed }];
  let s = 0;
  for (const k of keep) { k.before = s; s += k.len; }
  let order = keep;
  if (closed && !measure) {
    const gap = keep.findIndex((k) => !k.P);
    order = [...keep.slice(gap), ...keep.slice(0, gap)];
  }
  const runs = [];
  let cur = null;
  for (const k of order) {
    if (!k.P) { cur = null; continue; }
    if (!cur || (measure && k.first)) { cur = { pieces: [], before: k.before, closed: false }; runs.push(cur); }
    cur.pieces.push(k.P);
  }
  return runs;
}

/** Cubic P split at t: [left, right] (de Casteljau). */
function splitAt([a, b, c, d], t) {
  const l = (p, q) => [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t];
  const ab = l(a, b), bc = l(b, c), cd = l(c, d), abc = l(ab, bc), bcd = l(bc, cd), m = l(abc, bcd);
  return [[a, ab, abc, m], [m, bcd, cd, d]];
}
/** The part of cubic P from t0 to t1. */
function part(P, t0, t1) {
  const right = t0 > 0 ? splitAt(P, t0)[1] : P;
  return t1 < 1 ? splitAt(right, (t1 - t0) / (1 - t0))[0] : right;
}
/** The t at arc length s along P (0 <= s <= its length), by bisection. */
function tAtLength(P, s, len) {
  if (s <= 0) return 0;
  if (s >= len) return 1;
  let lo = 0, hi = 1;
  for (let i = 0; i < 52 && hi - lo > 1e-15; i++) {
    const m = (lo + hi) / 2;
    if (cubicLength(splitAt(P, m)[0]) < s) lo = m; else hi = m;
  }
  return (lo + hi) / 2;
}

/**
 * A dashed curve's dashes as open runs [{ pieces, closed: false }], cut exactly at the pattern's
 * ends (Canvas2D's rule: an odd list repeats twice; the pattern starts at `offset` at the curve's
 * start). Pieces out of `reach` of the view are only measured; at most `limit` dashes are made.
 */
export function dashRuns(pieces, dash, offset, reach, frame, limit = 100000) {
  const pattern = dash.length % 2 ? [...dash, ...dash] : dash;
  const period = pattern.reduce((t, x) => t + x, 0);
  if (!(period > 0)) return [{ pieces, closed: false }];
  const ends = []; // the pattern's cumulative ends
  pattern.reduce((t, x) => { ends.push(t + x); return t + x; }, 0);
  // The pieces near the view halved down to a few views each; the others only measured.
  const fine = [];
  const visit = (P, depth) => {
    const hb = hullBox(P);
    if (disjoint(hb, frame.box, reach)) { fine.push({ P, far: true }); return; }
    if (extent(hb) <= 4 * frame.size || depth >= MAX_DEPTH) { fine.push({ P, far: false }); return; }
    const [l, r] = halves(P);
    visit(l, depth + 1); visit(r, depth + 1);
  };
  for (const P of pieces) visit(P, 0);
  const runs = [];
  let pos = ((offset % period) + period) % period; // where in the pattern the curve is
  let cur = null; // the dash being made
  for (const { P, far } of fine) {
    const len = cubicLength(P);
    if (far) { pos = (pos + len) % period; cur = null; continue; }
    let s = 0; // along P
    while (s < len && runs.length <= limit) {
      let idx = ends.findIndex((e) => pos < e);
      if (idx < 0) { pos = 0; idx = 0; }
      const step = Math.min(ends[idx] - pos, len - s);
      if (idx % 2 === 0 && step > 0) {
        if (!cur) { cur = { pieces: [], closed: false }; runs.push(cur); }
        cur.pieces.push(part(P, tAtLength(P, s, len), tAtLength(P, s + step, len)));
      }
      s += step; pos += step;
      if (pos >= ends[idx]) { if (idx % 2 === 0) cur = null; if (pos >= period) pos -= period; }
    }
  }
  return runs.slice(0, limit);
}

/** Trace a run of pieces (one subpath) into ctx. */
export function traceRun(ctx, run) {
  const p0 = run.pieces[0][0];
  ctx.moveTo(p0[0], p0[1]);
  for (const [, b, c, d] of run.pieces) ctx.bezierCurveTo(b[0], b[1], c[0], c[1], d[0], d[1]);
  if (run.closed) ctx.closePath();
}

// --- wider strokes: the sweep of the pen -------------------------------------------------------

const sub = (p, q) => [p[0] - q[0], p[1] - q[1]];
const cross = (u, v) => u[0] * v[1] - u[1] * v[0];
const unit = (v) => { const n = Math.hypot(v[0], v[1]); return n > 0 ? [v[0] / n, v[1] / n] : null; };
const startTangent = ([a, b, c, d]) => unit(sub(b, a)) ?? unit(sub(c, a)) ?? unit(sub(d, a));
const endTangent = ([a, b, c, d]) => unit(sub(d, c)) ?? unit(sub(d, b)) ?? unit(sub(d, a));
const normalOf = (t) => [-t[1], t[0]];

/** The control polygon's total turning, an upper bound of the cubic's. */
function turning([a, b, c, d]) {
  const legs = [sub(b, a), sub(c, b), sub(d, c)].filter((v) => v[0] !== 0 || v[1] !== 0);
  let s = 0;
  for (let i = 1; i < legs.length; i++) s += Math.abs(Math.atan2(cross(legs[i - 1], legs[i]), legs[i - 1][0] * legs[i][0] + legs[i - 1][1] * legs[i][1]));
  return s;
}
function flatness([a, b, c, d]) {
  const ch = sub(d, a), n = Math.hypot(ch[0], ch[1]);
  if (!(n > 0)) return Math.max(Math.hypot(b[0] - a[0], b[1] - a[1]), Math.hypot(c[0] - a[0], c[1] - a[1]));
  return Math.max(Math.abs(cross(ch, sub(b, a))), Math.abs(cross(ch, sub(c, a)))) / n;
}

const area = (poly) => { let s = 0; for (let i = 0; i < poly.length; i++) s += cross(poly[i], poly[(i + 1) % poly.length]); return s / 2; };
const ccw = (poly) => (area(poly) < 0 ? poly.reverse() : poly);

/** Where segment p -> p + u meets q -> q + v (as lines), or null when parallel. */
function meet(p, u, q, v) {
  const den = cross(u, v);
  if (!(Math.abs(den) > 1e-300)) return null;
  const s = cross(sub(q, p), v) / den;
  return [p[0] + s * u[0], p[1] + s * u[1]];
}

// The sweep of the pen's normal segment along a flat piece from a to b, on the side `sign`:
// a quadrilateral, or two triangles where the normals cross within the pen's reach.
function sideSweep(a, na, b, nb, r, sign, out) {
  const A = [a[0] + sign * r * na[0], a[1] + sign * r * na[1]], B = [b[0] + sign * r * nb[0], b[1] + sign * r * nb[1]];
  const X = meet(a, sub(A, a), b, sub(B, b));
  const within = (p, P) => X && (X[0] - p[0]) * (P[0] - p[0]) + (X[1] - p[1]) * (P[1] - p[1]) > 0 && Math.hypot(X[0] - p[0], X[1] - p[1]) < r;
  if (X && within(a, A) && within(b, B)) { out.push(ccw([a, b, X]), ccw([X, B, A])); return; }
  out.push(ccw([a, b, B, A]));
}

// Points of a circle of radius r about o, from angle f0 to f1, with at most `tol` between the arc
// and its chords (the pen's round cap or join, restricted to the angles that face the view).
function arcPoints(o, r, f0, f1, tol) {
  const step = 2 * Math.acos(Math.max(-1, Math.min(1, 1 - tol / r))) || 1e-9;
  const n = Math.min(100000, Math.max(2, Math.ceil(Math.abs(f1 - f0) / step)));
  const out = [];
  for (let i = 0; i <= n; i++) { const f = f0 + ((f1 - f0) * i) / n; out.push([o[0] + r * Math.cos(f), o[1] + r * Math.sin(f)]); }
  return out;
}

// The pen's disk at o as a polygon: whole when small; when the view is far smaller than the disk,
// only the sector that faces the view (its corners' angles seen from o), which covers disk ∩ box.
function disk(o, r, frame, tol, out) {
  const b = frame.box, big = frame.big;
  const corners = [[b.x0, b.y0], [b.x1, b.y0], [b.x1, b.y1], [b.x0, b.y1]];
  const far = Math.max(...corners.map(([x, y]) => Math.hypot(x - o[0], y - o[1])));
  const dx = Math.max(b.x0 - o[0], 0, o[0] - b.x1), dy = Math.max(b.y0 - o[1], 0, o[1] - b.y1);
  if (Math.hypot(dx, dy) > r) return; // the disk misses the view
  if (far <= r) { out.push([...corners]); return; } // the disk holds the view
  if (o[0] >= big.x0 && o[0] <= big.x1 && o[1] >= big.y0 && o[1] <= big.y1) {
    out.push(ccw(arcPoints(o, r, 0, 2 * Math.PI, tol).slice(0, -1)));
    return;
  }
  // Seen from outside the box, its corners span less than pi: the sector over them covers disk and box.
  const bc = [[big.x0, big.y0], [big.x1, big.y0], [big.x1, big.y1], [big.x0, big.y1]];
  const base = Math.atan2(bc[0][1] - o[1], bc[0][0] - o[0]);
  const rel = bc.map(([x, y]) => { let d = Math.atan2(y - o[1], x - o[0]) - base; while (d > Math.PI) d -= 2 * Math.PI; while (d < -Math.PI) d += 2 * Math.PI; return d; });
  out.push(ccw([o, ...arcPoints(o, r, base + Math.min(...rel), base + Math.max(...rel), tol)]));
}

/**
 * The polygons whose union is the stroke of `pieces` with half-width r (frame units), style's
 * join and cap: [[x, y], ...] each wound counter-clockwise; or 'all' when the view is inside one.
 */
export function sweepPolygons(pieces, closed, r, join, cap, frame, miterLimit = 4) {
  const tol = FLAT_PX / frame.sMax; // a quarter device pixel, in frame units (at the largest stretch)
  const reach = r * Math.max(miterLimit, Math.SQRT2) + tol;
  const maxTurn = Math.sqrt((8 * tol) / r); // then the offsets' chords are within tol of the offsets
  const polys = [];
  const flat = []; // flat pieces in order: { a, na, ta, b, nb, tb }, null where left out
  const visit = (P, depth) => {
    const hb = hullBox(P);
    if (disjoint(hb, frame.box, reach)) { if (flat[flat.length - 1] !== null) flat.push(null); return; }
    if (depth >= MAX_DEPTH || (flatness(P) <= tol && turning(P) <= maxTurn)) {
      const ta = startTangent(P), tb = endTangent(P);
      if (!ta || !tb) return; // a point: nothing of its own to sweep
      flat.push({ a: P[0], na: normalOf(ta), ta, b: P[3], nb: normalOf(tb), tb });
      return;
    }
    const [l, rr] = halves(P);
    visit(l, depth + 1); visit(rr, depth + 1);
  };
  for (const P of pieces) visit(P, 0);
  for (const f of flat) {
    if (!f) continue;
    sideSweep(f.a, f.na, f.b, f.nb, r, 1, polys);
    sideSweep(f.a, f.na, f.b, f.nb, r, -1, polys);
  }
  // Joins where the tangent turns from one flat piece to the next (at keys: within one Bezier
  // piece the halves meet with one tangent).
  const joinAt = (inc, out) => {
    if (!inc || !out) return;
    const turn = cross(inc.tb, out.ta), dot = inc.tb[0] * out.ta[0] + inc.tb[1] * out.ta[1];
    if (Math.abs(turn) <= 1e-9 && dot > 0) return;
    const o = out.a, side = turn > 0 ? -1 : 1; // the outer side, away from the turn
    if (join === 'round') { disk(o, r, frame, tol, polys); return; }
    const A = [o[0] + side * r * inc.nb[0], o[1] + side * r * inc.nb[1]], B = [o[0] + side * r * out.na[0], o[1] + side * r * out.na[1]];
    const theta = Math.acos(Math.max(-1, Math.min(1, dot)));
    if (join === 'miter' && 1 / Math.cos(theta / 2) <= miterLimit) {
      const tip = meet(A, inc.tb, B, out.ta);
      if (tip) { polys.push(ccw([o, A, tip, B])); return; }
    }
    polys.push(ccw([o, A, B]));
  };
  for (let i = 1; i < flat.length; i++) joinAt(flat[i - 1], flat[i]);
  if (closed && flat.length > 1) joinAt(flat[flat.length - 1], flat[0]);
  // Caps at the open ends (a left-out end is too far from the view for its cap to reach it).
  if (!closed && flat.length) {
    const first = flat[0], last = flat[flat.length - 1];
    for (const [p, t] of [first && [first.a, [-first.ta[0], -first.ta[1]]], last && [last.b, last.tb]].filter(Boolean)) {
      if (cap === 'round') disk(p, r, frame, tol, polys);
      else if (cap === 'square') {
        const n = normalOf(t), e = [p[0] + r * t[0], p[1] + r * t[1]];
        polys.push(ccw([[p[0] + r * n[0], p[1] + r * n[1]], [e[0] + r * n[0], e[1] + r * n[1]], [e[0] - r * n[0], e[1] - r * n[1]], [p[0] - r * n[0], p[1] - r * n[1]]]));
      }
    }
  }
  // What misses the view goes; a polygon that holds the whole view is the answer.
  const box = frame.box, corners = [[box.x0, box.y0], [box.x1, box.y0], [box.x1, box.y1], [box.x0, box.y1]];
  const seen = [];
  for (const poly of polys) {
    if (disjoint(hullBox(poly), box)) continue;
    if (convexHolds(poly, corners)) return 'all';
    seen.push(poly);
  }
  return seen;
}

// Whether convex polygon `poly` (counter-clockwise) holds every point of `pts`.
function convexHolds(poly, pts) {
  if (poly.length < 3 || !isConvex(poly)) return false;
  for (let i = 0; i < poly.length; i++) {
    const p = poly[i], q = poly[(i + 1) % poly.length], e = sub(q, p);
    for (const x of pts) if (cross(e, sub(x, p)) < 0) return false;
  }
  return true;
}
function isConvex(poly) {
  for (let i = 0; i < poly.length; i++) {
    const p = poly[i], q = poly[(i + 1) % poly.length], s = poly[(i + 2) % poly.length];
    if (cross(sub(q, p), sub(s, q)) < 0) return false;
  }
  return true;
}

/** Trace sweep polygons (clipped to frame.big) into ctx; 'all' traces the box. */
export function traceSweep(ctx, polys, frame) {
  const b = frame.big;
  if (polys === 'all') {
    ctx.moveTo(b.x0, b.y0); ctx.lineTo(b.x1, b.y0); ctx.lineTo(b.x1, b.y1); ctx.lineTo(b.x0, b.y1); ctx.closePath();
    return;
  }
  for (const poly of polys) traceContour(ctx, clipContour(poly.map((p) => ({ p, cubic: null })), b));
}
