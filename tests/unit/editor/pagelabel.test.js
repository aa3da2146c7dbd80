// Where the page's size label goes (src/editor/pagelabel.js): outside the page, above its
// top-left corner unless the window has no room there or artwork lies there (curves mapped
// through their node's matrix), else below its bottom-left corner.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pageLabelSpot } from '../../../src/editor/pagelabel.js';

const square = (id, x0, y0, x1, y1) => ({ id, hidden: false, type: 'bezier', closed: true, style: { stroke: '#000', fill: 'none', width: 2 },
  keys: [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
const editor = (matrices = {}) => ({ viewport: { width: 800, height: 600 }, camera: { x: -100, y: -100, zoom: 2 }, matrixOf: (id) => matrices[id] ?? null });
// The page (0, 0)-(200, 100) at zoom 2 with world (0, 0) at screen (200, 200).
const PAGE = { x: 200, y: 200, w: 400, h: 200 };

test('above the top-left corner when there is room and nothing there', () => {
  assert.deepEqual(pageLabelSpot(editor(), { curves: [square('a', 50, 50, 150, 90)] }, PAGE, 60, 12), { x: 201, y: 197, baseline: 'bottom' });
});

test('below the bottom-left corner when artwork lies above, also through a node\'s matrix, or when the window has no room', () => {
  const below = { x: 201, y: 403, baseline: 'top' };
  // World y from -8 to -1 covers screen 184-198, where the label would be (185-197).
  assert.deepEqual(pageLabelSpot(editor(), { curves: [square('a', 5, -8, 20, -1)] }, PAGE, 60, 12), below);
  // The same square drawn at (5, 40) but moved up 45 by its node.
  assert.deepEqual(pageLabelSpot(editor({ a: [1, 0, 0, 1, 0, -45] }), { curves: [square('a', 5, 37, 20, 44)] }, PAGE, 60, 12), below);
  assert.deepEqual(pageLabelSpot(editor(), { curves: [] }, { ...PAGE, y: 8 }, 60, 12), { ...below, y: 211 });
  // Hidden curves do not count; a square further right does not meet the label.
  const hidden = { ...square('h', 5, -8, 20, -1), hidden: true };
  assert.deepEqual(pageLabelSpot(editor(), { curves: [hidden, square('r', 60, -8, 90, -1)] }, PAGE, 60, 12), { x: 201, y: 197, baseline: 'bottom' });
});

test('both places taken: the one on screen, above first; none on screen: no label', () => {
  const art = { curves: [square('a', 5, -8, 20, -1), square('b', 5, 101, 20, 108)] };
  assert.equal(pageLabelSpot(editor(), art, PAGE, 60, 12).baseline, 'bottom');
  assert.equal(pageLabelSpot(editor(), { curves: [] }, { x: 200, y: 5, w: 400, h: 590 }, 60, 12), null);
});
