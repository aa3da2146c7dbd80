// Nearest point on a curve. A bounding-volume tree over the segments' exact bounding boxes is
// built once per curve and cached (split at the median of the box centres along the longer axis,
// so it stays tight when a curve crosses itself or doubles back). A query descends nearest box
// first; at a leaf the ends and middles of its segments give candidate distances at once, which
// prune most boxes before any segment is solved exactly.
// On one segment the squared distance has its minima where f(t) = (P(t) - q) · P'(t) changes sign
// from - to +; the roots of f are isolated in Bernstein form, refined by safeguarded Newton, and
// the ends are checked.
import { compile, derived } from './segments.js';
import { segmentBounds } from './bounds.js';
/** @import { Curve, Point } from './types.js' */

const LEAF = 4;

function build(curve) {
  const { count } = compile(curve);
  const seg = new Float64Array(4 * count);
  for (let i = 0; i < count; i++) {
    const b = segmentBounds(curve, i);
    seg[4 * i] = b.min[0]; seg[4 * i + 1] = b.min[1]; seg[4 * i + 2] = b.max[0]; seg[4 * i + 3] = b.max[1];
  }
  const order = new Int32Array(count).map((_, i) => i);
  // Nodes in flat arrays: box, and either children (left, right) or a leaf range of `order`.
  const cap = 2 * count + 1; // a median split can leave leaves of 2: up to 2 count - 1 nodes
  const box = new Float64Array(4 * cap), left = new Int32Array(cap), right = new Int32Array(cap);
  const lo = new Int32Array(cap), hi = new Int32Array(cap);
  let nodes = 0;
  const make = (a, b) => {
    const id = nodes++;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    let cx0 = Infinity, cy0 = Infinity, cx1 = -Infinity, cy1 = -Infinity;
    for (let k = a; k < b; k++) {
      const o = 4 * order[k];
      if (seg[o] < x0) x0 = seg[o]; if (seg[o + 1] < y0) y0 = seg[o + 1];
      if (seg[o + 2] > x1) x1 = seg[o + 2]; if (seg[o + 3] > y1) y1 = seg[o + 3];
      const cx = seg[o] + seg[o + 2], cy = seg[o + 1] + seg[o + 3];
      if (cx < cx0) cx0 = cx; if (cx > cx1) cx1 = cx; if (cy < cy0) cy0 = cy; if (cy > cy1) cy1 = cy;
    }
    box[4 * id] = x0; box[4 * id + 1] = y0; box[4 * id + 2] = x1; box[4 * id + 3] = y1;
    lo[id] = a; hi[id] = b; left[id] = -1;
    if (b - a <= LEAF) return id;
    const axis = cx1 - cx0 >= cy1 - cy0 ? 0 : 1;
    const mid = (a + b) >> 1;
    select(order, seg, axis, a, b - 1, mid);
    const l = make(a, mid), r = make(mid, b);
    left[id] = l; right[id] = r;
    return id;
  };
  if (count) make(0, count);
  return { box, left, right, lo, hi, order, seg, stack: new Int32Array(64 + 2 * Math.ceil(Math.log2(cap + 1))) };
}

// Quickselect: reorder order[a..b] so that order[k] has the k-th smallest box centre on `axis`,
// smaller ones before it and larger ones after (Hoare partition with a middle pivot).
function select(order, seg, axis, a, b, k) {
  const key = (i) => seg[4 * i + axis] + seg[4 * i + axis + 2];
  while (b > a) {
    const pivot = key(order[(a + b) >> 1]);
    let i = a, j = b;
    while (i <= j) {
      while (key(order[i]) < pivot) i++;
      while (key(order[j]) > pivot) j--;
      if (i <= j) { const t = order[i]; order[i] = order[j]; order[j] = t; i++; j--; }
    }
    if (k <= j) b = j; else if (k >= i) a = i; else return;
  }
}

function boxDist2(b, x, y, o = 0) {
  const dx = x < b[o] ? b[o] - x : x > b[o + 2] ? x - b[o + 2] : 0;
  const dy = y < b[o + 1] ? b[o + 1] - y : y > b[o + 3] ? y - b[o + 3] : 0;
  return dx * dx + dy * dy;
}

const MAX_DEPTH = 40;

