// Animating along a path from the interface (issue 15, defect 1), with the real mouse and keyboard:
// make a node, press Follow path, click another curve; the node then travels that curve at
// constant speed (its pivot checked at frames against a dense brute-force arc length of the curve,
// computed here), Orient to path turns it to the tangent, Reverse and Remove; picking says why a
// click cannot be used and Esc cancels it; Keep offset keeps the node where it was. The selected
// track's Extrapolation select, and its cycles drawn on the row (pixels). The motion path's
// dot-keys dragged on the canvas (with Esc, undo, and in a turned parent's space); Position to
// path and back.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld, toPage, nextFrame } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const BOX = { id: 'box', name: 'Box', type: 'bezier', closed: true, keys: [[100, 100], [200, 100], [200, 200], [100, 200]].map(corner), style: { stroke: '#1f2937', fill: '#93c5fd', width: 2 } };
const ROAD = {
  id: 'road', name: 'Road', type: 'bezier', closed: false, style: { stroke: '#0f766e', fill: 'none', width: 2 },
  keys: [
    { p: [100, 500], in: [100, 500], out: [300, 300], continuity: 'C0' },
    { p: [600, 400], in: [450, 550], out: [750, 250], continuity: 'C1' },
    { p: [1100, 300], in: [1000, 200], out: [1100, 300], continuity: 'C0' },
  ],
};
const PIVOT = [150, 150];

// The road by brute force: a dense polyline of its cubic segments (40,000 chords each), its
// cumulative length, and the point and direction at a fraction of that length.
const bez = (a, b, c, d, t) => { const s = 1 - t; return [0, 1].map((i) => s * s * s * a[i] + 3 * s * s * t * b[i] + 3 * s * t * t * c[i] + t * t * t * d[i]); };
const dense = (() => {
  const pts = [ROAD.keys[0].p], N = 40000;
  for (let i = 0; i + 1 < ROAD.keys.length; i++) {
    const A = ROAD.keys[i], B = ROAD.keys[i + 1];
    for (let j = 1; j <= N; j++) pts.push(bez(A.p, A.out, B.in, B.p, j / N));
  }
  const run = [0];
  for (let i = 1; i < pts.length; i++) run.push(run[i - 1] + Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]));
  return { pts, run, length: run[run.length - 1] };
})();
function atFraction(f) {
  const s = Math.min(1, Math.max(0, f)) * dense.length, { run, pts } = dense;
  let lo = 0, hi = run.length - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (run[m] <= s) lo = m; else hi = m; }
  const k = run[hi] > run[lo] ? (s - run[lo]) / (run[hi] - run[lo]) : 0;
  const a = pts[Math.max(0, lo - 1)], b = pts[Math.min(pts.length - 1, hi + 1)];
  return { point: [pts[lo][0] + k * (pts[hi][0] - pts[lo][0]), pts[lo][1] + k * (pts[hi][1] - pts[lo][1])], angle: (Math.atan2(b[1] - a[1], b[0] - a[0]) * 180) / Math.PI };
}

const near = (a, b, tol, what) => assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) <= tol, `${what}: (${a.map((v) => v.toFixed(4))}) vs (${b.map((v) => v.toFixed(4))})`);
const pivotAt = (page, id = 'n1', pivot = PIVOT) => page.evaluate(([n, p]) => {
  const m = window.app.getPose()[n].matrix;
  return [m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]];
}, [id, pivot]);
const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
};
const pathTrack = (doc) => doc.animation.tracks.find((t) => t.channel === 'path') ?? null;
const notice = (page, text) => page.locator('#toasts .toast').filter({ hasText: text }).first().waitFor();
const cursor = (page) => page.evaluate(() => document.querySelector('#overlay').style.cursor);
const hoverWorld = async (page, p) => { const [x, y] = await toPage(page, p); await page.mouse.move(x, y); };

/** A page with Box and Road; Box made a node with the real mouse and Ctrl+G. */
async function boxAndRoad(viewport) {
  const page = await env.open('', viewport ? { viewport } : {});
  await page.evaluate(([a, b]) => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [a, b], animation: { duration: 4, fps: 30 } }), [BOX, ROAD]);
  await nextFrame(page);
  await clickWorld(page, [150, 100]); // the box's top edge
  await page.keyboard.press('Control+g');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.length === 1);
  return page;
}

