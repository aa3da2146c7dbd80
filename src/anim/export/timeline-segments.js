// Tracks as pieces of cubic Bezier in the (time, value) plane, the form that Lottie keyframes and
// SMIL keySplines share: a piece runs from (t0, v0) to (t1, v1) with control points (x1, y1) and
// (x2, y2), times within [t0, t1] (so the time coordinate is monotone). Lottie and SMIL ease the
// normalised value with a cubic-bezier of normalised time, so a piece maps exactly onto one of
// their segments when v1 != v0 (and, for SMIL, when the normalised control values lie in [0, 1]).
//   hold piece: { t0, t1, v0, v1, hold: true }: v0 on [t0, t1), v1 from t1 on (a step key).
// Every track type converts exactly (pure, no DOM):
//   bezier: its own control points (handles shortened into their spans as valueAt does);
//   hermite, catmull-rom, bspline, linear: a cubic polynomial of s = (time - t0) / h, whose
//     Bezier form has its time controls at thirds (x(u) = time is then linear in u);
//   step: hold pieces.
// Extrapolation: `cover()` lays pieces over a time range: hold as constant pieces, loop as shifted
// copies, pingpong as copies alternately mirrored in time (a mirrored cubic is a cubic).
import { compiled } from '../tracks.js';

const third = 1 / 3;

/** The exact pieces of a track's keyed span [first key, last key]; [] for fewer than two keys. */
function trackPieces(track) {
  const keys = track.keys, n = keys.length;
  if (n < 2) return [];
  const c = compiled(track), out = [];
  for (let i = 0; i < n - 1; i++) {
    const t0 = keys[i].time, t1 = keys[i + 1].time, h = t1 - t0;
    if (track.type === 'step') { out.push({ t0, t1, v0: keys[i].value, v1: keys[i + 1].value, hold: true }); continue; }
    if (track.type === 'linear') {
      const v0 = keys[i].value, v1 = keys[i + 1].value;
      out.push({ t0, t1, v0, v1, x1: t0 + h * third, y1: v0 + (v1 - v0) * third, x2: t1 - h * third, y2: v1 - (v1 - v0) * third });
      continue;
    }
    const k = c.coef;
    if (track.type === 'bezier') {
      // Normalised x(u) = ((a u + b) u + c) u; value y(u) = ((A u + B) u + C) u + D (power form).
      // Bezier control points from the power form: P1 = d + c/3, P2 = d + (2c + b)/3.
      const o = 7 * i, b = k[o + 1], cc = k[o + 2], B = k[o + 4], C = k[o + 5], D = k[o + 6];
      const nx1 = cc / 3, nx2 = (b + 2 * cc) / 3;
      out.push({ t0, t1, v0: D, v1: c.ends[i], x1: t0 + h * nx1, y1: D + C / 3, x2: t0 + h * nx2, y2: D + (2 * C + B) / 3 });
      continue;
    }
    // hermite, catmull-rom, bspline: v(s) = ((a s + b) s + c) s + d.
    const o = 4 * i, b = k[o + 1], cc = k[o + 2], d = k[o + 3];
    out.push({ t0, t1, v0: d, v1: c.ends[i], x1: t0 + h * third, y1: d + cc / 3, x2: t1 - h * third, y2: d + (2 * cc + b) / 3 });
  }
  // Pieces meet: each starts where the last ended (equal up to an ulp of the sums).
  for (let i = 1; i < out.length; i++) if (!out[i - 1].hold) out[i - 1].v1 = out[i].v0;
  return out;
}

const lerp = (a, b, u) => a + (b - a) * u;

/** The parameter u in [0, 1] at which the piece's time x(u) equals `time` (bisection + Newton). */
function pieceParameter(p, time) {
  const h = p.t1 - p.t0;
  if (!(h > 0)) return time >= p.t1 ? 1 : 0;
  const x = (time - p.t0) / h;
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  const X1 = (p.x1 - p.t0) / h, X2 = (p.x2 - p.t0) / h;
  // Linear time (controls at thirds): u = x.
  if (Math.abs(X1 - third) < 1e-15 && Math.abs(X2 - 2 * third) < 1e-15) return x;
  const cx = 3 * X1, bx = 3 * (X2 - X1) - cx, ax = 1 - cx - bx;
  let lo = 0, hi = 1, u = x;
  for (let it = 0; it < 100; it++) {
    const f = ((ax * u + bx) * u + cx) * u - x;
    if (Math.abs(f) < 1e-16) return u;
    if (f < 0) lo = u; else hi = u;
    const d = (3 * ax * u + 2 * bx) * u + cx;
    let next = d > 0 ? u - f / d : NaN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo < 1e-16) return next;
    u = next;
  }
  return u;
}

