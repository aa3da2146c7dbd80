// Keys past the end of the animation (issue 15, defect 11), pure: a key may lie past the duration
// (pasted there, or left there by a shorter duration); it is kept, drawn past the end marker,
// and said, never hidden without a word. The messages of a paste and of a shorter duration.

const EPS = 1e-9;

const lastCache = new WeakMap();
/** The time of the latest key of any track (0 with none); cached per tracks array. */
export function lastKeyTime(doc) {
  const tracks = doc?.animation?.tracks ?? [];
  let t = lastCache.get(tracks);
  if (t === undefined) {
    t = 0;
    for (const tr of tracks) { const k = tr.keys[tr.keys.length - 1]; if (k && k.time > t) t = k.time; }
    lastCache.set(tracks, t);
  }
  return t;
}

/** How many keys lie past `duration` (default: the document's). */
export function keysPastEnd(doc, duration = doc.animation.duration) {
  let n = 0;
  for (const tr of doc.animation.tracks) {
    for (let i = tr.keys.length - 1; i >= 0 && tr.keys[i].time > duration + EPS; i--) n++;
  }
  return n;
}

const secs = (t) => `${t.toFixed(2)} s`;
const plainSecs = (t) => `${Number(t.toFixed(3))} s`;
const keys = (n) => `${n} key${n === 1 ? '' : 's'}`;

/**
 * "Pasted 4 keys at 2.50 s; 1 lies past the end (4 s)." `times`: the pasted keys' times;
 * `at`: the playhead they were pasted at.
 */
export function pasteMessage(times, at, duration) {
  const past = times.filter((t) => t > duration + EPS).length;
  const where = `Pasted ${keys(times.length)} at ${secs(at)}`;
  if (!past) return `${where}.`;
  return `${where}; ${past} ${past === 1 ? 'lies' : 'lie'} past the end (${plainSecs(duration)}).`;
}

/**
 * The message of a duration change from `before` to `after` (documents), or null: shortening it
 * says how many keys now lie past the new end.
 */
export function durationMessage(before, after) {
  const d0 = before.animation.duration, d1 = after.animation.duration;
  if (!(d1 < d0)) return null;
  const n = keysPastEnd(after, d1);
  if (!n) return null;
  return `${keys(n)} now ${n === 1 ? 'lies' : 'lie'} past the end (${plainSecs(d1)}): kept, shown past the end marker, played only if the duration grows again.`;
}
