// Issue 16 with the real mouse: a Catmull-Rom curve's Parameterization in the inspector (the
// shape on the canvas changes, the Math panel shows the segment's own matrix), a Bezier key made
// Curvature (G2) from the Continuity menu (equal curvature on both sides; an inflection refused
// with the reason), a track's Timing in the timeline header, and Constant speed in the node
// inspector. Each is one undo step.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

// A zigzag of unevenly spaced keys: the uniform curve loops at the short segment, centripetal not.
const zigzag = { id: 'z', name: 'Zigzag', type: 'catmull-rom', closed: false, style: { stroke: '#1f2937', fill: 'none', width: 3 },
  keys: [[-300, 0], [0, 0], [20, 10], [320, 0]].map((p) => ({ p, continuity: 'C1' })) };
// An arc of Bezier keys (bending one way) and an S (an inflection at its middle key).
const arc = { id: 'a', name: 'Arc', type: 'bezier', closed: false, keys: [
  { p: [-200, 200], in: [-200, 200], out: [-180, 120], continuity: 'C0' },
  { p: [0, 100], in: [-70, 100], out: [40, 100], continuity: 'C1' },
  { p: [200, 200], in: [180, 120], out: [200, 200], continuity: 'C0' },
] };
const ess = { id: 's', name: 'S', type: 'bezier', closed: false, keys: [
  { p: [-200, 300], in: [-200, 300], out: [-150, 260], continuity: 'C0' },
  { p: [0, 300], in: [-40, 300], out: [40, 300], continuity: 'C1' },
  { p: [200, 300], in: [150, 340], out: [200, 300], continuity: 'C0' },
] };
const docOf = (curves, extra = {}) => ({ format: 'spline-studio', version: 3, curves, ...extra });

async function open(doc) {
  const page = await env.open();
  await page.evaluate((d) => window.app.loadDocument(d), doc);
  await nextFrame(page);
  return page;
}
const stageHash = (page) => page.evaluate(() => {
  const c = document.querySelector('#scene'), d = window.app.stagePixels(0, 0, c.width, c.height);
  let h = 0;
  for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) % 1000000007;
  return h;
});

test('Parameterization: a Catmull-Rom curve becomes centripetal from the inspector; the canvas and the Math panel follow; undo', async () => {
  const page = await open(docOf([zigzag]));
  const select = page.getByRole('combobox', { name: 'Parameterization' });
  assert.equal(await select.isVisible(), false, 'hidden until a Catmull-Rom curve is selected');
  await clickWorld(page, [-150, 0]);
  await page.waitForFunction(() => window.app.getSelection().curveId === 'z');
  assert.equal(await select.inputValue(), 'uniform');
  const before = await stageHash(page);
  await select.selectOption('centripetal');
  assert.equal((await getDoc(page)).curves[0].parameterization, 'centripetal');
  await nextFrame(page);
  assert.notEqual(await stageHash(page), before, 'the curve is drawn with its new shape');
  // The Math panel: the segment's own matrix and knots.
  await page.getByRole('button', { name: 'Show math' }).click();
  await clickWorld(page, [-150, 0]);
  const caption = page.locator('.math-eq .math-caption');
  await page.waitForFunction(() => document.querySelector('.math-eq .math-caption')?.textContent.includes('centripetal'));
  assert.match(await caption.textContent(), /Catmull-Rom \(centripetal\) matrix/);
  assert.match(await page.locator('.math-knots').textContent(), /Knot intervals/);
  // The panel's coefficients are the curve's own (compiled in the page by the core).
  const [shown, compiled] = await page.evaluate(async () => {
    const S = await import('/src/splines/index.js');
    const c = window.app.getDocument().curves[0];
    const cells = [...document.querySelectorAll('.math-coef td[data-axis="x"]')].map((td) => Number(td.dataset.value));
    return [cells, Array.from(S.compile(c).coef.slice(0, 4))];
  });
  assert.equal(shown.length, 4);
  shown.forEach((v, k) => assert.ok(Math.abs(v - compiled[k]) < 1e-9 * Math.max(1, Math.abs(compiled[k])), `coefficient ${k}`));
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves[0].parameterization, undefined);
  await page.waitForFunction(() => document.querySelector('#parameterization').value === 'uniform');
});