const bez = (a, b, c, d, u) => { const m = 1 - u; return m * m * m * a + 3 * m * m * u * b + 3 * m * u * u * c + u * u * u * d; };

/** The value of a piece at `time` (clamped into the piece). */
function pieceValue(p, time) {
  if (p.hold) return time >= p.t1 ? p.v1 : p.v0;
  const u = pieceParameter(p, time);
  return bez(p.v0, p.y1, p.y2, p.v1, u);
}

/** The piece cut at parameter u: [left, right] (de Casteljau, exact). */
export function splitPieceAt(p, u) {
  if (p.hold) {
    const t = lerp(p.t0, p.t1, u);
    return [{ ...p, t1: t, v1: p.v0 }, { ...p, t0: t }];
  }
  const P = [[p.t0, p.v0], [p.x1, p.y1], [p.x2, p.y2], [p.t1, p.v1]];
  const l = (a, b) => [lerp(a[0], b[0], u), lerp(a[1], b[1], u)];
  const A = l(P[0], P[1]), B = l(P[1], P[2]), C = l(P[2], P[3]), D = l(A, B), E = l(B, C), X = l(D, E);
  return [
    { t0: p.t0, v0: p.v0, x1: A[0], y1: A[1], x2: D[0], y2: D[1], t1: X[0], v1: X[1] },
    { t0: X[0], v0: X[1], x1: E[0], y1: E[1], x2: C[0], y2: C[1], t1: p.t1, v1: p.v1 },
  ];
}

/** The piece cut at a time strictly inside it. */
export function splitPieceAtTime(p, time) {
  if (p.hold) return [{ ...p, t1: time, v1: p.v0 }, { ...p, t0: time }];
  const [a, b] = splitPieceAt(p, pieceParameter(p, time));
  a.t1 = b.t0 = time; // exact cut time (x(u) is within an ulp of it)
  return [a, b];
}

/** The piece shifted by dt in time. */
function shiftPiece(p, dt) {
  return p.hold ? { ...p, t0: p.t0 + dt, t1: p.t1 + dt } : { ...p, t0: p.t0 + dt, t1: p.t1 + dt, x1: p.x1 + dt, x2: p.x2 + dt };
}

/** The piece mirrored in time about `c` (time -> 2c - time), so it runs backwards. */
function mirrorPiece(p, c) {
  const m = (t) => 2 * c - t;
  // A mirrored hold keeps v0 over its (reversed) span and shows v1 only at its start instant.
  if (p.hold) return { t0: m(p.t1), t1: m(p.t0), v0: p.v0, v1: p.v0, hold: true };
  return { t0: m(p.t1), v0: p.v1, x1: m(p.x2), y1: p.y2, x2: m(p.x1), y2: p.y1, t1: m(p.t0), v1: p.v0 };
}

const constant = (t0, t1, v) => ({ t0, t1, v0: v, v1: v, x1: t0 + (t1 - t0) * third, y1: v, x2: t1 - (t1 - t0) * third, y2: v });

/**
 * Pieces of the track over [from, to] with its extrapolation applied, each cut at from and to:
 * { pieces, copies } (copies: how many copies of the keyed span loop or pingpong laid, 0 for
 * hold). With `holdEnds` false, a hold track is not padded with constant pieces before its first
 * key and after its last (players that hold the ends themselves). `maxPieces` stops the unrolling
 * of a short span over a long range: null is returned when it would be exceeded.
 */
export function cover(track, from, to, { holdEnds = true, maxPieces = Infinity } = {}) {
  const base = trackPieces(track);
  if (!base.length) return { pieces: [], copies: 0 };
  const first = base[0].t0, last = base[base.length - 1].t1, period = last - first;
  const mode = track.extrapolate ?? 'hold';
  let laid = [], copies = 0;
  if (mode === 'hold' || !(period > 0) || (from >= first && to <= last)) {
    laid = base.slice();
    if (holdEnds) {
      if (from < first) laid.unshift(constant(from, first, base[0].v0));
      if (to > last) laid.push(constant(last, to, base[base.length - 1].v1));
    }
  } else {
    const k0 = Math.floor((from - first) / period), k1 = Math.ceil((to - first) / period) - 1;
    if ((k1 - k0 + 1) * base.length > maxPieces) return null;
    for (let k = k0; k <= k1; k++) {
      const start = first + k * period;
      const backwards = mode === 'pingpong' && ((k % 2) + 2) % 2 === 1;
      if (backwards) for (let j = base.length - 1; j >= 0; j--) laid.push(mirrorPiece(shiftPiece(base[j], (k - 1) * period), start));
      else for (const p of base) laid.push(shiftPiece(p, k * period));
      copies++;
    }
  }
  return { pieces: clip(laid, from, to), copies };
}

