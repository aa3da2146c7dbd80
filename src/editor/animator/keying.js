// Writing a node's channels at the playhead, as a person transforms it (gizmo, numeric fields,
// arrows), and keying them (K). Pure doc -> doc.
// The rule is After Effects' once a property's stopwatch is on: an animated channel (one with a
// track) gets a key at the playhead, whether or not a key was there and whether or not Auto-key
// is on, so an edit never moves keys elsewhere without a word. Auto-key decides only for channels
// not yet animated: on, the change makes their track with a key at the playhead; off, it is
// stored on the node. Offsetting a whole track (every key by the same amount) is an explicit
// choice (`offset`: the gizmo with Ctrl or ⌘ held), and the caller says so.
// Only channels whose value changes are written (no stray keys, no flat tracks).
import { setKey, SAME_TIME } from '../../doc/tracks.js';
import { setNodeProps } from '../../doc/nodes.js';
import { setTrim, TRIM_FIELD } from '../../doc/trim.js';
import { trackFor, channelValue } from '../../anim/index.js';
import { PAINT_CHANNELS, PAINT_FIELD, paintChannelValue, samePaint, storePaint } from './paintvalues.js';

/** The node property behind a channel: [prop, component index or -1]. */
const CHANNEL_PROP = Object.freeze({
  'translate.x': ['translate', 0], 'translate.y': ['translate', 1], rotate: ['rotate', -1],
  'scale.x': ['scale', 0], 'scale.y': ['scale', 1], opacity: ['opacity', -1],
  // Trim paths: stored in node.trim (doc/trim.js setTrim).
  'trim.start': ['trim', 'start'], 'trim.end': ['trim', 'end'], 'trim.offset': ['trim', 'offset'],
});

/** Each channel's rest value: what a node made by Make node has. */
export const REST = Object.freeze({ 'translate.x': 0, 'translate.y': 0, rotate: 0, 'scale.x': 1, 'scale.y': 1, opacity: 1 });
/** The trim channels' rest values (the whole path): keyed by K only when animated or away from them. */
export const TRIM_REST = Object.freeze({ 'trim.start': 0, 'trim.end': 1, 'trim.offset': 0 });

/** The channels' names in messages. */
export const CHANNEL_NAMES = Object.freeze({
  'translate.x': 'Position x', 'translate.y': 'Position y', rotate: 'Rotation', 'scale.x': 'Scale x', 'scale.y': 'Scale y', opacity: 'Opacity', path: 'Path',
  'trim.start': 'Trim start', 'trim.end': 'Trim end', 'trim.offset': 'Trim offset',
  'fill.color': 'Fill colour', 'stroke.color': 'Stroke colour', 'stroke.width': 'Stroke width',
  'fill.opacity': 'Fill opacity', 'stroke.opacity': 'Stroke opacity', 'dash.offset': 'Dash offset',
});

/** Add dv to every value of a track (handles travel with their keys). */
export function offsetTrack(doc, trackId, dv) {
  if (!dv) return doc;
  const tracks = doc.animation.tracks.map((t) => (t.id !== trackId ? t : {
    ...t,
    keys: t.keys.map((k) => ({
      ...k,
      value: k.value + dv,
      ...(Array.isArray(k.in) ? { in: [k.in[0], k.in[1] + dv] } : {}),
      ...(Array.isArray(k.out) ? { out: [k.out[0], k.out[1] + dv] } : {}),
    })),
  }));
  return { ...doc, animation: { ...doc.animation, tracks } };
}

/**
 * `values` ({ channel: value }) written for node `nodeId` at `time`: { doc, keyed, added, offset,
 * stored }, each a list of channels: keyed at the playhead, of which `added` got a key where an
 * animated track had none (an edit away from its keys), offset as whole tracks, stored on the node.
 */
