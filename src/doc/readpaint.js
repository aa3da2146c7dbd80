// Reading the tracks of the animated paint channels (docs/format.md, "Animated paint"). A colour
// track (fill.color, stroke.color) is an ordinary track whose keys hold colours: key j has value
// j (its place, as a shape key's) and `color` "#rrggbb" or "#rrggbbaa"; between keys j and j + 1
// the track's value v runs from j to j + 1 and the colour is the mix of the two at v - j, in
// OKLab unless the track says `interpolation: "srgb"` (src/anim/oklab.js). So one timing curve
// eases the whole colour, as After Effects eases a colour property, and the graph shows it. The
// number channels' key values are checked against their ranges. Conventions of readers.js.
// (The player's own file leaves this module to its parts file: scripts/build.js.)
import { LIMITS, fail, within, own, isRecord } from './readers.js';
import { COLOUR_SPACES } from './paintchannels.js';

const COLOUR_KEY = /^#(?:[0-9a-f]{6}|[0-9a-f]{8})$/i;

/** A colour key's colour, lower-cased; `path` names it in the error. */
export function readKeyColour(v, path) {
  if (typeof v === 'string' && COLOUR_KEY.test(v)) return v.toLowerCase();
  fail(path, v === undefined ? 'missing; expected a colour "#rrggbb" or "#rrggbbaa"' : `expected a colour "#rrggbb" or "#rrggbbaa", got ${JSON.stringify(v)?.slice(0, 40)}`);
}

/** Raw colour keys with an absent `value` made the key's place (the only value it may have). */
export const withPlaces = (keys) => (Array.isArray(keys) ? keys.map((k, j) => (isRecord(k) && own(k, 'value') === undefined ? { ...k, value: j } : k)) : keys);

/**
 * The paint of `track` (read by scene.js from `raw`) checked and completed: colour tracks get
 * each key's `color` and their `interpolation` (kept only when "srgb"); number channels' values
 * are checked. Returns the track.
 */
export function readPaintTrack(track, raw) {
  const ch = track.channel;
  if (ch === 'fill.color' || ch === 'stroke.color') {
    const rawKeys = own(raw, 'keys');
    track.keys = track.keys.map((k, j) => {
      try {
        if (k.value !== j) fail('value', `expected ${j}: a colour key's value is its place among the track's keys (0, 1, 2, …)`);
        return { ...k, color: readKeyColour(own(rawKeys[j], 'color'), 'color') };
      } catch (error) {
        throw within(`keys[${j}]`, error);
      }
    });
    const space = own(raw, 'interpolation');
    if (space !== undefined && !COLOUR_SPACES.includes(space)) fail('interpolation', 'expected "oklab" or "srgb"');
    if (space === 'srgb') track.interpolation = 'srgb';
    return track;
  }
  const [lo, hi, what] = ch === 'stroke.width' ? [0, LIMITS.maxWidth, `a width from 0 to ${LIMITS.maxWidth}`]
    : ch === 'dash.offset' ? [-LIMITS.maxMagnitude, LIMITS.maxMagnitude, 'an offset of magnitude at most 1e9']
      : [0, 1, 'an opacity from 0 to 1'];
  track.keys.forEach((k, i) => { if (!(k.value >= lo && k.value <= hi)) fail(`keys[${i}].value`, `expected ${what} for ${ch}, got ${k.value}`); });
  return track;
}