test('Follow path, then a click on another curve: the node travels it at constant speed from the start to the end; one undo step', async () => {
  const page = await boxAndRoad();
  const before = await getDoc(page);
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await notice(page, 'Click the curve for "Node 1" to follow');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'pickCurve.picking');
  assert.equal(await page.getByRole('button', { name: 'Follow path', exact: true }).getAttribute('aria-pressed'), 'true');
  assert.match(await page.getByRole('group', { name: 'Path' }).textContent(), /Click a curve on the canvas for "Node 1" to follow/);
  // Hovering says what a click would do: the road can be used, the node's own curve cannot.
  await hoverWorld(page, [600, 400]);
  await page.waitForFunction(() => document.querySelector('#overlay').style.cursor === 'pointer');
  await hoverWorld(page, [150, 100]);
  await page.waitForFunction(() => document.querySelector('#overlay').style.cursor === 'not-allowed');
  await hoverWorld(page, [800, 700]);
  await page.waitForFunction(() => document.querySelector('#overlay').style.cursor === 'crosshair');
  // Clicks that cannot be used say why and keep picking.
  await clickWorld(page, [150, 100]);
  await notice(page, 'a node cannot follow its own curve');
  await clickWorld(page, [800, 700]);
  await notice(page, 'that was empty space');
  assert.deepEqual(await getDoc(page), before, 'nothing changed yet');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'pickCurve.picking');

  await clickWorld(page, [600, 400]);
  await notice(page, '"Node 1" follows "Road" from 0 s to 4 s at constant speed');
  const doc = await getDoc(page);
  assert.deepEqual(pathTrack(doc), {
    id: pathTrack(doc).id, node: 'n1', channel: 'path', type: 'linear', extrapolate: 'hold', curve: 'road', orient: false, offset: [0, 0],
    keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 4, value: 1, continuity: 'C0' }],
  });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'transform.idle', 'back to the tool before the pick');
  assert.equal(await cursor(page), '');

  // Scrubbed frames: equal times, equal arc lengths (fraction t / 4 of the road's length).
  for (const t of [0, 0.5, 1.2, 2, 2.7, 3.5, 4]) {
    await scrubTo(page, t);
    near(await pivotAt(page), atFraction(t / 4).point, 1e-3, `pivot at ${t} s`);
  }
  // Playing: wherever the clock stops, the same holds.
  await scrubTo(page, 0);
  await page.evaluate(() => window.app.play());
  await page.waitForFunction(() => window.app.getTime() > 1);
  await page.evaluate(() => window.app.pause());
  const t = await page.evaluate(() => window.app.getTime());
  near(await pivotAt(page), atFraction(t / 4).point, 1e-3, `pivot at ${t} s, played`);

  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).animation.tracks, before.animation.tracks, 'one Ctrl+Z takes the path away');
  await page.keyboard.press('Control+Shift+z');
  assert.ok(pathTrack(await getDoc(page)));
  assert.deepEqual(page.errors, []);
});

test('Orient to path turns the node to the tangent; Reverse direction runs it back; Remove path puts it back on its own position', async () => {
  const page = await boxAndRoad();
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await clickWorld(page, [600, 400]);
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.length === 1);
  await page.getByRole('checkbox', { name: 'Orient to path' }).check();
  assert.equal(pathTrack(await getDoc(page)).orient, true);
  for (const t of [0.4, 1.6, 3.1]) {
    await scrubTo(page, t);
    const rotate = await page.evaluate(() => window.app.getPose().n1.rotate);
    assert.ok(Math.abs(rotate - atFraction(t / 4).angle) < 0.05, `rotation ${rotate} vs tangent ${atFraction(t / 4).angle} at ${t} s`);
  }
  await page.getByRole('checkbox', { name: 'Orient to path' }).uncheck();
  assert.equal(pathTrack(await getDoc(page)).orient, false);
  assert.equal(await page.evaluate(() => window.app.getPose().n1.rotate), 0);

  await page.getByRole('button', { name: 'Reverse direction' }).click();
  assert.deepEqual(pathTrack(await getDoc(page)).keys.map((k) => [k.time, k.value]), [[0, 1], [4, 0]]);
  for (const t of [0, 1, 3.1]) {
    await scrubTo(page, t);
    near(await pivotAt(page), atFraction(1 - t / 4).point, 1e-3, `reversed, pivot at ${t} s`);
  }
  await page.keyboard.press('Control+z');
  assert.deepEqual(pathTrack(await getDoc(page)).keys.map((k) => k.value), [0, 1], 'reversing is one undo step');
  await page.keyboard.press('Control+Shift+z');

  await page.getByRole('button', { name: 'Remove path' }).click();
  const doc = await getDoc(page);
  assert.equal(pathTrack(doc), null);
  assert.equal(doc.curves.length, 2, 'the curve stays');
  near(await pivotAt(page), PIVOT, 1e-12, 'back on its own translate');
  assert.equal(await page.getByRole('button', { name: 'Remove path' }).isVisible(), false);
  assert.deepEqual(page.errors, []);
});

