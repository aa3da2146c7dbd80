// Hit testing in screen space: tolerances are CSS pixels at every zoom; precedence is handles of
// the selected curve, its keys, any visible curve's stroke (top-most first), then the inside of
// filled closed curves.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  hitTest, handleKeys, handleSides, nearestKey, keysInBox, insideCurve, KEY_RADIUS, CURVE_TOLERANCE, MAX_HANDLE_KEYS,
} from '../../../src/editor/hit.js';
import { worldToScreen, createCamera } from '../../../src/editor/camera.js';
import { restore } from '../../../src/doc/restore.js';
import { pointAt, tangentAt } from '../../../src/splines/index.js';
import { makeCurve } from '../helpers.js';

const docOf = (...curves) => restore({ format: 'spline-studio', version: 1, curves });
const none = { curveId: null, keys: [] };

// An open Bezier curve of three keys along y = 100 with 40-unit handles.
const wave = (id = 'c1', dy = 0) => makeCurve('bezier', [
  { p: [100, 100 + dy], in: [60, 100 + dy], out: [140, 60 + dy], continuity: 'C0' },
  { p: [200, 100 + dy], in: [160, 140 + dy], out: [240, 60 + dy], continuity: 'C1' },
  { p: [300, 100 + dy], in: [260, 140 + dy], out: [340, 100 + dy], continuity: 'C0' },
], { id, name: id });

// A closed square-ish Catmull-Rom loop around (500, 300).
const loop = (fill = '#88ccff', id = 'c2') => ({
  ...makeCurve('catmull-rom', [{ p: [400, 200] }, { p: [600, 200] }, { p: [600, 400] }, { p: [400, 400] }], { id, closed: true }),
  style: { stroke: '#000000', fill, width: 2 },
});

const CAMERAS = [createCamera(), createCamera(-100, 40, 2), createCamera(300, 50, 0.5), createCamera(150, 80, 8)];
const hitAt = (doc, sel, cam, w, off = [0, 0]) => {
  const s = worldToScreen(cam, w);
  return hitTest(doc, sel, cam, [s[0] + off[0], s[1] + off[1]]);
};

describe('hit: keys and handles', () => {
  test('a key of the selected curve is hit within KEY_RADIUS screen pixels at every zoom', () => {
    const doc = docOf(wave());
    for (const cam of CAMERAS) {
      const sel = { curveId: 'c1', keys: [] };
      assert.deepEqual(hitAt(doc, sel, cam, [300, 100], [0, 0]), { kind: 'key', curveId: 'c1', index: 2 }, JSON.stringify(cam));
      assert.deepEqual(hitAt(doc, sel, cam, [300, 100], [KEY_RADIUS - 0.5, 0])?.kind, 'key');
      assert.notEqual(hitAt(doc, sel, cam, [300, 100], [KEY_RADIUS + 0.5, 0])?.kind, 'key');
    }
  });

  test('keys of a curve that is not selected are not hit (its stroke is)', () => {
    const doc = docOf(wave());
    const hit = hitAt(doc, none, createCamera(), [300, 100]);
    assert.equal(hit.kind, 'segment');
    assert.equal(hit.curveId, 'c1');
  });

  test('the handles of the selected keys and their neighbours are hit, within the same radius', () => {
    const doc = docOf(wave());
    const sel = { curveId: 'c1', keys: [1] };
    for (const cam of CAMERAS) {
      assert.deepEqual(hitAt(doc, sel, cam, [240, 60]), { kind: 'handle', curveId: 'c1', index: 1, side: 'out' });
      assert.deepEqual(hitAt(doc, sel, cam, [160, 140], [0, KEY_RADIUS - 1]), { kind: 'handle', curveId: 'c1', index: 1, side: 'in' });
      assert.deepEqual(hitAt(doc, sel, cam, [140, 60]), { kind: 'handle', curveId: 'c1', index: 0, side: 'out' }, 'a neighbour\'s handle');
    }
  });

  test('handles of keys far from the selection are not shown, so not hit', () => {
    const doc = docOf(wave());
    const hit = hitAt(doc, { curveId: 'c1', keys: [0] }, createCamera(), [260, 140]);
    assert.notEqual(hit?.kind, 'handle');
  });

  test('a key wins over a handle lying on it (a retracted handle)', () => {
    const doc = docOf(makeCurve('bezier', [
      { p: [100, 100], in: [100, 100], out: [100, 100], continuity: 'C0' },
      { p: [200, 100], in: [200, 100], out: [200, 100], continuity: 'C0' },
    ]));
    assert.deepEqual(hitAt(doc, { curveId: 'c1', keys: [0, 1] }, createCamera(), [100, 100], [2, 1]), { kind: 'key', curveId: 'c1', index: 0 });
  });

  test('handleKeys: the selected keys and their neighbours; a closed curve wraps around', () => {
    const open = makeCurve('bezier', wave().keys.concat(wave('x', 300).keys));
    assert.deepEqual(handleKeys(open, [0]), [0, 1]);
    assert.deepEqual(handleKeys(open, [3]), [2, 3, 4]);
    assert.deepEqual(handleKeys(open, [5]), [4, 5]);
    assert.deepEqual(handleKeys({ ...open, closed: true }, [0]), [0, 1, 5]);
    assert.deepEqual(handleKeys(makeCurve('bspline', [{ p: [0, 0] }, { p: [1, 1] }]), [0]), [], 'no handles on a B-spline');
  });

  test('regression: handleKeys shows no handles past MAX_HANDLE_KEYS selected keys (Ctrl+A on 10,000 Bezier keys drew 20,000)', () => {
    const keys = Array.from({ length: 2 * MAX_HANDLE_KEYS }, (_, i) => ({ p: [i, 0], in: [i - 0.3, 1], out: [i + 0.3, -1], continuity: 'C1' }));
    const c = makeCurve('bezier', keys);
    const some = Array.from({ length: MAX_HANDLE_KEYS }, (_, i) => i);
    assert.equal(handleKeys(c, some).length, MAX_HANDLE_KEYS + 1, 'up to the limit: the keys and a neighbour');
    assert.deepEqual(handleKeys(c, keys.map((_, i) => i)), []);
  });

  test('handleSides: the ends of an open curve have only their inner handle', () => {
    const c = wave();
    assert.deepEqual(handleSides(c, 0), ['out']);
    assert.deepEqual(handleSides(c, 1), ['in', 'out']);
    assert.deepEqual(handleSides(c, 2), ['in']);
    assert.deepEqual(handleSides({ ...c, closed: true }, 0), ['in', 'out']);
  });

  test('nearestKey picks the closest key within the radius, or null', () => {
    const cam = createCamera(-100, 40, 2);
    const c = wave();
    const s = worldToScreen(cam, [200, 100]);
    assert.equal(nearestKey(c, cam, [s[0] + 3, s[1]]).index, 1);
    assert.equal(nearestKey(c, cam, [s[0] + 50, s[1]]), null);
  });
});

