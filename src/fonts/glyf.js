// TrueType outlines (loca + glyf): simple glyphs and composites (components placed by offset or
// by matching points, with their scale or 2x2 transform), turned into contours of exact cubic
// segments. Quadratic B-splines become cubics exactly: between two off-curve points the implied
// on-curve point is their midpoint, and a quadratic (P0, Q, P1) is the cubic
// (P0, (P0 + 2Q) / 3, (P1 + 2Q) / 3, P1).
//
// A contour is { start: [x, y], segs } with each segment [x, y] (a line) or
// [x1, y1, x2, y2, x, y] (a cubic), ending back at start.
import { fail } from './reader.js';

const MAX_DEPTH = 16; // nesting of composites
const MAX_POINTS = 1 << 20; // points of one glyph after expanding its components

export function makeGlyf(glyf, loca, indexToLocFormat, numGlyphs) {
  const long = indexToLocFormat === 1;
  const entries = long ? loca.length >> 2 : loca.length >> 1;
  const offsetOf = (g) => (long ? loca.u32(4 * g) : 2 * loca.u16(2 * g));

  /** Points of glyph `g`: [{ xs, ys, on }] per contour, in font units. */
  function points(g, depth, budget) {
    if (g >= numGlyphs || g + 1 >= entries) return [];
    const start = offsetOf(g), end = offsetOf(g + 1);
    if (end <= start) return [];
    if (end > glyf.length) fail(`truncated font: glyf table ends early (glyph ${g})`);
    const t = glyf.slice(start, end - start);
    const nc = t.i16(0);
    return nc >= 0 ? simple(t, nc, g) : composite(t, g, depth, budget);
  }

  function simple(t, nc, g) {
    if (nc === 0) return [];
    const ends = new Array(nc);
    for (let i = 0; i < nc; i++) {
      ends[i] = t.u16(10 + 2 * i);
      if (i > 0 && ends[i] < ends[i - 1]) fail(`not a valid font: glyph ${g} has contours out of order`);
    }
    const n = ends[nc - 1] + 1;
    let o = 10 + 2 * nc;
    o += 2 + t.u16(o); // instructions
    const flags = new Uint8Array(n);
    for (let i = 0; i < n;) {
      const f = t.u8(o++);
      flags[i++] = f;
      if (f & 8) {
        let r = t.u8(o++);
        while (r-- > 0 && i < n) flags[i++] = f;
      }
    }
    const xs = new Float64Array(n), ys = new Float64Array(n);
    o = coords(t, o, flags, xs, 2, 16);
    coords(t, o, flags, ys, 4, 32);
    const contours = [];
    for (let c = 0, first = 0; c < nc; c++) {
      const last = ends[c];
      const m = last - first + 1;
      const on = new Uint8Array(m);
      for (let i = 0; i < m; i++) on[i] = flags[first + i] & 1;
      contours.push({ xs: xs.slice(first, last + 1), ys: ys.slice(first, last + 1), on });
      first = last + 1;
    }
    return contours;
  }

  function composite(t, g, depth, budget) {
    if (depth >= MAX_DEPTH) fail(`not a valid font: composite glyph ${g} nests deeper than ${MAX_DEPTH} levels (a loop?)`);
    const out = [];
    let o = 10, flags;
    do {
      flags = t.u16(o);
      const child = t.u16(o + 2);
      o += 4;
      let a1, a2;
      if (flags & 1) {
        a1 = flags & 2 ? t.i16(o) : t.u16(o); a2 = flags & 2 ? t.i16(o + 2) : t.u16(o + 2); o += 4;
      } else {
        a1 = flags & 2 ? t.i8(o) : t.u8(o); a2 = flags & 2 ? t.i8(o + 1) : t.u8(o + 1); o += 2;
      }
      let a = 1, b = 0, c = 0, d = 1;
      if (flags & 8) { a = d = t.f2dot14(o); o += 2; }
      else if (flags & 0x40) { a = t.f2dot14(o); d = t.f2dot14(o + 2); o += 4; }
      else if (flags & 0x80) { a = t.f2dot14(o); b = t.f2dot14(o + 2); c = t.f2dot14(o + 4); d = t.f2dot14(o + 6); o += 8; }
      const parts = points(child, depth + 1, budget);
      const placed = parts.map((p) => {
        budget.n += p.on.length;
        if (budget.n > MAX_POINTS) fail(`not a valid font: glyph ${g} expands to more than ${MAX_POINTS} points`);
        const xs = new Float64Array(p.on.length), ys = new Float64Array(p.on.length);
        for (let i = 0; i < xs.length; i++) { xs[i] = a * p.xs[i] + c * p.ys[i]; ys[i] = b * p.xs[i] + d * p.ys[i]; }
        return { xs, ys, on: p.on };
      });
      let dx, dy;
      if (flags & 2) {
        dx = a1; dy = a2;
        if (flags & 0x800) { dx = a * a1 + c * a2; dy = b * a1 + d * a2; }
      } else {
        // Point matching: the child's point a2 lands on the glyph's point a1 so far.
        const p = pointAt(out, a1), q = pointAt(placed, a2);
        if (!p || !q) fail(`not a valid font: composite glyph ${g} matches a point that does not exist`);
        dx = p[0] - q[0]; dy = p[1] - q[1];
      }
      for (const p of placed) {
        for (let i = 0; i < p.xs.length; i++) { p.xs[i] += dx; p.ys[i] += dy; }
        out.push(p);
      }
    } while (flags & 0x20);
    return out;
  }

  return {
    /** Contours of exact cubic segments of glyph `g`, font units, y up. */
    contours(g) { return points(g, 0, { n: 0 }).map(toCubics).filter(Boolean); },
    /** The raw points (on-curve flags included), for tests and tools. */
    points(g) { return points(g, 0, { n: 0 }); },
  };
}

