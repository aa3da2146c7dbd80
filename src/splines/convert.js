// Changing a curve's kind. Every kind converts to Bezier pieces exactly (M_bezier^-1 · M_from);
// Bezier and Hermite can represent any chain of cubic pieces, so conversion to them is exact and
// keeps one key per joint. B-spline and Catmull-Rom cannot: each run between corner joints is
// fitted by least squares (fit.js), which reproduces the shape exactly whenever the target kind can
// represent it (a round trip bspline -> bezier -> bspline returns the same keys), and `exact` says
// whether it did (deviation within tolerance.js's "the same": 1e-9 of the curve's size, plus
// rounding at the magnitude of its coordinates).
import { toBeziers } from './bezier.js';
import { fitChain } from './fitshape.js';
import { handles, makeKey, classify, SMOOTH, HAS_HANDLES } from './keys.js';
import { fitRunSteps } from './fit.js';
import { extentOfPieces, toleranceOf, roundingOf } from './tolerance.js';
import { curveKind } from './kinds.js';
/** @import { Curve, CurveType } from './types.js' */

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const GOOD_FIT = 0.01; // a fit within 1% of the curve's size is good enough to stop adding keys
const same = (a, b) => a[0] === b[0] && a[1] === b[1];

// A conversion remembers its source by the identity of the keys it made (documents are immutable:
// any edit makes a new keys array). Converting those keys, unedited, back to the source's type
// returns the source's own keys, so A -> B -> A gives A back exactly, however B was fitted, and
// converting the same keys to the same type again gives the same keys (alternating conversions
// do not drift). After a reload the memory is gone and the fits below decide.
const sources = new WeakMap(); // keys made -> { type, closed, keys, exact, parameterization }: where they came from
const results = new WeakMap(); // source keys -> { [shapeKey]: { [type]: { closed, keys, exact } } }

/**
 * Convert `curve` to `type`: { curve, exact } (`exact`: the result traces the same shape). With
 * `restored: true` the keys are those the curve was converted from (see above); `exact` then
 * says whether that conversion was exact.
 * @param {Curve} curve
 * @param {CurveType} type
 * @returns {{ curve: Curve, exact: boolean, restored?: boolean }}
 */
export function convert(curve, type) {
  const steps = convertSteps(curve, type);
  for (;;) { const s = steps.next(); if (s.done) return s.value; }
}

/**
 * The same conversion in steps, for a caller that shows progress and can cancel: a generator
 * that yields the fraction done (a number in [0, 1), after each fitted run of the curve and
 * each large solve) and returns what convert() returns. Nothing is kept or changed until it
 * returns, so cancelling is dropping the generator (or calling its return()). Pure, like the
 * rest of the core: the caller decides when the next step runs (e.g. one a frame).
 * @param {Curve} curve
 * @param {CurveType} type
 * @returns {Generator<number, { curve: Curve, exact: boolean, restored?: boolean }>}
 */
export function* convertSteps(curve, type) {
  if (!Object.hasOwn(SMOOTH, type)) throw new Error(`unknown curve type "${type}"`); // SMOOTH: the curve kinds'
  if (type === curve.type) return { curve, exact: true };
  // A Catmull-Rom curve's parameterization is part of its shape (the keys alone do not say it).
  const closed = !!curve.closed, src = sources.get(curve.keys), from = shapeKey(curve);
  if (src && src.type === type && src.closed === closed) return { curve: withShape({ ...curve, type, keys: src.keys }, src.parameterization), exact: src.exact, restored: true };
  const done = results.get(curve.keys)?.[from]?.[type];
  if (done && done.closed === closed) return { curve: { ...withShape(curve, undefined), type, keys: done.keys }, exact: done.exact };
  const r = yield* convertAnew(curve, type);
  if (r.curve.keys !== curve.keys && curve.keys.length) {
    sources.set(r.curve.keys, { type: curve.type, closed, keys: curve.keys, exact: r.exact, parameterization: curve.parameterization });
    let byShape = results.get(curve.keys);
    if (!byShape) results.set(curve.keys, (byShape = {}));
    (byShape[from] ??= {})[type] = { closed, keys: r.curve.keys, exact: r.exact };
  }
  return r;
}

