// SVG path data <-> bezier curves. Import turns every subpath into one curve of type "bezier"
// (keys with ABSOLUTE handles); export prints any curve type through its exact Bezier form.
//   M/m  starts a subpath; extra pairs are implicit L/l. A subpath without a drawing command
//        (a lone M, or M followed by Z) yields no curve.
//   L H V  a cubic with handles at 1/3 and 2/3 of the line, so shapes stay exact.
//   C S  as they are; S reflects the previous second control point only after C/S.
//   Q T  exact degree elevation, B = P0 + 2/3 (Q - P0), C = P2 + 2/3 (Q - P2); T reflects only
//        after Q/T. Otherwise the missing control point is the current point.
//   A    SVG 2 appendix F.6: endpoint -> center parametrization, radii scaled up when too small,
//        rx or ry = 0 -> line, equal end points -> nothing; pieces of at most 90 degrees with
//        k = 4/3 tan(dθ/4); the last piece ends exactly on the given end point.
//   Z    closed: true. If the last point differs from the start, a straight closing segment is
//        added; the closing key is never duplicated (the start key takes the last `in`), except
//        for a one-segment loop, which keeps two keys and a zero-length closing segment.
//        The current point returns to the subpath start: a following m is relative to it and a
//        drawing command right after Z starts a new subpath there.
// Open curves: first `in` and last `out` mirror their other handle (in = 2p - out).
// Continuity of every key from its handles u = p - in, v = out - p: "C1" when u = v within 1e-9
// relative (both zero counts as C1: the derivatives match), "G1" when both are non-zero and point
// the same way, else "C0" (so one zero handle makes a corner).
// Syntax: arc flags are single characters ("a25,25 0 1125,25"), numbers like 1e-7, ".5.5",
// "1-2", "1e-2-3"; commands repeat without their letter. On an error everything before the
// failing command is kept, as browsers do; parsePathData reports it as `unexpected "x" at
// character 12` (0-based index into d). Hostile input: more than options.maxCommands (default
// 1e6) command instances, or a number that overflows, is such an error; a non-string throws.
// Export: absolute M/C/Z, fixed precision, no exponents, never -0.
import { toBeziers } from './bezier.js';
import { classify } from './keys.js';
import { roundingOf } from './tolerance.js';
/** @import { Curve } from './types.js' */

