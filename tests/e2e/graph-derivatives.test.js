// Velocity and acceleration under the graph (issue 16, section 3), with the real mouse on the ball
// example whose Position x is made an unevenly keyed Catmull-Rom track (smooth keys: C1 in time)
// and with a linear Rotation track added (corners: C0). The toggle draws two strips below the
// value curves (pixels of the channels' colours there, none when off); hovering a corner key in
// the velocity strip names its jump with the numbers of the math (anim/derivatives.js); the key
// inspector shows each key's class measured in time beside the continuity chosen; in a small
// window the toggle is in the graph's More menu.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { frames } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const X_KEYS = [[0, -90], [1, -50], [1.25, 30], [3, 120], [4.5, 90]];
const TURN_KEYS = [[0, 0], [0.6, 40], [2, 60], [3.4, -30]];
const RED = [0xdc, 0x26, 0x26], GREEN = [0x16, 0xa3, 0x4a], BLUE = [0x25, 0x63, 0xeb];

async function openGraph(width, height) {
  const page = await env.open('', { viewport: { width, height } });
  await page.selectOption('#examples', 'ball');
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.some((t) => t.id === 'ball-y'));
  await page.evaluate(([xKeys, turnKeys]) => {
    window.app.pause(); window.app.setTime(0);
    const d = structuredClone(window.app.getDocument());
    Object.assign(d.animation.tracks.find((t) => t.id === 'ball-x'), { type: 'catmull-rom', keys: xKeys.map(([time, value]) => ({ time, value, continuity: 'C1' })) });
    d.animation.tracks.push({ id: 'ball-turn', node: 'ball', channel: 'rotate', type: 'linear', extrapolate: 'hold', keys: turnKeys.map(([time, value]) => ({ time, value, continuity: 'C0' })) });
    window.app.loadDocument(d);
  }, [X_KEYS, TURN_KEYS]);
  const timeline = page.getByRole('button', { name: 'Timeline', exact: true });
  if (await timeline.isVisible()) await timeline.click();
  await page.locator('#timeline .tl-names').getByRole('button', { name: 'Ball', exact: true }).click();
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  await page.getByRole('region', { name: 'Graph' }).waitFor();
  await frames(page, 3);
  return page;
}
const graph = (page) => page.getByRole('region', { name: 'Graph' });

/** The graph's camera and the page rectangles of the value canvas and the strips canvas. */
const view = (page) => page.evaluate(async () => {
  const { graphOf } = await import('/src/editor/graph/graph.js');
  const g = graphOf(document.querySelector('#timeline'));
  const box = (el) => { const r = el.getBoundingClientRect(); return { left: r.left, top: r.top, width: r.width, height: r.height, bottom: r.bottom }; };
  const d = document.querySelector('#timeline .gr-dbase');
  return { camera: g.editor.camera, value: box(document.querySelector('#timeline .gr-base')), strips: d.offsetParent ? box(d) : null };
});

/** Rows [top, bottom) of a canvas in CSS px: how many columns hold a colour near rgb. */
const colourIn = (page, selector, rgb, [top, bottom]) => page.evaluate(([sel, col, top, bottom]) => {
  const c = document.querySelector(sel), k = c.width / c.getBoundingClientRect().width;
  const y0 = Math.round(top * k), y1 = Math.round(bottom * k);
  if (!(y1 > y0)) return 0;
  const d = c.getContext('2d').getImageData(0, y0, c.width, y1 - y0).data;
  let n = 0;
  for (let x = Math.round(60 * k); x < c.width; x++) {
    for (let y = 0; y < y1 - y0; y++) {
      const i = (y * c.width + x) * 4;
      if (Math.abs(d[i] - col[0]) + Math.abs(d[i + 1] - col[1]) + Math.abs(d[i + 2] - col[2]) < 60) { n++; break; }
    }
  }
  return n;
}, [selector, rgb, top, bottom]);

