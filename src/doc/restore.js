// The one gate into the document: every load, paste and import goes through restore(). It checks
// `format` and `version`, runs the migration chain up to VERSION, then rebuilds every known field
// from scratch (defaults filled, colours lower-cased, -0 made 0) and drops unknown fields.
// Conventions (docs/format.md is the full description, docs/schema.json the schema):
//   - Only own properties are read, and only known ones are copied, so a `__proto__` key made
//     own by JSON.parse never reaches an output object.
//   - Only an absent field (undefined) gets its default; null or a wrong type is an error.
//   - Errors are DocumentError; the message starts with the path of the bad value, e.g.
//     `curves[2].keys[5].p[0]: expected a finite number`. Inner readers throw with a path
//     relative to their value and each level prefixes its own part (see `within`), so paths
//     cost nothing on the success path.
//   - scene and animation (nodes and tracks, version 2) are read by scene.js, which shares these
//     helpers; the two modules import each other, so neither may use the other's exports while
//     it is being evaluated (only inside functions).

export const FORMAT = 'spline-studio';
import { readSceneAndAnimation } from './scene.js';

export const VERSION = 2;

export const LIMITS = Object.freeze({
  maxInputBytes: 64 * 1024 * 1024, // UTF-8 bytes of a string input
  maxCurves: 10_000,
  maxKeys: 200_000, // per curve and per track
  maxNodes: 10_000,
  maxTracks: 70_000, // at most one per (node, channel): 7 channels of every node
  maxSceneSize: 16_384, // scene.width and scene.height, integers from 1
  maxMagnitude: 1e9, // of every coordinate, handle and rate
  maxIdLength: 64,
  maxNameLength: 200,
  maxWidth: 1000,
  maxDuration: 3600, // seconds; also the largest magnitude of a key time
  minFps: 1,
  maxFps: 240,
  maxDashes: 64, // entries of style.dash
  maxReferenceChars: 3 * 1024 * 1024, // the reference image's data URL
});

/** Allowed key continuities per curve type; the key order is the order of curve types. */
export const CONTINUITY = Object.freeze({
  hermite: Object.freeze(['C0', 'G1', 'C1']),
  bezier: Object.freeze(['C0', 'G1', 'C1']),
  bspline: Object.freeze(['C0', 'C2']),
  'catmull-rom': Object.freeze(['C0', 'C1']),
});
export const DEFAULT_CONTINUITY = Object.freeze({ hermite: 'C1', bezier: 'C1', bspline: 'C2', 'catmull-rom': 'C1' });
export const CURVE_TYPES = Object.freeze(Object.keys(CONTINUITY));
export const DEFAULT_TYPE = 'bezier';
export const DEFAULT_STYLE = Object.freeze({ stroke: '#1f2937', fill: 'none', width: 2 });
/**
 * Optional paint fields of a style and their defaults. restore() keeps a field only when it
 * differs from its default, so documents that never use them are unchanged (and SVG-like: an
 * absent field means the default). Caps and joins default to round, as the editor always drew.
 */
export const STYLE_DEFAULTS = Object.freeze({ opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: 'round', linejoin: 'round', dash: Object.freeze([]), dashOffset: 0 });
export const LINECAPS = Object.freeze(['butt', 'round', 'square']);
export const LINEJOINS = Object.freeze(['miter', 'round', 'bevel']);
export const DEFAULT_REFERENCE = Object.freeze({ x: 0, y: 0, opacity: 0.5, locked: false, hidden: false });
export const DEFAULT_ANIMATION = Object.freeze({ duration: 5, fps: 30, loop: true });

/**
 * Upgrades, keyed by the version they read: MIGRATIONS[n](doc) returns the document as version
 * n + 1. A migration sees raw, untrusted input (only `format` and `version` are checked): it must
 * not mutate it, and must build new objects from known fields rather than copy unknown keys.
 * Its output is validated as the current version afterwards.
 */
export const MIGRATIONS = Object.freeze({ 1: fromVersion1 });

/**
 * Version 1 reserved scene.nodes and animation.tracks as plain JSON with no defined meaning:
 * they become empty lists. duration and fps keep their meaning (checked as version 2); a scene or
 * animation that is not an object is passed on, so it is still an error.
 */
