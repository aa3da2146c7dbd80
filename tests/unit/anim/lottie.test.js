// The Lottie export (src/anim/export/lottie.js): structure of the bodymovin JSON, paths that are
// the curves' exact Bezier form, layer matrices (composed by Lottie's own formula, parents
// included) equal to poseAt's world matrices, keyframe easing that reproduces valueAt for every
// track type, per-paint opacities, and the notes that list what had to be baked or unrolled.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { exportLottie, lottiePath } from '../../../src/anim/export/lottie.js';
import { restore } from '../../../src/doc/restore.js';
import { poseAt, valueAt } from '../../../src/anim/index.js';
import { toBeziers } from '../../../src/splines/index.js';
import { valueOf, layerMatrix, paintOpacities } from './lottie-eval.js';
import { approx } from '../helpers.js';

const example = (name) => restore(readFileSync(new URL(`../../../examples/${name}.json`, import.meta.url), 'utf8'));
const square = (id, x, y, s, style = {}) => ({
  id, type: 'bezier', closed: true,
  keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: '#111827', fill: '#ef4444', width: 2, ...style },
});
const node = (id, more = {}) => ({ id, name: id, shape: { curves: [], fillRule: null }, ...more });
const key = (time, value, more = {}) => ({ time, value, ...more });
const docOf = (curves, nodes, tracks, animation = {}) => restore({
  format: 'spline-studio', version: 2, curves,
  scene: { width: 400, height: 300, background: '#f8fafc', nodes },
  animation: { duration: 3, fps: 24, loop: true, tracks, ...animation },
});

// A hierarchy with every track type on its channels, all exactly representable in Lottie.
function everyType() {
  return docOf([square('a', 0, 0, 40), square('b', 10, 10, 20, { fill: '#2563eb80' }), square('c', -5, -5, 10)], [
    node('root', { shape: { curves: ['a'], fillRule: null }, pivot: [20, 20], translate: [100, 80] }),
    node('kid', { parent: 'root', shape: { curves: ['b'], fillRule: null }, pivot: [20, 20], translate: [30, 0], opacity: 0.5 }),
    node('grand', { parent: 'kid', shape: { curves: ['c'], fillRule: null }, pivot: [0, 0], translate: [0, 40], scale: [1.5, 0.5] }),
  ], [
    { node: 'root', channel: 'translate.x', type: 'bezier', keys: [
      key(0, 0, { in: [0, 0], out: [0.5, 200] }), key(1, 100, { in: [0.9, -20], out: [1.6, 120] }), key(2.5, 50, { in: [2, 50], out: [2.5, 50] })] },
    { node: 'root', channel: 'translate.y', type: 'hermite', keys: [key(0.2, 10, { in: 0, out: 90 }), key(1.1, 60, { in: -40, out: -40 }), key(2.8, 10, { in: 0, out: 0 })] },
    { node: 'root', channel: 'rotate', type: 'catmull-rom', keys: [key(0, 0), key(0.7, 45), key(1.5, 20, { continuity: 'C0' }), key(2.2, 90), key(3, 0)] },
    { node: 'root', channel: 'scale.x', type: 'bspline', keys: [key(0, 1), key(0.8, 1.4), key(1.9, 0.7), key(3, 1)] },
    { node: 'root', channel: 'scale.y', type: 'linear', keys: [key(0, 1), key(1.25, 2), key(3, 1)] },
    { node: 'kid', channel: 'rotate', type: 'step', keys: [key(0, 0), key(0.5, 30), key(2, -15)] },
    { node: 'kid', channel: 'opacity', type: 'bezier', keys: [key(0, 0.2, { in: [0, 0.2], out: [0.4, 0.9] }), key(1.5, 1, { in: [1.2, 1], out: [1.5, 1] })] },
    { node: 'grand', channel: 'scale.y', type: 'hermite', keys: [key(0.3, 0.5, { in: 0, out: 2 }), key(2, 1, { in: 0, out: 0 })] },
  ]);
}

const nodeLayer = (json, doc, id) => json.layers.find((l) => l.nm === doc.scene.nodes.find((n) => n.id === id).name);
const times = (duration, n = 97) => Array.from({ length: n }, (_, i) => (duration * i) / (n - 1));

