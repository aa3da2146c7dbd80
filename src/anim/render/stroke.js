// Stroke triangles for the WebGL2 back end, pure, in the curve's local coordinates: flat arrays
// [x0, y0, x1, y1, x2, y2, ...] (three points a triangle), matching Canvas2D's and SVG's stroke.
//
// The body is a strip: a quad per step between offset pairs P ± h n (n the step's left normal).
// Where the turn at a point is slight (every join style is then within tol/2 of the mitred pair)
// the two quads share one mitred pair; elsewhere each quad ends square and a join fills the outer
// side: a fan from the inner corner of the quad before over the join's outline (round: chords
// within tol of the circle; miter: the miter point, when 1 / cos(turn / 2) is at most the limit
// of 4, else bevel; bevel: the chord), closed by one triangle onto the quad after. Points of a
// flattened curve inside a segment always join round (the offset of a smooth curve); the styled
// join is only where `corners` marks a corner (a key whose tangents differ), or everywhere when
// `corners` is null. Caps at open ends: butt (none), square (a quad h long), round (a half disc).
// Every edge two pieces meet on is shared vertex for vertex (the same floats): rasterisers snap
// vertices to a sub-pixel grid, and T-junctions open cracks a sample wide. Pieces overlap on the
// inner side of turns; the back end draws each stroke at its own depth so that no pixel is
// painted twice by one stroke.
//
// Hairlines: with `centres` (an array) every vertex pushed onto `out` also pushes the point of
// the polyline it is offset from (a strip's polyline point, a join's or a cap's centre) onto
// `centres`, so that the back end can widen a stroke that would be thinner than a device pixel
// about its centre line (webgl2.js): every piece scales about its own centre, shared vertices
// share centres, so the widened stroke stays crack-free.

const MITER = 4;

/** Largest angle of one chord of a circle of radius r that keeps within tol of it. */
export function arcStep(r, tol) {
  return tol >= r ? Math.PI / 2 : Math.min(Math.PI / 2, 2 * Math.acos(1 - tol / r));
}

/**
 * Stroke triangles of a polyline (flat array, repeats already dropped) with half width h, pushed
 * onto `out` (a plain array, so that runs and dashes of one curve share it).
 * opts: { cap: 'round' | 'butt' | 'square', join: 'round' | 'miter' | 'bevel', corners: per point
 * 1 where the join is styled (null: at every point), centres: an array for the vertices' centres
 * (see above; null: none) }.
 */
