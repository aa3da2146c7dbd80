// Issue 10: opening 10,000 curves does not block the page while the Curves list fills in (rows are
// made a few hundred a frame); the selected curve's row is there at once, the rest follow.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

test('a 9,990-curve document: the list fills over frames to every row, the selected row first', { timeout: 180000 }, async () => {
  const page = await env.open();
  const rowsAfterLoad = await page.evaluate(() => {
    const curves = Array.from({ length: 9990 }, (_, i) => ({ id: `k${i}`, name: `Curve ${i}`, type: 'bezier', keys: [{ p: [i % 100 * 10, Math.floor(i / 100) * 10] }, { p: [i % 100 * 10 + 5, Math.floor(i / 100) * 10 + 5] }] }));
    window.app.loadDocument({ format: 'spline-studio', version: 2, curves });
    window.app.select('k17', []);
    return document.querySelectorAll('#curves-panel .curve-row').length;
  });
  assert.ok(rowsAfterLoad < 9990, `rows are made over several frames (${rowsAfterLoad} at once)`);
  assert.equal(await page.locator('#curves-panel .curve-row[data-id="k17"]').count(), 1, 'the selected row is made at once');
  await page.waitForFunction(() => document.querySelectorAll('#curves-panel .curve-row').length === 9990, null, { timeout: 120000 });
  // In document order, top of the list = last curve (drawn on top).
  const order = await page.evaluate(() => [...document.querySelectorAll('#curves-panel .curve-row')].map((li) => li.dataset.id));
  assert.equal(order[0], 'k9989');
  assert.equal(order[9989], 'k0');
  assert.deepEqual(order, Array.from({ length: 9990 }, (_, i) => `k${9989 - i}`));
  assert.equal(await page.locator('#curves-panel .curves-count').textContent(), '9990');
  assert.deepEqual(page.errors.filter((e) => !/too large to be saved/.test(e)), []);
});

test('2,000 nodes: the Nodes list fills over frames to every row in tree order', { timeout: 180000 }, async () => {
  const page = await env.open();
  const made = await page.evaluate(() => {
    const curves = Array.from({ length: 2000 }, (_, i) => ({ id: `k${i}`, keys: [{ p: [i, 0] }, { p: [i, 5] }] }));
    const nodes = Array.from({ length: 2000 }, (_, i) => ({ id: `n${i}`, name: `Node ${i}`, shape: { curves: [`k${i}`] } }));
    window.app.loadDocument({ format: 'spline-studio', version: 2, curves, scene: { nodes } });
    return document.querySelectorAll('#nodes-panel .node-row').length;
  });
  assert.ok(made < 2000, `rows are made over several frames (${made} at once)`);
  await page.waitForFunction(() => document.querySelectorAll('#nodes-panel .node-row').length === 2000, null, { timeout: 120000 });
  const order = await page.evaluate(() => [...document.querySelectorAll('#nodes-panel .node-row')].map((li) => li.dataset.id));
  const expected = await page.evaluate(async () => (await import('/src/editor/timeline/model.js')).nodeTree(window.app.getShownDocument()).map((t) => t.node.id));
  assert.deepEqual(order, expected);
  assert.deepEqual(page.errors.filter((e) => !/too large to be saved/.test(e)), []);
});
