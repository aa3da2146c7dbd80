// The timeline with the real mouse and keyboard: playback by button and Space, the Time slider,
// key selection, dragging keys in whole frames, box selection and Delete, copy and paste at the
// playhead, undo, Loop, track type, easing presets, frame stepping, duration and fps fields.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const square = (id, name, x, y, s, fill) => ({
  id, name, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: '#1f2937', fill, width: 2 },
});

/** Nodes Body > Arm and Ball; tracks on each, duration 4 s at 30 fps. */
function animDoc() {
  return {
    format: 'spline-studio', version: 2,
    curves: [square('c1', 'Body', -100, -50, 100, '#bfdbfe'), square('c2', 'Arm', 10, -40, 60, '#fde68a'), square('c3', 'Ball', 150, 0, 50, '#fca5a5')],
    scene: {
      nodes: [
        { id: 'n1', name: 'Body', shape: { curves: ['c1'] }, pivot: [-50, 0] },
        { id: 'n2', name: 'Arm', parent: 'n1', shape: { curves: ['c2'] }, pivot: [10, -10] },
        { id: 'n3', name: 'Ball', shape: { curves: ['c3'] }, pivot: [175, 25] },
      ],
    },
    animation: {
      duration: 4, fps: 30, loop: true,
      tracks: [
        { id: 't1', node: 'n1', channel: 'translate.x', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 1, value: 100 }, { time: 2, value: 0 }] },
        { id: 't2', node: 'n2', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 0.5, value: 45 }, { time: 2, value: -30 }, { time: 3, value: 0 }] },
        { id: 't3', node: 'n2', channel: 'scale.x', type: 'linear', keys: [{ time: 1, value: 1 }, { time: 2, value: 1.5 }] },
        { id: 't4', node: 'n3', channel: 'translate.y', type: 'hermite', keys: [{ time: 0, value: 0 }, { time: 1.5, value: -120 }, { time: 3, value: 0 }] },
      ],
    },
  };
}

/** A page with the animation loaded, node Arm selected (its tracks open) and the playhead at 0. */
async function openAnim(options) {
  const page = await env.open('', options);
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.selectNode('n2'); window.app.setTime(0); }, animDoc());
  await page.locator('#timeline .tl-name.track').first().waitFor();
  await nextFrame(page);
  return page;
}
const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** Page x of time t on the timeline: the Time slider spans [0, duration] of the ruler, thumb 12 px. */
const timeX = (page, t) => page.evaluate((time) => {
  const r = document.querySelector('#timeline .tl-slider').getBoundingClientRect();
  return r.left + 6 + (time / window.app.animator.duration) * (r.width - 12);
}, t);
/** Page y of the middle of a timeline row, found by its label. */
async function rowY(page, name) {
  const box = await page.locator('#timeline .tl-name').filter({ has: page.getByRole('button', { name, exact: true }) }).boundingBox();
  return box.y + box.height / 2;
}
const track = (doc, id) => doc.animation.tracks.find((t) => t.id === id);
const times = (doc, id) => track(doc, id)?.keys.map((k) => k.time);
const keySelection = (page) => page.evaluate(() => window.app.animator.keySelection.map((r) => `${r.trackId}#${r.index}`).sort());
const onFrame = (t, fps = 30) => Math.abs(t * fps - Math.round(t * fps)) < 1e-6;

