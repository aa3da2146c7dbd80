// The tools as state machines: the machine protocol (handlers return the next state by name; exit
// then enter), switching tools, and the hand (its own tool, and borrowed by Space or the middle
// button), the interface the editor and the view ask of the tool (overlay, drawingCurveId, reset)
// — driven headlessly through Editor.pointerEvent.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor, TOOLS } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { createMachine } from '../../../src/editor/tools/machine.js';
import { worldToScreen, screenToWorld } from '../../../src/editor/camera.js';
import { drawOverlay } from '../../../src/editor/render.js';
import { makeCurve, deepFreeze, RecordingContext } from '../helpers.js';
import { readFileSync, readdirSync } from 'node:fs';

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
const line = () => docOf(makeCurve('bezier', [
  { p: [100, 100], in: [100, 100], out: [150, 100], continuity: 'C0' },
  { p: [300, 100], in: [250, 100], out: [300, 100], continuity: 'C0' },
]));

function setup(doc = line(), camera = { x: 0, y: 0, zoom: 1 }) {
  const ed = new Editor({ doc, width: 800, height: 600 });
  ed.setCamera(camera);
  installEditActions(ed);
  return ed;
}

/** A pointer event at screen point s (world from the camera). */
function atScreen(ed, type, s, mods = {}) {
  ed.pointerEvent(type, { screen: s, world: screenToWorld(ed.camera, s), button: 0, shiftKey: false, altKey: false, ...mods });
}
const atWorld = (ed, type, w, mods) => atScreen(ed, type, worldToScreen(ed.camera, w), mods);

describe('machine protocol', () => {
  const log = [];
  const toy = {
    id: 'toy', initial: 'a',
    states: {
      a: { exit: () => log.push('exit a'), down: () => 'b', key: (ed, e) => (e.key === 'x' ? undefined : false) },
      b: { enter: (ed, e, m) => { log.push('enter b'); m.entered = (m.entered ?? 0) + 1; }, up: () => 'a', move: () => 'b', cancel: () => 'nowhere' },
    },
  };

  test('a handler names the next state; exit runs before enter; memory persists per machine', () => {
    log.length = 0;
    const emitted = [];
    const ed = { emit: (w) => emitted.push(w) };
    const m = createMachine(toy, ed);
    assert.equal(m.state, 'a');
    assert.equal(m.send('down', {}), true);
    assert.equal(m.state, 'b');
    assert.deepEqual(log, ['exit a', 'enter b']);
    assert.equal(m.memory.entered, 1);
    assert.ok(emitted.some((w) => w.tool), 'a state change is announced');
  });

  test('returning the current state (or nothing) stays without exit or enter', () => {
    log.length = 0;
    const m = createMachine(toy, { emit() {} });
    m.send('down', {});
    log.length = 0;
    m.send('move', {});
    assert.equal(m.state, 'b');
    assert.deepEqual(log, []);
  });

  test('an event without a handler, or a handler returning false, is not consumed', () => {
    const m = createMachine(toy, { emit() {} });
    assert.equal(m.send('up', {}), false, 'state a has no up handler');
    assert.equal(m.send('key', { key: 'y' }), false);
    assert.equal(m.send('key', { key: 'x' }), true);
    assert.equal(m.state, 'a');
  });

  test('going to an unknown state throws, naming it', () => {
    const m = createMachine(toy, { emit() {} });
    m.send('down', {});
    assert.throws(() => m.send('cancel', {}), /toy: no state "nowhere"/);
  });

  test('every tool starts in idle and has six states or fewer', () => {
    for (const [id, tool] of Object.entries(TOOLS)) {
      assert.equal(tool.id, id);
      assert.equal(tool.initial, 'idle');
      assert.ok(tool.states.idle, `${id} has an idle state`);
      assert.ok(Object.keys(tool.states).length <= 6, `${id} has ${Object.keys(tool.states).length} states`);
    }
  });
});

