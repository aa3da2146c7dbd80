// Hit testing in screen space: tolerances are CSS pixels, the same for hover and for grab.
// Order of precedence: handles of the selected curve, its keys, then any visible curve's stroke
// (top-most first), then the inside of filled closed curves.
// A curve of a scene node lives in the node's own space: `matrixOf(curve)` gives its world matrix
// (null: none), and positions go local -> world -> screen through `spaceOf`.
import { nearest, boxOf, handles, handlePositions, HAS_HANDLES, sample, segmentCount, multiplyAffine, invertAffine, applyAffine, affineScale } from '../splines/index.js';
import { worldToScreen, screenToWorld, cameraMatrix } from './camera.js';
import { createDerivedCache } from '../splines/derivedcache.js';

export const KEY_RADIUS = 8;
export const CURVE_TOLERANCE = 6;

/**
 * Above this many selected keys no handles are shown or grabbed: 10,000 selected Bezier keys drew
 * 20,000 handles on every change (0.4 s for Ctrl+A, 1.2 s a nudge) as a carpet too dense to grab.
 * A selection this large is moved, not shaped; select fewer keys to see their handles.
 */
export const MAX_HANDLE_KEYS = 500;

/** Keys whose handles are shown: the selected keys and their neighbours (none past MAX_HANDLE_KEYS). */
export function handleKeys(curve, selected) {
  if (!curve || !HAS_HANDLES(curve.type) || selected.length > MAX_HANDLE_KEYS) return [];
  const n = curve.keys.length, out = new Set();
  for (const i of selected) {
    out.add(i);
    if (i > 0 || curve.closed) out.add((i - 1 + n) % n);
    if (i < n - 1 || curve.closed) out.add((i + 1) % n);
  }
  return [...out].filter((i) => i >= 0 && i < n).sort((a, b) => a - b);
}

/**
 * Which handle sides of key i are shown and grabbable: not an open curve's outer ends, and not a
 * handle of zero length (it would sit on the key; Alt-drag on the key pulls handles out).
 */
export function handleSides(curve, i) {
  const n = curve.keys.length, sides = [];
  const [hIn, hOut] = handles(curve.type, curve.keys[i]);
  if ((curve.closed || i > 0) && (hIn[0] !== 0 || hIn[1] !== 0)) sides.push('in');
  if ((curve.closed || i < n - 1) && (hOut[0] !== 0 || hOut[1] !== 0)) sides.push('out');
  return sides;
}

/**
 * The screen mapping of a curve's space: toScreen(p), toLocal(s), and `scale`, screen pixels per
 * local unit (the mean of the axes). Without a matrix this is the camera itself.
 */
export function spaceOf(camera, m) {
  if (!m) {
    const zy = camera.zoomY ?? camera.zoom;
    return { toScreen: (p) => worldToScreen(camera, p), toLocal: (q) => screenToWorld(camera, q), scale: Math.sqrt(Math.abs(camera.zoom * zy)), matrix: null };
  }
  const A = multiplyAffine(cameraMatrix(camera), m), inv = invertAffine(A);
  return {
    toScreen: (p) => applyAffine(A, p),
    toLocal: (q) => (inv ? applyAffine(inv, q) : [NaN, NaN]),
    scale: affineScale(A), matrix: A,
  };
}

const noMatrix = () => null;

function dist2(a, b) { const dx = a[0] - b[0], dy = a[1] - b[1]; return dx * dx + dy * dy; }

/**
 * What is under screen point s: { kind: 'handle', curveId, index, side } | { kind: 'key', curveId,
 * index } | { kind: 'segment', curveId, u, point } | { kind: 'fill', curveId } | null.
 */
