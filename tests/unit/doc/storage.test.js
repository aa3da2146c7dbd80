// Autosave with a fake Storage and fake timers and clock: debounced writes, flush, a full storage
// reported and not thrown, a corrupt saved state kept under a backup key, and two tabs that never
// overwrite each other's newer work.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { createAutosave, AUTOSAVE_KEY, BACKUP_PREFIX } from '../../../src/doc/storage.js';
import { restore } from '../../../src/doc/restore.js';
import { makeCurve } from '../helpers.js';

/** A Web Storage stand-in over a Map, counting writes; `full` makes setItem throw like a browser. */
function fakeStorage(initial = {}) {
  const map = new Map(Object.entries(initial));
  const s = {
    map, writes: [], full: false,
    getItem: (k) => (map.has(k) ? map.get(k) : null),
    setItem(k, v) {
      if (s.full) {
        const err = new Error('The quota has been exceeded.');
        err.name = 'QuotaExceededError';
        err.code = 22;
        throw err;
      }
      s.writes.push(k);
      map.set(k, String(v));
    },
    removeItem: (k) => { map.delete(k); },
  };
  return s;
}

/** Fake timers: nothing runs until run() is called. */
function fakeTimers() {
  let next = 1;
  const pending = new Map();
  return {
    pending,
    setTimer: (fn, delay) => { const id = next++; pending.set(id, { fn, delay }); return id; },
    clearTimer: (id) => { pending.delete(id); },
    run() { const due = [...pending.values()]; pending.clear(); for (const t of due) t.fn(); },
  };
}

function setup(storage = fakeStorage(), { clock = { t: 1000 } } = {}) {
  const timers = fakeTimers();
  const events = { saved: [], errors: [], conflicts: [] };
  const autosave = createAutosave(storage, {
    delay: 300,
    now: () => clock.t,
    setTimer: timers.setTimer,
    clearTimer: timers.clearTimer,
    hooks: {
      onSaved: (info) => events.saved.push(info),
      onError: (kind, err) => events.errors.push({ kind, err }),
      onConflict: (info) => events.conflicts.push(info),
    },
  });
  return { autosave, storage, timers, events, clock };
}

const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
const doc = (x = 0) => restore(docOf(makeCurve('catmull-rom', [{ p: [x, 0] }, { p: [x + 100, 50] }])));
const saved = (storage) => JSON.parse(storage.getItem(AUTOSAVE_KEY));

describe('autosave: debounce and flush', () => {
  test('several schedules make one write, of the last document, after the delay', () => {
    const { autosave, storage, timers, events } = setup();
    for (let i = 0; i < 5; i++) autosave.schedule(doc(i));
    assert.equal(storage.writes.length, 0, 'nothing is written before the delay');
    assert.equal(timers.pending.size, 1, 'one timer at a time');
    assert.equal([...timers.pending.values()][0].delay, 300);
    assert.equal(autosave.unsaved, true);
    timers.run();
    assert.deepEqual(storage.writes, [AUTOSAVE_KEY]);
    assert.deepEqual(saved(storage).doc, doc(4));
    assert.equal(autosave.unsaved, false);
    assert.deepEqual(events.saved, [{ rev: 1, savedAt: 1000 }]);
  });

  test('flush writes at once and cancels the pending timer', () => {
    const { autosave, storage, timers } = setup();
    autosave.schedule(doc(1));
    assert.equal(autosave.flush(), true);
    assert.equal(storage.writes.length, 1);
    assert.equal(timers.pending.size, 0);
    timers.run();
    assert.equal(storage.writes.length, 1, 'the cancelled timer writes nothing more');
  });

  test('flush with nothing pending writes nothing and reports success', () => {
    const { autosave, storage } = setup();
    assert.equal(autosave.flush(), true);
    assert.equal(storage.writes.length, 0);
  });

  test('every save carries a growing revision, the tab and the time', () => {
    const { autosave, storage, clock } = setup();
    autosave.schedule(doc(1)); autosave.flush();
    clock.t = 2000;
    autosave.schedule(doc(2)); autosave.flush();
    const r = saved(storage);
    assert.equal(r.rev, 2);
    assert.equal(r.tab, autosave.tab);
    assert.equal(r.savedAt, 2000);
    assert.equal(autosave.rev, 2);
  });

  test('a saved document loads back equal, with its revision', () => {
    const storage = fakeStorage();
    const a = setup(storage).autosave;
    a.schedule(doc(7)); a.flush();
    const b = setup(storage).autosave;
    const got = b.load();
    assert.deepEqual(got.doc, doc(7));
    assert.equal(got.rev, 1);
    assert.equal(got.error, undefined);
    assert.equal(b.rev, 1);
  });

  test('with nothing saved, load returns { doc: null } without an error', () => {
    const { autosave } = setup();
    const got = autosave.load();
    assert.equal(got.doc, null);
    assert.equal(got.error, undefined);
  });
});

