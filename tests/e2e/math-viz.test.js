// The math of motion made visible (issue 16, section 3), used with the real mouse and keyboard:
// the Curvature comb and Arc length dots toggles of the Math panel (pixels of the overlay when on
// and off, the selected node's motion path comb), curvature at t, s(t), the four bases, and the
// Construction clip command from the panel and from the Animation menu (one undo step, the dots
// at the de Casteljau points at frame times).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

// An S: one inflection, at t = 1/2, the point (150, 0).
const S = [[0, 0], [100, -100], [200, 100], [300, 0]];
const sCurve = { id: 's', name: 'Ess', type: 'bezier', keys: [{ p: S[0], in: S[0], out: S[1], continuity: 'C0' }, { p: S[3], in: S[2], out: S[3], continuity: 'C0' }] };
const open = async (page, doc) => {
  await page.evaluate((d) => window.app.loadDocument(d), { format: 'spline-studio', version: 3, ...doc });
  await nextFrame(page);
};
// How many overlay pixels are within 40 of colour rgb (in a box around a world point, or all).
const countColour = (page, rgb, around = null, half = 10) => page.evaluate(({ rgb, around, half }) => {
  const canvas = document.querySelector('#overlay'), rect = canvas.getBoundingClientRect(), dpr = canvas.width / rect.width;
  let x = 0, y = 0, w = canvas.width, h = canvas.height;
  if (around) {
    const [px, py] = window.app.worldToScreen(around);
    x = Math.round((px - rect.left - half) * dpr); y = Math.round((py - rect.top - half) * dpr); w = h = Math.round(2 * half * dpr);
  }
  const d = window.app.overlayPixels(x, y, w, h);
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 200 && Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 40) n++;
  return n;
}, { rgb, around, half });
const TEAL = [13, 148, 136], ORANGE = [234, 88, 12], AMBER = [217, 119, 6], EMERALD = [5, 150, 105];

async function showMathOn(page, world) {
  await page.getByRole('button', { name: 'Show math', exact: true }).click();
  await clickWorld(page, world);
  await page.locator('#math-panel').getByText(/Segment 1 of 1 · Bezier/).waitFor();
}

test('Curvature comb: teeth, envelope and the inflection drawn when on and gone when off; kappa at t is the formula', async () => {
  const page = await env.open();
  await open(page, { curves: [sCurve] });
  await showMathOn(page, [75, -28.125]); // the point of the S at t = 0.25
  const panel = page.locator('#math-panel');
  // t = 0 with the keyboard, so the construction's dots are at the start, not on the inflection.
  const slider = panel.getByRole('slider', { name: 't' });
  await slider.focus();
  await page.keyboard.press('Home');
  const comb = panel.getByRole('button', { name: 'Curvature comb', exact: true });
  assert.equal(await comb.getAttribute('aria-pressed'), 'false');
  assert.equal(await countColour(page, TEAL), 0, 'no comb while off');
  assert.equal(await countColour(page, ORANGE, [150, 0]), 0, 'no inflection mark while off');
  await comb.click();
  assert.equal(await comb.getAttribute('aria-pressed'), 'true');
  assert.ok(await countColour(page, TEAL) > 200, 'the comb is drawn');
  assert.ok(await countColour(page, ORANGE, [150, 0]) > 10, 'the inflection at (150, 0) is marked');
  // Zoom in: the comb is scaled to the view, so its longest tooth stays the same on screen.
  const before = await countColour(page, TEAL);
  await page.locator('#stage').focus();
  await page.keyboard.press('Control+Equal');
  await nextFrame(page);
  const after = await countColour(page, TEAL);
  assert.ok(after > 0.5 * before, `the comb stays readable zoomed in (${before} -> ${after} pixels)`);
  // kappa at t = 0 by the formula: B'(0) = 3 (B - A), B''(0) = 6 (A - 2B + C).
  const d1 = [300, -300], d2 = [6 * (S[0][0] - 2 * S[1][0] + S[2][0]), 6 * (S[0][1] - 2 * S[1][1] + S[2][1])];
  const want = (d1[0] * d2[1] - d1[1] * d2[0]) / Math.hypot(...d1) ** 3;
  const shown = Number(await panel.locator('.math-kappa .math-num').getAttribute('data-value'));
  assert.ok(Math.abs(shown - want) <= 1e-12 * Math.abs(want), `kappa ${shown} vs ${want}`);
  await comb.click();
  assert.equal(await comb.getAttribute('aria-pressed'), 'false');
  assert.equal(await countColour(page, TEAL), 0, 'the comb is gone when off');
  assert.deepEqual(page.errors, []);
});

