// The lifetime every mount* and install* returns the dispose of (issue 19, section 2), and the
// Editor's own dispose: a disposed editor no longer hears the store it shared.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { lifetime } from '../../../src/editor/lifetime.js';
import { Editor } from '../../../src/editor/editor.js';
import { Store } from '../../../src/doc/store.js';
import { makeCurve } from '../helpers.js';
import { moveKeys } from '../../../src/doc/commands.js';

const doc = () => ({ format: 'spline-studio', version: 1, curves: [makeCurve('bezier', [[0, 0], [100, 0]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), { id: 'c1' })] });

describe('lifetime', () => {
  test('dispose removes every listener it added, with or without capture, and runs every end once, the last first', () => {
    const target = new EventTarget(), heard = [], ended = [];
    const life = lifetime();
    life.listen(target, 'ping', () => heard.push('plain'));
    life.listen(target, 'ping', () => heard.push('capture'), true);
    life.listen(target, 'ping', () => heard.push('once'), { once: true });
    life.add(() => ended.push('a'));
    life.add(() => ended.push('b'));
    target.dispatchEvent(new Event('ping'));
    assert.deepEqual(heard.sort(), ['capture', 'once', 'plain']);
    life.dispose();
    life.dispose();
    target.dispatchEvent(new Event('ping'));
    assert.equal(heard.length, 3, 'nothing is heard after dispose');
    assert.deepEqual(ended, ['b', 'a']);
    assert.equal(life.disposed, true);
  });

  test('an end added after dispose runs at once; what is not a function is ignored', () => {
    const life = lifetime();
    life.dispose();
    let ran = 0;
    life.add(() => ran++);
    life.add(undefined);
    assert.equal(ran, 1);
  });
});

describe('Editor.dispose', () => {
  test('a disposed editor no longer hears the shared store; the other editor still does', () => {
    const store = new Store(doc());
    const a = new Editor({ store }), b = new Editor({ store }), c = new Editor({ store });
    const heardB = [], heardC = [];
    b.on((what) => heardB.push(what));
    c.on((what) => heardC.push(what));
    assert.equal(store.listeners.size, 3);
    b.dispose();
    assert.equal(store.listeners.size, 2, 'the store forgets the disposed editor');
    a.apply(moveKeys(a.doc, 'c1', [1], [5, 0]), 'Nudge');
    assert.equal(heardB.length, 0);
    assert.ok(heardC.some((w) => w.doc && w.external), 'the editor still mounted hears the edit');
    b.dispose(); // twice is once
    assert.equal(store.listeners.size, 2);
  });
});
