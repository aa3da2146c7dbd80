// The player's geometry: the scene rectangle fitted into a box (contain, cover, none; centred),
// the part of the box that shows it snapped to device pixels, and the view matrix it gives.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { fitScene, visibleRect, viewOf, FITS } from '../../../src/anim/player-fit.js';
import { approx } from '../helpers.js';

describe('player: fitScene', () => {
  test('contain: the whole scene as large as fits, centred (bars left and right)', () => {
    assert.deepEqual(fitScene(1280, 720, 800, 600, 'contain'), { scale: 0.625, x: 0, y: 75, width: 800, height: 450 });
    assert.deepEqual(fitScene(1280, 720, 1000, 450, 'contain'), { scale: 0.625, x: 100, y: 0, width: 800, height: 450 });
  });
  test('cover: the box filled, the scene cropped evenly on the long side', () => {
    assert.deepEqual(fitScene(1280, 720, 800, 600, 'cover'), { scale: 600 / 720, x: (800 - 1280 * 600 / 720) / 2, y: 0, width: 1280 * 600 / 720, height: 600 });
    const f = fitScene(1280, 720, 1000, 450, 'cover');
    approx([f.scale, f.x, f.width, f.height], [1000 / 1280, 0, 1000, 562.5]);
    approx(f.y, -56.25);
  });
  test('none: one scene unit per CSS pixel, centred, larger or smaller than the box', () => {
    assert.deepEqual(fitScene(400, 300, 800, 600, 'none'), { scale: 1, x: 200, y: 150, width: 400, height: 300 });
    assert.deepEqual(fitScene(1280, 720, 640, 360, 'none'), { scale: 1, x: -320, y: -180, width: 1280, height: 720 });
  });
  test('the same aspect: every fit but none is the box itself', () => {
    for (const fit of ['contain', 'cover']) assert.deepEqual(fitScene(1280, 720, 640, 360, fit), { scale: 0.5, x: 0, y: 0, width: 640, height: 360 });
  });
  test('an empty box gives scale 0 (contain) and a bad fit is a TypeError naming the choices', () => {
    assert.equal(fitScene(1280, 720, 0, 300, 'contain').scale, 0);
    assert.throws(() => fitScene(10, 10, 10, 10, 'stretch'), (e) => e instanceof TypeError && /'contain', 'cover', 'none'/.test(e.message));
    assert.deepEqual(FITS, ['contain', 'cover', 'none']);
  });
});

describe('player: visibleRect and viewOf', () => {
  test('contain: the scene rectangle itself; cover: the whole box', () => {
    assert.deepEqual(visibleRect(fitScene(1280, 720, 800, 600, 'contain'), 800, 600), { x: 0, y: 75, width: 800, height: 450 });
    assert.deepEqual(visibleRect(fitScene(1280, 720, 800, 600, 'cover'), 800, 600), { x: 0, y: 0, width: 800, height: 600 });
  });
  test('snapped outwards to device pixels, never past the box', () => {
    // 1280 x 720 into 801 x 600: height 450.5625, y = 74.71875.
    const f = fitScene(1280, 720, 801, 600, 'contain');
    const r1 = visibleRect(f, 801, 600, 1);
    assert.deepEqual([r1.x, r1.y, r1.y + r1.height], [0, 74, 526]);
    const r2 = visibleRect(f, 801, 600, 2);
    assert.deepEqual([r2.y, r2.y + r2.height], [74.5, 525.5]);
    const r3 = visibleRect(fitScene(16, 9, 846, 475.875, 'contain'), 846, 475.875, 1);
    assert.deepEqual([r3.width, r3.height], [846, 475.875], 'a box ending mid-pixel bounds the rectangle');
    assert.deepEqual(visibleRect(fitScene(1280, 720, 0, 0, 'contain'), 0, 0), { x: 0, y: 0, width: 0, height: 0 });
  });
  test('viewOf maps the scene corners to the fitted corners in the canvas placed at the origin given', () => {
    const f = fitScene(1280, 720, 800, 600, 'contain'), r = visibleRect(f, 800, 600);
    const v = viewOf(f, r.x, r.y), map = ([x, y]) => [v[0] * x + v[2] * y + v[4], v[1] * x + v[3] * y + v[5]];
    assert.deepEqual(map([0, 0]), [0, 0]);
    assert.deepEqual(map([1280, 720]), [800, 450]);
    assert.deepEqual(viewOf(f), [0.625, 0, 0, 0.625, 0, 75]);
  });
});
