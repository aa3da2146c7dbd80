// Key markers (src/editor/markers.js): where a stamped marker lands, how the batches' coverage is
// composited, and that a context which is not a canvas gets the markers as paths, each at its
// key. The pixels of stamped markers against the path are compared in Chromium
// (tests/e2e/raster.test.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { placement, composite, drawMarkers, markerPath, SHAPE, PHASES_X, PHASES_Y, STAMP_AT, shapeOf } from '../../../src/editor/markers.js';
import { RecordingContext, rng } from '../helpers.js';

test('placement: the stamped centre is within 1/16 pixel across and 1/8 down of the exact one, at a phase of the sprite grid', () => {
  const rand = rng(11);
  for (let k = 0; k < 20000; k++) {
    const X = (rand() - 0.5) * 5000, Y = (rand() - 0.5) * 5000;
    const { ix, iy, fx, fy } = placement(X, Y);
    assert.ok(Number.isInteger(ix) && Number.isInteger(iy));
    assert.ok(Number.isInteger(fx * PHASES_X) && fx >= 0 && fx < 1, `fx ${fx}`);
    assert.ok(Number.isInteger(fy * PHASES_Y) && fy >= 0 && fy < 1, `fy ${fy}`);
    assert.ok(Math.abs(ix + fx - X) <= 1 / (2 * PHASES_X) + 1e-9, `x ${X} -> ${ix + fx}`);
    assert.ok(Math.abs(iy + fy - Y) <= 1 / (2 * PHASES_Y) + 1e-9, `y ${Y} -> ${iy + fy}`);
  }
  // Down, halves round up, as Skia's scan converter places a path's edges (a quarter-pixel grid).
  assert.deepEqual(placement(3, 10.125), { ix: 3, iy: 10, fx: 0, fy: 0.25 });
  assert.deepEqual(placement(-0.01, -0.01), { ix: 0, iy: 0, fx: 0, fy: 0 });
  assert.deepEqual(placement(-0.1, -0.2), { ix: -1, iy: -1, fx: 0.875, fy: 0.75 });
});

// A buffer as stampMarkers keeps it: one coverage channel per paint, and the pixels it writes.
function buffer(w, h, channels) {
  return { w, h, channels: channels.map((c) => Uint8Array.from(c)), pixels: new Uint32Array(w * h) };
}
const rgba = (word) => [word & 255, (word >>> 8) & 255, (word >>> 16) & 255, word >>> 24];

// Source-over of straight-alpha colours onto transparent, the definition the composite follows.
function over(layers) {
  let r = 0, g = 0, b = 0, a = 0;
  for (const [[cr, cg, cb], alpha] of layers) {
    const k = alpha / 255;
    r = cr * k + r * (1 - k); g = cg * k + g * (1 - k); b = cb * k + b * (1 - k); a = k + a * (1 - k);
  }
  return a ? [r / a, g / a, b / a, a * 255] : [0, 0, 0, 0];
}

test('composite: each pixel is the paints source-over in order (one paint: its colour at its coverage), and the channels are left clear', () => {
  const white = [255, 255, 255], blue = [37, 99, 235], red = [220, 38, 38];
  const cases = [
    [[blue], [[0, 255, 128, 1, 0, 7, 200, 255, 9]]],
    [[white, blue], [[0, 255, 255, 128, 0, 40, 0, 255, 3], [0, 0, 96, 128, 255, 200, 0, 0, 250]]],
    [[white, blue, red], [[255, 0, 128, 64, 255, 255, 0, 33, 1], [0, 255, 128, 64, 100, 0, 0, 0, 2], [0, 0, 128, 64, 200, 9, 0, 77, 255]]],
    // One colour twice (the dense keys' dots under the selected keys): a over b.
    [[blue, blue], [[0, 255, 128, 64, 200, 0, 255, 1, 90], [255, 0, 128, 64, 100, 0, 255, 1, 90]]],
  ];
  for (const [paints, channels] of cases) {
    const W = channels[0].length, buf = buffer(W, 1, channels);
    composite(buf, paints, [0, 0, W, 1]);
    for (let j = 0; j < W; j++) {
      const want = over(paints.map((p, k) => [p, channels[k][j]]));
      const got = rgba(buf.pixels[j]);
      if (want[3] === 0) { assert.equal(buf.pixels[j], 0, `pixel ${j} transparent`); continue; }
      for (let c = 0; c < 4; c++) assert.ok(Math.abs(got[c] - want[c]) <= 1, `paints ${paints.length}, pixel ${j}, channel ${c}: ${got} vs ${want.map(Math.round)}`);
    }
    for (const ch of buf.channels) assert.ok(ch.every((v) => v === 0), 'channels cleared');
  }
});

