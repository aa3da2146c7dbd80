// Paint (docs/format.md "Style": opacity, fill and stroke opacity, caps, joins, dashes) and
// compound fills in Chromium: for a matrix of cases, Canvas2D and WebGL2 draw the same pixels,
// and both match Chromium's own SVG rendering of the equivalent <path> (an <img> of an SVG string
// drawn to a canvas). Then the inspector: the paint controls edit the selected curve with the real
// mouse and keyboard, one undo step each, refuse bad input with a message, and the stage shows it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { openComparePage, CIRCLE_SOURCE } from './anim-compare.js';

let env, page;
before(async () => {
  env = await setup();
  page = await openComparePage(env, { viewport: { width: 800, height: 600 }, lottie: true });
});
after(async () => { await env?.close(); });

// The cases, built in the page (a function body: no closure over test code). Each is one item.
const CASES = `
const poly = (id, pts, style, closed = false) => ({ id, type: 'bezier', closed, hidden: false, style,
  keys: pts.map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
${CIRCLE_SOURCE}
const wave = (id, style) => ({ id, type: 'catmull-rom', closed: false, hidden: false, style,
  keys: [[20, 90], [70, 40], [120, 110], [170, 50], [220, 100]].map((p) => ({ p, continuity: 'C1' })) });
const arc = (id, style) => ({ id, type: 'bezier', closed: false, hidden: false, style, keys: [
  { p: [40, 140], in: [40, 140], out: [40, 40], continuity: 'C0' }, { p: [200, 140], in: [200, 40], out: [200, 140], continuity: 'C0' }] });
const zig = [[20, 150], [70, 40], [120, 150], [170, 40], [220, 150]];
const sharp = [[20, 150], [60, 30], [100, 150], [140, 30], [180, 150]];
const S = (o) => ({ stroke: '#1f2937', fill: 'none', width: 14, ...o });
const one = (curves, o = {}) => ({ id: 'it', curves, fillRule: null, matrix: [1, 0, 0, 1, 0, 0], alpha: 1, ...o });
return [
  { name: 'butt caps, miter joins', item: one([poly('a', zig, S({ linecap: 'butt', linejoin: 'miter' }))]) },
  { name: 'square caps, bevel joins', item: one([poly('a', zig, S({ linecap: 'square', linejoin: 'bevel' }))]) },
  { name: 'round caps and joins (the default)', item: one([poly('a', zig, S({}))]) },
  { name: 'miter past the limit of 4 falls back to bevel', item: one([poly('a', sharp, S({ linecap: 'butt', linejoin: 'miter', width: 12 }))]) },
  { name: 'dashed closed circle, butt caps, offset', item: one([circle('a', 120, 95, 70, S({ width: 8, linecap: 'butt', dash: [20, 10], dashOffset: 5 }))]) },
  { name: 'dashed wave, round caps, negative offset, odd pattern', item: one([wave('a', S({ width: 6, dash: [15, 8, 2, 8], dashOffset: -7 }))]) },
  { name: 'zero-length dashes with round caps are dots', item: one([poly('a', [[20, 95], [220, 95]], S({ width: 10, dash: [0, 18] }))]) },
  { name: 'zero-length dashes with square caps are squares along the line', item: one([poly('a', [[20, 40], [220, 150]], S({ width: 10, linecap: 'square', dash: [0, 24] }))]) },
  { name: 'dashed square from a corner with miter joins, dashes through corners', item: one([poly('a', [[40, 30], [200, 30], [200, 160], [40, 160]], S({ width: 10, linecap: 'butt', linejoin: 'miter', dash: [50, 16] }), true)]) },
  { name: 'a closed square under one dash longer than it, butt caps, miter joins', item: one([poly('a', [[40, 30], [200, 30], [200, 160], [40, 160]], S({ width: 14, linecap: 'butt', linejoin: 'miter', dash: [2000, 10] }), true)]) },
  { name: 'opacity, fill opacity of a #rrggbbaa fill and stroke opacity (per paint)', item: one([circle('a', 120, 95, 60, S({ width: 16, fill: '#2563ebcc', stroke: '#dc2626', opacity: 0.7, fillOpacity: 0.6, strokeOpacity: 0.8 }))], { alpha: 0.9 }) },
  { name: 'a filled open curve fills implicitly closed, its stroke stays open', item: one([arc('a', S({ width: 8, fill: '#f59e0b', linecap: 'butt' }))]) },
  { name: 'even-odd compound with an open subpath, dashes scaled by a non-uniform matrix', item: one([
      circle('o', 0, 0, 60, S({ width: 4, fill: '#16a34a', dash: [12, 6] })),
      circle('i', 0, 0, 30, S({ width: 4, fill: 'none' })),
      poly('t', [[-20, -45], [20, -45], [0, -5]], S({ width: 3, fill: 'none', linejoin: 'bevel' }))],
    { fillRule: 'evenodd', matrix: [1.4, 0, 0.2, 0.9, 120, 95] }) },
  { name: 'nonzero ring of a reversed inner circle, translucent', item: one([
      circle('o', 0, 0, 70, S({ width: 0, stroke: 'none', fill: '#7c3aed', fillOpacity: 0.5 })),
      circle('i', 0, 0, 35, S({ width: 0, stroke: 'none', fill: 'none' }), true)],
    { fillRule: 'nonzero', matrix: [1, 0, 0, 1, 120, 95] }) },
];`;

