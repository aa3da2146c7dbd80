// Issue 10, "Nothing lost": a seeded property test of undo and redo. 1,000 random edits of every
// kind (keys, handles, continuity, curve types, curves, styles, nodes, tracks and their keys, the
// scene and the animation settings) go through the same commands and the same Editor.apply the app
// uses, some as drag transactions (committed or cancelled), with random undos and redos between
// them. After every step the document passes restore() unchanged and equals the model's state;
// undoing everything gives the first document exactly and redoing everything the last. Opening a
// document starts a fresh history, and the history's memory is bounded.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { rng, between, pick, randomCurve, TYPES, ALLOWED } from '../helpers.js';
import { restore } from '../../../src/doc/restore.js';
import {
  moveKeys, setKeyPosition, setHandle, setContinuityOf, insertKeyAt, appendKey, deleteKeys, reverseCurve,
  createCurve, removeCurve, duplicateCurve, reorderCurve, setCurveProps, convertCurve, appendCurves,
} from '../../../src/doc/commands.js';
import { documentKey } from '../../../src/doc/document.js';
import { makeNode, setNodeProps, setParent, reorderNode, removeNode } from '../../../src/doc/nodes.js';
import {
  setKey, removeKeys, shiftKeys, setTrackType, setEasing, setTrackProps, removeTrack, copyKeys, pasteKeys,
  addPathTrack, setAnimationProps, setSceneProps, EASINGS,
} from '../../../src/doc/tracks.js';
import { CHANNELS, TRACK_TYPES, EXTRAPOLATIONS, checkAnimation } from '../../../src/doc/scene.js';
import { createHistory, HISTORY_LIMITS } from '../../../src/doc/history.js';
import { Editor } from '../../../src/editor/editor.js';

const EDITS = 1000;
const COLOURS = ['#ff0000', '#00AA00', 'none', '#123', '#abcdef80'];
const KEY_CHANNELS = CHANNELS.filter((c) => c !== 'path');

const some = (rand, n, max = n) => {
  const out = [];
  for (let i = 0; i < n; i++) if (rand() < Math.min(1, max / n)) out.push(i);
  return out.length ? out : [Math.floor(rand() * n)];
};
const point = (rand, r = 200) => [Math.round(between(rand, -r, r) * 100) / 100, Math.round(between(rand, -r, r) * 100) / 100];
const anyCurve = (rand, doc) => (doc.curves.length ? pick(rand, doc.curves) : null);
const anyNode = (rand, doc) => (doc.scene.nodes.length ? pick(rand, doc.scene.nodes) : null);
const anyTrack = (rand, doc) => (doc.animation.tracks.length ? pick(rand, doc.animation.tracks) : null);
const keyRefs = (rand, doc) => {
  const refs = [];
  for (const t of doc.animation.tracks) if (rand() < 0.5) for (const i of some(rand, t.keys.length, 2)) refs.push({ trackId: t.id, index: i });
  return refs;
};

