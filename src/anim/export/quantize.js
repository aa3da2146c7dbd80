// Colour quantisation for GIF: one palette for a whole animation, and each frame's pixels mapped
// to it. Pure: RGBA bytes in, palette and indices out.
//
// Palette: median cut (Heckbert 1982) over a histogram of every frame's opaque pixels in 15-bit
// bins (5 bits a channel), each bin keeping the sum of its exact colours, so an entry is the mean
// of the colours it stands for. The box with the most pixels times its widest side is split at
// the weighted median of that side, until there are `max` boxes or none can split. A flat fill
// keeps its exact colour: each bin also elects its majority colour (Boyer-Moore's vote), and a
// box whose heaviest bin has over half its pixels takes that bin's majority colour if it has one.
// Mapping: the nearest entry in RGB (squared distance), looked up through a direct-mapped cache of
// exact 24-bit colours (flat vector art has few colours, so almost every pixel is a cache hit).
// Dithering, optional: 'ordered' adds an 8 x 8 Bayer threshold (times the palette's typical
// spacing, ditherSpread) before the look-up; 'floyd-steinberg' diffuses each pixel's error to its neighbours
// (7/16 right, 3/16, 5/16, 1/16 on the next row), serpentine-free, left to right.
// Pixels with alpha < 128 are transparent (GIF has one-bit transparency): they get `transparent`.

export const ALPHA_CUT = 128;

/** A histogram to fill with addPixels: counts and colour sums of 32,768 bins. */
export function createHistogram() {
  return {
    count: new Float64Array(32768), r: new Float64Array(32768), g: new Float64Array(32768), b: new Float64Array(32768),
    vote: new Int32Array(32768).fill(-1), votes: new Float64Array(32768), transparent: 0, pixels: 0,
  };
}

/** Add the pixels of an RGBA picture to `h`. Runs of one colour (most of vector art) are added at once. */
export function addPixels(h, rgba) {
  const { count, r, g, b, vote, votes } = h;
  const n = rgba.length >> 2;
  const px = rgba.byteOffset % 4 === 0 ? new Uint32Array(rgba.buffer, rgba.byteOffset, n) : new Uint32Array(rgba.slice().buffer, 0, n);
  for (let p = 0; p < n;) {
    const v = px[p];
    let q = p + 1;
    while (q < n && px[q] === v) q++;
    const run = q - p, i = p * 4;
    p = q;
    if (rgba[i + 3] < ALPHA_CUT) { h.transparent += run; continue; }
    const R = rgba[i], G = rgba[i + 1], B = rgba[i + 2];
    const key = (R << 16) | (G << 8) | B;
    const bin = ((R >> 3) << 10) | ((G >> 3) << 5) | (B >> 3);
    count[bin] += run; r[bin] += R * run; g[bin] += G * run; b[bin] += B * run;
    // Boyer-Moore's vote, a run at a time.
    if (vote[bin] === key) votes[bin] += run;
    else if (votes[bin] < run) { vote[bin] = key; votes[bin] = run - votes[bin]; } else votes[bin] -= run;
    h.pixels += run;
  }
  return h;
}

