// Scene nodes and scene settings as pure commands doc -> doc (docs/format.md, "Scene"). Unchanged
// nodes, tracks and curves are shared with the input document, which is never mutated. Every
// output is a valid document (restore(out) deep-equals out). Wrong arguments (an unknown id where
// one is needed, a parent cycle, a value out of range) throw RangeError with a message for the user.
import { bounds, transformCurve, affineScale, isIdentity } from '../splines/index.js';
import { LIMITS } from './restore.js';
import { FILL_RULES } from './scene.js';
import { nodesOver } from './document.js';
import { nodeById } from './lookup.js';

export { nodeById, nodeOfCurve, nodesByCurve } from './lookup.js';
const nodeIndex = (doc, id) => doc.scene.nodes.findIndex((n) => n.id === id);

/**
 * Ids of node `id` and of its descendants, parents before children (a Set; empty for an unknown
 * node). A loop over a children index, not recursion nor a pass per level: a valid chain of
 * 10,000 nodes takes one pass.
 */
export function subtreeIds(doc, id) {
  const nodes = doc.scene?.nodes ?? [];
  const out = new Set();
  if (!nodes.some((n) => n.id === id)) return out;
  const kids = new Map();
  for (const n of nodes) {
    if (n.parent == null) continue;
    const list = kids.get(n.parent);
    if (list) list.push(n.id); else kids.set(n.parent, [n.id]);
  }
  out.add(id);
  for (const at of out) for (const k of kids.get(at) ?? []) out.add(k); // a Set iterates what is added
  return out;
}

/** The first of n1, n2, ... that no node of `doc` uses. */
export function newNodeId(doc) {
  const used = new Set(doc.scene.nodes.map((n) => n.id));
  let k = 1;
  while (used.has(`n${k}`)) k++;
  return `n${k}`;
}

const withNodes = (doc, nodes) => ({ ...doc, scene: { ...doc.scene, nodes } });
const withTracks = (doc, tracks) => ({ ...doc, animation: { ...doc.animation, tracks } });

/**
 * A new node on top of the scene holding `curveIds` (in document order; each leaves the node it
 * was in): { doc, id }. Its pivot is the centre of the curves' bounds, [0, 0] without curves.
 * The curves keep their coordinates, now in the new node's space.
 */
export function makeNode(doc, curveIds, { name, parent = null } = {}) {
  const over = nodesOver(doc.scene.nodes.length + 1);
  if (over) throw new RangeError(over);
  const wanted = new Set(curveIds);
  const known = new Set(doc.curves.map((c) => c.id));
  for (const id of wanted) if (!known.has(id)) throw new RangeError(`unknown curve ${JSON.stringify(id)}`);
  if (parent !== null && !nodeById(doc, parent)) throw new RangeError(`unknown parent node ${JSON.stringify(parent)}`);
  const curves = doc.curves.filter((c) => wanted.has(c.id));
  const id = newNodeId(doc);
  const node = {
    id,
    name: name === undefined ? defaultName(doc) : String(name).slice(0, LIMITS.maxNameLength),
    parent,
    hidden: false,
    shape: { curves: curves.map((c) => c.id), fillRule: null },
    pivot: centreOf(curves),
    translate: [0, 0],
    rotate: 0,
    scale: [1, 1],
    opacity: 1,
  };
  const nodes = releaseCurves(doc.scene.nodes, wanted);
  return { doc: withNodes(doc, [...nodes, node]), id };
}

function defaultName(doc) {
  const nodes = doc.scene.nodes;
  const used = new Set(nodes.map((n) => n.name));
  let k = nodes.length + 1;
  while (used.has(`Node ${k}`)) k++;
  return `Node ${k}`;
}

function centreOf(curves) {
  if (!curves.length) return [0, 0];
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of curves) {
    const b = bounds(c);
    x0 = Math.min(x0, b.min[0]); y0 = Math.min(y0, b.min[1]);
    x1 = Math.max(x1, b.max[0]); y1 = Math.max(y1, b.max[1]);
  }
  return [(x0 + x1) / 2 + 0, (y0 + y1) / 2 + 0];
}

/**
 * The document with each curve of `ids` mapped by `mapOf(id)` (an affine matrix, or null for
 * none): exactly, as every basis is affine-invariant. Stroke widths and dash lengths scale by the
 * map's area scale (exact for a uniform scale), within the width limit, so a curve moved from one
 * node's space into another's is drawn as before.
 */
