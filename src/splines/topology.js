// Node operations that change a curve's topology or reshape one span, as pure functions (the
// arguments are never changed), in the vocabulary of keys.js (handle vectors hIn, hOut):
//   breakCurve     open: two curves sharing key k (each keeps its handles); closed: opened at k
//   joinCurves     two open curves end to end (coincident ends merge into one key)
//   joinAtEnds     two open curves at the ends chosen ('start' | 'end' of each), oriented for joinCurves
//   closeEnds      the two ends of one open curve (coincident ends merge)
//   deleteKeepingShape  (keepshape.js) remove keys, refitting the span they leave
//   bendSegment    move segment i's point at t by delta exactly, least-norm change of its controls
// Bending: smooth neighbours keep their label: after a handle of a C1/G1 key moves, its other
// handle follows (enforce with the moved side kept): C1 mirrored, G1 aligned with its own length.
import { structure, segmentCount, segmentBasis } from './segments.js';
import { segmentAt } from './evaluate.js';
import { weights } from './bases.js';
import { handles, withHandles, enforce, classify, HAS_HANDLES } from './keys.js';
import { extentOfCurve, toleranceOf, roundingOf } from './tolerance.js';
import { reverse } from './edit.js';
import { keepCurvature } from './curvature.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const scale = (a, k) => [a[0] * k, a[1] * k];
const norm = (a) => Math.hypot(a[0], a[1]);
const copyKey = (k) => ({ ...k });

/**
 * Break at key k. Open curve: [left, right], keys 0..k and k..n-1 (key k in both; the second curve
 * gets id `${id}-2`). Closed curve: [opened], starting and ending at key k. Bezier and Hermite keep
 * their shape exactly; a B-spline or Catmull-Rom key becomes an end (repeated), so the segments
 * beside it change unless it was a corner already (`exact` says which).
 */
export function breakCurve(curve, k) {
  const n = curve.keys.length;
  if (!Number.isInteger(k) || k < 0 || k >= n) throw new Error(`there is no key ${k} in a curve of ${n} keys`);
  const exact = HAS_HANDLES(curve.type) || curve.keys[k].continuity === 'C0';
  if (curve.closed) {
    if (n < 2) throw new Error('a closed curve needs two keys before it can be opened');
    const keys = [...curve.keys.slice(k), ...curve.keys.slice(0, k), copyKey(curve.keys[k])];
    return { curves: [{ ...curve, closed: false, keys }], exact };
  }
  if (k === 0 || k === n - 1) throw new Error('that key is an end of the curve already: break at a key between the ends');
  return {
    curves: [{ ...curve, keys: curve.keys.slice(0, k + 1) }, { ...curve, id: `${curve.id}-2`, keys: curve.keys.slice(k) }],
    exact,
  };
}

/** The tolerance within which two end keys are "the same point" (tolerance.js of both curves). */
export function endTolerance(a, b = a) {
  const ea = extentOfCurve(a), eb = extentOfCurve(b);
  return toleranceOf({ size: Math.max(ea.size, eb.size), magnitude: Math.max(ea.magnitude, eb.magnitude) }, 1e-9);
}

// The merged key of `last` (an end of the curve before) and `first` (the start of the curve
// after): last's position and in-handle, first's out-handle. Labels both copies agree on are
// kept when the handles satisfy them (so breaking and joining gives the key back exactly).
function mergeKeys(type, last, first) {
  if (!HAS_HANDLES(type)) return { ...last, continuity: last.continuity === first.continuity ? last.continuity : last.continuity };
  const [hIn] = handles(type, last), [, hOut] = handles(type, first);
  const abs = roundingOf(Math.max(Math.abs(last.p[0]), Math.abs(last.p[1])));
  const c = classify(hIn, hOut, 1e-9, abs);
  const L = last.continuity === first.continuity ? last.continuity : null;
  const keep = L && (L === 'C0' || L === c || (L === 'G1' && c === 'C1'));
  return { ...withHandles(type, last, hIn, hOut), continuity: keep ? L : c };
}

/**
 * Join the end of open curve `a` to the start of open curve `b` (same type; orient them first
 * with reverse): { curve, merged }. Ends within `tol` merge into one key; else a segment joins
 * them. The result has a's id, name and style.
 */
function joinCurves(a, b, tol = endTolerance(a, b)) {
  if (a.type !== b.type) throw new Error(`a ${a.type} curve and a ${b.type} curve cannot be joined; convert one first`);
  if (a.closed || b.closed) throw new Error('only open curves can be joined end to end');
  const last = a.keys[a.keys.length - 1], first = b.keys[0];
  const merged = norm(sub(last.p, first.p)) <= tol;
  const keys = merged
    ? [...a.keys.slice(0, -1), mergeKeys(a.type, last, first), ...b.keys.slice(1)]
    : [...a.keys, ...b.keys];
  return { curve: { ...a, keys }, merged };
}

/**
 * Join end `endA` of open curve a to end `endB` of open curve b ('start' | 'end'): a is reversed
 * when its start is chosen and b when its end is, so the chosen ends meet: { curve, merged }. The
 * result runs from a's other end to b's other end, with a's id, name and style.
 */
