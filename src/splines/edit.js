// Edits of one curve, as pure functions curve -> new curve (the argument is never changed).
// Inserting a key keeps the shape exactly for Bezier and Hermite (de Casteljau subdivision; the
// Hermite rates scale with the sub-interval: t R on the left, (1 - t) R on the right). The uniform
// B-spline and Catmull-Rom cannot keep it: Catmull-Rom gets the new key where the largest change
// of the shape is smallest without a new loop or cusp (see insertCatmullRom), and the B-spline gets a new control point and re-fits it with its two neighbours (least squares on the
// few segments they shape; ends and corners stay), so the change is small and local.
import { structure, locate, segmentCount, catmullRomInto } from './segments.js';
import { segmentBezier, deCasteljau, bezierPart } from './bezier.js';
import { pointAt } from './evaluate.js';
import { handles, makeKey, withHandles, enforce, classify, HAS_HANDLES, SMOOTH } from './keys.js';
import { convert } from './convert.js';
import { chainPoint, createNormalEquations } from './fit.js';
import { extentOfCurve, toleranceOf, roundingOf } from './tolerance.js';
import { shapeDistance } from './distance.js';
import { curveKind } from './kinds.js';
import { makeG2, keepCurvature } from './curvature.js';
/** @import { Continuity, Curve, Point } from './types.js' */

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const withKeys = (curve, keys) => ({ ...curve, keys });

/**
 * Insert one key at global parameter u: { curve, exact, index, deviation } (index of the new key;
 * deviation: how far the shape moved, distance.js's measure over the segments that changed, 0 when
 * exact). At an existing key (u at a joint, or P(u) within tolerance.js's "the same" of the joint's point, as a
 * pen click past a curve's end or on a key gives) nothing is inserted: the same curve comes back
 * with `refused: true` and `index` the key that is already there. With `force`, a u strictly
 * inside a segment inserts even where the new key lands on a joint's point (a shape key of a
 * morph whose segment is shorter there than the shape the person clicked on).
 * @param {Curve} curve
 * @param {number} u
 * @param {{ force?: boolean }} [options]
 * @returns {{ curve: Curve, exact: boolean, index: number, deviation: number, refused?: boolean }}
 */
export function insertKey(curve, u, { force = false } = {}) {
  return { deviation: 0, ...insertAt(curve, u, force) };
}

function insertAt(curve, u, force) {
  const m = segmentCount(curve);
  if (m === 0) throw new Error('a curve needs two keys before one can be inserted between them');
  const [i, t] = locate(m, u);
  const n = curve.keys.length;
  if (curve.type === 'bezier') return insertBezier(curve, i, t, force && t > 0 && t < 1);
  const existing = force && t > 0 && t < 1 ? null : keyAtJoint(curve, m, i, t);
  if (existing !== null) return { curve, exact: true, index: existing, refused: true };
  if (HAS_HANDLES(curve.type)) {
    const a = i, b = (i + 1) % n;
    const { left, right } = deCasteljau(segmentBezier(curve, i), t);
    const keys = curve.keys.slice();
    const [aIn] = handles(curve.type, keys[a]);
    const [, bOut] = handles(curve.type, keys[b]);
    keys[a] = withHandles(curve.type, keys[a], aIn, sub(left[1], left[0]));
    keys[b] = withHandles(curve.type, keys[b], sub(right[2], right[3]), bOut);
    const hIn = sub(left[2], left[3]), hOut = sub(right[1], right[0]);
    const abs = roundingOf(Math.max(Math.abs(left[3][0]), Math.abs(left[3][1])));
    const key = makeKey(curve.type, left[3], hIn, hOut, classify(hIn, hOut, 1e-9, abs) === 'C1' ? 'C1' : 'G1');
    keys.splice(i + 1, 0, key);
    return { curve: withKeys(curve, keys), exact: true, index: i + 1 };
  }
  if (curve.type === 'catmull-rom') return insertCatmullRom(curve, i, t);
  return insertBSpline(curve, i);
}

