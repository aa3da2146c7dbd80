// Drawing and editing with the real mouse and keyboard.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, loadCurves, bezierKey, jointDerivatives, shapeGap, centreView } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const near = (a, b, tol = 1e-6) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b));
const nearPt = (a, b, tol) => near(a[0], b[0], tol) && near(a[1], b[1], tol);

async function freshPage() {
  const page = await env.open();
  await loadCurves(page, []);
  // A fixed view: world (0, 0) at the canvas centre, zoom 1, so clicks land on round numbers.
  await centreView(page);
  return page;
}

test('Add point: clicks add keys, a drag pulls out mirrored Bezier handles, Enter ends the curve', async () => {
  const page = await freshPage();
  await page.keyboard.press('p');
  await clickWorld(page, [-200, 0]);
  await clickWorld(page, [0, -100]);
  await dragWorld(page, [200, 0], [260, 60]);
  await page.keyboard.press('Enter');
  const doc = await getDoc(page);
  assert.equal(doc.curves.length, 1);
  const c = doc.curves[0];
  assert.equal(c.type, 'bezier');
  assert.equal(c.keys.length, 3);
  assert.ok(nearPt(c.keys[0].p, [-200, 0]) && nearPt(c.keys[1].p, [0, -100]) && nearPt(c.keys[2].p, [200, 0]));
  assert.equal(c.keys[0].continuity, 'C0', 'a click makes a corner');
  assert.ok(nearPt(c.keys[2].out, [260, 60]), 'the drag sets the out handle');
  assert.ok(nearPt(c.keys[2].in, [140, -60]), 'the in handle mirrors it');
  assert.equal(c.keys[2].continuity, 'C1');
  assert.deepEqual(page.errors, []);
});

test('Add point: clicking the first key closes the curve; each key is one undo step', async () => {
  const page = await freshPage();
  await page.getByRole('button', { name: 'Add point', exact: true }).click();
  for (const p of [[-100, -100], [100, -100], [100, 100]]) await clickWorld(page, p);
  await clickWorld(page, [-100, -100]);
  let doc = await getDoc(page);
  assert.equal(doc.curves[0].closed, true);
  assert.equal(doc.curves[0].keys.length, 3);
  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.equal(doc.curves[0].closed, false);
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves[0].keys.length, 2);
  await page.keyboard.press('Control+Shift+z');
  await page.keyboard.press('Control+y');
  doc = await getDoc(page);
  assert.equal(doc.curves[0].closed, true);
});

for (const [type, label] of [['hermite', 'Hermite'], ['bspline', 'B-spline'], ['catmull-rom', 'Catmull-Rom'], ['bezier', 'Bezier']]) {
  test(`a ${label} curve can be drawn: its keys are where the person clicked`, async () => {
    const page = await freshPage();
    await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label });
    await page.keyboard.press('p');
    const pts = [[-150, 50], [-50, -60], [50, 60], [150, -50]];
    for (const p of pts) await clickWorld(page, p);
    await page.keyboard.press('Escape');
    const c = (await getDoc(page)).curves[0];
    assert.equal(c.type, type);
    assert.deepEqual(c.keys.map((k) => k.p), pts);
    // The curve is drawn: pixels along it are painted.
    const dark = await page.evaluate(async () => {
      const { pointAt } = await import('/src/splines/index.js');
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const canvas = document.querySelector('#scene');
      const rect = canvas.getBoundingClientRect(), dpr = canvas.width / rect.width;
      const cur = window.app.getDocument().curves[0];
      let hits = 0;
      for (let k = 1; k < 10; k++) {
        const [x, y] = window.app.worldToScreen(pointAt(cur, k / 10));
        const d = window.app.stagePixels(Math.round((x - rect.left) * dpr) - 1, Math.round((y - rect.top) * dpr) - 1, 3, 3);
        let min = 255; for (let i = 0; i < d.length; i += 4) min = Math.min(min, d[i]);
        if (min < 100) hits++;
      }
      return hits;
    });
    assert.ok(dark >= 8, `points along the curve are painted (${dark}/9)`);
  });
}

test('Add point on a segment inserts a key without moving the shape (Bezier)', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys: [bezierKey([-200, 0], [-250, 50], [-150, -150]), bezierKey([200, 0], [150, 150], [250, -50])] }]);
  await centreView(page);
  const before = (await getDoc(page)).curves[0];
  const target = await page.evaluate(async (c) => (await import('/src/splines/index.js')).pointAt(c, 0.3), before);
  await page.keyboard.press('p');
  await clickWorld(page, target);
  const dev = await shapeGap(page, before);
  assert.equal(dev.keys, 3);
  assert.ok(dev.worst < 1e-9, `shape unchanged (max distance ${dev.worst})`);
});