/** Every case drawn by Canvas2D, WebGL2 (MSAA 4x) and Chromium's SVG, with pairwise comparisons. */
async function runCases() {
  return page.evaluate(async (CASES) => {
    const R = await import('/src/anim/render/index.js');
    const { curveToPathData } = await import('/src/splines/index.js');
    const { fillAlpha, strokeAlpha, dashOf, dashOffsetOf } = await import('/src/doc/style.js');
    const W = 240, H = 190;
    const draw = (kind, frame) => {
      const c = document.createElement('canvas');
      const b = R.createBackend(kind, c, kind === 'webgl2' ? { msaa: 4 } : {});
      b.resize(W, H, 1); b.draw(frame);
      const px = b.readPixels(0, 0, W, H);
      b.dispose();
      return px;
    };
    // The equivalent SVG: one <path> a curve (a compound: one <path> of all its curves' data for
    // the fill, then each stroke), with the per-paint opacities the renderers use.
    const num = (v) => String(Math.round(v * 1e6) / 1e6);
    const strokeAttrs = (s) => {
      const d = dashOf(s);
      return `stroke="${s.stroke}" stroke-width="${num(s.width)}" stroke-opacity="${num(strokeAlpha(s))}" stroke-linecap="${s.linecap ?? 'round'}" ` +
        `stroke-linejoin="${s.linejoin ?? 'round'}" stroke-miterlimit="4"${d ? ` stroke-dasharray="${d.map(num).join(' ')}" stroke-dashoffset="${num(dashOffsetOf(s))}"` : ''}`;
    };
    const svgOf = (item) => {
      const m = item.matrix, a = item.alpha;
      let body = '';
      if (item.fillRule) {
        const by = item.curves.find((c) => c.style.fill !== 'none');
        body += `<path d="${item.curves.map((c) => curveToPathData(c)).join(' ')}" fill="${by.style.fill}" fill-opacity="${num(a * fillAlpha(by.style))}" fill-rule="${item.fillRule}" stroke="none"/>`;
        for (const c of item.curves) if (c.style.stroke !== 'none' && c.style.width > 0) body += `<path d="${curveToPathData(c)}" fill="none" ${strokeAttrs({ ...c.style, strokeOpacity: a * strokeAlpha(c.style), opacity: 1 })}/>`;
      } else {
        for (const c of item.curves) {
          const s = c.style;
          body += `<path d="${curveToPathData(c)}" fill="${s.fill}" fill-opacity="${num(a * fillAlpha(s))}" ` +
            (s.stroke !== 'none' && s.width > 0 ? strokeAttrs({ ...s, strokeOpacity: a * strokeAlpha(s), opacity: 1 }) : 'stroke="none"') + '/>';
        }
      }
      return `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}"><rect width="${W}" height="${H}" fill="#ffffff"/>` +
        `<g transform="matrix(${m.map(num).join(' ')})">${body}</g></svg>`;
    };
    const svgPixels = async (text) => {
      const img = new Image();
      img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(text);
      await img.decode();
      const c = document.createElement('canvas');
      c.width = W; c.height = H;
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      return ctx.getImageData(0, 0, W, H).data;
    };
    // Share of pixels within 24/255; pixels whose 5 x 5 neighbourhood in `a` is one colour (away
    // from every edge, so antialiasing cannot reach them) that differ by more than 8; pixels drawn.
    const compare = (a, b) => {
      let close = 0, interior = 0, bad = 0, gross = 0;
      const diff = (i) => Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2]), Math.abs(a[i + 3] - b[i + 3]));
      for (let y = 2; y < H - 2; y++) for (let x = 2; x < W - 2; x++) {
        const i = 4 * (y * W + x);
        const d = diff(i);
        if (d <= 24) close++;
        if (d > 96) gross++;
        let flat = true;
        for (let dy = -2; dy <= 2 && flat; dy++) for (let dx = -2; dx <= 2; dx++) {
          const j = 4 * ((y + dy) * W + x + dx);
          if (a[j] !== a[i] || a[j + 1] !== a[i + 1] || a[j + 2] !== a[i + 2]) { flat = false; break; }
        }
        if (!flat) continue;
        interior++;
        if (diff(i) > 8) bad++;
      }
      return { close: close / ((W - 4) * (H - 4)), gross: gross / ((W - 4) * (H - 4)), interior, bad };
    };
    const drawn = (a) => { let n = 0; for (let i = 0; i < a.length; i += 4) if (a[i] < 250 || a[i + 1] < 250 || a[i + 2] < 250) n++; return n / (W * H); };
    const out = [];
    for (const { name, item } of new Function(CASES)()) {
      const frame = { view: [1, 0, 0, 1, 0, 0], background: '#ffffff', items: [item] };
      const c2 = draw('canvas2d', frame), gl = draw('webgl2', frame), svg = await svgPixels(svgOf(item));
      out.push({ name, drawn: drawn(c2), glVsCanvas: compare(c2, gl), svgVsCanvas: compare(svg, c2), svgVsGl: compare(svg, gl) });
    }
    return out;
  }, CASES);
}

