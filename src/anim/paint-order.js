// The paint order of a document, the one rule for the stage, the player and the frame exporters
// (frame.js) and for the animation exporters' plan (export/scene-plan.js): the document's curve
// order, a node drawn where its first curve stands (so the Curves list's order stays the drawing
// order), a free curve on its own. A curve is painted when it is shown and has a segment: one key
// draws nothing in any renderer, so no item carries it. Pure; cached by document (immutable).
//   paintOrder(doc) -> [{ node, curves } (a node with a painted curve) | { node: null, curves: [c] }]
import { nodesByCurve } from '../doc/lookup.js';

/** Whether a curve is painted: shown, with at least one segment. */
export const painted = (c) => !c.hidden && c.keys.length >= 2;

const orders = new WeakMap();

export function paintOrder(doc) {
  let items = orders.get(doc);
  if (items) return items;
  const nodeOf = nodesByCurve(doc);
  const byId = new Map(doc.curves.map((c) => [c.id, c]));
  const placed = new Set();
  items = [];
  for (const c of doc.curves) {
    const node = nodeOf.get(c.id);
    if (!node) {
      if (painted(c)) items.push({ node: null, curves: [c] });
      continue;
    }
    if (placed.has(node.id)) continue;
    placed.add(node.id);
    const curves = node.shape.curves.map((id) => byId.get(id)).filter((x) => x && painted(x));
    if (curves.length) items.push({ node, curves });
  }
  orders.set(doc, items);
  return items;
}
