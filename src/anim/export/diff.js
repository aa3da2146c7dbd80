// Frame differencing for the animated image exports (GIF, APNG): the smallest rectangle that holds
// every pixel that changed, so a frame stores only that region over the one before. Works on any
// typed arrays of one value per pixel (GIF indices, RGBA pixels viewed as 32-bit words). Pure.

/** The box { x, y, w, h } of the pixels where `a` and `b` differ, or null when none does. */
export function changedBox(a, b, width, height) {
  let x0 = width, x1 = -1, y0 = -1, y1 = -1;
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let first = -1;
    for (let x = 0; x < width; x++) if (a[row + x] !== b[row + x]) { first = x; break; }
    if (first < 0) continue;
    let last = first;
    for (let x = width - 1; x > first; x--) if (a[row + x] !== b[row + x]) { last = x; break; }
    if (y0 < 0) y0 = y;
    y1 = y;
    if (first < x0) x0 = first;
    if (last > x1) x1 = last;
  }
  return y0 < 0 ? null : { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 };
}

/** The box of the pixels of `a` that are not `value`, or null. */
export function boxWhereNot(a, value, width, height) {
  let x0 = width, x1 = -1, y0 = -1, y1 = -1;
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let first = -1;
    for (let x = 0; x < width; x++) if (a[row + x] !== value) { first = x; break; }
    if (first < 0) continue;
    let last = first;
    for (let x = width - 1; x > first; x--) if (a[row + x] !== value) { last = x; break; }
    if (y0 < 0) y0 = y;
    y1 = y;
    if (first < x0) x0 = first;
    if (last > x1) x1 = last;
  }
  return y0 < 0 ? null : { x: x0, y: y0, w: x1 - x0 + 1, h: y1 - y0 + 1 };
}

/** RGBA bytes as one 32-bit word a pixel (a view when aligned, else a copy). */
export const wordsOf = (rgba) => (rgba.byteOffset % 4 === 0
  ? new Uint32Array(rgba.buffer, rgba.byteOffset, rgba.length >> 2)
  : new Uint32Array(Uint8Array.from(rgba).buffer));
