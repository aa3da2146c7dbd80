// The Nodes panel with the real mouse and keyboard: Make node, select, rename, hide, parent by
// drag and by the Parent select, a refused cycle, delete and undo, and the channel fields (static
// value with Auto-key off, a key at the playhead with it on, diamonds, bad input, arrow steps).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const square = (id, name, x, y, s) => ({
  id, name, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 },
});

/** Nodes Body > Arm > Hand and Ball; rotation of Arm animated; a free curve c5. */
function nodesDoc() {
  return {
    format: 'spline-studio', version: 2,
    curves: [square('c1', 'Body', -100, -50, 100), square('c2', 'Arm', 10, -40, 60), square('c3', 'Hand', 70, -40, 20), square('c4', 'Ball', 150, 0, 50), square('c5', 'Free', 0, 100, 40)],
    scene: {
      nodes: [
        { id: 'n1', name: 'Body', shape: { curves: ['c1'] } },
        { id: 'n2', name: 'Arm', parent: 'n1', shape: { curves: ['c2'] }, translate: [5, 0] },
        { id: 'n3', name: 'Hand', parent: 'n2', shape: { curves: ['c3'] } },
        { id: 'n4', name: 'Ball', shape: { curves: ['c4'] } },
      ],
    },
    animation: {
      duration: 4, fps: 30,
      tracks: [{ id: 't1', node: 'n2', channel: 'rotate', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 90 }] }],
    },
  };
}

async function openNodes() {
  const page = await env.open();
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.setTime(0); }, nodesDoc());
  await page.locator('#nodes-panel .node-row').first().waitFor();
  return page;
}
// The Nodes list in the sidebar, and the selected node's fields in the inspector.
const panel = (page) => page.locator('#nodes-panel, #node-inspector');
const rowName = (page, name) => panel(page).locator('.node-row', { has: page.getByRole('button', { name, exact: true }) }).locator('.name');
const nodeOf = (doc, id) => doc.scene.nodes.find((n) => n.id === id);
const selected = (page) => page.evaluate(() => window.app.getSelectedNode());

test('the list shows the hierarchy; a row selects its node; rename by double-click and F2', async () => {
  const page = await openNodes();
  const names = await panel(page).locator('.node-row .name').allTextContents();
  assert.deepEqual(names, ['Body', 'Arm', 'Hand', 'Ball']);
  const pad = await panel(page).locator('.node-row').evaluateAll((rows) => rows.map((r) => parseFloat(getComputedStyle(r).paddingLeft)));
  assert.ok(pad[0] < pad[1] && pad[1] < pad[2] && pad[3] === pad[0], `indented by depth: ${pad}`);

  await rowName(page, 'Arm').click();
  assert.equal(await selected(page), 'n2');
  await rowName(page, 'Arm').dblclick();
  const input = panel(page).getByRole('textbox', { name: 'Node name' });
  await input.fill('Left arm');
  await input.press('Enter');
  assert.equal(nodeOf(await getDoc(page), 'n2').name, 'Left arm');
  // F2 on the focused row, Esc cancels.
  await rowName(page, 'Left arm').focus();
  await page.keyboard.press('F2');
  await input.fill('Nope <b>x</b>');
  await input.press('Escape');
  assert.equal(nodeOf(await getDoc(page), 'n2').name, 'Left arm');
  // A name is text, never markup.
  await rowName(page, 'Left arm').dblclick();
  await input.fill('<img src=x onerror=alert(1)>');
  await input.press('Enter');
  assert.equal(await panel(page).locator('img').count(), 0);
  assert.equal(await panel(page).locator('.node-row .name').nth(1).textContent(), '<img src=x onerror=alert(1)>');
  assert.deepEqual(page.errors, []);
});

