// The DOM side of the canvas: three stacked canvases (scene: the grid, and the shapes when there
// is no `sceneRenderer`; keys; overlay), the injected `sceneRenderer` (the animator's renderer)
// drawing the shapes in its own element between scene and keys; sized to CSS pixels x
// devicePixelRatio and re-sized with the window; Pointer Events with capture and cancel; wheel and
// pinch zoom; one requestAnimationFrame per frame for all redraw requests, which first calls the
// `onFrame` hook (the animator's clock). During a drag the scene is rendered once without the
// segments being edited, and only those are drawn per frame, on the overlay.
//   sceneRenderer: { resize(w, h, dpr), draw(doc, { dynamic }) }
import { drawScene, drawGrid, drawKeysLayer, drawOverlay } from './render.js';
import { segmentsOfKey } from '../splines/index.js';
import { worldToScreen, screenToWorld, zoomAt, panBy } from './camera.js';
import { roundToView } from './snap.js';

export function createView(editor, { scene, keys, overlay, container, sceneRenderer = null, onFrame = null }) {
  const sctx = scene.getContext('2d'), kctx = keys.getContext('2d'), octx = overlay.getContext('2d');
  let dpr = window.devicePixelRatio || 1;
  let sceneDirty = true, keysDirty = true, overlayDirty = true, frame = 0;
  let cache = null; // { tx, dynamic } while a drag's scene is cached
  const stats = { frames: 0, sceneRenders: 0, record: false, frameTimes: [], inputMs: 0 };
  const options = { cacheDrags: true };

  function request(sceneToo, keysToo = sceneToo) {
    if (sceneToo) sceneDirty = true;
    if (keysToo) keysDirty = true;
    overlayDirty = true;
    if (!frame) frame = requestAnimationFrame(render);
  }

  // The scene layer: the grid on the 2D canvas, the shapes through the renderer when there is one.
  function paintScene(opts = {}) {
    if (!sceneRenderer) { drawScene(sctx, editor, dpr, opts); return; }
    drawGrid(sctx, editor, dpr, opts.doc ?? editor.doc);
    sceneRenderer.draw(opts.doc ?? editor.doc, { dynamic: opts.dynamic ?? null });
  }

  function resize() {
    const rect = container.getBoundingClientRect();
    dpr = window.devicePixelRatio || 1;
    for (const c of [scene, keys, overlay]) {
      c.width = Math.max(1, Math.round(rect.width * dpr));
      c.height = Math.max(1, Math.round(rect.height * dpr));
    }
    sceneRenderer?.resize(rect.width, rect.height, dpr);
    editor.setViewport(rect.width, rect.height);
    request(true);
  }

  // Which segments and keys of one curve a transaction changes (null: redraw everything).
  function dynamicOf(base, draft) {
    if (!draft || base.curves.length !== draft.curves.length) return null;
    // A node moved or a track changed: the whole scene moves, nothing to cache.
    if (base.scene !== draft.scene || base.animation !== draft.animation) return null;
    let found = null;
    for (let i = 0; i < base.curves.length; i++) {
      if (base.curves[i] === draft.curves[i]) continue;
      if (found || base.curves[i].id !== draft.curves[i].id) return null;
      found = [base.curves[i], draft.curves[i]];
    }
    if (!found) return { curveId: null, curve: null, segments: new Set(), keys: new Set() };
    const [a, b] = found;
    if (a.style !== b.style || a.hidden !== b.hidden) return null;
    if (a.keys.length !== b.keys.length || a.closed !== b.closed || a.type !== b.type) return null;
    const keys = new Set();
    for (let j = 0; j < b.keys.length; j++) {
      if (a.keys[j] === b.keys[j]) continue;
      if (a.keys[j].continuity !== b.keys[j].continuity && !(b.type === 'bezier' || b.type === 'hermite')) return null;
      keys.add(j);
    }
    if (keys.size > 2000) return null;
    return { curveId: b.id, curve: b, segments: null, keys };
  }

  // The segments those keys shape: found once per cached drag, not on every frame.
  function withSegments(d) {
    if (!d.segments) {
      d.segments = new Set();
      for (const j of d.keys) for (const s of segmentsOfKey(d.curve, j)) d.segments.add(s);
    }
    return d;
  }

  function render(now) {
    frame = 0;
    // The frame hook runs first: a playing animation moves the playhead once per frame.
    if (onFrame && onFrame(now)) { sceneDirty = keysDirty = true; }
    stats.frames++;
    const t0 = performance.now();
    const tx = editor.tx;
    let dynamic = null;
    if (tx && editor.draft && options.cacheDrags) {
      const d = dynamicOf(tx.base, editor.draft);
      if (d && cache && cache.tx === tx && [...d.keys].every((k) => cache.dynamic.keys.has(k))) dynamic = cache.dynamic;
      else if (d) {
        cache = { tx, dynamic: withSegments(d) };
        dynamic = d;
        paintScene({ doc: tx.base, dynamic: d });
        drawKeysLayer(kctx, editor, dpr, { doc: tx.base, dynamic: d });
        stats.sceneRenders++;
      } else cache = null;
    } else if (cache) { cache = null; sceneDirty = keysDirty = true; }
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

  editor.on((what) => {
    if (what.camera || what.options || what.pose) cache = null; // the drag's cached scene was drawn for the old view or pose
    if (what.doc || what.camera || what.options || what.cancelled || what.committed || what.pose) request(true);
    else request(false, !!(what.selection || what.tool)); // the keys layer shows no curve keys with the gizmo
  });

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
  overlay.addEventListener('pointerdown', (e) => {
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
  overlay.addEventListener('pointermove', (e) => {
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
  overlay.addEventListener('pointerup', end('up'));
  overlay.addEventListener('pointercancel', end('cancel'));
  overlay.addEventListener('lostpointercapture', (e) => { if (e.pointerId === activePointer) end('cancel')(e); });
  overlay.addEventListener('pointerleave', () => { if (activePointer === null && editor.hover) { editor.hover = null; editor.hoverKey = null; request(false); } });
  overlay.addEventListener('contextmenu', (e) => e.preventDefault());
  overlay.addEventListener('wheel', (e) => {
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

  new ResizeObserver(resize).observe(container);
  // A change of devicePixelRatio (browser zoom, moving to another screen) re-sizes the backing store.
  const watchDpr = () => matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => { resize(); watchDpr(); }, { once: true });
  watchDpr();
  resize();

  return {
    stats, options, request, resize,
    /** Page CSS pixels of a world point, and back. */
    worldToPage(p) { const r = overlay.getBoundingClientRect(); const s = worldToScreen(editor.camera, p); return [s[0] + r.left, s[1] + r.top]; },
    pageToWorld([x, y]) { const r = overlay.getBoundingClientRect(); return screenToWorld(editor.camera, [x - r.left, y - r.top]); },
    renderNow() { if (frame) cancelAnimationFrame(frame); render(performance.now()); },
    /** Keep frames coming (while playing); each runs the frame hook. */
    keepRunning() { if (!frame) frame = requestAnimationFrame(render); },
    canvases: { scene, keys, overlay },
  };
}
