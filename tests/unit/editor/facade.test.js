// window.app (src/editor/boot/facade.js) over a real Editor and Store: the README's table names
// every function it has and no other; copies come out; edits and undo go through the editor.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createAppFacade } from '../../../src/editor/boot/facade.js';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { Store } from '../../../src/doc/store.js';
import { makeCurve } from '../helpers.js';
import { moveKeys } from '../../../src/doc/commands.js';

const doc = () => ({
  format: 'spline-studio', version: 1,
  curves: ['c1', 'c2'].map((id, k) => makeCurve('bezier', [[0, 10 * k], [100, 10 * k]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id })),
});

function studio() {
  const store = new Store(doc());
  const editor = new Editor({ store });
  installEditActions(editor);
  const animator = { time: 0, playing: false, duration: 5, setTime(t) { this.time = Math.max(0, Math.min(this.duration, t)); }, play() { this.playing = true; }, pause() { this.playing = false; }, isPlaying() { return this.playing; } };
  const view = { renderNow() {}, worldToPage: ([x, y]) => [x + 1, y + 2], pageToWorld: ([x, y]) => [x - 1, y - 2] };
  let disposed = 0;
  const app = createAppFacade({
    editor, view, animator, renderer: { backend: 'canvas2d' }, saving: { flush: () => 'flushed' },
    shapeKeys: {}, morph: {}, layers: {}, dispose: () => { disposed++; },
  });
  return { app, editor, animator, disposed: () => disposed };
}

test("the README's window.app table lists every function window.app has, and only those", () => {
  const readme = readFileSync(new URL('../../../README.md', import.meta.url), 'utf8');
  const start = readme.indexOf('## Scripting and tests: `window.app`');
  assert.ok(start >= 0, 'the README has the section');
  const section = readme.slice(start, readme.indexOf('\n## ', start + 1));
  const listed = new Set();
  for (const row of section.split('\n').filter((l) => l.startsWith('| `'))) {
    for (const m of row.split(' | ')[0].matchAll(/`(\w+)\(/g)) listed.add(m[1]);
  }
  const { app } = studio();
  const functions = Object.keys(app).filter((k) => typeof app[k] === 'function');
  assert.deepEqual([...listed].sort(), functions.sort());
});

test('documents, selections and cameras come out as copies', () => {
  const { app, editor } = studio();
  const d = app.getDocument();
  d.curves[0].keys[0].p[0] = 999;
  assert.equal(editor.doc.curves[0].keys[0].p[0], 0);
  const sel = app.select('c1', [1]);
  sel.keys.push(0);
  assert.deepEqual(app.getSelection(), { curveId: 'c1', keys: [1] });
  app.getCamera().zoom = 50;
  assert.notEqual(editor.camera.zoom, 50);
  app.getOptions().grid = 'changed';
  assert.notEqual(editor.options.grid, 'changed');
});

test('selection, tools, options and the camera go through the editor', () => {
  const { app, editor } = studio();
  assert.deepEqual(app.selectCurves(['c1', 'c2']).curves, ['c1', 'c2']);
  assert.equal(app.selectNode('n1'), 'n1');
  assert.equal(app.getSelectedNode(), 'n1');
  assert.equal(app.setTool('pen'), 'pen');
  assert.equal(app.getTool(), 'pen');
  assert.equal(app.toolPath(), 'pen.idle');
  assert.equal(app.setOption('snap', true).snap, true);
  assert.equal(editor.options.snap, true);
  const cam = app.setCamera({ zoom: 2 });
  assert.deepEqual(cam, { ...editor.camera });
  assert.equal(editor.camera.zoom, 2, 'a camera field given alone changes alone');
  assert.deepEqual(app.fitAll(), { ...editor.camera });
  assert.deepEqual(app.worldToScreen([0, 0]), [1, 2]);
  assert.deepEqual(app.screenToWorld([1, 2]), [0, 0]);
  assert.deepEqual(app.getViewport(), { width: editor.viewport.width, height: editor.viewport.height });
});

test('undo label and depth follow an edit; run() runs an action by name and says when there is none', () => {
  const { app, editor } = studio();
  assert.equal(app.undoDepth(), 0);
  assert.equal(app.undoLabel(), null);
  assert.equal(app.inTransaction(), false);
  editor.apply(moveKeys(editor.doc, 'c1', [1], [5, 0]), 'Nudge');
  assert.equal(app.undoDepth(), 1);
  assert.equal(app.undoLabel(), 'Nudge');
  assert.equal(app.getDocument().curves[0].keys[1].p[0], 105);
  assert.equal(app.run('undo'), true);
  assert.equal(app.undoDepth(), 0);
  assert.equal(app.getDocument().curves[0].keys[1].p[0], 100);
  assert.equal(app.run('no.such.action'), false);
  editor.begin('Drag');
  assert.equal(app.inTransaction(), true);
  editor.cancel();
});

test('loadDocument restores and refuses with its error, keeping the document; time, playback, autosave, dispose', () => {
  const { app, animator, disposed } = studio();
  const before = app.getDocument();
  assert.throws(() => app.loadDocument({ format: 'other' }), /not a Spline Studio document/);
  assert.deepEqual(app.getDocument(), before);
  const loaded = app.loadDocument({ format: 'spline-studio', version: 1, curves: [] });
  assert.deepEqual(loaded.curves, []);
  assert.equal(app.undoLabel(), 'Load document');
  assert.equal(app.setTime(9), 5);
  assert.equal(app.getTime(), 5);
  app.play();
  assert.equal(app.isPlaying(), true);
  app.pause();
  assert.equal(animator.playing, false);
  assert.equal(app.flushAutosave(), 'flushed');
  assert.equal(app.rendererBackend(), 'canvas2d');
  assert.equal(app.ready, true);
  app.dispose();
  assert.equal(app.ready, false);
  assert.equal(disposed(), 1);
});
