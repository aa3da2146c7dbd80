import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import {
  restore, migrate, DocumentError, FORMAT, VERSION, LIMITS, CONTINUITY, DEFAULT_CONTINUITY, CURVE_TYPES, MIGRATIONS,
} from '../../../src/doc/restore.js';
import { createDocument, defaultStyle, newCurveId, documentKey, makeCurve } from '../../../src/doc/document.js';
import { CURVE_TYPES as BASIS_TYPES } from '../../../src/splines/bases.js';

const doc = (fields = {}) => ({ format: FORMAT, version: VERSION, ...fields });
const oneCurve = (curve) => doc({ curves: [curve] });
const bezier = (extra = {}) => ({ type: 'bezier', keys: [{ p: [0, 0] }, { p: [10, 0] }], ...extra });

/** Every object and array reachable from v. */
function containers(v, out = new Set()) {
  if (typeof v !== 'object' || v === null || out.has(v)) return out;
  out.add(v);
  for (const k of Object.keys(v)) containers(v[k], out);
  return out;
}

function deepFreeze(v) {
  for (const c of containers(v)) Object.freeze(c);
  return v;
}

function rejects(input, { message, path, kind = 'invalid' }) {
  assert.throws(() => restore(input), (error) => {
    assert.ok(error instanceof DocumentError, `expected a DocumentError, got ${error}`);
    assert.equal(error.kind, kind);
    if (message !== undefined) assert.equal(error.message, message);
    if (path !== undefined) assert.equal(error.path, path);
    if (path) assert.ok(error.message.startsWith(`${path}: `), 'the message starts with the path');
    return true;
  });
}

describe('restore: defaults', () => {
  test('a bare document gets empty curves, scene and default animation', () => {
    assert.deepEqual(restore(doc()), {
      format: 'spline-studio', version: 3, curves: [],
      scene: { width: 1280, height: 720, background: '#ffffff', nodes: [] },
      animation: { duration: 5, fps: 30, loop: true, tracks: [] },
    });
  });

  test('a curve with only keys gets id, name, type bezier, open, visible and the default style', () => {
    const out = restore(oneCurve({ keys: [{ p: [1, 2] }] }));
    assert.deepEqual(out.curves[0], {
      id: 'c1', name: 'Curve 1', type: 'bezier', closed: false, hidden: false,
      keys: [{ p: [1, 2], in: [1, 2], out: [1, 2], continuity: 'C1' }],
      style: { stroke: '#1f2937', fill: 'none', width: 2 },
    });
  });

  test('bezier handles default to copies of p, not p itself', () => {
    const k = restore(oneCurve({ keys: [{ p: [3, 4] }] })).curves[0].keys[0];
    assert.notEqual(k.in, k.p);
    assert.notEqual(k.out, k.p);
    assert.notEqual(k.in, k.out);
  });

  test('hermite rates default to [0, 0]', () => {
    const k = restore(oneCurve({ type: 'hermite', keys: [{ p: [3, 4] }] })).curves[0].keys[0];
    assert.deepEqual(k, { p: [3, 4], in: [0, 0], out: [0, 0], continuity: 'C1' });
  });

  test('bspline and catmull-rom keys drop in and out', () => {
    for (const type of ['bspline', 'catmull-rom']) {
      const k = restore(oneCurve({ type, keys: [{ p: [1, 1], in: [9, 9], out: 'junk' }] })).curves[0].keys[0];
      assert.deepEqual(k, { p: [1, 1], continuity: DEFAULT_CONTINUITY[type] });
    }
  });

  test('default names count curves from 1; generated ids skip ids in use anywhere', () => {
    const out = restore(doc({ curves: [bezier(), bezier({ id: 'c1' }), bezier(), bezier({ id: 'c3', name: 'Mine' })] }));
    assert.deepEqual(out.curves.map((c) => [c.id, c.name]), [['c2', 'Curve 1'], ['c1', 'Curve 2'], ['c4', 'Curve 3'], ['c3', 'Mine']]);
  });

  test('each style field has its own default and colours are lower-cased', () => {
    const out = restore(oneCurve(bezier({ style: { stroke: '#ABCDEF', width: 0 } })));
    assert.deepEqual(out.curves[0].style, { stroke: '#abcdef', fill: 'none', width: 0 });
  });

  test('every colour form is accepted', () => {
    for (const c of ['none', '#abc', '#ABCD', '#a1b2c3', '#A1B2C3D4']) {
      assert.equal(restore(oneCurve(bezier({ style: { fill: c } }))).curves[0].style.fill, c.toLowerCase());
    }
  });

  test('negative zero becomes zero', () => {
    const k = restore('{"format":"spline-studio","version":1,"curves":[{"keys":[{"p":[-0,0],"out":[0,-0]}]}]}').curves[0].keys[0];
    assert.ok(Object.is(k.p[0], 0) && Object.is(k.out[1], 0));
  });

  test('unknown fields are dropped at every level', () => {
    const out = restore(doc({
      extra: 1,
      curves: [{ keys: [{ p: [0, 0], weight: 2 }], tag: 'x', style: { pattern: [1, 2] } }],
      scene: { nodes: [], camera: {} },
      animation: { loop: false, speed: 2 },
    }));
    assert.deepEqual(Object.keys(out), ['format', 'version', 'curves', 'scene', 'animation']);
    assert.deepEqual(Object.keys(out.curves[0]), ['id', 'name', 'type', 'closed', 'hidden', 'keys', 'style']);
    assert.deepEqual(Object.keys(out.curves[0].keys[0]), ['p', 'in', 'out', 'continuity']);
    assert.deepEqual(Object.keys(out.curves[0].style), ['stroke', 'fill', 'width']);
    assert.deepEqual(out.scene, { width: 1280, height: 720, background: '#ffffff', nodes: [] });
    assert.deepEqual(out.animation, { duration: 5, fps: 30, loop: false, tracks: [] });
  });

  test('a BOM before the JSON text is ignored', () => {
    assert.equal(restore(`\uFEFF${JSON.stringify(doc())}`).version, 3);
  });
});