test('Play and Pause by button and by Space; the time advances while playing', async () => {
  const page = await openAnim();
  // Count redraws of the key lanes: playback moves only the playhead.
  await page.evaluate(() => {
    window.lanesDraws = 0;
    const ctx = document.querySelector('#timeline .tl-lanes-canvas').getContext('2d');
    const clear = ctx.clearRect;
    ctx.clearRect = function (...args) { window.lanesDraws++; return clear.apply(this, args); };
  });
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.waitForFunction(() => window.app.isPlaying() && window.app.getTime() > 0.3);
  // The playhead moves on: a frame 0.2 s later within the same lap has it further right. Looked
  // at in the page frame by frame (the 4 s animation loops: two reads from here could straddle
  // the loop on a loaded machine and see it go back to the start).
  await page.waitForFunction(() => {
    const x = document.querySelector('#timeline .tl-playhead').getBoundingClientRect().x, t = window.app.getTime();
    const first = window.__playhead0;
    if (!first || t < first.t) { window.__playhead0 = { x, t }; return false; } // first look, or a new lap
    return t > first.t + 0.2 && x > first.x;
  }).catch(() => assert.fail('the playhead moves'));
  assert.equal(await page.evaluate(() => window.lanesDraws), 0, 'the lanes were not redrawn during playback');
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  const t = await page.evaluate(() => window.app.getTime());
  assert.ok(t > 0.1 && onFrame(t), `paused on a frame after 0 (${t})`);
  assert.equal(await page.getByRole('button', { name: 'Play', exact: true }).count(), 1, 'the button is named Play again');

  // Space with the key lanes focused plays and pauses (once per tap, not twice).
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.app.isPlaying());
  await page.waitForFunction((t0) => Math.abs(window.app.getTime() - t0) > 0.05, t); // on, or looped past the end
  await page.keyboard.press('Space');
  await page.waitForFunction(() => !window.app.isPlaying());
  // Space on the focused Play button presses the button only: playback toggles once.
  await page.getByRole('button', { name: 'Play', exact: true }).focus();
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.app.isPlaying());
  await page.getByRole('button', { name: 'Pause', exact: true }).press('Enter');
  await page.waitForFunction(() => !window.app.isPlaying());
  assert.deepEqual(page.errors, []);
});

test('dragging the Time slider scrubs onto frames; the readout shows seconds and frame', async () => {
  const page = await openAnim();
  const slider = page.getByRole('slider', { name: 'Time' });
  assert.equal(await slider.getAttribute('max'), '4');
  const x0 = await timeX(page, 0), box = await slider.boundingBox();
  const y = box.y + 8;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (const t of [0.4, 0.9, 1.37]) await page.mouse.move(await timeX(page, t), y, { steps: 3 });
  await page.mouse.up();
  const t = await page.evaluate(() => window.app.getTime());
  assert.ok(onFrame(t), `lands on a frame: ${t}`);
  assert.ok(Math.abs(t - 1.37) <= 1 / 30 + 1e-9, `near where the mouse let go: ${t}`);
  const frame = Math.round(t * 30);
  assert.equal(await page.locator('#timeline .tl-time').textContent(), `${t.toFixed(2)} s · frame ${frame}`);
  // The playhead line stands where the slider's thumb is.
  const line = await page.locator('#timeline .tl-playhead').boundingBox();
  assert.ok(Math.abs(line.x - (await timeX(page, t))) <= 1.5, 'playhead under the thumb');
  // Clicking on the ruler moves the playhead there.
  await page.mouse.click(await timeX(page, 3), y);
  assert.equal(await page.evaluate(() => window.app.getTime()), 3);
});

test('click a key, drag it by whole frames in one undo step; Esc cancels a drag', async () => {
  const page = await openAnim();
  const y = await rowY(page, 'Rotation track of Arm');
  const x = await timeX(page, 0.5);
  await page.mouse.click(x, y);
  assert.deepEqual(await keySelection(page), ['t2#1']);
  // Drag it about 0.37 s later: it lands on a frame.
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 20, y, { steps: 4 });
  await page.mouse.move(await timeX(page, 0.87), y, { steps: 4 });
  await page.mouse.up();
  let doc = await getDoc(page);
  const moved = times(doc, 't2')[1];
  assert.ok(onFrame(moved) && Math.abs(moved - 0.87) <= 1 / 30 + 1e-9, `moved onto a frame near 0.87: ${moved}`);
  assert.deepEqual(times(doc, 't2').filter((_, i) => i !== 1), [0, 2, 3], 'the other keys stay');
  assert.deepEqual(await keySelection(page), ['t2#1'], 'the moved key stays selected');
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Move keys');

  // Esc in the middle of a drag puts the key back.
  const x1 = await timeX(page, moved);
  await page.mouse.move(x1, y);
  await page.mouse.down();
  await page.mouse.move(x1 + 60, y, { steps: 5 });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  doc = await getDoc(page);
  assert.equal(times(doc, 't2')[1], moved, 'Esc cancelled the drag');

  // Ctrl+Z undoes the move.
  await page.keyboard.press('Control+z');
  doc = await getDoc(page);
  assert.deepEqual(times(doc, 't2'), [0, 0.5, 2, 3]);

  // Double-click a key: the playhead jumps to it.
  await page.mouse.dblclick(await timeX(page, 2), y);
  assert.equal(await page.evaluate(() => window.app.getTime()), 2);
  assert.deepEqual(page.errors, []);
});