/** Pieces cut to [from, to] (those outside dropped). */
export function clip(pieces, from, to) {
  const out = [];
  for (let p of pieces) {
    if (p.t1 <= from || p.t0 >= to) {
      // A zero-length hold at `from` or `to` is a jump there; keep nothing else outside.
      continue;
    }
    if (p.t0 < from) p = splitPieceAtTime(p, from)[1];
    if (p.t1 > to) p = splitPieceAtTime(p, to)[0];
    out.push(p);
  }
  return out;
}

/** The value the pieces give at `time`: the last piece starting at or before it (tests). */
export function piecesValue(pieces, time) {
  let lo = 0, hi = pieces.length - 1;
  if (time < pieces[0].t0) return pieces[0].v0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (pieces[mid].t0 <= time) lo = mid; else hi = mid - 1;
  }
  return pieceValue(pieces[lo], time);
}

/** The parameters in (0, 1) where a piece's value turns (roots of dv/du). */
function turningParameters(p) {
  if (p.hold) return [];
  const a = p.v0, b = p.y1, c = p.y2, d = p.v1;
  // dv/du / 3 = A u^2 + B u + C.
  const A = -a + 3 * b - 3 * c + d, B = 2 * (a - 2 * b + c), C = b - a;
  const out = [], scale = Math.max(Math.abs(A), Math.abs(B), Math.abs(C));
  if (!(scale > 0)) return out;
  if (Math.abs(A) < 1e-12 * scale) {
    if (Math.abs(B) > 1e-12 * scale) out.push(-C / B);
  } else {
    const disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const q = -0.5 * (B + Math.sign(B || 1) * Math.sqrt(disc));
      out.push(q / A);
      if (q !== 0) out.push(C / q);
    }
  }
  return out.filter((u) => u > 1e-9 && u < 1 - 1e-9).sort((x, y) => x - y);
}

/** The pieces cut at every turning point of their values, so that each is monotone. */
export function monotonePieces(pieces) {
  const out = [];
  for (const p of pieces) {
    const us = turningParameters(p);
    let rest = p, done = 0;
    for (const u of us) {
      const [a, b] = splitPieceAt(rest, (u - done) / (1 - done));
      out.push(a);
      rest = b; done = u;
    }
    out.push(rest);
  }
  return out;
}

/**
 * The easing of a piece as normalised cubic-bezier controls [x1, y1, x2, y2] (time and value
 * scaled to [0, 1] over the piece), or null for a hold piece. A piece whose value does not change
 * (v1 == v0) has no normal form: callers split it at its turning point first (`normalisable`).
 */
export function easingOf(p) {
  if (p.hold) return null;
  const h = p.t1 - p.t0, dv = p.v1 - p.v0;
  const x1 = h > 0 ? (p.x1 - p.t0) / h : third, x2 = h > 0 ? (p.x2 - p.t0) / h : 2 * third;
  if (dv === 0) return [x1, third, x2, 2 * third];
  return [x1, (p.y1 - p.v0) / dv, x2, (p.y2 - p.v0) / dv];
}

/**
 * Pieces split so that each one's value change is a fair share of how far its value strays (a
 * piece that rises and falls back to where it began has no normalised easing): a piece with
 * |v1 - v0| below `ratio` times its largest excursion from v0 is cut at its turning points.
 */
export function normalisable(pieces, ratio = 1e-3) {
  const out = [];
  for (const p of pieces) {
    if (p.hold) { out.push(p); continue; }
    const dv = Math.abs(p.v1 - p.v0), reach = Math.max(Math.abs(p.y1 - p.v0), Math.abs(p.y2 - p.v0), dv);
    if (reach === 0 || dv >= ratio * reach) { out.push(p); continue; }
    out.push(...monotonePieces([p]));
  }
  return out;
}
