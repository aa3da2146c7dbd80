import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { restore, CONTINUITY, DEFAULT_CONTINUITY, CURVE_TYPES, DEFAULT_STYLE, LIMITS, FORMAT, VERSION } from '../../../src/doc/restore.js';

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
  const anim = schema.properties.animation.properties;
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
