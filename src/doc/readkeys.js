// Reading a curve's keys (docs/format.md, "Keys"), for restore() (a curve's own keys) and the
// shape tracks (readshapes.js: every shape key holds keys of its curve's type). Conventions as
// in readers.js: own properties only, absent fields defaulted, errors with relative paths.
import { curveKind } from '../splines/kinds.js';
import { LIMITS, fail, within, own, isRecord, list, readPoint } from './readers.js';

/** A curve's keys, of `type`: 1 to LIMITS.maxKeys of them. `what` names them in messages. */
export function readKeys(keys, type, path = 'keys') {
  if (keys === undefined) fail(path, 'missing; expected an array of at least 1 key');
  if (!Array.isArray(keys)) fail(path, 'expected an array of at least 1 key');
  const n = keys.length;
  if (n === 0) fail(path, 'expected at least 1 key');
  if (n > LIMITS.maxKeys) fail(path, `${n} keys, more than the limit of ${LIMITS.maxKeys}`);
  const kind = curveKind(type);
  const allowed = kind.continuityIds, fallback = kind.smooth, handles = kind.handles;
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    try {
      out[i] = readKey(keys[i], type, handles, allowed, fallback);
    } catch (error) {
      throw within(`${path}[${i}]`, error);
    }
  }
  return out;
}

/** handles: the kind's (null: none; 'points': absolute positions, bezier; 'rates': hermite). */
function readKey(k, type, handles, allowed, fallback) {
  if (!isRecord(k)) fail('', 'expected an object');
  const p = readPoint(own(k, 'p'), 'p');
  let continuity = own(k, 'continuity');
  if (continuity === undefined) continuity = fallback;
  else if (!allowed.includes(continuity)) fail('continuity', `expected one of ${list(allowed)} for a ${type} curve`);
  if (handles === null) return { p, continuity };
  const a = own(k, 'in'), b = own(k, 'out');
  return {
    p,
    in: a !== undefined ? readPoint(a, 'in') : handles === 'points' ? [p[0], p[1]] : [0, 0],
    out: b !== undefined ? readPoint(b, 'out') : handles === 'points' ? [p[0], p[1]] : [0, 0],
    continuity,
  };
}