const V = 'spline-studio';
const BAD = [
  // [what, input, path, message after the path]
  ['version missing', { format: V }, 'version', 'missing; expected an integer version number'],
  ['version not an integer', { format: V, version: 1.5 }, 'version', 'expected an integer version number'],
  ['version a string', { format: V, version: '1' }, 'version', 'expected an integer version number'],
  ['version 0', { format: V, version: 0 }, 'version', 'expected 1 or more, got 0'],
  ['curves not an array', doc({ curves: {} }), 'curves', 'expected an array'],
  ['curve not an object', doc({ curves: [bezier(), 7] }), 'curves[1]', 'expected an object'],
  ['id empty', oneCurve(bezier({ id: '' })), 'curves[0].id', 'expected a non-empty string'],
  ['id a number', oneCurve(bezier({ id: 1 })), 'curves[0].id', 'expected a non-empty string'],
  ['id too long', oneCurve(bezier({ id: 'x'.repeat(65) })), 'curves[0].id', 'longer than 64 characters'],
  ['id duplicate', doc({ curves: [bezier({ id: 'c1' }), bezier(), bezier(), bezier({ id: 'c1' })] }), 'curves[3].id', 'duplicate id "c1"'],
  ['name not a string', oneCurve(bezier({ name: 5 })), 'curves[0].name', 'expected a string'],
  ['name too long', oneCurve(bezier({ name: 'n'.repeat(201) })), 'curves[0].name', 'longer than 200 characters'],
  ['type unknown', oneCurve(bezier({ type: 'nurbs' })), 'curves[0].type', 'expected one of "hermite", "bezier", "bspline", "catmull-rom"'],
  ['type null', oneCurve(bezier({ type: null })), 'curves[0].type', 'expected one of "hermite", "bezier", "bspline", "catmull-rom"'],
  ['type an object that prints as bezier', oneCurve(bezier({ type: { toString: () => 'bezier' } })), 'curves[0].type', 'expected one of "hermite", "bezier", "bspline", "catmull-rom"'],
  ['closed not boolean', oneCurve(bezier({ closed: 'yes' })), 'curves[0].closed', 'expected true or false'],
  ['hidden not boolean', oneCurve(bezier({ hidden: 0 })), 'curves[0].hidden', 'expected true or false'],
  ['keys missing', oneCurve({ type: 'bezier' }), 'curves[0].keys', 'missing; expected an array of at least 1 key'],
  ['keys not an array', oneCurve(bezier({ keys: { 0: { p: [0, 0] } } })), 'curves[0].keys', 'expected an array of at least 1 key'],
  ['keys empty', oneCurve(bezier({ keys: [] })), 'curves[0].keys', 'expected at least 1 key'],
  ['key not an object', oneCurve(bezier({ keys: [{ p: [0, 0] }, [1, 2]] })), 'curves[0].keys[1]', 'expected an object'],
  ['p missing', oneCurve(bezier({ keys: [{ in: [0, 0] }] })), 'curves[0].keys[0].p', 'missing; expected a point [x, y]'],
  ['p one number', oneCurve(bezier({ keys: [{ p: [1] }] })), 'curves[0].keys[0].p', 'expected a point [x, y] (an array of 2 numbers)'],
  ['p three numbers', oneCurve(bezier({ keys: [{ p: [1, 2, 3] }] })), 'curves[0].keys[0].p', 'expected a point [x, y] (an array of 2 numbers)'],
  ['p an object', oneCurve(bezier({ keys: [{ p: { x: 1, y: 2 } }] })), 'curves[0].keys[0].p', 'expected a point [x, y] (an array of 2 numbers)'],
  ['coordinate NaN', doc({ curves: [bezier(), bezier(), { keys: [0, 1, 2, 3, 4, 5].map((i) => ({ p: [i, i === 5 ? NaN : 0] })) }] }), 'curves[2].keys[5].p[1]', 'expected a finite number'],
  ['coordinate Infinity', oneCurve(bezier({ keys: [{ p: [Infinity, 0] }] })), 'curves[0].keys[0].p[0]', 'expected a finite number'],
  ['coordinate -Infinity in out', oneCurve(bezier({ keys: [{ p: [0, 0], out: [0, -Infinity] }] })), 'curves[0].keys[0].out[1]', 'expected a finite number'],
  ['coordinate a string', oneCurve(bezier({ keys: [{ p: ['1', 0] }] })), 'curves[0].keys[0].p[0]', 'expected a finite number'],
  ['coordinate null', oneCurve(bezier({ keys: [{ p: [0, 0], in: [null, 0] }] })), 'curves[0].keys[0].in[0]', 'expected a finite number'],
  ['coordinate a hole', oneCurve(bezier({ keys: [{ p: [, 0] }] })), 'curves[0].keys[0].p[0]', 'expected a finite number'],
  ['coordinate absurd', oneCurve(bezier({ keys: [{ p: [0, 1e10] }] })), 'curves[0].keys[0].p[1]', 'magnitude above 1e9'],
  ['hermite rate absurd', oneCurve({ type: 'hermite', keys: [{ p: [0, 0], in: [-1.5e9, 0] }] }), 'curves[0].keys[0].in[0]', 'magnitude above 1e9'],
  ['handle not a point', oneCurve(bezier({ keys: [{ p: [0, 0], in: 3 }] })), 'curves[0].keys[0].in', 'expected a point [x, y] (an array of 2 numbers)'],
  ['handle null', oneCurve(bezier({ keys: [{ p: [0, 0], out: null }] })), 'curves[0].keys[0].out', 'expected a point [x, y] (an array of 2 numbers)'],
  ['style not an object', oneCurve(bezier({ style: 'red' })), 'curves[0].style', 'expected an object'],
  ['stroke a colour name', oneCurve(bezier({ style: { stroke: 'red' } })), 'curves[0].style.stroke', 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)'],
  ['fill five hex digits', oneCurve(bezier({ style: { fill: '#12345' } })), 'curves[0].style.fill', 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)'],
  ['fill markup', oneCurve(bezier({ style: { fill: '#fff"><script>' } })), 'curves[0].style.fill', 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)'],
  ['width a string', oneCurve(bezier({ style: { width: '2' } })), 'curves[0].style.width', 'expected a finite number'],
  ['width NaN', oneCurve(bezier({ style: { width: NaN } })), 'curves[0].style.width', 'expected a finite number'],
  ['width negative', oneCurve(bezier({ style: { width: -1 } })), 'curves[0].style.width', 'expected a number from 0 to 1000'],
  ['width too big', oneCurve(bezier({ style: { width: 1001 } })), 'curves[0].style.width', 'expected a number from 0 to 1000'],
  ['scene not an object', doc({ scene: [] }), 'scene', 'expected an object'],
  ['nodes not an array', doc({ scene: { nodes: {} } }), 'scene.nodes', 'expected an array'],
  ['animation not an object', doc({ animation: 5 }), 'animation', 'expected an object'],
  ['duration 0', doc({ animation: { duration: 0 } }), 'animation.duration', 'expected seconds above 0 and at most 3600'],
  ['duration too long', doc({ animation: { duration: 3601 } }), 'animation.duration', 'expected seconds above 0 and at most 3600'],
  ['duration Infinity', doc({ animation: { duration: Infinity } }), 'animation.duration', 'expected a finite number'],
  ['fps fractional', doc({ animation: { fps: 29.97 } }), 'animation.fps', 'expected an integer from 1 to 240'],
  ['fps 0', doc({ animation: { fps: 0 } }), 'animation.fps', 'expected an integer from 1 to 240'],
  ['fps 241', doc({ animation: { fps: 241 } }), 'animation.fps', 'expected an integer from 1 to 240'],
  ['tracks not an array', doc({ animation: { tracks: 'none' } }), 'animation.tracks', 'expected an array'],
];