/** Median cut: at most `max` colours, as a Uint8Array of RGB triples (at least one colour). */
export function medianCut(h, max = 256) {
  const bins = [];
  for (let i = 0; i < 32768; i++) if (h.count[i] > 0) bins.push(i);
  if (!bins.length) return Uint8Array.of(0, 0, 0);
  const mean = (i, ch) => ch[i] / h.count[i];
  const channel = [h.r, h.g, h.b];
  const describe = (list) => {
    let n = 0, lo = [255, 255, 255], hi = [0, 0, 0];
    for (const i of list) {
      n += h.count[i];
      for (let c = 0; c < 3; c++) { const v = mean(i, channel[c]); if (v < lo[c]) lo[c] = v; if (v > hi[c]) hi[c] = v; }
    }
    const sides = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
    const axis = sides.indexOf(Math.max(...sides));
    return { list, n, axis, side: sides[axis] };
  };
  const boxes = [describe(bins)];
  while (boxes.length < max) {
    let best = -1, score = 0;
    for (let k = 0; k < boxes.length; k++) {
      const bx = boxes[k];
      if (bx.list.length < 2 || bx.side <= 0) continue;
      const s = bx.n * bx.side;
      if (s > score) { score = s; best = k; }
    }
    if (best < 0) break;
    const { list, n, axis } = boxes[best];
    const ch = channel[axis];
    const sorted = [...list].sort((a, b) => mean(a, ch) - mean(b, ch));
    let acc = 0, cut = 1;
    for (let k = 0; k < sorted.length - 1; k++) {
      acc += h.count[sorted[k]];
      cut = k + 1;
      if (acc >= n / 2) break;
    }
    boxes.splice(best, 1, describe(sorted.slice(0, cut)), describe(sorted.slice(cut)));
  }
  const out = new Uint8Array(boxes.length * 3);
  boxes.forEach((bx, k) => {
    let n = 0, R = 0, G = 0, B = 0, top = bx.list[0];
    for (const i of bx.list) { n += h.count[i]; R += h.r[i]; G += h.g[i]; B += h.b[i]; if (h.count[i] > h.count[top]) top = i; }
    const key = h.vote[top];
    if (h.count[top] * 2 > n && key >= 0 && h.votes[top] > 0) {
      out[3 * k] = key >> 16; out[3 * k + 1] = (key >> 8) & 255; out[3 * k + 2] = key & 255;
    } else {
      out[3 * k] = Math.round(R / n); out[3 * k + 1] = Math.round(G / n); out[3 * k + 2] = Math.round(B / n);
    }
  });
  return out;
}

/** The nearest entry of `palette` (RGB triples) to r, g, b: its index. */
export function nearest(palette, r, g, b) {
  let best = 0, bestD = Infinity;
  for (let k = 0, i = 0; i < palette.length; k++, i += 3) {
    const dr = palette[i] - r, dg = palette[i + 1] - g, db = palette[i + 2] - b;
    const d = dr * dr + dg * dg + db * db;
    if (d < bestD) { bestD = d; best = k; if (d === 0) break; }
  }
  return best;
}

/** The n x n Bayer matrix (n a power of 2), values 0 .. n² - 1: B_2n = [[4B, 4B+2], [4B+3, 4B+1]]. */
export function bayer(n) {
  if (n === 1) return [[0]];
  const b = bayer(n / 2), h = n / 2;
  return Array.from({ length: n }, (_, y) => Array.from({ length: n }, (_, x) => 4 * b[y % h][x % h] + [[0, 2], [3, 1]][Math.floor(y / h)][Math.floor(x / h)]));
}
// The 8 x 8 thresholds, centred on 0: (v + 0.5) / 64 - 0.5, from -0.49 to 0.49.
const BAYER = Float32Array.from(bayer(8).flat(), (v) => (v + 0.5) / 64 - 0.5);

/**
 * The ordered dither's amplitude: the palette's typical spacing, the median distance from an
 * entry to its nearest other entry (at most 255). A grey between two entries that far apart then
 * dithers to their mix in the right proportion (black and white: 25% white for grey 64).
 */
export function ditherSpread(palette) {
  const n = palette.length / 3;
  if (n < 2) return 0;
  const gaps = [];
  for (let a = 0; a < n; a++) {
    let best = Infinity;
    for (let b = 0; b < n; b++) {
      if (a === b) continue;
      const d = (palette[3 * a] - palette[3 * b]) ** 2 + (palette[3 * a + 1] - palette[3 * b + 1]) ** 2 + (palette[3 * a + 2] - palette[3 * b + 2]) ** 2;
      if (d < best) best = d;
    }
    gaps.push(Math.sqrt(best));
  }
  gaps.sort((x, y) => x - y);
  return Math.min(255, gaps[n >> 1]);
}

