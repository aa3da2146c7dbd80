// The player's clock and its hold on the page (src/anim/player.js startPlayer), driven by a fake
// page: animation frames are called by the test with the timestamps it chooses, and the page, the
// resolution media query and the resize observer count what is listening to them. The browser
// tests (tests/e2e/player*.test.js) show the same player drawing in Chromium; these pin what a
// page embedding it relies on: a document's loop setting, and a destroy() that lets go of the page.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { startPlayer } from '../../../src/anim/player.js';

/** An element in a fake page; `page.frame(ms)` runs the pending animation frame at that time. */
function fakePage() {
  const listeners = (set = new Map()) => ({
    set,
    addEventListener(type, fn) { if (!set.has(type)) set.set(type, new Set()); set.get(type).add(fn); },
    removeEventListener(type, fn) { set.get(type)?.delete(fn); },
    count() { let n = 0; for (const s of set.values()) n += s.size; return n; },
    fire(type) { for (const fn of [...(set.get(type) ?? [])]) fn({ type }); },
  });
  const queries = [], observers = [];
  let frames = new Map(), nextId = 1;
  const win = {
    devicePixelRatio: 1,
    getComputedStyle: () => ({ paddingLeft: '0px', paddingTop: '0px', paddingRight: '0px', paddingBottom: '0px', position: 'relative' }),
    ResizeObserver: class {
      constructor(fn) { this.fn = fn; this.observed = []; observers.push(this); }
      observe(el) { this.observed.push(el); }
      disconnect() { this.observed = []; }
    },
    matchMedia(query) { const q = { query, matches: false, ...listeners() }; queries.push(q); return q; },
    requestAnimationFrame(fn) { const id = nextId++; frames.set(id, fn); return id; },
    cancelAnimationFrame(id) { frames.delete(id); },
    fetch: () => Promise.reject(new Error('no network here')),
  };
  const page = { defaultView: win, baseURI: 'http://127.0.0.1/', visibilityState: 'visible', ...listeners() };
  const el = { ownerDocument: page, clientWidth: 320, clientHeight: 180, style: {}, localName: 'div' };
  page.win = win;
  page.queries = queries;
  page.observers = observers;
  page.pendingFrames = () => frames.size;
  page.frame = (ms) => { const due = frames; frames = new Map(); for (const fn of due.values()) fn(ms); };
  return { page, el };
}

/** A target that draws nothing but says it drew, and records being disposed. */
function fakeTarget() {
  const made = { disposed: false };
  const makeTarget = () => Object.assign(made, {
    surface: { draw: () => true, ready: Promise.resolve(), readPixels: () => new Uint8ClampedArray(4), canvas: null, backend: 'canvas2d' },
    canvas: false,
    layout: () => [1, 0, 0, 1, 0, 0],
    invalidate() {}, clear: () => false, accept() {}, failed() {},
    dispose() { made.disposed = true; },
  });
  return { made, makeTarget };
}

const documentOf = (loop) => ({
  format: 'spline-studio', version: 2, curves: [], scene: { nodes: [] },
  animation: { duration: 1, fps: 10, loop, tracks: [] },
});

function start(doc, options = {}) {
  const { page, el } = fakePage(), { made, makeTarget } = fakeTarget(), events = [];
  const player = startPlayer(el, doc, options, makeTarget, (type, e) => events.push({ type, ...e }));
  return { player, page, made, events, types: () => events.map((e) => e.type) };
}

describe('player: the document\'s loop setting', () => {
  test('a document saved with loop off plays once to its end and stops there', () => {
    const { player, page, types } = start(documentOf(false));
    assert.equal(player.loop, false);
    assert.equal(player.playing, true, 'autoplay');
    page.frame(1000); // the first frame anchors the clock
    page.frame(1600); // 0.6 s in
    assert.equal(player.time, 0.6);
    page.frame(2500); // 1.5 s in: past the end
    assert.equal(player.playing, false);
    assert.equal(player.time, 1);
    assert.deepEqual(types().slice(-2), ['pause', 'ended']);
    assert.ok(!types().includes('loop'));
    assert.equal(page.pendingFrames(), 0, 'no frame asked for after the end');
  });

  test('a document saved with loop on wraps at its end and plays on', () => {
    const { player, page, events } = start(documentOf(true));
    assert.equal(player.loop, true);
    page.frame(1000);
    page.frame(2500);
    assert.equal(player.playing, true);
    assert.equal(player.time, 0.5);
    assert.deepEqual(events.filter((e) => e.type === 'loop').map((e) => e.count), [1]);
  });

  test('the loop option overrides the document\'s setting', () => {
    const { player, page, types } = start(documentOf(true), { loop: false });
    assert.equal(player.loop, false);
    page.frame(0);
    page.frame(3000);
    assert.deepEqual(types().slice(-2), ['pause', 'ended']);
  });
});

describe('player: destroy() lets go of the page', () => {
  test('every listener the player added is removed, and no frame is left asked for', () => {
    const { player, page, made } = start(documentOf(true));
    page.frame(0);
    const [query] = page.queries.filter((q) => q.query.startsWith('(resolution'));
    const [observer] = page.observers;
    assert.equal(page.count(), 1, 'visibilitychange while playing');
    assert.equal(query.count(), 1, 'the resolution query while playing');
    assert.equal(observer.observed.length, 1, 'the element observed while playing');
    assert.equal(page.pendingFrames(), 1);
    player.destroy();
    assert.equal(page.count(), 0, 'the page\'s visibilitychange listener removed');
    assert.equal(query.count(), 0, 'the resolution query\'s change listener removed');
    assert.equal(observer.observed.length, 0, 'the resize observer disconnected');
    assert.equal(page.pendingFrames(), 0, 'the pending animation frame cancelled');
    assert.ok(made.disposed, 'the target gave its canvas and styles back');
    assert.equal(player.playing, false);
  });

  test('a page coming back into view after destroy() asks for no frame', () => {
    const { player, page, events } = start(documentOf(true));
    player.destroy();
    const sent = events.length;
    page.visibilityState = 'hidden';
    page.fire('visibilitychange');
    page.visibilityState = 'visible';
    page.fire('visibilitychange');
    assert.equal(page.pendingFrames(), 0);
    assert.equal(events.length, sent, 'no event after destroy()');
  });
});
