// Normalize (issue 15, defect 10), as Blender's graph editor: each curve is shown scaled into
// -1..1, so a position track of 0-1500 units, a rotation of 0-90 degrees and a scale of 1-1.2 read
// side by side. Pure. A normalization is { mid, half }: shown = (value - mid) / half, value = mid +
// shown * half. It spans the track's function between its first and last keys (the keys and the
// curve between, sampled; not the extrapolation and not the Bezier handles, which may reach past
// ±1), so the drawn curve runs from exactly -1 to 1. A flat track (or one key) has half = 1 and
// is shown at 0 (Blender: factor 1, offset the value). Only the display is scaled: what is edited
// is written back in the track's own units (project.js).
import { valueAt } from '../../anim/tracks.js';

const SAMPLES = 256;
const cache = new WeakMap();

/** The normalization of a track (cached per track object). */
export function normalization(track) {
  let n = cache.get(track);
  if (n) return n;
  const keys = track.keys;
  let lo = Infinity, hi = -Infinity;
  const add = (v) => { if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; } };
  for (const k of keys) add(k.value);
  if (keys.length > 1 && track.type !== 'linear' && track.type !== 'step') {
    const a = keys[0].time, b = keys[keys.length - 1].time;
    for (let i = 1; i < SAMPLES; i++) add(valueAt(track, a + ((b - a) * i) / SAMPLES));
  }
  if (!(hi >= lo)) { lo = 0; hi = 0; }
  const range = hi - lo;
  // A range too small for its magnitude counts as flat: scaling it up would show rounding noise.
  n = range > 1e-12 * Math.max(1, Math.abs(lo), Math.abs(hi)) ? { mid: (lo + hi) / 2, half: range / 2 } : { mid: (lo + hi) / 2, half: 1 };
  n = Object.freeze(n);
  cache.set(track, n);
  return n;
}

export const toShown = (n, v) => (n ? (v - n.mid) / n.half : v);
export const toValue = (n, s) => (n ? n.mid + s * n.half : s);
/** Whether two normalizations are the same (null: none). */
export const sameNorm = (a, b) => a === b || (!!a && !!b && a.mid === b.mid && a.half === b.half);
