// How far a shape moved: the one measure the core reports for an edit that cannot keep a shape
// exactly (a conversion, a key inserted into a B-spline or Catmull-Rom curve, keys deleted
// keeping the shape). It is the symmetric Hausdorff distance
//   H(A, B) = max( max_{a in A} d(a, B), max_{b in B} d(b, A) ),   d(p, X) = min_{x in X} |p - x|,
// sampled on one side at a time: each side is a chain of cubic pieces (a curve's segments, Bezier
// pieces [A, B, C, D], or packed coefficients), each piece taken at `samples` + 1 equal steps of
// its own parameter (its ends included), and d(p, X) is the exact distance to the other side's
// curve (nearest.js's root isolation on the pieces that can hold the nearest point). So the only
// approximation is the sampling of the maximum: it misses by at most half a sample spacing (d is
// 1-Lipschitz), by much less where the maximum is a smooth peak, and two traces of one shape
// measure 0 to rounding however they are parametrised.
// Cost: candidates come from a polyline of the other side's samples, in a uniform grid of
// chords; the polyline is within its sag, s = max|P''| / (8 samples^2), of the curve, so the
// nearest point lies on a piece whose chord is within (chord distance + 2 s), and a point whose
// nearest chord is within (running maximum - s) cannot raise the maximum and stops at once.
// A 10,000-segment curve at 16 samples a piece measures in tens of ms.
import { compile } from './segments.js';
import { nearestOnSegment } from './nearest.js';

/**
 * Samples per piece unless told: SAMPLES, fewer on a long chain (about BUDGET a side, never
 * fewer than 4 a piece: a 10,000-segment curve's pieces are short next to its shape, and 16 a
 * piece would cost 4x; below 4 the polyline's sag grows and more samples need exact solves).
 */
export const SAMPLES = 16;
const BUDGET = 16384;
const samplesFor = (count) => Math.max(4, Math.min(SAMPLES, Math.ceil(BUDGET / Math.max(count, 1))));

/**
 * The sampled symmetric Hausdorff distance between two shapes (see the header). `a` and `b` are
 * each a curve of the document, an array of Bezier pieces [[A, B, C, D], ...], or packed power
 * coefficients { count, coef } as segments.js compiles them ([ax bx cx dx ay by cy dy] a piece);
 * `samples` is the number of steps per piece (default: see SAMPLES).
 */
export function shapeDistance(a, b, opts) {
  const steps = shapeDistanceSteps(a, b, opts);
  for (;;) { const s = steps.next(); if (s.done) return s.value; }
}

const CHUNK = 50000; // samples measured between two yields of shapeDistanceSteps

/**
 * shapeDistance in steps, for a caller that keeps a page answering (a conversion of a huge
 * curve): a generator yielding the fraction done, in [0, 1), every CHUNK samples; it returns the
 * distance. Pure: dropping it changes nothing.
 * @param {import('./types.js').Curve} a
 * @param {import('./types.js').Curve} b
 * @param {{ samples?: number }} [options]
 * @returns {Generator<number, number>}
 */
export function* shapeDistanceSteps(a, b, { samples } = {}) {
  if (samples !== undefined && !(Number.isInteger(samples) && samples >= 1)) throw new Error(`samples must be a whole number of at least 1, not ${samples}`);
  const A = sideOf(a, samples), B = sideOf(b, samples);
  const total = (A.xy.length + B.xy.length) / 2;
  let D = 0, done = 0;
  for (const [from, to] of [[A, B], [B, A]]) {
    const n = from.xy.length / 2;
    // The ends and middles of the pieces first: they find most of the maximum, so that most of
    // the other samples stop at their first near chord.
    for (let pass = 0; pass < 2; pass++) for (let k0 = 0; k0 < n; k0 += CHUNK) {
      D = scan(from, to, D, pass, k0, Math.min(n, k0 + CHUNK));
      done += Math.min(n, k0 + CHUNK) - k0;
      if (total > CHUNK) yield Math.min(0.99, done / (2 * total));
    }
  }
  return D;
}

/** Power coefficients of Bezier pieces, packed as segments.js's compile() packs a curve's. */
export function coefficientsOfPieces(pieces) {
  const coef = new Float64Array(8 * pieces.length);
  pieces.forEach(([A, B, C, D], i) => {
    for (let k = 0; k < 2; k++) {
      const o = 8 * i + 4 * k;
      coef[o] = -A[k] + 3 * B[k] - 3 * C[k] + D[k]; coef[o + 1] = 3 * A[k] - 6 * B[k] + 3 * C[k];
      coef[o + 2] = -3 * A[k] + 3 * B[k]; coef[o + 3] = A[k];
    }
  });
  return { count: pieces.length, coef };
}

