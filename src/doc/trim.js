// Trim paths of a node (docs/format.md, "Trim paths"): the node's own curves are drawn only from
// `start` to `end` (fractions 0..1 of their arc length), shifted by `offset` (wrapping: 1 is a
// whole turn), as After Effects' and Lottie's Trim Paths. The three are channels (trim.start,
// trim.end, trim.offset in doc/scene.js CHANNELS): keyed like any channel, their stored values
// kept in `node.trim` with the mode: "individually" (each curve trimmed on its own) or
// "simultaneously" (the node's curves in order as one path). Mind the words: After Effects' and
// Lottie's are the other way round. Their "Simultaneously" (Lottie tm m: 1) trims every shape at
// once, each on its own: our "individually"; their "Individually" (m: 2, lottie-web: "edges ...
// relative to the whole group") trims the shapes one after another as one path: our
// "simultaneously". The names here are the ones the brief fixed; the UI says "Each curve"
// and "As one path".
// A node's trim applies to its own curves, not to its child nodes' (each node has its own), so a
// word node's letters are written on one by one by their own trims (writeOn).
// Pure doc -> doc; restore()'s reader is readtrim.js.
import { setKey } from './tracks.js';
import { TRIM_MODES, TRIM_FIELD, DEFAULT_TRIM } from './readtrim.js';

export { TRIM_MODES, TRIM_CHANNELS, TRIM_FIELD, DEFAULT_TRIM } from './readtrim.js';

const nodeAt = (doc, id) => doc.scene.nodes.findIndex((n) => n.id === id);

/** Node `id` with trim props ({ start?, end?, offset?, mode? }) stored; RangeError on bad values. */
export function setTrim(doc, id, props) {
  const i = nodeAt(doc, id);
  if (i < 0) throw new RangeError(`unknown node ${JSON.stringify(id)}`);
  const n = doc.scene.nodes[i], next = { ...(n.trim ?? DEFAULT_TRIM) };
  for (const [k, v] of Object.entries(props)) {
    if (k === 'mode') {
      if (!TRIM_MODES.includes(v)) throw new RangeError(`trim mode: expected "individually" or "simultaneously", got ${JSON.stringify(v)}`);
      next.mode = v;
      continue;
    }
    const channel = `trim.${k}`;
    if (!(channel in TRIM_FIELD)) throw new RangeError(`unknown trim property ${JSON.stringify(k)}`);
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`${channel}: expected a finite number, got ${String(v)}`);
    if (channel !== 'trim.offset' && !(v >= 0 && v <= 1)) throw new RangeError(`${channel}: expected a fraction from 0 to 1, got ${v}`);
    next[k] = v === 0 ? 0 : v;
  }
  const nodes = doc.scene.nodes.slice();
  nodes[i] = { ...n, trim: next };
  return { ...doc, scene: { ...doc.scene, nodes } };
}

/** Seconds between the starts of consecutive parts written on. */
export const WRITE_ON_STAGGER = 0.2;
/** Seconds each part takes to be drawn. */
export const WRITE_ON_LENGTH = 1;

/**
 * Write on: each node of `nodeIds` (in order) gets trim.end keyed 0 at `time + i · stagger` and 1
 * a second later (linear in arc length: a pen at constant speed, as a write-on in After Effects
 * is usually keyed), trim.start and offset left as they are. Keys already in that span of a
 * node's trim.end are replaced, so pressing it again redoes the write-on instead of stacking.
 * Returns the new document.
 */
export function writeOn(doc, nodeIds, time, { stagger = WRITE_ON_STAGGER, length = WRITE_ON_LENGTH } = {}) {
  let out = doc;
  nodeIds.forEach((id, i) => {
    const t0 = time + i * stagger, t1 = t0 + length;
    const old = out.animation.tracks.find((t) => t.node === id && t.channel === 'trim.end');
    if (old) {
      const keys = old.keys.filter((k) => k.time < t0 - 1e-9 || k.time > t1 + 1e-9);
      const tracks = keys.length ? out.animation.tracks.map((t) => (t === old ? { ...old, keys } : t)) : out.animation.tracks.filter((t) => t !== old);
      out = { ...out, animation: { ...out.animation, tracks } };
    }
    out = setKey(out, id, 'trim.end', t0, 0, { type: 'linear' });
    out = setKey(out, id, 'trim.end', t1, 1, { type: 'linear' });
  });
  return out;
}
