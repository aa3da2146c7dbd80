// The class's homework as a student does it (issue 15, "Tests and checks"), from an empty document
// with the real mouse and keyboard only: New; draw a fish (a closed body, a tail, an eye) with the
// Add point tool; Ctrl+A, Ctrl+G makes one node of all three; key position, rotation and scale at
// 0 s (Shift+K) and change them at 2 s in the node fields, so the node moves, turns and grows; draw
// a path and Follow path, Orient to path; Ease in on the progress; Loop; play and scrub; Export JSON
// and import it back; Export Lottie. window.app is only read (document, pose, time, pixels). The
// expected pose is computed here, independently of the app: the path is a polyline drawn by clicks
// (points at fractions of its length by hand), the easing is CSS ease-in solved by bisection.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { getDoc, clickWorld, dragWorld } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-homework-')); });
after(async () => { await env?.close(); });

// The swim path: three clicks of the Add point tool, so two straight segments of equal length.
const A = [150, 600], B = [550, 450], C = [950, 600];
const SEG = Math.hypot(B[0] - A[0], B[1] - A[1]);
const deg = (v) => (Math.atan2(v[1], v[0]) * 180) / Math.PI;
const UP = deg([B[0] - A[0], B[1] - A[1]]), DOWN = deg([C[0] - B[0], C[1] - B[1]]); // -20.56°, +20.56°
/** The point at fraction f of the path's length and the direction of travel there (degrees). */
function onPath(f) {
  const s = f * 2 * SEG;
  const [p, q, k] = s <= SEG ? [A, B, s / SEG] : [B, C, (s - SEG) / SEG];
  return { point: [p[0] + k * (q[0] - p[0]), p[1] + k * (q[1] - p[1])], angle: s < SEG ? UP : DOWN };
}
/** CSS ease-in, cubic-bezier(0.42, 0, 1, 1), at normalised time x (bisection on the curve's x). */
function easeIn(x) {
  const bx = (s) => 3 * (1 - s) * (1 - s) * s * 0.42 + 3 * (1 - s) * s * s + s * s * s;
  let lo = 0, hi = 1;
  for (let i = 0; i < 200; i++) { const m = (lo + hi) / 2; if (bx(m) < x) lo = m; else hi = m; }
  const s = (lo + hi) / 2;
  return 3 * s * s - 2 * s * s * s;
}

const near = (a, b, tol, what) => assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) <= tol, `${what}: (${a.map((v) => v.toFixed(4))}) vs (${b.map((v) => v.toFixed(4))})`);
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);
const scrubTo = async (page, seconds) => {
  await page.getByRole('slider', { name: 'Time' }).fill(String(seconds));
  await page.waitForFunction((s) => Math.abs(window.app.getTime() - s) < 1e-9, seconds);
};
const field = (page, name) => page.locator('#node-inspector').getByRole('textbox', { name, exact: true });
async function setField(page, name, value) {
  const f = field(page, name);
  await f.fill(String(value));
  await f.press('Enter');
}
const notice = (page, text) => page.locator('#toasts .toast').filter({ hasText: text }).first().waitFor();
const track = (doc, channel) => doc.animation.tracks.find((t) => t.channel === channel);
const keysOf = (doc, channel) => track(doc, channel)?.keys.map((k) => [k.time, k.value]);
/** The node's pivot in the world now, and its pose (rotation, scale). */
const poseNow = (page, pivot) => page.evaluate((p) => {
  const { matrix: m, rotate, scale } = window.app.getPose().n1;
  return { pivot: [m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]], rotate, scale };
}, pivot);
/** Whether the stage shows dark ink (the fish's stroke) within r CSS px of world point p. */
const inkNear = (page, p, r = 3) => page.evaluate(([q, rad]) => {
  const [sx, sy] = window.app.worldToScreen(q);
  const box = document.querySelector('#scene').getBoundingClientRect(), dpr = window.devicePixelRatio;
  const n = Math.round(2 * rad * dpr) + 1;
  const px = window.app.stagePixels(Math.round((sx - box.left - rad) * dpr), Math.round((sy - box.top - rad) * dpr), n, n);
  for (let i = 0; i < px.length; i += 4) if (px[i + 3] > 128 && px[i] + px[i + 1] + px[i + 2] < 300) return true;
  return false;
}, [p, r]);
/** Page x of a time on the timeline's ruler, and page y of a timeline row by its label. */
const timeX = (page, t) => page.evaluate((time) => {
  const r = document.querySelector('#timeline .tl-slider').getBoundingClientRect();
  return r.left + 6 + (time / window.app.getDocument().animation.duration) * (r.width - 12);
}, t);
async function rowY(page, name) {
  const box = await page.locator('#timeline .tl-name').filter({ has: page.getByRole('button', { name, exact: true }) }).boundingBox();
  return box.y + box.height / 2;
}
async function download(page, control) {
  const [dl] = await Promise.all([page.waitForEvent('download'), control.click()]);
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { path, name: dl.suggestedFilename(), text: await readFile(path, 'utf8') };
}