describe('restore: bad values are rejected with the path', () => {
  for (const [what, input, path, reason] of BAD) {
    test(`${what}: "${path}: ${reason}"`, () => rejects(input, { path, message: `${path}: ${reason}` }));
  }

  test('too many curves', () => {
    const curves = new Array(LIMITS.maxCurves + 1).fill(bezier());
    rejects(doc({ curves }), { path: 'curves', message: 'curves: 10001 curves, more than the limit of 10000' });
  });

  test('too many keys', () => {
    const keys = new Array(LIMITS.maxKeys + 1).fill({ p: [0, 0] });
    rejects(oneCurve({ keys }), { path: 'curves[0].keys', message: 'curves[0].keys: 200001 keys, more than the limit of 200000' });
  });

  test('a text over 64 MiB is refused before parsing', () => {
    rejects(' '.repeat(LIMITS.maxInputBytes + 1), { path: '', message: 'input larger than 64 MiB' });
  });

  test('the 64 MiB limit counts UTF-8 bytes, not characters', () => {
    const text = `{"format":"spline-studio","version":1,"x":"${'€'.repeat(Math.ceil(LIMITS.maxInputBytes / 3))}"}`;
    assert.ok(text.length < LIMITS.maxInputBytes);
    rejects(text, { path: '', message: 'input larger than 64 MiB' });
  });

  test('invalid JSON text is kind syntax and carries the parser message', () => {
    let parserMessage;
    try { JSON.parse('{"format": '); } catch (e) { parserMessage = e.message; }
    rejects('{"format": ', { kind: 'syntax', path: '', message: `not valid JSON: ${parserMessage}` });
  });

  test('a rejected input leaves it as it was', () => {
    const input = oneCurve(bezier({ keys: [{ p: [0, 0] }, { p: [NaN, 0] }] }));
    const before = structuredClone(input);
    assert.throws(() => restore(input), DocumentError);
    assert.deepEqual(input, before);
  });
});