// Catmull-Rom: the new key X goes between keys i and i + 1. Only the (at most four) segments
// whose window holds X change; X is placed where the largest distance between the old and the
// new shape there (distance.js's shape measure, SAMPLES a segment) is smallest, among the places
// that make no loop (crossing) and no cusp (sharp turn) the old curve did not have there. On the
// old curve at u is a poor place near a key: the short segment keeps the long tangents of its
// neighbours and hooks (issue 7, defect 4). Search: X on the old segment at 15 parameters, then
// Nelder-Mead in the plane from the best of them.
const SAMPLES = 24;

function insertCatmullRom(curve, i, t) {
  const index = i + 1, mOld = segmentCount(curve);
  const keys = curve.keys.slice();
  keys.splice(index, 0, { p: pointAt(curve, (i + t) / mOld), continuity: 'C1' });
  const { basis, count, refs, alpha } = structure(withKeys(curve, keys));
  const wrap = (k, m) => (curve.closed ? ((k % m) + m) % m : k);
  const pick = (ks, m) => [...new Set(ks.map((k) => wrap(k, m)).filter((k) => k >= 0 && k < m))];
  const newSegs = pick([i - 1, i, i + 1, i + 2], count).filter((k) => [0, 1, 2, 3].some((l) => refs[4 * k + l] === index));
  const oldSegs = pick([i - 1, i, i + 1], mOld);
  const oldPieces = oldSegs.map((k) => segmentBezier(curve, k));
  const oldShape = shapeOf(oldPieces.map(polyline));
  // The new segments with X in place, as packed power coefficients (M · G, as segments.js packs;
  // a centripetal or chordal curve's knots move with X, so each segment's own matrix).
  const M = basis.matrix;
  const newCoef = (X) => {
    const coef = new Float64Array(8 * newSegs.length);
    newSegs.forEach((k, s) => {
      const G = [0, 1, 2, 3].map((l) => (refs[4 * k + l] === index ? X : keys[refs[4 * k + l]].p));
      if (alpha) { catmullRomInto(coef, 8 * s, G, alpha, refs[4 * k] === refs[4 * k + 1], refs[4 * k + 3] === refs[4 * k + 2]); return; }
      for (let r = 0; r < 4; r++) for (let c = 0; c < 2; c++) {
        coef[8 * s + 4 * c + r] = M[4 * r] * G[0][c] + M[4 * r + 1] * G[1][c] + M[4 * r + 2] * G[2][c] + M[4 * r + 3] * G[3][c];
      }
    });
    return { count: newSegs.length, coef };
  };
  const turnLimit = Math.max(1.5 * oldShape.turn, TURN);
  const measure = (X) => {
    const c = newCoef(X), d = shapeDistance(c, oldPieces, { samples: SAMPLES }), s = shapeOf(linesOf(c));
    return { d, ok: s.crossings <= oldShape.crossings && s.turn <= turnLimit };
  };
  const cost = (X) => { const { d, ok } = measure(X); return ok ? d : Infinity; };
  const bez = segmentBezier(curve, i);
  let best = null, bestCost = Infinity, fallback = keys[index].p, fallbackDev = Infinity;
  for (let q = 1; q < 16; q++) {
    const X = bezierAt(bez, q / 16), { d, ok } = measure(X);
    if (ok && d < bestCost) { bestCost = d; best = X; }
    if (d < fallbackDev) { fallbackDev = d; fallback = X; }
  }
  if (best) best = nelderMead(cost, best, bestCost, 0.05 * (Math.hypot(bez[3][0] - bez[0][0], bez[3][1] - bez[0][1]) || 1));
  // No place keeps the curve free of new loops (none was seen): the least change, as measured.
  keys[index] = { p: best ?? fallback, continuity: 'C1' };
  const out = withKeys(curve, keys);
  const exact = sameShape(curve, out);
  return { curve: out, exact, index, deviation: exact ? 0 : measure(keys[index].p).d };
}

const TURN = 0.35; // radians between two sample chords: sharper than this where the old was not is a cusp