describe('switching tools', () => {
  test('toolPath names the active tool and its state; unknown tools are ignored', () => {
    const ed = setup();
    assert.equal(ed.toolPath(), 'select.idle');
    for (const id of ['pen', 'delete', 'hand', 'select']) {
      ed.run(`tool.${id}`);
      assert.equal(ed.toolPath(), `${id}.idle`);
    }
    ed.setTool('lasso');
    assert.equal(ed.toolPath(), 'select.idle');
  });

  test('switching away in the middle of a select drag cancels it: same document, no undo entry', () => {
    const ed = setup();
    ed.select('c1', []);
    const before = ed.doc;
    atWorld(ed, 'down', [100, 100]);
    atWorld(ed, 'move', [150, 150]);
    assert.equal(ed.toolPath(), 'select.dragging');
    ed.setTool('pen');
    assert.equal(ed.toolPath(), 'pen.idle');
    assert.equal(ed.machines.select.state, 'idle');
    assert.equal(ed.doc, before);
    assert.equal(ed.inTransaction, false);
    assert.equal(ed.canUndo, false);
  });

  test('switching away while the pen pulls a handle keeps the key: one undo entry', () => {
    const ed = setup(docOf());
    ed.setTool('pen');
    atWorld(ed, 'down', [100, 100]);
    atWorld(ed, 'up', [100, 100]);
    atWorld(ed, 'down', [200, 100]);
    atWorld(ed, 'move', [250, 120]);
    ed.setTool('select');
    assert.equal(ed.machines.pen.state, 'idle');
    assert.equal(ed.inTransaction, false);
    assert.equal(ed.history.past.length, 2);
    assert.equal(ed.doc.curves[0].keys.length, 2);
  });

  test('regression: switching away while the pen pulls the first key of a curve leaves no one-key curve', () => {
    const ed = setup(docOf());
    ed.setTool('pen');
    atWorld(ed, 'down', [100, 100]);
    atWorld(ed, 'move', [150, 120]);
    ed.setTool('select');
    assert.equal(ed.inTransaction, false);
    assert.deepEqual(ed.doc.curves, []);
    assert.equal(ed.history.past.length, 0);
  });
});

describe('hand: panning', () => {
  test('the hand tool passes idle -> panning -> idle and keeps the grabbed world point under the pointer', () => {
    const ed = setup(line(), { x: -50, y: 20, zoom: 2 });
    ed.setTool('hand');
    const grab = [400, 300], grabbed = screenToWorld(ed.camera, grab);
    atScreen(ed, 'down', grab);
    assert.equal(ed.toolPath(), 'hand.panning');
    for (const s of [[410, 290], [470, 250], [520, 333]]) {
      atScreen(ed, 'move', s);
      assert.deepEqual(screenToWorld(ed.camera, s), grabbed, `at ${s}`);
    }
    atScreen(ed, 'up', [520, 333]);
    assert.equal(ed.toolPath(), 'hand.idle');
    assert.equal(ed.camera.zoom, 2, 'panning does not zoom');
    assert.deepEqual(ed.camera, { x: -50 - 120 / 2, y: 20 - 33 / 2, zoom: 2 });
  });

  test('holding Space borrows the hand: the select tool neither drags nor selects', () => {
    const ed = setup();
    ed.select('c1', []);
    const before = ed.doc, camera = ed.camera;
    ed.holdSpace(true);
    atWorld(ed, 'down', [100, 100]);
    assert.equal(ed.machines.hand.state, 'panning');
    assert.equal(ed.toolPath(), 'select.idle');
    atScreen(ed, 'move', [140, 100]);
    atScreen(ed, 'up', [140, 100]);
    assert.equal(ed.doc, before);
    assert.deepEqual(ed.camera, { ...camera, x: camera.x - 40 });
    assert.equal(ed.machines.hand.state, 'idle');
  });

  test('the middle button pans in the pen tool without adding a key', () => {
    const ed = setup(docOf());
    ed.setTool('pen');
    atScreen(ed, 'down', [200, 200], { button: 1 });
    atScreen(ed, 'move', [260, 180], { button: 1 });
    atScreen(ed, 'up', [260, 180], { button: 1 });
    assert.equal(ed.doc.curves.length, 0);
    assert.deepEqual(ed.camera, { x: -60, y: 20, zoom: 1 });
    assert.equal(ed.toolPath(), 'pen.idle');
  });

  test('a right-button press does nothing in select, pen and delete', () => {
    for (const id of ['select', 'pen', 'delete']) {
      const ed = setup();
      ed.setTool(id);
      ed.select('c1', [0]);
      const before = ed.doc;
      atWorld(ed, 'down', [100, 100], { button: 2 });
      atWorld(ed, 'up', [100, 100], { button: 2 });
      assert.equal(ed.doc, before, id);
      assert.equal(ed.toolPath(), `${id}.idle`);
    }
  });
});

