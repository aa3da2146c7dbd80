// Trim paths in the document (issue 17): restore() reads node.trim and the trim.* tracks, refuses
// a start or end outside 0..1 (stored or keyed) and a bad mode with the path, takes any finite
// offset; setTrim and writeOn as commands; the pose carries the trim and frameOf draws the
// trimmed pieces.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { approx } from '../helpers.js';
import { restore } from '../../../src/doc/restore.js';
import { DocumentError } from '../../../src/doc/readers.js';
import { setTrim, writeOn, WRITE_ON_STAGGER, DEFAULT_TRIM } from '../../../src/doc/trim.js';
import { poseAt, channelValue } from '../../../src/anim/pose.js';
import { frameOf } from '../../../src/anim/frame.js';
import { length } from '../../../src/splines/measure.js';
import { writeChannels, keyChannels } from '../../../src/editor/animator/keying.js';

const line = (id, x) => ({ id, type: 'bezier', closed: false, keys: [{ p: [x, 0] }, { p: [x, 100] }] });
const base = (nodes, tracks = []) => ({
  format: 'spline-studio', version: 3, curves: [line('a', 0), line('b', 10)],
  scene: { nodes: nodes ?? [{ id: 'n', name: 'n', shape: { curves: ['a', 'b'] } }] }, animation: { duration: 5, tracks },
});
const node = (trim) => [{ id: 'n', name: 'n', shape: { curves: ['a', 'b'] }, trim }];

describe('restore() and trims', () => {
  test('node.trim in normal form (defaults filled), kept only when present; offsets any finite number', () => {
    const doc = restore(base(node({ end: 0.25, offset: -3.75 })));
    assert.deepEqual(doc.scene.nodes[0].trim, { start: 0, end: 0.25, offset: -3.75, mode: 'individually' });
    assert.equal('trim' in restore(base()).scene.nodes[0], false);
    assert.deepEqual(restore(doc), doc);
    assert.equal(restore(base(node({ mode: 'simultaneously' }))).scene.nodes[0].trim.mode, 'simultaneously');
  });
  const bad = [
    [node({ start: 1.5 }), [], 'scene.nodes[0].trim.start: expected a fraction from 0 to 1 of the path\'s length for trim.start, got 1.5'],
    [node({ end: -0.1 }), [], 'scene.nodes[0].trim.end: expected a fraction from 0 to 1 of the path\'s length for trim.end, got -0.1'],
    [node({ offset: Infinity }), [], 'scene.nodes[0].trim.offset: expected a finite number'],
    [node({ mode: 'together' }), [], 'scene.nodes[0].trim.mode: expected "individually" or "simultaneously", got "together"'],
    [node(7), [], 'scene.nodes[0].trim: expected an object { start, end, offset, mode }'],
    [undefined, [{ node: 'n', channel: 'trim.end', keys: [{ time: 0, value: 0 }, { time: 1, value: 2 }] }], 'animation.tracks[0].keys[1].value: expected a fraction from 0 to 1 of the path\'s length for trim.end, got 2'],
  ];
  for (const [nodes, tracks, message] of bad) {
    test(`refused with the path: ${message.split(':')[0]}`, () => {
      const input = base(nodes, tracks), before = JSON.stringify(input);
      assert.throws(() => restore(input), (e) => e instanceof DocumentError && e.message.startsWith(message.split(' got')[0]) && e.message === message || assert.fail(e.message));
      assert.equal(JSON.stringify(input), before, 'the input is not changed');
    });
  }
  test('an offset track takes any finite value; trim tracks round-trip', () => {
    const doc = restore(base(undefined, [{ node: 'n', channel: 'trim.offset', keys: [{ time: 0, value: -2 }, { time: 1, value: 7.5 }] }]));
    assert.deepEqual(doc.animation.tracks[0].keys.map((k) => k.value), [-2, 7.5]);
    assert.deepEqual(restore(JSON.parse(JSON.stringify(doc))), doc);
  });
});

