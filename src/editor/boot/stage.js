// The stage: the scene drawn by the animator's renderer (WebGL2 on a hardware GPU, else Canvas2D;
// `?renderer=webgl2|canvas2d|auto` or localStorage 'spline-studio:renderer' overrides), the onion
// skin under each node's current frame, the editor's view over it and its frame loop, which moves the
// playhead once a frame while playing. The Renderer menu picks Auto or a back end, kept in this
// browser; a change of back end is told (a lost WebGL context, say) and redraws.
import { frameOf } from '../../anim/frame.js';
import { createStageRenderer } from '../../anim/render/index.js';
import { createOnion } from '../animator/onion.js';
import { createView } from '../view.js';
import { cameraMatrix } from '../camera.js';
import { lifetime } from '../lifetime.js';

const RENDERER_KEY = 'spline-studio:renderer';
const BACKENDS = ['webgl2', 'canvas2d'];

/** canvases: { host (the renderer's), scene, keys, overlay, container }; picker: the Renderer <select>. */
export function mountStage(editor, animator, { canvases, picker, storage, toasts, onBackend = () => {} }) {
  const life = lifetime();
  const setting = new URLSearchParams(location.search).get('renderer') ?? storage?.getItem(RENDERER_KEY) ?? 'auto';
  const renderer = createStageRenderer(canvases.host, { backend: BACKENDS.includes(setting) ? setting : 'auto' });
  life.add(() => renderer.dispose());
  const withGhosts = createOnion(animator, editor); // the onion skin's ghosts, under each node's current frame
  const sceneRenderer = {
    resize: (w, h, dpr) => renderer.resize(w, h, dpr),
    draw(doc, { dynamic }) {
      // During a drag the moving segments are drawn by the overlay; a filled curve moves whole.
      const c = dynamic?.curve;
      const skip = dynamic?.curveId ? { curveId: dynamic.curveId, segments: c && c.closed && c.style.fill !== 'none' ? null : dynamic.segments } : null;
      renderer.draw(withGhosts(frameOf(doc, editor.pose, cameraMatrix(editor.camera), { skip, time: animator.time }), doc));
    },
  };
  let view = null;
  const onFrame = () => {
    const moved = animator.tick();
    if (animator.playing) view?.keepRunning();
    return moved;
  };
  const { scene, keys, overlay, container } = canvases;
  view = createView(editor, { scene, keys, overlay, container, sceneRenderer, onFrame });
  life.add(view.dispose);

  picker.value = BACKENDS.includes(setting) ? setting : 'auto';
  life.listen(picker, 'change', () => {
    renderer.setBackend(picker.value);
    try { storage?.setItem(RENDERER_KEY, picker.value); } catch { /* full storage: the choice lasts this session */ }
    onBackend();
    view.request(true);
    container.focus({ preventScroll: true });
  });
  life.add(renderer.on((e) => {
    view.request(true);
    onBackend();
    if (e.reason) toasts.show(`Drawing with ${e.backend === 'webgl2' ? 'WebGL2' : 'Canvas2D'}: ${e.reason}.`, 'info', { key: 'renderer' });
  }));
  life.add(animator.on((what) => {
    if (what.playing && animator.playing) view.keepRunning();
    if (what.onion) view.request(true);
  }));
  // The ghosts follow the selected node (only its hierarchy is ghosted).
  life.add(editor.on((what) => { if (what.selection && animator.onion.on) view.request(true); }));
  return { renderer, view, dispose: life.dispose };
}
