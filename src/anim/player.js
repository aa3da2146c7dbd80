// The standalone player: plays an exported Spline Studio document in any page, with no editor.
// It imports the document gate (restore, src/doc), the pose (poseAt), the frame builder (frameOf)
// and the renderer, with the modules of src/splines those use, and nothing of the studio
// (src/editor; tests/unit/layers.test.js keeps it so). `npm run build` bundles them into dist/.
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
//          document is loaded and can be drawn; rejects with its error), error (null or the Error), document (the
//          restored document), canvas, backend ('webgl2' | 'canvas2d'), readPixels(x, y, w, h)
//          (RGBA of the canvas, device pixels, top row first), on(event, fn) -> off function,
//          off(event, fn), destroy().
// events   fn(event) with event = { type, time, frame, player } and:
//          'play', 'pause', 'seek' (after a seek, before its frame is drawn),
//          'frame' (every frame drawn, seeks and resizes included), 'loop' (the end was passed
//          while looping; event.count: how many times), 'ended' (the end of a non-looping play,
//          after its last 'frame' and a 'pause'), 'error' (event.error, event.message),
//          'backend' (another back end draws now: event.backend, event.reason).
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
// all of this (player-targets.js). An element target draws with Canvas2D at once and WebGL2
// takes over where it is chosen and loaded (player-surface.js); a canvas target, which cannot
// change its context, is chosen at once and waits only for WebGL2 to load.
import { restore } from '../doc/restore.js';
import { poseAt } from './pose.js';
import { frameOf } from './frame.js';
import { parseColor } from './render/color.js';
import { elementTarget, canvasTarget } from './player-targets.js';
import { fitScene, FITS } from './player-fit.js';
import { quantise, advance, frameCount } from './clock.js';
import { loadParts, partsReady } from './player-chunks.js';
import { needsParts } from './player-parts.js';

/**
 * @typedef {object} PlayerOptions (see the header)
 * @property {boolean | 'force'} [autoplay]
 * @property {boolean} [loop]
 * @property {number} [speed]
 * @property {'auto' | 'webgl2' | 'canvas2d'} [backend]
 * @property {'contain' | 'cover' | 'none'} [fit]
 * @property {string | null} [background]
 */
/**
 * @typedef {object} PlayerEvent (see the header)
 * @property {string} type
 * @property {number} time
 * @property {number} frame
 * @property {Player} player
 * @property {number} [count] 'loop'
 * @property {Error} [error] 'error'
 * @property {string} [message] 'error'
 * @property {string} [backend] 'backend'
 * @property {string} [reason] 'backend'
 */
/**
 * @typedef {object} Player (see the header)
 * @property {() => void} play
 * @property {() => void} pause
 * @property {(seconds: number) => void} seek
 * @property {boolean} loop
 * @property {number} speed
 * @property {number} time
 * @property {number} duration
 * @property {number} fps
 * @property {number} frame
 * @property {boolean} playing
 * @property {Promise<Player>} ready
 * @property {Error | null} error
 * @property {import('../doc/types.js').SplineDocument | null} document
 * @property {HTMLCanvasElement} canvas
 * @property {string} backend
 * @property {(x: number, y: number, w: number, h: number) => Uint8ClampedArray} readPixels
 * @property {(event: string, fn: (e: PlayerEvent) => void) => () => void} on
 * @property {(event: string, fn: (e: PlayerEvent) => void) => void} off
 * @property {() => void} destroy
 */

export const EVENTS = Object.freeze(['play', 'pause', 'seek', 'frame', 'ended', 'loop', 'error', 'backend']);
const AUTOPLAY = [true, false, 'force'];
export const BACKENDS = Object.freeze(['auto', 'webgl2', 'canvas2d']);

/**
 * The player of the header.
 * @param {Element | string} target a <canvas>, another element, or a CSS selector of one
 * @param {object | string | URL} source a document, its JSON text, or a URL to fetch it from
 * @param {PlayerOptions} [options]
 * @returns {Player}
 */
