// Keeping a node's picture while its parent or pivot changes (issue 15, defects 5 and 6): the
// child's world matrix before and after is the same at the playhead (to 1e-9), and at every time
// wherever the tracks allow (C · L(t) for a new parent; the same W(t) for a new pivot). The local
// matrix is built here from its definition T(t) T(p) R(r) S(s) T(-p), not by the code under test.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { restore } from '../../../../src/doc/restore.js';
import { worldMatrix, valueAt } from '../../../../src/anim/index.js';
import { reparent, movePivot, applyToNode, describeNotes } from '../../../../src/editor/animator/compensate.js';
import { resampleTrack, mapTrack, combineTracks, pieceTimes } from '../../../../src/editor/animator/resample.js';
import { approx, rng } from '../../helpers.js';

const mul = (A, B) => [
  A[0] * B[0] + A[2] * B[1], A[1] * B[0] + A[3] * B[1],
  A[0] * B[2] + A[2] * B[3], A[1] * B[2] + A[3] * B[3],
  A[0] * B[4] + A[2] * B[5] + A[4], A[1] * B[4] + A[3] * B[5] + A[5],
];
const inv = (m) => {
  const det = m[0] * m[3] - m[1] * m[2];
  return [m[3] / det, -m[1] / det, -m[2] / det, m[0] / det, (m[2] * m[5] - m[3] * m[4]) / det, (m[1] * m[4] - m[0] * m[5]) / det];
};
const T = (x, y) => [1, 0, 0, 1, x, y];
const R = (d) => { const a = (d * Math.PI) / 180; return [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 0, 0]; };
const S = (x, y) => [x, 0, 0, y, 0, 0];

/** A node's local matrix at a time, from its channels (tracks evaluated by valueAt, else stored). */
function local(doc, id, time) {
  const n = doc.scene.nodes.find((x) => x.id === id);
  const ch = (c, v) => { const t = doc.animation.tracks.find((x) => x.node === id && x.channel === c); return t ? valueAt(t, time) : v; };
  const [px, py] = n.pivot;
  return [T(ch('translate.x', n.translate[0]), ch('translate.y', n.translate[1])), T(px, py), R(ch('rotate', n.rotate)),
    S(ch('scale.x', n.scale[0]), ch('scale.y', n.scale[1])), T(-px, -py)].reduce(mul);
}

