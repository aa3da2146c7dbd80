// Tracks seen as curves over (time, value): the graph editor's document view (docs/architecture.md,
// "For the graph editor"). Pure, no DOM.
//   get: doc -> { format, version, curves }, one curve per shown track (id = track id):
//     bezier track      bezier curve, keys { p: [time, value], in, out, continuity } (handles are
//                       already absolute (time, value) points)
//     hermite track     hermite curve whose rates are [dt, slope * dt], dt the time span of the
//                       segment on that side; then x(s) = time is linear in s and the curve is
//                       exactly the track's function
//     catmull-rom,      curves of points: catmull-rom or bspline with the track's continuity;
//     bspline,          linear and step tracks as catmull-rom curves of corners ("C0", straight
//     linear, step      segments). The graph draws their real functions by sampling valueAt.
//   put: (doc, edited) -> doc, the edited curves written back into their tracks:
//     - a key that moved in time lands on the nearest frame when `snap` is on (its handles go
//       with it), and never passes a neighbour: keys that moved together by one dt are stopped a
//       little before the first unmoved key in their way (as Blender clamps a drag); other edits
//       are sorted by time;
//     - Bezier handles are brought back into their segment's time span, shortened along
//       themselves (the slope is kept);
//     - Hermite rates become slopes again, value / time of the rate (a rate pointing back in time
//       counts as a very steep one);
//     - continuity the track type does not allow becomes its default; a curve left without keys
//       removes its track.
// Unchanged tracks, keys and curves are shared both ways, so a round trip get -> put gives back
// the very same document.
// Normalize (normalize.js): with `norm(track)` given, a curve's values (keys, Bezier handles,
// Hermite rates) are shown scaled into -1..1; put writes edits back in the track's own units, and
// a value the edit did not touch is kept exactly (never rounded through the scaling).
import { TRACK_KINDS, TRACK_CONTINUITY, TRACK_SMOOTH } from '../../splines/kinds.js';
import { valueAt } from '../../anim/tracks.js';
import { toShown, toValue, sameNorm } from './normalize.js';
import { clampHandles } from '../../doc/handles.js';
import { createDerivedCache } from '../../splines/derivedcache.js';

const M = 1e9, MAX_TIME = 3600;
const FORMAT = 'spline-studio', VERSION = 2;

/** A colour per channel (x red, y green, as in Blender). */
export const CHANNEL_COLORS = Object.freeze({
  'translate.x': '#dc2626', 'translate.y': '#16a34a', rotate: '#2563eb', 'scale.x': '#ea580c',
  'scale.y': '#0d9488', opacity: '#7c3aed', path: '#b45309', shape: '#db2777',
  'trim.start': '#0891b2', 'trim.end': '#4f46e5', 'trim.offset': '#65a30d',
  'fill.color': '#c026d3', 'stroke.color': '#be123c', 'stroke.width': '#475569',
  'fill.opacity': '#a16207', 'stroke.opacity': '#0f766e', 'dash.offset': '#1d4ed8',
});
export const SPEED_COLOR = '#db2777';

/** The spline type a track of `type` is edited as. */
export const CURVE_TYPE = Object.freeze(Object.fromEntries(TRACK_KINDS.map((k) => [k.type, k.editedAs])));

// track -> its curve (tracks are immutable, so identity is a safe key), plain and normalized
// apart; curve -> its track and its normalization.
// A track's curve, bounded by size (splines/derivedcache.js): the history keeps earlier tracks alive.
const curves = createDerivedCache(), normCurves = createDerivedCache(), tracks = new WeakMap(), norms = new WeakMap();

/** The track a projected curve came from (null for a curve made elsewhere). */
export const trackOfCurve = (curve) => tracks.get(curve) ?? null;
/** The normalization a curve is shown with ({ mid, half }), or null (values as they are). */
export const normOfCurve = (curve) => norms.get(curve) ?? null;
/** The value the curve shows at time t: its track's, normalized as the curve is. */
export const shownValueAt = (curve, t) => toShown(normOfCurve(curve), valueAt(trackOfCurve(curve), t));

const span = (keys, i, side) => {
  const n = keys.length;
  const d = side === 'in' ? (i > 0 ? keys[i].time - keys[i - 1].time : 0) : (i < n - 1 ? keys[i + 1].time - keys[i].time : 0);
  if (d > 0) return d;
  // An end key: the span of its other side (a one-key track: a second).
  const o = side === 'in' ? (i < n - 1 ? keys[i + 1].time - keys[i].time : 0) : (i > 0 ? keys[i].time - keys[i - 1].time : 0);
  return o > 0 ? o : 1;
};

function curveKey(type, keys, i, norm = null) {
  const k = keys[i], p = [k.time, toShown(norm, k.value)];
  if (type === 'bezier') return { p, in: [k.in[0], toShown(norm, k.in[1])], out: [k.out[0], toShown(norm, k.out[1])], continuity: k.continuity };
  if (type === 'hermite') {
    const a = span(keys, i, 'in'), b = span(keys, i, 'out'), s = norm ? norm.half : 1;
    return { p, in: [a, (k.in * a) / s + 0], out: [b, (k.out * b) / s + 0], continuity: k.continuity };
  }
  return { p, continuity: type === 'linear' || type === 'step' ? 'C0' : k.continuity };
}

