// Regressions found in review: each test names the bug it pins.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { editorWith, docOf } from './env.js';
import { worldToScreen } from '../../../src/editor/camera.js';
import { appendCurves, setHandle } from '../../../src/doc/commands.js';
import { restore } from '../../../src/doc/restore.js';
import { createAutosave, AUTOSAVE_KEY } from '../../../src/doc/storage.js';
import { createDocument } from '../../../src/doc/document.js';
import { makeCurve } from '../helpers.js';

const at = (ed, type, w) => ed.pointerEvent(type, { screen: worldToScreen(ed.camera, w), world: w, button: 0, shiftKey: false, altKey: false });

test('an edit that would leave an invalid document is refused with a message (a handle past 1e9)', () => {
  const { ed, messages } = editorWith('select', docOf(makeCurve('bezier', [{ p: [-9e8, 0] }, { p: [0, 0] }])));
  const before = ed.doc;
  ed.apply(setHandle(ed.doc, 'c1', 0, 'in', [9e8, 0]), 'Edit key');
  assert.equal(ed.doc, before, 'the document is unchanged');
  assert.match(messages.at(-1).text, /not made: .*magnitude above 1e9/);
  assert.doesNotThrow(() => restore(JSON.stringify(ed.doc)));
});

test('appendCurves: odd ids are replaced, long names stay within 200 characters, the result restores', () => {
  const long = 'x'.repeat(200);
  let doc = createDocument([{ name: long, keys: [{ p: [0, 0] }, { p: [1, 1] }] }]);
  ({ doc } = appendCurves(doc, [{ id: 42, name: long, keys: [{ p: [0, 0] }, { p: [2, 2] }] }, { id: 'y'.repeat(80), keys: [{ p: [3, 3] }] }]));
  assert.doesNotThrow(() => restore(JSON.parse(JSON.stringify(doc))));
  assert.equal(new Set(doc.curves.map((c) => c.name)).size, 3);
  assert.ok(doc.curves.every((c) => c.name.length <= 200 && typeof c.id === 'string' && c.id.length <= 64));
});

test('an action during a drag cancels the drag first, so its edit is not lost', () => {
  const { ed } = editorWith('select', docOf(makeCurve('bezier', [{ p: [100, 100] }, { p: [300, 100] }])));
  ed.select('c1', [0]);
  at(ed, 'down', [100, 100]); at(ed, 'move', [130, 120]); at(ed, 'move', [150, 140]);
  assert.equal(ed.toolPath(), 'select.dragging');
  ed.run('duplicate');
  at(ed, 'move', [170, 160]); at(ed, 'up', [170, 160]);
  assert.equal(ed.doc.curves.length, 2, 'the duplicate stays');
  assert.deepEqual(ed.doc.curves[0].keys[0].p, [100, 100], 'the cancelled drag moved nothing');
  assert.ok(ed.doc.curves.some((c) => c.id === ed.selection.curveId));
});

test('loading a document ends the pen’s curve: Enter then removes nothing of the new document', () => {
  const { ed } = editorWith('pen');
  at(ed, 'down', [100, 100]); at(ed, 'up', [100, 100]);
  ed.load(docOf({ id: 'c1', name: 'Loaded', type: 'bezier', keys: [{ p: [500, 500] }] }));
  ed.toolKey({ key: 'Enter' });
  assert.equal(ed.doc.curves.length, 1);
});

function memoryStorage(initial = {}, { failBackups = false } = {}) {
  const map = new Map(Object.entries(initial));
  return {
    map,
    getItem: (k) => (map.has(k) ? map.get(k) : null),
    setItem(k, v) {
      if (failBackups && k.startsWith('spline-studio:backup')) { const e = new Error('full'); e.name = 'QuotaExceededError'; throw e; }
      map.set(k, String(v));
    },
    removeItem: (k) => map.delete(k),
  };
}
const timers = { setTimer: () => 1, clearTimer: () => {} };

test('autosave: a bad record that cannot be backed up does not block saving forever, and is never overwritten', () => {
  const bad = JSON.stringify({ rev: 7, tab: 'old', doc: { format: 'nope' } });
  const storage = memoryStorage({ [AUTOSAVE_KEY]: bad }, { failBackups: true });
  const conflicts = [];
  const a = createAutosave(storage, { ...timers, hooks: { onConflict: (x) => conflicts.push(x) } });
  assert.equal(a.load().doc, null);
  a.schedule(createDocument());
  assert.equal(a.flush(), true);
  assert.equal(conflicts.length, 0);
  // Issue 10: the record that could not be copied stays as it was; the work goes beside it.
  assert.equal(storage.getItem(AUTOSAVE_KEY), bad);
  assert.ok([...storage.map.keys()].some((k) => k.startsWith(`${AUTOSAVE_KEY}:`) && JSON.parse(storage.getItem(k)).doc));
});

test('autosave: "keep mine" writes this tab’s document even with nothing new to save', () => {
  const storage = memoryStorage();
  const a = createAutosave(storage, timers), b = createAutosave(storage, timers);
  const mine = createDocument([{ name: 'Mine', keys: [{ p: [0, 0] }, { p: [1, 0] }] }]);
  a.schedule(mine); a.flush();
  b.load();
  b.schedule(createDocument([{ name: 'Theirs', keys: [{ p: [0, 0] }, { p: [2, 0] }] }])); b.flush();
  a.externalChange();
  assert.equal(a.conflict, true);
  a.resolve('mine');
  assert.equal(JSON.parse(storage.getItem(AUTOSAVE_KEY)).doc.curves[0].name, 'Mine');
});