describe('hit: strokes and fills', () => {
  test('a stroke is hit within CURVE_TOLERANCE pixels plus half its width, at every zoom', () => {
    const doc = docOf(wave());
    const c = doc.curves[0];
    for (const cam of CAMERAS) {
      const p = pointAt(c, 0.3), t = tangentAt(c, 0.3), len = Math.hypot(t[0], t[1]);
      const n = [-t[1] / len, t[0] / len];
      const reach = CURVE_TOLERANCE + (c.style.width / 2) * cam.zoom; // in screen pixels
      const near = hitAt(doc, none, cam, [p[0], p[1]], [n[0] * (reach - 0.5), n[1] * (reach - 0.5)]);
      assert.equal(near?.kind, 'segment', `inside the tolerance at ${JSON.stringify(cam)}`);
      assert.ok(Math.abs(near.u - 0.3) < 0.05, 'u is where the pointer is');
      const far = hitAt(doc, none, cam, [p[0], p[1]], [n[0] * (reach + 1), n[1] * (reach + 1)]);
      assert.equal(far, null, `outside the tolerance at ${JSON.stringify(cam)}`);
    }
  });

  test('of two curves under the pointer, the one drawn last (on top) wins', () => {
    const doc = docOf(wave('a'), wave('b'));
    assert.equal(hitAt(doc, none, createCamera(), pointAt(doc.curves[0], 0.25)).curveId, 'b');
  });

  test('hidden curves are never hit', () => {
    const doc = docOf(wave('a'), { ...wave('b'), hidden: true });
    assert.equal(hitAt(doc, none, createCamera(), pointAt(doc.curves[0], 0.25)).curveId, 'a');
    const onlyHidden = docOf({ ...wave('b'), hidden: true });
    assert.equal(hitAt(onlyHidden, { curveId: 'b', keys: [] }, createCamera(), [200, 100]), null, 'not even its keys');
  });

  test('the inside of a filled closed curve is hit as fill; unfilled or open curves are not', () => {
    const cam = createCamera();
    assert.deepEqual(hitAt(docOf(loop()), none, cam, [500, 300]), { kind: 'fill', curveId: 'c2' });
    assert.equal(hitAt(docOf(loop('none')), none, cam, [500, 300]), null);
    assert.equal(hitAt(docOf({ ...loop(), closed: false }), none, cam, [500, 300]), null);
    assert.equal(hitAt(docOf(loop()), none, cam, [700, 300]), null, 'outside');
  });

  test('the stroke wins over a fill underneath it', () => {
    const doc = docOf(loop(), wave('w', 200)); // the wave crosses the loop at y ~ 300
    const on = pointAt(doc.curves[1], 0.5);
    assert.equal(hitAt(doc, none, createCamera(), on).kind, 'segment');
  });

  test('insideCurve follows the non-zero winding rule', () => {
    const c = restore({ format: 'spline-studio', version: 1, curves: [loop()] }).curves[0];
    assert.equal(insideCurve(c, [500, 300]), true);
    // A closed Catmull-Rom loop through the corners bulges out past the square's sides.
    const left = pointAt(c, 0.875); // the middle of the side from (400, 400) back to (400, 200)
    assert.ok(left[0] < 400);
    assert.equal(insideCurve(c, [left[0] + 1, left[1]]), true);
    assert.equal(insideCurve(c, [left[0] - 1, left[1]]), false);
    assert.equal(insideCurve(c, [500, 150]), false);
    // A figure eight winds +1 and -1: both lobes are inside.
    const fig = makeCurve('catmull-rom', [[0, -50], [100, 50], [200, -50], [200, 50], [100, -50], [0, 50]].map((p) => ({ p, continuity: 'C1' })), { closed: true });
    assert.equal(insideCurve(fig, [20, 0]), true, 'left lobe');
    assert.equal(insideCurve(fig, [180, 0]), true, 'right lobe');
  });
});

describe('hit: keysInBox', () => {
  test('keys inside the box, whichever corners it was drawn from; edges count as inside', () => {
    const c = wave();
    assert.deepEqual(keysInBox(c, [50, 50, 250, 150]), [0, 1]);
    assert.deepEqual(keysInBox(c, [250, 150, 50, 50]), [0, 1]);
    assert.deepEqual(keysInBox(c, [200, 100, 300, 100]), [1, 2]);
    assert.deepEqual(keysInBox(c, [0, 0, 10, 10]), []);
  });
});
