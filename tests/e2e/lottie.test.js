// The Lottie export played by the real player: lottie-web's canvas renderer in Chromium draws the
// exported fish, ball and word at several frames, and its pixels are compared with our renderer's
// frame at the same time (Canvas2D back end, same size). Antialiasing differs between the two, so
// the test asks 99.5% of all pixels (measured: 99.99% and more) within 32/255 and, well inside shapes (7 x 7 neighbourhoods of
// one colour in our frame), all but a few pixels within 8/255.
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
  page = await openComparePage(env, { viewport: { width: 1280, height: 800 }, lottie: true });
});
after(async () => { await env?.close(); });

// Each example at frames spread over its duration (the first, a few inside, the last).
async function check(name, frames) {
  const results = await page.evaluate(async ({ name, frames }) => {
    const { exportLottie } = await import('/src/anim/export/lottie.js');
    const { restore } = await import('/src/doc/restore.js');
    const doc = typeof name === 'string' ? await window.__anim.doc(name) : restore(name);
    const { json, notes } = exportLottie(doc);
    const w = doc.scene.width, h = doc.scene.height;
    const host = document.createElement('div');
    host.style.cssText = `position:absolute;left:0;top:0;width:${w}px;height:${h}px`;
    document.body.append(host);
    // Through JSON text, as a file would be read.
    const anim = window.lottie.loadAnimation({ container: host, renderer: 'canvas', loop: false, autoplay: false,
      animationData: JSON.parse(JSON.stringify(json)), rendererSettings: { clearCanvas: true } });
    await new Promise((ok) => (anim.isLoaded ? ok() : anim.addEventListener('DOMLoaded', ok)));
    const canvas = host.querySelector('canvas'), ctx = canvas.getContext('2d');
    const out = [];
    for (const f of frames) {
      anim.goToAndStop(f, true);
      const theirs = ctx.getImageData(0, 0, w, h).data;
      const ours = window.__anim.ours(doc, f / doc.animation.fps, w, h);
      out.push({ frame: f, ...window.__anim.compare(ours, theirs, w, h) });
    }
    anim.destroy();
    host.remove();
    return { out, notes, size: [canvas.width, canvas.height] };
  }, { name, frames });
  console.log(typeof name === 'string' ? name : 'document', JSON.stringify(results.out.map((r) => [r.frame, +(100 * r.close).toFixed(4), r.insideWorst, r.insideBad, r.inside])));
  assertFramesMatch(typeof name === 'string' ? name : 'document', results.out);
  assert.deepEqual(page.errors, []);
  return results;
}

test('fish: the koi on its path (baked), the wagging tail (pingpong unrolled), drifting pads', async () => {
  const r = await check('fish', [0, 17, 45, 90, 133, 179]);
  assert.ok(r.notes.some((n) => /Koi: path track baked/.test(n)));
});

test('ball: bezier height, hermite squash about the pivot, the spinning child', async () => {
  await check('ball', [0, 12, 25, 40, 67, 100, 134]);
});

test('word: letters flying in (overshooting bezier, catmull-rom scale, even-odd counters), the step caret', async () => {
  const r = await check('word', [0, 10, 22, 37, 51, 80, 120, 134]);
  assert.ok(r.notes.some((n) => /opacity baked/.test(n)));
});

test('morph: animated paths (star to heart with unequal key counts, O to 8 with a contour growing from a point)', async () => {
  const r = await check('morph', [0, 12, 22, 30, 45, 60, 75, 89]);
  assert.deepEqual(r.notes.filter((n) => /shape baked/.test(n)), []);
});

test('breathing: the cat\'s outline, its stripes and its blink as animated paths', async () => {
  await check('breathing', [0, 24, 48, 80, 86, 100, 150, 191]);
});

test('write-on: letters written on by trim paths (tm, exact keyframes of each letter\'s trim end and start)', async () => {
  const r = await check('write-on', [0, 9, 15, 24, 33, 45, 60, 95, 100, 108, 119]);
  assert.deepEqual(r.notes.filter((n) => /trim/.test(n)), []);
});

test('trims: a filled star trimmed with a wrapping offset, three curves trimmed as one path (baked, said), a stored trim', async () => {
  const r = await check(TRIMS, [0, 7, 15, 22, 30, 38, 45, 52, 60]);
  assert.ok(r.notes.some((n) => /Path: trim paths as one path baked/.test(n)), r.notes.join('\n'));
});

test('colors: animated fill and stroke colours (OKLab and sRGB tracks), widths, opacities and dash offsets baked to keyframes per frame, and said', async () => {
  const r = await check('colors', [0, 8, 15, 30, 45, 60, 77, 90, 105, 119]);
  // Baked and said: the OKLab fill, the ring's OKLab stroke colour, the opacities; exact: the sRGB
  // disc's fill (3 keyframes), the ring's width and dash offset.
  for (const [name, what] of [['OKLab', 'fill colour'], ['Ring', 'stroke colour'], ['Fade', 'fill opacity, stroke opacity']]) assert.ok(r.notes.some((n) => n.startsWith(`${name}: animated paint (${what}) baked`)), `${name}: ${r.notes.join('\n')}`);
  assert.ok(!r.notes.some((n) => n.startsWith('sRGB:')), r.notes.join('\n'));
});

test('animated paint on trimmed nodes: fill colour, an sRGB stroke colour, stroke width and fill opacity beside the trims', async () => {
  const r = await check(PAINTED_TRIMS, [0, 7, 20, 31, 44, 60]);
  // The star's OKLab fill and the stored trim's fill opacity are baked; the path's sRGB stroke colour and width are exact.
  assert.ok(r.notes.some((n) => n.startsWith('Star: animated paint (fill colour) baked')), r.notes.join('\n'));
  assert.ok(!r.notes.some((n) => n.startsWith('Path: animated paint')), r.notes.join('\n'));
});

test('the Export animation menu: Export Lottie downloads the file and lists what was baked', async () => {
  const app = await env.open();
  await app.evaluate(async () => {
    const doc = await (await fetch('/examples/word.json')).text();
    window.app.loadDocument(JSON.parse(doc));
  });
  await app.click('#export-menu .menu-button');
  const item = app.getByRole('menuitem', { name: 'Export Lottie' });
  assert.equal(await item.isDisabled(), false, 'the item is enabled once the action is installed');
  const [download] = await Promise.all([app.waitForEvent('download'), item.click()]);
  assert.equal(download.suggestedFilename(), 'drawing.lottie.json');
  const json = JSON.parse(await readFile(await download.path(), 'utf8'));
  assert.equal(json.fr, 30);
  assert.ok(json.layers.some((l) => l.nm === 'Letter S'));
  const toast = app.locator('.toast').last();
  await toast.waitFor();
  const text = await toast.textContent();
  assert.match(text, /Exported drawing\.lottie\.json\. Lottie cannot hold 7 things as they are:/);
  assert.match(text, /Letter S: opacity baked to 136 keyframes/);
  assert.deepEqual(app.errors, []);
  await app.close();
});
