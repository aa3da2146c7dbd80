// The gallery of animals in the browser: each opens from the Examples menu (the real select),
// is shown as its file says, draws its animal on the stage (pixels of its body's fill colour and
// a fair share of the scene covered), and raises no page or console error.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

const ANIMALS = ['cat', 'rabbit', 'elephant', 'horse', 'bird', 'turtle', 'fish'];
/** The curve whose fill is the animal's own colour. */
const BODY = { fish: 'koi-body', turtle: 'turtle-shell' };

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** In the stage canvas: how many pixels of the scene rectangle are off its background, and how
 *  many are the body's fill colour (each channel within 8). */
function countPixels({ body }) {
  const doc = window.app.getDocument();
  const stage = document.querySelector('#stage').getBoundingClientRect();
  const dpr = window.devicePixelRatio;
  const a = window.app.worldToScreen([0, 0]), b = window.app.worldToScreen([doc.scene.width, doc.scene.height]);
  // Two pixels in from the scene's edges (the stage frames the scene with a line).
  const x0 = Math.ceil((a[0] - stage.left) * dpr) + 2, y0 = Math.ceil((a[1] - stage.top) * dpr) + 2;
  const x1 = Math.floor((b[0] - stage.left) * dpr) - 2, y1 = Math.floor((b[1] - stage.top) * dpr) - 2;
  const w = x1 - x0, h = y1 - y0;
  const px = window.app.stagePixels(x0, y0, w, h);
  const hex = (s) => [1, 3, 5].map((i) => parseInt(s.slice(i, i + 2), 16));
  const bg = hex(doc.scene.background), fill = hex(doc.curves.find((c) => c.id === body).style.fill);
  let off = 0, own = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.max(...[0, 1, 2].map((c) => Math.abs(px[i + c] - bg[c]))) > 24) off++;
    if (Math.max(...[0, 1, 2].map((c) => Math.abs(px[i + c] - fill[c]))) <= 8) own++;
  }
  return { w, h, off, own, total: w * h };
}

test('every animal opens from the Examples menu as its file says, and draws', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  const menu = page.getByRole('combobox', { name: 'Open an example' });
  const labels = await menu.locator('option').allTextContents();
  for (const name of ANIMALS) {
    const option = menu.locator(`option[value="${name}"]`);
    assert.equal(await option.count(), 1, `${name} is in the menu (${labels})`);
    await menu.selectOption(name);
    await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name);
    const expected = await page.evaluate(async (n) => {
      const { restore } = await import('/src/doc/restore.js');
      return restore(await (await fetch(`/examples/${n}.json`)).text());
    }, name);
    // As it is, named after the example (it has no name of its own: issue 15.16).
    assert.deepEqual(await page.evaluate(() => window.app.getDocument()), { ...expected, name: expected.name ?? name }, `${name} is shown as it is`);
    // Its animation plays; pause on its first frame so the picture is the drawing as authored.
    await page.evaluate(() => { window.app.pause(); window.app.setTime(0); });
    const r = await page.evaluate(countPixels, { body: BODY[name] ?? `${name}-body` });
    assert.ok(r.w > 300 && r.h > 200, `${name}: the scene fills the stage (${r.w} x ${r.h})`);
    // The koi is small in its big pond; the other animals fill a good part of their stage.
    const [offShare, ownShare] = name === 'fish' ? [0.03, 0.001] : [0.08, 0.02];
    assert.ok(r.off > offShare * r.total, `${name}: ${r.off} of ${r.total} pixels drawn`);
    assert.ok(r.own > ownShare * r.total, `${name}: ${r.own} of ${r.total} pixels in the body's colour`);
  }
  assert.deepEqual(page.errors, []);
});

test('each animal moves: it plays when opened, and its frames differ from the first', async () => {
  const page = await env.open('', { viewport: { width: 1280, height: 800 } });
  const menu = page.getByRole('combobox', { name: 'Open an example' });
  for (const name of ANIMALS.filter((n) => n !== 'fish')) {
    await menu.selectOption(name);
    await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name);
    assert.equal(await page.evaluate(() => window.app.isPlaying()), true, `${name} plays at once`);
    const changed = await page.evaluate(() => {
      window.app.pause();
      const d = window.app.getDocument().animation.duration;
      const grab = (t) => { window.app.setTime(t); return window.app.stagePixels(0, 0, 1000, 700); };
      const a = grab(0);
      let most = 0;
      for (let k = 1; k < 8; k++) {
        const b = grab((d * k) / 8);
        let n = 0;
        for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) n++;
        most = Math.max(most, n);
      }
      return most;
    });
    assert.ok(changed > 100, `${name}: ${changed} pixels change as it moves`);
  }
  assert.deepEqual(page.errors, []);
});
