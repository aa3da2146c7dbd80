// Runs of layers that can be drawn together. A run draws its stencil fills first (all of them),
// then everything else (strokes and fills that need no stencil) in layer order, in one call: GL
// blends the primitives of one call in order, so only a stencil fill can come out of order, and
// it joins a run only if its device box overlaps no layer already in it (nor does its stencil
// then mix with another's). One fill rule a run. Overlap is tested on a coarse grid of screen
// cells stamped with the run number: conservative (boxes in one cell count as overlapping),
// linear in the number of cells the boxes cover. Layers off screen overlap nothing.
const CELL = 32;

export class Runs {
  #stamps = new Int32Array(0);
  #cols = 0;
  #rows = 0;
  #run = 0;

  /** [[first, end], ...] over layers, given each item's device matrix (6 numbers an item in mats). */
  split(layers, mats, W, H) {
    const cols = Math.ceil(W / CELL), rows = Math.ceil(H / CELL);
    if (cols !== this.#cols || rows !== this.#rows || this.#run > 2e9) {
      this.#cols = cols; this.#rows = rows; this.#stamps = new Int32Array(cols * rows); this.#run = 0;
    }
    const stamps = this.#stamps, out = [];
    let start = 0, rule = null, run = ++this.#run;
    for (let k = 0; k < layers.length; k++) {
      const L = layers[k], b = L.box, o = 6 * L.item;
      const filled = L.fan[1] > 0;
      if (filled && rule && rule !== L.rule) { out.push([start, k]); start = k; rule = null; run = ++this.#run; }
      if (!b) continue;
      const a = mats[o], bb = mats[o + 1], c = mats[o + 2], d = mats[o + 3], e = mats[o + 4], f = mats[o + 5];
      // The device box of the local box's corners.
      const xs = [a * b[0] + c * b[1] + e, a * b[2] + c * b[1] + e, a * b[0] + c * b[3] + e, a * b[2] + c * b[3] + e];
      const ys = [bb * b[0] + d * b[1] + f, bb * b[2] + d * b[1] + f, bb * b[0] + d * b[3] + f, bb * b[2] + d * b[3] + f];
      const c0 = Math.max(0, Math.floor((Math.min(...xs) - 1) / CELL)), c1 = Math.min(cols - 1, Math.floor((Math.max(...xs) + 1) / CELL));
      const r0 = Math.max(0, Math.floor((Math.min(...ys) - 1) / CELL)), r1 = Math.min(rows - 1, Math.floor((Math.max(...ys) + 1) / CELL));
      if (c0 > c1 || r0 > r1) continue;
      let hit = false;
      if (filled) for (let r = r0; r <= r1 && !hit; r++) for (let q = c0; q <= c1; q++) if (stamps[r * cols + q] === run) { hit = true; break; }
      if (hit) { out.push([start, k]); start = k; rule = null; run = ++this.#run; }
      for (let r = r0; r <= r1; r++) stamps.fill(run, r * cols + c0, r * cols + c1 + 1);
      if (filled) rule = L.rule;
    }
    if (start < layers.length) out.push([start, layers.length]);
    return out;
  }
}
