// Version 2: scene nodes and animation tracks as restore() reads them, and checkAnimation().
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore, DocumentError, LIMITS } from '../../../src/doc/restore.js';
import {
  checkAnimation, CHANNELS, TRACK_TYPES, TRACK_CONTINUITY, DEFAULT_TRACK_CONTINUITY, EXTRAPOLATIONS,
} from '../../../src/doc/scene.js';
import { deepFreeze } from '../helpers.js';

const V = 'spline-studio';
const line = (id) => ({ id, type: 'bezier', keys: [{ p: [0, 0] }, { p: [10, 0] }] });
const doc = ({ nodes = [], tracks = [], scene = {}, animation = {} } = {}) => ({
  format: V, version: 2, curves: [line('c1'), line('c2'), line('c3')],
  scene: { ...scene, nodes }, animation: { ...animation, tracks },
});
const node = (id, extra = {}) => ({ id, ...extra });
const track = (extra = {}) => ({ node: 'a', channel: 'rotate', keys: [{ time: 0, value: 0 }], ...extra });
const withTracks = (...tracks) => doc({ nodes: [node('a'), node('b')], tracks });

function rejects(input, path, reason) {
  assert.throws(() => restore(input), (error) => {
    assert.ok(error instanceof DocumentError, `expected a DocumentError, got ${error}`);
    assert.equal(error.kind, 'invalid');
    assert.equal(error.message, `${path}: ${reason}`);
    assert.equal(error.path, path);
    return true;
  });
}