/** Every kind of edit: (rand, doc) -> a new document, or null when it does not apply here. */
const KINDS = {
  // keys and handles
  addKey: (r, d) => { const c = anyCurve(r, d); return c && c.keys.length < 14 && insertKeyAt(d, c.id, r()).doc; },
  appendKey: (r, d) => { const c = anyCurve(r, d); return c && c.keys.length < 14 && appendKey(d, c.id, documentKey(c.type, point(r)), r() < 0.3).doc; },
  moveKeys: (r, d) => { const c = anyCurve(r, d); return c && moveKeys(d, c.id, some(r, c.keys.length, 3), point(r, 30)); },
  moveKey: (r, d) => { const c = anyCurve(r, d); return c && setKeyPosition(d, c.id, Math.floor(r() * c.keys.length), point(r)); },
  deleteKeys: (r, d) => { const c = anyCurve(r, d); return c && deleteKeys(d, c.id, some(r, c.keys.length, 1)).doc; },
  handle: (r, d) => {
    const c = anyCurve(r, d);
    if (!c || (c.type !== 'bezier' && c.type !== 'hermite')) return null;
    return setHandle(d, c.id, Math.floor(r() * c.keys.length), pick(r, ['in', 'out']), point(r), { breakJoint: r() < 0.3 });
  },
  continuity: (r, d) => { const c = anyCurve(r, d); return c && setContinuityOf(d, c.id, some(r, c.keys.length, 2), pick(r, ALLOWED[c.type])); },
  // To Bezier or Hermite a conversion is exact; to a B-spline or Catmull-Rom it is a least-squares
  // fit, slow on long curves: those only for short ones.
  convert: (r, d) => { const c = anyCurve(r, d); return c && convertCurve(d, c.id, pick(r, c.keys.length <= 5 ? TYPES : ['bezier', 'hermite'])).doc; },
  reverse: (r, d) => { const c = anyCurve(r, d); return c && reverseCurve(d, c.id); },
  // curves
  create: (r, d) => d.curves.length < 12 && createCurve(d, { type: pick(r, TYPES), keys: [point(r), point(r), point(r)].slice(0, 2 + (r() < 0.5)), closed: r() < 0.3 }).doc,
  remove: (r, d) => { const c = anyCurve(r, d); return c && removeCurve(d, c.id); },
  duplicate: (r, d) => { const c = anyCurve(r, d); return c && d.curves.length < 12 && duplicateCurve(d, c.id, point(r, 20)).doc; },
  reorder: (r, d) => { const c = anyCurve(r, d); return c && reorderCurve(d, c.id, Math.floor(r() * d.curves.length)); },
  props: (r, d) => {
    const c = anyCurve(r, d);
    if (!c) return null;
    const which = pick(r, ['name', 'hidden', 'closed', 'style']);
    if (which === 'name') return setCurveProps(d, c.id, { name: pick(r, ['Leaf', '<img src=x onerror=alert(1)>', '__proto__', 'ü'.repeat(3)]) });
    if (which === 'style') return setCurveProps(d, c.id, { style: r() < 0.5 ? { stroke: pick(r, COLOURS).toLowerCase() } : { width: Math.round(between(r, 0, 20)), fill: pick(r, COLOURS).toLowerCase() } });
    return setCurveProps(d, c.id, { [which]: !c[which] });
  },
  import: (r, d) => d.curves.length < 12 && appendCurves(d, [{ ...randomCurve(r, pick(r, TYPES), { n: 2 + Math.floor(r() * 3), id: pick(r, ['c1', 'x9', 'imported']) }), name: 'Path' }]).doc,
  // nodes and the scene
  makeNode: (r, d) => d.scene.nodes.length < 6 && makeNode(d, d.curves.filter(() => r() < 0.3).map((c) => c.id), { parent: r() < 0.3 ? anyNode(r, d)?.id ?? null : null }).doc,
  nodeProps: (r, d) => {
    const n = anyNode(r, d);
    if (!n) return null;
    const which = pick(r, ['name', 'hidden', 'pivot', 'translate', 'rotate', 'scale', 'opacity', 'fillRule']);
    const value = { name: 'Arm', hidden: !n.hidden, pivot: point(r), translate: point(r), rotate: between(r, -360, 360), scale: [between(r, -2, 2), between(r, 0.1, 3)], opacity: between(r, -0.5, 1.5), fillRule: pick(r, [null, 'nonzero', 'evenodd']) }[which];
    return setNodeProps(d, n.id, { [which]: value });
  },
  parent: (r, d) => { const n = anyNode(r, d); return n && setParent(d, n.id, r() < 0.3 ? null : anyNode(r, d).id); },
  reorderNode: (r, d) => { const n = anyNode(r, d); return n && reorderNode(d, n.id, Math.floor(r() * d.scene.nodes.length)); },
  removeNode: (r, d) => { const n = anyNode(r, d); return n && removeNode(d, n.id, { withCurves: r() < 0.5 }); },
  scene: (r, d) => setSceneProps(d, pick(r, [{ width: 1 + Math.floor(r() * 2000) }, { height: 1 + Math.floor(r() * 2000) }, { background: pick(r, COLOURS) }])),
  // tracks and keys
  setKey: (r, d) => { const n = anyNode(r, d); return n && setKey(d, n.id, pick(r, KEY_CHANNELS), Math.round(between(r, 0, 5) * 30) / 30, between(r, -100, 100), { type: r() < 0.5 ? undefined : pick(r, TRACK_TYPES) }); },
  removeKeys: (r, d) => removeKeys(d, keyRefs(r, d)),
  shiftKeys: (r, d) => shiftKeys(d, keyRefs(r, d), between(r, -2, 2)),
  trackType: (r, d) => { const t = anyTrack(r, d); return t && t.channel !== 'path' && setTrackType(d, t.id, pick(r, TRACK_TYPES)); },
  easing: (r, d) => {
    const bezier = d.animation.tracks.filter((t) => t.type === 'bezier' && t.keys.length > 1);
    const t = bezier.length ? pick(r, bezier) : null;
    return t && setEasing(d, t.id, some(r, t.keys.length - 1, 2), pick(r, Object.keys(EASINGS)));
  },
  trackProps: (r, d) => { const t = anyTrack(r, d); return t && setTrackProps(d, t.id, t.channel === 'path' && r() < 0.5 ? { orient: r() < 0.5 } : { extrapolate: pick(r, EXTRAPOLATIONS) }); },
  removeTrack: (r, d) => { const t = anyTrack(r, d); return t && removeTrack(d, t.id); },
  pasteKeys: (r, d) => {
    const refs = keyRefs(r, d);
    const n = anyNode(r, d);
    return refs.length && n && keysIn(d) < 80 && pasteKeys(d, copyKeys(d, refs), Math.round(between(r, 0, 5) * 30) / 30, r() < 0.5 ? { node: n.id } : {});
  },
  pathTrack: (r, d) => { const n = anyNode(r, d), c = anyCurve(r, d); return n && c && addPathTrack(d, n.id, c.id, { orient: r() < 0.5 }); },
  animation: (r, d) => setAnimationProps(d, pick(r, [{ duration: Math.round(between(r, 0.5, 10) * 10) / 10 }, { fps: pick(r, [12, 24, 30, 60]) }, { loop: r() < 0.5 }])),
};
const NAMES = Object.keys(KINDS);
// How often each kind is drawn, relative to 1: track keys need keys before easing can apply;
// an inexact conversion is a least-squares fit, the slowest edit by far.
const WEIGHTS = { setKey: 4, easing: 2, trackType: 2, parent: 2, convert: 0.4 };
const DRAW = NAMES.flatMap((k) => Array(Math.round((WEIGHTS[k] ?? 1) * 5)).fill(k));