function bezierAt([A, B, C, D], t) {
  const s = 1 - t, a = s * s * s, b = 3 * s * s * t, c = 3 * s * t * t, d = t * t * t;
  return [a * A[0] + b * B[0] + c * C[0] + d * D[0], a * A[1] + b * B[1] + c * C[1] + d * D[1]];
}
const polyline = (bez) => Array.from({ length: SAMPLES + 1 }, (_, q) => bezierAt(bez, q / SAMPLES));

/** The pieces of packed coefficients as polylines of SAMPLES steps. */
function linesOf({ count, coef }) {
  return Array.from({ length: count }, (_, i) => Array.from({ length: SAMPLES + 1 }, (_, q) => {
    const t = q / SAMPLES, o = 8 * i;
    return [((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3], ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7]];
  }));
}

/** Crossings of the chords of consecutive polylines (not at shared ends), and the sharpest turn. */
function shapeOf(lines) {
  const chords = [];
  for (const line of lines) for (let k = 0; k + 1 < line.length; k++) {
    const a = line[k], b = line[k + 1];
    if (a[0] !== b[0] || a[1] !== b[1]) chords.push([a, b]);
  }
  let crossings = 0, turn = 0;
  for (let x = 0; x < chords.length; x++) {
    const [a, b] = chords[x];
    if (x > 0) {
      const [c, d] = chords[x - 1];
      turn = Math.max(turn, Math.abs(Math.atan2((d[0] - c[0]) * (b[1] - a[1]) - (d[1] - c[1]) * (b[0] - a[0]), (d[0] - c[0]) * (b[0] - a[0]) + (d[1] - c[1]) * (b[1] - a[1]))));
    }
    for (let y = x + 2; y < chords.length; y++) if (crosses(a, b, chords[y][0], chords[y][1])) crossings++;
  }
  return { crossings, turn };
}

const orient = (a, b, c) => (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
function crosses(a, b, c, d) {
  const o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

/** Minimise f over the plane from x0 (f(x0) = f0 finite), initial step h: Nelder-Mead. */
function nelderMead(f, x0, f0, h, iterations = 40) {
  let s = [[x0, f0], [[x0[0] + h, x0[1]], 0], [[x0[0], x0[1] + h], 0]];
  s[1][1] = f(s[1][0]); s[2][1] = f(s[2][0]);
  const mix = (a, b, w) => [a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])];
  for (let it = 0; it < iterations; it++) {
    s.sort((a, b) => a[1] - b[1]);
    const [[b], [g], [w, fw]] = s, c = mix(b, g, 0.5);
    if (Math.hypot(w[0] - b[0], w[1] - b[1]) < 1e-4 * h) break;
    const r = mix(w, c, 2), fr = f(r);
    if (fr < s[0][1]) { const e = mix(w, c, 3), fe = f(e); s[2] = fe < fr ? [e, fe] : [r, fr]; continue; }
    if (fr < s[1][1]) { s[2] = [r, fr]; continue; }
    const k = mix(w, c, 0.5), fk = f(k);
    if (fk < fw) { s[2] = [k, fk]; continue; }
    s = [s[0], [mix(b, g, 0.5), 0], [mix(b, w, 0.5), 0]];
    s[1][1] = f(s[1][0]); s[2][1] = f(s[2][0]);
  }
  s.sort((a, b) => a[1] - b[1]);
  return s[0][0];
}

