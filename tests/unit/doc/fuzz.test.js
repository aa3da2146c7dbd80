// Issue 10, "Nothing injected": a seeded fuzz of restore(), the one gate into the document. Several
// thousand mutated documents (wrong types, NaN, Infinity, -0, 1e308, deep nesting, huge strings,
// unknown keys, __proto__ / constructor / prototype keys, throwing getters and proxies, truncated
// and corrupted JSON text) each either come out as a valid normal document (restore() of it is the
// same, its JSON round trip is the same, it shares no object with the input, every object in it is
// plain) or are refused with a DocumentError and a message. Nothing else is thrown, nothing is
// polluted, and no case runs away (each is timed against a generous hang bound).
import { test, describe, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { rng, pick, between } from '../helpers.js';
import { restore, DocumentError, LIMITS } from '../../../src/doc/restore.js';

const HANG_MS = 5000; // far above any case here (all take well under 50 ms): a hang detector, not a benchmark
const PROTO_NAMES = Object.getOwnPropertyNames(Object.prototype).sort().join();
const ARRAY_PROTO_NAMES = Object.getOwnPropertyNames(Array.prototype).sort().join();

const b64 = 'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8/5+hHgAHggJ/PchI7wAAAABJRU5ErkJggg==';
/** A document that uses every part of the format: four curve types, paint, a reference image, nodes and tracks of every type. */
const RICH = {
  format: 'spline-studio', version: 2,
  curves: [
    { id: 'c1', name: 'Body', type: 'bezier', closed: true, keys: [{ p: [0, 0], in: [-5, 5], out: [5, -5], continuity: 'C1' }, { p: [50, 0] }, { p: [25, 40], continuity: 'C0' }], style: { stroke: '#FF0000', fill: '#bfdbfe', width: 3, opacity: 0.5, linecap: 'butt', linejoin: 'miter', dash: [4, 2, 1], dashOffset: 2 } },
    { id: 'c2', name: 'Tail', type: 'hermite', keys: [{ p: [0, 0], in: [10, 0], out: [10, 0], continuity: 'G1' }, { p: [30, 10] }] },
    { id: 'c3', type: 'bspline', keys: [{ p: [0, 0] }, { p: [10, 10], continuity: 'C0' }, { p: [20, 0] }, { p: [30, 10] }] },
    { id: 'c4', type: 'catmull-rom', hidden: true, keys: [{ p: [1, 1] }, { p: [2, 3] }, { p: [4, 4] }], style: { fillOpacity: 0.25, strokeOpacity: 0 } },
  ],
  scene: {
    width: 640, height: 480, background: '#fff',
    nodes: [
      { id: 'n1', name: 'Root', shape: { curves: ['c1', 'c2'], fillRule: 'evenodd' }, pivot: [10, 10], translate: [5, 5], rotate: 30, scale: [2, 1], opacity: 0.8 },
      { id: 'n2', parent: 'n1', shape: { curves: ['c3'] }, hidden: true },
      { id: 'n3', parent: 'n2' },
    ],
  },
  animation: {
    duration: 4, fps: 24, loop: false,
    tracks: [
      { id: 't1', node: 'n1', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 2, value: 90, in: [1.5, 90], out: [2.5, 90] }] },
      { id: 't2', node: 'n2', channel: 'translate.x', type: 'hermite', extrapolate: 'loop', keys: [{ time: 0, value: 0, in: 1, out: 1 }, { time: 1, value: 5 }] },
      { id: 't3', node: 'n2', channel: 'opacity', type: 'linear', keys: [{ time: 0, value: 1 }, { time: 3, value: 0 }] },
      { id: 't4', node: 'n3', channel: 'scale.x', type: 'step', extrapolate: 'pingpong', keys: [{ time: 0, value: 1 }, { time: 1, value: 2 }] },
      { id: 't5', node: 'n3', channel: 'scale.y', type: 'catmull-rom', keys: [{ time: 0, value: 1 }, { time: 1, value: 2 }, { time: 2, value: 1 }] },
      { id: 't6', node: 'n1', channel: 'translate.y', type: 'bspline', keys: [{ time: 0, value: 1 }, { time: 1, value: 2 }, { time: 2, value: 1 }] },
      { id: 't7', node: 'n3', channel: 'path', curve: 'c4', orient: true, type: 'linear', keys: [{ time: 0, value: 0 }, { time: 4, value: 1 }] },
    ],
  },
  reference: { src: b64, x: 1, y: 2, width: 100, height: 50, opacity: 0.4, locked: true },
};
const V1 = { format: 'spline-studio', version: 1, curves: [{ keys: [{ p: [0, 0] }, { p: [1, 1] }] }], scene: { nodes: [{ junk: 1 }] }, animation: { duration: 2, fps: 12, tracks: 'anything' } };
// Version 3 too: shape keys and uneven Catmull-Rom timing (morph), trim paths (write-on).
const EXAMPLES = ['bases.json', 'morph.json', 'write-on.json'].map((f) => JSON.parse(readFileSync(new URL(`../../../examples/${f}`, import.meta.url), 'utf8')));
const SEEDS = [RICH, V1, ...EXAMPLES];