function pointAt(contours, k) {
  for (const c of contours) {
    if (k < c.xs.length) return [c.xs[k], c.ys[k]];
    k -= c.xs.length;
  }
  return null;
}

// Delta-coded coordinates: `short` flag bit = one unsigned byte with `same` as its sign (set:
// positive); without it, `same` set repeats the previous value, else a signed 16-bit delta.
function coords(t, o, flags, out, short, same) {
  let v = 0;
  for (let i = 0; i < flags.length; i++) {
    const f = flags[i];
    if (f & short) { const d = t.u8(o++); v += f & same ? d : -d; }
    else if (!(f & same)) { v += t.i16(o); o += 2; }
    out[i] = v;
  }
  return o;
}

/** One contour of quadratic points -> { start, segs } of lines and exact cubics (null if empty). */
function toCubics({ xs, ys, on }) {
  const n = on.length;
  if (n < 2) return null;
  let first = -1;
  for (let i = 0; i < n; i++) if (on[i]) { first = i; break; }
  // The walk: every point after the start once, then the start again (on-curve).
  const order = [];
  let sx, sy;
  if (first >= 0) {
    sx = xs[first]; sy = ys[first];
    for (let k = 1; k < n; k++) order.push((first + k) % n);
  } else { // no on-curve point: start at the implied point between points 0 and 1
    sx = (xs[0] + xs[1]) / 2; sy = (ys[0] + ys[1]) / 2;
    for (let k = 1; k <= n; k++) order.push(k % n);
  }
  const segs = [];
  let px = sx, py = sy, qx = 0, qy = 0, pending = false;
  const quad = (x, y) => {
    segs.push([(px + 2 * qx) / 3, (py + 2 * qy) / 3, (x + 2 * qx) / 3, (y + 2 * qy) / 3, x, y]);
    px = x; py = y;
  };
  for (const i of order) {
    const x = xs[i], y = ys[i];
    if (on[i]) {
      if (pending) quad(x, y); else { segs.push([x, y]); px = x; py = y; }
      pending = false;
    } else {
      if (pending) quad((qx + x) / 2, (qy + y) / 2);
      qx = x; qy = y; pending = true;
    }
  }
  if (pending) quad(sx, sy); else segs.push([sx, sy]);
  return { start: [sx, sy], segs };
}
