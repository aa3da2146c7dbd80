/*! Spline Studio player 0.1.0 MIT, sources 8978379b28c21021 */
// src/splines/kinds.js
var C0 = { id: "C0", label: "Corner (C0)", short: "Corner" };
var G1 = { id: "G1", label: "Aligned (G1)", short: "Aligned" };
var C1 = { id: "C1", label: "Matching derivatives (C1)", short: "Matching derivatives" };
var G2 = { id: "G2", label: "Curvature (G2)", short: "Curvature" };
var C1_SMOOTH = { id: "C1", label: "Smooth (C1)", short: "Smooth" };
var C2_SMOOTH = { id: "C2", label: "Smooth (C2)", short: "Smooth" };
function kind(spec) {
  const continuities = Object.freeze(spec.continuities.map((c) => Object.freeze({ ...c })));
  if (!continuities.some((c) => c.id === spec.smooth)) throw new Error(`kind ${spec.type}: default ${spec.smooth} is not allowed`);
  return Object.freeze({
    degree: 3,
    interpolating: true,
    handles: null,
    editedAs: spec.type,
    ...spec,
    continuities,
    continuityIds: Object.freeze(continuities.map((c) => c.id))
  });
}
var HERMITE = kind({ type: "hermite", label: "Hermite", basis: "hermite", handles: "rates", continuities: [C0, G1, C1], smooth: "C1" });
var BEZIER = kind({ type: "bezier", label: "Bezier", basis: "bezier", handles: "points", continuities: [C0, G1, C1, G2], smooth: "C1" });
var BEZIER_TRACK = kind({ type: "bezier", label: "Bezier", basis: "bezier", handles: "points", continuities: [C0, G1, C1], smooth: "C1" });
var BSPLINE = kind({ type: "bspline", label: "B-spline", basis: "bspline", interpolating: false, continuities: [C0, C2_SMOOTH], smooth: "C2" });
var CATMULL_ROM = kind({ type: "catmull-rom", label: "Catmull-Rom", basis: "catmullRom", continuities: [C0, C1_SMOOTH], smooth: "C1" });
var LINEAR = kind({ type: "linear", label: "Linear", basis: null, degree: 1, continuities: [C0], smooth: "C0", editedAs: "catmull-rom" });
var STEP = kind({ type: "step", label: "Step", basis: null, degree: 0, continuities: [C0], smooth: "C0", editedAs: "catmull-rom" });
var CURVE_KINDS = Object.freeze([HERMITE, BEZIER, BSPLINE, CATMULL_ROM]);
var TRACK_KINDS = Object.freeze([HERMITE, BEZIER_TRACK, CATMULL_ROM, BSPLINE, LINEAR, STEP]);
var curveKinds = new Map(CURVE_KINDS.map((k) => [k.type, k]));
var trackKinds = new Map(TRACK_KINDS.map((k) => [k.type, k]));
var curveKind = (type) => curveKinds.get(type) ?? null;
var CURVE_TYPES = Object.freeze(CURVE_KINDS.map((k) => k.type));
var TRACK_TYPES = Object.freeze(TRACK_KINDS.map((k) => k.type));
var table = (kinds, value2) => Object.freeze(Object.fromEntries(kinds.map((k) => [k.type, value2(k)])));
var CURVE_CONTINUITY = table(CURVE_KINDS, (k) => k.continuityIds);
var TRACK_CONTINUITY = table(TRACK_KINDS, (k) => k.continuityIds);
var CURVE_SMOOTH = table(CURVE_KINDS, (k) => k.smooth);
var TRACK_SMOOTH = table(TRACK_KINDS, (k) => k.smooth);
var TRACK_TYPE_OPTIONS = Object.freeze(TRACK_KINDS.map((k) => Object.freeze([k.type, k.label])));

// src/splines/parameterization.js
var PARAMETERIZATIONS = Object.freeze(["uniform", "centripetal", "chordal"]);
var DEFAULT_PARAMETERIZATION = "uniform";
var ALPHA = Object.freeze({ uniform: 0, centripetal: 0.5, chordal: 1 });
var PARAMETERIZATION_LABELS = Object.freeze({ uniform: "Uniform", centripetal: "Centripetal", chordal: "Chordal" });
var TINY = 1e-12;
var alphaOf = (name) => Object.hasOwn(ALPHA, name ?? "") ? ALPHA[name] : 0;
function interval(p, q, alpha) {
  if (alpha === 0) return 1;
  let s = 0;
  for (let k = 0; k < p.length; k++) {
    const d2 = q[k] - p[k];
    s += d2 * d2;
  }
  const d = alpha === 1 ? Math.sqrt(s) : alpha === 0.5 ? Math.sqrt(Math.sqrt(s)) : Math.pow(s, alpha / 2);
  return d > TINY ? d : TINY;
}
function intervals(P0, P1, P2, P3, alpha, startCorner = false, endCorner = false) {
  const d1 = interval(P1, P2, alpha);
  return [startCorner ? d1 : interval(P0, P1, alpha), d1, endCorner ? d1 : interval(P2, P3, alpha)];
}
function tangents(P0, P1, P2, P3, [d0, d1, d2]) {
  const a = d1 / d0, b = d1 / (d0 + d1), c = d1 / (d1 + d2), e = d1 / d2;
  const m1 = new Array(P1.length), m2 = new Array(P1.length);
  for (let k = 0; k < P1.length; k++) {
    const chord = P2[k] - P1[k];
    m1[k] = (P1[k] - P0[k]) * a - (P2[k] - P0[k]) * b + chord;
    m2[k] = chord - (P3[k] - P1[k]) * c + (P3[k] - P2[k]) * e;
  }
  return [m1, m2];
}

// src/limits.js
var LIMITS = Object.freeze({
  maxInputBytes: 64 * 1024 * 1024,
  // UTF-8 bytes of a string input
  maxCurves: 1e4,
  maxKeys: 2e5,
  // per curve and per track
  maxNodes: 1e4,
  maxTracks: 7e4,
  // at most one per (node, channel): 7 channels of every node
  maxSceneSize: 16384,
  // scene.width and scene.height, integers from 1
  maxMagnitude: 1e9,
  // of every coordinate, handle and rate
  maxIdLength: 64,
  maxNameLength: 200,
  maxWidth: 1e3,
  maxDuration: 3600,
  // seconds; also the largest magnitude of a key time
  minFps: 1,
  maxFps: 240,
  maxDashes: 64,
  // entries of style.dash
  maxReferenceChars: 3 * 1024 * 1024
  // the reference image's data URL
});

// src/doc/readers.js
var DocumentError = class extends Error {
  /**
   * kind: 'not-ours' | 'newer' | 'invalid' | 'syntax'; path: '' for the document as a whole.
   * @param {string} reason
   * @param {{ path?: string, kind?: string, cause?: unknown }} [options]
   */
  constructor(reason, { path = "", kind: kind2 = "invalid", cause } = {}) {
    super(path ? `${path}: ${reason}` : reason, cause === void 0 ? void 0 : { cause });
    this.name = "DocumentError";
    this.path = path;
    this.kind = kind2;
    this.reason = reason;
  }
};
function fail(path, reason) {
  throw new DocumentError(reason, { path });
}
function joinPath(prefix, path) {
  if (!path) return prefix;
  return path[0] === "[" ? prefix + path : `${prefix}.${path}`;
}
function within(prefix, error) {
  if (!(error instanceof DocumentError)) return error;
  return new DocumentError(error.reason, { path: joinPath(prefix, error.path), kind: error.kind });
}
var hasOwn = Object.hasOwn;
var own = (o, k) => hasOwn(o, k) ? o[k] : void 0;
var isRecord = (v) => typeof v === "object" && v !== null && !Array.isArray(v);
function readName(v, fallback) {
  if (v === void 0) return fallback;
  if (typeof v !== "string") fail("name", "expected a string");
  if (v.length > LIMITS.maxNameLength) fail("name", `longer than ${LIMITS.maxNameLength} characters`);
  return v;
}
function readBoolean(v, path, fallback = false) {
  if (v === void 0) return fallback;
  if (typeof v !== "boolean") fail(path, "expected true or false");
  return v;
}
function readPoint(v, path) {
  if (v === void 0) fail(path, "missing; expected a point [x, y]");
  if (!Array.isArray(v) || v.length !== 2) fail(path, "expected a point [x, y] (an array of 2 numbers)");
  return [readCoordinate(v[0], path, 0), readCoordinate(v[1], path, 1)];
}
function readCoordinate(v, path, i) {
  if (typeof v !== "number" || !Number.isFinite(v)) fail(`${path}[${i}]`, "expected a finite number");
  if (v > LIMITS.maxMagnitude || v < -LIMITS.maxMagnitude) fail(`${path}[${i}]`, "magnitude above 1e9");
  return v === 0 ? 0 : v;
}
function readNumber(v, path) {
  if (typeof v !== "number" || !Number.isFinite(v)) fail(path, "expected a finite number");
  if (v > LIMITS.maxMagnitude || v < -LIMITS.maxMagnitude) fail(path, "magnitude above 1e9");
  return v === 0 ? 0 : v;
}
function quote(v) {
  const s = typeof v === "string" ? JSON.stringify(v.length > 60 ? v.slice(0, 60) : v) : String(v);
  return typeof v === "string" && v.length > 60 ? `${s.slice(0, -1)}…" (${v.length} characters)` : s;
}
function list(values) {
  return values.map((v) => JSON.stringify(v)).join(", ");
}
function readIds(items, path, prefix, noun = "") {
  const n = items.length;
  const ids = /* @__PURE__ */ new Set(), given = new Array(n);
  for (let i = 0; i < n; i++) {
    const item = items[i];
    if (!isRecord(item)) fail(`${path}[${i}]`, "expected an object");
    const id = given[i] = own(item, "id");
    if (id === void 0) continue;
    if (typeof id !== "string" || id.length === 0) fail(`${path}[${i}].id`, "expected a non-empty string");
    if (id.length > LIMITS.maxIdLength) fail(`${path}[${i}].id`, `longer than ${LIMITS.maxIdLength} characters`);
    if (ids.has(id)) fail(`${path}[${i}].id`, `duplicate ${noun ? `${noun} ` : ""}id ${quote(id)}`);
    ids.add(id);
  }
  const out = new Array(n);
  let next = 1;
  for (let i = 0; i < n; i++) {
    let id = given[i];
    if (id === void 0) {
      while (ids.has(`${prefix}${next}`)) next++;
      ids.add(id = `${prefix}${next}`);
    }
    out[i] = id;
  }
  return out;
}

// src/doc/readstyle.js
var DEFAULT_STYLE = Object.freeze({ stroke: "#1f2937", fill: "none", width: 2 });
var STYLE_DEFAULTS = Object.freeze({ opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: "round", linejoin: "round", dash: Object.freeze([]), dashOffset: 0 });
var LINECAPS = Object.freeze(["butt", "round", "square"]);
var LINEJOINS = Object.freeze(["miter", "round", "bevel"]);
var HEX_COLOUR = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i;
function readStyle(s) {
  if (s === void 0) return { ...DEFAULT_STYLE };
  try {
    if (!isRecord(s)) fail("", "expected an object");
    const width = own(s, "width");
    if (width !== void 0 && (typeof width !== "number" || !Number.isFinite(width))) fail("width", "expected a finite number");
    if (width !== void 0 && (width < 0 || width > LIMITS.maxWidth)) fail("width", `expected a number from 0 to ${LIMITS.maxWidth}`);
    const out = {
      stroke: readColour(own(s, "stroke"), "stroke"),
      fill: readColour(own(s, "fill"), "fill"),
      width: width === void 0 ? DEFAULT_STYLE.width : width === 0 ? 0 : width
    };
    readPaint(s, out);
    return out;
  } catch (error) {
    throw within("style", error);
  }
}
function readPaint(s, out) {
  for (const k of ["opacity", "fillOpacity", "strokeOpacity"]) {
    const v = own(s, k);
    if (v === void 0) continue;
    if (typeof v !== "number" || !Number.isFinite(v) || v < 0 || v > 1) fail(k, "expected a number from 0 to 1");
    if (v !== 1) out[k] = v === 0 ? 0 : v;
  }
  const cap = own(s, "linecap");
  if (cap !== void 0 && !LINECAPS.includes(cap)) fail("linecap", `expected one of ${list(LINECAPS)}`);
  if (cap !== void 0 && cap !== STYLE_DEFAULTS.linecap) out.linecap = cap;
  const join = own(s, "linejoin");
  if (join !== void 0 && !LINEJOINS.includes(join)) fail("linejoin", `expected one of ${list(LINEJOINS)}`);
  if (join !== void 0 && join !== STYLE_DEFAULTS.linejoin) out.linejoin = join;
  const dash = own(s, "dash");
  if (dash !== void 0) {
    if (!Array.isArray(dash)) fail("dash", "expected an array of dash and gap lengths");
    if (dash.length > LIMITS.maxDashes) fail("dash", `${dash.length} entries, more than the limit of ${LIMITS.maxDashes}`);
    const d = new Array(dash.length);
    let sum = 0;
    for (let i = 0; i < dash.length; i++) {
      const v = dash[i];
      if (typeof v !== "number" || !Number.isFinite(v) || v < 0 || v > LIMITS.maxMagnitude) fail(`dash[${i}]`, "expected a length from 0 to 1e9");
      sum += d[i] = v === 0 ? 0 : v;
    }
    if (sum > 0) out.dash = d.length % 2 ? d.concat(d) : d;
  }
  const offset = own(s, "dashOffset");
  if (offset !== void 0) {
    const v = readNumber(offset, "dashOffset");
    if (out.dash && v !== 0) out.dashOffset = v;
  }
}
function readColour(v, field) {
  return v === void 0 ? DEFAULT_STYLE[field] : readColourValue(v, field);
}
function readColourValue(v, path) {
  if (v === "none" || typeof v === "string" && HEX_COLOUR.test(v)) return v.toLowerCase();
  fail(path, 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)');
}