/** A mapper of pixels to `palette` with a cache of exact colours (one per export). */
export function createMapper(palette) {
  const keys = new Int32Array(65536).fill(-1), vals = new Uint8Array(65536);
  const lookup = (r, g, b) => {
    const key = (r << 16) | (g << 8) | b;
    const slot = ((key * 2654435761) >>> 16) & 0xffff;
    if (keys[slot] === key) return vals[slot];
    const v = nearest(palette, r, g, b);
    keys[slot] = key; vals[slot] = v;
    return v;
  };
  const spread = ditherSpread(palette);
  const clamp = (v) => (v < 0 ? 0 : v > 255 ? 255 : Math.round(v));

  /** RGBA of a width x height picture -> indices; `transparent` for pixels with alpha < 128. */
  function map(rgba, width, height, { dither = 'none', transparent = 0, out = new Uint8Array(width * height) } = {}) {
    const n = width * height;
    if (dither === 'floyd-steinberg') {
      // Two rows of error (r, g, b) as floats: this row and the next.
      let cur = new Float32Array((width + 2) * 3), nxt = new Float32Array((width + 2) * 3);
      for (let y = 0; y < height; y++) {
        nxt.fill(0);
        for (let x = 0; x < width; x++) {
          const p = y * width + x, i = p * 4, e = (x + 1) * 3;
          if (rgba[i + 3] < ALPHA_CUT) { out[p] = transparent; continue; }
          const r = clamp(rgba[i] + cur[e]), g = clamp(rgba[i + 1] + cur[e + 1]), b = clamp(rgba[i + 2] + cur[e + 2]);
          const k = lookup(r, g, b);
          out[p] = k;
          const er = r - palette[3 * k], eg = g - palette[3 * k + 1], eb = b - palette[3 * k + 2];
          cur[e + 3] += er * 7 / 16; cur[e + 4] += eg * 7 / 16; cur[e + 5] += eb * 7 / 16;
          nxt[e - 3] += er * 3 / 16; nxt[e - 2] += eg * 3 / 16; nxt[e - 1] += eb * 3 / 16;
          nxt[e] += er * 5 / 16; nxt[e + 1] += eg * 5 / 16; nxt[e + 2] += eb * 5 / 16;
          nxt[e + 3] += er / 16; nxt[e + 4] += eg / 16; nxt[e + 5] += eb / 16;
        }
        [cur, nxt] = [nxt, cur];
      }
      return out;
    }
    if (dither === 'ordered') {
      for (let p = 0, i = 0; p < n; p++, i += 4) {
        if (rgba[i + 3] < ALPHA_CUT) { out[p] = transparent; continue; }
        const t = BAYER[((Math.floor(p / width) & 7) << 3) | ((p % width) & 7)] * spread;
        out[p] = lookup(clamp(rgba[i] + t), clamp(rgba[i + 1] + t), clamp(rgba[i + 2] + t));
      }
      return out;
    }
    if (dither !== 'none') throw new Error(`unknown dithering "${dither}"`);
    // No dithering: runs of one colour (most of a flat picture) reuse the last look-up.
    const px = rgba.byteOffset % 4 === 0 ? new Uint32Array(rgba.buffer, rgba.byteOffset, n) : new Uint32Array(rgba.slice().buffer, 0, n);
    let last = -1, lastIndex = 0;
    for (let p = 0, i = 0; p < n; p++, i += 4) {
      const v = px[p];
      if (v === last) { out[p] = lastIndex; continue; }
      last = v;
      lastIndex = rgba[i + 3] < ALPHA_CUT ? transparent : lookup(rgba[i], rgba[i + 1], rgba[i + 2]);
      out[p] = lastIndex;
    }
    return out;
  }
  return { map, lookup };
}
