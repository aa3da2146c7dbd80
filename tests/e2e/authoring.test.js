// Authoring an animation from the interface as an After Effects, Rive or Blender user expects
// (issue 15, defects 2-7 and 14), with the real mouse, keyboard and touch screen, then the model
// read through window.app: Make node of several curves (and the Curves list showing which node
// each curve is in), New and Fit all on an empty page, editing an animated channel away from its
// keys, K and Shift+K, parenting and moving the pivot without moving the picture at any time, and
// a finger on a small node.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, loadCurves, centreView, frames } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const square = (id, x, y, s = 60, name = id) => ({
  id, name, type: 'bezier', closed: true, style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 },
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
});

async function openExample(page, name) {
  // In a small window the Examples menu is in the toolbar's More menu: open it first, as a person does.
  if (!(await page.locator('#examples').isVisible())) await page.getByRole('button', { name: 'More', exact: true }).click();
  await page.selectOption('#examples', name);
  await page.waitForFunction((n) => window.app.undoLabel() === `Open example "${n}"`, name);
  await page.evaluate(() => { window.app.pause(); for (const t of document.querySelectorAll('.toast')) t.remove(); });
}

const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
};

const nodeRow = (page, name) => page.getByRole('list', { name: 'Nodes' }).getByRole('listitem', { name, exact: true });
const notice = (page, re) => page.locator('.toast').filter({ hasText: re });
const undoLabel = (page) => page.evaluate(() => window.app.undoLabel());
const trackOf = (doc, node, channel) => doc.animation.tracks.find((t) => t.node === node && t.channel === channel);

/** World points of a node's picture at a time: its local box corners through its world matrix. */
function pictureAt(page, nodeId, time, local) {
  return page.evaluate(async ({ id, t, pts }) => {
    const { worldMatrix } = await import('/src/anim/index.js');
    const { apply } = await import('/src/anim/matrix.js');
    const m = worldMatrix(window.app.getDocument(), id, t);
    return pts.map((p) => apply(m, p));
  }, { id: nodeId, t: time, pts: local });
}
const farthest = (a, b) => Math.max(...a.map((p, i) => Math.hypot(p[0] - b[i][0], p[1] - b[i][1])));

test('Make node of several curves (Ctrl+A, Ctrl+G): one node, pivot at their centre, one undo step; the Curves list nests them', async () => {
  const page = await env.open();
  await loadCurves(page, [square('a', -200, -50), square('b', 0, 0), square('c', 150, 40)]);
  await centreView(page);
  await page.locator('#stage').focus();
  await page.keyboard.press('v');
  await page.keyboard.press('Control+a');
  assert.deepEqual((await page.evaluate(() => window.app.getSelection())).curves, ['a', 'b', 'c']);
  await page.keyboard.press('Control+g');
  let doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length, 1, 'one node (issue 15.2: was "Select a curve first")');
  const node = doc.scene.nodes[0];
  assert.deepEqual(node.shape.curves, ['a', 'b', 'c']);
  assert.deepEqual(node.pivot, [(-200 + 210) / 2, (-50 + 100) / 2], 'pivot at the centre of the selection');
  assert.equal(await undoLabel(page), 'Make node of 3 curves');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'transform.idle');

  // The Curves list: a row for the node, its three curves nested under it.
  const list = page.getByRole('list', { name: 'Curves' });
  await list.getByRole('listitem', { name: `Node ${node.name}` }).waitFor();
  const rows = await list.locator(':scope > li').evaluateAll((lis) => lis.map((li) => [li.getAttribute('aria-label'), li.classList.contains('nested')]));
  assert.deepEqual(rows, [[`Node ${node.name}`, false], ['c', true], ['b', true], ['a', true]]);

  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length, 0, 'one undo step');
  assert.deepEqual(await list.locator(':scope > li').evaluateAll((lis) => lis.map((li) => li.getAttribute('aria-label'))), ['c', 'b', 'a']);
  assert.deepEqual(page.errors, []);
});

