// length (exact, and with { tolerance: 1e-3 }), nearest, bounds and split of single cubic Bezier segments: the core against bezier-js,
// on the same seeded segments, timed and checked for accuracy against bench/reference.js.
//
// Fairness: both sides' objects are built outside the timed loop. The core caches derived data
// per curve object (WeakMap: packed coefficients, structure, nearest's box tree), and bezier-js
// caches per Bezier object (project's 100-point look-up table), so every repetition hands each
// timed call a fresh, never-seen object on both sides: the timings include that real work.
// The "warm" rows call again on the same objects, where both caches are hot: what is left is
// the algorithm itself.
import { Bezier } from 'bezier-js';
import { length, nearest, bounds, split } from '../src/splines/index.js';
import { compare, rng, sink } from './harness.js';
import { segmentCurve } from './cases.js';
import { refLength, refDistance, refBounds, bez, size } from './reference.js';

const COPIES = 2; // calls per segment in one repetition (small batches: less exposed to preemption)

const toBezier = ([A, B, C, D]) => new Bezier(A[0], A[1], B[0], B[1], C[0], C[1], D[0], D[1]);

// Inputs shared by the operations: a query point and a split parameter per segment.
function inputs(segs, seed) {
  const r = rng(seed);
  return segs.map((b) => {
    const xs = b.map((p) => p[0]), ys = b.map((p) => p[1]);
    const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const q = [x0 + (x1 - x0) * (1.5 * r() - 0.25), y0 + (y1 - y0) * (1.5 * r() - 0.25)];
    return { b, q, qo: { x: q[0], y: q[1] }, t: 0.05 + 0.9 * r(), size: size(b) };
  });
}

// The timed bodies, one per operation and side; `objs` are fresh objects for this repetition.
const ROUGH = { tolerance: 1e-3 };
const OPS = {
  length: {
    ours: (objs) => { for (const c of objs) sink(length(c)); },
    peer: (objs) => { for (const z of objs) sink(z.length()); },
  },
  lengthRough: {
    ours: (objs) => { for (const c of objs) sink(length(c, ROUGH)); },
    peer: (objs) => { for (const z of objs) sink(z.length()); },
  },
  nearest: {
    ours: (objs, ins) => { for (let k = 0; k < objs.length; k++) sink(nearest(objs[k], ins[k % ins.length].q).distance); },
    peer: (objs, ins) => { for (let k = 0; k < objs.length; k++) sink(objs[k].project(ins[k % ins.length].qo).d); },
  },
  bounds: {
    ours: (objs) => { for (const c of objs) sink(bounds(c).max[0]); },
    peer: (objs) => { for (const z of objs) sink(z.bbox().x.max); },
  },
  split: {
    ours: (objs, ins) => { for (let k = 0; k < objs.length; k++) sink(split(objs[k], ins[k % ins.length].t)[1].keys.length); },
    peer: (objs, ins) => { for (let k = 0; k < objs.length; k++) sink(objs[k].split(ins[k % ins.length].t).right.points.length); },
  },
};

/** Median ns per call of every operation, ours and bezier-js: { op: { ours, peer } }. */
export function timeSegmentOps(segs, seed) {
  const ins = inputs(segs, seed);
  const curves = ins.map((s, k) => segmentCurve(s.b, `s${k}`));
  const fresh = (make) => () => { const out = []; for (let c = 0; c < COPIES; c++) for (let k = 0; k < ins.length; k++) out.push(make(k)); return out; };
  const oursFresh = fresh((k) => ({ ...curves[k] })), peerFresh = fresh((k) => toBezier(ins[k].b));
  // Warm: the same objects again, caches built by one earlier call; new query points and t.
  const warmIns = [];
  for (let c = 0; c < COPIES; c++) warmIns.push(...inputs(segs, seed + 1 + c));
  const oursWarm = curves.map((c) => ({ ...c })), peerWarm = ins.map((s) => toBezier(s.b));
  const rep = (objs) => () => { const out = []; for (let c = 0; c < COPIES; c++) out.push(...objs); return out; };
  const result = {};
  for (const [op, f] of Object.entries(OPS)) {
    result[op] = compare({
      ours: { setup: oursFresh, run: (objs) => { f.ours(objs, ins); return objs.length; } },
      peer: { setup: peerFresh, run: (objs) => { f.peer(objs, ins); return objs.length; } },
    });
    f.ours(oursWarm, ins); f.peer(peerWarm, ins);
    result[`${op}Warm`] = compare({
      ours: { setup: rep(oursWarm), run: (objs) => { f.ours(objs, warmIns); return objs.length; } },
      peer: { setup: rep(peerWarm), run: (objs) => { f.peer(objs, warmIns); return objs.length; } },
    });
  }
  return result;
}

/**
 * Largest errors over the set, ours and bezier-js: length relative to the reference length;
 * nearest distance minus the reference distance, over the segment's size; bounds, the largest
 * deviation of the four extremes, over size; split, the largest |half(s) - P(t s)| (left) or
 * |half(s) - P(t + (1 - t) s)| (right) at 9 values of s, over size.
 */
export function segmentAccuracy(segs, seed) {
  const ins = inputs(segs, seed);
  const err = { length: [0, 0], lengthRough: [0, 0], nearest: [0, 0], bounds: [0, 0], split: [0, 0] };
  const up = (key, side, e) => { if (!(e <= err[key][side])) err[key][side] = e; }; // NaN sticks
  for (let k = 0; k < ins.length; k++) {
    const { b, q, qo, t, size: L } = ins[k], curve = segmentCurve(b), z = toBezier(b);
    const len = refLength(b);
    up('length', 0, Math.abs(length(curve) - len) / len);
    up('length', 1, Math.abs(z.length() - len) / len);
    up('lengthRough', 0, Math.abs(length(curve, ROUGH) - len) / len);
    up('lengthRough', 1, Math.abs(z.length() - len) / len);
    const d = refDistance(b, q);
    up('nearest', 0, (nearest(curve, q).distance - d) / L);
    up('nearest', 1, (z.project(qo).d - d) / L);
    const rb = refBounds(b), ob = bounds(curve), pb = z.bbox();
    up('bounds', 0, Math.max(...[ob.min[0], ob.min[1], ob.max[0], ob.max[1]].map((v, j) => Math.abs(v - rb[j]))) / L);
    up('bounds', 1, Math.max(...[pb.x.min, pb.y.min, pb.x.max, pb.y.max].map((v, j) => Math.abs(v - rb[j]))) / L);
    const [l, r] = split(curve, t), ps = z.split(t);
    const ourHalves = [l, r].map((c) => [c.keys[0].p, c.keys[0].out, c.keys[1].in, c.keys[1].p]);
    const peerHalves = [ps.left, ps.right].map((h) => h.points.map((p) => [p.x, p.y]));
    up('split', 0, splitError(b, t, ourHalves) / L);
    up('split', 1, splitError(b, t, peerHalves) / L);
  }
  return err;
}

function splitError(b, t, [left, right]) {
  let e = 0;
  for (let j = 0; j <= 8; j++) {
    const s = j / 8;
    for (const [half, v] of [[left, t * s], [right, t + (1 - t) * s]]) {
      const p = bez(half, s), want = bez(b, v);
      e = Math.max(e, Math.hypot(p[0] - want[0], p[1] - want[1]));
    }
  }
  return e;
}
