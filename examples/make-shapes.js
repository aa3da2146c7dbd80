// The shape-key examples (issue 17): node examples/make-shapes.js writes morph.json and
// breathing.json. They are made with the app's own commands (src/doc/morph.js, shapekeys.js), as
// a person would make them with Morph to... and Key shape, then rounded and put through restore()
// so that each file is in normal form.
//   morph.json      a star that becomes a heart and back (10 keys and 6 keys: the heart is
//                   subdivided to 10, exactly), eased in and out, looping; and a ring ("O") that
//                   becomes an "8" (contours paired by area and place, the second hole growing
//                   from a point), a morph of a whole node with a nonzero compound fill.
//   breathing.json  the gallery's cat, breathing: its body outline swells and settles (shape keys of the
//                   torso, the paws on the ground), the tabby stripes ride its back, and it blinks.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { restore } from '../src/doc/restore.js';
import { morphCurve, morphNode } from '../src/doc/morph.js';
import { setShapeKey, shapeTrackFor } from '../src/doc/shapekeys.js';
import { setEasing } from '../src/doc/tracks.js';
import { translateKeys } from '../src/splines/edit.js';
import { GALLERY } from './make-gallery.js';

const here = (name) => fileURLToPath(new URL(name, import.meta.url));
const round = (x, d = 4) => { const k = 10 ** d, r = Math.round(x * k) / k; return r === 0 ? 0 : r; };
const rp = (p) => [round(p[0]), round(p[1])];
const rad = (deg) => (deg * Math.PI) / 180;

/** Every number of a document rounded to 4 decimals (coordinates) or 6 (times and track values). */
function tidy(doc) {
  const key = (k) => ({ ...k, p: rp(k.p), ...(k.in ? { in: rp(k.in), out: rp(k.out) } : {}) });
  return {
    ...doc,
    curves: doc.curves.map((c) => ({ ...c, keys: c.keys.map(key) })),
    animation: {
      ...doc.animation,
      tracks: doc.animation.tracks.map((t) => ({
        ...t,
        keys: t.keys.map((k) => ({
          ...k, time: round(k.time, 6), value: round(k.value, 6),
          ...(Array.isArray(k.in) ? { in: [round(k.in[0], 6), round(k.in[1], 6)], out: [round(k.out[0], 6), round(k.out[1], 6)] } : {}),
          ...(k.shape ? { shape: k.shape.map(key) } : {}),
        })),
      })),
    },
  };
}

/** A Bezier key at p, its handles along direction a (degrees, y down) l long (corner: two directions). */
function bez(p, a, l, aOut = a, lOut = l, continuity = a === aOut && l === lOut ? 'C1' : a === aOut ? 'G1' : 'C0') {
  const di = [Math.cos(rad(a)), Math.sin(rad(a))], dO = [Math.cos(rad(aOut)), Math.sin(rad(aOut))];
  return { p: rp(p), in: rp([p[0] - di[0] * l, p[1] - di[1] * l]), out: rp([p[0] + dO[0] * lOut, p[1] + dO[1] * lOut]), continuity };
}
const corner = (p) => ({ p: rp(p), in: rp(p), out: rp(p), continuity: 'C0' });
const style = (stroke, fill, width) => ({ stroke, fill, width });

/** A circle of four C1 keys (clockwise on screen; `reversed`: the other way, a hole in a nonzero fill). */
function circle(id, name, [cx, cy], r, st, reversed = false) {
  const k = 0.5522847498 * r;
  const keys = [bez([cx + r, cy], 90, k), bez([cx, cy + r], 180, k), bez([cx - r, cy], 270, k), bez([cx, cy - r], 0, k)];
  if (reversed) { keys.reverse(); for (const q of keys) [q.in, q.out] = [q.out, q.in]; }
  return { id, name, type: 'bezier', closed: true, hidden: false, keys, style: st };
}

// ---------------------------------------------------------------- morph.json

