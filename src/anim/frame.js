// What the renderer draws for a document at a pose: one item per visible node (its curves, fill
// rule, world matrix and alpha) and one per free curve, in the paint order (paint-order.js: the
// document's curve order, a node where its first curve stands, only curves with a segment).
// Pure: the stage, the exporters and the player build their frames here.
//   frameOf(doc, pose, view, { background, skip, time }) -> { view, background, items }
// Every curve is drawn as it is at `time` (shape tracks: shapes.js) and as its node's trim paths
// show it (trims.js), painted by its node's paint channels (paints.js), by default the time `pose`
// was made for (poseAt records it), so a frame of poseAt(doc, t) shows the scene at t.
// `skip` (the editor's drag cache) is { curveId, segments: Set | null }: those segments are left
// out (null: the whole curve), and drawn by the overlay instead.
import { segmentCount } from '../splines/segments.js';
import { poseTime } from './pose.js';
import { curveAt } from './shapes.js';
import { trimmedCurves } from './trims.js';
import { nodePaint, paintedCurves } from './paints.js';
import { paintOrder } from './paint-order.js';

const IDENTITY = [1, 0, 0, 1, 0, 0];

export function frameOf(doc, pose, view, { background = null, skip = null, time = poseTime(pose) } = {}) {
  const at = (c) => curveAt(doc, c, time); // the curve itself where it has no shape track
  const items = [];
  for (const entry of paintOrder(doc)) {
    const node = entry.node;
    let curves = entry.curves.map(at);
    if (!node) {
      items.push(withSkip({ id: curves[0].id, curves, fillRule: null, matrix: IDENTITY, alpha: 1 }, skip));
      continue;
    }
    const p = pose?.[node.id];
    if (p && (!p.visible || p.alpha <= 0)) continue;
    // Animated paint (paints.js): the node's paint channels paint its own curves.
    const paint = nodePaint(doc, node.id, time);
    if (paint) curves = paintedCurves(curves, paint);
    // Trim paths (trims.js): the pieces of the node's curves that its trim shows.
    if (p?.trim) curves = trimmedCurves(curves, p.trim);
    if (!curves.length) continue;
    items.push(withSkip({ id: node.id, curves, fillRule: node.shape.fillRule, matrix: p?.matrix ?? IDENTITY, alpha: p?.alpha ?? 1 }, skip));
  }
  return { view, background, items };
}

function withSkip(item, skip) {
  if (!skip || !item.curves.some((c) => c.id === skip.curveId)) return item;
  const c = item.curves.find((x) => x.id === skip.curveId);
  // The whole curve: every segment (a closed filled curve is drawn by the overlay as a whole).
  const all = new Set();
  if (!skip.segments) for (let i = 0; i < segmentCount(c); i++) all.add(i);
  return { ...item, skip: new Map([[skip.curveId, skip.segments ?? all]]) };
}