/** The curve of a track (cached per track object). `name` and `color` label it; `norm` scales its values. */
function trackCurve(track, { name = track.channel, color = CHANNEL_COLORS[track.channel] ?? '#334155', norm = null } = {}) {
  const cache = norm ? normCurves : curves;
  let c = cache.get(track);
  if (c && c.name === name && c.style.stroke === color && sameNorm(norms.get(c) ?? null, norm)) return c;
  c = {
    id: track.id, name, type: CURVE_TYPE[track.type], closed: false, hidden: false,
    keys: track.keys.map((_, i) => curveKey(track.type, track.keys, i, norm)),
    style: { stroke: color, fill: 'none', width: 2 },
  };
  cache.set(track, c, track.keys.length);
  tracks.set(c, track);
  if (norm) norms.set(c, norm);
  return c;
}

/**
 * The document view of the tracks `ids` (in that order; ids of no track are skipped):
 * { format, version, curves }. `label(track)` names each curve; `norm(track)` (optional) gives
 * the normalization it is shown with, or null.
 */
export function projectTracks(doc, ids, { label, norm } = {}) {
  const byId = new Map((doc.animation?.tracks ?? []).map((t) => [t.id, t]));
  const out = [];
  for (const id of ids) {
    const t = byId.get(id);
    if (t && t.keys.length) out.push(trackCurve(t, { ...(label ? { name: label(t) } : {}), norm: norm?.(t) ?? null }));
  }
  return { format: FORMAT, version: VERSION, curves: out };
}

// --- put ----------------------------------------------------------------------------------------

const slopeOf = (rate, fallback) => {
  let [dt, dv] = rate;
  if (!(dt > 1e-9)) {
    if (dv === 0) return 0;
    dt = 1e-9; // pointing straight up, or back in time: as steep as a slope may be
  }
  const s = dv / dt;
  return Number.isFinite(s) ? Math.max(-M, Math.min(M, s)) + 0 : fallback;
};

const snapTime = (t, fps) => Math.round(t * fps) / fps + 0;
const clampTime = (t) => Math.max(-MAX_TIME, Math.min(MAX_TIME, t)) + 0;

/**
 * New times for edited keys: `times` as edited, `before` the times they had (same length, or
 * null when keys were added or removed). Returns times in strictly increasing order.
 */
export function orderTimes(times, before, { snap = false, fps = 30 } = {}) {
  const n = times.length;
  let t = times.map(clampTime);
  const moved = before ? t.map((x, i) => x !== before[i]) : t.map(() => true);
  if (snap) t = t.map((x, i) => (moved[i] ? clampTime(snapTime(x, fps)) : x));
  const increasing = (a) => a.every((x, i) => i === 0 || x > a[i - 1]);
  if (increasing(t)) return t;
  const gapWanted = snap ? 1 / fps : 1e-4;
  if (before) {
    // Keys moved together by one dt: limit that dt so that none passes an unmoved neighbour.
    const idx = [...t.keys()].filter((i) => moved[i]);
    const dts = idx.map((i) => t[i] - before[i]);
    if (idx.length && dts.every((d) => Math.abs(d - dts[0]) <= 1e-9 * Math.max(1, Math.abs(d)))) {
      let lo = -Infinity, hi = Infinity;
      for (const i of idx) {
        let j = i - 1; while (j >= 0 && moved[j]) j--;
        let k = i + 1; while (k < n && moved[k]) k++;
        if (j >= 0) lo = Math.max(lo, before[j] - before[i] + Math.min(gapWanted, before[i] - before[j]));
        if (k < n) hi = Math.min(hi, before[k] - before[i] - Math.min(gapWanted, before[k] - before[i]));
      }
      const dt = Math.min(hi, Math.max(lo, dts[0]));
      const out = before.map((x, i) => (moved[i] ? clampTime(x + dt) : x));
      if (increasing(out)) return out;
    }
  }
  // Anything else: sorted, and keys at one time pushed apart.
  const out = t.slice().sort((a, b) => a - b);
  for (let i = 1; i < n; i++) if (!(out[i] > out[i - 1])) out[i] = out[i - 1] + 1e-6;
  return out;
}

const samePoint = (a, b) => a === b || (!!a && !!b && a[0] === b[0] && a[1] === b[1]);
/** Whether two curve keys hold the same numbers. */
const sameKey = (a, b) => a === b || (samePoint(a.p, b.p) && samePoint(a.in, b.in) && samePoint(a.out, b.out) && a.continuity === b.continuity);

/**
 * The track `t` with the keys of the edited curve `c` (`c0`: the curve the edit started from, the
 * projection of `t`). Returns `t` itself when nothing changed.
 */