// de Casteljau at t on segment i of a Bezier curve, in scalars (split and the pen call this):
// P, Q, R on the control polygon, S, T between them, X on the curve. The neighbours' inner
// handles become P and R; the new key is X with handles S and T (collinear: C1 or G1).
function insertBezier(curve, i, t, force = false) {
  const keys = curve.keys, n = keys.length, b = i + 1 === n ? 0 : i + 1;
  const ka = keys[i], kb = keys[b], A = ka.p, B = ka.out, C = kb.in, D = kb.p;
  const s = 1 - t;
  const Px = s * A[0] + t * B[0], Py = s * A[1] + t * B[1], Qx = s * B[0] + t * C[0], Qy = s * B[1] + t * C[1];
  const Rx = s * C[0] + t * D[0], Ry = s * C[1] + t * D[1];
  const Sx = s * Px + t * Qx, Sy = s * Py + t * Qy, Tx = s * Qx + t * Rx, Ty = s * Qy + t * Ry;
  const Xx = s * Sx + t * Tx, Xy = s * Sy + t * Ty;
  const { size, magnitude } = extentOfCurve(curve), tol = toleranceOf({ size, magnitude });
  if (!(t > 0) || (!force && Math.hypot(Xx - A[0], Xy - A[1]) <= tol)) return { curve, exact: true, index: i, refused: true };
  if (!(t < 1) || (!force && Math.hypot(Xx - D[0], Xy - D[1]) <= tol)) return { curve, exact: true, index: b, refused: true };
  const li = Math.hypot(Sx - Xx, Sy - Xy), lo = Math.hypot(Tx - Xx, Ty - Xy);
  const c1 = Math.hypot(Sx + Tx - 2 * Xx, Sy + Ty - 2 * Xy) <= 1e-9 * Math.max(li, lo) + roundingOf(magnitude);
  const out = keys.slice();
  out[i] = { p: A, in: ka.in, out: [Px, Py], continuity: ka.continuity };
  out[b] = { p: D, in: [Rx, Ry], out: kb.out, continuity: kb.continuity };
  out.splice(i + 1, 0, { p: [Xx, Xy], in: [Sx, Sy], out: [Tx, Ty], continuity: c1 ? 'C1' : 'G1' });
  return { curve: withKeys(curve, out), exact: true, index: i + 1 };
}

// The B-spline's new control point Q goes between the two middle keys of segment i's window.
// Q and its neighbours minimise the squared distance of the segments they shape to the old
// curve over that region (a small least-squares problem); every other key stays where it was.
function insertBSpline(curve, i) {
  const { refs } = structure(curve);
  const n = curve.keys.length;
  const w = [refs[4 * i], refs[4 * i + 1], refs[4 * i + 2], refs[4 * i + 3]];
  const pairs = [[w[1], w[2]], [w[2], w[3]], [w[0], w[1]]];
  const [ja] = pairs.find(([x, y]) => x !== y) ?? [w[1]];
  const index = ja + 1;
  const keys = curve.keys.slice();
  keys.splice(index, 0, { p: pointAt(curve, (i + 0.5) / structure(curve).count), continuity: 'C2' });
  const trial = withKeys(curve, keys);
  const s = structure(trial);
  const N = keys.length;
  // Free: Q and its two neighbours, unless a neighbour is an end of an open curve or a corner
  // (those the curve passes through, so they stay). The rest of the curve is untouched.
  const free = new Set([index]);
  for (const j of [index - 1, index + 1]) {
    const jj = curve.closed ? (j + N) % N : j;
    if (jj < 0 || jj >= N || (!curve.closed && (jj === 0 || jj === N - 1)) || keys[jj].continuity === 'C0') continue;
    free.add(jj);
  }
  const touched = [];
  for (let k = 0; k < s.count; k++) if ([0, 1, 2, 3].some((l) => free.has(s.refs[4 * k + l]))) touched.push(k);
  // On a closed curve the touched run may wrap past the last segment: start it after the gap.
  const gap = touched.findIndex((k, j) => j > 0 && k !== touched[j - 1] + 1);
  if (gap > 0) touched.push(...touched.splice(0, gap));
  // Old region: one segment fewer, from the old segment with the first touched window, the key
  // after Q in Q's place. That is segment `first` again, or first - 1 where the run wraps past the
  // seam of a closed curve (the new segments there are numbered one higher).
  const first = touched[0], span = touched.length;
  const oldPieces = [], { count: m, refs: oldRefs } = structure(curve);
  const toOld = (j) => (j === index ? index % n : j > index ? j - 1 : j);
  const same = (j) => [0, 1, 2, 3].every((l) => oldRefs[4 * j + l] === toOld(s.refs[4 * first + l]));
  const oldFirst = [first % m, (first - 1 + m) % m].find(same) ?? first % m;
  for (let k = 0; k < span - 1; k++) oldPieces.push(segmentBezier(curve, (oldFirst + k) % m));
  // Least squares of the new segments of the region against the old ones (Gauss-Legendre on cuts
  // that hold both partitions' breakpoints), the keys outside `free` fixed.
  const normal = createNormalEquations(N);
  const GL = [[-0.8611363115940526, 0.3478548451374538], [-0.3399810435848563, 0.6521451548625461],
    [0.3399810435848563, 0.6521451548625461], [0.8611363115940526, 0.3478548451374538]];
  const cuts = Array.from({ length: span * (span - 1) + 1 }, (_, k) => k / (span * (span - 1)));
  for (let c = 0; c + 1 < cuts.length; c++) {
    const a = cuts[c], h = (cuts[c + 1] - a) / 2;
    for (const [x, wq] of GL) {
      const v = a + h * (1 + x);
      const xs = v * span, k = Math.min(Math.floor(xs), span - 1);
      normal.add(s.basis, s.refs, touched[k], xs - k, chainPoint(oldPieces, v), h * wq);
    }
  }
  const fixed = new Map();
  keys.forEach((key, j) => { if (!free.has(j)) fixed.set(j, key.p); });
  const points = normal.solve(fixed);
  for (const j of free) keys[j] = { ...keys[j], p: points[j] };
  const out = withKeys(curve, keys);
  const exact = sameShape(curve, out);
  return { curve: out, exact, index, deviation: exact ? 0 : shapeDistance(oldPieces, touched.map((k) => segmentBezier(out, k))) };
}

