// Shared helpers of the unit tests: one `approx` for numbers, points and arrays; a seeded PRNG;
// random curves of every type in the document's shape (docs/format.md). Imports nothing from src/,
// so that what the tests compute here is independent of the code under test.
import assert from 'node:assert/strict';

export const TYPES = Object.freeze(['bezier', 'hermite', 'bspline', 'catmull-rom']);
export const ALLOWED = Object.freeze({
  bezier: ['C0', 'G1', 'C1'], hermite: ['C0', 'G1', 'C1'], bspline: ['C0', 'C2'], 'catmull-rom': ['C0', 'C1'],
});
export const SMOOTHEST = Object.freeze({ bezier: 'C1', hermite: 'C1', bspline: 'C2', 'catmull-rom': 'C1' });

const isList = (v) => Array.isArray(v) || ArrayBuffer.isView(v);

function largest(v) {
  if (!isList(v)) return Math.abs(v);
  let m = 0;
  for (const e of v) m = Math.max(m, largest(e));
  return m;
}

const show = (v) => (isList(v) ? `[${Array.from(v, show).join(', ')}]` : String(v));

/**
 * Assert that `actual` equals `expected` to within `tol`, relative and absolute: every entry must
 * satisfy |a - e| <= tol * max(1, scale), where scale is the largest magnitude anywhere in
 * `expected` (so a point, or a whole array of samples, is compared relative to its own size).
 * `tol` may also be { rel, abs }: |a - e| <= abs + rel * scale. Works on numbers, [x, y] points,
 * arrays, typed arrays and nested arrays of these.
 */
export function approx(actual, expected, tol = 1e-12, message = 'value') {
  const { rel, abs } = typeof tol === 'number' ? { rel: tol, abs: tol } : { rel: tol.rel ?? 0, abs: tol.abs ?? 0 };
  const scale = largest(expected);
  const allowed = typeof tol === 'number' ? tol * Math.max(1, scale) : abs + rel * scale;
  const walk = (a, e, path) => {
    if (isList(e)) {
      assert.ok(isList(a), `${message}${path}: expected a list like ${show(e)}, got ${show(a)}`);
      assert.equal(a.length, e.length, `${message}${path}: length ${a.length}, expected ${e.length}`);
      for (let i = 0; i < e.length; i++) walk(a[i], e[i], `${path}[${i}]`);
      return;
    }
    assert.equal(typeof a, 'number', `${message}${path}: expected a number near ${e}, got ${show(a)}`);
    const diff = Math.abs(a - e);
    if (!(diff <= allowed)) {
      const whole = isList(expected) && expected.length <= 8 ? `\n  actual   ${show(actual)}\n  expected ${show(expected)}` : '';
      assert.fail(`${message}${path}: ${a} differs from ${e} by ${diff.toExponential(3)} > ${allowed.toExponential(3)} ` +
        `(tol ${typeof tol === 'number' ? tol : JSON.stringify(tol)}, scale ${scale})${whole}`);
    }
  };
  walk(actual, expected, '');
}

/** A seeded PRNG (sfc32, seeded by splitmix32): rand() is uniform in [0, 1). */
export function rng(seed = 1) {
  let s = seed >>> 0;
  const mix = () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b);
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35);
    return (z ^ (z >>> 16)) >>> 0;
  };
  let a = mix(), b = mix(), c = mix(), d = mix();
  const rand = () => {
    const t = (((a + b) >>> 0) + d) >>> 0;
    d = (d + 1) >>> 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) >>> 0;
    c = ((c << 21) | (c >>> 11)) >>> 0;
    c = (c + t) >>> 0;
    return t / 4294967296;
  };
  for (let i = 0; i < 12; i++) rand();
  return rand;
}

/** Uniform in [lo, hi). */
export const between = (rand, lo, hi) => lo + (hi - lo) * rand();
/** One element of a list. */
export const pick = (rand, list) => list[Math.floor(rand() * list.length)];

/** A curve in the document's shape from its keys. */
export function makeCurve(type, keys, { closed = false, id = 'c1', name = 'Curve 1' } = {}) {
  return { id, name, type, closed, hidden: false, keys, style: { stroke: '#1f2937', fill: 'none', width: 2 } };
}

/**
 * A random valid curve of `type` with `n` keys, positions in [-size, size]^2.
 * continuity: 'mixed' (each key a random allowed continuity, about a third of them corners),
 * 'smooth' (every key the type's smoothest), or one allowed value for every key.
 * Bezier and Hermite handles are made to agree with each key's label: C1 mirrored, G1 aligned with
 * a different length, C0 independent. Hermite rates are 3x the equivalent Bezier handle vectors.
 */
