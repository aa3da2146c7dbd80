// The pen with the real mouse (issue 7, item 1): drawing across an existing curve continues the
// curve being drawn, and no one-key curve is ever left in the document.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, loadCurves, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const near = (a, b, tol = 1e-6) => Math.abs(a[0] - b[0]) <= tol * Math.max(1, Math.abs(a[0])) && Math.abs(a[1] - b[1]) <= tol * Math.max(1, Math.abs(a[1]));
const line = { id: 'line', name: 'Line', type: 'bezier', keys: [[-300, 0], [300, 0]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) };

test('regression: drawing across another curve adds the clicks to the drawn curve, not to the one crossed', async () => {
  const page = await env.open();
  await loadCurves(page, [line]);
  await centreView(page);
  await page.keyboard.press('p');
  await clickWorld(page, [0, -100]);
  await clickWorld(page, [0, 0]); // on the line
  await clickWorld(page, [100, 100]);
  await page.keyboard.press('Enter');
  const doc = await getDoc(page);
  assert.equal(doc.curves.length, 2);
  assert.equal(doc.curves.find((c) => c.id === 'line').keys.length, 2, 'the crossed curve is untouched');
  const drawn = doc.curves.find((c) => c.id !== 'line');
  assert.equal(drawn.keys.length, 3);
  assert.ok(near(drawn.keys[1].p, [0, 0]), `the second key is where the line was clicked: ${drawn.keys[1].p}`);
  assert.deepEqual(doc.curves.filter((c) => c.keys.length < 2), [], 'no one-key curve');
  assert.deepEqual(page.errors, []);
});

test('a drag from the first key closes the curve and shapes the closing tangent', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  await centreView(page);
  await page.keyboard.press('p');
  for (const p of [[-100, -100], [100, -100], [100, 100]]) await clickWorld(page, p);
  await dragWorld(page, [-100, -100], [-100, -160]);
  const c = (await getDoc(page)).curves[0];
  assert.equal(c.closed, true);
  assert.equal(c.keys.length, 3);
  assert.ok(near(c.keys[0].out, [-100, -160], 1e-3), `out handle ${c.keys[0].out}`);
  assert.ok(near(c.keys[0].in, [-100, -40], 1e-3), `in handle mirrored ${c.keys[0].in}`);
  assert.deepEqual(page.errors, []);
});
