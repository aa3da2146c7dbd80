// Shared by the browser tests of the animation exports (Lottie, animated SVG): our own frame of a
// document at a time, drawn in the page by the renderer's Canvas2D back end (frameOf + poseAt, the
// renderer's paint rules), and a comparison of two RGBA images: the share of pixels within a
// tolerance, and the worst difference over pixels well inside shapes (whose 7 x 7 neighbourhood
// in our frame is one colour, so antialiasing cannot reach them).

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
