// The animated SVG export (src/anim/export/svganim.js): SMIL timing attributes that SMIL accepts
// (keyTimes from 0 to 1, never decreasing; one keySpline per interval, every control in [0, 1]),
// group chains whose transforms, composed at a time by SMIL's rules, equal poseAt's world
// matrices; pieces cut into the unit square that still reproduce valueAt; notes.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { exportAnimatedSvg, smilPieces } from '../../../src/anim/export/svganim.js';
import { cover, piecesValue, easingOf } from '../../../src/anim/export/timeline-segments.js';
import { restore } from '../../../src/doc/restore.js';
import { poseAt, valueAt } from '../../../src/anim/index.js';
import { ease } from './lottie-eval.js';
import { approx } from '../helpers.js';

const example = (name) => restore(readFileSync(new URL(`../../../examples/${name}.json`, import.meta.url), 'utf8'));
const attr = (tag, name) => new RegExp(`\\b${name}="([^"]*)"`).exec(tag)?.[1];
const list = (s) => s.split(';').map((x) => x.trim());

// SMIL's value of an animation at a time t (paused document time) with calcMode spline.
function smilValue(tag, t) {
  const dur = parseFloat(attr(tag, 'dur')), loop = attr(tag, 'repeatCount') === 'indefinite';
  let x = t / dur;
  if (loop) x -= Math.floor(x); else x = Math.min(1, x);
  const values = list(attr(tag, 'values')).map((v) => v.split(/[\s,]+/).map(Number));
  const times = list(attr(tag, 'keyTimes')).map(Number), splines = list(attr(tag, 'keySplines')).map((s) => s.split(/\s+/).map(Number));
  let i = 0;
  while (i + 1 < times.length - 1 && times[i + 1] <= x) i++;
  if (x >= times[times.length - 1]) return values[values.length - 1];
  const span = times[i + 1] - times[i];
  const u = span > 0 ? ease(...splines[i], (x - times[i]) / span) : 1;
  return values[i].map((v, k) => v + (values[i + 1][k] - v) * u);
}

const mul = (A, B) => [A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1], A[0] * B[2] + A[2] * B[3],
  A[1] * B[2] + A[3] * B[3], A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5]];
function transformOf(type, v) {
  if (type === 'translate') return [1, 0, 0, 1, v[0], v[1] ?? 0];
  if (type === 'scale') return [v[0], 0, 0, v[1] ?? v[0], 0, 0];
  if (type === 'rotate') { const a = (v[0] * Math.PI) / 180; return [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0]; }
  throw new Error(type);
}
const parseTransform = (s) => [...s.matchAll(/(\w+)\(([^)]*)\)/g)].map(([, type, args]) => transformOf(type, args.trim().split(/[\s,]+/).map(Number))).reduce(mul, [1, 0, 0, 1, 0, 0]);

/** The matrix of a node's group chain at time t: static transforms and additive animations. */
function chainMatrix(svg, nodeId, t) {
  const start = svg.indexOf(`<g data-node="${nodeId}">`);
  assert.ok(start >= 0, `a group for ${nodeId}`);
  const end = svg.indexOf('<path', start);
  const tags = svg.slice(start, end).match(/<g[^>]*>|<animateTransform[^>]*\/>/g);
  let m = [1, 0, 0, 1, 0, 0];
  for (const tag of tags) {
    if (tag.startsWith('<g')) { const tr = attr(tag, 'transform'); if (tr) m = mul(m, parseTransform(tr)); continue; }
    assert.equal(attr(tag, 'additive'), 'sum');
    m = mul(m, transformOf(attr(tag, 'type'), smilValue(tag, t)));
  }
  return m;
}