function fromVersion1(raw) {
  const scene = own(raw, 'scene'), animation = own(raw, 'animation');
  return {
    format: FORMAT,
    version: 2,
    curves: own(raw, 'curves'),
    scene: isRecord(scene) ? { nodes: [] } : scene,
    animation: isRecord(animation) ? { duration: own(animation, 'duration'), fps: own(animation, 'fps'), tracks: [] } : animation,
  };
}

export class DocumentError extends Error {
  /** kind: 'not-ours' | 'newer' | 'invalid' | 'syntax'; path: '' for the document as a whole. */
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

/**
 * Parses (if given a string), checks format and version, migrates and rebuilds the document.
 * Returns a new document sharing nothing with the input; throws DocumentError.
 */
export function restore(input) {
  try {
    return read(input);
  } catch (error) {
    // A getter or proxy trap that throws, a structure too deep for the stack: still a DocumentError.
    if (error instanceof DocumentError) throw error;
    throw new DocumentError(`could not be read (${String(error?.message ?? error).slice(0, 200)})`, { cause: error });
  }
}

function read(input) {
  const raw = typeof input === 'string' ? parse(input) : input;
  if (!isRecord(raw) || own(raw, 'format') !== FORMAT) {
    throw new DocumentError('not a Spline Studio document', { kind: 'not-ours' });
  }
  const version = own(raw, 'version');
  if (version === undefined) fail('version', 'missing; expected an integer version number');
  if (!Number.isInteger(version)) fail('version', 'expected an integer version number');
  if (version > VERSION) {
    throw new DocumentError(`made by a newer version of Spline Studio (version ${version}); this app reads up to version ${VERSION}`, { kind: 'newer' });
  }
  if (version < 1) fail('version', `expected 1 or more, got ${version}`);
  return readDocument(migrate(raw));
}

/** Runs the migration chain from doc.version up to `target`. Exported for tests of the chain. */
export function migrate(doc, table = MIGRATIONS, target = VERSION) {
  let out = doc;
  for (let v = own(doc, 'version'); v < target; v++) {
    const step = hasOwn(table, v) ? table[v] : undefined;
    if (typeof step !== 'function') fail('version', `no migration from version ${v} to ${v + 1}`);
    out = step(out);
    if (!isRecord(out) || own(out, 'version') !== v + 1) {
      throw new Error(`migration from version ${v} must return a document of version ${v + 1}`);
    }
  }
  return out;
}

function parse(text) {
  if (text.length > LIMITS.maxInputBytes || utf8Length(text) > LIMITS.maxInputBytes) {
    fail('', `input larger than ${LIMITS.maxInputBytes / 1024 / 1024} MiB`);
  }
  try {
    return JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  } catch (error) {
    throw new DocumentError(`not valid JSON: ${error.message}`, { kind: 'syntax', cause: error });
  }
}

/** UTF-8 length, computed only when the UTF-16 length alone cannot decide the limit. */
function utf8Length(text) {
  if (text.length * 3 <= LIMITS.maxInputBytes) return text.length;
  let bytes = text.length;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    // A surrogate pair is 2 units and 4 bytes: +1 per unit. Other units above 0x7f: +1 or +2.
    if (c >= 0x800 && (c < 0xd800 || c > 0xdfff)) bytes += 2;
    else if (c >= 0x80) bytes += 1;
  }
  return bytes;
}

function readDocument(raw) {
  const curves = readCurves(own(raw, 'curves'));
  const curveIds = new Set();
  for (const c of curves) curveIds.add(c.id);
  const { scene, animation } = readSceneAndAnimation(own(raw, 'scene'), own(raw, 'animation'), curveIds);
  const doc = { format: FORMAT, version: VERSION, curves, scene, animation };
  const reference = own(raw, 'reference');
  if (reference !== undefined && reference !== null) doc.reference = readReference(reference);
  return doc;
}

const DATA_IMAGE = /^data:image\/(?:png|jpeg|gif|webp);base64,[A-Za-z0-9+/]*={0,2}$/;

/**
 * The reference image traced over (an editor aid: drawn under the curves, never exported):
 * { src: a base64 data URL of a PNG, JPEG, GIF or WebP image, x, y (top-left), width, height
 * (document units, > 0), opacity 0..1, locked, hidden }. Absent or null: no image.
 */
