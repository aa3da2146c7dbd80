// The animator's renderer in Chromium (src/anim/render): both back ends, forced, draw the same
// frame (filled and stroked closed curves, an even-odd compound with a hole, nonzero compounds,
// an open stroke, rotated and non-uniformly scaled matrices, alpha 0.5, a hidden curve, skipped
// segments) to within antialiasing; fills and holes are exact; a lost WebGL context falls back to
// Canvas2D at once and comes back when restored. The page is the bare bench page: the renderer
// needs no app, so these tests do not wait for one to boot.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { CIRCLE_SOURCE, thinStrokes } from './anim-compare.js';

let env, page;
before(async () => {
  env = await setup();
  page = await env.openBare('bench/anim.html', { viewport: { width: 800, height: 600 } });
});
after(async () => { await env?.close(); });

// The scene, built in the page (a function body, so it has no closure over test code).
const SCENE = `
const P = (x, y) => [x, y];
const poly = (id, pts, style) => ({ id, type: 'bezier', closed: true, hidden: false, style,
  keys: pts.map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
${CIRCLE_SOURCE}
const wave = { id: 'w', type: 'catmull-rom', closed: false, hidden: false, style: { stroke: '#16a34a', fill: 'none', width: 5 },
  keys: [[0, 0], [20, -15], [40, 10], [60, -12], [80, 5]].map((p) => ({ p, continuity: 'C1' })) };
const skipped = poly('sk', [P(0, 0), P(40, 0), P(40, 30), P(0, 30)], { stroke: '#000000', fill: '#dc2626', width: 2 });
const hidden = { ...circle('hid', 0, 0, 20, { stroke: '#000000', fill: '#000000', width: 2 }), hidden: true };
return { view: [1, 0, 0, 1, 10, 5], background: '#ffffff', items: [
  { id: 'blob', curves: [circle('c1', 0, 0, 40, { stroke: '#111827', fill: '#ef4444', width: 6 })], fillRule: null,
    matrix: [Math.cos(0.5) * 1.5, Math.sin(0.5) * 1.5, -Math.sin(0.5) * 0.8, Math.cos(0.5) * 0.8, 80, 70], alpha: 1 },
  { id: 'eo', curves: [poly('o', [P(0, 0), P(100, 0), P(100, 100), P(0, 100)], { stroke: '#000000', fill: '#2563eb', width: 3 }),
      poly('i', [P(30, 30), P(70, 30), P(70, 70), P(30, 70)], { stroke: '#000000', fill: 'none', width: 3 })], fillRule: 'evenodd',
    matrix: [1, 0, 0, 1, 170, 20], alpha: 1 },
  { id: 'nz', curves: [circle('a', 0, 0, 30, { stroke: '#7c3aed', fill: '#f59e0b', width: 2 }), circle('b', 30, 0, 30, { stroke: '#7c3aed', fill: '#f59e0b', width: 2 })],
    fillRule: 'nonzero', matrix: [1, 0, 0, 1, 60, 180], alpha: 1 },
  { id: 'ring', curves: [circle('h1', 0, 0, 35, { stroke: 'none', fill: '#0ea5e9', width: 0 }), circle('h2', 0, 0, 15, { stroke: 'none', fill: 'none', width: 0 }, true)],
    fillRule: 'nonzero', matrix: [1, 0, 0, 1, 250, 190], alpha: 1 },
  { id: 'wave', curves: [wave], fillRule: null, matrix: [2, 0, 0.3, 0.6, 120, 160], alpha: 1 },
  { id: 'ghost', curves: [circle('g', 0, 0, 30, { stroke: '#000000', fill: '#22c55e', width: 4 })], fillRule: null, matrix: [1, 0, 0, 1, 150, 110], alpha: 0.5 },
  { id: 'drag', curves: [skipped, hidden], fillRule: null, matrix: [1, 0, 0, 1, 20, 100], alpha: 1, skip: new Map([['sk', new Set([0])]]) },
] };`;

// Points in CSS pixels (view [1, 0, 0, 1, 10, 5] applied) and the colour both back ends must give.
const EXACT = [
  { at: [90, 75], rgb: [239, 68, 68], what: 'inside the rotated, scaled fill' },
  { at: [195, 75], rgb: [37, 99, 235], what: 'the even-odd ring' },
  { at: [230, 75], rgb: [255, 255, 255], what: 'the even-odd hole' },
  { at: [85, 185], rgb: [245, 158, 11], what: 'where the two nonzero circles overlap' },
  { at: [260, 195], rgb: [255, 255, 255], what: 'the hole of the reversed inner circle (nonzero)' },
  { at: [285, 195], rgb: [14, 165, 233], what: 'the nonzero ring' },
  { at: [165, 122], rgb: [145, 226, 175], what: 'the alpha 0.5 fill over white', tol: 1 },
  { at: [50, 120], rgb: [255, 255, 255], what: 'a curve with skipped segments is not filled; a hidden curve is not drawn' },
];