export function mapCurves(doc, ids, mapOf) {
  const want = ids instanceof Set ? ids : new Set(ids);
  let changed = false;
  const curves = doc.curves.map((c) => {
    const m = want.has(c.id) ? mapOf(c.id) : null;
    if (!m || isIdentity(m)) return c;
    changed = true;
    const k = affineScale(m), moved = transformCurve(c, m);
    if (k === 1) return moved;
    const style = { ...c.style, width: Math.min(LIMITS.maxWidth, c.style.width * k) };
    if (Array.isArray(c.style.dash)) style.dash = c.style.dash.map((v) => v * k);
    if (Number.isFinite(c.style.dashOffset)) style.dashOffset = c.style.dashOffset * k;
    return { ...moved, style };
  });
  return changed ? { ...doc, curves } : doc;
}

/**
 * Puts the curves `curveIds` into node `nodeId` after its own (in document order; each leaves the
 * node it was in), each first mapped by `mapOf(id)` (see mapCurves) from where it was drawn into
 * the node's space. Curves already in the node stay as they are.
 */
export function addCurvesToNode(doc, nodeId, curveIds, mapOf = () => null) {
  const node = nodeById(doc, nodeId);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
  const known = new Set(doc.curves.map((c) => c.id)), mine = new Set(node.shape.curves);
  for (const id of curveIds) if (!known.has(id)) throw new RangeError(`unknown curve ${JSON.stringify(id)}`);
  const wanted = new Set(curveIds.filter((id) => !mine.has(id)));
  if (!wanted.size) return doc;
  const order = doc.curves.filter((c) => wanted.has(c.id)).map((c) => c.id);
  const out = mapCurves(doc, wanted, mapOf);
  const nodes = releaseCurves(out.scene.nodes, wanted).map((n) => (n.id !== nodeId ? n : { ...n, shape: { ...n.shape, curves: [...n.shape.curves, ...order] } }));
  return withNodes(out, nodes);
}

/**
 * Moves curve `curveId` of node `nodeId` to position `to` (clamped) of the node's own curves,
 * which is the order they are drawn in within the node.
 */
export function reorderNodeCurve(doc, nodeId, curveId, to) {
  const node = nodeById(doc, nodeId);
  const from = node ? node.shape.curves.indexOf(curveId) : -1;
  if (from < 0) return doc;
  const list = node.shape.curves.slice();
  const target = Math.max(0, Math.min(list.length - 1, Math.trunc(to)));
  if (target === from) return doc;
  list.splice(from, 1);
  list.splice(target, 0, curveId);
  return withNodes(doc, doc.scene.nodes.map((n) => (n === node ? { ...n, shape: { ...n.shape, curves: list } } : n)));
}

/** `nodes` with the curves of `ids` taken out of their shapes (untouched nodes shared). */
function releaseCurves(nodes, ids) {
  let changed = false;
  const out = nodes.map((n) => {
    if (!n.shape.curves.some((c) => ids.has(c))) return n;
    changed = true;
    return { ...n, shape: { ...n.shape, curves: n.shape.curves.filter((c) => !ids.has(c)) } };
  });
  return changed ? out : nodes;
}

/**
 * Takes curves that are being removed out of every node's shape and removes the path tracks that
 * follow them, so the document stays valid. Returns `doc` itself when nothing refers to them.
 */
export function detachCurves(doc, curveIds) {
  if (!doc.scene || !doc.animation) return doc;
  const ids = curveIds instanceof Set ? curveIds : new Set(curveIds);
  const nodes = releaseCurves(doc.scene.nodes, ids);
  // Path tracks that follow a removed curve go, and the shape track that animates it.
  const tracks = doc.animation.tracks.filter((t) => !((t.channel === 'path' || t.channel === 'shape') && ids.has(t.curve)));
  let out = doc;
  if (nodes !== doc.scene.nodes) out = withNodes(out, nodes);
  if (tracks.length !== doc.animation.tracks.length) out = withTracks(out, tracks);
  return out;
}

/**
 * Removes node `id` and its tracks; its children move up to its parent (their own transforms
 * unchanged). withCurves: its curves are removed from the document too (and path tracks that
 * follow them); otherwise they become free curves.
 */
export function removeNode(doc, id, { withCurves = true } = {}) {
  const node = nodeById(doc, id);
  if (!node) return doc;
  const nodes = [];
  for (const n of doc.scene.nodes) {
    if (n === node) continue;
    nodes.push(n.parent === id ? { ...n, parent: node.parent } : n);
  }
  let out = { ...doc, scene: { ...doc.scene, nodes } };
  const tracks = doc.animation.tracks.filter((t) => t.node !== id);
  if (tracks.length !== doc.animation.tracks.length) out = withTracks(out, tracks);
  if (withCurves && node.shape.curves.length) {
    const gone = new Set(node.shape.curves);
    out = detachCurves({ ...out, curves: doc.curves.filter((c) => !gone.has(c.id)) }, gone);
  }
  return out;
}

const NODE_PROPS = ['name', 'hidden', 'pivot', 'translate', 'rotate', 'scale', 'opacity', 'fillRule'];

