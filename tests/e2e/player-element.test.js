// <spline-player> from the committed bundle (dist/spline-player.min.js, a classic <script>) in
// Chromium: it loads and plays a document from src and from inline JSON; its control bar works
// with the mouse and the keyboard (roles and names); goToAndStop(frame) shows exactly the frame
// the unbundled player (src/anim/player.js) draws at that time; load, frame, play, pause,
// complete and error fire (error with restore()'s message); reduced motion starts paused; off
// screen and in a hidden tab it holds its frame and goes on when seen; it is sized by CSS with
// the scene's aspect and crisp at devicePixelRatio 2; a document with shape keys is read and
// drawn with the parts file (fetched only for it); and "Export web page" writes one .html that
// plays from a file:// URL with no request at all.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { setup, recordErrors } from './harness.js';

let env, fishJson;
const contexts = [];
before(async () => {
  env = await setup();
  fishJson = await readFile(new URL('../../examples/fish.json', import.meta.url), 'utf8');
});
after(async () => { for (const c of contexts) await c.close().catch(() => {}); await env?.close(); });

/** A page of the server holding `body` after the bundle's <script>; window.log records events. */
async function openPage(body, { viewport = { width: 900, height: 700 }, deviceScaleFactor = 1, reducedMotion, init, routes = {} } = {}) {
  const ctx = await env.browser.newContext({ viewport, deviceScaleFactor, ...(reducedMotion ? { reducedMotion } : {}) });
  contexts.push(ctx);
  const page = recordErrors(await ctx.newPage());
  if (init) await page.addInitScript(init);
  for (const [path, json] of Object.entries(routes)) await page.route(`**/${path}`, (r) => r.fulfill({ body: json, contentType: 'application/json' }));
  await page.route('**/__element.html', (r) => r.fulfill({ contentType: 'text/html', body: `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><script src="/dist/spline-player.min.js"></script>
<style>body { margin: 0 }</style></head><body>${body}
<script>
  window.log = [];
  for (const el of document.querySelectorAll('spline-player')) {
    for (const type of ['load', 'frame', 'play', 'pause', 'loop', 'complete', 'error']) {
      el.addEventListener(type, (e) => { if (type !== 'frame' || window.logFrames) window.log.push(type + ' ' + e.detail.frame + (e.detail.message ? ': ' + e.detail.message : '')); });
    }
  }
</script></body></html>` }));
  await page.goto(env.url + '__element.html');
  return page;
}

