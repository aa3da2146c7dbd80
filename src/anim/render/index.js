// The animator's renderer: a frame of items (curves, fill rule, matrix, alpha) drawn by Canvas2D
// or WebGL2 with the same result. docs/animation.md, section "Renderer", is the contract.
export { createStageRenderer } from './stage.js';
export { createBackend } from './backend.js';
export { chooseBackend, probeWebGL2 } from './choose.js';
export { parseColor } from './color.js';