function trackFromCurve(t, c, c0, opts = {}) {
  if (c === c0) return t;
  const norm = normOfCurve(c0);
  // A shown value back in the track's units; one the edit left as it was keeps its exact value.
  const real = (shown, was, exact) => (exact !== undefined && shown === was ? exact : Math.max(-M, Math.min(M, toValue(norm, shown))) + 0);
  const same = c.keys.length === c0.keys.length;
  // A shape track's keys hold shapes (issue 17): added with Key shape, and their values are their
  // places (0, 1, 2, ...), so a key moves in time only; its handles still ease the morph.
  // So do a colour track's (animated paint): each key holds its colour, its value its place.
  const colour = t.channel === 'fill.color' || t.channel === 'stroke.color';
  const shape = t.channel === 'shape' || colour;
  if (shape && !same) throw new Error(colour ? 'a colour key holds a colour: add one with the colour field\'s key button at the playhead, delete one in the timeline' : 'a shape key holds a shape: add one with Key shape at the playhead, delete one in the timeline');
  const order = same ? c.keys.map((_, i) => i) : c.keys.map((_, i) => i).sort((a, b) => c.keys[a].p[0] - c.keys[b].p[0]);
  const ck = order.map((i) => c.keys[i]);
  const times = orderTimes(ck.map((k) => k.p[0]), same ? c0.keys.map((k) => k.p[0]) : null, opts);
  const allowed = TRACK_CONTINUITY[t.type];
  let changed = !same;
  const keys = ck.map((k, i) => {
    const old = same ? t.keys[i] : null, o = same ? c0.keys[i] : null;
    if (old && times[i] === old.time && sameKey(k, o)) return old;
    changed = true;
    const time = times[i], value = shape ? i : real(k.p[1], o?.p[1], old?.value);
    const continuity = allowed.includes(k.continuity) ? k.continuity : TRACK_SMOOTH[t.type];
    const kept = colour ? { color: t.keys[i].color } : shape ? { shape: t.keys[i].shape } : null;
    if (t.type === 'bezier') {
      const shift = time - k.p[0], lift = value - k.p[1]; // a snapped, stopped or held key takes its handles along
      const hin = k.in ?? k.p, hout = k.out ?? k.p;
      const hy = (y, was, exact) => (shape ? y + lift : real(y, was, exact));
      return { time, value, in: [hin[0] + shift, hy(hin[1], o?.in?.[1], old?.in?.[1])], out: [hout[0] + shift, hy(hout[1], o?.out?.[1], old?.out?.[1])], continuity, ...kept };
    }
    if (t.type === 'hermite') {
      const same2 = (a, b) => a && b && a[0] === b[0] && a[1] === b[1];
      const s = norm ? norm.half : 1; // a shown slope is the track's divided by the scale
      const slopeIn = old && same2(k.in, o.in) ? old.in : slopeOf(k.in ?? [1, 0], (old?.in ?? 0) / s) * s;
      const slopeOut = old && same2(k.out, o.out) ? old.out : slopeOf(k.out ?? [1, 0], (old?.out ?? 0) / s) * s;
      return { time, value, in: Math.max(-M, Math.min(M, slopeIn)) + 0, out: Math.max(-M, Math.min(M, slopeOut)) + 0, continuity, ...kept };
    }
    return { time, value, continuity, ...kept };
  });
  if (!changed) return t;
  return { ...t, keys: t.type === 'bezier' ? clampHandles(keys) : keys };
}

/**
 * The document with the edited curves of `edited` written back into their tracks. `from` is
 * the projection the edit started from (default: get(doc)); a curve of `from` missing from
 * `edited` removes its track.
 */
export function putTracks(doc, edited, from, opts = {}) {
  const tracksNow = doc.animation.tracks;
  const index = new Map(tracksNow.map((t, i) => [t.id, i]));
  const before = new Map(from.curves.map((c) => [c.id, c]));
  let out = null;
  const seen = new Set();
  for (const c of edited.curves) {
    seen.add(c.id);
    const i = index.get(c.id);
    if (i === undefined) continue;
    const t = tracksNow[i];
    const c0 = before.get(c.id) ?? trackCurve(t);
    if (c === c0) continue;
    const next = c.keys.length ? trackFromCurve(t, c, c0, opts) : null;
    if (next === t) continue;
    out ??= tracksNow.slice();
    out[i] = next;
  }
  for (const c of from.curves) if (!seen.has(c.id) && index.has(c.id)) { out ??= tracksNow.slice(); out[index.get(c.id)] = null; }
  if (!out) return doc;
  return { ...doc, animation: { ...doc.animation, tracks: out.filter(Boolean) } };
}

/**
 * A docView for the Editor: `ids(doc)` says which tracks are shown, `options()` gives
 * { snap, fps } at the time of the edit, `label(track)` names the curves, `norm(track)` (optional)
 * normalizes them (null: as they are).
 */
export function createDocView({ ids, options = () => ({}), label, norm } = {}) {
  const get = (doc) => projectTracks(doc, ids(doc), { label, norm });
  return {
    get,
    put: (doc, edited) => putTracks(doc, edited, get(doc), { fps: doc.animation.fps, ...options() }),
  };
}
