// Autosave faults (issue 10): a saved state this app cannot read, or reads only in part, is never
// written over unless a copy of it was kept first; a copy that does not fit leaves it in place and
// the tab saves into the next slot; revisions are safe integers; fits() says when a document is
// too large for browser storage.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { createAutosave, readRecord, droppedPath, safeRev, slotKey, AUTOSAVE_KEY, BACKUP_PREFIX } from '../../../src/doc/storage.js';
import { restore } from '../../../src/doc/restore.js';
import { makeCurve } from '../helpers.js';

/** A Web Storage over a Map that holds at most `capacity` characters (keys and values), as browsers do. */
function boundedStorage(initial = {}, capacity = Infinity) {
  const map = new Map(Object.entries(initial));
  const used = () => [...map].reduce((n, [k, v]) => n + k.length + v.length, 0);
  const s = {
    map, writes: [],
    get length() { return map.size; },
    key: (i) => [...map.keys()][i] ?? null,
    getItem: (k) => (map.has(k) ? map.get(k) : null),
    setItem(k, v) {
      v = String(v);
      const after = used() - (map.has(k) ? k.length + map.get(k).length : 0) + k.length + v.length;
      if (after > capacity) {
        const err = new Error('The quota has been exceeded.');
        err.name = 'QuotaExceededError';
        throw err;
      }
      s.writes.push(k);
      map.set(k, v);
    },
    removeItem: (k) => { map.delete(k); },
  };
  return s;
}

function setup(storage, { capacity } = {}) {
  const events = { saved: [], errors: [], conflicts: [] };
  let t = 5000;
  const autosave = createAutosave(storage, {
    delay: 300, now: () => t++, setTimer: () => 0, clearTimer: () => {},
    ...(capacity ? { capacity } : {}),
    hooks: {
      onSaved: (info) => events.saved.push(info),
      onError: (kind, err) => events.errors.push({ kind, err }),
      onConflict: (info) => events.conflicts.push(info),
    },
  });
  return { autosave, events };
}

const doc = (x = 0) => restore({ format: 'spline-studio', version: 2, curves: [makeCurve('catmull-rom', [{ p: [x, 0] }, { p: [x + 100, 50] }])] });
const record = (d, extra = {}) => JSON.stringify({ rev: 4, tab: 'other', savedAt: 1, doc: d, ...extra });
const bigString = (n) => 'x'.repeat(n);

// Saved states this app cannot read: each is reported with its raw text and never overwritten.
const UNREADABLE = [
  ['truncated JSON', () => record(doc(1)).slice(0, 60)],
  ['NaN in the text', () => record(doc(1)).replace('[1,0]', '[NaN,0]')],
  ['version 999', () => record({ ...doc(1), version: 999 })],
  ['a coordinate over the magnitude limit', () => record({ ...doc(1), curves: [{ ...doc(1).curves[0], keys: [{ p: [2e9, 0] }, { p: [0, 1] }] }] })],
  ['revision 1e308 and a name over the length limit', () => record({ ...doc(1), curves: [{ ...doc(1).curves[0], name: 'n'.repeat(201) }] }, { rev: 1e308 })],
];