test('Shift-click toggles keys; a node row diamond holds the keys of its tracks; box-select and Delete', async () => {
  const page = await openAnim();
  const yRot = await rowY(page, 'Rotation track of Arm'), yScale = await rowY(page, 'Scale x track of Arm');
  await page.mouse.click(await timeX(page, 0), yRot);
  await page.keyboard.down('Shift');
  await page.mouse.click(await timeX(page, 3), yRot);
  await page.keyboard.up('Shift');
  assert.deepEqual(await keySelection(page), ['t2#0', 't2#3']);
  await page.keyboard.down('Control');
  await page.mouse.click(await timeX(page, 0), yRot);
  await page.keyboard.up('Control');
  assert.deepEqual(await keySelection(page), ['t2#3'], 'Ctrl-click took the key out again');

  // The Arm row's diamond at 2 s holds rotation key 2 and scale key 1.
  await page.mouse.click(await timeX(page, 2), await rowY(page, 'Arm'));
  assert.deepEqual(await keySelection(page), ['t2#2', 't3#1']);

  // Box over the rotation and scale rows from 0.75 s to 2.5 s: rotation 2 s, scale 1 s and 2 s.
  await page.mouse.move(await timeX(page, 0.75), yRot - 9);
  await page.mouse.down();
  await page.mouse.move(await timeX(page, 1.5), yScale, { steps: 4 });
  await page.mouse.move(await timeX(page, 2.5), yScale + 9, { steps: 4 });
  await page.mouse.up();
  assert.deepEqual(await keySelection(page), ['t2#2', 't3#0', 't3#1']);
  await page.keyboard.press('Delete');
  const doc = await getDoc(page);
  assert.deepEqual(times(doc, 't2'), [0, 0.5, 3]);
  assert.equal(track(doc, 't3'), undefined, 'the scale track lost all its keys');
  assert.equal(doc.curves[1].keys.length, 4, 'Delete in the timeline did not touch curve keys');
  await page.keyboard.press('Control+z');
  assert.deepEqual(times(await getDoc(page), 't3'), [1, 2]);
});

test('Ctrl+C and Ctrl+V paste keys at the playhead', async () => {
  const page = await openAnim();
  const yRot = await rowY(page, 'Rotation track of Arm');
  await page.mouse.click(await timeX(page, 0.5), yRot);
  await page.keyboard.press('Control+c');
  await page.evaluate(() => window.app.setTime(1.5));
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('Control+v');
  const doc = await getDoc(page);
  assert.deepEqual(times(doc, 't2'), [0, 0.5, 1.5, 2, 3]);
  assert.equal(track(doc, 't2').keys[2].value, 45, 'the pasted key has the copied value');
  await page.keyboard.press('Control+z');
  assert.deepEqual(times(await getDoc(page), 't2'), [0, 0.5, 2, 3]);
});

