// The animator as a person uses it: draw a curve, make it a node (Ctrl+G), key it at two times
// with the gizmo and Auto-key, scrub the Time slider and see the node move on the canvas (pixels,
// not only the model), play and pause, undo; and every animated example plays without errors.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, loadCurves, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** Whether the stage shows ink (a pixel far from white) within r CSS px of world point p. */
async function inkNear(page, p, r = 3) {
  return page.evaluate(async ([q, rad]) => {
    const app = window.app;
    app.view.renderNow();
    const [sx, sy] = app.worldToScreen(q);
    const box = document.querySelector('#render-host').getBoundingClientRect();
    const dpr = window.devicePixelRatio;
    const x = Math.round((sx - box.left - rad) * dpr), y = Math.round((sy - box.top - rad) * dpr), n = Math.round(2 * rad * dpr) + 1;
    const px = app.renderer.readPixels(x, y, n, n);
    for (let i = 0; i < px.length; i += 4) if (px[i + 3] > 128 && px[i] + px[i + 1] + px[i + 2] < 400) return true;
    return false;
  }, [p, r]);
}

const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
};

test('draw a curve, make a node, key it with the gizmo at two times, scrub: it moves on the canvas; undo', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await centreView(page);
  await page.keyboard.press('p');
  for (const p of [[-60, -60], [60, -60], [60, 60], [-60, 60]]) await clickWorld(page, p);
  await clickWorld(page, [-60, -60]); // closes the square
  await page.keyboard.press('v');
  await clickWorld(page, [0, -60]); // select it by its top edge
  await page.keyboard.press('Control+g');
  let doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length, 1);
  assert.deepEqual(doc.scene.nodes[0].shape.curves, [doc.curves[0].id]);
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'transform.idle');

  await page.getByRole('button', { name: 'Auto-key' }).click();
  await scrubTo(page, 0);
  await page.keyboard.press('Shift+K'); // every channel: K alone keys nothing on a node at rest (issue 15.14)
  await scrubTo(page, 1);
  await dragWorld(page, [0, 0], [150, 0]); // drag the body of the node
  doc = await getDoc(page);
  const tx = doc.animation.tracks.find((t) => t.channel === 'translate.x');
  assert.deepEqual(tx.keys.map((k) => [k.time, Math.round(k.value)]), [[0, 0], [1, 150]]);

  // The canvas shows the node where the playhead says.
  assert.equal(await inkNear(page, [210, -60]), true, 'at 1 s the top edge is 150 to the right');
  assert.equal(await inkNear(page, [-60, 0]), false, 'and no longer at the start');
  await scrubTo(page, 0);
  assert.equal(await inkNear(page, [-60, 0]), true, 'at 0 s it is back where it was drawn');
  assert.equal(await inkNear(page, [210, -60]), false);
  await scrubTo(page, 0.5);
  assert.equal(await inkNear(page, [15, 0]), true, 'halfway (ease in-out is symmetric): left edge at -60 + 75');

  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  const after = doc.animation.tracks.find((t) => t.channel === 'translate.x');
  assert.deepEqual(after.keys.map((k) => k.time), [0], 'undo takes back the key the drag made');
  assert.deepEqual(page.errors, []);
});

test('Play and Pause: by button and by Space; time comes from the clock', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.pause());
  await page.evaluate(() => window.app.setTime(0));
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.waitForFunction(() => window.app.getTime() > 0.2);
  assert.equal(await page.evaluate(() => window.app.isPlaying()), true);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  const t = await page.evaluate(() => window.app.getTime());
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  await page.locator('#stage').focus();
  await page.keyboard.press('Space');
  await page.waitForFunction((t0) => window.app.getTime() > t0 + 0.1, t);
  await page.keyboard.press('Space');
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  assert.deepEqual(page.errors, []);
});

