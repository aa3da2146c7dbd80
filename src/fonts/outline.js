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
// at every implied on-curve point of a TrueType spline. The shape is
// exact whichever is chosen: continuity is not applied to the handles here.

const COS_SMOOTH = Math.cos((0.5 * Math.PI) / 180);

/**
 * Bezier curves of `contours` mapped by (x, y) -> [ax + x * sx + 0, ay + y * sy + 0]:
 * sx = 1, sy = 1 keeps font units; sy < 0 flips to y down.
 */
export function contoursToCurves(contours, sx = 1, sy = 1, ax = 0, ay = 0) {
  const out = [];
  for (const c of contours) {
    const keys = contourKeys(c, sx, sy, ax, ay);
    if (keys) out.push({ type: 'bezier', closed: true, keys });
  }
  return out;
}

function contourKeys({ start, segs }, sx, sy, ax, ay) {
  const X = (x) => ax + x * sx + 0, Y = (y) => ay + y * sy + 0;
  // Segments as [p0, c1, c2, p1] in target space, lines with c1 = p0 and c2 = p1.
  const parts = [];
  let px = start[0], py = start[1];
  for (const s of segs) {
    const x = s.length === 2 ? s[0] : s[4], y = s.length === 2 ? s[1] : s[5];
    const line = s.length === 2;
    if (line && x === px && y === py) continue;
    if (!line && x === px && y === py && s[0] === px && s[1] === py && s[2] === px && s[3] === py) continue;
    const p0 = [X(px), Y(py)], p1 = [X(x), Y(y)];
    parts.push(line ? [p0, p0, p1, p1] : [p0, [X(s[0]), Y(s[1])], [X(s[2]), Y(s[3])], p1]);
    px = x; py = y;
  }
  if (parts.length < 2) return null;
  const n = parts.length;
  const keys = new Array(n);
  for (let i = 0; i < n; i++) {
    const seg = parts[i], prev = parts[(i + n - 1) % n];
    const p = seg[0], outH = seg[1], inH = prev[2];
    keys[i] = { p, in: [inH[0], inH[1]], out: [outH[0], outH[1]], continuity: joint(p, inH, outH) };
  }
  return keys;
}

function joint(p, a, b) {
  const ux = p[0] - a[0], uy = p[1] - a[1], vx = b[0] - p[0], vy = b[1] - p[1];
  const lu = Math.hypot(ux, uy), lv = Math.hypot(vx, vy);
  if (lu === 0 || lv === 0) return 'C0';
  if ((ux * vx + uy * vy) / (lu * lv) < COS_SMOOTH) return 'C0';
  const mirrored = Math.abs(lu - lv) <= 1e-9 * Math.max(lu, lv) && Math.abs(ux * vy - uy * vx) <= 1e-9 * lu * lv;
  return mirrored ? 'C1' : 'G1';
}
