// <spline-player>: the player (player.js) as a custom element, with an API a lottie-web user
// knows (play, pause, stop, goToAndStop(frame), goToAndPlay, setSpeed, loop, totalFrames,
// currentFrame, addEventListener('complete')).
//
//   <spline-player src="fish.json" autoplay loop controls></spline-player>
//
// Attributes: src (a URL; or a child <script type="application/json"> holding the document),
//   autoplay (present: play when loaded, unless the visitor asks for reduced motion; "force":
//   even then), loop (absent: the document's own setting; "false": no; else yes), speed,
//   controls (a bar: Play/Pause, a Time slider in frames, the time), renderer ("auto", "webgl2",
//   "canvas2d"), fit ("contain", "cover", "none"), background (a hex colour or "none").
// Events (CustomEvent, detail { frame, time }, not bubbling): load (the document is read and its
//   first frame drawn), frame (every frame drawn), play, pause, loop (the end was passed while
//   looping), complete (a play that does not loop reached its end), error (detail.message:
//   restore()'s message, or why the file could not be fetched).
// Size: CSS. The element is a block with the scene's aspect ratio (16 / 9 until it is read) that
//   page styles override; the scene fits inside (fit), crisp at any devicePixelRatio.
// It stops drawing and holds its time while it is off screen (IntersectionObserver) or the tab
//   is hidden, and goes on from there when it is seen again; play/pause events are not raised
//   for that, and isPaused stays as it was (as a browser does with an autoplaying muted video).
import { startPlayer, BACKENDS } from './player.js';
import { FITS } from './player-fit.js';
import { parseColor } from './render/color.js';
import { loadExtras } from './player-chunks.js';
import { elementTarget } from './player-targets.js';
import { frameCount } from './clock.js';

// So that node can import this module (the class is only constructed in a browser, as an HTMLElement).
const Base = /** @type {typeof HTMLElement} */ (globalThis.HTMLElement ?? class {});

const STYLE = ':host{display:block;position:relative;aspect-ratio:16/9;overflow:hidden}:host([hidden]){display:none}#s{position:absolute;inset:0}';

