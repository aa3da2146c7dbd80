// Triangles for the WebGL2 back end, pure, in the curve's local coordinates, as flat arrays
// [x0, y0, x1, y1, x2, y2, ...] (three points a triangle).
//   fills:   a fan from each contour's first point. The fan's triangles overlap with signs: the
//            stencil counts them (+1 front, -1 back), so a point's count is its winding number
//            and nonzero / even-odd are tests on the count.
//   strokes: a quad per polyline step (two half-quads either side of the centre line), a round join (a fan on the outer side of the turn, chords
//            within `tol` of the circle) at every corner, round caps at open ends. The pieces
//            overlap at joins; the back end draws each stroke at its own depth so that no pixel
//            is painted twice by one stroke.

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

/** Largest angle of one chord of a circle of radius r that keeps within tol of it. */
export function arcStep(r, tol) {
  return tol >= r ? Math.PI / 2 : Math.min(Math.PI / 2, 2 * Math.acos(1 - tol / r));
}

/**
 * Stroke triangles of a polyline (flat array, repeats already dropped) with half width h.
 * `out` is a plain array the triangles are pushed onto (so runs of one curve share it).
 */
export function strokeTriangles(pts, closed, h, tol, out = []) {
  const n = pts.length / 2;
  if (n < 2 || !(h > 0)) return out;
  const step = arcStep(h, tol), segs = closed ? n : n - 1;
  const ux = new Float64Array(segs), uy = new Float64Array(segs);
  for (let i = 0; i < segs; i++) {
    const j = (i + 1) % n, dx = pts[2 * j] - pts[2 * i], dy = pts[2 * j + 1] - pts[2 * i + 1], L = Math.hypot(dx, dy);
    ux[i] = dx / L; uy[i] = dy / L;
    const nx = -uy[i] * h, ny = ux[i] * h;
    const ax = pts[2 * i], ay = pts[2 * i + 1], bx = pts[2 * j], by = pts[2 * j + 1];
    // Two half-quads on either side of the centre line, so that joins and caps meet them edge to edge.
    out.push(ax + nx, ay + ny, ax, ay, bx + nx, by + ny, bx + nx, by + ny, ax, ay, bx, by,
      ax, ay, ax - nx, ay - ny, bx, by, bx, by, ax - nx, ay - ny, bx - nx, by - ny);
  }
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); i++) {
    const p = (i - 1 + segs) % segs, cross = ux[p] * uy[i] - uy[p] * ux[i], dot = ux[p] * ux[i] + uy[p] * uy[i];
    if (Math.abs(cross) < 1e-12 && dot > 0) continue;
    const s = cross > 0 ? -h : h; // the outer side of the turn
    const ox = -uy[p] * s, oy = ux[p] * s, qx = -uy[i] * s, qy = ux[i] * s;
    arc(out, pts[2 * i], pts[2 * i + 1], ox, oy, qx, qy, Math.atan2(ox * qy - oy * qx, ox * qx + oy * qy), step);
  }
  if (!closed) {
    // Caps: half circles from +n through the outward direction to -n.
    const l = segs - 1;
    arc(out, pts[0], pts[1], -(-uy[0] * h), -(ux[0] * h), -uy[0] * h, ux[0] * h, -Math.PI, step);
    arc(out, pts[2 * n - 2], pts[2 * n - 1], -uy[l] * h, ux[l] * h, -(-uy[l] * h), -(ux[l] * h), -Math.PI, step);
  }
  return out;
}

// A fan around (cx, cy) from the offset (ox, oy) to (qx, qy), turning by angle (signed), in
// chords of at most step. Its first and last edges are exactly the half-quads' end edges (the
// same floating-point vertices), so that nothing meets in T-junctions, which rasterisers (snapping
// vertices to a sub-pixel grid) crack open by a sample here and there.
function arc(out, cx, cy, ox, oy, qx, qy, angle, step) {
  const k = Math.max(1, Math.ceil(Math.abs(angle) / step)), d = angle / k, c = Math.cos(d), s = Math.sin(d);
  let x = ox, y = oy;
  for (let j = 0; j < k; j++) {
    let nx = x * c - y * s, ny = x * s + y * c;
    if (j === k - 1) { nx = qx; ny = qy; }
    out.push(cx, cy, cx + x, cy + y, cx + nx, cy + ny);
    x = nx; y = ny;
  }
}
