// The standalone player (src/anim/player.js) in Chromium, through its example page
// (examples/player.html, served from the checkout): it plays the koi, the Pause button and the Time
// slider work; on a clock we drive (requestAnimationFrame replaced in the page) play, pause,
// seek, speed, loop and ended fire in order with frame-quantised times; a bad document raises
// 'error' with restore()'s message and draws nothing; the picture changes over time and equals,
// pixel for pixel within antialiasing, the app's frame at the same time (the pose read from
// window.app in another page, drawn by frameOf + createBackend); hidden pages draw nothing;
// reduced motion starts paused; the canvas follows devicePixelRatio and the element's size.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup } from './harness.js';

let env, fishJson;
const contexts = [];
before(async () => {
  env = await setup();
  fishJson = await readFile(new URL('../../examples/fish.json', import.meta.url), 'utf8');
});
after(async () => { for (const c of contexts) await c.close().catch(() => {}); await env?.close(); });

/** A page of its own context (no window.app to wait for); errors recorded into page.errors. */
async function openPage(path = 'examples/player.html', { viewport = { width: 1000, height: 760 }, deviceScaleFactor = 1, reducedMotion, init } = {}) {
  const ctx = await env.browser.newContext({ viewport, deviceScaleFactor, ...(reducedMotion ? { reducedMotion } : {}) });
  contexts.push(ctx);
  const page = await ctx.newPage();
  page.errors = [];
  page.on('console', (m) => { if (m.type() === 'error') page.errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => page.errors.push(`pageerror: ${e.message}`));
  if (init) await page.addInitScript(init);
  await page.goto(env.url + path);
  return page;
}

const ready = (page) => page.waitForFunction(() => window.player && (window.player.document || window.player.error), null, { polling: 50 });
// Wait for `n` animation frames of the page: time for any frame-driven work to show, not a fixed sleep.
const frames = (page, n) => page.evaluate((n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);


// requestAnimationFrame under the test's control: window.__step(ms) runs the queued callbacks
// with that timestamp; document.visibilityState follows window.__hidden.
/* global __step, __pending, __setHidden -- the page's globals that FAKE_CLOCK defines */
const FAKE_CLOCK = () => {
  let queue = [], id = 0;
  window.requestAnimationFrame = (fn) => { queue.push([++id, fn]); return id; };
  window.cancelAnimationFrame = (k) => { queue = queue.filter((q) => q[0] !== k); };
  window.__pending = () => queue.length;
  window.__step = (ts) => { const q = queue; queue = []; for (const [, fn] of q) fn(ts); };
  window.__hidden = false;
  Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => (window.__hidden ? 'hidden' : 'visible') });
  window.__setHidden = (h) => { window.__hidden = h; document.dispatchEvent(new Event('visibilitychange')); };
};

/** In the page: share of pixels (of two RGBA arrays) differing by more than tol in a channel. */
const DIFF = `(a, b, tol) => { let bad = 0, worst = 0;
  for (let i = 0; i < a.length; i += 4) { let d = 0; for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(a[i + k] - b[i + k]));
    worst = Math.max(worst, d); if (d > tol) bad++; }
  return { share: bad / (a.length / 4), worst }; }`;