test('Ctrl+Left / Right (in the key lanes; plain arrows go between keys there) step frames and Home / End jump, without nudging curves', async () => {
  const page = await openAnim();
  await page.evaluate(() => window.app.select('c2', [0, 1, 2, 3]));
  const before = (await getDoc(page)).curves[1].keys.map((k) => k.p);
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('Control+ArrowRight');
  await page.keyboard.press('PageDown');
  assert.equal(await page.evaluate(() => window.app.getTime()), 2 / 30);
  await page.keyboard.press('Control+ArrowLeft');
  assert.equal(await page.evaluate(() => window.app.getTime()), 1 / 30);
  await page.keyboard.press('End');
  assert.equal(await page.evaluate(() => window.app.getTime()), 4);
  await page.keyboard.press('Home');
  assert.equal(await page.evaluate(() => window.app.getTime()), 0);
  // The same on the focused Time slider.
  await page.getByRole('slider', { name: 'Time' }).focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.evaluate(() => window.app.getTime()), 1 / 30);
  assert.deepEqual((await getDoc(page)).curves[1].keys.map((k) => k.p), before, 'no curve key was nudged');
  // The header's step buttons.
  await page.getByRole('button', { name: 'Next frame' }).click();
  await page.getByRole('button', { name: 'Next frame' }).click();
  assert.equal(await page.evaluate(() => window.app.getTime()), 3 / 30);
  await page.getByRole('button', { name: 'Go to end' }).click();
  assert.equal(await page.evaluate(() => window.app.getTime()), 4);
  await page.getByRole('button', { name: 'Previous frame' }).click();
  assert.equal(await page.evaluate(() => window.app.getTime()), 119 / 30);
  await page.getByRole('button', { name: 'Go to start' }).click();
  assert.equal(await page.evaluate(() => window.app.getTime()), 0);
});

test('Loop, speed, Auto-key and Add key from the header', async () => {
  const page = await openAnim();
  const loop = page.getByRole('button', { name: 'Loop', exact: true });
  assert.equal(await loop.getAttribute('aria-pressed'), 'true');
  await loop.click();
  assert.equal((await getDoc(page)).animation.loop, false);
  assert.equal(await loop.getAttribute('aria-pressed'), 'false');
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).animation.loop, true);
  await page.waitForFunction(() => document.querySelector('#timeline [aria-label="Loop"]').getAttribute('aria-pressed') === 'true');

  await page.getByRole('combobox', { name: 'Playback speed' }).selectOption('0.5');
  assert.equal(await page.evaluate(() => window.app.animator.speed), 0.5);

  const auto = page.getByRole('button', { name: 'Auto-key' });
  await auto.click();
  assert.equal(await auto.getAttribute('aria-pressed'), 'true');
  assert.equal(await page.evaluate(() => window.app.animator.autoKey), true);
  assert.ok(await page.locator('#timeline.recording').count(), 'the timeline shows the record state');
  await auto.click();
  assert.equal(await page.evaluate(() => window.app.animator.autoKey), false);

  await page.evaluate(() => window.app.setTime(2.5));
  await page.getByRole('button', { name: 'Add key' }).click();
  const doc = await getDoc(page);
  assert.ok(times(doc, 't2').includes(2.5), 'Add key keyed the rotation of Arm at the playhead');
});

