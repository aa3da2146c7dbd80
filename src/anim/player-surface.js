// The player's drawing surface: a renderer back end (render/) on a canvas, chosen without holding
// up the first frame. The GL is asked about off the page's thread (player-probe.js, with the
// extras: player-chunks.js) and WebGL2
// fetched only where it may draw (player-chunks.js); the choice is choose.js's: 'auto' means
// WebGL2 on a hardware GPU, Canvas2D elsewhere.
//   layerSurface(container, setting, onChange): canvases of its own in `container` (absolutely
//     placed, full size, no pointer events). It draws with Canvas2D at once and swaps to a WebGL2
//     canvas once that is ready (as the app's stage renderer swaps when WebGL is lost, which it
//     also does: Canvas2D until the context is restored). onChange({ backend, reason }) after a swap.
//   canvasSurface(canvas, setting, onChange): a back end on the given canvas, which cannot change
//     context type once drawn on: chosen at once (the app's chooseBackend), and where that is
//     WebGL2 nothing is drawn until it is loaded (onChange then). Not in the bundle.
// Both: { backend, canvas, ready (a promise: it can draw), resize(w, h, dpr),
//   draw(frame) -> whether it was drawn, readPixels(x, y, w, h), dispose() }.
import { createCanvas2D } from './render/canvas2d.js';
import { loadWebGL2, loadExtras } from './player-chunks.js';
import { chooseBackend } from './render/choose.js';

const CANVAS2D = { kind: 'canvas2d', reason: 'Canvas2D' };

/**
 * The back end `setting` ('auto' | 'webgl2' | 'canvas2d') means here: Promise of { kind, reason,
 * create, watch } (create(canvas, options) -> back end; watch: player-loss.js's watchLoss, for WebGL2). WebGL2 is loaded for 'webgl2', and for 'auto'
 * where the GL's name is not a software one; its chooseBackend() has the last word.
 * @param {string} setting
 * @returns {Promise<{ kind: string, reason: string, create: Function, watch?: Function }>}
 */
export async function decide(setting) {
  if (setting === 'canvas2d') return { ...CANVAS2D, reason: 'Canvas2D asked for', create: createCanvas2D };
  const { rendererLater, mayUseGPU } = setting === 'auto' ? await loadExtras() : {};
  if (setting === 'auto' && !mayUseGPU(await rendererLater())) return { ...CANVAS2D, reason: 'no hardware GL: Canvas2D', create: createCanvas2D };
  const gl = await loadWebGL2();
  const choice = gl.chooseBackend(setting);
  return { ...choice, create: choice.kind === 'webgl2' ? gl.createWebGL2 : createCanvas2D, watch: gl.watchLoss };
}

export function layerSurface(container, setting, onChange) {
  let current = null, size = null, last = null, disposed = false;

  // Put a back end on a new canvas in place (keeping the one there if it cannot start), with the
  // last size and frame. A WebGL2 canvas that loses its context gives way to Canvas2D, and a new
  // WebGL2 canvas comes back once the context is restored (the GPU is there again).
  function use(create, reason, watch) {
    const canvas = container.ownerDocument.createElement('canvas');
    Object.assign(canvas.style, { position: 'absolute', left: '0', top: '0', width: '100%', height: '100%', pointerEvents: 'none' });
    let next;
    try { next = create(canvas, { reason }); } catch { return; }
    watch?.(canvas, (why) => { if (current === next) use(createCanvas2D, why); }, (why) => { if (!disposed) use(create, why, watch); });
    const prev = current;
    current = next;
    if (size) next.resize(...size);
    if (last) next.draw(last);
    container.appendChild(canvas);
    if (prev) {
      prev.dispose();
      prev.canvas.remove();
      onChange?.({ backend: next.backend, reason });
    }
  }

  use(createCanvas2D, setting === 'canvas2d' ? 'Canvas2D asked for' : 'Canvas2D until the choice is made');
  // The choice is made once the first frame is on screen: the worker and the GL it starts would
  // take the CPU from that frame (two cores here: measured, they cost the cold first frame).
  let asked = setting === 'canvas2d';
  const choose = () => decide(setting).then((choice) => {
    if (choice.kind === 'webgl2' && !disposed) use(choice.create, choice.reason, choice.watch);
  }).catch(() => {}); // no WebGL2 to be had: Canvas2D stays

  return {
    get backend() { return current.backend; },
    get canvas() { return current.canvas; },
    ready: Promise.resolve(), // it draws at once
    resize(w, h, dpr = 1) { size = [w, h, dpr]; current.resize(w, h, dpr); },
    draw(frame) {
      last = frame;
      current.draw(frame);
      if (!asked) { asked = true; requestAnimationFrame(() => setTimeout(choose)); }
      return true;
    },
    readPixels: (x, y, w, h) => current.readPixels(x, y, w, h),
    dispose() {
      disposed = true;
      current.dispose();
      current.canvas.remove();
    },
  };
}

export function canvasSurface(canvas, setting, onChange) {
  let b = null, size = null, last = null, disposed = false, choice = null, create = null;
  const make = () => {
    try { b = create(canvas, { reason: choice.reason }); } catch { b = createCanvas2D(canvas, { reason: 'Canvas2D' }); }
    if (size) b.resize(...size);
  };
  const lost = (e) => e.preventDefault(); // lets the browser restore it; draws are skipped meanwhile
  const restored = () => { if (b) { make(); if (last) b.draw(last); onChange?.({ backend: b.backend, reason: 'WebGL context restored' }); } };
  canvas.addEventListener('webglcontextlost', lost);
  canvas.addEventListener('webglcontextrestored', restored);
  const settle = (c) => { choice = c; create = c.create; if (!disposed) make(); };
  // The page's own canvas cannot wait for a worker without leaving it blank: the choice is made
  // here and now, as the app's stage makes it (choose.js), and only WebGL2 is waited for.
  const now = chooseBackend(setting);
  let ready;
  if (now.kind === 'canvas2d') { settle({ ...now, create: createCanvas2D }); ready = Promise.resolve(); }
  else {
    ready = decide(setting).catch(() => ({ ...CANVAS2D, create: createCanvas2D })).then(settle)
      .then(() => { if (!disposed) onChange?.({ backend: b.backend, reason: choice.reason }); });
  }
  return {
    get backend() { return b?.backend ?? null; },
    get canvas() { return canvas; },
    ready,
    resize(w, h, dpr = 1) { size = [w, h, dpr]; b?.resize(w, h, dpr); },
    draw(frame) { last = frame; if (!b) return false; b.draw(frame); return true; },
    readPixels: (x, y, w, h) => (b ? b.readPixels(x, y, w, h) : new Uint8ClampedArray(Math.max(0, w * h * 4))),
    dispose() {
      disposed = true;
      canvas.removeEventListener('webglcontextlost', lost);
      canvas.removeEventListener('webglcontextrestored', restored);
      b?.dispose();
    },
  };
}
