// A drag that loses the pointer without a pointerup (the window loses focus, the tab is hidden)
// ends as a pointercancel does: cancelled, the document exactly as before the drag (committing
// half a gesture the person did not finish would be worse; they can drag again). Every element
// holding a capture releases it, so its own lostpointercapture handler ends its drag: the canvas
// tools, the timeline's key lanes and the graph editor alike.
import { lifetime } from '../lifetime.js';

export function installDragRelease({ editor, stage }) {
  const life = lifetime();
  const captured = new Map(); // pointerId -> the element holding its capture
  life.listen(document, 'gotpointercapture', (e) => captured.set(e.pointerId, e.target), true);
  life.listen(document, 'lostpointercapture', (e) => { if (captured.get(e.pointerId) === e.target) captured.delete(e.pointerId); }, true);
  const abandonDrags = () => {
    for (const [id, el] of [...captured]) {
      try { if (el.hasPointerCapture(id)) el.releasePointerCapture(id); } catch { /* already gone */ }
      // The release is reported to the element at once (as lostpointercapture would be).
      el.dispatchEvent(new PointerEvent('lostpointercapture', { pointerId: id, bubbles: true }));
    }
    captured.clear();
    editor.interrupt(); // a drag without a capture (none was taken) ends too
    delete stage.dataset.pressing;
  };
  life.listen(window, 'blur', abandonDrags);
  life.listen(document, 'visibilitychange', () => { if (document.visibilityState === 'hidden') abandonDrags(); });
  return { abandonDrags, dispose: life.dispose };
}