describe('restore: not ours and newer are distinct kinds', () => {
  const NOT_OURS = [
    ['another format', { format: 'excalidraw', version: 1 }],
    ['no format', { version: 1, curves: [] }],
    ['an array', [{ format: V, version: 1 }]],
    ['null', null],
    ['a number', 42],
    ['JSON text of a string', '"spline-studio"'],
    ['a format inherited, not own', Object.create({ format: V, version: 1 })],
  ];
  for (const [what, input] of NOT_OURS) {
    test(`${what} is not-ours`, () => rejects(input, { kind: 'not-ours', path: '', message: 'not a Spline Studio document' }));
  }

  test('a newer version is kind newer and says which version', () => {
    rejects({ format: V, version: 4, curves: 'whatever version 4 means' }, {
      kind: 'newer', path: '',
      message: 'made by a newer version of Spline Studio (version 4); this app reads up to version 3',
    });
  });

  test('a broken document of our format is invalid, neither not-ours nor newer', () => {
    rejects({ format: V, version: 1, curves: 3 }, { kind: 'invalid' });
  });
});

describe('restore: continuity per type', () => {
  test('the tables', () => {
    assert.deepEqual(CONTINUITY, {
      hermite: ['C0', 'G1', 'C1'], bezier: ['C0', 'G1', 'C1', 'G2'], bspline: ['C0', 'C2'], 'catmull-rom': ['C0', 'C1'],
    });
    assert.deepEqual(DEFAULT_CONTINUITY, { hermite: 'C1', bezier: 'C1', bspline: 'C2', 'catmull-rom': 'C1' });
    assert.deepEqual(CURVE_TYPES, BASIS_TYPES, 'the document types are the types the splines evaluate');
  });

  for (const type of CURVE_TYPES) {
    test(`${type}: every allowed value is kept, the default is ${DEFAULT_CONTINUITY[type]}`, () => {
      const keys = [...CONTINUITY[type].map((continuity, i) => ({ p: [i, 0], continuity })), { p: [9, 9] }];
      const out = restore(oneCurve({ type, keys })).curves[0].keys.map((k) => k.continuity);
      assert.deepEqual(out, [...CONTINUITY[type], DEFAULT_CONTINUITY[type]]);
    });

    const refused = ['C0', 'G1', 'C1', 'C2', 'c1', 'smooth', null, 1].filter((c) => !CONTINUITY[type].includes(c));
    test(`${type}: ${refused.map(String).join(', ')} are refused, listing the allowed values`, () => {
      for (const continuity of refused) {
        rejects(oneCurve({ type, keys: [{ p: [0, 0] }, { p: [1, 0], continuity }] }), {
          path: 'curves[0].keys[1].continuity',
          message: `curves[0].keys[1].continuity: expected one of ${CONTINUITY[type].map((c) => `"${c}"`).join(', ')} for a ${type} curve`,
        });
      }
    });
  }
});

