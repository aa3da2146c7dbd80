// Drawing many keys quickly draws the same picture (issue 19.5): stamped key markers against the
// path the editor drew before (markers.js), a drag of every key of a curve drawn as a shifted
// bitmap against the drawing after the drop (dragpicture.js), and a nudged curve's moved path
// against a fresh drawing of the same document (paths.js shiftPath). Compared in the pixels.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { frames } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('stamped markers are within 1/3 pixel of their keys (the path\'s within 1/4) and differ from the path only at their edges, at dpr 1, 1.5 and 2', async () => {
  const page = await env.openBare('bench/anim.html');
  const results = await page.evaluate(async () => {
    const M = await import('/src/editor/markers.js');
    const W = 400, H = 300;
    let seed = 7;
    const rand = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    // Markers apart (one every 21 px, each shape in turn) and markers crowded (as a huge curve's).
    const apart = (shapes) => { const out = []; let k = 0; for (let y = 15; y < H - 10; y += 21) for (let x = 15; x < W - 10; x += 21) out.push(x + rand(), y + rand(), shapes[k++ % shapes.length]); return out; };
    const crowd = (n, shapes) => { const out = []; for (let i = 0; i < n; i++) out.push(rand() * W, rand() * H, shapes[Math.floor(rand() * shapes.length)]); return out; };
    const plain = (items) => ({ fill: '#ffffff', stroke: '#2563eb', lineWidth: 1.5, r: 4, items });
    const chosen = (items) => ({ fill: '#2563eb', stroke: '#2563eb', lineWidth: 1.5, r: 5, items });
    const dots = (items) => ({ fill: '#2563eb', stroke: null, lineWidth: 1.5, r: 4, items });
    const sets = [
      ['apart, unselected', [plain(apart([0, 1, 2, 3, 4]))], true],
      ['apart, selected', [chosen(apart([0, 1, 2, 4]))], true],
      ['crowded, both', [plain(crowd(400, [0, 1, 2, 4])), chosen(crowd(300, [0, 1, 2, 4]))], false],
      ['crowded, dense dots and selected', [dots(crowd(3000, [3])), chosen(crowd(500, [2]))], false],
    ];
    const out = [];
    for (const dpr of [1, 1.5, 2]) {
      for (const [name, batches, isolated] of sets) {
        const draw = (fn) => {
          const c = document.createElement('canvas');
          c.width = W * dpr; c.height = H * dpr;
          const g = c.getContext('2d', { willReadFrequently: true });
          g.fillStyle = '#f0f0f0'; g.fillRect(0, 0, c.width, c.height);
          fn(g);
          return g.getImageData(0, 0, c.width, c.height).data;
        };
        const a = draw((g) => M.stampMarkers(g, batches, dpr)), b = draw((g) => M.pathMarkers(g, batches, dpr));
        const w = W * dpr;
        let max = 0, sum = 0, far = 0, ink = 0;
        for (let i = 0; i < a.length; i += 4) {
          let d = 0;
          for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(a[i + k] - b[i + k]));
          max = Math.max(max, d); sum += d;
          if (d > 64) far++;
          if (b[i] !== 240 || b[i + 1] !== 240 || b[i + 2] !== 240) ink++;
        }
        // Each apart marker's centroid (of its difference from the background) against its exact
        // position, in the stamped picture and in the path's.
        let worst = 0, pathWorst = 0;
        if (isolated) {
          const items = batches[0].items;
          const centroid = (d, cx, cy) => {
            let s = 0, sx = 0, sy = 0;
            for (let y = Math.floor((cy - 9) * dpr); y < Math.ceil((cy + 9) * dpr); y++) {
              for (let x = Math.floor((cx - 9) * dpr); x < Math.ceil((cx + 9) * dpr); x++) {
                const i = (y * w + x) * 4, v = Math.abs(d[i] - 240) + Math.abs(d[i + 1] - 240) + Math.abs(d[i + 2] - 240);
                s += v; sx += v * (x + 0.5); sy += v * (y + 0.5);
              }
            }
            return [sx / s, sy / s];
          };
          const off = (p, x, y) => Math.max(Math.abs(p[0] - x * dpr), Math.abs(p[1] - y * dpr));
          for (let i = 0; i < items.length; i += 3) {
            worst = Math.max(worst, off(centroid(a, items[i], items[i + 1]), items[i], items[i + 1]));
            pathWorst = Math.max(pathWorst, off(centroid(b, items[i], items[i + 1]), items[i], items[i + 1]));
          }
        }
        out.push({ dpr, name, max, mean: sum / (a.length / 4), far, ink, worst, pathWorst });
      }
    }
    return out;
  });
  for (const r of results) {
    const what = `${r.name} at dpr ${r.dpr}`;
    assert.ok(r.ink > 1000, `${what}: markers drawn`);
    assert.ok(r.mean < 2.5, `${what}: mean difference ${r.mean.toFixed(2)} / 255`);
    assert.ok(r.far <= 0.005 * r.ink, `${what}: ${r.far} of ${r.ink} pixels differ by more than 64 / 255`);
    // Device pixels. The path itself is up to about 1/5 off (Skia's scan converter puts edges on
    // rows a quarter of a pixel apart); a sprite's phase adds up to 1/16 across and 1/8 down.
    if (r.name.startsWith('apart')) {
      assert.ok(r.pathWorst < 0.25, `${what}: the path's markers are ${r.pathWorst.toFixed(3)} px from their keys`);
      assert.ok(r.worst < 1 / 3, `${what}: a stamped marker is ${r.worst.toFixed(3)} px from its key (the path's: ${r.pathWorst.toFixed(3)})`);
    }
    if (r.name.startsWith('apart')) assert.ok(r.max <= 128 && r.far <= 0.001 * r.ink, `${what}: largest difference ${r.max}, ${r.far} pixels beyond 64`);
  }
});

