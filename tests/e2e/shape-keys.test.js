// Shape keys and morphs in the browser (issue 17) with the real mouse and keyboard: Key shape in
// the inspector, an edit at another time writes a shape key, scrubbing shows the in-between on the
// stage (pixels, on both renderers), a point added on the canvas goes into every shape key, Key
// shape on the curve's timeline row, Morph to... with its numbered markers and marker 1 dragged
// to start the target elsewhere, and undo of each; the morph and breathing examples open from the
// Examples menu and move.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const SQUARE = { id: 'sq', name: 'Square', type: 'bezier', closed: true, keys: [[300, 200], [500, 200], [500, 400], [300, 400]].map(corner), style: { stroke: '#1f2937', fill: '#2563eb', width: 3 } };
const ring = (n, r, [cx, cy]) => Array.from({ length: n }, (_, i) => ({ p: [cx + r * Math.cos((2 * Math.PI * i) / n), cy + r * Math.sin((2 * Math.PI * i) / n)], continuity: 'C1' }));
const CIRCLE = { id: 'ci', name: 'Circle', type: 'catmull-rom', closed: true, keys: ring(7, 110, [800, 300]), style: { stroke: '#9a3412', fill: '#f97316', width: 3 } };

async function open(curves, { renderer } = {}) {
  const page = await env.open(renderer ? `?renderer=${renderer}` : '', { viewport: { width: 1400, height: 900 } });
  await page.evaluate((cs) => {
    window.app.loadDocument({ format: 'spline-studio', version: 3, curves: cs, animation: { duration: 4, fps: 30 } });
    window.app.setCamera({ x: 100, y: 0, zoom: 1 });
  }, curves);
  await nextFrame(page);
  return page;
}
const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
};
const shapeTrack = (doc, id) => doc.animation.tracks.find((t) => t.channel === 'shape' && t.curve === id) ?? null;
/** RGB of the stage at a world point (the scene as drawn, grid under it). */
const pixelAt = (page, p) => page.evaluate((q) => {
  const [x, y] = window.app.worldToScreen(q), r = document.querySelector('#stage').getBoundingClientRect(), d = window.devicePixelRatio;
  return [...window.app.stagePixels(Math.round((x - r.left) * d), Math.round((y - r.top) * d), 1, 1)].slice(0, 3);
}, p);
const isBlue = ([r, g, b]) => b > 180 && r < 90 && g < 140;