// src/doc/readreference.js
var DEFAULT_REFERENCE = Object.freeze({ x: 0, y: 0, opacity: 0.5, locked: false, hidden: false });
var readReference = () => void 0;

// src/doc/readkeys.js
function readKeys(keys, type, path = "keys") {
  if (keys === void 0) fail(path, "missing; expected an array of at least 1 key");
  if (!Array.isArray(keys)) fail(path, "expected an array of at least 1 key");
  const n = keys.length;
  if (n === 0) fail(path, "expected at least 1 key");
  if (n > LIMITS.maxKeys) fail(path, `${n} keys, more than the limit of ${LIMITS.maxKeys}`);
  const kind2 = curveKind(type);
  const allowed = kind2.continuityIds, fallback = kind2.smooth, handles = kind2.handles;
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
function readKey(k, type, handles, allowed, fallback) {
  if (!isRecord(k)) fail("", "expected an object");
  const p = readPoint(own(k, "p"), "p");
  let continuity = own(k, "continuity");
  if (continuity === void 0) continuity = fallback;
  else if (!allowed.includes(continuity)) fail("continuity", `expected one of ${list(allowed)} for a ${type} curve`);
  if (handles === null) return { p, continuity };
  const a = own(k, "in"), b = own(k, "out");
  return {
    p,
    in: a !== void 0 ? readPoint(a, "in") : handles === "points" ? [p[0], p[1]] : [0, 0],
    out: b !== void 0 ? readPoint(b, "out") : handles === "points" ? [p[0], p[1]] : [0, 0],
    continuity
  };
}

// parts:player-parts-call
var call = (name) => (...args) => {
  const parts = globalThis.SplinePlayerParts;
  if (!parts) throw new DocumentError("needs spline-player-parts.min.js", { kind: "parts" });
  try {
    return parts[name](...args);
  } catch (e) {
    throw e?.name === "DocumentError" ? new DocumentError(e.reason, { path: e.path, kind: e.kind }) : e;
  }
};

// src/doc/readshapes.js
var readCurveTrack = call("readCurveTrack");
var CURVE_CHANNELS = ["shape"];

// src/doc/readtrim.js
var TRIM_MODES = Object.freeze(["individually", "simultaneously"]);
var TRIM_CHANNELS = Object.freeze(["trim.start", "trim.end", "trim.offset"]);
var DEFAULT_TRIM = Object.freeze({ start: 0, end: 1, offset: 0, mode: "individually" });
var TRIM_FIELD = Object.freeze({ "trim.start": "start", "trim.end": "end", "trim.offset": "offset" });
function readTrimValue(v, path, channel) {
  const x = readNumber(v, path);
  if (channel !== "trim.offset" && !(x >= 0 && x <= 1)) fail(path, `expected a fraction from 0 to 1 of the path's length for ${channel}, got ${x}`);
  return x === 0 ? 0 : x;
}
function readTrim(t) {
  if (t === void 0) return void 0;
  if (!isRecord(t)) fail("trim", "expected an object { start, end, offset, mode }");
  const out = {};
  for (const [channel, field] of Object.entries(TRIM_FIELD)) {
    const v = own(t, field);
    out[field] = v === void 0 ? DEFAULT_TRIM[field] : readTrimValue(v, `trim.${field}`, channel);
  }
  const mode = own(t, "mode");
  if (mode !== void 0 && !TRIM_MODES.includes(mode)) fail("trim.mode", `expected "individually" or "simultaneously", got ${JSON.stringify(mode)}`);
  out.mode = mode ?? DEFAULT_TRIM.mode;
  return out;
}

// src/doc/paintchannels.js
var COLOUR_CHANNELS = Object.freeze(["fill.color", "stroke.color"]);
var PAINT_NUMBER_CHANNELS = Object.freeze(["stroke.width", "fill.opacity", "stroke.opacity", "dash.offset"]);
var PAINT_CHANNELS = Object.freeze([...COLOUR_CHANNELS, ...PAINT_NUMBER_CHANNELS]);
var PAINT_FIELD = Object.freeze({
  "fill.color": "fill",
  "stroke.color": "stroke",
  "stroke.width": "width",
  "fill.opacity": "fillOpacity",
  "stroke.opacity": "strokeOpacity",
  "dash.offset": "dashOffset"
});
var COLOUR_SPACES = Object.freeze(["oklab", "srgb"]);

// src/doc/readpaint.js
var readPaintTrack = call("readPaintTrack");
var withPlaces = call("withPlaces");

// src/doc/scene.js
var CHANNELS = Object.freeze(["translate.x", "translate.y", "rotate", "scale.x", "scale.y", "opacity", "path", ...TRIM_CHANNELS, ...PAINT_CHANNELS]);
var DEFAULT_TRACK_CONTINUITY = TRACK_SMOOTH;
var DEFAULT_ANIMATION = Object.freeze({ duration: 5, fps: 30, loop: true });
var DEFAULT_TRACK_TYPE = "bezier";
var EXTRAPOLATIONS = Object.freeze(["hold", "loop", "pingpong"]);
var TIMINGS = Object.freeze(["time", "uniform"]);
var TIMED_TYPES = Object.freeze(["catmull-rom", "bspline"]);
var PARAMETERIZED_TYPES = Object.freeze(["catmull-rom"]);
var FILL_RULES = Object.freeze(["nonzero", "evenodd"]);
var DEFAULT_SCENE = Object.freeze({ width: 1280, height: 720, background: "#ffffff" });
function readSceneAndAnimation(rawScene, rawAnimation, curveIds) {
  const scene = section(rawScene, "scene", (s) => readScene(s, curveIds));
  const nodeIds = /* @__PURE__ */ new Set();
  for (const n of scene.nodes) nodeIds.add(n.id);
  const animation = section(rawAnimation, "animation", (a) => readAnimation(a, nodeIds, curveIds));
  return { scene, animation };
}
function section(v, path, read2) {
  try {
    if (v !== void 0 && !isRecord(v)) fail("", "expected an object");
    return read2(v ?? {});
  } catch (error) {
    throw within(path, error);
  }
}
function readScene(s, curveIds) {
  return {
    width: readSize(own(s, "width"), "width", DEFAULT_SCENE.width),
    height: readSize(own(s, "height"), "height", DEFAULT_SCENE.height),
    background: own(s, "background") === void 0 ? DEFAULT_SCENE.background : readColourValue(own(s, "background"), "background"),
    nodes: readNodes(own(s, "nodes"), curveIds)
  };
}
function readSize(v, path, fallback) {
  if (v === void 0) return fallback;
  if (!Number.isInteger(v) || v < 1 || v > LIMITS.maxSceneSize) fail(path, `expected an integer from 1 to ${LIMITS.maxSceneSize}`);
  return v;
}
function readList(v, path, limit, noun) {
  if (v === void 0) return [];
  if (!Array.isArray(v)) fail(path, "expected an array");
  if (v.length > limit) fail(path, `${v.length} ${noun}, more than the limit of ${limit}`);
  return v;
}
function readNodes(v, curveIds) {
  const items = readList(v, "nodes", LIMITS.maxNodes, "nodes");
  const ids = readIds(items, "nodes", "n", "node");
  const known = new Set(ids);
  const owner = /* @__PURE__ */ new Map();
  const nodes = items.map((item, i) => {
    try {
      return readNode(item, ids[i], i, known, curveIds, owner);
    } catch (error) {
      throw within(`nodes[${i}]`, error);
    }
  });
  checkCycles(nodes);
  return nodes;
}
function readNode(n, id, index, known, curveIds, owner) {
  let parent = own(n, "parent");
  if (parent === void 0) parent = null;
  else if (parent !== null) {
    if (typeof parent !== "string") fail("parent", "expected a node id or null");
    if (!known.has(parent)) fail("parent", `unknown node ${quote(parent)}`);
  }
  let opacity = own(n, "opacity");
  if (opacity === void 0) opacity = 1;
  else if (typeof opacity !== "number" || !(opacity >= 0 && opacity <= 1)) fail("opacity", "expected a number from 0 to 1");
  const trim = readTrim(own(n, "trim"));
  return {
    id,
    name: readName(own(n, "name"), `Node ${index + 1}`),
    parent,
    hidden: readBoolean(own(n, "hidden"), "hidden"),
    shape: readShape(own(n, "shape"), id, curveIds, owner),
    pivot: pointOr(own(n, "pivot"), "pivot", 0),
    translate: pointOr(own(n, "translate"), "translate", 0),
    rotate: own(n, "rotate") === void 0 ? 0 : readNumber(own(n, "rotate"), "rotate"),
    scale: pointOr(own(n, "scale"), "scale", 1),
    opacity: opacity === 0 ? 0 : opacity,
    // Trim paths (readtrim.js): kept only when the document has them.
    ...trim ? { trim } : {}
  };
}
var pointOr = (v, path, fill) => v === void 0 ? [fill, fill] : readPoint(v, path);
function readShape(s, nodeId, curveIds, owner) {
  if (s === void 0) return { curves: [], fillRule: null };
  if (!isRecord(s)) fail("shape", "expected an object");
  const list2 = own(s, "curves");
  let curves = [];
  if (list2 !== void 0) {
    if (!Array.isArray(list2)) fail("shape.curves", "expected an array of curve ids");
    curves = new Array(list2.length);
    for (let j = 0; j < list2.length; j++) {
      const id = list2[j];
      const path = `shape.curves[${j}]`;
      if (typeof id !== "string") fail(path, "expected a curve id (a string)");
      if (!curveIds.has(id)) fail(path, `unknown curve ${quote(id)}`);
      const other = owner.get(id);
      if (other === nodeId) fail(path, `curve ${quote(id)} is listed twice`);
      if (other !== void 0) fail(path, `curve ${quote(id)} is already in node ${quote(other)}`);
      owner.set(id, nodeId);
      curves[j] = id;
    }
  }
  let fillRule = own(s, "fillRule");
  if (fillRule === void 0) fillRule = null;
  else if (fillRule !== null && !FILL_RULES.includes(fillRule)) fail("shape.fillRule", 'expected "nonzero", "evenodd" or null');
  return { curves, fillRule };
}
function checkCycles(nodes) {
  const index = new Map(nodes.map((n, i) => [n.id, i]));
  const state = new Uint8Array(nodes.length);
  for (let i = 0; i < nodes.length; i++) {
    const walk = [];
    let j = i;
    while (j !== void 0 && state[j] === 0) {
      state[j] = 1;
      walk.push(j);
      j = nodes[j].parent === null ? void 0 : index.get(nodes[j].parent);
    }
    if (j !== void 0 && state[j] === 1) {
      const cycle = walk.slice(walk.indexOf(j));
      const first = Math.min(...cycle);
      const at = cycle.indexOf(first);
      const names = [...cycle.slice(at), ...cycle.slice(0, at), first].map((k) => quote(nodes[k].id));
      fail(`nodes[${first}].parent`, `parent cycle ${names.join(" -> ")}`);
    }
    for (const k of walk) state[k] = 2;
  }
}
function readAnimation(a, nodeIds, curveIds) {
  return {
    duration: readDuration(own(a, "duration")),
    fps: readFps(own(a, "fps")),
    loop: readBoolean(own(a, "loop"), "loop", DEFAULT_ANIMATION.loop),
    tracks: readTracks(own(a, "tracks"), nodeIds, curveIds)
  };
}
function readDuration(v) {
  if (v === void 0) return DEFAULT_ANIMATION.duration;
  if (typeof v !== "number" || !Number.isFinite(v)) fail("duration", "expected a finite number");
  if (!(v > 0 && v <= LIMITS.maxDuration)) fail("duration", `expected seconds above 0 and at most ${LIMITS.maxDuration}`);
  return v;
}
function readFps(v) {
  if (v === void 0) return DEFAULT_ANIMATION.fps;
  if (!Number.isInteger(v) || v < LIMITS.minFps || v > LIMITS.maxFps) fail("fps", `expected an integer from ${LIMITS.minFps} to ${LIMITS.maxFps}`);
  return v;
}
function readTracks(v, nodeIds, curveIds) {
  const items = readList(v, "tracks", LIMITS.maxTracks, "tracks");
  const ids = readIds(items, "tracks", "t", "track");
  const taken = /* @__PURE__ */ new Map();
  return items.map((item, i) => {
    let track;
    try {
      track = readTrack(item, ids[i], nodeIds, curveIds);
    } catch (error) {
      throw within(`tracks[${i}]`, error);
    }
    const owner = track.node === void 0 ? `curve ${quote(track.curve)}` : `node ${quote(track.node)}`;
    const slot = `${owner}
${track.channel}`;
    const other = taken.get(slot);
    if (other !== void 0) {
      fail(`tracks[${i}].channel`, `${owner} already has a ${JSON.stringify(track.channel)} track (animation.tracks[${other}])`);
    }
    taken.set(slot, i);
    return track;
  });
}
function oneOf(v, path, values, fallback, what = "") {
  if (v === void 0) {
    if (fallback === void 0) fail(path, `missing; expected one of ${list(values)}`);
    return fallback;
  }
  if (typeof v !== "string" || !values.includes(v)) {
    fail(path, values.length === 1 ? `expected ${list(values)}${what}` : `expected one of ${list(values)}${what}`);
  }
  return v;
}
function readTrack(t, id, nodeIds, curveIds) {
  if (CURVE_CHANNELS.includes(own(t, "channel"))) return readCurveTrack(t, id, curveIds, { readRef, readTiming, readTrackKeys });
  const node = readRef(own(t, "node"), "node", nodeIds, "node");
  const channel = oneOf(own(t, "channel"), "channel", [...CHANNELS, ...CURVE_CHANNELS]);
  const track = (
    /** @type {import('./types.js').Track} */
    { id, node, channel, ...readTiming(t) }
  );
  if (channel === "path") {
    track.curve = readRef(own(t, "curve"), "curve", curveIds, "curve", "; a path track needs the id of the curve it follows");
    track.orient = readBoolean(own(t, "orient"), "orient");
    track.offset = pointOr(own(t, "offset"), "offset", 0);
  }
  const colour = COLOUR_CHANNELS.includes(channel);
  track.keys = readTrackKeys(colour ? withPlaces(own(t, "keys")) : own(t, "keys"), track.type);
  if (PAINT_CHANNELS.includes(channel)) readPaintTrack(track, colour ? { ...t, keys: withPlaces(own(t, "keys")) } : t);
  if (TRIM_CHANNELS.includes(channel)) track.keys.forEach((k, i) => readTrimValue(k.value, `keys[${i}].value`, channel));
  return track;
}
function readTiming(t) {
  const type = oneOf(own(t, "type"), "type", TRACK_TYPES, DEFAULT_TRACK_TYPE);
  const out = { type, extrapolate: oneOf(own(t, "extrapolate"), "extrapolate", EXTRAPOLATIONS, "hold") };
  if (TIMED_TYPES.includes(type)) {
    const timing = oneOf(own(t, "timing"), "timing", TIMINGS, "time", ` for a ${type} track`);
    if (timing !== "time") out.timing = timing;
  }
  if (PARAMETERIZED_TYPES.includes(type)) {
    const p = oneOf(own(t, "parameterization"), "parameterization", PARAMETERIZATIONS, DEFAULT_PARAMETERIZATION, ` for a ${type} track`);
    if (p !== DEFAULT_PARAMETERIZATION) out.parameterization = p;
  }
  return out;
}
function readRef(v, path, ids, noun, missing = "") {
  if (v === void 0) fail(path, `missing; expected a ${noun} id${missing}`);
  if (typeof v !== "string") fail(path, `expected a ${noun} id (a string)`);
  if (!ids.has(v)) fail(path, `unknown ${noun} ${quote(v)}`);
  return v;
}
function readTrackKeys(keys, type) {
  if (keys === void 0) fail("keys", "missing; expected an array of at least 1 key");
  if (!Array.isArray(keys)) fail("keys", "expected an array of at least 1 key");
  const n = keys.length;
  if (n === 0) fail("keys", "expected at least 1 key");
  if (n > LIMITS.maxKeys) fail("keys", `${n} keys, more than the limit of ${LIMITS.maxKeys}`);
  const allowed = TRACK_CONTINUITY[type], fallback = DEFAULT_TRACK_CONTINUITY[type];
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    let k;
    try {
      k = readTrackKey(keys[i], type, allowed, fallback);
    } catch (error) {
      throw within(`keys[${i}]`, error);
    }
    if (i > 0 && !(k.time > out[i - 1].time)) {
      const prev = out[i - 1].time;
      fail(`keys[${i}].time`, k.time === prev ? `two keys at time ${prev} (keys must be sorted by strictly increasing time)` : `keys must be sorted by increasing time (${k.time} after ${prev})`);
    }
    out[i] = k;
  }
  if (type === "bezier") checkSpans(out);
  return out;
}
function readTrackKey(k, type, allowed, fallback) {
  if (!isRecord(k)) fail("", "expected an object");
  const time = readTime(own(k, "time"));
  const v = own(k, "value");
  if (v === void 0) fail("value", "missing; expected a finite number");
  const value2 = readNumber(v, "value");
  const continuity = oneOf(own(k, "continuity"), "continuity", allowed, fallback, ` for a ${type} track`);
  if (type === "hermite") {
    const a = own(k, "in"), b = own(k, "out");
    return { time, value: value2, in: a === void 0 ? 0 : readNumber(a, "in"), out: b === void 0 ? 0 : readNumber(b, "out"), continuity };
  }
  if (type === "bezier") {
    const a = own(k, "in"), b = own(k, "out");
    return { time, value: value2, in: a === void 0 ? [time, value2] : readPoint(a, "in"), out: b === void 0 ? [time, value2] : readPoint(b, "out"), continuity };
  }
  return { time, value: value2, continuity };
}
function readTime(v) {
  if (v === void 0) fail("time", "missing; expected a time in seconds");
  if (typeof v !== "number" || !Number.isFinite(v)) fail("time", "expected a finite number");
  if (v > LIMITS.maxDuration || v < -LIMITS.maxDuration) fail("time", `expected a time from -${LIMITS.maxDuration} to ${LIMITS.maxDuration} seconds`);
  return v === 0 ? 0 : v;
}
function checkSpans(keys) {
  const n = keys.length;
  for (let i = 0; i < n; i++) {
    const { time, in: a, out: b } = keys[i];
    if (i > 0 ? !(a[0] >= keys[i - 1].time && a[0] <= time) : !(a[0] <= time)) {
      fail(`keys[${i}].in[0]`, i > 0 ? `handle time ${a[0]} outside its segment: expected ${keys[i - 1].time} to ${time} (the previous key's time to this key's)` : `handle time ${a[0]} after its key: expected at most ${time} (this key's time)`);
    }
    if (i < n - 1 ? !(b[0] >= time && b[0] <= keys[i + 1].time) : !(b[0] >= time)) {
      fail(`keys[${i}].out[0]`, i < n - 1 ? `handle time ${b[0]} outside its segment: expected ${time} to ${keys[i + 1].time} (this key's time to the next key's)` : `handle time ${b[0]} before its key: expected at least ${time} (this key's time)`);
    }
  }
}

