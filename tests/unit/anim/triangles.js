// Shared by the renderer's geometry tests (stroke, tessellate): reading a flat triangle list
// [ax, ay, bx, by, cx, cy, ...] with plain cross products, independent of the code under test.

/** The three edge cross products of triangle i (at offset i) against point p. */
function sides(tris, i, p) {
  const [ax, ay, bx, by, cx, cy] = tris.slice(i, i + 6);
  return [
    (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax),
    (cx - bx) * (p[1] - by) - (cy - by) * (p[0] - bx),
    (ax - cx) * (p[1] - cy) - (ay - cy) * (p[0] - cx),
  ];
}

/** Whether some triangle contains p (its boundary included). */
export function covered(tris, p) {
  for (let i = 0; i < tris.length; i += 6) {
    const [d1, d2, d3] = sides(tris, i, p);
    if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) return true;
  }
  return false;
}

/** Winding number around p: +1 for each counter-clockwise triangle strictly containing p, -1 clockwise. */
export function winding(tris, p) {
  let w = 0;
  for (let i = 0; i < tris.length; i += 6) {
    const [d1, d2, d3] = sides(tris, i, p);
    if (d1 > 0 && d2 > 0 && d3 > 0) w++; else if (d1 < 0 && d2 < 0 && d3 < 0) w--;
  }
  return w;
}

/** The summed unsigned area of the triangles. */
export function area(tris) {
  let a = 0;
  for (let i = 0; i < tris.length; i += 6) a += Math.abs((tris[i + 2] - tris[i]) * (tris[i + 5] - tris[i + 1]) - (tris[i + 4] - tris[i]) * (tris[i + 3] - tris[i + 1])) / 2;
  return a;
}