/** Add point clicks (a [point, drag-to] pair pulls a tangent), then a click on the first key closes. */
async function closedShape(page, keys) {
  for (const [p, pull] of keys) {
    if (pull) await dragWorld(page, p, pull);
    else await clickWorld(page, p);
  }
  await clickWorld(page, keys[0][0]);
}

test('homework: draw a fish, make it a node, key it, make it swim along a path with ease and loop, play, export and re-import', async () => {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });

  // New, confirmed: an empty document.
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Discard and start new' }).click();
  await page.waitForFunction(() => window.app.getDocument().curves.length === 0);
  let doc = await getDoc(page);
  assert.deepEqual([doc.scene.nodes, doc.animation.tracks], [[], []], 'nothing left of the welcome drawing');
  const duration = doc.animation.duration;

  // The fish, facing right: a round body (pulled tangents), a triangular tail, an eye.
  await page.getByRole('button', { name: 'Add point', exact: true }).click();
  await closedShape(page, [[[200, 360], [200, 310]], [[320, 300], [380, 300]], [[440, 360], [440, 410]], [[320, 420], [260, 420]]]);
  await closedShape(page, [[[170, 360]], [[100, 310]], [[100, 410]]]);
  await closedShape(page, [[[376, 345], [376, 335]], [[404, 345], [404, 355]]]);
  doc = await getDoc(page);
  assert.deepEqual(doc.curves.map((c) => [c.closed, c.keys.length]), [[true, 4], [true, 3], [true, 2]], 'body, tail and eye, each closed');
  assert.deepEqual(doc.curves[0].keys.map((k) => k.p), [[200, 360], [320, 300], [440, 360], [320, 420]]);
  assert.deepEqual(doc.curves[0].keys[1].out, [380, 300], 'the drag pulled the tangent');

  // Ctrl+A, Ctrl+G: one node of all three, its pivot at their centre.
  await page.getByRole('button', { name: 'Select', exact: true }).click();
  await page.keyboard.press('Control+a');
  assert.deepEqual((await page.evaluate(() => window.app.getSelection())).curves, doc.curves.map((c) => c.id));
  await page.keyboard.press('Control+g');
  await page.waitForFunction(() => window.app.getDocument().scene.nodes.length === 1);
  doc = await getDoc(page);
  const node = doc.scene.nodes[0];
  assert.equal(node.id, 'n1');
  assert.deepEqual(node.shape.curves, doc.curves.map((c) => c.id), 'every curve in the one node');
  assert.deepEqual(node.pivot, [270, 360], 'pivot at the centre of the fish (x 100..440, y 300..420)');
  const pivot = node.pivot;

  // At 0 s, Shift+K keys every channel; at 2 s the node fields change position, rotation, scale:
  // an animated channel edited away from its keys gets a key at the playhead.
  await page.keyboard.press('Shift+K');
  await scrubTo(page, 2);
  await setField(page, 'Position x', 300);
  await setField(page, 'Rotation', 30);
  await setField(page, 'Scale x', 1.5);
  await setField(page, 'Scale y', 1.5);
  doc = await getDoc(page);
  assert.deepEqual(keysOf(doc, 'translate.x'), [[0, 0], [2, 300]]);
  assert.deepEqual(keysOf(doc, 'rotate'), [[0, 0], [2, 30]]);
  assert.deepEqual(keysOf(doc, 'scale.x'), [[0, 1], [2, 1.5]]);
  assert.deepEqual(keysOf(doc, 'scale.y'), [[0, 1], [2, 1.5]]);
  // Keyed with the default ease in-out: flat handles a third of the way (as After Effects' Easy
  // Ease), so in time the value follows 3s² - 2s³, s = t / 2 (used for the rotation below).
  const [r0, r1] = track(doc, 'rotate').keys;
  near(r0.out, [2 / 3, 0], 1e-12, 'the 0 s key\'s out handle');
  near(r1.in, [4 / 3, 30], 1e-12, 'the 2 s key\'s in handle');
  // It moves, turns and grows: at 2 s as keyed, halfway at 1 s (the default ease is symmetric).
  let pose = await poseNow(page, pivot);
  near(pose.pivot, [570, 360], 1e-9, 'pivot at 2 s');
  close(pose.rotate, 30, 1e-12, 'rotation at 2 s');
  near(pose.scale, [1.5, 1.5], 1e-12, 'scale at 2 s');
  const nose = (p) => { // the body's key (440, 360) through the node's matrix at pose p (pivot fixed)
    const r = (p.rotate * Math.PI) / 180, dx = (440 - pivot[0]) * p.scale[0], dy = (360 - pivot[1]) * p.scale[1];
    return [p.pivot[0] + dx * Math.cos(r) - dy * Math.sin(r), p.pivot[1] + dx * Math.sin(r) + dy * Math.cos(r)];
  };
  assert.equal(await inkNear(page, nose(pose)), true, 'the canvas draws the nose where the pose puts it at 2 s');
  assert.equal(await inkNear(page, [440, 360]), false, 'and no longer where it was drawn');
  await scrubTo(page, 1);
  pose = await poseNow(page, pivot);
  near(pose.pivot, [420, 360], 1e-9, 'pivot at 1 s');
  close(pose.rotate, 15, 1e-9, 'rotation at 1 s');
  near(pose.scale, [1.25, 1.25], 1e-9, 'scale at 1 s');

  // The swim path: a curve of its own, not in the node.
  await page.getByRole('button', { name: 'Add point', exact: true }).click();
  for (const p of [A, B, C]) await clickWorld(page, p);
  await page.keyboard.press('Enter');
  doc = await getDoc(page);
  const road = doc.curves[3];
  assert.deepEqual(road.keys.map((k) => k.p), [A, B, C]);
  assert.deepEqual(doc.scene.nodes[0].shape.curves, node.shape.curves, 'the path is not in the fish');

  // Select the fish (its row in the Nodes list), Follow path, click the path.
  await page.getByRole('list', { name: 'Nodes' }).getByRole('listitem', { name: 'Node 1', exact: true }).getByRole('button', { name: 'Node 1', exact: true }).click();
  await page.getByRole('button', { name: 'Follow path', exact: true }).click();
  await clickWorld(page, [(B[0] + C[0]) / 2, (B[1] + C[1]) / 2]);
  await notice(page, `"Node 1" follows "${road.name}" from 0 s to ${duration} s at constant speed`);
  doc = await getDoc(page);
  const path = track(doc, 'path');
  assert.deepEqual([path.node, path.curve, path.type, path.keys.map((k) => [k.time, k.value])], ['n1', road.id, 'linear', [[0, 0], [duration, 1]]]);
  // Start and end of the path at the animation's start and end; halfway in time, halfway along.
  await scrubTo(page, 0);
  near((await poseNow(page, pivot)).pivot, A, 1e-9, 'on the path\'s start at 0 s');
  await scrubTo(page, duration / 2);
  near((await poseNow(page, pivot)).pivot, B, 1e-6, 'at its middle key halfway');
  await scrubTo(page, duration);
  pose = await poseNow(page, pivot);
  near(pose.pivot, C, 1e-9, 'on the path\'s end at the end');
  close(pose.rotate, 30, 1e-12, 'the keyed turn still applies');

  // Orient to path: rotation = keyed rotation + the direction of travel.
  await page.getByRole('checkbox', { name: 'Orient to path' }).check();
  assert.equal(track(await getDoc(page), 'path').orient, true);
  close((await poseNow(page, pivot)).rotate, 30 + DOWN, 1e-6, 'at the end: 30° keyed + the last segment\'s direction');
  await scrubTo(page, 0);
  close((await poseNow(page, pivot)).rotate, UP, 1e-6, 'at 0 s: the first segment\'s direction');
  await scrubTo(page, 1);
  close((await poseNow(page, pivot)).rotate, 15 + UP, 1e-6, 'at 1 s: 15° keyed + the first segment\'s direction');
  assert.equal(await inkNear(page, nose(await poseNow(page, pivot))), true, 'the canvas draws the nose on the turned, moved fish');

  // Ease in on the progress: select the path's row and its first key in the lane, Easing.
  // Its row is the timeline's last, below the visible rows at 1400 x 900: scroll the timeline with
  // the wheel, as a person would, then click the row's name and its key at 0 s in the lane.
  const pathRow = page.getByRole('button', { name: 'Path track of Node 1', exact: true });
  const timeline = await page.locator('#timeline .tl-scroll').boundingBox();
  await page.mouse.move(timeline.x + 60, timeline.y + 30);
  await page.mouse.wheel(0, 400);
  await page.waitForFunction(() => {
    const row = document.querySelector('[aria-label="Path track of Node 1"]').getBoundingClientRect();
    return row.bottom <= document.querySelector('#timeline .tl-scroll').getBoundingClientRect().bottom;
  });
  await pathRow.click();
  await page.mouse.click(await timeX(page, 0), await rowY(page, 'Path track of Node 1'));
  const pathId = track(await getDoc(page), 'path').id;
  assert.deepEqual(await page.evaluate(() => window.app.animator.keySelection), [{ trackId: pathId, index: 0 }], 'the click on the key selects it (in the scrolled timeline)');
  const easing = page.getByRole('combobox', { name: 'Easing' });
  await easing.selectOption({ label: 'Ease in' });
  doc = await getDoc(page);
  assert.equal(track(doc, 'path').type, 'bezier');
  const expected = (t) => {
    const local = t % duration;
    const { point, angle } = onPath(easeIn(local / duration));
    const s = Math.min(t, 2) / 2, k = 3 * s * s - 2 * s * s * s; // rotation keyed 0 -> 30 over 0-2 s, held after
    return { point, rotate: 30 * k + angle };
  };
  for (const t of [0.5, 1, 2.5, 3.7]) {
    await scrubTo(page, t);
    pose = await poseNow(page, pivot);
    near(pose.pivot, expected(t).point, 1e-6, `eased in, pivot at ${t} s`);
    close(pose.rotate, expected(t).rotate, 1e-6, `eased in, rotation at ${t} s`);
  }
  await scrubTo(page, 1);
  assert.ok((await poseNow(page, pivot)).pivot[0] < onPath(1 / duration).point[0] - 10, 'easing in: behind the constant-speed place at 1 s');
  await scrubTo(page, duration);
  near((await poseNow(page, pivot)).pivot, C, 1e-9, 'eased in, still on the path\'s end at the end');

  // Loop the swim, and make the animation twice as long: the second lap repeats the first.
  const extrapolation = page.getByRole('combobox', { name: 'Extrapolation' });
  await extrapolation.selectOption({ label: 'Loop' });
  await page.waitForFunction(() => window.app.getDocument().animation.tracks.find((t) => t.channel === 'path').extrapolate === 'loop');
  const durationField = page.getByRole('textbox', { name: 'Duration' });
  await durationField.fill(String(2 * duration));
  await durationField.press('Enter');
  await page.waitForFunction((d) => window.app.getDocument().animation.duration === d, 2 * duration);
  for (const t of [duration + 0.5, duration + 2.5, duration + 3.7]) {
    await scrubTo(page, t);
    pose = await poseNow(page, pivot);
    const e = expected(t);
    near(pose.pivot, e.point, 1e-6, `second lap, pivot at ${t} s`);
    close(pose.rotate, e.rotate, 1e-6, `second lap, rotation at ${t} s`);
    near(pose.scale, [1.5, 1.5], 1e-12, `second lap, scale held at ${t} s`);
  }

  // Play from the start with the Play button, pause: wherever the clock stopped, the same holds.
  await page.getByRole('button', { name: 'Go to start' }).click();
  await page.waitForFunction(() => window.app.getTime() === 0);
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.waitForFunction(() => window.app.getTime() > 1.5);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  const played = await page.evaluate(() => window.app.getTime());
  pose = await poseNow(page, pivot);
  near(pose.pivot, expected(played).point, 1e-6, `played to ${played} s`);
  close(pose.rotate, expected(played).rotate, 1e-6, `played to ${played} s, rotation`);

  // Export JSON: the file is the document; New, Import it: the same animation comes back.
  const saved = await getDoc(page);
  const json = await download(page, page.getByRole('button', { name: 'Export JSON', exact: true }));
  assert.deepEqual(JSON.parse(json.text), saved, 'the downloaded JSON is the document');
  await page.getByRole('button', { name: 'New', exact: true }).click();
  const discard = page.getByRole('button', { name: 'Discard and start new' });
  await discard.click();
  await page.waitForFunction(() => window.app.getDocument().curves.length === 0);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(json.path);
  await page.waitForFunction(() => window.app.getDocument().curves.length === 4);
  const back = await getDoc(page);
  assert.deepEqual({ ...back, name: undefined }, { ...saved, name: undefined }, 'the same document (named after its file)');
  await scrubTo(page, duration + 2.5);
  near((await poseNow(page, pivot)).pivot, expected(duration + 2.5).point, 1e-6, 're-imported, it swims the same');

  // Export Lottie: a layer for the fish with its three shapes, and keyframes that hold the swim.
  await page.getByRole('button', { name: 'Export animation' }).click();
  const lottie = JSON.parse((await download(page, page.getByRole('menuitem', { name: 'Export Lottie' }))).text);
  const fps = back.animation.fps;
  assert.deepEqual([lottie.fr, lottie.ip, lottie.op], [fps, 0, 2 * duration * fps]);
  const fish = lottie.layers.find((l) => l.nm === 'Node 1');
  assert.ok(fish, `a layer for the fish among ${lottie.layers.map((l) => l.nm)}`);
  const paths = [];
  (function walk(items) { for (const it of items ?? []) { if (it.ty === 'sh') paths.push(it.nm); walk(it.it); } })(fish.shapes);
  assert.deepEqual(paths.sort(), back.curves.slice(0, 3).map((c) => c.name).sort(), 'body, tail and eye; not the path');
  assert.deepEqual(fish.ks.a.k.slice(0, 2), pivot, 'anchor at the pivot');
  // Lottie has no path tracks: position (and orient's rotation) are baked one keyframe a frame.
  const at = (prop, frame) => { const kf = prop.k.find((k) => Math.abs(k.t - frame) < 1e-9); assert.ok(kf, `a keyframe at frame ${frame}`); return kf.s; };
  for (const f of [0, 75, 261]) {
    const e = expected(f / fps);
    near([at(fish.ks.p.x, f)[0], at(fish.ks.p.y, f)[0]], e.point, 1e-6, `Lottie position at frame ${f}`);
    close(at(fish.ks.r, f)[0], e.rotate, 1e-6, `Lottie rotation at frame ${f}`);
  }
  const scaleKeys = fish.ks.s.k;
  assert.deepEqual([scaleKeys[0].s.slice(0, 2), scaleKeys.find((k) => k.t === 2 * fps).s.slice(0, 2)], [[100, 100], [150, 150]], 'scale keyframes 100% at 0 s, 150% at 2 s');
  assert.deepEqual(page.errors, []);
});
