// The path-context drawing protocol: curves draw into whatever they are handed that has
// moveTo / lineTo / bezierCurveTo / closePath (a CanvasRenderingContext2D, a Path2D, or the
// recorder below that turns calls into SVG-like text for tests). Every basis arrives as its exact
// Bezier form.
import { toBeziers, segmentBezier } from './bezier.js';
/** @import { Curve, PathSink } from './types.js' */

/**
 * Trace the whole curve into ctx (no beginPath / stroke: the caller owns those).
 * @param {PathSink} ctx
 * @param {Curve} curve
 * @returns {void}
 */
export function drawCurve(ctx, curve) {
  const bez = toBeziers(curve);
  if (bez.length === 0) {
    if (curve.keys.length) { const [x, y] = curve.keys[0].p; ctx.moveTo(x, y); }
    return;
  }
  ctx.moveTo(bez[0][0][0], bez[0][0][1]);
  for (const [, b, c, d] of bez) ctx.bezierCurveTo(b[0], b[1], c[0], c[1], d[0], d[1]);
  if (curve.closed) ctx.closePath();
}

/**
 * Trace segments first..last (inclusive) as one run.
 * @param {PathSink} ctx
 * @param {Curve} curve
 * @param {number} first
 * @param {number} last
 * @returns {void}
 */
export function drawSegments(ctx, curve, first, last) {
  for (let i = first; i <= last; i++) {
    const [a, b, c, d] = segmentBezier(curve, i);
    if (i === first) ctx.moveTo(a[0], a[1]);
    ctx.bezierCurveTo(b[0], b[1], c[0], c[1], d[0], d[1]);
  }
}

/** A path context that records its calls as text: "M0,0 C1,1 2,2 3,3 Z". */
export class PathRecorder {
  constructor(digits = 6) { this.parts = []; this.digits = digits; }
  #n(v) { const s = (+v.toFixed(this.digits)).toString(); return s === '-0' ? '0' : s; }
  moveTo(x, y) { this.parts.push(`M${this.#n(x)},${this.#n(y)}`); }
  lineTo(x, y) { this.parts.push(`L${this.#n(x)},${this.#n(y)}`); }
  bezierCurveTo(a, b, c, d, e, f) { this.parts.push(`C${this.#n(a)},${this.#n(b)} ${this.#n(c)},${this.#n(d)} ${this.#n(e)},${this.#n(f)}`); }
  quadraticCurveTo(a, b, c, d) { this.parts.push(`Q${this.#n(a)},${this.#n(b)} ${this.#n(c)},${this.#n(d)}`); }
  closePath() { this.parts.push('Z'); }
  toString() { return this.parts.join(' '); }
}
