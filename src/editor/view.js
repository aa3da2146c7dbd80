// The DOM side of the canvas: three stacked canvases (scene: the grid, and the shapes when there
// is no `sceneRenderer`; keys; overlay), the injected `sceneRenderer` (the animator's renderer)
// drawing the shapes in its own element between scene and keys; sized to CSS pixels x
// devicePixelRatio and re-sized with the window; Pointer Events with capture and cancel; wheel and
// pinch zoom; one requestAnimationFrame per frame for all redraw requests, which first calls the
// `onFrame` hook (the animator's clock). During a drag the scene is rendered once without the
// segments being edited, and only those are drawn per frame, on the overlay; a drag of every key
// of a curve moves one bitmap of it instead (dragcache.js, dragpicture.js).
//   sceneRenderer: { resize(w, h, dpr), draw(doc, { dynamic }) }
import { drawScene, drawGrid, drawKeysLayer, drawOverlay } from './render.js';
import { dynamicOf, withSegments } from './dragcache.js';
import { createDragPicture } from './dragpicture.js';
import { spaceOf, MAX_HANDLE_KEYS } from './hit.js';
import { shiftPath } from '../anim/render/paths.js';
import { worldToScreen, screenToWorld, zoomAt, panBy } from './camera.js';
import { roundToView } from './snap.js';
import { lifetime } from './lifetime.js';