test('Select: dragging a key moves it; Escape during a drag restores the start', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'catmull-rom', keys: [[-200, 0], [0, -100], [200, 0]].map((p) => ({ p })) }]);
  await centreView(page);
  await page.keyboard.press('v');
  await clickWorld(page, [0, -50]); // select the curve so its keys can be grabbed
  const before = await getDoc(page);
  await dragWorld(page, [0, -100], [40, -160], { release: false });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'select.dragging');
  await page.keyboard.press('Escape');
  await page.mouse.up();
  assert.deepEqual(await getDoc(page), before, 'Escape restores the document');
  await dragWorld(page, [0, -100], [40, -160]);
  const after = await getDoc(page);
  assert.ok(nearPt(after.curves[0].keys[1].p, [40, -160]));
  await page.keyboard.press('Control+z');
  assert.deepEqual(await getDoc(page), before, 'the whole drag is one undo entry');
});

test('handles: C1 mirrors the partner, G1 keeps it aligned, Alt-drag breaks the joint', async () => {
  const page = await freshPage();
  const keys = [bezierKey([-200, 0], [-250, 0], [-150, -80], 'C0'), bezierKey([0, 0], [-60, 0], [60, 0], 'C1'), bezierKey([200, 0], [150, -80], [250, 0], 'C0')];
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys }]);
  await centreView(page);
  await page.keyboard.press('v');
  await clickWorld(page, [0, 0]); // selects the curve, then the key
  await clickWorld(page, [0, 0]);
  // C1: drag the out handle; the in handle mirrors and the derivatives match.
  await dragWorld(page, [60, 0], [50, -40]);
  let d = (await jointDerivatives(page))[0];
  assert.ok(nearPt(d.left, d.right, 1e-12), `C1: ${JSON.stringify(d)}`);
  // G1: set it with the Continuity control, then drag; the directions stay equal, lengths differ.
  await page.getByRole('combobox', { name: 'Continuity' }).selectOption('G1');
  await dragWorld(page, [50, -40], [100, -60]);
  d = (await jointDerivatives(page))[0];
  const cross = d.left[0] * d.right[1] - d.left[1] * d.right[0];
  assert.ok(Math.abs(cross) < 1e-9 * Math.hypot(...d.left) * Math.hypot(...d.right), 'G1: tangents parallel');
  assert.ok(d.left[0] * d.right[0] + d.left[1] * d.right[1] > 0, 'G1: same direction');
  assert.ok(Math.abs(Math.hypot(...d.left) - Math.hypot(...d.right)) > 1, 'G1: lengths are free');
  // Alt-drag breaks the joint to a corner: the partner stays put.
  const before = (await getDoc(page)).curves[0].keys[1];
  await dragWorld(page, [100, -60], [80, 80], { modifiers: ['Alt'] });
  const k = (await getDoc(page)).curves[0].keys[1];
  assert.equal(k.continuity, 'C0');
  assert.deepEqual(k.in, before.in);
  assert.ok(nearPt(k.out, [80, 80]));
});

test('box select and drag moves many keys together; Delete removes them; undo restores', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bspline', keys: [[-300, 0], [-150, -100], [0, 100], [150, -100], [300, 0]].map((p) => ({ p })) }]);
  await centreView(page);
  await page.keyboard.press('v');
  await dragWorld(page, [-200, -200], [50, 150]); // box around keys 1 and 2
  assert.deepEqual(await page.evaluate(() => window.app.getSelection()), { curveId: 'a', keys: [1, 2] });
  await dragWorld(page, [0, 100], [30, 110]);
  let c = (await getDoc(page)).curves[0];
  assert.deepEqual(c.keys.map((k) => k.p), [[-300, 0], [-120, -90], [30, 110], [150, -100], [300, 0]]);
  await page.keyboard.press('Delete');
  c = (await getDoc(page)).curves[0];
  assert.deepEqual(c.keys.map((k) => k.p), [[-300, 0], [150, -100], [300, 0]]);
  // Deleting down to one key removes the curve; undo brings it back.
  await page.keyboard.press('Control+a');
  await page.keyboard.press('Backspace');
  assert.equal((await getDoc(page)).curves.length, 0);
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves[0].keys.length, 3);
});

