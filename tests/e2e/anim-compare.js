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
