// Reading trim paths (docs/format.md, "Trim paths"): a node's stored trim and the values of its
// trim.* tracks. Start and end are fractions 0..1 of the arc length; offset is any finite number
// (it wraps: 1 is a whole turn, as Lottie's 360 degrees). Conventions of readers.js. The commands
// are doc/trim.js (which says how the mode's words relate to After Effects' and Lottie's); the
// meaning is src/splines/trim.js.
import { fail, own, isRecord, readNumber } from './readers.js';

export const TRIM_MODES = Object.freeze(['individually', 'simultaneously']);
export const TRIM_CHANNELS = Object.freeze(['trim.start', 'trim.end', 'trim.offset']);
export const DEFAULT_TRIM = Object.freeze({ start: 0, end: 1, offset: 0, mode: 'individually' });
/** Channel -> its field in node.trim. */
export const TRIM_FIELD = Object.freeze({ 'trim.start': 'start', 'trim.end': 'end', 'trim.offset': 'offset' });

/** A trim channel's key value or stored value: start and end 0..1, offset any finite number. */
export function readTrimValue(v, path, channel) {
  const x = readNumber(v, path);
  if (channel !== 'trim.offset' && !(x >= 0 && x <= 1)) fail(path, `expected a fraction from 0 to 1 of the path's length for ${channel}, got ${x}`);
  return x === 0 ? 0 : x;
}

/** node.trim from its raw value (undefined when absent). */
export function readTrim(t) {
  if (t === undefined) return undefined;
  if (!isRecord(t)) fail('trim', 'expected an object { start, end, offset, mode }');
  const out = {};
  for (const [channel, field] of Object.entries(TRIM_FIELD)) {
    const v = own(t, field);
    out[field] = v === undefined ? DEFAULT_TRIM[field] : readTrimValue(v, `trim.${field}`, channel);
  }
  const mode = own(t, 'mode');
  if (mode !== undefined && !TRIM_MODES.includes(mode)) fail('trim.mode', `expected "individually" or "simultaneously", got ${JSON.stringify(mode)}`);
  out.mode = mode ?? DEFAULT_TRIM.mode;
  return out;
}