test('the Delete point tool removes the clicked key and keeps the neighbours\' continuity', async () => {
  const page = await freshPage();
  const keys = [bezierKey([-200, 0], [-250, 0], [-150, -80], 'C0'), bezierKey([-60, 0], [-100, 40], [-20, -40], 'G1'), bezierKey([60, 0], [20, 40], [100, -40], 'C1'), bezierKey([200, 0], [150, -80], [250, 0], 'C0')];
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys }]);
  await centreView(page);
  await clickWorld(page, [-200, 0]);
  await page.getByRole('button', { name: 'Delete point', exact: true }).click();
  await clickWorld(page, [-60, 0]);
  const c = (await getDoc(page)).curves[0];
  assert.deepEqual(c.keys.map((k) => k.continuity), ['C0', 'C1', 'C0']);
  assert.deepEqual(c.keys[1], keys[2]);
});

test('continuity modes from the Continuity control, checked numerically at the joint', async () => {
  const page = await freshPage();
  const keys = [bezierKey([-200, 0], [-250, 0], [-150, -80], 'C0'), bezierKey([0, 0], [-30, 40], [80, -10], 'C0'), bezierKey([200, 0], [150, -80], [250, 0], 'C0')];
  for (const type of ['bezier', 'hermite']) {
    await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys }]);
    await centreView(page);
    await clickWorld(page, [0, 0]);
    if (type === 'hermite') await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label: 'Hermite' });
    await clickWorld(page, [0, 0]);
    let d = (await jointDerivatives(page))[0];
    assert.ok(!nearPt(d.left, d.right, 1e-3), `${type}: starts as a corner`);
    await page.getByRole('combobox', { name: 'Continuity' }).selectOption({ label: 'Aligned (G1)' });
    d = (await jointDerivatives(page))[0];
    assert.ok(Math.abs(d.left[0] * d.right[1] - d.left[1] * d.right[0]) < 1e-9 * Math.hypot(...d.left) * Math.hypot(...d.right), `${type} G1`);
    await page.getByRole('combobox', { name: 'Continuity' }).selectOption({ label: 'Matching derivatives (C1)' });
    d = (await jointDerivatives(page))[0];
    assert.ok(nearPt(d.left, d.right, 1e-12), `${type} C1: ${JSON.stringify(d)}`);
    assert.equal((await getDoc(page)).curves[0].keys[1].continuity, 'C1');
  }
  // Catmull-Rom and B-spline: Corner and Smooth.
  for (const [type, smooth] of [['catmull-rom', 'C1'], ['bspline', 'C2']]) {
    await loadCurves(page, [{ id: 'b', name: 'B', type, keys: [[-200, 0], [-100, -80], [0, 60], [100, -80], [200, 0]].map((p) => ({ p })) }]);
    await centreView(page);
    await page.keyboard.press('Control+a');
    const options = await page.locator('#continuity option').allTextContents();
    assert.deepEqual(options, ['Corner (C0)', `Smooth (${smooth})`]);
    await page.evaluate(() => window.app.select('b', [2]));
    await page.getByRole('combobox', { name: 'Continuity' }).selectOption({ label: 'Corner (C0)' });
    const on = await page.evaluate(async () => {
      const S = await import('/src/splines/index.js');
      const c = window.app.getDocument().curves[0];
      return { ok: S.nearest(c, [0, 60]).distance, cont: c.keys[2].continuity };
    });
    assert.equal(on.cont, 'C0');
    assert.ok(on.ok < 1e-9, `${type}: the curve passes through its corner key`);
  }
});

test('Curve type converts exactly where possible and says when it is a closest fit', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'Wave', type: 'bspline', keys: [[-300, 0], [-150, -100], [0, 100], [150, -100], [300, 0]].map((p) => ({ p })) }]);
  await centreView(page);
  const p = await page.evaluate(async () => (await import('/src/splines/index.js')).pointAt(window.app.getDocument().curves[0], 0.5));
  await clickWorld(page, p);
  const sampleOf = () => page.evaluate(async () => Array.from((await import('/src/splines/index.js')).sample(window.app.getDocument().curves[0], 41)));
  const before = await sampleOf();
  await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label: 'Bezier' });
  let doc = await getDoc(page);
  assert.equal(doc.curves[0].type, 'bezier');
  const after = await sampleOf();
  assert.ok(before.every((v, i) => near(v, after[i], 1e-9)), 'B-spline to Bezier is exact');
  await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label: 'B-spline' });
  const back = await sampleOf();
  assert.ok(before.every((v, i) => near(v, back[i], 1e-9)), 'and back again');
  await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label: 'Catmull-Rom' });
  await page.getByText(/closest fit/).first().waitFor();
  doc = await getDoc(page);
  assert.equal(doc.curves[0].type, 'catmull-rom');
});

