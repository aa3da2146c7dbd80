// Rendering through the path-context protocol: a recording context turns the calls into text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PathRecorder } from '../../../src/splines/index.js';
import { drawCurveShape, drawScene } from '../../../src/editor/render.js';
import { Editor } from '../../../src/editor/editor.js';

// A canvas context that records paths as text and ignores state changes.
class RecordingContext extends PathRecorder {
  constructor() { super(3); this.ops = []; }
  beginPath() { this.parts = []; }
  stroke() { this.ops.push(`stroke ${this.toString()}`); }
  fill() { this.ops.push(`fill ${this.toString()}`); }
  setTransform() {} fillRect() {} clearRect() {} rect() {} arc() {} setLineDash() {} strokeRect() {}
}

const line = (id, pts, style = {}) => ({
  id, name: id, type: 'bezier', closed: false, hidden: false,
  keys: pts.map((p) => ({ p, in: p, out: p, continuity: 'C0' })),
  style: { stroke: '#000000', fill: 'none', width: 1, ...style },
});

test('a curve strokes as one path of its Bezier segments', () => {
  const ctx = new RecordingContext();
  drawCurveShape(ctx, line('a', [[0, 0], [10, 0], [10, 10]]));
  assert.deepEqual(ctx.ops, ['stroke M0,0 C0,0 10,0 10,0 C10,0 10,10 10,10']);
});

test('skipped segments are left out and the rest is drawn as contiguous runs', () => {
  const ctx = new RecordingContext();
  drawCurveShape(ctx, line('a', [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]]), new Set([1]));
  assert.deepEqual(ctx.ops, ['stroke M0,0 C0,0 1,0 1,0 M2,0 C2,0 3,0 3,0 C3,0 4,0 4,0']);
});

test('a closed filled curve is filled and then stroked; an open one is never filled', () => {
  const ctx = new RecordingContext();
  const sq = { ...line('s', [[0, 0], [1, 0], [1, 1]], { fill: '#ff0000' }), closed: true };
  drawCurveShape(ctx, sq);
  assert.equal(ctx.ops.length, 2);
  assert.match(ctx.ops[0], /^fill M0,0 .* Z$/);
  assert.match(ctx.ops[1], /^stroke M0,0 .* Z$/);
  const open = new RecordingContext();
  drawCurveShape(open, { ...sq, closed: false });
  assert.equal(open.ops.length, 1);
});

test('the scene skips hidden curves and, during a drag, the dynamic segments of the dragged one', () => {
  const ed = new Editor({ doc: { format: 'spline-studio', version: 1, curves: [line('a', [[0, 0], [1, 0], [2, 0]]), { ...line('h', [[5, 5], [6, 6]]), hidden: true }] } });
  const ctx = new RecordingContext();
  drawScene(ctx, ed, 1, { dynamic: { curveId: 'a', segments: new Set([0]) } });
  const strokes = ctx.ops.filter((o) => o.startsWith('stroke M'));
  assert.deepEqual(strokes.filter((o) => !o.includes(' L')), ['stroke M1,0 C1,0 2,0 2,0']);
});
