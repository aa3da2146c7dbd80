// Animated paint in the browser (issue 17) with the real mouse and keyboard: a node selected in
// the Nodes list, its Fill colour keyed at 0 s with the inspector's key button, the playhead moved
// and the colour field changed (an animated channel is keyed where it is edited), then the stage's
// pixels half-way are the OKLab midpoint of the two colours (computed here from Ottosson's
// matrices, independently of src/anim/oklab.js) within a few levels of 255, on both renderers,
// and sRGB's grey midpoint is not what is drawn; the number fields key the stroke width.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

// A red filled square (no stroke) in a node "Square".
const SQUARE = {
  format: 'spline-studio', version: 3,
  curves: [{ id: 'sq', name: 'Square', type: 'bezier', closed: true, keys: [200, 200, 600, 200, 600, 600, 200, 600].reduce((a, v, i, all) => (i % 2 ? a : [...a, { p: [v, all[i + 1]], continuity: 'C0' }]), []), style: { stroke: 'none', fill: '#ff0000', width: 0 } }],
  scene: { width: 1280, height: 720, background: '#ffffff', nodes: [{ id: 'n1', name: 'Square', shape: { curves: ['sq'] } }] },
  animation: { duration: 4, fps: 30, loop: true },
};

// OKLab from its definition (Ottosson 2020): the test's own copy of the matrices.
const lin = (v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
const enc = (v) => (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055);
const m3 = (m, [x, y, z]) => [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z];
const toLab = (rgb) => m3([0.2104542553, 0.7936177850, -0.0040720468, 1.9779984951, -2.4285922050, 0.4505937099, 0.0259040371, 0.7827717662, -0.8086757660],
  m3([0.4122214708, 0.5363325363, 0.0514459929, 0.2119034982, 0.6806995451, 0.1073969566, 0.0883024619, 0.2817188376, 0.6299787005], rgb.map(lin)).map(Math.cbrt));
const fromLab = (lab) => m3([4.0767416621, -3.3077115913, 0.2309699292, -1.2684380046, 2.6097574011, -0.3413193965, -0.0041960863, -0.7034186147, 1.7076147010],
  m3([1, 0.3963377774, 0.2158037573, 1, -0.1055613458, -0.0638541728, 1, -0.0894841775, -1.2914855480], lab).map((v) => v * v * v)).map(enc);
const midpoint = (a, b) => { const p = toLab(a.map((v) => v / 255)), q = toLab(b.map((v) => v / 255)); return fromLab(p.map((v, i) => (v + q[i]) / 2)).map((v) => Math.round(Math.min(1, Math.max(0, v)) * 255)); };

async function open(renderer) {
  const page = await env.open(`?renderer=${renderer}`, { viewport: { width: 1400, height: 900 } });
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.editor.setCamera({ x: 100, y: 0, zoom: 1 }); }, SQUARE);
  await nextFrame(page);
  return page;
}
const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
  await nextFrame(page);
};
const pixelAt = (page, p) => page.evaluate((q) => {
  const [x, y] = window.app.worldToScreen(q), r = document.querySelector('#stage').getBoundingClientRect(), d = window.devicePixelRatio;
  return [...window.app.stagePixels(Math.round((x - r.left) * d), Math.round((y - r.top) * d), 1, 1)].slice(0, 3);
}, p);
const nodeRow = (page, name) => page.locator('#nodes-panel .node-row', { has: page.getByRole('button', { name, exact: true }) }).locator('.name');
const trackOf = (doc, channel) => doc.animation.tracks.find((t) => t.node === 'n1' && t.channel === channel) ?? null;
const close = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

