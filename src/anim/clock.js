// The playback clock's arithmetic (pure, no DOM), the one source for the player (player.js), the
// studio's animator (editor/animator/animator.js) and the exports' frame count (export/frames.js):
// time is evaluated from the clock, never stepped, and shown quantised to the frame that would
// play, floor(time * fps) / fps, so that a seek to a frame and playing through it draw the same.
// Both players re-anchor (position, clock) where a loop wraps, so a long loop adds no rounding.
//   frameCount(duration, fps): frames i / fps for i = 0 .. frameCount - 1 (the last may be the end).
//   quantise(t, fps, duration): the time of the frame showing at t (clamped to [0, duration]).
//   advance(position, elapsed, { speed, duration, loop }) -> { position, wraps, ended }
//     where playback is `elapsed` seconds of clock after it was at `position`: looping wraps
//     into [0, duration) (wraps: how many times it passed the end), else it stops at the end.
export const EPS = 1e-9;

export function frameCount(duration, fps) {
  return Math.floor(Math.max(0, duration) * fps + EPS) + 1;
}

export function quantise(t, fps, duration) {
  if (!(t > 0)) return 0;
  const c = Math.min(duration, t);
  return Math.min(duration, Math.floor(c * fps + EPS) / fps);
}

export function advance(position, elapsed, { speed = 1, duration, loop }) {
  const t = position + Math.max(0, elapsed) * speed;
  if (!(duration > 0)) return { position: 0, wraps: 0, ended: !loop };
  if (t < duration) return { position: t, wraps: 0, ended: false };
  if (!loop) return { position: duration, wraps: 0, ended: true };
  const wraps = Math.floor(t / duration);
  return { position: t - wraps * duration, wraps, ended: false };
}