// src/doc/name.js
var normalName = (s) => String(s).replace(/[\u0000-\u001f\u007f]+/g, " ").trim();
function readDocumentName(v) {
  if (v === void 0 || v === null) return void 0;
  if (typeof v !== "string") fail("name", "expected a string");
  const s = normalName(v);
  if (s.length > LIMITS.maxNameLength) fail("name", `longer than ${LIMITS.maxNameLength} characters`);
  return s || void 0;
}

// src/doc/restore.js
var FORMAT = "spline-studio";
var VERSION = 3;
var DEFAULT_TYPE = "bezier";
var MIGRATIONS = Object.freeze({ 1: fromVersion1, 2: fromVersion2 });
function fromVersion1(raw) {
  const scene = own(raw, "scene"), animation = own(raw, "animation");
  return {
    format: FORMAT,
    version: 2,
    // The name means the same in every version (a version 1 document may carry one).
    ...own(raw, "name") !== void 0 ? { name: own(raw, "name") } : {},
    curves: own(raw, "curves"),
    scene: isRecord(scene) ? { nodes: [] } : scene,
    animation: isRecord(animation) ? { duration: own(animation, "duration"), fps: own(animation, "fps"), tracks: [] } : animation
  };
}
function fromVersion2(raw) {
  const out = { format: FORMAT, version: 3 };
  for (const k of ["name", "curves", "scene", "animation", "reference"]) {
    const v = own(raw, k);
    if (v !== void 0) out[k] = v;
  }
  return out;
}
function restore(input) {
  try {
    return (
      /** @type {import('./types.js').SplineDocument} */
      read(input)
    );
  } catch (error) {
    if (error instanceof DocumentError) throw error;
    throw new DocumentError(`could not be read (${String(error?.message ?? error).slice(0, 200)})`, { cause: error });
  }
}
function read(input) {
  const raw = typeof input === "string" ? parse(input) : input;
  if (!isRecord(raw) || own(raw, "format") !== FORMAT) {
    throw new DocumentError("not a Spline Studio document", { kind: "not-ours" });
  }
  const version = own(raw, "version");
  if (version === void 0) fail("version", "missing; expected an integer version number");
  if (!Number.isInteger(version)) fail("version", "expected an integer version number");
  if (version > VERSION) {
    throw new DocumentError(`made by a newer version of Spline Studio (version ${version}); this app reads up to version ${VERSION}`, { kind: "newer" });
  }
  if (version < 1) fail("version", `expected 1 or more, got ${version}`);
  return readDocument(migrate(raw));
}
function migrate(doc, table2 = MIGRATIONS, target = VERSION) {
  let out = doc;
  for (let v = own(doc, "version"); v < target; v++) {
    const step = hasOwn(table2, v) ? table2[v] : void 0;
    if (typeof step !== "function") fail("version", `no migration from version ${v} to ${v + 1}`);
    out = step(out);
    if (!isRecord(out) || own(out, "version") !== v + 1) {
      throw new Error(`migration from version ${v} must return a document of version ${v + 1}`);
    }
  }
  return out;
}
function parse(text) {
  if (text.length > LIMITS.maxInputBytes || utf8Length(text) > LIMITS.maxInputBytes) {
    fail("", `input larger than ${LIMITS.maxInputBytes / 1024 / 1024} MiB`);
  }
  try {
    return JSON.parse(text.charCodeAt(0) === 65279 ? text.slice(1) : text);
  } catch (error) {
    throw new DocumentError(`not valid JSON: ${error.message}`, { kind: "syntax", cause: error });
  }
}
function utf8Length(text) {
  if (text.length * 3 <= LIMITS.maxInputBytes) return text.length;
  let bytes = text.length;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c >= 2048 && (c < 55296 || c > 57343)) bytes += 2;
    else if (c >= 128) bytes += 1;
  }
  return bytes;
}
function readDocument(raw) {
  const curves = readCurves(own(raw, "curves"));
  const curveIds = /* @__PURE__ */ new Map();
  for (const c of curves) curveIds.set(c.id, c);
  const { scene, animation } = readSceneAndAnimation(own(raw, "scene"), own(raw, "animation"), curveIds);
  const doc = { format: FORMAT, version: VERSION };
  const name = readDocumentName(own(raw, "name"));
  if (name !== void 0) doc.name = name;
  Object.assign(doc, { curves, scene, animation });
  const reference = own(raw, "reference");
  if (reference !== void 0 && reference !== null) doc.reference = readReference(reference);
  return doc;
}
function readCurves(list2) {
  if (list2 === void 0) return [];
  if (!Array.isArray(list2)) fail("curves", "expected an array");
  const n = list2.length;
  if (n > LIMITS.maxCurves) fail("curves", `${n} curves, more than the limit of ${LIMITS.maxCurves}`);
  const ids = readIds(list2, "curves", "c");
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    const id = ids[i];
    try {
      out[i] = readCurve(list2[i], id, i);
    } catch (error) {
      throw within(`curves[${i}]`, error);
    }
  }
  return out;
}
function readCurve(c, id, index) {
  let type = own(c, "type");
  if (type === void 0) type = DEFAULT_TYPE;
  else if (curveKind(type) === null) fail("type", `expected one of ${list(CURVE_TYPES)}`);
  const curve = {
    id,
    name: readName(own(c, "name"), `Curve ${index + 1}`),
    type
  };
  if (type === "catmull-rom") {
    const p = own(c, "parameterization");
    if (p !== void 0 && !PARAMETERIZATIONS.includes(p)) fail("parameterization", `expected one of ${list(PARAMETERIZATIONS)}`);
    if (p !== void 0 && p !== DEFAULT_PARAMETERIZATION) curve.parameterization = p;
  }
  return Object.assign(curve, {
    closed: readBoolean(own(c, "closed"), "closed"),
    hidden: readBoolean(own(c, "hidden"), "hidden"),
    keys: readKeys(own(c, "keys"), type),
    style: readStyle(own(c, "style"))
  });
}

// src/splines/bases.js
function basis(spec) {
  const kind2 = CURVE_KINDS.find((k) => k.basis === spec.id);
  if (!kind2) throw new Error(`basis ${spec.id}: no curve kind uses it`);
  const n = kind2.degree + 1;
  const matrix = Object.freeze(spec.matrix.slice());
  if (matrix.length !== n * n) throw new Error(`basis ${spec.id}: matrix must have ${n * n} entries`);
  return Object.freeze({
    id: spec.id,
    type: kind2.type,
    label: kind2.label,
    degree: kind2.degree,
    size: n,
    matrix,
    inverse: Object.freeze(invert(matrix, n).map(snap)),
    roles: Object.freeze(spec.roles.slice()),
    interpolating: kind2.interpolating,
    continuity: kind2.smooth,
    keyContinuity: kind2.continuityIds
  });
}
function snap(v) {
  const q = Math.round(v * 720);
  return Math.abs(v * 720 - q) < 1e-7 ? q / 720 : v;
}
function invert(m, n = Math.round(Math.sqrt(m.length))) {
  const a = Array.from({ length: n }, (_, r) => [...m.slice(r * n, r * n + n), ...Array.from({ length: n }, (_2, c) => c === r ? 1 : 0)]);
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(a[r][col]) > Math.abs(a[pivot][col])) pivot = r;
    if (a[pivot][col] === 0) throw new Error("matrix is singular");
    [a[col], a[pivot]] = [a[pivot], a[col]];
    const p = a[col][col];
    for (let c = 0; c < 2 * n; c++) a[col][c] /= p;
    for (let r = 0; r < n; r++) {
      if (r === col || a[r][col] === 0) continue;
      const f = a[r][col];
      for (let c = 0; c < 2 * n; c++) a[r][c] -= f * a[col][c];
    }
  }
  return a.flatMap((row) => row.slice(n));
}
function multiply(x, y, n = Math.round(Math.sqrt(x.length))) {
  const out = new Array(n * n).fill(0);
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += x[r * n + k] * y[k * n + c];
    out[r * n + c] = s;
  }
  return out;
}
var sixth = 1 / 6;
var BASES = Object.freeze({
  hermite: basis({
    id: "hermite",
    matrix: [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0],
    roles: ["P0", "P1", "R0", "R1"]
  }),
  bezier: basis({
    id: "bezier",
    matrix: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0],
    roles: ["A", "B", "C", "D"]
  }),
  bspline: basis({
    id: "bspline",
    matrix: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0].map((v) => v * sixth),
    roles: ["B0", "B1", "B2", "B3"]
  }),
  catmullRom: basis({
    id: "catmullRom",
    matrix: [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0],
    roles: ["A", "B", "C", "D"]
  })
});
var BASIS_OF_TYPE = Object.freeze(Object.fromEntries(CURVE_KINDS.map((k) => [k.type, BASES[k.basis]])));
function changeOfBasis(from, to) {
  if (from.degree !== to.degree) throw new Error("change of basis needs bases of the same degree");
  return multiply(to.inverse, from.matrix, from.size).map(snap);
}
function coefficients(b, g) {
  const n = b.size, m = b.matrix, out = new Array(n).fill(0);
  for (let r = 0; r < n; r++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += m[r * n + k] * g[k];
    out[r] = s;
  }
  return out;
}

