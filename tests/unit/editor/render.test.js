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
  setTransform() {} fillRect() {} clearRect() {} rect() {} arc() {} strokeRect() {}
  save() {} restore() {}
  setLineDash(d) { this.dash = d; }
  /** The paint state at the last stroke or fill, as text. */
  get pen() { return `alpha ${this.globalAlpha} cap ${this.lineCap} join ${this.lineJoin} miter ${this.miterLimit} dash [${this.dash}] offset ${this.lineDashOffset}`; }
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

test('a closed filled curve is filled and then stroked; an open filled one is filled too (closed implicitly, as SVG) and its stroke stays open', () => {
  const ctx = new RecordingContext();
  const sq = { ...line('s', [[0, 0], [1, 0], [1, 1]], { fill: '#ff0000' }), closed: true };
  drawCurveShape(ctx, sq);
  assert.equal(ctx.ops.length, 2);
  assert.match(ctx.ops[0], /^fill M0,0 .* Z$/);
  assert.match(ctx.ops[1], /^stroke M0,0 .* Z$/);
  const open = new RecordingContext();
  drawCurveShape(open, { ...sq, closed: false });
  assert.equal(open.ops.length, 2);
  assert.match(open.ops[0], /^fill M0,0 [^Z]*$/);
  assert.match(open.ops[1], /^stroke M0,0 [^Z]*$/);
});

test('paint: opacity times fill or stroke opacity is the alpha of each paint; cap, join (miter limit 4) and dash are the curve\'s', () => {
  const pens = [];
  class Pens extends RecordingContext {
    fill() { super.fill(); pens.push(`fill ${this.pen}`); }
    stroke() { super.stroke(); pens.push(`stroke ${this.pen}`); }
  }
  const c = { ...line('p', [[0, 0], [4, 0], [4, 4]], { fill: '#ff0000', opacity: 0.5, fillOpacity: 0.5, strokeOpacity: 0.8, linecap: 'butt', linejoin: 'miter', dash: [3, 1], dashOffset: 2 }), closed: true };
  drawCurveShape(new Pens(), c, null, 0.5);
  assert.equal(pens[0].split(' ').slice(0, 3).join(' '), 'fill alpha 0.125');
  assert.equal(pens[1], 'stroke alpha 0.2 cap butt join miter miter 4 dash [3,1] offset 2');
  pens.length = 0;
  drawCurveShape(new Pens(), line('q', [[0, 0], [4, 0]]));
  assert.equal(pens[0], 'stroke alpha 1 cap round join round miter 4 dash [] offset 0');
});

test('the scene skips hidden curves and, during a drag, the dynamic segments of the dragged one', () => {
  const ed = new Editor({ doc: { format: 'spline-studio', version: 1, curves: [line('a', [[0, 0], [1, 0], [2, 0]]), { ...line('h', [[5, 5], [6, 6]]), hidden: true }] } });
  const ctx = new RecordingContext();
  drawScene(ctx, ed, 1, { dynamic: { curveId: 'a', segments: new Set([0]) } });
  const strokes = ctx.ops.filter((o) => o.startsWith('stroke M'));
  assert.deepEqual(strokes.filter((o) => !o.includes(' L')), ['stroke M1,0 C1,0 2,0 2,0']);
});
