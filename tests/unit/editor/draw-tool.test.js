// The Draw tool and the Reference tool, headless: synthetic pointer events in screen pixels, the
// state path and the document read back.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { worldToScreen } from '../../../src/editor/camera.js';
import { drawTool } from '../../../src/editor/tools/draw.js';
import { referenceTool } from '../../../src/editor/tools/reference.js';
import { setReference } from '../../../src/doc/reference.js';
import { nearest } from '../../../src/splines/nearest.js';
import { createDocument } from '../../../src/doc/document.js';
import { editorWith, docOf } from './env.js';

function withTool(tool, doc = docOf(), camera) {
  const env = editorWith('select', doc, camera);
  if (!env.ed.tools[tool.id]) env.ed.addTool(tool); // the Reference tool comes with its panel
  env.ed.run(`tool.${tool.id}`) || env.ed.setTool(tool.id);
  return env;
}
const ev = (screen, extra = {}) => ({ screen, world: screen, button: 0, shiftKey: false, altKey: false, ...extra });
function strokeScreen(ed, pts, { end = 'up' } = {}) {
  ed.pointerEvent('down', ev(pts[0]));
  for (const p of pts.slice(1)) ed.pointerEvent('move', ev(p));
  if (end === 'up') ed.pointerEvent('up', ev(pts[pts.length - 1]));
}
const toWorld = (cam, [x, y]) => [cam.x + x / cam.zoom, cam.y + y / cam.zoom];

describe('draw tool', () => {
  test('a stroke becomes one selected Bezier curve within 2 screen pixels, at any zoom: one undo entry', () => {
    const camera = { x: -100, y: -50, zoom: 4 };
    const { ed, trace } = withTool(drawTool, docOf(), camera);
    const pts = Array.from({ length: 80 }, (_, i) => [100 + 6 * i, 300 + 80 * Math.sin(i / 10)]);
    const undos = ed.history.past.length;
    strokeScreen(ed, pts);
    assert.deepEqual(trace.slice(-3), ['draw.idle', 'draw.drawing', 'draw.idle']);
    assert.equal(ed.doc.curves.length, 1);
    const c = ed.doc.curves[0];
    assert.equal(c.type, 'bezier');
    assert.equal(c.closed, false);
    assert.deepEqual(ed.selection, { curveId: c.id, keys: [] });
    assert.equal(ed.history.past.length, undos + 1);
    assert.equal(ed.undoLabel, 'Draw curve');
    const worst = Math.max(...pts.map((p) => nearest(c, toWorld(camera, p)).distance));
    assert.ok(worst <= 2 / 4, `within 2 px = 0.5 units at 400%: ${worst}`);
    ed.undo();
    assert.equal(ed.doc.curves.length, 0);
  });

  test('coalesced positions are samples: a corner seen only in them becomes a C0 key there', () => {
    const { ed } = withTool(drawTool);
    ed.pointerEvent('down', ev([100, 100]));
    // One move event carrying the whole path through (300, 100) down to (300, 300).
    const merged = [];
    for (let i = 1; i <= 20; i++) merged.push([100 + 10 * i, 100]);
    for (let i = 1; i <= 20; i++) merged.push([300, 100 + 10 * i]);
    ed.pointerEvent('move', ev([300, 300], { coalesced: merged }));
    ed.pointerEvent('up', ev([300, 300]));
    const c = ed.doc.curves[0];
    assert.deepEqual(c.keys.map((k) => [k.p, k.continuity]), [[[100, 100], 'C0'], [[300, 100], 'C0'], [[300, 300], 'C0']]);
  });

  test('Esc, a cancelled pointer and leaving the tool drop the stroke; a click adds nothing', () => {
    const pts = Array.from({ length: 30 }, (_, i) => [100 + 5 * i, 100 + 2 * i]);
    for (const how of ['escape', 'cancel', 'leave', 'click']) {
      const { ed } = withTool(drawTool);
      const undos = ed.history.past.length;
      if (how === 'click') { ed.pointerEvent('down', ev([50, 50])); ed.pointerEvent('up', ev([50, 50])); } else {
        strokeScreen(ed, pts, { end: 'none' });
        if (how === 'escape') assert.equal(ed.toolKey({ key: 'Escape' }), true);
        if (how === 'cancel') ed.pointerEvent('cancel', ev(pts[29]));
        if (how === 'leave') ed.setTool('select');
        ed.pointerEvent('up', ev(pts[29]));
      }
      assert.equal(ed.doc.curves.length, 0, how);
      assert.equal(ed.history.past.length, undos, how);
      assert.equal(ed.machines.draw.state, 'idle', how);
    }
  });

  test('a stroke ending within 8 pixels of its start closes; the tolerance option is in screen pixels', () => {
    const { ed } = withTool(drawTool, docOf(), { x: 0, y: 0, zoom: 0.5 });
    const pts = Array.from({ length: 61 }, (_, i) => [400 + 150 * Math.cos(i / 60 * 2 * Math.PI), 300 + 150 * Math.sin(i / 60 * 2 * Math.PI)]);
    pts[60] = [pts[0][0] + 5, pts[0][1] + 3];
    ed.setOption('drawTolerance', 6);
    strokeScreen(ed, pts);
    const c = ed.doc.curves[0];
    assert.equal(c.closed, true);
    const worst = Math.max(...pts.map((p) => nearest(c, toWorld(ed.camera, p)).distance));
    assert.ok(worst <= 6 / 0.5, `within 6 px = 12 units at 50%: ${worst}`);
  });
});