// src/splines/derivedcache.js
var BIG = 1e3;
function createDerivedCache(budget = 1e6) {
  const map = /* @__PURE__ */ new WeakMap();
  const big2 = /* @__PURE__ */ new Map();
  let total = 0, clock = 0;
  function drop(key) {
    const r = big2.get(key);
    if (r) {
      big2.delete(key);
      total -= r.size;
    }
    map.delete(key);
  }
  function evict(keep) {
    const order = [...big2].filter(([k]) => k !== keep).sort((a, b) => a[1].used - b[1].used);
    for (const [k] of order) {
      if (total <= budget * 0.75) break;
      drop(k);
    }
  }
  return {
    get(key) {
      const r = map.get(key);
      if (r === void 0) return void 0;
      r.used = ++clock;
      return r.value;
    },
    has: (key) => map.has(key),
    set(key, value2, size = 0) {
      drop(key);
      const r = { value: value2, size, used: ++clock };
      map.set(key, r);
      if (size >= BIG) {
        big2.set(key, r);
        total += size;
        if (total > budget) evict(key);
      }
      return value2;
    },
    delete: drop,
    /** The counted size of the big entries held now. */
    size: () => total
  };
}

// src/anim/tracks.js
var STEP2 = 0;
var LINEAR2 = 1;
var CUBIC = 2;
var BEZIER2 = 3;
var KIND = new Map(TRACK_KINDS.map((k) => [k.type, k.degree === 0 ? STEP2 : k.degree === 1 ? LINEAR2 : k.handles === "points" ? BEZIER2 : CUBIC]));
var cache = createDerivedCache();
var isCorner = (keys, j) => j === 0 || j === keys.length - 1 || keys[j].continuity === "C0";
function trackShape(track) {
  const timing = (track.type === "catmull-rom" || track.type === "bspline") && track.timing === "uniform" ? "uniform" : "time";
  const alpha = track.type === "catmull-rom" ? alphaOf(track.parameterization) : 0;
  return { timing, alpha, key: `${track.type}/${timing}/${alpha}` };
}
function compileKeys(keys, type, shape) {
  const kind2 = KIND.get(type);
  if (kind2 === void 0) throw new Error(`unknown track type "${type}"`);
  const n = keys.length, m = Math.max(0, n - 1);
  const times = new Float64Array(n), values = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    times[j] = keys[j].time;
    values[j] = keys[j].value;
  }
  const width = kind2 === BEZIER2 ? 7 : 4;
  const coef = new Float64Array(width * m), ends = new Float64Array(m);
  const knots = shape.timing === "uniform" ? Float64Array.from({ length: n }, (_, j) => j) : times;
  if (type === "catmull-rom" && m > 0) catmullRomTrack(keys, knots, values, shape.alpha, coef, ends);
  else if (type === "bspline" && m > 0) bsplineTrack(keys, knots, values, coef, ends);
  else {
    for (let i = 0; i < m; i++) {
      const v0 = values[i], v1 = values[i + 1], dt = times[i + 1] - times[i];
      ends[i] = v1;
      if (type === "hermite") {
        coef.set(coefficients(BASES.hermite, [v0, v1, (keys[i].out ?? 0) * dt, (keys[i + 1].in ?? 0) * dt]), 4 * i);
      } else if (type === "bezier") {
        const [x1, y1] = handle(keys[i].out, times[i], v0, dt);
        const [x2, y2] = handle(keys[i + 1].in, times[i + 1], v1, -dt);
        const cx = coefficients(BASES.bezier, [0, x1, x2, 1]), cy = coefficients(BASES.bezier, [v0, y1, y2, v1]);
        coef.set([cx[0], cx[1], cx[2], cy[0], cy[1], cy[2], cy[3]], 7 * i);
      }
    }
  }
  return { type, kind: kind2, shape: shape.key, times, values, coef, ends };
}
function catmullRomTrack(keys, knots, values, alpha, coef, ends) {
  const n = keys.length, slope = new Float64Array(n);
  for (let j = 1; j < n - 1; j++) {
    if (keys[j].continuity === "C0") continue;
    if (alpha === 0) {
      slope[j] = (values[j + 1] - values[j - 1]) / (knots[j + 1] - knots[j - 1]);
      continue;
    }
    const A = [knots[j - 1], values[j - 1]], B = [knots[j], values[j]], C = [knots[j + 1], values[j + 1]];
    const d0 = interval(A, B, alpha), d1 = interval(B, C, alpha);
    const [m1] = tangents(A, B, C, C, [d0, d1, d1]);
    slope[j] = m1[1] / m1[0];
  }
  for (let i = 0; i < n - 1; i++) {
    const v0 = values[i], v1 = values[i + 1], h = knots[i + 1] - knots[i];
    const r0 = isCorner(keys, i) ? (v1 - v0) / 2 : slope[i] * h;
    const r1 = isCorner(keys, i + 1) ? (v1 - v0) / 2 : slope[i + 1] * h;
    const chord = v1 - v0, o = 4 * i;
    coef[o] = r0 + r1 - 2 * chord;
    coef[o + 1] = 3 * chord - 2 * r0 - r1;
    coef[o + 2] = r0;
    coef[o + 3] = v0;
    ends[i] = v1;
  }
}
function bsplineTrack(keys, knots, values, coef, ends) {
  const n = keys.length;
  let s = 0;
  for (let e = 1; e < n; e++) {
    if (!isCorner(keys, e)) continue;
    const D = (k) => k < s ? D(2 * s - 1 - k) : k > e - 1 ? D(2 * e - 1 - k) : knots[k + 1] - knots[k];
    const d = (k) => k < s ? 2 * values[s] - values[s + 1] : k > e ? 2 * values[e] - values[e - 1] : values[k];
    const inner = (i) => {
      const p = D(i - 1), c = D(i), q = D(i + 1), sum = p + c + q;
      return [((c + q) * d(i) + p * d(i + 1)) / sum, (q * d(i) + (p + c) * d(i + 1)) / sum];
    };
    let prev = inner(s - 1);
    for (let i = s; i < e; i++) {
      const [b1, b2] = inner(i), next = inner(i + 1);
      const b0 = i === s ? values[s] : (D(i) * prev[1] + D(i - 1) * b1) / (D(i - 1) + D(i));
      const b3 = i + 1 === e ? values[e] : (D(i + 1) * b2 + D(i) * next[0]) / (D(i) + D(i + 1));
      const o = 4 * i;
      coef[o] = -b0 + 3 * (b1 - b2) + b3;
      coef[o + 1] = 3 * (b0 - 2 * b1 + b2);
      coef[o + 2] = 3 * (b1 - b0);
      coef[o + 3] = b0;
      ends[i] = b3;
      prev = [b1, b2];
    }
    s = e;
  }
}
function handle(h, time, value2, span) {
  if (!Array.isArray(h) || !(span !== 0)) return [span > 0 ? 0 : 1, value2];
  let dx = h[0] - time, dy = h[1] - value2;
  const reach = dx / span;
  if (reach > 1) {
    dx /= reach;
    dy /= reach;
  } else if (!(reach >= 0)) dx = 0;
  const x = dx / Math.abs(span);
  return [span > 0 ? x : 1 + x, value2 + dy];
}
function compiled(track) {
  const keys = track.keys, shape = trackShape(track);
  let c = cache.get(keys);
  if (!c || c.type !== track.type || c.shape !== shape.key) {
    c = compileKeys(keys, track.type, shape);
    cache.set(keys, c, keys.length);
  }
  return c;
}
function extrapolateTime(time, first, last2, mode = "hold") {
  if (time >= first && time <= last2) return time;
  const period = last2 - first;
  if (!(period > 0)) return first;
  if (mode === "loop") {
    const r = (time - first) % period;
    return first + (r < 0 ? r + period : r);
  }
  if (mode === "pingpong") {
    let r = (time - first) % (2 * period);
    if (r < 0) r += 2 * period;
    return first + (r > period ? 2 * period - r : r);
  }
  return time < first ? first : last2;
}
function solveUnit(a, b, c, x) {
  if (!(x > 0)) return 0;
  if (!(x < 1)) return 1;
  let lo = 0, hi = 1, t = x, last2 = Infinity;
  for (let iter = 0; iter < 200; iter++) {
    const f = ((a * t + b) * t + c) * t - x, r = Math.abs(f);
    if (r <= 2e-16) return t;
    if (f < 0) lo = t;
    else hi = t;
    const d = (3 * a * t + 2 * b) * t + c;
    let next = d > 0 ? t - f / d : NaN;
    if (!(next > lo && next < hi) || r > 0.5 * last2) next = 0.5 * (lo + hi);
    last2 = r;
    if (Math.abs(next - t) <= 1e-17 || hi - lo <= 2e-16) return next;
    t = next;
  }
  return t;
}
function evaluate(c, time) {
  const times = c.times, n = times.length;
  if (c.kind === STEP2 && time >= times[n - 1]) return c.values[n - 1];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = lo + hi >> 1;
    if (times[mid] <= time) lo = mid;
    else hi = mid;
  }
  const i = lo, dt = times[i + 1] - times[i];
  let t = dt > 0 ? (time - times[i]) / dt : 1;
  if (!(t > 0)) t = 0;
  else if (t > 1) t = 1;
  switch (c.kind) {
    case STEP2:
      return c.values[i];
    case LINEAR2:
      return (1 - t) * c.values[i] + t * c.values[i + 1];
    case CUBIC: {
      if (t === 1) return c.ends[i];
      const k = c.coef, o = 4 * i;
      return ((k[o] * t + k[o + 1]) * t + k[o + 2]) * t + k[o + 3];
    }
    default: {
      if (t === 1) return c.ends[i];
      const k = c.coef, o = 7 * i;
      const s = solveUnit(k[o], k[o + 1], k[o + 2], t);
      return s === 1 ? c.ends[i] : ((k[o + 3] * s + k[o + 4]) * s + k[o + 5]) * s + k[o + 6];
    }
  }
}
function evaluateAt(c, time, mode) {
  const times = c.times, n = times.length;
  if (n < 2) return n === 1 ? c.values[0] : NaN;
  return evaluate(c, extrapolateTime(time, times[0], times[n - 1], mode));
}

// src/splines/affine.js
var IDENTITY = Object.freeze([1, 0, 0, 1, 0, 0]);
function multiplyAffine(A, B) {
  return [
    A[0] * B[0] + A[2] * B[1],
    A[1] * B[0] + A[3] * B[1],
    A[0] * B[2] + A[2] * B[3],
    A[1] * B[2] + A[3] * B[3],
    A[0] * B[4] + A[2] * B[5] + A[4],
    A[1] * B[4] + A[3] * B[5] + A[5]
  ];
}

// src/anim/matrix.js
var multiply2 = multiplyAffine;
function cosSin(deg) {
  const r = deg % 360;
  if (Number.isInteger(r) && r % 90 === 0) {
    const q = (r / 90 + 4) % 4;
    return q === 0 ? [1, 0] : q === 1 ? [0, 1] : q === 2 ? [-1, 0] : [0, -1];
  }
  const a = r * Math.PI / 180;
  return [Math.cos(a), Math.sin(a)];
}
function compose(translate, rotate, scale, pivot = [0, 0]) {
  const [c, s] = rotate === 0 ? [1, 0] : cosSin(rotate);
  const a = c * scale[0], b = s * scale[0], cc = -s * scale[1] + 0, d = c * scale[1];
  const px = pivot[0], py = pivot[1];
  return [a, b, cc, d, translate[0] + px - (a * px + cc * py), translate[1] + py - (b * px + d * py)];
}

