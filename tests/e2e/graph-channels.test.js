// The graph's value axis (issue 15, defect 10), with the real mouse and keyboard on the ball
// example: Normalize scales each curve to -1..1 (a position of -420..0 and a scale of 0.6..1.34
// read side by side) while edits keep real values; the channel list shows, hides and solos each
// track, and the visible curves are framed when that changes; a handle dragged past the plot's
// edge pans the view and stays in it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, frames } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const track = (doc, id) => doc.animation.tracks.find((t) => t.id === id);
const TOP = 22; // the graph's top ruler (src/editor/graph/editor.js MARGINS)

const graphView = (page) => page.evaluate(async () => {
  const { graphOf } = await import('/src/editor/graph/graph.js');
  const g = graphOf(document.querySelector('#timeline'));
  const r = g.plot.querySelector('.gr-over').getBoundingClientRect();
  return { camera: g.editor.camera, rect: { left: r.left, top: r.top, width: r.width, height: r.height }, shown: g.editor.doc.curves.map((c) => c.id), selection: g.editor.copySelection() };
});
/** Page point of a (time, shown value) of the graph. */
async function pageAt(page, [t, v]) {
  const { camera: c, rect } = await graphView(page);
  return [rect.left + (t - c.x) * c.zoom, rect.top + (v - c.y) * c.zoomY];
}
/** How many pixel rows of the graph's base canvas hold a colour (r, g, b): how tall its curve is drawn. */
const rowsOf = (page, rgb, tol = 60) => page.evaluate(([col, tol]) => {
  const c = document.querySelector('#timeline .gr-base');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let rows = 0;
  for (let y = 24; y < c.height; y++) {
    for (let x = 54; x < c.width; x++) {
      const i = (y * c.width + x) * 4;
      if (Math.abs(d[i] - col[0]) + Math.abs(d[i + 1] - col[1]) + Math.abs(d[i + 2] - col[2]) < tol) { rows++; break; }
    }
  }
  return rows;
}, [rgb, tol]);
const ORANGE = [0xea, 0x58, 0x0c], GREEN = [0x16, 0xa3, 0x4a], RED = [0xdc, 0x26, 0x26];

async function openBallGraph() {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.selectOption('#examples', 'ball');
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.some((t) => t.id === 'ball-y'));
  await page.evaluate(() => { window.app.pause(); window.app.setTime(0); });
  await page.locator('#timeline .tl-names').getByRole('button', { name: 'Ball', exact: true }).click();
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  await page.getByRole('region', { name: 'Graph' }).waitFor();
  await frames(page, 3);
  return page;
}
const graph = (page) => page.getByRole('region', { name: 'Graph' });

/** The largest and smallest value of a track's function between its keys, sampled densely by the runtime. */
const rangeOf = (page, id) => page.evaluate(async (tid) => {
  const { valueAt } = await import('/src/anim/tracks.js');
  const t = window.app.getDocument().animation.tracks.find((x) => x.id === tid);
  const a = t.keys[0].time, b = t.keys[t.keys.length - 1].time;
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i <= 4000; i++) { const v = valueAt(t, a + ((b - a) * i) / 4000); lo = Math.min(lo, v); hi = Math.max(hi, v); }
  return { lo, hi };
}, id);

