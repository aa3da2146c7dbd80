// Morph to...: a curve (or a node's curves) gets shape keys going to another outline, as pure
// commands doc -> { doc, info }. The outlines are matched by src/splines/morph.js (Bezier form,
// exact subdivision to one key count, the start key and direction of least travel); the first
// curve is taken to that structure in every shape key it already has (the same operations made
// on each: they change no shape), then keyed at `time` with its own shape and at `time +
// duration` with the second's. The document layer does not evaluate tracks or poses: the caller
// passes the curves as they are at that time and the map from the second's space into the
// first's. Unchanged parts of the document are shared.
import { matchOutlines, applyOps, bezierOf, pairContours, centroidOf } from '../splines/morph.js';
import { transformCurve } from '../splines/affine.js';
import { LIMITS } from '../limits.js';
import { setShapeKey, mapShapes } from './shapekeys.js';
import { setCurveProps, curveById } from './commands.js';
import { newCurveId, curvesOver } from './document.js';

const quote = (s) => `“${String(s).slice(0, 60)}”`;

/**
 * Curve `id` of `doc` shaped for a morph: `ops` (splines/morph.js) made on its own keys and on
 * every shape key it has. `shown` is the curve as it is at the morph's time.
 */
function reshape(doc, id, shown, ops) {
  if (!ops.length) return doc;
  const curve = curveById(doc, id);
  const expect = applyOps({ ...curve, keys: shown.keys }, ops);
  const shaped = mapShapes(doc, id, expect, (sc) => ({ curve: applyOps(sc, ops) })).doc;
  const own = applyOps(curve, ops);
  return { ...shaped, curves: shaped.curves.map((c) => (c.id === id ? { ...own, id, name: c.name, style: c.style, hidden: c.hidden } : c)) };
}

function checkTimes(doc, time, duration) {
  if (!Number.isFinite(time) || Math.abs(time) > LIMITS.maxDuration) throw new RangeError(`time: expected seconds from -${LIMITS.maxDuration} to ${LIMITS.maxDuration}`);
  if (!(duration > 0) || time + duration > LIMITS.maxDuration) throw new RangeError(`a morph lasts more than 0 s and ends by ${LIMITS.maxDuration} s`);
}

// The animation long enough to hold the morph's end (said in the notes).
function fitDuration(doc, end, notes) {
  if (end <= doc.animation.duration + 1e-9) return doc;
  notes.push(`the animation is now ${Number(end.toFixed(3))} s long, so the morph's end is in it`);
  return { ...doc, animation: { ...doc.animation, duration: Math.min(LIMITS.maxDuration, end) } };
}

/**
 * Morph curve `id` into `target` (a curve of any type, in its own space; `map` the affine map from
 * that space into curve id's, default none). `shown`: curve `id` as it is at `time` (default: as
 * stored). Options: duration (s, default 1), start ({ rotation, reversed }: the start key chosen
 * instead of the least travel), reversal (try the other direction; default true), names
 * ([first, second] for the notes), hide (a curve id to hide: the target, whose outline the first
 * now reaches). Returns { doc, info: { count, start, notes, markers: { source, target } } }, the
 * markers the keys' positions of both shapes in curve id's space, in corresponding order.
 */
export function morphCurve(doc, id, target, { time = 0, duration = 1, map = null, shown = null, start = null, reversal = true, names = null, hide = null } = {}) {
  const curve = curveById(doc, id);
  if (!curve) throw new RangeError(`unknown curve ${JSON.stringify(id)}`);
  checkTimes(doc, time, duration);
  const from = shown ?? curve;
  if (from.keys.length < 2 || target.keys.length < 2) throw new RangeError('a morph goes between two outlines of at least two keys each');
  const to = map ? transformCurve(bezierOf(target), map) : target;
  const label = names ?? [quote(curve.name), quote(target.name ?? 'the other curve')];
  const m = matchOutlines(from, to, { start, reversal, names: label });
  if (m.count * 2 > LIMITS.maxKeys) throw new RangeError(`a morph of ${m.count} keys is more than a curve's shape track holds`);
  let out = reshape(doc, id, from, m.sourceOps);
  out = setShapeKey(out, id, time, m.source.keys);
  out = setShapeKey(out, id, time + duration, m.target.keys);
  const notes = m.notes.slice();
  out = fitDuration(out, time + duration, notes);
  if (hide && hide !== id && curveById(out, hide) && !curveById(out, hide).hidden) out = setCurveProps(out, hide, { hidden: true });
  const cut = m.targetOps.some((op) => op.kind === 'cut');
  return { doc: out, info: { count: m.count, closed: m.closed, cut, start: m.start, notes, markers: { source: m.source.keys.map((k) => k.p), target: m.target.keys.map((k) => k.p) } } };
}