/**
 * Closest local t on segment at coef[o..] to (x, y): [t, squared distance]. The minima of the
 * squared distance are where the quintic f(t) = (P - q) · P' turns from - to +. Its roots are
 * isolated in Bernstein form: no sign change among the coefficients means no root on the interval,
 * exactly one means exactly one root (refined by safeguarded Newton); otherwise halve by
 * de Casteljau. (A fixed grid of f misses two roots that share a cell, as near tight turns.)
 * Written without closures: this runs for every candidate segment of every query.
 */
export function nearestOnSegment(coef, o, x, y) {
  const q = { coef, o, x, y, t: 0, d: dist2(coef, o, x, y, 0) };
  consider(q, 1);
  const ax = coef[o], bx = coef[o + 1], cx = coef[o + 2], dx = coef[o + 3] - x;
  const ay = coef[o + 4], by = coef[o + 5], cy = coef[o + 6], dy = coef[o + 7] - y;
  // Power coefficients of f (t^0 first), then its Bernstein coefficients on [0, 1]:
  // b_i = sum_j C(i, j) / C(5, j) p_j.
  const p0 = cx * dx + cy * dy, p1 = cx * cx + cy * cy + 2 * (bx * dx + by * dy);
  const p2 = 3 * (bx * cx + by * cy) + 3 * (ax * dx + ay * dy), p3 = 4 * (ax * cx + ay * cy) + 2 * (bx * bx + by * by);
  const p4 = 5 * (ax * bx + ay * by), p5 = 3 * (ax * ax + ay * ay);
  isolate(q, p0, p0 + p1 / 5, p0 + (2 * p1) / 5 + p2 / 10, p0 + (3 * p1) / 5 + (3 * p2) / 10 + p3 / 10,
    p0 + (4 * p1) / 5 + (6 * p2) / 10 + (4 * p3) / 10 + p4 / 5, p0 + p1 + p2 + p3 + p4 + p5, 0, 1, 0);
  return [q.t, q.d];
}

function dist2(c, o, x, y, t) {
  const px = ((c[o] * t + c[o + 1]) * t + c[o + 2]) * t + c[o + 3] - x;
  const py = ((c[o + 4] * t + c[o + 5]) * t + c[o + 6]) * t + c[o + 7] - y;
  return px * px + py * py;
}

function consider(q, t) {
  const v = dist2(q.coef, q.o, q.x, q.y, t);
  if (v < q.d) { q.d = v; q.t = t; }
}

// Safeguarded Newton on f inside [a, b], where f has one root and goes from - to +. It starts in
// the middle (f may be lost in rounding near an end, as at a B-spline's stalled corner) and stops
// when the step is below 1e-13: the distance is stationary there, so it is exact to rounding.
function refine(q, a, b) {
  const c = q.coef, o = q.o;
  const ax = c[o], bx = c[o + 1], cx = c[o + 2], dx = c[o + 3] - q.x;
  const ay = c[o + 4], by = c[o + 5], cy = c[o + 6], dy = c[o + 7] - q.y;
  let t = 0.5 * (a + b);
  for (let iter = 0; iter < 60; iter++) {
    const px = ((ax * t + bx) * t + cx) * t + dx, py = ((ay * t + by) * t + cy) * t + dy;
    const vx = (3 * ax * t + 2 * bx) * t + cx, vy = (3 * ay * t + 2 * by) * t + cy;
    const ft = px * vx + py * vy;
    if (ft < 0) a = t; else b = t;
    const g = vx * vx + vy * vy + px * (6 * ax * t + 2 * bx) + py * (6 * ay * t + 2 * by);
    let next = g > 0 ? t - ft / g : NaN;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const step = Math.abs(next - t);
    t = next;
    if (step < 1e-13) break;
  }
  consider(q, t);
}

