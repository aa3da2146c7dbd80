// Import font with the real mouse and keyboard: the Font button opens the dialog, a font file is
// chosen, text typed, size set, the live preview draws, Import makes one nonzero-filled node per
// glyph (one undo step), and the counter of "o" is a hole on the stage (read from its pixels).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';
import { setup } from './harness.js';
import { getDoc } from './util.js';

const fixture = (name) => fileURLToPath(new URL(`../fixtures/fonts/${name}`, import.meta.url));

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** RGB of the stage at world point p (a 3 x 3 average, device pixels of the scene canvas). */
function pixelAt(page, p) {
  return page.evaluate((q) => {
    const [x, y] = window.app.worldToScreen(q);
    const rect = document.querySelector('#stage').getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const d = window.app.stagePixels(Math.round((x - rect.left) * dpr) - 1, Math.round((y - rect.top) * dpr) - 1, 3, 3);
    const avg = [0, 0, 0];
    for (let i = 0; i < d.length; i += 4) for (let c = 0; c < 3; c++) avg[c] += d[i + c] / 9;
    return avg.map(Math.round);
  }, p);
}

async function openDialog(page) {
  await page.getByRole('button', { name: 'Import font' }).click();
  const dialog = page.locator('#font-dialog');
  await dialog.waitFor({ state: 'visible' });
  return dialog;
}

test('the Font button opens the dialog; a TrueType font, typed text and a size import as filled glyph nodes with holes', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  const before = await getDoc(page);
  const dialog = await openDialog(page);
  await page.locator('#font-file').setInputFiles(fixture('DejaVuSans.ttf'));
  await page.waitForFunction(() => /DejaVu Sans/.test(document.querySelector('#font-status').textContent));
  assert.match(await page.locator('#font-status').textContent(), /TrueType, 6253 glyphs/);

  await page.locator('#font-text').click({ clickCount: 3 });
  await page.keyboard.type('oA8☃');
  await page.locator('#font-size').click({ clickCount: 3 });
  await page.keyboard.type('240');
  assert.match(await page.locator('#font-note').textContent(), /4 glyphs become nodes/);
  // DejaVu Sans has a snowman: nothing is missing.
  assert.doesNotMatch(await page.locator('#font-note').textContent(), /not in the font/);
  await page.locator('#font-text').click();
  await page.keyboard.press('End');
  await page.keyboard.press('Backspace');
  assert.match(await page.locator('#font-note').textContent(), /3 glyphs become nodes/);
  // The preview shows black outlines.
  const dark = await page.evaluate(() => {
    const c = document.querySelector('#font-preview');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 200) n++;
    return n / (c.width * c.height);
  });
  assert.ok(dark > 0.05 && dark < 0.8, `preview coverage ${dark}`);
  await page.screenshot({ path: '/tmp/fonts-dialog.png' });

  await dialog.getByRole('button', { name: 'Import' }).click();
  await dialog.waitFor({ state: 'hidden' });
  const doc = await getDoc(page);
  assert.deepEqual(doc.scene.nodes.map((n) => n.name), ['o', 'A', '8']);
  assert.deepEqual(doc.scene.nodes.map((n) => n.shape.curves.length), [2, 2, 3]);
  for (const n of doc.scene.nodes) assert.equal(n.shape.fillRule, 'nonzero');
  for (const c of doc.curves) {
    assert.equal(c.type, 'bezier');
    assert.equal(c.closed, true);
    assert.equal(c.style.fill, '#000000');
    assert.equal(c.style.stroke, 'none');
  }
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Import text "oA8"');
  // The text is centred in the view.
  const view = await page.evaluate(() => {
    const r = document.querySelector('#stage').getBoundingClientRect();
    return window.app.screenToWorld([r.left + r.width / 2, r.top + r.height / 2]);
  });
  const xs = doc.curves.flatMap((c) => c.keys.map((k) => k.p[0]));
  assert.ok(Math.abs((Math.min(...xs) + Math.max(...xs)) / 2 - view[0]) < 30, 'centred across');

  // The hole of "o": its inner contour's centre is the stage's background; its ring is black.
  await page.evaluate(() => { window.app.select(null); window.app.selectNode(null); });
  const o = doc.scene.nodes[0];
  const box = (c) => {
    const x = c.keys.map((k) => k.p[0]), y = c.keys.map((k) => k.p[1]);
    return { x0: Math.min(...x), x1: Math.max(...x), y0: Math.min(...y), y1: Math.max(...y) };
  };
  const area = (b) => (b.x1 - b.x0) * (b.y1 - b.y0);
  // A glyph's boxes, largest (the outline) first, then its counters.
  const boxes = (n) => n.shape.curves.map((id) => box(doc.curves.find((c) => c.id === id))).sort((a, b) => area(b) - area(a));
  const [bo, bi] = boxes(o);
  const centre = [(bi.x0 + bi.x1) / 2, (bi.y0 + bi.y1) / 2];
  const ring = [(bo.x0 + bi.x0) / 2, centre[1]];
  const hole = await pixelAt(page, centre), ink = await pixelAt(page, ring);
  assert.ok(Math.min(...hole) > 200, `the counter of "o" is not filled: ${hole}`);
  assert.ok(Math.max(...ink) < 60, `the ring of "o" is black: ${ink}`);
  // "A" has a triangular counter above its bar (its lower part is widest); "8" two round ones.
  const counterA = boxes(doc.scene.nodes[1])[1];
  const inA = await pixelAt(page, [(counterA.x0 + counterA.x1) / 2, counterA.y0 + 0.7 * (counterA.y1 - counterA.y0)]);
  assert.ok(Math.min(...inA) > 200, `the counter of "A" is a hole: ${inA}`);
  for (const c of boxes(doc.scene.nodes[2]).slice(1)) {
    const in8 = await pixelAt(page, [(c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2]);
    assert.ok(Math.min(...in8) > 200, `a counter of "8" is a hole: ${in8}`);
  }
  await page.screenshot({ path: '/tmp/fonts-imported.png' });

  // One undo removes the whole import.
  await page.locator('#stage').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Control+z');
  const undone = await getDoc(page);
  assert.deepEqual(undone.curves, before.curves);
  assert.deepEqual(undone.scene.nodes, before.scene.nodes);
  assert.deepEqual(page.errors, []);
});