describe('autosave: failures never lose work or stop the app', () => {
  test('QuotaExceededError is reported via onError("quota") and not thrown; the next try succeeds', () => {
    const { autosave, storage, events, timers } = setup();
    storage.full = true;
    autosave.schedule(doc(1));
    assert.doesNotThrow(() => timers.run());
    assert.equal(events.errors.length, 1);
    assert.equal(events.errors[0].kind, 'quota');
    assert.equal(events.errors[0].err.name, 'QuotaExceededError');
    assert.equal(autosave.unsaved, true, 'the document is still waiting to be saved');
    assert.equal(autosave.lastError, events.errors[0].err);
    assert.equal(autosave.flush(), false);
    storage.full = false;
    autosave.schedule(doc(2));
    timers.run();
    assert.deepEqual(saved(storage).doc, doc(2));
    assert.equal(autosave.unsaved, false);
    assert.equal(autosave.lastError, null);
  });

  test('another write failure is reported as "write"', () => {
    const storage = fakeStorage();
    storage.setItem = () => { throw new Error('SecurityError'); };
    const { autosave, events } = setup(storage);
    autosave.schedule(doc(1));
    assert.equal(autosave.flush(), false);
    assert.deepEqual(events.errors.map((e) => e.kind), ['write']);
  });

  // Regression: load() once parsed before keeping the raw text, so text that is not JSON got no
  // backup and the next save overwrote it.
  for (const [what, raw] of [
    ['text that is not JSON', '{"rev": 3, "doc": {"format": "spline-st'],
    ['JSON that is not a document', JSON.stringify({ rev: 3, tab: 'x', doc: { format: 'something-else' } })],
    ['JSON null', 'null'],
    ['a record without a document', JSON.stringify({ rev: 3, tab: 'x' })],
  ]) {
    test(`a corrupt saved value (${what}) is moved to a backup key and load returns { doc: null, error }`, () => {
      const storage = fakeStorage({ [AUTOSAVE_KEY]: raw });
      const { autosave, clock } = setup(storage);
      clock.t = 1234;
      let got;
      assert.doesNotThrow(() => { got = autosave.load(); });
      assert.equal(got.doc, null);
      assert.ok(got.error instanceof Error, 'an error says what was wrong');
      assert.ok(got.backupKey?.startsWith(BACKUP_PREFIX), `backup key ${got.backupKey}`);
      assert.equal(storage.getItem(got.backupKey), raw, 'the bad text is kept as it was');
      assert.equal(storage.getItem(AUTOSAVE_KEY), null, 'and no longer read at boot');
      autosave.schedule(doc(1));
      assert.equal(autosave.flush(), true, 'the next save writes a good state');
      assert.deepEqual(saved(storage).doc, doc(1));
    });
  }
});

describe('autosave: two tabs', () => {
  test('a second instance writing a newer revision makes the first report a conflict instead of overwriting', () => {
    const storage = fakeStorage();
    const A = setup(storage), B = setup(storage);
    A.autosave.schedule(doc(1)); A.autosave.flush();
    B.autosave.load();
    B.autosave.schedule(doc(2)); B.autosave.flush();
    const theirs = storage.getItem(AUTOSAVE_KEY);
    A.autosave.schedule(doc(3));
    assert.equal(A.autosave.flush(), false);
    assert.equal(storage.getItem(AUTOSAVE_KEY), theirs, "B's work is not overwritten");
    assert.equal(A.events.conflicts.length, 1);
    assert.equal(A.events.conflicts[0].theirs.rev, 2);
    assert.equal(A.autosave.conflict, true);
    assert.equal(A.autosave.unsaved, true);
    assert.deepEqual(B.events.conflicts, []);
  });

  test('two tabs that start together: the one that did not see the other\'s save reports a conflict', () => {
    const storage = fakeStorage();
    const A = setup(storage), B = setup(storage);
    A.autosave.load(); B.autosave.load();
    A.autosave.schedule(doc(1)); A.autosave.flush();
    B.autosave.schedule(doc(2));
    assert.equal(B.autosave.flush(), false);
    assert.deepEqual(saved(storage).doc, doc(1));
    assert.equal(B.events.conflicts.length, 1);
  });

  test('the storage event of another tab raises the conflict before the next save, and stops scheduling', () => {
    const storage = fakeStorage();
    const A = setup(storage), B = setup(storage);
    B.autosave.schedule(doc(2)); B.autosave.flush();
    A.autosave.externalChange();
    assert.equal(A.autosave.conflict, true);
    assert.equal(A.events.conflicts.length, 1);
    A.autosave.schedule(doc(3));
    assert.equal(A.timers.pending.size, 0, 'no save is scheduled while in conflict');
    assert.equal(A.autosave.unsaved, true);
  });

  test('one tab saving again and again is never a conflict with itself', () => {
    const storage = fakeStorage();
    const A = setup(storage);
    for (let i = 0; i < 4; i++) { A.autosave.schedule(doc(i)); assert.equal(A.autosave.flush(), true); }
    A.autosave.externalChange();
    assert.equal(A.autosave.conflict, false);
    assert.deepEqual(A.events.conflicts, []);
  });

  test('resolve("theirs") adopts the other tab\'s document; later saves go on from its revision', () => {
    const storage = fakeStorage();
    const A = setup(storage), B = setup(storage);
    B.autosave.schedule(doc(2)); B.autosave.flush();
    A.autosave.schedule(doc(3)); A.autosave.flush();
    const got = A.autosave.resolve('theirs');
    assert.deepEqual(got, doc(2));
    assert.equal(A.autosave.conflict, false);
    assert.equal(A.autosave.unsaved, false);
    A.autosave.schedule(doc(4));
    assert.equal(A.autosave.flush(), true);
    assert.equal(saved(storage).rev, 2);
    assert.deepEqual(saved(storage).doc, doc(4));
  });

  test('resolve("mine") overwrites the other tab\'s state with this one', () => {
    const storage = fakeStorage();
    const A = setup(storage), B = setup(storage);
    B.autosave.schedule(doc(2)); B.autosave.flush();
    A.autosave.schedule(doc(3)); A.autosave.flush();
    A.autosave.resolve('mine');
    assert.equal(A.autosave.conflict, false);
    assert.deepEqual(saved(storage).doc, doc(3));
    assert.equal(saved(storage).tab, A.autosave.tab);
    assert.ok(saved(storage).rev > 1);
  });
});
