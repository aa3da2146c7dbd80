// Where a track's keys repeat outside their keyed span, pure: under "loop" the span [first key,
// last key] of period P repeats (its keys at t + kP), under "pingpong" every other repeat runs
// backwards (keys at first + kP + (last - t) for odd k), as the extrapolation of src/anim/tracks.js
// evaluates them. The timeline draws these ghost keys faintly past the last key and before the
// first, as Blender draws the cycles of an F-curve's Cycles modifier.

/**
 * The ghost key times of `track` within [t0, t1], in time order: [] for "hold" or fewer than two
 * keys; null when more than `max` would be drawn there (too dense to show one by one). A time at a
 * repeat's seam is given once, and never where a real key is.
 */
export function cycleTimes(track, t0, t1, max = 4000) {
  const keys = track.keys, n = keys.length, mode = track.extrapolate;
  if (n < 2 || (mode !== 'loop' && mode !== 'pingpong') || !(t1 > t0)) return [];
  const first = keys[0].time, last = keys[n - 1].time, P = last - first;
  if (!(P > 0)) return [];
  const k0 = Math.floor((t0 - first) / P), k1 = Math.floor((t1 - first) / P);
  if ((k1 - k0 + 1) * n > max) return null;
  const out = [];
  for (let k = k0; k <= k1; k++) {
    if (k === 0) continue;
    const back = mode === 'pingpong' && Math.abs(k % 2) === 1;
    for (let j = 0; j < n; j++) {
      const i = back ? n - 1 - j : j;
      const offset = back ? last - keys[i].time : keys[i].time - first;
      // The seam between two repeats belongs to the one nearer the keyed span.
      if ((k >= 1 && offset === 0) || (k <= -1 && offset === P)) continue;
      const t = first + k * P + offset;
      if (t >= t0 && t <= t1) out.push(t);
    }
  }
  return out;
}