function morph() {
  const cx = 420, cy = 360, gold = style('#92400e', '#fbbf24', 4);
  // A five-pointed star: ten corner keys.
  const star = {
    id: 'star', name: 'Star', type: 'bezier', closed: true, hidden: false, style: gold,
    keys: Array.from({ length: 10 }, (_, i) => { const a = rad(-90 + 36 * i), r = i % 2 ? 82 : 200; return corner([cx + r * Math.cos(a), cy + r * Math.sin(a)]); }),
  };
  // A heart of six keys: corners at its dip and its tip, smooth lobes.
  const heart = {
    id: 'heart', name: 'Heart', type: 'bezier', closed: true, hidden: false, style: style('#9f1239', '#fb7185', 4),
    keys: [
      { p: rp([cx, cy - 90]), in: rp([cx - 30, cy - 130]), out: rp([cx + 30, cy - 130]), continuity: 'C0' }, // the dip between the lobes
      bez([cx + 110, cy - 150], 0, 55),
      bez([cx + 190, cy - 60], 90, 60),
      bez([cx, cy + 180], 130, 90, 230, 90, 'C0'), // the tip
      bez([cx - 190, cy - 60], -90, 60),
      bez([cx - 110, cy - 150], 0, 55),
    ],
  };
  // The "O" and the "8": a ring with one hole, an upright stadium with two (nonzero: holes run the other way).
  const ink = style('#1e3a8a', '#60a5fa', 3);
  const ox = 980, oy = 360;
  const ring = [circle('o-outer', 'O outer', [ox, oy], 150, ink), circle('o-hole', 'O hole', [ox, oy], 80, ink, true)];
  const eightOuter = {
    id: 'eight-outer', name: '8 outer', type: 'bezier', closed: true, hidden: false, style: ink,
    keys: [bez([ox + 120, oy - 110], 90, 66), bez([ox + 70, oy], 120, 40), bez([ox + 135, oy + 120], 90, 72), bez([ox, oy + 250], 180, 75),
      bez([ox - 135, oy + 120], 270, 72), bez([ox - 70, oy], 240, 40), bez([ox - 120, oy - 110], 270, 66), bez([ox, oy - 230], 0, 66)],
  };
  const eight = [eightOuter, circle('eight-top', '8 top hole', [ox, oy - 110], 55, ink, true), circle('eight-bottom', '8 bottom hole', [ox, oy + 125], 65, ink, true)];
  let doc = restore({
    format: 'spline-studio', version: 3,
    curves: [star, heart, ...ring, ...eight],
    scene: {
      width: 1280, height: 720, background: '#f8fafc',
      nodes: [
        { id: 'morph-star', name: 'Star to heart', shape: { curves: ['star'], fillRule: null } },
        { id: 'morph-heart', name: 'Heart', shape: { curves: ['heart'], fillRule: null } },
        { id: 'morph-o', name: 'O to 8', shape: { curves: ['o-outer', 'o-hole'], fillRule: 'nonzero' } },
        { id: 'morph-8', name: '8', shape: { curves: eight.map((c) => c.id), fillRule: 'nonzero' } },
      ],
    },
    animation: { duration: 3, fps: 30, loop: true, tracks: [] },
  });
  // Star to heart over 1.5 s, and back by 3 s (the star's own shape): the track loops.
  doc = morphCurve(doc, 'star', doc.curves.find((c) => c.id === 'heart'), { time: 0, duration: 1.5, hide: 'heart' }).doc;
  const first = shapeTrackFor(doc, 'star').keys[0].shape;
  doc = setShapeKey(doc, 'star', 3, first);
  // The O becomes an 8 and back on the same timing.
  doc = morphNode(doc, 'morph-o', eight, { time: 0, duration: 1.5, hide: eight.map((c) => c.id) }).doc;
  for (const id of doc.scene.nodes.find((n) => n.id === 'morph-o').shape.curves) {
    const t = shapeTrackFor(doc, id);
    doc = setShapeKey(doc, id, 3, t.keys[0].shape);
  }
  // Eased in and out between shapes (the timeline's Ease in-out preset), looping.
  for (const t of doc.animation.tracks) doc = setEasing(doc, t.id, [0, 1], 'ease-in-out');
  doc = { ...doc, animation: { ...doc.animation, tracks: doc.animation.tracks.map((t) => ({ ...t, extrapolate: 'loop' })) } };
  return doc;
}

// ---------------------------------------------------------------- breathing.json

function breathing() {
  let doc = GALLERY.cat();
  const body = doc.curves.find((c) => c.id === 'cat-body');
  // Breathing in: the torso swells about its middle, most at the belly and the back, fading out
  // towards the head, the rump and the legs (paws stay on the ground).
  const centre = [440, 330];
  const swell = (c, amount) => {
    const keys = c.keys.map((k) => {
      const [x, y] = k.p, w = Math.max(0, 1 - ((x - centre[0]) / 170) ** 2) * (y > 420 ? 0 : y > 395 ? (420 - y) / 25 : 1);
      const dy = amount * w * Math.sign(y - centre[1]) * Math.min(1, Math.abs(y - centre[1]) / 60);
      return translateKeys({ ...c, keys: [k] }, [0], [0, dy]).keys[0];
    });
    return keys;
  };
  const times = [0, 1.6, 3.2, 4.8, 6.4];
  times.forEach((t, i) => { doc = setShapeKey(doc, 'cat-body', t, i % 2 ? swell(body, 12) : body.keys); });
  // The stripes ride the back as it rises.
  for (const s of doc.curves.filter((c) => c.id.startsWith('cat-stripe-'))) {
    times.forEach((t, i) => { doc = setShapeKey(doc, s.id, t, i % 2 ? translateKeys(s, s.keys.keys(), [0, -12 * Math.max(0, 1 - ((s.keys[0].p[0] - centre[0]) / 170) ** 2)]).keys : s.keys); });
  }
  // A slow blink: the eye and the pupil close to a line for a moment.
  const shut = (c) => c.keys.map((k) => ({ ...k, p: [k.p[0], 190 + (k.p[1] - 190) * 0.08] }));
  for (const id of ['cat-eye', 'cat-pupil']) {
    const c = doc.curves.find((x) => x.id === id);
    for (const [t, keys] of [[0, c.keys], [2.6, c.keys], [2.8, shut(c)], [3.2, shut(c)], [3.4, c.keys], [6.4, c.keys]]) doc = setShapeKey(doc, id, t, keys);
  }
  // The tail goes on wagging on its own 4 s loop, as in the gallery.
  return { ...doc, animation: { ...doc.animation, duration: 6.4, tracks: doc.animation.tracks.map((t) => (t.channel === 'shape' ? { ...t, extrapolate: 'loop' } : t)) } };
}

function write(name, doc) {
  const text = JSON.stringify(restore(tidy(doc)), null, 1) + '\n';
  assert.deepStrictEqual(restore(text), JSON.parse(text), `${name} is not in normal form`);
  writeFileSync(here(name), text);
  const shapes = doc.animation.tracks.filter((t) => t.channel === 'shape');
  console.log(`${name}: ${doc.curves.length} curves, ${shapes.length} shape tracks of ${shapes.map((t) => t.keys.length).join(', ')} shape keys, ${doc.animation.duration} s`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  write('morph.json', morph());
  write('breathing.json', breathing());
}

export { morph, breathing };
