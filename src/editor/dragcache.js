// What a drag changes, for the view's drag cache (view.js). Inside a transaction the view draws
// the scene and the keys layer once without what moves, and then each frame only what moves, on
// the overlay. `dynamicOf(base, draft)` finds the one curve that changed and its changed keys;
// `withSegments` the segments those keys shape. Two kinds of move are cached:
//   - a few keys (up to MAX_MOVING): their segments and markers are drawn on every frame;
//   - a rigid move, every key of a curve moved by one offset (Ctrl+A, then drag or arrows): the
//     curve's picture does not change, it only moves, so view.js draws it once into a bitmap and
//     then draws the bitmap shifted (`placement`), as Figma and Rive move a selection's cached
//     layer instead of drawing it again.
// Anything else (many keys moved by different amounts, a style change, a node moved) is null:
// the view redraws everything each frame.
import { segmentCount, segmentsOfKey } from '../splines/index.js';
import { curveKind } from '../splines/kinds.js';

/** Whether curve `id` is in a node with trim paths (stored or animated). */
function inTrimmedNode(doc, id) {
  const node = doc.scene?.nodes?.find((n) => n.shape.curves.includes(id));
  return !!node && (!!node.trim || (doc.animation?.tracks ?? []).some((t) => t.node === node.id && t.channel.startsWith('trim.')));
}

/** More changed keys than this are drawn per frame only when they move rigidly. */
export const MAX_MOVING = 2000;

/**
 * The change from `base` to `draft`: { curveId, curve, keys: Set, segments: Set | null, shift }
 * (shift: the common offset [dx, dy], in the curve's own units, of a rigid move of every key,
 * else null); { curveId: null, ... } when no curve changed; null when it cannot be cached.
 * tolerance(curve): how far apart, in the curve's units, two offsets may be and count as one
 * (view.js: 1/64 of a device pixel).
 */
export function dynamicOf(base, draft, tolerance = () => 0) {
  if (!draft || base.curves.length !== draft.curves.length) return null;
  // A node moved or a track changed: the whole scene moves, nothing to cache.
  if (base.scene !== draft.scene || base.animation !== draft.animation) return null;
  let found = null;
  for (let i = 0; i < base.curves.length; i++) {
    if (base.curves[i] === draft.curves[i]) continue;
    if (found || base.curves[i].id !== draft.curves[i].id) return null;
    found = [base.curves[i], draft.curves[i]];
  }
  if (!found) return { curveId: null, curve: null, segments: new Set(), keys: new Set(), shift: null };
  const [a, b] = found;
  if (a.style !== b.style || a.hidden !== b.hidden) return null;
  // A curve of a trimmed node is drawn as its trim's pieces (anim/trims.js), whose segments are
  // not the curve's: the whole scene is drawn while it moves, so the stage shows the trim.
  if (inTrimmedNode(draft, b.id)) return null;
  if (a.keys.length !== b.keys.length || a.closed !== b.closed || a.type !== b.type) return null;
  const keys = new Set();
  for (let j = 0; j < b.keys.length; j++) {
    if (a.keys[j] === b.keys[j]) continue;
    if (a.keys[j].continuity !== b.keys[j].continuity && !(b.type === 'bezier' || b.type === 'hermite')) return null;
    keys.add(j);
  }
  const shift = keys.size === b.keys.length ? rigidShift(a, b, tolerance(b)) : null;
  if (keys.size > MAX_MOVING && !shift) return null;
  return { curveId: b.id, curve: b, segments: null, keys, shift };
}

/**
 * The offset by which every key of curve a moved to give curve b (with its handles where the kind
 * stores them as points, its rates and continuity unchanged), or null when they did not all move
 * by the same offset within `tol`.
 */
export function rigidShift(a, b, tol = 0) {
  const n = a.keys.length;
  if (!n || b.keys.length !== n) return null;
  const points = curveKind(b.type)?.handles === 'points';
  const dx = b.keys[0].p[0] - a.keys[0].p[0], dy = b.keys[0].p[1] - a.keys[0].p[1];
  if (!Number.isFinite(dx) || !Number.isFinite(dy)) return null;
  const off = (q, p) => Math.abs(q[0] - p[0] - dx) > tol || Math.abs(q[1] - p[1] - dy) > tol;
  const same = (q, p) => q === p || (q?.[0] === p?.[0] && q?.[1] === p?.[1]);
  for (let j = 0; j < n; j++) {
    const ka = a.keys[j], kb = b.keys[j];
    if (ka.continuity !== kb.continuity || off(kb.p, ka.p)) return null;
    if (points ? (ka.in && off(kb.in, ka.in)) || (ka.out && off(kb.out, ka.out)) : !same(kb.in, ka.in) || !same(kb.out, ka.out)) return null;
  }
  return [dx, dy];
}

/** The segments the changed keys shape: found once per cached drag, not on every frame. */
export function withSegments(d) {
  if (!d.segments) {
    d.segments = new Set();
    // Every key moved: every segment (segmentsOfKey would look at each segment once per key).
    if (d.keys.size === d.curve.keys.length) for (let s = 0; s < segmentCount(d.curve); s++) d.segments.add(s);
    else for (const j of d.keys) for (const s of segmentsOfKey(d.curve, j)) d.segments.add(s);
  }
  return d;
}

/**
 * Where a picture drawn at `from` (a screen point of the curve then, CSS pixels) goes when that
 * point is at `to`: the shift in whole device pixels, or null when it is not within `slack` of a
 * whole pixel (a shifted bitmap would be resampled; the view then draws the curve itself).
 */
export function placement(from, to, dpr, slack = 1 / 64) {
  const sx = (to[0] - from[0]) * dpr, sy = (to[1] - from[1]) * dpr;
  const rx = Math.round(sx), ry = Math.round(sy);
  if (!(Math.abs(sx - rx) <= slack) || !(Math.abs(sy - ry) <= slack)) return null;
  return [rx, ry];
}
