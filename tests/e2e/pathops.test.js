// Node operations with the real mouse and keyboard: break at a key (Shift+B and the inspector's
// button), join two end keys (Shift+J: both ends of one curve; two Shift-clicked curves), delete
// keeping the shape (Ctrl+Delete), Alt-drag a segment to bend it; each one undo step.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, loadCurves, bezierKey, toPage } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const style = { stroke: '#1f2937', fill: 'none', width: 2 };
const wave = {
  id: 'c1', name: 'Wave', type: 'bezier', closed: false, style,
  keys: [bezierKey([-200, 0], [-220, 0], [-150, -80], 'C0'), bezierKey([0, 0], [-50, 80], [50, -80], 'C1'), bezierKey([200, 0], [150, 80], [220, 0], 'C0')],
};
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
const undo = (page) => page.keyboard.press('Control+z');
// Whether the screen shows a dark (stroke) pixel within 2 px of world point q: a screenshot of
// that spot, decoded in the page.
async function darkAt(page, q) {
  await frame(page);
  const [x, y] = await toPage(page, q);
  const png = await page.screenshot({ clip: { x: Math.round(x) - 2, y: Math.round(y) - 2, width: 5, height: 5 } });
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height), ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    const d = ctx.getImageData(0, 0, bmp.width, bmp.height).data;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 300) return true;
    return false;
  }, png.toString('base64'));
}

test('Shift+B breaks a curve at the selected key; Shift+J with both ends joins them back; undo restores', async () => {
  const page = await env.open();
  await loadCurves(page, [wave]);
  const original = (await getDoc(page)).curves;
  await clickWorld(page, [0, 0]); // the curve, then its middle key
  await clickWorld(page, [0, 0]);
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [1]);
  await page.keyboard.press('Shift+B');
  let doc = await getDoc(page);
  assert.equal(doc.curves.length, 2);
  assert.deepEqual(doc.curves[0].keys, original[0].keys.slice(0, 2));
  assert.deepEqual(doc.curves[1].keys, original[0].keys.slice(1));
  // Two curves Shift-clicked: Shift+J joins their nearest ends (the shared key) into one curve.
  await clickWorld(page, [-100, 0], { modifiers: [] });
  await page.mouse.click(10, 10); // nothing
  const onLeft = await page.evaluate(async () => { const S = await import('/src/splines/index.js'); return S.pointAt(window.app.getDocument().curves[0], 0.5); });
  const onRight = await page.evaluate(async () => { const S = await import('/src/splines/index.js'); return S.pointAt(window.app.getDocument().curves[1], 0.5); });
  await clickWorld(page, onLeft);
  await clickWorld(page, onRight, { modifiers: ['Shift'] });
  assert.equal((await page.evaluate(() => window.app.getSelection().curves)).length, 2);
  await page.keyboard.press('Shift+J');
  doc = await getDoc(page);
  assert.equal(doc.curves.length, 1);
  assert.deepEqual(doc.curves[0].keys, original[0].keys);
  await undo(page);
  assert.equal((await getDoc(page)).curves.length, 2);
  await undo(page);
  assert.deepEqual((await getDoc(page)).curves, original);
  assert.deepEqual(page.errors, []);
});

test('the inspector buttons: Join closes a curve from its two end keys; Break opens it again', async () => {
  const page = await env.open();
  await loadCurves(page, [wave]);
  const join = page.locator('.node-ops button', { hasText: 'Join' });
  const brk = page.locator('.node-ops button', { hasText: 'Break' });
  await clickWorld(page, [0, 0]);
  assert.equal(await join.isDisabled(), true);
  await clickWorld(page, [-200, 0]);
  await clickWorld(page, [200, 0], { modifiers: ['Shift'] });
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [0, 2]);
  assert.equal(await join.isDisabled(), false);
  assert.equal(await darkAt(page, [150, 0]), false);
  await join.click();
  let c = (await getDoc(page)).curves[0];
  assert.equal(c.closed, true);
  assert.equal(c.keys.length, 3);
  // The closing segment (a straight line from key 2 back to key 0, on y = 0) is drawn: (150, 0)
  // is 22 units from the wave, on the new segment.
  assert.equal(await darkAt(page, [150, 0]), true);
  await clickWorld(page, [200, 0]);
  assert.equal(await brk.isDisabled(), false);
  await brk.click();
  c = (await getDoc(page)).curves[0];
  assert.equal(c.closed, false);
  assert.deepEqual(c.keys[0].p, [200, 0]);
  assert.deepEqual(c.keys[c.keys.length - 1].p, [200, 0]);
  await undo(page);
  assert.equal((await getDoc(page)).curves[0].closed, true);
  assert.deepEqual(page.errors, []);
});