describe('lottie: the file', () => {
  test('bodymovin 5 top level: v, fr, ip, op, w, h, layers with unique ind and known parents', () => {
    for (const name of ['fish', 'ball', 'word']) {
      const doc = example(name), { json } = exportLottie(doc);
      assert.match(json.v, /^5\./);
      assert.equal(json.fr, doc.animation.fps);
      assert.equal(json.ip, 0);
      assert.equal(json.op, doc.animation.duration * doc.animation.fps);
      assert.equal(json.w, doc.scene.width);
      assert.equal(json.h, doc.scene.height);
      const inds = json.layers.map((l) => l.ind);
      assert.equal(new Set(inds).size, inds.length, `${name}: unique ind`);
      for (const l of json.layers) {
        assert.ok([3, 4].includes(l.ty), `${name}: layer type ${l.ty}`);
        if (l.parent != null) assert.ok(inds.includes(l.parent), `${name}: parent ${l.parent}`);
        for (const k of ['o', 'r', 'p', 'a', 's']) assert.ok(l.ks[k], `${name} ${l.nm}: ks.${k}`);
        if (l.ty === 4) for (const g of l.shapes) assert.equal(g.it[g.it.length - 1].ty, 'tr', 'a group ends with its transform');
      }
      assert.doesNotThrow(() => JSON.parse(JSON.stringify(json)));
    }
  });
  test('layers are in paint order, top first, the background last', () => {
    const doc = example('word'), { json } = exportLottie(doc);
    const names = json.layers.filter((l) => l.ty === 4).map((l) => l.nm);
    assert.equal(names[names.length - 1], 'Background');
    // The letters are drawn in curve order (S first): the S layer is below the p layer.
    assert.ok(names.indexOf('Letter S') > names.indexOf('Letter p'));
    // The Word node draws nothing: a null layer carries its transform for the letters.
    const word = json.layers.find((l) => l.nm === 'Word');
    assert.equal(word.ty, 3);
    assert.equal(json.layers.find((l) => l.nm === 'Letter S').parent, word.ind);
  });
  test('a curve is its exact Bezier form: vertices, tangents relative to them, closed', () => {
    for (const c of [...example('word').curves, ...example('fish').curves]) {
      const path = lottiePath(c), segs = toBeziers(c);
      assert.equal(path.c, c.closed);
      assert.equal(path.v.length, c.closed ? segs.length : segs.length + 1);
      segs.forEach((s, k) => {
        const n = path.v.length, k1 = (k + 1) % n;
        approx(path.v[k], s[0], 1e-12);
        approx([path.v[k][0] + path.o[k][0], path.v[k][1] + path.o[k][1]], s[1], 1e-12, `${c.id} out ${k}`);
        approx([path.v[k1][0] + path.i[k1][0], path.v[k1][1] + path.i[k1][1]], s[2], 1e-12, `${c.id} in ${k1}`);
        approx(path.v[k1], s[3], 1e-9);
      });
    }
  });
  test('fills and strokes: colour, opacity, width, round joins and caps, even-odd compounds (r 2)', () => {
    const doc = example('word'), { json } = exportLottie(doc);
    const p = json.layers.find((l) => l.nm === 'Letter p');
    const fills = p.shapes.flatMap((g) => g.it).filter((x) => x.ty === 'fl');
    assert.equal(fills.length, 1, 'one compound fill for p and its counter');
    assert.equal(fills[0].r, 2);
    const compound = p.shapes.find((g) => g.it.some((x) => x.ty === 'fl'));
    assert.equal(compound.it.filter((x) => x.ty === 'sh').length, 2);
    approx(fills[0].c.k, [0xfb / 255, 0x92 / 255, 0x3c / 255, 1], 1e-12);
    const strokes = p.shapes.flatMap((g) => g.it).filter((x) => x.ty === 'st');
    assert.equal(strokes.length, 2);
    for (const s of strokes) { assert.equal(s.lc, 2); assert.equal(s.lj, 2); assert.equal(s.w.k, 3); }
    // The compound fill is drawn first: it is the last group (Lottie draws the first on top).
    assert.equal(p.shapes[p.shapes.length - 1], compound);
    const S = json.layers.find((l) => l.nm === 'Letter S');
    assert.equal(S.shapes.flatMap((g) => g.it).find((x) => x.ty === 'fl').r, 1);
    // Fill then stroke of one curve: its stroke group comes first (on top).
    assert.deepEqual(S.shapes.map((g) => g.it.find((x) => x.ty === 'fl' || x.ty === 'st').ty), ['st', 'fl']);
  });
});

