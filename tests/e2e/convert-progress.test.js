// Issue 7, defect 6: converting a huge curve runs in slices: past 200 ms it shows its progress with
// Cancel, the page keeps answering, Cancel changes nothing, and a finished conversion is one undo step.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

/** A wavy open Bezier curve of n keys with smooth handles (far from any B-spline: a real fit). */
function hugeDoc(n) {
  const keys = [];
  for (let i = 0; i < n; i++) {
    const x = i * 2, y = 40 * Math.sin(i * 0.7) + 15 * Math.sin(i * 2.3);
    keys.push({ p: [x, y], in: [x - 0.6, y - 3], out: [x + 0.6, y + 3], continuity: 'C0' });
  }
  return { format: 'spline-studio', version: 2, curves: [{ id: 'big', name: 'Big', type: 'bezier', keys }] };
}

test('a 100,000-key conversion shows progress with Cancel; Cancel keeps the curve; a finished one is one undo step', async () => {
  const page = await env.open();
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.select('big', []); }, hugeDoc(100_000));
  const before = await page.evaluate(() => JSON.stringify(window.app.getDocument()));

  await page.locator('#curve-type').selectOption('bspline');
  // As soon as the progress notice shows, the real mouse on its Cancel (input is handled between
  // the conversion's slices). One round trip finds the button, so the click lands mid-conversion.
  const box = await page.waitForFunction(() => {
    const t = document.querySelector('.toast[data-key="convert"]');
    if (!t || !/Converting "Big" to B-spline… \d+%/.test(t.textContent)) return null;
    const b = [...t.querySelectorAll('button')].find((x) => x.textContent === 'Cancel');
    const r = b?.getBoundingClientRect();
    return r && r.width > 0 ? { x: r.x + r.width / 2, y: r.y + r.height / 2 } : null;
  }, null, { timeout: 60_000, polling: 10 }).then((h) => h.jsonValue());
  await page.mouse.click(box.x, box.y);
  await page.locator('.toast', { hasText: 'Conversion of "Big" cancelled; nothing was changed.' }).waitFor();
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before, 'Cancel changed nothing');

  await page.evaluate(() => window.app.select('big', []));
  await page.locator('#curve-type').selectOption('bspline');
  await page.waitForFunction(() => window.app.getDocument().curves[0].type === 'bspline', null, { timeout: 120_000 });
  assert.ok(await page.evaluate(() => window.app.getDocument().curves[0].keys.length) > 10);
  assert.equal(await page.locator('.toast', { hasText: 'Converting' }).count(), 0, 'the progress notice is gone');
  await page.keyboard.press('Control+z');
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), before, 'one undo step restores the Bezier curve');
  assert.deepEqual(page.errors, []);
});
