// The graph editor with the real mouse and keyboard: open the ball example, select the Ball node,
// press Graph; the region draws its curves; drag a key and a Bezier handle (the tracks change by
// the pointer's motion in time and value), Ctrl+Z; wheel and Shift+wheel zoom the axes apart;
// Frame all fits; Delete; the track type converts with a message; the speed graph.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
const track = (doc, id) => doc.animation.tracks.find((t) => t.id === id);

/** The graph's camera and canvas rectangle: { camera, rect: { left, top, width, height } }. */
const graphView = (page) => page.evaluate(async () => {
  const { graphOf } = await import('/src/editor/graph/graph.js');
  const g = graphOf(document.querySelector('#timeline'));
  const r = g.plot.querySelector('.gr-over').getBoundingClientRect();
  return { camera: g.editor.camera, rect: { left: r.left, top: r.top, width: r.width, height: r.height }, selection: g.editor.copySelection() };
});
/** Page coordinates of a (time, value) point of the graph. */
async function pageAt(page, [t, v]) {
  const { camera: c, rect } = await graphView(page);
  return [rect.left + (t - c.x) * c.zoom, rect.top + (v - c.y) * c.zoomY];
}
/** Pixels of the graph's base canvas near a colour (r, g, b). */
const colourCount = (page, rgb, tol = 40) => page.evaluate(([col, tol]) => {
  const c = document.querySelector('#timeline .gr-base');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - col[0]) + Math.abs(d[i + 1] - col[1]) + Math.abs(d[i + 2] - col[2]) < tol) n++;
  return n;
}, [rgb, tol]);

async function drag(page, [x0, y0], [x1, y1], { steps = 10, during = null } = {}) {
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps);
    if (i === 2 && during) await during();
  }
  await page.mouse.up();
}

async function openBallGraph(options) {
  const page = await env.open('', options);
  await page.selectOption('#examples', 'ball');
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.some((t) => t.id === 'ball-y'));
  await page.evaluate(() => { window.app.pause(); window.app.setTime(0); });
  await page.locator('#timeline .tl-names').getByRole('button', { name: 'Ball', exact: true }).click();
  const graphButton = page.getByRole('button', { name: 'Graph', exact: true });
  assert.equal(await graphButton.getAttribute('aria-pressed'), 'false');
  await graphButton.click();
  assert.equal(await graphButton.getAttribute('aria-pressed'), 'true');
  await page.getByRole('region', { name: 'Graph' }).waitFor();
  await nextFrame(page);
  await nextFrame(page);
  return page;
}

test('Graph shows the Ball node’s tracks as curves; a key and a Bezier handle drag in absolute units; Ctrl+Z undoes', async () => {
  const page = await openBallGraph({ viewport: { width: 1400, height: 900 } });
  const region = page.getByRole('region', { name: 'Graph' });
  assert.ok(await region.isVisible());
  for (const name of ['Position x', 'Position y', 'Scale x', 'Scale y']) assert.ok(await region.getByRole('button', { name, exact: true }).isVisible(), name);
  // The curves are drawn in their colours: Position x red, Position y green.
  assert.ok(await colourCount(page, [0xdc, 0x26, 0x26]) > 200, 'red Position x curve');
  assert.ok(await colourCount(page, [0x16, 0xa3, 0x4a]) > 200, 'green Position y curve');

  // Drag the top of the first bounce (ball-y key 3: 1.1 s, -219.074) right and up.
  const doc0 = await getDoc(page);
  const k0 = track(doc0, 'ball-y').keys[3];
  const { camera } = await graphView(page);
  const from = await pageAt(page, [k0.time, k0.value]);
  const dx = 37, dy = -29;
  await drag(page, from, [from[0] + dx, from[1] + dy]);
  const k1 = track(await getDoc(page), 'ball-y').keys[3];
  const wantTime = Math.round((k0.time + dx / camera.zoom) * 30) / 30; // Snap is on: the nearest frame
  assert.ok(Math.abs(k1.time - wantTime) < 1e-9, `time ${k1.time}, wanted ${wantTime}`);
  const wantValue = k0.value + dy / camera.zoomY;
  assert.ok(Math.abs(k1.value - wantValue) <= 1 / Math.abs(camera.zoomY), `value ${k1.value}, wanted ${wantValue}`);
  // Its handles travelled with it.
  assert.ok(Math.abs(k1.out[0] - k1.time - (k0.out[0] - k0.time)) < 1e-6 && Math.abs(k1.out[1] - k1.value - (k0.out[1] - k0.value)) < 1e-6);
  assert.deepEqual((await graphView(page)).selection, { curveId: 'ball-y', keys: [3] });

  // Drag its out handle (shown: the key is selected) down; the in handle mirrors it (C1).
  const hOut = await pageAt(page, k1.out);
  await drag(page, hOut, [hOut[0] + 12, hOut[1] + 24]);
  const k2 = track(await getDoc(page), 'ball-y').keys[3];
  assert.ok(Math.abs(k2.out[0] - (k1.out[0] + 12 / camera.zoom)) < 1e-3, `handle time ${k2.out[0]}`);
  assert.ok(Math.abs(k2.out[1] - (k1.out[1] + 24 / camera.zoomY)) <= 1 / Math.abs(camera.zoomY), `handle value ${k2.out[1]}`);
  assert.ok(k2.out[1] < k1.out[1]);
  const slope = (a, b) => (b[1] - a[1]) / (b[0] - a[0]);
  assert.ok(Math.abs(slope(k2.in, [k2.time, k2.value]) - slope([k2.time, k2.value], k2.out)) < 1e-6, 'C1: one slope');
  // Ctrl+Z with the graph focused undoes the handle, then the key.
  await page.keyboard.press('Control+z');
  assert.deepEqual(track(await getDoc(page), 'ball-y').keys[3], k1);
  await page.keyboard.press('Control+z');
  assert.deepEqual(track(await getDoc(page), 'ball-y').keys[3], k0);
  // The stage followed: the pose at the playhead reads the same store.
  assert.deepEqual(page.errors, []);
});