describe('version 2: defaults and normal form', () => {
  test('a node with only an id gets every default', () => {
    const out = restore(doc({ nodes: [node('a'), {}] }));
    assert.deepEqual(out.scene, {
      width: 1280, height: 720, background: '#ffffff',
      nodes: [
        { id: 'a', name: 'Node 1', parent: null, hidden: false, shape: { curves: [], fillRule: null }, pivot: [0, 0], translate: [0, 0], rotate: 0, scale: [1, 1], opacity: 1 },
        { id: 'n1', name: 'Node 2', parent: null, hidden: false, shape: { curves: [], fillRule: null }, pivot: [0, 0], translate: [0, 0], rotate: 0, scale: [1, 1], opacity: 1 },
      ],
    });
  });

  test('generated node and track ids skip ids in use', () => {
    const out = restore(doc({ nodes: [{}, node('n1'), {}], tracks: [{ node: 'n1', channel: 'opacity', keys: [{ time: 0, value: 1 }] }, { id: 't1', node: 'n1', channel: 'rotate', keys: [{ time: 0, value: 1 }] }] }));
    assert.deepEqual(out.scene.nodes.map((n) => n.id), ['n2', 'n1', 'n3']);
    assert.deepEqual(out.animation.tracks.map((t) => t.id), ['t2', 't1']);
  });

  test('a track gets type bezier, extrapolate hold; keys of each type get their fields', () => {
    const out = restore(withTracks(track()));
    assert.deepEqual(out.animation, {
      duration: 5, fps: 30, loop: true,
      tracks: [{ id: 't1', node: 'a', channel: 'rotate', type: 'bezier', extrapolate: 'hold', keys: [{ time: 0, value: 0, in: [0, 0], out: [0, 0], continuity: 'C1' }] }],
    });
    const key = restore(withTracks(track({ keys: [{ time: 1, value: 2, out: [1.5, 3], weight: 3 }] }))).animation.tracks[0].keys[0];
    assert.deepEqual(key, { time: 1, value: 2, in: [1, 2], out: [1.5, 3], continuity: 'C1' }, 'unknown key fields dropped');
  });

  test('hermite slopes default to 0; catmull-rom, bspline, linear and step keys drop in and out', () => {
    const k = (type, key) => restore(withTracks(track({ type, keys: [key] }))).animation.tracks[0].keys[0];
    assert.deepEqual(k('hermite', { time: 1, value: 2 }), { time: 1, value: 2, in: 0, out: 0, continuity: 'C1' });
    assert.deepEqual(k('hermite', { time: 1, value: 2, in: -3, out: 4, continuity: 'G1' }), { time: 1, value: 2, in: -3, out: 4, continuity: 'G1' });
    for (const type of ['catmull-rom', 'bspline', 'linear', 'step']) {
      assert.deepEqual(k(type, { time: 1, value: 2, in: 5, out: [1, 1] }), { time: 1, value: 2, continuity: DEFAULT_TRACK_CONTINUITY[type] }, type);
    }
  });

  test('a path track has curve, orient and offset; other tracks drop them', () => {
    const out = restore(withTracks(track({ channel: 'path', curve: 'c2', type: 'linear' }), track({ curve: 'c1', orient: true, offset: [1, 2] })));
    const [p, r] = out.animation.tracks;
    assert.equal(p.curve, 'c2');
    assert.equal(p.orient, false);
    assert.deepEqual(p.offset, [0, 0]);
    assert.ok(!('curve' in r) && !('orient' in r) && !('offset' in r));
    assert.deepEqual(restore(withTracks(track({ channel: 'path', curve: 'c2', offset: [-4.5, 7] }))).animation.tracks[0].offset, [-4.5, 7]);
  });

  test('the continuity tables, every allowed value kept', () => {
    assert.deepEqual(TRACK_TYPES, ['hermite', 'bezier', 'catmull-rom', 'bspline', 'linear', 'step']);
    assert.deepEqual(CHANNELS, ['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y', 'opacity', 'path', 'trim.start', 'trim.end', 'trim.offset', 'fill.color', 'stroke.color', 'stroke.width', 'fill.opacity', 'stroke.opacity', 'dash.offset']);
    assert.deepEqual(EXTRAPOLATIONS, ['hold', 'loop', 'pingpong']);
    assert.deepEqual(DEFAULT_TRACK_CONTINUITY, { hermite: 'C1', bezier: 'C1', 'catmull-rom': 'C1', bspline: 'C2', linear: 'C0', step: 'C0' });
    for (const type of TRACK_TYPES) {
      const keys = TRACK_CONTINUITY[type].map((continuity, i) => ({ time: i, value: 0, continuity }));
      assert.deepEqual(restore(withTracks(track({ type, keys }))).animation.tracks[0].keys.map((k) => k.continuity), [...TRACK_CONTINUITY[type]]);
    }
  });

  test('a full document is in normal form and restores to itself, through JSON too', () => {
    const input = withTracks(
      track({ id: 'r', keys: [{ time: -1, value: 0, in: [-2, 5], out: [-0.5, 0] }, { time: 2, value: 90, in: [1, 90], out: [2, 90], continuity: 'G1' }] }),
      track({ id: 'p', node: 'b', channel: 'path', curve: 'c3', orient: true, type: 'hermite', extrapolate: 'pingpong', keys: [{ time: 0, value: 0, out: 0.5 }, { time: 4000 - 400, value: 1 }] }),
    );
    input.scene = { width: 1920, height: 1080, background: '#ABC', nodes: [node('a', { shape: { curves: ['c1', 'c2'], fillRule: 'evenodd' }, rotate: -30, opacity: 0.5 }), node('b', { parent: 'a', hidden: true, scale: [2, -1] })] };
    input.animation.loop = false;
    const once = restore(deepFreeze(input));
    assert.equal(once.scene.background, '#abc');
    assert.deepEqual(restore(once), once);
    assert.deepEqual(restore(JSON.stringify(once)), once);
  });

  test('times may lie outside [0, duration] but within ±3600 s; path values are any finite number', () => {
    const keys = [{ time: -3600, value: -2 }, { time: 0.001, value: 1e9 }, { time: 3600, value: 7 }];
    const out = restore(withTracks(track({ channel: 'path', curve: 'c1', type: 'step', keys })));
    assert.deepEqual(out.animation.tracks[0].keys.map((k) => k.time), [-3600, 0.001, 3600]);
  });

  test('a parent may come after its child; a deep chain is fine', () => {
    const nodes = [node('x', { parent: 'y' }), node('y')];
    for (let i = 0; i < 500; i++) nodes.push(node(`d${i}`, { parent: i ? `d${i - 1}` : null }));
    assert.equal(restore(doc({ nodes })).scene.nodes.length, 502);
  });

  test('bezier handles exactly at the neighbouring key times are inside their spans', () => {
    const keys = [{ time: 0, value: 0, out: [1, 5] }, { time: 1, value: 1, in: [0, -5], out: [2, 3] }, { time: 2, value: 0, in: [1, 1] }];
    assert.equal(restore(withTracks(track({ keys }))).animation.tracks[0].keys.length, 3);
  });

  test('a track of 200,000 keys restores', () => {
    const keys = Array.from({ length: LIMITS.maxKeys }, (_, i) => ({ time: i / 100 - 1000, value: i % 7, in: [i / 100 - 1000.001, 0], out: [i / 100 - 999.999, 0] }));
    assert.equal(restore(withTracks(track({ keys }))).animation.tracks[0].keys.length, LIMITS.maxKeys);
  });
});

