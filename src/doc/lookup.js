// Looking things up in a document's scene: a node by id, the node that holds a curve. Pure and
// importing nothing, so the runtime (frame.js, the player) finds nodes without the scene's
// commands (nodes.js, which re-exports these for the studio).
export const nodeById = (doc, id) => doc.scene.nodes.find((n) => n.id === id) ?? null;

/** The node whose shape holds curve `curveId`, or null for a free curve. */
export function nodeOfCurve(doc, curveId) {
  return nodesByCurve(doc).get(curveId) ?? null;
}

// curveId -> node, one Map per nodes array (documents are immutable: identity is a safe key). The
// stage asks every frame, the editor on every pointer move.
const byCurve = new WeakMap();
const NO_NODES = [];
export function nodesByCurve(doc) {
  const nodes = doc.scene?.nodes ?? NO_NODES;
  let map = byCurve.get(nodes);
  if (!map) {
    map = new Map();
    for (const n of nodes) for (const id of n.shape?.curves ?? []) map.set(id, n);
    byCurve.set(nodes, map);
  }
  return map;
}