// Root isolation on [lo, hi] given the Bernstein coefficients b0..b5 of f there.
function isolate(q, b0, b1, b2, b3, b4, b5, lo, hi, depth) {
  let changes = 0, first = 0, prev = 0;
  // Count sign changes, skipping zeros (unrolled: this is the hot loop of every query).
  if (b0 !== 0) { first = b0; prev = b0; }
  if (b1 !== 0) { if (first === 0) first = b1; else if ((b1 > 0) !== (prev > 0)) changes++; prev = b1; }
  if (b2 !== 0) { if (first === 0) first = b2; else if ((b2 > 0) !== (prev > 0)) changes++; prev = b2; }
  if (b3 !== 0) { if (first === 0) first = b3; else if ((b3 > 0) !== (prev > 0)) changes++; prev = b3; }
  if (b4 !== 0) { if (first === 0) first = b4; else if ((b4 > 0) !== (prev > 0)) changes++; prev = b4; }
  if (b5 !== 0) { if (first === 0) first = b5; else if ((b5 > 0) !== (prev > 0)) changes++; prev = b5; }
  if (changes === 0) return;
  if (changes === 1) { if (first < 0) refine(q, lo, hi); return; }
  const mid = 0.5 * (lo + hi);
  consider(q, mid); // a root exactly at a split point is seen here
  if (depth >= MAX_DEPTH) return;
  // de Casteljau at 1/2: the left half's coefficients run down the left edge, the right's up the right.
  const q0 = 0.5 * (b0 + b1), q1 = 0.5 * (b1 + b2), q2 = 0.5 * (b2 + b3), q3 = 0.5 * (b3 + b4), q4 = 0.5 * (b4 + b5);
  const r0 = 0.5 * (q0 + q1), r1 = 0.5 * (q1 + q2), r2 = 0.5 * (q2 + q3), r3 = 0.5 * (q3 + q4);
  const s0 = 0.5 * (r0 + r1), s1 = 0.5 * (r1 + r2), s2 = 0.5 * (r2 + r3);
  const u0 = 0.5 * (s0 + s1), u1 = 0.5 * (s1 + s2);
  const v0 = 0.5 * (u0 + u1);
  isolate(q, b0, q0, r0, s0, u0, v0, lo, mid, depth + 1);
  isolate(q, v0, u1, s2, r3, q4, b5, mid, hi, depth + 1);
}

/**
 * The bounding box [x0, y0, x1, y1] of the whole curve, from its (cached) tree.
 * @param {Curve} curve
 * @returns {number[]}
 */
export function boxOf(curve) {
  const { count, first } = compile(curve);
  if (count === 0) return [first[0], first[1], first[0], first[1]];
  const { box } = derived(curve).tree ??= build(curve);
  return [box[0], box[1], box[2], box[3]];
}

/**
 * Closest point of the curve to q: { u, point, distance }.
 * @param {Curve} curve
 * @param {Point} q
 * @returns {{ u: number, point: Point, distance: number }}
 */
export function nearest(curve, [x, y]) {
  const { count, coef, first } = compile(curve);
  if (count === 0) return { u: 0, point: [first[0], first[1]], distance: Math.hypot(first[0] - x, first[1] - y) };
  const record = derived(curve);
  const tree = record.tree ??= build(curve);
  const { box, left, right, lo, hi, order, seg, stack } = tree;
  let best = Infinity, bestI = 0, bestT = 0;
  const candidate = (i, t) => {
    const o = 8 * i;
    const px = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3] - x;
    const py = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7] - y;
    const d = px * px + py * py;
    if (d < best) { best = d; bestI = i; bestT = t; }
  };
  let top = 0;
  stack[top++] = 0;
  while (top) {
    const n = stack[--top];
    if (boxDist2(box, x, y, 4 * n) >= best) continue;
    if (left[n] < 0) {
      // Cheap candidates first (points of the curve), then exact solves where a box can still win.
      for (let k = lo[n]; k < hi[n]; k++) { const i = order[k]; candidate(i, 0); candidate(i, 0.5); candidate(i, 1); }
      for (let k = lo[n]; k < hi[n]; k++) {
        const i = order[k];
        if (boxDist2(seg, x, y, 4 * i) >= best) continue;
        const [t, d] = nearestOnSegment(coef, 8 * i, x, y);
        if (d < best) { best = d; bestI = i; bestT = t; }
      }
      continue;
    }
    // Push the farther child first so the nearer one is searched first.
    const l = left[n], r = right[n];
    if (boxDist2(box, x, y, 4 * l) < boxDist2(box, x, y, 4 * r)) { stack[top++] = r; stack[top++] = l; }
    else { stack[top++] = l; stack[top++] = r; }
  }
  const o = 8 * bestI, t = bestT;
  const point = [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3],
    ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
  return { u: (bestI + t) / count, point, distance: Math.sqrt(best) };
}
