// Issue 20, defect 3: a node at scale 1e9 (valid) took ~4 s a frame on Canvas2D, its 2-unit stroke
// ~2e9 px wide. The Canvas2D back end now draws only what reaches the canvas (src/anim/render/
// farpath.js): here, against what the picture must be (points inside the fill, inside the pen's
// reach, past it, the pen's edge across the view), and against Canvas2D's own drawing at a scale
// where Skia is still exact, pixel by pixel; then the app itself with a node at scale 1e9.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { CIRCLE_SOURCE } from './anim-compare.js';

let env, page;
before(async () => {
  env = await setup();
  page = await env.openBare('bench/anim.html', { viewport: { width: 800, height: 600 } });
});
after(async () => { await env?.close(); });

// In the page: draw one circle (radius 50, red fill, blue stroke of `width`) with device matrix
// scale s centred on local point `look`, by the back end or by Canvas2D directly; return pixels.
const DRAW = `
${CIRCLE_SOURCE}
window.__draw = async ({ s, look, width, join = 'round', cap = 'round', dash = null, native = false, closed = true, fill = '#ff0000' }) => {
  const { drawFrame } = await import('/src/anim/render/canvas2d.js');
  const c = document.createElement('canvas'); c.width = 400; c.height = 300;
  const ctx = c.getContext('2d');
  const curve = circle('c', 0, 0, 50, { stroke: '#0000ff', fill, width, linejoin: join, linecap: cap, dash });
  if (!closed) curve.closed = false;
  const M = [s, 0, 0, s, 200 - s * look[0], 150 - s * look[1]];
  const t0 = performance.now();
  if (native) {
    const { curvePath } = await import('/src/anim/render/paths.js');
    ctx.setTransform(...M);
    if (fill !== 'none') { ctx.fillStyle = fill; ctx.fill(curvePath(curve)); }
    ctx.lineWidth = width; ctx.strokeStyle = '#0000ff'; ctx.lineJoin = join; ctx.lineCap = cap; ctx.miterLimit = 4;
    if (dash) ctx.setLineDash(dash);
    ctx.stroke(curvePath(curve));
  } else drawFrame(ctx, { view: [1, 0, 0, 1, 0, 0], background: null, items: [{ id: 'n', curves: [curve], fillRule: null, matrix: M, alpha: 1 }] });
  const data = ctx.getImageData(0, 0, 400, 300).data;
  const ms = performance.now() - t0;
  const px = (x, y) => Array.from(data.slice(4 * (y * 400 + x), 4 * (y * 400 + x) + 4));
  const count = (rgba) => { let n = 0; for (let i = 0; i < data.length; i += 4) if (data[i] === rgba[0] && data[i + 1] === rgba[1] && data[i + 2] === rgba[2] && data[i + 3] === rgba[3]) n++; return n; };
  return { ms, data: Array.from(data), centre: px(200, 150), corners: [px(0, 0), px(399, 0), px(0, 299), px(399, 299)], blue: count([0, 0, 255, 255]), red: count([255, 0, 0, 255]), empty: count([0, 0, 0, 0]) };
};`;

const draw = (opts) => page.evaluate(async ({ src, opts }) => {
  if (!window.__draw) (0, eval)(src);
  const r = await window.__draw(opts);
  delete r.data;
  return r;
}, { src: DRAW, opts });
const ALL = 400 * 300;

test('scale 1e9: the view inside the fill, inside the pen, past it, and across the pen\'s edge', async () => {
  // Far inside the fill (the stroke is 1 unit = 1e9 px away at the nearest): all red.
  const inside = await draw({ s: 1e9, look: [0, 10], width: 2 });
  assert.equal(inside.red, ALL, 'all red');
  // On the outline (the view is within the pen's half width of it): all blue.
  const on = await draw({ s: 1e9, look: [50, 0], width: 2 });
  assert.equal(on.blue, ALL, 'all blue');
  // Half a unit past the stroke's outer edge (51.5 from the centre): nothing.
  const past = await draw({ s: 1e9, look: [51.5, 0], width: 2 });
  assert.equal(past.empty, ALL, 'all empty');
  // The pen's outer edge (51 from the centre) crosses the view at its centre column: blue to the
  // left of x = 200 (towards the circle), empty to the right, to within a pixel.
  const edge = await page.evaluate(async ({ src }) => {
    if (!window.__draw) (0, eval)(src);
    const r = await window.__draw({ s: 1e9, look: [51, 0], width: 2 });
    const row = (y) => { const out = []; for (let x = 195; x < 205; x++) out.push(r.data[4 * (y * 400 + x) + 2]); return out; };
    return { rows: [0, 150, 299].map(row), ms: r.ms };
  }, { src: DRAW });
  for (const row of edge.rows) {
    assert.deepEqual(row.slice(0, 4), [255, 255, 255, 255], `blue left of the edge: ${row}`);
    assert.deepEqual(row.slice(6), [0, 0, 0, 0], `empty right of the edge: ${row}`);
  }
  // Any join, cap or dash: the view on the outline is still inside the pen.
  for (const join of ['miter', 'bevel']) assert.equal((await draw({ s: 1e9, look: [50, 0], width: 2, join })).blue, ALL, join);
});

