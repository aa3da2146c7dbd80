// The timeline from the keyboard and keys past the end (issue 15, defects 11, 12 and 13), with
// the real keyboard and mouse: Ctrl+A in the timeline selects keys (never the canvas's curves);
// arrows go between keys and rows of the key lanes, Alt+arrows move keys a frame (Shift: 10),
// Delete removes them, N toggles Auto-key (in its tooltip and Help); every timeline control is
// reached by Tab and has a name; keys pasted past the end, or left there by a shorter duration,
// are drawn past the end marker and said.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, frames } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const square = (id, name, x, y, s) => ({
  id, name, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 },
});

/** Nodes Body and Arm; 4 s at 30 fps. */
const animDoc = () => ({
  format: 'spline-studio', version: 2,
  curves: [square('c1', 'Body', -100, -50, 100), square('c2', 'Arm', 10, -40, 60)],
  scene: { nodes: [{ id: 'n1', name: 'Body', shape: { curves: ['c1'] } }, { id: 'n2', name: 'Arm', shape: { curves: ['c2'] } }] },
  animation: {
    duration: 4, fps: 30, loop: true,
    tracks: [
      { id: 't1', node: 'n1', channel: 'translate.x', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 1, value: 100 }, { time: 2, value: 0 }] },
      { id: 't2', node: 'n2', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 0.5, value: 45 }, { time: 2, value: -30 }, { time: 3, value: 0 }] },
      { id: 't3', node: 'n2', channel: 'scale.x', type: 'linear', keys: [{ time: 1, value: 1 }, { time: 2, value: 1.5 }] },
    ],
  },
});

async function openAnim(options) {
  const page = await env.open('', options);
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.selectNode('n2'); window.app.setTime(0); }, animDoc());
  await page.locator('#timeline .tl-name.track').first().waitFor();
  await frames(page);
  return page;
}
const keySelection = (page) => page.evaluate(() => window.app.animator.keySelection.map((r) => `${r.trackId}#${r.index}`).sort());
const times = (doc, id) => doc.animation.tracks.find((t) => t.id === id)?.keys.map((k) => k.time);
const time = (page) => page.evaluate(() => window.app.getTime());
const toast = (page, text) => page.locator('.toast', { hasText: text }).first().waitFor();

test('Ctrl+A in the timeline selects the focused row\'s keys, then every key; never the canvas\'s curves', async () => {
  const page = await openAnim();
  await page.evaluate(() => window.app.select(null));
  // Focus on a row of the names column (a click on "Body").
  await page.locator('#timeline .tl-label', { hasText: 'Body' }).click();
  await page.keyboard.press('Control+A');
  assert.deepEqual(await keySelection(page), ['t1#0', 't1#1', 't1#2']);
  const sel = await page.evaluate(() => window.app.getSelection());
  assert.ok(!sel.curves?.length && !sel.curveId, `no curve was selected on the canvas: ${JSON.stringify(sel)}`);
  // Again: every key.
  await page.keyboard.press('Control+A');
  assert.equal((await keySelection(page)).length, 9);
  // From the key lanes, with a track row selected: its keys.
  await page.locator('#timeline .tl-label', { hasText: 'Arm' }).click();
  await page.locator('#timeline .tl-label', { hasText: 'Rotation' }).click();
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('Control+A');
  assert.deepEqual(await keySelection(page), ['t2#0', 't2#1', 't2#2', 't2#3']);
  assert.ok(!(await page.evaluate(() => window.app.getSelection())).curves?.length);
  assert.deepEqual(page.errors, []);
});

