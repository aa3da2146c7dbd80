// The standalone player: plays an exported Spline Studio document in any page, with no editor.
// It imports only the document gate (restore), the animator's pure math (poseAt), the frame
// builder (frameOf) and the renderer, so a page needs this folder's modules and nothing else.
//
//   import { createPlayer } from './src/anim/player.js';
//   const player = createPlayer(target, source, options);
//
// target   a <canvas> (the player draws into it, at its CSS size) or any other element (the
//          player puts its own canvas in it, sized to the element), or a CSS selector of either.
// source   a document object, its JSON text (a string starting with "{"), or a URL (string or
//          URL) to fetch it from. Every source goes through restore(): a bad one raises 'error'
//          with restore()'s message and draws nothing.
// options  autoplay: true (default) | false | 'force'. Under prefers-reduced-motion: reduce the
//            player starts paused on frame 0 unless autoplay is 'force'.
//          loop: boolean (default: the document's animation.loop).
//          speed: > 0 (default 1).
//          backend: 'auto' (default) | 'webgl2' | 'canvas2d' (as the app's renderer setting).
//          fit: 'contain' (default) | 'cover' | 'none': how the scene rectangle (scene.width x
//            scene.height) fits the element, centred; nothing outside the scene is shown.
//          background: a hex colour, or 'none' / null for transparent (default: the scene's).
//
// player   play(), pause(), seek(seconds), loop (get/set), speed (get/set), time (the time of the
//          frame shown, s), duration, fps, frame (index shown), playing, ready (a promise: the
//          document is loaded; rejects with its error), error (null or the Error), document (the
//          restored document), canvas, backend ('webgl2' | 'canvas2d'), readPixels(x, y, w, h)
//          (RGBA of the canvas, device pixels, top row first), on(event, fn) -> off function,
//          off(event, fn), destroy().
// events   fn(event) with event = { type, time, frame, player } and:
//          'play', 'pause', 'seek' (after a seek, before its frame is drawn),
//          'frame' (every frame drawn, seeks and resizes included), 'loop' (the end was passed
//          while looping; event.count: how many times), 'ended' (the end of a non-looping play,
//          after its last 'frame' and a 'pause'), 'error' (event.error, event.message).
//          Events raised while createPlayer runs are delivered in a microtask, so listeners added
//          right after it see them.
//
// Timing: as the app's playback (animator.js), time is evaluated from the clock, never stepped:
// position = start + (rAF timestamp - first rAF timestamp after play/seek) * speed, and the frame
// drawn is floor(position * fps) / fps; a frame is drawn only when that changes (or the size
// does). While the page is hidden nothing is drawn (the clock runs on, as a video's does: coming
// back shows the frame of the current time). The canvas follows the element's size
// (ResizeObserver) and devicePixelRatio (also when it changes: zoom, another screen).
//
// A canvas target keeps its own CSS size; a dimension that came only from its width/height
// attributes is fixed at its size when the player starts (else every resize would grow it).
// The bars beside the scene (fit 'contain', 'none') are clipped away with CSS clip-path. An
// element target gets a canvas placed over the scene's rectangle (position: relative is set on a
// static element; an element without a height gets the scene's aspect-ratio). destroy() undoes
// all of this.
import { restore } from '../doc/restore.js';
import { poseAt } from './pose.js';
import { frameOf } from './frame.js';
import { createStageRenderer, createBackend, chooseBackend, parseColor } from './render/index.js';
import { fitScene, visibleRect, viewOf, FITS } from './player-fit.js';
import { quantise, advance, frameCount } from './clock.js';

export const EVENTS = Object.freeze(['play', 'pause', 'seek', 'frame', 'ended', 'loop', 'error']);
const AUTOPLAY = [true, false, 'force'];
const BACKENDS = ['auto', 'webgl2', 'canvas2d'];

