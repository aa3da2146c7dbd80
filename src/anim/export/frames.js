// The frames of an export, drawn offline at time = i / fps exactly (never the wall clock), through
// the renderer's own back end and frame builder: what the stage shows after scrubbing to frame i.
//
// How many frames (the exporters' rule; the playhead wraps and stops the same way):
//   looping:     n = max(1, round(duration · fps)), frames 0 .. n-1. The end pose is the start
//                pose again, so leaving it out makes a file that loops without a doubled frame;
//                a video of n frames lasts n / fps = duration.
//   not looping: every frame the playhead can stop on, 0 .. floor(duration · fps): the end pose
//                is held as the last frame (the playback clock's frameCount, clock.js).
// The output is the scene's rectangle at width x height pixels: view = S(width / scene.width,
// height / scene.height); background = scene.background, none (transparent) for "none".
import { poseAt } from '../index.js';
import { frameOf } from '../frame.js';
import { createBackend } from '../render/backend.js';
import { frameCount as playheadFrames } from '../clock.js';

export function frameCount({ duration, fps, loop }) {
  if (!(duration > 0) || !(fps > 0)) return 1;
  return loop === false ? playheadFrames(duration, fps) : Math.max(1, Math.round(duration * fps));
}

/** The output size at `scale` times the scene (whole pixels, at least 1; `even` for 4:2:0 video). */
export function outputSize(scene, scale = 1, { even = false } = {}) {
  const px = (v) => {
    const n = Math.max(1, Math.round(v * scale));
    return even ? Math.max(2, n + (n % 2)) : n;
  };
  return { width: px(scene.width), height: px(scene.height) };
}

export const backgroundOf = (scene) => (scene.background === 'none' ? null : scene.background || '#ffffff');

/** The renderer's frame of `doc` at `time`, drawn into a width x height picture of the scene. */
function exportFrame(doc, time, width, height) {
  const view = [width / doc.scene.width, 0, 0, height / doc.scene.height, 0, 0];
  return frameOf(doc, poseAt(doc, time), view, { background: backgroundOf(doc.scene) });
}

export function abortError(signal) {
  return signal?.reason instanceof Error ? signal.reason : new DOMException('The export was cancelled.', 'AbortError');
}

function makeCanvas(width, height) {
  if (typeof OffscreenCanvas === 'function') return new OffscreenCanvas(width, height);
  const c = document.createElement('canvas');
  c.width = width; c.height = height;
  return c;
}

/**
 * Draw every frame of `doc`: yields { index, count, time, canvas } with the canvas holding frame
 * `index` until the next step. `backend` is the stage's ('webgl2' falls back to Canvas2D if it
 * cannot start here); `canvas` an HTMLCanvasElement when the caller needs one (captureStream).
 * Stops with an AbortError as soon as `signal` is aborted.
 */
export async function* renderFrames(doc, { width, height, backend = 'canvas2d', canvas = null, signal = null } = {}) {
  const fps = doc.animation.fps, count = frameCount(doc.animation);
  let b;
  try { b = createBackend(backend, canvas ?? makeCanvas(width, height)); } catch (err) {
    if (backend === 'canvas2d') throw err;
    // A canvas whose WebGL context was made cannot give a 2-D one: a fresh canvas, if we may.
    b = createBackend('canvas2d', canvas ?? makeCanvas(width, height));
  }
  try {
    b.resize(width, height, 1);
    for (let index = 0; index < count; index++) {
      if (signal?.aborted) throw abortError(signal);
      const time = index / fps;
      b.draw(exportFrame(doc, time, width, height));
      yield { index, count, time, canvas: b.canvas };
    }
  } finally { b.dispose(); }
}

/**
 * Give the page a turn (paint the progress, take a click on Cancel) between frames: a task of its
 * own, behind the tasks already waiting. Not scheduler.yield(), whose continuation goes before
 * them: an export that awaits nothing else (the GIF's passes) then starved the page's other tasks
 * for its whole length.
 */
export function nextTask() {
  return new Promise((resolve) => {
    const ch = new MessageChannel();
    ch.port1.onmessage = () => { ch.port1.close(); resolve(); };
    ch.port2.postMessage(0);
  });
}