test('examples/player.html plays the koi; Pause stops it, the Time slider seeks, the picture changes', async () => {
  const page = await openPage();
  await ready(page);
  assert.equal(await page.evaluate(() => window.player.error), null);
  await page.waitForFunction(() => window.player.time > 0.3);
  assert.equal(await page.evaluate(() => window.player.playing), true, 'it plays when opened');
  assert.equal(await page.evaluate(() => window.player.duration), 6);
  // The controls: one button, Play / Pause.
  await page.getByRole('button', { name: 'Pause' }).click();
  const t1 = await page.evaluate(() => window.player.time);
  await frames(page, 20); // a playing player would have moved on in these frames
  assert.equal(await page.evaluate(() => window.player.time), t1, 'paused: time stands');
  assert.equal(await page.evaluate(() => window.player.playing), false);
  await page.getByRole('button', { name: 'Play' }).waitFor();
  // The slider seeks (a frame: floor(t * fps) / fps) and the readout follows.
  const slider = page.getByRole('slider', { name: 'Time' });
  await slider.fill('2.51');
  await page.waitForFunction(() => window.player.time === 75 / 30);
  assert.match(await page.locator('#readout').textContent(), /^2\.50 \/ 6\.00 s$/);
  const a = await page.evaluate(() => { const c = window.player.canvas; return Array.from(window.player.readPixels(0, 0, c.width, c.height)); });
  await slider.fill('4');
  await page.waitForFunction(() => Math.abs(window.player.time - 4) < 0.034); // the slider's step may round 4 down a frame
  const share = await page.evaluate(([before, diff]) => {
    const c = window.player.canvas, now = window.player.readPixels(0, 0, c.width, c.height);
    return (0, eval)(diff)(before, now, 8).share;
  }, [a, DIFF]);
  assert.ok(share > 0.005, `the picture moves between 2.5 s and 4 s (${(share * 100).toFixed(2)}% of pixels differ)`);
  assert.ok(share < 0.5, 'and the pond stays (not a broken frame)');
  // Loop and speed controls reach the player.
  await page.getByLabel('Loop').uncheck();
  assert.equal(await page.evaluate(() => window.player.loop), false);
  await page.getByLabel('Speed').selectOption('2');
  assert.equal(await page.evaluate(() => window.player.speed), 2);
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction(() => !window.player.playing);
  assert.equal(await page.evaluate(() => window.player.time), 6, 'not looping: stops on the last frame');
  await page.getByRole('button', { name: 'Play' }).waitFor();
  assert.deepEqual(page.errors, []);
});

test('the frame drawn equals the app\'s frame at the same time (pose from window.app, frameOf + createBackend)', async () => {
  const page = await openPage();
  await ready(page);
  await page.waitForFunction(() => window.player.time > 0.5);
  await page.evaluate(() => window.player.pause());
  const times = [await page.evaluate(() => window.player.time), 2.5, 5.9];
  const app = await env.open();
  await app.evaluate((json) => { window.app.loadDocument(JSON.parse(json)); window.app.pause(); }, fishJson);
  for (const t of times) {
    const pose = await app.evaluate((s) => { window.app.setTime(s); return window.app.getPose(); }, t);
    const r = await page.evaluate(async ([s, p, diff]) => {
      const player = window.player;
      player.seek(s);
      const { frameOf } = await import('/src/anim/frame.js');
      const { createBackend } = await import('/src/anim/render/index.js');
      const pc = player.canvas, w = parseFloat(pc.style.width), h = parseFloat(pc.style.height);
      const c = document.createElement('canvas'), b = createBackend(player.backend, c);
      b.resize(w, h, devicePixelRatio);
      const k = w / player.document.scene.width; // the card is 16:9 like the scene: no bars
      b.draw(frameOf(player.document, p, [k, 0, 0, k, 0, 0], { background: player.document.scene.background }));
      const ours = player.readPixels(0, 0, pc.width, pc.height), ref = b.readPixels(0, 0, c.width, c.height);
      b.dispose();
      return { time: player.time, size: [pc.width, pc.height, c.width, c.height], ...(0, eval)(diff)(ours, ref, 24) };
    }, [t, pose, DIFF]);
    assert.equal(r.time, t, 'the player shows the frame of that time');
    assert.deepEqual(r.size.slice(0, 2), r.size.slice(2));
    assert.ok(r.share < 0.002, `at ${t} s: ${(r.share * 100).toFixed(3)}% of pixels differ by more than 24/255 from the app's frame (worst ${r.worst})`);
  }
  assert.deepEqual(page.errors, []);
  assert.deepEqual(app.errors, []);
});