test('keyboard only: arrows go between keys and rows, Alt+arrows move keys by a frame (Shift: 10), Delete removes them', async () => {
  const page = await openAnim();
  await page.locator('#timeline .tl-lanes').focus();
  // Arm's node row is focused (the selected node). Down: its Rotation track, the key at the playhead.
  await page.keyboard.press('ArrowDown');
  assert.deepEqual(await keySelection(page), ['t2#0']);
  assert.match(await page.locator('#timeline .tl-name.selected').textContent(), /Rotation/);
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await keySelection(page), ['t2#1']);
  assert.equal(await time(page), 0.5, 'the playhead goes to the key');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await keySelection(page), ['t2#2']);
  await page.keyboard.press('ArrowLeft');
  assert.deepEqual(await keySelection(page), ['t2#1']);
  await page.keyboard.press('Shift+ArrowRight');
  assert.deepEqual(await keySelection(page), ['t2#1', 't2#2'], 'Shift adds the next key');
  // Alt+Right: both a frame later, one undo step.
  await page.keyboard.press('Alt+ArrowRight');
  let doc = await getDoc(page);
  assert.deepEqual(times(doc, 't2').map((t) => Math.round(t * 30)), [0, 16, 61, 90]);
  assert.deepEqual(await keySelection(page), ['t2#1', 't2#2'], 'the moved keys stay selected');
  await page.keyboard.press('Alt+Shift+ArrowLeft');
  doc = await getDoc(page);
  assert.deepEqual(times(doc, 't2').map((t) => Math.round(t * 30)), [0, 6, 51, 90]);
  await page.keyboard.press('Control+Z');
  await page.keyboard.press('Control+Z');
  assert.deepEqual(times(await getDoc(page), 't2'), [0, 0.5, 2, 3], 'two presses, two undo steps');
  // Keys cannot go before 0: refused with a message.
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Alt+ArrowLeft');
  await toast(page, 'keys cannot go before 0 s');
  assert.deepEqual(times(await getDoc(page), 't2'), [0, 0.5, 2, 3]);
  // Down to Scale x: its key at the playhead (2 s) is selected; Left goes to its first key.
  assert.equal(await time(page), 2);
  await page.keyboard.press('ArrowDown');
  assert.deepEqual(await keySelection(page), ['t3#1']);
  await page.keyboard.press('ArrowLeft');
  assert.deepEqual(await keySelection(page), ['t3#0']);
  await page.keyboard.press('ArrowLeft');
  await toast(page, 'No earlier key');
  await page.keyboard.press('Delete');
  assert.equal(times(await getDoc(page), 't3').length, 1, 'Delete removed the selected key');
  // Up twice: back on Arm's node row; Ctrl+Right steps a frame.
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  assert.match(await page.locator('#timeline .tl-name.selected').textContent(), /Arm/);
  const t0 = await time(page);
  await page.keyboard.press('Control+ArrowRight');
  assert.ok(Math.abs((await time(page)) - t0 - 1 / 30) < 1e-9);
  assert.equal(await page.evaluate(() => document.activeElement.classList.contains('tl-lanes')), true, 'focus stayed in the lanes');
  assert.deepEqual(page.errors, []);
});

test('N toggles Auto-key; its tooltip and Help say so, and Help lists the key lanes\' keys', async () => {
  const page = await openAnim();
  const auto = page.getByRole('button', { name: 'Auto-key' });
  assert.match(await auto.getAttribute('title'), /\(N\)/);
  await page.locator('#stage').focus();
  await page.keyboard.press('n');
  assert.equal(await auto.getAttribute('aria-pressed'), 'true');
  assert.equal(await page.evaluate(() => window.app.animator.autoKey), true);
  await page.keyboard.press('n');
  assert.equal(await page.evaluate(() => window.app.animator.autoKey), false);
  await page.keyboard.press('?');
  const help = page.locator('dialog[open]');
  await help.waitFor();
  const text = await help.textContent();
  assert.match(text, /Auto-key on \/ off/);
  assert.match(text, /Alt \+ Left/);
  assert.match(text, /Ctrl \+ A \(timeline\)/);
  await page.keyboard.press('Escape');
  assert.deepEqual(page.errors, []);
});