function startDocument(rand) {
  const curves = TYPES.map((type, i) => ({ ...randomCurve(rand, type, { n: 4, id: `c${i + 1}`, closed: i % 2 === 1 }), name: `Curve ${i + 1}` }));
  return restore({
    format: 'spline-studio', version: 2, curves,
    scene: { nodes: [{ id: 'n1', name: 'Body', shape: { curves: ['c1'] } }, { id: 'n2', name: 'Arm', parent: 'n1', shape: { curves: ['c2'] } }] },
    animation: { tracks: [{ id: 't1', node: 'n2', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 2, value: 90 }] }] },
  });
}

const text = (doc) => JSON.stringify(doc);

/**
 * Deep equality of plain JSON-like values, as assert.deepStrictEqual has it (own keys in any
 * order, Object.is for numbers, so -0 is not 0, same prototypes) but many times faster: it runs
 * on every step. Returns the path of the first difference, or null.
 */
function difference(a, b, path = '') {
  if (Object.is(a, b)) return null;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return path || '(root)';
  if (Object.getPrototypeOf(a) !== Object.getPrototypeOf(b) || Array.isArray(a) !== Array.isArray(b)) return path || '(root)';
  const ka = Object.keys(a), kb = Object.keys(b);
  if (ka.length !== kb.length) return `${path} (keys ${ka} vs ${kb})`;
  for (const k of ka) {
    if (!Object.hasOwn(b, k)) return `${path}.${k} (missing)`;
    const d = difference(a[k], b[k], `${path}.${k}`);
    if (d) return d;
  }
  return null;
}
const keysIn = (doc) => doc.animation.tracks.reduce((n, t) => n + t.keys.length, 0);
const stub = (doc) => doc.curves.some((c) => c.keys.length < 2);

