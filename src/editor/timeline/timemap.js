// The timeline's time axis, pure: time <-> x in the key area, zoom and pan, frame snapping and
// the ruler's ticks. A view is { t0, scale, x0 }: x = x0 + (t - t0) * scale (CSS pixels, scale in
// pixels per second). No DOM.

export const timeToX = (view, t) => view.x0 + (t - view.t0) * view.scale;
export const xToTime = (view, x) => view.t0 + (x - view.x0) / view.scale;

/** The nearest frame time to t (frames are i / fps exactly). */
export const snapToFrame = (t, fps) => Math.round(t * fps) / fps;

/** How far the fitted lanes go past the end: a little, so the end marker and keys past it show. */
export const PAST_END = 0.06;

/**
 * A view that shows [0, end] in `width` pixels with `pad` pixels either side, where `end` is a
 * little (PAST_END of it) past the later of the duration and `last`, the last key's time: keys
 * past the end are in view, beyond the end marker (issue 15, defect 11).
 */
export function fitView(duration, width, pad = 14, { last = 0 } = {}) {
  const inner = Math.max(20, width - 2 * pad);
  const end = Math.max(duration, last, 1e-6) * (1 + PAST_END);
  return { t0: 0, scale: inner / end, x0: pad };
}

/**
 * The view zoomed by `factor` around pixel `atX` (the time under it stays put). The scale stays
 * between a whole duration in 40 pixels and one frame per 200 pixels.
 */
export function zoomView(view, factor, atX, { duration, fps, width }) {
  const min = 40 / Math.max(duration, 1e-6);
  const max = 200 * fps;
  const scale = Math.min(max, Math.max(Math.min(min, width / Math.max(duration, 1e-6)), view.scale * factor));
  const t = xToTime(view, atX);
  return clampView({ t0: t - (atX - view.x0) / scale, scale, x0: view.x0 }, { duration, width });
}

/** The view panned by dx pixels (positive: later times come into view). */
export function panView(view, dx, { duration, width }) {
  return clampView({ ...view, t0: view.t0 + dx / view.scale }, { duration, width });
}

/** Keep some of [0, duration] on screen: t0 from a little before 0 to a little before the end. */
function clampView(view, { duration, width }) {
  const span = (width - view.x0) / view.scale;
  const lo = Math.min(0, duration - span); // everything fits: 0 stays at x0
  const hi = Math.max(0, duration - span * 0.9);
  return { ...view, t0: Math.min(hi, Math.max(lo, view.t0)) };
}

/** Candidate tick steps in frames: divisors of a second (so labels stay on whole seconds), then seconds. */
function steps(fps) {
  const out = [];
  for (let f = 1; f < fps; f++) if (fps % f === 0) out.push(f);
  for (const s of [1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1200]) out.push(s * fps);
  return out;
}

/** A frame's ruler label: whole seconds as "2s", others as seconds:frames, "1:15". */
export function tickLabel(frame, fps) {
  const s = Math.floor(frame / fps), f = frame - s * fps;
  return f === 0 ? `${s}s` : `${s}:${String(f).padStart(String(fps - 1).length, '0')}`;
}

/**
 * Ruler ticks for a view `width` pixels wide, in frames. Major ticks (labelled) at least
 * `minMajorPx` apart, minor ticks at least `minMinorPx` apart, dividing the major step; only
 * frames from 0 to the last frame of the duration. Returns { major: [{ frame, x, label }],
 * minor: [{ frame, x }], majorStep, minorStep } with steps in frames.
 */
export function rulerTicks(view, width, { fps, duration, minMajorPx = 64, minMinorPx = 7 }) {
  const pxPerFrame = view.scale / fps;
  const all = steps(fps);
  const majorStep = all.find((f) => f * pxPerFrame >= minMajorPx) ?? all[all.length - 1];
  const minorCandidates = all.filter((f) => f < majorStep && majorStep % f === 0 && f * pxPerFrame >= minMinorPx);
  const minorStep = minorCandidates.length ? minorCandidates[0] : 0;
  const last = Math.floor(duration * fps + 1e-9);
  const first = Math.max(0, Math.ceil(xToTime(view, 0) * fps - 1e-9));
  const end = Math.min(last, Math.floor(xToTime(view, width) * fps + 1e-9));
  const major = [], minor = [];
  const step = minorStep || majorStep;
  for (let f = Math.ceil(first / step) * step; f <= end; f += step) {
    const x = timeToX(view, f / fps);
    if (f % majorStep === 0) major.push({ frame: f, x, label: tickLabel(f, fps) });
    else minor.push({ frame: f, x });
  }
  return { major, minor, majorStep, minorStep };
}

/** "1.50 s · frame 45" */
export function formatTime(time, fps) {
  return `${time.toFixed(2)} s · frame ${Math.round(time * fps)}`;
}