const T = 'animation.tracks[0]';
const BAD = [
  ['scene width 0', doc({ scene: { width: 0 } }), 'scene.width', 'expected an integer from 1 to 16384'],
  ['scene height fractional', doc({ scene: { height: 720.5 } }), 'scene.height', 'expected an integer from 1 to 16384'],
  ['scene width too large', doc({ scene: { width: 16385 } }), 'scene.width', 'expected an integer from 1 to 16384'],
  ['scene background a name', doc({ scene: { background: 'white' } }), 'scene.background', 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)'],
  ['node not an object', doc({ nodes: [node('a'), 'b'] }), 'scene.nodes[1]', 'expected an object'],
  ['node id empty', doc({ nodes: [node('')] }), 'scene.nodes[0].id', 'expected a non-empty string'],
  ['node id too long', doc({ nodes: [node('n'.repeat(65))] }), 'scene.nodes[0].id', 'longer than 64 characters'],
  ['node id duplicate', doc({ nodes: [node('a'), node('b'), node('a')] }), 'scene.nodes[2].id', 'duplicate node id "a"'],
  ['node name too long', doc({ nodes: [node('a', { name: 'x'.repeat(201) })] }), 'scene.nodes[0].name', 'longer than 200 characters'],
  ['node parent unknown', doc({ nodes: [node('a'), node('b', { parent: 'zz' })] }), 'scene.nodes[1].parent', 'unknown node "zz"'],
  ['node parent a number', doc({ nodes: [node('a', { parent: 1 })] }), 'scene.nodes[0].parent', 'expected a node id or null'],
  ['node its own parent', doc({ nodes: [node('a', { parent: 'a' })] }), 'scene.nodes[0].parent', 'parent cycle "a" -> "a"'],
  ['parent cycle', doc({ nodes: [node('top'), node('a', { parent: 'c' }), node('b', { parent: 'a' }), node('c', { parent: 'b' })] }), 'scene.nodes[1].parent', 'parent cycle "a" -> "c" -> "b" -> "a"'],
  ['hidden not boolean', doc({ nodes: [node('a', { hidden: 'no' })] }), 'scene.nodes[0].hidden', 'expected true or false'],
  ['shape not an object', doc({ nodes: [node('a', { shape: ['c1'] })] }), 'scene.nodes[0].shape', 'expected an object'],
  ['shape curves not a list', doc({ nodes: [node('a', { shape: { curves: 'c1' } })] }), 'scene.nodes[0].shape.curves', 'expected an array of curve ids'],
  ['shape curve unknown', doc({ nodes: [node('a', { shape: { curves: ['c1', 'c9'] } })] }), 'scene.nodes[0].shape.curves[1]', 'unknown curve "c9"'],
  ['shape curve not a string', doc({ nodes: [node('a', { shape: { curves: [1] } })] }), 'scene.nodes[0].shape.curves[0]', 'expected a curve id (a string)'],
  ['curve in two nodes', doc({ nodes: [node('a', { shape: { curves: ['c1'] } }), node('b', { shape: { curves: ['c2', 'c1'] } })] }), 'scene.nodes[1].shape.curves[1]', 'curve "c1" is already in node "a"'],
  ['curve twice in a node', doc({ nodes: [node('a', { shape: { curves: ['c1', 'c1'] } })] }), 'scene.nodes[0].shape.curves[1]', 'curve "c1" is listed twice'],
  ['fillRule unknown', doc({ nodes: [node('a', { shape: { fillRule: 'odd' } })] }), 'scene.nodes[0].shape.fillRule', 'expected "nonzero", "evenodd" or null'],
  ['pivot one number', doc({ nodes: [node('a', { pivot: [1] })] }), 'scene.nodes[0].pivot', 'expected a point [x, y] (an array of 2 numbers)'],
  ['translate NaN', doc({ nodes: [node('a', { translate: [0, NaN] })] }), 'scene.nodes[0].translate[1]', 'expected a finite number'],
  ['scale absurd', doc({ nodes: [node('a', { scale: [2e9, 1] })] }), 'scene.nodes[0].scale[0]', 'magnitude above 1e9'],
  ['rotate a string', doc({ nodes: [node('a', { rotate: '90' })] }), 'scene.nodes[0].rotate', 'expected a finite number'],
  ['opacity above 1', doc({ nodes: [node('a', { opacity: 1.5 })] }), 'scene.nodes[0].opacity', 'expected a number from 0 to 1'],
  ['opacity NaN', doc({ nodes: [node('a', { opacity: NaN })] }), 'scene.nodes[0].opacity', 'expected a number from 0 to 1'],
  ['loop not boolean', doc({ animation: { loop: 1 } }), 'animation.loop', 'expected true or false'],
  ['track not an object', withTracks(null), T, 'expected an object'],
  ['track id duplicate', withTracks(track({ id: 'x' }), track({ id: 'x', channel: 'opacity' })), 'animation.tracks[1].id', 'duplicate track id "x"'],
  ['track node missing', withTracks(track({ node: undefined })), `${T}.node`, 'missing; expected a node id'],
  ['track node unknown', withTracks(track({ node: 'zz' })), `${T}.node`, 'unknown node "zz"'],
  ['track channel missing', withTracks(track({ channel: undefined })), `${T}.channel`, 'missing; expected one of "translate.x", "translate.y", "rotate", "scale.x", "scale.y", "opacity", "path", "trim.start", "trim.end", "trim.offset", "fill.color", "stroke.color", "stroke.width", "fill.opacity", "stroke.opacity", "dash.offset", "shape"'],
  ['track channel unknown', withTracks(track({ channel: 'skew' })), `${T}.channel`, 'expected one of "translate.x", "translate.y", "rotate", "scale.x", "scale.y", "opacity", "path", "trim.start", "trim.end", "trim.offset", "fill.color", "stroke.color", "stroke.width", "fill.opacity", "stroke.opacity", "dash.offset", "shape"'],
  ['track type unknown', withTracks(track({ type: 'nurbs' })), `${T}.type`, 'expected one of "hermite", "bezier", "catmull-rom", "bspline", "linear", "step"'],
  ['track extrapolate unknown', withTracks(track({ extrapolate: 'bounce' })), `${T}.extrapolate`, 'expected one of "hold", "loop", "pingpong"'],
  ['two tracks on one channel', withTracks(track(), track({ node: 'b' }), track({ type: 'step' })), 'animation.tracks[2].channel', 'node "a" already has a "rotate" track (animation.tracks[0])'],
  ['path track without a curve', withTracks(track({ channel: 'path' })), `${T}.curve`, 'missing; expected a curve id; a path track needs the id of the curve it follows'],
  ['path track curve unknown', withTracks(track({ channel: 'path', curve: 'c9' })), `${T}.curve`, 'unknown curve "c9"'],
  ['path track orient not boolean', withTracks(track({ channel: 'path', curve: 'c1', orient: 'yes' })), `${T}.orient`, 'expected true or false'],
  ['path track offset not a point', withTracks(track({ channel: 'path', curve: 'c1', offset: [1, 'x'] })), `${T}.offset[1]`, 'expected a finite number'],
  ['keys missing', withTracks(track({ keys: undefined })), `${T}.keys`, 'missing; expected an array of at least 1 key'],
  ['keys empty', withTracks(track({ keys: [] })), `${T}.keys`, 'expected at least 1 key'],
  ['key not an object', withTracks(track({ keys: [{ time: 0, value: 0 }, 5] })), `${T}.keys[1]`, 'expected an object'],
  ['key time missing', withTracks(track({ keys: [{ value: 0 }] })), `${T}.keys[0].time`, 'missing; expected a time in seconds'],
  ['key time NaN', withTracks(track({ keys: [{ time: NaN, value: 0 }] })), `${T}.keys[0].time`, 'expected a finite number'],
  ['key time beyond 3600', withTracks(track({ keys: [{ time: -3600.5, value: 0 }] })), `${T}.keys[0].time`, 'expected a time from -3600 to 3600 seconds'],
  ['key value missing', withTracks(track({ keys: [{ time: 0 }] })), `${T}.keys[0].value`, 'missing; expected a finite number'],
  ['key value absurd', withTracks(track({ keys: [{ time: 0, value: -1e10 }] })), `${T}.keys[0].value`, 'magnitude above 1e9'],
  ['keys unsorted', doc({ nodes: [node('a')], tracks: [track({ channel: 'opacity' }), track({ channel: 'scale.x' }), track({ keys: [{ time: 0, value: 0 }, { time: 2, value: 0 }, { time: 1.5, value: 1 }] })] }), 'animation.tracks[2].keys[2].time', 'keys must be sorted by increasing time (1.5 after 2)'],
  ['keys at one time', withTracks(track({ type: 'linear', keys: [{ time: 1, value: 0 }, { time: 1, value: 1 }] })), `${T}.keys[1].time`, 'two keys at time 1 (keys must be sorted by strictly increasing time)'],
  ['continuity not allowed', withTracks(track({ type: 'bspline', keys: [{ time: 0, value: 0, continuity: 'C1' }] })), `${T}.keys[0].continuity`, 'expected one of "C0", "C2" for a bspline track'],
  ['linear continuity C1', withTracks(track({ type: 'linear', keys: [{ time: 0, value: 0, continuity: 'C1' }] })), `${T}.keys[0].continuity`, 'expected "C0" for a linear track'],
  ['hermite slope a point', withTracks(track({ type: 'hermite', keys: [{ time: 0, value: 0, in: [1, 2] }] })), `${T}.keys[0].in`, 'expected a finite number'],
  ['bezier handle a number', withTracks(track({ keys: [{ time: 0, value: 0, out: 3 }] })), `${T}.keys[0].out`, 'expected a point [x, y] (an array of 2 numbers)'],
  ['bezier out past the next key', withTracks(track({ keys: [{ time: 0, value: 0, out: [1.5, 0] }, { time: 1, value: 1 }] })), `${T}.keys[0].out[0]`, "handle time 1.5 outside its segment: expected 0 to 1 (this key's time to the next key's)"],
  ['bezier in before the previous key', withTracks(track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1, in: [-0.1, 0] }] })), `${T}.keys[1].in[0]`, "handle time -0.1 outside its segment: expected 0 to 1 (the previous key's time to this key's)"],
  ['bezier in after its key', withTracks(track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1, in: [1.25, 0] }] })), `${T}.keys[1].in[0]`, "handle time 1.25 outside its segment: expected 0 to 1 (the previous key's time to this key's)"],
  ['bezier out before its key', withTracks(track({ keys: [{ time: 0, value: 0, out: [-1, 0] }, { time: 1, value: 1 }] })), `${T}.keys[0].out[0]`, "handle time -1 outside its segment: expected 0 to 1 (this key's time to the next key's)"],
  ['first key in after it', withTracks(track({ keys: [{ time: 0, value: 0, in: [0.5, 0] }] })), `${T}.keys[0].in[0]`, "handle time 0.5 after its key: expected at most 0 (this key's time)"],
  ['last key out before it', withTracks(track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 0, out: [0.5, 0] }] })), `${T}.keys[1].out[0]`, "handle time 0.5 before its key: expected at least 1 (this key's time)"],
];