test('Make node groups the selected curve; hide toggles; delete is undoable', async () => {
  const page = await openNodes();
  await page.evaluate(() => window.app.select('c5'));
  await panel(page).getByRole('button', { name: 'Make node' }).click();
  let doc = await getDoc(page);
  assert.equal(doc.scene.nodes.length, 5);
  assert.deepEqual(doc.scene.nodes[4].shape.curves, ['c5']);

  const ball = panel(page).locator('.node-row', { has: page.getByRole('button', { name: 'Ball', exact: true }) });
  await ball.hover();
  await ball.getByRole('button', { name: 'Hide' }).click();
  assert.equal(nodeOf(await getDoc(page), 'n4').hidden, true);
  assert.equal(await ball.getByRole('button', { name: 'Show' }).getAttribute('aria-pressed'), 'true');
  await ball.getByRole('button', { name: 'Show' }).click();
  assert.equal(nodeOf(await getDoc(page), 'n4').hidden, false);

  await rowName(page, 'Ball').click();
  await ball.getByRole('button', { name: 'Delete node' }).click();
  doc = await getDoc(page);
  assert.equal(nodeOf(doc, 'n4'), undefined);
  assert.equal(await selected(page), null);
  await page.keyboard.press('Control+z');
  assert.ok(nodeOf(await getDoc(page), 'n4'), 'undo brings the node back');
  await panel(page).locator('.node-row .name', { hasText: 'Ball' }).waitFor();
});