describe('undo and redo: a seeded property over 1,000 random edits of every kind', () => {
  test('every step passes restore() unchanged; undo all gives the first document, redo all the last', () => {
    const t0 = performance.now();
    const rand = rng(20261215);
    const first = startDocument(rand);
    const ed = new Editor({ validate: checkAnimation });
    // One history as long as the session, so that "undo all" reaches the first document.
    ed.store.history = createHistory(first, { maxEntries: EDITS + 10 });
    const messages = [];
    ed.on((what) => { if (what.message) messages.push(what.message.text); });
    // The model: the documents the history should hold, compared by identity (the history keeps
    // the very objects), and as text at checkpoints (no command changed one in place).
    const states = [first], texts = new Map([[first, text(first)]]);
    let at = 0; // index in `states` of the present
    const seen = new Map(NAMES.map((k) => [k, 0]));
    let cancelled = 0, skipped = 0, edits = 0, steps = 0;
    while (edits < EDITS) {
      steps++;
      const roll = rand();
      if (roll < 0.06 && at > 0) { ed.undo(); at--; } else if (roll < 0.1 && at < states.length - 1) { ed.redo(); at++; } else {
        const kind = pick(rand, DRAW);
        const before = ed.doc;
        let next;
        try { next = KINDS[kind](rand, before); } catch (err) {
          // Commands refuse bad arguments (a parent cycle, an easing on a linear track) with a RangeError.
          if (!(err instanceof RangeError)) throw err;
          next = null;
        }
        if (!next || next === before || stub(next)) { skipped++; continue; }
        // A third of the edits are drags: previews from the transaction's base, then commit or Esc.
        let accepted;
        if (rand() < 0.3) {
          ed.begin(kind);
          for (let k = 0; k < 3; k++) ed.apply(rand() < 0.5 ? moveKeys(before, before.curves[0]?.id, [0], point(rand, 5)) : next, kind);
          ed.apply(next, kind);
          if (rand() < 0.2) { ed.cancel(); accepted = false; } else { ed.commit(); accepted = ed.doc === next; }
        } else accepted = ed.apply(next, kind);
        if (!accepted) {
          cancelled++;
          assert.equal(messages.at(-1), undefined, `${kind}: a command made a document the editor refused`); assert.equal(ed.doc, before, `${kind}: a refused edit changes nothing`); continue; }
        edits++;
        seen.set(kind, seen.get(kind) + 1);
        states.length = at + 1;
        states.push(ed.doc);
        if (edits % 25 === 0) texts.set(ed.doc, text(ed.doc));
        at++;
      }
      const doc = ed.doc;
      const diff = difference(restore(doc), doc);
      assert.equal(diff, null, `step ${steps}: the document passes restore() unchanged (differs at ${diff})`);
      assert.equal(doc, states[at], `step ${steps}: the document is the model's state ${at}`);
    }
    if (process.env.DEBUG_PROPERTY) console.log(Object.fromEntries(seen), { cancelled, skipped, steps, ms: performance.now() - t0 });
    for (const [kind, n] of seen) assert.ok(n >= 5, `${kind} was applied ${n} times`);

    while (ed.canRedo) { ed.redo(); at++; }
    assert.equal(at, states.length - 1);
    const last = ed.doc, lastText = text(last);
    let undone = 0;
    while (ed.canUndo) { ed.undo(); undone++; assert.equal(ed.doc, states[states.length - 1 - undone]); }
    assert.equal(undone, states.length - 1);
    assert.deepStrictEqual(ed.doc, first, 'undoing all restores the first document exactly');
    assert.equal(ed.doc, first, 'the very same object');
    while (ed.canRedo) ed.redo();
    assert.equal(ed.doc, last, 'redoing all gives the last document');
    assert.equal(text(ed.doc), lastText);
    for (const [doc, t] of texts) assert.equal(text(doc), t, 'no document of the history was changed in place');
    assert.deepStrictEqual(restore(ed.doc), ed.doc);
    assert.ok(states.length > 500, `${states.length - 1} undo entries`);
  });

  test('the edits never change a document the history holds (a mutation would show on undo)', () => {
    const rand = rng(7);
    const ed = new Editor({ validate: checkAnimation });
    ed.store.history = createHistory(startDocument(rand), { maxEntries: 400 });
    const frozen = [];
    for (let i = 0; i < 300; i++) {
      const doc = ed.doc;
      frozen.push([doc, text(doc)]);
      let next = null;
      try { next = KINDS[pick(rand, NAMES)](rand, doc); } catch (err) { if (!(err instanceof RangeError)) throw err; }
      if (next && next !== doc && !stub(next)) ed.apply(next);
    }
    for (const [doc, t] of frozen) assert.equal(text(doc), t);
  });
});

