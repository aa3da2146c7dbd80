// Keys of the colour channels as pure commands (docs/format.md, "Animated paint"). A colour key
// holds its colour and has its place as its value (0, 1, 2, ...), as a shape key does
// (shapekeys.js renumbers such tracks after every edit), so the track's timing eases the mix
// between consecutive colours. setKey (tracks.js) sends a colour channel here.
import { LIMITS } from '../limits.js';
import { renumberShapeKeys } from './shapekeys.js';
import { clampHandles } from './handles.js';

const SAME_TIME = 1e-9;
const COLOUR = /^#(?:[0-9a-f]{6}|[0-9a-f]{8})$/i;

/** "#rrggbb" or "#rrggbbaa" lower-cased; "#rgb" and "#rgba" widened; RangeError otherwise. */
export function keyColour(v, channel = 'colour') {
  if (typeof v === 'string' && /^#(?:[0-9a-f]{3,4})$/i.test(v)) v = `#${[...v.slice(1)].map((x) => x + x).join('')}`;
  if (typeof v !== 'string' || !COLOUR.test(v)) throw new RangeError(`${channel}: expected a colour "#rrggbb" or "#rrggbbaa", got ${JSON.stringify(v)?.slice(0, 40)}`);
  const c = v.toLowerCase();
  return c.length === 9 && c.endsWith('ff') ? c.slice(0, 7) : c;
}

function plainKey(type, time, value, color) {
  if (type === 'bezier') return { time, value, in: [time, value], out: [time, value], continuity: 'C1', color };
  if (type === 'hermite') return { time, value, in: 0, out: 0, continuity: 'C1', color };
  if (type === 'catmull-rom') return { time, value, continuity: 'C1', color };
  if (type === 'bspline') return { time, value, continuity: 'C2', color };
  return { time, value, continuity: 'C0', color };
}

/**
 * Key colour `color` of node `nodeId`'s `channel` (fill.color or stroke.color) at `time`: the key
 * there (within 1e-9 s) gets the colour, else a key is inserted in time order, later keys
 * renumbered. A new track is of `type` (default "linear": colours blend evenly, as After Effects'
 * colour keys do until eased). `tracks` are the document's { trackOf, newTrackId, put, add }.
 */
export function setColourKey(doc, nodeId, channel, time, color, { type = 'linear' } = {}, tracks) {
  const c = keyColour(color, channel);
  const track = tracks.trackOf(doc, nodeId, channel);
  if (!track) {
    if (doc.animation.tracks.length + 1 > LIMITS.maxTracks) throw new RangeError(`this would make ${doc.animation.tracks.length + 1} tracks; an animation holds at most ${LIMITS.maxTracks.toLocaleString('en')}`);
    return tracks.add(doc, { id: tracks.newTrackId(doc), node: nodeId, channel, type, extrapolate: 'hold', keys: [plainKey(type, time, 0, c)] });
  }
  const at = track.keys.findIndex((k) => Math.abs(k.time - time) <= SAME_TIME);
  const keys = track.keys.slice();
  if (at >= 0) {
    if (keys[at].color === c) return doc;
    keys[at] = { ...keys[at], color: c };
    return tracks.put(doc, track.id, { ...track, keys });
  }
  if (keys.length + 1 > LIMITS.maxKeys) throw new RangeError(`a track holds at most ${LIMITS.maxKeys.toLocaleString('en')} keys`);
  const i = keys.filter((k) => k.time < time).length;
  const key = plainKey(track.type, time, i, c);
  // A new Bezier key eases in and out: flat handles a third of the way to its neighbours.
  if (track.type === 'bezier') {
    const prev = keys[i - 1], next = keys[i];
    key.in = prev ? [time - (time - prev.time) / 3, i] : [time, i];
    key.out = next ? [time + (next.time - time) / 3, i] : [time, i];
  }
  keys.splice(i, 0, key);
  const next = renumberShapeKeys({ ...track, keys });
  return tracks.put(doc, track.id, track.type === 'bezier' ? { ...next, keys: clampHandles(next.keys) } : next);
}