test('setTrim stores values and refuses what restore refuses', () => {
  const doc = restore(base());
  const out = setTrim(doc, 'n', { end: 0.5, mode: 'simultaneously' });
  assert.deepEqual(out.scene.nodes[0].trim, { ...DEFAULT_TRIM, end: 0.5, mode: 'simultaneously' });
  assert.equal(doc.scene.nodes[0].trim, undefined, 'the old document is unchanged');
  assert.throws(() => setTrim(doc, 'n', { start: 2 }), RangeError);
  assert.throws(() => setTrim(doc, 'n', { mode: 'x' }), RangeError);
  assert.deepEqual(restore(out), out);
});

test('writeOn keys trim.end 0 -> 1 over a second from the time, staggered per node; again replaces, not stacks', () => {
  const raw = base([{ id: 'p', name: 'word' }, { id: 'n1', name: 'S', parent: 'p', shape: { curves: ['a'] } }, { id: 'n2', name: 'p', parent: 'p', shape: { curves: ['b'] } }]);
  const doc = restore(raw);
  const out = writeOn(doc, ['n1', 'n2'], 0.5);
  const keys = (id) => out.animation.tracks.find((t) => t.node === id && t.channel === 'trim.end').keys.map((k) => [k.time, k.value]);
  assert.deepEqual(keys('n1'), [[0.5, 0], [1.5, 1]]);
  assert.deepEqual(keys('n2'), [[0.5 + WRITE_ON_STAGGER, 0], [1.5 + WRITE_ON_STAGGER, 1]]);
  assert.deepEqual(writeOn(out, ['n1', 'n2'], 0.5), out);
  assert.deepEqual(restore(out), out);
  // Half-way through n1's second, half of each of its curves' lengths is drawn (linear keys).
  const t = 1, pose = poseAt(out, t);
  assert.equal(channelValue(out, 'n1', 'trim.end', t), 0.5);
  const item = frameOf(out, pose, [1, 0, 0, 1, 0, 0]).items.find((i) => i.id === 'n1');
  approx(length(item.curves[0]), 50, 1e-9);
});

test('the pose carries a trim only for a node that has one; frameOf draws its pieces, simultaneously as one path', () => {
  const plain = restore(base());
  assert.equal(poseAt(plain, 0).n.trim, undefined);
  const one = restore(base(node({ end: 0.75, mode: 'simultaneously' })));
  assert.deepEqual(poseAt(one, 0).n.trim, { start: 0, end: 0.75, offset: 0, mode: 'simultaneously' });
  const item = frameOf(one, poseAt(one, 0), [1, 0, 0, 1, 0, 0]).items[0];
  // 200 units in all: a (100) whole, b half.
  assert.equal(item.curves[0], one.curves[0]);
  approx(length(item.curves[1]), 50, 1e-9);
  const each = restore(base(node({ end: 0.75 })));
  const items = frameOf(each, poseAt(each, 0), [1, 0, 0, 1, 0, 0]).items[0].curves;
  approx(items.map((c) => length(c)), [75, 75], 1e-9);
  // Nothing drawn: the node's item is left out.
  const none = restore(base(node({ end: 0 })));
  assert.equal(frameOf(none, poseAt(none, 0), [1, 0, 0, 1, 0, 0]).items.length, 0);
});

test('keying: a trim field writes the stored trim (not animated) or a key (animated); K keys a trim away from the whole path', () => {
  const doc = restore(base());
  const stored = writeChannels(doc, 'n', { 'trim.end': 0.4 }, { time: 1 });
  assert.equal(stored.scene.nodes[0].trim.end, 0.4);
  assert.equal(stored.animation.tracks.length, 0);
  const keyed = writeChannels(doc, 'n', { 'trim.start': 0.2 }, { time: 1, autoKey: true });
  assert.deepEqual(keyed.animation.tracks[0].keys.map((k) => [k.time, k.value]), [[1, 0.2]]);
  assert.deepEqual(keyChannels(stored, 'n', 0).channels, ['trim.end']);
  assert.deepEqual(keyChannels(doc, 'n', 0, { all: true }).channels.filter((c) => c.startsWith('trim')), []);
});

