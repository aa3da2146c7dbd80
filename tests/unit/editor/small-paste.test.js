// placeInView: where pasted content lands (issue 7, defect 7: "pasted curves land in view").
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { placeInView } from '../../../src/doc/commands.js';

const box = (x0, y0, x1, y1) => ({ min: [x0, y0], max: [x1, y1] });

test('content whose centre is in view stays where it was copied', () => {
  assert.deepEqual(placeInView(box(100, 100, 180, 180), box(0, 0, 1000, 800)), [0, 0]);
  // Partly off screen, centre inside: still in place (as in Figma).
  assert.deepEqual(placeInView(box(-50, -50, 60, 60), box(0, 0, 1000, 800)), [0, 0]);
  // The centre exactly on the view's edge counts as inside.
  assert.deepEqual(placeInView(box(900, 0, 1100, 100), box(0, 0, 1000, 800)), [0, 0]);
});

test('content out of view moves so its centre is the view centre, on the view\'s rounding step', () => {
  // View 1000 wide: step 10. Box centre (140, 140), view centre (5000, 3000) + (0.4, 0.4) offset.
  const d = placeInView(box(100, 100, 180, 180), box(4500.4, 2600.4, 5500.4, 3400.4));
  assert.deepEqual(d, [4860, 2860]);
  const c = [140 + d[0], 140 + d[1]];
  assert.ok(Math.abs(c[0] - 5000.4) <= 5 && Math.abs(c[1] - 3000.4) <= 5);
  // Exactly centred when the numbers are on the step already.
  assert.deepEqual(placeInView(box(0, 0, 20, 20), box(1000, 1000, 2000, 2000)), [1490, 1490]);
});

test('a tiny view (zoomed far in) rounds to a fine step without float noise', () => {
  // View 2 wide: step 10^floor(log10(0.02)) = 0.01.
  const d = placeInView(box(0, 0, 1, 1), box(10.123, 10.123, 12.123, 12.123));
  assert.deepEqual(d, [10.62, 10.62]);
  assert.equal(String(d[0]), '10.62');
  // Step 0.1 (view 20 wide): 0.3, not 0.30000000000000004.
  const e = placeInView(box(0, 0, 0, 0), box(-9.7, 100, 10.3, 120));
  assert.equal(String(e[0]), '0.3');
  assert.equal(e[1], 110);
});

test('a view at negative coordinates (halves round up, as Math.round)', () => {
  assert.deepEqual(placeInView(box(0, 0, 10, 10), box(-2000, -2000, -1000, -1000)), [-1500, -1500]);
});
