// Join chooses its ends, with the real mouse and keyboard (Inkscape): click a curve, click its
// first key, Shift-click the last key of another curve; the two chosen ends are drawn as filled
// squares and Shift+J joins exactly those ends, not the nearest pair; a key between the ends
// gets a message naming it and changes nothing; undo gives the two curves back.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { setup } from './harness.js';
import { getDoc, clickWorld, loadCurves, toPage, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
const k = (p) => ({ p, in: p, out: p, continuity: 'C0' });
// a runs (0,0) -> (200,0) over (100,-60); b runs (220,20) -> (420,200). The nearest ends are a's
// end and b's start; the test joins a's start to b's end.
const a = { id: 'a', name: 'Arch', type: 'bezier', closed: false, hidden: false, style, keys: [k([0, 0]), k([100, -60]), k([200, 0])] };
const b = { id: 'b', name: 'Ramp', type: 'bezier', closed: false, hidden: false, style, keys: [k([220, 20]), k([320, 110]), k([420, 200])] };

/** How many of the 7 x 7 overlay pixels about each world point are the accent colour (#2563eb). */
async function accentAround(page, pts) {
  const pagePts = await Promise.all(pts.map((p) => toPage(page, p)));
  return page.evaluate((ps) => {
    const cv = document.querySelector('#overlay'), r = cv.getBoundingClientRect(), s = cv.width / r.width, g = cv.getContext('2d');
    return ps.map(([x, y]) => {
      let n = 0;
      for (let dy = -3; dy <= 3; dy++) for (let dx = -3; dx <= 3; dx++) {
        const d = g.getImageData(Math.round((x - r.left + dx) * s), Math.round((y - r.top + dy) * s), 1, 1).data;
        if (d[3] > 200 && d[2] > 180 && d[0] < 90) n++;
      }
      return n;
    });
  }, pagePts);
}

test('click an end key, Shift-click an end key of another curve, Shift+J joins exactly those ends', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, [a, b]);
  await page.evaluate(() => { window.app.setCamera({ x: -120, y: -150, zoom: 1.2 }); window.app.setTool('select'); });
  await clickWorld(page, [50, -30]); // a's first segment: a selected
  await clickWorld(page, [0, 0]); // its first key
  assert.deepEqual(await page.evaluate(() => window.app.getSelection()), { curveId: 'a', keys: [0] });
  // Shift+J now: one end alone is not enough, and the message says what to do.
  const before = await getDoc(page);
  await page.keyboard.press('Shift+J');
  await page.waitForFunction(() => [...document.querySelectorAll('.toast')].some((t) => /one end key of "Arch" is selected; Shift-click an end key of another curve/.test(t.textContent)));
  assert.deepEqual(await getDoc(page), before);

  await clickWorld(page, [420, 200], { modifiers: ['Shift'] }); // b's last key (b unselected)
  const sel = await page.evaluate(() => window.app.getSelection());
  assert.deepEqual(sel.curves, ['a', 'b']);
  assert.deepEqual(sel.ends, [{ curveId: 'a', end: 'start' }, { curveId: 'b', end: 'end' }]);
  await nextFrame(page);
  // The chosen ends are drawn filled in the accent colour; the other two ends are not.
  // (The selected curves are outlined in the accent colour too: a stroke covers a few of the 49.)
  const [pa, pb, qa, qb] = await accentAround(page, [[0, 0], [420, 200], [200, 0], [220, 20]]);
  assert.ok(pa >= 40 && pb >= 40, `chosen ends filled: ${pa} ${pb} of 49`);
  assert.ok(qa < 25 && qb < 25, `other ends not: ${qa} ${qb} of 49`);
  mkdirSync('/tmp/pathops-shots', { recursive: true });
  await page.screenshot({ path: '/tmp/pathops-shots/chosen-ends.png' });

  const depth = await page.evaluate(() => window.app.undoDepth());
  await page.keyboard.press('Shift+J');
  const doc = await getDoc(page);
  assert.equal(doc.curves.length, 1);
  // a backwards (its start comes last), then b backwards (its end first): a segment joins them.
  assert.deepEqual(doc.curves[0].keys.map((x) => x.p), [[200, 0], [100, -60], [0, 0], [420, 200], [320, 110], [220, 20]]);
  assert.equal(await page.evaluate(() => window.app.undoDepth()), depth + 1, 'one undo step');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).curves, before.curves);
  assert.deepEqual(page.errors, []);
});

test('a key between the ends: Join says which and changes nothing; two curves with no keys join at their nearest ends', { timeout: 180000 }, async () => {
  const page = await env.open();
  await loadCurves(page, [a, b]);
  await page.evaluate(() => { window.app.setCamera({ x: -120, y: -150, zoom: 1.2 }); window.app.setTool('select'); });
  await clickWorld(page, [50, -30]);
  await clickWorld(page, [100, -60]); // a's middle key
  const before = await getDoc(page);
  await page.keyboard.press('Shift+J');
  await page.waitForFunction(() => [...document.querySelectorAll('.toast')].some((t) => /key 2 of "Arch" is not an end key/.test(t.textContent)));
  assert.deepEqual(await getDoc(page), before);
  // Two curves Shift-clicked on their segments: the nearest ends (a's end, b's start) join.
  await page.mouse.click(5, 300);
  await clickWorld(page, [50, -30]);
  await clickWorld(page, [270, 65], { modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().curves), ['a', 'b']);
  await page.keyboard.press('Shift+J');
  assert.deepEqual((await getDoc(page)).curves[0].keys.map((x) => x.p), [[0, 0], [100, -60], [200, 0], [220, 20], [320, 110], [420, 200]]);
  assert.deepEqual(page.errors, []);
});
