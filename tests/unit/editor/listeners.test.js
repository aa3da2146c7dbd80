// Issue 20.1: one listener's error never stops the others. The Nodes panel overflowing on a deep
// scene stopped the autosave listener after it, so storage held nothing while the status said
// "Saved". Editor.emit and Store.changed call every listener; an error is logged and said once
// in a notice per distinct message, even when the listener that shows notices is the one failing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../src/editor/editor.js';
import { Store } from '../../../src/doc/store.js';
import { createCurve } from '../../../src/doc/commands.js';

const quiet = (fn) => {
  const error = console.error;
  const logged = [];
  console.error = (...a) => logged.push(a);
  try { fn(); } finally { console.error = error; }
  return logged;
};

test('a throwing listener does not stop the listeners after it; the error is said once', () => {
  const ed = new Editor();
  const heard = [], messages = [];
  ed.on((what) => { if (what.doc) throw new RangeError('Maximum call stack size exceeded'); });
  ed.on((what) => { if (what.doc) heard.push(ed.doc); });
  ed.on((what) => { if (what.message) messages.push(what.message); });
  const logged = quiet(() => {
    ed.apply(createCurve(ed.doc, { keys: [[0, 0], [10, 10]] }).doc, 'Add curve');
    ed.apply(createCurve(ed.doc, { keys: [[0, 0], [20, 10]] }).doc, 'Add curve');
  });
  assert.equal(heard.length, 2, 'the later listener heard both edits');
  assert.equal(heard[1], ed.doc);
  assert.equal(messages.length, 1, 'one notice for one kind of failure');
  assert.equal(messages[0].level, 'error');
  assert.match(messages[0].text, /could not update \(Maximum call stack size exceeded\)/);
  assert.equal(logged.length, 1, 'logged once');
});

test('a failing notice listener does not loop; load() returns the document', () => {
  const ed = new Editor();
  let calls = 0;
  ed.on(() => { calls++; throw new Error('broken panel'); });
  const logged = quiet(() => {
    const doc = ed.load({ format: 'spline-studio', version: 3, curves: [] });
    assert.equal(ed.doc, doc);
  });
  assert.equal(calls, 2, 'the load, then the notice about it');
  assert.equal(logged.length, 1);
});

test('Store.changed: every other editor hears a change even when one of them fails', () => {
  const store = new Store();
  const a = new Editor({ store }), b = new Editor({ store }), c = new Editor({ store });
  b.on((what) => { if (what.doc) throw new Error('b failed'); });
  let heard = 0;
  c.on((what) => { if (what.doc && what.external) heard++; });
  const said = [];
  b.on((what) => { if (what.message) said.push(what.message.text); });
  quiet(() => a.apply(createCurve(a.doc, { keys: [[0, 0], [1, 1]] }).doc));
  assert.equal(heard, 1);
  assert.equal(said.length, 1, 'the failing editor said it once');
});