// ---- hostile values and mutations ----------------------------------------------------------

/** structuredClone, or {} for what it cannot copy (functions, symbols). */
const clone = (v) => { try { return structuredClone(v); } catch { return {}; } };
const nested = (depth, leaf = 0) => { let v = leaf; for (let i = 0; i < depth; i++) v = [v]; return v; };
// Shared children: 2^depth paths through `depth` objects (a reader that walks everything never ends;
// restore reads only known fields). As JSON text that would be as large, so texts get a chain.
const nestedObject = (depth, shared) => { let v = {}; for (let i = 0; i < depth; i++) v = shared ? { keys: v, p: v } : { keys: v }; return v; };
const HUGE = 'x'.repeat(1 << 20), LONG = 'x'.repeat(1 << 14);
function hostile(r, json = false) {
  return pick(r, [
    () => NaN, () => Infinity, () => -Infinity, () => -0, () => 1e308, () => -1e308, () => 5e-324, () => 1e9 + 1,
    () => 2 ** 53, () => -1, () => 0.5, () => null, () => undefined, () => true, () => false, () => '', () => '0',
    () => 'bezier', () => '#ff0000', () => 'C1', () => '__proto__', () => (json ? LONG : HUGE), () => 'é\u0000\ud800', () => [],
    () => [1], () => [1, 2, 3], () => [NaN, 0], () => ['1', '2'], () => [[0, 0]], () => {}, () => ({ length: 2, 0: 1, 1: 2 }),
    () => nested(1 + Math.floor(r() * (json ? 1000 : 5000))), () => nestedObject(1 + Math.floor(r() * 200), !json),
    () => Array.from({ length: 1 + Math.floor(r() * 50) }, () => ({ p: [r() * 10, r() * 10] })),
    ...(json ? [] : [() => Object.create(null), () => new Date(0), () => new Float64Array(2), () => new Map(), () => Symbol('s'), () => 10n, () => () => 1]),
  ])();
}
const FIELDS = ['format', 'version', 'curves', 'keys', 'p', 'in', 'out', 'continuity', 'type', 'id', 'name', 'style', 'width', 'fill', 'stroke',
  'closed', 'hidden', 'scene', 'nodes', 'parent', 'shape', 'animation', 'tracks', 'time', 'value', 'node', 'channel', 'curve', 'reference',
  'src', 'dash', 'opacity', 'fillRule', '__proto__', 'constructor', 'prototype', 'toString', 'hasOwnProperty', 'valueOf', 'length', 'junk'];

/** Every container (object or array) in a plain JSON value, with its parent chain. */
function containers(v, out = []) {
  if (v !== null && typeof v === 'object' && out.length < 20_000) {
    out.push(v);
    for (const k of Object.keys(v)) containers(v[k], out);
  }
  return out;
}

/** A mutated deep copy of `seed`: 1 to 4 mutations at random places. */
function mutate(seed, r, json = false) {
  const doc = structuredClone(seed);
  const n = 1 + Math.floor(r() * 4);
  for (let m = 0; m < n; m++) {
    const all = containers(doc);
    const at = pick(r, all);
    const keys = Object.keys(at);
    // Copies (of lists, of other parts) only while the document is small: they compound.
    const op = all.length > 2000 ? r() * 0.75 : r();
    if (op < 0.45 && keys.length) at[pick(r, keys)] = hostile(r, json);
    else if (op < 0.6 && keys.length) {
      // Arrays lose an entry, not a slot: a hole is its own (known) bug, pinned below.
      if (Array.isArray(at)) at.splice(Math.floor(r() * at.length), 1); else delete at[pick(r, keys)];
    }
    else if (op < 0.75) at[pick(r, Array.isArray(at) ? FIELDS.filter((f) => f !== 'length') : FIELDS)] = hostile(r, json);
    else if (op < 0.82 && Array.isArray(at) && at.length) at.push(...clone(at.slice(0, 1 + Math.floor(r() * Math.min(at.length, 1000))))); // duplicates (ids too)
    else if (op < 0.88 && keys.length) { const k = pick(r, keys); const other = pick(r, all); at[k] = other === at ? {} : clone(other); }
    else if (op < 0.93 && keys.length) { const v = at[pick(r, keys)]; let x; try { x = pick(r, [String(v), Number(v), [v]]); } catch { x = [v]; } at[pick(r, keys)] = x; } // a value of the wrong type
    else if (keys.length) at[pick(r, keys)] = between(r, -2e9, 2e9);
  }
  return doc;
}