test('Curvature (G2) from the Continuity menu: equal curvature on both sides of the key; an inflection is refused with the reason', async () => {
  const page = await open(docOf([arc, ess]));
  await clickWorld(page, [0, 100]); // selects the curve, then the key
  await clickWorld(page, [0, 100]);
  await page.waitForFunction(() => { const s = window.app.getSelection(); return s.curveId === 'a' && s.keys.length === 1 && s.keys[0] === 1; });
  const menu = page.getByRole('combobox', { name: 'Continuity' });
  assert.ok((await menu.locator('option').allTextContents()).includes('Curvature (G2)'));
  await menu.selectOption('G2');
  const k = await page.evaluate(() => {
    const c = window.app.getDocument().curves[0], [p, k, n] = c.keys;
    const sub = (a, b) => [a[0] - b[0], a[1] - b[1]], cross = (a, b) => a[0] * b[1] - a[1] * b[0], len = (a) => Math.hypot(a[0], a[1]);
    const d1 = sub(k.p, k.in).map((v) => 3 * v), d2 = [0, 1].map((i) => 6 * (k.p[i] - 2 * k.in[i] + p.out[i]));
    const e1 = sub(k.out, k.p).map((v) => 3 * v), e2 = [0, 1].map((i) => 6 * (k.p[i] - 2 * k.out[i] + n.in[i]));
    return { continuity: k.continuity, left: cross(d1, d2) / len(d1) ** 3, right: cross(e1, e2) / len(e1) ** 3 };
  });
  assert.equal(k.continuity, 'G2');
  assert.ok(Math.abs(k.left - k.right) <= 1e-9 * Math.abs(k.left), `curvature ${k.left} and ${k.right}`);
  // The S: refused, with the reason, and nothing changed.
  const before = await getDoc(page);
  await clickWorld(page, [0, 300]);
  await clickWorld(page, [0, 300]);
  await page.waitForFunction(() => { const s = window.app.getSelection(); return s.curveId === 's' && s.keys[0] === 1; });
  await menu.selectOption('G2');
  await page.locator('.toast').filter({ hasText: 'cannot have continuous curvature (G2)' }).waitFor();
  assert.match(await page.locator('.toast').filter({ hasText: 'G2' }).textContent(), /bends one way before it and the other way after it/);
  assert.deepEqual((await getDoc(page)).curves[1], before.curves[1]);
  assert.equal(await menu.inputValue(), 'C1', 'the menu shows the key\'s continuity again');
});

const square = { id: 'b', name: 'Ball', type: 'bezier', closed: true, style: { stroke: '#1f2937', fill: '#fca5a5', width: 2 },
  keys: [[0, 0], [40, 0], [40, 40], [0, 40]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) };
const animated = docOf([square], {
  scene: { nodes: [{ id: 'n', name: 'Ball', shape: { curves: ['b'] }, pivot: [20, 20] }] },
  animation: { duration: 3, fps: 30, loop: true, tracks: [
    { id: 'tx', node: 'n', channel: 'translate.x', type: 'catmull-rom', keys: [{ time: 0, value: 0 }, { time: 1, value: 40 }, { time: 1.25, value: 120 }, { time: 3, value: 240 }] },
    { id: 'ty', node: 'n', channel: 'translate.y', type: 'hermite', keys: [{ time: 0, value: 0, out: 100 }, { time: 3, value: 0, in: -100 }] },
  ] },
});

test('Timing in the timeline header: a Catmull-Rom track goes back to version 2\'s uniform timing and back', async () => {
  const page = await open(animated);
  await page.getByRole('button', { name: 'Ball', exact: true }).first().click();
  await page.getByRole('button', { name: 'Position x track of Ball' }).click();
  const timing = page.getByRole('combobox', { name: 'Timing' });
  await timing.waitFor();
  assert.equal(await timing.inputValue(), 'time');
  await timing.selectOption('uniform');
  assert.equal((await getDoc(page)).animation.tracks[0].timing, 'uniform');
  // The motion: the old hitch at 1 s (6 in, 24 out: here 40 / 2 and 120 / 2 per segment).
  const v = await page.evaluate(async () => {
    const A = await import('/src/anim/index.js'), t = window.app.getDocument().animation.tracks[0], h = 1e-4;
    return [(A.valueAt(t, 1) - A.valueAt(t, 1 - h)) / h, (A.valueAt(t, 1 + h) - A.valueAt(t, 1)) / h];
  });
  assert.ok(Math.abs(v[0] - 60) < 0.1 && Math.abs(v[1] - 240) < 0.1, `velocities ${v}`);
  const knots = page.getByRole('combobox', { name: 'Track parameterization' });
  await knots.selectOption('centripetal');
  assert.equal((await getDoc(page)).animation.tracks[0].parameterization, 'centripetal');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  const t = (await getDoc(page)).animation.tracks[0];
  assert.equal(t.timing ?? 'time', 'time');
  assert.equal(t.parameterization, undefined);
});

test('Constant speed: the node inspector\'s button re-times the motion; one undo step brings the tracks back', async () => {
  const page = await open(animated);
  await page.getByRole('button', { name: 'Ball', exact: true }).first().click();
  const button = page.getByRole('button', { name: 'Constant speed' });
  await button.click();
  await page.locator('.toast').filter({ hasText: 'moves at a constant' }).waitFor();
  const doc = await getDoc(page);
  assert.deepEqual(doc.animation.tracks.map((t) => t.channel), ['path']);
  const speeds = await page.evaluate(async () => {
    const A = await import('/src/anim/index.js'), d = window.app.getDocument(), h = 1e-5, out = [];
    for (let q = 1; q < 60; q++) {
      const t = (3 * q) / 60, a = A.poseAt(d, t - h).n.translate, b = A.poseAt(d, t + h).n.translate;
      out.push(Math.hypot(b[0] - a[0], b[1] - a[1]) / (2 * h));
    }
    return out;
  });
  assert.ok((Math.max(...speeds) - Math.min(...speeds)) / Math.max(...speeds) < 1e-6, `speeds ${Math.min(...speeds)} to ${Math.max(...speeds)}`);
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).animation.tracks.map((t) => t.id), ['tx', 'ty']);
});
