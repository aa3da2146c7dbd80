// The animated examples (examples/make-animations.js): each file is a version 2 document in normal
// form (restore() reads it as the same document of version 3: their Catmull-Rom and B-spline
// tracks are evenly spaced, so they move as before), fits the scene, and its motion reads as
// intended when evaluated with poseAt.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { restore, VERSION } from '../../src/doc/restore.js';
import { poseAt, motionPath, valueAt } from '../../src/anim/index.js';
import { apply } from '../../src/anim/matrix.js';
import { sample, nearest, pointAtLength, length as arcLength } from '../../src/splines/index.js';

const read = (name) => readFileSync(new URL(`../../examples/${name}.json`, import.meta.url), 'utf8');
const NAMES = ['welcome', 'fish', 'ball', 'word'];
const docs = Object.fromEntries(NAMES.map((n) => [n, restore(read(n))]));
const frames = (doc) => Array.from({ length: Math.round(doc.animation.duration * doc.animation.fps) + 1 }, (_, i) => i / doc.animation.fps);
const curveOf = (doc, id) => doc.curves.find((c) => c.id === id);
const trackOf = (doc, node, channel) => doc.animation.tracks.find((t) => t.node === node && t.channel === channel);
const TOL = 1e-6;

/** Box of some curves of a node, in world coordinates, at a pose (samples of the curves). */
function worldBox(doc, pose, nodeId) {
  const node = doc.scene.nodes.find((n) => n.id === nodeId);
  const m = pose[nodeId].matrix;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const id of node.shape.curves) {
    const s = sample(curveOf(doc, id), 400);
    for (let i = 0; i < s.length; i += 2) {
      const [x, y] = apply(m, [s[i], s[i + 1]]);
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
  }
  return { x0, y0, x1, y1 };
}

function boxOfCurve(c) {
  const s = sample(c, 400);
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < s.length; i += 2) {
    x0 = Math.min(x0, s[i]); x1 = Math.max(x1, s[i]); y0 = Math.min(y0, s[i + 1]); y1 = Math.max(y1, s[i + 1]);
  }
  return { x0, y0, x1, y1 };
}

const inScene = (b, doc, slack = 0) => b.x0 >= -slack && b.y0 >= -slack && b.x1 <= doc.scene.width + slack && b.y1 <= doc.scene.height + slack;

