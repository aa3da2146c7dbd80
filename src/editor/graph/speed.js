// The speed graph (After Effects' "speed graph"): how fast a node's pivot moves in the world,
// |d position / d time| in document units per second, from its world matrix at nearby times
// (central differences; the parents' motion counts too). Pure, no DOM.
import { worldMatrix, trackFor } from '../../anim/index.js';
import { apply } from '../../anim/matrix.js';

const H = 1e-4; // seconds either side of each sample

/** The node's pivot in the world at `time`, or null for an unknown node. */
function worldPivot(doc, nodeId, time) {
  const node = doc.scene?.nodes?.find((n) => n.id === nodeId);
  const m = node && worldMatrix(doc, nodeId, time);
  return m ? apply(m, node.pivot ?? [0, 0]) : null;
}

/** Speed at `time` in units per second. */
function speedAt(doc, nodeId, time) {
  const a = worldPivot(doc, nodeId, time - H), b = worldPivot(doc, nodeId, time + H);
  return a && b ? Math.hypot(b[0] - a[0], b[1] - a[1]) / (2 * H) : 0;
}

/** Whether the node moves by its own tracks (translate or path): the speed graph is for those. */
export const hasMotion = (doc, nodeId) => ['translate.x', 'translate.y', 'path'].some((ch) => trackFor(doc, nodeId, ch));

/** [t, speed, t, speed, ...] at n + 1 evenly spaced times from t0 to t1. */
export function speedSamples(doc, nodeId, t0, t1, n) {
  const out = new Float64Array(2 * (n + 1));
  for (let i = 0; i <= n; i++) {
    const t = t0 + ((t1 - t0) * i) / n;
    out[2 * i] = t;
    out[2 * i + 1] = speedAt(doc, nodeId, t);
  }
  return out;
}
