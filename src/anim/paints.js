// Animated paint at a time (docs/format.md, "Animated paint"): a node's paint channels
// (doc/paintchannels.js) give the paint of its own curves. nodePaint(doc, nodeId, time) is the
// node's animated fields at `time` (null when it has no paint track); paintedCurves(curves,
// paint) is the curves with those style fields replaced, which frameOf draws, so both renderers,
// PNG, frames, video and the player draw the same. A colour track's value v runs from key j's
// place to key j + 1's, and the colour is their mix at w = v - j (oklab.js mixColours: OKLab, or
// sRGB when the track says so); an eased value beyond the ends carries the end pair's mix on, as
// shapes.js does, clamped to the gamut. Opacities are clamped to 0..1 and widths to at least 0
// (an overshooting ease must not paint a negative width).
// Painted curves are cached per curve object and paint (a few each), so a paused stage redraws
// the very same objects, which the renderers' caches (Path2D, tessellation) key on.
// (The player's own file leaves this module to its parts file: scripts/build.js.)
import { valueAt } from './tracks.js';
import { mixColours } from './oklab.js';
import { PAINT_FIELD } from '../doc/paintchannels.js';

const EMPTY = Object.freeze([]);
const indexCache = new WeakMap(); // tracks array -> Map node id -> [paint tracks]
const curveCache = new WeakMap(); // curve -> [{ key, result }]
const KEPT = 8;

function indexOf(doc) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  let m = indexCache.get(tracks);
  if (!m) {
    m = new Map();
    for (const t of tracks) {
      if (t.node === undefined || !PAINT_FIELD[t.channel] || !t.keys.length) continue;
      if (!m.has(t.node)) m.set(t.node, []);
      const list = m.get(t.node);
      if (!list.some((u) => u.channel === t.channel)) list.push(t);
    }
    indexCache.set(tracks, m);
  }
  return m;
}

/** Whether a document animates any paint. */
export const hasPaintTracks = (doc) => indexOf(doc).size > 0;

/** The colour of a colour track at `time`. */
export function colourAt(track, time) {
  const keys = track.keys, S = keys.length;
  if (S === 1) return keys[0].color;
  const v = valueAt(track, time);
  if (!(v === v)) return keys[0].color;
  const j = v <= 0 ? 0 : v >= S - 1 ? S - 2 : Math.floor(v);
  return mixColours(keys[j].color, keys[j + 1].color, v - j, track.interpolation ?? 'oklab');
}

/** A paint track's value at `time`: a colour, or a number within its channel's range. */
export function paintValueAt(track, time) {
  const ch = track.channel;
  if (ch === 'fill.color' || ch === 'stroke.color') return colourAt(track, time);
  const v = valueAt(track, time);
  if (ch === 'fill.opacity' || ch === 'stroke.opacity') return v > 1 ? 1 : v > 0 ? v : 0;
  if (ch === 'stroke.width') return v > 0 ? v : 0;
  return v;
}

/** Node `nodeId`'s animated paint at `time`: { fill?, stroke?, width?, fillOpacity?, strokeOpacity?, dashOffset? } or null. */
export function nodePaint(doc, nodeId, time) {
  const list = indexOf(doc).get(nodeId);
  if (!list || typeof time !== 'number') return null;
  const out = {};
  for (const t of list) out[PAINT_FIELD[t.channel]] = paintValueAt(t, time);
  return out;
}

const sameOn = (style, paint) => Object.keys(paint).every((k) => style[k] === paint[k]);

/** `curves` with the fields of `paint` in their styles (the curves themselves where nothing changes). */
export function paintedCurves(curves, paint) {
  if (!paint) return curves;
  const key = JSON.stringify(paint);
  return curves.map((c) => {
    if (sameOn(c.style, paint)) return c;
    let memo = curveCache.get(c);
    if (!memo) curveCache.set(c, memo = []);
    for (let i = memo.length - 1; i >= 0; i--) if (memo[i].key === key) return memo[i].result;
    const result = { ...c, style: { ...c.style, ...paint } };
    memo.push({ key, result });
    if (memo.length > KEPT) memo.shift();
    return result;
  });
}
