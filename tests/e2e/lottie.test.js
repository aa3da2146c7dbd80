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

let env, page;
before(async () => {
  env = await setup();
  page = await openComparePage(env, { viewport: { width: 1280, height: 800 }, lottie: true });
});
after(async () => { await env?.close(); });

// A document of trims (issue 17): a filled closed star trimmed each curve on its own with start,
// end and a wrapping offset animated; an open wave, a ring and a line trimmed as one path (end
// and offset animated); a node with a stored trim only.
const star = Array.from({ length: 10 }, (_, i) => { const a = (-90 + 36 * i) * Math.PI / 180, r = i % 2 ? 60 : 140; return { p: [300 + r * Math.cos(a), 300 + r * Math.sin(a)], continuity: 'C0' }; });
export const TRIMS = {
  format: 'spline-studio', version: 3,
  curves: [
    { id: 'star', name: 'Star', type: 'bezier', closed: true, keys: star, style: { stroke: '#92400e', fill: '#fbbf24', width: 6 } },
    { id: 'wave', name: 'Wave', type: 'catmull-rom', closed: false, keys: [[560, 200], [640, 120], [720, 220], [800, 120], [880, 200]].map((p) => ({ p, continuity: 'C1' })), style: { stroke: '#1d4ed8', fill: 'none', width: 8 } },
    { id: 'ring', name: 'Ring', type: 'bspline', closed: true, keys: [[600, 320], [700, 280], [820, 330], [780, 440], [640, 450]].map((p) => ({ p, continuity: 'C2' })), style: { stroke: '#047857', fill: 'none', width: 8 } },
    { id: 'bar', name: 'Bar', type: 'hermite', closed: false, keys: [{ p: [560, 560], in: [200, -80], out: [200, -80], continuity: 'C1' }, { p: [900, 560], in: [200, 80], out: [200, 80], continuity: 'C1' }], style: { stroke: '#7c3aed', fill: 'none', width: 10 } },
    { id: 'still', name: 'Still', type: 'bezier', closed: true, keys: [[1000, 200], [1200, 200], [1200, 400], [1000, 400]].map((p) => ({ p, continuity: 'C0' })), style: { stroke: '#be123c', fill: '#fecdd3', width: 6 } },
  ],
  scene: { width: 1280, height: 720, background: '#ffffff', nodes: [
    { id: 'n1', name: 'Star', shape: { curves: ['star'] } },
    { id: 'n2', name: 'Path', shape: { curves: ['wave', 'ring', 'bar'] }, trim: { mode: 'simultaneously' } },
    { id: 'n3', name: 'Stored', shape: { curves: ['still'] }, trim: { start: 0.1, end: 0.7, offset: -0.35 } },
  ] },
  animation: { duration: 2, fps: 30, loop: true, tracks: [
    { node: 'n1', channel: 'trim.start', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 0.3 }] },
    { node: 'n1', channel: 'trim.end', type: 'bezier', keys: [{ time: 0, value: 0.2 }, { time: 1.5, value: 0.9 }] },
    { node: 'n1', channel: 'trim.offset', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 1.5 }] },
    { node: 'n2', channel: 'trim.end', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 1 }] },
    { node: 'n2', channel: 'trim.offset', type: 'linear', keys: [{ time: 1, value: 0 }, { time: 2, value: 0.4 }] },
  ] },
};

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
