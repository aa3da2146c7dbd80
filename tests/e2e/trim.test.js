// Trim paths in the browser (issue 17) with the real mouse and keyboard: a node selected in the
// Nodes list, Write on in the inspector keys its trim end 0 -> 1 over a second (one undo step),
// scrubbing half-way shows about half of the stroke on the stage (pixels, both renderers); the
// trim fields type and key like the transform fields, Trim by switches the mode; imported text
// (the word-spline example) written on with Ctrl+A and Write on, glyph by glyph; the write-on
// example opens from the Examples menu and draws its letters progressively; Export Lottie and
// animated SVG from the Animation menu carry the trims (their pixels are compared with our frames
// in lottie.test.js and svganim.test.js).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup } from './harness.js';
import { getDoc, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

// A thick red line from x 200 to x 1000 at y 300 in a node "Line", and a free blue dot far away.
const LINE = {
  format: 'spline-studio', version: 3,
  curves: [{ id: 'line', name: 'Line', type: 'bezier', closed: false, keys: [{ p: [200, 300], continuity: 'C0' }, { p: [1000, 300], continuity: 'C0' }], style: { stroke: '#dc2626', fill: 'none', width: 16 } }],
  scene: { width: 1280, height: 720, background: '#ffffff', nodes: [{ id: 'n1', name: 'Line', shape: { curves: ['line'] } }] },
  animation: { duration: 4, fps: 30, loop: true },
};

async function open(doc, { renderer } = {}) {
  const page = await env.open(renderer ? `?renderer=${renderer}` : '', { viewport: { width: 1400, height: 900 } });
  await page.evaluate((d) => {
    window.app.loadDocument(d);
    window.app.setCamera({ x: 100, y: 0, zoom: 1 });
  }, doc);
  await nextFrame(page);
  return page;
}
const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
  await nextFrame(page);
};
/** RGB of the stage at a world point. */
const pixelAt = (page, p) => page.evaluate((q) => {
  const [x, y] = window.app.worldToScreen(q), r = document.querySelector('#stage').getBoundingClientRect(), d = window.devicePixelRatio;
  return [...window.app.stagePixels(Math.round((x - r.left) * d), Math.round((y - r.top) * d), 1, 1)].slice(0, 3);
}, p);
const isRed = ([r, g, b]) => r > 180 && g < 90 && b < 90;
/** Fraction of the line drawn: red samples along it, every 10 units. */
async function drawnFraction(page) {
  let red = 0, n = 0;
  for (let x = 205; x <= 995; x += 10, n++) if (isRed(await pixelAt(page, [x, 300]))) red++;
  return red / n;
}
const trackOf = (doc, node, channel) => doc.animation.tracks.find((t) => t.node === node && t.channel === channel) ?? null;
const nodeRow = (page, name) => page.locator('#nodes-panel .node-row', { has: page.getByRole('button', { name, exact: true }) }).locator('.name');