test('Curvature comb of the selected node\'s motion path', async () => {
  const page = await env.open();
  // A straight curve in a node that moves along an arc: only the motion path has curvature.
  const line = { id: 'l', name: 'Bar', type: 'bezier', keys: [{ p: [-20, 0], in: [-20, 0], out: [-20, 0], continuity: 'C0' }, { p: [20, 0], in: [20, 0], out: [20, 0], continuity: 'C0' }] };
  await open(page, {
    curves: [line],
    scene: { nodes: [{ id: 'n1', name: 'Mover', shape: { curves: ['l'] } }] },
    animation: { duration: 2, fps: 30, tracks: [
      { id: 't1', node: 'n1', channel: 'translate.x', type: 'hermite', keys: [{ time: 0, value: 0, in: 0, out: 200, continuity: 'C1' }, { time: 2, value: 300, in: 0, out: 0, continuity: 'C1' }] },
      { id: 't2', node: 'n1', channel: 'translate.y', type: 'hermite', keys: [{ time: 0, value: 0, in: 0, out: -300, continuity: 'C1' }, { time: 2, value: 0, in: 300, out: 0, continuity: 'C1' }] },
    ] },
  });
  await page.getByRole('button', { name: 'Show math', exact: true }).click();
  await clickWorld(page, [10, 0]); // the bar at time 0 selects its node
  await page.waitForFunction(() => window.app.getSelectedNode() === 'n1');
  assert.equal(await countColour(page, TEAL), 0);
  await page.locator('#math-panel').getByRole('button', { name: 'Curvature comb', exact: true }).click();
  assert.ok(await countColour(page, TEAL) > 100, 'the motion path has its comb');
  assert.deepEqual(page.errors, []);
});

test('Arc length dots: dots at equal t and equal arc length when on, with a legend; s(t) in the panel', async () => {
  const page = await env.open();
  await open(page, { curves: [sCurve] });
  await showMathOn(page, [75, -28.125]);
  const panel = page.locator('#math-panel');
  const dots = panel.getByRole('button', { name: 'Arc length dots', exact: true });
  assert.equal(await countColour(page, EMERALD), 0);
  assert.equal(await panel.getByText('equal arc length').isVisible(), false);
  await dots.click();
  assert.equal(await dots.getAttribute('aria-pressed'), 'true');
  assert.ok(await countColour(page, EMERALD) > 100, 'rings at equal arc length');
  assert.ok(await countColour(page, AMBER) > 50, 'dots at equal t');
  await panel.getByText('equal arc length').waitFor();
  // The S's speed is lowest at the ends: the t-dot at t = 0.1 lies before the first ring.
  const slider = panel.getByRole('slider', { name: 't' });
  await slider.focus();
  await page.keyboard.press('End');
  const s = Number(await panel.locator('.math-arc-values .math-num').first().getAttribute('data-value'));
  const L = await page.evaluate(async () => (await import('/src/splines/index.js')).length(window.app.getDocument().curves[0]));
  assert.ok(Math.abs(s - L) <= 1e-9 * L, `s(1) = ${s}, L = ${L}`);
  await panel.getByText(/\(100%\)/).waitFor();
  await dots.click();
  assert.equal(await countColour(page, EMERALD), 0, 'the dots are gone when off');
  assert.deepEqual(page.errors, []);
});