const NUMBER = /[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/y;
const COMMAND = /^[MLHVCSQTAZ]$/i;
const ARITY = { M: 2, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7, Z: 0 };
const isWsp = (c) => c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === '\f';
const isNumberStart = (c) => (c >= '0' && c <= '9') || c === '.' || c === '-' || c === '+';
const STYLE = { stroke: '#1f2937', fill: 'none', width: 2 };

class PathSyntaxError extends Error {}

// ---------------------------------------------------------------- scanning

function skipWsp(s) {
  while (s.i < s.d.length && isWsp(s.d[s.i])) s.i++;
}

function skipCommaWsp(s) {
  skipWsp(s);
  if (s.d[s.i] === ',') { s.i++; skipWsp(s); }
}

function unexpected(s) {
  const c = s.d[s.i];
  return new PathSyntaxError(c === undefined ? `unexpected end of data at character ${s.i}`
    : `unexpected "${c}" at character ${s.i}`);
}

function readNumber(s) {
  NUMBER.lastIndex = s.i;
  const m = NUMBER.exec(s.d);
  if (!m) throw unexpected(s);
  const x = Number(m[0]);
  // Beyond 1e15 no drawing makes sense and sums of coordinates start to overflow or lose all
  // precision (1e308 - -1e308 is Infinity): such numbers are an error, not a curve.
  if (!Number.isFinite(x) || Math.abs(x) > MAX_NUMBER) throw new PathSyntaxError(`number out of range at character ${s.i}`);
  s.i += m[0].length;
  return x;
}

function readFlag(s) {
  const c = s.d[s.i];
  if (c !== '0' && c !== '1') throw unexpected(s);
  s.i++;
  return c === '1';
}

/** The arguments of one command instance; arc arguments 3 and 4 are one-character flags. */
function readArgs(s, upper) {
  const args = [];
  for (let a = 0; a < ARITY[upper]; a++) {
    if (a > 0) skipCommaWsp(s); else skipWsp(s);
    args.push(upper === 'A' && (a === 3 || a === 4) ? readFlag(s) : readNumber(s));
  }
  return args;
}

// ---------------------------------------------------------------- geometry

const MAX_NUMBER = 1e15;
const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
const reflect = (ctrl, p) => [2 * p[0] - ctrl[0], 2 * p[1] - ctrl[1]];

function samePoint(a, b) {
  const scale = Math.max(1, Math.abs(a[0]), Math.abs(a[1]), Math.abs(b[0]), Math.abs(b[1]));
  return Math.abs(a[0] - b[0]) <= 1e-9 * scale && Math.abs(a[1] - b[1]) <= 1e-9 * scale;
}

/** Cubic pieces [B, C, D] of the arc from p0 to p1 (SVG 2, F.6.5 and F.6.6). */
function arcToCubics(p0, rx, ry, angleDeg, largeArc, sweep, p1) {
  if (p0[0] === p1[0] && p0[1] === p1[1]) return [];
  rx = Math.abs(rx); ry = Math.abs(ry);
  if (rx === 0 || ry === 0) return [[lerp(p0, p1, 1 / 3), lerp(p0, p1, 2 / 3), p1.slice()]];
  const phi = (angleDeg % 360) * Math.PI / 180, cos = Math.cos(phi), sin = Math.sin(phi);
  const hx = (p0[0] - p1[0]) / 2, hy = (p0[1] - p1[1]) / 2;
  // Radii far larger than the chord make an arc that is a straight line to rounding, and squaring
  // them would overflow: draw the line.
  const half = Math.hypot(hx, hy);
  if (Math.min(rx, ry) > 1e12 * half) return [[lerp(p0, p1, 1 / 3), lerp(p0, p1, 2 / 3), p1.slice()]];
  const x1 = cos * hx + sin * hy, y1 = -sin * hx + cos * hy;
  const lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) { rx *= Math.sqrt(lambda); ry *= Math.sqrt(lambda); }
  const rx2 = rx * rx, ry2 = ry * ry, den = rx2 * y1 * y1 + ry2 * x1 * x1;
  const sign = largeArc !== sweep ? 1 : -1;
  const root = sign * Math.sqrt(Math.max(0, (rx2 * ry2 - den) / den));
  const cxp = root * rx * y1 / ry, cyp = -root * ry * x1 / rx;
  const cx = cos * cxp - sin * cyp + (p0[0] + p1[0]) / 2, cy = sin * cxp + cos * cyp + (p0[1] + p1[1]) / 2;
  const theta1 = Math.atan2((y1 - cyp) / ry, (x1 - cxp) / rx);
  let delta = Math.atan2((-y1 - cyp) / ry, (-x1 - cxp) / rx) - theta1;
  if (sweep && delta < 0) delta += 2 * Math.PI;
  if (!sweep && delta > 0) delta -= 2 * Math.PI;
  const n = Math.max(1, Math.ceil(Math.abs(delta) / (Math.PI / 2) - 1e-9));
  const step = delta / n, k = (4 / 3) * Math.tan(step / 4);
  const at = (t) => [cx + cos * rx * Math.cos(t) - sin * ry * Math.sin(t), cy + sin * rx * Math.cos(t) + cos * ry * Math.sin(t)];
  const tangent = (t) => [-cos * rx * Math.sin(t) - sin * ry * Math.cos(t), -sin * rx * Math.sin(t) + cos * ry * Math.cos(t)];
  const pieces = [];
  let a = p0;
  for (let j = 0; j < n; j++) {
    const ta = theta1 + j * step, tb = ta + step;
    const d = j === n - 1 ? p1.slice() : at(tb), da = tangent(ta), db = tangent(tb);
    pieces.push([[a[0] + k * da[0], a[1] + k * da[1]], [d[0] - k * db[0], d[1] - k * db[1]], d]);
    a = d;
  }
  // A radius so small that its square underflows leaves no usable centre; the SVG rules scale it
  // up to a half ellipse flat to rounding, which is the line.
  if (!pieces.length || !pieces.every((q) => q.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1])))) return [[lerp(p0, p1, 1 / 3), lerp(p0, p1, 2 / 3), p1.slice()]];
  return pieces;
}