test('regression: Ctrl+Z works right after choosing a curve type in the dropdown', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys: [bezierKey([-100, 0], [-150, 50], [-50, -50]), bezierKey([100, 0], [50, 50], [150, -50])] }]);
  await centreView(page);
  await clickWorld(page, [0, 0]);
  await page.getByRole('combobox', { name: 'Curve type' }).selectOption({ label: 'Hermite' });
  assert.equal((await getDoc(page)).curves[0].type, 'hermite');
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).curves[0].type, 'bezier');
  await page.keyboard.press('v'); // plain shortcuts reach the canvas again too
  assert.equal(await page.evaluate(() => window.app.getTool()), 'select');
});

test('Alt-drag on a corner key pulls out mirrored handles', async () => {
  const page = await freshPage();
  const keys = [bezierKey([-200, 0], [-200, 0], [-200, 0], 'C0'), bezierKey([0, 0], [0, 0], [0, 0], 'C0'), bezierKey([200, 0], [200, 0], [200, 0], 'C0')];
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'bezier', keys }]);
  await centreView(page);
  await clickWorld(page, [100, 0]);
  await dragWorld(page, [0, 0], [60, -40], { modifiers: ['Alt'] });
  const k = (await getDoc(page)).curves[0].keys[1];
  assert.equal(k.continuity, 'C1');
  assert.deepEqual(k.p, [0, 0], 'the key stays put');
  assert.ok(nearPt(k.out, [60, -40]) && nearPt(k.in, [-60, 40]), JSON.stringify(k));
  const d = (await jointDerivatives(page))[0];
  assert.ok(nearPt(d.left, d.right, 1e-12));
});

test('Closed and Reverse act on the selected curve; Ctrl+O opens the file picker', async () => {
  const page = await freshPage();
  await loadCurves(page, [{ id: 'a', name: 'A', type: 'catmull-rom', keys: [[-100, 0], [0, -80], [100, 0]].map((p) => ({ p })) }]);
  await centreView(page);
  const p = await page.evaluate(async () => (await import('/src/splines/index.js')).pointAt(window.app.getDocument().curves[0], 0.3));
  await clickWorld(page, p);
  await page.getByRole('checkbox', { name: 'Closed', exact: true }).check();
  assert.equal((await getDoc(page)).curves[0].closed, true);
  const samples = () => page.evaluate(async () => Array.from((await import('/src/splines/index.js')).sample(window.app.getDocument().curves[0], 33)));
  const before = await samples();
  await page.getByRole('button', { name: 'Reverse', exact: true }).click();
  const after = await samples();
  // P_reversed(u) = P(1 - u): the samples come back in the opposite order.
  for (let k = 0; k < 33; k++) {
    assert.ok(Math.abs(after[2 * k] - before[2 * (32 - k)]) < 1e-9 && Math.abs(after[2 * k + 1] - before[2 * (32 - k) + 1]) < 1e-9, `sample ${k}`);
  }
  await page.locator('#stage').focus();
  // Headless Chromium now and then drops the user activation of a synthetic key press under load;
  // a second press is what a person would do too.
  let chooser = null;
  for (let attempt = 0; attempt < 2 && !chooser; attempt++) {
    [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 5000 }).catch(() => null), page.keyboard.press('Control+o')]);
  }
  assert.ok(chooser, 'Ctrl+O opens the file picker');
});

test('Add point on a segment: exact for Hermite; for B-spline and Catmull-Rom a close local fit, and the app says so', async () => {
  const page = await freshPage();
  const cases = [
    ['hermite', [{ p: [-200, 0], in: [0, 0], out: [300, -300], continuity: 'C1' }, { p: [200, 0], in: [300, 300], out: [0, 0], continuity: 'C1' }]],
    ['bspline', [[-300, 0], [-150, -120], [0, 80], [150, -120], [300, 0]].map((p) => ({ p }))],
    ['catmull-rom', [[-300, 0], [-150, -120], [0, 80], [150, -120], [300, 0]].map((p) => ({ p }))],
  ];
  for (const [type, keys] of cases) {
    await loadCurves(page, [{ id: 'a', name: 'A', type, keys }]);
    await centreView(page);
    const before = (await getDoc(page)).curves[0];
    const target = await page.evaluate(async (c) => (await import('/src/splines/index.js')).pointAt(c, 0.4), before);
    await page.keyboard.press('p');
    await clickWorld(page, target);
    const r = await shapeGap(page, before);
    assert.equal(r.keys, keys.length + 1, `${type}: one more key`);
    if (type === 'hermite') assert.ok(r.worst < 1e-9, `hermite keeps the shape exactly (${r.worst})`);
    else {
      assert.ok(r.worst < 15, `${type}: the shape moves a little (${r.worst})`);
      await page.getByText(/closest fit/).first().waitFor();
    }
    await page.keyboard.press('Escape');
    await page.keyboard.press('v');
  }
});
