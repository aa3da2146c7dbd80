// Edits of the document as pure functions doc -> doc. Unchanged curves are shared with the input
// document (structural sharing keeps undo cheap); the input is never mutated. Scene nodes and path
// tracks refer to curves by id: removing a curve takes it out of its node and removes the path
// tracks that follow it (nodes.js detachCurves), so every output stays a valid document.
import {
  insertKey, setContinuity, reverse, moveKey, moveHandle, convert, convertSteps,
} from '../splines/index.js';
import { shapeDistance, shapeDistanceSteps } from '../splines/distance.js';
import { translateKeys, translateKey } from '../splines/edit.js';
import { mapShapes, copyShapeTrack, shapeTrackFor } from './shapekeys.js';
import { makeCurve, newCurveId, LimitError, curvesOver } from './document.js';
import { PARAMETERIZATIONS, DEFAULT_PARAMETERIZATION } from '../splines/parameterization.js';

export { LimitError, curvesOver, keysOver, nodesOver, tracksOver, limitProblem } from './document.js';
/** The one "shape moved" measure (splines/distance.js), here for the document's callers. */
export { shapeDistance };
import { restore, FORMAT, VERSION } from './restore.js';
import { detachCurves, nodeOfCurve } from './nodes.js';

export const curveById = (doc, id) => doc.curves.find((c) => c.id === id) ?? null;
export const curveIndex = (doc, id) => doc.curves.findIndex((c) => c.id === id);

/** Replace curve `id` by fn(curve) (same id); fn returning null removes it and its references. */
export function updateCurve(doc, id, fn) {
  const i = curveIndex(doc, id);
  if (i < 0) return doc;
  const next = fn(doc.curves[i]);
  if (next === doc.curves[i]) return doc;
  const curves = doc.curves.slice();
  if (next) { curves[i] = next; return { ...doc, curves }; }
  curves.splice(i, 1);
  return detachCurves({ ...doc, curves }, [id]);
}

export function addCurve(doc, curve, index = doc.curves.length) {
  const curves = doc.curves.slice();
  curves.splice(index, 0, curve);
  return { ...doc, curves };
}

export const removeCurve = (doc, id) => updateCurve(doc, id, () => null);

/** Move curve `id` to position `to` in the list (drawing order: later is on top). */
export function reorderCurve(doc, id, to) {
  const from = curveIndex(doc, id);
  if (from < 0) return doc;
  const target = Math.max(0, Math.min(doc.curves.length - 1, to));
  if (target === from) return doc;
  const curves = doc.curves.slice();
  const [c] = curves.splice(from, 1);
  curves.splice(target, 0, c);
  return { ...doc, curves };
}

/**
 * Set top-level properties of a curve: name, hidden, closed, style (merged), and a Catmull-Rom
 * curve's parameterization ("uniform" removes the field: the default). A parameterization for
 * another type, or an unknown one, is refused with a RangeError that says why.
 */
export function setCurveProps(doc, id, props) {
  const c0 = curveById(doc, id);
  // Opening or closing is structural: every shape key opens or closes alike (a Hermite key's closing rates).
  if (c0 && 'closed' in props && !!props.closed !== !!c0.closed && shapeTrackFor(doc, id)) {
    const closed = !!props.closed;
    const shut = (c) => ({ ...c, closed, keys: closed && c.type === 'hermite' ? closingRates(c.keys) : c.keys });
    doc = mapShapes(doc, id, shut(c0), (c) => ({ curve: shut(c) })).doc;
  }
  return updateCurve(doc, id, (c) => {
    const next = { ...c };
    if ('parameterization' in props) {
      const p = props.parameterization;
      if (!PARAMETERIZATIONS.includes(p)) throw new RangeError(`parameterization: expected one of ${PARAMETERIZATIONS.join(', ')}`);
      if (c.type !== 'catmull-rom') throw new RangeError(`a parameterization is a setting of Catmull-Rom curves; "${c.name}" is ${c.type}`);
      if (p === DEFAULT_PARAMETERIZATION) delete next.parameterization; else next.parameterization = p;
    }
    if ('name' in props) next.name = String(props.name).slice(0, 200);
    if ('hidden' in props) next.hidden = !!props.hidden;
    if ('closed' in props) next.closed = !!props.closed;
    if (props.style) next.style = { ...c.style, ...props.style };
    if (next.closed && !c.closed && c.type === 'hermite') next.keys = closingRates(c.keys);
    return next;
  });
}

/**
 * Closing an open Hermite curve uses two rates the open curve ignored: the first key's in rate and
 * the last key's out rate. A smooth key gets the rate its label says (C1/C2: equal to its other
 * rate; G1: along it, keeping its own length when it has one), or, with no rate at all, the
 * Catmull-Rom rate of its neighbours, so no cusp sits under a smooth marker. Corners keep theirs.
 */