export function joinAtEnds(a, endA, b, endB, tol) {
  for (const e of [endA, endB]) if (e !== 'start' && e !== 'end') throw new Error(`an end is "start" or "end", not ${JSON.stringify(e)}`);
  const first = endA === 'end' ? a : reverse(a), second = endB === 'start' ? b : reverse(b);
  return joinCurves(first, second, tol ?? endTolerance(first, second));
}

/**
 * Close an open curve by joining its last key to its first: { curve, merged }. Coincident ends
 * merge (the first key takes the last key's in-handle); otherwise the closing segment is new
 * (a Hermite curve's unused end rates are the caller's to set: commands.js closingRates).
 */
export function closeEnds(curve, tol = endTolerance(curve)) {
  if (curve.closed) throw new Error('the curve is closed already');
  const n = curve.keys.length;
  if (n < 2) throw new Error('a curve needs two keys before it can be closed');
  const last = curve.keys[n - 1], first = curve.keys[0];
  const merged = n > 2 && norm(sub(last.p, first.p)) <= tol;
  if (!merged) return { curve: { ...curve, closed: true }, merged };
  const keys = curve.keys.slice(0, -1);
  keys[0] = mergeKeys(curve.type, last, first);
  return { curve: { ...curve, closed: true, keys }, merged };
}

function setHandle(type, key, side, h, isEnd) {
  let [hIn, hOut] = handles(type, key);
  if (side === 'out') hOut = h; else hIn = h;
  if (!isEnd) [hIn, hOut] = enforce(key.continuity, hIn, hOut, side);
  return withHandles(type, key, hIn, hOut);
}

/**
 * Move the point of segment i at local t (0 < t < 1) by delta: { curve, moved } (moved: the keys
 * whose data changed). Bezier/Hermite: the inner controls P1 += w1 delta, P2 += w2 delta with the
 * least-norm weights w_j = b_j(t) / (b1(t)^2 + b2(t)^2), so B(t) moves by exactly delta and the
 * ends stay; a smooth end key (C1/G1 with a segment on its other side) then has its other handle
 * follow its label (C1 mirrored, G1 re-aligned keeping its length), which reshapes that
 * neighbouring segment a little. B-spline/Catmull-Rom: the window's keys K_j move by
 * w_j delta / sum(w^2) (weights of repeated keys summed): the least-norm move of the keys that
 * make P(t) move by exactly delta.
 */
export function bendSegment(curve, i, t, delta) {
  const m = segmentCount(curve);
  if (!Number.isInteger(i) || i < 0 || i >= m) throw new Error(`there is no segment ${i} in a curve of ${m} segments`);
  if (!(t > 0 && t < 1)) throw new Error('a segment bends at a point between its ends (0 < t < 1)');
  const n = curve.keys.length, type = curve.type, keys = curve.keys.slice();
  if (HAS_HANDLES(type)) {
    const s = 1 - t, b1 = 3 * s * s * t, b2 = 3 * s * t * t, q = b1 * b1 + b2 * b2;
    const a = i, b = (i + 1) % n;
    const [, hOut] = handles(type, keys[a]), [hIn] = handles(type, keys[b]);
    const isEnd = (j) => !curve.closed && (j === 0 || j === n - 1);
    keys[a] = setHandle(type, keys[a], 'out', add(hOut, scale(delta, b1 / q)), isEnd(a));
    keys[b] = setHandle(type, keys[b], 'in', add(hIn, scale(delta, b2 / q)), isEnd(b));
    // G2 ends (curvature.js) keep the bent handle's length and solve the other.
    return { curve: keepCurvature({ ...curve, keys }, [a, b], { [a]: 'out', [b]: 'in' }), moved: [a, b] };
  }
  const windowStep = (crv, d) => {
    const { refs } = structure(crv), w = weights(segmentBasis(crv, i), t), ks = crv.keys.slice();
    const total = new Map();
    for (let l = 0; l < 4; l++) total.set(refs[4 * i + l], (total.get(refs[4 * i + l]) ?? 0) + w[l]);
    let q = 0;
    for (const v of total.values()) q += v * v;
    for (const [j, v] of total) ks[j] = { ...ks[j], p: add(ks[j].p, scale(d, v / q)) };
    return { curve: { ...crv, keys: ks }, moved: [...total.keys()].sort((x, y) => x - y) };
  };
  const out = windowStep(curve, delta);
  if (!structure(curve).alpha) return out;
  // A centripetal or chordal curve's knots move with its keys, so one linear step misses a little:
  // Newton steps on what is left (the same least-norm move, at the new knots) until the point is
  // where it was sent, to the rounding of the curve's size.
  const target = add(segmentAt(curve, i, t).point, delta), tol = toleranceOf(extentOfCurve(curve));
  for (let k = 0; k < 20; k++) {
    const miss = sub(target, segmentAt(out.curve, i, t).point);
    if (norm(miss) <= tol) break;
    out.curve = windowStep(out.curve, miss).curve;
  }
  return out;
}