test('The four bases: the segment\'s G in each basis by M_to^-1 M_from, all exact', async () => {
  const page = await env.open();
  await open(page, { curves: [sCurve] });
  await showMathOn(page, [75, -28.125]);
  const cards = page.locator('#math-panel .math-basis-card');
  assert.deepEqual(await cards.evaluateAll((els) => els.map((e) => e.dataset.basis)), ['hermite', 'bezier', 'bspline', 'catmullRom']);
  assert.deepEqual(await cards.evaluateAll((els) => els.map((e) => e.dataset.exact)), ['true', 'true', 'true', 'true']);
  await page.locator('#math-panel .math-basis-card.own').getByText('Bezier (its own)').waitFor();
  // B-spline points of a Bezier segment: [6 -7 2 0; 0 2 -1 0; 0 -1 2 0; 0 2 -7 6] · G.
  const M = [6, -7, 2, 0, 0, 2, -1, 0, 0, -1, 2, 0, 0, 2, -7, 6];
  const want = [0, 1, 2, 3].map((r) => [0, 1].map((a) => M.slice(4 * r, 4 * r + 4).reduce((s, m, k) => s + m * S[k][a], 0)));
  const got = await page.locator('#math-panel [data-basis="bspline"] td.math-num').evaluateAll((tds) => tds.map((td) => Number(td.dataset.value)));
  assert.deepEqual(got, want.flat());
  // Hermite: (P0, P1, R0, R1) = (A, D, 3 (B - A), 3 (D - C)).
  const herm = await page.locator('#math-panel [data-basis="hermite"] td.math-num').evaluateAll((tds) => tds.map((td) => Number(td.dataset.value)));
  assert.deepEqual(herm, [0, 0, 300, 0, 300, -300, 300, -300]);
  // The section folds away with a click on its summary.
  const summary = page.locator('#math-panel .math-bases > summary');
  await summary.click();
  assert.equal(await cards.first().isVisible(), false);
  await summary.click();
  assert.equal(await cards.first().isVisible(), true);
  assert.deepEqual(page.errors, []);
});

test('Construction clip from the Math panel and the Animation menu: nodes and tracks, one undo step, exact at frames', async () => {
  const page = await env.open();
  await open(page, { curves: [sCurve] });
  await showMathOn(page, [75, -28.125]);
  const nodes0 = (await getDoc(page)).scene.nodes.length;
  await page.locator('#math-panel').getByRole('button', { name: 'Construction clip', exact: true }).click();
  await page.waitForFunction((n) => window.app.getDocument().scene.nodes.length > n, nodes0);
  let doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length - nodes0, 11);
  assert.ok(doc.animation.duration >= 3);
  // At frame 45 (1.5 s: t = 1/2) the red dot is the curve's point and S, T are level 2's.
  await page.evaluate(() => window.app.setTime(1.5));
  const pose = await page.evaluate(() => window.app.getPose());
  const at = (name) => { const n = doc.scene.nodes.find((x) => x.name === name), m = pose[n.id].matrix; return [m[0] * n.pivot[0] + m[2] * n.pivot[1] + m[4], m[1] * n.pivot[0] + m[3] * n.pivot[1] + m[5]]; };
  const L = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const P = L(S[0], S[1]), Q = L(S[1], S[2]), R = L(S[2], S[3]), Sp = L(P, Q), T = L(Q, R), X = L(Sp, T);
  for (const [name, p] of [['P', P], ['Q', Q], ['R', R], ['S', Sp], ['T', T], ['P(t)', X]]) {
    const q = at(name);
    assert.ok(Math.hypot(q[0] - p[0], q[1] - p[1]) <= 1e-9, `${name}: ${q} vs ${p}`);
  }
  // One undo step removes it; redo brings it back.
  await page.locator('#stage').focus();
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).scene.nodes.length, nodes0);
  await page.keyboard.press('Control+Shift+z');
  assert.equal((await getDoc(page)).scene.nodes.length, nodes0 + 11);
  // From the Animation menu, with the curve selected again.
  await page.keyboard.press('Control+z');
  await clickWorld(page, [75, -28.125]);
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: 'Construction clip' }).click();
  await page.waitForFunction((n) => window.app.getDocument().scene.nodes.length === n + 11, nodes0);
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes.filter((n) => n.name === 'Construction clip').length, 1);
  // Without a selected curve it says what to do and changes nothing.
  await page.evaluate(() => { window.app.select(null); window.app.selectNode(null); });
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: 'Construction clip' }).click();
  await page.getByText(/Select a curve first: Construction clip/).first().waitFor();
  assert.equal((await getDoc(page)).scene.nodes.length, nodes0 + 11);
  assert.deepEqual(page.errors, []);
});

test('on a small window the toggles are in the Inspector drawer', async () => {
  const page = await env.open('', { viewport: { width: 800, height: 600 } });
  await open(page, { curves: [sCurve] });
  await page.locator('#stage').focus();
  await page.keyboard.press('m'); // Show math (its button is in the toolbar's More menu here)
  await clickWorld(page, [75, -28.125]);
  const inspector = page.getByRole('button', { name: 'Inspector', exact: true });
  if (await inspector.isVisible()) await inspector.click();
  const comb = page.locator('#math-panel').getByRole('button', { name: 'Curvature comb', exact: true });
  await comb.scrollIntoViewIfNeeded();
  await comb.click();
  assert.equal(await comb.getAttribute('aria-pressed'), 'true');
  assert.deepEqual(page.errors, []);
});
