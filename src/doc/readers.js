// The primitive readers and checks every part of restore() shares (restore.js for the curves,
// readstyle.js, readreference.js, scene.js for the scene and animation), and the LIMITS they check.
// Conventions (docs/format.md is the full description, docs/schema.json the schema):
//   - Only own properties are read, and only known ones are copied, so a `__proto__` key made
//     own by JSON.parse never reaches an output object.
//   - Only an absent field (undefined) gets its default; null or a wrong type is an error.
//   - Errors are DocumentError; the message starts with the path of the bad value, e.g.
//     `curves[2].keys[5].p[0]: expected a finite number`. Inner readers throw with a path
//     relative to their value and each level prefixes its own part (see `within`), so paths
//     cost nothing on the success path.

import { LIMITS } from '../limits.js';

export { LIMITS };

export class DocumentError extends Error {
  /**
   * kind: 'not-ours' | 'newer' | 'invalid' | 'syntax'; path: '' for the document as a whole.
   * @param {string} reason
   * @param {{ path?: string, kind?: string, cause?: unknown }} [options]
   */
  constructor(reason, { path = '', kind = 'invalid', cause } = {}) {
    super(path ? `${path}: ${reason}` : reason, cause === undefined ? undefined : { cause });
    this.name = 'DocumentError';
    this.path = path;
    this.kind = kind;
    this.reason = reason;
  }
}

/** Throws DocumentError at `path` (relative to the value being read; see `within`). */
export function fail(path, reason) {
  throw new DocumentError(reason, { path });
}

function joinPath(prefix, path) {
  if (!path) return prefix;
  return path[0] === '[' ? prefix + path : `${prefix}.${path}`;
}

/** The error to throw for one raised inside the value at `prefix`: same reason, full path. */
export function within(prefix, error) {
  if (!(error instanceof DocumentError)) return error;
  return new DocumentError(error.reason, { path: joinPath(prefix, error.path), kind: error.kind });
}

export const hasOwn = Object.hasOwn;
export const own = (o, k) => (hasOwn(o, k) ? o[k] : undefined);
export const isRecord = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);

export function readName(v, fallback) {
  if (v === undefined) return fallback;
  if (typeof v !== 'string') fail('name', 'expected a string');
  if (v.length > LIMITS.maxNameLength) fail('name', `longer than ${LIMITS.maxNameLength} characters`);
  return v;
}

export function readBoolean(v, path, fallback = false) {
  if (v === undefined) return fallback;
  if (typeof v !== 'boolean') fail(path, 'expected true or false');
  return v;
}

export function readPoint(v, path) {
  if (v === undefined) fail(path, 'missing; expected a point [x, y]');
  if (!Array.isArray(v) || v.length !== 2) fail(path, 'expected a point [x, y] (an array of 2 numbers)');
  return [readCoordinate(v[0], path, 0), readCoordinate(v[1], path, 1)];
}

function readCoordinate(v, path, i) {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${path}[${i}]`, 'expected a finite number');
  if (v > LIMITS.maxMagnitude || v < -LIMITS.maxMagnitude) fail(`${path}[${i}]`, 'magnitude above 1e9');
  return v === 0 ? 0 : v;
}

/** A finite number of magnitude at most 1e9 (-0 made 0). */
export function readNumber(v, path) {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(path, 'expected a finite number');
  if (v > LIMITS.maxMagnitude || v < -LIMITS.maxMagnitude) fail(path, 'magnitude above 1e9');
  return v === 0 ? 0 : v;
}

/** A value quoted for a message, cut to a readable length (an id can be a megabyte long). */
export function quote(v) {
  const s = typeof v === 'string' ? JSON.stringify(v.length > 60 ? v.slice(0, 60) : v) : String(v);
  return typeof v === 'string' && v.length > 60 ? `${s.slice(0, -1)}…" (${v.length} characters)` : s;
}

export function list(values) {
  return values.map((v) => JSON.stringify(v)).join(', ');
}

/**
 * The ids of a list of records (curves, nodes, tracks), the one rule of id assignment: explicit
 * ids are checked first (a non-empty string within the length limit, no duplicate), then every
 * missing one gets `${prefix}${n}`, the least n not taken, so a generated id never takes an
 * explicit one. Each id is read once (a getter could answer differently a second time).
 * `noun` names the records in the duplicate message ("duplicate node id"), '' for curves.
 */
export function readIds(items, path, prefix, noun = '') {
  const n = items.length;
  const ids = new Set(), given = new Array(n);
  for (let i = 0; i < n; i++) {
    const item = items[i];
    if (!isRecord(item)) fail(`${path}[${i}]`, 'expected an object');
    const id = given[i] = own(item, 'id');
    if (id === undefined) continue;
    if (typeof id !== 'string' || id.length === 0) fail(`${path}[${i}].id`, 'expected a non-empty string');
    if (id.length > LIMITS.maxIdLength) fail(`${path}[${i}].id`, `longer than ${LIMITS.maxIdLength} characters`);
    if (ids.has(id)) fail(`${path}[${i}].id`, `duplicate ${noun ? `${noun} ` : ''}id ${quote(id)}`);
    ids.add(id);
  }
  const out = new Array(n);
  let next = 1;
  for (let i = 0; i < n; i++) {
    let id = given[i];
    if (id === undefined) {
      while (ids.has(`${prefix}${next}`)) next++;
      ids.add(id = `${prefix}${next}`);
    }
    out[i] = id;
  }
  return out;
}
