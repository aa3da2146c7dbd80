// Reading the shape keys of a shape track (docs/format.md, "Shape tracks"): a track on channel
// "shape" animates a curve's keys as a whole. Each of its keys holds a snapshot of the curve's
// keys, `shape`, and its `value` is its position among the track's keys (0, 1, 2, ...): the
// track is an ordinary track of that value, and at a value v between j and j + 1 the curve is
// the linear blend (1 - (v - j)) shape_j + (v - j) shape_j+1 of every coordinate (see
// src/anim/shapes.js). So a morph eases as any track eases, and the graph shows its timing.
// scene.js reads the track as it reads every track (type, extrapolation, times, handles: it
// passes its readers to readCurveTrack); this module adds what is particular to shape tracks.
// Conventions as in readers.js. (The player's own file leaves this module to its parts file:
// scripts/build.js.)
import { LIMITS, fail, within, own, isRecord, quote } from './readers.js';
import { readKeys } from './readkeys.js';

/** The channels of a curve (a track names its `curve`, not a node): its shape. */
export const CURVE_CHANNELS = Object.freeze(['shape']);

/**
 * A track of a curve's channel: { id, curve, channel, type, extrapolate, ..., keys with shape }.
 * `curveIds` maps the document's curve ids to the curves read; `scene` is scene.js's readers of
 * every track: { readRef, readTiming, readTrackKeys }.
 */
export function readCurveTrack(t, id, curveIds, { readRef, readTiming, readTrackKeys }) {
  const channel = own(t, 'channel');
  if (own(t, 'node') !== undefined) fail('node', `a ${JSON.stringify(channel)} track animates a curve: it names its "curve", not a node`);
  const curve = readRef(own(t, 'curve'), 'curve', curveIds, 'curve', `; a ${channel} track needs the id of the curve it animates`);
  const track = { id, curve, channel, ...readTiming(t) };
  const raw = withShapeValues(own(t, 'keys'));
  track.keys = readShapes(readTrackKeys(raw, track.type), raw, curveIds.get(curve));
  return track;
}

/** The raw keys of a shape track with each absent `value` made its index (the only value it may have). */
export function withShapeValues(keys) {
  if (!Array.isArray(keys)) return keys;
  return keys.map((k, j) => (isRecord(k) && own(k, 'value') === undefined ? { ...k, value: j } : k));
}

/**
 * The shape of every key of a shape track: `read` are the track keys scene.js read from `raw`
 * (same length), `curve` the curve the track animates. Each key's value must be its index and its
 * `shape` as many keys of the curve's type as the curve has. Returns new keys with `shape`.
 */
export function readShapes(read, raw, curve) {
  const n = curve.keys.length;
  // Every shape key holds the curve's keys: their total is bounded as one curve's keys are.
  if (read.length * n > LIMITS.maxKeys) {
    fail('keys', `${read.length} shape keys of ${n} keys each hold ${read.length * n} keys, more than the limit of ${LIMITS.maxKeys}`);
  }
  return read.map((k, j) => {
    try {
      if (k.value !== j) fail('value', `expected ${j}: a shape key's value is its place among the track's keys (0, 1, 2, …)`);
      const shape = own(raw[j], 'shape');
      if (shape === undefined) fail('shape', `missing; expected the ${n} keys of curve ${quote(curve.id)} at this time`);
      if (!Array.isArray(shape)) fail('shape', 'expected an array of keys');
      if (shape.length !== n) {
        fail('shape', `${shape.length} key${shape.length === 1 ? '' : 's'} where curve ${quote(curve.id)} has ${n}: every shape key of a curve has as many keys as the curve, of its type (${curve.type})`);
      }
      return { ...k, shape: readKeys(shape, curve.type, 'shape') };
    } catch (error) {
      throw within(`keys[${j}]`, error);
    }
  });
}