test('Alt-drag on a segment bends it: the pressed point follows the pointer, ends stay; Esc and undo', async () => {
  const page = await env.open();
  await loadCurves(page, [wave]);
  const before = (await getDoc(page)).curves[0];
  const u = 0.25; // segment 0 at t = 0.5
  const at = (c, uu) => page.evaluate(async ([cc, v]) => { const S = await import('/src/splines/index.js'); return S.pointAt(cc, v); }, [c, uu]);
  const p0 = await at(before, u);
  await clickWorld(page, p0); // select the curve
  await dragWorld(page, p0, [p0[0] + 30, p0[1] + 40], { modifiers: ['Alt'] });
  const after = (await getDoc(page)).curves[0];
  assert.deepEqual(after.keys.map((k) => k.p), before.keys.map((k) => k.p), 'the keys stay');
  // The pressed point moved with the pointer (to a pixel: the press is where the mouse was).
  const [sx, sy] = await toPage(page, p0);
  const grabbed = await page.evaluate(([x, y]) => window.app.screenToWorld([x, y]), [sx, sy]);
  const nearestU = await page.evaluate(async ([c, q]) => { const S = await import('/src/splines/index.js'); return S.nearest(c, q).u; }, [before, grabbed]);
  const moved = await at(after, nearestU), was = await at(before, nearestU);
  const zoom = await page.evaluate(() => window.app.getCamera().zoom);
  assert.ok(Math.abs(moved[0] - was[0] - 30) < 1.5 / zoom && Math.abs(moved[1] - was[1] - 40) < 1.5 / zoom, `moved by ${moved[0] - was[0]}, ${moved[1] - was[1]}`);
  // The drawing follows: the stroke is at the moved point and gone from where it was.
  assert.equal(await darkAt(page, moved), true);
  assert.equal(await darkAt(page, was), false);
  // Key 1 is C1: its in handle mirrors the bent out handle.
  const k = after.keys[1];
  assert.ok(Math.abs(k.in[0] - k.p[0] + (k.out[0] - k.p[0])) < 1e-9 && Math.abs(k.in[1] - k.p[1] + (k.out[1] - k.p[1])) < 1e-9);
  await undo(page);
  assert.deepEqual((await getDoc(page)).curves[0], before);
  // Esc during a bend drag restores the curve.
  await dragWorld(page, p0, [p0[0] - 20, p0[1] + 60], { modifiers: ['Alt'], release: false });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  assert.deepEqual((await getDoc(page)).curves[0], before);
  assert.deepEqual(page.errors, []);
});

test('Ctrl+Delete deletes a key the pen inserted and gives the curve back; undo', async () => {
  const page = await env.open();
  const one = { ...wave, keys: [wave.keys[0], bezierKey([200, 0], [150, 80], [220, 0], 'C0')] };
  await loadCurves(page, [one]);
  const before = (await getDoc(page)).curves[0];
  // Insert a key by script (the pen's own insertion is tested elsewhere), select it with the mouse.
  const mid = await page.evaluate(async () => {
    const { insertKeyAt } = await import('/src/doc/commands.js');
    const ed = window.app.editor, r = insertKeyAt(ed.doc, 'c1', 0.4);
    ed.apply(r.doc, 'Insert key');
    return ed.doc.curves[0].keys[r.index].p;
  });
  await clickWorld(page, mid);
  await clickWorld(page, mid);
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [1]);
  await page.keyboard.press('Control+Delete');
  const c = (await getDoc(page)).curves[0];
  assert.equal(c.keys.length, 2);
  for (const f of ['in', 'out']) for (let j = 0; j < 2; j++) {
    assert.ok(Math.hypot(c.keys[j][f][0] - before.keys[j][f][0], c.keys[j][f][1] - before.keys[j][f][1]) < 1e-9);
  }
  await undo(page);
  assert.equal((await getDoc(page)).curves[0].keys.length, 3);
  assert.deepEqual(page.errors, []);
});