/** Whether two curves trace the same points at the same u (tolerance.js: to 1e-9 of a's size). */
function sameShape(a, b) {
  const tol = toleranceOf(extentOfCurve(a));
  let dev = 0;
  for (let k = 0; k <= 64; k++) {
    const p = pointAt(a, k / 64), q = pointAt(b, k / 64);
    dev = Math.max(dev, Math.hypot(p[0] - q[0], p[1] - q[1]));
  }
  return dev <= tol;
}

/**
 * The key already at the point of (segment i, t), or null: where t is 0 or 1, or P is within
 * "the same" of the segment's end point. For a B-spline (whose keys are off the curve) the key
 * nearest that point among the segment's window.
 */
function keyAtJoint(curve, m, i, t) {
  const bez = segmentBezier(curve, i), p = pointAt(curve, (i + t) / m);
  const tol = toleranceOf(extentOfCurve(curve));
  const atStart = t <= 0 || Math.hypot(p[0] - bez[0][0], p[1] - bez[0][1]) <= tol;
  const atEnd = t >= 1 || Math.hypot(p[0] - bez[3][0], p[1] - bez[3][1]) <= tol;
  if (!atStart && !atEnd) return null;
  const n = curve.keys.length, end = atStart ? bez[0] : bez[3];
  if (curve.type !== 'bspline') return atStart ? i : (i + 1) % n;
  const { refs } = structure(curve);
  let best = refs[4 * i], bestD = Infinity;
  for (let l = 0; l < 4; l++) {
    const j = refs[4 * i + l], q = curve.keys[j].p, d = Math.hypot(q[0] - end[0], q[1] - end[1]);
    if (d < bestD) { bestD = d; best = j; }
  }
  return best;
}

/**
 * Split at u into two open curves covering [0, u] and [u, 1]; on a closed curve the second part
 * runs on through the closing segment back to the start. Exact for Bezier and Hermite.
 * @param {Curve} curve
 * @param {number} u
 * @returns {[Curve, Curve]}
 */
