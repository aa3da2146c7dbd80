// Animated paint (docs/format.md, "Animated paint"): restore() reads and refuses paint tracks with
// the path of the bad value, setKey keys colours as placed keys, and frameOf paints a node's own
// curves with its channels' values (colours mixed in OKLab or sRGB by the track's timing).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../src/doc/restore.js';
import { setKey, removeKeys, setTrackType } from '../../../src/doc/tracks.js';
import { poseAt } from '../../../src/anim/pose.js';
import { frameOf } from '../../../src/anim/frame.js';
import { nodePaint } from '../../../src/anim/paints.js';
import { mixColours } from '../../../src/anim/oklab.js';
import { needsParts } from '../../../src/anim/player-parts.js';

const base = (tracks = []) => ({
  format: 'spline-studio', version: 3,
  curves: [
    { id: 'c1', name: 'a', type: 'bezier', closed: true, keys: [{ p: [0, 0] }, { p: [100, 0] }, { p: [100, 100] }], style: { fill: '#ff0000', stroke: '#000000', width: 2, dash: [4, 2] } },
    { id: 'c2', name: 'b', type: 'bezier', keys: [{ p: [0, 0] }, { p: [10, 10] }], style: { stroke: '#00ff00', width: 1 } },
    { id: 'c3', name: 'free', type: 'bezier', keys: [{ p: [0, 0] }, { p: [10, 10] }], style: { stroke: '#0000ff', width: 1 } },
  ],
  scene: { nodes: [{ id: 'n1', shape: { curves: ['c1', 'c2'] } }] },
  animation: { tracks },
});
const colourTrack = (extra = {}) => ({ node: 'n1', channel: 'fill.color', type: 'linear', keys: [{ time: 0, color: '#FF0000' }, { time: 2, color: '#0000ff' }], ...extra });

test('restore reads colour tracks: places filled in, colours lower-cased, srgb kept, oklab the default', () => {
  const doc = restore(base([colourTrack(), colourTrack({ channel: 'stroke.color', interpolation: 'srgb' }), { node: 'n1', channel: 'stroke.width', keys: [{ time: 0, value: 1 }] }]));
  const [f, s] = doc.animation.tracks;
  assert.deepEqual(f.keys.map((k) => [k.value, k.color]), [[0, '#ff0000'], [1, '#0000ff']]);
  assert.ok(!('interpolation' in f));
  assert.equal(s.interpolation, 'srgb');
  assert.deepEqual(restore(JSON.parse(JSON.stringify(doc))), doc);
  assert.ok(needsParts(doc));
  assert.ok(!needsParts(restore(base())));
});

test('restore refuses bad paint tracks with the path, and the caller keeps its document', () => {
  const cases = [
    [colourTrack({ keys: [{ time: 0, color: 'red' }] }), 'animation.tracks[0].keys[0].color: expected a colour "#rrggbb" or "#rrggbbaa", got "red"'],
    [colourTrack({ keys: [{ time: 0, color: '#f00' }] }), 'animation.tracks[0].keys[0].color: expected a colour "#rrggbb" or "#rrggbbaa", got "#f00"'],
    [colourTrack({ keys: [{ time: 0 }] }), 'animation.tracks[0].keys[0].color: missing; expected a colour "#rrggbb" or "#rrggbbaa"'],
    [colourTrack({ keys: [{ time: 0, value: 3, color: '#ff0000' }] }), 'animation.tracks[0].keys[0].value: expected 0: a colour key\'s value is its place among the track\'s keys (0, 1, 2, …)'],
    [colourTrack({ interpolation: 'hsl' }), 'animation.tracks[0].interpolation: expected "oklab" or "srgb"'],
    [{ node: 'n1', channel: 'fill.opacity', keys: [{ time: 0, value: 1.5 }] }, 'animation.tracks[0].keys[0].value: expected an opacity from 0 to 1 for fill.opacity, got 1.5'],
    [{ node: 'n1', channel: 'stroke.width', keys: [{ time: 0, value: -1 }] }, 'animation.tracks[0].keys[0].value: expected a width from 0 to 1000 for stroke.width, got -1'],
  ];
  for (const [track, message] of cases) {
    const raw = base([track]), before = JSON.stringify(raw);
    assert.throws(() => restore(raw), (e) => e.name === 'DocumentError' && e.message === message, message);
    assert.equal(JSON.stringify(raw), before);
  }
});