export function createPlayer(target, source, options = {}) {
  const el = typeof target === 'string' ? globalThis.document?.querySelector(target) : target;
  if (!el || typeof el.ownerDocument !== 'object') throw new TypeError(`createPlayer: no element ${typeof target === 'string' ? `matches "${target}"` : 'given'}`);
  const {
    autoplay = true, loop: loopOption, speed: speedOption = 1, backend: backendOption = 'auto',
    fit = 'contain', background: backgroundOption,
  } = options ?? {};
  if (!AUTOPLAY.includes(autoplay)) throw new TypeError(`autoplay must be true, false or 'force'; got ${JSON.stringify(autoplay)}`);
  if (!FITS.includes(fit)) throw new TypeError(`fit must be 'contain', 'cover' or 'none'; got ${JSON.stringify(fit)}`);
  if (!BACKENDS.includes(backendOption)) throw new TypeError(`backend must be 'auto', 'webgl2' or 'canvas2d'; got ${JSON.stringify(backendOption)}`);
  if (loopOption !== undefined && typeof loopOption !== 'boolean') throw new TypeError('loop must be a boolean');
  checkSpeed(speedOption);
  if (backgroundOption !== undefined && backgroundOption !== null && backgroundOption !== 'none' && !parseColor(backgroundOption)) {
    throw new TypeError(`background must be a hex colour (#rgb, #rrggbb, ...), 'none' or null; got ${JSON.stringify(backgroundOption)}`);
  }

  const page = el.ownerDocument, win = page.defaultView;
  const isCanvas = el.localName === 'canvas';
  const listeners = new Map(EVENTS.map((e) => [e, new Set()]));
  let doc = null, error = null, destroyed = false;
  let playing = false, position = 0, time = 0, speed = speedOption, loop = loopOption;
  let start = null; // while playing: { clock: rAF timestamp (ms) or null until the next frame, position }
  let raf = 0, dirty = false, pendingSeek = null, wantPlay = false;
  let box = { width: 0, height: 0, left: 0, top: 0 }, dpr = win.devicePixelRatio || 1, view = [1, 0, 0, 1, 0, 0];
  let drawnSize = '';

  // --- events --------------------------------------------------------------------------------
  let queue = []; // events raised during createPlayer, delivered in a microtask
  queueMicrotask(() => { const q = queue; queue = null; for (const e of q) dispatch(e); });
  function emit(type, extra) {
    const e = { type, time, frame: Math.round(time * (doc?.animation.fps ?? 1)), ...extra, player };
    if (queue) queue.push(e); else dispatch(e);
  }
  function dispatch(e) {
    if (destroyed) return;
    for (const fn of [...listeners.get(e.type)]) {
      try { fn(e); } catch (err) { if (typeof win.reportError === 'function') win.reportError(err); else setTimeout(() => { throw err; }); }
    }
  }

  // --- the drawing surface --------------------------------------------------------------------
  // Element target: a wrapper over the scene's visible rectangle holds the stage renderer (which
  // swaps its canvas when WebGL is lost). Canvas target: a back end straight on that canvas.
  const saved = { position: null, aspectRatio: null, width: el.style?.width, height: el.style?.height, clipPath: el.style?.clipPath,
    bitmap: isCanvas ? [el.width, el.height] : null };
  let surface = null, stage = null, wrapper = null, pinned = { width: null, height: null };
  if (isCanvas) {
    pinned = pinIntrinsic(el, win);
    surface = canvasSurface(el, backendOption);
  } else {
    if (win.getComputedStyle(el).position === 'static') { saved.position = el.style.position; el.style.position = 'relative'; }
    wrapper = page.createElement('div');
    wrapper.className = 'spline-player';
    wrapper.setAttribute('role', 'img');
    wrapper.setAttribute('aria-label', 'Animation');
    Object.assign(wrapper.style, { position: 'absolute', left: '0', top: '0', width: '0', height: '0', overflow: 'hidden' });
    el.appendChild(wrapper);
    stage = createStageRenderer(wrapper, { backend: backendOption });
    stage.on(() => { drawnSize = ''; render(true); });
    surface = stage;
  }

  function canvasSurface(canvas, wanted) {
    let b = null;
    const make = () => {
      const kind = chooseBackend(wanted).kind;
      try { b = createBackend(kind, canvas); } catch { b = createBackend('canvas2d', canvas); }
    };
    make();
    const lost = (e) => e.preventDefault(); // lets the browser restore it; draws are skipped meanwhile
    const restored = () => { make(); drawnSize = ''; render(true); };
    canvas.addEventListener('webglcontextlost', lost);
    canvas.addEventListener('webglcontextrestored', restored);
    return {
      get backend() { return b.backend; },
      get canvas() { return canvas; },
      resize: (w, h, r) => b.resize(w, h, r),
      draw: (frame) => b.draw(frame),
      readPixels: (x, y, w, h) => b.readPixels(x, y, w, h),
      dispose() { canvas.removeEventListener('webglcontextlost', lost); canvas.removeEventListener('webglcontextrestored', restored); b.dispose(); },
    };
  }

  // --- size -----------------------------------------------------------------------------------
  function measure() {
    const cs = win.getComputedStyle(el);
    const px = (v) => parseFloat(v) || 0;
    const left = px(cs.paddingLeft), top = px(cs.paddingTop);
    const width = Math.max(0, el.clientWidth - left - px(cs.paddingRight));
    const height = Math.max(0, el.clientHeight - top - px(cs.paddingBottom));
    return { width, height, left, top };
  }

  // Where the scene goes; the canvas is resized only when its size in device pixels changes.
  function layout() {
    if (!doc) return;
    const { width: sw, height: sh } = doc.scene;
    const fitted = fitScene(sw, sh, box.width, box.height, fit);
    if (isCanvas) {
      view = viewOf(fitted, 0, 0);
      const key = `${box.width}x${box.height}@${dpr}`;
      if (key !== drawnSize) sizeCanvas();
      const r = visibleRect(fitted, box.width, box.height, dpr);
      const covers = r.width >= box.width && r.height >= box.height;
      el.style.clipPath = covers ? saved.clipPath
        : `inset(${r.y}px ${box.width - r.x - r.width}px ${box.height - r.y - r.height}px ${r.x}px)`;
      drawnSize = key;
    } else {
      const r = visibleRect(fitted, box.width, box.height, dpr);
      view = viewOf(fitted, r.x, r.y);
      Object.assign(wrapper.style, { left: `${box.left + r.x}px`, top: `${box.top + r.y}px`, width: `${r.width}px`, height: `${r.height}px` });
      const key = `${r.width}x${r.height}@${dpr}`;
      if (key !== drawnSize && r.width > 0 && r.height > 0) surface.resize(r.width, r.height, dpr);
      drawnSize = key;
    }
  }

  function onResize() {
    if (destroyed) return;
    const b = measure();
    const r = win.devicePixelRatio || 1;
    if (b.width === box.width && b.height === box.height && b.left === box.left && b.top === box.top && r === dpr) return;
    box = b; dpr = r;
    layout();
    render(true);
  }
  const observer = typeof win.ResizeObserver === 'function' ? new win.ResizeObserver(onResize) : null;
  observer?.observe(el);
  let dprQuery = null;
  const onDpr = () => { watchDpr(); onResize(); };
  function watchDpr() {
    dprQuery?.removeEventListener('change', onDpr);
    dprQuery = win.matchMedia?.(`(resolution: ${win.devicePixelRatio || 1}dppx)`) ?? null;
    dprQuery?.addEventListener('change', onDpr);
  }
  watchDpr();
  if (!observer) win.addEventListener('resize', onResize);

  // --- drawing ----------------------------------------------------------------------------------
  const hidden = () => page.visibilityState === 'hidden';
  function backgroundOf() {
    const b = backgroundOption === undefined ? doc.scene.background : backgroundOption;
    return b === 'none' || b === null ? null : b;
  }

  /** Draw the frame at `time` (force: even if that frame is what the canvas shows). */
  function render(force = false) {
    if (destroyed || !doc) return;
    if (hidden()) { dirty = true; return; }
    if (!force && !dirty) return;
    dirty = false;
    if (!(box.width > 0 && box.height > 0)) return;
    surface.draw(frameOf(doc, poseAt(doc, time), view, { background: backgroundOf() }));
    emit('frame');
  }

  // A canvas target's bitmap at its box; the back end writes the CSS size, which goes back to
  // the page's own (or our pin).
  function sizeCanvas() {
    surface.resize(box.width, box.height, dpr);
    el.style.width = pinned.width ?? saved.width;
    el.style.height = pinned.height ?? saved.height;
  }

  /** Transparent, nothing drawn (after an error, and when a canvas target is given back). */
  function clear() {
    if (isCanvas) {
      box = measure(); dpr = win.devicePixelRatio || 1;
      if (!(box.width > 0 && box.height > 0)) return;
      sizeCanvas(); drawnSize = '';
      el.style.clipPath = saved.clipPath;
    }
    surface.draw({ view: [1, 0, 0, 1, 0, 0], background: null, items: [] });
  }

  // --- playback ---------------------------------------------------------------------------------
  const fps = () => doc.animation.fps;
  const duration = () => doc.animation.duration;
  const lastFrameTime = () => (frameCount(duration(), fps()) - 1) / fps();

  function setPosition(p) {
    position = p;
    const t = quantise(p, fps(), duration());
    if (t !== time) { time = t; dirty = true; }
  }

  function schedule() {
    if (!raf && playing && !destroyed && !hidden()) raf = win.requestAnimationFrame(tick);
  }

  function tick(ts) {
    raf = 0;
    if (!playing || destroyed) return;
    if (hidden()) return;
    if (start.clock === null) start.clock = ts;
    const r = advance(start.position, (ts - start.clock) / 1000, { speed, duration: duration(), loop });
    if (r.wraps) { start = { clock: ts, position: r.position }; setPosition(r.position); emit('loop', { count: r.wraps }); }
    else setPosition(r.position);
    render();
    if (r.ended) {
      playing = false; start = null;
      emit('pause');
      emit('ended');
      return;
    }
    schedule();
  }

  function play() {
    if (destroyed) return;
    if (!doc) { wantPlay = true; return; }
    if (playing) return;
    // Play from the start again once the end was reached without looping (as the app does).
    if (!loop && position >= lastFrameTime()) setPosition(0);
    playing = true;
    start = { clock: null, position };
    emit('play');
    render();
    schedule();
  }

  function pause() {
    wantPlay = false;
    if (destroyed || !playing) return;
    playing = false; start = null;
    if (raf) { win.cancelAnimationFrame(raf); raf = 0; }
    emit('pause');
  }

  function seek(seconds) {
    if (typeof seconds !== 'number' || !Number.isFinite(seconds)) throw new TypeError(`seek: expected a finite number of seconds, got ${String(seconds)}`);
    if (destroyed) return;
    if (!doc) { pendingSeek = seconds; return; }
    setPosition(Math.max(0, Math.min(duration(), seconds)));
    if (playing) start = { clock: null, position };
    emit('seek');
    render(true);
  }

  // --- visibility -------------------------------------------------------------------------------
  function onVisibility() {
    if (destroyed || hidden()) { if (raf) { win.cancelAnimationFrame(raf); raf = 0; } return; }
    render();
    schedule();
  }
  page.addEventListener('visibilitychange', onVisibility);

  // --- loading ----------------------------------------------------------------------------------
  function fail(err) {
    if (destroyed) return;
    error = err instanceof Error ? err : new Error(String(err));
    doc = null; playing = false; start = null;
    if (wrapper) wrapper.setAttribute('aria-label', `The animation could not be played: ${error.message}`);
    clear();
    emit('error', { error, message: error.message });
  }

  function accept(d) {
    if (destroyed) return;
    doc = d;
    if (loop === undefined) loop = doc.animation.loop !== false;
    if (!isCanvas && box.height === 0 && el.clientHeight === 0 && !el.style.aspectRatio) {
      saved.aspectRatio = el.style.aspectRatio;
      el.style.aspectRatio = `${doc.scene.width} / ${doc.scene.height}`;
    }
    box = measure(); dpr = win.devicePixelRatio || 1; drawnSize = '';
    layout();
    time = -1; // so that setPosition marks the first frame to draw
    setPosition(pendingSeek === null ? 0 : Math.max(0, Math.min(duration(), pendingSeek)));
    pendingSeek = null;
    render(true);
    const reduced = !!win.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (wantPlay || autoplay === 'force' || (autoplay === true && !reduced)) play();
    wantPlay = false;
  }

  function loadText(text) { accept(restore(text)); }

  // --- the player -------------------------------------------------------------------------------
  const player = {
    play, pause, seek,
    get loop() { return loop ?? true; },
    set loop(v) { if (typeof v !== 'boolean') throw new TypeError('loop must be a boolean'); loop = v; },
    get speed() { return speed; },
    set speed(v) {
      checkSpeed(v);
      if (playing && start) start = { clock: null, position };
      speed = v;
    },
    get time() { return time < 0 ? 0 : time; },
    get duration() { return doc ? duration() : 0; },
    get fps() { return doc ? fps() : 0; },
    get frame() { return doc ? Math.round(time * fps()) : 0; },
    get playing() { return playing; },
    get ready() { return ready; },
    get error() { return error; },
    get document() { return doc; },
    get canvas() { return surface?.canvas ?? null; },
    get backend() { return surface?.backend ?? null; },
    readPixels(x, y, w, h) { return surface.readPixels(x, y, w, h); },
    on(type, fn) {
      if (!listeners.has(type)) throw new TypeError(`unknown event "${type}" (expected ${EVENTS.join(', ')})`);
      if (typeof fn !== 'function') throw new TypeError('on(event, fn): fn must be a function');
      listeners.get(type).add(fn);
      return () => listeners.get(type).delete(fn);
    },
    off(type, fn) { listeners.get(type)?.delete(fn); },
    destroy() {
      if (destroyed) return;
      destroyed = true; playing = false; start = null; // no more events, not even 'pause'
      for (const s of listeners.values()) s.clear();
      if (raf) win.cancelAnimationFrame(raf);
      observer?.disconnect();
      if (!observer) win.removeEventListener('resize', onResize);
      dprQuery?.removeEventListener('change', onDpr);
      page.removeEventListener('visibilitychange', onVisibility);
      if (isCanvas) {
        clear();
        surface.dispose();
        el.style.width = saved.width; el.style.height = saved.height; el.style.clipPath = saved.clipPath;
        [el.width, el.height] = saved.bitmap;
      } else {
        stage.dispose();
        wrapper.remove();
        if (saved.position !== null) el.style.position = saved.position;
        if (saved.aspectRatio !== null) el.style.aspectRatio = saved.aspectRatio;
      }
    },
  };
  let settle;
  const ready = new Promise((ok, no) => { settle = { ok, no }; });
  ready.catch(() => {}); // handled: the 'error' event is the main report; awaiting `ready` still throws
  const isUrl = source instanceof URL || (typeof source === 'string' && !/^\s*[{[]/.test(source));
  if (isUrl) {
    const url = new URL(String(source), page.baseURI).href;
    win.fetch(url).then(async (res) => {
      if (!res.ok) throw new Error(`Could not load ${url}: the server answered ${res.status}`);
      return res.text();
    }, (err) => { throw new Error(`Could not load ${url}: ${err.message}`); })
      .then(loadText)
      .then(() => settle.ok(player), (err) => { fail(err); settle.no(error); });
  } else {
    try {
      if (typeof source === 'string') loadText(source); else accept(restore(source));
      settle.ok(player);
    } catch (err) { fail(err); settle.no(error); }
  }

  return player;
}

function checkSpeed(v) {
  if (typeof v !== 'number' || !(v > 0) || !Number.isFinite(v)) throw new RangeError(`speed must be a finite number above 0; got ${String(v)}`);
}

// A canvas whose CSS width or height follows its width/height attributes (no CSS size of its
// own) would grow with every resize to devicePixelRatio x its size: fix those at their size now.
function pinIntrinsic(canvas, win) {
  const w0 = canvas.clientWidth, h0 = canvas.clientHeight, aw = canvas.width, ah = canvas.height;
  const cs = win.getComputedStyle(canvas), cssW = cs.width, cssH = cs.height; // used sizes, as box-sizing counts them
  canvas.width = aw + 16; canvas.height = ah + 16;
  const followsW = canvas.clientWidth !== w0, followsH = canvas.clientHeight !== h0;
  canvas.width = aw; canvas.height = ah;
  return { width: followsW ? cssW : null, height: followsH ? cssH : null };
}