// A side: its pieces' coefficients, their samples (xy, `samples` + 1 a piece), the chords between
// consecutive samples of a piece (chord c: piece floor(c / samples)) and the sag bound.
function sideOf(shape, samples) {
  let { count, coef } = Array.isArray(shape) ? coefficientsOfPieces(shape) : shape.keys ? compile(shape) : shape;
  if (count === 0) {
    // One key: a point, as a constant piece.
    const [x, y] = shape.keys?.[0]?.p ?? [NaN, NaN];
    if (!Number.isFinite(x) || !Number.isFinite(y)) throw new Error('a shape to measure needs at least one point');
    count = 1; coef = Float64Array.of(0, 0, 0, x, 0, 0, 0, y);
  }
  samples ??= samplesFor(count);
  const per = samples + 1, xy = new Float64Array(2 * count * per);
  const chords = new Float64Array(4 * count * samples);
  let k = 0, c = 0, bend = 0;
  for (let i = 0; i < count; i++) {
    const o = 8 * i;
    for (let q = 0; q <= samples; q++, k++) {
      const t = q / samples;
      xy[2 * k] = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3];
      xy[2 * k + 1] = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
      if (q > 0) { chords[c++] = xy[2 * k - 2]; chords[c++] = xy[2 * k - 1]; chords[c++] = xy[2 * k]; chords[c++] = xy[2 * k + 1]; }
    }
    // max |P''| on [0, 1]: P'' = 6 a t + 2 b is linear, so at an end.
    const ex = 6 * coef[o] + 2 * coef[o + 1], ey = 6 * coef[o + 4] + 2 * coef[o + 5];
    bend = Math.max(bend, 4 * (coef[o + 1] * coef[o + 1] + coef[o + 5] * coef[o + 5]), ex * ex + ey * ey);
  }
  // Rounding of the samples themselves counts as sag too (a few ulps of the coordinates).
  let mag = 0;
  for (let j = 0; j < xy.length; j++) mag = Math.max(mag, Math.abs(xy[j]));
  const sag = Math.sqrt(bend) / (8 * samples * samples) + 8 * Number.EPSILON * mag;
  return { count, coef, xy, samples, chords, sag, index: null };
}

function chordDist2(ch, c, x, y) {
  const ax = ch[4 * c], ay = ch[4 * c + 1], ex = ch[4 * c + 2] - ax, ey = ch[4 * c + 3] - ay, L = ex * ex + ey * ey;
  let s = L > 0 ? ((x - ax) * ex + (y - ay) * ey) / L : 0;
  s = s < 0 ? 0 : s > 1 ? 1 : s;
  const dx = ax + s * ex - x, dy = ay + s * ey - y;
  return dx * dx + dy * dy;
}

const BRUTE = 64; // chords below which a grid costs more than it saves

// max(floor, max over samples k0..k1 - 1 of `from` of their exact distance to the curve of `to`):
// pass 0 takes the ends and middles of the pieces, pass 1 the others.
function scan(from, to, floor, pass, k0, k1) {
  const { xy } = from, ch = to.chords, count = ch.length / 4, sag = to.sag, per = from.samples;
  const grid = count > BRUTE ? (to.index ??= gridOf(ch)) : null;
  const seen = (to.seen ??= new Int32Array(to.count).fill(-1));
  let D = floor, x = 0, y = 0, k = 0, r2 = 0, exact = Infinity;
  const visit = (c) => {
    const piece = (c / to.samples) | 0;
    if (seen[piece] === k || chordDist2(ch, c, x, y) > r2) return;
    seen[piece] = k;
    const d2 = nearestOnSegment(to.coef, 8 * piece, x, y)[1];
    if (d2 < exact) exact = d2;
  };
  const half = per >> 1 || 1;
  for (k = k0; k < k1; k++) {
    const q = k % (per + 1), coarse = q % half === 0 || q === per;
    if (coarse !== (pass === 0)) continue;
    x = xy[2 * k]; y = xy[2 * k + 1];
    // Nearest chord, or any chord near enough that this point cannot raise D.
    const stop = D > sag ? (D - sag) * (D - sag) : 0;
    let best = Infinity;
    if (grid) best = grid.nearest2(x, y, stop);
    else for (let c = 0; c < count && best > stop; c++) { const e = chordDist2(ch, c, x, y); if (e < best) best = e; }
    const dc = Math.sqrt(best);
    if (dc + sag <= D) continue;
    // Exact: every piece with a chord within dc + 2 sag may hold the nearest point.
    const r = dc + 2 * sag;
    r2 = r * r; exact = Infinity;
    if (grid) grid.within(x, y, r, visit);
    else for (let c = 0; c < count; c++) visit(c);
    D = Math.max(D, Math.sqrt(exact));
  }
  return D;
}

