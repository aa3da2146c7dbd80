// The handles of a Bezier track kept in their spans, the one rule for every command that writes
// Bezier keys (doc/tracks.js) and for the graph editor's edits (editor/graph/project.js): a key's
// in handle lies in time within [previous key, key] and its out handle within [key, next key]
// (an end key's outer handle within the document's magnitude limit), and every handle's value
// within that limit. A handle out of bounds is shortened along itself, so the key's slope on that
// side is kept. A handle with no extent in time towards the bound it crosses (straight up, or keys
// out of order in the middle of a drag) collapses onto the bound instead of dividing by zero.
import { LIMITS } from '../limits.js';

/** Every handle within its span; keys that need nothing are kept, and the array too. */
export function clampHandles(keys) {
  const n = keys.length, M = LIMITS.maxMagnitude;
  let out = keys;
  for (let i = 0; i < n; i++) {
    const k = keys[i];
    const a = clampHandle(k, k.in, i > 0 ? keys[i - 1].time : -M, k.time);
    const b = clampHandle(k, k.out, k.time, i < n - 1 ? keys[i + 1].time : M);
    if (a === k.in && b === k.out) continue;
    if (out === keys) out = keys.slice();
    out[i] = { ...k, in: a, out: b };
  }
  return out;
}

/** Key k's handle h within [lo, hi] in time and the magnitude limit in value, shortened along itself. */
export function clampHandle(k, h, lo, hi) {
  const M = LIMITS.maxMagnitude;
  if (h[0] >= lo && h[0] <= hi && Math.abs(h[1]) <= M) return h;
  const dt = h[0] - k.time, dv = h[1] - k.value;
  let s = 1, t = h[0];
  if (h[0] > hi) { s = dt > 0 ? (hi - k.time) / dt : 0; t = hi; } else if (h[0] < lo) { s = dt < 0 ? (lo - k.time) / dt : 0; t = lo; }
  let v = k.value + s * dv;
  if (Math.abs(v) > M) {
    const limit = Math.sign(v) * M;
    s = (limit - k.value) / dv;
    v = limit;
    t = Math.min(hi, Math.max(lo, k.time + s * dt));
  }
  return [t + 0, v + 0];
}