test('Add selected curve adds every selected curve; one from another node keeps its place on screen', async () => {
  const page = await env.open();
  await page.evaluate(({ curves }) => window.app.loadDocument({
    format: 'spline-studio', version: 2, curves,
    scene: { nodes: [
      { id: 'n1', name: 'Target', shape: { curves: ['a'] }, pivot: [30, 30], translate: [40, 0], rotate: 30, scale: [1.5, 1.5] },
      { id: 'n2', name: 'Other', shape: { curves: ['c'] }, pivot: [0, 0], translate: [0, 120], rotate: -20, scale: [0.5, 0.5] },
    ] },
  }), { curves: [square('a', 0, 0), square('b', -200, 0), square('c', 200, 0), square('d', -200, 150)] });
  await centreView(page);
  const screenOfKeys = () => page.evaluate(() => {
    const e = window.app.editor;
    return Object.fromEntries(e.doc.curves.map((c) => {
      const m = e.matrixOf(c.id) ?? [1, 0, 0, 1, 0, 0];
      return [c.id, c.keys.map((k) => [m[0] * k.p[0] + m[2] * k.p[1] + m[4], m[1] * k.p[0] + m[3] * k.p[1] + m[5]])];
    }));
  });
  const before = await screenOfKeys();
  await nodeRow(page, 'Target').getByRole('button', { name: 'Target' }).click();
  await page.locator('#stage').focus();
  await page.keyboard.press('v');
  await clickWorld(page, [-200, 30]); // b's left edge
  await clickWorld(page, [-200, 180], { modifiers: ['Shift'] }); // d
  const c0 = before.c[0];
  await clickWorld(page, [(c0[0] + before.c[1][0]) / 2, (c0[1] + before.c[1][1]) / 2], { modifiers: ['Shift'] }); // c, inside Other
  assert.deepEqual((await page.evaluate(() => window.app.getSelection())).curves, ['b', 'c', 'd']);
  await page.getByRole('button', { name: 'Add selected curves to node' }).click();
  const doc = await getDoc(page);
  assert.deepEqual(doc.scene.nodes.find((n) => n.id === 'n1').shape.curves, ['a', 'b', 'c', 'd']);
  assert.deepEqual(doc.scene.nodes.find((n) => n.id === 'n2').shape.curves, []);
  const after = await screenOfKeys();
  for (const id of ['a', 'b', 'c', 'd']) after[id].forEach((p, i) => assert.ok(Math.hypot(p[0] - before[id][i][0], p[1] - before[id][i][1]) < 1e-9, `${id} key ${i} stays where it was`));
  await notice(page, /1 curve left “Other”/).waitFor();
  assert.equal(await undoLabel(page), 'Add 3 curves to “Target”');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).scene.nodes.find((n) => n.id === 'n1').shape.curves, ['a'], 'one undo step');
  assert.deepEqual(page.errors, []);
});

test('New shows the whole page fitted; Fit all (Shift+1) with no curves fits the page', async () => {
  const page = await env.open();
  await page.getByRole('button', { name: 'New', exact: true }).click();
  const discard = page.getByRole('button', { name: 'Discard and start new' });
  if (await discard.count()) await discard.click();
  await page.waitForFunction(() => window.app.getDocument().curves.length === 0);
  await frames(page);
  const pageInView = () => page.evaluate(() => {
    const sc = window.app.getDocument().scene, r = document.querySelector('#overlay').getBoundingClientRect();
    const a = window.app.worldToScreen([0, 0]), b = window.app.worldToScreen([sc.width, sc.height]);
    const inside = (p) => p[0] >= r.left && p[0] <= r.right && p[1] >= r.top && p[1] <= r.bottom;
    return { inside: inside(a) && inside(b), share: (b[0] - a[0]) / r.width };
  });
  let v = await pageInView();
  assert.equal(v.inside, true, 'both corners of the page on screen (issue 15.3: its corner sat at the centre)');
  assert.ok(v.share > 0.5, `the page fills the view's width (${v.share})`);
  // Pan far away, then Shift+1 brings the page back.
  await page.evaluate(() => window.app.setCamera({ x: 5000, y: 5000, zoom: 3 }));
  assert.equal((await pageInView()).inside, false);
  await page.locator('#stage').focus();
  await page.keyboard.press('Shift+1');
  v = await pageInView();
  assert.equal(v.inside, true, 'Fit all on an empty drawing fits the page');
  assert.deepEqual(page.errors, []);
});