const square = (id) => ({ id, type: 'bezier', closed: true, keys: [[0, 0], [40, 0], [40, 30], [0, 30]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
const bez = (pairs) => pairs.map(([time, value], i) => ({ time, value, in: [time - (i ? 0.1 : 0), value - 3], out: [time + 0.1, value + 5], continuity: 'C0' }));
const herm = (pairs) => pairs.map(([time, value]) => ({ time, value, in: 0.5, out: -2, continuity: 'C0' }));

/** A scene: parent P (animated), other Q, child K, with the given child and parent tracks. */
function scene({ P = {}, Q = {}, K = {}, childTracks = [], parentTracks = [], parentOfK = null } = {}) {
  const node = (id, curves, props) => ({ id, name: id, shape: { curves, fillRule: null }, pivot: [20, 15], ...props });
  return restore({
    format: 'spline-studio', version: 2, curves: [square('a'), square('b'), square('c')],
    scene: { nodes: [node('P', ['a'], P), node('Q', ['b'], Q), node('K', ['c'], { parent: parentOfK, ...K })] },
    animation: {
      duration: 3, fps: 30,
      tracks: [
        ...parentTracks.map((t, i) => ({ id: `p${i}`, node: 'P', ...t })),
        ...childTracks.map((t, i) => ({ id: `k${i}`, node: 'K', ...t })),
      ],
    },
  });
}

const timesOf = (n = 31) => Array.from({ length: n }, (_, i) => (3 * i) / (n - 1));

describe('reparent keeps the picture (Blender keep transform, After Effects parenting)', () => {
  test('under a turned, scaled, moved, animated parent: world matrix kept at the playhead, C·L(t) at every time', () => {
    const sameTimes = [[0, 10], [1, 80], [2.5, -40]];
    const doc = scene({
      P: { translate: [200, 50], rotate: 33, scale: [1.7, 1.7] },
      parentTracks: [{ channel: 'rotate', type: 'linear', keys: [{ time: 0, value: 10 }, { time: 3, value: 100 }] }],
      childTracks: [
        { channel: 'translate.x', type: 'bezier', keys: bez(sameTimes) },
        { channel: 'translate.y', type: 'bezier', keys: bez(sameTimes.map(([t, v]) => [t, v / 2])) },
        { channel: 'rotate', type: 'hermite', keys: herm([[0, 0], [2, 90]]) },
        { channel: 'scale.y', type: 'catmull-rom', keys: [{ time: 0, value: 1, continuity: 'C1' }, { time: 1, value: 2, continuity: 'C1' }, { time: 2, value: 0.5, continuity: 'C1' }] },
      ],
    });
    const time = 1.3;
    const before = worldMatrix(doc, 'K', time);
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time });
    assert.equal(out.scene.nodes.find((n) => n.id === 'K').parent, 'P');
    approx(worldMatrix(out, 'K', time), before, 1e-9, 'world at the playhead');
    assert.deepEqual(restore(out), out, 'a valid document');
    assert.deepEqual(notes, [], 'a similarity on tracks of one structure: exact, nothing to say');
    const C = mul(inv(worldMatrix(doc, 'P', time)), [1, 0, 0, 1, 0, 0]);
    for (const t of timesOf()) approx(local(out, 'K', t), mul(C, local(doc, 'K', t)), 1e-9, `L'(${t}) = C L(${t})`);
    assert.equal(out.animation.tracks.filter((t) => t.node === 'K').length, 4, 'no track added or lost');
  });

  test('Ball: an unturned child under a squashed parent keeps its world matrix at every time, keys scaled per axis', () => {
    const doc = scene({
      P: { translate: [-90, -300], scale: [1.34, 0.6] },
      childTracks: [
        { channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: -90, continuity: 'C0' }, { time: 3, value: 900, continuity: 'C0' }] },
        { channel: 'scale.x', type: 'bezier', keys: bez([[0, 0.4], [0.6, 1], [1.1, 0.7]]) },
        { channel: 'scale.y', type: 'bezier', keys: bez([[0, 0.4], [0.6, 1], [1.1, 0.7]]) },
        { channel: 'opacity', type: 'linear', keys: [{ time: 0, value: 0.3, continuity: 'C0' }, { time: 1, value: 1, continuity: 'C0' }] },
      ],
    });
    const time = 1;
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time });
    assert.deepEqual(notes, []);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `world at ${t} (the parent is not animated)`);
    const kx = out.animation.tracks.find((t) => t.node === 'K' && t.channel === 'scale.x');
    assert.equal(kx.type, 'bezier', 'the track keeps its type and keys');
    approx(kx.keys.map((k) => k.value), [0.4, 1, 0.7].map((v) => v / 1.34), 1e-12);
  });

  test('a turned child under an uneven scale: the pivot, rotation of its x axis and area are kept, the skew is said', () => {
    const doc = scene({ P: { scale: [2, 0.5], translate: [10, 20] }, K: { rotate: 30, translate: [5, 6] } });
    const before = worldMatrix(doc, 'K', 0);
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time: 0 });
    const after = worldMatrix(out, 'K', 0);
    const pivotAt = (m) => [m[0] * 20 + m[2] * 15 + m[4], m[1] * 20 + m[3] * 15 + m[5]];
    approx(pivotAt(after), pivotAt(before), 1e-9, 'the pivot stays in place');
    approx(after[0] * after[3] - after[1] * after[2], before[0] * before[3] - before[1] * before[2], 1e-9, 'the area');
    approx(Math.atan2(after[1], after[0]), Math.atan2(before[1], before[0]), 1e-9, 'the x axis turns alike');
    assert.ok(notes.some((n) => n.skew > 1), 'the dropped skew is reported');
    assert.match(describeNotes(notes), /skew of [\d.]+°/);
  });

  test('a mirrored parent: rotate becomes θ - r and scale y changes sign; exact at every time', () => {
    const doc = scene({
      P: { scale: [-1.5, 1.5], rotate: 20 },
      childTracks: [{ channel: 'rotate', type: 'bezier', keys: bez([[0, 0], [2, 120]]) }, { channel: 'scale.x', type: 'linear', keys: [{ time: 0, value: 1, continuity: 'C0' }, { time: 3, value: 2, continuity: 'C0' }] }],
    });
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time: 2 });
    assert.deepEqual(notes, []);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `world at ${t}`);
  });

  test('clearing the parent, and moving to another parent, keep the picture at the playhead; keep: false does not', () => {
    const rand = rng(15);
    for (let k = 0; k < 20; k++) {
      const doc = scene({
        P: { translate: [rand() * 400, rand() * 400], rotate: rand() * 360, scale: [0.5 + rand(), 0.5 + rand()] },
        Q: { translate: [rand() * 400, rand() * 400], rotate: rand() * 360, scale: [0.5 + rand(), 0.5 + rand()] },
        K: { rotate: rand() * 90 },
        parentOfK: 'Q',
        childTracks: [{ channel: 'translate.x', type: 'hermite', keys: herm([[0, 5], [1, 50], [2, 8]]) }],
      });
      const time = rand() * 3;
      const before = worldMatrix(doc, 'K', time);
      const pivotAt = (m) => [m[0] * 20 + m[2] * 15 + m[4], m[1] * 20 + m[3] * 15 + m[5]];
      for (const to of [null, 'P']) {
        const { doc: out } = reparent(doc, 'K', to, { time });
        approx(pivotAt(worldMatrix(out, 'K', time)), pivotAt(before), 1e-9, `pivot, case ${k} to ${to}`);
        const m = worldMatrix(out, 'K', time);
        approx(m[0] * m[3] - m[1] * m[2], before[0] * before[3] - before[1] * before[2], 1e-9, `area, case ${k} to ${to}`);
      }
      const { doc: plain } = reparent(doc, 'K', null, { time, keep: false });
      assert.deepEqual(plain.scene.nodes.find((n) => n.id === 'K').translate, doc.scene.nodes.find((n) => n.id === 'K').translate, 'keep: false changes nothing but the parent');
      assert.equal(plain.animation, doc.animation);
    }
  });

  test('translate tracks of different key times under a turned parent: resampled, exact where cubic, exact at the playhead', () => {
    const doc = scene({
      P: { rotate: 40 },
      childTracks: [
        { channel: 'translate.x', type: 'hermite', keys: herm([[0, 0], [1, 100], [2.5, 30]]) },
        { channel: 'translate.y', type: 'linear', keys: [{ time: 0.5, value: 0, continuity: 'C0' }, { time: 2, value: 60, continuity: 'C0' }] },
      ],
    });
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time: 1.7 });
    const C = inv(worldMatrix(doc, 'P', 1.7));
    for (const t of timesOf(61)) approx(local(out, 'K', t), mul(C, local(doc, 'K', t)), 1e-9, `cubic pieces kept exactly at ${t}`);
    assert.ok(notes.every((n) => !n.channel || n.exact));
    assert.ok(out.animation.tracks.filter((t) => t.node === 'K').every((t) => t.keys.some((k) => k.time === 1.7)), 'a key at the playhead');
  });

  test('a centripetal Catmull-Rom track (not linear in its values) is resampled, exactly: it is cubic between keys', () => {
    const keys = [[0, 0], [0.4, 300], [1.5, 310], [3, -50]].map(([time, value]) => ({ time, value, continuity: 'C1' }));
    const doc = scene({
      P: { scale: [3, 3], translate: [10, 0] },
      childTracks: [
        { channel: 'translate.x', type: 'catmull-rom', parameterization: 'centripetal', keys },
        { channel: 'translate.y', type: 'bspline', keys: keys.map((k) => ({ ...k, continuity: 'C2' })) },
      ],
    });
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time: 1 });
    for (const t of timesOf(91)) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `W(${t})`);
    assert.ok(notes.every((n) => !n.channel || (n.exact && n.added === 0)));
    assert.equal(out.animation.tracks.find((t) => t.channel === 'translate.y').type, 'bspline', 'a linear track keeps its type and keys');
  });

  test('opacity is divided by the new parent\'s alpha; a cycle is refused', () => {
    const doc = scene({ P: { opacity: 0.5 }, K: { opacity: 0.4 } });
    const { doc: out } = reparent(doc, 'K', 'P', { time: 0 });
    approx(out.scene.nodes.find((n) => n.id === 'K').opacity, 0.8, 1e-12);
    const deeper = reparent(doc, 'P', 'K', { time: 0 }).doc;
    assert.throws(() => reparent(deeper, 'K', 'P', { time: 0 }), /inside/);
  });
});

