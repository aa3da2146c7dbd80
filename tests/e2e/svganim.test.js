// The animated SVG export played by Chromium's own SMIL engine: the exported fish, ball and word
// are put inline in the page, paused and sought to several times (pauseAnimations +
// setCurrentTime), and the page's pixels there are compared with our renderer's frame at the same
// time (Canvas2D back end, same size): 99.5% of all pixels within 32/255 and, well inside shapes
// (7 x 7 neighbourhoods of one colour in our frame), all but a few pixels within 8/255.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup } from './harness.js';
import { openComparePage, assertFramesMatch } from './anim-compare.js';
import { TRIMS } from './trim-doc.js';
import { PAINTED_TRIMS } from './paint-doc.js';

let env, page;
before(async () => {
  env = await setup();
  page = await openComparePage(env, { viewport: { width: 1280, height: 800 } });
});
after(async () => { await env?.close(); });

async function check(name, frames, options = {}) {
  const info = await page.evaluate(async ({ name, options }) => {
    const { exportAnimatedSvg } = await import('/src/anim/export/svganim.js');
    const { restore } = await import('/src/doc/restore.js');
    const doc = typeof name === 'string' ? await window.__anim.doc(name) : restore(name);
    const { svg, notes } = exportAnimatedSvg(doc, options);
    const host = document.createElement('div');
    host.id = 'svg-host';
    host.style.cssText = `position:fixed;left:0;top:0;z-index:10;width:${doc.scene.width}px;height:${doc.scene.height}px;background:#fff`;
    host.innerHTML = svg.replace(/^<\?xml[^>]*>\s*/, '');
    document.body.append(host);
    const el = host.querySelector('svg');
    el.pauseAnimations();
    window.__svgDoc = doc;
    const lists = [...host.querySelectorAll('animate, animateTransform')].map((a) => Math.max(...['values', 'keyTimes', 'keySplines'].map((k) => (a.getAttribute(k) ?? '').length)));
    return { notes, w: doc.scene.width, h: doc.scene.height, fps: doc.animation.fps, animations: lists.length, longest: Math.max(0, ...lists), chained: host.querySelectorAll('[id^=sa]').length };
  }, { name, options });
  const out = [];
  for (const f of frames) {
    await page.evaluate((t) => {
      document.querySelector('#svg-host svg').setCurrentTime(t);
      return new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    }, f / info.fps);
    const png = await page.screenshot({ clip: { x: 0, y: 0, width: info.w, height: info.h } });
    const r = await page.evaluate(async ({ b64, t, w, h }) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const c = document.createElement('canvas');
      c.width = w; c.height = h;
      const ctx = c.getContext('2d');
      ctx.drawImage(bitmap, 0, 0);
      const theirs = ctx.getImageData(0, 0, w, h).data;
      const ours = window.__anim.ours(window.__svgDoc, t, w, h);
      return window.__anim.compare(ours, theirs, w, h);
    }, { b64: png.toString('base64'), t: f / info.fps, w: info.w, h: info.h });
    out.push({ frame: f, ...r });
  }
  await page.evaluate(() => document.querySelector('#svg-host').remove());
  console.log(typeof name === 'string' ? name : 'document', info.animations, JSON.stringify(out.map((r) => [r.frame, +(100 * r.close).toFixed(3), r.insideWorst, r.insideBad, r.inside])));
  assertFramesMatch(typeof name === 'string' ? name : 'document', out);
  assert.deepEqual(page.errors, []);
  return info;
}

test('fish: the koi on its path (baked), the wagging tail (pingpong unrolled), drifting pads', async () => {
  const info = await check('fish', [0, 17, 45, 90, 133, 179]);
  assert.ok(info.notes.some((n) => /Koi: path track baked/.test(n)));
});

test('ball: bezier height, hermite squash about the pivot, the spinning child', async () => {
  await check('ball', [0, 12, 25, 40, 67, 100, 134]);
});

