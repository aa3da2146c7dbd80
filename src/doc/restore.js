// The one gate into the document: every load, paste and import goes through restore(). It checks
// `format` and `version`, runs the migration chain up to VERSION, then rebuilds every known field
// from scratch (defaults filled, colours lower-cased, -0 made 0) and drops unknown fields.
// The conventions every reader follows are in readers.js; this module reads the curves, and
// leaves the style to readstyle.js, the reference image to readreference.js and the scene and
// animation (nodes and tracks, since version 2) to scene.js. The curve types and the continuities
// each allows are the curve kinds of src/splines/kinds.js; a Catmull-Rom curve's parameterization
// is src/splines/parameterization.js's.
import { CURVE_TYPES, CURVE_CONTINUITY, CURVE_SMOOTH, curveKind } from '../splines/kinds.js';
import { PARAMETERIZATIONS, DEFAULT_PARAMETERIZATION } from '../splines/parameterization.js';
import {
  LIMITS, DocumentError, fail, within, hasOwn, own, isRecord, list, readName, readBoolean, readIds,
} from './readers.js';
import { readStyle } from './readstyle.js';
import { readReference } from './readreference.js';
import { readKeys } from './readkeys.js';
import { readSceneAndAnimation, DEFAULT_ANIMATION } from './scene.js';
import { readDocumentName } from './name.js';

// Exports of this module before it was split, kept here so that every importer keeps working.
export {
  LIMITS, DocumentError, fail, within, hasOwn, own, isRecord, quote, list, readName, readBoolean, readPoint, readNumber,
} from './readers.js';
export { DEFAULT_STYLE, STYLE_DEFAULTS, LINECAPS, LINEJOINS, readColourValue } from './readstyle.js';
export { DEFAULT_REFERENCE } from './readreference.js';
export { DEFAULT_ANIMATION };

export const FORMAT = 'spline-studio';
export const VERSION = 3;

/** Allowed key continuities per curve type; the key order is the order of curve types. */
export const CONTINUITY = CURVE_CONTINUITY;
export const DEFAULT_CONTINUITY = CURVE_SMOOTH;
export { CURVE_TYPES };
export const DEFAULT_TYPE = 'bezier';

/**
 * Upgrades, keyed by the version they read: MIGRATIONS[n](doc) returns the document as version
 * n + 1. A migration sees raw, untrusted input (only `format` and `version` are checked): it must
 * not mutate it, and must build new objects from known fields rather than copy unknown keys.
 * Its output is validated as the current version afterwards.
 */
export const MIGRATIONS = Object.freeze({ 1: fromVersion1, 2: fromVersion2 });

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
    // The name means the same in every version (a version 1 document may carry one).
    ...(own(raw, 'name') !== undefined ? { name: own(raw, 'name') } : {}),
    curves: own(raw, 'curves'),
    scene: isRecord(scene) ? { nodes: [] } : scene,
    animation: isRecord(animation) ? { duration: own(animation, 'duration'), fps: own(animation, 'fps'), tracks: [] } : animation,
  };
}

/**
 * Version 3 gave Catmull-Rom and B-spline tracks knots at their key times (smooth in time where
 * version 2 made each segment uniform in its own local time) and added fields that an older app
 * must not drop (a curve's `parameterization`, a track's `timing` and `parameterization`, the
 * continuity "G2"). A version-2 file means what it meant wherever its keys are evenly spaced; a
 * Catmull-Rom or B-spline track with uneven keys now moves smoothly through them instead of
 * hitching (the defect version 3 fixes), and `timing: "uniform"` gives the old motion back. So
 * the migration copies the known top-level fields and changes nothing else.
 */
function fromVersion2(raw) {
  const out = { format: FORMAT, version: 3 };
  for (const k of ['name', 'curves', 'scene', 'animation', 'reference']) {
    const v = own(raw, k);
    if (v !== undefined) out[k] = v;
  }
  return out;
}

/**
 * Parses (if given a string), checks format and version, migrates and rebuilds the document.
 * Returns a new document sharing nothing with the input; throws DocumentError.
 * @param {unknown} input a document object or its JSON text
 * @returns {import('./types.js').SplineDocument}
 */
export function restore(input) {
  try {
    // (readDocument builds the document field by field, so its type is named here.)
    return /** @type {import('./types.js').SplineDocument} */ (read(input));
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
  // Tracks refer to curves by id; a shape track also reads its curve's type and key count.
  const curveIds = new Map();
  for (const c of curves) curveIds.set(c.id, c);
  const { scene, animation } = readSceneAndAnimation(own(raw, 'scene'), own(raw, 'animation'), curveIds);
  const doc = { format: FORMAT, version: VERSION };
  // The document's name (optional): what the title bar shows and exports are named after.
  const name = readDocumentName(own(raw, 'name'));
  if (name !== undefined) doc.name = name;
  Object.assign(doc, { curves, scene, animation });
  const reference = own(raw, 'reference');
  if (reference !== undefined && reference !== null) doc.reference = readReference(reference);
  return doc;
}

function readCurves(list) {
  if (list === undefined) return [];
  if (!Array.isArray(list)) fail('curves', 'expected an array');
  const n = list.length;
  if (n > LIMITS.maxCurves) fail('curves', `${n} curves, more than the limit of ${LIMITS.maxCurves}`);
  // Ids first (readers.js readIds): a missing id is generated only once every explicit id is known.
  const ids = readIds(list, 'curves', 'c');
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    const id = ids[i];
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
  else if (curveKind(type) === null) fail('type', `expected one of ${list(CURVE_TYPES)}`);
  const curve = {
    id,
    name: readName(own(c, 'name'), `Curve ${index + 1}`),
    type,
  };
  // Catmull-Rom only, and kept only when not the default (as optional paint is), so documents that
  // never choose one read back unchanged; on other types it has no meaning and is dropped.
  if (type === 'catmull-rom') {
    const p = own(c, 'parameterization');
    if (p !== undefined && !PARAMETERIZATIONS.includes(p)) fail('parameterization', `expected one of ${list(PARAMETERIZATIONS)}`);
    if (p !== undefined && p !== DEFAULT_PARAMETERIZATION) curve.parameterization = p;
  }
  return Object.assign(curve, {
    closed: readBoolean(own(c, 'closed'), 'closed'),
    hidden: readBoolean(own(c, 'hidden'), 'hidden'),
    keys: readKeys(own(c, 'keys'), type),
    style: readStyle(own(c, 'style')),
  });
}
