// Undo as a stack of earlier documents. Documents are immutable and commands share every curve
// they do not change, so an entry costs only what changed. The stack is bounded by count and by
// an estimate of the keys it holds (a 10,000-key curve dragged 200 times must not fill memory).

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

// Key counts per document, remembered: every push looks at every stored document.
const counts = new WeakMap();
function keysIn(doc) {
  let n = counts.get(doc);
  if (n === undefined) {
    n = 0;
    for (const c of doc.curves) n += c.keys.length;
    counts.set(doc, n);
  }
  return n;
}

function trim(past, labels, present, { maxEntries, maxKeys }) {
  // Counting keys of every stored document over-estimates shared curves; that is the safe side.
  let budget = maxKeys - keysIn(present);
  let keep = 0;
  for (let i = past.length - 1; i >= 0; i--) {
    budget -= keysIn(past[i]);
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
