// Node operations on the document (Inkscape's node tool): break at a key, join two end keys, delete
// keys keeping the shape, bend a segment. Pure commands doc -> result with the new `doc`; the input
// is never changed. Wrong arguments throw RangeError with a message for the user, and leave the
// document as it was (the caller keeps its doc).
//   breakAt(doc, id, k)                     -> { doc, ids, exact }
//   joinEnds(doc, a, endA, b, endB)         -> { doc, id, merged, converted, deviation }
//   deleteKeepingShape(doc, id, indices)    -> { doc, deviation, exact, removedCurve }
//   bendSegment(doc, id, i, t, delta)       -> { doc }
// end: 'start' | 'end'. The second curve of a break goes right after the first, in its node.
import { convert } from '../splines/index.js';
import * as topo from '../splines/topology.js';
import { deleteKeepingShape as deleteKeysKeepingShape } from '../splines/keepshape.js';
import { curveById, curveIndex, updateCurve, removeCurve, setCurveProps, shapeDistance } from './commands.js';
import { newCurveId, curvesOver } from './document.js';
import { nodeOfCurve } from './nodes.js';
import { mapShapes, shapeTrackFor } from './shapekeys.js';

const need = (doc, id) => {
  const c = curveById(doc, id);
  if (!c) throw new RangeError(`there is no curve ${JSON.stringify(id)}`);
  return c;
};
// Break and join change which keys a curve has in ways its shape keys cannot follow alike.
const unshaped = (doc, id, what) => {
  const c = curveById(doc, id);
  if (c && shapeTrackFor(doc, id)) throw new RangeError(`"${c.name}" has shape keys: ${what} would give its shape keys different keys. Remove its shape keys first (the inspector's Remove shape keys keeps the shape at the playhead)`);
};
const wrap = (fn) => { try { return fn(); } catch (err) { throw err instanceof RangeError ? err : new RangeError(err.message); } };

/** Break curve `id` at key k: an open curve becomes two curves, a closed one opens at k. */
export function breakAt(doc, id, k) {
  const c = need(doc, id);
  unshaped(doc, id, 'breaking it');
  const { curves, exact } = wrap(() => topo.breakCurve(c, k));
  if (curves.length === 1) return { doc: updateCurve(doc, id, () => curves[0]), ids: [id], exact };
  const over = curvesOver(doc.curves.length + 1);
  if (over) throw new RangeError(over);
  const second = { ...curves[1], id: newCurveId(doc), name: `${c.name} 2`.slice(0, 200) };
  let next = updateCurve(doc, id, () => curves[0]);
  const list = next.curves.slice();
  list.splice(curveIndex(next, id) + 1, 0, second);
  next = { ...next, curves: list };
  const node = nodeOfCurve(doc, id);
  if (node) {
    const ids = node.shape.curves.slice();
    ids.splice(ids.indexOf(id) + 1, 0, second.id);
    next = { ...next, scene: { ...next.scene, nodes: next.scene.nodes.map((n) => (n.id === node.id ? { ...n, shape: { ...n.shape, curves: ids } } : n)) } };
  }
  return { doc: next, ids: [id, second.id], exact };
}

/**
 * Join end `endA` of open curve a to end `endB` of open curve b. a === b (its two ends): the curve
 * is closed. Two curves: b is appended to a (reversed as needed so the chosen ends meet; a keeps
 * its id, name and style, b is removed). A b of another type is converted to a's type first, and a
 * Catmull-Rom b takes a's parameterization (`converted`, and `deviation` the shape change of that). Curves in different scene
 * nodes (different spaces) are refused.
 */
export function joinEnds(doc, a, endA, b, endB) {
  const ca = need(doc, a), cb = need(doc, b);
  unshaped(doc, a, 'joining it'); unshaped(doc, b, 'joining it');
  for (const e of [endA, endB]) if (e !== 'start' && e !== 'end') throw new RangeError(`an end is "start" or "end", not ${JSON.stringify(e)}`);
  if (ca.closed || cb.closed) throw new RangeError('only the ends of open curves can be joined (a closed curve has none)');
  if (a === b) {
    if (endA === endB) throw new RangeError('pick both ends of the curve to close it');
    const { curve, merged } = wrap(() => topo.closeEnds(ca));
    // A new closing segment of a Hermite curve needs the end rates the open curve ignored:
    // setCurveProps gives them (commands.js closingRates).
    const next = merged ? updateCurve(doc, a, () => curve) : setCurveProps(doc, a, { closed: true });
    return { doc: next, id: a, merged, converted: false, deviation: 0 };
  }
  if (nodeOfCurve(doc, a) !== nodeOfCurve(doc, b)) throw new RangeError('these curves are in different nodes (different spaces); move them into one node first');
  let second = cb, converted = false, deviation = 0;
  if (cb.type !== ca.type) {
    const r = convert(cb, ca.type);
    second = r.curve; converted = true;
    deviation = r.exact ? 0 : shapeDistance(cb, second);
  } else if ((cb.parameterization ?? 'uniform') !== (ca.parameterization ?? 'uniform')) {
    // Catmull-Rom curves of two parameterizations: b takes a's (the joined curve has one).
    second = { ...cb };
    if (ca.parameterization) second.parameterization = ca.parameterization; else delete second.parameterization;
    converted = true;
    deviation = shapeDistance(cb, second);
  }
  const { curve, merged } = wrap(() => topo.joinAtEnds(ca, endA, second, endB));
  const next = removeCurve(updateCurve(doc, a, () => curve), b);
  return { doc: next, id: a, merged, converted, deviation };
}

/** Delete keys of curve `id`, refitting the spans they leave (keepshape.js). */
export function deleteKeepingShape(doc, id, indices) {
  const c = need(doc, id);
  const kept = c.keys.length - new Set(indices).size;
  if (kept < 2) return { doc: removeCurve(doc, id), deviation: 0, exact: false, removedCurve: true };
  const r = wrap(() => deleteKeysKeepingShape(c, indices));
  // Every shape key loses the same keys, each refitted to its own shape.
  const shaped = mapShapes(doc, id, r.curve, (sc) => wrap(() => deleteKeysKeepingShape(sc, indices)));
  const deviation = Math.max(r.deviation, shaped.deviation);
  return { doc: updateCurve(shaped.doc, id, () => r.curve), deviation, exact: r.exact && shaped.deviation === 0, removedCurve: false };
}

/** Bend segment i of curve `id`: its point at local t moves by delta exactly (topology.js). */
export function bendSegment(doc, id, i, t, delta) {
  const c = need(doc, id);
  const { curve } = wrap(() => topo.bendSegment(c, i, t, delta));
  return { doc: updateCurve(doc, id, () => curve) };
}