export function createView(editor, { scene, keys, overlay, container, sceneRenderer = null, onFrame = null }) {
  const sctx = scene.getContext('2d'), kctx = keys.getContext('2d'), octx = overlay.getContext('2d');
  let dpr = window.devicePixelRatio || 1;
  let sceneDirty = true, keysDirty = true, overlayDirty = true, frame = 0;
  let cache = null; // { tx, dynamic, rigid } while a drag's scene is cached (dragcache.js)
  // shifted: frames that drew a rigid move's picture shifted; pictures: those pictures drawn.
  const stats = { frames: 0, sceneRenders: 0, shifted: 0, pictures: 0, record: false, frameTimes: [], inputMs: 0 };
  const options = { cacheDrags: true };
  const life = lifetime();

  function request(sceneToo, keysToo = sceneToo) {
    if (sceneToo) sceneDirty = true;
    if (keysToo) keysDirty = true;
    overlayDirty = true;
    if (!frame && !life.disposed) frame = requestAnimationFrame(render);
  }

  // The scene layer: the grid on the 2D canvas, the shapes through the renderer when there is one.
  let painted = null; // the document the scene was last drawn for
  function paintScene(opts = {}) {
    const doc = opts.doc ?? editor.doc;
    // A curve moved whole since (a nudge, a drag's drop): its path is the old one moved.
    const moved = painted && !opts.dynamic ? dynamicOf(painted, doc, tolerance) : null;
    if (moved?.shift) shiftPath(moved.curve, painted.curves.find((c) => c.id === moved.curveId), moved.shift);
    painted = doc;
    if (!sceneRenderer) { drawScene(sctx, editor, dpr, opts); return; }
    // The grid's canvas only when what it shows changed: a canvas drawn again is a canvas the
    // compositor takes again (4 MB at 1280 x 800), and an edit of the curves does not move it.
    const grid = [editor.camera, editor.viewport.width, editor.viewport.height, dpr, editor.options.grid, editor.options.gridSize, doc.scene];
    if (!gridDrawn || grid.some((v, i) => v !== gridDrawn[i])) { drawGrid(sctx, editor, dpr, doc); gridDrawn = grid; }
    sceneRenderer.draw(doc, { dynamic: opts.dynamic ?? null });
  }
  let gridDrawn = null; // what the grid's canvas shows: [camera, width, height, dpr, grid, gridSize, scene]

  function resize() {
    const rect = container.getBoundingClientRect();
    dpr = window.devicePixelRatio || 1;
    for (const c of [scene, keys, overlay]) {
      c.width = Math.max(1, Math.round(rect.width * dpr));
      c.height = Math.max(1, Math.round(rect.height * dpr));
    }
    sceneRenderer?.resize(rect.width, rect.height, dpr);
    gridDrawn = null; // a canvas given a size is cleared
    editor.setViewport(rect.width, rect.height);
    request(true);
  }

  // --- the drag cache (dragcache.js) ---------------------------------------------------------
  // Whether what moves now is within what the cache leaves out (every key of the curve: all is).
  const movesWithin = (d, cached) => !d.keys.size || (d.curveId === cached.curveId &&
    (cached.keys.size === cached.curve.keys.length || [...d.keys].every((k) => cached.keys.has(k))));
  // A curve's own units per 1/64 device pixel: key offsets closer than that are one rigid move.
  const tolerance = (curve) => 1 / (64 * dpr * spaceOf(editor.camera, editor.matrixOf?.(curve.id) ?? null).scale);
  const pictures = createDragPicture(editor, stats); // a rigid move's bitmap (dragpicture.js)

  function render(now) {
    frame = 0;
    // The frame hook runs first: a playing animation moves the playhead once per frame.
    if (onFrame && onFrame(now)) { sceneDirty = keysDirty = true; }
    stats.frames++;
    const t0 = performance.now();
    const tx = editor.tx;
    let dynamic = null;
    if (tx && editor.draft && options.cacheDrags) {
      const d = dynamicOf(tx.base, editor.draft, tolerance);
      if (d && cache && cache.tx === tx && movesWithin(d, cache.dynamic)) dynamic = cache.dynamic;
      else if (d) {
        // A rigid move of more keys than handles are shown for is drawn as a shifted picture.
        const rigid = !!d.shift && d.keys.size > MAX_HANDLE_KEYS;
        cache = { tx, dynamic: withSegments(d), rigid };
        if (rigid) pictures.build(tx.base, d, dpr);
        dynamic = d;
        paintScene({ doc: tx.base, dynamic: d });
        drawKeysLayer(kctx, editor, dpr, { doc: tx.base, dynamic: d });
        stats.sceneRenders++;
      } else cache = null;
      if (dynamic && cache?.rigid) {
        dynamic.picture = pictures.place(editor.draft, dynamic, dpr);
        if (dynamic.picture) stats.shifted++;
      }
    } else if (cache) {
      if (cache.rigid) pictures.release();
      cache = null; sceneDirty = keysDirty = true;
    }
    if (!dynamic) {
      if (sceneDirty) { paintScene(); stats.sceneRenders++; }
      if (keysDirty) drawKeysLayer(kctx, editor, dpr);
    }
    sceneDirty = keysDirty = false;
    // The overlay ends with what the editor's tool draws (the select box, the pen's rubber band).
    if (overlayDirty) drawOverlay(octx, editor, dpr, { dynamic });
    overlayDirty = false;
    if (stats.record) {
      // Work per frame: handling the input events since the last frame, plus drawing.
      stats.frameTimes.push(stats.inputMs + performance.now() - t0);
      stats.inputMs = 0;
    }
  }

  life.add(editor.on((what) => {
    if (what.camera || what.options || what.pose) cache = null; // the drag's cached scene was drawn for the old view or pose
    if (what.doc || what.camera || what.options || what.cancelled || what.committed || what.pose) request(true);
    else request(false, !!(what.selection || what.tool)); // the keys layer shows no curve keys with the gizmo
  }));

  // --- pointer input --------------------------------------------------------------------------
  const local = (e) => {
    const r = overlay.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const payload = (e) => {
    const screen = local(e);
    return {
      screen, world: roundToView(screenToWorld(editor.camera, screen), editor.camera.zoom), button: e.button, buttons: e.buttons,
      shiftKey: e.shiftKey, altKey: e.altKey, ctrlKey: e.ctrlKey, metaKey: e.metaKey, pointerType: e.pointerType,
    };
  };
  // The gizmo sizes its handles for a finger before the first touch on a touch-only device.
  editor.coarsePointer = !!globalThis.matchMedia?.('(pointer: coarse)').matches;
  let activePointer = null;
  // Two fingers on a touch screen pinch and pan the view; the first finger's edit is cancelled.
  const touches = new Map();
  let gesture = null;
  const pinchState = () => {
    const [a, b] = [...touches.values()];
    return { mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], dist: Math.hypot(a[0] - b[0], a[1] - b[1]) || 1 };
  };
  life.listen(overlay, 'pointerdown', (e) => {
    if (e.pointerType === 'touch') {
      touches.set(e.pointerId, local(e));
      overlay.setPointerCapture(e.pointerId);
      if (touches.size === 2) {
        editor.interrupt();
        activePointer = null;
        gesture = { ...pinchState(), camera: editor.camera };
        return;
      }
      if (gesture) return;
    }
    if (activePointer !== null && activePointer !== e.pointerId) return; // one pointer at a time
    activePointer = e.pointerId;
    overlay.setPointerCapture(e.pointerId);
    container.focus({ preventScroll: true });
    e.preventDefault();
    editor.pointerEvent('down', payload(e));
  });
  life.listen(overlay, 'pointermove', (e) => {
    if (touches.has(e.pointerId)) touches.set(e.pointerId, local(e));
    if (gesture) {
      if (touches.size < 2) return;
      const now = pinchState();
      // Zoom about the starting midpoint, then move it to where the fingers are now.
      const cam = zoomAt(gesture.camera, now.dist / gesture.dist, gesture.mid);
      editor.setCamera(panBy(cam, [now.mid[0] - gesture.mid[0], now.mid[1] - gesture.mid[1]]));
      return;
    }
    if (activePointer !== null && e.pointerId !== activePointer) return;
    const t0 = performance.now();
    const ev = payload(e);
    // The positions the browser merged into this event (a freehand stroke wants them all).
    const merged = activePointer !== null && e.getCoalescedEvents ? e.getCoalescedEvents() : [];
    if (merged.length > 1) ev.coalesced = merged.map(local);
    editor.pointerEvent('move', ev);
    if (stats.record) stats.inputMs += performance.now() - t0;
  });
  const end = (type) => (e) => {
    if (touches.delete(e.pointerId) && gesture) {
      if (touches.size === 0) gesture = null;
      return;
    }
    if (e.pointerId !== activePointer) return;
    activePointer = null;
    editor.pointerEvent(type, payload(e));
  };
  life.listen(overlay, 'pointerup', end('up'));
  life.listen(overlay, 'pointercancel', end('cancel'));
  life.listen(overlay, 'lostpointercapture', (e) => { if (e.pointerId === activePointer) end('cancel')(e); });
  life.listen(overlay, 'pointerleave', () => { if (activePointer === null && editor.hover) { editor.hover = null; editor.hoverKey = null; request(false); } });
  life.listen(overlay, 'contextmenu', (e) => e.preventDefault());
  life.listen(overlay, 'wheel', (e) => {
    e.preventDefault();
    const at = local(e);
    const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    // Pinch on a trackpad arrives as ctrl+wheel: zoom around the cursor, never the page.
    const dy = e.deltaY * unit;
    // A mouse wheel notch (about 100) zooms by 1.22; the small steady deltas of a pinch, faster.
    if (e.ctrlKey || e.metaKey) editor.zoomAt(Math.exp(-dy * (Math.abs(dy) >= 50 ? 0.002 : 0.01)), at);
    else if (e.shiftKey && !e.deltaX) editor.panBy([-dy, 0]);
    else editor.panBy([-e.deltaX * unit, -dy]);
  }, { passive: false });

  const resizes = new ResizeObserver(resize);
  resizes.observe(container);
  life.add(() => resizes.disconnect());
  // A change of devicePixelRatio (browser zoom, moving to another screen) re-sizes the backing store.
  const watchDpr = () => life.listen(matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`), 'change', () => { resize(); watchDpr(); }, { once: true });
  watchDpr();
  resize();

  return {
    stats, options, request, resize,
    /** Page CSS pixels of a world point, and back. */
    worldToPage(p) { const r = overlay.getBoundingClientRect(); const s = worldToScreen(editor.camera, p); return [s[0] + r.left, s[1] + r.top]; },
    pageToWorld([x, y]) { const r = overlay.getBoundingClientRect(); return screenToWorld(editor.camera, [x - r.left, y - r.top]); },
    renderNow() { if (frame) cancelAnimationFrame(frame); render(performance.now()); },
    /** Keep frames coming (while playing); each runs the frame hook. */
    keepRunning() { if (!frame && !life.disposed) frame = requestAnimationFrame(render); },
    canvases: { scene, keys, overlay },
    /** Stop drawing and listening (the canvases stay). */
    dispose() { if (frame) cancelAnimationFrame(frame); frame = 0; life.dispose(); },
  };
}