test('Esc cancels picking: nothing changes and the tool comes back', async () => {
  const page = await boxAndRoad();
  const before = await getDoc(page);
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await hoverWorld(page, [600, 400]);
  await page.waitForFunction(() => document.querySelector('#overlay').style.cursor === 'pointer');
  await page.keyboard.press('Escape');
  await notice(page, 'Follow path cancelled: nothing changed');
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'transform.idle');
  assert.equal(await page.getByRole('button', { name: 'Follow path', exact: true }).getAttribute('aria-pressed'), 'false');
  // A click on the road now is an ordinary click: no path.
  await clickWorld(page, [600, 400]);
  await nextFrame(page);
  assert.deepEqual((await getDoc(page)).animation, before.animation);
  assert.deepEqual(page.errors, []);
});

test('Keep offset: the node stays where it is and rides a copy of the path moved to start at it', async () => {
  const page = await boxAndRoad();
  await page.getByRole('checkbox', { name: 'Keep offset' }).check();
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await clickWorld(page, [600, 400]);
  await notice(page, 'kept where it is');
  const offset = [PIVOT[0] - 100, PIVOT[1] - 500]; // the pivot minus the road's start
  assert.deepEqual(pathTrack(await getDoc(page)).offset, offset);
  near(await pivotAt(page), PIVOT, 1e-9, 'at 0 s the node has not moved');
  for (const t of [1, 2.5, 4]) {
    await scrubTo(page, t);
    const p = atFraction(t / 4).point;
    near(await pivotAt(page), [p[0] + offset[0], p[1] + offset[1]], 1e-3, `offset pivot at ${t} s`);
  }
  assert.deepEqual(page.errors, []);
});

/** RGBA at time `t` in the middle of timeline row `row` of the key lanes. */
const lanePixel = (page, t, row) => page.evaluate(([time, r]) => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => {
  const canvas = document.querySelector('.tl-lanes-canvas'), box = canvas.getBoundingClientRect();
  const ruler = document.querySelector('.tl-slider').getBoundingClientRect();
  // The slider spans [x(0) - 6, x(duration) + 6] (its thumb is 12 px wide).
  const duration = window.app.getDocument().animation.duration;
  const x = ruler.left + 6 + ((ruler.width - 12) * time) / duration - box.left;
  const dpr = window.devicePixelRatio, y = (r + 0.5) * 22;
  ok([...canvas.getContext('2d').getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data]);
}))), [t, row]);