export function createPlayer(target, source, options = {}) {
  const el = typeof target === 'string' ? globalThis.document?.querySelector(target) : target;
  if (!el || typeof el.ownerDocument !== 'object') throw new TypeError(`createPlayer: no element ${typeof target === 'string' ? `matches "${target}"` : 'given'}`);
  checkOptions(options ?? {});
  const win = el.ownerDocument.defaultView, listeners = new Map(EVENTS.map((e) => [e, new Set()]));
  let queue = [], player = null, gone = false; // events raised while createPlayer runs come in a microtask
  function dispatch(e) {
    if (gone) return;
    for (const fn of [...listeners.get(e.type)]) {
      try { fn(e); } catch (err) { if (typeof win.reportError === 'function') win.reportError(err); else setTimeout(() => { throw err; }); }
    }
  }
  player = startPlayer(el, source, options, el.localName === 'canvas' ? canvasTarget : elementTarget, (type, fields) => {
    const e = { type, ...fields, player };
    if (queue) queue.push(e); else dispatch(e);
  });
  queueMicrotask(() => { const q = queue; queue = null; for (const e of q) dispatch(e); });
  const destroy = player.destroy;
  return Object.assign(player, {
    on(type, fn) {
      if (!listeners.has(type)) throw new TypeError(`unknown event "${type}" (expected ${EVENTS.join(', ')})`);
      if (typeof fn !== 'function') throw new TypeError('on(event, fn): fn must be a function');
      listeners.get(type).add(fn);
      return () => listeners.get(type).delete(fn);
    },
    off(type, fn) { listeners.get(type)?.delete(fn); },
    destroy() { gone = true; destroy(); for (const set of listeners.values()) set.clear(); },
  });
}

/**
 * createPlayer's work, on options already checked, with the kind of target given (elementTarget
 * or canvasTarget) and the
 * events sent to send(type, { time, frame, ...extra }) as they happen, synchronously (the first
 * ones before startPlayer returns), none after destroy(). The <spline-player> element
 * starts its player this way, so that a bundle of the element alone leaves the canvas target
 * and the listener lists out.
 * @param {Element} el
 * @param {object | string | URL} source
 * @param {PlayerOptions} options
 * @param {Function} makeTarget elementTarget or canvasTarget (player-targets.js)
 * @param {(type: string, fields: object) => void} send
 * @returns {Omit<Player, 'on' | 'off'>} createPlayer adds on() and off()
 */
