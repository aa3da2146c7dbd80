import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { restore, CONTINUITY, DEFAULT_CONTINUITY, CURVE_TYPES, DEFAULT_STYLE, DEFAULT_ANIMATION, LIMITS, FORMAT, VERSION } from '../../../src/doc/restore.js';
import { CHANNELS, CURVE_CHANNELS, TRACK_TYPES, TRACK_CONTINUITY, DEFAULT_TRACK_CONTINUITY, EXTRAPOLATIONS, FILL_RULES, DEFAULT_SCENE } from '../../../src/doc/scene.js';
import { fixture } from './scene-fixture.js';

const read = (name) => readFileSync(new URL(`../../../docs/${name}`, import.meta.url), 'utf8');
const schema = JSON.parse(read('schema.json'));
const curve = schema.$defs.curve;

/** The `then` branch of the curve's allOf whose `if` selects `type`. */
function branchFor(type) {
  const hits = curve.allOf.filter((b) => b.if.properties.type.const === type);
  assert.equal(hits.length, 1, `one if/then branch for ${type}`);
  return hits[0];
}

test('schema.json is draft 2020-12 with an $id, a title and a description', () => {
  assert.equal(schema.$schema, 'https://json-schema.org/draft/2020-12/schema');
  assert.match(schema.$id, /^https:\/\/.+\.json$/);
  assert.equal(typeof schema.title, 'string');
  assert.equal(typeof schema.description, 'string');
  assert.equal(schema.properties.format.const, FORMAT);
  assert.equal(schema.properties.version.const, VERSION);
});

test('schema lists the same curve types as CONTINUITY, with the same default', () => {
  assert.deepEqual(curve.properties.type.enum, [...CURVE_TYPES]);
  assert.equal(curve.properties.type.default, 'bezier');
});

test('schema key shapes list the same continuity values and defaults as CONTINUITY', () => {
  for (const type of CURVE_TYPES) {
    const ref = branchFor(type).then.properties.keys.items.$ref;
    assert.equal(ref, `#/$defs/key-${type}`);
    const key = schema.$defs[`key-${type}`];
    assert.deepEqual(key.properties.continuity.enum, [...CONTINUITY[type]], type);
    assert.equal(key.properties.continuity.default, DEFAULT_CONTINUITY[type], type);
    assert.deepEqual(key.required, ['p']);
    const handles = type === 'bezier' || type === 'hermite';
    assert.equal('in' in key.properties && 'out' in key.properties, handles, `${type} has in/out: ${handles}`);
  }
});

test('a curve without a type takes the bezier branch, as restore defaults it', () => {
  assert.equal(branchFor('bezier').if.required, undefined);
  for (const type of CURVE_TYPES.filter((t) => t !== 'bezier')) assert.deepEqual(branchFor(type).if.required, ['type']);
});

test('schema limits and style defaults match LIMITS and DEFAULT_STYLE', () => {
  assert.equal(schema.properties.curves.maxItems, LIMITS.maxCurves);
  assert.equal(curve.properties.keys.maxItems, LIMITS.maxKeys);
  assert.equal(curve.properties.keys.minItems, 1);
  assert.equal(curve.properties.id.maxLength, LIMITS.maxIdLength);
  assert.equal(curve.properties.name.maxLength, LIMITS.maxNameLength);
  assert.equal(schema.$defs.number.maximum, LIMITS.maxMagnitude);
  assert.equal(schema.$defs.number.minimum, -LIMITS.maxMagnitude);
  assert.equal(schema.$defs.style.properties.width.maximum, LIMITS.maxWidth);
  assert.deepEqual(schema.$defs.style.default, { ...DEFAULT_STYLE });
  const anim = schema.$defs.animation.properties;
  assert.equal(anim.duration.maximum, LIMITS.maxDuration);
  assert.equal(anim.fps.minimum, LIMITS.minFps);
  assert.equal(anim.fps.maximum, LIMITS.maxFps);
});

