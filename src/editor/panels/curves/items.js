// What the Curves list shows, in drawing order: a free curve is an item of its own; a node's
// curves are one item, drawn where the node's first curve stands in doc.curves (src/anim/
// frame.js), listed under the node in the node's own order (shape.curves). Moving an item up or
// down swaps it with its neighbour item and writes doc.curves again with each node's curves
// together, so the list, the drawing and the hit order agree. Pure.
import { nodesByCurve, reorderNodeCurve } from '../../../doc/nodes.js';

/**
 * Items bottom-first: [{ node: null, ids: [curveId] } | { node, ids: node's curves in its order }].
 * Curves a node names that the document lacks are skipped.
 */
export function drawingItems(doc) {
  const nodeOf = nodesByCurve(doc), placed = new Set(), items = [];
  const known = new Set();
  for (const c of doc.curves) known.add(c.id);
  for (const c of doc.curves) {
    const node = nodeOf.get(c.id);
    if (!node) { items.push({ node: null, ids: [c.id] }); continue; }
    if (placed.has(node.id)) continue;
    placed.add(node.id);
    items.push({ node, ids: node.shape.curves.filter((id) => known.has(id)) });
  }
  return items;
}

/** doc.curves in the order of `items` (bottom-first); the document itself when nothing moves. */
function withOrder(doc, items) {
  const byId = new Map(doc.curves.map((c) => [c.id, c]));
  const curves = items.flatMap((it) => it.ids.map((id) => byId.get(id)));
  if (curves.length !== doc.curves.length || curves.every((c, i) => c === doc.curves[i])) return doc;
  return { ...doc, curves };
}

/**
 * Moves the item of `key` (a free curve's id, or a node's id) `step` items up (+1: drawn later, on
 * top) or down; a curve inside a node moves within the node's own order instead.
 */
export function moveInDrawing(doc, key, step) {
  const items = drawingItems(doc);
  const at = items.findIndex((it) => (it.node ? it.node.id === key : it.ids[0] === key));
  if (at < 0) {
    const node = nodesByCurve(doc).get(key);
    if (!node) return doc;
    return reorderNodeCurve(doc, node.id, key, node.shape.curves.indexOf(key) + step);
  }
  const to = at + step;
  if (to < 0 || to >= items.length) return doc;
  const next = items.slice();
  [next[at], next[to]] = [next[to], next[at]];
  return withOrder(doc, next);
}