describe('documents are values', () => {
  test('a session with every tool never mutates a document it has shown (each is deep-frozen as it appears)', () => {
    const ed = setup();
    deepFreeze(ed.doc);
    ed.on(() => deepFreeze(ed.doc));
    const drag = (from, to, mods) => { atWorld(ed, 'down', from, mods); atWorld(ed, 'move', [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2], mods); atWorld(ed, 'move', to, mods); atWorld(ed, 'up', to, mods); };
    ed.select('c1', [0]);
    drag([100, 100], [120, 130]);            // move a key
    drag([170, 130], [190, 170]);            // its out handle
    drag([190, 170], [200, 150], { altKey: true });
    ed.run('nudge', 10, 0);
    ed.setTool('pen');
    ed.select(null);
    drag([400, 300], [450, 320]);            // a new curve, pulled
    drag([500, 200], [520, 180]);
    atWorld(ed, 'down', [400, 300]); atWorld(ed, 'up', [400, 300]); // close it
    ed.setTool('delete');
    ed.select(ed.doc.curves[1].id, []);
    atWorld(ed, 'down', [500, 200]); atWorld(ed, 'up', [500, 200]);
    ed.undo(); ed.undo(); ed.redo();
    ed.setTool('select');
    drag([700, 500], [50, 50]);              // box select
    assert.deepEqual(ed.history.labels.past, ['Move key', 'Move handle', 'Move handle', 'Nudge', 'Add key', 'Add key', 'Close curve']);
    assert.equal(ed.history.labels.future.length, 1, 'the key deletion, undone');
    assert.ok(Object.isFrozen(ed.doc.curves[0].keys[0].p));
  });
});