test('on a clock we drive: events in order, frame-quantised times, speed, loop, ended, hidden page', async () => {
  const page = await openPage('examples/player.html', { init: FAKE_CLOCK });
  await ready(page);
  const log = await page.evaluate(async (json) => {
    window.player.destroy();
    const { createPlayer, EVENTS } = await import('/src/anim/player.js');
    const div = Object.assign(document.createElement('div'), { style: 'width: 640px; height: 360px' });
    document.body.prepend(div);
    const out = [], p = createPlayer(div, JSON.parse(json), { autoplay: false });
    const mark = (what) => out.push(what);
    for (const e of EVENTS) p.on(e, (ev) => out.push(`${e}${e === 'loop' ? ` x${ev.count}` : ''} ${ev.frame}`));
    await Promise.resolve();
    mark('created');
    p.play(); __step(1000); __step(1500); // first frame starts the clock; 0.5 s later: frame 15
    p.speed = 2; __step(2000); __step(2250); // from 0.5 s at 2x: 1.0 s
    p.pause(); mark(`pending ${__pending()}`); __step(5000);
    p.seek(5.9);
    p.play(); __step(6000); __step(6100); // 5.9 + 0.2 = 6.1: wraps to 0.1 s (frame 3)
    p.loop = false;
    p.seek(5.5); __step(7000); __step(7300); // 5.5 + 0.6: the end, not looping
    mark(`playing ${p.playing} time ${p.time} pending ${__pending()}`);
    p.play(); // from the start again
    p.speed = 1;
    __step(8000);
    const t0 = out.length;
    for (let k = 1; k <= 60; k++) __step(8000 + (k * 1000) / 60); // one second at 60 Hz: 30 frames of 30 fps
    const frames = out.splice(t0);
    mark(`one second at 60 Hz: ${frames.length} frames, last ${frames.at(-1)}`);
    __setHidden(true);
    for (let k = 61; k <= 90; k++) __step(8000 + (k * 1000) / 60);
    mark(`hidden: pending ${__pending()}`);
    __setHidden(false); __step(10000);
    p.pause();
    window.__p = p;
    return out;
  }, fishJson);
  assert.deepEqual(log.slice(0, 22), [
    'frame 0', 'created',
    'play 0', 'frame 15',
    'frame 30', 'pause 30', 'pending 0',
    'seek 177', 'frame 177',
    'play 177', 'loop x1 3', 'frame 3',
    'seek 165', 'frame 165', 'frame 180', 'pause 180', 'ended 180', 'playing false time 6 pending 0',
    'play 0', 'frame 0',
    'one second at 60 Hz: 30 frames, last frame 30',
    'hidden: pending 0',
  ]);
  assert.deepEqual(log.slice(22), ['frame 60', 'pause 60'], 'visible again: the frame of the clock\'s time (2 s after 8 s), drawn once');
  assert.equal(await page.evaluate(() => window.__p.time), 2);
  // Bad calls say what is wrong.
  const errs = await page.evaluate(() => ['speed', 'seek', 'on'].map((k) => {
    try { if (k === 'speed') window.__p.speed = 0; else if (k === 'seek') window.__p.seek('1'); else window.__p.on('tick', () => {}); } catch (e) { return `${e.name}: ${e.message}`; }
    return 'no error';
  }));
  assert.deepEqual(errs, [
    'RangeError: speed must be a finite number above 0; got 0',
    'TypeError: seek: expected a finite number of seconds, got 1',
    'TypeError: unknown event "tick" (expected play, pause, seek, frame, ended, loop, error, backend)',
  ]);
  assert.deepEqual(page.errors, []);
});