/** What the math says of a key: anim/derivatives.js on the document's track. */
const mathOf = (page, id, index) => page.evaluate(async ([tid, i]) => {
  const { keyContinuity } = await import('/src/anim/derivatives.js');
  const t = window.app.getDocument().animation.tracks.find((x) => x.id === tid);
  return keyContinuity(t, i, { rel: 1e-9 });
}, [id, index]);

test('the toggle draws velocity and acceleration under the value curves, on their own axes; off, nothing is there', async () => {
  const page = await openGraph(1400, 900);
  const toggle = graph(page).getByRole('button', { name: 'Velocity and acceleration' });
  assert.equal(await toggle.getAttribute('aria-pressed'), 'false');
  const before = await view(page);
  assert.equal(before.strips, null, 'no strips while off');
  await toggle.click();
  await page.waitForFunction(() => document.querySelector('#timeline .gr-dbase')?.offsetParent && document.querySelector('#timeline .gr-dbase').width > 0);
  await frames(page, 3);
  assert.equal(await toggle.getAttribute('aria-pressed'), 'true');
  const on = await view(page);
  assert.ok(on.strips.top >= on.value.bottom - 1, `the strips (top ${on.strips.top}) are below the value curves (bottom ${on.value.bottom})`);
  assert.ok(on.strips.height > 120, `the strips have room (${on.strips.height} px)`);
  // Same time axis: the strips' canvas starts where the value canvas does and is as wide.
  assert.ok(Math.abs(on.strips.left - on.value.left) < 1 && Math.abs(on.strips.width - on.value.width) < 1);
  const half = on.strips.height / 2;
  for (const [name, rgb] of [['Position x', RED], ['Position y', GREEN], ['Rotation', BLUE]]) {
    assert.ok(await colourIn(page, '#timeline .gr-dbase', rgb, [0, half]) > 200, `${name}'s velocity is drawn in the top strip`);
  }
  assert.ok(await colourIn(page, '#timeline .gr-dbase', GREEN, [half, 2 * half]) > 200, 'Position y\'s acceleration is drawn in the bottom strip');
  // Off again: the strips go and the value curves take the room back.
  await toggle.click();
  await page.waitForFunction(() => !document.querySelector('#timeline .gr-dbase').offsetParent);
  await page.waitForFunction((h) => document.querySelector('#timeline .gr-base').getBoundingClientRect().height > h + 50, on.value.height);
  assert.equal((await view(page)).strips, null);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('hovering a corner key in the velocity strip names its jump; measured classes are the math\'s (C1 Catmull-Rom, C0 linear)', async () => {
  const page = await openGraph(1400, 900);
  await graph(page).getByRole('button', { name: 'Velocity and acceleration' }).click();
  // Rotation alone (solo), selected: its keys are the only marks.
  await graph(page).getByRole('button', { name: 'Solo Rotation' }).click();
  await graph(page).getByRole('button', { name: 'Rotation', exact: true }).click();
  await page.waitForFunction(() => document.querySelector('#timeline .gr-dbase')?.width > 0);
  await frames(page, 3);
  let v = await view(page);
  const xOf = (t) => v.value.left + (t - v.camera.x) * v.camera.zoom;
  // The key at 0.6 s is a corner: 40 / 0.6 = 66.7 deg/s before, 20 / 1.4 = 14.3 after.
  const tooltip = page.getByRole('tooltip');
  await page.mouse.move(xOf(0.6) + 2, v.strips.top + v.strips.height * 0.3);
  await tooltip.waitFor();
  assert.equal(await tooltip.innerText(), 'velocity jumps 66.7 -> 14.3 deg/s: C0 in time (chosen: Corner (C0))');
  const turn = await mathOf(page, 'ball-turn', 1);
  assert.equal(turn.measured, 'C0');
  assert.ok(Math.abs(turn.velocity[0] - 40 / 0.6) < 1e-9 && Math.abs(turn.velocity[1] - 20 / 1.4) < 1e-9);
  // Away from keys: no label.
  await page.mouse.move(xOf(1.3), v.strips.top + v.strips.height * 0.3);
  await tooltip.waitFor({ state: 'hidden' });
  // Click the key at 2 s in the value plot: the inspector shows it C0 in time, as the math.
  const yOf = (value) => v.value.top + (value - v.camera.y) * v.camera.zoomY;
  await page.mouse.click(xOf(2), yOf(60));
  const measured = graph(page).locator('.gr-measured');
  await page.waitForFunction(() => !document.querySelector('#timeline .gr-measured').hidden);
  assert.equal(await measured.innerText(), 'in time: C0');
  assert.equal((await mathOf(page, 'ball-turn', 2)).measured, 'C0');

  // Position x, a Catmull-Rom track on uneven keys with every key smooth: C1 in time at 1 s.
  await graph(page).getByRole('button', { name: 'Solo Rotation' }).click();
  await graph(page).getByRole('button', { name: 'Solo Position x' }).click();
  await graph(page).getByRole('button', { name: 'Position x', exact: true }).click();
  await graph(page).getByRole('button', { name: 'Frame all' }).click();
  await frames(page, 3);
  v = await view(page);
  await page.mouse.click(xOf(1), yOf(-50));
  await page.waitForFunction(() => window.app.getSelection().keys?.length === 1 || !document.querySelector('#timeline .gr-measured').hidden);
  await page.waitForFunction(() => document.querySelector('#timeline .gr-measured').textContent === 'in time: C1');
  const x1 = await mathOf(page, 'ball-x', 1);
  assert.equal(x1.measured, 'C1');
  assert.ok(Math.abs(x1.velocity[0] - x1.velocity[1]) <= 1e-9 * Math.abs(x1.velocity[0]), 'one velocity on both sides');
  assert.ok(Math.abs(x1.acceleration[0] - x1.acceleration[1]) > 1, 'the acceleration jumps (uneven keys)');
  // The key's label in the value plot, and its acceleration jump in the lower strip.
  await page.mouse.move(xOf(1), yOf(-50));
  await page.waitForFunction(() => /C1 in time/.test(document.querySelector('#timeline .gr-tip').textContent));
  // (Its velocity: the chord of its neighbours, 120 / 1.25 = 96 units/s.)
  assert.match(await tooltip.innerText(), /^velocity 96 units\/s on both sides; acceleration jumps -?[\d.]+ -> -?[\d.]+ units\/s²: C1 in time \(chosen: Smooth \(C1\)\)$/);
  await page.mouse.move(xOf(1) + 1, v.strips.top + v.strips.height * 0.75);
  await page.waitForFunction(() => /^acceleration jumps/.test(document.querySelector('#timeline .gr-tip').textContent));
  const text = await tooltip.innerText();
  const [, a, b] = text.match(/^acceleration jumps (-?[\d.]+) -> (-?[\d.]+) units\/s²: C1 in time/);
  assert.ok(Math.abs(Number(a) - x1.acceleration[0]) <= 0.005 && Math.abs(Number(b) - x1.acceleration[1]) <= 0.005, `${text} vs ${x1.acceleration}`);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('800 x 600: the toggle is in the graph\'s More menu and the strips are drawn', async () => {
  const page = await openGraph(800, 600);
  const toggle = graph(page).getByRole('button', { name: 'Velocity and acceleration' });
  if (!(await toggle.isVisible())) await graph(page).getByRole('button', { name: 'More graph controls' }).click();
  await toggle.click();
  await page.waitForFunction(() => document.querySelector('#timeline .gr-dbase')?.offsetParent && document.querySelector('#timeline .gr-dbase').width > 0);
  await frames(page, 3);
  assert.equal(await toggle.getAttribute('aria-pressed'), 'true');
  const v = await view(page);
  assert.ok(v.strips.top >= v.value.bottom - 1 && v.strips.height > 80, `strips ${JSON.stringify(v.strips)}`);
  assert.ok(await colourIn(page, '#timeline .gr-dbase', GREEN, [0, v.strips.height / 2]) > 100);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
