// Contours ({ start, segs } of lines and cubics, see glyf.js) -> closed Bezier curves in the
// document's key vocabulary: one key per segment start, `out` the segment's first control point,
// `in` the previous segment's second one; a line has collapsed handles (in = out = p at both
// ends), which draws the same straight segment. Zero-length segments are dropped, and a contour
// that encloses nothing (fewer than two keys) is dropped with them.
//
// Continuity says what the editor will keep when the person drags a handle: C0 (a corner: the
// tangents differ, or a handle is collapsed), G1 where the two handles leave the key in opposite
// directions (within 0.5 degrees; font coordinates are integers, so a smooth point designed in a
// font editor is collinear only to rounding), C1 where they mirror each other (to rounding), as
// at every implied on-curve point of a TrueType spline. The shape is exact whichever is chosen:
// continuity is not applied to the handles here.
//
// A glyph's contours are compiled once into a template (flat coordinates, continuities and
// bounds, font units); placing a glyph is then one pass that allocates only the keys.

const COS_SMOOTH = Math.cos((0.5 * Math.PI) / 180);

/** Template of `contours`: { contours: [{ xy: Float64Array [p, in, out] x n, cont }], min, max }. */
export function compileContours(contours) {
  const out = [];
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of contours) {
    const t = compileContour(c);
    if (!t) continue;
    out.push(t);
    const xy = t.xy;
    for (let i = 0; i < xy.length; i += 2) {
      const x = xy[i], y = xy[i + 1];
      if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
    }
  }
  return { contours: out, min: [x0, y0], max: [x1, y1] };
}

function compileContour({ start, segs }) {
  // Segments kept: [p0x, p0y, c1x, c1y, c2x, c2y] with p1 the next segment's p0.
  const kept = [];
  let px = start[0], py = start[1];
  for (const s of segs) {
    const line = s.length === 2;
    const x = line ? s[0] : s[4], y = line ? s[1] : s[5];
    if (x === px && y === py && (line || (s[0] === px && s[1] === py && s[2] === px && s[3] === py))) continue;
    if (line) kept.push(px, py, px, py, x, y);
    else kept.push(px, py, s[0], s[1], s[2], s[3]);
    px = x; py = y;
  }
  const n = kept.length / 6;
  if (n < 2) return null;
  const xy = new Float64Array(6 * n), cont = new Array(n);
  for (let i = 0; i < n; i++) {
    const a = 6 * i, prev = 6 * ((i + n - 1) % n);
    const p0 = kept[a], p1 = kept[a + 1];
    xy[a] = p0; xy[a + 1] = p1;
    xy[a + 2] = kept[prev + 4]; xy[a + 3] = kept[prev + 5]; // in: previous segment's c2
    xy[a + 4] = kept[a + 2]; xy[a + 5] = kept[a + 3]; // out: this segment's c1
    cont[i] = joint(p0, p1, xy[a + 2], xy[a + 3], xy[a + 4], xy[a + 5]);
  }
  return { xy, cont };
}

function joint(px, py, ax, ay, bx, by) {
  const ux = px - ax, uy = py - ay, vx = bx - px, vy = by - py;
  const lu = Math.hypot(ux, uy), lv = Math.hypot(vx, vy);
  if (lu === 0 || lv === 0) return 'C0';
  if ((ux * vx + uy * vy) / (lu * lv) < COS_SMOOTH) return 'C0';
  const mirrored = Math.abs(lu - lv) <= 1e-9 * Math.max(lu, lv) && Math.abs(ux * vy - uy * vx) <= 1e-9 * lu * lv;
  return mirrored ? 'C1' : 'G1';
}

/**
 * Bezier curves of a template, mapped by (x, y) -> [ax + x * sx, ay + y * sy]: sx = sy = 1 keeps
 * font units; sy < 0 flips to y down.
 */
export function placeTemplate(template, sx = 1, sy = 1, ax = 0, ay = 0) {
  const out = new Array(template.contours.length);
  for (let c = 0; c < out.length; c++) {
    const { xy, cont } = template.contours[c];
    const n = cont.length, keys = new Array(n);
    for (let i = 0, a = 0; i < n; i++, a += 6) {
      keys[i] = {
        p: [ax + xy[a] * sx + 0, ay + xy[a + 1] * sy + 0],
        in: [ax + xy[a + 2] * sx + 0, ay + xy[a + 3] * sy + 0],
        out: [ax + xy[a + 4] * sx + 0, ay + xy[a + 5] * sy + 0],
        continuity: cont[i],
      };
    }
    out[c] = { type: 'bezier', closed: true, keys };
  }
  return out;
}

/** Closed Bezier curves of `contours`, mapped as placeTemplate maps them. */
export function contoursToCurves(contours, sx = 1, sy = 1, ax = 0, ay = 0) {
  return placeTemplate(compileContours(contours), sx, sy, ax, ay);
}