test('the comparison of the property sees -0, a missing or extra key, and a wrong type; not the key order', () => {
  assert.equal(difference({ a: [1, { b: 2 }], c: 'x' }, { c: 'x', a: [1, { b: 2 }] }), null);
  assert.equal(difference({ p: [0, -0] }, { p: [0, 0] }), '.p.1');
  assert.match(difference({ a: 1 }, { a: 1, b: undefined }), /keys/);
  assert.equal(difference({ a: [1] }, { a: { 0: 1 } }), '.a');
  assert.equal(difference({ a: null }, { a: {} }), '.a');
});

describe('history: fresh on open, bounded in memory', () => {
  const small = (x) => ({ format: 'spline-studio', version: 2, curves: [{ id: 'c1', keys: [{ p: [x, 0] }, { p: [x, 1] }] }] });

  test('opening a document with resetHistory starts a fresh history: nothing to undo or redo', () => {
    const ed = new Editor({ doc: small(0) });
    ed.apply(moveKeys(ed.doc, 'c1', [0], [5, 5]));
    ed.apply(moveKeys(ed.doc, 'c1', [0], [5, 5]));
    ed.undo();
    assert.ok(ed.canUndo && ed.canRedo);
    const opened = ed.load(small(100), 'Open', { resetHistory: true });
    assert.equal(ed.canUndo, false);
    assert.equal(ed.canRedo, false);
    assert.equal(ed.history.past.length + ed.history.future.length, 0);
    assert.equal(ed.doc, opened);
    // The limits of the history are kept across the open.
    assert.deepEqual(ed.history.limits, HISTORY_LIMITS);
  });

  test('opening without resetHistory is one undo step back to the earlier document, and drops the redo future', () => {
    const ed = new Editor({ doc: small(0) });
    ed.apply(moveKeys(ed.doc, 'c1', [0], [5, 5]));
    const edited = ed.doc;
    ed.apply(moveKeys(ed.doc, 'c1', [0], [5, 5]));
    ed.undo();
    ed.load(small(100), 'Open file');
    assert.equal(ed.canRedo, false);
    ed.undo();
    assert.equal(ed.doc, edited);
  });

  test(`the default history keeps at most ${HISTORY_LIMITS.maxEntries} entries: 1,000 edits later, undo reaches the 800th`, () => {
    const ed = new Editor({ doc: small(0) });
    const states = [ed.doc];
    for (let i = 0; i < 1000; i++) { ed.apply(moveKeys(ed.doc, 'c1', [i % 2], [1, 0])); states.push(ed.doc); }
    assert.equal(ed.history.past.length, HISTORY_LIMITS.maxEntries);
    while (ed.canUndo) ed.undo();
    assert.equal(ed.doc, states[1000 - HISTORY_LIMITS.maxEntries]);
  });

  test('createHistory takes other limits, and every step keeps them', () => {
    const ed = new Editor({ doc: small(0) });
    ed.store.history = createHistory(ed.doc, { maxEntries: 3 });
    for (let i = 0; i < 10; i++) ed.apply(moveKeys(ed.doc, 'c1', [0], [1, 0]));
    ed.undo(); ed.redo(); ed.undo();
    assert.equal(ed.history.past.length, 2);
    assert.equal(ed.history.limits.maxEntries, 3);
    ed.apply(moveKeys(ed.doc, 'c1', [1], [1, 0]));
    ed.apply(moveKeys(ed.doc, 'c1', [1], [1, 0]));
    assert.equal(ed.history.past.length, 3);
    assert.equal(ed.history.limits.maxKeys, HISTORY_LIMITS.maxKeys);
  });
});