/** Draw the scene with both back ends at dpr 2 and compare. */
async function compare(options) {
  return page.evaluate(async ({ SCENE, options, EXACT }) => {
    const R = await import('/src/anim/render/index.js');
    const frame = new Function(SCENE)();
    const Wc = 320, Hc = 240, dpr = 2, W = Wc * dpr, H = Hc * dpr, out = {};
    for (const kind of ['canvas2d', 'webgl2']) {
      const c = document.createElement('canvas');
      document.body.appendChild(c);
      const b = R.createBackend(kind, c, kind === 'webgl2' ? options : {});
      b.resize(Wc, Hc, dpr);
      b.draw(frame);
      out[kind] = { px: b.readPixels(0, 0, W, H), info: b.info, exact: EXACT.map((e) => Array.from(b.readPixels(e.at[0] * dpr, e.at[1] * dpr, 1, 1))) };
      b.dispose(); c.remove();
    }
    const a = out.canvas2d.px, g = out.webgl2.px;
    const diff = (i) => Math.max(Math.abs(a[i] - g[i]), Math.abs(a[i + 1] - g[i + 1]), Math.abs(a[i + 2] - g[i + 2]), Math.abs(a[i + 3] - g[i + 3]));
    let close = 0, interior = 0, interiorBad = 0, drawn = 0;
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const i = 4 * (y * W + x);
      if (diff(i) <= 24) close++;
      if (a[i] !== 255 || a[i + 1] !== 255 || a[i + 2] !== 255) drawn++;
      if (x === 0 || y === 0 || x === W - 1 || y === H - 1) continue;
      // Away from edges: the reference's 3 x 3 neighbourhood is one colour.
      let flat = true;
      for (let dy = -1; dy <= 1 && flat; dy++) for (let dx = -1; dx <= 1; dx++) {
        const j = 4 * ((y + dy) * W + x + dx);
        if (Math.abs(a[j] - a[i]) + Math.abs(a[j + 1] - a[i + 1]) + Math.abs(a[j + 2] - a[i + 2]) > 6) { flat = false; break; }
      }
      if (!flat) continue;
      interior++;
      if (diff(i) > 24) interiorBad++;
    }
    return { close: close / (W * H), interior, interiorBad, drawn: drawn / (W * H), info: out.webgl2.info, exact: { canvas2d: out.canvas2d.exact, webgl2: out.webgl2.exact } };
  }, { SCENE, options, EXACT });
}

function checkExact(r) {
  for (const kind of ['canvas2d', 'webgl2']) {
    EXACT.forEach((e, k) => {
      const px = r.exact[kind][k], tol = e.tol ?? 0;
      assert.ok(e.rgb.every((v, c) => Math.abs(px[c] - v) <= tol) && px[3] === 255, `${kind}: ${e.what} at ${e.at}: got ${px}, expected ${e.rgb}`);
    });
  }
}

test('Canvas2D and WebGL2 (MSAA 4x) draw the same frame: 99% of pixels within 24/255, all away from edges; fills and holes exact', async (t) => {
  const r = await compare({ msaa: 4 });
  t.diagnostic(`${(100 * r.close).toFixed(2)}% within 24/255; ${r.interiorBad} of ${r.interior} away from edges differ; ${r.info.renderer}`);
  assert.ok(r.drawn > 0.25, `the scene covers ${r.drawn} of the canvas`);
  assert.ok(r.close >= 0.99, `${(100 * r.close).toFixed(2)}% of pixels within 24/255 (${r.info.renderer}, MSAA ${r.info.msaa})`);
  assert.ok(r.interiorBad <= r.interior * 1e-4, `${r.interiorBad} of ${r.interior} pixels away from edges differ`);
  checkExact(r);
  assert.deepEqual(page.errors, []);
});

test('WebGL2 as it starts here (no MSAA on software GL) still matches away from edges', async (t) => {
  const r = await compare({});
  t.diagnostic(`${(100 * r.close).toFixed(2)}% within 24/255; ${r.interiorBad} of ${r.interior} away from edges differ; MSAA ${r.info.msaa}`);
  assert.ok(r.close >= 0.97, `${(100 * r.close).toFixed(2)}% of pixels within 24/255 (${r.info.renderer}, MSAA ${r.info.msaa})`);
  assert.ok(r.interiorBad <= r.interior * 1e-4, `${r.interiorBad} of ${r.interior} pixels away from edges differ`);
  checkExact(r);
});