test('Normalize: every curve scaled to -1..1 and drawn tall; dragging a key and typing a value still edit real values', async () => {
  const page = await openBallGraph();
  const flat = await rowsOf(page, ORANGE);
  const normalize = graph(page).getByRole('button', { name: 'Normalize' });
  assert.equal(await normalize.getAttribute('aria-pressed'), 'false');
  await normalize.click();
  assert.equal(await normalize.getAttribute('aria-pressed'), 'true');
  await frames(page, 3);
  const v = await graphView(page);
  const tall = await rowsOf(page, ORANGE);
  assert.ok(flat < 12 && tall > (v.rect.height - TOP) * 0.5, `Scale x was ${flat} px tall, normalized ${tall} px (plot ${v.rect.height - TOP})`);
  assert.ok(await rowsOf(page, GREEN) > (v.rect.height - TOP) * 0.5, 'Position y is as tall');
  // Framed: the -1..1 band fills the plot's height.
  const yTop = (1 - v.camera.y) * v.camera.zoomY, yBottom = (-1 - v.camera.y) * v.camera.zoomY;
  assert.ok(yTop >= TOP && yBottom <= v.rect.height && yBottom - yTop > (v.rect.height - TOP) * 0.6, `-1..1 at ${yTop}..${yBottom}`);

  // Drag Position y's key at 1.1 s (shown at its normalized value) up by 30 px: the real value
  // moves by 30 px of -1..1, times the track's half range.
  const doc0 = await getDoc(page);
  const { lo, hi } = await rangeOf(page, 'ball-y');
  const half = (hi - lo) / 2, mid = (hi + lo) / 2;
  const k0 = track(doc0, 'ball-y').keys[3];
  await graph(page).getByRole('button', { name: 'Position y', exact: true }).click();
  const from = await pageAt(page, [k0.time, (k0.value - mid) / half]);
  const cam = (await graphView(page)).camera;
  await page.mouse.move(...from);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(from[0], from[1] - 5 * i);
  await page.mouse.up();
  const doc1 = await getDoc(page);
  const k1 = track(doc1, 'ball-y').keys[3];
  const want = k0.value + ((-30 / cam.zoomY) * half);
  assert.ok(Math.abs(k1.value - want) <= (1.5 * half) / Math.abs(cam.zoomY), `real value ${k1.value}, wanted ${want}`);
  assert.equal(k1.time, k0.time, 'a vertical drag keeps the time');
  // Every other key, handle and track is exactly as it was (no rounding through the scaling).
  const others = (d) => d.animation.tracks.map((t) => (t.id === 'ball-y' ? { ...t, keys: t.keys.filter((_, i) => i !== 3) } : t));
  assert.deepEqual(others(doc1), others(doc0));
  // The Value field shows and sets the real value, exactly.
  const value = graph(page).getByRole('textbox', { name: 'Key value' });
  assert.equal(Number(await value.inputValue()), Number(k1.value.toFixed(2)), 'to the channel precision (0.01 for a position)');
  await value.fill('-150.25');
  await page.keyboard.press('Enter');
  assert.equal(track(await getDoc(page), 'ball-y').keys[3].value, -150.25);
  // Two undo steps: back to the start, exactly.
  await page.locator('#timeline .gr-plot').focus();
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  assert.deepEqual(track(await getDoc(page), 'ball-y'), track(doc0, 'ball-y'));
  assert.deepEqual(page.errors, []);
});

