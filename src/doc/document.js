// Building blocks of a document, in the normal form restore() returns (docs/format.md), so that
// restore(createDocument(...)) deep-equals the document itself. Pure: new objects out, the
// arguments are never mutated or returned inside the result.
//   bezier key:      { p, in, out, continuity }   in/out are absolute handle positions
//   hermite key:     { p, in, out, continuity }   in/out are rates (derivatives)
//   bspline, catmull-rom key: { p, continuity }
import { FORMAT, VERSION, DEFAULT_TYPE, DEFAULT_STYLE, DEFAULT_ANIMATION, LIMITS, restore } from './restore.js';
import { curveKind } from '../splines/kinds.js';

/**
 * A valid version-2 document holding `curves`, an empty scene and no tracks (each may be partial: missing ids, names, styles and key
 * fields are filled as restore() fills them). Throws DocumentError for curves restore() rejects.
 */
export function createDocument(curves = []) {
  return restore({
    format: FORMAT,
    version: VERSION,
    curves,
    scene: { nodes: [] }, // width, height and background get their defaults
    animation: { duration: DEFAULT_ANIMATION.duration, fps: DEFAULT_ANIMATION.fps, loop: DEFAULT_ANIMATION.loop, tracks: [] },
  });
}

export function defaultStyle() {
  return { stroke: DEFAULT_STYLE.stroke, fill: DEFAULT_STYLE.fill, width: DEFAULT_STYLE.width };
}

/** The first of c1, c2, ... that no curve of `doc` uses. */
export function newCurveId(doc) {
  const used = new Set();
  for (const c of doc?.curves ?? []) used.add(c.id);
  let n = 1;
  while (used.has(`c${n}`)) n++;
  return `c${n}`;
}

/**
 * A key of `type` from the fields as the document stores them, checked: fields { in, out,
 * continuity }, in and out as stored (absolute handle positions for bezier, rates for hermite).
 * Bezier handles default to p (no handle), Hermite rates to [0, 0]; bspline and catmull-rom keys
 * have no handles. (src/splines/keys.js makeKey builds a key from handle *vectors*, the same for
 * both handle kinds, and checks nothing: the one edits use.)
 */
export function documentKey(type, p, fields = {}) {
  const kind = curveKind(type);
  if (!kind) throw new TypeError(`unknown curve type ${JSON.stringify(type)}`);
  const allowed = kind.continuityIds;
  const continuity = fields.continuity ?? kind.smooth;
  if (!allowed.includes(continuity)) {
    throw new RangeError(`continuity ${JSON.stringify(continuity)} is not one of ${allowed.join(', ')} for ${type}`);
  }
  const point = [p[0], p[1]];
  if (kind.handles === null) return { p: point, continuity };
  const none = kind.handles === 'points' ? point : [0, 0];
  return {
    p: point,
    in: fields.in ? [fields.in[0], fields.in[1]] : none.slice(),
    out: fields.out ? [fields.out[0], fields.out[1]] : none.slice(),
    continuity,
  };
}

/**
 * A new curve for `doc` (which it does not change): a fresh id and, unless given, the name
 * "Curve N" with N one more than the number of curves (skipping names in use). `keys` holds
 * points [x, y] or key objects { p, in, out, continuity }; at least one is needed.
 */
export function makeCurve(doc, { type = DEFAULT_TYPE, name, keys = [], closed = false, hidden = false, style } = {}) {
  if (!keys.length) throw new RangeError('a curve needs at least 1 key');
  return {
    id: newCurveId(doc),
    name: name ?? defaultName(doc),
    type,
    closed: !!closed,
    hidden: !!hidden,
    keys: keys.map((k) => (Array.isArray(k) ? documentKey(type, k) : documentKey(type, k.p, k))),
    style: {
      stroke: (style?.stroke ?? DEFAULT_STYLE.stroke).toLowerCase(),
      fill: (style?.fill ?? DEFAULT_STYLE.fill).toLowerCase(),
      width: style?.width ?? DEFAULT_STYLE.width,
    },
  };
}

function defaultName(doc) {
  const curves = doc?.curves ?? [];
  const used = new Set(curves.map((c) => c.name));
  let n = curves.length + 1;
  while (used.has(`Curve ${n}`)) n++;
  return `Curve ${n}`;
}

// ---- limits ------------------------------------------------------------------------------

/**
 * An edit that would take the document past one of restore()'s LIMITS (docs/format.md): it is
 * refused before any work is done, so the document stays one that can be saved and opened again.
 * `reason` reads inside a sentence ("That edit was not made: this would make ..."), `message`
 * alone ("This would make 10,020 curves; a document holds at most 10,000"); as with the other
 * RangeErrors of the commands, callers add the full stop.
 */
export class LimitError extends RangeError {
  constructor(reason) {
    super(`${reason[0].toUpperCase()}${reason.slice(1)}`);
    this.name = 'LimitError';
    this.reason = reason;
  }
}

const count = (n) => n.toLocaleString('en-US');
const plural = (n, one, many = `${one}s`) => `${count(n)} ${n === 1 ? one : many}`;

/** The reason a document with `n` curves would be refused, or null. */
export const curvesOver = (n) => (n > LIMITS.maxCurves ? `this would make ${plural(n, 'curve')}; a document holds at most ${count(LIMITS.maxCurves)}` : null);
/** `what` is 'curve' or 'track', `name` the curve's name or the track's channel. */
export const keysOver = (n, name, what = 'curve') => (n > LIMITS.maxKeys ? `this would make ${plural(n, 'key')} in ${what} ${JSON.stringify(String(name).slice(0, 40))}; a ${what} holds at most ${count(LIMITS.maxKeys)}` : null);
export const nodesOver = (n) => (n > LIMITS.maxNodes ? `this would make ${plural(n, 'node')}; a scene holds at most ${count(LIMITS.maxNodes)}` : null);
export const tracksOver = (n) => (n > LIMITS.maxTracks ? `this would make ${plural(n, 'track')}; an animation holds at most ${count(LIMITS.maxTracks)}` : null);

/**
 * Why `doc` is over a count limit (curves, nodes, tracks; the keys of the curves in `curves`,
 * default none), or null. Counts only: O(1) plus the curves named, never a restore().
 */
export function limitProblem(doc, curves = []) {
  const problem = curvesOver(doc.curves.length)
    ?? nodesOver(doc.scene?.nodes?.length ?? 0)
    ?? tracksOver(doc.animation?.tracks?.length ?? 0);
  if (problem) return problem;
  for (const c of curves) {
    const over = keysOver(c.keys?.length ?? 0, c.name);
    if (over) return over;
  }
  return null;
}