// src/splines/segments.js
var records = createDerivedCache();
var lastCurve = null;
var lastRecord = null;
function derived(curve) {
  if (curve === lastCurve) return lastRecord;
  let r = records.get(curve);
  if (!r) {
    r = { structure: null, compiled: null };
    records.set(curve, r, curve.keys.length);
  }
  lastCurve = curve;
  lastRecord = r;
  return r;
}
function structure(curve) {
  const record = derived(curve);
  let s = record.structure;
  if (s) return s;
  const basis2 = BASIS_OF_TYPE[curve.type];
  if (!basis2) throw new Error(`unknown curve type "${curve.type}"`);
  const keys = curve.keys, n = keys.length, closed = !!curve.closed && n >= 2;
  let refs = null, count;
  if (curve.type === "bspline") {
    const seq = [];
    for (let j = 0; j < n; j++) {
      const corner = keys[j].continuity === "C0" || !closed && (j === 0 || j === n - 1);
      seq.push(j);
      if (corner) seq.push(j, j);
    }
    if (n < 2) count = 0;
    else if (closed) {
      const L = seq.length, start = keys[0].continuity === "C0" ? 0 : -1;
      count = L;
      refs = new Int32Array(4 * count);
      for (let i = 0; i < count; i++) for (let k = 0; k < 4; k++) refs[4 * i + k] = seq[(i + start + k + L) % L];
    } else {
      count = seq.length - 3;
      refs = new Int32Array(4 * count);
      for (let i = 0; i < count; i++) for (let k = 0; k < 4; k++) refs[4 * i + k] = seq[i + k];
    }
  } else {
    count = n < 2 ? 0 : closed ? n : n - 1;
    if (curve.type === "catmull-rom") {
      refs = new Int32Array(4 * count);
      const isEnd = (j) => keys[j].continuity === "C0" || !closed && (j === 0 || j === n - 1);
      for (let i = 0; i < count; i++) {
        const b = i, c = (i + 1) % n;
        refs[4 * i] = isEnd(b) ? b : (b - 1 + n) % n;
        refs[4 * i + 1] = b;
        refs[4 * i + 2] = c;
        refs[4 * i + 3] = isEnd(c) ? c : (c + 1) % n;
      }
    }
  }
  const alpha = curve.type === "catmull-rom" ? alphaOf(curve.parameterization) : 0;
  s = { basis: basis2, count, closed, refs, alpha };
  record.structure = s;
  return s;
}
function segmentIntervals(curve, i) {
  const { refs, alpha } = structure(curve);
  if (!alpha) return null;
  const G = geometry(curve, i);
  return intervals(G[0], G[1], G[2], G[3], alpha, refs[4 * i] === refs[4 * i + 1], refs[4 * i + 3] === refs[4 * i + 2]);
}
function segmentCount(curve) {
  if (curve.type === "bezier" || curve.type === "hermite") {
    const n = curve.keys.length;
    return n < 2 ? 0 : curve.closed ? n : n - 1;
  }
  return structure(curve).count;
}
function geometry(curve, i) {
  const { refs } = structure(curve);
  const keys = curve.keys, n = keys.length;
  if (refs) return [keys[refs[4 * i]].p, keys[refs[4 * i + 1]].p, keys[refs[4 * i + 2]].p, keys[refs[4 * i + 3]].p];
  const a = keys[i], b = keys[(i + 1) % n];
  return curve.type === "bezier" ? [a.p, a.out, b.in, b.p] : [a.p, b.p, a.out, b.in];
}
function compile(curve) {
  const record = derived(curve);
  let c = record.compiled;
  if (c) return c;
  const { basis: basis2, count, alpha, refs } = structure(curve);
  const M = basis2.matrix;
  const coef = new Float64Array(8 * count);
  for (let i = 0; i < count; i++) {
    const G = geometry(curve, i);
    if (alpha) {
      catmullRomInto(coef, 8 * i, G, alpha, refs[4 * i] === refs[4 * i + 1], refs[4 * i + 3] === refs[4 * i + 2]);
      continue;
    }
    for (let r = 0; r < 4; r++) {
      const m0 = M[4 * r], m1 = M[4 * r + 1], m2 = M[4 * r + 2], m3 = M[4 * r + 3];
      coef[8 * i + r] = m0 * G[0][0] + m1 * G[1][0] + m2 * G[2][0] + m3 * G[3][0];
      coef[8 * i + 4 + r] = m0 * G[0][1] + m1 * G[1][1] + m2 * G[2][1] + m3 * G[3][1];
    }
  }
  c = { count, coef, first: curve.keys.length ? curve.keys[0].p : [0, 0] };
  record.compiled = c;
  return c;
}
function catmullRomInto(coef, o, G, alpha, startCorner, endCorner) {
  if (!alpha) {
    const M = BASIS_OF_TYPE["catmull-rom"].matrix;
    for (let r = 0; r < 4; r++) for (let k = 0; k < 2; k++) {
      coef[o + 4 * k + r] = M[4 * r] * G[0][k] + M[4 * r + 1] * G[1][k] + M[4 * r + 2] * G[2][k] + M[4 * r + 3] * G[3][k];
    }
    return;
  }
  const P1 = G[1], P2 = G[2];
  const [m1, m2] = tangents(G[0], P1, P2, G[3], intervals(G[0], P1, P2, G[3], alpha, startCorner, endCorner));
  for (let k = 0; k < 2; k++) {
    const q = o + 4 * k, chord = P2[k] - P1[k];
    coef[q] = m1[k] + m2[k] - 2 * chord;
    coef[q + 1] = 3 * chord - 2 * m1[k] - m2[k];
    coef[q + 2] = m1[k];
    coef[q + 3] = P1[k];
  }
}

// src/splines/measure.js
var lengthTable = call("lengthTable");
var uAtLength = call("uAtLength");

// src/splines/evaluate.js
var last = { curve: null, count: 0, coef: new Float64Array(0), o: 0, t: 0.5 };
function remember(curve) {
  const c = compile(curve);
  if (c.count === 0) {
    last.count = 1;
    last.coef = Float64Array.of(0, 0, 0, c.first[0], 0, 0, 0, c.first[1]);
  } else {
    last.count = c.count;
    last.coef = c.coef;
  }
  last.curve = curve;
}
function seek(curve, u) {
  if (curve !== last.curve) remember(curve);
  const count = last.count;
  let i = 0, t = 0;
  if (u >= 1) {
    i = count - 1;
    t = 1;
  } else if (u > 0) {
    const x = u * count;
    i = Math.floor(x);
    if (i > count - 1) i = count - 1;
    t = x - i;
  }
  last.o = 8 * i;
  last.t = t;
}
function pointAt(curve, u, out) {
  seek(curve, u);
  const coef = last.coef, o = last.o, t = last.t;
  if (out === void 0) out = [0, 0];
  out[0] = ((coef[o] * t + coef[o + 1]) * t + coef[o + 2]) * t + coef[o + 3];
  out[1] = ((coef[o + 4] * t + coef[o + 5]) * t + coef[o + 6]) * t + coef[o + 7];
  return out;
}
function tangentAt(curve, u, out) {
  seek(curve, u);
  const coef = last.coef, o = last.o, t = last.t, count = last.count;
  if (out === void 0) out = [0, 0];
  out[0] = count * ((3 * coef[o] * t + 2 * coef[o + 1]) * t + coef[o + 2]);
  out[1] = count * ((3 * coef[o + 4] * t + 2 * coef[o + 5]) * t + coef[o + 6]);
  return out;
}

// src/anim/shapes.js
var curveAt = (doc, curve, time) => globalThis.SplinePlayerParts?.curveAt(doc, curve, time) ?? curve;

// src/anim/pose.js
var SLOT = Object.freeze(Object.fromEntries(CHANNELS.map((c, i) => [c, i])));
var PATH = SLOT.path;
var TRIM_START = SLOT["trim.start"];
var TRIM_END = SLOT["trim.end"];
var TRIM_OFFSET = SLOT["trim.offset"];
var sceneCache = /* @__PURE__ */ new WeakMap();
var trackCache = /* @__PURE__ */ new WeakMap();
var curveCache = /* @__PURE__ */ new WeakMap();
var bindCache = /* @__PURE__ */ new WeakMap();
var EMPTY = Object.freeze([]);
var ORIGIN = Object.freeze([0, 0]);
function sceneOf(doc) {
  const nodes = doc?.scene?.nodes ?? EMPTY;
  let s = sceneCache.get(nodes);
  if (s) return s;
  const n = nodes.length, byId = /* @__PURE__ */ new Map();
  for (let k = 0; k < n; k++) if (!byId.has(nodes[k].id)) byId.set(nodes[k].id, k);
  const parent = new Int32Array(n).fill(-1);
  for (let k = 0; k < n; k++) {
    const p = nodes[k].parent == null ? void 0 : byId.get(nodes[k].parent);
    if (p !== void 0 && p !== k) parent[k] = p;
  }
  const state = new Uint8Array(n), order = new Int32Array(n), walk = [];
  let count = 0;
  for (let k = 0; k < n; k++) {
    let j = k;
    while (j >= 0 && state[j] === 0) {
      state[j] = 1;
      walk.push(j);
      j = parent[j];
    }
    if (j >= 0 && state[j] === 1) {
      for (let q = walk.length - 1; ; q--) {
        parent[walk[q]] = -1;
        if (walk[q] === j) break;
      }
    }
    while (walk.length) {
      const q = walk.pop();
      state[q] = 2;
      order[count++] = q;
    }
  }
  s = { nodes, byId, parent, order };
  sceneCache.set(nodes, s);
  return s;
}
function tracksOf(doc) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  let t = trackCache.get(tracks);
  if (t) return t;
  t = /* @__PURE__ */ new Map();
  for (const track of tracks) {
    const slot = SLOT[track.channel];
    if (slot === void 0) continue;
    let slots = t.get(track.node);
    if (!slots) {
      slots = new Array(CHANNELS.length).fill(null);
      t.set(track.node, slots);
    }
    if (!slots[slot]) slots[slot] = track;
  }
  trackCache.set(tracks, t);
  return t;
}
function bindingsOf(doc, scene) {
  const tracks = doc?.animation?.tracks ?? EMPTY;
  const last2 = bindCache.get(tracks);
  if (last2 && last2.nodes === scene.nodes) return last2.bind;
  const index = tracksOf(doc), bind = new Array(scene.nodes.length).fill(null);
  for (let k = 0; k < bind.length; k++) {
    const slots = index.get(scene.nodes[k].id);
    if (slots && scene.byId.get(scene.nodes[k].id) === k) {
      bind[k] = slots.map((t) => t && t.keys.length ? { track: t, c: compiled(t), mode: t.extrapolate } : null);
    }
  }
  bindCache.set(tracks, { nodes: scene.nodes, bind });
  return bind;
}
function curveOf(doc, id) {
  const curves = doc?.curves ?? EMPTY;
  let m = curveCache.get(curves);
  if (!m) {
    m = /* @__PURE__ */ new Map();
    for (const c of curves) if (!m.has(c.id)) m.set(c.id, c);
    curveCache.set(curves, m);
  }
  return m.get(id);
}
var stored = (node, slot) => {
  switch (slot) {
    case 0:
      return node.translate?.[0] ?? 0;
    case 1:
      return node.translate?.[1] ?? 0;
    case 2:
      return node.rotate ?? 0;
    case 3:
      return node.scale?.[0] ?? 1;
    case 4:
      return node.scale?.[1] ?? 1;
    case 5:
      return node.opacity ?? 1;
    case TRIM_START:
      return node.trim?.start ?? 0;
    case TRIM_END:
      return node.trim?.end ?? 1;
    case TRIM_OFFSET:
      return node.trim?.offset ?? 0;
    default:
      return null;
  }
};
function value(node, bound, slot, time) {
  const b = bound === null ? null : bound[slot];
  return b === null ? stored(node, slot) : evaluateAt(b.c, time, b.mode);
}
function pathPoint(curve, fraction) {
  const { count, coef } = compile(curve);
  let f = fraction;
  if (curve.closed && count > 0) {
    if (f < 0 || f > 1) f -= Math.floor(f);
  } else f = f < 0 ? 0 : f > 1 ? 1 : f;
  if (!(f === f)) f = 0;
  const u = count === 0 ? 0 : uAtLength(curve, f * lengthTable(curve)[count]);
  const point = pointAt(curve, u);
  let [dx, dy] = tangentAt(curve, u);
  if (dx * dx + dy * dy < 1e-24 && count > 0) {
    const i = u >= 1 ? count - 1 : Math.min(count - 1, Math.floor(u * count)), t = u >= 1 ? 1 : u * count - i, o = 8 * i;
    const s = t === 1 ? -1 : 1;
    dx = s * (6 * coef[o] * t + 2 * coef[o + 1]);
    dy = s * (6 * coef[o + 4] * t + 2 * coef[o + 5]);
    if (dx * dx + dy * dy < 1e-24) {
      dx = coef[o];
      dy = coef[o + 4];
    }
  }
  return { point, angle: Math.atan2(dy, dx) * 180 / Math.PI };
}
function localPose(doc, node, bound, time) {
  const pivot = node.pivot ?? ORIGIN;
  const translate = [value(node, bound, 0, time), value(node, bound, 1, time)];
  let rotate = value(node, bound, 2, time);
  const scale = [value(node, bound, 3, time), value(node, bound, 4, time)];
  const o = value(node, bound, 5, time), opacity = o < 0 ? 0 : o > 1 ? 1 : o;
  const path = bound === null ? null : bound[PATH];
  const followed = path === null ? void 0 : curveOf(doc, path.track.curve);
  const curve = followed && curveAt(doc, followed, time);
  if (curve && curve.keys?.length) {
    const { point, angle } = pathPoint(curve, evaluateAt(path.c, time, path.mode));
    const offset = path.track.offset ?? ORIGIN;
    translate[0] = point[0] - pivot[0] + offset[0];
    translate[1] = point[1] - pivot[1] + offset[1];
    if (path.track.orient) rotate += angle;
  }
  const entry = { translate, rotate, scale, opacity, matrix: compose(translate, rotate, scale, pivot), alpha: opacity, visible: !node.hidden };
  if (node.trim || bound !== null && (bound[TRIM_START] || bound[TRIM_END] || bound[TRIM_OFFSET])) {
    entry.trim = { start: value(node, bound, TRIM_START, time), end: value(node, bound, TRIM_END, time), offset: value(node, bound, TRIM_OFFSET, time), mode: node.trim?.mode ?? "individually" };
  }
  return entry;
}
function put(out, id, entry) {
  if (id === "__proto__") Object.defineProperty(out, id, { value: entry, enumerable: true, writable: true, configurable: true });
  else out[id] = entry;
}
var POSE_TIME = /* @__PURE__ */ Symbol("time");
var poseTime = (pose) => pose?.[POSE_TIME];
function poseAt(doc, time) {
  const scene = sceneOf(doc), { nodes, parent, order } = scene, bind = bindingsOf(doc, scene);
  const n = nodes.length, world = new Array(n), out = {};
  for (let q = 0; q < n; q++) {
    const k = order[q], node = nodes[k], p = parent[k];
    const entry = localPose(doc, node, bind[k], time);
    if (p >= 0) {
      const up = world[p];
      entry.matrix = multiply2(up.matrix, entry.matrix);
      entry.alpha *= up.alpha;
      entry.visible = entry.visible && up.visible;
    }
    world[k] = entry;
    put(out, node.id, entry);
  }
  Object.defineProperty(out, POSE_TIME, { value: time });
  return out;
}

// src/anim/trims.js
var trimmedCurves = (curves, trim) => globalThis.SplinePlayerParts?.trimmedCurves(curves, trim) ?? curves;

// src/anim/paints.js
var P = () => globalThis.SplinePlayerParts;
var nodePaint = (...a) => P()?.nodePaint(...a) ?? null;
var paintedCurves = (c, p) => P()?.paintedCurves(c, p) ?? c;

// src/doc/lookup.js
var byCurve = /* @__PURE__ */ new WeakMap();
var NO_NODES = [];
function nodesByCurve(doc) {
  const nodes = doc.scene?.nodes ?? NO_NODES;
  let map = byCurve.get(nodes);
  if (!map) {
    map = /* @__PURE__ */ new Map();
    for (const n of nodes) for (const id of n.shape?.curves ?? []) map.set(id, n);
    byCurve.set(nodes, map);
  }
  return map;
}

