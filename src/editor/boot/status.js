// The status line under the toolbar: the zoom, whether the drawing is saved (from the autosave's
// status) and which back end draws the scene, "100%  ·  Saved in this browser  ·  WebGL2".
// data-state (saved | pending | unsaved) colours it. update() is called by whoever changed one of
// them; the zoom follows the editor's camera by itself.
import { lifetime } from '../lifetime.js';

export function mountStatus(el, { editor, saving, renderer = () => null }) {
  const life = lifetime();
  function update() {
    const { text, state } = saving.status(), r = renderer();
    el.dataset.state = state;
    const backend = r ? `  ·  ${r.backend === 'webgl2' ? 'WebGL2' : 'Canvas2D'}` : '';
    el.textContent = `${Math.round(editor.camera.zoom * 100)}%  ·  ${text}${backend}`;
  }
  life.add(editor.on((what) => { if (what.camera) update(); }));
  update();
  return { update, dispose: life.dispose };
}