function closingRates(keys) {
  const n = keys.length;
  if (n < 2) return keys;
  const fix = (k, side, other, prev, next) => {
    if (k.continuity === 'C0') return k;
    let r = k[other];
    if (!r[0] && !r[1]) r = [(next.p[0] - prev.p[0]) / 2, (next.p[1] - prev.p[1]) / 2];
    let v = r;
    const own = Math.hypot(k[side][0], k[side][1]), len = Math.hypot(r[0], r[1]);
    if (k.continuity === 'G1' && own > 0 && len > 0) v = [r[0] * own / len, r[1] * own / len];
    return { ...k, [side]: [v[0] + 0, v[1] + 0], [other]: [r[0] + 0, r[1] + 0] };
  };
  const out = keys.slice();
  out[0] = fix(keys[0], 'in', 'out', keys[n - 1], keys[1]);
  out[n - 1] = fix(out[n - 1], 'out', 'in', out[n - 2], out[0]);
  return out;
}

/**
 * Change a curve's basis: { doc, exact, deviation }. deviation is how far the shape moved:
 * distance.js's shapeDistance (a sampled Hausdorff distance, exact distances to the other curve).
 */
export function convertCurve(doc, id, type) {
  const steps = convertCurveSteps(doc, id, type);
  for (;;) { const s = steps.next(); if (s.done) return s.value; }
}

/**
 * convertCurve in steps (a generator yielding the fraction done, returning what convertCurve
 * returns), so the editor can show progress and offer Cancel on a huge curve. Dropping it
 * changes nothing.
 */
export function* convertCurveSteps(doc, id, type) {
  const c = curveById(doc, id);
  if (!c || c.type === type) return { doc, exact: true, deviation: 0 };
  // The conversion, then (when it is not exact) the measure of the change, in steps of their own
  // (the measure: about a second on 100,000 keys): 0.9 of the progress, then the last 0.1.
  const conversion = convertSteps(c, type);
  let s;
  while (!(s = conversion.next()).done) yield 0.9 * s.value;
  const { curve, exact } = s.value;
  let deviation = 0;
  if (!exact) {
    yield 0.9;
    const measure = shapeDistanceSteps(c, curve);
    while (!(s = measure.next()).done) yield 0.9 + 0.1 * s.value;
    deviation = s.value;
  }
  // Every shape key is converted too (exactly where the conversion of the curve is; a fit otherwise).
  let shaped = { doc, deviation: 0 };
  if (shapeTrackFor(doc, id)) {
    yield 0.95;
    shaped = mapShapes(doc, id, curve, (sc) => {
      const r = convert(sc, type);
      return { curve: r.curve, deviation: r.exact ? 0 : shapeDistance(sc, r.curve) };
    });
  }
  return { doc: updateCurve(shaped.doc, id, () => curve), exact: exact && shaped.deviation === 0, deviation: Math.max(deviation, shaped.deviation) };
}

/** Move keys `indices` of curve `id` by delta (Bezier handles travel with their keys). */
export function moveKeys(doc, id, indices, [dx, dy]) {
  return updateCurve(doc, id, (c) => translateKeys(c, indices, [dx, dy]));
}

/** Move every key of a curve by delta. */
export const moveCurve = (doc, id, delta) => {
  const c = curveById(doc, id);
  return c ? moveKeys(doc, id, c.keys.map((_, i) => i), delta) : doc;
};

/**
 * Where pasted content goes, as a delta [dx, dy]: none when the centre of its box is inside the
 * view's box (it lands where it was copied, as in Figma), else the move that puts its centre at the
 * view's centre, rounded to a power of ten about a hundredth of the view's width so coordinates
 * stay tidy. Boxes are { min: [x, y], max: [x, y] }.
 */
export function placeInView(box, view) {
  const cx = (box.min[0] + box.max[0]) / 2, cy = (box.min[1] + box.max[1]) / 2;
  if (cx >= view.min[0] && cx <= view.max[0] && cy >= view.min[1] && cy <= view.max[1]) return [0, 0];
  const width = Math.max(view.max[0] - view.min[0], view.max[1] - view.min[1]);
  const e = width > 0 ? Math.floor(Math.log10(width / 100)) : 0;
  // Whole steps; below 1, written back through toFixed so 0.1 steps give 0.3, not 0.30000000000000004.
  const round = (v) => (e >= 0 ? Math.round(v / 10 ** e) * 10 ** e : Number((Math.round(v * 10 ** -e) / 10 ** -e).toFixed(-e)));
  return [round((view.min[0] + view.max[0]) / 2 - cx), round((view.min[1] + view.max[1]) / 2 - cy)];
}