test('Extrapolation of the selected track: Hold, Loop, Ping-pong, one undo step each; the row draws the repeats faintly past the last key', async () => {
  const page = await boxAndRoad();
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await clickWorld(page, [600, 400]);
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.length === 1);
  // A longer animation: the path's keys (0 s and 4 s) end before it does.
  const duration = page.getByRole('textbox', { name: 'Duration' });
  await duration.fill('12');
  await duration.press('Enter');
  await page.waitForFunction(() => window.app.getDocument().animation.duration === 12);
  const select = page.getByRole('combobox', { name: 'Extrapolation' });
  assert.equal(await select.isDisabled(), true, 'no track selected yet');
  await page.getByRole('button', { name: 'Path track of Node 1' }).click();
  assert.equal(await select.isDisabled(), false);
  assert.equal(await select.inputValue(), 'hold');
  assert.deepEqual(await select.locator('option').allTextContents(), ['Hold', 'Loop', 'Ping-pong']);
  const blank = await lanePixel(page, 8, 1);
  const firstKey = await lanePixel(page, 4, 1);
  assert.notDeepEqual(firstKey, blank, 'the real key at 4 s is drawn');

  await select.selectOption({ label: 'Loop' });
  await page.waitForFunction(() => window.app.getDocument().animation.tracks[0].extrapolate === 'loop');
  const ghost = await lanePixel(page, 8, 1);
  assert.notDeepEqual(ghost, blank, 'a repeat of the key at 8 s');
  // The lanes canvas is transparent over the panel: fainter is less opaque than a key, more than the row.
  assert.ok(ghost[3] < firstKey[3] && ghost[3] > blank[3] + 40, `drawn fainter than a key: ${ghost} between ${firstKey} and ${blank}`);
  // Looping is what plays: at 5 s the node is where it was at 1 s.
  await scrubTo(page, 1);
  const at1 = await pivotAt(page);
  await scrubTo(page, 5);
  near(await pivotAt(page), at1, 1e-9, 'the loop plays');

  await select.selectOption({ label: 'Ping-pong' });
  await page.waitForFunction(() => window.app.getDocument().animation.tracks[0].extrapolate === 'pingpong');
  await scrubTo(page, 7);
  near(await pivotAt(page), at1, 1e-9, 'at 7 s, on the way back, where it was at 1 s');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => window.app.getDocument().animation.tracks[0].extrapolate === 'loop');
  assert.equal(await select.inputValue(), 'loop', 'the select follows the undo');
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => window.app.getDocument().animation.tracks[0].extrapolate === 'hold');
  assert.deepEqual(await lanePixel(page, 8, 1), blank, 'hold draws no repeats');
  assert.deepEqual(page.errors, []);
});

/** Box keyed with the gizmo and Auto-key: at (0 s, where it is) and (2 s, 300 to the right). */
async function keyedBox(page) {
  await page.getByRole('button', { name: 'Auto-key' }).click();
  await scrubTo(page, 0);
  await page.keyboard.press('Shift+K'); // every channel (K alone keys nothing on a node at rest: issue 15.14)
  await scrubTo(page, 2);
  await dragWorld(page, [150, 150], [450, 150]);
  await page.getByRole('button', { name: 'Auto-key' }).click();
  const doc = await getDoc(page);
  const x = doc.animation.tracks.find((t) => t.channel === 'translate.x');
  assert.deepEqual(x.keys.map((k) => [k.time, Math.round(k.value)]), [[0, 0], [2, 300]]);
}

test('dragging a dot-key of the motion path moves that key\'s position: live, Esc cancels, one undo step', async () => {
  const page = await boxAndRoad();
  await keyedBox(page);
  await scrubTo(page, 1); // neither key at the playhead
  const before = await getDoc(page);
  // The dot-key of 2 s sits where the pivot is at 2 s: (450, 150).
  await dragWorld(page, [450, 150], [450, 230], { release: false });
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.find((t) => t.channel === 'translate.y').keys[1].value > 0);
  const live = await page.evaluate(() => window.app.getDocument().animation.tracks.find((t) => t.channel === 'translate.y').keys.map((k) => [k.time, Math.round(k.value)]));
  assert.deepEqual(live, [[0, 0], [2, 80]], 'the preview moves the 2 s key down by 80');
  await page.keyboard.press('Escape');
  await page.mouse.up();
  assert.deepEqual(await getDoc(page), before, 'Esc: as before');

  await dragWorld(page, [450, 150], [420, 230]);
  const doc = await getDoc(page);
  const keys = (ch) => doc.animation.tracks.find((t) => t.channel === ch).keys.map((k) => [k.time, Math.round(k.value)]);
  assert.deepEqual(keys('translate.x'), [[0, 0], [2, 270]]);
  assert.deepEqual(keys('translate.y'), [[0, 0], [2, 80]]);
  assert.equal(await page.evaluate(() => window.app.getTime()), 1, 'the playhead stays');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await getDoc(page)).animation, before.animation, 'one undo step');
  // A click on a dot-key (no drag) takes the playhead to its time.
  await clickWorld(page, [450, 150]);
  await page.waitForFunction(() => window.app.getTime() === 2);
  assert.deepEqual(page.errors, []);
});