// ---------------------------------------------------------------- path state

/** Append the cubic cur -> D; a drawing command after Z (or the first after M) opens a subpath. */
function cubicTo(st, B, C, D) {
  if (!st.sub) st.sub = { segs: [], closed: false };
  st.sub.segs.push([st.cur, B, C, D]);
  st.cur = D;
}

const lineTo = (st, D) => cubicTo(st, lerp(st.cur, D, 1 / 3), lerp(st.cur, D, 2 / 3), D);

function endSubpath(st) {
  if (st.sub && st.sub.segs.length) st.subpaths.push(st.sub);
  st.sub = null;
}

function closePath(st) {
  if (st.sub) {
    if (!samePoint(st.cur, st.start)) lineTo(st, st.start);
    st.sub.closed = true;
  }
  endSubpath(st);
  st.cur = st.start;
}

const APPLY = {
  M(st, [x, y], abs) { endSubpath(st); st.start = st.cur = abs(x, y); },
  L(st, [x, y], abs) { lineTo(st, abs(x, y)); },
  H(st, [x], abs, rel) { lineTo(st, [rel ? st.cur[0] + x : x, st.cur[1]]); },
  V(st, [y], abs, rel) { lineTo(st, [st.cur[0], rel ? st.cur[1] + y : y]); },
  C(st, a, abs) { const c = abs(a[2], a[3]); cubicTo(st, abs(a[0], a[1]), c, abs(a[4], a[5])); return { kind: 'C', ctrl: c }; },
  S(st, a, abs) {
    const b = st.kind === 'C' ? reflect(st.ctrl, st.cur) : st.cur, c = abs(a[0], a[1]);
    cubicTo(st, b, c, abs(a[2], a[3]));
    return { kind: 'C', ctrl: c };
  },
  Q(st, a, abs) { const q = abs(a[0], a[1]); quadTo(st, q, abs(a[2], a[3])); return { kind: 'Q', ctrl: q }; },
  T(st, a, abs) {
    const q = st.kind === 'Q' ? reflect(st.ctrl, st.cur) : st.cur;
    quadTo(st, q, abs(a[0], a[1]));
    return { kind: 'Q', ctrl: q };
  },
  A(st, a, abs) { for (const [b, c, d] of arcToCubics(st.cur, a[0], a[1], a[2], a[3], a[4], abs(a[5], a[6]))) cubicTo(st, b, c, d); },
  Z(st) { closePath(st); },
};

function quadTo(st, q, D) {
  cubicTo(st, lerp(st.cur, q, 2 / 3), lerp(D, q, 2 / 3), D);
}

// ---------------------------------------------------------------- subpaths -> curves

/** "C1", "G1" or "C0" from the handles of one key (see header). */
export function classifyContinuity(key) {
  const hIn = [key.in[0] - key.p[0], key.in[1] - key.p[1]], hOut = [key.out[0] - key.p[0], key.out[1] - key.p[1]];
  return classify(hIn, hOut, 1e-9, roundingOf(Math.max(Math.abs(key.p[0]), Math.abs(key.p[1]))));
}

function subpathKeys({ segs, closed }) {
  const m = segs.length;
  const merge = closed && m > 1; // the last point is the start: drop it, key 0 takes its `in`
  const count = merge ? m : m + 1;
  const keys = [];
  for (let j = 0; j < count; j++) {
    const p = (j < m ? segs[j][0] : segs[m - 1][3]).slice();
    const out = j < m ? segs[j][1].slice() : null;
    const inn = j > 0 ? segs[j - 1][2].slice() : merge ? segs[m - 1][2].slice() : null;
    keys.push({ p, in: inn, out });
  }
  if (closed && !merge) { keys[0].in = keys[0].p.slice(); keys[1].out = keys[1].p.slice(); }
  for (const key of keys) {
    key.in ??= reflect(key.out, key.p);
    key.out ??= reflect(key.in, key.p);
    key.continuity = classifyContinuity(key);
  }
  return keys;
}

// ---------------------------------------------------------------- import