export function hitTest(doc, selection, camera, s, { keys = true, anyKeys = false, matrixOf = noMatrix, unseen = null } = {}) {
  // unseen(curve): true for curves that are not drawn now (in a hidden or transparent node).
  const gone = (c) => c.hidden || (unseen !== null && unseen(c));
  const curve = selection.curveId ? doc.curves.find((c) => c.id === selection.curveId) : null;
  const r2 = KEY_RADIUS * KEY_RADIUS;
  if (curve && !gone(curve) && keys) {
    const space = spaceOf(camera, matrixOf(curve));
    let best = null, bestD = r2;
    for (const i of handleKeys(curve, selection.keys)) {
      const [hin, hout] = handlePositions(curve.type, curve.keys[i]);
      for (const side of handleSides(curve, i)) {
        const d = dist2(space.toScreen(side === 'in' ? hin : hout), s);
        if (d <= bestD) { bestD = d; best = { kind: 'handle', curveId: curve.id, index: i, side }; }
      }
    }
    // Keys win over handles lying at the key itself (a handle with zero length).
    const key = nearestKey(curve, camera, s, r2, matrixOf(curve));
    if (key && (!best || key.d <= bestD)) return { kind: 'key', curveId: curve.id, index: key.index };
    if (best) return best;
  }
  // Tools about keys (Delete point) reach the keys of every visible curve, top-most first.
  if (anyKeys) for (let ci = doc.curves.length - 1; ci >= 0; ci--) {
    const c = doc.curves[ci];
    if (gone(c) || c === curve) continue;
    const key = nearestKey(c, camera, s, r2, matrixOf(c));
    if (key) return { kind: 'key', curveId: c.id, index: key.index };
  }
  // Curves of one space share its mapping: free curves are all in world space.
  const world = spaceOf(camera, null);
  const spaces = new Map();
  const spaceFor = (c) => {
    const m = matrixOf(c);
    if (!m) return world;
    let sp = spaces.get(m);
    if (!sp) spaces.set(m, sp = spaceOf(camera, m));
    return sp;
  };
  for (let ci = doc.curves.length - 1; ci >= 0; ci--) {
    const c = doc.curves[ci];
    if (gone(c) || segmentCount(c) === 0) continue;
    const sp = spaceFor(c);
    const n = nearest(c, sp.toLocal(s));
    if (n.distance <= CURVE_TOLERANCE / sp.scale + (c.style.width / 2)) return { kind: 'segment', curveId: c.id, u: n.u, point: n.point };
  }
  for (let ci = doc.curves.length - 1; ci >= 0; ci--) {
    const c = doc.curves[ci];
    if (!gone(c) && c.closed && c.style.fill !== 'none' && insideCurve(c, spaceFor(c).toLocal(s))) return { kind: 'fill', curveId: c.id };
  }
  return null;
}

/** The key of `curve` nearest to screen point s within r2 (squared px): { index, d } or null. */
export function nearestKey(curve, camera, s, r2 = KEY_RADIUS * KEY_RADIUS, m = null) {
  let best = null, bestD = r2;
  // local -> screen as one affine map, inlined: this loop runs over every key of huge curves.
  const [a, b, c, d, e, f] = m ? multiplyAffine(cameraMatrix(camera), m) : cameraMatrix(camera);
  const keys = curve.keys;
  for (let i = 0; i < keys.length; i++) {
    const p = keys[i].p, dx = a * p[0] + c * p[1] + e - s[0], dy = b * p[0] + d * p[1] + f - s[1];
    const dd = dx * dx + dy * dy;
    if (dd <= bestD) { bestD = dd; best = { index: i, d: dd }; }
  }
  return best;
}

/** Keys of `curve` inside the world-space box [x0, y0, x1, y1] (m: the curve's world matrix). */
export function keysInBox(curve, [x0, y0, x1, y1], m = null) {
  const lo = [Math.min(x0, x1), Math.min(y0, y1)], hi = [Math.max(x0, x1), Math.max(y0, y1)];
  const out = [];
  curve.keys.forEach((k, i) => {
    const p = m ? applyAffine(m, k.p) : k.p;
    if (p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1]) out.push(i);
  });
  return out;
}

const polygons = createDerivedCache(); // bounded: earlier curves in the history keep no polygons
/** Non-zero winding test against a dense polygon of the curve (cached per curve). */
export function insideCurve(curve, [x, y]) {
  const [x0, y0, x1, y1] = boxOf(curve);
  if (x < x0 || x > x1 || y < y0 || y > y1) return false;
  let poly = polygons.get(curve);
  if (!poly) polygons.set(curve, poly = sample(curve, Math.min(200_000, segmentCount(curve) * 16 + 1)), curve.keys.length);
  let winding = 0;
  const n = poly.length / 2;
  for (let i = 0; i < n; i++) {
    const x0 = poly[2 * i], y0 = poly[2 * i + 1], j = (i + 1) % n, x1 = poly[2 * j], y1 = poly[2 * j + 1];
    if (y0 <= y) {
      if (y1 > y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) > 0) winding++;
    } else if (y1 <= y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) < 0) winding--;
  }
  return winding !== 0;
}