test('paint matrix: Canvas2D, WebGL2 and Chromium\'s SVG of the same <path> agree (caps, joins, dashes, opacities, compound and open fills)', async (t) => {
  const results = await runCases();
  const fails = [];
  for (const r of results) {
    const f = (o) => `${(100 * o.close).toFixed(2)}% close, ${(100 * o.gross).toFixed(3)}% far, ${o.bad}/${o.interior} interior off`;
    t.diagnostic(`${r.name}: drawn ${(100 * r.drawn).toFixed(1)}%; GL/2D ${f(r.glVsCanvas)}; SVG/2D ${f(r.svgVsCanvas)}; SVG/GL ${f(r.svgVsGl)}`);
    if (!(r.drawn > 0.02)) fails.push(`${r.name}: only ${r.drawn} of the canvas drawn`);
    for (const [what, o] of [['WebGL2 vs Canvas2D', r.glVsCanvas], ['SVG vs Canvas2D', r.svgVsCanvas], ['SVG vs WebGL2', r.svgVsGl]]) {
      // Antialiasing (4 samples against exact coverage) moves edge pixels by up to ~1/4 of the
      // contrast; a wrong cap, join or dash moves whole pixels by all of it.
      if (o.close < 0.98) fails.push(`${r.name}: ${what}: ${(100 * o.close).toFixed(2)}% of pixels within 24/255 (want 98%)`);
      if (o.gross > 1e-3) fails.push(`${r.name}: ${what}: ${(100 * o.gross).toFixed(3)}% of pixels off by more than 96/255 (want at most 0.1%)`);
      if (o.bad > o.interior * 2e-3) fails.push(`${r.name}: ${what}: ${o.bad} of ${o.interior} pixels away from edges differ`);
    }
  }
  assert.deepEqual(fails, []);
  assert.deepEqual(page.errors, []);
});