test('parent by dragging a row onto another; onto empty space is the top level; a cycle is refused', async () => {
  const page = await openNodes();
  const drag = async (from, to) => {
    const a = await from.boundingBox(), b = await to.boundingBox();
    await page.mouse.move(a.x + 20, a.y + a.height / 2);
    await page.mouse.down();
    await page.mouse.move(a.x + 24, a.y + a.height / 2 + 6, { steps: 2 });
    await page.mouse.move(b.x + 30, b.y + b.height / 2, { steps: 6 });
    await page.mouse.up();
  };
  await drag(rowName(page, 'Ball'), rowName(page, 'Hand'));
  assert.equal(nodeOf(await getDoc(page), 'n4').parent, 'n3');
  assert.equal(await selected(page), null, 'a drag does not click the row');
  assert.deepEqual(await panel(page).locator('.node-row .name').allTextContents(), ['Body', 'Arm', 'Hand', 'Ball']);

  // Body into Hand (its grandchild) is a cycle: refused with a message, nothing changes.
  const before = await getDoc(page);
  await drag(rowName(page, 'Body'), rowName(page, 'Hand'));
  await page.locator('.toast', { hasText: 'Not parented' }).waitFor();
  assert.deepEqual((await getDoc(page)).scene, before.scene);

  // Ball onto the empty space under the list: back to the top level.
  const list = await panel(page).locator('.nodes-head').boundingBox();
  const a = await rowName(page, 'Ball').boundingBox();
  await page.mouse.move(a.x + 20, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move(a.x + 30, a.y + 12, { steps: 3 });
  await page.mouse.move(list.x + 40, list.y + list.height / 2, { steps: 5 });
  await page.mouse.up();
  assert.equal(nodeOf(await getDoc(page), 'n4').parent, null);
});

test('the Parent select offers only parents that make no cycle', async () => {
  const page = await openNodes();
  await rowName(page, 'Arm').click();
  const parent = panel(page).getByRole('combobox', { name: 'Parent' });
  assert.equal(await parent.inputValue(), 'n1');
  const options = (await parent.locator('option').allTextContents()).map((s) => s.trim());
  assert.deepEqual(options, ['None', 'Body', 'Ball'], 'not itself, not its child Hand');
  await parent.selectOption({ label: 'Ball' });
  assert.equal(nodeOf(await getDoc(page), 'n2').parent, 'n4');
  await parent.selectOption({ label: 'None' });
  assert.equal(nodeOf(await getDoc(page), 'n2').parent, null);
  await page.keyboard.press('Control+z');
  assert.equal(nodeOf(await getDoc(page), 'n2').parent, 'n4');
});

test('channel fields: a static value with Auto-key off, a key at the playhead with it on', async () => {
  const page = await openNodes();
  await rowName(page, 'Ball').click();
  const x = panel(page).getByRole('textbox', { name: 'Position x' });
  assert.equal(await x.inputValue(), '0');
  await x.fill('42.5');
  await x.press('Enter');
  let doc = await getDoc(page);
  assert.deepEqual(nodeOf(doc, 'n4').translate, [42.5, 0]);
  assert.equal(doc.animation.tracks.length, 1, 'no key with Auto-key off');
  // Not a number: refused with a message, the value restored.
  await x.fill('forty');
  await x.press('Enter');
  await page.locator('.toast', { hasText: 'is not a number' }).waitFor();
  assert.equal(await x.inputValue(), '42.5');
  assert.deepEqual(nodeOf(await getDoc(page), 'n4').translate, [42.5, 0]);
  // Arrow keys step the value (Shift by ten).
  await x.press('ArrowUp');
  await x.press('Shift+ArrowUp');
  assert.deepEqual(nodeOf(await getDoc(page), 'n4').translate, [53.5, 0]);

  // Auto-key on: typing a value keys the channel at the playhead.
  await page.getByRole('button', { name: 'Auto-key' }).click();
  await page.evaluate(() => window.app.setTime(1));
  const rot = panel(page).getByRole('textbox', { name: 'Rotation' });
  await rot.fill('30');
  await rot.press('Tab');
  doc = await getDoc(page);
  const t = doc.animation.tracks.find((q) => q.node === 'n4' && q.channel === 'rotate');
  assert.ok(t, 'a rotation track');
  assert.deepEqual(t.keys.map((k) => [k.time, k.value]), [[1, 30]]);
  const diamond = panel(page).getByRole('button', { name: 'Key Rotation' });
  assert.equal(await diamond.getAttribute('aria-pressed'), 'true', 'filled: a key sits at the playhead');
  // Elsewhere in time the diamond is hollow; clicking it adds a key there, clicking again removes it.
  await page.evaluate(() => window.app.setTime(2));
  await page.waitForFunction(() => document.querySelector('#node-inspector [aria-label="Key Rotation"]').getAttribute('aria-pressed') === 'false');
  await diamond.click();
  assert.deepEqual((await getDoc(page)).animation.tracks.find((q) => q.node === 'n4' && q.channel === 'rotate').keys.map((k) => k.time), [1, 2]);
  assert.equal(await diamond.getAttribute('aria-pressed'), 'true');
  await diamond.click();
  assert.deepEqual((await getDoc(page)).animation.tracks.find((q) => q.node === 'n4' && q.channel === 'rotate').keys.map((k) => k.time), [1]);
});

test('fields show the value at the playhead and keep focus while typing; pivot and fill rule', async () => {
  const page = await openNodes();
  await rowName(page, 'Arm').click();
  const rot = panel(page).getByRole('textbox', { name: 'Rotation' });
  assert.equal(await rot.inputValue(), '0');
  await page.evaluate(() => window.app.setTime(1));
  await page.waitForFunction(() => document.querySelector('#node-inspector [aria-label="Rotation"]').value === '45');
  assert.ok(await panel(page).locator('.np-cell.animated [aria-label="Rotation"]').count(), 'marked as animated');
  // Typing is not overwritten when the playhead moves.
  await rot.click();
  await rot.fill('12');
  await page.evaluate(() => window.app.setTime(1.5));
  assert.equal(await rot.inputValue(), '12');
  assert.ok(await rot.evaluate((el) => el === document.activeElement));
  await rot.press('Escape');
  assert.equal(await rot.inputValue(), '67.5');
  // An animated channel is keyed at the playhead, with Auto-key off too (issue 15.4, as After
  // Effects once the stopwatch is on); its other keys stay.
  await rot.fill('77.5');
  await rot.press('Enter');
  const t1 = (await getDoc(page)).animation.tracks.find((t) => t.id === 't1');
  assert.deepEqual(t1.keys.map((k) => [k.time, k.value]), [[0, 0], [1.5, 77.5], [2, 90]]);

  const px = panel(page).getByRole('textbox', { name: 'Pivot x' });
  await px.fill('7');
  await px.press('Enter');
  assert.deepEqual(nodeOf(await getDoc(page), 'n2').pivot[0], 7);
  await panel(page).getByRole('combobox', { name: 'Fill rule' }).selectOption({ label: 'Even-odd' });
  assert.equal(nodeOf(await getDoc(page), 'n2').shape.fillRule, 'evenodd');
  const opacity = panel(page).getByRole('textbox', { name: 'Opacity', exact: true });
  await opacity.fill('0.5');
  await opacity.press('Enter');
  assert.equal(nodeOf(await getDoc(page), 'n2').opacity, 0.5);
  assert.deepEqual(page.errors, []);
});