test('a dot-key of a child node moves in its parent\'s space (the parent turned 90°)', async () => {
  const page = await env.open();
  const bird = { id: 'bird', name: 'Bird', type: 'bezier', closed: true, keys: [[-10, -10], [10, -10], [10, 10], [-10, 10]].map(corner), style: { stroke: '#111827', fill: '#fca5a5', width: 2 } };
  await page.evaluate(([a, b]) => window.app.loadDocument({
    format: 'spline-studio', version: 2, curves: [a, b],
    scene: { nodes: [
      { id: 'p', name: 'Boat', shape: { curves: ['box'] }, pivot: [150, 150], rotate: 90 },
      { id: 'c', name: 'Bird', parent: 'p', shape: { curves: ['bird'] }, pivot: [0, 0] },
    ] },
    animation: { duration: 2, fps: 30, tracks: [
      { id: 'x', node: 'c', channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 150 }, { time: 2, value: 350 }] },
      { id: 'y', node: 'c', channel: 'translate.y', type: 'linear', keys: [{ time: 0, value: 150 }, { time: 2, value: 150 }] },
    ] },
  }), [BOX, bird]);
  await page.evaluate(() => window.app.selectNode('c'));
  await scrubTo(page, 1);
  // The parent turns 90° about (150, 150): the child's (350, 150) at 2 s is at (150, 350) on screen.
  const start = await page.evaluate(() => { window.app.setTime(2); const m = window.app.getPose().c.matrix; window.app.setTime(1); return [m[4], m[5]]; });
  near(start, [150, 350], 1e-9, 'the dot-key\'s place');
  await scrubTo(page, 1);
  await dragWorld(page, [150, 350], [150, 390]); // 40 down on screen is 40 along the child's +x
  const doc = await getDoc(page);
  const keys = (ch) => doc.animation.tracks.find((t) => t.channel === ch).keys.map((k) => [k.time, Math.round(k.value)]);
  assert.deepEqual(keys('translate.x'), [[0, 150], [2, 390]]);
  assert.deepEqual(keys('translate.y'), [[0, 150], [2, 150]]);
  assert.deepEqual(page.errors, []);
});

test('Position to path makes the motion a curve the node follows, timing kept at the keys; Path to position turns it back', async () => {
  const page = await boxAndRoad();
  await keyedBox(page);
  const at = {};
  for (const t of [0, 1, 2]) { await scrubTo(page, t); at[t] = await pivotAt(page); }
  await page.getByRole('button', { name: 'Position to path' }).click();
  await notice(page, 'now follows "Path of Node 1"');
  let doc = await getDoc(page);
  const path = pathTrack(doc);
  assert.ok(path, 'a path track');
  assert.equal(doc.curves.find((c) => c.id === path.curve).name, 'Path of Node 1');
  assert.equal(doc.animation.tracks.some((t) => t.channel.startsWith('translate')), false, 'the position tracks are replaced');
  assert.deepEqual(path.keys.map((k) => k.time), [0, 2]);
  for (const t of [0, 1, 2]) { await scrubTo(page, t); near(await pivotAt(page), at[t], 0.5, `on the path at ${t} s`); }
  for (const t of [0, 2]) { await scrubTo(page, t); near(await pivotAt(page), at[t], 1e-6, `exactly at key time ${t} s`); }
  await page.keyboard.press('Control+z');
  assert.equal(pathTrack(await getDoc(page)), null, 'one undo step');
  await page.keyboard.press('Control+Shift+z');

  await page.getByRole('button', { name: 'Path to position' }).click();
  await notice(page, 'instead of the path');
  doc = await getDoc(page);
  assert.equal(pathTrack(doc), null);
  assert.ok(doc.animation.tracks.some((t) => t.channel === 'translate.x') && doc.animation.tracks.some((t) => t.channel === 'translate.y'));
  for (const t of [0, 1, 2]) { await scrubTo(page, t); near(await pivotAt(page), at[t], 0.5, `position keys at ${t} s`); }
  // The same commands by name.
  assert.equal(await page.evaluate(() => window.app.run('node.positionToPath')), true);
  assert.ok(pathTrack(await getDoc(page)));
  assert.deepEqual(page.errors, []);
});