describe('lottie: transforms', () => {
  test('layer matrices (T(p) R(r) S(s/100) T(-a), parents) equal the world matrices at any time', () => {
    const doc = everyType(), { json, notes } = exportLottie(doc);
    assert.deepEqual(notes, []);
    for (const t of times(3)) {
      const pose = poseAt(doc, t);
      for (const id of ['root', 'kid', 'grand']) approx(layerMatrix(json, nodeLayer(json, doc, id), t * json.fr), pose[id].matrix, 1e-9, `${id} at ${t}`);
    }
  });
  test('the examples at every frame, baked channels included', () => {
    for (const name of ['fish', 'ball', 'word']) {
      const doc = example(name), { json } = exportLottie(doc);
      for (let f = 0; f <= json.op; f++) {
        const pose = poseAt(doc, f / json.fr);
        for (const n of doc.scene.nodes) {
          const l = nodeLayer(json, doc, n.id);
          approx(layerMatrix(json, l, f), pose[n.id].matrix, 1e-9, `${name} ${n.id} at frame ${f}`);
        }
      }
    }
  });
  test('the examples between frames where nothing is baked (ball)', () => {
    const doc = example('ball'), { json } = exportLottie(doc);
    for (const t of times(doc.animation.duration, 301)) {
      const pose = poseAt(doc, t);
      for (const n of doc.scene.nodes) approx(layerMatrix(json, nodeLayer(json, doc, n.id), t * json.fr), pose[n.id].matrix, 1e-9, `${n.id} at ${t}`);
    }
  });
  test('opacity is per paint: every fill and stroke carries the node alpha times its colour alpha', () => {
    const doc = everyType(), { json } = exportLottie(doc);
    for (const t of times(3)) {
      const pose = poseAt(doc, t);
      const kid = paintOpacities(nodeLayer(json, doc, 'kid'), t * json.fr);
      // Curve b: fill #2563eb80 (alpha 128/255), stroke opaque; kid's opacity animates.
      approx(kid.find((p) => p.ty === 'fl').o, pose.kid.alpha * 128 / 255, 1e-9, `fill at ${t}`);
      approx(kid.find((p) => p.ty === 'st').o, pose.kid.alpha, 1e-9, `stroke at ${t}`);
      // grand inherits kid's animated opacity and its own 1 (exact: one animated factor).
      for (const p of paintOpacities(nodeLayer(json, doc, 'grand'), t * json.fr)) approx(p.o, pose.grand.alpha, 1e-9);
      for (const p of paintOpacities(nodeLayer(json, doc, 'root'), t * json.fr)) approx(p.o, 1, 0);
    }
  });
  test('the examples’ paint opacities at every frame (word: the Word’s fade times each letter’s)', () => {
    for (const name of ['ball', 'word']) {
      const doc = example(name), { json } = exportLottie(doc);
      for (let f = 0; f <= json.op; f++) {
        const pose = poseAt(doc, f / json.fr);
        for (const n of doc.scene.nodes) {
          const l = nodeLayer(json, doc, n.id);
          if (l.ty !== 4) continue;
          const colours = n.shape.curves.map((id) => doc.curves.find((c) => c.id === id).style);
          const alphas = new Set(colours.flatMap((s) => [s.fill, s.stroke]).filter((c) => c !== 'none').map((c) => (c.length === 9 ? parseInt(c.slice(7), 16) / 255 : 1)));
          for (const p of paintOpacities(l, f)) {
            assert.ok([...alphas].some((a) => Math.abs(p.o - a * pose[n.id].alpha) < 1e-9), `${name} ${n.id} frame ${f}: ${p.o} vs alpha ${pose[n.id].alpha}`);
          }
        }
      }
    }
  });
});