// What besides its keys decides a curve's shape: its type and, for Catmull-Rom, the parameterization.
const shapeKey = (curve) => `${curve.type}/${curve.parameterization ?? 'uniform'}`;
// The curve with `parameterization` set (kept only on Catmull-Rom curves, when not uniform).
function withShape(curve, parameterization) {
  const out = { ...curve };
  if (out.type === 'catmull-rom' && parameterization && parameterization !== 'uniform') out.parameterization = parameterization;
  else delete out.parameterization;
  return out;
}

function* convertAnew(curve, type) {
  // A fit to Catmull-Rom is uniform (fit.js: the notes' basis, linear in the keys).
  const base = withShape({ ...curve, type }, undefined);
  const keys = curve.keys;
  if (keys.length < 2) {
    return { curve: { ...base, keys: keys.map((k) => makeKey(type, k.p, ...(HAS_HANDLES(type) ? handles(curve.type, k) : []))) }, exact: true };
  }
  if (HAS_HANDLES(curve.type) && HAS_HANDLES(type)) {
    // Key for key: the handle vectors are the same in both kinds; continuity is kept as chosen
    // (G2, a Bezier joint only, is aligned in Hermite: G1).
    const allowed = curveKind(type).continuityIds;
    return { curve: { ...base, keys: keys.map((k) => makeKey(type, k.p, ...handles(curve.type, k), allowed.includes(k.continuity) ? k.continuity : 'G1')) }, exact: true };
  }
  const pieces = toBeziers(curve);
  const extent = extentOfPieces(pieces), joints = jointsOf(pieces, curve.closed, extent);
  if (HAS_HANDLES(type)) return { curve: { ...base, keys: keysFromPieces(type, pieces, joints, curve.closed) }, exact: true };
  yield 0.05;
  return yield* fitCurve(base, type, pieces, joints, curve.closed, curve.type, extent);
}

// Both one-sided derivatives vanish at the joint before piece j: how a B-spline's tripled key, its
// own corner, looks in Bezier form (toBeziers makes its points exactly equal).
function stalls(pieces, j) {
  const m = pieces.length, a = pieces[(j - 1 + m) % m], c = pieces[j];
  return same(a[2], a[3]) && same(c[0], c[1]);
}

/** Continuity of the joint before each piece (index j: between piece j-1 and piece j). */
function jointsOf(pieces, closed, extent) {
  const m = pieces.length, out = new Array(m + 1).fill('C1');
  const abs = roundingOf(extent.magnitude);
  for (let j = closed ? 0 : 1; j < m; j++) {
    const prev = pieces[(j - 1 + m) % m], next = pieces[j];
    out[j] = stalls(pieces, j) ? 'C0' : classify(sub(prev[2], prev[3]), sub(next[1], next[0]), 1e-9, abs);
  }
  if (closed) out[m] = out[0];
  return out;
}

function keysFromPieces(type, pieces, joints, closed) {
  const m = pieces.length, n = closed ? m : m + 1, keys = [];
  for (let j = 0; j < n; j++) {
    const next = pieces[j % m], prev = pieces[(j - 1 + m) % m];
    const p = j < m ? next[0] : prev[3];
    let hIn = closed || j > 0 ? sub(prev[2], p) : null;
    let hOut = j < m ? sub(next[1], p) : null;
    // An open curve's first `in` and last `out` are unused: mirror the other handle.
    if (!hIn) hIn = [-hOut[0], -hOut[1]];
    if (!hOut) hOut = [-hIn[0], -hIn[1]];
    keys.push(makeKey(type, p, hIn, hOut, closed || (j > 0 && j < m) ? joints[j] : 'C1'));
  }
  return keys;
}