describe('restore: __proto__ and other hostile keys', () => {
  const PROTO = '{"__proto__": {"polluted": 1}, "constructor": {"prototype": {"polluted": 1}}, "prototype": 1}';
  const NODE = `{"id":"n1","__proto__":{"parent":"n1","polluted":1},"shape":{"__proto__":{"curves":["x"]},"curves":[]},"constructor":2}`;
  const TRACK = `{"node":"n1","channel":"rotate","__proto__":{"type":"step"},"keys":[{"time":0,"value":1,"__proto__":{"in":[9,9],"polluted":1}}]}`;
  const texts = {
    'top level': `{"format":"spline-studio","version":2, "__proto__": {"polluted": 1}, "curves":[]}`,
    'a curve': `{"format":"spline-studio","version":2,"curves":[{"__proto__":{"id":"evil","polluted":1},"keys":[{"p":[0,0]}]}]}`,
    'a key': `{"format":"spline-studio","version":2,"curves":[{"keys":[{"p":[0,0],"__proto__":{"in":[9,9],"polluted":1}}]}]}`,
    'a style': `{"format":"spline-studio","version":2,"curves":[{"keys":[{"p":[0,0]}],"style":{"__proto__":{"stroke":"#fff"}}}]}`,
    'scene and animation': `{"format":"spline-studio","version":2,"scene":${PROTO},"animation":${PROTO}}`,
    'scene nodes': `{"format":"spline-studio","version":2,"scene":{"nodes":[${NODE}]}}`,
    'animation tracks': `{"format":"spline-studio","version":2,"scene":{"nodes":[${NODE}]},"animation":{"tracks":[${TRACK}]}}`,
    'version 1 reserved data': `{"format":"spline-studio","version":1,"scene":{"nodes":[${PROTO}]},"animation":{"tracks":[{"keys":${PROTO}}]}}`,
  };

  for (const [where, text] of Object.entries(texts)) {
    test(`in ${where}: never copied, and Object.prototype stays clean`, () => {
      for (const input of [text, JSON.parse(text)]) {
        const out = restore(input);
        for (const c of containers(out)) {
          assert.ok(!Object.hasOwn(c, '__proto__'), '__proto__ is not an own key');
          assert.ok(!Object.hasOwn(c, 'constructor') && !Object.hasOwn(c, 'prototype'));
          assert.equal(Object.getPrototypeOf(c), Array.isArray(c) ? Array.prototype : Object.prototype);
          assert.equal(c.polluted, undefined);
        }
        assert.equal({}.polluted, undefined);
        assert.equal(Object.prototype.polluted, undefined);
      }
    });
  }

  test('fields inherited through __proto__ are not read as the curve\'s own', () => {
    const out = restore(texts['a curve']);
    assert.equal(out.curves[0].id, 'c1');
    assert.deepEqual(restore(texts['a key']).curves[0].keys[0].in, [0, 0]);
    assert.equal(restore(texts['a style']).curves[0].style.stroke, '#1f2937');
  });

  test('fields inherited through __proto__ are not read as a node\'s, track\'s or key\'s own', () => {
    const out = restore(texts['animation tracks']);
    assert.equal(out.scene.nodes[0].parent, null);
    assert.deepEqual(out.scene.nodes[0].shape.curves, []);
    assert.equal(out.animation.tracks[0].type, 'bezier');
    assert.deepEqual(out.animation.tracks[0].keys[0].in, [0, 1]);
  });
});

