// The gallery of animal outlines (examples/make-gallery.js, and the koi of make-animations.js):
// each file is in normal form and is what its generator makes; between them the animals use the
// four curve types and every joint kind of each; the joints are what their keys say; every animal
// is a scene node that stays on the stage while it moves.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { restore, CONTINUITY, CURVE_TYPES, VERSION } from '../../src/doc/restore.js';
import { poseAt } from '../../src/anim/index.js';
import { apply } from '../../src/anim/matrix.js';
import { sample, nearest } from '../../src/splines/index.js';
import { GALLERY } from '../../examples/make-gallery.js';

const read = (name) => readFileSync(new URL(`../../examples/${name}.json`, import.meta.url), 'utf8');
/** Animal files: the generated ones and the koi (examples/fish.json). */
const ANIMALS = ['cat', 'rabbit', 'elephant', 'horse', 'bird', 'turtle', 'fish'];
const texts = Object.fromEntries(ANIMALS.map((n) => [n, read(n)]));
const docs = Object.fromEntries(ANIMALS.map((n) => [n, JSON.parse(texts[n])]));

test('every animal passes restore() unchanged (the koi, a version 2 file, but for its version)', () => {
  for (const name of ANIMALS) {
    assert.deepStrictEqual(restore(texts[name]), { ...docs[name], version: VERSION }, `${name}.json: restore() changes it`);
    assert.equal(docs[name].version, name === 'fish' ? 2 : VERSION, name);
  }
});

test('the files are what examples/make-gallery.js makes (the generator and the files agree)', () => {
  assert.deepStrictEqual(Object.keys(GALLERY).sort(), ANIMALS.filter((n) => n !== 'fish').sort());
  for (const [name, make] of Object.entries(GALLERY)) assert.deepStrictEqual(make(), docs[name], `${name}.json is stale: run node examples/make-gallery.js`);
});

test('the gallery mixes the four curve types and uses every joint kind of each type', () => {
  const used = Object.fromEntries(CURVE_TYPES.map((t) => [t, new Set()]));
  for (const name of ANIMALS) for (const c of docs[name].curves) for (const k of c.keys) used[c.type].add(k.continuity);
  for (const type of CURVE_TYPES) {
    assert.deepStrictEqual([...used[type]].sort(), [...CONTINUITY[type]].sort(), `${type}: joint kinds used`);
  }
});

test('each animal uses at least two curve types, and the generated ones all four', () => {
  for (const name of ANIMALS) {
    const types = new Set(docs[name].curves.map((c) => c.type));
    assert.ok(types.size >= (name === 'fish' ? 2 : 4), `${name}: ${[...types]}`);
  }
});

test('every joint is what its key says: C1 handles mirror, G1 handles align, C0 keys are corners', () => {
  const angle = (u, v) => Math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1]);
  let checked = 0;
  for (const name of ANIMALS) {
    // The koi (make-examples.js) rounds after it mirrors: its handles agree to 1e-3.
    const tol = name === 'fish' ? 2e-3 : 1e-9, tolAngle = name === 'fish' ? 1e-2 : 1e-3;
    for (const c of docs[name].curves) {
      if (c.type !== 'bezier' && c.type !== 'hermite') continue;
      for (const [i, k] of c.keys.entries()) {
        // Both as directions of travel: a Bezier in handle points back, a Hermite in rate forwards.
        const u = c.type === 'bezier' ? [k.p[0] - k.in[0], k.p[1] - k.in[1]] : k.in;
        const v = c.type === 'bezier' ? [k.out[0] - k.p[0], k.out[1] - k.p[1]] : k.out;
        const at = `${name} ${c.id} key ${i}`;
        if (k.continuity === 'C1') {
          assert.ok(Math.abs(u[0] - v[0]) <= tol && Math.abs(u[1] - v[1]) <= tol, `${at}: C1 but ${u} and ${v}`);
          assert.ok(Math.hypot(...v) > 0, `${at}: C1 with no handle`);
        } else if (k.continuity === 'G1' || k.continuity === 'G2') {
          assert.ok(Math.hypot(...u) > 0 && Math.hypot(...v) > 0, `${at}: G1 with a missing handle`);
          assert.ok(Math.abs(angle(u, v)) < tolAngle, `${at}: G1 handles ${angle(u, v)} rad apart`);
        }
        checked++;
      }
    }
  }
  assert.ok(checked > 200, `${checked} keys checked`);
  // The generated animals have real corners: most of their C0 keys turn by more than 10 degrees.
  let corners = 0, sharp = 0;
  for (const name of Object.keys(GALLERY)) {
    for (const c of docs[name].curves) {
      if (c.type !== 'bezier') continue;
      for (const k of c.keys) {
        if (k.continuity !== 'C0') continue;
        const u = [k.p[0] - k.in[0], k.p[1] - k.in[1]], v = [k.out[0] - k.p[0], k.out[1] - k.p[1]];
        corners++;
        if (Math.abs(angle(u, v)) > rad(10)) sharp++;
      }
    }
  }
  assert.ok(corners > 20 && sharp / corners > 0.8, `${sharp} of ${corners} Bezier corners turn`);
});
const rad = (d) => (d * Math.PI) / 180;