// A spiral of n keys of `type` (the editor bench's shape, smaller).
const spiral = (n, type = 'catmull-rom') => ({
  format: 'spline-studio', version: 1,
  curves: [{ id: 'big', name: 'Big', type, keys: Array.from({ length: n }, (_, i) => {
    const a = i * 0.02, r = 50 + i * 0.1;
    return { p: [r * Math.cos(a), r * Math.sin(a)] };
  }) }],
});

// In the page: the stage as seen (every canvas of #stage over the others) kept as `name`, and the
// comparison of two kept pictures outside a circle of `mask` CSS pixels around `at`.
const keep = (page, name) => page.evaluate((name) => {
  const layers = [...document.querySelectorAll('#stage canvas')].filter((c) => c.style.display !== 'none');
  const out = document.createElement('canvas');
  out.width = layers[0].width; out.height = layers[0].height;
  const g = out.getContext('2d');
  for (const c of layers) g.drawImage(c, 0, 0);
  (window.__kept ??= {})[name] = { data: g.getImageData(0, 0, out.width, out.height).data, width: out.width };
}, name);
const compare = (page, a, b, at, mask = 14) => page.evaluate(([a, b, at, mask]) => {
  const A = window.__kept[a], B = window.__kept[b], rect = document.querySelector('#stage').getBoundingClientRect();
  const dpr = A.width / rect.width, cx = (at[0] - rect.left) * dpr, cy = (at[1] - rect.top) * dpr;
  let max = 0, sum = 0, n = 0, ink = 0, far = 0;
  for (let i = 0; i < A.data.length; i += 4) {
    const p = i / 4, x = p % A.width, y = Math.floor(p / A.width);
    if (Math.hypot(x + 0.5 - cx, y + 0.5 - cy) < mask * dpr) continue;
    let d = 0;
    for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(A.data[i + k] - B.data[i + k]));
    max = Math.max(max, d); sum += d; n++;
    if (d > 32) far++;
    if (Math.abs(B.data[i] - 37) < 30 && Math.abs(B.data[i + 2] - 235) < 30) ink++; // accent: outline and markers
  }
  return { max, mean: sum / n, ink, far, n };
}, [a, b, at, mask]);

// Select the curve (a click on its stroke) and all its keys (Ctrl+A); the screen point of key i.
async function selectAll(page, n) {
  const p = await page.evaluate((n) => window.app.getDocument().curves[0].keys.slice(n - 2).map((k) => window.app.worldToScreen(k.p)), n);
  await page.mouse.click(Math.round((p[0][0] + p[1][0]) / 2), Math.round((p[0][1] + p[1][1]) / 2));
  await page.keyboard.press('Control+a');
  await page.waitForFunction((n) => window.app.getSelection()?.keys?.length === n, n);
}
// The key nearest the middle of the stage: its index.
const middleKey = (page) => page.evaluate(() => {
  const r = document.querySelector('#stage').getBoundingClientRect(), cx = r.left + r.width / 2, cy = r.top + r.height / 2;
  let best = 0, d = Infinity;
  window.app.getDocument().curves[0].keys.forEach((k, i) => { const [x, y] = window.app.worldToScreen(k.p), e = Math.hypot(x - cx, y - cy); if (e < d) { d = e; best = i; } });
  return best;
});

