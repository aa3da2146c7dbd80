// Modal dialogs keep the keyboard (issue 15, defect 15): in every dialog Tab and Shift+Tab go round
// its own controls and never to the page behind, Esc cancels, and focus comes back on close to
// the control that opened the dialog. Driven with the real keyboard and mouse.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-dialogs-')); });
after(async () => { await env?.close(); });

/** What has focus: its accessible-ish name, and whether it is inside the open dialog. */
const focused = (page) => page.evaluate(() => {
  const a = document.activeElement;
  const open = [...document.querySelectorAll('dialog')].find((d) => d.open);
  const name = a ? (a.getAttribute('aria-label') || a.textContent.trim() || a.id || a.tagName).slice(0, 40) : '';
  return { name, tag: a?.tagName ?? '', inside: !!open && !!a && open.contains(a), index: open ? [...open.querySelectorAll('*')].indexOf(a) : -1 };
});

/**
 * Press `key` n times and check that focus stays inside the dialog and goes round: the controls
 * seen repeat with a period (the number of distinct controls). Returns the cycle's names.
 */
async function goesRound(page, key) {
  // Twice round at least: more presses than the dialog has controls that could take focus.
  const n = 2 + 2 * await page.evaluate(() => document.querySelector('dialog[open]').querySelectorAll('button, input, select, textarea, a[href], [tabindex]').length);
  const seen = [];
  for (let i = 0; i < n; i++) {
    await page.keyboard.press(key);
    const f = await focused(page);
    assert.ok(f.inside, `${key} #${i + 1} left the dialog: focus on ${f.tag} "${f.name}" (seen: ${seen.map((s) => s.name).join(', ')})`);
    seen.push(f);
  }
  const period = new Set(seen.map((s) => s.index)).size;
  for (let i = 0; i + period < seen.length; i++) assert.equal(seen[i + period].index, seen[i].index, `${key} goes round the dialog's ${period} controls`);
  return seen.slice(0, period).map((s) => s.name);
}

/** Tab round the dialog, Shift+Tab round it the other way (the same controls, reversed). */
async function tabsInside(page) {
  const forward = await goesRound(page, 'Tab');
  const backward = await goesRound(page, 'Shift+Tab');
  assert.deepEqual([...backward].sort(), [...forward].sort(), 'Shift+Tab visits the same controls');
  return forward;
}

const openDialog = (page) => page.locator('dialog[open]');

test('New: Tab stays in "Start a new document?", Esc cancels and focus returns to New, Enter on a tabbed-to button works', async () => {
  const page = await env.open();
  const before = await getDoc(page);
  assert.ok(before.curves.length > 0, 'the welcome drawing is there');
  const newButton = page.getByRole('button', { name: 'New', exact: true });
  await newButton.click();
  await openDialog(page).waitFor();
  const names = await tabsInside(page);
  assert.ok(names.includes('Cancel') && names.includes('Discard and start new'), names.join(', '));
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog[open]'));
  assert.equal((await getDoc(page)).curves.length, before.curves.length, 'Esc cancelled: the drawing stays');
  await page.waitForFunction(() => document.activeElement?.getAttribute('aria-label') === 'New');
  // Again, from the keyboard only: Enter on New, Tab to "Discard and start new", Enter.
  await page.keyboard.press('Enter');
  await openDialog(page).waitFor();
  for (let i = 0; i < 6 && (await focused(page)).name !== 'Discard and start new'; i++) await page.keyboard.press('Tab');
  assert.equal((await focused(page)).name, 'Discard and start new');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().curves.length === 0);
  assert.deepEqual(page.errors, []);
});

test('Help (?), Export options (…) and Import font: focus stays inside, Esc closes, focus returns', async () => {
  const page = await env.open();
  // Help from the canvas: focus comes back to the canvas.
  await page.locator('#stage').focus();
  await page.keyboard.press('?');
  await openDialog(page).waitFor();
  assert.match(await openDialog(page).locator('h2').textContent(), /Keyboard shortcuts/);
  await tabsInside(page);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog[open]') && document.activeElement?.id === 'stage');

  // Export options, opened with the mouse: back to its button.
  await page.getByRole('button', { name: 'Export options' }).click();
  await openDialog(page).waitFor();
  const names = await tabsInside(page);
  assert.ok(names.includes('Export') && names.includes('Cancel'), names.join(', '));
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog[open]') && document.activeElement?.getAttribute('aria-label') === 'Export options');

  // Import font.
  await page.getByRole('button', { name: 'Import font' }).click();
  await openDialog(page).waitFor();
  const fontNames = await tabsInside(page);
  assert.ok(fontNames.includes('Choose font file…'), fontNames.join(', '));
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog[open]') && document.activeElement?.getAttribute('aria-label') === 'Import font');
  assert.deepEqual(page.errors, []);
});

test('Export video and Export frames settings: Tab stays inside, Esc cancels, focus returns to the Animation menu button', async () => {
  const page = await env.open();
  for (const item of ['Export video', 'Export frames']) {
    await page.getByRole('button', { name: 'Export animation' }).click();
    await page.getByRole('menuitem', { name: item }).click();
    await openDialog(page).waitFor();
    const names = await tabsInside(page);
    assert.ok(names.includes('Cancel') && names.includes(item), `${item}: ${names.join(', ')}`);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !document.querySelector('dialog[open]') && document.activeElement?.getAttribute('aria-label') === 'Export animation');
  }
  assert.deepEqual(page.errors, []);
});

test('The SVG groups question: Tab stays inside, Esc cancels the import, focus returns to Import', async () => {
  const page = await env.open();
  const before = await getDoc(page);
  const path = join(dir, 'groups.svg');
  await writeFile(path, '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><g transform="translate(10 10)"><path d="M0 0L40 40"/></g><g><path d="M50 0L90 40"/></g></svg>');
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
  await openDialog(page).waitFor();
  const names = await tabsInside(page);
  assert.deepEqual([...names].sort(), ['Cancel', 'Flatten', 'Keep groups']);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.querySelector('dialog[open]') && document.activeElement?.getAttribute('aria-label') === 'Import');
  assert.deepEqual((await getDoc(page)).curves.map((c) => c.id), before.curves.map((c) => c.id), 'the import was cancelled');
  assert.deepEqual(page.errors, []);
});