for (const name of ['fish', 'ball', 'word', 'welcome']) {
  test(`the "${name}" example opens from the Examples menu and plays without errors; frames differ over time`, async () => {
    const page = await env.open();
    await page.getByRole('combobox', { name: 'Open an example' }).selectOption(name);
    await page.waitForFunction(() => window.app.isPlaying());
    await page.waitForFunction(() => window.app.getTime() > 0.3);
    await page.evaluate(() => window.app.pause());
    const shots = [];
    for (const t of [0, 0.7, 1.4]) {
      await scrubTo(page, t);
      shots.push(await page.evaluate(() => {
        window.app.view.renderNow();
        const c = window.app.renderer;
        const px = c.readPixels(0, 0, c.canvas.width, c.canvas.height);
        let h = 0;
        for (let i = 0; i < px.length; i += 16) h = (h * 31 + px[i] + 3 * px[i + 1] + 7 * px[i + 3]) >>> 0;
        return h;
      }));
    }
    assert.notEqual(shots[0], shots[1]);
    assert.notEqual(shots[1], shots[2]);
    assert.deepEqual(page.errors, []);
  });
}

test('Onion skin shows tinted ghosts of earlier and later frames; [ and ] step between keys', async () => {
  const page = await env.open();
  await page.getByRole('combobox', { name: 'Open an example' }).selectOption('ball');
  await page.waitForFunction(() => window.app.isPlaying());
  await page.evaluate(() => { window.app.pause(); window.app.setTime(0.5); });
  // Ghosts are drawn on the page layer under the shapes: count red- and green-tinted pixels of the stage.
  const tints = () => page.evaluate(() => {
    const c = document.querySelector('#scene'), d = window.app.stagePixels(0, 0, c.width, c.height);
    let red = 0, green = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] > d[i + 1] + 60 && d[i] > d[i + 2] + 60) red++;
      if (d[i + 1] > d[i] + 30 && d[i + 1] > d[i + 2] + 30) green++;
    }
    return { red, green };
  });
  const off = await tints();
  await page.getByRole('button', { name: 'Onion skin' }).click();
  assert.equal(await page.getByRole('button', { name: 'Onion skin' }).getAttribute('aria-pressed'), 'true');
  const on = await tints();
  assert.ok(on.red > off.red + 200 && on.green > off.green + 200, `ghosts: ${JSON.stringify({ off, on })}`);
  await page.locator('#stage').focus();
  await page.keyboard.press('o');
  assert.deepEqual(await tints(), off, 'O turns the ghosts off');

  await page.evaluate(() => window.app.selectNode('ball'));
  const times = await page.evaluate(async () => {
    const A = await import('/src/anim/index.js');
    return A.keyTimes(window.app.getDocument(), 'ball');
  });
  const fps = 30, at = (t) => Math.round(t * fps);
  const after = times.map(at).find((f) => f > at(0.5));
  await page.keyboard.press(']');
  assert.equal(at(await page.evaluate(() => window.app.getTime())), after);
  await page.keyboard.press('[');
  const before = times.map(at).filter((f) => f < after).pop();
  assert.equal(at(await page.evaluate(() => window.app.getTime())), before);
  await page.getByRole('button', { name: 'Next key' }).click();
  assert.equal(at(await page.evaluate(() => window.app.getTime())), after);
  assert.deepEqual(page.errors, []);
});

test('Ctrl+Z right after committing a field undoes the document (the field shows the result, no stray edit on leaving)', async () => {
  const page = await env.open();
  await page.getByRole('combobox', { name: 'Open an example' }).selectOption('welcome');
  await page.waitForFunction(() => window.app.isPlaying());
  await page.evaluate(() => { window.app.pause(); window.app.setTime(0); window.app.selectNode('tail'); });
  const before = await getDoc(page);
  const field = page.locator('#node-inspector').getByRole('textbox', { name: 'Pivot x' });
  await field.fill('300');
  await field.press('Enter');
  assert.equal((await getDoc(page)).scene.nodes[0].pivot[0], 300);
  await field.press('Control+z');
  assert.deepEqual((await getDoc(page)).scene, before.scene);
  assert.equal(await field.inputValue(), String(before.scene.nodes[0].pivot[0]));
  await page.keyboard.press('Tab');
  assert.deepEqual((await getDoc(page)).scene, before.scene, 'leaving the field makes no edit');
  assert.deepEqual(page.errors, []);
});
