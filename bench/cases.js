// Seeded inputs of the benchmarks: single cubic Bezier segments (random, and near-cusp), the
// curve objects of the core built from them, and long random smooth curves.
import { rng } from './harness.js';

/** Random segments: four control points uniform in a 100 x 100 box (loops and all). */
export function randomSegments(n, seed) {
  const r = rng(seed), pt = () => [100 * r(), 100 * r()];
  return Array.from({ length: n }, () => [pt(), pt(), pt(), pt()]);
}

/**
 * Near-cusp segments: A, B, C random, and D chosen so that |P'(t0)| = eps · size at a random
 * t0 in [0.3, 0.7], with eps from 1e-3 down to 1e-7. The speed nearly vanishes at t0, where a
 * fixed-order quadrature of sqrt(P'·P') loses its accuracy.
 */
export function nearCuspSegments(n, seed) {
  const r = rng(seed), pt = () => [100 * r(), 100 * r()];
  return Array.from({ length: n }, () => {
    const A = pt(), B = pt(), C = pt(), t = 0.3 + 0.4 * r(), s = 1 - t;
    const eps = 100 * 10 ** -(3 + 4 * r()), ang = 2 * Math.PI * r();
    const v = [eps * Math.cos(ang), eps * Math.sin(ang)];
    // P'(t) / 3 = s² (B - A) + 2 s t (C - B) + t² (D - C) = v / 3
    const D = [0, 1].map((d) => C[d] + (v[d] / 3 - s * s * (B[d] - A[d]) - 2 * s * t * (C[d] - B[d])) / (t * t));
    return [A, B, C, D];
  });
}

/** The core's curve object for one Bezier segment [A, B, C, D]. */
export function segmentCurve([A, B, C, D], id = 'seg') {
  return {
    id, name: id, type: 'bezier', closed: false, style: {},
    keys: [{ p: A, in: A, out: B, continuity: 'C0' }, { p: D, in: C, out: D, continuity: 'C0' }],
  };
}

/** A random smooth walk of n keys (step 1, heading turning by at most ±0.35 rad a key). */
export function walkKeys(n, seed) {
  const r = rng(seed), keys = [];
  let x = 0, y = 0, h = 0;
  for (let k = 0; k < n; k++) {
    keys.push([x, y]);
    h += 0.7 * (r() - 0.5);
    x += Math.cos(h); y += Math.sin(h);
  }
  return keys;
}

/** A catmull-rom curve through the given points. */
export function catmullRomCurve(points, id = 'walk') {
  return { id, name: id, type: 'catmull-rom', closed: false, style: {}, keys: points.map((p) => ({ p, continuity: 'C1' })) };
}