describe('restore: purity', () => {
  const rich = () => doc({
    curves: [
      bezier({ id: 'a', keys: [{ p: [0, 0], out: [1, 1] }, { p: [5, 5], in: [4, 4], continuity: 'G1' }] }),
      { type: 'hermite', keys: [{ p: [0, 0], out: [3, 0] }], style: { stroke: '#ABC' } },
      { type: 'bspline', closed: true, keys: [{ p: [0, 0] }, { p: [1, 0], continuity: 'C0', in: [1, 1] }, { p: [1, 1] }] },
      { type: 'catmull-rom', hidden: true, name: 'cr', keys: [{ p: [2, 2] }] },
    ],
    scene: { nodes: [{ id: 'n', shape: { curves: ['a'] }, extra: { list: [1, 'two', null, false] } }, { id: 'm', parent: 'n', pivot: [1, 2] }] },
    animation: {
      duration: 2, fps: 24,
      tracks: [
        { node: 'n', channel: 'rotate', keys: [{ time: 0, value: 1, out: [0.5, 2] }, { time: 1, value: 3 }] },
        { node: 'm', channel: 'path', curve: 'a', type: 'hermite', keys: [{ time: 0, value: 0, out: 2 }] },
      ],
    },
  });

  test('a deep-frozen input restores, and is left deep-equal to a copy of it', () => {
    const input = deepFreeze(rich());
    const before = structuredClone(input);
    const out = restore(input);
    assert.deepEqual(input, before);
    assert.equal(out.curves.length, 4);
  });

  test('the result shares no object or array with the input', () => {
    const input = rich();
    const mine = containers(input);
    for (const c of containers(restore(input))) assert.ok(!mine.has(c));
  });

  test('restore is idempotent: restore(restore(x)) deep-equals restore(x)', () => {
    for (const x of [rich(), doc(), JSON.stringify(rich())]) {
      const once = restore(x);
      assert.deepEqual(restore(once), once);
      assert.deepEqual(restore(JSON.stringify(once)), once, 'and through JSON text');
    }
  });
});