for (const [label, zoomIn, path, pictures] of [
  ['on screen', 0, [[7, 3], [23, -11], [40, 6]], 1],
  // Zoomed in, the curve is wider than the picture's margin: moving 300 px brings in parts the
  // first picture did not hold, and it is drawn again there.
  ['zoomed in past the picture\'s margin', 6, [[90, 10], [190, 20], [300, 30]], 2],
]) {
  test(`a drag of all 2,000 keys (${label}) moves one picture by whole pixels, and it is the picture drawn after the drop`, async () => {
    const page = await env.open('', { viewport: { width: 900, height: 700 } });
    await page.evaluate((doc) => window.app.loadDocument(doc), spiral(2000));
    for (let i = 0; i < zoomIn; i++) await page.keyboard.press('+');
    await frames(page);
    await selectAll(page, 2000);
    const index = await middleKey(page);
    const start = await page.evaluate((i) => window.app.worldToScreen(window.app.getDocument().curves[0].keys[i].p), index), from = start.map(Math.round);
    const before = await page.evaluate(() => ({ ...window.app.view.stats }));
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    let to = from;
    for (const [dx, dy] of path) { to = [from[0] + dx, from[1] + dy]; await page.mouse.move(to[0], to[1]); await frames(page); }
    const stats = await page.evaluate(() => ({ ...window.app.view.stats }));
    assert.ok(stats.shifted - before.shifted >= path.length, `every frame of the drag drew the picture shifted (${stats.shifted - before.shifted} of ${path.length})`);
    assert.equal(stats.pictures - before.pictures, pictures, 'pictures drawn');
    await keep(page, 'drag');
    await page.mouse.up();
    await frames(page);
    await keep(page, 'drop');
    const moved = await page.evaluate((i) => window.app.getDocument().curves[0].keys[i].p, index);
    const at = await page.evaluate((p) => window.app.worldToScreen(p), moved);
    assert.ok(Math.hypot(at[0] - start[0] - (to[0] - from[0]), at[1] - start[1] - (to[1] - from[1])) < 0.05, `the grabbed key moved with the pointer (${start} -> ${at}; ${from} -> ${to})`);
    const d = await compare(page, 'drag', 'drop', to);
    assert.ok(d.ink > 2000, `the outline and markers are on screen (${d.ink} accent pixels)`);
    // The same but for a few markers a phase apart: the picture moves by whole pixels, the keys by
    // the pointer's step in world units, rounded (within 0.01 px), which sets a marker on the
    // other side of a sprite phase now and then.
    assert.ok(d.max <= 80 && d.mean < 0.05 && d.far < 0.001 * d.n, `the dragged picture is the dropped one: largest difference ${d.max}, mean ${d.mean.toFixed(4)}, ${d.far} pixels beyond 32`);
    assert.deepEqual(page.errors, []);
  });
}

test('a nudge of all keys draws the curve where a fresh drawing of the nudged document puts it', async () => {
  const page = await env.open('', { viewport: { width: 900, height: 700 } });
  await page.evaluate((doc) => window.app.loadDocument(doc), spiral(3000, 'bspline'));
  await selectAll(page, 3000);
  for (const key of ['ArrowRight', 'ArrowDown', 'Shift+ArrowLeft']) await page.keyboard.press(key);
  await frames(page);
  const d = await page.evaluate(async () => {
    const { createBackend } = await import('/src/anim/render/index.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const { restore } = await import('/src/doc/restore.js');
    // The view from the app's own mapping: page point = stage corner + view · world.
    const rect = document.querySelector('#stage').getBoundingClientRect();
    const o = window.app.worldToScreen([0, 0]), x = window.app.worldToScreen([1, 0]), y = window.app.worldToScreen([0, 1]);
    const view = [x[0] - o[0], x[1] - o[1], y[0] - o[0], y[1] - o[1], o[0] - rect.left, o[1] - rect.top];
    const live = window.app.renderer.canvas;
    const c = document.createElement('canvas'), fresh = createBackend('canvas2d', c);
    fresh.resize(rect.width, rect.height, live.width / rect.width);
    fresh.draw(frameOf(restore(window.app.getDocument()), null, view)); // new curve objects: paths traced anew
    const A = window.app.renderer.readPixels(0, 0, live.width, live.height), B = fresh.readPixels(0, 0, c.width, c.height);
    let max = 0, sum = 0, ink = 0;
    for (let i = 0; i < A.length; i++) { const v = Math.abs(A[i] - B[i]); max = Math.max(max, v); sum += v; if (i % 4 === 3 && B[i] > 128) ink++; }
    return { max, mean: sum / A.length, ink, moved: window.app.getDocument().curves[0].keys[0].p };
  });
  assert.ok(d.ink > 2000, `the curve is drawn (${d.ink} pixels)`);
  assert.ok(d.max <= 8 && d.mean < 0.01, `largest difference ${d.max}, mean ${d.mean.toFixed(4)}`);
  assert.deepEqual(page.errors, []);
});