function readReference(r) {
  try {
    if (!isRecord(r)) fail('', 'expected an object or null');
    const src = own(r, 'src');
    if (typeof src !== 'string') fail('src', 'expected a data URL string (data:image/...;base64,...)');
    if (src.length > LIMITS.maxReferenceChars) fail('src', `image of ${(src.length / 1048576).toFixed(1)} MiB as a data URL, more than the limit of ${LIMITS.maxReferenceChars / 1048576} MiB`);
    if (!DATA_IMAGE.test(src)) fail('src', 'expected a base64 data URL of a PNG, JPEG, GIF or WebP image');
    const num = (k, fallback) => (own(r, k) === undefined ? fallback : readNumber(own(r, k), k));
    const size = (k) => {
      const v = own(r, k);
      if (v === undefined) fail(k, 'missing; expected a positive number');
      const n = readNumber(v, k);
      if (!(n > 0)) fail(k, 'expected a positive number');
      return n;
    };
    const opacity = num('opacity', DEFAULT_REFERENCE.opacity);
    if (opacity < 0 || opacity > 1) fail('opacity', 'expected a number from 0 to 1');
    return {
      src,
      x: num('x', DEFAULT_REFERENCE.x),
      y: num('y', DEFAULT_REFERENCE.y),
      width: size('width'),
      height: size('height'),
      opacity,
      locked: readBoolean(own(r, 'locked'), 'locked'),
      hidden: readBoolean(own(r, 'hidden'), 'hidden'),
    };
  } catch (error) {
    throw within('reference', error);
  }
}

function readCurves(list) {
  if (list === undefined) return [];
  if (!Array.isArray(list)) fail('curves', 'expected an array');
  const n = list.length;
  if (n > LIMITS.maxCurves) fail('curves', `${n} curves, more than the limit of ${LIMITS.maxCurves}`);
  // Ids first: a missing id is generated only once every explicit id is known.
  // Each id is read once (a getter could answer differently a second time).
  const ids = new Set(), given = new Array(n);
  for (let i = 0; i < n; i++) {
    const c = list[i];
    if (!isRecord(c)) fail(`curves[${i}]`, 'expected an object');
    const id = given[i] = own(c, 'id');
    if (id === undefined) continue;
    if (typeof id !== 'string' || id.length === 0) fail(`curves[${i}].id`, 'expected a non-empty string');
    if (id.length > LIMITS.maxIdLength) fail(`curves[${i}].id`, `longer than ${LIMITS.maxIdLength} characters`);
    if (ids.has(id)) fail(`curves[${i}].id`, `duplicate id ${quote(id)}`);
    ids.add(id);
  }
  const out = new Array(n);
  let next = 1;
  for (let i = 0; i < n; i++) {
    let id = given[i];
    if (id === undefined) {
      while (ids.has(`c${next}`)) next++;
      ids.add(id = `c${next}`);
    }
    try {
      out[i] = readCurve(list[i], id, i);
    } catch (error) {
      throw within(`curves[${i}]`, error);
    }
  }
  return out;
}

function readCurve(c, id, index) {
  let type = own(c, 'type');
  if (type === undefined) type = DEFAULT_TYPE;
  else if (typeof type !== 'string' || !hasOwn(CONTINUITY, type)) fail('type', `expected one of ${list(CURVE_TYPES)}`);
  return {
    id,
    name: readName(own(c, 'name'), `Curve ${index + 1}`),
    type,
    closed: readBoolean(own(c, 'closed'), 'closed'),
    hidden: readBoolean(own(c, 'hidden'), 'hidden'),
    keys: readKeys(own(c, 'keys'), type),
    style: readStyle(own(c, 'style')),
  };
}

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

function readKeys(keys, type) {
  if (keys === undefined) fail('keys', 'missing; expected an array of at least 1 key');
  if (!Array.isArray(keys)) fail('keys', 'expected an array of at least 1 key');
  const n = keys.length;
  if (n === 0) fail('keys', 'expected at least 1 key');
  if (n > LIMITS.maxKeys) fail('keys', `${n} keys, more than the limit of ${LIMITS.maxKeys}`);
  const allowed = CONTINUITY[type], fallback = DEFAULT_CONTINUITY[type];
  const handles = type === 'bezier' ? 1 : type === 'hermite' ? 2 : 0;
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    try {
      out[i] = readKey(keys[i], type, handles, allowed, fallback);
    } catch (error) {
      throw within(`keys[${i}]`, error);
    }
  }
  return out;
}