/**
 * { curves, error }: every curve parsed before the first syntax error, and the error or null.
 * @param {string} d
 * @param {{ idPrefix?: string, maxCommands?: number }} [options]
 * @returns {{ curves: Curve[], error: Error | null }}
 */
export function parsePathData(d, { idPrefix = 'path-', maxCommands = 1_000_000 } = {}) {
  if (typeof d !== 'string') throw new TypeError('path data must be a string');
  const s = { d, i: 0 };
  const st = { cur: [0, 0], start: [0, 0], sub: null, subpaths: [], kind: null, ctrl: null };
  let error = null, cmd = null, commands = 0;
  try {
    for (skipWsp(s); s.i < d.length; skipWsp(s)) {
      const c = d[s.i];
      if (COMMAND.test(c)) {
        if (cmd === null && c !== 'M' && c !== 'm') throw new PathSyntaxError(`path data must start with M or m, found "${c}" at character ${s.i}`);
        cmd = c; s.i++;
      } else if (cmd === null || !isNumberStart(c) || cmd === 'Z' || cmd === 'z') throw unexpected(s);
      else if (cmd === 'M' || cmd === 'm') cmd = cmd === 'M' ? 'L' : 'l';
      if (++commands > maxCommands) throw new PathSyntaxError(`too many commands: more than ${maxCommands} (maxCommands)`);
      runCommand(st, cmd, readArgs(s, cmd.toUpperCase()));
      skipWsp(s);
      if (d[s.i] === ',') { s.i++; skipWsp(s); if (!isNumberStart(d[s.i] ?? '')) throw unexpected(s); }
    }
  } catch (e) {
    if (!(e instanceof PathSyntaxError)) throw e;
    error = e.message;
  }
  endSubpath(st);
  const curves = st.subpaths.map((sub, j) => ({
    id: `${idPrefix}${j + 1}`, name: `Path ${j + 1}`, type: 'bezier', closed: sub.closed,
    keys: subpathKeys(sub), style: { ...STYLE },
  }));
  return { curves, error };
}

function runCommand(st, cmd, args) {
  const upper = cmd.toUpperCase(), rel = cmd !== upper, base = st.cur;
  const abs = rel ? (x, y) => [base[0] + x, base[1] + y] : (x, y) => [x, y];
  const reflection = APPLY[upper](st, args, abs, rel);
  st.kind = reflection ? reflection.kind : null;
  st.ctrl = reflection ? reflection.ctrl : null;
}

/**
 * The curves of path data d, one per subpath (see parsePathData for the error).
 * @param {string} d
 * @param {{ idPrefix?: string, maxCommands?: number }} [options]
 * @returns {Curve[]}
 */
export function fromPathData(d, options) {
  return parsePathData(d, options).curves;
}

// ---------------------------------------------------------------- export

/** x with at most `precision` decimals, trailing zeros stripped, no exponent, never "-0". */
export function formatNumber(x, precision = 6) {
  if (!Number.isFinite(x)) throw new RangeError(`cannot write ${x} in path data`);
  let s = Math.abs(x) >= 1e21 ? BigInt(Math.round(x)).toString() : x.toFixed(precision);
  if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/**
 * "M x y C ... [Z]" for one curve of any type; "" when it has no segment.
 * @param {Curve} curve
 * @param {{ precision?: number }} [options]
 * @returns {string}
 */
export function curveToPathData(curve, { precision = 6 } = {}) {
  const beziers = toBeziers(curve);
  if (!beziers.length) return '';
  const pt = (p) => `${formatNumber(p[0], precision)} ${formatNumber(p[1], precision)}`;
  const parts = [`M${pt(beziers[0][0])}`];
  for (const [, b, c, d] of beziers) parts.push(`C${pt(b)} ${pt(c)} ${pt(d)}`);
  if (curve.closed) parts.push('Z');
  return parts.join(' ');
}

/**
 * One path data string for all curves, absolute commands only.
 * @param {Curve[]} curves
 * @param {{ precision?: number }} [options]
 * @returns {string}
 */
export function toPathData(curves, options) {
  return curves.map((c) => curveToPathData(c, options)).filter(Boolean).join(' ');
}
