// Shared by the browser tests of the animation exports (Lottie, animated SVG): our own frame of a
// document at a time, drawn in the page by the renderer's Canvas2D back end (frameOf + poseAt, the
// renderer's paint rules), and a comparison of two RGBA images: the share of pixels within a
// tolerance, and the worst difference over pixels well inside shapes (whose 7 x 7 neighbourhood
// in our frame is one colour, so antialiasing cannot reach them).
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';

/** lottie-web's player (a dev dependency), added to the page as a script tag. */
export const LOTTIE = fileURLToPath(new URL('../../node_modules/lottie-web/build/player/lottie.min.js', import.meta.url));

/**
 * Source text of `circle(id, cx, cy, r, style, reversed)` for the scenes the renderer tests build
 * in the page (a function body: no closure over test code): a closed 4-key Bezier circle with keys
 * at +x, +y, -x, -y of the centre (the other way round when `reversed`), handles 0.5523 r.
 */
export const CIRCLE_SOURCE = `
const circle = (id, cx, cy, r, style, reversed = false) => {
  const k = 0.5523 * r, dirs = [[1, 0], [0, 1], [-1, 0], [0, -1]];
  const keys = dirs.map(([dx, dy]) => { const p = [cx + dx * r, cy + dy * r], t = [-dy * k, dx * k];
    return { p, in: [p[0] - t[0], p[1] - t[1]], out: [p[0] + t[0], p[1] + t[1]], continuity: 'C1' }; });
  if (reversed) { keys.reverse(); for (const q of keys) [q.in, q.out] = [q.out, q.in]; }
  return { id, type: 'bezier', closed: true, hidden: false, style, keys };
};
`;

/**
 * The bare bench page (bench/anim.html, no app) with window.__anim installed, from a test file's
 * `env` (harness.js setup()); `lottie`: also load lottie-web's player.
 */
export async function openComparePage(env, { viewport = { width: 1280, height: 800 }, lottie = false } = {}) {
  const page = await env.openBare('bench/anim.html', { viewport, scripts: lottie ? [LOTTIE] : [] });
  await installCompare(page);
  return page;
}

