// Writing a node's channels at the playhead, as a person transforms it (gizmo, numeric fields).
// Pure doc -> doc. A channel without a track stores its value on the node, unless Auto-key is
// on: then it gets a track with a key at the playhead. An animated channel gets a key at the
// playhead with Auto-key on; with it off, the whole track is offset by the change, so moving an
// animated node moves its motion instead of being undone by the next frame (what a person means
// when they drag something that is keyed elsewhere).
import { setKey } from '../../doc/tracks.js';
import { setNodeProps } from '../../doc/nodes.js';
import { trackFor, channelValue } from '../../anim/index.js';

/** The node property behind a channel: [prop, component index or -1]. */
const CHANNEL_PROP = Object.freeze({
  'translate.x': ['translate', 0], 'translate.y': ['translate', 1], rotate: ['rotate', -1],
  'scale.x': ['scale', 0], 'scale.y': ['scale', 1], opacity: ['opacity', -1],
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
 * The document with `values` ({ channel: value }) written for node `nodeId` at `time`.
 * Channels whose value does not change are left alone (no stray keys).
 */
export function writeChannels(doc, nodeId, values, { time, autoKey = false, eps = 1e-12 } = {}) {
  let out = doc;
  const props = {};
  for (const [channel, value] of Object.entries(values)) {
    if (!CHANNEL_PROP[channel] || !Number.isFinite(value)) continue;
    const now = channelValue(doc, nodeId, channel, time);
    const track = trackFor(out, nodeId, channel);
    if (Math.abs(now - value) <= eps * Math.max(1, Math.abs(value)) && !(autoKey && track)) continue;
    if (autoKey) out = setKey(out, nodeId, channel, time, value);
    else if (track) out = offsetTrack(out, track.id, value - now);
    else {
      const [prop, i] = CHANNEL_PROP[channel];
      if (i < 0) props[prop] = value;
      else {
        const node = out.scene.nodes.find((n) => n.id === nodeId);
        const base = props[prop] ?? node[prop].slice();
        base[i] = value;
        props[prop] = base;
      }
    }
  }
  if (Object.keys(props).length) out = setNodeProps(out, nodeId, props);
  return out;
}

/** Keys for every transform channel of the node at `time` (K): its values there, as they are. */
export function keyAll(doc, nodeId, time, channels = ['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y']) {
  let out = doc;
  const list = [...channels];
  if (trackFor(doc, nodeId, 'opacity') && !list.includes('opacity')) list.push('opacity');
  for (const ch of list) out = setKey(out, nodeId, ch, time, channelValue(doc, nodeId, ch, time));
  return out;
}