export const setKeyPosition = (doc, id, index, p) => updateCurve(doc, id, (c) => moveKey(c, index, p));

export const setHandle = (doc, id, index, side, pos, opts) =>
  updateCurve(doc, id, (c) => moveHandle(c, index, side, pos, opts));

/**
 * Set the continuity of several keys of one curve. Handles that the change leaves where they were
 * but for rounding (a Hermite rate taken through Bezier form and back) keep their old value, and
 * new values within a few ulps of a 12-digit decimal are that decimal: the file stores 60, not
 * 59.99999999999999 (the shape moves by less than 1e-15 of its size).
 */
export function setContinuityOf(doc, id, indices, continuity) {
  return updateCurve(doc, id, (c) => {
    const next = indices.reduce((cur, i) => (cur.keys[i] ? setContinuity(cur, i, continuity) : cur), c);
    if (next === c || next.keys.length !== c.keys.length) return next;
    const keys = next.keys.map((k, i) => (k === c.keys[i] || !k.in ? k : { ...k, in: denoise(k.in, c.keys[i].in), out: denoise(k.out, c.keys[i].out) }));
    return { ...next, keys };
  });
}

const ULPS = 8 * Number.EPSILON;
function denoise(v, was) {
  const clean = (x, w) => {
    if (w !== undefined && Math.abs(x - w) <= ULPS * Math.abs(x)) return w;
    const r = +x.toPrecision(12);
    return Math.abs(x - r) <= ULPS * Math.abs(x) ? r : x;
  };
  return [clean(v[0], was?.[0]), clean(v[1], was?.[1])];
}

/**
 * Insert a key at u: { doc, index, exact, refused, deviation } (deviation: how far the shape
 * moved, shapeDistance's measure; 0 when exact). At an existing key (a click on a key or past a
 * curve's end) nothing is inserted: the same document, `refused: true`, `index` that key.
 */
export function insertKeyAt(doc, id, u) {
  const c = curveById(doc, id);
  const r = insertKey(c, u);
  if (r.refused) return { doc, index: r.index, exact: true, refused: true, deviation: 0 };
  // A curve with shape keys gets the key in every shape, at the same u (the same segment and t):
  // exact subdivision for Bezier and Hermite, the closest fit for the others.
  const shaped = mapShapes(doc, id, r.curve, (sc) => {
    const q = insertKey(sc, u, { force: true });
    if (q.refused || q.index !== r.index) throw new RangeError(`"${c.name}" has shape keys, and a key cannot go at the same place in every one of them here`);
    return q;
  });
  const deviation = Math.max(r.deviation, shaped.deviation);
  return { doc: updateCurve(shaped.doc, id, () => r.curve), index: r.index, exact: r.exact && shaped.deviation === 0, refused: false, deviation };
}

/** Add a key at the end (or, with atStart, the start) of a curve: { doc, index }. */
export function appendKey(doc, id, key, atStart = false) {
  const c = curveById(doc, id);
  // With shape keys, each shape gets the key where it stands from that shape's end key.
  if (c && shapeTrackFor(doc, id)) {
    const end = atStart ? c.keys[0] : c.keys[c.keys.length - 1];
    const expect = { ...c, keys: atStart ? [key, ...c.keys] : [...c.keys, key] };
    doc = mapShapes(doc, id, expect, (sc) => {
      const e = atStart ? sc.keys[0] : sc.keys[sc.keys.length - 1];
      const k = translateKey(sc.type, key, [e.p[0] - end.p[0], e.p[1] - end.p[1]]);
      return { curve: { ...sc, keys: atStart ? [k, ...sc.keys] : [...sc.keys, k] } };
    }).doc;
  }
  let index = 0;
  const next = updateCurve(doc, id, (c) => {
    index = atStart ? 0 : c.keys.length;
    return { ...c, keys: atStart ? [key, ...c.keys] : [...c.keys, key] };
  });
  return { doc: next, index };
}

/**
 * Delete keys of a curve. The neighbours keep their handles and continuity; a curve left with
 * fewer than two keys is removed. Returns { doc, removedCurve }.
 */
export function deleteKeys(doc, id, indices) {
  const c = curveById(doc, id);
  if (!c) return { doc, removedCurve: false };
  const drop = new Set(indices);
  const keys = c.keys.filter((_, i) => !drop.has(i));
  if (keys.length < 2) return { doc: removeCurve(doc, id), removedCurve: true };
  const shaped = mapShapes(doc, id, { ...c, keys }, (sc) => ({ curve: { ...sc, keys: sc.keys.filter((_, i) => !drop.has(i)) } })).doc;
  return { doc: updateCurve(shaped, id, () => ({ ...c, keys })), removedCurve: false };
}

