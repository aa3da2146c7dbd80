// createBackend(kind, canvas, options?): one back end on one canvas (an HTMLCanvasElement or an
// OffscreenCanvas), with no swapping: for exporters drawing offscreen. The stage renderer
// (stage.js) builds on these and swaps canvases when WebGL goes away.
// options: { reason } for info, and for WebGL2 { msaa: 'auto' | samples } ('auto': 4 samples on
// a hardware GPU, none on software GL, where every sample is paid for on the CPU).
import { createCanvas2D } from './canvas2d.js';
import { createWebGL2 } from './webgl2.js';

export function createBackend(kind, canvas, options = {}) {
  if (kind === 'canvas2d') return createCanvas2D(canvas, options);
  if (kind === 'webgl2') return createWebGL2(canvas, options);
  throw new Error(`unknown back end "${kind}" (expected 'webgl2' or 'canvas2d')`);
}