// Thin strokes (issue 15.9): under 2 device pixels a stroke stays continuous on every back end
// (WebGL2 draws it at least 1.25 device pixels wide with its alpha scaled by the coverage, as
// hairline renderers do), and draws about as much ink as Canvas2D's antialiased stroke.
test('hairlines and thin curves at several zooms: no gaps along the stroke on either back end, the same ink', async (t) => {
  const runs = {};
  for (const [name, opts] of [['canvas2d', { kind: 'canvas2d' }], ['webgl2', { kind: 'webgl2', msaa: 'auto' }], ['webgl2 MSAA 4x', { kind: 'webgl2', msaa: 4 }]]) {
    runs[name] = await page.evaluate(thinStrokes, opts);
  }
  const ref = runs.canvas2d;
  let thin = 0;
  for (const [name, cases] of Object.entries(runs)) {
    for (const [i, c] of cases.entries()) {
      assert.ok(c.samples > 100, `${name}: ${c.what} at zoom ${c.zoom} is sampled along its length (${c.samples})`);
      assert.equal(c.gaps, 0, `${name}: ${c.what}, width ${c.width} at zoom ${c.zoom} (${c.device.toFixed(2)} device px): ${c.gaps} of ${c.samples} samples along the stroke are gaps`);
      if (c.device < 2) thin++;
      const ratio = c.ink / ref[i].ink;
      // Within a factor of 2: aliasing (a level line over two rows of pixels) and Canvas2D's own
      // hairline algorithm (less ink on diagonals) differ by up to 1.7; a widened hairline at full
      // alpha would draw up to 7 times the ink.
      assert.ok(ratio > 0.5 && ratio < 2, `${name}: ${c.what}, ${c.device.toFixed(2)} device px: ink ${c.ink.toFixed(1)} against Canvas2D's ${ref[i].ink.toFixed(1)}`);
    }
  }
  assert.ok(thin >= 60, `${thin} cases under 2 device pixels`);
  t.diagnostic(`${thin} cases under 2 device pixels, none with a gap`);
});

test('a lost WebGL context falls back to Canvas2D at once (the frame still draws) and returns when restored', async () => {
  const r = await page.evaluate(async (SCENE) => {
    const R = await import('/src/anim/render/index.js');
    const frame = new Function(SCENE)();
    const box = document.createElement('div');
    box.style.cssText = 'position:relative;width:320px;height:240px';
    document.body.appendChild(box);
    const stage = R.createStageRenderer(box, { backend: 'webgl2' });
    const events = [], steps = [];
    stage.on((e) => events.push(e.backend));
    stage.resize(320, 240, 1);
    stage.draw(frame);
    const look = (label) => steps.push({ label, backend: stage.backend, px: Array.from(stage.readPixels(90, 75, 1, 1)),
      visible: [...box.querySelectorAll('canvas.render-layer')].filter((c) => c.style.display !== 'none').length,
      isCanvas: stage.canvas.parentNode === box });
    look('start');
    const ext = stage.canvas.getContext('webgl2').getExtension('WEBGL_lose_context');
    // Wait for the renderer's own backend event (a timeout fails the test, naming what was awaited).
    const until = (backend) => new Promise((ok, fail) => {
      if (stage.backend === backend) return ok();
      const timer = setTimeout(() => { off(); fail(new Error(`the renderer did not switch to ${backend} within 30 s (still ${stage.backend})`)); }, 30000);
      const off = stage.on(() => { if (stage.backend === backend) { clearTimeout(timer); off(); ok(); } });
    });
    ext.loseContext();
    await until('canvas2d');
    look('lost');
    // We are inside the dispatch of the context-lost event (our listener runs from the stage's);
    // Chrome allows restoreContext only once that dispatch has returned. One task later it has
    // (an ordering of tasks, not a delay).
    await new Promise((ok) => setTimeout(ok, 0));
    ext.restoreContext();
    await until('webgl2');
    look('restored');
    stage.draw(frame);
    look('drawn again');
    stage.dispose();
    return { events, steps, left: box.querySelectorAll('canvas').length };
  }, SCENE);
  const red = [239, 68, 68, 255];
  assert.deepEqual(r.steps.map((s) => s.backend), ['webgl2', 'canvas2d', 'webgl2', 'webgl2']);
  for (const s of r.steps) {
    assert.deepEqual(s.px, red, `${s.label}: the fill is drawn`);
    assert.equal(s.visible, 1, `${s.label}: one visible render layer`);
    assert.ok(s.isCanvas, `${s.label}: renderer.canvas is the one in the container`);
  }
  assert.deepEqual(r.events, ['canvas2d', 'webgl2']);
  assert.equal(r.left, 0, 'dispose removes its canvases');
});