const el = '#a';
const loaded = (page) => page.waitForFunction((s) => document.querySelector(s).isLoaded, el, { timeout: 20000, polling: 50 });
const frames = (page, n) => page.evaluate((n) => new Promise((ok) => { let k = 0; const f = () => (++k >= n ? ok() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);
const state = (page) => page.evaluate((s) => { const e = document.querySelector(s); return { frame: e.currentFrame, time: e.currentTime, paused: e.isPaused }; }, el);

test('plays a document from src and from inline JSON, sized by CSS with the scene\'s aspect', async () => {
  const page = await openPage(`<spline-player id="a" src="/examples/fish.json" autoplay style="width: 640px"></spline-player>
<spline-player id="b" autoplay loop style="width: 320px"><script type="application/json">${fishJson.replace(/</g, '\\u003c')}</script></spline-player>`);
  await loaded(page);
  await page.waitForFunction(() => document.querySelector('#b').isLoaded, null, { timeout: 20000 });
  await page.waitForFunction(() => document.querySelector('#a').currentFrame > 5 && document.querySelector('#b').currentFrame > 5, null, { timeout: 20000 });
  const r = await page.evaluate(() => [...document.querySelectorAll('spline-player')].map((e) => ({
    size: [e.clientWidth, e.clientHeight], paused: e.isPaused, total: e.totalFrames, fps: e.frameRate, duration: e.duration,
    bitmap: [e.player.canvas.width, e.player.canvas.height], global: typeof window.SplinePlayer?.SplinePlayerElement, isEl: e instanceof window.SplinePlayer.SplinePlayerElement,
  })));
  assert.deepEqual(r[0], { size: [640, 360], paused: false, total: 181, fps: 30, duration: 6, bitmap: [640, 360], global: 'function', isEl: true });
  assert.deepEqual(r[1].size, [320, 180]);
  assert.equal(r[1].paused, false);
  const log = await page.evaluate(() => window.log);
  assert.ok(log.includes('load 0'), `load fired (${log.join(', ')})`);
  assert.ok(log.filter((x) => x.startsWith('load')).length === 2, 'once for each');
  // The picture is the fish: the pond's colour at a corner of the scene.
  const px = await page.evaluate(() => Array.from(document.querySelector('#a').player.readPixels(2, 2, 1, 1)));
  assert.deepEqual(px.slice(0, 3), [14, 116, 144], 'the scene\'s background, #0e7490');
  assert.deepEqual(page.errors, []);
});

test('a document with shape keys or a path loads the parts file first and draws its shapes as they are at each time; one with neither does not load it', async () => {
  const partsLoads = (page) => page.evaluate(() => [...performance.getEntriesByType('resource')].filter((r) => r.name.endsWith('/dist/spline-player-parts.min.js')).length);
  // The ball (no shape keys, no path) is read and drawn without the parts file.
  const ball = await openPage('<spline-player id="a" src="/examples/ball.json" style="width: 320px"></spline-player>');
  await loaded(ball);
  await frames(ball, 2);
  assert.equal(await partsLoads(ball), 0, 'not fetched for the ball');
  assert.equal(await ball.evaluate(() => typeof window.SplinePlayerParts), 'undefined');
  // The fish follows its swim path: the arc-length measure comes with the parts, before its first frame.
  const fish = await openPage('<spline-player id="a" src="/examples/fish.json" style="width: 320px"></spline-player>');
  await loaded(fish);
  await frames(fish, 2);
  assert.equal(await partsLoads(fish), 1, 'fetched once for the fish');
  assert.equal(await fish.evaluate(() => typeof window.SplinePlayerParts?.uAtLength), 'function');

  const page = await openPage('<spline-player id="a" src="/examples/morph.json" style="width: 640px"></spline-player>');
  await loaded(page);
  const probe = (ms) => page.evaluate(([s, ms]) => {
    const e = document.querySelector(s), p = e.player;
    e.goToAndStop(ms, false);
    const k = p.canvas.width / e.animationData.scene.width, y0 = (p.canvas.height - k * e.animationData.scene.height) / 2;
    return [...p.readPixels(Math.round(420 * k), Math.round(y0 + 230 * k), 1, 1)].slice(0, 3);
  }, [el, ms]);
  const star = await probe(0), heart = await probe(1500);
  assert.ok(star[0] > 200 && star[1] > 150 && star[2] < 100, `gold at the star's tip at 0 s: ${star}`);
  assert.ok(heart[0] > 200 && heart[1] > 200 && heart[2] > 200, `background there at 1.5 s (the heart's dip): ${heart}`);
  assert.equal(await partsLoads(page), 1, 'fetched once');
  assert.equal(await page.evaluate(() => typeof window.SplinePlayerParts?.curveAt), 'function');
  assert.ok(await page.evaluate((s) => document.querySelector(s).animationData.animation.tracks.some((t) => t.channel === 'shape'), el));
  const log = await page.evaluate(() => window.log);
  assert.ok(!log.some((x) => x.startsWith('error')), log.join(', '));
  assert.deepEqual([...ball.errors, ...fish.errors, ...page.errors], []);
});

test('a node at scale 1e9: the player loads its parts file (the drawing cut to the view) and draws the frame at once', async () => {
  // Issue 20, defect 3, in the player's own file: the far path comes with the parts (player-parts.js).
  const ball = JSON.parse(await readFile(new URL('../../examples/ball.json', import.meta.url), 'utf8'));
  const n = ball.scene.nodes[0];
  ball.animation.tracks = ball.animation.tracks.filter((t) => t.node !== n.id || !t.channel.startsWith('scale'));
  n.scale = [1e9, 1e9];
  const page = await openPage('<spline-player id="a" src="/huge.json" style="width: 400px"></spline-player>', { routes: { 'huge.json': JSON.stringify(ball) } });
  await loaded(page);
  await frames(page, 2);
  const r = await page.evaluate((s) => {
    const e = document.querySelector(s), t0 = performance.now();
    e.goToAndStop(500, false);
    const px = [...e.player.readPixels(10, 10, 1, 1)];
    return { ms: performance.now() - t0, px, parts: typeof window.SplinePlayerParts?.farItem };
  }, el);
  assert.equal(r.parts, 'function', 'the parts file is loaded for a scale of 1e9');
  assert.equal(r.px.length, 4);
  const log = await page.evaluate(() => window.log);
  assert.ok(!log.some((x) => x.startsWith('error')), log.join(', '));
  assert.deepEqual(page.errors, []);
});

test('trim paths: the write-on example loads the parts file and writes its letters on as the studio draws them', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/write-on.json" style="width: 640px"></spline-player>');
  await loaded(page);
  const ink = (ms) => page.evaluate(([s, ms]) => {
    const e = document.querySelector(s), p = e.player;
    e.goToAndStop(ms, false);
    const px = p.readPixels(0, 0, p.canvas.width, p.canvas.height);
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i + 2] > 100 && px[i] < 80 && px[i + 1] < 90) n++;
    return n;
  }, [el, ms]);
  const counts = [await ink(300), await ink(900), await ink(1600), await ink(2600)];
  assert.equal(counts[0], 0, 'nothing written at 0.3 s');
  assert.ok(counts[1] > 0 && counts[1] < counts[2] && counts[2] < counts[3], `written on progressively: ${counts}`);
  assert.equal(await page.evaluate(() => [...performance.getEntriesByType('resource')].filter((r) => r.name.endsWith('/dist/spline-player-parts.min.js')).length), 1, 'the parts file, once');
  assert.equal(await page.evaluate(() => typeof window.SplinePlayerParts?.trimmedCurves), 'function');
  assert.deepEqual(page.errors, []);
});

