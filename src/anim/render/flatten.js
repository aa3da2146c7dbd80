// Flattening cubic Beziers to polylines, pure. A cubic's distance from its chords over n uniform
// steps in t is at most (3/4) · M / n², M = max |P_i - 2 P_(i+1) + P_(i+2)| (Wang's bound, degree
// 3: d (d - 1) / 8 = 3/4), so n = ceil(sqrt(3 M / (4 tol))) keeps every point of the curve within
// `tol` of the polyline.
import { toBeziers } from '../../splines/bezier.js';

const MAX_STEPS = 4096;

/** Steps for one segment [p0, p1, p2, p3] at tolerance tol. */
export function stepsFor([p0, p1, p2, p3], tol) {
  const ax = p0[0] - 2 * p1[0] + p2[0], ay = p0[1] - 2 * p1[1] + p2[1];
  const bx = p1[0] - 2 * p2[0] + p3[0], by = p1[1] - 2 * p2[1] + p3[1];
  const M = Math.sqrt(Math.max(ax * ax + ay * ay, bx * bx + by * by));
  if (!(M > 0)) return 1;
  return Math.min(MAX_STEPS, Math.max(1, Math.ceil(Math.sqrt((0.75 * M) / tol))));
}

/**
 * The curve as one polyline: { points: Float64Array [x0, y0, x1, y1, ...], count, starts } where
 * segment i runs from point starts[i] to point starts[i + 1] (starts has count-of-segments + 1
 * entries). A closed curve's last point repeats its first.
 */
export function flattenCurve(curve, tol) {
  const bez = toBeziers(curve), m = bez.length;
  if (m === 0) {
    const p = curve.keys[0]?.p;
    return { points: new Float64Array(p ? [p[0], p[1]] : []), count: p ? 1 : 0, starts: new Int32Array([0]) };
  }
  const steps = new Int32Array(m);
  let total = 1;
  for (let i = 0; i < m; i++) total += (steps[i] = stepsFor(bez[i], tol));
  const points = new Float64Array(2 * total), starts = new Int32Array(m + 1);
  points[0] = bez[0][0][0]; points[1] = bez[0][0][1];
  let k = 1;
  for (let i = 0; i < m; i++) {
    starts[i] = k - 1;
    const [p0, p1, p2, p3] = bez[i], n = steps[i];
    for (let j = 1; j <= n; j++) {
      const t = j / n, s = 1 - t, w0 = s * s * s, w1 = 3 * s * s * t, w2 = 3 * s * t * t, w3 = t * t * t;
      points[2 * k] = w0 * p0[0] + w1 * p1[0] + w2 * p2[0] + w3 * p3[0];
      points[2 * k + 1] = w0 * p0[1] + w1 * p1[1] + w2 * p2[1] + w3 * p3[1];
      k++;
    }
  }
  starts[m] = k - 1;
  return { points, count: total, starts };
}

/** Box [x0, y0, x1, y1] of points first..last of a flat array. */
export function boxOf(points, first = 0, last = points.length / 2 - 1) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = first; i <= last; i++) {
    const x = points[2 * i], y = points[2 * i + 1];
    if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
  }
  return [x0, y0, x1, y1];
}