describe('version 2: bad scenes and tracks are rejected with the path', () => {
  for (const [what, input, path, reason] of BAD) {
    test(`${what}: "${path}: ${reason}"`, () => rejects(input, path, reason));
  }

  test('too many nodes, too many keys', () => {
    rejects(doc({ nodes: new Array(LIMITS.maxNodes + 1).fill({}) }), 'scene.nodes', '10001 nodes, more than the limit of 10000');
    const keys = Array.from({ length: LIMITS.maxKeys + 1 }, (_, i) => ({ time: i / 1000, value: 0 }));
    rejects(withTracks(track({ keys })), `${T}.keys`, '200001 keys, more than the limit of 200000');
  });
});

describe('checkAnimation', () => {
  const good = () => deepFreeze(restore(withTracks(track({ keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] }), track({ channel: 'path', curve: 'c1', node: 'b' }))));

  test('returns the normalised scene and animation of a valid document, new objects', () => {
    const d = good();
    const out = checkAnimation(d);
    assert.deepEqual(out, { scene: d.scene, animation: d.animation });
    assert.notEqual(out.scene, d.scene);
  });

  test('fills defaults of a partial in-memory scene', () => {
    const d = { ...good(), scene: { nodes: [{ id: 'a' }, { id: 'b' }] } };
    assert.equal(checkAnimation(d).scene.width, 1280);
  });

  test('checks references against the curves of the document, not the curves themselves', () => {
    const d = good();
    const gone = { ...d, curves: d.curves.filter((c) => c.id !== 'c1') };
    assert.throws(() => checkAnimation(gone), { path: 'animation.tracks[1].curve', message: 'animation.tracks[1].curve: unknown curve "c1"' });
    const broken = { ...d, curves: [...d.curves, { id: 'c9', keys: 'not checked here' }] };
    assert.doesNotThrow(() => checkAnimation(broken));
  });

  test('throws DocumentError with the path for a bad edit', () => {
    const d = good();
    const keys = [d.animation.tracks[0].keys[1], d.animation.tracks[0].keys[0]];
    const bad = { ...d, animation: { ...d.animation, tracks: [{ ...d.animation.tracks[0], keys }, d.animation.tracks[1]] } };
    assert.throws(() => checkAnimation(bad), (e) => e instanceof DocumentError && e.message === 'animation.tracks[0].keys[1].time: keys must be sorted by increasing time (0 after 1)');
    const cycle = { ...d, scene: { ...d.scene, nodes: [{ ...d.scene.nodes[0], parent: 'b' }, { ...d.scene.nodes[1], parent: 'a' }] } };
    assert.throws(() => checkAnimation(cycle), { path: 'scene.nodes[0].parent' });
  });
});
