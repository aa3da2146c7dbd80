// A curve's shape track as the animation exporters need it (Lottie path keyframes, SMIL
// <animate attributeName="d">): both interpolate every coordinate of a path linearly between
// keyframes with an eased progress, which is our blend (src/anim/shapes.js) wherever the track's
// value stays between two neighbouring shape keys. So the track's exact pieces (timeline-segments.js)
// are cut where they turn and where their value crosses a shape key's index: on each piece the
// curve is the linear blend of the shapes at its two ends, eased by the piece, exactly. Pure.
//   shapeChannel(doc, curve, { duration, fps, frames, holdEnds, maxPieces })
//     -> null (no shape track: the curve is static)
//      | { kind: 'static', curve }
//      | { kind: 'pieces', pieces, at(v) -> the curve at track value v }
//      | { kind: 'baked', samples: [the curve at frame i], reason }
// Baked where the pieces cannot say it: a Catmull-Rom curve of centripetal or chordal
// parameterization (its drawn shape is not linear in its keys), shape keys whose corners differ
// (a B-spline or Catmull-Rom corner changes the curve's pieces), an extrapolation too long to unroll.
import { cover, monotonePieces, splitPieceAt } from './timeline-segments.js';
import { shapeTrackOf, shapeKeysAtValue, curveAt } from '../shapes.js';

const bez = (a, b, c, d, u) => { const m = 1 - u; return m * m * m * a + 3 * m * m * u * b + 3 * m * u * u * c + u * u * u * d; };

// The parameter of a monotone piece where its value is k (v0 < k < v1 or v1 < k < v0): bisection.
function parameterOfValue(p, k) {
  let lo = 0, hi = 1;
  const up = p.v1 > p.v0;
  for (let i = 0; i < 80; i++) {
    const mid = 0.5 * (lo + hi), v = bez(p.v0, p.y1, p.y2, p.v1, mid);
    if ((v < k) === up) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/** Monotone pieces cut where their value crosses an inner shape index 1 .. S - 2 (values there exact). */
export function shapePieces(pieces, S) {
  const out = [];
  for (const piece of monotonePieces(pieces)) {
    if (piece.hold || piece.v0 === piece.v1) { out.push(piece); continue; }
    let rest = piece;
    const lo = Math.min(piece.v0, piece.v1), hi = Math.max(piece.v0, piece.v1);
    const ks = [];
    for (let k = Math.max(1, Math.floor(lo) + 1); k <= Math.min(S - 2, Math.ceil(hi) - 1); k++) if (k > lo && k < hi) ks.push(k);
    if (piece.v1 < piece.v0) ks.reverse();
    for (const k of ks) {
      const [a, b] = splitPieceAt(rest, parameterOfValue(rest, k));
      a.v1 = k; b.v0 = k;
      out.push(a);
      rest = b;
    }
    out.push(rest);
  }
  return out;
}

// Whether linear interpolation of the curve's drawn form between any two shapes is the blend.
function blendsLinearly(curve, track) {
  if (curve.type === 'catmull-rom' && curve.parameterization && curve.parameterization !== 'uniform') return 'its Catmull-Rom parameterization is not uniform';
  if (curve.type === 'bspline' || curve.type === 'catmull-rom') {
    const first = track.keys[0].shape;
    for (const k of track.keys) for (let i = 0; i < first.length; i++) if (k.shape[i].continuity !== first[i].continuity) return 'its shape keys have corners at different keys';
  }
  return null;
}

export function shapeChannel(doc, curve, { duration, fps, frames, holdEnds = true, maxPieces = Infinity }) {
  const track = shapeTrackOf(doc, curve.id);
  if (!track || curve.keys.length !== track.keys[0].shape.length) return null;
  const at = (v) => ({ ...curve, keys: shapeKeysAtValue(track, curve.type, v) });
  if (track.keys.length === 1) return { kind: 'static', curve: at(0) };
  const bake = (reason) => ({ kind: 'baked', samples: Array.from({ length: frames + 1 }, (_, i) => curveAt(doc, curve, i / fps)), reason });
  const why = blendsLinearly(curve, track);
  if (why) return bake(why);
  const laid = cover(track, 0, duration, { holdEnds, maxPieces });
  if (!laid) return bake(`its ${track.extrapolate} extrapolation repeats too often to unroll`);
  return { kind: 'pieces', pieces: shapePieces(laid.pieces, track.keys.length), at, copies: laid.copies, track };
}