test('Fill colour keyed at 0 s, changed at 2 s: half-way the stage shows the OKLab midpoint (both renderers)', async () => {
  for (const renderer of ['canvas2d', 'webgl2']) {
    const page = await open(renderer);
    await nodeRow(page, 'Square').click();
    const inspector = page.locator('#node-inspector');
    await inspector.getByRole('button', { name: 'Key Fill colour' }).click();
    let doc = await getDoc(page);
    assert.deepEqual(trackOf(doc, 'fill.color').keys.map((k) => [k.time, k.color]), [[0, '#ff0000']]);
    await scrubTo(page, 2);
    await inspector.getByRole('button', { name: 'Key Fill colour' }).waitFor();
    await inspector.getByLabel('Fill colour', { exact: true }).fill('#00ffff');
    doc = await getDoc(page);
    assert.deepEqual(trackOf(doc, 'fill.color').keys.map((k) => [k.time, k.value, k.color]), [[0, 0, '#ff0000'], [2, 1, '#00ffff']]);
    if (renderer === 'canvas2d') {
      await scrubTo(page, 1);
      await page.screenshot({ path: '/tmp/shots/paint-inspector-1400.png' });
    }
    await scrubTo(page, 1);
    const got = await pixelAt(page, [400, 400]), want = midpoint([255, 0, 0], [0, 255, 255]);
    assert.ok(close(got, want, 3), `${renderer}: OKLab midpoint ${want}, got ${got}`);
    assert.ok(!close(got, [128, 128, 128], 20), `${renderer}: not sRGB's grey`);
    assert.ok(close(await pixelAt(page, [300, 300]), want, 3), `${renderer}: the whole fill`);
    await scrubTo(page, 2);
    assert.ok(close(await pixelAt(page, [400, 400]), [0, 255, 255], 2), `${renderer}: cyan at the second key`);
    // One undo takes the second key away (one step per edit).
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+z');
    doc = await getDoc(page);
    assert.deepEqual(trackOf(doc, 'fill.color').keys.map((k) => k.color), ['#ff0000']);
    assert.deepEqual(page.errors, []);
    await page.close();
  }
});

test('Stroke width typed and keyed with its key button; not animated, typing stores it in the curves', async () => {
  const page = await open('canvas2d');
  await nodeRow(page, 'Square').click();
  const inspector = page.locator('#node-inspector');
  const width = inspector.getByRole('textbox', { name: 'Stroke width', exact: true });
  await width.fill('6');
  await width.press('Enter');
  let doc = await getDoc(page);
  assert.equal(doc.curves[0].style.width, 6);
  assert.equal(trackOf(doc, 'stroke.width'), null, 'not animated: stored');
  await inspector.getByRole('button', { name: 'Key Stroke width' }).click();
  await scrubTo(page, 1);
  await width.fill('20');
  await width.press('Enter');
  doc = await getDoc(page);
  assert.deepEqual(trackOf(doc, 'stroke.width').keys.map((k) => [k.time, k.value]), [[0, 6], [1, 20]]);
  await width.fill('-3');
  await width.press('Enter');
  doc = await getDoc(page);
  assert.deepEqual(trackOf(doc, 'stroke.width').keys.map((k) => [k.time, k.value]), [[0, 6], [1, 0]], 'a negative width is clamped to 0');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the Curves panel\'s Fill colour of a curve whose node animates its fill says that the node paints over it', async () => {
  const page = await open('canvas2d');
  await page.evaluate(() => window.app.loadDocument({ ...window.app.getDocument(), animation: { ...window.app.getDocument().animation, tracks: [{ node: 'n1', channel: 'fill.color', type: 'linear', keys: [{ time: 0, color: '#ff0000' }, { time: 2, color: '#0000ff' }] }] } }));
  await nextFrame(page);
  // Click the square's edge on the stage: the curve is selected.
  const [x, y] = await page.evaluate(() => window.app.worldToScreen([200, 400]));
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.app.getSelection().curveId === 'sq');
  await page.locator('.curve-style').getByLabel('Fill colour', { exact: true }).fill('#00ff00');
  await page.locator('.toast').filter({ hasText: 'The fill colour of “Square” is animated by its node “Square”, which paints over it' }).waitFor();
  assert.equal((await getDoc(page)).curves[0].style.fill, '#00ff00', 'the curve\'s own colour is still set (it shows without the track)');
  assert.deepEqual(page.errors, []);
  await page.close();
});