/** A document of one node "Box" (a 100-unit square about its pivot) with a translate.x key at 0 s. */
async function keyedBox(page) {
  await page.evaluate((c) => window.app.loadDocument({
    format: 'spline-studio', version: 2, curves: [c],
    scene: { nodes: [{ id: 'n1', name: 'Box', shape: { curves: ['s'] }, pivot: [50, 50] }] },
    animation: { duration: 2, fps: 30, tracks: [{ id: 't1', node: 'n1', channel: 'translate.x', type: 'bezier', keys: [{ time: 0, value: 0, in: [0, 0], out: [0, 0] }] }] },
  }), square('s', 0, 0, 100));
  await centreView(page);
  await nodeRow(page, 'Box').getByRole('button', { name: 'Box' }).click();
  await page.locator('#stage').focus();
  await page.keyboard.press('t');
}

test('an animated channel edited away from its keys gets a key at the playhead, the 0 s key stays; Ctrl offsets the whole track and says so', async () => {
  const page = await env.open();
  await keyedBox(page);
  assert.equal(await page.evaluate(() => window.app.animator.autoKey), false, 'Auto-key is off');
  await page.keyboard.press('End');
  await page.waitForFunction(() => window.app.getTime() === 2);
  await dragWorld(page, [50, 50], [170, 50]);
  let doc = await getDoc(page);
  let tx = trackOf(doc, 'n1', 'translate.x');
  assert.deepEqual(tx.keys.map((k) => [k.time, Math.round(k.value)]), [[0, 0], [2, 120]], 'issue 15.4: the 0 s key stays, a key at 2 s');
  await notice(page, /Key added at 2 s to Position x/).waitFor();
  assert.equal(trackOf(doc, 'n1', 'translate.y'), undefined, 'the unmoved channel gets no key');
  await page.keyboard.press('Control+z');

  // Ctrl held during the drag: every key moves by the same amount, and a notice says so.
  await dragWorld(page, [50, 50], [110, 50], { modifiers: ['Control'] });
  doc = await getDoc(page);
  tx = trackOf(doc, 'n1', 'translate.x');
  assert.deepEqual(tx.keys.map((k) => [k.time, Math.round(k.value)]), [[0, 60]]);
  await notice(page, /Offset the whole track of Position x/).waitFor();
  assert.equal(await undoLabel(page), 'Move node');

  // Auto-key still decides for a channel not yet animated: off, rotation is stored, on, keyed.
  const rot = page.getByRole('textbox', { name: 'Rotation' });
  await rot.fill('30');
  await rot.press('Enter');
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes[0].rotate, 30);
  assert.equal(trackOf(doc, 'n1', 'rotate'), undefined);
  await page.getByRole('button', { name: 'Auto-key' }).click();
  await rot.fill('45');
  await rot.press('Enter');
  assert.deepEqual(trackOf(await getDoc(page), 'n1', 'rotate').keys.map((k) => [k.time, k.value]), [[2, 45]]);
  assert.deepEqual(page.errors, []);
});