describe('lottie: keyframe easing reproduces valueAt', () => {
  const channelOf = (json, doc, id, channel) => {
    const ks = nodeLayer(json, doc, id).ks, n = doc.scene.nodes.find((x) => x.id === id);
    switch (channel) {
      case 'translate.x': return (f) => valueOf(ks.p.x, f) - n.pivot[0];
      case 'translate.y': return (f) => valueOf(ks.p.y, f) - n.pivot[1];
      case 'rotate': return (f) => valueOf(ks.r, f);
      case 'scale.x': return (f) => valueOf(ks.s, f)[0] / 100;
      case 'scale.y': return (f) => valueOf(ks.s, f)[1] / 100;
      default: throw new Error(channel);
    }
  };
  const read = (v) => (Array.isArray(v) ? v[0] : v);
  for (const [type, id, channel] of [['bezier', 'root', 'translate.x'], ['hermite', 'root', 'translate.y'], ['catmull-rom', 'root', 'rotate'],
    ['bspline', 'root', 'scale.x'], ['linear', 'root', 'scale.y'], ['step', 'kid', 'rotate'], ['hermite (scale.y beside a static scale.x)', 'grand', 'scale.y']]) {
    test(`${type}: at 601 times, to 1e-9`, () => {
      const doc = everyType(), { json } = exportLottie(doc);
      const track = doc.animation.tracks.find((t) => t.node === id && t.channel === channel);
      const f = channelOf(json, doc, id, channel);
      for (const t of times(3, 601)) {
        // A step changes at its key's instant: compare just off it.
        const tt = type === 'step' && doc.animation.tracks.some((x) => x === track && x.keys.some((k) => Math.abs(k.time - t) < 1e-12)) ? t + 1e-9 : t;
        approx(read(f(tt * json.fr)), valueAt(track, tt), 1e-9, `${type} at ${tt}`);
      }
    });
  }
  test('bezier keys: the handles become the normalised o and i of each segment', () => {
    const doc = everyType(), { json } = exportLottie(doc);
    const k = nodeLayer(json, doc, 'root').ks.p.x.k;
    // Segment 0: (0, 0) out (0.5, 200), in (0.9, -20) of (1, 100): x 0.5 and 0.9, y 2 and -0.2.
    approx([k[0].o.x[0], k[0].o.y[0], k[0].i.x[0], k[0].i.y[0]], [0.5, 2, 0.9, -0.2], 1e-12);
    approx(k[0].t, 0);
    approx(k[1].t, 24);
    approx(k[0].s, [20]); // translate 0 + pivot 20
  });
  test('step keys are hold keyframes', () => {
    const doc = everyType(), { json } = exportLottie(doc);
    const k = nodeLayer(json, doc, 'kid').ks.r.k;
    assert.deepEqual(k.map((x) => [x.t, x.s[0], x.h ?? 0]), [[0, 0, 1], [12, 30, 1], [48, -15, 0]]);
  });
  test('a segment that returns to its start value is cut at its turning point', () => {
    const doc = docOf([square('a', 0, 0, 10)], [node('n', { shape: { curves: ['a'], fillRule: null } })], [
      { node: 'n', channel: 'rotate', type: 'hermite', keys: [key(0, 0, { in: 0, out: 100 }), key(2, 0, { in: -100, out: 0 })] }]);
    const { json } = exportLottie(doc);
    const k = json.layers[0].ks.r.k;
    assert.equal(k.length, 3, 'two segments');
    approx(k[1].t, 24, 1e-9, 'cut at the top, 1 s');
    const track = doc.animation.tracks[0];
    for (const t of times(2, 201)) approx(valueOf(json.layers[0].ks.r, t * 24)[0], valueAt(track, t), 1e-9);
  });
  test('scale channels with different key times share keyframes cut at the union of times (exact)', () => {
    const doc = docOf([square('a', 0, 0, 10)], [node('n', { shape: { curves: ['a'], fillRule: null } })], [
      { node: 'n', channel: 'scale.x', type: 'bezier', keys: [key(0, 1, { out: [0.3, 2] }), key(1, 2, { in: [0.5, 3] }), key(2.5, 0.5)] },
      { node: 'n', channel: 'scale.y', type: 'catmull-rom', keys: [key(0.4, 1), key(1.3, 3), key(2, 2), key(2.9, 1)] }]);
    const { json } = exportLottie(doc);
    const [sx, sy] = ['scale.x', 'scale.y'].map((c) => doc.animation.tracks.find((t) => t.channel === c));
    const kt = json.layers[0].ks.s.k.map((x) => x.t / 24);
    for (const t of [0, 0.4, 1, 1.3, 2, 2.5]) assert.ok(kt.some((x) => Math.abs(x - t) < 1e-9), `a keyframe at ${t}`);
    for (const t of times(3, 301)) {
      const s = valueOf(json.layers[0].ks.s, t * 24);
      approx(s[0] / 100, valueAt(sx, t), 1e-9, `sx at ${t}`);
      approx(s[1] / 100, valueAt(sy, t), 1e-9, `sy at ${t}`);
    }
  });
  test('loop and pingpong are unrolled into copies of the keys (exact) and listed', () => {
    const doc = docOf([square('a', 0, 0, 10)], [node('spin', { name: 'Spinner', shape: { curves: ['a'], fillRule: null } })], [
      { node: 'spin', channel: 'rotate', type: 'bezier', extrapolate: 'pingpong', keys: [key(0.25, 0, { out: [0.5, 90] }), key(1, 45, { in: [0.8, 0] })] },
      { node: 'spin', channel: 'translate.x', type: 'hermite', extrapolate: 'loop', keys: [key(0, 0, { out: 50 }), key(0.7, 20, { in: -30 })] }]);
    const { json, notes } = exportLottie(doc);
    assert.ok(notes.some((n) => /^Spinner: rotate pingpong extrapolation unrolled into \d+ copies/.test(n)), notes.join('; '));
    assert.ok(notes.some((n) => /^Spinner: translate\.x loop extrapolation unrolled/.test(n)), notes.join('; '));
    const [rot, tx] = doc.animation.tracks;
    for (const t of times(3, 601)) {
      // Off the loop's seams, where the value jumps.
      const tt = Math.abs(((t / 0.7) % 1)) < 1e-9 ? t + 1e-9 : t;
      approx(valueOf(json.layers[0].ks.r, tt * 24)[0], valueAt(rot, tt), 1e-9, `rotate at ${tt}`);
      approx(valueOf(json.layers[0].ks.p.x, tt * 24)[0], valueAt(tx, tt), 1e-9, `x at ${tt}`);
    }
  });
});

