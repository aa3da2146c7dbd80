// Shape tracks in the animation exports, checked by an independent reading of each format
// (Lottie's path keyframes: vertices and tangents blended linearly with the keyframe's cubic-bezier
// easing; SMIL's <animate attributeName="d">: every number of d blended with the interval's
// keySpline) against our own curve at the same time (src/anim/shapes.js), at many times.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { approx } from '../helpers.js';
import { ease } from './lottie-eval.js';
import { restore } from '../../../src/doc/restore.js';
import { exportLottie, lottiePath } from '../../../src/anim/export/lottie.js';
import { exportAnimatedSvg } from '../../../src/anim/export/svganim.js';
import { curveAt } from '../../../src/anim/shapes.js';
import { curveToPathData } from '../../../src/splines/index.js';

const morph = restore(readFileSync(new URL('../../../examples/morph.json', import.meta.url), 'utf8'));

// Three shapes on an overshooting Bezier timing (the value passes shape 1 and comes back) and a
// step track: the pieces are cut where the value crosses a shape key.
const wobble = restore({
  format: 'spline-studio', version: 3,
  curves: [
    { id: 'w', name: 'Wobble', type: 'bezier', closed: true, keys: [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p, continuity: 'C0' })), style: { stroke: '#000000', fill: '#ff0000', width: 2 } },
    { id: 's', name: 'Stepper', type: 'hermite', keys: [{ p: [200, 0], out: [60, 0] }, { p: [300, 0], in: [60, 0] }], style: { stroke: '#0000ff', fill: 'none', width: 2 } },
  ],
  animation: {
    duration: 3, fps: 30, loop: true,
    tracks: [
      { curve: 'w', channel: 'shape', type: 'bezier', keys: [
        { time: 0, in: [0, 0], out: [0.5, 1.8], shape: [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p, continuity: 'C0' })) },
        { time: 1.5, in: [1, 1], out: [2, 1], shape: [[20, 10], [140, 0], [90, 130], [-10, 90]].map((p) => ({ p, continuity: 'C0' })) },
        { time: 3, in: [2.5, 2], out: [3, 2], shape: [[50, 50], [60, 40], [70, 60], [40, 70]].map((p) => ({ p, continuity: 'C0' })) },
      ] },
      { curve: 's', channel: 'shape', type: 'step', keys: [
        { time: 0, shape: [{ p: [200, 0], out: [60, 0] }, { p: [300, 0], in: [60, 0] }] },
        { time: 1.2, shape: [{ p: [200, 40], out: [0, 90] }, { p: [300, 40], in: [0, -90] }] },
      ] },
    ],
  },
});

/** Lottie path property at a frame, by the format: linear blend of v, i, o with the keyframe's easing. */
function lottieShapeAt(prop, frame) {
  if (!prop.a) return prop.k;
  const k = prop.k;
  if (frame <= k[0].t) return k[0].s[0];
  let i = 0;
  while (i + 1 < k.length && k[i + 1].t <= frame) i++;
  if (i === k.length - 1) return k[i].s[0];
  const a = k[i], b = k[i + 1];
  if (a.h) return a.s[0];
  const first = (v) => (Array.isArray(v) ? v[0] : v);
  const e = ease(first(a.o.x), first(a.o.y), first(a.i.x), first(a.i.y), (frame - a.t) / (b.t - a.t));
  const mix = (P, Q) => P.map((p, j) => [p[0] + e * (Q[j][0] - p[0]), p[1] + e * (Q[j][1] - p[1])]);
  return { c: a.s[0].c, v: mix(a.s[0].v, b.s[0].v), i: mix(a.s[0].i, b.s[0].i), o: mix(a.s[0].o, b.s[0].o) };
}

/** Every `sh` item of the exported layers, by curve name. */
function pathsByName(json) {
  const out = new Map();
  const walk = (items) => { for (const it of items) { if (it.ty === 'gr') walk(it.it); else if (it.ty === 'sh' && !out.has(it.nm)) out.set(it.nm, it.ks); } };
  for (const l of json.layers) walk(l.shapes ?? []);
  return out;
}

