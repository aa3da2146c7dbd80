// Nearest point on a curve. A bounding-volume tree over consecutive segments (curves are coherent
// along their parameter, so ranges of segments make tight boxes) is built once per curve and cached;
// a query descends nearest-box-first and prunes boxes farther than the best distance found.
// On one segment the squared distance has its minima where f(t) = (P(t) - q) · P'(t) changes sign
// from - to +; f is sampled on a grid, each bracket refined by safeguarded Newton, ends checked.
import { compile } from './segments.js';
import { segmentBezier } from './bezier.js';

const trees = new WeakMap();
const LEAF = 4;

// Tree nodes in flat arrays: box [x0 y0 x1 y1] per node; children are implicit (heap order
// over a balanced split of [lo, hi)).
function build(curve) {
  const { count } = compile(curve);
  const boxes = new Float64Array(4 * count);
  for (let i = 0; i < count; i++) {
    // The convex hull property: the Bezier control points bound the segment.
    const b = segmentBezier(curve, i);
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const [x, y] of b) { if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y; }
    boxes.set([x0, y0, x1, y1], 4 * i);
  }
  const nodes = [];
  const make = (lo, hi) => {
    const id = nodes.length;
    const node = { lo, hi, box: [Infinity, Infinity, -Infinity, -Infinity], left: null, right: null };
    nodes.push(node);
    if (hi - lo <= LEAF) {
      for (let i = lo; i < hi; i++) grow(node.box, boxes, i);
    } else {
      const mid = (lo + hi) >> 1;
      node.left = make(lo, mid);
      node.right = make(mid, hi);
      for (const c of [node.left, node.right]) {
        node.box[0] = Math.min(node.box[0], c.box[0]); node.box[1] = Math.min(node.box[1], c.box[1]);
        node.box[2] = Math.max(node.box[2], c.box[2]); node.box[3] = Math.max(node.box[3], c.box[3]);
      }
    }
    return node;
  };
  return { root: count ? make(0, count) : null, boxes };
}

function grow(box, boxes, i) {
  box[0] = Math.min(box[0], boxes[4 * i]); box[1] = Math.min(box[1], boxes[4 * i + 1]);
  box[2] = Math.max(box[2], boxes[4 * i + 2]); box[3] = Math.max(box[3], boxes[4 * i + 3]);
}

function boxDist2(b, x, y, o = 0) {
  const dx = x < b[o] ? b[o] - x : x > b[o + 2] ? x - b[o + 2] : 0;
  const dy = y < b[o + 1] ? b[o + 1] - y : y > b[o + 3] ? y - b[o + 3] : 0;
  return dx * dx + dy * dy;
}

const GRID = 12;

/** Closest local t on segment at coef[o..] to (x, y): [t, squared distance]. */
export function nearestOnSegment(coef, o, x, y) {
  const ax = coef[o], bx = coef[o + 1], cx = coef[o + 2], dx = coef[o + 3] - x;
  const ay = coef[o + 4], by = coef[o + 5], cy = coef[o + 6], dy = coef[o + 7] - y;
  const d2 = (t) => { const px = ((ax * t + bx) * t + cx) * t + dx, py = ((ay * t + by) * t + cy) * t + dy; return px * px + py * py; };
  // f = (P - q) · P' and f' = P'·P' + (P - q)·P''.
  const f = (t) => {
    const px = ((ax * t + bx) * t + cx) * t + dx, py = ((ay * t + by) * t + cy) * t + dy;
    const vx = (3 * ax * t + 2 * bx) * t + cx, vy = (3 * ay * t + 2 * by) * t + cy;
    return px * vx + py * vy;
  };
  const df = (t) => {
    const px = ((ax * t + bx) * t + cx) * t + dx, py = ((ay * t + by) * t + cy) * t + dy;
    const vx = (3 * ax * t + 2 * bx) * t + cx, vy = (3 * ay * t + 2 * by) * t + cy;
    return vx * vx + vy * vy + px * (6 * ax * t + 2 * bx) + py * (6 * ay * t + 2 * by);
  };
  let bestT = 0, best = d2(0);
  const end = d2(1);
  if (end < best) { best = end; bestT = 1; }
  let t0 = 0, f0 = f(0);
  for (let k = 1; k <= GRID; k++) {
    const t1 = k / GRID, f1 = f(t1);
    if (f0 < 0 && f1 >= 0) {
      // Safeguarded Newton inside the bracket [a, b] where f goes from - to +.
      let a = t0, b = t1, t = t0 - f0 * (t1 - t0) / (f1 - f0);
      for (let iter = 0; iter < 50; iter++) {
        const ft = f(t);
        if (ft < 0) a = t; else b = t;
        const g = df(t);
        let next = g > 0 ? t - ft / g : NaN;
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (Math.abs(next - t) < 1e-16) { t = next; break; }
        t = next;
      }
      const v = d2(t);
      if (v < best) { best = v; bestT = t; }
    }
    t0 = t1; f0 = f1;
  }
  return [bestT, best];
}

/** Closest point of the curve to q: { u, point, distance }. */
export function nearest(curve, [x, y]) {
  const { count, coef, first } = compile(curve);
  if (count === 0) return { u: 0, point: [first[0], first[1]], distance: Math.hypot(first[0] - x, first[1] - y) };
  let tree = trees.get(curve);
  if (!tree) trees.set(curve, tree = build(curve));
  let best = Infinity, bestI = 0, bestT = 0;
  const stack = [tree.root];
  while (stack.length) {
    const node = stack.pop();
    if (boxDist2(node.box, x, y) >= best) continue;
    if (!node.left) {
      for (let i = node.lo; i < node.hi; i++) {
        if (boxDist2(tree.boxes, x, y, 4 * i) >= best) continue;
        const [t, d] = nearestOnSegment(coef, 8 * i, x, y);
        if (d < best) { best = d; bestI = i; bestT = t; }
      }
      continue;
    }
    // Push the farther child first so the nearer one is searched first.
    const dl = boxDist2(node.left.box, x, y), dr = boxDist2(node.right.box, x, y);
    if (dl < dr) stack.push(node.right, node.left); else stack.push(node.left, node.right);
  }
  const o = 8 * bestI, t = bestT;
  const point = [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3],
    ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
  return { u: (bestI + t) / count, point, distance: Math.sqrt(best) };
}