describe('reference tool', () => {
  const PNG = 'data:image/png;base64,iVBORw0KGgo=';
  const withImage = (props = {}) => withTool(referenceTool, setReference(createDocument(), { src: PNG, x: 0, y: 0, width: 200, height: 100, ...props }));
  const drag = (ed, from, to, mods = {}) => {
    ed.pointerEvent('down', ev(worldToScreen(ed.camera, from), mods));
    ed.pointerEvent('move', ev(worldToScreen(ed.camera, [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2]), mods));
    ed.pointerEvent('move', ev(worldToScreen(ed.camera, to), mods));
  };

  test('a drag inside moves it, a corner scales it about the opposite corner at its aspect: one undo entry each', () => {
    const { ed } = withImage();
    drag(ed, [50, 50], [80, 10]);
    ed.pointerEvent('up', ev(worldToScreen(ed.camera, [80, 10])));
    assert.deepEqual([ed.doc.reference.x, ed.doc.reference.y], [30, -40]);
    assert.equal(ed.undoLabel, 'Move reference image');
    drag(ed, [230, 60], [330, 70]); // the bottom-right corner, now at (230, 60)
    ed.pointerEvent('up', ev(worldToScreen(ed.camera, [330, 70])));
    const r = ed.doc.reference;
    assert.deepEqual([r.x, r.y, r.width, r.height], [30, -40, 300, 150]);
    drag(ed, [30, -40], [130, -40], { shiftKey: true }); // top-left, Shift: free aspect
    ed.pointerEvent('up', ev(worldToScreen(ed.camera, [130, -40]), { shiftKey: true }));
    assert.deepEqual([ed.doc.reference.x, ed.doc.reference.y, ed.doc.reference.width, ed.doc.reference.height], [130, -40, 200, 150]);
    ed.undo(); ed.undo(); ed.undo();
    assert.deepEqual([ed.doc.reference.x, ed.doc.reference.width], [0, 200]);
  });

  test('Esc during a drag restores it; a locked or hidden image does not move and says why; Esc idle returns to Select', () => {
    const { ed, messages } = withImage();
    drag(ed, [50, 50], [90, 90]);
    assert.equal(ed.toolPath(), 'reference.moving');
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.doc.reference.x, 0);
    ed.toolKey({ key: 'Escape' });
    assert.equal(ed.tool, 'select');
    for (const props of [{ locked: true }, { hidden: true }]) {
      const env = withImage(props);
      drag(env.ed, [50, 50], [90, 90]);
      env.ed.pointerEvent('up', ev([90, 90]));
      assert.equal(env.ed.doc.reference.x, 0);
      assert.match(env.messages.at(-1).text, props.locked ? /locked/ : /hidden/);
    }
    assert.deepEqual(messages, []);
  });
});