describe('restore: migrations', () => {
  test('the chain runs each step from the document version up to the target', () => {
    const table = {
      1: (d) => ({ ...d, version: 2, steps: [1] }),
      2: (d) => ({ ...d, version: 3, steps: [...d.steps, 2] }),
    };
    const out = migrate({ format: V, version: 1 }, table, 3);
    assert.deepEqual(out, { format: V, version: 3, steps: [1, 2] });
    assert.deepEqual(migrate({ format: V, version: 2, steps: [] }, table, 3).steps, [2]);
  });

  test('a missing step is an error naming the version', () => {
    assert.throws(() => migrate({ format: V, version: 1 }, {}, 2), { path: 'version', message: 'version: no migration from version 1 to 2' });
  });

  test('the current version needs no step', () => {
    const input = doc();
    assert.equal(migrate(input), input);
  });

  test('MIGRATIONS has exactly the steps from versions 1 and 2', () => {
    assert.equal(VERSION, 3);
    assert.deepEqual(Object.keys(MIGRATIONS), ['1', '2']);
  });

  test('version 2: the known fields come through unchanged (uneven Catmull-Rom and B-spline tracks now move smoothly; nothing is added)', () => {
    const v2 = deepFreeze({
      format: V, version: 2, curves: [bezier({ id: 'k', name: 'Kept' })],
      scene: { nodes: [{ id: 'n', name: 'N' }] },
      animation: { duration: 3, tracks: [{ id: 't', node: 'n', channel: 'rotate', type: 'catmull-rom', keys: [{ time: 0, value: 0 }, { time: 1, value: 10 }, { time: 1.25, value: 12 }, { time: 3, value: 30 }] }] },
      unknown: { dropped: true },
    });
    const step = MIGRATIONS[2](v2);
    assert.deepEqual(step, { format: V, version: 3, curves: v2.curves, scene: v2.scene, animation: v2.animation });
    const out = restore(v2);
    assert.equal(out.version, 3);
    assert.deepEqual(out, restore({ ...v2, version: 3 }));
    assert.equal(out.animation.tracks[0].timing, undefined, 'no timing: "uniform" is added');
  });

  test('version 1: reserved nodes and tracks become empty lists; duration, fps and curves are kept', () => {
    const v1 = deepFreeze({
      format: V, version: 1,
      curves: [bezier({ id: 'k', name: 'Kept' })],
      scene: { nodes: [{ id: 'n1', children: [{ id: 'n2' }] }], width: 99 },
      animation: { duration: 12.5, fps: 60, tracks: [{ target: 'k', keys: [{ time: 0, value: [1, 2] }] }], loop: false },
    });
    const out = restore(v1);
    assert.equal(out.version, 3);
    assert.deepEqual(out.curves, restore(doc({ curves: [bezier({ id: 'k', name: 'Kept' })] })).curves);
    assert.deepEqual(out.scene, { width: 1280, height: 720, background: '#ffffff', nodes: [] }, 'width was not a version-1 field');
    assert.deepEqual(out.animation, { duration: 12.5, fps: 60, loop: true, tracks: [] }, 'loop was not a version-1 field');
  });

  test('version 1: what version 1 refused in its reserved data no longer matters; other errors stay', () => {
    const bad = { format: V, version: 1, scene: { nodes: { not: 'a list' } }, animation: { tracks: [{ keys: [{ value: NaN }] }] } };
    assert.deepEqual(restore(bad).animation.tracks, []);
    rejects({ format: V, version: 1, scene: [] }, { path: 'scene', message: 'scene: expected an object' });
    rejects({ format: V, version: 1, animation: { fps: 0 } }, { path: 'animation.fps', message: 'animation.fps: expected an integer from 1 to 240' });
    rejects({ format: V, version: 1, curves: [{ keys: [] }] }, { path: 'curves[0].keys' });
  });

  test('version 1: a minimal document and text with a BOM migrate', () => {
    assert.deepEqual(restore({ format: V, version: 1 }), restore(doc()));
    assert.deepEqual(restore(`\uFEFF{"format":"spline-studio","version":1,"curves":[]}`), restore(doc()));
  });

  test('the examples in examples/ open (version 1, 2 and 3 files)', () => {
    const dir = new URL('../../../examples/', import.meta.url);
    const files = readdirSync(dir).filter((f) => f.endsWith('.json'));
    assert.ok(files.length >= 3);
    for (const f of files) {
      const text = readFileSync(new URL(f, dir), 'utf8');
      const out = restore(text);
      assert.equal(out.version, 3, f);
      assert.equal(out.curves.length, JSON.parse(text).curves.length, f);
      assert.deepEqual(restore(out), out, f);
    }
  });
});