export class SplinePlayerElement extends Base {
  static observedAttributes = ['src', 'loop', 'speed', 'controls', 'renderer', 'fit', 'background'];
  #player = null; #ui = null; #bar = null; #told = null; #held = false; #away = false; #given = null; #unwatch = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    root.innerHTML = `<style>${STYLE}</style><style></style><div id="s" part="stage"></div>`;
    const $ = (s) => root.querySelector(s);
    this.#ui = { root, aspect: $('style+style'), stage: $('#s') };
  }

  connectedCallback() {
    // Unseen until the watcher says otherwise: an autoplay below the fold never starts there.
    // (Without the extras file, only a hidden tab holds it.)
    this.#away = true;
    loadExtras().then((m) => {
      if (this.isConnected && !this.#unwatch) this.#unwatch = m.watchSight(this, (seen) => { this.#away = !seen; this.#hold(); });
    }, () => { this.#away = document.visibilityState === 'hidden'; this.#hold(); });
    if (this.#player) return;
    // Parsed from the page's HTML, the element is connected before its children (an inline
    // document) are: look again once the page is parsed.
    if (this.#sourceOf() === null && document.readyState === 'loading') {
      document.addEventListener('DOMContentLoaded', () => { if (this.isConnected && !this.#player) this.#open(); }, { once: true });
    } else this.#open();
  }

  disconnectedCallback() {
    this.#unwatch?.();
    this.#unwatch = null;
    // Moved within the page (out and back in one task): keep playing as it was.
    queueMicrotask(() => { if (!this.isConnected) this.#close(); });
  }

  attributeChangedCallback(name, before, now) {
    if (before === now) return;
    if (name === 'controls') this.#show();
    else if (name === 'loop') { if (this.#player?.document) this.#player.loop = this.loop; }
    else if (name === 'speed') { if (this.#player) this.#player.speed = this.speed; }
    else {
      if (name === 'src') this.#given = null; // the attribute wins over an earlier load(source)
      // A new source or renderer: read again (a src set on a connected element without one loads it).
      if (this.isConnected && (this.#player || name === 'src')) this.#open();
    }
  }

  /**
   * Play a document: an object, its JSON text or a URL. Resolves when it is shown (rejects with its error).
   * @param {object | string | URL} source
   * @returns {Promise<void>}
   */
  load(source) {
    this.#given = source;
    this.#open();
    return this.#player.ready.then(() => undefined);
  }

  #sourceOf() {
    if (this.#given !== null) return this.#given;
    const src = this.getAttribute('src');
    if (src !== null) return src;
    const inline = this.querySelector('script[type="application/json"]');
    return inline ? inline.textContent : null;
  }

  #open(source = this.#sourceOf()) {
    this.#close();
    if (source === null || source === undefined) return;
    const autoplay = this.getAttribute('autoplay') === 'force' ? 'force' : this.hasAttribute('autoplay');
    const loop = this.getAttribute('loop');
    // The player's events as the element's (a microtask later when raised while it starts).
    const on = (type, x) => {
      if (p !== this.#player) return;
      // A play that starts where nobody sees it (autoplay below the fold) waits to be seen.
      // (It is playing as far as the page knows: 'play' is said, the pause is not.)
      if (type === 'play' && !this.#held && this.#away) { this.#held = true; p.pause(); this.#show(); this.#fire('play', x); return; }
      if (type === 'error') this.#say(x.message);
      this.#show();
      if (type !== 'seek' && type !== 'backend' && !(this.#held && (type === 'play' || type === 'pause'))) this.#fire(type === 'ended' ? 'complete' : type, x);
    };
    // An attribute's value the player does not know means its default, as HTML's enumerated
    // attributes do (renderer="fast" is "auto", a background that is not a colour the scene's).
    const pick = (name, values) => (values.includes(this.getAttribute(name)) ? this.getAttribute(name) : values[0]);
    const background = this.getAttribute('background');
    const p = this.#player = startPlayer(this.#ui.stage, source, {
      autoplay, backend: pick('renderer', BACKENDS), fit: pick('fit', FITS), speed: this.speed,
      ...(loop === null ? {} : { loop: loop !== 'false' }),
      ...(background === 'none' || parseColor(background) ? { background } : {}),
    }, elementTarget, (type, x) => (this.#player ? on(type, x) : queueMicrotask(() => on(type, x))));
    p.ready.then(() => {
      if (p !== this.#player) return;
      const { width, height } = p.document.scene;
      this.#ui.aspect.textContent = `:host{aspect-ratio:${width}/${height}}`;
      this.#hold();
      this.#show();
      this.#fire('load', { time: p.time, frame: p.frame });
    }, () => {});
  }

  // The message of an error, over the animation (player-controls.js draws it: an error is rare).
  #say(message) {
    if (message || this.#told) this.#told = loadExtras().then((m) => m.showError(this.#ui.root, message), () => null);
  }

  #fire(type, detail) { this.dispatchEvent(new CustomEvent(type, { detail })); }

  #close() {
    this.#player?.destroy();
    this.#player = null; this.#held = false;
    this.#say('');
    this.#show();
  }

  // Off screen or in a hidden tab: pause without telling, and play on when seen again.
  #hold() {
    const p = this.#player, away = this.#away;
    if (!p?.document) return;
    if (away && p.playing) { this.#held = true; p.pause(); }
    else if (!away && this.#held) { p.play(); this.#held = false; }
  }

  // The control bar follows the player (loaded the first time the element has `controls`).
  #show() {
    const shown = this.hasAttribute('controls');
    if (this.#bar) this.#bar.then((bar) => bar?.update(shown));
    else if (shown) {
      this.#bar = loadExtras().then((m) => m.mountControls(this, this.#ui.root), () => null);
      this.#show();
    }
  }

  // --- the lottie-web-like API ------------------------------------------------------------------
  /** @returns {void} */
  play() {
    if (!this.#player) return;
    if (this.#away) { if (this.#player.document) { this.#held = true; this.#show(); } else this.#player.play(); return; }
    this.#player.play();
  }
  /** @returns {void} */
  pause() { this.#held = false; this.#player?.pause(); this.#show(); }
  /** @returns {void} */
  togglePause() { if (this.isPaused) this.play(); else this.pause(); }
  /** Pause on the first frame. @returns {void} */
  stop() { this.goToAndStop(0); }
  /**
   * Show frame `value` (isFrame false: `value` milliseconds, as lottie-web's default) and pause.
   * @param {number} value
   * @param {boolean} [isFrame]
   * @returns {void}
   */
  goToAndStop(value, isFrame = true) { this.#goTo(value, isFrame, false); }
  /**
   * Seek as goToAndStop, then play from there.
   * @param {number} value
   * @param {boolean} [isFrame]
   * @returns {void}
   */
  goToAndPlay(value, isFrame = true) { this.#goTo(value, isFrame, true); }
  #goTo(value, isFrame, play) {
    const p = this.#player;
    if (!p?.document) { p?.ready.then(() => this.#goTo(value, isFrame, play), () => {}); return; }
    this.pause();
    p.seek(isFrame ? value / p.fps : value / 1000); // seek() refuses what is not a finite number
    if (play) this.play();
    this.#show();
  }
  /**
   * @param {number} speed
   * @returns {void}
   */
  setSpeed(speed) { this.speed = speed; }
  /**
   * @param {boolean} loop
   * @returns {void}
   */
  setLoop(loop) { this.loop = loop; }
  /** Stop and take the element out of the page (lottie-web's destroy()). @returns {void} */
  destroy() { this.remove(); }

  /** @type {boolean} */
  get loop() { const v = this.getAttribute('loop'); return v === null ? (this.#player?.loop ?? true) : v !== 'false'; }
  set loop(v) { this.setAttribute('loop', v ? '' : 'false'); }
  /** @type {number} */
  get speed() { const v = Number(this.getAttribute('speed') ?? 1); return v > 0 && Number.isFinite(v) ? v : 1; }
  set speed(v) {
    if (this.#player) this.#player.speed = v; // which refuses what is not a speed, with a RangeError
    this.setAttribute('speed', String(v));
  }
  /** @type {string} */
  get src() { return this.getAttribute('src') ?? ''; }
  set src(v) { this.setAttribute('src', v); }
  /** The time of the frame shown, in seconds (a whole frame: frame / fps); setting it seeks. @type {number} */
  get currentTime() { return this.#player?.time ?? 0; }
  set currentTime(s) {
    this.#player?.seek(s); // before the document is read: once it is
    this.#show();
  }
  /** The frame shown: 0 .. totalFrames - 1. @type {number} */
  get currentFrame() { return this.#player?.document ? this.#player.frame : 0; }
  /** Frames 0 .. duration x fps: one more than lottie-web counts, as the last is the end itself. @type {number} */
  get totalFrames() { const p = this.#player; return p?.document ? frameCount(p.duration, p.fps) : 0; }
  /** Seconds. @type {number} */
  get duration() { return this.#player?.duration ?? 0; }
  /** @type {number} */
  get frameRate() { return this.#player?.fps ?? 0; }
  /** @type {boolean} */
  get isPaused() { return !(this.#player?.playing || this.#held); }
  /** @type {boolean} */
  get isLoaded() { return !!this.#player?.document; }
  /** The document as restore() read it (null until it is loaded). @type {import('../doc/types.js').SplineDocument | null} */
  get animationData() { return this.#player?.document ?? null; }
  /** The player underneath (player.js): readPixels, backend, canvas, on(...). @type {import('./player.js').Player | null} */
  get player() { return this.#player; }
}