/** Tab from the first header control until focus leaves the timeline: the names of what took focus. */
async function tabThrough(page) {
  await page.getByRole('button', { name: 'Go to start' }).focus();
  const seen = [];
  for (let i = 0; i < 120; i++) {
    const f = await page.evaluate(() => {
      const a = document.activeElement;
      if (!a.closest('#timeline')) return null;
      const labelled = a.getAttribute('aria-label') || (a.labels?.[0]?.textContent ?? '').trim() || (a.getAttribute('aria-labelledby') ? document.getElementById(a.getAttribute('aria-labelledby'))?.textContent : '') || a.textContent.trim();
      // What a person sees there: the element itself (or inside it) is on top at its centre.
      const r = a.getBoundingClientRect();
      const top = document.elementFromPoint(r.left + r.width / 2, r.top + Math.min(r.height / 2, 8));
      return { name: (labelled || '').trim(), tag: a.tagName, visible: r.width > 0 && !!top && (a === top || a.contains(top)), id: a.dataset.tabid ||= String(Math.random()) };
    });
    if (!f) break;
    seen.push(f);
    await page.keyboard.press('Tab');
  }
  return seen;
}

test('every timeline control is reached by Tab, has a name and is visible where it takes focus (graph off and on)', async () => {
  const page = await openAnim({ viewport: { width: 1400, height: 900 } });
  // A track row and a key selected: Track type and Easing are enabled.
  await page.locator('#timeline .tl-label', { hasText: 'Rotation' }).click();
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('ArrowRight');
  for (const graph of [false, true]) {
    if (graph) await page.getByRole('button', { name: 'Graph', exact: true }).click();
    if (graph) await page.locator('#timeline .graph').waitFor();
    const seen = await tabThrough(page);
    const names = seen.map((s) => s.name);
    for (const s of seen) {
      assert.ok(s.name.length > 1, `a ${s.tag} without a name (graph ${graph})`);
      assert.ok(s.visible, `"${s.name}" takes focus where it cannot be seen (graph ${graph})`);
    }
    for (const want of ['Go to start', 'Previous key', 'Previous frame', 'Play', 'Next frame', 'Next key', 'Go to end', 'Loop', 'Playback speed',
      'Add key', 'Auto-key', 'Onion skin', 'Duration', 'Frames per second', 'Track type', 'Easing', 'Graph']) {
      assert.ok(names.includes(want), `Tab reaches "${want}" (graph ${graph}): ${names.join(' | ')}`);
    }
    if (!graph) for (const want of ['Time', 'Rotation track of Arm']) assert.ok(names.includes(want), `Tab reaches "${want}"`);
    if (!graph) assert.ok(names.some((n) => n.startsWith('Keys:')), 'Tab reaches the key lanes');
    if (graph) for (const want of ['Frame all', 'Normalize']) assert.ok(names.includes(want), `Tab reaches "${want}" in the graph: ${names.join(' | ')}`);
    // Every enabled control of the timeline that can be seen was reached.
    const all = await page.evaluate(() => [...document.querySelectorAll('#timeline button, #timeline input, #timeline select, #timeline [tabindex="0"]')]
      .filter((el) => !el.disabled && !el.closest('[inert], [hidden]') && el.getClientRects().length && getComputedStyle(el).visibility !== 'hidden' && el.tabIndex >= 0)
      .map((el) => el.dataset.tabid ?? `${el.tagName} ${el.getAttribute('aria-label') ?? el.textContent.trim()}`));
    const reached = new Set(seen.map((s) => s.id));
    assert.deepEqual(all.filter((id) => !reached.has(id)), [], `controls Tab never reached (graph ${graph})`);
  }
  assert.deepEqual(page.errors, []);
});

/** RGBA of the key lanes' canvas at page point (x, y). */
const lanePixel = (page, x, y) => page.evaluate(([px, py]) => {
  const c = document.querySelector('#timeline .tl-lanes-canvas');
  const r = c.getBoundingClientRect(), d = c.width / r.width;
  return [...c.getContext('2d').getImageData(Math.round((px - r.left) * d), Math.round((py - r.top) * d), 1, 1).data];
}, [x, y]);
/** Page x of time t (past the end too): the Time slider spans [0, duration], thumb 12 px. */
const timeX = (page, t) => page.evaluate((time) => {
  const r = document.querySelector('#timeline .tl-slider').getBoundingClientRect();
  return r.left + 6 + (time / window.app.animator.duration) * (r.width - 12);
}, t);
async function rowY(page, name) {
  const box = await page.locator('#timeline .tl-name').filter({ has: page.getByRole('button', { name, exact: true }) }).boundingBox();
  return box.y + box.height / 2;
}
const isBlue = ([r, g, b]) => b > 180 && r < 90 && g < 140; // the selected key's #2563eb
const isGrey = ([r, g, b]) => Math.abs(r - g) < 20 && Math.abs(g - b) < 25 && r < 140; // a key's #6b7280, the end line's #64748b