/** Installs window.__anim in the page: { doc(name), ours(doc, t, w, h), compare(a, b, w, h) }. */
export async function installCompare(page) {
  await page.evaluate(async () => {
    const { restore } = await import('/src/doc/restore.js');
    const { poseAt } = await import('/src/anim/index.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const { drawFrame } = await import('/src/anim/render/canvas2d.js');
    window.__anim = {
      async doc(name) { return restore(await (await fetch(`/examples/${name}.json`)).text()); },
      ours(doc, t, w, h) {
        const c = document.createElement('canvas');
        c.width = w; c.height = h;
        const ctx = c.getContext('2d');
        const s = w / doc.scene.width, bg = doc.scene.background === 'none' ? null : doc.scene.background;
        drawFrame(ctx, frameOf(doc, poseAt(doc, t), [s, 0, 0, s, 0, 0], { background: bg }));
        return ctx.getImageData(0, 0, w, h).data;
      },
      compare(a, b, w, h, tol = 32) {
        let close = 0, inside = 0, insideWorst = 0, insideBad = 0;
        const R = 3;
        for (let y = 0; y < h; y++) {
          for (let x = 0; x < w; x++) {
            const o = 4 * (y * w + x);
            const d = Math.max(Math.abs(a[o] - b[o]), Math.abs(a[o + 1] - b[o + 1]), Math.abs(a[o + 2] - b[o + 2]), Math.abs(a[o + 3] - b[o + 3]));
            if (d <= tol) close++;
            if (x < R || y < R || x >= w - R || y >= h - R) continue;
            let flat = true;
            for (let dy = -R; dy <= R && flat; dy++) {
              for (let dx = -R; dx <= R; dx++) {
                const q = 4 * ((y + dy) * w + x + dx);
                if (a[q] !== a[o] || a[q + 1] !== a[o + 1] || a[q + 2] !== a[o + 2] || a[q + 3] !== a[o + 3]) { flat = false; break; }
              }
            }
            if (!flat) continue;
            inside++;
            if (d > insideWorst) insideWorst = d;
            if (d > 8) insideBad++;
          }
        }
        return { close: close / (w * h), inside, insideWorst, insideBad };
      },
    };
  });
}

/**
 * The frames of an example played by another engine match ours: for each { frame, close, inside,
 * insideWorst, insideBad } of compare(), 99.5% of all pixels within 32/255, more than 10,000
 * pixels well inside shapes, and at most 0.1% of those beyond 8/255.
 */
export function assertFramesMatch(name, results) {
  for (const r of results) {
    assert.ok(r.close >= 0.995, `${name} frame ${r.frame}: ${(100 * r.close).toFixed(2)}% of pixels within 32/255 (99.5% asked)`);
    assert.ok(r.inside > 10000, `${name} frame ${r.frame}: ${r.inside} pixels well inside shapes`);
    assert.ok(r.insideBad <= 0.001 * r.inside, `${name} frame ${r.frame}: ${r.insideBad} pixels well inside shapes differ by more than 8/255 (worst ${r.insideWorst})`);
  }
}

/**
 * Thin strokes drawn by one back end (bench/anim.html, page.evaluate(thinStrokes, options)):
 * hairlines at several angles, a circle, a Catmull-Rom wave and a turned, scaled node's curve,
 * each drawn alone at each zoom of options.zooms (widths options.widths, local units, at dpr 1),
 * black on white. Along each stroke's centre line (the curve's own pointAt, every 1/4 device
 * pixel, 3 px or more from its ends) a gap is a place where the pixels across the stroke (the column,
 * or the row for a steep stroke, one pixel either side) hold less than a third of the darkness
 * the stroke's width covers (at least 8/255). Returns
 * per case { what, zoom, width, device (width in device px), samples, gaps, firstGap ([x, y]
 * device pixels, or null), ink (total
 * darkness / 255, the stroke's drawn coverage) }.
 */
export async function thinStrokes({ kind, msaa, zooms = [0.35, 0.6, 1, 1.6], widths = [0.5, 1, 1.5] }) {
  const R = await import('/src/anim/render/index.js');
  const S = await import('/src/splines/index.js');
  const W = 300, H = 200;
  const line = (id, a, L) => {
    const p0 = [-Math.cos(a) * L / 2, -Math.sin(a) * L / 2], p1 = [Math.cos(a) * L / 2, Math.sin(a) * L / 2];
    return { id, type: 'bezier', closed: false, hidden: false, style: {}, keys: [{ p: p0, in: p0, out: p0, continuity: 'C0' }, { p: p1, in: p1, out: p1, continuity: 'C0' }] };
  };
  const circle = (id, r) => {
    const k = 0.5523 * r, dirs = [[1, 0], [0, 1], [-1, 0], [0, -1]];
    return { id, type: 'bezier', closed: true, hidden: false, style: {}, keys: dirs.map(([dx, dy]) => {
      const p = [dx * r, dy * r], t = [-dy * k, dx * k];
      return { p, in: [p[0] - t[0], p[1] - t[1]], out: [p[0] + t[0], p[1] + t[1]], continuity: 'C1' };
    }) };
  };
  const wave = { id: 'wave', type: 'catmull-rom', closed: false, hidden: false, style: {},
    keys: [[-120, 0], [-60, -40], [0, 30], [60, -35], [120, 10]].map((p) => ({ p, continuity: 'C1' })) };
  const shapes = [
    ...[0, 0.05, 0.5, Math.PI / 4, 1.4].map((a, i) => ({ what: `hairline at ${(a * 180 / Math.PI).toFixed(0)}°`, curve: line(`l${i}`, a, 240), matrix: [1, 0, 0, 1, 0, 0] })),
    { what: 'circle', curve: circle('c', 80), matrix: [1, 0, 0, 1, 0, 0] },
    { what: 'Catmull-Rom wave', curve: wave, matrix: [1, 0, 0, 1, 0, 0] },
    { what: 'curve of a turned, scaled node', curve: wave, matrix: [0.9 * Math.cos(0.3), 0.9 * Math.sin(0.3), -0.6 * Math.sin(0.3), 0.6 * Math.cos(0.3), 0, 0] },
  ];
  const c = document.createElement('canvas');
  document.body.appendChild(c);
  const b = R.createBackend(kind, c, kind === 'webgl2' ? { msaa } : {});
  b.resize(W, H, 1);
  const out = [];
  for (const zoom of zooms) {
    for (const width of widths) {
      for (const s of shapes) {
        const curve = { ...s.curve, style: { stroke: '#000000', fill: 'none', width } };
        const view = [zoom, 0, 0, zoom, W / 2, H / 2];
        b.draw({ view, background: '#ffffff', items: [{ id: 'n', curves: [curve], fillRule: null, matrix: s.matrix, alpha: 1 }] });
        const px = b.readPixels(0, 0, W, H);
        const m = s.matrix, dev = (p) => { const x = m[0] * p[0] + m[2] * p[1] + m[4], y = m[1] * p[0] + m[3] * p[1] + m[5]; return [zoom * x + W / 2, zoom * y + H / 2]; };
        const dark = (x, y) => (x < 0 || y < 0 || x >= W || y >= H ? 0 : 255 - Math.min(px[4 * (y * W + x)], px[4 * (y * W + x) + 1], px[4 * (y * W + x) + 2]));
        // Device length, then samples every 1/4 px, the ends (caps) left out.
        let L = 0, prev = dev(S.pointAt(curve, 0));
        for (let i = 1; i <= 400; i++) { const q = dev(S.pointAt(curve, i / 400)); L += Math.hypot(q[0] - prev[0], q[1] - prev[1]); prev = q; }
        const n = Math.ceil(4 * L);
        // The darkness a column (or row) across the stroke must hold: a third of what its width covers.
        const sv = Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2])), device = width * zoom * sv, need = Math.max(8, (255 * Math.min(1, device)) / 3);
        let samples = 0, gaps = 0, firstGap = null;
        const a0 = dev(S.pointAt(curve, 0)), a1 = dev(S.pointAt(curve, 1));
        for (let i = 0; i <= n; i++) {
          const u = i / n;
          const [x, y] = dev(S.pointAt(curve, u));
          if (!curve.closed && (Math.hypot(x - a0[0], y - a0[1]) < 3 || Math.hypot(x - a1[0], y - a1[1]) < 3)) continue;
          if (x < 2 || y < 2 || x > W - 3 || y > H - 3) continue;
          const t = S.tangentAt(curve, u), tx = m[0] * t[0] + m[2] * t[1], ty = m[1] * t[0] + m[3] * t[1];
          const X = Math.floor(x), Y = Math.floor(y);
          let across = 0;
          for (let d = -1; d <= 1; d++) across += Math.abs(tx) >= Math.abs(ty) ? dark(X, Y + d) : dark(X + d, Y);
          samples++;
          if (across < need && !gaps++) firstGap = [+x.toFixed(2), +y.toFixed(2)];
        }
        let ink = 0;
        for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) ink += dark(x, y) / 255;
        out.push({ what: s.what, zoom, width, device, samples, gaps, firstGap, ink });
      }
    }
  }
  b.dispose(); c.remove();
  return out;
}