// src/anim/paint-order.js
var painted = (c) => !c.hidden && c.keys.length >= 2;
var orders = /* @__PURE__ */ new WeakMap();
function paintOrder(doc) {
  let items = orders.get(doc);
  if (items) return items;
  const nodeOf = nodesByCurve(doc);
  const byId = new Map(doc.curves.map((c) => [c.id, c]));
  const placed = /* @__PURE__ */ new Set();
  items = [];
  for (const c of doc.curves) {
    const node = nodeOf.get(c.id);
    if (!node) {
      if (painted(c)) items.push({ node: null, curves: [c] });
      continue;
    }
    if (placed.has(node.id)) continue;
    placed.add(node.id);
    const curves = node.shape.curves.map((id) => byId.get(id)).filter((x) => x && painted(x));
    if (curves.length) items.push({ node, curves });
  }
  orders.set(doc, items);
  return items;
}

// src/anim/frame.js
var IDENTITY2 = [1, 0, 0, 1, 0, 0];
function frameOf(doc, pose, view, { background = null, skip = null, time = poseTime(pose) } = {}) {
  const at = (c) => curveAt(doc, c, time);
  const items = [];
  for (const entry of paintOrder(doc)) {
    const node = entry.node;
    let curves = entry.curves.map(at);
    if (!node) {
      items.push(withSkip({ id: curves[0].id, curves, fillRule: null, matrix: IDENTITY2, alpha: 1 }, skip));
      continue;
    }
    const p = pose?.[node.id];
    if (p && (!p.visible || p.alpha <= 0)) continue;
    const paint = nodePaint(doc, node.id, time);
    if (paint) curves = paintedCurves(curves, paint);
    if (p?.trim) curves = trimmedCurves(curves, p.trim);
    if (!curves.length) continue;
    items.push(withSkip({ id: node.id, curves, fillRule: node.shape.fillRule, matrix: p?.matrix ?? IDENTITY2, alpha: p?.alpha ?? 1 }, skip));
  }
  return { view, background, items };
}
function withSkip(item, skip) {
  if (!skip || !item.curves.some((c2) => c2.id === skip.curveId)) return item;
  const c = item.curves.find((x) => x.id === skip.curveId);
  const all = /* @__PURE__ */ new Set();
  if (!skip.segments) for (let i = 0; i < segmentCount(c); i++) all.add(i);
  return { ...item, skip: /* @__PURE__ */ new Map([[skip.curveId, skip.segments ?? all]]) };
}

// src/anim/render/color.js
var cache2 = /* @__PURE__ */ new Map();
function parseColor(s) {
  if (typeof s !== "string") return null;
  let c = cache2.get(s);
  if (c !== void 0) return c;
  c = null;
  const m = /^#([0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i.exec(s.trim());
  if (m) {
    let h = m[1];
    if (h.length <= 4) h = [...h].map((x) => x + x).join("");
    if (h.length === 6) h += "ff";
    c = Object.freeze([0, 2, 4, 6].map((i) => parseInt(h.slice(i, i + 2), 16) / 255));
  }
  if (cache2.size > 4096) cache2.clear();
  cache2.set(s, c);
  return c;
}
var paints = (s) => s !== "none" && (parseColor(s)?.[3] ?? 0) > 0;

// src/anim/player-fit.js
var FITS = Object.freeze(["contain", "cover", "none"]);
function fitScene(sceneW, sceneH, boxW, boxH, fit = "contain") {
  if (!FITS.includes(fit)) throw new TypeError(`fit must be ${FITS.map((f) => `'${f}'`).join(", ")}; got ${JSON.stringify(fit)}`);
  const sw = Math.max(1e-9, sceneW), sh = Math.max(1e-9, sceneH);
  const bw = Math.max(0, boxW), bh = Math.max(0, boxH);
  const scale = fit === "none" ? 1 : fit === "cover" ? Math.max(bw / sw, bh / sh) : Math.min(bw / sw, bh / sh);
  const width = sw * scale, height = sh * scale;
  return { scale, x: (bw - width) / 2, y: (bh - height) / 2, width, height };
}
function visibleRect(fitted, boxW, boxH, dpr = 1) {
  const r = dpr > 0 && Number.isFinite(dpr) ? dpr : 1;
  const x0 = Math.max(0, fitted.x), y0 = Math.max(0, fitted.y);
  const x1 = Math.min(boxW, fitted.x + fitted.width), y1 = Math.min(boxH, fitted.y + fitted.height);
  if (!(x1 > x0) || !(y1 > y0)) return { x: 0, y: 0, width: 0, height: 0 };
  const sx0 = Math.max(0, Math.floor(x0 * r + 1e-6) / r), sy0 = Math.max(0, Math.floor(y0 * r + 1e-6) / r);
  const sx1 = Math.min(boxW, Math.ceil(x1 * r - 1e-6) / r), sy1 = Math.min(boxH, Math.ceil(y1 * r - 1e-6) / r);
  return { x: sx0, y: sy0, width: sx1 - sx0, height: sy1 - sy0 };
}
function viewOf(fitted, originX = 0, originY = 0) {
  return [fitted.scale, 0, 0, fitted.scale, fitted.x - originX, fitted.y - originY];
}

// src/splines/bezier.js
var toBezierMatrix = /* @__PURE__ */ new Map();
function matrixFrom(basis2) {
  let m = toBezierMatrix.get(basis2);
  if (!m) toBezierMatrix.set(basis2, m = changeOfBasis(basis2, BASES.bezier));
  return m;
}
function segmentBezier(curve, i) {
  if (curve.type === "bezier" || curve.type === "hermite") {
    const keys = curve.keys, a = keys[i], b = keys[i + 1 === keys.length ? 0 : i + 1];
    if (curve.type === "bezier") return [a.p.slice(), a.out.slice(), b.in.slice(), b.p.slice()];
    return [a.p.slice(), [a.p[0] + a.out[0] / 3, a.p[1] + a.out[1] / 3], [b.p[0] - b.in[0] / 3, b.p[1] - b.in[1] / 3], b.p.slice()];
  }
  const G = geometry(curve, i);
  if (curve.type === "bspline") {
    const [B0, B1, B2, B3] = G, xy = (f) => [f(0), f(1)];
    return [
      xy((k) => B1[k] + (B0[k] - B1[k] + (B2[k] - B1[k])) / 6),
      xy((k) => B1[k] + (B2[k] - B1[k]) / 3),
      xy((k) => B2[k] + (B1[k] - B2[k]) / 3),
      xy((k) => B2[k] + (B1[k] - B2[k] + (B3[k] - B2[k])) / 6)
    ];
  }
  const st = structure(curve);
  if (st.alpha) {
    const [m1, m2] = tangents(G[0], G[1], G[2], G[3], segmentIntervals(curve, i));
    return [G[1].slice(), [G[1][0] + m1[0] / 3, G[1][1] + m1[1] / 3], [G[2][0] - m2[0] / 3, G[2][1] - m2[1] / 3], G[2].slice()];
  }
  const m = matrixFrom(st.basis);
  const out = [];
  for (let r = 0; r < 4; r++) {
    let x = 0, y = 0;
    for (let k = 0; k < 4; k++) {
      x += m[4 * r + k] * G[k][0];
      y += m[4 * r + k] * G[k][1];
    }
    out.push([x, y]);
  }
  return (
    /** @type {Bezier} */
    out
  );
}
function toBeziers(curve) {
  const { count } = structure(curve);
  const out = new Array(count);
  for (let i = 0; i < count; i++) out[i] = segmentBezier(curve, i);
  return out;
}

// src/splines/path.js
function drawCurve(ctx, curve) {
  const bez = toBeziers(curve);
  if (bez.length === 0) {
    if (curve.keys.length) {
      const [x, y] = curve.keys[0].p;
      ctx.moveTo(x, y);
    }
    return;
  }
  ctx.moveTo(bez[0][0][0], bez[0][0][1]);
  for (const [, b, c, d] of bez) ctx.bezierCurveTo(b[0], b[1], c[0], c[1], d[0], d[1]);
  if (curve.closed) ctx.closePath();
}
function drawSegments(ctx, curve, first, last2) {
  for (let i = first; i <= last2; i++) {
    const [a, b, c, d] = segmentBezier(curve, i);
    if (i === first) ctx.moveTo(a[0], a[1]);
    ctx.bezierCurveTo(b[0], b[1], c[0], c[1], d[0], d[1]);
  }
}

// src/anim/render/paths.js
var paths = createDerivedCache();
var skips = createDerivedCache();
var compounds = createDerivedCache();
function curvePath(curve) {
  let p = paths.get(curve);
  if (!p) {
    p = new Path2D();
    drawCurve(p, curve);
    paths.set(curve, p, curve.keys.length);
  }
  return p;
}
function skipPath(curve, skip) {
  const last2 = skips.get(curve);
  if (last2 && last2.skip === skip) return last2.path;
  const p = new Path2D(), m = segmentCount(curve);
  for (const [i, j] of runsWithout(m, skip)) drawSegments(p, curve, i, j);
  skips.set(curve, { skip, path: p }, curve.keys.length);
  return p;
}
function runsWithout(m, skip) {
  const out = [];
  let i = 0;
  while (i < m) {
    if (skip.has(i)) {
      i++;
      continue;
    }
    let j = i;
    while (j + 1 < m && !skip.has(j + 1)) j++;
    out.push([i, j]);
    i = j + 1;
  }
  return out;
}
function compoundCurves(curves, skip = null) {
  const out = [];
  for (const c of curves) {
    if (c.hidden || c.keys.length < 2) continue;
    if (skip?.has(c.id)) return null;
    out.push(c);
  }
  return out;
}
function compoundPaint(curves) {
  for (const c of curves) if (!c.hidden && c.keys.length >= 2 && c.style.fill !== "none") return c;
  return null;
}
var compoundColor = (curves) => compoundPaint(curves)?.style.fill ?? null;
function compoundPath(curves, skip = null) {
  if (!compoundColor(curves)) return null;
  const list2 = compoundCurves(curves, skip);
  if (!list2 || !list2.length) return null;
  const rec = compounds.get(list2[0]);
  if (rec && rec.list.length === list2.length && rec.list.every((c, i) => c === list2[i])) return rec.path;
  const p = new Path2D();
  for (const c of list2) p.addPath(curvePath(c));
  compounds.set(list2[0], { list: list2, path: p });
  return p;
}

// src/doc/paint.js
var MITER_LIMIT = 4;
var clamp01 = (v) => v > 1 ? 1 : v > 0 ? v : 0;
var num01 = (v) => typeof v === "number" && Number.isFinite(v) ? clamp01(v) : 1;
var fillAlpha = (style) => num01(style.opacity) * num01(style.fillOpacity);
var strokeAlpha = (style) => num01(style.opacity) * num01(style.strokeOpacity);
var capOf = (style) => style.linecap === "butt" || style.linecap === "square" ? style.linecap : "round";
var joinOf = (style) => style.linejoin === "miter" || style.linejoin === "bevel" ? style.linejoin : "round";
function dashOf(style) {
  const d = style.dash;
  if (!Array.isArray(d) || !d.length) return null;
  let sum = 0;
  for (const v of d) {
    if (!(v >= 0) || !Number.isFinite(v)) return null;
    sum += v;
  }
  if (!(sum > 0)) return null;
  return d.length % 2 ? d.concat(d) : d;
}
var dashOffsetOf = (style) => dashOf(style) && Number.isFinite(style.dashOffset) ? style.dashOffset : 0;
var movesWhole = (curve) => curve.style.fill !== "none" || dashOf(curve.style) !== null;

// src/anim/render/size.js
function sizeCanvas(canvas, widthCss, heightCss, ratio = 1) {
  const w = Math.max(1, Math.round(widthCss * ratio)), h = Math.max(1, Math.round(heightCss * ratio));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  if (canvas.style) {
    canvas.style.width = `${widthCss}px`;
    canvas.style.height = `${heightCss}px`;
  }
  return [w, h];
}

// src/anim/render/canvas2d-far.js
var farItem = (...a) => globalThis.SplinePlayerParts?.farItem(...a) ?? false;