export function split(curve, u) {
  const m = segmentCount(curve);
  if (m === 0) throw new Error('a curve with one key cannot be split');
  if (!HAS_HANDLES(curve.type)) {
    const [i, t] = locate(m, u);
    const pieces = Array.from({ length: m }, (_, k) => segmentBezier(curve, k));
    const leftPieces = [...pieces.slice(0, i), bezierPart(pieces[i], 0, t)];
    const rightPieces = [bezierPart(pieces[i], t, 1), ...pieces.slice(i + 1)];
    const asBezier = (ps) => ({ ...curve, type: 'bezier', closed: false, keys: chainKeys(ps) });
    return [convert(asBezier(leftPieces), curve.type).curve, { ...convert(asBezier(rightPieces), curve.type).curve, id: `${curve.id}-2` }];
  }
  let c = curve, k;
  const [i, t] = locate(m, u);
  if (t === 0) k = i;
  else if (t === 1) k = i + 1;
  else {
    const r = insertKey(curve, u);
    c = r.curve;
    // Refused: u is at a key already; at the end of a closed curve's last segment that is key 0.
    k = r.refused && r.index === 0 && i > 0 ? c.keys.length : r.index;
  }
  const keys = c.keys;
  // On a closed curve, k = n (u = 1) is key 0 again, at the end of the closing segment.
  const left = curve.closed && k === keys.length ? [...keys, keys[0]] : keys.slice(0, k + 1);
  const right = curve.closed ? [...keys.slice(k), keys[0]] : keys.slice(k);
  return [{ ...c, closed: false, keys: left }, { ...c, id: `${curve.id}-2`, closed: false, keys: right }];
}

function chainKeys(pieces) {
  const keys = [];
  pieces.forEach((b, j) => {
    const hIn = j > 0 ? sub(pieces[j - 1][2], b[0]) : sub(b[0], b[1]);
    keys.push(makeKey('bezier', b[0], hIn, sub(b[1], b[0]), j > 0 ? classify(hIn, sub(b[1], b[0])) : 'C1'));
  });
  const last = pieces[pieces.length - 1];
  keys.push(makeKey('bezier', last[3], sub(last[2], last[3]), sub(last[3], last[2]), 'C1'));
  return keys;
}

/**
 * Set the continuity of key `index`, moving its handles the way an editor would.
 * @param {Curve} curve
 * @param {number} index
 * @param {Continuity} continuity
 * @returns {Curve}
 */
export function setContinuity(curve, index, continuity) {
  const allowed = structure(curve).basis.keyContinuity; // the curve kind's (kinds.js)
  if (!allowed.includes(continuity)) throw new Error(`continuity "${continuity}" is not one of ${allowed.join(', ')} for a ${curve.type} curve`);
  const keys = curve.keys.slice();
  const key = keys[index];
  if (HAS_HANDLES(curve.type)) {
    let [hIn, hOut] = handles(curve.type, key);
    if (continuity !== 'C0' && (isZero(hIn) || isZero(hOut))) [hIn, hOut] = smoothHandles(curve, index, hIn, hOut);
    if (continuity === 'G2') return makeG2(curve, index); // curvature.js: aligned, lengths solved
    [hIn, hOut] = enforce(continuity, hIn, hOut);
    keys[index] = { ...withHandles(curve.type, key, hIn, hOut), continuity };
  } else {
    keys[index] = { ...key, continuity };
  }
  // A G2 neighbour's curvature reads this key's handles: solve it again.
  return keepCurvature(withKeys(curve, keys), [index]);
}

const isZero = (h) => h[0] === 0 && h[1] === 0;

/**
 * Handles for smoothing a key that lacks one or both (a corner made by a click): a missing handle
 * points along the existing one, else along the line from the previous key to the next (the
 * Catmull-Rom tangent), a third of the way to that neighbour, as "make smooth" does in Inkscape.
 */
function smoothHandles(curve, index, hIn, hOut) {
  const keys = curve.keys, n = keys.length, p = keys[index].p;
  const prev = index > 0 || curve.closed ? keys[(index - 1 + n) % n].p : null;
  const next = index < n - 1 || curve.closed ? keys[(index + 1) % n].p : null;
  const toPrev = prev ? Math.hypot(prev[0] - p[0], prev[1] - p[1]) : 0;
  const toNext = next ? Math.hypot(next[0] - p[0], next[1] - p[1]) : 0;
  let dir = !isZero(hOut) ? hOut : !isZero(hIn) ? [-hIn[0], -hIn[1]]
    : prev && next ? sub(next, prev) : next ? sub(next, p) : prev ? sub(p, prev) : [1, 0];
  const L = Math.hypot(dir[0], dir[1]) || 1;
  dir = [dir[0] / L, dir[1] / L];
  const lin = (toPrev || toNext) / 3, lout = (toNext || toPrev) / 3;
  return [isZero(hIn) ? [-dir[0] * lin, -dir[1] * lin] : hIn, isZero(hOut) ? [dir[0] * lout, dir[1] * lout] : hOut];
}