export function reverseCurve(doc, id) {
  const c = curveById(doc, id);
  const shaped = c ? mapShapes(doc, id, reverse(c), (sc) => ({ curve: reverse(sc) })).doc : doc;
  return updateCurve(shaped, id, (x) => reverse(x));
}

/** A new curve from scratch (fresh id and name). */
export function createCurve(doc, spec) {
  const curve = makeCurve(doc, spec);
  return { doc: addCurve(doc, curve), id: curve.id };
}

/** Throws LimitError when a document of `n` curves would be over the limit. */
function roomForCurves(n) {
  const over = curvesOver(n);
  if (over) throw new LimitError(over);
}

/**
 * Copy of a curve, offset a little, placed above it: { doc, id }. The copy of a node's curve goes
 * into the same node, right after the original. Throws LimitError on a document already holding
 * the most curves it may.
 */
export function duplicateCurve(doc, id, offset = [10, 10]) {
  const i = curveIndex(doc, id);
  if (i < 0) return { doc, id: null };
  roomForCurves(doc.curves.length + 1);
  const c = doc.curves[i];
  const { keys } = translateKeys(c, c.keys.keys(), offset);
  const copy = { ...c, id: newCurveId(doc), name: `${c.name} copy`.slice(0, 200), keys };
  let next = addCurve(doc, copy, i + 1);
  // The copy moves as the original does: its shape keys are copied, offset alike.
  next = copyShapeTrack(next, id, copy.id, (shape) => translateKeys({ ...c, keys: shape }, shape.keys(), offset).keys);
  const node = nodeOfCurve(doc, id);
  if (node) {
    const curves = node.shape.curves.slice();
    curves.splice(curves.indexOf(id) + 1, 0, copy.id);
    const nodes = next.scene.nodes.map((n) => (n === node ? { ...n, shape: { ...n.shape, curves } } : n));
    next = { ...next, scene: { ...next.scene, nodes } };
  }
  return { doc: next, id: copy.id };
}

/**
 * Append imported curves, giving fresh ids to any that collide and numbered names to names in
 * use: { doc, ids }. Linear in the curves of both: ids and names are looked up in sets built once.
 * Throws LimitError when the document would hold more than LIMITS.maxCurves curves (nothing is
 * appended), DocumentError for a curve restore() rejects.
 */
export function appendCurves(doc, curves) {
  roomForCurves(doc.curves.length + curves.length);
  // Imported curves pass through restore() like any input, so they get every field in normal form.
  // (Ids are given afresh where they would collide, so they are left out of that check.)
  const withoutId = (c) => { if (c === null || typeof c !== 'object' || Array.isArray(c)) return c; const { id, ...rest } = c; return rest; };
  const normal = restore({ format: FORMAT, version: VERSION, curves: curves.map(withoutId) }).curves;
  const ids = new Set(), used = new Set();
  for (const c of doc.curves) { ids.add(c.id); used.add(c.name); }
  const name = namer(used);
  let fresh = 1;
  const out = doc.curves.slice();
  const added = [];
  normal.forEach((c, k) => {
    const wanted = curves[k].id;
    let id = wanted;
    if (!(typeof wanted === 'string' && wanted.length > 0 && wanted.length <= 64 && !ids.has(wanted))) {
      while (ids.has(`c${fresh}`)) fresh++;
      id = `c${fresh}`;
    }
    ids.add(id);
    out.push({ ...c, id, name: name(c.name) });
    added.push(id);
  });
  return { doc: { ...doc, curves: out }, ids: added };
}

/** `name`, or the same name with the next free number ("Path 3") if a curve has it already. */
export function uniqueName(doc, name) {
  return namer(new Set(doc.curves.map((c) => c.name)))(name);
}

/**
 * A function giving names unique within `used` (which it extends with every name it gives).
 * Where the search for a free number of a base stopped is remembered: the numbers below it are
 * taken and stay taken, so n names "Path" cost O(n), not O(n^2).
 */
function namer(used) {
  const from = new Map();
  return (name) => {
    if (!used.has(name)) { used.add(name); return name; }
    const m = /^(.*?)(?: (\d+))?$/.exec(name);
    const start = Number(m[2] ?? 1), slot = `${start} ${m[1]}`;
    let n = Math.max(start, from.get(slot) ?? start);
    // Names are at most 200 characters: the base gives way to the number.
    const named = (k) => `${m[1].slice(0, 199 - String(k).length)} ${k}`;
    while (used.has(named(n))) n++;
    from.set(slot, n + 1);
    const out = named(n);
    used.add(out);
    return out;
  };
}