describe('autosave faults: an unreadable saved state is kept', () => {
  for (const [what, make] of UNREADABLE) {
    test(`${what}: copied to a backup key when the copy fits, then the slot is free`, () => {
      const raw = make();
      const storage = boundedStorage({ [AUTOSAVE_KEY]: raw });
      const { autosave } = setup(storage);
      const got = autosave.load();
      assert.equal(got.doc, null);
      assert.equal(got.kept.length, 1);
      const k = got.kept[0];
      assert.equal(k.backedUp, true);
      assert.ok(k.key.startsWith(BACKUP_PREFIX));
      assert.equal(storage.getItem(k.key), raw, 'the copy is the text as it was');
      assert.equal(k.raw, raw);
      assert.ok(k.error instanceof Error && k.error.message.length > 0);
      autosave.schedule(doc(2));
      assert.equal(autosave.flush(), true);
      assert.equal(storage.getItem(k.key), raw, 'still kept after a save');
      assert.deepEqual(JSON.parse(storage.getItem(AUTOSAVE_KEY)).doc, doc(2));
    });

    test(`${what}: too large to copy, it stays in place and new work is saved in the next slot`, () => {
      const raw = ' '.repeat(3000) + make(); // larger than the room left after it
      // Room for the state once and a small drawing, not for a second copy of the state.
      const storage = boundedStorage({ [AUTOSAVE_KEY]: raw }, AUTOSAVE_KEY.length + raw.length + 2000);
      const { autosave } = setup(storage);
      const got = autosave.load();
      assert.equal(got.kept.length, 1);
      assert.equal(got.kept[0].backedUp, false);
      assert.equal(got.kept[0].key, AUTOSAVE_KEY, 'kept where it was');
      assert.equal(autosave.key, slotKey(1));
      autosave.schedule(doc(2));
      assert.equal(autosave.flush(), true);
      assert.equal(storage.getItem(AUTOSAVE_KEY), raw, 'never overwritten');
      assert.deepEqual(JSON.parse(storage.getItem(slotKey(1))).doc, doc(2));
      // The next boot opens the new work and still reports the kept state.
      const next = setup(storage).autosave;
      const again = next.load();
      assert.deepEqual(again.doc, doc(2));
      assert.equal(again.kept.length, 1);
      assert.equal(again.kept[0].key, AUTOSAVE_KEY);
      assert.equal(next.key, slotKey(1));
      assert.equal(storage.getItem(AUTOSAVE_KEY), raw);
    });
  }

  test('a copy made at an earlier boot is reported again at the next one (it takes room until deleted)', () => {
    const raw = record(doc(1)).slice(0, 50);
    const storage = boundedStorage({ [AUTOSAVE_KEY]: raw });
    const first = setup(storage).autosave.load();
    assert.equal(first.kept.length, 1);
    assert.equal(first.kept[0].earlier, undefined);
    const next = setup(storage).autosave.load();
    assert.equal(next.kept.length, 1);
    assert.equal(next.kept[0].key, first.kept[0].key);
    assert.equal(next.kept[0].earlier, true);
    assert.equal(next.kept[0].raw, raw);
    assert.equal(next.kept[0].status, 'bad');
    storage.removeItem(first.kept[0].key);
    assert.deepEqual(setup(storage).autosave.load().kept, []);
  });

  test('a newer version says so', () => {
    const storage = boundedStorage({ [AUTOSAVE_KEY]: record({ ...doc(1), version: 999 }) });
    const got = setup(storage).autosave.load();
    assert.equal(got.kept[0].newer, true);
    assert.match(got.kept[0].error.message, /newer version/);
  });

  test('the issue 10 case: a 2.7 M-character newer-version state in a 5 Mi storage (no room for a copy) survives the first edit', () => {
    const d = { ...doc(1), curves: [{ ...doc(1).curves[0], name: bigString(2_700_000) }], version: 999 };
    const raw = record(d);
    const storage = boundedStorage({ [AUTOSAVE_KEY]: raw }, 5 * 1024 * 1024);
    const { autosave } = setup(storage);
    const got = autosave.load();
    assert.equal(got.kept[0].backedUp, false);
    autosave.schedule(doc(7));
    assert.equal(autosave.flush(), true);
    assert.equal(storage.getItem(AUTOSAVE_KEY), raw);
  });

  test('a __proto__ key: the drawing opens, but it counts as partly read and its original is kept', () => {
    const raw = record(doc(1)).replace('{"format"', '{"__proto__":{"curves":[]},"format"');
    assert.ok(raw.includes('__proto__'));
    const storage = boundedStorage({ [AUTOSAVE_KEY]: raw });
    const { autosave } = setup(storage);
    const got = autosave.load();
    assert.deepEqual(got.doc, doc(1));
    assert.equal(got.partial, true);
    assert.equal(got.kept.length, 1);
    assert.equal(got.kept[0].status, 'partial');
    assert.match(got.kept[0].error.message, /__proto__/);
    assert.equal(storage.getItem(got.kept[0].key), raw);
    assert.equal(Object.prototype.curves, undefined, 'no prototype was touched');
  });

  test('every slot unreadable: saving fails with an error, nothing is overwritten', () => {
    const init = {};
    for (let i = 0; i < 8; i++) init[slotKey(i)] = `{"broken ${i}`;
    const storage = boundedStorage(init, Object.entries(init).reduce((n, [k, v]) => n + k.length + v.length, 0) + 10);
    const { autosave, events } = setup(storage);
    const got = autosave.load();
    assert.equal(got.kept.length, 8);
    autosave.schedule(doc(1));
    assert.equal(autosave.flush(), false);
    assert.equal(events.errors[0].kind, 'slots');
    for (let i = 0; i < 8; i++) assert.equal(storage.getItem(slotKey(i)), `{"broken ${i}`);
  });
});