test('animated paint: the colors example loads the parts file and mixes its discs in OKLab and in sRGB as the studio does', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/colors.json" style="width: 640px"></spline-player>');
  await loaded(page);
  // The disc centres (250, 260) and (580, 260) of the 1280 x 720 scene, at half size.
  const at = (ms) => page.evaluate(([s, ms]) => {
    const e = document.querySelector(s), p = e.player, W = p.canvas.width, k = W / 1280;
    e.goToAndStop(ms, false);
    const px = p.readPixels(0, 0, W, p.canvas.height);
    const rgb = (x, y) => { const i = (Math.round(y * k) * W + Math.round(x * k)) * 4; return [px[i], px[i + 1], px[i + 2]]; };
    return [rgb(250, 260), rgb(580, 260)];
  }, [el, ms]);
  const near = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol);
  const [ok0, rgb0] = await at(0);
  assert.ok(near(ok0, [255, 0, 0], 2) && near(rgb0, [255, 0, 0], 2), `red at 0 s: ${ok0} ${rgb0}`);
  // Half-way from red to cyan: OKLab's #d2a993 (tests/unit/anim/oklab.test.js), sRGB's grey.
  const [ok1, rgb1] = await at(1000);
  assert.ok(near(ok1, [0xd2, 0xa9, 0x93], 3), `OKLab midpoint at 1 s: ${ok1}`);
  assert.ok(near(rgb1, [128, 128, 128], 3), `sRGB midpoint at 1 s: ${rgb1}`);
  assert.equal(await page.evaluate(() => [...performance.getEntriesByType('resource')].filter((r) => r.name.endsWith('/dist/spline-player-parts.min.js')).length), 1, 'the parts file, once');
  assert.equal(await page.evaluate(() => typeof window.SplinePlayerParts?.nodePaint), 'function');
  assert.deepEqual(page.errors, []);
});

