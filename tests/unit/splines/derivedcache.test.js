// The bounded cache of derived data: a WeakMap by identity whose big entries (size >= BIG) stay
// within a budget, least recently used dropped first, the one just set always kept.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createDerivedCache, BIG } from '../../../src/splines/derivedcache.js';

test('small entries are kept as a WeakMap keeps them, whatever their number', () => {
  const c = createDerivedCache(10 * BIG);
  const keys = Array.from({ length: 5000 }, () => ({}));
  keys.forEach((k, i) => c.set(k, i, BIG - 1));
  assert.ok(keys.every((k, i) => c.get(k) === i));
  assert.equal(c.size(), 0, 'small entries are not counted');
});

test('big entries stay within the budget: the least recently used go, to three quarters of it', () => {
  const c = createDerivedCache(4 * BIG);
  const [a, b, d, e, f] = [{}, {}, {}, {}, {}];
  c.set(a, 'a', BIG); c.set(b, 'b', BIG); c.set(d, 'd', BIG); c.set(e, 'e', BIG);
  assert.equal(c.size(), 4 * BIG);
  c.get(a); // a is now more recent than b, d, e
  c.set(f, 'f', BIG); // 5 > 4: drop b and d (down to 3 <= 3)
  assert.equal(c.get(b), undefined);
  assert.equal(c.get(d), undefined);
  assert.equal(c.get(a), 'a');
  assert.equal(c.get(e), 'e');
  assert.equal(c.get(f), 'f');
  assert.equal(c.size(), 3 * BIG);
});

test('the entry just set is kept even when it alone passes the budget', () => {
  const c = createDerivedCache(2 * BIG);
  const a = {}, b = {};
  c.set(a, 'a', BIG);
  c.set(b, 'b', 5 * BIG);
  assert.equal(c.get(b), 'b');
  assert.equal(c.has(a), false);
  assert.equal(c.size(), 5 * BIG);
});

test('setting a key again replaces its size; delete uncounts it', () => {
  const c = createDerivedCache(10 * BIG);
  const a = {};
  c.set(a, 1, 2 * BIG);
  c.set(a, 2, 3 * BIG);
  assert.equal(c.size(), 3 * BIG);
  assert.equal(c.get(a), 2);
  c.delete(a);
  assert.equal(c.size(), 0);
  assert.equal(c.get(a), undefined);
});

test('an undo history of 80 versions of a huge track holds a bounded number of derived copies', () => {
  // The failure this cache exists for: every version alive (as the history keeps them), one
  // derived copy each. With a WeakMap all 80 would stay; here the budget's worth does.
  const c = createDerivedCache(1_000_000);
  const versions = Array.from({ length: 80 }, () => ({ keys: 199_000 }));
  for (const v of versions) c.set(v, new Float64Array(1), v.keys);
  const held = versions.filter((v) => c.has(v)).length;
  assert.ok(held <= 5, `${held} copies held`);
  assert.ok(c.has(versions[79]) && c.has(versions[78]), 'the most recent are kept');
  assert.ok(c.size() <= 1_000_000);
});