test('Export SVG at the playhead writes the trimmed paths (the stage\'s pieces), the document whole in its metadata', async () => {
  const { writeSvg } = await import('../../../src/editor/svg/write.js');
  const doc = restore(base(node({ end: 0.5 })));
  const svg = writeSvg(doc, { x: 0, y: 0, w: 100, h: 100 }, poseAt(doc, 0));
  const ds = [...svg.matchAll(/<path id="[ab]" d="([^"]+)"/g)].map((m) => m[1]);
  assert.deepEqual(ds, ['M0 0 C0 0 0 25 0 50', 'M10 0 C10 0 10 25 10 50']);
  assert.match(svg, /&quot;trim&quot;:\{&quot;start&quot;:0,&quot;end&quot;:0.5/);
});

describe('exports of trims, read back independently', () => {
  const doc = () => restore({
    ...base(node({ mode: 'individually' })),
    animation: { duration: 2, fps: 30, tracks: [
      { node: 'n', channel: 'trim.end', type: 'bezier', keys: [{ time: 0, value: 0.1 }, { time: 1.5, value: 0.9 }] },
      { node: 'n', channel: 'trim.offset', type: 'linear', keys: [{ time: 0, value: -0.5 }, { time: 2, value: 1.25 }] },
    ] },
  });
  test('Lottie: one tm per path, its s, e, o keyframes our trim channels at every time (percent, degrees; lottie-eval.js)', async () => {
    const { exportLottie } = await import('../../../src/anim/export/lottie.js');
    const { valueOf } = await import('../anim/lottie-eval.js');
    const d = doc(), { json } = exportLottie(d);
    const tms = [];
    const walk = (items) => { for (const it of items ?? []) { if (it.ty === 'tm') tms.push(it); if (it.it) walk(it.it); } };
    for (const l of json.layers) walk(l.shapes);
    assert.equal(tms.length, 2, 'one per stroked path');
    for (const tm of tms) {
      assert.equal(tm.m, 1);
      for (let f = 0; f <= 60; f += 0.5) {
        const t = f / 30;
        approx(valueOf(tm.e, f) / 100, channelValue(d, 'n', 'trim.end', t), 1e-9, `end at ${t}`);
        approx(valueOf(tm.o, f) / 360, channelValue(d, 'n', 'trim.offset', t), 1e-9, `offset at ${t}`);
        approx(valueOf(tm.s, f) / 100, 0, 1e-12, 'start');
      }
    }
  });
  test('animated SVG: a trimmed stroke is its whole path (pathLength 1) with dashes per frame that show exactly the trim', async () => {
    const { exportAnimatedSvg } = await import('../../../src/anim/export/svganim.js');
    const { trimIntervals } = await import('../../../src/splines/trim.js');
    const d = doc(), { svg, notes } = exportAnimatedSvg(d);
    assert.ok(notes.some((n) => /n: trim paths baked to 61 keyframes \(stroke-dasharray and stroke-dashoffset per frame\)/.test(n)), notes.join('\n'));
    const path = /<path fill="none"[^>]*pathLength="1"[^>]*>(.*?)<\/path>/s.exec(svg);
    assert.ok(path, 'a trimmed stroke');
    const arrays = /attributeName="stroke-dasharray" values="([^"]+)"/.exec(path[1])[1].split(';');
    const offsets = /attributeName="stroke-dashoffset" values="([^"]+)"/.exec(path[1])[1].split(';');
    assert.equal(arrays.length, 61);
    // Dashes [d0 g0 d1 g1] shifted by the offset: the covered fractions of the path are the trim's.
    arrays.forEach((a, i) => {
      const [d0, g0, d1] = a.split(' ').map(Number), off = -Number(offsets[i]);
      const shown = [[off, off + d0], [off + d0 + g0, off + d0 + g0 + d1]].filter(([x, y]) => y > x).map(([x, y]) => [x, Math.min(1, y)]);
      const want = trimIntervals(0, channelValue(d, 'n', 'trim.end', i / 30), channelValue(d, 'n', 'trim.offset', i / 30));
      const order = (list) => list.slice().sort((p, q) => p[0] - q[0]).flat();
      approx(order(shown), order(want), 1e-8, `frame ${i}`);
    });
  });
});