test('a fill is only on closed curves, and every animal has filled shapes and strokes', () => {
  for (const name of ANIMALS) {
    const curves = docs[name].curves;
    for (const c of curves) if (c.style.fill !== 'none') assert.ok(c.closed, `${name} ${c.id}: filled but open`);
    assert.ok(curves.filter((c) => c.style.fill !== 'none').length >= 4, `${name}: filled shapes`);
    assert.ok(curves.filter((c) => c.style.stroke !== 'none' && c.style.width > 0).length >= 4, `${name}: strokes`);
  }
});

test('each generated animal is a node named after it, holding most of its curves, with moving children', () => {
  for (const name of Object.keys(GALLERY)) {
    const doc = docs[name], nodes = doc.scene.nodes;
    const root = nodes.find((n) => n.id === name);
    assert.ok(root && root.parent === null, `${name}: a root node "${name}"`);
    const below = (id) => nodes.filter((n) => n.parent === id).flatMap((n) => [n, ...below(n.id)]);
    const family = [root, ...below(root.id)];
    assert.ok(family.length >= 2, `${name}: has child nodes`);
    assert.equal(family.length, nodes.length, `${name}: every node is part of the animal`);
    const owned = new Set(family.flatMap((n) => n.shape.curves));
    // Only scenery (a shadow, a branch) stays outside the animal's nodes.
    const free = doc.curves.filter((c) => !owned.has(c.id));
    assert.ok(free.length <= 3 && free.every((c) => /shadow|branch|twig|leaf/.test(c.id)), `${name}: free curves ${free.map((c) => c.id)}`);
    // Each animated child turns about a point on its own outline (the joint), not somewhere else.
    for (const t of doc.animation.tracks) {
      const n = nodes.find((x) => x.id === t.node);
      assert.notEqual(n.parent, null, `${name}: ${t.node} is a part that moves`);
      const d = Math.min(...n.shape.curves.map((id) => nearest(doc.curves.find((c) => c.id === id), n.pivot).distance));
      assert.ok(d < 25, `${name} ${n.id}: pivot ${d} from its outline`);
    }
  }
});

test('every generated animal stays inside its 800 x 600 stage through its animation, which loops seamlessly', () => {
  for (const name of Object.keys(GALLERY)) {
    const doc = docs[name], { width, height } = doc.scene, D = doc.animation.duration;
    assert.deepStrictEqual([width, height], [800, 600], name);
    assert.ok(doc.animation.loop && doc.animation.tracks.length > 0, `${name}: a looping animation`);
    const nodeOf = new Map(doc.scene.nodes.flatMap((n) => n.shape.curves.map((id) => [id, n.id])));
    const samples = doc.curves.map((c) => [c, sample(c, 200)]);
    let moved = 0;
    for (let f = 0; f <= D * 5; f++) {
      const pose = poseAt(doc, f / 5);
      for (const [c, s] of samples) {
        const m = nodeOf.has(c.id) ? pose[nodeOf.get(c.id)].matrix : [1, 0, 0, 1, 0, 0];
        for (let i = 0; i < s.length; i += 2) {
          const [x, y] = apply(m, [s[i], s[i + 1]]);
          assert.ok(x > 10 && x < width - 10 && y > 10 && y < height - 10, `${name} ${c.id} at ${f / 5} s: (${x}, ${y})`);
        }
      }
      moved = Math.max(moved, ...doc.animation.tracks.map((t) => Math.abs(pose[t.node].rotate)));
    }
    assert.ok(moved > 2, `${name}: its parts move (${moved} degrees)`);
    const a = poseAt(doc, 0), b = poseAt(doc, D);
    for (const id of Object.keys(a)) a[id].matrix.forEach((v, i) => assert.ok(Math.abs(v - b[id].matrix[i]) < 1e-9, `${name} ${id} jumps at the loop`));
  }
});
