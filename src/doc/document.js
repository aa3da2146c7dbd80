// Building blocks of a document, in the normal form restore() returns (docs/format.md), so that
// restore(createDocument(...)) deep-equals the document itself. Pure: new objects out, the
// arguments are never mutated or returned inside the result.
//   bezier key:      { p, in, out, continuity }   in/out are absolute handle positions
//   hermite key:     { p, in, out, continuity }   in/out are rates (derivatives)
//   bspline, catmull-rom key: { p, continuity }
import {
  FORMAT, VERSION, CONTINUITY, DEFAULT_CONTINUITY, DEFAULT_TYPE, DEFAULT_STYLE, DEFAULT_ANIMATION, restore,
} from './restore.js';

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
 * A key of the shape `type` needs. opts: { in, out, continuity }. Bezier handles default to p
 * (no handle), Hermite rates to [0, 0]; bspline and catmull-rom keys have no handles.
 */
export function makeKey(type, p, opts = {}) {
  const allowed = CONTINUITY[type];
  if (!allowed) throw new TypeError(`unknown curve type ${JSON.stringify(type)}`);
  const continuity = opts.continuity ?? DEFAULT_CONTINUITY[type];
  if (!allowed.includes(continuity)) {
    throw new RangeError(`continuity ${JSON.stringify(continuity)} is not one of ${allowed.join(', ')} for ${type}`);
  }
  const point = [p[0], p[1]];
  if (type !== 'bezier' && type !== 'hermite') return { p: point, continuity };
  const none = type === 'bezier' ? point : [0, 0];
  return {
    p: point,
    in: opts.in ? [opts.in[0], opts.in[1]] : none.slice(),
    out: opts.out ? [opts.out[0], opts.out[1]] : none.slice(),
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
    keys: keys.map((k) => (Array.isArray(k) ? makeKey(type, k) : makeKey(type, k.p, k))),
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