test('setKey keys colours in place order; removing and retyping keep places and colours', () => {
  let doc = restore(base());
  doc = setKey(doc, 'n1', 'fill.color', 2, '#0000FF');
  doc = setKey(doc, 'n1', 'fill.color', 0, '#f00');
  doc = setKey(doc, 'n1', 'fill.color', 1, '#00ff00ff');
  let t = doc.animation.tracks[0];
  assert.deepEqual(t.keys.map((k) => [k.time, k.value, k.color]), [[0, 0, '#ff0000'], [1, 1, '#00ff00'], [2, 2, '#0000ff']]);
  assert.throws(() => setKey(doc, 'n1', 'fill.color', 3, 'blue'), /fill\.color: expected a colour/);
  assert.throws(() => setKey(doc, 'n1', 'fill.opacity', 3, 2), /fill\.opacity: expected an opacity from 0 to 1/);
  doc = removeKeys(doc, [{ trackId: t.id, index: 0 }]);
  t = doc.animation.tracks[0];
  assert.deepEqual(t.keys.map((k) => [k.value, k.color]), [[0, '#00ff00'], [1, '#0000ff']]);
  doc = setTrackType(doc, t.id, 'bezier');
  assert.deepEqual(doc.animation.tracks[0].keys.map((k) => [k.value, k.color]), [[0, '#00ff00'], [1, '#0000ff']]);
  restore(JSON.parse(JSON.stringify(doc))); // still a valid document
});

test('frameOf paints the node\'s own curves with its channels: OKLab or sRGB mixes by the timing, free curves untouched', () => {
  let doc = restore(base([colourTrack(), colourTrack({ channel: 'stroke.color', interpolation: 'srgb' }),
    { node: 'n1', channel: 'stroke.width', type: 'linear', keys: [{ time: 0, value: 2 }, { time: 2, value: 10 }] },
    { node: 'n1', channel: 'fill.opacity', type: 'linear', keys: [{ time: 0, value: 1 }, { time: 2, value: 0 }] },
    { node: 'n1', channel: 'dash.offset', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 6 }] }]));
  for (const t of [0, 0.5, 1, 1.5, 2, 3]) {
    const frame = frameOf(doc, poseAt(doc, t), null);
    const node = frame.items.find((i) => i.id === 'n1'), free = frame.items.find((i) => i.id === 'c3');
    const w = Math.min(1, t / 2);
    for (const c of node.curves) {
      assert.equal(c.style.fill, mixColours('#ff0000', '#0000ff', w, 'oklab'), `fill at ${t}`);
      assert.equal(c.style.stroke, mixColours('#ff0000', '#0000ff', w, 'srgb'), `stroke at ${t}`);
      assert.ok(Math.abs(c.style.width - (2 + 8 * w)) < 1e-12);
      assert.ok(Math.abs(c.style.fillOpacity - (1 - w)) < 1e-12);
      assert.ok(Math.abs(c.style.dashOffset - 6 * w) < 1e-12);
    }
    assert.equal(free.curves[0], doc.curves[2]);
  }
  // The same time gives the same curve objects (the renderers' caches hold while paused).
  assert.equal(frameOf(doc, poseAt(doc, 0.5), null).items[0].curves[0], frameOf(doc, poseAt(doc, 0.5), null).items[0].curves[0]);
  assert.equal(nodePaint(doc, 'nobody', 0), null);
  // An eased track overshooting its last key stays in the gamut and in range.
  doc = restore(base([{ node: 'n1', channel: 'fill.opacity', type: 'bezier', keys: [{ time: 0, value: 0, out: [0.5, 2] }, { time: 1, value: 1 }] }]));
  const v = nodePaint(doc, 'n1', 0.5).fillOpacity;
  assert.ok(v >= 0 && v <= 1);
});

test('Export SVG at the playhead paints a node as the stage does (its colour there)', async () => {
  const { writeSvg } = await import('../../../src/editor/svg/write.js');
  const doc = restore(base([colourTrack({ interpolation: 'srgb' })]));
  const at = (t) => writeSvg(doc, { x: 0, y: 0, w: 200, h: 200 }, poseAt(doc, t), { metadata: false });
  assert.match(at(0), /fill="#ff0000"/);
  assert.match(at(1), new RegExp(`fill="${mixColours('#ff0000', '#0000ff', 0.5, 'srgb')}"`));
  assert.doesNotMatch(at(1), /fill="#ff0000"/);
});