test('a bad document raises error with restore()\'s message and draws nothing', async () => {
  const bad = JSON.parse(fishJson);
  bad.animation.tracks[0].node = 'ghost';
  const ctx = await env.browser.newContext({ viewport: { width: 1000, height: 760 } });
  contexts.push(ctx);
  const page = await ctx.newPage();
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(`pageerror: ${e.message}`));
  await page.route('**/examples/bad.json', (route) => route.fulfill({ body: JSON.stringify(bad), contentType: 'application/json' }));
  await page.goto(env.url + 'examples/player.html?src=bad.json');
  await ready(page);
  await page.getByRole('alert').filter({ hasText: 'could not' }).waitFor();
  assert.equal(await page.getByRole('alert').textContent(), 'The animation could not be played: animation.tracks[0].node: unknown node "ghost"');
  assert.equal(await page.evaluate(() => window.player.error.message), 'animation.tracks[0].node: unknown node "ghost"');
  assert.equal(await page.getByRole('button', { name: 'Play' }).isDisabled(), true);
  assert.equal(await page.getByRole('slider', { name: 'Time' }).isDisabled(), true);
  // Nothing drawn: the player's box shows only the page (its canvas is empty and has no area).
  const shown = await page.evaluate(() => {
    const c = window.player.canvas, px = window.player.readPixels(0, 0, c.width, c.height);
    let ink = 0;
    for (let i = 3; i < px.length; i += 4) if (px[i]) ink++;
    const box = document.querySelector('.spline-player').getBoundingClientRect();
    return { ink, area: box.width * box.height, label: document.querySelector('.spline-player').getAttribute('aria-label') };
  });
  assert.deepEqual(shown, { ink: 0, area: 0, label: 'The animation could not be played: animation.tracks[0].node: unknown node "ghost"' });

  // The same through the API, every kind of source; a canvas target that was drawn is cleared.
  const results = await page.evaluate(async (json) => {
    const { createPlayer } = await import('/src/anim/player.js');
    const out = [];
    for (const source of [{ format: 'spline-studio', version: 2, animation: { fps: 0 } }, '{"format": "spline', { hello: 1 }, 'missing.json']) {
      const canvas = Object.assign(document.createElement('canvas'), { style: 'width: 320px; height: 180px' });
      document.body.append(canvas);
      const good = createPlayer(canvas, json, { autoplay: false }); // draws the pond first
      good.destroy();
      const events = [];
      const p = createPlayer(canvas, source);
      for (const e of ['error', 'play', 'frame']) p.on(e, (ev) => events.push(`${e}: ${ev.message ?? ''}`));
      const rejected = await p.ready.then(() => 'resolved', (err) => err.message);
      p.play(); p.seek(1); p.pause(); // harmless
      const px = p.readPixels(0, 0, canvas.width, canvas.height);
      let ink = 0;
      for (let i = 3; i < px.length; i += 4) if (px[i]) ink++;
      out.push({ events, rejected, ink, playing: p.playing, duration: p.duration });
      p.destroy();
      canvas.remove();
    }
    return out;
  }, fishJson);
  const expect = (message) => ({ events: [`error: ${message}`], rejected: message, ink: 0, playing: false, duration: 0 });
  assert.deepEqual(results[0], expect('animation.fps: expected an integer from 1 to 240'));
  assert.match(results[1].rejected, /^not valid JSON: Unterminated string in JSON at position 18/, 'restore()\'s message (V8 may add the line and column)');
  assert.deepEqual(results[1], expect(results[1].rejected));
  assert.deepEqual(results[2], expect('not a Spline Studio document'));
  assert.match(results[3].rejected, /^Could not load http:\/\/127\.0\.0\.1:\d+\/examples\/missing\.json: the server answered 404$/);
  assert.deepEqual(results[3], expect(results[3].rejected));
  assert.deepEqual(page.errors, []);
});

test('reduced motion: starts paused on frame 0 unless autoplay is \'force\'', async () => {
  const page = await openPage('examples/player.html', { reducedMotion: 'reduce' });
  await ready(page);
  await frames(page, 20);
  assert.deepEqual(await page.evaluate(() => [window.player.playing, window.player.time]), [false, 0]);
  await page.getByRole('button', { name: 'Play' }).waitFor();
  const forced = await page.evaluate(async (json) => {
    const { createPlayer } = await import('/src/anim/player.js');
    const div = Object.assign(document.createElement('div'), { style: 'width: 320px; height: 180px' });
    document.body.append(div);
    const p = createPlayer(div, json, { autoplay: 'force' });
    const q = createPlayer(div, json); // default autoplay: held by the setting
    // Until the forced one has played a frame (at most 600 frames); the other had those frames too.
    for (let k = 0; k < 600 && !(p.time > 0); k++) await new Promise((ok) => requestAnimationFrame(ok));
    const r = [p.playing, p.time > 0, q.playing];
    p.destroy(); q.destroy();
    return r;
  }, fishJson);
  assert.deepEqual(forced, [true, true, false]);
  assert.deepEqual(page.errors, []);
});