describe('the tool interface: the editor asks its tool, never a named tool\'s memory', () => {
  const click = (ed, w) => { atWorld(ed, 'down', w); atWorld(ed, 'up', w); };
  const dashed = (ctx) => ctx.ops.filter((o) => o.op === 'stroke' && o.dash.length);

  test('the pen\'s rubber band is its overlay: from the end it continues to the pointer, drawn only while the pen is the tool', () => {
    const ed = setup(docOf(), { x: -20, y: 10, zoom: 2 });
    ed.setTool('pen');
    click(ed, [100, 100]);
    atWorld(ed, 'move', [150, 130]);
    assert.equal(ed.hover, null);
    const ctx = new RecordingContext();
    drawOverlay(ctx, ed, 1);
    const band = dashed(ctx);
    assert.equal(band.length, 1);
    assert.deepEqual(band[0].path, [['M', ...worldToScreen(ed.camera, [100, 100])], ['L', ...worldToScreen(ed.camera, [150, 130])]]);
    // The same curve selected at its end key, but the select tool: no rubber band.
    const id = ed.doc.curves[0].id;
    click(ed, [200, 100]);
    ed.setTool('select');
    ed.select(id, [1]);
    atWorld(ed, 'move', [260, 160]);
    const other = new RecordingContext();
    drawOverlay(other, ed, 1);
    assert.deepEqual(dashed(other), []);
  });

  test('the select box is the select tool\'s overlay while brushing, and gone after the release', () => {
    const ed = setup();
    atWorld(ed, 'down', [400, 300]);
    atWorld(ed, 'move', [450, 250]);
    atWorld(ed, 'move', [500, 200]);
    assert.equal(ed.toolPath(), 'select.brushing');
    const ctx = new RecordingContext();
    drawOverlay(ctx, ed, 1);
    assert.deepEqual(ctx.ops.find((o) => o.op === 'fillRect').path, [['R', 400, 200, 100, 100]]);
    assert.deepEqual(ctx.ops.find((o) => o.op === 'strokeRect').path, [['R', 400.5, 200.5, 100, 100]]);
    atWorld(ed, 'up', [500, 200]);
    const after = new RecordingContext();
    drawOverlay(after, ed, 1);
    assert.equal(after.ops.some((o) => o.op === 'fillRect' || o.op === 'strokeRect'), false);
  });

  test('the draw tool\'s stroke is its overlay, drawn once', () => {
    const ed = setup(docOf());
    ed.setTool('draw');
    const pts = [[100, 100], [120, 110], [140, 130], [170, 135]];
    atWorld(ed, 'down', pts[0]);
    for (const p of pts.slice(1)) atWorld(ed, 'move', p);
    const ctx = new RecordingContext();
    drawOverlay(ctx, ed, 1);
    const strokes = ctx.ops.filter((o) => o.op === 'stroke');
    assert.equal(strokes.length, 1);
    assert.deepEqual(strokes[0].path.map((e) => [e[1], e[2]]), pts);
    atWorld(ed, 'up', pts[3]);
    const after = new RecordingContext();
    drawOverlay(after, ed, 1);
    assert.equal(after.ops.filter((o) => o.op === 'stroke' && o.lineWidth === 1.5).length, 0, 'no stroke left once the curve is made');
  });

  test('drawingCurveId is the curve the editor\'s tool is drawing: the pen\'s after a click, none after Enter or under another tool', () => {
    const ed = setup(docOf());
    assert.equal(ed.drawingCurveId(), null);
    ed.setTool('pen');
    click(ed, [100, 100]);
    const id = ed.doc.curves[0].id;
    assert.equal(ed.drawingCurveId(), id);
    click(ed, [200, 100]);
    assert.equal(ed.drawingCurveId(), id);
    ed.toolKey({ key: 'Enter' });
    assert.equal(ed.drawingCurveId(), null);
    click(ed, [300, 300]);
    assert.notEqual(ed.drawingCurveId(), null);
    ed.setTool('select');
    assert.equal(ed.drawingCurveId(), null);
  });

  test('undo while drawing keeps the curve being drawn when its second key goes (drawingCurveId), and loading resets every tool', () => {
    const ed = setup(docOf());
    ed.setTool('pen');
    click(ed, [100, 100]);
    click(ed, [200, 100]);
    const id = ed.doc.curves[0].id;
    ed.undo();
    assert.equal(ed.doc.curves.length, 1, 'the one-key curve being drawn stays');
    assert.equal(ed.doc.curves[0].keys.length, 1);
    assert.equal(ed.drawingCurveId(), id);
    ed.load(line());
    assert.equal(ed.toolPath(), 'pen.idle');
    assert.equal(ed.drawingCurveId(), null, 'no curve of the old document is being drawn');
    click(ed, [500, 500]);
    assert.equal(ed.doc.curves.length, 2, 'the next click starts a new curve, it does not continue the old one');
    assert.equal(ed.doc.curves[1].keys.length, 1);
  });

  test('a tool\'s reset is called for every tool on load; busy is any state but the initial', () => {
    const resets = [];
    const toy = { id: 'toy', initial: 'idle', states: { idle: { down: () => 'on' }, on: { up: () => 'idle', cancel: () => 'idle' } }, reset: (ed, m) => { resets.push(m.n); } };
    const ed = setup();
    ed.addTool(toy);
    ed.machines.toy.memory.n = 7;
    assert.equal(ed.machines.toy.busy, false);
    ed.machines.toy.send('down', {});
    assert.equal(ed.machines.toy.busy, true);
    ed.load(line());
    assert.deepEqual(resets, [7]);
    assert.equal(ed.machines.toy.busy, false, 'the load interrupted it first');
  });

  test('no editor module reads a named tool\'s machine, and render imports no tool', () => {
    const dirs = ['src/editor', 'src/editor/tools'];
    const root = new URL('../../../', import.meta.url);
    for (const dir of dirs) for (const f of readdirSync(new URL(dir, root))) {
      if (!f.endsWith('.js')) continue;
      const text = readFileSync(new URL(`${dir}/${f}`, root), 'utf8');
      assert.doesNotMatch(text, /machines\.(pen|select|draw|hand|delete)\b/, `${dir}/${f}`);
    }
    assert.doesNotMatch(readFileSync(new URL('src/editor/render.js', root), 'utf8'), /from '\.\/tools\//);
  });
});
