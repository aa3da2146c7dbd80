// Triangles for the WebGL2 back end, pure, in the curve's local coordinates, as flat arrays
// [x0, y0, x1, y1, x2, y2, ...] (three points a triangle).
//   fills:   a fan from each contour's first point. The fan's triangles overlap with signs: the
//            stencil counts them (+1 front, -1 back), so a point's count is its winding number
//            and nonzero / even-odd are tests on the count.
//   strokes: stroke.js (caps, joins) and dash.js (dashes), re-exported here.

/** Fan triangles of closed contours (each a flat point array without the repeated first point). */
export function fanTriangles(contours) {
  let n = 0;
  for (const c of contours) n += Math.max(0, c.length / 2 - 2);
  const out = new Float32Array(6 * n);
  let k = 0;
  for (const c of contours) {
    const m = c.length / 2;
    for (let i = 1; i + 1 < m; i++) {
      out[k++] = c[0]; out[k++] = c[1];
      out[k++] = c[2 * i]; out[k++] = c[2 * i + 1];
      out[k++] = c[2 * i + 2]; out[k++] = c[2 * i + 3];
    }
  }
  return out;
}

/**
 * Triangles that tile a contour exactly (no overlaps, no signs), or null: a fan from the
 * contour's centroid when every triangle turns the same way and the fan goes round once, which
 * holds for convex and star-shaped contours (most shapes drawn). Inside, the winding is then 1 and
 * outside 0, so both fill rules are the fan itself and the stencil passes are not needed.
 */
export function directFan(c) {
  const m = c.length / 2, A = signedArea(c);
  if (m < 3 || !(Math.abs(A) > 0)) return null;
  let cx = 0, cy = 0;
  for (let i = 0, j = m - 1; i < m; j = i++) {
    const f = c[2 * j] * c[2 * i + 1] - c[2 * i] * c[2 * j + 1];
    cx += (c[2 * j] + c[2 * i]) * f; cy += (c[2 * j + 1] + c[2 * i + 1]) * f;
  }
  cx /= 6 * A; cy /= 6 * A;
  const out = new Float32Array(6 * m), sign = Math.sign(A);
  let turn = 0;
  for (let i = 0; i < m; i++) {
    const j = (i + 1) % m, ax = c[2 * i] - cx, ay = c[2 * i + 1] - cy, bx = c[2 * j] - cx, by = c[2 * j + 1] - cy;
    const cross = ax * by - ay * bx;
    if (cross * sign < 0) return null;
    turn += Math.atan2(cross, ax * bx + ay * by);
    out.set([cx, cy, c[2 * i], c[2 * i + 1], c[2 * j], c[2 * j + 1]], 6 * i);
  }
  return Math.abs(Math.abs(turn) - 2 * Math.PI) < 1e-6 ? out : null;
}

/** Signed area of a contour (positive when it turns clockwise on screen, y down). */
export function signedArea(c) {
  let a = 0;
  const m = c.length / 2;
  for (let i = 0, j = m - 1; i < m; j = i++) a += c[2 * j] * c[2 * i + 1] - c[2 * i] * c[2 * j + 1];
  return a / 2;
}

/** Points first..last of a flat array with repeats (closer than eps) dropped; closed drops a last point equal to the first. */
export function dedupe(points, first, last, closed, eps = 1e-9) {
  const out = [];
  for (let i = first; i <= last; i++) {
    const x = points[2 * i], y = points[2 * i + 1], n = out.length;
    if (n && Math.abs(x - out[n - 2]) <= eps && Math.abs(y - out[n - 1]) <= eps) continue;
    out.push(x, y);
  }
  if (closed && out.length >= 4 && Math.abs(out[0] - out[out.length - 2]) <= eps && Math.abs(out[1] - out[out.length - 1]) <= eps) out.length -= 2;
  return out;
}

/**
 * dedupe() that carries a flag per point along (corners: a dropped repeat passes its flag on to
 * the point kept): { pts, flags }. flags may be null (then all 1).
 */
export function dedupeFlags(points, first, last, closed, flags, eps = 1e-9) {
  const out = [], f = [];
  for (let i = first; i <= last; i++) {
    const x = points[2 * i], y = points[2 * i + 1], n = out.length, fl = flags ? flags[i] : 1;
    if (n && Math.abs(x - out[n - 2]) <= eps && Math.abs(y - out[n - 1]) <= eps) { f[n / 2 - 1] |= fl; continue; }
    out.push(x, y); f.push(fl);
  }
  if (closed && out.length >= 4 && Math.abs(out[0] - out[out.length - 2]) <= eps && Math.abs(out[1] - out[out.length - 1]) <= eps) {
    out.length -= 2; f[0] |= f.pop();
  }
  return { pts: out, flags: f };
}

export { strokeTriangles, dotTriangles, arcStep } from './stroke.js';