// --- the exports: the animated SVG (Chromium's SVG) and Lottie (lottie-web) against our frame ----

const poly = (id, pts, style, closed = false) => ({ id, name: id, type: 'bezier', closed, style, keys: pts.map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
const PAINT_DOC = { format: 'spline-studio', version: 2,
  curves: [
    poly('zig', [[20, 200], [70, 120], [120, 200], [170, 120], [220, 200]], { stroke: '#1f2937', fill: 'none', width: 12, linecap: 'butt', linejoin: 'miter', dash: [18, 6], dashOffset: 4, strokeOpacity: 0.7 }),
    poly('box', [[0, 0], [90, 0], [90, 90], [0, 90]], { stroke: '#7c3aed', fill: '#16a34a', width: 5, linejoin: 'bevel', dash: [10, 5] }, true),
    poly('tri', [[20, 20], [70, 20], [45, 70]], { stroke: '#7c3aed', fill: 'none', width: 3, linecap: 'square' }),
    { id: 'arc', name: 'arc', type: 'bezier', closed: false, style: { stroke: '#dc2626', fill: '#f59e0b', width: 6, linecap: 'round', opacity: 0.6, fillOpacity: 0.5 },
      keys: [{ p: [200, 90], in: [200, 90], out: [200, 10], continuity: 'C0' }, { p: [310, 90], in: [310, 10], out: [310, 90], continuity: 'C0' }] },
  ],
  scene: { width: 320, height: 240, background: '#ffffff', nodes: [
    { id: 'n1', name: 'Ring', shape: { curves: ['box', 'tri'], fillRule: 'evenodd' }, translate: [30, 10], rotate: 8, scale: [1.2, 0.9], opacity: 0.9 },
    { id: 'n2', name: 'Arc', shape: { curves: ['arc'] }, scale: [1, 1.2] }] },
  animation: { duration: 1, fps: 30, tracks: [] } };

test('exports: the animated SVG in Chromium and the Lottie in lottie-web draw the paint as our renderer does', async (t) => {
  const r = await page.evaluate(async (input) => {
    const { restore } = await import('/src/doc/restore.js');
    const { exportAnimatedSvg } = await import('/src/anim/export/svganim.js');
    const { exportLottie } = await import('/src/anim/export/lottie.js');
    const doc = restore(input), w = doc.scene.width, h = doc.scene.height;
    const ours = window.__anim.ours(doc, 0, w, h);
    // The SVG as a file: an <img> of its text drawn to a canvas.
    const img = new Image();
    img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(exportAnimatedSvg(doc).svg);
    await img.decode();
    const c = document.createElement('canvas');
    c.width = w; c.height = h;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const svg = window.__anim.compare(ours, ctx.getImageData(0, 0, w, h).data, w, h);
    const host = document.createElement('div');
    host.style.cssText = `position:absolute;left:0;top:0;width:${w}px;height:${h}px`;
    document.body.append(host);
    const anim = window.lottie.loadAnimation({ container: host, renderer: 'canvas', loop: false, autoplay: false,
      animationData: JSON.parse(JSON.stringify(exportLottie(doc).json)), rendererSettings: { clearCanvas: true } });
    await new Promise((ok) => (anim.isLoaded ? ok() : anim.addEventListener('DOMLoaded', ok)));
    anim.goToAndStop(0, true);
    const lottie = window.__anim.compare(ours, host.querySelector('canvas').getContext('2d').getImageData(0, 0, w, h).data, w, h);
    anim.destroy(); host.remove();
    let drawn = 0;
    for (let i = 0; i < ours.length; i += 4) if (ours[i] < 250 || ours[i + 1] < 250 || ours[i + 2] < 250) drawn++;
    return { svg, lottie, drawn: drawn / (w * h) };
  }, PAINT_DOC);
  t.diagnostic(JSON.stringify(r));
  assert.ok(r.drawn > 0.15, `our frame draws ${r.drawn} of the stage`);
  for (const k of ['svg', 'lottie']) {
    assert.ok(r[k].close >= 0.99, `${k}: ${(100 * r[k].close).toFixed(2)}% of pixels within 32/255`);
    assert.ok(r[k].insideBad <= 0.001 * r[k].inside, `${k}: ${r[k].insideBad} of ${r[k].inside} pixels well inside shapes differ (worst ${r[k].insideWorst})`);
  }
  assert.deepEqual(page.errors, []);
});

// --- the inspector, with the real mouse and keyboard -----------------------------------------

const LINE = { format: 'spline-studio', version: 2, curves: [
  { id: 'z', name: 'Line', type: 'bezier', closed: false, style: { stroke: '#111827', fill: 'none', width: 12 },
    keys: [[0, 25], [200, 25], [400, 25]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) },
  { id: 'sq', name: 'Square', type: 'bezier', closed: true, style: { stroke: '#111827', fill: '#2563eb', width: 4 },
    keys: [[0, 60], [100, 60], [100, 160], [0, 160]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) }] };

const styleOf = (page, id) => page.evaluate((i) => window.app.getDocument().curves.find((c) => c.id === i).style, id);
const alertText = (page) => page.locator('#inspector .paint-error').textContent();

/** Luminance of the stage at world points (device pixels = CSS pixels here; worldToScreen gives page coordinates). */
const lumaAt = (page, points) => page.evaluate((pts) => pts.map((p) => {
  const r = document.querySelector('#scene').getBoundingClientRect(), [x, y] = window.app.worldToScreen(p);
  const d = window.app.stagePixels(Math.round(x - r.left), Math.round(y - r.top), 1, 1);
  return Math.round(0.3 * d[0] + 0.59 * d[1] + 0.11 * d[2]);
}), points);

for (const renderer of ['canvas2d', 'webgl2']) {
  test(`inspector (${renderer} stage): opacity, cap, join, dash and offset are edited by keyboard and mouse, one undo step each; bad input is refused with a message`, async () => {
    const app = await env.open(`?renderer=${renderer}`, { viewport: { width: 1400, height: 900 } });
    await app.evaluate((d) => { window.app.loadDocument(d); window.app.fitAll(); }, LINE);
    assert.equal(await app.evaluate(() => window.app.rendererBackend()), renderer);
    // Select the line by clicking its stroke on the canvas.
    const [x, y] = await app.evaluate(() => window.app.worldToScreen([100, 25]));
    await app.mouse.click(x, y);
    assert.equal(await app.evaluate(() => window.app.getSelection().curveId), 'z');
    const paint = app.locator('#inspector .paint');
    assert.ok(await paint.isVisible());

    // Opacity: typed, Enter.
    const opacity = paint.getByLabel('Opacity (%)', { exact: true });
    await opacity.click(); await app.keyboard.press('Control+A'); await app.keyboard.type('50'); await app.keyboard.press('Enter');
    assert.equal((await styleOf(app, 'z')).opacity, 0.5);

    // Stroke details open with a click; cap and join from their selects; dash typed.
    await paint.locator('summary', { hasText: 'Stroke details' }).click();
    await paint.getByLabel('Cap', { exact: true }).selectOption('butt');
    await paint.getByLabel('Join', { exact: true }).focus(); await app.keyboard.press('ArrowDown'); // Round -> Miter
    const dash = paint.getByLabel('Dash pattern', { exact: true });
    await dash.click(); await app.keyboard.type('20 20'); await app.keyboard.press('Enter');
    const offset = paint.getByLabel('Dash offset', { exact: true });
    await offset.click(); await app.keyboard.press('ArrowUp'); // 0 -> 1
    let st = await styleOf(app, 'z');
    assert.deepEqual([st.linecap, st.linejoin, st.dash, st.dashOffset], ['butt', 'miter', [20, 20], 1]);

    // Bad input: a message, the document unchanged, the field back to the document's value.
    await dash.click(); await app.keyboard.press('Control+A'); await app.keyboard.type('4 x'); await app.keyboard.press('Enter');
    assert.match(await alertText(app), /"x" is not a length/);
    assert.equal(await dash.inputValue(), '20 20');
    await opacity.click(); await app.keyboard.press('Control+A'); await app.keyboard.type('150'); await app.keyboard.press('Enter');
    assert.match(await alertText(app), /percentage from 0 to 100/);
    assert.deepEqual(await styleOf(app, 'z'), st);

    // The stage shows the dashes: with offset 1, dashes cover s in [0, 19], [39, 59], ...; gaps [19, 39], ...
    await offset.click(); await app.keyboard.press('ArrowDown'); // back to 0
    const on = [10, 50, 90, 130], off = [30, 70, 110, 150];
    const lOn = await lumaAt(app, on.map((s) => [s, 25])), lOff = await lumaAt(app, off.map((s) => [s, 25]));
    assert.ok(lOn.every((v) => v < 190) && lOff.every((v) => v > 220), `dashes on ${lOn}, gaps ${lOff}`);
    // Past the last key, butt caps leave nothing (round caps would reach 6 units further).
    assert.ok((await lumaAt(app, [[404, 25]]))[0] > 220);

    // One undo step per edit (the toolbar's Undo, with the mouse): offset 0 -> 1, dash, join, cap, opacity.
    const undo = app.getByRole('button', { name: 'Undo', exact: true });
    const seen = [];
    for (let i = 0; i < 6; i++) { await undo.click(); const s = await styleOf(app, 'z'); seen.push([s.opacity ?? 1, s.linecap ?? 'round', s.linejoin ?? 'round', (s.dash ?? []).join(' '), s.dashOffset ?? 0].join('|')); }
    assert.deepEqual(seen, ['0.5|butt|miter|20 20|1', '0.5|butt|miter|20 20|0', '0.5|butt|miter||0', '0.5|butt|round||0', '0.5|round|round||0', '1|round|round||0']);
    // Solid again: the stage is drawn without gaps.
    assert.ok((await lumaAt(app, off.map((s) => [s, 25]))).every((v) => v < 200));
    assert.deepEqual(app.errors, []);
  });
}

// --- a drag: the editor's overlay draws what the cached scene leaves out ----------------------

// Three times the size of a small drawing, so that markers (a few pixels) are far from the points read.
const X3 = (pts) => pts.map(([x, y]) => [3 * x, 3 * y]);
const DRAG = { format: 'spline-studio', version: 2, curves: [
  { id: 'z', name: 'Dashed', type: 'bezier', closed: false, style: { stroke: '#111827', fill: 'none', width: 30, dash: [60, 60], linecap: 'butt' },
    keys: X3([[0, 250], [200, 250], [400, 250]]).map((p) => ({ p, in: p, out: p, continuity: 'C0' })) },
  { id: 'a', name: 'Outer', type: 'bezier', closed: true, style: { stroke: '#111827', fill: '#16a34a', width: 3 },
    keys: X3([[0, 0], [200, 0], [200, 200], [0, 200]]).map((p) => ({ p, in: p, out: p, continuity: 'C0' })) },
  { id: 'b', name: 'Hole', type: 'bezier', closed: true, style: { stroke: '#111827', fill: 'none', width: 3 },
    keys: X3([[50, 50], [150, 50], [150, 150], [50, 150]]).map((p) => ({ p, in: p, out: p, continuity: 'C0' })) }],
  scene: { nodes: [{ id: 'n', name: 'Ring', shape: { curves: ['a', 'b'], fillRule: 'evenodd' } }] } };

/** RGB of the page (every canvas layer as seen) at world points, from a screenshot decoded in the page. */
async function seen(app, points) {
  const at = await app.evaluate((pts) => pts.map((p) => window.app.worldToScreen(p).map(Math.round)), points);
  const png = await app.screenshot();
  return app.evaluate(async ({ b64, at }) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = document.createElement('canvas');
    c.width = bitmap.width; c.height = bitmap.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    return at.map(([x, y]) => Array.from(ctx.getImageData(x, y, 1, 1).data.slice(0, 3)));
  }, { b64: png.toString('base64'), at });
}
const isGreen = ([r, g, b]) => g > 120 && r < 80 && b < 110;
const isLight = ([r, g, b]) => r > 200 && g > 200 && b > 200;
const isDark = ([r, g, b]) => r < 90 && g < 90 && b < 90;

for (const renderer of ['canvas2d', 'webgl2']) {
  test(`a drag (${renderer} stage): a compound's fill stays while its hole moves, a dashed curve moves whole with its dashes in phase`, async () => {
    const app = await env.open(`?renderer=${renderer}`, { viewport: { width: 1200, height: 800 } });
    await app.evaluate((d) => { window.app.loadDocument(d); window.app.fitAll(); }, DRAG);
    const press = async (from, to) => {
      const a = await app.evaluate((p) => window.app.worldToScreen(p), from), b = await app.evaluate((p) => window.app.worldToScreen(p), to);
      await app.mouse.click(a[0], a[1]);
      await app.mouse.move(a[0], a[1]); await app.mouse.down();
      for (let i = 1; i <= 5; i++) await app.mouse.move(a[0] + ((b[0] - a[0]) * i) / 5, a[1] + ((b[1] - a[1]) * i) / 5);
      await app.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    };
    // The hole's corner (450, 450) dragged to (510, 510), held: the ring is green, the hole light.
    await press([450, 450], [510, 510]);
    assert.ok(await app.evaluate(() => window.app.inTransaction()), 'a drag is in progress');
    // (474, 474) was ring before the drag and is hole now.
    let px = await seen(app, X3([[20, 100], [100, 20], [100, 100], [158, 158]]));
    assert.ok(isGreen(px[0]) && isGreen(px[1]), `the ring keeps its fill during the drag: ${JSON.stringify(px)}`);
    assert.ok(isLight(px[2]) && isLight(px[3]), `the hole is a hole where it is now: ${JSON.stringify(px)}`);
    await app.mouse.up();
    px = await seen(app, X3([[20, 100], [100, 100], [158, 158], [185, 100]]));
    assert.ok(isGreen(px[0]) && isLight(px[1]) && isLight(px[2]) && isGreen(px[3]), `after the drag: ${JSON.stringify(px)}`);
    // The dashed line's last key dragged along the line (1200 -> 1260, 750): dashes stay where the pattern puts them.
    await press([1200, 750], [1260, 750]);
    px = await seen(app, X3([[10, 250], [30, 250], [210, 250], [230, 250]]));
    assert.ok(isDark(px[0]) && isLight(px[1]) && isDark(px[2]) && isLight(px[3]), `dashes in phase during the drag: ${JSON.stringify(px)}`);
    await app.mouse.up();
    assert.deepEqual(app.errors, []);
  });
}
