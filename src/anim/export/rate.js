// The frame rate of an export. Documents keep one rate (animation.fps, an integer); an export may
// be written at another one (a GIF at most 50 fps, a lighter sprite sheet), always evaluated at
// time = i / rate, never stepped, so every rate shows the same motion. As in After Effects'
// render settings, the offered rates are the document's own first, then the usual ones below it.
const COMMON = [60, 50, 30, 25, 24, 20, 15, 12, 10];

/** The document as exported at `fps` frames per second (the same scene and tracks). */
export const withFps = (doc, fps) => (fps === doc.animation.fps ? doc : { ...doc, animation: { ...doc.animation, fps } });

/** Rates to offer: the document's (if at most `max`), then common ones below it, high to low. */
export function rateChoices(docFps, { max = Infinity } = {}) {
  const out = docFps <= max ? [docFps] : [];
  for (const r of COMMON) if (r < docFps && r <= max && !out.includes(r)) out.push(r);
  if (!out.length) out.push(Math.min(max, COMMON[COMMON.length - 1]));
  return out;
}