test('K keys only the animated channels and those away from rest; Shift+K keys every channel; each field keeps its key button', async () => {
  const page = await env.open();
  await keyedBox(page);
  const rot = page.getByRole('textbox', { name: 'Rotation' });
  await rot.fill('20');
  await rot.press('Enter');
  await scrubTo(page, 1);
  await page.locator('#stage').focus();
  await page.keyboard.press('k');
  let doc = await getDoc(page);
  assert.deepEqual(doc.animation.tracks.map((t) => t.channel).sort(), ['rotate', 'translate.x'], 'issue 15.14: no flat tracks of position y, scale');
  assert.deepEqual(trackOf(doc, 'n1', 'rotate').keys.map((k) => [k.time, k.value]), [[1, 20]]);
  await notice(page, /Keyed Position x, Rotation at 1 s/).waitFor();
  await page.keyboard.press('Shift+K');
  doc = await getDoc(page);
  assert.deepEqual(doc.animation.tracks.map((t) => t.channel).sort(), ['opacity', 'rotate', 'scale.x', 'scale.y', 'translate.x', 'translate.y']);
  assert.equal(await undoLabel(page), 'Key all channels');
  await page.keyboard.press('Control+z');
  // One channel's own key button.
  await page.getByRole('button', { name: 'Key Scale y' }).click();
  doc = await getDoc(page);
  assert.deepEqual(doc.animation.tracks.map((t) => t.channel).sort(), ['rotate', 'scale.y', 'translate.x']);
  // Help lists both.
  await page.keyboard.press('?');
  const help = page.getByRole('dialog');
  await help.getByText('Key every channel of the selected node at the playhead').waitFor();
  assert.deepEqual(page.errors, []);
});