test('word: letters flying in (overshoots cut into the unit square), even-odd counters, the step caret', async () => {
  await check('word', [0, 10, 22, 37, 51, 80, 120, 134]);
});

test('morph: shapes animated by <animate attributeName="d"> (star to heart with unequal key counts, O to 8 as one compound path)', async () => {
  const info = await check('morph', [0, 12, 22, 30, 45, 60, 75, 89]);
  assert.ok(info.animations >= 4, `${info.animations} animations`);
  assert.deepEqual(info.notes.filter((n) => /shape baked/.test(n)), []);
});

test('colors: <animate> of fill, stroke, their opacities, stroke-width and stroke-dashoffset, one value per frame (OKLab kept), and said', async () => {
  const info = await check('colors', [0, 8, 15, 30, 45, 60, 77, 90, 105, 119]);
  assert.ok(info.notes.some((n) => n.startsWith('OKLab: animated paint (fill colour)')), info.notes.join('\n'));
});

test('animated paint on trimmed nodes: <animate> of fill, stroke and stroke-width on the trimmed paths and dashes', async () => {
  const info = await check(PAINTED_TRIMS, [0, 7, 20, 31, 44, 59]); // as the trims test: at 2 s a looping SMIL animation is at its start again
  assert.ok(info.notes.some((n) => n.startsWith('Star: animated paint (fill colour)')), info.notes.join('\n'));
});

test('breathing: the cat\'s outline, its stripes and its blink (shape keys) beside the wagging tail', async () => {
  await check('breathing', [0, 24, 48, 80, 86, 100, 150, 191]);
});

test('the Export animation menu: Export animated SVG downloads one SVG and lists what was baked', async () => {
  const app = await env.open();
  await app.evaluate(async () => window.app.loadDocument(JSON.parse(await (await fetch('/examples/fish.json')).text())));
  await app.click('#export-menu .menu-button');
  const item = app.getByRole('menuitem', { name: 'Export animated SVG' });
  const [download] = await Promise.all([app.waitForEvent('download'), item.click()]);
  assert.equal(download.suggestedFilename(), 'drawing.animated.svg');
  const svg = await readFile(await download.path(), 'utf8');
  assert.match(svg, /^<\?xml[^>]*>\s*<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
  assert.match(svg, /<animateTransform /);
  const text = await app.locator('.toast').last().textContent();
  assert.match(text, /Exported drawing\.animated\.svg\. Animated SVG cannot hold 2 things as they are:/);
  assert.match(text, /Koi: path track baked to 181 keyframes of position and rotation/);
  assert.deepEqual(app.errors, []);
  await app.close();
});

test('write-on: letters written on by stroke-dasharray and stroke-dashoffset per frame (pathLength 1)', async () => {
  const info = await check('write-on', [0, 9, 15, 24, 33, 45, 60, 95, 100, 108, 119]);
  assert.ok(info.notes.some((n) => /S: trim paths baked to 121 keyframes \(stroke-dasharray and stroke-dashoffset per frame\)/.test(n)), info.notes.join('\n'));
});

test('trims: a filled star under a wrapping trim (its d per frame), three curves as one path, a stored trim', async () => {
  const info = await check(TRIMS, [0, 7, 15, 22, 30, 38, 45, 52, 59]);
  assert.ok(info.notes.some((n) => /Star: trim paths baked to 61 keyframes \(a fill follows the trimmed path/.test(n)), info.notes.join('\n'));
});

test('an attribute list past the limit is split into a chain of elements over slices of time, and plays the same', async () => {
  // Issue 20, defect 4: one attribute of a long export passed 10 MB (xmllint refuses it without
  // --huge). The limit is MAX_ATTRIBUTE (8 MB); here 600 bytes, so the fish's lists are chained.
  const info = await check('fish', [0, 17, 45, 90, 133, 178, 200, 260], { maxAttribute: 600 }); // 200, 260: the second loop, the chain begun again
  assert.ok(info.chained > 4, `${info.chained} chained elements`);
  assert.ok(info.longest <= 600 + 200, `the longest list is ${info.longest} bytes`);
});