test('lost, then Canvas2D chosen, then restored: the renderer stays on Canvas2D and no hidden WebGL canvas is left', async () => {
  // Issue 20, defect 8: the lost context's canvas was kept hidden for the restore, and stayed in
  // the page for good when the person had chosen Canvas2D meanwhile.
  const r = await page.evaluate(async (SCENE) => {
    const R = await import('/src/anim/render/index.js');
    const frame = new Function(SCENE)();
    const box = document.createElement('div');
    box.style.cssText = 'position:relative;width:320px;height:240px';
    document.body.appendChild(box);
    const stage = R.createStageRenderer(box, { backend: 'webgl2' });
    stage.resize(320, 240, 1);
    stage.draw(frame);
    const gl = stage.canvas, ext = gl.getContext('webgl2').getExtension('WEBGL_lose_context');
    const lost = new Promise((ok) => gl.addEventListener('webglcontextlost', ok, { once: true }));
    ext.loseContext();
    await lost;
    const afterLoss = box.querySelectorAll('canvas').length;
    stage.setBackend('canvas2d');
    const afterChoice = box.querySelectorAll('canvas').length;
    await new Promise((ok) => setTimeout(ok, 0)); // past the context-lost dispatch (see above)
    const restored = new Promise((ok) => gl.addEventListener('webglcontextrestored', ok, { once: true }));
    ext.restoreContext();
    await Promise.race([restored, new Promise((ok) => setTimeout(ok, 2000))]);
    await new Promise((ok) => setTimeout(ok, 0));
    const out = { afterLoss, afterChoice, end: box.querySelectorAll('canvas').length, backend: stage.backend, glInPage: gl.isConnected, px: Array.from(stage.readPixels(90, 75, 1, 1)) };
    stage.setBackend('webgl2');
    out.back = { backend: stage.backend, canvases: box.querySelectorAll('canvas').length, px: Array.from(stage.readPixels(90, 75, 1, 1)) };
    stage.setBackend('canvas2d');
    out.manual = box.querySelectorAll('canvas').length;
    stage.dispose();
    box.remove();
    return out;
  }, SCENE);
  assert.equal(r.afterLoss, 2, 'while lost: the Canvas2D layer and the hidden WebGL canvas kept for the restore');
  assert.equal(r.afterChoice, 1, 'Canvas2D chosen: nothing to come back to, the WebGL canvas goes');
  assert.equal(r.end, 1);
  assert.equal(r.glInPage, false);
  assert.equal(r.backend, 'canvas2d', 'a restore does not undo the choice');
  assert.deepEqual(r.px, [239, 68, 68, 255]);
  assert.deepEqual(r.back, { backend: 'webgl2', canvases: 1, px: [239, 68, 68, 255] }, 'WebGL2 chosen again: a new canvas');
  assert.equal(r.manual, 1, 'a manual switch away from WebGL2 leaves no hidden canvas either');
});

test("'auto' picks WebGL2 only on hardware GL; readPixels is device pixels, top-left origin, in both back ends", async () => {
  const r = await page.evaluate(async () => {
    const R = await import('/src/anim/render/index.js');
    const probe = R.probeWebGL2(), auto = R.chooseBackend('auto');
    const sq = { id: 's', type: 'bezier', closed: true, hidden: false, style: { stroke: 'none', fill: '#ff0000', width: 0 },
      keys: [[0, 0], [10, 0], [10, 5], [0, 5]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) };
    const corner = {};
    for (const kind of ['canvas2d', 'webgl2']) {
      const c = document.createElement('canvas'), b = R.createBackend(kind, c);
      b.resize(40, 30, 1.5);
      b.draw({ view: [1, 0, 0, 1, 0, 0], background: null, items: [{ id: 'n', curves: [sq], fillRule: null, matrix: [1, 0, 0, 1, 0, 0], alpha: 1 }] });
      const px = b.readPixels(0, 0, 60, 45);
      corner[kind] = { size: [c.width, c.height], topLeft: Array.from(px.slice(4 * (2 * 60 + 2), 4 * (2 * 60 + 2) + 4)),
        below: Array.from(px.slice(4 * (20 * 60 + 2), 4 * (20 * 60 + 2) + 4)), length: px.length };
      b.dispose();
    }
    return { probe, auto, forced: R.chooseBackend('canvas2d'), corner };
  });
  assert.equal(r.auto.kind, r.probe.available && !r.probe.software ? 'webgl2' : 'canvas2d', r.auto.reason);
  assert.equal(r.forced.kind, 'canvas2d');
  for (const kind of ['canvas2d', 'webgl2']) {
    const k = r.corner[kind];
    assert.deepEqual(k.size, [60, 45]);
    assert.equal(k.length, 60 * 45 * 4);
    assert.deepEqual(k.topLeft, [255, 0, 0, 255], `${kind}: the square is at the top left`);
    assert.deepEqual(k.below, [0, 0, 0, 0], `${kind}: transparent background below it`);
  }
});
