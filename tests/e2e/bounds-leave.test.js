// Issue 20.8: the Duration and fps fields say their bounds and refuse what is outside them with a
// message (1e-320 was taken and shown as "0"), the document unchanged; and while an export runs,
// leaving the page asks first (the browser's beforeunload prompt), and no longer once it ended.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('Duration and fps: bounds in their titles; 1e-320, 5000, 0 and 2.5 refused with a message', async () => {
  const page = await env.open();
  const duration = page.getByRole('textbox', { name: 'Duration' });
  const fps = page.getByRole('textbox', { name: 'Frames per second' });
  assert.match(await duration.getAttribute('title'), /0\.01 to 3600/);
  assert.match(await fps.getAttribute('title'), /from 1 to 240/);
  const before = (await getDoc(page)).animation;
  const toasts = page.locator('#toasts');
  for (const [field, text, said] of [
    [duration, '1e-320', /Duration must be from 0\.01 to 3600 seconds \(1e-320 is too short\); it stays \d/],
    [duration, '5000', /Duration must be from 0\.01 to 3600 seconds \(5000 is too long\)/],
    [fps, '0', /Frames per second must be a whole number from 1 to 240; it stays \d+/],
    [fps, '2.5', /Frames per second must be a whole number from 1 to 240/],
  ]) {
    await field.click();
    await field.fill(text);
    await page.keyboard.press('Enter');
    await toasts.getByRole('alert').filter({ hasText: said }).waitFor();
    assert.equal(await field.getAttribute('aria-invalid'), 'true');
    assert.deepEqual((await getDoc(page)).animation, before, `${text}: the document is unchanged`);
    await page.keyboard.press('Escape');
  }
  // The bounds themselves are taken.
  await duration.click();
  await duration.fill('0.01');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().animation.duration === 0.01);
  assert.equal(await duration.inputValue(), '0.01');
  assert.deepEqual(page.errors, []);
});

test('leaving the page while an export runs asks first; after Cancel it does not', async () => {
  const page = await env.open();
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.some((n) => n.id === 'koi'));
  await page.evaluate(() => window.app.pause());
  // A long export on purpose: 60 s at 60 fps, so that it is still running when the page is left.
  const duration = page.getByRole('textbox', { name: 'Duration' });
  await duration.click(); await duration.fill('60'); await page.keyboard.press('Enter');
  const fps = page.getByRole('textbox', { name: 'Frames per second' });
  await fps.click(); await fps.fill('60'); await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().animation.fps === 60 && window.app.flushAutosave());
  await page.getByRole('button', { name: 'Export animation' }).click();
  await page.getByRole('menuitem', { name: 'Export frames' }).click();
  const dialog = page.locator('dialog.export-dialog');
  await dialog.getByRole('button', { name: 'Export frames' }).click();
  await dialog.getByRole('progressbar').waitFor();
  await page.waitForFunction(() => Number(document.querySelector('dialog.export-dialog [role="progressbar"]')?.getAttribute('aria-valuenow')) >= 1);

  const asked = page.waitForEvent('dialog');
  await page.close({ runBeforeUnload: true });
  const prompt = await asked;
  assert.equal(prompt.type(), 'beforeunload');
  await prompt.dismiss(); // stay
  assert.equal(page.isClosed(), false);
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await page.locator('#toasts').filter({ hasText: /Export cancelled/ }).waitFor();

  let promptedAgain = false;
  page.on('dialog', (d) => { promptedAgain = true; d.accept(); });
  const closed = page.waitForEvent('close');
  await page.close({ runBeforeUnload: true });
  await closed;
  assert.equal(promptedAgain, false, 'nothing to lose: no prompt');
});
