// The app opens on the example document, draws it, and reports no errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('the page served by npm start loads without console or page errors', async () => {
  const page = await env.open();
  // Loaded, and two frames drawn: errors from loading or the first draws have been reported.
  await page.waitForFunction(() => document.readyState === 'complete');
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  assert.deepEqual(page.errors, []);
  // The title bar names the document, then the app (issue 15.16: an unnamed drawing is "drawing").
  const name = await page.evaluate(() => window.app.getDocument().name ?? 'drawing');
  assert.equal(await page.title(), `${name} — Spline Studio`);
});

test('first open shows the example document, drawn on the canvas', async () => {
  const page = await env.open();
  const doc = await page.evaluate(() => window.app.getDocument());
  assert.equal(doc.format, 'spline-studio');
  assert.ok(doc.curves.length >= 3, 'the example has several curves');
  assert.deepEqual(new Set(doc.curves.map((c) => c.type)), new Set(['bezier', 'hermite', 'bspline', 'catmull-rom']));
  // Read pixels of the scene canvas at points of every curve: each must be painted in its stroke.
  const painted = await page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const { pointAt } = await import('/src/splines/index.js');
    const canvas = document.querySelector('#scene');
    const rect = canvas.getBoundingClientRect(), dpr = canvas.width / rect.width;
    const doc = window.app.getDocument(), pose = window.app.getPose();
    // A node's curves are drawn through its world matrix at the playhead (the cat's tail swishes).
    const matrixOf = (c) => pose[doc.scene.nodes.find((n) => n.shape.curves.includes(c.id))?.id]?.matrix ?? [1, 0, 0, 1, 0, 0];
    return doc.curves.map((c) => {
      const [px0, py0] = pointAt(c, 0.37), m = matrixOf(c);
      const [x, y] = window.app.worldToScreen([m[0] * px0 + m[2] * py0 + m[4], m[1] * px0 + m[3] * py0 + m[5]]);
      const px = window.app.stagePixels(Math.round((x - rect.left) * dpr) - 1, Math.round((y - rect.top) * dpr) - 1, 3, 3);
      const hex = c.style.stroke;
      const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      let best = Infinity;
      for (let i = 0; i < px.length; i += 4) best = Math.min(best, Math.abs(px[i] - want[0]) + Math.abs(px[i + 1] - want[1]) + Math.abs(px[i + 2] - want[2]));
      return { name: c.name, best };
    });
  });
  for (const { name, best } of painted) assert.ok(best < 60, `${name} is drawn in its stroke colour (distance ${best})`);
  assert.deepEqual(page.errors, []);
});

test('window.app maps world to page coordinates and back', async () => {
  const page = await env.open();
  const r = await page.evaluate(() => {
    const p = [123.5, -45.25];
    const box = document.querySelector('#overlay').getBoundingClientRect();
    const cam = window.app.getCamera();
    return {
      back: window.app.screenToWorld(window.app.worldToScreen(p)),
      corner: window.app.worldToScreen([cam.x, cam.y]), // the view's top-left world point
      left: box.left, top: box.top,
      centre: window.app.screenToWorld([box.left + box.width / 2, box.top + box.height / 2]),
      expectCentre: [cam.x + box.width / 2 / cam.zoom, cam.y + box.height / 2 / cam.zoom],
    };
  });
  assert.ok(Math.abs(r.back[0] - 123.5) < 1e-9 && Math.abs(r.back[1] + 45.25) < 1e-9, 'round trip');
  assert.ok(Math.abs(r.corner[0] - r.left) < 1e-9 && Math.abs(r.corner[1] - r.top) < 1e-9, 'page pixels of the canvas corner');
  assert.ok(Math.abs(r.centre[0] - r.expectCentre[0]) < 1e-9 && Math.abs(r.centre[1] - r.expectCentre[1]) < 1e-9, 'the canvas centre');
});

test('the controls other code relies on have their accessible names', async () => {
  const page = await env.open();
  for (const name of ['Select', 'Add point', 'Delete point', 'Undo', 'Redo', 'Show math', 'Export JSON', 'Import', 'Export SVG', 'Export PNG', 'New']) {
    assert.equal(await page.getByRole('button', { name, exact: true }).count(), 1, `button "${name}"`);
  }
  assert.equal(await page.getByRole('combobox', { name: 'Curve type', exact: true }).count(), 1);
  assert.equal(await page.getByRole('combobox', { name: 'Continuity', exact: true }).count(), 1);
  assert.equal(await page.getByRole('checkbox', { name: 'Closed', exact: true }).count(), 1);
  const options = await page.locator('#curve-type option').allTextContents();
  assert.deepEqual(options, ['Hermite', 'Bezier', 'B-spline', 'Catmull-Rom']);
});

test('every example opens from the Examples menu, and Undo returns to the drawing before it', async () => {
  const page = await env.open();
  const mine = await page.evaluate(() => window.app.getDocument());
  for (const [value, file] of [['letters', 'letters'], ['bases', 'bases'], ['welcome', 'welcome']]) {
    await page.getByRole('combobox', { name: 'Open an example' }).selectOption(value);
    await page.waitForFunction((f) => window.app.undoLabel() === `Open example "${f}"`, file);
    const expected = await page.evaluate(async (f) => {
      const { restore } = await import('/src/doc/restore.js');
      return restore(await (await fetch(`/examples/${f}.json`)).text());
    }, file);
    // As it is, named after the example (it has no name of its own: issue 15.16).
    assert.deepEqual(await page.evaluate(() => window.app.getDocument()), { ...expected, name: expected.name ?? file }, `${file} is shown as it is`);
  }
  for (let k = 0; k < 3; k++) await page.keyboard.press('Control+z');
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), mine);
  assert.deepEqual(page.errors, []);
});

test('window.app.dispose() takes the studio down: no listener is left on the editor, its store or the animator, and keys and buttons do nothing', async () => {
  const page = await env.open();
  const stage = page.locator('#stage');
  await stage.focus();
  await page.keyboard.press('p');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'pen.idle', 'before: P picks Add point');
  await page.keyboard.press('v');
  const counts = () => page.evaluate(() => ({
    editor: window.app.editor.listeners.size, store: window.app.editor.store.listeners.size, animator: window.app.animator.listeners.size,
  }));
  const mounted = await counts();
  assert.ok(mounted.editor > 10 && mounted.store >= 2 && mounted.animator >= 3, `the panels listen while mounted (${JSON.stringify(mounted)})`);
  await page.evaluate(() => window.app.dispose());
  assert.deepEqual(await counts(), { editor: 0, store: 0, animator: 0 }, 'every mount and install unsubscribed');
  await stage.focus();
  await page.keyboard.press('p');
  await page.getByRole('button', { name: 'Add point' }).click();
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'select.idle', 'after: neither the key nor the button reaches the editor');
  assert.equal(await page.locator('#timeline').evaluate((el) => el.childElementCount), 0, 'the timeline is taken out of its element');
  assert.deepEqual(page.errors, []);
});