test('the channel list: hide and show a channel, solo one; the visible curves are framed each time', async () => {
  const page = await openBallGraph();
  const list = graph(page).getByRole('list', { name: 'Channels' });
  for (const name of ['Position x', 'Position y', 'Scale x', 'Scale y']) {
    assert.equal(await list.getByRole('button', { name: `Show ${name}` }).getAttribute('aria-pressed'), 'true');
    assert.equal(await list.getByRole('button', { name: `Solo ${name}` }).getAttribute('aria-pressed'), 'false');
  }
  // Hide Position x (the 0-1500 line) and Position y: the scale curves are framed, drawn tall.
  const before = await rowsOf(page, ORANGE);
  await list.getByRole('button', { name: 'Show Position x' }).click();
  await list.getByRole('button', { name: 'Show Position y' }).click();
  await frames(page, 3);
  assert.equal(await list.getByRole('button', { name: 'Show Position x' }).getAttribute('aria-pressed'), 'false');
  let v = await graphView(page);
  assert.deepEqual(v.shown, ['ball-squash-x', 'ball-squash-y']);
  assert.equal(await rowsOf(page, RED), 0, 'Position x is not drawn');
  const after = await rowsOf(page, ORANGE);
  assert.ok(before < 12 && after > (v.rect.height - TOP) * 0.4, `Scale x framed: ${before} -> ${after} px`);
  // Solo Position y: it alone is drawn (though it was hidden), framed.
  await list.getByRole('button', { name: 'Solo Position y' }).click();
  await frames(page, 3);
  v = await graphView(page);
  assert.deepEqual(v.shown, ['ball-y']);
  assert.equal(await rowsOf(page, ORANGE), 0);
  const doc = await getDoc(page);
  const ys = track(doc, 'ball-y').keys.map((k) => (k.value - v.camera.y) * v.camera.zoomY);
  assert.ok(Math.min(...ys) >= TOP && Math.max(...ys) <= v.rect.height && Math.max(...ys) - Math.min(...ys) > (v.rect.height - TOP) * 0.6, 'Position y is framed');
  // Solo off: back to the hidden state (Position x and y hidden).
  await list.getByRole('button', { name: 'Solo Position y' }).click();
  assert.deepEqual((await graphView(page)).shown, ['ball-squash-x', 'ball-squash-y']);
  await list.getByRole('button', { name: 'Show Position x' }).click();
  assert.deepEqual((await graphView(page)).shown, ['ball-x', 'ball-squash-x', 'ball-squash-y']);
  assert.deepEqual(page.errors, []);
});

test('a Bezier handle dragged past the top of the plot pans the view and stays in it; one undo step', async () => {
  const page = await openBallGraph();
  const list = graph(page).getByRole('list', { name: 'Channels' });
  await list.getByRole('button', { name: 'Solo Position y' }).click();
  await frames(page, 3);
  const doc0 = await getDoc(page);
  const k = track(doc0, 'ball-y').keys[3];
  await page.mouse.click(...await pageAt(page, [k.time, k.value])); // select the key: its handles show
  assert.deepEqual((await graphView(page)).selection, { curveId: 'ball-y', keys: [3] });
  const v0 = await graphView(page);
  const topValue = v0.camera.y + TOP / v0.camera.zoomY; // the value at the plot's top edge
  const from = await pageAt(page, k.out);
  await page.mouse.move(...from);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(from[0] + 2 * i, from[1] + ((v0.rect.top - 40 - from[1]) * i) / 8);
  // Held above the plot: the view pans up until the handle is well past the old top, and it is in view.
  await page.waitForFunction(async (want) => {
    const h = window.app.getDocument().animation.tracks.find((t) => t.id === 'ball-y').keys[3].out[1];
    return h > want;
  }, topValue + 60 / Math.abs(v0.camera.zoomY), { timeout: 30000 });
  // The camera and the handle read together (the view goes on panning between two reads).
  const { camera: cam1, live, height } = await page.evaluate(async () => {
    const { graphOf } = await import('/src/editor/graph/graph.js');
    const g = graphOf(document.querySelector('#timeline'));
    const out = window.app.getDocument().animation.tracks.find((t) => t.id === 'ball-y').keys[3].out;
    return { camera: g.editor.camera, live: out, height: g.plot.querySelector('.gr-over').getBoundingClientRect().height };
  });
  const v1 = { camera: cam1, rect: { height } };
  const y = (live[1] - v1.camera.y) * v1.camera.zoomY;
  assert.ok(v1.camera.y > v0.camera.y, 'the view panned up');
  assert.ok(y >= TOP - 3 && y <= v1.rect.height, `the dragged handle is in view at y ${y}`);
  await page.mouse.up();
  const doc1 = await getDoc(page);
  assert.ok(track(doc1, 'ball-y').keys[3].out[1] > topValue, 'the handle went past the old top');
  await page.locator('#timeline .gr-plot').focus();
  await page.keyboard.press('Control+z');
  assert.deepEqual(track(await getDoc(page), 'ball-y'), track(doc0, 'ball-y'), 'one undo step');
  assert.deepEqual(page.errors, []);
});