/** JSON text of a mutated document with text-level damage: own __proto__ keys, truncation, flipped characters. */
function mutateText(seed, r) {
  let text = JSON.stringify(mutate(seed, r, true)) ?? 'null';
  const op = r();
  if (op < 0.25) {
    // JSON.parse makes these own keys; restore must never copy them anywhere.
    const key = pick(r, ['__proto__', 'constructor', 'prototype']);
    const payload = pick(r, ['{"polluted":1}', '{"prototype":{"polluted":1}}', '[1,2]', '"x"', 'null']);
    const places = [...text.matchAll(/\{/g)].map((m) => m.index);
    const i = pick(r, places);
    text = `${text.slice(0, i + 1)}"${key}":${payload},${text.slice(i + 1)}`.replace(/,}/g, '}');
  } else if (op < 0.45) text = text.slice(0, Math.floor(r() * text.length));
  else if (op < 0.65) {
    for (let k = 0; k < 1 + r() * 5; k++) {
      const i = Math.floor(r() * text.length);
      text = text.slice(0, i) + pick(r, ['{', '}', '[', ']', '"', ',', ':', '0', '-', 'e', '\\', '\u0000', '\ud800', 'N']) + text.slice(i + 1);
    }
  } else if (op < 0.7) text = `\ufeff${text}`;
  else if (op < 0.75) text = `${'['.repeat(1 + Math.floor(r() * 2000))}`;
  else if (op < 0.8) text = `{"format":"spline-studio","version":2,"curves":[{"keys":${'['.repeat(3000)}${']'.repeat(3000)}}]}`;
  else if (op < 0.85) text = text.replace(/-?\d+(\.\d+)?/, pick(r, ['1e999', '-1e999', '-0', '0.0000000000000000000001', '1E+308', '0x10', 'NaN', 'Infinity']));
  return text;
}

/** Objects whose reading throws: getters, proxies, revoked proxies, cycles. */
function trap(seed, r) {
  const doc = structuredClone(seed);
  // Not the document itself: a trap there is a known bug (below).
  const at = pick(r, containers(doc).slice(1));
  const keys = Object.keys(at);
  const k = keys.length ? pick(r, keys) : 'keys';
  const op = r();
  if (op < 0.3) Object.defineProperty(at, k, { get() { throw new Error('getter that throws'); }, enumerable: true });
  else if (op < 0.5) {
    const inner = at[k] ?? {};
    at[k] = new Proxy(typeof inner === 'object' && inner !== null ? inner : {}, { getOwnPropertyDescriptor() { throw new TypeError('proxy trap'); }, get() { throw new TypeError('proxy get'); } });
  } else if (op < 0.7) { const p = Proxy.revocable({}, {}); p.revoke(); at[k] = p.proxy; } else if (op < 0.85) at[k] = at; // a cycle
  else at[k] = new Proxy([], { get(t, key) { if (key === 'length') return 1e9; return t[key]; } });
  return doc;
}

// ---- the properties --------------------------------------------------------------------------

const difference = (a, b, path = '') => {
  if (Object.is(a, b)) return null;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return path || '(root)';
  if (Array.isArray(a) !== Array.isArray(b)) return path;
  const ka = Object.keys(a), kb = Object.keys(b);
  if (ka.length !== kb.length) return `${path} (keys ${ka} vs ${kb})`;
  for (const k of ka) {
    if (!Object.hasOwn(b, k)) return `${path}.${k} (missing)`;
    const d = difference(a[k], b[k], `${path}.${k}`);
    if (d) return d;
  }
  return null;
};

/** Objects reachable in a plain value (stops at proxies and getters: the input may have them). */
function objectsOf(v, seen = new Set()) {
  if (v === null || typeof v !== 'object' || seen.has(v) || seen.size > 50_000) return seen;
  if (!Array.isArray(v) && Object.getPrototypeOf(v) !== Object.prototype) return seen;
  seen.add(v);
  try { for (const k of Object.keys(v)) { const d = Object.getOwnPropertyDescriptor(v, k); if (d && 'value' in d) objectsOf(d.value, seen); } } catch { /* a proxy */ }
  return seen;
}