test('Ball at 1 s: Parent = Ball keeps the shadow where it is (keys offset); Alt while dropping a row parents as is', async () => {
  const page = await env.open();
  await openExample(page, 'ball');
  await scrubTo(page, 1);
  const shadowPose = () => page.evaluate(() => window.app.getPose().shadow.matrix);
  const before = await shadowPose();
  const path0 = await pictureAt(page, 'shadow', 0, [[0, 603], [40, 603]]);
  await nodeRow(page, 'Shadow').getByRole('button', { name: 'Shadow' }).click();
  await page.getByRole('combobox', { name: 'Parent' }).selectOption({ label: 'Ball' });
  let doc = await getDoc(page);
  assert.equal(doc.scene.nodes.find((n) => n.id === 'shadow').parent, 'ball');
  const after = await shadowPose();
  after.forEach((v, i) => assert.ok(Math.abs(v - before[i]) < 1e-6, `world matrix kept at 1 s: ${after} vs ${before}`));
  await notice(page, /“Shadow” is inside “Ball” and stays where it was at 1 s/).waitFor();
  assert.equal(await undoLabel(page), 'Put “Shadow” inside “Ball”');
  // Its keys were offset into the ball's space: at 0 s it sits where the ball's space puts it.
  const p0 = await pictureAt(page, 'shadow', 0, [[0, 603], [40, 603]]);
  assert.ok(farthest(p0, path0) > 1, 'at another time the parent carries it (that is parenting)');

  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.equal(doc.scene.nodes.find((n) => n.id === 'shadow').parent, null, 'one undo step');

  // Drag the Shadow row onto Ball with Alt held: no compensation, its own values kept.
  const from = await nodeRow(page, 'Shadow').boundingBox(), to = await nodeRow(page, 'Ball').boundingBox();
  await page.mouse.move(from.x + 20, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move(from.x + 20, from.y + from.height / 2 + 10, { steps: 3 });
  await page.mouse.move(to.x + 30, to.y + to.height / 2, { steps: 5 });
  await page.keyboard.down('Alt');
  await page.mouse.up();
  await page.keyboard.up('Alt');
  doc = await getDoc(page);
  const sh = doc.scene.nodes.find((n) => n.id === 'shadow');
  assert.equal(sh.parent, 'ball');
  assert.deepEqual(sh.translate, [-90, 0], 'its own values as they were');
  const moved = await shadowPose();
  assert.ok(Math.hypot(moved[4] - before[4], moved[5] - before[5]) > 10, 'without compensation it moves with the ball');
  await page.keyboard.press('Control+z');

  // The same drop without Alt keeps it in place.
  await page.mouse.move(from.x + 20, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move(from.x + 20, from.y + from.height / 2 + 10, { steps: 3 });
  await page.mouse.move(to.x + 30, to.y + to.height / 2, { steps: 5 });
  await page.mouse.up();
  assert.equal((await getDoc(page)).scene.nodes.find((n) => n.id === 'shadow').parent, 'ball');
  const kept = await shadowPose();
  kept.forEach((v, i) => assert.ok(Math.abs(v - before[i]) < 1e-6, 'a plain drop keeps the world matrix'));
  assert.deepEqual(page.errors, []);
});

test('Alt-dragging the Ball\'s pivot keeps its motion at every frame, not only now', async () => {
  const page = await env.open();
  await openExample(page, 'ball');
  await scrubTo(page, 1);
  const corners = [[-64, 472], [64, 472], [64, 600], [-64, 600]];
  const fps = 30, frameTimes = Array.from({ length: 136 }, (_, i) => i / fps);
  const motion = () => page.evaluate(async ({ pts, times }) => {
    const { worldMatrix } = await import('/src/anim/index.js');
    const { apply } = await import('/src/anim/matrix.js');
    const d = window.app.getDocument();
    return times.map((t) => { const m = worldMatrix(d, 'ball', t); return pts.map((p) => apply(m, p)); });
  }, { pts: corners, times: frameTimes });
  const before = await motion();
  await nodeRow(page, 'Ball').getByRole('button', { name: 'Ball' }).click();
  await page.locator('#stage').focus();
  await page.keyboard.press('t');
  const pivot = await page.evaluate(() => {
    const e = window.app.editor, n = e.selectedNode(), m = e.pose[n.id].matrix;
    return window.app.worldToScreen([m[0] * n.pivot[0] + m[2] * n.pivot[1] + m[4], m[1] * n.pivot[0] + m[3] * n.pivot[1] + m[5]]);
  });
  await page.keyboard.down('Alt');
  await page.mouse.move(pivot[0], pivot[1]);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(pivot[0] + 6 * i, pivot[1] - 5 * i);
  await page.mouse.up();
  await page.keyboard.up('Alt');
  const doc = await getDoc(page);
  assert.notDeepEqual(doc.scene.nodes.find((n) => n.id === 'ball').pivot, [0, 600], 'the pivot moved');
  assert.equal(await undoLabel(page), 'Move pivot');
  const after = await motion();
  let worst = 0;
  after.forEach((pts, f) => { worst = Math.max(worst, farthest(pts, before[f])); });
  assert.ok(worst < 0.01, `issue 15.6: the picture stays at every frame (moved by at most ${worst} units)`);
  assert.deepEqual(page.errors, []);
});

test('at 390 x 844 with a finger, a drag from inside the small ball moves it (no scale keys); a handle outside the box scales; no curve box with the gizmo', async () => {
  const ctx = await env.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  try {
    const page = await env.open('', { context: ctx });
    await openExample(page, 'ball');
    await page.evaluate(() => window.app.setTime(0)); // (the Time slider is folded away at this width)
    const cdp = await ctx.newCDPSession(page);
    const touchDrag = async (from, to, steps = 6) => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from[0], y: from[1] }] });
      for (let i = 1; i <= steps; i++) {
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from[0] + ((to[0] - from[0]) * i) / steps, y: from[1] + ((to[1] - from[1]) * i) / steps }] });
      }
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    // The page's background (the wall) selected first, with the Select tool.
    const wall = await page.evaluate(() => window.app.worldToScreen([640, 200]));
    await page.touchscreen.tap(wall[0], wall[1]);
    await page.waitForFunction(() => window.app.getSelection().curveId === 'wall');
    await page.getByRole('button', { name: 'Transform', exact: true }).tap();
    const centre = await page.evaluate(() => {
      const m = window.app.getPose()['ball-spin'].matrix;
      return window.app.worldToScreen([m[0] * 0 + m[2] * 536 + m[4], m[1] * 0 + m[3] * 536 + m[5]]);
    });
    await page.touchscreen.tap(centre[0], centre[1]);
    await page.waitForFunction(() => window.app.getSelectedNode() === 'ball-spin');
    await frames(page);
    // The wall's outline (the page's box) is not drawn beside the gizmo: the keys layer is empty.
    const keysInk = await page.evaluate(() => {
      const c = document.querySelector('#keys'), px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < px.length; i += 4) if (px[i] > 0) n++;
      return n;
    });
    assert.equal(keysInk, 0, 'no selected curve drawn under the gizmo');

    // A finger lands a little off the centre: here 0.6 of the way to the ball's right edge, which
    // is within a mouse handle's reach of the gizmo's right-edge handle on so small a node.
    const right = await page.evaluate(() => {
      const m = window.app.getPose()['ball-spin'].matrix, c = window.app.getDocument().curves.find((x) => x.id === 'ball-skin');
      const xs = c.keys.map((k) => window.app.worldToScreen([m[0] * k.p[0] + m[2] * k.p[1] + m[4], m[1] * k.p[0] + m[3] * k.p[1] + m[5]]));
      return xs.reduce((a, b) => (b[0] > a[0] ? b : a));
    });
    const press = [centre[0] + 0.6 * (right[0] - centre[0]), centre[1]];
    assert.ok(right[0] - centre[0] < 30, `the ball is small on screen (radius ${right[0] - centre[0]} px)`);
    const before = await getDoc(page), label0 = await undoLabel(page);
    await touchDrag(press, [press[0] + 40, press[1] + 30]);
    await page.waitForFunction((l) => window.app.undoLabel() !== l, label0);
    assert.equal(await undoLabel(page), 'Move node', 'issue 15.7: the drag moved the node (was: Scale node)');
    const doc = await getDoc(page);
    const spin = doc.scene.nodes.find((n) => n.id === 'ball-spin'), was = before.scene.nodes.find((n) => n.id === 'ball-spin');
    assert.deepEqual(spin.scale, [1, 1], 'issue 15.7: not scaled');
    assert.equal(doc.animation.tracks.filter((t) => t.channel.startsWith('scale')).length, before.animation.tracks.filter((t) => t.channel.startsWith('scale')).length, 'no scale track made');
    assert.ok(spin.translate[0] - was.translate[0] > 20, `moved right: ${spin.translate}`);

    // A corner handle sits outside the ball's box, a finger's size away: dragging it scales.
    const corner = await page.evaluate(async () => {
      const { gizmoOf } = await import('/src/editor/tools/gizmo.js');
      const g = gizmoOf(window.app.editor, { touch: true }), h = g.handles.find((x) => x.c[0] === g.box.max[0] && x.c[1] === g.box.max[1]);
      const inside = (await import('/src/editor/boxmath.js')).insideQuad(g.corners, h.s);
      const r = document.querySelector('#overlay').getBoundingClientRect();
      return { at: [h.s[0] + r.left, h.s[1] + r.top], inside, radius: g.radius };
    });
    assert.equal(corner.inside, false, 'the handle lies outside the box');
    assert.ok(corner.radius >= 22, 'a 44 px target');
    await touchDrag(corner.at, [corner.at[0] + 30, corner.at[1] + 30]);
    await page.waitForFunction(() => window.app.undoLabel() !== 'Move node');
    assert.equal(await undoLabel(page), 'Scale node');
    const scaled = (await getDoc(page)).scene.nodes.find((n) => n.id === 'ball-spin');
    assert.ok(scaled.scale[0] > 1.2, `the corner scales: ${scaled.scale}`);
    assert.deepEqual(page.errors, []);
  } finally { await ctx.close(); }
});
