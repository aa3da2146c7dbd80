// The message after a track's type changed (setTrackType keeps every key's time and value): the
// motion is exactly the same, or the closest fit moved it by so much, somewhere. Pure.
import { valueAt } from '../../anim/tracks.js';

/** What setTrackType did to the motion: "the same", or how far the closest fit moved it. */
export function conversionMessage(name, before, after, label) {
  const keys = before.keys;
  if (keys.length < 2) return `${name} is now ${label}.`;
  const a = keys[0].time, b = keys[keys.length - 1].time, n = 400;
  let worst = 0, at = a, size = 0;
  for (let i = 0; i <= n; i++) {
    const t = a + ((b - a) * i) / n, v0 = valueAt(before, t), v1 = valueAt(after, t);
    size = Math.max(size, Math.abs(v0));
    if (Math.abs(v1 - v0) > worst) { worst = Math.abs(v1 - v0); at = t; }
  }
  if (worst <= 1e-9 * Math.max(1, size)) return `${name} is now ${label}: the motion is exactly the same.`;
  const digits = worst >= 100 ? 0 : worst >= 1 ? 2 : 4;
  return `${name} is now ${label}: the closest fit through the same keys; it moved by up to ${worst.toFixed(digits)} (at ${at.toFixed(2)} s).`;
}