test('every $ref in the schema points at a definition that exists', () => {
  const refs = [];
  (function walk(v) {
    if (typeof v !== 'object' || v === null) return;
    if (typeof v.$ref === 'string') refs.push(v.$ref);
    for (const x of Object.values(v)) walk(x);
  })(schema);
  assert.ok(refs.length > 0);
  for (const ref of refs) {
    assert.match(ref, /^#\/\$defs\/[\w-]+$/);
    assert.ok(schema.$defs[ref.slice('#/$defs/'.length)], ref);
  }
});

test('the example in format.md restores and is already in normal form', () => {
  const block = read('format.md').match(/```json\n([\s\S]*?)\n```/);
  assert.ok(block, 'format.md has a ```json block');
  const example = JSON.parse(block[1]);
  const out = restore(block[1]);
  assert.deepEqual(out, example);
  assert.deepEqual(new Set(out.curves.map((c) => c.type)), new Set(CURVE_TYPES), 'the example shows every type');
});

// ---- version 2: scene and animation ---------------------------------------------------------

const defs = schema.$defs;

test('schema: scene, node and animation defaults and limits match restore', () => {
  assert.equal(schema.properties.scene.$ref, '#/$defs/scene');
  assert.equal(schema.properties.animation.$ref, '#/$defs/animation');
  const sc = defs.scene.properties;
  assert.deepEqual(defs.scene.default, { ...DEFAULT_SCENE, nodes: [] });
  for (const k of ['width', 'height']) {
    assert.equal(sc[k].default, DEFAULT_SCENE[k]);
    assert.equal(sc[k].minimum, 1);
    assert.equal(sc[k].maximum, LIMITS.maxSceneSize);
  }
  assert.equal(sc.background.default, DEFAULT_SCENE.background);
  assert.equal(sc.nodes.maxItems, LIMITS.maxNodes);
  const node = defs.node.properties;
  assert.equal(node.id.maxLength, LIMITS.maxIdLength);
  assert.equal(node.name.maxLength, LIMITS.maxNameLength);
  assert.deepEqual(node.shape.properties.fillRule.enum, [...FILL_RULES, null]);
  assert.deepEqual([node.pivot.default, node.translate.default, node.rotate.default, node.scale.default, node.opacity.default], [[0, 0], [0, 0], 0, [1, 1], 1]);
  const an = defs.animation.properties;
  assert.deepEqual(defs.animation.default, { ...DEFAULT_ANIMATION, tracks: [] });
  assert.equal(an.loop.default, DEFAULT_ANIMATION.loop);
  assert.equal(an.tracks.maxItems, LIMITS.maxTracks);
  assert.equal(defs.time.maximum, LIMITS.maxDuration);
  assert.equal(defs.time.minimum, -LIMITS.maxDuration);
});

test('schema: track channels, types, extrapolations and key shapes match scene.js', () => {
  const tr = defs.track;
  assert.deepEqual(tr.properties.channel.enum, [...CHANNELS, ...CURVE_CHANNELS]);
  assert.deepEqual(tr.properties.type.enum, [...TRACK_TYPES]);
  assert.equal(tr.properties.type.default, 'bezier');
  assert.deepEqual(tr.properties.extrapolate.enum, [...EXTRAPOLATIONS]);
  assert.equal(tr.properties.keys.maxItems, LIMITS.maxKeys);
  assert.deepEqual(tr.required, ['channel', 'keys']);
  // A node's channels need the node; path and shape tracks a curve, a shape track no node.
  const byChannel = tr.allOf.filter((b) => b.if.properties.channel);
  assert.equal(byChannel.length, 7); // node channels, path, trim start and end (0..1), colours, opacities, width, shape
  assert.deepEqual(byChannel[0].if.properties.channel.enum, [...CHANNELS]);
  assert.deepEqual(byChannel[0].then.required, ['node']);
  assert.deepEqual(byChannel.find((b) => b.if.properties.channel.const === 'path').then.required, ['curve']);
  const shape = byChannel.find((b) => b.if.properties.channel.const === 'shape');
  assert.deepEqual(shape.then.required, ['curve']);
  assert.deepEqual(shape.then.not, { required: ['node'] });
  assert.deepEqual(defs['shape-key'].required, ['time', 'shape']);
  assert.equal(defs['shape-key'].properties.shape.maxItems, LIMITS.maxKeys);
  for (const type of TRACK_TYPES) {
    const hits = tr.allOf.filter((b) => b.if.properties.type?.const === type);
    assert.equal(hits.length, 1, type);
    assert.deepEqual(hits[0].if.required, type === 'bezier' ? undefined : ['type'], type);
    const key = defs[hits[0].then.properties.keys.items.$ref.slice('#/$defs/'.length)];
    assert.deepEqual(key.properties.continuity.enum, [...TRACK_CONTINUITY[type]], type);
    assert.equal(key.properties.continuity.default, DEFAULT_TRACK_CONTINUITY[type], type);
    assert.deepEqual(key.required, ['time', 'value']);
    const handles = type === 'bezier' ? '#/$defs/point' : type === 'hermite' ? '#/$defs/number' : undefined;
    assert.equal(key.properties.in?.$ref, handles, type);
    assert.equal(key.properties.out?.$ref, handles, type);
  }
});

/**
 * A small validator for the part of JSON Schema that schema.json uses, to check the schema
 * against documents. Returns the JSON pointers of the failing values.
 */
function validate(value, sch = schema, at = '', errors = []) {
  if (sch.$ref) return validate(value, defs[sch.$ref.slice('#/$defs/'.length)], at, errors);
  const bad = (why) => errors.push(`${at || '/'}: ${why}`);
  const typeOf = (v) => (v === null ? 'null' : Array.isArray(v) ? 'array' : Number.isInteger(v) ? 'integer' : typeof v);
  if (sch.type) {
    const types = [].concat(sch.type), t = typeOf(value);
    if (!types.includes(t) && !(t === 'integer' && types.includes('number'))) { bad(`type ${t}`); return errors; }
  }
  if ('const' in sch && value !== sch.const) bad('const');
  if (sch.enum && !sch.enum.includes(value)) bad('enum');
  if (typeof value === 'number') {
    if (sch.minimum !== undefined && value < sch.minimum) bad('minimum');
    if (sch.maximum !== undefined && value > sch.maximum) bad('maximum');
    if (sch.exclusiveMinimum !== undefined && !(value > sch.exclusiveMinimum)) bad('exclusiveMinimum');
  }
  if (typeof value === 'string') {
    if (sch.minLength !== undefined && value.length < sch.minLength) bad('minLength');
    if (sch.maxLength !== undefined && value.length > sch.maxLength) bad('maxLength');
    if (sch.pattern && !new RegExp(sch.pattern).test(value)) bad('pattern');
  }
  if (Array.isArray(value)) {
    if (sch.minItems !== undefined && value.length < sch.minItems) bad('minItems');
    if (sch.maxItems !== undefined && value.length > sch.maxItems) bad('maxItems');
    if (sch.items) value.forEach((v, i) => validate(v, sch.items, `${at}/${i}`, errors));
  } else if (typeof value === 'object' && value !== null) {
    for (const k of sch.required ?? []) if (!Object.hasOwn(value, k)) bad(`required ${k}`);
    for (const [k, sub] of Object.entries(sch.properties ?? {})) if (Object.hasOwn(value, k)) validate(value[k], sub, `${at}/${k}`, errors);
  }
  for (const part of sch.allOf ?? []) {
    if (part.if && validate(value, part.if, at, []).length === 0) validate(value, part.then, at, errors);
  }
  return errors;
}

test('the schema accepts documents restore() writes: the format.md example and a full fixture', () => {
  const example = JSON.parse(read('format.md').match(/```json\n([\s\S]*?)\n```/)[1]);
  assert.deepEqual(validate(example), []);
  assert.deepEqual(validate(JSON.parse(JSON.stringify(fixture()))), []);
  const d = restore({ format: FORMAT, version: VERSION, curves: [{ id: 'c', keys: [{ p: [0, 0] }] }], scene: { nodes: [{ id: 'a', shape: { curves: ['c'] } }] },
    animation: { tracks: TRACK_TYPES.map((type, i) => ({ node: 'a', channel: CHANNELS[i], type, keys: [{ time: 0, value: 1 }], ...(CHANNELS[i] === 'path' ? { curve: 'c' } : {}) })) } });
  assert.deepEqual(validate(JSON.parse(JSON.stringify(d))), []);
});

test('the schema rejects what restore() rejects where a schema can say it', () => {
  const base = () => JSON.parse(JSON.stringify(fixture()));
  const cases = [
    ['/version', (d) => { d.version = 4; }],
    ['/curves/0/parameterization', (d) => { d.curves[0] = { ...d.curves[0], type: 'catmull-rom', keys: d.curves[0].keys.map((k) => ({ p: k.p })), parameterization: 'spiral' }; }],
    ['/animation/tracks/0/timing', (d) => { d.animation.tracks[0] = { ...d.animation.tracks[0], type: 'bspline', keys: d.animation.tracks[0].keys.map(({ time, value }) => ({ time, value })), timing: 'even' }; }],
    ['/scene/width', (d) => { d.scene.width = 0; }],
    ['/scene/background', (d) => { d.scene.background = 'white'; }],
    ['/scene/nodes/0/opacity', (d) => { d.scene.nodes[0].opacity = 2; }],
    ['/scene/nodes/0/shape/fillRule', (d) => { d.scene.nodes[0].shape.fillRule = 'odd'; }],
    ['/animation/loop', (d) => { d.animation.loop = 'yes'; }],
    ['/animation/tracks/0/channel', (d) => { d.animation.tracks[0].channel = 'skew'; }],
    ['/animation/tracks/1', (d) => { delete d.animation.tracks[1].curve; }],
    ['/animation/tracks/0/keys/0/time', (d) => { d.animation.tracks[0].keys[0].time = 4000; }],
    ['/animation/tracks/0/keys/0/in', (d) => { d.animation.tracks[0].keys[0].in = 3; }],
    ['/animation/tracks/2/keys/0/continuity', (d) => { d.animation.tracks[2].keys[0].continuity = 'C1'; }],
    ['/animation/tracks/0/keys', (d) => { d.animation.tracks[0].keys = []; }],
  ];
  for (const [where, spoil] of cases) {
    const d = base();
    spoil(d);
    const errors = validate(d);
    assert.ok(errors.some((e) => e.startsWith(`${where}: `)), `${where}: ${errors.join('; ') || 'accepted'}`);
    assert.throws(() => restore(d), undefined, `restore() rejects it too (${where})`);
  }
});