// src/anim/render/canvas2d.js
function createCanvas2D(canvas, { reason = "Canvas2D" } = {}) {
  const ctx = canvas.getContext("2d");
  if (!ctx) throw new Error("Canvas2D is not available on this canvas");
  let dpr = 1;
  const backend = {
    backend: "canvas2d",
    canvas,
    info: { renderer: "Canvas2D", software: false, reason },
    // software: about GL; Canvas2D may rasterise on the CPU either way
    resize(widthCss, heightCss, ratio = 1) {
      dpr = ratio;
      sizeCanvas(canvas, widthCss, heightCss, ratio);
    },
    draw(frame) {
      drawFrame(ctx, frame, dpr);
    },
    readPixels(x, y, w, h) {
      return ctx.getImageData(x, y, w, h).data;
    },
    dispose() {
    }
  };
  return backend;
}
function drawFrame(ctx, frame, dpr = 1) {
  const { width, height } = ctx.canvas;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.globalCompositeOperation = "source-over";
  ctx.clearRect(0, 0, width, height);
  resetPen(ctx);
  if (frame.background) {
    ctx.fillStyle = frame.background;
    ctx.fillRect(0, 0, width, height);
  }
  ctx.miterLimit = MITER_LIMIT;
  const v = frame.view ?? [1, 0, 0, 1, 0, 0];
  const V0 = dpr * v[0], V1 = dpr * v[1], V2 = dpr * v[2], V3 = dpr * v[3], V4 = dpr * v[4], V5 = dpr * v[5];
  for (const item of frame.items) {
    const alpha = item.alpha ?? 1;
    if (!(alpha > 0)) continue;
    const m = item.matrix;
    const M = m ? [V0 * m[0] + V2 * m[1], V1 * m[0] + V3 * m[1], V0 * m[2] + V2 * m[3], V1 * m[2] + V3 * m[3], V0 * m[4] + V2 * m[5] + V4, V1 * m[4] + V3 * m[5] + V5] : [V0, V1, V2, V3, V4, V5];
    ctx.setTransform(M[0], M[1], M[2], M[3], M[4], M[5]);
    const a = alpha > 1 ? 1 : alpha;
    const skip = item.skip ?? null, curves = item.curves;
    if (farItem(ctx, item, M, width, height, a, PAINT)) continue;
    if (item.fillRule) {
      const path = compoundPath(curves, skip), by = path && compoundPaint(curves);
      if (by) fillWith(ctx, path, by.style, a, item.fillRule);
      for (let i = 0; i < curves.length; i++) strokeCurve(ctx, curves[i], skip, a);
    } else {
      for (let i = 0; i < curves.length; i++) {
        const c = curves[i];
        if (c.hidden) continue;
        if (c.style.fill !== "none" && c.keys.length >= 2 && !skip?.has(c.id)) fillWith(ctx, curvePath(c), c.style, a, "nonzero");
        strokeCurve(ctx, c, skip, a);
      }
    }
  }
  ctx.globalAlpha = 1;
  resetPen(ctx);
}
var PAINT = { fillWith, strokeCurve, setPen, resetPen };
function fillWith(ctx, path, style, alpha, rule) {
  const k = alpha * fillAlpha(style);
  if (!(k > 0)) return;
  ctx.globalAlpha = k;
  ctx.fillStyle = style.fill;
  ctx.fill(path, rule);
}
var pens = /* @__PURE__ */ new WeakMap();
function setPen(ctx, style) {
  let pen = pens.get(ctx);
  if (!pen) pens.set(ctx, pen = { cap: null, join: null, dash: null, offset: 0 });
  ctx.lineWidth = style.width;
  const cap = capOf(style), join = joinOf(style), dash = dashOf(style), offset = dash ? dashOffsetOf(style) : 0;
  if (cap !== pen.cap) ctx.lineCap = pen.cap = cap;
  if (join !== pen.join) ctx.lineJoin = pen.join = join;
  if (dash !== pen.dash) {
    ctx.setLineDash(dash ?? []);
    pen.dash = dash;
  }
  if (offset !== pen.offset) ctx.lineDashOffset = pen.offset = offset;
}
function resetPen(ctx) {
  ctx.setLineDash([]);
  ctx.lineDashOffset = 0;
  pens.set(ctx, { cap: null, join: null, dash: null, offset: 0 });
}
function strokeCurve(ctx, c, skip, alpha) {
  const { style } = c, { stroke, width } = style;
  if (c.hidden || stroke === "none" || !(width > 0) || !paints(stroke)) return;
  const s = skip?.get(c.id);
  if (s && movesWhole(c)) return;
  const k = alpha * strokeAlpha(style);
  if (!(k > 0)) return;
  ctx.globalAlpha = k;
  ctx.strokeStyle = stroke;
  setPen(ctx, style);
  ctx.stroke(s ? skipPath(c, s) : curvePath(c));
}

// src/anim/player-chunks.js
var base = import.meta.url;
var chunk = (file, name) => (globalThis[name] ? Promise.resolve() : import(new URL(file, base).href)).then(() => {
  if (!globalThis[name]) throw new Error(file + " did not load");
  return globalThis[name];
});
var loadWebGL2 = () => chunk("spline-player-webgl2.min.js", "SplinePlayerWebGL2");
var loadExtras = () => chunk("spline-player-extras.min.js", "SplinePlayerExtras");
var loadParts = () => chunk("spline-player-parts.min.js", "SplinePlayerParts");
var partsReady = () => !!globalThis.SplinePlayerParts;

// src/anim/player-surface.js
var CANVAS2D = { kind: "canvas2d", reason: "Canvas2D" };
async function decide(setting) {
  if (setting === "canvas2d") return { ...CANVAS2D, reason: "Canvas2D asked for", create: createCanvas2D };
  const { rendererLater, mayUseGPU } = setting === "auto" ? await loadExtras() : {};
  if (setting === "auto" && !mayUseGPU(await rendererLater())) return { ...CANVAS2D, reason: "no hardware GL: Canvas2D", create: createCanvas2D };
  const gl = await loadWebGL2();
  const choice = gl.chooseBackend(setting);
  return { ...choice, create: choice.kind === "webgl2" ? gl.createWebGL2 : createCanvas2D, watch: gl.watchLoss };
}
function layerSurface(container, setting, onChange) {
  let current = null, size = null, last2 = null, disposed = false;
  function use(create, reason, watch) {
    const canvas = container.ownerDocument.createElement("canvas");
    Object.assign(canvas.style, { position: "absolute", left: "0", top: "0", width: "100%", height: "100%", pointerEvents: "none" });
    let next;
    try {
      next = create(canvas, { reason });
    } catch {
      return;
    }
    watch?.(canvas, (why) => {
      if (current === next) use(createCanvas2D, why);
    }, (why) => {
      if (!disposed) use(create, why, watch);
    });
    const prev = current;
    current = next;
    if (size) next.resize(...size);
    if (last2) next.draw(last2);
    container.appendChild(canvas);
    if (prev) {
      prev.dispose();
      prev.canvas.remove();
      onChange?.({ backend: next.backend, reason });
    }
  }
  use(createCanvas2D, setting === "canvas2d" ? "Canvas2D asked for" : "Canvas2D until the choice is made");
  let asked = setting === "canvas2d";
  const choose = () => decide(setting).then((choice) => {
    if (choice.kind === "webgl2" && !disposed) use(choice.create, choice.reason, choice.watch);
  }).catch(() => {
  });
  return {
    get backend() {
      return current.backend;
    },
    get canvas() {
      return current.canvas;
    },
    ready: Promise.resolve(),
    // it draws at once
    resize(w, h, dpr = 1) {
      size = [w, h, dpr];
      current.resize(w, h, dpr);
    },
    draw(frame) {
      last2 = frame;
      current.draw(frame);
      if (!asked) {
        asked = true;
        requestAnimationFrame(() => setTimeout(choose));
      }
      return true;
    },
    readPixels: (x, y, w, h) => current.readPixels(x, y, w, h),
    dispose() {
      disposed = true;
      current.dispose();
      current.canvas.remove();
    }
  };
}

// src/anim/player-targets.js
function elementTarget(el, { win, page, backend, swapped }) {
  const saved = { position: null, aspectRatio: null };
  if (win.getComputedStyle(el).position === "static") {
    saved.position = el.style.position;
    el.style.position = "relative";
  }
  const wrapper = page.createElement("div");
  wrapper.className = "spline-player";
  wrapper.setAttribute("role", "img");
  wrapper.setAttribute("aria-label", "Animation");
  Object.assign(wrapper.style, { position: "absolute", left: "0", top: "0", width: "0", height: "0", overflow: "hidden" });
  el.appendChild(wrapper);
  const surface = layerSurface(wrapper, backend, swapped);
  let drawn = "";
  return {
    surface,
    canvas: false,
    layout(fitted, box, dpr) {
      const r = visibleRect(fitted, box.width, box.height, dpr);
      Object.assign(wrapper.style, { left: `${box.left + r.x}px`, top: `${box.top + r.y}px`, width: `${r.width}px`, height: `${r.height}px` });
      const key = `${r.width}x${r.height}@${dpr}`;
      if (key !== drawn && r.width > 0 && r.height > 0) surface.resize(r.width, r.height, dpr);
      drawn = key;
      return viewOf(fitted, r.x, r.y);
    },
    invalidate() {
      drawn = "";
    },
    clear: () => true,
    accept(doc, box) {
      if (box.height === 0 && el.clientHeight === 0 && !el.style.aspectRatio) {
        saved.aspectRatio = el.style.aspectRatio;
        el.style.aspectRatio = `${doc.scene.width} / ${doc.scene.height}`;
      }
    },
    failed(error) {
      wrapper.setAttribute("aria-label", `The animation could not be played: ${error.message}`);
    },
    dispose() {
      surface.dispose();
      wrapper.remove();
      if (saved.position !== null) el.style.position = saved.position;
      if (saved.aspectRatio !== null) el.style.aspectRatio = saved.aspectRatio;
    }
  };
}

// src/anim/clock.js
var EPS = 1e-9;
function frameCount(duration, fps) {
  return Math.floor(Math.max(0, duration) * fps + EPS) + 1;
}
function quantise(t, fps, duration) {
  if (!(t > 0)) return 0;
  const c = Math.min(duration, t);
  return Math.min(duration, Math.floor(c * fps + EPS) / fps);
}
function advance(position, elapsed, { speed = 1, duration, loop }) {
  const t = position + Math.max(0, elapsed) * speed;
  if (!(duration > 0)) return { position: 0, wraps: 0, ended: !loop };
  if (t < duration) return { position: t, wraps: 0, ended: false };
  if (!loop) return { position: duration, wraps: 0, ended: true };
  const wraps = Math.floor(t / duration);
  return { position: t - wraps * duration, wraps, ended: false };
}

// src/anim/player-parts.js
var BIG_SCALE = 1e3;
var big = (v) => Math.abs(v) >= BIG_SCALE;
var needsParts = (doc) => doc.animation.tracks.some((t) => t.channel === "shape" || t.channel === "path" || /^(trim|fill|stroke|dash)\./.test(t.channel) || t.channel?.startsWith("scale") && t.keys.some((k) => big(k.value))) || (doc.scene?.nodes ?? []).some((n) => n.trim || n.scale && (big(n.scale[0]) || big(n.scale[1])));