describe('lottie: what cannot be represented is baked and listed', () => {
  test('the examples name each baked item', () => {
    const fish = exportLottie(example('fish')).notes;
    assert.ok(fish.includes('Koi: path track baked to 181 keyframes of position and rotation'), fish.join('; '));
    assert.ok(fish.some((n) => /^Koi tail: rotate pingpong extrapolation unrolled/.test(n)), fish.join('; '));
    const word = exportLottie(example('word')).notes;
    assert.ok(word.some((n) => /^Letter S: opacity baked to 136 keyframes \(the opacities of Letter S and Word multiply\)/.test(n)), word.join('; '));
    assert.deepEqual(exportLottie(example('ball')).notes, []);
  });
  test('opacity that overshoots 0..1 (clamped by us) is baked', () => {
    const doc = docOf([square('a', 0, 0, 10)], [node('n', { name: 'Flash', shape: { curves: ['a'], fillRule: null } })], [
      { node: 'n', channel: 'opacity', type: 'hermite', keys: [key(0, 0, { out: 5 }), key(1, 1, { in: 0 })] }]);
    const { json, notes } = exportLottie(doc);
    assert.ok(notes.some((n) => /^Flash: opacity baked to 73 keyframes/.test(n)), notes.join('; '));
    for (let f = 0; f <= 72; f++) for (const p of paintOpacities(json.layers[0], f)) approx(p.o, poseAt(doc, f / 24).n.alpha, 1e-9);
  });
  test('a step scale beside a smooth one is baked (Lottie’s scale dimensions share keyframes)', () => {
    const doc = docOf([square('a', 0, 0, 10)], [node('n', { name: 'Pop', shape: { curves: ['a'], fillRule: null } })], [
      { node: 'n', channel: 'scale.x', type: 'step', keys: [key(0, 1), key(1, 2)] },
      { node: 'n', channel: 'scale.y', type: 'linear', keys: [key(0, 1), key(2, 2)] }]);
    const { json, notes } = exportLottie(doc);
    assert.ok(notes.some((n) => /^Pop: scale baked to 73 keyframes/.test(n)), notes.join('; '));
    for (let f = 0; f <= 72; f++) approx(layerMatrix(json, json.layers[0], f), poseAt(doc, f / 24).n.matrix, 1e-9);
  });
  test('hidden nodes and their children are left out; free curves are a static layer', () => {
    const doc = docOf([square('a', 0, 0, 10), square('b', 0, 0, 10), { ...square('free', 50, 50, 10), name: 'free' }], [
      node('h', { hidden: true, shape: { curves: ['a'], fillRule: null } }), node('k', { parent: 'h', shape: { curves: ['b'], fillRule: null } })], []);
    const { json } = exportLottie(doc);
    assert.deepEqual(json.layers.map((l) => l.nm), ['free', 'Background']);
  });
});