describe('autosave faults: readRecord and droppedPath', () => {
  test('a record as written reads back in full', () => {
    const r = readRecord(record(doc(3)));
    assert.equal(r.status, 'ok');
    assert.deepEqual(r.doc, doc(3));
    assert.equal(r.rev, 4);
  });
  test('an unknown key is reported with its path', () => {
    const d = JSON.parse(JSON.stringify(doc(1)));
    d.curves[0].secret = 1;
    assert.equal(droppedPath(d, restore(d)), 'curves[0].secret');
  });
  test('an older version is migrated without counting as partly read', () => {
    const v1 = { format: 'spline-studio', version: 1, curves: [makeCurve('bezier', [{ p: [0, 0] }, { p: [1, 1] }])] };
    assert.equal(readRecord(JSON.stringify({ rev: 1, doc: v1 })).status, 'ok');
  });
  test('not an object, no doc, JSON null: bad', () => {
    for (const raw of ['null', '[]', '3', '{"rev":1}']) assert.equal(readRecord(raw).status, 'bad', raw);
  });
});

describe('autosave faults: revisions are safe integers', () => {
  test('safeRev', () => {
    assert.deepEqual([1e308, -1, 2.5, NaN, '3', 2 ** 53, 7].map(safeRev), [0, 0, 0, 0, 0, 0, 7]);
  });

  test('a stored revision of 1e308 cannot let a stale tab overwrite a newer save', () => {
    const storage = boundedStorage({ [AUTOSAVE_KEY]: record(doc(1), { rev: 1e308 }) });
    const A = setup(storage), B = setup(storage);
    assert.deepEqual(A.autosave.load().doc, doc(1));
    B.autosave.load();
    A.autosave.schedule(doc(2));
    assert.equal(A.autosave.flush(), true);
    const aSaved = storage.getItem(AUTOSAVE_KEY);
    assert.ok(Number.isSafeInteger(JSON.parse(aSaved).rev));
    B.autosave.schedule(doc(3));
    assert.equal(B.autosave.flush(), false, 'B has not seen A\'s save');
    assert.equal(storage.getItem(AUTOSAVE_KEY), aSaved);
    assert.equal(B.events.conflicts.length, 1);
  });
});

describe('autosave faults: fits()', () => {
  test('a small document fits; one larger than the room left does not', () => {
    const storage = boundedStorage({ other: bigString(1000) });
    const { autosave } = setup(storage, { capacity: 20_000 });
    autosave.load();
    const small = autosave.fits(doc(1));
    assert.equal(small.ok, true);
    assert.equal(small.room, 20_000 - 'other'.length - 1000);
    const big = { ...doc(1), curves: [{ ...doc(1).curves[0], name: bigString(19_500) }] };
    const r = autosave.fits(big);
    assert.equal(r.ok, false);
    assert.ok(r.chars > 19_500);
  });

  test('the storage full at save time: the record stays unsaved and the error is "quota"', () => {
    const storage = boundedStorage({}, 500);
    const { autosave, events } = setup(storage);
    autosave.load();
    autosave.schedule({ ...doc(1), curves: [{ ...doc(1).curves[0], name: bigString(600) }] });
    assert.equal(autosave.flush(), false);
    assert.equal(events.errors[0].kind, 'quota');
    assert.equal(autosave.unsaved, true);
  });
});