test('a WOFF font, a CFF font, characters the font lacks, and a file that is not a font', async () => {
  const page = await env.open();
  const dialog = await openDialog(page);
  // Not a font: a clear message, Import stays disabled, the document is untouched.
  await page.locator('#font-file').setInputFiles({ name: 'notes.ttf', mimeType: 'font/ttf', buffer: Buffer.from('hello, this is not a font at all') });
  await page.waitForFunction(() => /could not be read/.test(document.querySelector('#font-status').textContent));
  assert.match(await page.locator('#font-status').textContent(), /notes\.ttf could not be read: not a font file/);
  assert.equal(await page.locator('#font-import').isDisabled(), true);

  await page.locator('#font-file').setInputFiles(fixture('fira-sans-latin-400-normal.woff'));
  await page.waitForFunction(() => /Fira Sans/.test(document.querySelector('#font-status').textContent));
  await page.locator('#font-text').click({ clickCount: 3 });
  await page.keyboard.type('Go✓☃');
  assert.match(await page.locator('#font-note').textContent(), /2 characters not in the font: ✓ ☃/);
  await page.keyboard.press('Enter');
  await dialog.waitFor({ state: 'hidden' });
  let doc = await getDoc(page);
  const names = doc.scene.nodes.map((n) => n.name);
  assert.deepEqual(names.slice(-2), ['G', 'o']);
  await page.locator('#toasts').getByText('2 characters not in the font: ✓ ☃').waitFor();

  await openDialog(page);
  await page.locator('#font-file').setInputFiles(fixture('NimbusSans-Regular.otf'));
  await page.waitForFunction(() => /Nimbus Sans \(OpenType CFF/.test(document.querySelector('#font-status').textContent));
  await page.locator('#font-text').click({ clickCount: 3 });
  await page.keyboard.type('e');
  await dialog.getByRole('button', { name: 'Import', exact: true }).click();
  await dialog.waitFor({ state: 'hidden' });
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes.at(-1).name, 'e');
  assert.equal(doc.scene.nodes.at(-1).shape.curves.length, 2);
  assert.deepEqual(page.errors, []);
});