describe('lottie: paint fields', () => {
  const styled = () => restore({ format: 'spline-studio', version: 2,
    curves: [
      { id: 'a', name: 'A', type: 'bezier', closed: true, keys: [[0, 0], [50, 0], [50, 50]].map((p) => ({ p, continuity: 'C0' })),
        style: { stroke: '#ff000080', fill: '#00ff00cc', width: 4, opacity: 0.5, fillOpacity: 0.4, strokeOpacity: 0.3, linecap: 'square', linejoin: 'miter', dash: [6, 2, 1], dashOffset: 3 } },
      { id: 'b', name: 'B', type: 'bezier', closed: false, keys: [[0, 60], [50, 60], [50, 90]].map((p) => ({ p, continuity: 'C0' })),
        style: { stroke: '#000000', fill: '#0000ff', width: 2, linecap: 'butt', linejoin: 'bevel' } }],
    scene: { nodes: [{ id: 'n', name: 'N', opacity: 0.8, shape: { curves: ['a', 'b'] } }] } });
  test('caps lc 1/2/3, joins lj 1/2/3 with ml 4, dashes d (dash, gap, ..., offset), opacities per paint as the renderer', () => {
    const { json } = exportLottie(styled());
    const layer = json.layers.find((l) => l.nm === 'N');
    const items = layer.shapes.flatMap((g) => g.it);
    const [sb, sa] = items.filter((x) => x.ty === 'st'); // top first: B's stroke, then A's
    assert.deepEqual([sa.lc, sa.lj, sa.ml], [3, 1, 4]);
    assert.deepEqual([sb.lc, sb.lj, sb.ml], [1, 3, 4]);
    assert.deepEqual(sa.d.map((x) => [x.n, x.v.k]), [['d', 6], ['g', 2], ['d', 1], ['g', 6], ['d', 2], ['g', 1], ['o', 3]]);
    assert.equal(sb.d, undefined);
    // Node alpha 0.8 times the colour's alpha times opacity times fill or stroke opacity, in percent.
    approx(sa.o.k, 100 * 0.8 * (0x80 / 255) * 0.5 * 0.3, 1e-9);
    const [fb, fa] = items.filter((x) => x.ty === 'fl');
    approx(fa.o.k, 100 * 0.8 * (0xcc / 255) * 0.5 * 0.4, 1e-9);
    approx(fb.o.k, 80, 1e-9);
  });
  test('a filled open curve is filled (Lottie closes it for the fill) and its path stays open', () => {
    const { json } = exportLottie(styled());
    const group = json.layers.find((l) => l.nm === 'N').shapes.find((g) => g.nm === 'B fill');
    assert.ok(group, 'B has a fill group');
    assert.equal(group.it.find((x) => x.ty === 'sh').ks.k.c, false);
  });
});