test('Key shape, an edit at another time keys the shape there, the stage shows the in-between (both renderers), undo', async () => {
  for (const renderer of ['canvas2d', 'webgl2']) {
    const page = await open([SQUARE], { renderer });
    await clickWorld(page, [400, 200]); // the square's top edge
    assert.equal((await page.evaluate(() => window.app.getSelection())).curveId, 'sq');
    await page.getByRole('group', { name: 'Shape keys' }).getByRole('button', { name: 'Key shape' }).click();
    let doc = await getDoc(page);
    assert.deepEqual(shapeTrack(doc, 'sq').keys.map((k) => k.time), [0]);
    await page.locator('.toast').filter({ hasText: 'keyed at 0 s' }).waitFor();
    // At 1 s the corner dragged out to the right: a second shape key, said so.
    await scrubTo(page, 1);
    await dragWorld(page, [500, 400], [600, 400]);
    doc = await getDoc(page);
    const t = shapeTrack(doc, 'sq');
    assert.deepEqual(t.keys.map((k) => [k.time, k.value]), [[0, 0], [1, 1]]);
    assert.deepEqual(t.keys[1].shape[2].p, [600, 400]);
    assert.deepEqual(t.keys[0].shape[2].p, [500, 400], 'the first shape key is unchanged');
    await page.locator('.toast').filter({ hasText: 'Shape key added at 1 s to “Square”' }).waitFor();
    // Scrubbing: at 0.5 s the corner is half way (ease in and out is symmetric), on the stage too.
    await scrubTo(page, 0.5);
    const shown = await page.evaluate(() => window.app.getShownDocument().curves[0].keys[2].p);
    assert.ok(Math.abs(shown[0] - 550) < 1e-9 && shown[1] === 400, `the corner at 0.5 s: ${shown}`);
    assert.ok(isBlue(await pixelAt(page, [530, 385])), `${renderer}: the in-between covers (530, 385)`);
    assert.ok(!isBlue(await pixelAt(page, [580, 392])), `${renderer}: but not (580, 392) yet`);
    await scrubTo(page, 1);
    assert.ok(isBlue(await pixelAt(page, [580, 392])), `${renderer}: at 1 s it does`);
    await scrubTo(page, 0);
    assert.ok(!isBlue(await pixelAt(page, [530, 385])), `${renderer}: at 0 s the square is as it was`);
    // Undo takes the shape key back, then the first.
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+z');
    assert.deepEqual(shapeTrack(await getDoc(page), 'sq').keys.map((k) => k.time), [0]);
    await page.keyboard.press('Control+z');
    assert.equal(shapeTrack(await getDoc(page), 'sq'), null);
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test('a point added on a keyed curve goes into every shape key, and Key shape works from the curve\'s timeline row', async () => {
  const page = await open([SQUARE]);
  await clickWorld(page, [400, 200]);
  await page.getByRole('group', { name: 'Shape keys' }).getByRole('button', { name: 'Key shape' }).click();
  await scrubTo(page, 2);
  // The curve's row in the timeline: its own Key shape button, at 2 s.
  const row = page.locator('#timeline .tl-name.shape');
  await row.getByRole('button', { name: 'Key shape' }).click();
  await page.waitForFunction(() => window.app.getDocument().animation.tracks[0]?.keys.length === 2);
  await dragWorld(page, [300, 200], [260, 150]);
  // The pen (P) on the top edge at 2 s: every shape key gets the key, at the same place.
  await page.locator('#stage').focus();
  await page.keyboard.press('p');
  await clickWorld(page, [420, 180]);
  const doc = await getDoc(page);
  const t = shapeTrack(doc, 'sq');
  assert.deepEqual(t.keys.map((k) => k.shape.length), [5, 5]);
  assert.equal(doc.curves[0].keys.length, 5);
  // Exact subdivision: the first shape's new key is on its straight top edge.
  const k = t.keys[0].shape[1].p;
  assert.ok(Math.abs(k[1] - 200) < 1e-9 && k[0] > 300 && k[0] < 500, `the new key of shape 1: ${k}`);
  await page.keyboard.press('Control+z');
  assert.deepEqual(shapeTrack(await getDoc(page), 'sq').keys.map((q) => q.shape.length), [4, 4]);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('Morph to...: markers on both shapes, marker 1 dragged along the target, undo', async () => {
  const page = await open([SQUARE, CIRCLE]);
  await clickWorld(page, [400, 200]);
  await page.getByRole('button', { name: 'Morph to...' }).click();
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'pickMorph.picking');
  await clickWorld(page, [910, 300]); // the circle's rightmost key, on its outline
  let doc = await getDoc(page);
  const t = shapeTrack(doc, 'sq');
  assert.deepEqual(t.keys.map((k) => [k.time, k.shape.length]), [[0, 7], [1, 7]]);
  assert.equal(doc.curves[1].hidden, true, 'the target is hidden');
  assert.equal(doc.curves[0].type, 'bezier');
  await page.locator('.toast').filter({ hasText: 'Morphs “Square” to “Circle”' }).waitFor();
  await page.getByText(/Numbered markers: blue on the curve/).waitFor();
  // The markers are drawn: orange 1 on the target, blue 1 on the square.
  const markers = await page.evaluate(() => window.app.morph.markers());
  const overlay = async (p) => page.evaluate((q) => {
    const [x, y] = window.app.worldToScreen(q), c = document.querySelector('#overlay'), r = c.getBoundingClientRect(), d = window.devicePixelRatio;
    window.app.view.renderNow();
    return [...c.getContext('2d').getImageData(Math.round((x - r.left) * d) - 3, Math.round((y - r.top) * d), 1, 1).data];
  }, p);
  const [r1, g1, b1, a1] = await overlay(markers.target[0]);
  assert.ok(a1 > 200 && r1 > 200 && g1 > 60 && g1 < 140 && b1 < 60, `orange marker 1: ${[r1, g1, b1, a1]}`);
  const [r2, , b2, a2] = await overlay(markers.source[0]);
  assert.ok(a2 > 200 && b2 > 200 && r2 < 80, `blue marker 1: ${[r2, b2, a2]}`);
  // Drag marker 1 of the target to its third key: the end shape starts there (the same outline).
  const before = t.keys[1].shape.map((k) => k.p);
  await dragWorld(page, markers.target[0], markers.target[2]);
  doc = await getDoc(page);
  const after = shapeTrack(doc, 'sq').keys[1].shape.map((k) => k.p);
  assert.deepEqual(after, [...before.slice(2), ...before.slice(0, 2)]);
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Move morph start');
  // Undo: the start back, then no morph (the circle shown again).
  await page.locator('#stage').focus();
  await page.keyboard.press('Control+z');
  assert.deepEqual(shapeTrack(await getDoc(page), 'sq').keys[1].shape.map((k) => k.p), before);
  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.equal(shapeTrack(doc, 'sq'), null);
  assert.equal(doc.curves[1].hidden, false);
  await page.waitForFunction(() => window.app.morph.session === null);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the morph and breathing examples open from the Examples menu and change shape between two times', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  const menu = page.getByRole('combobox', { name: 'Open an example' });
  for (const [name, probe] of [['morph', [420, 230]], ['breathing', [440, 402]]]) {
    await menu.selectOption(name);
    await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name, { timeout: 20000 });
    assert.equal(await page.evaluate(() => window.app.isPlaying()), true, `${name} plays at once`);
    await page.evaluate(() => window.app.pause());
    const at = async (time) => { await scrubTo(page, time); return pixelAt(page, probe); };
    const [a, b] = name === 'morph' ? [await at(0), await at(1.5)] : [await at(0), await at(1.6)];
    const diff = Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
    assert.ok(diff > 60, `${name}: the pixel at ${probe} is ${a} at first and ${b} later`);
    const doc = await getDoc(page);
    assert.ok(doc.animation.tracks.some((t) => t.channel === 'shape'), `${name} has shape tracks`);
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the player (src/anim/player.js) draws the shapes as they are at each time', async () => {
  const page = await env.openBare('examples/player.html?src=morph.json', { viewport: { width: 1280, height: 800 } });
  await page.waitForFunction(() => window.player && window.player.document, null, { timeout: 30000 });
  await page.evaluate(() => window.player.ready);
  const probe = (t) => page.evaluate((s) => {
    const p = window.player;
    p.pause(); p.seek(s);
    const k = p.canvas.width / p.document.scene.width, y0 = (p.canvas.height - k * p.document.scene.height) / 2;
    return [...p.readPixels(Math.round(420 * k), Math.round(y0 + 230 * k), 1, 1)].slice(0, 3);
  }, t);
  const star = await probe(0), heart = await probe(1.5);
  assert.ok(star[0] > 200 && star[1] > 150 && star[2] < 100, `gold at the star's tip at 0 s: ${star}`);
  assert.ok(heart[0] > 200 && heart[1] > 200 && heart[2] > 200, `background there at 1.5 s (the heart's dip): ${heart}`);
  assert.equal(await page.evaluate(() => window.player.error), null);
  assert.deepEqual(page.errors, []);
  await page.close();
});