describe('movePivot keeps the motion at every time (After Effects\' Pan Behind)', () => {
  test('constant rotation, animated uneven scale and translate: the world matrix is the same at every time', () => {
    const doc = scene({
      K: { rotate: 25 },
      childTracks: [
        { channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 3, value: 300, continuity: 'C0' }] },
        { channel: 'scale.x', type: 'hermite', keys: herm([[0, 1], [0.6, 1.3], [1.2, 0.9]]) },
        { channel: 'scale.y', type: 'hermite', keys: herm([[0, 1], [0.6, 0.7], [1.2, 1.1]]) },
      ],
    });
    const { doc: out, notes } = movePivot(doc, 'K', [80, -20], { time: 1 });
    assert.deepEqual(out.scene.nodes.find((n) => n.id === 'K').pivot, [80, -20]);
    for (const t of timesOf(91)) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `W(${t})`);
    assert.ok(notes.every((n) => n.exact));
    assert.deepEqual(restore(out), out);
  });

  test('only translate animated: every position key is offset by one amount, no key added', () => {
    const doc = scene({ K: { rotate: 90, scale: [2, 3] }, childTracks: [{ channel: 'translate.y', type: 'bezier', keys: bez([[0, 0], [1, 50], [2, 20]]) }] });
    const { doc: out, notes } = movePivot(doc, 'K', [0, 0], { time: 0 });
    assert.deepEqual(notes, []);
    const ty = out.animation.tracks.find((t) => t.channel === 'translate.y');
    assert.equal(ty.keys.length, 3);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `W(${t})`);
  });

  test('animated rotation: exact at the playhead and at every key, within 0.001 units between, keys added and said', () => {
    const doc = scene({
      childTracks: [
        { channel: 'rotate', type: 'bezier', keys: bez([[0, 0], [2, 180]]) },
        { channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 3, value: 600, continuity: 'C0' }] },
      ],
    });
    const time = 0.9;
    const { doc: out, notes } = movePivot(doc, 'K', [120, 40], { time });
    approx(worldMatrix(out, 'K', time), worldMatrix(doc, 'K', time), 1e-9, 'at the playhead');
    for (const t of [0, 2, 3]) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `at the key ${t}`);
    for (const t of timesOf(301)) {
      const a = worldMatrix(out, 'K', t), b = worldMatrix(doc, 'K', t);
      // A corner of the picture, far from the pivot, moves by at most the tolerance.
      const p = (m) => [m[0] * 40 + m[2] * 30 + m[4], m[1] * 40 + m[3] * 30 + m[5]];
      assert.ok(Math.hypot(p(a)[0] - p(b)[0], p(a)[1] - p(b)[1]) <= 2e-3, `corner at ${t}`);
    }
    const added = notes.reduce((s, n) => s + (n.added ?? 0), 0);
    assert.ok(added > 0, 'keys were added');
    assert.match(describeNotes(notes), /keys? (were|was) added to Position/);
  });
});