test('each example is a version 2 document in normal form, 1280 x 720 (the cat: 800 x 500, its drawing) at 30 fps, 2 to 6 s', () => {
  for (const name of NAMES) {
    const text = read(name), doc = docs[name];
    assert.deepStrictEqual(doc, { ...JSON.parse(text), version: VERSION }, `${name}.json: restore() changes more than its version`);
    assert.equal(JSON.parse(text).version, 2, name);
    const [w, h] = name === 'welcome' ? [800, 500] : [1280, 720];
    assert.equal(doc.scene.width, w, name);
    assert.equal(doc.scene.height, h, name);
    assert.equal(doc.animation.fps, 30, name);
    assert.ok(doc.animation.duration >= 2 && doc.animation.duration <= 6, `${name}: duration ${doc.animation.duration}`);
    assert.ok(doc.scene.nodes.length > 0 && doc.animation.tracks.length > 0, `${name}: animated`);
    assert.match(doc.scene.background, /^#[0-9a-f]{6}$/, name);
  }
});

test('free curves lie inside the scene rectangle', () => {
  for (const name of NAMES) {
    const doc = docs[name];
    const inNode = new Set(doc.scene.nodes.flatMap((n) => n.shape.curves));
    for (const c of doc.curves) {
      if (inNode.has(c.id)) continue;
      assert.ok(inScene(boxOfCurve(c), doc, 1e-9), `${name}: curve ${c.id} leaves the scene`);
    }
  }
});

test('the examples use every track type and every extrapolation between them', () => {
  const types = new Set(), modes = new Set();
  for (const name of NAMES) for (const t of docs[name].animation.tracks) { types.add(t.type); modes.add(t.extrapolate); }
  assert.deepStrictEqual([...types].sort(), ['bezier', 'bspline', 'catmull-rom', 'hermite', 'linear', 'step']);
  assert.deepStrictEqual([...modes].sort(), ['hold', 'loop', 'pingpong']);
});

test('welcome: the drawing is the cat of version 1; only the tail is a node, and it swishes about its base', () => {
  const doc = docs.welcome;
  assert.deepStrictEqual(doc.scene.nodes.map((n) => n.id), ['tail']);
  const tail = doc.scene.nodes[0];
  assert.deepStrictEqual(tail.shape.curves, ['tail']);
  assert.deepStrictEqual([tail.translate, tail.rotate, tail.scale, tail.opacity], [[0, 0], 0, [1, 1], 1]);
  // The tail stays behind the cat: it comes first in the curve list, which is the drawing order.
  const ids = doc.curves.map((c) => c.id);
  assert.ok(ids.indexOf('tail') < ids.indexOf('cat'));
  const swish = trackOf(doc, 'tail', 'rotate');
  assert.equal(swish.type, 'catmull-rom');
  assert.equal(swish.extrapolate, 'loop');
  const angles = frames(doc).map((t) => poseAt(doc, t).tail.rotate);
  assert.ok(Math.max(...angles) - Math.min(...angles) > 10, 'the tail moves');
  // The pivot does not move; the tail stays in the scene and above the ground.
  for (const t of frames(doc)) {
    const p = poseAt(doc, t);
    assert.ok(Math.hypot(...apply(p.tail.matrix, tail.pivot).map((v, i) => v - tail.pivot[i])) < TOL);
    const b = worldBox(doc, p, 'tail');
    assert.ok(inScene(b, doc) && b.y1 < 450, `tail at ${t}: ${JSON.stringify(b)}`);
  }
  // Seamless loop: same angle and same slope at both ends.
  const D = doc.animation.duration, h = 1e-4;
  assert.ok(Math.abs(valueAt(swish, 0) - valueAt(swish, D)) < TOL);
  const slope0 = (valueAt(swish, h) - valueAt(swish, 0)) / h, slope1 = (valueAt(swish, D) - valueAt(swish, D - h)) / h;
  assert.ok(Math.abs(slope0 - slope1) < 1e-2, `slopes ${slope0} and ${slope1}`);
});

test('fish: the body rides a closed path, oriented, once per loop; the tail is a child wagging about its joint', () => {
  const doc = docs.fish, D = doc.animation.duration;
  const swim = trackOf(doc, 'koi', 'path');
  assert.equal(swim.orient, true);
  const path = curveOf(doc, swim.curve);
  assert.equal(path.closed, true);
  const koi = doc.scene.nodes.find((n) => n.id === 'koi'), tail = doc.scene.nodes.find((n) => n.id === 'koi-tail');
  assert.equal(tail.parent, 'koi');
  // The pivot stays on the path, at constant speed (equal arc length per frame).
  const positions = motionPath(doc, 'koi');
  assert.equal(positions.length, frames(doc).length);
  const L = arcLength(path), step = L / (D * doc.animation.fps);
  positions.forEach((p, i) => {
    assert.ok(nearest(path, p).distance < 1e-6, `frame ${i}: ${nearest(path, p).distance} off the path`);
    const q = pointAtLength(path, ((i * step) % L + L) % L);
    assert.ok(Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-6, `frame ${i}: not at constant speed`);
  });
  assert.ok(Math.hypot(positions[0][0] - positions.at(-1)[0], positions[0][1] - positions.at(-1)[1]) < TOL, 'one lap per loop');
  // Oriented: the fish's nose (+x in its own space) points along the direction of travel.
  for (let i = 0; i + 1 < positions.length; i++) {
    const m = poseAt(doc, i / doc.animation.fps).koi.matrix;
    const heading = Math.atan2(m[1], m[0]), [a, b] = [positions[i], positions[i + 1]];
    const travel = Math.atan2(b[1] - a[1], b[0] - a[0]);
    const diff = Math.abs(((heading - travel + 3 * Math.PI) % (2 * Math.PI)) - Math.PI);
    assert.ok(diff < 0.12, `frame ${i}: heading off by ${diff} rad`);
  }
  // The tail turns about its joint (its pivot stays where the body puts it) and wags: a swing of
  // more than 30 degrees each way, and many changes of side per lap.
  let sides = 0, last = 0, lo = Infinity, hi = -Infinity;
  for (const t of frames(doc)) {
    const p = poseAt(doc, t);
    const joint = apply(p['koi-tail'].matrix, tail.pivot), onBody = apply(p.koi.matrix, tail.pivot);
    assert.ok(Math.hypot(joint[0] - onBody[0], joint[1] - onBody[1]) < TOL, 'the tail stays on its joint');
    const r = p['koi-tail'].rotate;
    lo = Math.min(lo, r); hi = Math.max(hi, r);
    if (Math.sign(r) && Math.sign(r) !== last) { if (last) sides++; last = Math.sign(r); }
  }
  assert.ok(lo < -15 && hi > 15, `tail from ${lo} to ${hi}`);
  assert.ok(sides >= 12, `${sides} changes of side in a lap`);
  assert.ok(['loop', 'pingpong'].includes(trackOf(doc, 'koi-tail', 'rotate').extrapolate));
  // The whole fish stays in the scene.
  for (const t of frames(doc)) {
    const p = poseAt(doc, t);
    assert.ok(inScene(worldBox(doc, p, 'koi'), doc) && inScene(worldBox(doc, p, 'koi-tail'), doc), `fish leaves the scene at ${t}`);
  }
  assert.equal(koi.pivot[0], 0);
});

test('fish: every track loops seamlessly at the end of the animation', () => {
  const doc = docs.fish, D = doc.animation.duration;
  assert.equal(doc.animation.loop, true);
  const a = poseAt(doc, 0), b = poseAt(doc, D);
  for (const id of Object.keys(a)) {
    a[id].matrix.forEach((v, i) => assert.ok(Math.abs(v - b[id].matrix[i]) < 1e-6, `${id} jumps at the loop`));
  }
});

test('ball: each impact touches the floor, the ball is in the air between them, and squashes there', () => {
  const doc = docs.ball, floor = 600;
  const times = frames(doc);
  const heights = times.map((t) => -poseAt(doc, t).ball.translate[1]);
  const bottoms = times.map((t) => worldBox(doc, poseAt(doc, t), 'ball-spin').y1);
  // The ball spins, and a four-key Bezier circle is round to 0.03% of its radius: 0.02 px here.
  const round = 0.02;
  bottoms.forEach((b, i) => assert.ok(b <= floor + round, `below the floor at frame ${i}: ${b}`));
  heights.forEach((h, i) => assert.ok(h >= -1e-9, `translate.y below the floor at frame ${i}`));
  // Runs of frames on the floor: the impacts, then the roll to the end.
  const runs = [];
  heights.forEach((h, i) => {
    const down = Math.abs(h) < 1e-9;
    if (down && (i === 0 || Math.abs(heights[i - 1]) >= 1e-9)) runs.push([i, i]);
    else if (down) runs.at(-1)[1] = i;
  });
  assert.ok(runs.length >= 3, `${runs.length} runs on the floor`);
  const roll = runs.pop();
  assert.equal(roll[1], times.length - 1, 'rolls to the end');
  // Between impacts the ball flies, each bounce lower than the one before.
  let previous = Infinity;
  for (let k = 0; k < runs.length; k++) {
    const from = runs[k][1] + 1, to = (runs[k + 1] ?? roll)[0];
    const top = Math.max(...heights.slice(from, to));
    assert.ok(top > 10 && top < previous, `bounce ${k + 1}: ${top}`);
    previous = top;
    // On the floor the bottom touches it, and the ball is squashed (wider than tall) there.
    const [a, b] = runs[k];
    for (let i = a; i <= b; i++) assert.ok(Math.abs(floor - bottoms[i]) < round, `impact ${k + 1}: bottom at ${bottoms[i]}`);
    const squashed = Math.min(...times.slice(a, b + 1).map((t) => poseAt(doc, t).ball.scale[1]));
    assert.ok(squashed < 0.95, `impact ${k + 1}: scale.y ${squashed}`);
    // Stretched (taller than wide) on the frame before the impact.
    const s = poseAt(doc, times[a - 1]).ball.scale;
    assert.ok(s[1] > 1 && s[0] < 1, `stretch before impact ${k + 1}: ${s}`);
  }
  // Slow at the top, fast at the floor: the biggest frame-to-frame fall is next to an impact.
  const first = runs[0][0], drops = heights.slice(0, first + 1).map((h, i, a) => (i ? a[i - 1] - h : 0));
  assert.ok(drops.at(-1) > 4 * drops[1], `falls ${drops[1]} then ${drops.at(-1)} per frame`);
  // Enters from the left and leaves on the right, so the loop restarts off screen.
  assert.ok(worldBox(doc, poseAt(doc, 0), 'ball-spin').x1 < 0);
  assert.ok(worldBox(doc, poseAt(doc, doc.animation.duration), 'ball-spin').x0 > doc.scene.width);
  // The shadow follows the ball and shrinks as it rises.
  for (const t of times) {
    const p = poseAt(doc, t);
    assert.ok(Math.abs(p.shadow.translate[0] - p.ball.translate[0]) < TOL);
    const h = -p.ball.translate[1];
    assert.ok(Math.abs(p.shadow.scale[0] - (1 - 0.6 * h / 420)) < 1e-3, `shadow at ${t}`);
  }
});

test('word: letters fly in one after another, overshoot, and end at rest in their places', () => {
  const doc = docs.word;
  const letters = doc.scene.nodes.filter((n) => n.id.startsWith('letter-'));
  assert.equal(letters.length, 6);
  for (const n of letters) assert.equal(n.parent, 'word');
  // Letters with a counter fill as one compound path with the even-odd rule.
  for (const n of letters) {
    const holes = n.shape.curves.some((id) => id.endsWith('counter'));
    assert.equal(n.shape.fillRule, holes ? 'evenodd' : null, n.id);
  }
  assert.ok(letters.filter((n) => n.shape.fillRule === 'evenodd').length >= 2);
  const lastKey = Math.max(...doc.animation.tracks.filter((t) => t.node.startsWith('letter-')).map((t) => t.keys.at(-1).time));
  const fadeOut = trackOf(doc, 'word', 'opacity').keys[0].time;
  assert.ok(lastKey < fadeOut, 'the letters are at rest before the word fades');
  // At rest: every letter exactly where it is drawn (identity matrix), fully opaque.
  for (const t of [lastKey, fadeOut]) {
    const p = poseAt(doc, t);
    for (const n of letters) {
      p[n.id].matrix.forEach((v, i) => assert.ok(Math.abs(v - [1, 0, 0, 1, 0, 0][i]) < 1e-9, `${n.id} at ${t}: ${p[n.id].matrix}`));
      assert.equal(p[n.id].alpha, 1);
      assert.ok(inScene(worldBox(doc, p, n.id), doc), `${n.id} inside the scene`);
    }
  }
  // Not there at the start; they arrive in order (each letter's opacity track starts later).
  const p0 = poseAt(doc, 0);
  for (const n of letters) assert.equal(p0[n.id].alpha, 0, n.id);
  const starts = letters.map((n) => trackOf(doc, n.id, 'opacity').keys[0].time);
  for (let i = 1; i < starts.length; i++) assert.ok(starts[i] > starts[i - 1], 'staggered');
  // Overshoot: each letter dips past its baseline (translate.y > 0) and turns past upright.
  for (const n of letters) {
    const y = trackOf(doc, n.id, 'translate.y'), r = trackOf(doc, n.id, 'rotate');
    assert.equal(y.type, 'bezier');
    const ts = Array.from({ length: 400 }, (_, i) => (i / 399) * lastKey);
    assert.ok(Math.max(...ts.map((t) => valueAt(y, t))) > 3, `${n.id} does not dip`);
    const r0 = valueAt(r, 0), past = ts.some((t) => Math.sign(valueAt(r, t)) === -Math.sign(r0) && Math.abs(valueAt(r, t)) > 2);
    assert.ok(past, `${n.id} does not turn past upright`);
  }
  // The caret jumps (step) as each letter lands and blinks.
  const caretX = trackOf(doc, 'caret', 'translate.x');
  assert.equal(caretX.type, 'step');
  assert.equal(caretX.keys.length, letters.length + 1);
  // Faded out before the loop starts again.
  assert.equal(poseAt(doc, doc.animation.duration)['letter-S'].alpha, 0);
});

test('every document in examples/ opens through restore() (version 2 and 3 ones unchanged but for the version), and the Examples menu lists exactly these', async () => {
  const { readdirSync } = await import('node:fs');
  const folder = new URL('../../examples/', import.meta.url);
  const files = readdirSync(folder).filter((f) => f.endsWith('.json')).map((f) => f.slice(0, -5)).sort();
  assert.ok(files.length >= 12, `${files.length} example documents`);
  for (const name of files) {
    const text = read(name), doc = restore(text);
    const raw = JSON.parse(text);
    if (raw.version >= 2) assert.deepStrictEqual(doc, { ...raw, version: VERSION }, `${name}.json: restore() changes it`);
    else assert.deepStrictEqual(restore(doc), doc, `${name}.json: a migrated document is in normal form`);
    assert.equal(doc.version, VERSION, name);
  }
  // The menu in index.html: one option per document, each naming a file that is there.
  const html = readFileSync(new URL('../../index.html', import.meta.url), 'utf8');
  const select = html.match(/<select id="examples"[^>]*>([\s\S]*?)<\/select>/);
  assert.ok(select, 'index.html has the Examples menu');
  const options = [...select[1].matchAll(/<option value="([^"]*)"/g)].map((m) => m[1]).filter(Boolean).sort();
  assert.deepStrictEqual(options, files, 'menu options and example files');
});