test('the control bar: Play/Pause and the Time slider with the mouse, then with the keyboard', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/fish.json" controls style="width: 640px"></spline-player>');
  await loaded(page);
  assert.deepEqual(await state(page), { frame: 0, time: 0, paused: true }, 'without autoplay: paused on frame 0');
  const play = page.getByRole('button', { name: 'Play' });
  await play.click();
  await page.waitForFunction(() => document.querySelector('#a').currentFrame > 3, null, { timeout: 20000 });
  await page.getByRole('button', { name: 'Pause' }).click();
  const t = (await state(page)).frame;
  await frames(page, 15);
  assert.equal((await state(page)).frame, t, 'paused: the frame stands');
  // The slider, in frames: a click at three quarters of its track.
  const slider = page.getByRole('slider', { name: 'Time' });
  const box = await slider.boundingBox();
  await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
  const f = (await state(page)).frame;
  assert.ok(Math.abs(f - 135) <= 3, `the click seeks near frame 135 (${f})`);
  assert.match(await page.locator(el).evaluate((e) => e.shadowRoot.querySelector('span').textContent), new RegExp(`^${(f / 30).toFixed(2)} / 6\\.00 s$`));
  // Keyboard: the slider has focus after the click; Home, arrows and End step in frames.
  await page.keyboard.press('Home');
  assert.equal((await state(page)).frame, 0);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await state(page), { frame: 2, time: 2 / 30, paused: true });
  await page.keyboard.press('End');
  assert.equal((await state(page)).frame, 180);
  assert.equal(await slider.getAttribute('aria-valuetext'), '6.00 / 6.00 s');
  // Shift+Tab to the button; Space plays, Enter pauses.
  await page.keyboard.press('Shift+Tab');
  assert.equal(await page.evaluate(() => document.querySelector('#a').shadowRoot.activeElement?.getAttribute('aria-label')), 'Play');
  await page.keyboard.press('Space');
  await page.waitForFunction(() => !document.querySelector('#a').isPaused);
  await page.getByRole('button', { name: 'Pause' }).waitFor();
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.querySelector('#a').isPaused);
  await page.getByRole('button', { name: 'Play' }).waitFor();
  assert.deepEqual(page.errors, []);
});

test('goToAndStop(frame) shows exactly the frame the unbundled player draws at frame / fps', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/fish.json" autoplay renderer="canvas2d" style="width: 640px"></spline-player><div id="ref" style="width: 640px; height: 360px"></div>');
  await loaded(page);
  const r = await page.evaluate(async () => {
    const e = document.querySelector('#a');
    const { createPlayer } = await import('/src/anim/player.js');
    const ref = createPlayer('#ref', await (await fetch('/examples/fish.json')).text(), { autoplay: false, backend: 'canvas2d' });
    await ref.ready;
    const shot = (p) => p.readPixels(0, 0, p.canvas.width, p.canvas.height);
    const diff = (a, b) => { let bad = 0, worst = 0; for (let i = 0; i < a.length; i++) { const d = Math.abs(a[i] - b[i]); worst = Math.max(worst, d); if (d) bad++; } return { bad, worst }; };
    const out = [];
    for (const frame of [75, 0, 180, 31]) {
      e.goToAndStop(frame);
      ref.seek(frame / 30);
      out.push({ frame: e.currentFrame, time: e.currentTime, paused: e.isPaused, ...diff(shot(e.player), shot(ref)) });
    }
    e.goToAndStop(75);
    const at75 = shot(e.player);
    e.goToAndStop(0);
    out.push(diff(at75, shot(e.player)));
    e.goToAndStop(3000, false); // milliseconds, as lottie-web's default
    out.push({ frame: e.currentFrame });
    ref.destroy();
    return out;
  });
  assert.deepEqual(r.slice(0, 4), [
    { frame: 75, time: 2.5, paused: true, bad: 0, worst: 0 },
    { frame: 0, time: 0, paused: true, bad: 0, worst: 0 },
    { frame: 180, time: 6, paused: true, bad: 0, worst: 0 },
    { frame: 31, time: 31 / 30, paused: true, bad: 0, worst: 0 },
  ]);
  assert.ok(r[4].bad > 1000, 'frame 75 is another picture than frame 0');
  assert.deepEqual(r[5], { frame: 90 });
  assert.deepEqual(page.errors, []);
});