/**
 * Morph the curves of node `nodeId` into `targets` (curves in their own space, `map` into the
 * node's): contours are paired by area and place (splines/morph.js pairContours, as "O" to "8"
 * needs), each pair morphed as morphCurve does. A target contour with no partner gets a new curve
 * in the node that grows from a point at its centre; a contour of the node with no partner
 * shrinks to a point at its own centre. `shown` maps a curve id to the curve as it is at `time`.
 * Returns { doc, info: { pairs: [[curveId, targetIndex]], grown: [ids], shrunk: [ids], notes } }.
 */
export function morphNode(doc, nodeId, targets, { time = 0, duration = 1, map = null, shown = new Map(), names = null, hide = [] } = {}) {
  const node = doc.scene.nodes.find((n) => n.id === nodeId);
  if (!node) throw new RangeError(`unknown node ${JSON.stringify(nodeId)}`);
  checkTimes(doc, time, duration);
  const own = node.shape.curves.map((cid) => shown.get(cid) ?? curveById(doc, cid)).filter((c) => c && c.keys.length >= 2);
  const goals = targets.filter((c) => c.keys.length >= 2).map((c) => (map ? { ...transformCurve(bezierOf(c), map), name: c.name } : c));
  if (!own.length || !goals.length) throw new RangeError('a morph of nodes needs outlines of at least two keys in both');
  const label = names ?? [quote(node.name), 'the other node'];
  const { pairs, onlyA, onlyB } = pairContours(own.map(bezierOf), goals.map(bezierOf));
  // A nonzero compound keeps every contour's direction, so its holes stay holes.
  const reversal = node.shape.fillRule !== 'nonzero';
  let out = doc;
  const notes = [], info = { pairs: [], grown: [], shrunk: [], notes, curves: [] };
  for (const [i, j] of pairs) {
    const r = morphCurve(out, own[i].id, goals[j], { time, duration, shown: own[i], reversal, names: [quote(own[i].name), quote(goals[j].name ?? `contour ${j + 1}`)] });
    out = r.doc;
    info.pairs.push([own[i].id, j]);
    (info.curves ??= []).push({ id: own[i].id, cut: r.info.cut, closed: r.info.closed });
  }
  if (onlyA.length || onlyB.length) {
    notes.push(`${label[0]} has ${own.length} contour${own.length === 1 ? '' : 's'} and ${label[1]} ${goals.length}: contours are paired by area and place${onlyB.length ? `; ${onlyB.length} new one${onlyB.length === 1 ? ' grows' : 's grow'} from a point at ${onlyB.length === 1 ? 'its' : 'their'} centre` : ''}${onlyA.length ? `; ${onlyA.length} of ${label[0]} shrink${onlyA.length === 1 ? 's' : ''} to a point` : ''}`);
  }
  for (const i of onlyA) {
    const c = bezierOf(own[i]), at = centroidOf(c);
    const point = { ...c, keys: c.keys.map((k) => ({ ...k, p: at.slice(), in: at.slice(), out: at.slice() })) };
    const r = morphCurve(out, own[i].id, point, { time, duration, shown: own[i], reversal: false, start: { rotation: 0, reversed: false } });
    out = r.doc;
    info.shrunk.push(own[i].id);
  }
  for (const j of onlyB) {
    const over = curvesOver(out.curves.length + 1);
    if (over) throw new RangeError(over);
    const g = bezierOf(goals[j]), at = centroidOf(g), id = newCurveId(out);
    // Styled as the node's first curve (a compound fills in its first filled curve's colour anyway).
    const style = own[0].style;
    const grown = { id, name: `${goals[j].name ?? 'Contour'} (grown)`.slice(0, 200), type: 'bezier', closed: g.closed, hidden: false,
      keys: g.keys.map((k) => ({ p: at.slice(), in: at.slice(), out: at.slice(), continuity: k.continuity })), style };
    out = { ...out, curves: [...out.curves, grown] };
    out = { ...out, scene: { ...out.scene, nodes: out.scene.nodes.map((n) => (n.id === nodeId ? { ...n, shape: { ...n.shape, curves: [...n.shape.curves, id] } } : n)) } };
    out = setShapeKey(out, id, time, grown.keys);
    out = setShapeKey(out, id, time + duration, g.keys);
    info.grown.push(id);
  }
  out = fitDuration(out, time + duration, notes);
  for (const h of hide) if (curveById(out, h) && !curveById(out, h).hidden) out = setCurveProps(out, h, { hidden: true });
  return { doc: out, info };
}

/** Whether a curve could take part in a morph now: { ok, why }. */
export function morphable(doc, id) {
  const c = curveById(doc, id);
  if (!c) return { ok: false, why: 'there is no such curve' };
  if (c.keys.length < 2) return { ok: false, why: `${quote(c.name)} has one key: a morph goes between outlines` };
  return { ok: true, why: '' };
}