test('Track type and Easing act on the selected track and keys', async () => {
  const page = await openAnim();
  const type = page.getByRole('combobox', { name: 'Track type' });
  const easing = page.getByRole('combobox', { name: 'Easing' });
  assert.equal(await type.isDisabled(), true, 'no track selected yet');
  await page.getByRole('button', { name: 'Scale x track of Arm' }).click();
  assert.equal(await type.isDisabled(), false);
  assert.equal(await type.inputValue(), 'linear');
  assert.deepEqual(await type.locator('option:not([disabled])').allTextContents(), ['Hermite', 'Bezier', 'Catmull-Rom', 'B-spline', 'Linear', 'Step']);
  await type.selectOption('bspline');
  assert.equal(track(await getDoc(page), 't3').type, 'bspline');
  await page.keyboard.press('Control+z');
  assert.equal(track(await getDoc(page), 't3').type, 'linear');

  // Easing applies to any track's keys: a linear track becomes Bezier first (as Easy Ease does).
  const yScale = await rowY(page, 'Scale x track of Arm');
  await page.mouse.click(await timeX(page, 1), yScale);
  const scaleTrack = (d) => d.animation.tracks.find((t) => t.channel === 'scale.x');
  const wasLinear = scaleTrack(await getDoc(page)).type;
  const lastKey = await page.evaluate(() => { const r = window.app.animator.keySelection[0]; const t = window.app.getDocument().animation.tracks.find((x) => x.id === r.trackId); return r.index === t.keys.length - 1; });
  assert.equal(await easing.isDisabled(), lastKey, 'disabled only for a track\'s last key, which starts no segment');
  if (!lastKey) {
    await easing.selectOption('ease-in-out');
    assert.equal(scaleTrack(await getDoc(page)).type, 'bezier');
    await page.keyboard.press('Control+z');
    assert.equal(scaleTrack(await getDoc(page)).type, wasLinear);
  }
  const yRot = await rowY(page, 'Rotation track of Arm');
  await page.mouse.click(await timeX(page, 0.5), yRot);
  assert.equal(await easing.isDisabled(), false);
  assert.deepEqual(await easing.locator('option:not([disabled])').allTextContents(), ['Linear', 'Ease in', 'Ease out', 'Ease in-out']);
  const before = track(await getDoc(page), 't2').keys;
  await easing.selectOption({ label: 'Ease in' });
  const after = track(await getDoc(page), 't2').keys;
  // CSS ease-in (0.42, 0, 1, 1) on the segment from (0.5, 45) to (2, -30).
  assert.ok(Math.abs(after[1].out[0] - (0.5 + 0.42 * 1.5)) < 1e-9 && Math.abs(after[1].out[1] - 45) < 1e-9, `out handle ${after[1].out}`);
  assert.ok(Math.abs(after[2].in[0] - 2) < 1e-9 && Math.abs(after[2].in[1] + 30) < 1e-9, `in handle ${after[2].in}`);
  assert.notDeepEqual(after[1].out, before[1].out);
  assert.equal(await page.evaluate(() => window.app.undoLabel()), 'Easing: Ease in');
});

test('duration and fps fields: invalid input is refused with a message, valid input is one undo step', async () => {
  const page = await openAnim();
  const duration = page.getByRole('textbox', { name: 'Duration' });
  const fps = page.getByRole('textbox', { name: 'Frames per second' });
  assert.equal(await duration.inputValue(), '4');
  await duration.fill('abc');
  await duration.press('Enter');
  await page.locator('.toast', { hasText: 'is not a number' }).waitFor();
  assert.equal((await getDoc(page)).animation.duration, 4);
  assert.equal(await duration.inputValue(), '4', 'the value is restored');
  await fps.fill('24.5');
  await fps.press('Enter');
  await page.locator('.toast', { hasText: 'whole number' }).waitFor();
  assert.equal((await getDoc(page)).animation.fps, 30);

  // Space types into the field instead of playing.
  await duration.fill('');
  await duration.press('Space');
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  await duration.fill('6');
  await duration.press('Enter');
  assert.equal((await getDoc(page)).animation.duration, 6);
  // The Time slider follows the document on the timeline's next sync: wait for it, not for luck.
  await page.waitForFunction(() => document.querySelector('input[type=range][aria-label="Time"]')?.max === '6')
    .catch(async () => assert.fail(`the Time slider's max is ${await page.getByRole('slider', { name: 'Time' }).getAttribute('max')}, not 6`));
  await fps.fill('24');
  await fps.press('Tab');
  assert.equal((await getDoc(page)).animation.fps, 24);
  await page.locator('#timeline .tl-lanes').focus();
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).animation.fps, 30);
  await page.keyboard.press('Control+z');
  assert.equal((await getDoc(page)).animation.duration, 4);
});

test('without nodes, the timeline says how to start', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  const empty = page.locator('#timeline .tl-empty');
  await empty.waitFor();
  assert.match(await empty.textContent(), /Select curves and press Ctrl\+G \(Make node\) to animate them/);
  await page.evaluate((d) => window.app.loadDocument(d), animDoc());
  await empty.waitFor({ state: 'hidden' });
});