test('imported glyphs draw with their counters open in both renderer back ends (Canvas2D and WebGL2)', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  const dialog = await openDialog(page);
  await page.locator('#font-file').setInputFiles(fixture('NimbusSans-Regular.otf'));
  await page.waitForFunction(() => /Nimbus Sans/.test(document.querySelector('#font-status').textContent));
  await page.locator('#font-text').click({ clickCount: 3 });
  await page.keyboard.type('oB');
  await page.keyboard.press('Enter');
  await dialog.waitFor({ state: 'hidden' });
  const out = await page.evaluate(async () => {
    const R = await import('/src/anim/render/index.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const doc = window.app.getDocument(), pose = window.app.getPose();
    const pts = doc.curves.flatMap((c) => c.keys.map((k) => k.p));
    const x0 = Math.min(...pts.map((p) => p[0])), x1 = Math.max(...pts.map((p) => p[0]));
    const y0 = Math.min(...pts.map((p) => p[1])), y1 = Math.max(...pts.map((p) => p[1]));
    const W = 400, H = 200, s = Math.min((W - 20) / (x1 - x0), (H - 20) / (y1 - y0));
    const view = [s, 0, 0, s, 10 - x0 * s, 10 - y0 * s];
    // The counter of "o" (its smaller contour) and of "B"'s upper bowl: centres of their boxes.
    const centres = doc.scene.nodes.map((n) => {
      const boxes = n.shape.curves.map((id) => {
        const ks = doc.curves.find((c) => c.id === id).keys.map((k) => k.p);
        const b = [Math.min(...ks.map((p) => p[0])), Math.max(...ks.map((p) => p[0])), Math.min(...ks.map((p) => p[1])), Math.max(...ks.map((p) => p[1]))];
        return { b, area: (b[1] - b[0]) * (b[3] - b[2]) };
      }).sort((a, b) => b.area - a.area);
      const c = boxes[boxes.length - 1].b, o = boxes[0].b;
      return { hole: [(c[0] + c[1]) / 2 * s + view[4], (c[2] + c[3]) / 2 * s + view[5]], ink: [(o[0] + c[0]) / 2 * s + view[4], (c[2] + c[3]) / 2 * s + view[5]] };
    });
    const result = {};
    for (const kind of ['canvas2d', 'webgl2']) {
      const canvas = document.createElement('canvas');
      document.body.append(canvas);
      const b = R.createBackend(kind, canvas);
      b.resize(W, H, 1);
      b.draw(frameOf(doc, pose, view, { background: '#ffffff' }));
      result[kind] = centres.map(({ hole, ink }) => ({
        hole: Array.from(b.readPixels(Math.round(hole[0]), Math.round(hole[1]), 1, 1)).slice(0, 3),
        ink: Array.from(b.readPixels(Math.round(ink[0]), Math.round(ink[1]), 1, 1)).slice(0, 3),
      }));
      b.dispose(); canvas.remove();
    }
    return result;
  });
  for (const kind of ['canvas2d', 'webgl2']) {
    out[kind].forEach(({ hole, ink }, i) => {
      assert.ok(Math.min(...hole) > 200, `${kind}: the counter of glyph ${i} is open: ${hole}`);
      assert.ok(Math.max(...ink) < 60, `${kind}: the glyph ${i} itself is filled: ${ink}`);
    });
  }
  assert.deepEqual(page.errors, []);
});

test('the two font words open from the Examples menu, draw in their letters\' colours, and "Curves" rises in', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  const menu = page.getByRole('combobox', { name: 'Open an example' });
  for (const [name, word] of [['word-spline', 'Spline'], ['word-curves', 'Curves']]) {
    await menu.selectOption(name);
    await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name);
    const doc = await getDoc(page);
    assert.deepEqual(doc.scene.nodes.map((n) => n.name).join(''), word);
    for (const n of doc.scene.nodes) assert.equal(n.shape.fillRule, 'nonzero');
    // At 3 s every letter is in place: count the pixels of each letter's own colour.
    const counts = await page.evaluate(() => {
      window.app.pause();
      window.app.setTime(3);
      const doc = window.app.getDocument();
      const px = window.app.stagePixels(0, 0, 1000, 700);
      const fills = doc.scene.nodes.map((n) => doc.curves.find((c) => c.id === n.shape.curves[0]).style.fill);
      const rgb = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
      return fills.map((f) => {
        const [r, g, b] = rgb(f);
        let n = 0;
        for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - r) + Math.abs(px[i + 1] - g) + Math.abs(px[i + 2] - b) < 12) n++;
        return n;
      });
    });
    counts.forEach((n, i) => assert.ok(n > 300, `${name}: letter ${word[i]} is drawn (${n} pixels of its colour)`));
  }
  // "Curves" at 0.3 s: the first letter is rising, the last has not appeared yet.
  const early = await page.evaluate(() => {
    window.app.setTime(0.3);
    const pose = window.app.getPose(), doc = window.app.getDocument();
    return doc.scene.nodes.map((n) => [pose[n.id].alpha, pose[n.id].translate[1]]);
  });
  assert.ok(early[0][0] > 0 && early[0][1] > 0, `C is on its way up: ${early[0]}`);
  assert.equal(early.at(-1)[0], 0, 's is not there yet');
  assert.deepEqual(page.errors, []);
});

test('a font file dropped on the dialog opens as if chosen', async () => {
  const page = await env.open();
  await openDialog(page);
  const { readFileSync } = await import('node:fs');
  const bytes = [...readFileSync(fixture('NimbusSans-Regular.otf'))];
  const transfer = await page.evaluateHandle((b) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(b)], 'NimbusSans-Regular.otf', { type: 'font/otf' }));
    return dt;
  }, bytes);
  await page.locator('#font-dialog').dispatchEvent('dragover', { dataTransfer: transfer });
  await page.locator('#font-dialog').dispatchEvent('drop', { dataTransfer: transfer });
  await page.waitForFunction(() => /Nimbus Sans \(OpenType CFF, 855 glyphs\)/.test(document.querySelector('#font-status').textContent));
  assert.equal(await page.locator('#font-import').isDisabled(), false);
  assert.deepEqual(page.errors, []);
});