export function writeChannelsPlan(doc, nodeId, values, { time, autoKey = false, offset = false, eps = 1e-12 } = {}) {
  let out = doc;
  const props = {}, trim = {}, keyed = [], added = [], offsetList = [], stored = [];
  for (const [channel, value] of Object.entries(values)) {
    // Animated paint (paintvalues.js): keyed as any channel, stored in the node's own curves.
    if (PAINT_FIELD[channel]) {
      const now = paintChannelValue(out, nodeId, channel, time);
      if (now !== null && samePaint(channel, now, value, eps)) continue;
      const track = trackFor(out, nodeId, channel);
      if (track && offset && typeof value === 'number') {
        out = offsetTrack(out, track.id, value - now);
        offsetList.push(channel);
      } else if (track || autoKey) {
        if (track && !track.keys.some((k) => Math.abs(k.time - time) <= SAME_TIME)) added.push(channel);
        out = setKey(out, nodeId, channel, time, value);
        keyed.push(channel);
      } else {
        out = storePaint(out, nodeId, channel, value);
        stored.push(channel);
      }
      continue;
    }
    if (!CHANNEL_PROP[channel] || !Number.isFinite(value)) continue;
    const now = channelValue(doc, nodeId, channel, time);
    if (Math.abs(now - value) <= eps * Math.max(1, Math.abs(value))) continue;
    const track = trackFor(out, nodeId, channel);
    if (track && offset) {
      out = offsetTrack(out, track.id, value - now);
      offsetList.push(channel);
    } else if (track || autoKey) {
      if (track && !track.keys.some((k) => Math.abs(k.time - time) <= SAME_TIME)) added.push(channel);
      out = setKey(out, nodeId, channel, time, value);
      keyed.push(channel);
    } else {
      const [prop, i] = CHANNEL_PROP[channel];
      if (prop === 'trim') trim[TRIM_FIELD[channel]] = value;
      else if (i < 0) props[prop] = value;
      else {
        const node = out.scene.nodes.find((n) => n.id === nodeId);
        const base = props[prop] ?? node[prop].slice();
        base[i] = value;
        props[prop] = base;
      }
      stored.push(channel);
    }
  }
  if (Object.keys(props).length) out = setNodeProps(out, nodeId, props);
  if (Object.keys(trim).length) out = setTrim(out, nodeId, trim);
  return { doc: out, keyed, added, offset: offsetList, stored };
}

/** The document of writeChannelsPlan (channels whose value does not change are left alone). */
export const writeChannels = (doc, nodeId, values, options) => writeChannelsPlan(doc, nodeId, values, options).doc;

/**
 * K: keys at `time` for the node's channels that are animated or differ from their rest value
 * (REST), at their values there, so nothing moves and no flat track is made; `all` (Shift+K):
 * every transform channel and opacity. A node on a path track keys the path's progress, not its
 * translate (the path overrides it). Returns { doc, channels } (channels keyed, in order).
 */
export function keyChannels(doc, nodeId, time, { all = false } = {}) {
  const onPath = !!trackFor(doc, nodeId, 'path');
  const list = Object.keys(REST).filter((ch) => !(onPath && ch.startsWith('translate.')));
  if (onPath) list.push('path');
  const channels = list.filter((ch) => {
    if (trackFor(doc, nodeId, ch)) return true;
    if (ch === 'path') return false;
    return all || Math.abs(channelValue(doc, nodeId, ch, time) - REST[ch]) > 1e-12;
  });
  // Trims (not part of Shift+K's transform): keyed when animated or away from the whole path.
  for (const ch of Object.keys(TRIM_REST)) {
    if (trackFor(doc, nodeId, ch) || Math.abs(channelValue(doc, nodeId, ch, time) - TRIM_REST[ch]) > 1e-12) channels.push(ch);
  }
  // Animated paint: keyed when animated (a curve's own paint at rest is not a node's channel).
  for (const ch of PAINT_CHANNELS) if (trackFor(doc, nodeId, ch)) channels.push(ch);
  let out = doc;
  for (const ch of channels) out = setKey(out, nodeId, ch, time, PAINT_FIELD[ch] ? paintChannelValue(doc, nodeId, ch, time) : channelValue(doc, nodeId, ch, time));
  return { doc: out, channels };
}

/** keyChannels' document with every transform channel keyed (kept for scripts: `keyAll`). */
export const keyAll = (doc, nodeId, time) => keyChannels(doc, nodeId, time, { all: true }).doc;