function* fitCurve(base, type, pieces, joints, closed, from, extent) {
  const m = pieces.length, smooth = SMOOTH[type];
  const size = extent.size || 1;
  const tol = toleranceOf(extent);
  const corners = [];
  // A joint is a corner where the tangent breaks, or where both one-sided derivatives vanish.
  for (let j = 0; j < m; j++) if ((closed || j > 0) && joints[j] === 'C0') corners.push(j);
  let exact = true, fitted = 0;
  // Progress: the share of the pieces fitted (yielded within a long run's direct solve, and after
  // each run).
  const progress = (more) => 0.05 + 0.95 * Math.min((fitted + more) / m, 0.99);
  const fit = function* (chain, cyclic) {
    const s = chain.length;
    // First the structure that reproduces the target kind's own Bezier form exactly, at equal
    // parameter (Catmull-Rom: one key per joint; open B-spline runs: s - 1 keys give s segments,
    // the ends being tripled): a round trip through Bezier returns the same keys.
    const natural = cyclic ? s : type === 'catmull-rom' ? s + 1 : s - 1;
    let direct = null;
    if (natural >= (cyclic ? 3 : 2)) {
      const steps = fitRunSteps(type, chain, natural, cyclic);
      let st; // (a while over the results: TypeScript narrows a result by done there, without strict)
      while (!(st = steps.next()).done) yield progress(s * st.value);
      direct = st.value;
      if (direct.deviation <= tol) return direct.points;
    }
    exact = false;
    const target = (GOOD_FIT / 2) * size;
    // The source's own count of keys here (see below).
    const own = cyclic ? s : from === 'bspline' ? s - 1 : s + 1;
    // Within half the promise at equal parameter already (the shape is nearer than the
    // parametrisation) and with no more keys than the source has: taken as it is. A dense smooth
    // curve gets here in one banded solve (a 10,000-key Bezier -> B-spline: 0.4 s, not 6 s).
    if (direct && direct.deviation <= target && natural <= own) return direct.points;
    // Else the shape (fitshape.js), with as many keys as the source has here, so that converting
    // back and forth does not grow the curve. From Bezier or Hermite joints the target's own
    // count first, if it fits (a B-spline run: s - 1 keys, which give s + 1 joints back). Keys are
    // added only where the fit strays more than half of GOOD_FIT (a fit to the 1% promise at
    // every step would let alternating conversions walk away from the shape a step at a time).
    if (HAS_HANDLES(from) && natural < own && natural >= 2) {
      const r = fitChain(type, chain, natural, cyclic, target, { rounds: 0 });
      if (r.deviation <= target) return r.points;
    }
    return fitChain(type, chain, Math.max(own, cyclic ? 3 : 2), cyclic, target, { limit: GOOD_FIT * size }).points;
  };
  let keys;
  if (closed && corners.length === 0) {
    keys = (yield* fit(pieces, true)).map((p) => ({ p, continuity: smooth }));
  } else {
    // Runs between corners; a closed curve starts at its first corner.
    const start = closed ? corners[0] : 0;
    const order = Array.from({ length: m }, (_, k) => pieces[(start + k) % m]);
    const isCorner = (k) => corners.includes((start + k) % m);
    keys = [];
    let runStart = 0;
    for (let k = 1; k <= m; k++) {
      if (k < m && !isCorner(k)) continue;
      const pts = yield* fit(order.slice(runStart, k), false);
      fitted += k - runStart;
      if (k < m) yield progress(0);
      const from = keys.length ? 1 : 0;
      for (let i = from; i < pts.length; i++) keys.push({ p: pts[i], continuity: smooth });
      if (k < m) keys[keys.length - 1].continuity = 'C0';
      runStart = k;
    }
    if (closed) { keys.pop(); keys[0].continuity = 'C0'; keys = realign(keys, type, start, m); }
  }
  return { curve: { ...base, keys }, exact };
}

// The keys of a closed curve with corners were built from its first corner, piece `start`, on:
// rotate them so that segment 0 is piece 0 again (the same P(u)), or as near as the structure
// allows. Rotated to key r, segment i is piece start + r + i (catmull-rom), or for a B-spline
// piece start + c - 1 + i, where c is the control-sequence index of key r's (middle) copy.
function realign(keys, type, start, m) {
  let best = 0, bestGap = Infinity, seq = 0;
  for (let r = 0; r < keys.length; r++) {
    const tripled = type === 'bspline' && keys[r].continuity === 'C0';
    const shift = type === 'bspline' ? seq + (tripled ? 1 : 0) - 1 : r;
    const gap = (((start + shift) % m) + m) % m, d = Math.min(gap, m - gap);
    if (d < bestGap) { bestGap = d; best = r; }
    seq += tripled ? 3 : 1;
  }
  return [...keys.slice(best), ...keys.slice(0, best)];
}
