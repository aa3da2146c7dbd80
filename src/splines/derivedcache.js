// A cache of data derived from an immutable object (a curve, a track's keys, a document), keyed by
// the object's identity. A plain WeakMap frees an entry with its key, but the undo history keeps
// every earlier version of an edited curve or track alive, so a WeakMap would also keep what was
// derived from each of them: a 199,000-key track keyed 80 times held 80 compiled copies and 80
// lists of timeline diamonds (~60 MB an edit) and crashed the tab. So entries also say their size
// (in keys, or whatever the owner counts), and the big ones (size >= BIG) are counted: when they
// pass the budget, the least recently used big entries are dropped (to three quarters of it, so a
// drop is rare), and are derived again if ever asked for (an undo). Small entries only ever leave
// with their keys. Memory is then bounded by the budget, not by the length of the history.
// Pure bookkeeping, no DOM: every layer may use it.

/** Entries of at least this size are counted against the budget. */
export const BIG = 1000;

/**
 * { get(key), set(key, value, size), has(key), delete(key), size() }: a WeakMap whose entries of
 * size >= BIG together stay within `budget` (the one just set is always kept).
 */
export function createDerivedCache(budget = 1_000_000) {
  const map = new WeakMap(); // key -> { value, size, used }
  const big = new Map(); // key -> the same record, for the big ones (held strongly, within the budget)
  let total = 0, clock = 0;

  function drop(key) {
    const r = big.get(key);
    if (r) { big.delete(key); total -= r.size; }
    map.delete(key);
  }

  function evict(keep) {
    const order = [...big].filter(([k]) => k !== keep).sort((a, b) => a[1].used - b[1].used);
    for (const [k] of order) {
      if (total <= budget * 0.75) break;
      drop(k);
    }
  }

  return {
    get(key) {
      const r = map.get(key);
      if (r === undefined) return undefined;
      r.used = ++clock;
      return r.value;
    },
    has: (key) => map.has(key),
    set(key, value, size = 0) {
      drop(key);
      const r = { value, size, used: ++clock };
      map.set(key, r);
      if (size >= BIG) {
        big.set(key, r);
        total += size;
        if (total > budget) evict(key);
      }
      return value;
    },
    delete: drop,
    /** The counted size of the big entries held now. */
    size: () => total,
  };
}
