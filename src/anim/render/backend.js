// createBackend(kind, canvas): one back end on one canvas (an HTMLCanvasElement or an
// OffscreenCanvas), with no swapping: for exporters drawing offscreen. The stage renderer
// (stage.js) builds on these and swaps canvases when WebGL goes away.
import { createCanvas2D } from './canvas2d.js';

export function createBackend(kind, canvas, options = {}) {
  if (kind === 'canvas2d') return createCanvas2D(canvas, options);
  if (kind === 'webgl2') throw new Error('the WebGL2 back end is not available yet');
  throw new Error(`unknown back end "${kind}" (expected 'webgl2' or 'canvas2d')`);
}
