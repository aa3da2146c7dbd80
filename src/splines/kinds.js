// Curve kinds and track kinds as data, in one place. Everything that lists the types, the key
// continuities a type allows, their labels or a type's default derives from these tables: the
// bases (bases.js), restore() and the scene reader, the key helpers (keys.js), the toolbar, the
// timeline header and the graph editor.
//   type            the document's `type` string
//   label           the name the UI shows
//   basis           the id of its matrix in bases.js BASES (null: linear and step have none)
//   degree          of the polynomial on one segment (3 for every curve kind)
//   interpolating   the curve passes through its keys
//   handles         'points' (bezier: absolute handle positions), 'rates' (hermite: derivatives),
//                   null (no handles: the neighbours shape the curve)
//   continuities    the key continuities the type allows, in the order the UI lists them, each
//                   { id, label, short }: label is the toolbar's, short the graph editor's
//   smooth          the default continuity of a key (the smoothest the type has)
//   editedAs        the curve type a track of this kind is edited as in the graph editor
// Curve kinds are the first four; track kinds are the curve kinds plus linear and step, in the
// order of the timeline's menu (and of docs/schema.json, which lists both orders).

const C0 = { id: 'C0', label: 'Corner (C0)', short: 'Corner' };
const G1 = { id: 'G1', label: 'Aligned (G1)', short: 'Aligned' };
const C1 = { id: 'C1', label: 'Matching derivatives (C1)', short: 'Matching derivatives' };
// G2 (Bezier curves only): aligned handles whose lengths make the curvature the same on both
// sides (src/splines/curvature.js solves them); a track is a function of time, not a shape.
const G2 = { id: 'G2', label: 'Curvature (G2)', short: 'Curvature' };
const C1_SMOOTH = { id: 'C1', label: 'Smooth (C1)', short: 'Smooth' };
const C2_SMOOTH = { id: 'C2', label: 'Smooth (C2)', short: 'Smooth' };

function kind(spec) {
  const continuities = Object.freeze(spec.continuities.map((c) => Object.freeze({ ...c })));
  if (!continuities.some((c) => c.id === spec.smooth)) throw new Error(`kind ${spec.type}: default ${spec.smooth} is not allowed`);
  return Object.freeze({
    degree: 3, interpolating: true, handles: null, editedAs: spec.type, ...spec,
    continuities, continuityIds: Object.freeze(continuities.map((c) => c.id)),
  });
}

const HERMITE = kind({ type: 'hermite', label: 'Hermite', basis: 'hermite', handles: 'rates', continuities: [C0, G1, C1], smooth: 'C1' });
const BEZIER = kind({ type: 'bezier', label: 'Bezier', basis: 'bezier', handles: 'points', continuities: [C0, G1, C1, G2], smooth: 'C1' });
const BEZIER_TRACK = kind({ type: 'bezier', label: 'Bezier', basis: 'bezier', handles: 'points', continuities: [C0, G1, C1], smooth: 'C1' });
const BSPLINE = kind({ type: 'bspline', label: 'B-spline', basis: 'bspline', interpolating: false, continuities: [C0, C2_SMOOTH], smooth: 'C2' });
const CATMULL_ROM = kind({ type: 'catmull-rom', label: 'Catmull-Rom', basis: 'catmullRom', continuities: [C0, C1_SMOOTH], smooth: 'C1' });
const LINEAR = kind({ type: 'linear', label: 'Linear', basis: null, degree: 1, continuities: [C0], smooth: 'C0', editedAs: 'catmull-rom' });
const STEP = kind({ type: 'step', label: 'Step', basis: null, degree: 0, continuities: [C0], smooth: 'C0', editedAs: 'catmull-rom' });

/** The kinds of curves, in the order of the document's types. */
export const CURVE_KINDS = Object.freeze([HERMITE, BEZIER, BSPLINE, CATMULL_ROM]);
/** The kinds of animation tracks: the curve kinds plus linear and step. */
export const TRACK_KINDS = Object.freeze([HERMITE, BEZIER_TRACK, CATMULL_ROM, BSPLINE, LINEAR, STEP]);

const curveKinds = new Map(CURVE_KINDS.map((k) => [k.type, k]));
const trackKinds = new Map(TRACK_KINDS.map((k) => [k.type, k]));

/** The kind of a curve `type`, or null for anything else (a Map: no prototype names match). */
export const curveKind = (type) => curveKinds.get(type) ?? null;
/** The kind of a track `type`, or null. */
export const trackKind = (type) => trackKinds.get(type) ?? null;

export const CURVE_TYPES = Object.freeze(CURVE_KINDS.map((k) => k.type));
export const TRACK_TYPES = Object.freeze(TRACK_KINDS.map((k) => k.type));

const table = (kinds, value) => Object.freeze(Object.fromEntries(kinds.map((k) => [k.type, value(k)])));
/** type -> allowed continuity ids, in the order of the types. */
export const CURVE_CONTINUITY = table(CURVE_KINDS, (k) => k.continuityIds);
export const TRACK_CONTINUITY = table(TRACK_KINDS, (k) => k.continuityIds);
/** type -> the default (smoothest) continuity. */
export const CURVE_SMOOTH = table(CURVE_KINDS, (k) => k.smooth);
export const TRACK_SMOOTH = table(TRACK_KINDS, (k) => k.smooth);

/** Whether keys of a curve or track `type` carry in and out handles. */
export const hasHandles = (type) => (trackKinds.get(type)?.handles ?? null) !== null;

/** [[type, label], ...] of the track kinds in menu order (the timeline's Track type, the graph's Interpolation). */
export const TRACK_TYPE_OPTIONS = Object.freeze(TRACK_KINDS.map((k) => Object.freeze([k.type, k.label])));

/** [[id, label], ...] of the continuities of a curve `type` (the toolbar's menu). */
export const continuityOptions = (type) => (curveKind(type)?.continuities ?? []).map((c) => [c.id, c.label]);

/** The graph editor's short name of continuity `id` on a track of `type` (the id itself if unknown). */
export function continuityShort(type, id) {
  return trackKind(type)?.continuities.find((c) => c.id === id)?.short ?? id;
}