const stats = { cases: 0, accepted: 0, refused: 0, slowest: 0, kinds: new Map() };
after(() => {
  console.log(`fuzz: ${stats.cases} cases, ${stats.accepted} accepted, ${stats.refused} refused, slowest ${stats.slowest.toFixed(1)} ms; refusals by kind ${JSON.stringify(Object.fromEntries(stats.kinds))}`);
});

/** Runs one case: accepted as a valid normal document, or refused with a DocumentError. */
function check(input, label) {
  stats.cases++;
  const t0 = performance.now();
  let out, error = null;
  try { out = restore(input); } catch (err) { error = err; }
  const ms = performance.now() - t0;
  stats.slowest = Math.max(stats.slowest, ms);
  assert.ok(ms < HANG_MS, `${label}: restore() took ${ms.toFixed(0)} ms`);
  if (error) {
    assert.ok(error instanceof DocumentError, `${label}: threw ${error?.name}: ${error?.message} (${error?.stack?.split('\n')[1]})`);
    assert.equal(typeof error.message, 'string');
    assert.ok(error.message.length > 0, `${label}: an empty message`);
    assert.ok(['not-ours', 'newer', 'invalid', 'syntax'].includes(error.kind), `${label}: kind ${error.kind}`);
    stats.refused++;
    stats.kinds.set(error.kind, (stats.kinds.get(error.kind) ?? 0) + 1);
    return null;
  }
  stats.accepted++;
  const again = restore(out);
  assert.equal(difference(again, out), null, `${label}: restore() of the output differs at ${difference(again, out)}`);
  const text = JSON.stringify(out);
  assert.equal(difference(JSON.parse(text), out), null, `${label}: the JSON round trip differs at ${difference(JSON.parse(text), out)}`);
  assert.equal(difference(restore(text), out), null, `${label}: restore() of the JSON text differs`);
  const mine = objectsOf(out);
  for (const o of mine) {
    const proto = Object.getPrototypeOf(o);
    assert.ok(proto === Object.prototype || proto === Array.prototype, `${label}: an object with another prototype`);
    assert.ok(!Object.hasOwn(o, '__proto__'), `${label}: an own __proto__ key reached the output`);
  }
  if (typeof input !== 'string') for (const o of objectsOf(input)) assert.ok(!mine.has(o), `${label}: the output shares an object with the input`);
  return out;
}

function unpolluted(label) {
  assert.equal(Object.getOwnPropertyNames(Object.prototype).sort().join(), PROTO_NAMES, `${label}: Object.prototype changed`);
  assert.equal(Object.getOwnPropertyNames(Array.prototype).sort().join(), ARRAY_PROTO_NAMES, `${label}: Array.prototype changed`);
  assert.equal(({}).polluted, undefined);
  assert.equal([].polluted, undefined);
  assert.equal(Object.getPrototypeOf({}), Object.prototype);
}