export function startPlayer(el, source, options, makeTarget, send) {
  const {
    autoplay = true, loop: loopOption, speed: speedOption = 1, backend: backendOption = 'auto',
    fit = 'contain', background: backgroundOption,
  } = options ?? {};

  const page = el.ownerDocument, win = page.defaultView;
  // A URL is fetched before anything else is set up: the request is the longest wait of a first frame.
  const isUrl = source instanceof URL || (typeof source === 'string' && !/^\s*[{[]/.test(source));
  const url = isUrl ? new URL(String(source), page.baseURI).href : null;
  const fetched = url ? win.fetch(url) : null;
  fetched?.catch(() => {}); // handled below, once the player exists
  let doc = null, error = null, destroyed = false;
  let playing = false, position = 0, time = 0, speed = speedOption, loop = loopOption;
  let start = null; // while playing: { clock: rAF timestamp (ms) or null until the next frame, position }
  let raf = 0, dirty = false, pendingSeek = null, wantPlay = false;
  let box = { width: 0, height: 0, left: 0, top: 0 }, dpr = win.devicePixelRatio || 1, view = [1, 0, 0, 1, 0, 0];
  const emit = (type, extra) => {
    if (!destroyed) send(type, { time: time < 0 ? 0 : time, frame: doc ? Math.round(time * doc.animation.fps) : 0, ...extra });
  };

  // --- the drawing surface --------------------------------------------------------------------
  const target = makeTarget(el, { win, page, backend: backendOption, swapped: (e) => {
    target.invalidate(); layout(); render(true); emit('backend', { backend: e.backend, reason: e.reason });
  } });
  const surface = target.surface;

  // --- size -----------------------------------------------------------------------------------
  function measure() {
    const cs = win.getComputedStyle(el);
    const px = (v) => parseFloat(v) || 0;
    const left = px(cs.paddingLeft), top = px(cs.paddingTop);
    const width = Math.max(0, el.clientWidth - left - px(cs.paddingRight));
    const height = Math.max(0, el.clientHeight - top - px(cs.paddingBottom));
    return { width, height, left, top };
  }

  // Where the scene goes (the target resizes its canvas only when its device pixels change).
  function layout() {
    if (!doc) return;
    view = target.layout(fitScene(doc.scene.width, doc.scene.height, box.width, box.height, fit), box, dpr);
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
  const observer = new win.ResizeObserver(onResize);
  observer.observe(el);
  let dprQuery = null;
  const onDpr = () => { watchDpr(); onResize(); };
  function watchDpr() {
    dprQuery?.removeEventListener('change', onDpr);
    dprQuery = win.matchMedia?.(`(resolution: ${win.devicePixelRatio || 1}dppx)`) ?? null;
    dprQuery?.addEventListener('change', onDpr);
  }
  watchDpr();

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
    if (surface.draw(frameOf(doc, poseAt(doc, time), view, { background: backgroundOf() }))) emit('frame');
  }

  /** Transparent, nothing drawn (after an error, and when a canvas target is given back). */
  function clear() {
    box = measure(); dpr = win.devicePixelRatio || 1;
    if (target.clear(box, dpr)) surface.draw({ view: [1, 0, 0, 1, 0, 0], background: null, items: [] });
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
    target.failed(error);
    clear();
    emit('error', { error, message: error.message });
  }

  function accept(d) {
    if (destroyed) return;
    doc = d;
    if (loop === undefined) loop = doc.animation.loop !== false;
    target.accept(doc, box);
    box = measure(); dpr = win.devicePixelRatio || 1; target.invalidate();
    layout();
    time = -1; // so that setPosition marks the first frame to draw
    setPosition(pendingSeek === null ? 0 : Math.max(0, Math.min(duration(), pendingSeek)));
    pendingSeek = null;
    render(true);
    const reduced = !!win.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (wantPlay || autoplay === 'force' || (autoplay === true && !reduced)) play();
    wantPlay = false;
  }

  // A document with parts of the format the player's own file leaves out (shape keys, path
  // tracks: dist/spline-player-parts.min.js) is refused with kind 'parts' (shape keys) until that
  // file is loaded, then read again, or waits for it before it is drawn (a path track); every
  // other document is drawn at once.
  function read(source) {
    let doc;
    try {
      doc = restore(source);
    } catch (err) {
      if (err?.kind !== 'parts') throw err;
      return loadParts().then(() => accept(restore(source)));
    }
    // A path track or a trim is read without the parts but drawn with them (the arc-length measure, the trims).
    return needsParts(doc) && !partsReady() ? loadParts().then(() => accept(doc)) : accept(doc);
  }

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
    destroy() {
      if (destroyed) return;
      destroyed = true; playing = false; start = null; // no more events, not even 'pause'
      if (raf) win.cancelAnimationFrame(raf);
      observer.disconnect();
      dprQuery?.removeEventListener('change', onDpr);
      page.removeEventListener('visibilitychange', onVisibility);
      if (target.canvas) clear();
      target.dispose();
    },
  };
  let settle;
  const ready = new Promise((ok, no) => { settle = { ok, no }; });
  ready.catch(() => {}); // handled: the 'error' event is the main report; awaiting `ready` still throws
  if (url) {
    fetched.then(async (res) => {
      if (!res.ok) throw new Error(`Could not load ${url}: the server answered ${res.status}`);
      return res.text();
    }, (err) => { throw new Error(`Could not load ${url}: ${err.message}`); })
      .then(read)
      .then(() => surface.ready, (err) => { fail(err); throw error; })
      .then(() => settle.ok(player), () => settle.no(error));
  } else {
    let reading;
    try { reading = read(source); } catch (err) { fail(err); settle.no(error); return player; }
    Promise.resolve(reading)
      .then(() => surface.ready, (err) => { fail(err); throw error; })
      .then(() => settle.ok(player), () => settle.no(error));
  }

  return player;
}

/**
 * The options createPlayer takes, each checked with a message (startPlayer trusts its caller).
 * @param {PlayerOptions} options
 */
function checkOptions({ autoplay = true, loop, speed = 1, backend = 'auto', fit = 'contain', background }) {
  if (!AUTOPLAY.includes(autoplay)) throw new TypeError(`autoplay must be true, false or 'force'; got ${JSON.stringify(autoplay)}`);
  if (!FITS.includes(fit)) throw new TypeError(`fit must be 'contain', 'cover' or 'none'; got ${JSON.stringify(fit)}`);
  if (!BACKENDS.includes(backend)) throw new TypeError(`backend must be 'auto', 'webgl2' or 'canvas2d'; got ${JSON.stringify(backend)}`);
  if (loop !== undefined && typeof loop !== 'boolean') throw new TypeError('loop must be a boolean');
  checkSpeed(speed);
  if (background !== undefined && background !== null && background !== 'none' && !parseColor(background)) {
    throw new TypeError(`background must be a hex colour (#rgb, #rrggbb, ...), 'none' or null; got ${JSON.stringify(background)}`);
  }
}

function checkSpeed(v) {
  if (typeof v !== 'number' || !(v > 0) || !Number.isFinite(v)) throw new RangeError(`speed must be a finite number above 0; got ${String(v)}`);
}
