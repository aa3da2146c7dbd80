// What the renderer draws for a document at a pose: one item per visible node (its curves, fill
// rule, world matrix and alpha) and one per free curve, in the document's curve order (a node is
// drawn where its first curve stands, so the Curves list's order stays the drawing order).
// Pure: the stage, the exporters and the player build their frames here.
//   frameOf(doc, pose, view, { background, skip, time }) -> { view, background, items }
// Every curve is drawn as it is at `time` (shape tracks: shapes.js), by default the time `pose`
// was made for (poseAt records it), so a frame of poseAt(doc, t) shows the scene at t.
// `skip` (the editor's drag cache) is { curveId, segments: Set | null }: those segments are left
// out (null: the whole curve), and drawn by the overlay instead.
import { segmentCount } from '../splines/segments.js';
import { nodesByCurve } from '../doc/lookup.js';
import { poseTime } from './pose.js';
import { curveAt } from './shapes.js';

const IDENTITY = [1, 0, 0, 1, 0, 0];

export function frameOf(doc, pose, view, { background = null, skip = null, time = poseTime(pose) } = {}) {
  const nodeOf = nodesByCurve(doc);
  const at = (c) => curveAt(doc, c, time); // the curve itself where it has no shape track
  const byId = new Map(doc.curves.map((c) => [c.id, c]));
  const items = [], placed = new Set();
  for (const c of doc.curves) {
    const node = nodeOf.get(c.id);
    if (!node) {
      if (c.hidden) continue;
      items.push(withSkip({ id: c.id, curves: [at(c)], fillRule: null, matrix: IDENTITY, alpha: 1 }, skip));
      continue;
    }
    if (placed.has(node.id)) continue;
    placed.add(node.id);
    const p = pose?.[node.id];
    if (p && (!p.visible || p.alpha <= 0)) continue;
    const curves = node.shape.curves.map((id) => byId.get(id)).filter((x) => x && !x.hidden).map(at);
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