describe('restore() under fuzzing (seeded)', () => {
  test('the seed documents themselves are accepted', () => {
    for (const seed of SEEDS) assert.ok(check(seed, 'seed'));
    assert.equal(check(RICH, 'rich').reference.src, b64);
  });

  test('1,100 mutated document objects: valid and normal, or a DocumentError', () => {
    const r = rng(101);
    for (let i = 0; i < 1100; i++) check(mutate(pick(r, SEEDS), r), `object case ${i}`);
    unpolluted('objects');
  });

  test('750 mutated JSON texts (own __proto__/constructor/prototype keys, truncated, corrupted, deep)', () => {
    const r = rng(202);
    for (let i = 0; i < 750; i++) {
      const text = mutateText(pick(r, SEEDS), r);
      const out = check(text, `text case ${i}: ${text.slice(0, 80)}`);
      if (out && /"(?:__proto__|constructor|prototype)"/.test(text)) {
        assert.doesNotMatch(JSON.stringify(out), /"__proto__"|"prototype"|"constructor"/, `text case ${i}: a prototype key reached the output`);
      }
    }
    unpolluted('texts');
  });

  test('200 inputs whose reading throws (getters, proxies, revoked proxies, cycles): a DocumentError each', () => {
    const r = rng(303);
    for (let i = 0; i < 200; i++) check(trap(pick(r, SEEDS), r), `trap case ${i}`);
    unpolluted('traps');
  });

  test('not a document at all, and inputs at and past the size limits', () => {
    for (const v of [undefined, null, 0, NaN, '', ' ', '{}', '[]', 'null', '"spline-studio"', [], {}, () => 1, Symbol('x'), 10n]) {
      check(v, `not a document: ${String(typeof v === 'symbol' ? 'symbol' : v)}`);
    }
    // Deep and huge in one piece each (the fuzz above keeps them small, to stay quick).
    check('['.repeat(200_000), 'unclosed nesting 200,000 deep');
    check(`{"format":"spline-studio","version":2,"curves":[{"keys":${'['.repeat(100_000)}${']'.repeat(100_000)}}]}`, 'keys nested 100,000 deep');
    check(JSON.stringify({ format: 'spline-studio', version: 2, curves: [{ name: HUGE, keys: [{ p: [0, 0] }] }] }), 'a 1 MiB name');
    check(JSON.stringify({ format: 'spline-studio', version: 2, curves: [{ keys: [{ p: [0, 0] }] }], junk: Object.fromEntries(Array.from({ length: 100_000 }, (_, i) => [`k${i}`, i])) }), 'an unknown object of 100,000 keys');
    check({ format: 'spline-studio', version: 2, curves: [{ keys: [{ p: [0, 0] }] }], scene: nestedObject(60, true) }, 'a shared structure of 2^60 paths');
    const over = ' '.repeat(LIMITS.maxInputBytes + 1);
    assert.throws(() => restore(over), (e) => e instanceof DocumentError && /larger than 64 MiB/.test(e.message));
    check({ format: 'spline-studio', version: 2, curves: { length: LIMITS.maxCurves + 1 } }, 'array-like curves');
    check({ format: 'spline-studio', version: 2, curves: new Array(LIMITS.maxCurves + 1) }, 'too many curves (holes)');
    check({ format: 'spline-studio', version: 2, curves: [{ keys: new Array(LIMITS.maxKeys + 1).fill({ p: [0, 0] }) }] }, 'too many keys');
    check({ format: 'spline-studio', version: 2, curves: [{ keys: [{ p: [0, 0] }], name: 'n'.repeat(LIMITS.maxNameLength + 1) }] }, 'long name');
    check({ format: 'spline-studio', version: 1e308, curves: [] }, 'version 1e308');
    check({ format: 'spline-studio', version: 2 ** 53 + 2, curves: [] }, 'version past 2^53');
    check({ format: 'spline-studio', version: -0, curves: [] }, 'version -0');
    unpolluted('limits');
    assert.ok(stats.cases >= 2000, `${stats.cases} cases`);
  });
});

// Bugs the fuzz found in restore.js and scene.js (not this helper's files): pinned here, reported.
describe('known bugs of restore() found by the fuzz', () => {
  const quiet = (fn) => { try { return fn(); } catch (err) { return err; } };

  test('a top-level proxy whose property descriptor throws gives a DocumentError', () => {
    const err = quiet(() => restore(new Proxy({}, { getOwnPropertyDescriptor() { throw new Error('trap'); } })));
    assert.ok(err instanceof DocumentError, `${err?.name}: ${err?.message}`);
  });

  test('an id read twice is checked as it is used', () => {
    let reads = 0;
    const curve = { keys: [{ p: [0, 0] }] };
    Object.defineProperty(curve, 'id', { get: () => (reads++ === 0 ? undefined : ''), enumerable: true });
    const out = quiet(() => restore({ format: 'spline-studio', version: 2, curves: [curve] }));
    if (!(out instanceof Error)) assert.doesNotThrow(() => restore(out), 'the output is valid');
  });

  test('an array with a hole is refused or read as a list without holes', () => {
    const curves = ['c1', 'c2'];
    delete curves[1];
    const out = quiet(() => restore({ format: 'spline-studio', version: 2, curves: [{ id: 'c1', keys: [{ p: [0, 0] }] }], scene: { nodes: [{ id: 'n', shape: { curves } }] } }));
    if (!(out instanceof Error)) assert.doesNotThrow(() => restore(JSON.stringify(out)), 'its JSON opens again');
  });

  test('a message quotes at most a short part of a bad value', () => {
    const huge = 'x'.repeat(1 << 20);
    const err = quiet(() => restore({ format: 'spline-studio', version: 2, scene: { nodes: [{ id: 'a', parent: huge }] } }));
    assert.ok(err instanceof DocumentError);
    assert.ok(err.message.length < 1000, `a message of ${err.message.length} characters`);
  });
});
