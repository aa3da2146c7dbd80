// Issue 20, defect 2: timeline edits on a huge track. One valid 199,000-key track, then Next frame
// + K thirty times with the real mouse and keyboard: every key lands and undoes, and the JS heap
// (after a forced GC) stays bounded. Before, the history counted curve keys only and every version
// of the track kept its own derived data (compiled segments, timeline diamonds, the graph's curve)
// alive: ~56 MB an edit, 1.4 GB after 25, and the renderer crashed after 82. Now the history
// counts track keys and what an entry shares with the next, and derived data is held within a
// budget (splines/derivedcache.js): the heap grows by what the history's budget allows, not by
// the number of edits.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

const KEYS = 199_000, EDITS = 30;
// What may stay after the edits beyond what the document held before them: the history's key
// arrays (at most 2,000,000 keys of pointers, ~16 MB) and each cache's budget of derived data
// (1,000,000 keys each). The leak it replaces was 56 MB an edit: 1.7 GB for these 30.
const HEAP_GROWTH_LIMIT = 400 * 1024 * 1024;

let env, page, cdp;
before(async () => {
  env = await setup({ args: ['--js-flags=--expose-gc'] });
  page = await env.open();
  cdp = await page.context().newCDPSession(page);
});
after(async () => { await env?.close(); });

async function heap() {
  for (let i = 0; i < 3; i++) {
    await page.evaluate(() => window.gc());
    await cdp.send('HeapProfiler.collectGarbage');
  }
  return (await cdp.send('Runtime.getHeapUsage')).usedSize;
}

test(`Next frame + K on a ${KEYS.toLocaleString('en')}-key track, ${EDITS} times: every key lands, undo works, the heap stays bounded`, { timeout: 600_000 }, async () => {
  const { node, channel } = await page.evaluate((n) => {
    const doc = window.app.getDocument();
    const t = doc.animation.tracks.find((x) => x.channel === 'rotate' && x.node);
    const keys = [];
    for (let i = 0; i < n; i++) {
      const time = 10 + i * 0.01, value = Math.sin(i);
      keys.push({ time, value, in: [time - 0.003, value], out: [time + 0.003, value], continuity: 'C1' });
    }
    t.type = 'bezier';
    t.keys = keys;
    window.app.loadDocument(doc);
    window.app.selectNode(t.node);
    window.app.setTime(0);
    return { node: t.node, channel: t.channel };
  }, KEYS);
  const keyCount = () => page.evaluate(({ node, channel }) => window.app.editor.doc.animation.tracks.find((t) => t.node === node && t.channel === channel).keys.length, { node, channel });
  assert.equal(await keyCount(), KEYS);
  const next = page.getByRole('button', { name: 'Next frame' });

  // The first edits fill the caches with the document's own derived data; growth is counted after.
  for (let i = 0; i < 3; i++) { await next.click(); await page.keyboard.press('k'); }
  const heap0 = await heap();
  for (let i = 3; i < EDITS; i++) { await next.click(); await page.keyboard.press('k'); }
  assert.equal(await keyCount(), KEYS + EDITS, 'every K added a key at its own frame');
  const heap1 = await heap();
  const growth = heap1 - heap0;
  console.log(JSON.stringify({ heapBefore: `${(heap0 / 1048576).toFixed(0)} MiB`, heapAfter: `${(heap1 / 1048576).toFixed(0)} MiB`, growth: `${(growth / 1048576).toFixed(0)} MiB`, historyEntries: await page.evaluate(() => window.app.undoDepth()) }));
  assert.ok(growth < HEAP_GROWTH_LIMIT, `the heap grew by ${(growth / 1048576).toFixed(0)} MiB over ${EDITS - 3} edits`);

  // The history kept what its budget allows (the track counted: 2,000,000 keys / 199,000), and undo
  // walks back through it key by key.
  const past = await page.evaluate(() => window.app.undoDepth());
  assert.ok(past >= 5 && past <= 11, `${past} entries kept`);
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  assert.equal(await keyCount(), KEYS + EDITS - 2);
  await page.keyboard.press('Control+Shift+z');
  assert.equal(await keyCount(), KEYS + EDITS - 1);
  assert.deepEqual(page.errors, []);
});