test('wheel zooms time, Shift+wheel zooms values; Frame all fits every curve; Delete; type conversion; speed', async () => {
  const page = await openBallGraph({ viewport: { width: 1024, height: 768 } });
  const { rect } = await graphView(page);
  const mid = [rect.left + rect.width * 0.6, rect.top + rect.height * 0.6];
  await page.mouse.move(...mid);
  const a = (await graphView(page)).camera;
  await page.mouse.wheel(0, -300);
  await nextFrame(page);
  const b = (await graphView(page)).camera;
  assert.ok(b.zoom > a.zoom * 1.3, `time zoomed in: ${a.zoom} -> ${b.zoom}`);
  assert.equal(b.zoomY, a.zoomY);
  await page.keyboard.down('Shift');
  await page.mouse.wheel(0, 300);
  await page.keyboard.up('Shift');
  await nextFrame(page);
  const c = (await graphView(page)).camera;
  assert.equal(c.zoom, b.zoom);
  assert.ok(Math.abs(c.zoomY) < Math.abs(b.zoomY) / 1.3, `values zoomed out: ${b.zoomY} -> ${c.zoomY}`);
  // Frame all: every key of every shown track inside the plot, inside the rulers.
  await page.getByRole('region', { name: 'Graph' }).getByRole('button', { name: 'Frame all', exact: true }).click();
  const doc = await getDoc(page);
  const v = await graphView(page);
  const ball = doc.animation.tracks.filter((t) => t.node === 'ball');
  let lo = Infinity, hi = -Infinity;
  for (const t of ball) for (const k of t.keys) {
    const x = (k.time - v.camera.x) * v.camera.zoom, y = (k.value - v.camera.y) * v.camera.zoomY;
    assert.ok(x >= 52 && x <= v.rect.width && y >= 22 && y <= v.rect.height, `${t.id} ${k.time} at ${x}, ${y}`);
    lo = Math.min(lo, y); hi = Math.max(hi, y);
  }
  assert.ok(hi - lo > v.rect.height * 0.6, 'the values fill the height');

  // The ball-y key at 0.6 s lies on the Scale y key there (value 0 against 1 at this zoom): the
  // legend selects Position y first, whose keys then come first. Delete removes the clicked key.
  const n0 = track(doc, 'ball-y').keys.length;
  const k = track(doc, 'ball-y').keys[1];
  await page.getByRole('region', { name: 'Graph' }).getByRole('button', { name: 'Position y', exact: true }).click();
  await page.mouse.click(...await pageAt(page, [k.time, k.value]));
  assert.deepEqual((await graphView(page)).selection, { curveId: 'ball-y', keys: [1] });
  await page.keyboard.press('Delete');
  assert.equal(track(await getDoc(page), 'ball-y').keys.length, n0 - 1);
  assert.ok(track(await getDoc(page), 'ball-x'), 'other tracks stay');

  // Interpolation of the selected curve: Bezier to Hermite, with the message.
  await page.getByRole('combobox', { name: 'Interpolation' }).selectOption('hermite');
  assert.equal(track(await getDoc(page), 'ball-y').type, 'hermite');
  await page.getByText(/Position y is now Hermite/).waitFor();
  await page.keyboard.press('Control+z');

  // Speed: the ball moves; the graph shows its speed in units per second.
  const speed = page.getByRole('button', { name: 'Speed', exact: true });
  await speed.click();
  assert.equal(await speed.getAttribute('aria-pressed'), 'true');
  await nextFrame(page);
  assert.ok(await colourCount(page, [0xdb, 0x27, 0x77]) > 150, 'speed curve drawn');
  assert.ok(await page.getByRole('button', { name: 'Speed (units per second)' }).isVisible());
  await speed.click();
  // Graph off again: the key rows are back.
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  assert.equal(await page.getByRole('region', { name: 'Graph' }).count(), 0);
  assert.deepEqual(page.errors, []);
});