test('events and the lottie-web-like API: play, pause, complete, loop, setSpeed, goToAndPlay, stop', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/fish.json" loop="false" style="width: 320px"></spline-player>');
  await loaded(page);
  const r = await page.evaluate(async () => {
    const e = document.querySelector('#a');
    const out = { loopBefore: e.loop };
    const complete = new Promise((ok) => e.addEventListener('complete', (ev) => ok(ev.detail.frame), { once: true }));
    e.setSpeed(4);
    e.goToAndPlay(150);
    out.completeAt = await complete;
    out.after = { frame: e.currentFrame, paused: e.isPaused, speed: e.speed };
    e.loop = true;
    out.loopAfter = [e.loop, e.getAttribute('loop'), e.player.loop];
    e.stop();
    out.stopped = { frame: e.currentFrame, paused: e.isPaused };
    out.log = window.log.slice();
    return out;
  });
  assert.equal(r.loopBefore, false);
  assert.equal(r.completeAt, 180);
  assert.deepEqual(r.after, { frame: 180, paused: true, speed: 4 });
  assert.deepEqual(r.loopAfter, [true, '', true]);
  assert.deepEqual(r.stopped, { frame: 0, paused: true });
  assert.deepEqual(r.log, ['load 0', 'play 150', 'pause 180', 'complete 180']);
  // Looping, at 8x: a loop event, still playing.
  await page.evaluate(() => { const e = document.querySelector('#a'); e.setSpeed(8); e.goToAndPlay(170); });
  await page.waitForFunction(() => window.log.some((x) => x.startsWith('loop')), null, { timeout: 20000 });
  assert.equal(await page.evaluate(() => document.querySelector('#a').isPaused), false);
  const bad = await page.evaluate(() => { try { document.querySelector('#a').setSpeed(0); return 'no error'; } catch (err) { return `${err.name}: ${err.message}`; } });
  assert.equal(bad, 'RangeError: speed must be a finite number above 0; got 0');
  assert.deepEqual(page.errors, []);
});

test('reduced motion: an autoplay player starts paused on frame 0; Play still plays', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/fish.json" autoplay controls style="width: 320px"></spline-player>', { reducedMotion: 'reduce' });
  await loaded(page);
  await frames(page, 20);
  assert.deepEqual(await state(page), { frame: 0, time: 0, paused: true });
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction(() => document.querySelector('#a').currentFrame > 2, null, { timeout: 20000 });
  assert.deepEqual(page.errors, []);
});

test('an invalid document fires error with restore()\'s message, shows it, and draws nothing', async () => {
  const bad = JSON.parse(fishJson);
  bad.animation.tracks[0].node = 'ghost';
  const page = await openPage('<spline-player id="a" src="/bad.json" autoplay controls style="width: 320px"></spline-player>', { routes: { 'bad.json': JSON.stringify(bad) } });
  await page.waitForFunction(() => window.log?.length > 0, null, { timeout: 20000 });
  assert.deepEqual(await page.evaluate(() => window.log), ['error 0: animation.tracks[0].node: unknown node "ghost"']);
  assert.equal(await page.getByRole('alert').textContent(), 'The animation could not be played: animation.tracks[0].node: unknown node "ghost"');
  const r = await page.evaluate(() => { const e = document.querySelector('#a'); return { loaded: e.isLoaded, message: e.player.error.message, play: e.shadowRoot.querySelector('button').disabled }; });
  assert.deepEqual(r, { loaded: false, message: 'animation.tracks[0].node: unknown node "ghost"', play: true });
  // A missing file says so, and a good one after it plays.
  await page.evaluate(() => { window.log = []; document.querySelector('#a').src = '/examples/missing.json'; });
  await page.waitForFunction(() => window.log.length > 0, null, { timeout: 20000 });
  assert.match((await page.evaluate(() => window.log))[0], /^error 0: Could not load http:\/\/127\.0\.0\.1:\d+\/examples\/missing\.json: the server answered 404$/);
  await page.evaluate(() => { document.querySelector('#a').src = '/examples/fish.json'; });
  await loaded(page);
  assert.equal(await page.getByRole('alert').count(), 0, 'the message is gone');
  assert.equal(page.errors.filter((e) => !/404/.test(e)).length, 0, page.errors.join('\n'));
});