test('Write on: select the node, press Write on, scrub: half-way, half the stroke is drawn (both renderers); one undo step', async () => {
  for (const renderer of ['canvas2d', 'webgl2']) {
    const page = await open(LINE, { renderer });
    assert.ok(await drawnFraction(page) > 0.97, 'untrimmed: the whole line');
    await scrubTo(page, 0.5);
    await nodeRow(page, 'Line').click();
    assert.equal(await page.evaluate(() => window.app.getSelectedNode()), 'n1');
    await page.locator('#node-inspector').getByRole('button', { name: 'Write on' }).click();
    let doc = await getDoc(page);
    assert.deepEqual(trackOf(doc, 'n1', 'trim.end').keys.map((k) => [k.time, k.value]), [[0.5, 0], [1.5, 1]]);
    await page.locator('.toast').filter({ hasText: 'Write on: “Line” drawn from 0.5 s to 1.5 s' }).waitFor();
    // The pen at its start, half-way, and at its end.
    assert.ok(await drawnFraction(page) < 0.03, `${renderer}: nothing at the first key`);
    await scrubTo(page, 1);
    const half = await drawnFraction(page);
    assert.ok(half > 0.45 && half < 0.55, `${renderer}: about half drawn at 1 s, got ${half}`);
    assert.ok(isRed(await pixelAt(page, [300, 300])) && !isRed(await pixelAt(page, [900, 300])), `${renderer}: drawn from its start`);
    await scrubTo(page, 1.5);
    assert.ok(await drawnFraction(page) > 0.97, `${renderer}: all of it at the last key`);
    // One undo step takes it back.
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+z');
    doc = await getDoc(page);
    assert.equal(trackOf(doc, 'n1', 'trim.end'), null);
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test('the trim fields: typed values, key buttons and Trim by, like the transform fields', async () => {
  const page = await open({ ...LINE, curves: [...LINE.curves, { ...LINE.curves[0], id: 'line2', name: 'Line 2', keys: [{ p: [200, 500], continuity: 'C0' }, { p: [1000, 500], continuity: 'C0' }] }], scene: { ...LINE.scene, nodes: [{ id: 'n1', name: 'Line', shape: { curves: ['line', 'line2'] } }] } });
  await nodeRow(page, 'Line').click();
  const inspector = page.locator('#node-inspector');
  const end = inspector.getByRole('textbox', { name: 'Trim end', exact: true });
  await end.fill('0.25');
  await end.press('Enter');
  let doc = await getDoc(page);
  assert.deepEqual(doc.scene.nodes[0].trim, { start: 0, end: 0.25, offset: 0, mode: 'individually' });
  assert.equal(trackOf(doc, 'n1', 'trim.end'), null, 'not animated: stored, as every channel without Auto-key');
  await nextFrame(page);
  assert.ok(isRed(await pixelAt(page, [300, 500])) && !isRed(await pixelAt(page, [600, 500])), 'each curve trimmed to its first quarter');
  // As one path: the quarter of both lines' 1,600 units is the first half of the first line.
  await inspector.getByRole('combobox', { name: 'Trim mode' }).selectOption('simultaneously');
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes[0].trim.mode, 'simultaneously');
  await nextFrame(page);
  assert.ok(isRed(await pixelAt(page, [550, 300])) && !isRed(await pixelAt(page, [300, 500])), 'one path: the first line half drawn, the second not');
  // Out of range is clamped, bad text refused with the value kept.
  await end.fill('abc');
  await end.press('Enter');
  await page.locator('.toast').filter({ hasText: 'Trim end: “abc” is not a number; the value was kept.' }).waitFor();
  // The key button keys the channel at the playhead; an edit at another time keys it there.
  await inspector.getByRole('button', { name: 'Key Trim end' }).click();
  await scrubTo(page, 2);
  await end.fill('1');
  await end.press('Enter');
  doc = await getDoc(page);
  assert.deepEqual(trackOf(doc, 'n1', 'trim.end').keys.map((k) => [k.time, k.value]), [[0, 0.25], [2, 1]]);
  const offset = inspector.getByRole('textbox', { name: 'Trim offset', exact: true });
  await offset.fill('1.75');
  await offset.press('Enter');
  assert.equal((await getDoc(page)).scene.nodes[0].trim.offset, 1.75, 'an offset takes any number (it wraps)');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('imported text: Ctrl+A, then Write on writes every glyph on in turn (the word-spline example)', async () => {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.evaluate(async () => window.app.loadDocument(await (await fetch('/examples/word-spline.json')).json()));
  await nextFrame(page);
  await page.locator('#stage').click({ position: { x: 20, y: 300 } });
  await page.keyboard.press('Control+a');
  await page.getByRole('group', { name: 'Trim paths' }).getByRole('button', { name: 'Write on' }).click();
  const doc = await getDoc(page);
  const glyphs = doc.scene.nodes.map((n) => n.id);
  assert.equal(glyphs.length, 6);
  const starts = glyphs.map((id) => trackOf(doc, id, 'trim.end').keys.map((k) => [k.time, k.value]));
  assert.equal(starts[0][0][0], 0, 'from the playhead');
  for (const keys of starts) assert.deepEqual(keys, [[keys[0][0], 0], [keys[0][0] + 1, 1]], 'trim end 0 -> 1 over a second');
  for (let i = 1; i < 6; i++) assert.ok(Math.abs(starts[i][0][0] - starts[i - 1][0][0] - 0.2) < 1e-9, 'each glyph 0.2 s after the one before');
  await page.locator('.toast').filter({ hasText: 'Write on: 6 parts, 0.2 s apart,' }).waitFor();
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the write-on example from the Examples menu: its letters are drawn progressively; Export Lottie and animated SVG carry the trims', async () => {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.getByRole('combobox', { name: 'Open an example' }).selectOption('write-on');
  await page.waitForFunction(() => window.app.getDocument().name === 'write-on');
  await page.keyboard.press('Space'); // pause
  await page.waitForFunction(() => !window.app.animator.playing);
  // Ink pixels of the stage at three times: more and more of the word.
  const ink = async (t) => {
    await scrubTo(page, t);
    return page.evaluate(() => {
      const c = document.querySelector('#stage canvas'), d = window.devicePixelRatio;
      const w = Math.round(c.clientWidth * d), h = Math.round(c.clientHeight * d);
      const px = window.app.stagePixels(0, 0, w, h);
      let n = 0;
      for (let i = 0; i < px.length; i += 4) if (px[i + 2] > 100 && px[i] < 80 && px[i + 1] < 90) n++;
      return n;
    });
  };
  const counts = [await ink(0.3), await ink(0.9), await ink(1.6), await ink(2.6)];
  assert.equal(counts[0], 0, 'nothing at the start');
  assert.ok(counts[1] > 0 && counts[1] < counts[2] && counts[2] < counts[3], `drawn progressively: ${counts}`);
  // Export Lottie: tm items with animated end.
  await page.click('#export-menu .menu-button');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('menuitem', { name: 'Export Lottie' }).click()]);
  assert.equal(download.suggestedFilename(), 'write-on.lottie.json');
  const json = JSON.parse(await readFile(await download.path(), 'utf8'));
  const tms = [];
  const walk = (items) => { for (const it of items ?? []) { if (it.ty === 'tm') tms.push(it); if (it.it) walk(it.it); } };
  for (const l of json.layers) walk(l.shapes);
  assert.ok(tms.length >= 9 && tms.every((t) => t.e.a === 1 && t.m === 1), `${tms.length} trim items, animated`);
  await page.click('#export-menu .menu-button');
  const [svgFile] = await Promise.all([page.waitForEvent('download'), page.getByRole('menuitem', { name: 'Export animated SVG' }).click()]);
  const svg = await readFile(await svgFile.path(), 'utf8');
  assert.ok((svg.match(/pathLength="1"/g) ?? []).length >= 9 && /attributeName="stroke-dasharray"/.test(svg));
  assert.deepEqual(page.errors, []);
  await page.close();
});