/**
 * The same curve traced backwards: P_reversed(u) = P(1 - u). A closed curve keeps its first key.
 * @param {Curve} curve
 * @returns {Curve}
 */
export function reverse(curve) {
  let keys = curve.keys.slice().reverse();
  if (curve.closed && keys.length) keys = [keys[keys.length - 1], ...keys.slice(0, -1)];
  if (HAS_HANDLES(curve.type)) keys = keys.map((k) => {
    const [hIn, hOut] = handles(curve.type, k);
    return withHandles(curve.type, k, hOut, hIn);
  });
  return withKeys(curve, keys);
}

/**
 * Remove key `index`; the neighbours keep their handles and their continuity (a G2 neighbour's
 * lengths are solved again for its new segment).
 * @param {Curve} curve
 * @param {number} index
 * @returns {Curve}
 */
export function deleteKey(curve, index) {
  const out = withKeys(curve, curve.keys.filter((_, j) => j !== index));
  return keepCurvature(out, [index - 1, index].filter((j) => j >= 0 || curve.closed));
}

/**
 * A key of a curve of `type` moved by d = [dx, dy]: the one "move a key with its handles". Handles
 * stored as points (Bezier, kinds.js `handles: 'points'`) travel with it; Hermite rates are
 * relative already, and the other kinds have no handles.
 * @param {string} type
 * @param {import('./types.js').Key} key
 * @param {import('./types.js').Point} d
 * @returns {import('./types.js').Key}
 */
export function translateKey(type, key, [dx, dy]) {
  const p = [key.p[0] + dx, key.p[1] + dy];
  if (curveKind(type)?.handles !== 'points') return { ...key, p };
  return { ...key, p, in: [key.in[0] + dx, key.in[1] + dy], out: [key.out[0] + dx, key.out[1] + dy] };
}

/** Keys `indices` of a curve moved by d, each with its handles (indices with no key are skipped). */
export function translateKeys(curve, indices, d) {
  const keys = curve.keys.slice(), moved = [];
  for (const i of indices) if (keys[i]) { keys[i] = translateKey(curve.type, keys[i], d); moved.push(i); }
  return keepCurvature(withKeys(curve, keys), moved);
}

/**
 * Move key `index` to p (exactly), its handles by the same step (translateKey).
 * @param {Curve} curve
 * @param {number} index
 * @param {Point} p
 * @returns {Curve}
 */
export function moveKey(curve, index, p) {
  const keys = curve.keys.slice(), key = keys[index];
  keys[index] = { ...translateKey(curve.type, key, sub(p, key.p)), p: [p[0], p[1]] };
  return keepCurvature(withKeys(curve, keys), [index]);
}

/**
 * Move the `side` ('in' | 'out') handle of key `index` so that it sits at world position `pos`;
 * the partner follows the joint's continuity (C1 mirrored, G1 collinear, G2 collinear with its
 * length solved for equal curvature, C0 free). With
 * `breakJoint` (Alt-drag) the key becomes a corner first.
 * @param {Curve} curve
 * @param {number} index
 * @param {'in' | 'out'} side
 * @param {Point} pos
 * @param {{ breakJoint?: boolean }} [options]
 * @returns {Curve}
 */
export function moveHandle(curve, index, side, pos, { breakJoint = false } = {}) {
  const keys = curve.keys.slice();
  let key = keys[index];
  if (breakJoint) key = { ...key, continuity: 'C0' };
  let [hIn, hOut] = handles(curve.type, key);
  const h = sub(pos, key.p);
  if (side === 'in') hIn = h; else hOut = h;
  [hIn, hOut] = enforce(key.continuity, hIn, hOut, side);
  keys[index] = withHandles(curve.type, key, hIn, hOut);
  // G2 (curvature.js): the dragged handle keeps its length, the other one is solved.
  return keepCurvature(withKeys(curve, keys), [index], { [index]: side });
}

export { SMOOTH };