describe('animated svg: SMIL attributes', () => {
  test('keyTimes run 0..1 without going back; one keySpline per interval, all in [0, 1]; one value per key time', () => {
    for (const name of ['fish', 'ball', 'word']) {
      const { svg } = exportAnimatedSvg(example(name));
      const anims = svg.match(/<animate(Transform)?\b[^>]*\/>/g);
      assert.ok(anims.length > 5, `${name}: animations`);
      for (const a of anims) {
        const kt = list(attr(a, 'keyTimes')).map(Number), ks = list(attr(a, 'keySplines')), vs = list(attr(a, 'values'));
        assert.equal(kt[0], 0); assert.equal(kt[kt.length - 1], 1);
        for (let i = 1; i < kt.length; i++) assert.ok(kt[i] >= kt[i - 1], `${name}: keyTimes ${kt[i - 1]} then ${kt[i]}`);
        assert.equal(vs.length, kt.length);
        assert.equal(ks.length, kt.length - 1);
        for (const s of ks) for (const v of s.split(' ').map(Number)) assert.ok(v >= 0 && v <= 1, `${name}: keySpline ${s}`);
        assert.equal(attr(a, 'calcMode'), 'spline');
        assert.equal(attr(a, 'repeatCount'), 'indefinite', 'the examples loop');
      }
      assert.equal((svg.match(/<g\b/g) ?? []).length, (svg.match(/<\/g>/g) ?? []).length, 'groups balanced');
      assert.doesNotMatch(svg, /href|<script|url\(/, 'self-contained, no references');
    }
  });
  test('a document that does not loop freezes at its end', () => {
    const doc = example('ball');
    const { svg } = exportAnimatedSvg({ ...doc, animation: { ...doc.animation, loop: false } });
    assert.doesNotMatch(svg, /repeatCount/);
    assert.match(svg, /fill="freeze"/);
  });
  test('even-odd compounds keep their rule', () => {
    const { svg } = exportAnimatedSvg(example('word'));
    assert.equal((svg.match(/fill-rule="evenodd"/g) ?? []).length, 2, 'p and e');
  });
});

describe('animated svg: transforms and values', () => {
  test('group chains composed by SMIL equal the world matrices at frames and between them', () => {
    for (const name of ['ball', 'word', 'fish']) {
      const doc = example(name), { svg } = exportAnimatedSvg(doc);
      const fps = doc.animation.fps, drawn = doc.scene.nodes.filter((n) => n.shape.curves.length);
      for (let f = 0; f < doc.animation.duration * fps; f += name === 'fish' ? 1 : 0.5) {
        const t = f / fps, pose = poseAt(doc, t);
        // Baked channels (the koi's path) are exact at frames only; values are written to 1e-6.
        if (name === 'fish' && !Number.isInteger(f)) continue;
        for (const n of drawn) approx(chainMatrix(svg, n.id, t), pose[n.id].matrix, 2e-6, `${name} ${n.id} at ${t}`);
      }
    }
  });
  test('pieces cut for SMIL stay exact: every type, overshooting bezier and hermite, to 1e-9', () => {
    const key = (time, value, more = {}) => ({ time, value, continuity: 'C1', ...more });
    const tracks = [
      { type: 'bezier', keys: [key(0, 0, { in: [0, 0], out: [0.3, 140] }), key(1, 100, { in: [0.7, 130], out: [1.4, 80] }), key(2, 40, { in: [1.8, 40] })] },
      { type: 'hermite', keys: [key(0, 0, { out: 400 }), key(1, 0, { in: -300, out: 50 }), key(3, 10, { in: 0 })] },
      { type: 'catmull-rom', keys: [key(0, 0), key(0.5, 10), key(1, -10), key(2, 30)] },
      { type: 'bspline', keys: [key(0, 0), key(1, 10), key(2, -5), key(3, 0)] },
      { type: 'linear', keys: [key(0, 0, { continuity: 'C0' }), key(1.5, 3, { continuity: 'C0' })] },
    ].map((t, i) => ({ id: `t${i}`, node: 'n', channel: 'rotate', extrapolate: 'pingpong', ...t }));
    for (const tr of tracks) {
      const pieces = smilPieces(cover(tr, 0, 5).pieces);
      for (const p of pieces) for (const v of easingOf(p) ?? []) assert.ok(v >= -1e-9 && v <= 1 + 1e-9, `${tr.type}: control ${v}`);
      for (let i = 0; i <= 500; i++) { const t = i / 100; approx(piecesValue(pieces, t), valueAt(tr, t), 1e-9, `${tr.type} at ${t}`); }
    }
  });
  test('paint opacities: static alpha is written, animated alpha is an animate of fill- and stroke-opacity', () => {
    const { svg } = exportAnimatedSvg(example('ball'));
    // The shadow fades: its colour's alpha (0x80) times its animated opacity.
    assert.match(svg, /fill="#78350f" stroke="none"><animate attributeName="fill-opacity"/);
    // The ball's skin: opaque and not faded, no opacity written.
    assert.match(svg, /fill="#ef4444" stroke="none">?/);
    assert.ok(!/<g[^>]*\bopacity=/.test(svg), 'no group opacity (ours is per paint)');
  });
});

describe('animated svg: notes', () => {
  test('list the path track and the multiplied opacities that were baked, the pingpong unrolled', () => {
    const fish = exportAnimatedSvg(example('fish')).notes;
    assert.ok(fish.includes('Koi: path track baked to 181 keyframes of position and rotation'), fish.join('; '));
    assert.ok(fish.some((n) => /^Koi tail: rotate pingpong extrapolation unrolled/.test(n)));
    const word = exportAnimatedSvg(example('word')).notes;
    assert.equal(word.filter((n) => /opacity baked/.test(n)).length, 7);
  });
});

describe('animated svg: paint fields', () => {
  const doc = () => restore({ format: 'spline-studio', version: 2,
    curves: [
      { id: 'a', name: 'A', type: 'bezier', closed: true, keys: [[0, 0], [50, 0], [50, 50]].map((p) => ({ p, continuity: 'C0' })),
        style: { stroke: '#ff000080', fill: '#00ff00cc', width: 4, opacity: 0.5, fillOpacity: 0.4, strokeOpacity: 0.3, linecap: 'square', linejoin: 'miter', dash: [6, 2, 1], dashOffset: 3 } },
      { id: 'b', name: 'B', type: 'bezier', closed: false, keys: [[0, 60], [50, 60], [50, 90]].map((p) => ({ p, continuity: 'C0' })),
        style: { stroke: '#000000', fill: '#0000ff', width: 2, linecap: 'butt', linejoin: 'bevel' } }],
    scene: { nodes: [{ id: 'n', name: 'N', opacity: 0.8, shape: { curves: ['a', 'b'] } }] } });
  const paths = (svg) => svg.match(/<path [^>]*>/g);
  test('caps, joins (miter limit 4), dashes and offset are SVG attributes; opacities multiply per paint as in the renderer', () => {
    const [fa, sa, fb, sb] = paths(exportAnimatedSvg(doc()).svg);
    assert.equal(attr(sa, 'stroke-linecap'), 'square');
    assert.equal(attr(sa, 'stroke-linejoin'), 'miter');
    assert.equal(attr(sa, 'stroke-miterlimit'), '4');
    assert.equal(attr(sa, 'stroke-dasharray'), '6 2 1 6 2 1');
    assert.equal(attr(sa, 'stroke-dashoffset'), '3');
    approx(Number(attr(sa, 'stroke-opacity')), 0.8 * (0x80 / 255) * 0.5 * 0.3, 1e-6);
    approx(Number(attr(fa, 'fill-opacity')), 0.8 * (0xcc / 255) * 0.5 * 0.4, 1e-6);
    assert.deepEqual([attr(sb, 'stroke-linecap'), attr(sb, 'stroke-linejoin'), attr(sb, 'stroke-miterlimit'), attr(sb, 'stroke-dasharray')], ['butt', 'bevel', undefined, undefined]);
    // The open curve is filled (SVG closes it for the fill only): its path has no Z.
    assert.equal(attr(fb, 'fill'), '#0000ff');
    assert.ok(!/z/i.test(attr(fb, 'd')));
  });
});