export function randomCurve(rand, type, { n = 6, closed = false, continuity = 'mixed', size = 100, id = 'c1' } = {}) {
  const allowed = ALLOWED[type];
  if (!allowed) throw new Error(`randomCurve: unknown type ${type}`);
  const keys = [];
  for (let j = 0; j < n; j++) {
    const p = [between(rand, -size, size), between(rand, -size, size)];
    let c;
    if (continuity === 'smooth') c = SMOOTHEST[type];
    else if (continuity === 'mixed') c = rand() < 0.35 ? 'C0' : pick(rand, allowed.filter((x) => x !== 'C0'));
    else if (allowed.includes(continuity)) c = continuity;
    else throw new Error(`randomCurve: continuity ${continuity} not allowed for ${type}`);
    if (type !== 'bezier' && type !== 'hermite') { keys.push({ p, continuity: c }); continue; }
    const angle = between(rand, 0, 2 * Math.PI), len = between(rand, 0.1, 0.5) * size;
    const hOut = [len * Math.cos(angle), len * Math.sin(angle)];
    let hIn;
    if (c === 'C1') hIn = [-hOut[0], -hOut[1]];
    else if (c === 'G1') { const k = between(rand, 0.3, 3); hIn = [-k * hOut[0], -k * hOut[1]]; } else {
      const a2 = between(rand, 0, 2 * Math.PI), l2 = between(rand, 0.1, 0.5) * size;
      hIn = [l2 * Math.cos(a2), l2 * Math.sin(a2)];
    }
    keys.push(type === 'bezier'
      ? { p, in: [p[0] + hIn[0], p[1] + hIn[1]], out: [p[0] + hOut[0], p[1] + hOut[1]], continuity: c }
      : { p, in: [-3 * hIn[0], -3 * hIn[1]], out: [3 * hOut[0], 3 * hOut[1]], continuity: c });
  }
  return makeCurve(type, keys, { closed, id });
}

/** Every type, open and closed: [{ type, closed, label }]. */
export const CASES = TYPES.flatMap((type) => [false, true].map((closed) => ({ type, closed, label: `${type} ${closed ? 'closed' : 'open'}` })));

export const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** Diagonal of the box of the keys (and Bezier handles): a scale for tolerances. */
export function sizeOf(curve) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const k of curve.keys) {
    const pts = curve.type === 'bezier' ? [k.p, k.in, k.out] : [k.p];
    for (const [x, y] of pts) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  }
  return Math.hypot(x1 - x0, y1 - y0) || 1;
}

/** Deep-freeze a value (to prove that functions do not mutate their arguments). */
export function deepFreeze(v) {
  if (v && typeof v === 'object') { Object.values(v).forEach(deepFreeze); Object.freeze(v); }
  return v;
}

/** Independent evaluation of a cubic Bezier by Bernstein weights. */
export function bernstein([A, B, C, D], t) {
  const s = 1 - t, w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  return [w[0] * A[0] + w[1] * B[0] + w[2] * C[0] + w[3] * D[0], w[0] * A[1] + w[1] * B[1] + w[2] * C[1] + w[3] * D[1]];
}

/**
 * A Canvas2D stand-in that records what is painted, for render tests without a browser. Every
 * path call is kept as an entry ['M', x, y], ['L', x, y], ['C', ...6], ['Q', ...4], ['Z'],
 * ['A', x, y, r, a0, a1, ccw] (arc) or ['R', x, y, w, h] (rect), and every fill or stroke (and
 * fillRect / strokeRect / clearRect) as an op { op, path, style, lineWidth, alpha, dash, transform,
 * rule } in `ops`. Paths are in the coordinates given (the transform is recorded, not applied).
 * `shapes(op)` splits an op's path into subpaths and names each: 'rect', 'circle', 'diamond'
 * (a closed four-point polygon), 'line' (one segment) or 'path'.
 */