/** handles: 0 none (bspline, catmull-rom), 1 absolute positions (bezier), 2 rates (hermite). */
function readKey(k, type, handles, allowed, fallback) {
  if (!isRecord(k)) fail('', 'expected an object');
  const p = readPoint(own(k, 'p'), 'p');
  let continuity = own(k, 'continuity');
  if (continuity === undefined) continuity = fallback;
  else if (!allowed.includes(continuity)) fail('continuity', `expected one of ${list(allowed)} for a ${type} curve`);
  if (handles === 0) return { p, continuity };
  const a = own(k, 'in'), b = own(k, 'out');
  return {
    p,
    in: a !== undefined ? readPoint(a, 'in') : handles === 1 ? [p[0], p[1]] : [0, 0],
    out: b !== undefined ? readPoint(b, 'out') : handles === 1 ? [p[0], p[1]] : [0, 0],
    continuity,
  };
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

const HEX_COLOUR = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i;

function readStyle(s) {
  if (s === undefined) return { ...DEFAULT_STYLE };
  try {
    if (!isRecord(s)) fail('', 'expected an object');
    const width = own(s, 'width');
    if (width !== undefined && (typeof width !== 'number' || !Number.isFinite(width))) fail('width', 'expected a finite number');
    if (width !== undefined && (width < 0 || width > LIMITS.maxWidth)) fail('width', `expected a number from 0 to ${LIMITS.maxWidth}`);
    const out = {
      stroke: readColour(own(s, 'stroke'), 'stroke'),
      fill: readColour(own(s, 'fill'), 'fill'),
      width: width === undefined ? DEFAULT_STYLE.width : width === 0 ? 0 : width,
    };
    readPaint(s, out);
    return out;
  } catch (error) {
    throw within('style', error);
  }
}

/** The optional paint fields (STYLE_DEFAULTS) into `out`, each only when not its default. */
function readPaint(s, out) {
  for (const k of ['opacity', 'fillOpacity', 'strokeOpacity']) {
    const v = own(s, k);
    if (v === undefined) continue;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > 1) fail(k, 'expected a number from 0 to 1');
    if (v !== 1) out[k] = v === 0 ? 0 : v;
  }
  const cap = own(s, 'linecap');
  if (cap !== undefined && !LINECAPS.includes(cap)) fail('linecap', `expected one of ${list(LINECAPS)}`);
  if (cap !== undefined && cap !== STYLE_DEFAULTS.linecap) out.linecap = cap;
  const join = own(s, 'linejoin');
  if (join !== undefined && !LINEJOINS.includes(join)) fail('linejoin', `expected one of ${list(LINEJOINS)}`);
  if (join !== undefined && join !== STYLE_DEFAULTS.linejoin) out.linejoin = join;
  const dash = own(s, 'dash');
  if (dash !== undefined) {
    if (!Array.isArray(dash)) fail('dash', 'expected an array of dash and gap lengths');
    if (dash.length > LIMITS.maxDashes) fail('dash', `${dash.length} entries, more than the limit of ${LIMITS.maxDashes}`);
    const d = new Array(dash.length);
    let sum = 0;
    for (let i = 0; i < dash.length; i++) {
      const v = dash[i];
      if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > LIMITS.maxMagnitude) fail(`dash[${i}]`, 'expected a length from 0 to 1e9');
      sum += d[i] = v === 0 ? 0 : v;
    }
    // As in SVG: an all-zero list draws solid; an odd list is repeated to make it even.
    if (sum > 0) out.dash = d.length % 2 ? d.concat(d) : d;
  }
  const offset = own(s, 'dashOffset');
  if (offset !== undefined) {
    const v = readNumber(offset, 'dashOffset');
    if (out.dash && v !== 0) out.dashOffset = v;
  }
}

function readColour(v, field) {
  return v === undefined ? DEFAULT_STYLE[field] : readColourValue(v, field);
}

/** "none" or a hex colour, lower-cased. */
export function readColourValue(v, path) {
  if (v === 'none' || (typeof v === 'string' && HEX_COLOUR.test(v))) return v.toLowerCase();
  fail(path, 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)');
}

/** A value quoted for a message, cut to a readable length (an id can be a megabyte long). */
export function quote(v) {
  const s = typeof v === 'string' ? JSON.stringify(v.length > 60 ? v.slice(0, 60) : v) : String(v);
  return typeof v === 'string' && v.length > 60 ? `${s.slice(0, -1)}…" (${v.length} characters)` : s;
}

export function list(values) {
  return values.map((v) => JSON.stringify(v)).join(', ');
}