test('sizes: devicePixelRatio 2, the element\'s resizes, canvas targets (contain clips the bars, cover, no CSS size), destroy', async () => {
  const page = await openPage('examples/player.html', { deviceScaleFactor: 2 });
  await ready(page);
  const size = () => page.evaluate(() => {
    const c = window.player.canvas, r = c.getBoundingClientRect();
    return [c.width, c.height, r.width, r.height];
  });
  const [w, h, cw, ch] = await size();
  assert.equal(w, Math.round(cw * 2));
  assert.equal(h, Math.round(ch * 2));
  assert.ok(Math.abs(cw / ch - 16 / 9) < 0.01);
  await page.evaluate(() => { document.querySelector('main').style.maxWidth = '434px'; }); // the card: 402 px, 400 inside its border
  await page.waitForFunction(() => window.player.canvas.width === 800);
  assert.deepEqual(await size(), [800, 450, 400, 225]);

  const r = await page.evaluate(async (json) => {
    const { createPlayer } = await import('/src/anim/player.js');
    const frame = () => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    const out = {};
    const sized = Object.assign(document.createElement('canvas'), { style: 'width: 600px; height: 600px' });
    document.body.append(sized);
    let p = createPlayer(sized, json, { autoplay: false, background: '#ff0000' });
    await frame();
    // 1280 x 720 in 600 x 600: y 131.25 .. 468.75, snapped out to half pixels at dpr 2.
    out.contain = { bitmap: [sized.width, sized.height], css: sized.style.width, clip: sized.style.clipPath,
      bar: Array.from(p.readPixels(600, 100, 1, 1)), scene: Array.from(p.readPixels(4, 600, 1, 1)) };
    p.destroy();
    out.restored = { css: [sized.style.width, sized.style.height], clip: sized.style.clipPath };
    p = createPlayer(sized, json, { autoplay: false, fit: 'cover' });
    await frame();
    out.cover = sized.style.clipPath;
    p.destroy();
    const bare = document.createElement('canvas'); // 300 x 150 from its attributes
    document.body.append(bare);
    p = createPlayer(bare, json, { autoplay: false });
    await frame(); await frame();
    out.bare = { bitmap: [bare.width, bare.height], css: [bare.style.width, bare.style.height], box: [bare.clientWidth, bare.clientHeight] };
    p.destroy();
    out.bareAfter = [bare.style.width, bare.style.height];
    out.bareBitmap = [bare.width, bare.height];
    const div = document.createElement('div'); // no height: takes the scene's aspect ratio
    div.style.width = '320px';
    document.body.append(div);
    p = createPlayer(div, json, { autoplay: false });
    await frame();
    out.div = { height: div.clientHeight, position: div.style.position, bitmap: [p.canvas.width, p.canvas.height] };
    p.destroy();
    out.divAfter = { children: div.children.length, height: div.clientHeight, position: div.style.position };
    return out;
  }, fishJson);
  assert.deepEqual(r.contain.bitmap, [1200, 1200]);
  assert.equal(r.contain.css, '600px');
  assert.equal(r.contain.clip, 'inset(131px 0px)', 'inset(131px 0px 131px 0px) as the browser writes it');
  assert.deepEqual(r.contain.scene, [255, 0, 0, 255], 'inside the scene: the background option, not the pond');
  assert.deepEqual(r.contain.bar, [255, 0, 0, 255], 'the bar holds the same background, clipped away by CSS');
  assert.deepEqual(r.restored, { css: ['600px', '600px'], clip: '' });
  assert.equal(r.cover, '', 'cover: no bars, no clip');
  assert.deepEqual(r.bare, { bitmap: [600, 300], css: ['300px', '150px'], box: [300, 150] });
  assert.deepEqual(r.bareAfter, ['', '']);
  assert.deepEqual(r.bareBitmap, [300, 150], 'and its attributes');
  assert.deepEqual(r.div, { height: 180, position: 'relative', bitmap: [640, 360] });
  assert.deepEqual(r.divAfter, { children: 0, height: 0, position: '' });
  assert.deepEqual(page.errors, []);
});
