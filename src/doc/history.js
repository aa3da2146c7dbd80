// Undo as a stack of earlier documents. Documents are immutable and commands share every curve
// and track they do not change, so an entry costs only what changed. The stack is bounded by count
// and by the keys it holds that no newer entry shares (curve keys, track keys, shape keys): a
// 10,000-key curve dragged 200 times, or a 199,000-key track keyed 80 times, must not fill memory.

/** The bounds of every history unless createHistory is given others. */
export const HISTORY_LIMITS = Object.freeze({ maxEntries: 200, maxKeys: 2_000_000 });

/**
 * { past, present, future, labels, limits }: past[past.length - 1] is the document before
 * `present`. limits: { maxEntries, maxKeys } (default HISTORY_LIMITS), kept by every step.
 */
export function createHistory(present, limits = HISTORY_LIMITS) {
  return { past: [], present, future: [], labels: { past: [], future: [] }, limits: { ...HISTORY_LIMITS, ...limits } };
}

const limitsOf = (h) => h.limits ?? HISTORY_LIMITS;

/** A new history with `doc` as present (no entry if it is the same document). */
export function push(h, doc, label = 'edit') {
  if (doc === h.present) return h;
  const past = [...h.past, h.present], pastLabels = [...h.labels.past, label];
  trim(past, pastLabels, doc, limitsOf(h));
  return { past, present: doc, future: [], labels: { past: pastLabels, future: [] }, limits: limitsOf(h) };
}

// What a document holds that is big, remembered per document: its key arrays (every curve's keys
// and every track's keys; a shape key holds a whole curve's keys, so a shape track counts them
// all), each with its size in keys.
const parts = new WeakMap();
function partsOf(doc) {
  let p = parts.get(doc);
  if (p) return p;
  const arrays = [], sizes = [];
  for (const c of doc.curves ?? []) { arrays.push(c.keys); sizes.push(c.keys.length); }
  for (const t of doc.animation?.tracks ?? []) {
    let n = t.keys.length;
    if (t.channel === 'shape') for (const k of t.keys) n += k.shape?.length ?? 0;
    arrays.push(t.keys); sizes.push(n);
  }
  let total = 0;
  for (const n of sizes) total += n;
  p = { arrays, sizes, total };
  parts.set(doc, p);
  return p;
}

/** The keys a document holds: its curves' and its tracks' (shape keys counted whole). */
export const keyCount = (doc) => partsOf(doc).total;

/** The keys of a document's tracks alone. */
export function trackKeyCount(doc) {
  const p = partsOf(doc), curves = doc.curves?.length ?? 0;
  let n = 0;
  for (let i = curves; i < p.sizes.length; i++) n += p.sizes[i];
  return n;
}

// What keeping `older` costs beside `newer`, the next document in the history: the keys of its
// arrays that `newer` does not share (commands share every curve and track they do not change,
// so an edit of one key of a huge track costs that track, not the document). Remembered per pair.
const marginal = new WeakMap();
function costBeside(older, newer) {
  const m = marginal.get(older);
  if (m && m.newer === newer) return m.cost;
  const shared = new Set(partsOf(newer).arrays), p = partsOf(older);
  let cost = 0;
  for (let i = 0; i < p.arrays.length; i++) if (!shared.has(p.arrays[i])) cost += p.sizes[i];
  marginal.set(older, { newer, cost });
  return cost;
}

function trim(past, labels, present, { maxEntries, maxKeys }) {
  // The present costs all its keys; each earlier document what it does not share with the next.
  let budget = maxKeys - keyCount(present);
  let keep = 0;
  for (let i = past.length - 1; i >= 0; i--) {
    budget -= costBeside(past[i], i === past.length - 1 ? present : past[i + 1]);
    if (budget < 0 || past.length - i > maxEntries) break;
    keep++;
  }
  const drop = past.length - Math.max(keep, Math.min(1, past.length));
  if (drop > 0) { past.splice(0, drop); labels.splice(0, drop); }
}

export const canUndo = (h) => h.past.length > 0;
export const canRedo = (h) => h.future.length > 0;

export function undo(h) {
  if (!canUndo(h)) return h;
  return {
    past: h.past.slice(0, -1), present: h.past[h.past.length - 1], future: [h.present, ...h.future],
    labels: { past: h.labels.past.slice(0, -1), future: [h.labels.past[h.labels.past.length - 1], ...h.labels.future] },
    limits: limitsOf(h),
  };
}

export function redo(h) {
  if (!canRedo(h)) return h;
  return {
    past: [...h.past, h.present], present: h.future[0], future: h.future.slice(1),
    labels: { past: [...h.labels.past, h.labels.future[0]], future: h.labels.future.slice(1) },
    limits: limitsOf(h),
  };
}

/** The label of the edit that undo would revert / redo would apply (for tooltips). */
export const undoLabel = (h) => h.labels.past[h.labels.past.length - 1] ?? null;
export const redoLabel = (h) => h.labels.future[0] ?? null;