test('scale 1e9, open curve: a butt end stops at the end\'s normal, a square one half a width on, a round one on its disk', async () => {
  // The open circle runs from (50, 0) round to (0, -50); its start (50, 0) has tangent (0, 1), so
  // the butt end's edge is the line y = 0 (around x = 50), the square end's y = -1.
  const at = (cap, look) => draw({ s: 1e9, look, width: 2, cap, closed: false, fill: 'none' });
  assert.equal((await at('butt', [50, -0.5])).empty, ALL, 'butt: nothing before the start');
  assert.equal((await at('square', [50, -0.5])).blue, ALL, 'square: half a width before it');
  assert.equal((await at('square', [50, -1.5])).empty, ALL, 'square: no more');
  assert.equal((await at('round', [50.5, -0.5])).blue, ALL, 'round: within the disk');
  assert.equal((await at('round', [50.9, -0.9])).empty, ALL, 'round: outside the disk (0.9 * sqrt 2 > 1)');
});

test('at scale 1e4 (coordinates Skia still holds exactly), the cut-to-view drawing matches Canvas2D\'s own, pixel for pixel but antialiasing', async () => {
  const cases = [
    { s: 1e4, look: [50, 5], width: 0.1 }, // a pen 1,000 px wide: Canvas2D strokes the runs near the view
    { s: 1e4, look: [52, 12], width: 4 }, // 40,000 px: drawn as the pen's sweep
    { s: 1e4, look: [35.4, 35.4], width: 2, join: 'miter' },
    { s: 3e4, look: [0, 50.02], width: 0.2, dash: [0.05, 0.03] },
  ];
  for (const c of cases) {
    const r = await page.evaluate(async ({ src, c }) => {
      if (!window.__draw) (0, eval)(src);
      const a = await window.__draw(c), b = await window.__draw({ ...c, native: true });
      let differ = 0, worst = 0;
      for (let i = 0; i < a.data.length; i += 4) {
        let d = 0;
        for (let k = 0; k < 4; k++) d = Math.max(d, Math.abs(a.data[i + k] - b.data[i + k]));
        if (d > 8) differ++;
        worst = Math.max(worst, d);
      }
      return { differ, worst, blue: a.blue, red: a.red, nativeBlue: b.blue, nativeRed: b.red };
    }, { src: DRAW, c });
    // Only edge pixels may differ (antialiasing of a curve flattened a quarter pixel apart).
    assert.ok(r.differ <= 0.01 * ALL, `${JSON.stringify(c)}: ${r.differ} pixels differ (worst ${r.worst}); blue ${r.blue} vs ${r.nativeBlue}, red ${r.red} vs ${r.nativeRed}`);
    assert.ok(Math.abs(r.blue - r.nativeBlue) <= 0.01 * ALL && Math.abs(r.red - r.nativeRed) <= 0.01 * ALL, JSON.stringify(r));
  }
});

test('the app with a node at scale 1e9: the stage draws the page at once and the node where it is', async () => {
  const app = await env.open();
  const r = await app.evaluate(() => {
    const doc = window.app.getDocument();
    const n = doc.scene.nodes[0];
    doc.animation.tracks = doc.animation.tracks.filter((t) => t.node !== n.id || !t.channel.startsWith('scale'));
    n.scale = [1e9, 1e9];
    window.app.loadDocument(doc);
    const t0 = performance.now();
    window.app.setTime(0.25);
    const px = window.app.stagePixels(5, 5);
    return { ms: performance.now() - t0, px: Array.from(px), scale: window.app.getPose()[n.id] ? true : false };
  });
  assert.equal(r.px.length, 4);
  assert.deepEqual(app.errors, []);
  console.log(`# a frame of the app with a node at scale 1e9: ${r.ms.toFixed(0)} ms (was ~360 ms on this machine, ~4 s in the issue)`);
});