describe('a node on a path: the path\'s offset takes the change', () => {
  const onPath = ({ P = {}, K = {}, tracks = [] } = {}) => restore({
    format: 'spline-studio', version: 2, curves: [square('a'), square('c'), { ...square('route'), keys: [[0, 0], [300, 50], [500, 300]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), closed: false }],
    scene: { nodes: [{ id: 'P', shape: { curves: ['a'] }, ...P }, { id: 'K', shape: { curves: ['c'] }, pivot: [20, 15], ...K }] },
    animation: { duration: 3, fps: 30, tracks: [{ id: 'k0', node: 'K', channel: 'path', type: 'linear', curve: 'route', offset: [3, 4], keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 3, value: 1, continuity: 'C0' }] }, ...tracks] },
  });

  test('reparent under a parent that only moves: exact at every time; a turned parent: kept now, said', () => {
    const doc = onPath({ P: { translate: [100, -40] } });
    const { doc: out, notes } = reparent(doc, 'K', 'P', { time: 1 });
    assert.deepEqual(notes, []);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `W(${t})`);
    const turned = onPath({ P: { rotate: 30, translate: [10, 10] } });
    const r = reparent(turned, 'K', 'P', { time: 1 });
    approx(worldMatrix(r.doc, 'K', 1), worldMatrix(turned, 'K', 1), 1e-9, 'kept at the playhead');
    assert.ok(r.notes.some((n) => n.path));
    assert.match(describeNotes(r.notes), /follows a path/);
  });

  test('movePivot: the offset takes R S (p\' - p), exact at every time while the node does not turn', () => {
    const doc = onPath({ K: { rotate: 40, scale: [2, 0.5] } });
    const { doc: out, notes } = movePivot(doc, 'K', [70, -10], { time: 1 });
    assert.deepEqual(notes, []);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-9, `W(${t})`);
    const spinning = onPath({ tracks: [{ id: 'k1', node: 'K', channel: 'rotate', type: 'linear', keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 3, value: 90, continuity: 'C0' }] }] });
    const r = movePivot(spinning, 'K', [70, -10], { time: 1 });
    approx(worldMatrix(r.doc, 'K', 1), worldMatrix(spinning, 'K', 1), 1e-9, 'kept at the playhead');
    assert.match(describeNotes(r.notes), /offset keeps the picture at this time only/);
  });
});

