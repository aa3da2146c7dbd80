// Tests written against mutations of the document code that the rest of the suite let pass
// (issue 7, "Tests that would catch a broken editor").
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { migrate, MIGRATIONS, restore, VERSION } from '../../../src/doc/restore.js';

const v1 = () => ({ format: 'spline-studio', version: 1, curves: [], scene: { nodes: [{ any: 'thing' }] }, animation: { duration: 3, fps: 30, tracks: [1, 2] } });

// Mutation: a migration step returns the wrong version (or migrate stops checking it).
test('mutation migrate: each step of MIGRATIONS returns exactly the next version', () => {
  for (const [from, step] of Object.entries(MIGRATIONS)) {
    const out = step({ ...v1(), version: +from });
    assert.equal(out.version, +from + 1, `MIGRATIONS[${from}] returns version ${from + 1}`);
    assert.equal(out.format, 'spline-studio');
  }
  const out = migrate(v1());
  assert.equal(out.version, VERSION);
  assert.deepEqual(out.scene, { nodes: [] }, 'version 1 scene nodes had no meaning: they become an empty list');
  assert.deepEqual(out.animation, { duration: 3, fps: 30, tracks: [] });
  assert.equal(restore(v1()).version, VERSION);
});

test('mutation migrate: a step that returns the wrong version, or no document, is an error naming the step', () => {
  const target = 3;
  const good = { 1: (d) => ({ ...d, version: 2 }), 2: (d) => ({ ...d, version: 3 }) };
  assert.equal(migrate({ format: 'spline-studio', version: 1 }, good, target).version, 3);
  for (const [name, wrong] of [['skips a version', (d) => ({ ...d, version: 3 })], ['keeps its version', (d) => ({ ...d })], ['returns a string version', (d) => ({ ...d, version: '2' })], ['returns nothing', () => undefined], ['returns an array', () => [2]]]) {
    assert.throws(() => migrate({ format: 'spline-studio', version: 1 }, { ...good, 1: wrong }, target), /migration from version 1 must return a document of version 2/, name);
  }
  assert.throws(() => migrate({ format: 'spline-studio', version: 2 }, { ...good, 2: (d) => ({ ...d, version: 4 }) }, target), /migration from version 2 must return a document of version 3/);
  // A missing step is a document error about the version.
  assert.throws(() => migrate({ format: 'spline-studio', version: 1 }, { 1: good[1] }, target), (e) => e.name === 'DocumentError' && /no migration from version 2 to 3/.test(e.message));
});

test('mutation migrate: a document already at the target runs no step; the input is not mutated', () => {
  let ran = 0;
  const table = { 1: (d) => { ran++; return { ...d, version: 2 }; } };
  const doc = Object.freeze({ format: 'spline-studio', version: 2 });
  assert.equal(migrate(doc, table, 2), doc);
  assert.equal(ran, 0);
  const old = Object.freeze(v1());
  migrate(old);
  assert.equal(old.version, 1);
});