/**
 * Sets properties of node `id`: name, hidden, pivot, translate, rotate (degrees), scale,
 * opacity (clamped to [0, 1]) and fillRule (into its shape). Absent (undefined) ones stay.
 */
export function setNodeProps(doc, id, props) {
  for (const k of Object.keys(props)) {
    if (!NODE_PROPS.includes(k)) throw new RangeError(`unknown node property ${JSON.stringify(k)} (expected ${NODE_PROPS.join(', ')})`);
  }
  const i = nodeIndex(doc, id);
  if (i < 0) return doc;
  const n = doc.scene.nodes[i];
  const next = { ...n };
  const has = (k) => props[k] !== undefined;
  if (has('name')) next.name = String(props.name).slice(0, LIMITS.maxNameLength);
  if (has('hidden')) next.hidden = !!props.hidden;
  for (const k of ['pivot', 'translate', 'scale']) if (has(k)) next[k] = point(props[k], k);
  if (has('rotate')) next.rotate = number(props.rotate, 'rotate');
  if (has('opacity')) next.opacity = Math.min(1, Math.max(0, number(props.opacity, 'opacity')));
  if (props.fillRule !== undefined) {
    if (props.fillRule !== null && !FILL_RULES.includes(props.fillRule)) throw new RangeError('fillRule: expected "nonzero", "evenodd" or null');
    next.shape = { ...n.shape, fillRule: props.fillRule };
  }
  const nodes = doc.scene.nodes.slice();
  nodes[i] = next;
  return withNodes(doc, nodes);
}

/** A finite number of magnitude at most 1e9, -0 made 0; else RangeError naming `what`. */
export function number(v, what) {
  if (typeof v !== 'number' || !Number.isFinite(v) || Math.abs(v) > LIMITS.maxMagnitude) {
    throw new RangeError(`${what}: expected a finite number of magnitude at most 1e9, got ${String(v)}`);
  }
  return v === 0 ? 0 : v;
}

function point(v, what) {
  if (!Array.isArray(v) || v.length !== 2) throw new RangeError(`${what}: expected a point [x, y]`);
  return [number(v[0], `${what}[0]`), number(v[1], `${what}[1]`)];
}

/** Makes `parentId` (or null: the top level) the parent of node `id`; RangeError for a cycle. */
export function setParent(doc, id, parentId) {
  const i = nodeIndex(doc, id);
  if (i < 0) throw new RangeError(`unknown node ${JSON.stringify(id)}`);
  const node = doc.scene.nodes[i];
  if (parentId === undefined) parentId = null;
  if (parentId !== null) {
    const byId = new Map(doc.scene.nodes.map((n) => [n.id, n]));
    if (!byId.has(parentId)) throw new RangeError(`unknown parent node ${JSON.stringify(parentId)}`);
    // One lookup a level (a find per level is 10,000 x 10,000 steps on a deep chain).
    for (let p = parentId, seen = 0; p != null && seen <= byId.size; p = byId.get(p)?.parent, seen++) {
      if (p === id) {
        throw new RangeError(parentId === id
          ? `node ${JSON.stringify(node.name)} cannot be its own parent`
          : `node ${JSON.stringify(node.name)} cannot go inside ${JSON.stringify(nodeById(doc, parentId).name)}, which is inside it`);
      }
    }
  }
  if (node.parent === parentId) return doc;
  const nodes = doc.scene.nodes.slice();
  nodes[i] = { ...node, parent: parentId };
  return withNodes(doc, nodes);
}

/** Moves node `id` to position `to` of the node list (clamped). */
export function reorderNode(doc, id, to) {
  const from = nodeIndex(doc, id);
  if (from < 0) return doc;
  const nodes = doc.scene.nodes.slice();
  const target = Math.max(0, Math.min(nodes.length - 1, Math.trunc(to)));
  if (target === from) return doc;
  const [n] = nodes.splice(from, 1);
  nodes.splice(target, 0, n);
  return withNodes(doc, nodes);
}

/**
 * Sets scene.width and scene.height (integers from 1 to 16384) and scene.background ("none" or
 * a hex colour, stored in lower case).
 */
export function setSceneProps(doc, props) {
  const scene = { ...doc.scene };
  for (const k of Object.keys(props)) {
    const v = props[k];
    if (v === undefined) continue;
    if (k === 'width' || k === 'height') {
      if (!Number.isInteger(v) || v < 1 || v > LIMITS.maxSceneSize) throw new RangeError(`${k}: expected an integer from 1 to ${LIMITS.maxSceneSize}`);
      scene[k] = v;
    } else if (k === 'background') {
      if (typeof v !== 'string' || !/^(?:none|#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8}))$/i.test(v)) {
        throw new RangeError('background: expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)');
      }
      scene.background = v.toLowerCase();
    } else throw new RangeError(`unknown scene property ${JSON.stringify(k)} (expected width, height, background)`);
  }
  return { ...doc, scene };
}
