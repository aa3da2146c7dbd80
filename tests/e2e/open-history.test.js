// Issue 10: opening a file starts a fresh history; the drawing it replaced is offered back
// (Reopen previous) rather than kept as undo steps under the new document.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const file = {
  format: 'spline-studio', version: 2,
  curves: [{ id: 'f1', name: 'From file', type: 'bezier', keys: [{ p: [0, 0] }, { p: [100, 50] }] }],
};

test('Import of a document: fresh history, and Reopen previous brings the old drawing back', async () => {
  const page = await env.open();
  // Some history first: a nudge of a key in the example.
  await page.evaluate(() => { const c = window.app.getDocument().curves[0]; window.app.select(c.id, [0]); });
  await page.locator('#stage').focus();
  await page.keyboard.press('ArrowRight');
  const mine = await page.evaluate(() => JSON.stringify(window.app.getDocument()));
  assert.equal(await page.evaluate(() => (window.app.undoDepth() > 0)), true);

  await page.locator('#file-input').setInputFiles({ name: 'other.spline.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
  await page.waitForFunction(() => window.app.getDocument().curves[0]?.name === 'From file');
  assert.equal(await page.evaluate(() => (window.app.undoDepth() > 0)), false, 'the history starts at the opened file');
  assert.equal(await page.locator('[data-action="undo"]').isDisabled(), true);

  await page.locator('.toast', { hasText: 'Opened other.spline.json' }).getByRole('button', { name: 'Reopen previous' }).click();
  await page.waitForFunction(() => window.app.getDocument().curves[0]?.name !== 'From file');
  assert.equal(await page.evaluate(() => JSON.stringify(window.app.getDocument())), mine, 'the previous drawing, exactly');
  assert.deepEqual(page.errors, []);
});