// src/anim/player.js
var EVENTS = Object.freeze(["play", "pause", "seek", "frame", "ended", "loop", "error", "backend"]);
var BACKENDS = Object.freeze(["auto", "webgl2", "canvas2d"]);
function startPlayer(el, source, options, makeTarget, send) {
  const {
    autoplay = true,
    loop: loopOption,
    speed: speedOption = 1,
    backend: backendOption = "auto",
    fit = "contain",
    background: backgroundOption
  } = options ?? {};
  const page = el.ownerDocument, win = page.defaultView;
  const isUrl = source instanceof URL || typeof source === "string" && !/^\s*[{[]/.test(source);
  const url = isUrl ? new URL(String(source), page.baseURI).href : null;
  const fetched = url ? win.fetch(url) : null;
  fetched?.catch(() => {
  });
  let doc = null, error = null, destroyed = false;
  let playing = false, position = 0, time = 0, speed = speedOption, loop = loopOption;
  let start = null;
  let raf = 0, dirty = false, pendingSeek = null, wantPlay = false;
  let box = { width: 0, height: 0, left: 0, top: 0 }, dpr = win.devicePixelRatio || 1, view = [1, 0, 0, 1, 0, 0];
  const emit = (type, extra) => {
    if (!destroyed) send(type, { time: time < 0 ? 0 : time, frame: doc ? Math.round(time * doc.animation.fps) : 0, ...extra });
  };
  const target = makeTarget(el, { win, page, backend: backendOption, swapped: (e) => {
    target.invalidate();
    layout();
    render(true);
    emit("backend", { backend: e.backend, reason: e.reason });
  } });
  const surface = target.surface;
  function measure() {
    const cs = win.getComputedStyle(el);
    const px = (v) => parseFloat(v) || 0;
    const left = px(cs.paddingLeft), top = px(cs.paddingTop);
    const width = Math.max(0, el.clientWidth - left - px(cs.paddingRight));
    const height = Math.max(0, el.clientHeight - top - px(cs.paddingBottom));
    return { width, height, left, top };
  }
  function layout() {
    if (!doc) return;
    view = target.layout(fitScene(doc.scene.width, doc.scene.height, box.width, box.height, fit), box, dpr);
  }
  function onResize() {
    if (destroyed) return;
    const b = measure();
    const r = win.devicePixelRatio || 1;
    if (b.width === box.width && b.height === box.height && b.left === box.left && b.top === box.top && r === dpr) return;
    box = b;
    dpr = r;
    layout();
    render(true);
  }
  const observer = new win.ResizeObserver(onResize);
  observer.observe(el);
  let dprQuery = null;
  const onDpr = () => {
    watchDpr();
    onResize();
  };
  function watchDpr() {
    dprQuery?.removeEventListener("change", onDpr);
    dprQuery = win.matchMedia?.(`(resolution: ${win.devicePixelRatio || 1}dppx)`) ?? null;
    dprQuery?.addEventListener("change", onDpr);
  }
  watchDpr();
  const hidden = () => page.visibilityState === "hidden";
  function backgroundOf() {
    const b = backgroundOption === void 0 ? doc.scene.background : backgroundOption;
    return b === "none" || b === null ? null : b;
  }
  function render(force = false) {
    if (destroyed || !doc) return;
    if (hidden()) {
      dirty = true;
      return;
    }
    if (!force && !dirty) return;
    dirty = false;
    if (!(box.width > 0 && box.height > 0)) return;
    if (surface.draw(frameOf(doc, poseAt(doc, time), view, { background: backgroundOf() }))) emit("frame");
  }
  function clear() {
    box = measure();
    dpr = win.devicePixelRatio || 1;
    if (target.clear(box, dpr)) surface.draw({ view: [1, 0, 0, 1, 0, 0], background: null, items: [] });
  }
  const fps = () => doc.animation.fps;
  const duration = () => doc.animation.duration;
  const lastFrameTime = () => (frameCount(duration(), fps()) - 1) / fps();
  function setPosition(p) {
    position = p;
    const t = quantise(p, fps(), duration());
    if (t !== time) {
      time = t;
      dirty = true;
    }
  }
  function schedule() {
    if (!raf && playing && !destroyed && !hidden()) raf = win.requestAnimationFrame(tick);
  }
  function tick(ts) {
    raf = 0;
    if (!playing || destroyed) return;
    if (hidden()) return;
    if (start.clock === null) start.clock = ts;
    const r = advance(start.position, (ts - start.clock) / 1e3, { speed, duration: duration(), loop });
    if (r.wraps) {
      start = { clock: ts, position: r.position };
      setPosition(r.position);
      emit("loop", { count: r.wraps });
    } else setPosition(r.position);
    render();
    if (r.ended) {
      playing = false;
      start = null;
      emit("pause");
      emit("ended");
      return;
    }
    schedule();
  }
  function play() {
    if (destroyed) return;
    if (!doc) {
      wantPlay = true;
      return;
    }
    if (playing) return;
    if (!loop && position >= lastFrameTime()) setPosition(0);
    playing = true;
    start = { clock: null, position };
    emit("play");
    render();
    schedule();
  }
  function pause() {
    wantPlay = false;
    if (destroyed || !playing) return;
    playing = false;
    start = null;
    if (raf) {
      win.cancelAnimationFrame(raf);
      raf = 0;
    }
    emit("pause");
  }
  function seek2(seconds) {
    if (typeof seconds !== "number" || !Number.isFinite(seconds)) throw new TypeError(`seek: expected a finite number of seconds, got ${String(seconds)}`);
    if (destroyed) return;
    if (!doc) {
      pendingSeek = seconds;
      return;
    }
    setPosition(Math.max(0, Math.min(duration(), seconds)));
    if (playing) start = { clock: null, position };
    emit("seek");
    render(true);
  }
  function onVisibility() {
    if (destroyed || hidden()) {
      if (raf) {
        win.cancelAnimationFrame(raf);
        raf = 0;
      }
      return;
    }
    render();
    schedule();
  }
  page.addEventListener("visibilitychange", onVisibility);
  function fail2(err) {
    if (destroyed) return;
    error = err instanceof Error ? err : new Error(String(err));
    doc = null;
    playing = false;
    start = null;
    target.failed(error);
    clear();
    emit("error", { error, message: error.message });
  }
  function accept(d) {
    if (destroyed) return;
    doc = d;
    if (loop === void 0) loop = doc.animation.loop !== false;
    target.accept(doc, box);
    box = measure();
    dpr = win.devicePixelRatio || 1;
    target.invalidate();
    layout();
    time = -1;
    setPosition(pendingSeek === null ? 0 : Math.max(0, Math.min(duration(), pendingSeek)));
    pendingSeek = null;
    render(true);
    const reduced = !!win.matchMedia?.("(prefers-reduced-motion: reduce)").matches;
    if (wantPlay || autoplay === "force" || autoplay === true && !reduced) play();
    wantPlay = false;
  }
  function read2(source2) {
    let doc2;
    try {
      doc2 = restore(source2);
    } catch (err) {
      if (err?.kind !== "parts") throw err;
      return loadParts().then(() => accept(restore(source2)));
    }
    return needsParts(doc2) && !partsReady() ? loadParts().then(() => accept(doc2)) : accept(doc2);
  }
  const player = {
    play,
    pause,
    seek: seek2,
    get loop() {
      return loop ?? true;
    },
    set loop(v) {
      if (typeof v !== "boolean") throw new TypeError("loop must be a boolean");
      loop = v;
    },
    get speed() {
      return speed;
    },
    set speed(v) {
      checkSpeed(v);
      if (playing && start) start = { clock: null, position };
      speed = v;
    },
    get time() {
      return time < 0 ? 0 : time;
    },
    get duration() {
      return doc ? duration() : 0;
    },
    get fps() {
      return doc ? fps() : 0;
    },
    get frame() {
      return doc ? Math.round(time * fps()) : 0;
    },
    get playing() {
      return playing;
    },
    get ready() {
      return ready;
    },
    get error() {
      return error;
    },
    get document() {
      return doc;
    },
    get canvas() {
      return surface?.canvas ?? null;
    },
    get backend() {
      return surface?.backend ?? null;
    },
    readPixels(x, y, w, h) {
      return surface.readPixels(x, y, w, h);
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      playing = false;
      start = null;
      if (raf) win.cancelAnimationFrame(raf);
      observer.disconnect();
      dprQuery?.removeEventListener("change", onDpr);
      page.removeEventListener("visibilitychange", onVisibility);
      if (target.canvas) clear();
      target.dispose();
    }
  };
  let settle;
  const ready = new Promise((ok, no) => {
    settle = { ok, no };
  });
  ready.catch(() => {
  });
  if (url) {
    fetched.then(async (res) => {
      if (!res.ok) throw new Error(`Could not load ${url}: the server answered ${res.status}`);
      return res.text();
    }, (err) => {
      throw new Error(`Could not load ${url}: ${err.message}`);
    }).then(read2).then(() => surface.ready, (err) => {
      fail2(err);
      throw error;
    }).then(() => settle.ok(player), () => settle.no(error));
  } else {
    let reading;
    try {
      reading = read2(source);
    } catch (err) {
      fail2(err);
      settle.no(error);
      return player;
    }
    Promise.resolve(reading).then(() => surface.ready, (err) => {
      fail2(err);
      throw error;
    }).then(() => settle.ok(player), () => settle.no(error));
  }
  return player;
}
function checkSpeed(v) {
  if (typeof v !== "number" || !(v > 0) || !Number.isFinite(v)) throw new RangeError(`speed must be a finite number above 0; got ${String(v)}`);
}

// src/anim/player-element.js
var Base = (
  /** @type {typeof HTMLElement} */
  globalThis.HTMLElement ?? class {
  }
);
var STYLE = ":host{display:block;position:relative;aspect-ratio:16/9;overflow:hidden}:host([hidden]){display:none}#s{position:absolute;inset:0}";
var SplinePlayerElement = class extends Base {
  static observedAttributes = ["src", "loop", "speed", "controls", "renderer", "fit", "background"];
  #player = null;
  #ui = null;
  #bar = null;
  #told = null;
  #held = false;
  #away = false;
  #given = null;
  #unwatch = null;
  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    root.innerHTML = `<style>${STYLE}</style><style></style><div id="s" part="stage"></div>`;
    const $ = (s) => root.querySelector(s);
    this.#ui = { root, aspect: $("style+style"), stage: $("#s") };
  }
  connectedCallback() {
    this.#away = true;
    loadExtras().then((m) => {
      if (this.isConnected && !this.#unwatch) this.#unwatch = m.watchSight(this, (seen) => {
        this.#away = !seen;
        this.#hold();
      });
    }, () => {
      this.#away = document.visibilityState === "hidden";
      this.#hold();
    });
    if (this.#player) return;
    if (this.#sourceOf() === null && document.readyState === "loading") {
      document.addEventListener("DOMContentLoaded", () => {
        if (this.isConnected && !this.#player) this.#open();
      }, { once: true });
    } else this.#open();
  }
  disconnectedCallback() {
    this.#unwatch?.();
    this.#unwatch = null;
    queueMicrotask(() => {
      if (!this.isConnected) this.#close();
    });
  }
  attributeChangedCallback(name, before, now) {
    if (before === now) return;
    if (name === "controls") this.#show();
    else if (name === "loop") {
      if (this.#player?.document) this.#player.loop = this.loop;
    } else if (name === "speed") {
      if (this.#player) this.#player.speed = this.speed;
    } else {
      if (name === "src") this.#given = null;
      if (this.isConnected && (this.#player || name === "src")) this.#open();
    }
  }
  /**
   * Play a document: an object, its JSON text or a URL. Resolves when it is shown (rejects with its error).
   * @param {object | string | URL} source
   * @returns {Promise<void>}
   */
  load(source) {
    this.#given = source;
    this.#open();
    return this.#player.ready.then(() => void 0);
  }
  #sourceOf() {
    if (this.#given !== null) return this.#given;
    const src = this.getAttribute("src");
    if (src !== null) return src;
    const inline = this.querySelector('script[type="application/json"]');
    return inline ? inline.textContent : null;
  }
  #open(source = this.#sourceOf()) {
    this.#close();
    if (source === null || source === void 0) return;
    const autoplay = this.getAttribute("autoplay") === "force" ? "force" : this.hasAttribute("autoplay");
    const loop = this.getAttribute("loop");
    const on = (type, x) => {
      if (p !== this.#player) return;
      if (type === "play" && !this.#held && this.#away) {
        this.#held = true;
        p.pause();
        this.#show();
        this.#fire("play", x);
        return;
      }
      if (type === "error") this.#say(x.message);
      this.#show();
      if (type !== "seek" && type !== "backend" && !(this.#held && (type === "play" || type === "pause"))) this.#fire(type === "ended" ? "complete" : type, x);
    };
    const pick = (name, values) => values.includes(this.getAttribute(name)) ? this.getAttribute(name) : values[0];
    const background = this.getAttribute("background");
    const p = this.#player = startPlayer(this.#ui.stage, source, {
      autoplay,
      backend: pick("renderer", BACKENDS),
      fit: pick("fit", FITS),
      speed: this.speed,
      ...loop === null ? {} : { loop: loop !== "false" },
      ...background === "none" || parseColor(background) ? { background } : {}
    }, elementTarget, (type, x) => this.#player ? on(type, x) : queueMicrotask(() => on(type, x)));
    p.ready.then(() => {
      if (p !== this.#player) return;
      const { width, height } = p.document.scene;
      this.#ui.aspect.textContent = `:host{aspect-ratio:${width}/${height}}`;
      this.#hold();
      this.#show();
      this.#fire("load", { time: p.time, frame: p.frame });
    }, () => {
    });
  }
  // The message of an error, over the animation (player-controls.js draws it: an error is rare).
  #say(message) {
    if (message || this.#told) this.#told = loadExtras().then((m) => m.showError(this.#ui.root, message), () => null);
  }
  #fire(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
  #close() {
    this.#player?.destroy();
    this.#player = null;
    this.#held = false;
    this.#say("");
    this.#show();
  }
  // Off screen or in a hidden tab: pause without telling, and play on when seen again.
  #hold() {
    const p = this.#player, away = this.#away;
    if (!p?.document) return;
    if (away && p.playing) {
      this.#held = true;
      p.pause();
    } else if (!away && this.#held) {
      p.play();
      this.#held = false;
    }
  }
  // The control bar follows the player (loaded the first time the element has `controls`).
  #show() {
    const shown = this.hasAttribute("controls");
    if (this.#bar) this.#bar.then((bar) => bar?.update(shown));
    else if (shown) {
      this.#bar = loadExtras().then((m) => m.mountControls(this, this.#ui.root), () => null);
      this.#show();
    }
  }
  // --- the lottie-web-like API ------------------------------------------------------------------
  /** @returns {void} */
  play() {
    if (!this.#player) return;
    if (this.#away) {
      if (this.#player.document) {
        this.#held = true;
        this.#show();
      } else this.#player.play();
      return;
    }
    this.#player.play();
  }
  /** @returns {void} */
  pause() {
    this.#held = false;
    this.#player?.pause();
    this.#show();
  }
  /** @returns {void} */
  togglePause() {
    if (this.isPaused) this.play();
    else this.pause();
  }
  /** Pause on the first frame. @returns {void} */
  stop() {
    this.goToAndStop(0);
  }
  /**
   * Show frame `value` (isFrame false: `value` milliseconds, as lottie-web's default) and pause.
   * @param {number} value
   * @param {boolean} [isFrame]
   * @returns {void}
   */
  goToAndStop(value2, isFrame = true) {
    this.#goTo(value2, isFrame, false);
  }
  /**
   * Seek as goToAndStop, then play from there.
   * @param {number} value
   * @param {boolean} [isFrame]
   * @returns {void}
   */
  goToAndPlay(value2, isFrame = true) {
    this.#goTo(value2, isFrame, true);
  }
  #goTo(value2, isFrame, play) {
    const p = this.#player;
    if (!p?.document) {
      p?.ready.then(() => this.#goTo(value2, isFrame, play), () => {
      });
      return;
    }
    this.pause();
    p.seek(isFrame ? value2 / p.fps : value2 / 1e3);
    if (play) this.play();
    this.#show();
  }
  /**
   * @param {number} speed
   * @returns {void}
   */
  setSpeed(speed) {
    this.speed = speed;
  }
  /**
   * @param {boolean} loop
   * @returns {void}
   */
  setLoop(loop) {
    this.loop = loop;
  }
  /** Stop and take the element out of the page (lottie-web's destroy()). @returns {void} */
  destroy() {
    this.remove();
  }
  /** @type {boolean} */
  get loop() {
    const v = this.getAttribute("loop");
    return v === null ? this.#player?.loop ?? true : v !== "false";
  }
  set loop(v) {
    this.setAttribute("loop", v ? "" : "false");
  }
  /** @type {number} */
  get speed() {
    const v = Number(this.getAttribute("speed") ?? 1);
    return v > 0 && Number.isFinite(v) ? v : 1;
  }
  set speed(v) {
    if (this.#player) this.#player.speed = v;
    this.setAttribute("speed", String(v));
  }
  /** @type {string} */
  get src() {
    return this.getAttribute("src") ?? "";
  }
  set src(v) {
    this.setAttribute("src", v);
  }
  /** The time of the frame shown, in seconds (a whole frame: frame / fps); setting it seeks. @type {number} */
  get currentTime() {
    return this.#player?.time ?? 0;
  }
  set currentTime(s) {
    this.#player?.seek(s);
    this.#show();
  }
  /** The frame shown: 0 .. totalFrames - 1. @type {number} */
  get currentFrame() {
    return this.#player?.document ? this.#player.frame : 0;
  }
  /** Frames 0 .. duration x fps: one more than lottie-web counts, as the last is the end itself. @type {number} */
  get totalFrames() {
    const p = this.#player;
    return p?.document ? frameCount(p.duration, p.fps) : 0;
  }
  /** Seconds. @type {number} */
  get duration() {
    return this.#player?.duration ?? 0;
  }
  /** @type {number} */
  get frameRate() {
    return this.#player?.fps ?? 0;
  }
  /** @type {boolean} */
  get isPaused() {
    return !(this.#player?.playing || this.#held);
  }
  /** @type {boolean} */
  get isLoaded() {
    return !!this.#player?.document;
  }
  /** The document as restore() read it (null until it is loaded). @type {import('../doc/types.js').SplineDocument | null} */
  get animationData() {
    return this.#player?.document ?? null;
  }
  /** The player underneath (player.js): readPixels, backend, canvas, on(...). @type {import('./player.js').Player | null} */
  get player() {
    return this.#player;
  }
};

// src/anim/player-bundle.js
if (globalThis.customElements && !customElements.get("spline-player")) customElements.define("spline-player", SplinePlayerElement);
export {
  SplinePlayerElement
};