test('keys pasted past the end are drawn past the end marker and said; a shorter duration says how many keys lie past it', async () => {
  const page = await openAnim({ viewport: { width: 1400, height: 900 } });
  // Copy Rotation's keys at 0.5 s and 2 s, paste at 3.5 s: the second lands at 5 s, past the end (4 s).
  await page.locator('#timeline .tl-label', { hasText: 'Rotation' }).click();
  const y = await rowY(page, 'Rotation track of Arm');
  await page.mouse.click(await timeX(page, 0.5), y);
  await page.keyboard.down('Shift');
  await page.mouse.click(await timeX(page, 2), y);
  await page.keyboard.up('Shift');
  assert.deepEqual(await keySelection(page), ['t2#1', 't2#2']);
  await page.keyboard.press('Control+C');
  await page.evaluate(() => window.app.setTime(3.5));
  await page.keyboard.press('Control+V');
  await toast(page, 'Pasted 2 keys at 3.50 s; 1 lies past the end (4 s).');
  assert.deepEqual(times(await getDoc(page), 't2'), [0, 0.5, 2, 3, 3.5, 5]);
  await frames(page, 3);
  // The key at 5 s is in view, selected (blue), past the end line at 4 s.
  const x5 = await timeX(page, 5), x4 = await timeX(page, 4);
  const lanes = await page.locator('#timeline .tl-lanes').boundingBox();
  assert.ok(x5 < lanes.x + lanes.width - 6, `the key past the end is inside the lanes (${x5} < ${lanes.x + lanes.width})`);
  assert.ok(isBlue(await lanePixel(page, x5, y)), `the pasted key at 5 s is drawn: ${await lanePixel(page, x5, y)}`);
  assert.ok(isGrey(await lanePixel(page, x4, y - 9)), `the end marker at 4 s: ${await lanePixel(page, x4, y - 9)}`);
  // The region past the end is shaded: darker than the same row before the end.
  // (The lanes' canvas is transparent over the panel: its pixels are composited over white.)
  const light = ([r, g, b, a]) => [r, g, b].reduce((sum, c) => sum + (c * a) / 255 + 255 * (1 - a / 255), 0);
  const inside = await lanePixel(page, await timeX(page, 3.75), y - 9), past = await lanePixel(page, await timeX(page, 4.5), y - 9);
  assert.ok(light(past) < light(inside) - 10, `past the end is shaded (${past} vs ${inside})`);
  // Keyboard: Right from the last key inside goes on to the one past the end.
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('ArrowLeft');
  assert.deepEqual(await keySelection(page), ['t2#3']);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await keySelection(page), ['t2#5']);
  assert.equal(await time(page), 4, 'the playhead stops at the end');

  // Duration 2.5 s: the keys at 3, 3.5 and 5 s lie past it, and the message says so.
  const duration = page.getByRole('textbox', { name: 'Duration' });
  await duration.click();
  await duration.fill('2.5');
  await page.keyboard.press('Enter');
  await toast(page, '3 keys now lie past the end (2.5 s)');
  assert.equal((await getDoc(page)).animation.duration, 2.5);
  await frames(page, 3);
  const x3 = await timeX(page, 3), x25 = await timeX(page, 2.5);
  const grey = await lanePixel(page, x3, y);
  assert.ok(isGrey(grey) || isBlue(grey), `the key at 3 s, past the new end, is still drawn: ${grey}`);
  assert.ok(isGrey(await lanePixel(page, x25, y - 9)), 'the end marker moved to 2.5 s');
  const x5b = await timeX(page, 5);
  assert.ok(x5b < lanes.x + lanes.width - 6, 'the lanes still reach the last key');
  assert.deepEqual(page.errors, []);
});
