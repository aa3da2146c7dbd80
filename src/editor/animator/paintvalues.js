// The values of a node's paint channels for the studio (docs/format.md, "Animated paint"): with a
// track, the track's value at the time (anim/paints.js: colours mixed in OKLab or sRGB); without
// one, the value the node's first own curve has (every own curve is painted alike once the
// channel is animated, as After Effects' group Fill and Stroke paint every path of the group).
// Writing a channel that is not animated stores the value in every own curve's style, so
// editing the field never animates by surprise (Auto-key or the key button does).
import { trackFor } from '../../anim/index.js';
import { paintValueAt } from '../../anim/paints.js';
import { setPaint } from '../../doc/style.js';
import { PAINT_FIELD, isColourChannel } from '../../doc/paintchannels.js';
import { keyColour } from '../../doc/paintkeys.js';
import { LIMITS } from '../../limits.js';

function checkWidth(v) {
  if (typeof v !== 'number' || !(v >= 0 && v <= LIMITS.maxWidth)) throw new RangeError(`a stroke width is a number from 0 to ${LIMITS.maxWidth}`);
  return v === 0 ? 0 : v;
}

export { PAINT_CHANNELS, PAINT_FIELD, isColourChannel } from '../../doc/paintchannels.js';

const REST = { fill: 'none', stroke: 'none', width: 2, fillOpacity: 1, strokeOpacity: 1, dashOffset: 0 };

/** The node's own curves (its shape's, in order). */
export function ownCurves(doc, nodeId) {
  const node = doc.scene.nodes.find((n) => n.id === nodeId);
  if (!node) return [];
  const byId = new Map(doc.curves.map((c) => [c.id, c]));
  return node.shape.curves.map((id) => byId.get(id)).filter(Boolean);
}

/** A paint channel's value at `time`: a colour ("#rrggbb[aa]" or "none") or a number; null without curves and track. */
export function paintChannelValue(doc, nodeId, channel, time) {
  const track = trackFor(doc, nodeId, channel);
  if (track && track.keys.length) return paintValueAt(track, time);
  const c = ownCurves(doc, nodeId)[0], field = PAINT_FIELD[channel];
  if (!c) return null;
  return c.style[field] ?? REST[field];
}

/** Whether `value` is what the channel has now (colours compared as keys hold them). */
export function samePaint(channel, now, value, eps = 1e-12) {
  if (isColourChannel(channel)) {
    try { return now === keyColour(value, channel); } catch { return false; }
  }
  return Math.abs(now - value) <= eps * Math.max(1, Math.abs(value));
}

/**
 * `field` = `value` stored in every own curve's style (a dash offset only where the curve has a
 * dash: it means nothing on a solid stroke). Throws (setPaint's message) on a bad value.
 */
export function storePaint(doc, nodeId, channel, value) {
  const field = PAINT_FIELD[channel];
  let out = doc;
  const curves = ownCurves(doc, nodeId);
  if (!curves.length) throw new RangeError('the node has no curves of its own to paint');
  for (const c of curves) {
    if (field === 'dashOffset' && !c.style.dash) continue;
    // Colours and the width are a style's own fields (readstyle.js), the others its optional paint (style.js).
    if (isColourChannel(channel) || field === 'width') {
      const v = field === 'width' ? checkWidth(value) : keyColour(value, channel);
      out = { ...out, curves: out.curves.map((x) => (x.id === c.id ? { ...x, style: { ...x.style, [field]: v } } : x)) };
    } else out = setPaint(out, c.id, { [field]: value });
  }
  return out;
}