test('composite: only the box is written, four blank pixels at a time or one by one alike', () => {
  const W = 13, H = 3, c = new Array(W * H).fill(0);
  c[W + 2] = 200; c[W + 9] = 17; c[2 * W + 12] = 255;
  const buf = buffer(W, H, [c, new Array(W * H).fill(0)]);
  buf.pixels.fill(0xdeadbeef);
  composite(buf, [[1, 2, 3], [4, 5, 6]], [1, 1, 13, 3]);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const v = buf.pixels[y * W + x];
      if (y < 1 || x < 1) assert.equal(v, 0xdeadbeef, `outside the box at ${x},${y}`);
      else if (c[y * W + x]) assert.deepEqual(rgba(v), [1, 2, 3, c[y * W + x]]);
      else assert.equal(v, 0, `blank at ${x},${y}`);
    }
  }
});

test('a context that is not a canvas gets every batch as one path, filled then stroked, each marker at its position, however many', () => {
  const rand = rng(5), items = [];
  const n = STAMP_AT * 3;
  for (let i = 0; i < n; i++) items.push(rand() * 800, rand() * 600, [SHAPE.square, SHAPE.diamond, SHAPE.circle, SHAPE.dot, SHAPE.hexagon][i % 5]);
  const ctx = new RecordingContext();
  drawMarkers(ctx, [{ fill: '#ffffff', stroke: '#2563eb', lineWidth: 1.5, r: 4, items }, { fill: '#2563eb', stroke: null, lineWidth: 1.5, r: 5, items: [1, 2, SHAPE.circle] }], 2);
  assert.deepEqual(ctx.ops.map((o) => [o.op, o.style]), [['fill', '#ffffff'], ['stroke', '#2563eb'], ['fill', '#2563eb']]);
  assert.deepEqual(ctx.ops[0].transform, [2, 0, 0, 2, 0, 0]);
  const shapes = RecordingContext.shapes(ctx.ops[0]);
  assert.equal(shapes.length, n);
  const kinds = { [SHAPE.square]: ['rect', 8], [SHAPE.diamond]: ['diamond', 2 * 4 * 1.35], [SHAPE.circle]: ['circle', 8], [SHAPE.dot]: ['rect', 3], [SHAPE.hexagon]: ['path', 2 * 4 * 1.2 * Math.cos(Math.PI / 6)] };
  for (let i = 0; i < n; i++) {
    const s = shapes[i], [kind, size] = kinds[items[3 * i + 2]];
    assert.equal(s.kind, kind);
    assert.ok(Math.abs(s.centre[0] - items[3 * i]) < 1e-9 && Math.abs(s.centre[1] - items[3 * i + 1]) < 1e-9, `marker ${i} at its key`);
    assert.ok(Math.abs(s.size[0] - size) < 1e-9, `marker ${i} size`);
  }
});

test('shapes: a corner key is a square, an aligned key a diamond, a curvature-matching key a hexagon, any other a circle', () => {
  assert.equal(shapeOf('C0'), SHAPE.square);
  assert.equal(shapeOf('G1'), SHAPE.diamond);
  assert.equal(shapeOf('G2'), SHAPE.hexagon);
  for (const c of ['C1', 'C2', undefined]) assert.equal(shapeOf(c), SHAPE.circle);
  const ctx = new RecordingContext();
  markerPath(ctx, 10, 20, SHAPE.dot, 5);
  assert.deepEqual(ctx.path, [['R', 8.5, 18.5, 3, 3]]);
});
