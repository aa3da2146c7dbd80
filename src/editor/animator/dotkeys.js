// The position keys of a node as points of its motion path ("dot-keys", After Effects' keyframes
// on the spatial path), pure. A node's position is one thing to a person: a dot-key stands for
// every time at which translate.x or translate.y has a key, drawn where the pivot is then, and
// dragging it moves both values at that time, in the parent's space. A node on a path track has
// its position from the path, so it shows none.
import { trackOf, setKey, SAME_TIME } from '../../doc/tracks.js';
import { nodeById } from '../../doc/nodes.js';
import { worldMatrix, channelValue } from '../../anim/index.js';
import { apply } from '../../anim/matrix.js';
import { trackKeyCount } from '../../doc/history.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

const AXES = ['translate.x', 'translate.y'];
// doc -> Map(nodeId -> dot-keys), bounded by the document's track keys (the history keeps documents).
const cache = createDerivedCache();

/** [{ time, world: [x, y] }] of the node's position key times, in time order (cached per document). */
export function dotKeys(doc, nodeId) {
  let m = cache.get(doc);
  if (!m) cache.set(doc, m = new Map(), trackKeyCount(doc));
  let out = m.get(nodeId);
  if (out) return out;
  out = [];
  const node = nodeById(doc, nodeId);
  if (node && !trackOf(doc, nodeId, 'path')) {
    const times = [];
    for (const ch of AXES) for (const k of trackOf(doc, nodeId, ch)?.keys ?? []) times.push(k.time);
    times.sort((a, b) => a - b);
    for (const t of times) {
      if (out.length && t - out[out.length - 1].time <= SAME_TIME) continue;
      out.push({ time: t, world: apply(worldMatrix(doc, nodeId, t), node.pivot) });
    }
  }
  m.set(nodeId, out);
  return out;
}

/**
 * The node's position at key time `time` moved by d = [dx, dy] (parent space). An axis with a key
 * there has that key moved (a Bezier key's handles with it); an animated axis without one gets a
 * key there; an axis without a track gets one keyed at every dot-key time, holding its value at
 * the others, so only this time moves, as After Effects keys both dimensions of Position.
 */
export function movePositionKey(doc, nodeId, time, d) {
  const times = dotKeys(doc, nodeId).map((k) => k.time);
  let out = doc;
  AXES.forEach((ch, i) => {
    if (d[i] === 0) return;
    const track = trackOf(out, nodeId, ch);
    const other = trackOf(out, nodeId, AXES[1 - i]);
    if (!track) for (const t of times) if (Math.abs(t - time) > SAME_TIME) out = setKey(out, nodeId, ch, t, channelValue(out, nodeId, ch, t), { type: other?.type });
    const key = trackOf(out, nodeId, ch)?.keys.find((k) => Math.abs(k.time - time) <= SAME_TIME);
    const value = (key ? key.value : channelValue(out, nodeId, ch, time)) + d[i];
    out = setKey(out, nodeId, ch, key ? key.time : time, value, { type: other?.type });
  });
  return out;
}
