// Triangles for the WebGL2 back end, pure, in the curve's local coordinates, as flat arrays
// [x0, y0, x1, y1, x2, y2, ...] (three points a triangle).
//   fills:   a fan from each contour's first point. The fan's triangles overlap with signs: the
//            stencil counts them (+1 front, -1 back), so a point's count is its winding number
//            and nonzero / even-odd are tests on the count.
//   strokes: a strip of quads with mitred pairs where the turn is slight, round joins (fans on
//            the outer side, chords within `tol` of the circle) at corners, round caps at open
//            ends. Pieces overlap on the inner side of turns; the back end draws each stroke at
//            its own depth so that no pixel is painted twice by one stroke.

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

/** Largest angle of one chord of a circle of radius r that keeps within tol of it. */
export function arcStep(r, tol) {
  return tol >= r ? Math.PI / 2 : Math.min(Math.PI / 2, 2 * Math.acos(1 - tol / r));
}

/**
 * Stroke triangles of a polyline (flat array, repeats already dropped) with half width h, pushed
 * onto `out` (a plain array, so that runs of one curve share it).
 * The body is a strip: a quad per step between offset pairs P ± offset. Where the turn is slight
 * (a miter would stick out past the round join by at most tol/2) the two quads share one mitred
 * pair; elsewhere each quad ends square and a round join fills the outer side: a fan from the
 * inner corner of the quad before, closed by one triangle onto the quad after. Caps are fans from
 * one end corner. Every edge two pieces meet on is shared vertex for vertex (the same floats):
 * rasterisers snap vertices to a sub-pixel grid, and T-junctions open cracks a sample wide.
 */
export function strokeTriangles(pts, closed, h, tol, out = []) {
  const n = pts.length / 2;
  if (n < 2 || !(h > 0)) return out;
  const step = arcStep(h, tol), segs = closed ? n : n - 1;
  const ux = new Float64Array(segs), uy = new Float64Array(segs);
  for (let i = 0; i < segs; i++) {
    const j = (i + 1) % n, dx = pts[2 * j] - pts[2 * i], dy = pts[2 * j + 1] - pts[2 * i + 1], L = Math.hypot(dx, dy);
    ux[i] = dx / L; uy[i] = dy / L;
  }
  // Offset pairs: where each quad starts (left, right) and where the quad before ends.
  const startL = new Float64Array(2 * n), startR = new Float64Array(2 * n), endL = new Float64Array(2 * n), endR = new Float64Array(2 * n);
  const corner = new Int8Array(n); // 0 none (mitred or an open end), +1 / -1: round join, outer side left / right
  const miterLimit = 1 + tol / (2 * h); // 1 / cos(turn / 2) at most this: the miter is within tol/2 of the round join
  for (let i = 0; i < n; i++) {
    const x = pts[2 * i], y = pts[2 * i + 1], hasPrev = closed || i > 0, hasNext = closed || i < n - 1;
    const p = (i - 1 + segs) % segs, q = i % segs;
    const pnx = hasPrev ? -uy[p] : -uy[q], pny = hasPrev ? ux[p] : ux[q];
    const nnx = hasNext ? -uy[q] : pnx, nny = hasNext ? ux[q] : pny;
    const dot = pnx * nnx + pny * nny;
    if (hasPrev && hasNext && dot < 1 - 1e-15) {
      const c = Math.sqrt((1 + dot) / 2); // cos(turn / 2)
      if (c > 0 && 1 / c <= miterLimit) {
        const k = h / (1 + dot), mx = (pnx + nnx) * k, my = (pny + nny) * k;
        startL[2 * i] = endL[2 * i] = x + mx; startL[2 * i + 1] = endL[2 * i + 1] = y + my;
        startR[2 * i] = endR[2 * i] = x - mx; startR[2 * i + 1] = endR[2 * i + 1] = y - my;
        continue;
      }
      corner[i] = ux[p] * uy[q] - uy[p] * ux[q] > 0 ? -1 : 1; // turning right (y down): the outer side is the left
    }
    endL[2 * i] = x + pnx * h; endL[2 * i + 1] = y + pny * h; endR[2 * i] = x - pnx * h; endR[2 * i + 1] = y - pny * h;
    startL[2 * i] = x + nnx * h; startL[2 * i + 1] = y + nny * h; startR[2 * i] = x - nnx * h; startR[2 * i + 1] = y - nny * h;
  }
  for (let i = 0; i < segs; i++) {
    const j = (i + 1) % n;
    out.push(startL[2 * i], startL[2 * i + 1], startR[2 * i], startR[2 * i + 1], endL[2 * j], endL[2 * j + 1],
      endL[2 * j], endL[2 * j + 1], startR[2 * i], startR[2 * i + 1], endR[2 * j], endR[2 * j + 1]);
  }
  for (let i = 0; i < n; i++) {
    if (!corner[i]) continue;
    const left = corner[i] > 0, cx = pts[2 * i], cy = pts[2 * i + 1];
    const o1 = left ? endL : endR, i1 = left ? endR : endL, o2 = left ? startL : startR, i2 = left ? startR : startL;
    const ax = o1[2 * i] - cx, ay = o1[2 * i + 1] - cy, bx = o2[2 * i] - cx, by = o2[2 * i + 1] - cy;
    fan(out, i1[2 * i], i1[2 * i + 1], cx, cy, o1[2 * i], o1[2 * i + 1], o2[2 * i], o2[2 * i + 1], Math.atan2(ax * by - ay * bx, ax * bx + ay * by), step);
    out.push(i1[2 * i], i1[2 * i + 1], o2[2 * i], o2[2 * i + 1], i2[2 * i], i2[2 * i + 1]);
  }
  if (!closed) {
    // Caps: half circles from one corner of the end through the outward direction to the other.
    const e = n - 1;
    fan(out, startL[0], startL[1], pts[0], pts[1], startR[0], startR[1], startL[0], startL[1], -Math.PI, step);
    fan(out, endR[2 * e], endR[2 * e + 1], pts[2 * e], pts[2 * e + 1], endL[2 * e], endL[2 * e + 1], endR[2 * e], endR[2 * e + 1], -Math.PI, step);
  }
  return out;
}

// Triangles from the apex (px, py) over the arc around (cx, cy) from point (ax, ay) to point
// (bx, by), turning by angle (signed) in chords of at most step; the arc's end points are
// passed in, not recomputed, so that they are the very vertices of the quads beside it. A
// triangle that would have the apex as a corner twice (a cap's last) is left out.
function fan(out, px, py, cx, cy, ax, ay, bx, by, angle, step) {
  const k = Math.max(1, Math.ceil(Math.abs(angle) / step)), d = angle / k, c = Math.cos(d), s = Math.sin(d);
  let x = ax - cx, y = ay - cy, X = ax, Y = ay;
  for (let j = 0; j < k; j++) {
    const nx = x * c - y * s, ny = x * s + y * c;
    const NX = j === k - 1 ? bx : cx + nx, NY = j === k - 1 ? by : cy + ny;
    if (!(NX === px && NY === py)) out.push(px, py, X, Y, NX, NY);
    x = nx; y = ny; X = NX; Y = NY;
  }
}