export class RecordingContext {
  constructor() {
    this.ops = []; this.path = []; this.stack = [];
    this.state = { fillStyle: '#000000', strokeStyle: '#000000', lineWidth: 1, globalAlpha: 1, lineCap: 'butt', lineJoin: 'miter', miterLimit: 10, lineDashOffset: 0, dash: [], transform: [1, 0, 0, 1, 0, 0] };
  }
  get fillStyle() { return this.state.fillStyle; } set fillStyle(v) { this.state.fillStyle = v; }
  get strokeStyle() { return this.state.strokeStyle; } set strokeStyle(v) { this.state.strokeStyle = v; }
  get lineWidth() { return this.state.lineWidth; } set lineWidth(v) { this.state.lineWidth = v; }
  get globalAlpha() { return this.state.globalAlpha; } set globalAlpha(v) { this.state.globalAlpha = v; }
  get lineCap() { return this.state.lineCap; } set lineCap(v) { this.state.lineCap = v; }
  get lineJoin() { return this.state.lineJoin; } set lineJoin(v) { this.state.lineJoin = v; }
  get miterLimit() { return this.state.miterLimit; } set miterLimit(v) { this.state.miterLimit = v; }
  get lineDashOffset() { return this.state.lineDashOffset; } set lineDashOffset(v) { this.state.lineDashOffset = v; }
  setLineDash(d) { this.state.dash = [...d]; }
  getLineDash() { return [...this.state.dash]; }
  setTransform(a, b, c, d, e, f) { this.state.transform = [a, b, c, d, e, f]; }
  transform(a, b, c, d, e, f) {
    const [a1, b1, c1, d1, e1, f1] = this.state.transform;
    this.state.transform = [a1 * a + c1 * b, b1 * a + d1 * b, a1 * c + c1 * d, b1 * c + d1 * d, a1 * e + c1 * f + e1, b1 * e + d1 * f + f1];
  }
  save() { this.stack.push({ ...this.state, dash: [...this.state.dash] }); }
  restore() { if (this.stack.length) this.state = this.stack.pop(); }
  beginPath() { this.path = []; }
  moveTo(x, y) { this.path.push(['M', x, y]); }
  lineTo(x, y) { this.path.push(['L', x, y]); }
  bezierCurveTo(...a) { this.path.push(['C', ...a]); }
  quadraticCurveTo(...a) { this.path.push(['Q', ...a]); }
  closePath() { this.path.push(['Z']); }
  arc(x, y, r, a0, a1, ccw = false) { this.path.push(['A', x, y, r, a0, a1, ccw]); }
  rect(x, y, w, h) { this.path.push(['R', x, y, w, h]); }
  #op(op, extra = {}) {
    const s = this.state;
    this.ops.push({ op, path: this.path.map((e) => [...e]), style: op.startsWith('fill') ? s.fillStyle : s.strokeStyle, lineWidth: s.lineWidth, alpha: s.globalAlpha, dash: [...s.dash], transform: [...s.transform], ...extra });
  }
  fill(rule = 'nonzero') { this.#op('fill', { rule }); }
  stroke() { this.#op('stroke'); }
  fillRect(x, y, w, h) { this.#op('fillRect', { path: [['R', x, y, w, h]] }); }
  strokeRect(x, y, w, h) { this.#op('strokeRect', { path: [['R', x, y, w, h]] }); }
  clearRect(x, y, w, h) { this.#op('clearRect', { path: [['R', x, y, w, h]] }); }
  fillText() {} strokeText() {}
  measureText(t) { return { width: String(t).length * 6 }; }

  /** The subpaths of an op, each { kind, points, centre, size }. */
  static shapes(op) {
    const out = [];
    let cur = null;
    const flush = () => { if (cur && cur.entries.some((e) => e[0] !== 'M')) out.push(cur); cur = null; };
    for (const e of op.path) {
      if (e[0] === 'M') { flush(); cur = { entries: [e] }; continue; }
      if (e[0] === 'R' || e[0] === 'A') {
        // A rect is a subpath of its own; an arc continues the subpath a moveTo began.
        if (e[0] === 'R') { flush(); out.push({ entries: [e] }); continue; }
        cur ??= { entries: [] };
        cur.entries.push(e);
        continue;
      }
      cur ??= { entries: [] };
      cur.entries.push(e);
    }
    flush();
    return out.map(({ entries }) => {
      const body = entries.filter((e) => e[0] !== 'M' || entries.length === 1);
      if (body.length === 1 && body[0][0] === 'R') {
        const [, x, y, w, h] = body[0];
        return { kind: 'rect', centre: [x + w / 2, y + h / 2], size: [w, h] };
      }
      if (body.length === 1 && body[0][0] === 'A') {
        const [, x, y, r, a0, a1] = body[0];
        return { kind: Math.abs(a1 - a0) >= 2 * Math.PI - 1e-9 ? 'circle' : 'arc', centre: [x, y], size: [2 * r, 2 * r] };
      }
      const pts = entries.filter((e) => e[0] === 'M' || e[0] === 'L').map((e) => [e[1], e[2]]);
      const closed = entries[entries.length - 1][0] === 'Z';
      const onlyLines = entries.every((e) => e[0] === 'M' || e[0] === 'L' || e[0] === 'Z');
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      const box = pts.length ? [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)] : [0, 0, 0, 0];
      const centre = [(box[0] + box[2]) / 2, (box[1] + box[3]) / 2], size = [box[2] - box[0], box[3] - box[1]];
      if (onlyLines && closed && pts.length === 4) return { kind: 'diamond', points: pts, centre, size };
      if (onlyLines && pts.length === 2 && !closed) return { kind: 'line', points: pts, centre, size };
      return { kind: 'path', points: pts, entries, centre, size };
    });
  }
}