test('off screen and in a hidden tab it holds its frame, and plays on when seen again', async () => {
  const page = await openPage('<div style="height: 2000px"></div><spline-player id="a" src="/examples/fish.json" autoplay style="width: 320px"></spline-player>', {
    init: () => {
      window.__hidden = false;
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => (window.__hidden ? 'hidden' : 'visible') });
      window.__setHidden = (h) => { window.__hidden = h; document.dispatchEvent(new Event('visibilitychange')); };
    },
  });
  await loaded(page);
  await frames(page, 30);
  assert.deepEqual(await state(page), { frame: 0, time: 0, paused: false }, 'below the fold: frame 0 held, still meant to play');
  await page.evaluate(() => document.querySelector('#a').scrollIntoView());
  await page.waitForFunction(() => document.querySelector('#a').currentFrame > 3, null, { timeout: 20000 });
  await page.evaluate(() => window.__setHidden(true));
  const held = (await state(page)).frame;
  await frames(page, 30);
  assert.equal((await state(page)).frame, held, 'hidden tab: the frame is held');
  assert.equal((await state(page)).paused, false);
  await page.evaluate(() => window.__setHidden(false));
  await page.waitForFunction((h) => document.querySelector('#a').currentFrame > h + 2, held, { timeout: 20000 });
  // No play/pause events for holding.
  assert.deepEqual((await page.evaluate(() => window.log)).filter((x) => /^(play|pause)/.test(x)), ['play 0']);
  assert.deepEqual(page.errors, []);
});

test('crisp at devicePixelRatio 2 and sized by the page\'s CSS', async () => {
  const page = await openPage('<spline-player id="a" src="/examples/fish.json" style="width: 400px"></spline-player><spline-player id="c" src="/examples/bird.json" style="width: 400px; height: 400px"></spline-player>', { deviceScaleFactor: 2 });
  await loaded(page);
  await page.waitForFunction(() => document.querySelector('#c').isLoaded, null, { timeout: 20000 });
  const r = await page.evaluate(() => ['#a', '#c'].map((s) => { const e = document.querySelector(s), c = e.player.canvas, b = c.getBoundingClientRect(); return [e.clientWidth, e.clientHeight, c.width, c.height, b.width, b.height]; }));
  assert.deepEqual(r[0], [400, 225, 800, 450, 400, 225], 'the scene\'s 16:9, at 2 device pixels a CSS pixel');
  assert.deepEqual(r[1], [400, 400, 800, 600, 400, 300], 'a square box holds the 4:3 scene (contain)');
  assert.deepEqual(page.errors, []);
});

test('Export web page: one .html named and titled after the document that plays from file:// with no request', async () => {
  // The app's own context, with a navigation timeout for a loaded machine (the boot itself is waited for by open()).
  const appCtx = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  contexts.push(appCtx);
  appCtx.setDefaultNavigationTimeout(120000);
  const app = await env.open('', { context: appCtx });
  await app.selectOption('#examples', 'fish');
  await app.waitForFunction(() => window.app.getDocument().animation.tracks.length === 6);
  await app.click('#export-menu .menu-button');
  const [download] = await Promise.all([app.waitForEvent('download'), app.getByRole('menuitem', { name: 'Export web page' }).click()]);
  assert.equal(download.suggestedFilename(), 'fish.html');
  const dir = await mkdtemp(join(tmpdir(), 'spline-page-'));
  const file = join(dir, 'fish.html');
  await writeFile(file, await readFile(await download.path()));
  await app.locator('.toast').filter({ hasText: 'Exported fish.html' }).waitFor();
  assert.deepEqual(app.errors, []);

  const ctx = await env.browser.newContext({ viewport: { width: 800, height: 600 } });
  contexts.push(ctx);
  await ctx.setOffline(true);
  const requests = [];
  ctx.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('blob:') && !r.url().startsWith('data:')) requests.push(r.url()); });
  const page = recordErrors(await ctx.newPage());
  await page.goto(pathToFileURL(file).href);
  assert.equal(await page.title(), 'fish');
  await page.waitForFunction(() => document.querySelector('spline-player').currentFrame > 5, null, { timeout: 20000 });
  const r = await page.evaluate(() => { const e = document.querySelector('spline-player'); return { total: e.totalFrames, w: e.clientWidth, h: e.clientHeight, px: Array.from(e.player.readPixels(2, 2, 1, 1)).slice(0, 3) }; });
  assert.deepEqual(r, { total: 181, w: 800, h: 450, px: [14, 116, 144] });
  await page.getByRole('button', { name: 'Pause' }).click();
  assert.deepEqual(requests, [], 'nothing fetched');
  assert.deepEqual(page.errors, []);
});
