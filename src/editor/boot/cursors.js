// Cursors of the canvas: what is under the pointer (#stage[data-hover]: the hit's kind, once a
// frame) and whether a button is down (#stage[data-pressing]: "true", or "middle" for a pan); the
// stylesheet turns them into move, pen, delete, grab and grabbing. Touch has no hover.
import { lifetime } from '../lifetime.js';

export function installCursors({ editor, stage, overlay }) {
  const life = lifetime();
  let hoverAt = null, hoverFrame = 0;
  const setHover = () => {
    hoverFrame = 0;
    if (!hoverAt || stage.dataset.pressing) return;
    const tool = editor.tool;
    let kind = '';
    if (tool === 'select' || tool === 'transform') kind = editor.hover?.kind ?? '';
    else if (tool === 'pen' || tool === 'delete') kind = editor.hitTest(hoverAt)?.kind ?? '';
    if (tool === 'transform' && !editor.hover) kind = '';
    if (kind) stage.dataset.hover = kind; else delete stage.dataset.hover;
  };
  life.listen(overlay, 'pointermove', (e) => {
    if (e.pointerType === 'touch') return;
    const r = overlay.getBoundingClientRect();
    hoverAt = [e.clientX - r.left, e.clientY - r.top];
    if (!hoverFrame) hoverFrame = requestAnimationFrame(setHover);
  });
  life.listen(overlay, 'pointerleave', () => { hoverAt = null; delete stage.dataset.hover; });
  life.listen(overlay, 'pointerdown', (e) => { stage.dataset.pressing = e.button === 1 ? 'middle' : 'true'; });
  const released = () => { delete stage.dataset.pressing; };
  life.listen(window, 'pointerup', released);
  life.listen(window, 'pointercancel', released);
  life.listen(overlay, 'lostpointercapture', released);
  life.add(() => { if (hoverFrame) cancelAnimationFrame(hoverFrame); delete stage.dataset.hover; delete stage.dataset.pressing; });
  return { dispose: life.dispose };
}