export function strokeTriangles(pts, closed, h, tol, out = [], { cap = 'round', join = 'round', corners = null, centres = null } = {}) {
  const n = pts.length / 2;
  if (!(h > 0) || n < 1) return out;
  if (n < 2) return out; // a lone point: see dotTriangles (only dashes draw them, as SVG)
  const step = arcStep(h, tol), segs = closed ? n : n - 1;
  const ux = new Float64Array(segs), uy = new Float64Array(segs);
  for (let i = 0; i < segs; i++) {
    const j = (i + 1) % n, dx = pts[2 * j] - pts[2 * i], dy = pts[2 * j + 1] - pts[2 * i + 1], L = Math.hypot(dx, dy);
    ux[i] = dx / L; uy[i] = dy / L;
  }
  // Offset pairs: where each quad starts (left, right) and where the quad before ends.
  const startL = new Float64Array(2 * n), startR = new Float64Array(2 * n), endL = new Float64Array(2 * n), endR = new Float64Array(2 * n);
  const corner = new Int8Array(n); // 0 none (mitred or an open end), +1 / -1: a join, outer side left / right
  const kind = new Uint8Array(n); // 0 round, 1 miter, 2 bevel
  const JOIN = join === 'miter' ? 1 : join === 'bevel' ? 2 : 0;
  const roundLimit = 1 + tol / (2 * h); // 1 / cos(turn / 2) at most this: the miter is within tol/2 of the round join
  for (let i = 0; i < n; i++) {
    const x = pts[2 * i], y = pts[2 * i + 1], hasPrev = closed || i > 0, hasNext = closed || i < n - 1;
    const p = (i - 1 + segs) % segs, q = i % segs;
    const pnx = hasPrev ? -uy[p] : -uy[q], pny = hasPrev ? ux[p] : ux[q];
    const nnx = hasNext ? -uy[q] : pnx, nny = hasNext ? ux[q] : pny;
    const dot = pnx * nnx + pny * nny;
    if (hasPrev && hasNext && dot < 1 - 1e-15) {
      const c = Math.sqrt((1 + dot) / 2); // cos(turn / 2)
      const k = !corners || corners[i] ? JOIN : 0;
      // Slight turns: the mitred pair is within tol/2 of the join (for bevel: of its chord).
      const slight = c > 0 && (k === 2 ? h * (1 / c - c) <= tol / 2 : 1 / c <= roundLimit);
      if (slight) {
        const m = h / (1 + dot), mx = (pnx + nnx) * m, my = (pny + nny) * m;
        startL[2 * i] = endL[2 * i] = x + mx; startL[2 * i + 1] = endL[2 * i + 1] = y + my;
        startR[2 * i] = endR[2 * i] = x - mx; startR[2 * i + 1] = endR[2 * i + 1] = y - my;
        continue;
      }
      corner[i] = ux[p] * uy[q] - uy[p] * ux[q] > 0 ? -1 : 1; // turning right (y down): the outer side is the left
      kind[i] = k === 1 && !(c > 0 && 1 / c <= MITER) ? 2 : k;
    }
    endL[2 * i] = x + pnx * h; endL[2 * i + 1] = y + pny * h; endR[2 * i] = x - pnx * h; endR[2 * i + 1] = y - pny * h;
    startL[2 * i] = x + nnx * h; startL[2 * i + 1] = y + nny * h; startR[2 * i] = x - nnx * h; startR[2 * i + 1] = y - nny * h;
  }
  const C = centres;
  for (let i = 0; i < segs; i++) {
    const j = (i + 1) % n;
    out.push(startL[2 * i], startL[2 * i + 1], startR[2 * i], startR[2 * i + 1], endL[2 * j], endL[2 * j + 1],
      endL[2 * j], endL[2 * j + 1], startR[2 * i], startR[2 * i + 1], endR[2 * j], endR[2 * j + 1]);
    if (C) {
      const ax = pts[2 * i], ay = pts[2 * i + 1], bx = pts[2 * j], by = pts[2 * j + 1];
      C.push(ax, ay, ax, ay, bx, by, bx, by, ax, ay, bx, by);
    }
  }
  for (let i = 0; i < n; i++) {
    if (!corner[i]) continue;
    const left = corner[i] > 0, cx = pts[2 * i], cy = pts[2 * i + 1];
    const mark = C ? out.length : 0;
    const o1 = left ? endL : endR, i1 = left ? endR : endL, o2 = left ? startL : startR, i2 = left ? startR : startL;
    const ax = o1[2 * i] - cx, ay = o1[2 * i + 1] - cy, bx = o2[2 * i] - cx, by = o2[2 * i + 1] - cy;
    const px = i1[2 * i], py = i1[2 * i + 1];
    if (kind[i] === 0) fan(out, px, py, cx, cy, o1[2 * i], o1[2 * i + 1], o2[2 * i], o2[2 * i + 1], Math.atan2(ax * by - ay * bx, ax * bx + ay * by), step);
    else if (kind[i] === 2) out.push(px, py, o1[2 * i], o1[2 * i + 1], o2[2 * i], o2[2 * i + 1]);
    else {
      // The miter point: along the outer bisector at h / cos(turn / 2).
      const sx = ax + bx, sy = ay + by, s = Math.hypot(sx, sy), c = s / (2 * h), r = h / c;
      const mx = cx + (sx / s) * r, my = cy + (sy / s) * r;
      out.push(px, py, o1[2 * i], o1[2 * i + 1], mx, my, px, py, mx, my, o2[2 * i], o2[2 * i + 1]);
    }
    out.push(px, py, o2[2 * i], o2[2 * i + 1], i2[2 * i], i2[2 * i + 1]);
    if (C) centreFrom(C, mark, out.length, cx, cy);
  }
  if (!closed && cap !== 'butt') {
    const e = n - 1, mark = C ? out.length : 0;
    if (cap === 'round') {
      // Half circles from one corner of the end through the outward direction to the other.
      fan(out, startL[0], startL[1], pts[0], pts[1], startR[0], startR[1], startL[0], startL[1], -Math.PI, step);
      if (C) centreFrom(C, mark, out.length, pts[0], pts[1]);
      const mid = out.length;
      fan(out, endR[2 * e], endR[2 * e + 1], pts[2 * e], pts[2 * e + 1], endL[2 * e], endL[2 * e + 1], endR[2 * e], endR[2 * e + 1], -Math.PI, step);
      if (C) centreFrom(C, mid, out.length, pts[2 * e], pts[2 * e + 1]);
    } else {
      // Squares: the end's pair pushed out by h along the line.
      const bx = -ux[0] * h, by = -uy[0] * h, fx = ux[segs - 1] * h, fy = uy[segs - 1] * h;
      quad(out, startL[0], startL[1], startR[0], startR[1], startR[0] + bx, startR[1] + by, startL[0] + bx, startL[1] + by);
      if (C) centreFrom(C, mark, out.length, pts[0], pts[1]);
      const mid = out.length;
      quad(out, endR[2 * e], endR[2 * e + 1], endL[2 * e], endL[2 * e + 1], endL[2 * e] + fx, endL[2 * e + 1] + fy, endR[2 * e] + fx, endR[2 * e + 1] + fy);
      if (C) centreFrom(C, mid, out.length, pts[2 * e], pts[2 * e + 1]);
    }
  }
  return out;
}

// The centre (x, y) for the vertices out[from..to) (flat x, y pairs) just pushed.
function centreFrom(C, from, to, x, y) {
  for (let k = from; k < to; k += 2) C.push(x, y);
}

/**
 * The caps of a zero-length piece (a dash of length 0) at (x, y), as Chromium draws them (Canvas2D
 * and SVG alike): a disc of radius h (round), a square of side 2h on the axes (square: Skia does
 * not turn it along the curve, though SVG 2 says it should), nothing (butt).
 */
export function dotTriangles(x, y, h, tol, cap, out = [], centres = null) {
  if (!(h > 0) || cap === 'butt') return out;
  const mark = out.length;
  if (cap === 'round') fan(out, x + h, y, x, y, x + h, y, x + h, y, 2 * Math.PI, arcStep(h, tol));
  else quad(out, x - h, y - h, x + h, y - h, x + h, y + h, x - h, y + h);
  if (centres) centreFrom(centres, mark, out.length, x, y);
  return out;
}

const quad = (out, ax, ay, bx, by, cx, cy, dx, dy) => out.push(ax, ay, bx, by, cx, cy, ax, ay, cx, cy, dx, dy);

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
    if (!(NX === px && NY === py) && !(X === px && Y === py)) out.push(px, py, X, Y, NX, NY);
    x = nx; y = ny; X = NX; Y = NY;
  }
}
