// The stage renderer: a back end on a <canvas> of its own in `container` (absolutely placed,
// full size, class "render-layer", no pointer events: input goes to the layers above). It owns
// its canvas so that it can swap it: when the WebGL context is lost it draws with Canvas2D on a
// new canvas at once, and goes back to WebGL2 when the context is restored. The last frame and
// size are kept, so a swap redraws without waiting for the app.
import { createBackend } from './backend.js';
import { chooseBackend } from './choose.js';

export function createStageRenderer(container, { backend: setting = 'auto' } = {}) {
  const listeners = new Set();
  let current = null, glCanvas = null, size = null, lastFrame = null, disposed = false, wanted = setting;

  function newCanvas() {
    const c = container.ownerDocument.createElement('canvas');
    c.className = 'render-layer';
    Object.assign(c.style, { position: 'absolute', left: '0', top: '0', width: '100%', height: '100%', pointerEvents: 'none' });
    return c;
  }

  function onLost(e) {
    e.preventDefault(); // lets the browser restore the context
    if (current?.backend !== 'webgl2') return;
    use('canvas2d', 'WebGL context lost: Canvas2D until it is restored', { keepGl: true });
  }
  function onRestored() {
    if (disposed) return;
    if (chooseBackend(wanted).kind !== 'webgl2') { dropGl(); return; } // chosen away meanwhile: nothing to come back to
    use('webgl2', 'WebGL context restored');
  }

  // The WebGL canvas out of the page with its listeners (a later WebGL2 makes a new one). Only a
  // lost context keeps it hidden, to come back to when the browser restores it.
  function dropGl() {
    if (!glCanvas || current?.canvas === glCanvas) return;
    glCanvas.removeEventListener('webglcontextlost', onLost);
    glCanvas.removeEventListener('webglcontextrestored', onRestored);
    glCanvas.remove();
    glCanvas = null;
  }

  // Put back end `kind` in place (falling back to Canvas2D if it cannot start), redraw, tell.
  function use(kind, reason, { keepGl = false } = {}) {
    let next = null, canvas = null;
    if (kind === 'webgl2') {
      try {
        if (!glCanvas) {
          glCanvas = newCanvas();
          glCanvas.addEventListener('webglcontextlost', onLost);
          glCanvas.addEventListener('webglcontextrestored', onRestored);
        }
        canvas = glCanvas;
        next = createBackend('webgl2', canvas, { reason });
      } catch (err) { reason = `WebGL2 failed (${err.message}): Canvas2D`; next = null; }
    }
    if (!next) { canvas = newCanvas(); next = createBackend('canvas2d', canvas, { reason }); }
    const prev = current;
    current = next;
    if (size) current.resize(...size);
    if (canvas.parentNode !== container) container.appendChild(canvas);
    canvas.style.display = '';
    if (lastFrame) current.draw(lastFrame);
    if (prev) {
      prev.dispose();
      if (prev.canvas === glCanvas && keepGl) glCanvas.style.display = 'none'; // kept: it may be restored
      else if (prev.canvas === glCanvas) dropGl();
      else prev.canvas.remove();
    }
    if (prev) for (const fn of listeners) fn({ backend: current.backend, reason });
  }

  const choice = chooseBackend(setting);
  use(choice.kind, choice.reason);

  return {
    get backend() { return current.backend; },
    get canvas() { return current.canvas; },
    get info() { return current.info; },
    resize(widthCss, heightCss, dpr = 1) { size = [widthCss, heightCss, dpr]; current.resize(widthCss, heightCss, dpr); },
    draw(frame) { lastFrame = frame; current.draw(frame); },
    readPixels(x, y, w, h) { return current.readPixels(x, y, w, h); },
    setBackend(name) {
      wanted = name;
      const c = chooseBackend(name);
      if (c.kind !== current.backend) use(c.kind, c.reason);
      else if (c.kind !== 'webgl2') dropGl(); // chosen while a lost context was waiting to come back
    },
    on(fn) { listeners.add(fn); return () => listeners.delete(fn); },
    dispose() {
      disposed = true;
      current.dispose();
      current.canvas.remove();
      if (glCanvas) {
        glCanvas.removeEventListener('webglcontextlost', onLost);
        glCanvas.removeEventListener('webglcontextrestored', onRestored);
        glCanvas.remove();
      }
      listeners.clear();
    },
  };
}