describe('restore: size', () => {
  test('a curve of 200,000 bezier keys restores', (t) => {
    const keys = new Array(200_000);
    for (let i = 0; i < keys.length; i++) keys[i] = { p: [i, i % 7], in: [i - 0.5, 0], out: [i + 0.5, 0], continuity: 'G1' };
    const input = oneCurve({ id: 'big', type: 'bezier', keys });
    const start = performance.now();
    const out = restore(input);
    t.diagnostic(`restore of 200,000 keys: ${(performance.now() - start).toFixed(0)} ms`);
    assert.equal(out.curves[0].keys.length, 200_000);
    assert.deepEqual(out.curves[0].keys[199_999], keys[199_999]);
  });
});

describe('document helpers', () => {
  test('createDocument() is a valid empty document in normal form', () => {
    const d = createDocument();
    assert.deepEqual(d, restore(doc()));
    assert.deepEqual(restore(d), d);
  });

  test('createDocument(curves) fills the curves as restore does', () => {
    const d = createDocument([{ type: 'catmull-rom', keys: [{ p: [1, 2] }] }]);
    assert.deepEqual(d.curves[0], { id: 'c1', name: 'Curve 1', type: 'catmull-rom', closed: false, hidden: false, keys: [{ p: [1, 2], continuity: 'C1' }], style: defaultStyle() });
  });

  test('defaultStyle() returns a new object each time', () => {
    assert.deepEqual(defaultStyle(), { stroke: '#1f2937', fill: 'none', width: 2 });
    assert.notEqual(defaultStyle(), defaultStyle());
  });

  test('newCurveId is the first of c1, c2, ... not in use', () => {
    assert.equal(newCurveId(createDocument()), 'c1');
    assert.equal(newCurveId(createDocument([bezier({ id: 'c1' }), bezier({ id: 'c3' }), bezier({ id: 'x' })])), 'c2');
  });

  test('documentKey gives each type its shape and default continuity', () => {
    assert.deepEqual(documentKey('bezier', [1, 2]), { p: [1, 2], in: [1, 2], out: [1, 2], continuity: 'C1' });
    assert.deepEqual(documentKey('bezier', [1, 2], { out: [3, 2], continuity: 'C0' }), { p: [1, 2], in: [1, 2], out: [3, 2], continuity: 'C0' });
    assert.deepEqual(documentKey('hermite', [1, 2]), { p: [1, 2], in: [0, 0], out: [0, 0], continuity: 'C1' });
    assert.deepEqual(documentKey('bspline', [1, 2], { in: [5, 5] }), { p: [1, 2], continuity: 'C2' });
    assert.deepEqual(documentKey('catmull-rom', [1, 2]), { p: [1, 2], continuity: 'C1' });
    assert.throws(() => documentKey('bspline', [0, 0], { continuity: 'G1' }), RangeError);
    assert.throws(() => documentKey('nurbs', [0, 0]), TypeError);
  });

  test('documentKey copies its points', () => {
    const p = [1, 2];
    const k = documentKey('bezier', p);
    assert.notEqual(k.p, p);
    assert.notEqual(k.in, k.p);
  });

  test('makeCurve: fresh id, next free name, restore-normal, doc unchanged', () => {
    const d = createDocument([bezier({ id: 'c1' }), bezier({ id: 'c2', name: 'Curve 3' })]);
    const before = structuredClone(d);
    const c = makeCurve(d, { type: 'hermite', keys: [[0, 0], { p: [1, 1], out: [2, 0] }], style: { stroke: '#FF0000' } });
    assert.deepEqual(d, before);
    assert.equal(c.id, 'c3');
    assert.equal(c.name, 'Curve 4');
    assert.deepEqual(c.style, { stroke: '#ff0000', fill: 'none', width: 2 });
    const next = { ...d, curves: [...d.curves, c] };
    assert.deepEqual(restore(next), next);
  });

  test('makeCurve needs at least one key', () => {
    assert.throws(() => makeCurve(createDocument(), { keys: [] }), RangeError);
  });
});