for (const [label, doc] of [['morph example', morph], ['overshoot and step', wobble]]) {
  test(`Lottie: each shape track is an animated path whose every frame is our curve at that time (${label})`, () => {
    const { json, notes } = exportLottie(doc);
    const paths = pathsByName(json);
    const fps = doc.animation.fps, frames = Math.round(doc.animation.duration * fps);
    let checked = 0;
    for (const t of doc.animation.tracks.filter((x) => x.channel === 'shape')) {
      const curve = doc.curves.find((c) => c.id === t.curve);
      if (curve.hidden) continue;
      const ks = paths.get(curve.name);
      assert.ok(ks?.a === 1, `${curve.name}: an animated path`);
      for (let f = 0; f <= frames; f += 0.5) {
        const ours = lottiePath(curveAt(doc, curve, f / fps)), theirs = lottieShapeAt(ks, f);
        for (const part of ['v', 'i', 'o']) approx(theirs[part], ours[part], 1e-9, `${curve.name} frame ${f} ${part}`);
        checked++;
      }
    }
    assert.ok(checked > 100);
    assert.deepEqual(notes.filter((n) => /shape baked/.test(n)), []);
  });

  test(`animated SVG: each shape is an <animate attributeName="d"> whose value at every time is our curve's path data (${label})`, () => {
    const { svg } = exportAnimatedSvg(doc);
    const D = doc.animation.duration;
    const anims = [...svg.matchAll(/<path d="[^"]*"([^>]*)><animate attributeName="d" values="([^"]*)" keyTimes="([^"]*)" calcMode="spline" keySplines="([^"]*)"/g)];
    assert.ok(anims.length >= 1);
    const nums = (d) => d.match(/-?\d+(\.\d+)?/g).map(Number);
    let checked = 0;
    for (const [, attrs, values, times, splines] of anims) {
      const vs = values.split(';'), ts = times.split(';').map(Number), ss = splines.split(';').map((s) => s.split(' ').map(Number));
      // Which curves the path draws: one curve (a stroke, a fill of its own) or a node's compound fill.
      const stroke = /stroke="#/.test(attrs) && /fill="none"/.test(attrs);
      const dOf = (list, time) => list.map((c) => curveToPathData(curveAt(doc, c, time))).join(' ');
      const groups = [...doc.curves.filter((c) => !c.hidden).map((c) => [c]),
        ...doc.scene.nodes.map((n) => n.shape.curves.map((id) => doc.curves.find((c) => c.id === id)).filter((c) => !c.hidden))];
      const first = nums(vs[0]);
      const list = groups.find((g) => g.length && nums(dOf(g, 0)).length === first.length && nums(dOf(g, 0)).every((v, j) => Math.abs(v - first[j]) < 1e-5));
      assert.ok(list, `the animated path ${vs[0].slice(0, 40)}… is one of the document's`);
      const curve = { name: list.map((c) => c.name).join(' + ') };
      for (let q = 0; q <= 60; q++) {
        const time = (q / 60) * D, x = time / D;
        let i = 0;
        while (i + 2 < ts.length && ts[i + 1] <= x) i++;
        const span = ts[i + 1] - ts[i], e = span > 0 ? ease(...ss[i], (x - ts[i]) / span) : 1;
        const a = nums(vs[i]), b = nums(vs[i + 1]), got = a.map((v, j) => v + e * (b[j] - v));
        approx(got, nums(dOf(list, time)), { abs: 2e-5, rel: 0 }, `${curve.name}${stroke ? ' stroke' : ''} at ${time}`);
        checked++;
      }
    }
    assert.ok(checked >= 61, `${checked} samples checked`);
  });
}

test('what the formats cannot say is baked and named: a centripetal Catmull-Rom shape', () => {
  const doc = restore({
    format: 'spline-studio', version: 3,
    curves: [{ id: 'c', name: 'Centripetal', type: 'catmull-rom', parameterization: 'centripetal', closed: true, keys: [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p })), style: { fill: '#ff0000' } }],
    animation: { duration: 1, fps: 10, tracks: [{ curve: 'c', channel: 'shape', type: 'linear', keys: [{ time: 0, shape: [[0, 0], [100, 0], [100, 100], [0, 100]].map((p) => ({ p })) }, { time: 1, shape: [[0, 0], [300, 0], [100, 100], [0, 100]].map((p) => ({ p })) }] }] },
  });
  const { json, notes } = exportLottie(doc);
  assert.ok(notes.some((n) => /Centripetal: shape baked to 11 keyframes \(its Catmull-Rom parameterization is not uniform\)/.test(n)), notes.join(' / '));
  const ks = pathsByName(json).get('Centripetal');
  for (let f = 0; f <= 10; f++) approx(lottieShapeAt(ks, f).v, lottiePath(curveAt(doc, doc.curves[0], f / 10)).v, 1e-9, `frame ${f}`);
  assert.ok(exportAnimatedSvg(doc).notes.some((n) => /shape baked/.test(n)));
});