describe('resample: tracks rewritten as functions of time', () => {
  test('mapTrack is exact for every track type (values, handles and slopes follow)', () => {
    const tracks = [
      { type: 'bezier', keys: bez([[0, 1], [1, 4], [2, -1]]) },
      { type: 'hermite', keys: herm([[0, 1], [1, 4], [2, -1]]) },
      { type: 'catmull-rom', keys: [[0, 1], [1, 4], [2, -1], [3, 0]].map(([time, value]) => ({ time, value, continuity: 'C1' })) },
      { type: 'bspline', keys: [[0, 1], [1, 4], [2, -1], [3, 0]].map(([time, value]) => ({ time, value, continuity: 'C2' })) },
      { type: 'step', keys: [[0, 1], [1, 4]].map(([time, value]) => ({ time, value, continuity: 'C0' })) },
    ];
    for (const t of tracks) {
      const m = mapTrack({ extrapolate: 'hold', ...t }, -2.5, 7);
      for (const x of timesOf()) approx(valueAt(m, x), -2.5 * valueAt({ extrapolate: 'hold', ...t }, x) + 7, 1e-12, `${t.type} at ${x}`);
    }
  });

  test('combineTracks of one structure and resampleTrack of cubic pieces are exact to rounding', () => {
    const a = { type: 'hermite', extrapolate: 'hold', keys: herm([[0, 1], [1, 4], [2, -1]]) };
    const b = { type: 'hermite', extrapolate: 'hold', keys: herm([[0, 3], [1, 0], [2, 2]]) };
    const c = combineTracks([{ track: a, w: 2 }, { track: b, w: -1 }], 5);
    const lin = { type: 'linear', extrapolate: 'hold', keys: [[0.5, 0], [1.5, 10]].map(([time, value]) => ({ time, value, continuity: 'C0' })) };
    const f = (x) => valueAt(a, x) + 3 * valueAt(lin, x);
    const r = resampleTrack(f, pieceTimes([a, lin]), { type: 'bezier', tol: 1e-9 });
    assert.equal(r.added, 0);
    for (const x of timesOf(61)) {
      approx(valueAt(c, x), 2 * valueAt(a, x) - valueAt(b, x) + 5, 1e-12, `combined at ${x}`);
      approx(valueAt(r.track, x), f(x), 1e-9, `resampled at ${x}`);
    }
  });

  test('pieceTimes unrolls a looping track over the duration', () => {
    const loop = { type: 'linear', extrapolate: 'loop', keys: [[0, 0], [1, 1]].map(([time, value]) => ({ time, value, continuity: 'C0' })) };
    assert.deepEqual(pieceTimes([loop], 3), [0, 1, 2, 3]);
    const ping = { ...loop, extrapolate: 'pingpong', keys: [[0, 0], [0.25, 1], [1, 0]].map(([time, value]) => ({ time, value, continuity: 'C0' })) };
    assert.deepEqual(pieceTimes([ping], 2), [0, 0.25, 1, 1.75, 2]);
  });

  test('applyToNode with the identity changes no value', () => {
    const doc = scene({ childTracks: [{ channel: 'rotate', type: 'bezier', keys: bez([[0, 0], [2, 30]]) }] });
    const { doc: out, notes } = applyToNode(doc, 'K', [1, 0, 0, 1, 0, 0]);
    assert.deepEqual(notes, []);
    for (const t of timesOf()) approx(worldMatrix(out, 'K', t), worldMatrix(doc, 'K', t), 1e-12);
  });
});