// A uniform grid of cells about a chord long, each listing the chords whose box meets it.
function gridOf(ch) {
  const count = ch.length / 4;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < ch.length; i += 2) {
    const x = ch[i], y = ch[i + 1];
    if (x < x0) x0 = x; if (x > x1) x1 = x; if (y < y0) y0 = y; if (y > y1) y1 = y;
  }
  const w = x1 - x0, h = y1 - y0;
  // About one cell per chord over the box (a thin box: cells along its length).
  const cell = Math.max(Math.sqrt((w * h) / count), Math.max(w, h) / count) || 1;
  const nx = Math.min(Math.floor(w / cell) + 1, 4 * count), ny = Math.min(Math.floor(h / cell) + 1, Math.floor(4 * count / nx) + 1);
  const sx = nx / (w || 1), sy = ny / (h || 1);
  const ix = (x) => Math.min(nx - 1, Math.max(0, Math.floor((x - x0) * sx)));
  const iy = (y) => Math.min(ny - 1, Math.max(0, Math.floor((y - y0) * sy)));
  // Counting sort of (cell, chord) pairs into one array: count, then place.
  const start = new Int32Array(nx * ny + 1), box = new Int32Array(4 * count);
  for (let c = 0; c < count; c++) {
    const a = ch[4 * c], b = ch[4 * c + 1], p = ch[4 * c + 2], q = ch[4 * c + 3];
    const i0 = ix(a < p ? a : p), i1 = ix(a < p ? p : a), j0 = iy(b < q ? b : q), j1 = iy(b < q ? q : b);
    box[4 * c] = i0; box[4 * c + 1] = i1; box[4 * c + 2] = j0; box[4 * c + 3] = j1;
    for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) start[j * nx + i + 1]++;
  }
  for (let g = 0; g < nx * ny; g++) start[g + 1] += start[g];
  const fill = start.slice(0, nx * ny), items = new Int32Array(start[nx * ny]);
  for (let c = 0; c < count; c++) {
    for (let j = box[4 * c + 2]; j <= box[4 * c + 3]; j++) for (let i = box[4 * c]; i <= box[4 * c + 1]; i++) items[fill[j * nx + i]++] = c;
  }
  const cw = 1 / sx, chh = 1 / sy, step = Math.min(cw, chh);
  const scanCell = (i, j, x, y, best) => {
    const g = j * nx + i;
    for (let s = start[g]; s < start[g + 1]; s++) { const e = chordDist2(ch, items[s], x, y); if (e < best) best = e; }
    return best;
  };
  return {
    // Call f(c) for every chord c listed in a cell that meets the box of radius r about (x, y).
    within(x, y, r, f) {
      const i0 = ix(x - r), i1 = ix(x + r), j0 = iy(y - r), j1 = iy(y + r);
      for (let j = j0; j <= j1; j++) for (let i = i0; i <= i1; i++) {
        const g = j * nx + i;
        for (let s = start[g]; s < start[g + 1]; s++) f(items[s]);
      }
    },
    // Squared distance to the nearest chord, or any value <= stop once one is found within stop.
    nearest2(x, y, stop) {
      const ci = ix(x), cj = iy(y), R = Math.max(nx, ny);
      let best = Infinity;
      for (let r = 0; r <= R; r++) {
        // Cells of ring r are at least (r - 1) cells' width away from the point.
        const reach = Math.max(0, r - 1) * step;
        if (best <= reach * reach || best <= stop) break;
        if ((2 * r + 1) * (2 * r + 1) > 4 * count) {
          // A far point: scanning rings would cost more than every chord once.
          for (let c = 0; c < count && best > stop; c++) { const e = chordDist2(ch, c, x, y); if (e < best) best = e; }
          return best;
        }
        for (let j = cj - r; j <= cj + r; j++) {
          if (j < 0 || j >= ny) continue;
          const edge = j === cj - r || j === cj + r;
          for (let i = ci - r; i <= ci + r; i += edge ? 1 : 2 * r || 1) {
            if (i >= 0 && i < nx) best = scanCell(i, j, x, y, best);
          }
        }
      }
      return best;
    },
  };
}
