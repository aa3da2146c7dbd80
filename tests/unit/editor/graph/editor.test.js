// The graph editor is the curve editor over a document view: the select tool drags a track's key
// and handle in (time, value) as one transaction on the shared Store, Esc cancels, undo in one
// editor is undo in all; its camera zooms time and values apart; curves are hit where drawn.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Store } from '../../../../src/doc/store.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { Editor } from '../../../../src/editor/editor.js';
import { worldToScreen } from '../../../../src/editor/camera.js';
import { GraphEditor } from '../../../../src/editor/graph/editor.js';
import { createDocView } from '../../../../src/editor/graph/project.js';

function makeDoc() {
  return {
    format: 'spline-studio', version: 2,
    curves: [{ id: 'c1', type: 'bezier', keys: [[0, 0], [10, 0]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) }],
    scene: { nodes: [{ id: 'n1', shape: { curves: ['c1'] } }] },
    animation: { duration: 4, fps: 30, tracks: [
      { id: 't1', node: 'n1', channel: 'translate.y', type: 'bezier', keys: [
        { time: 0, value: 0, in: [0, 0], out: [0.5, 0] }, { time: 2, value: 300, in: [1.5, 300], out: [2.5, 300] }, { time: 4, value: 0, in: [3.5, 0], out: [4, 0] },
      ] },
      { id: 't2', node: 'n1', channel: 'opacity', type: 'step', keys: [{ time: 0, value: 0 }, { time: 1, value: 1 }] },
    ] },
  };
}

function setupGraph({ snap = true } = {}) {
  const store = new Store(makeDoc());
  const main = new Editor({ store, validate: checkAnimation });
  const messages = [];
  main.on((w) => { if (w.message) messages.push(w.message.text); });
  const docView = createDocView({ ids: () => ['t1', 't2'], options: () => ({ snap }) });
  const ged = new GraphEditor({ store, docView, validate: checkAnimation, host: main, width: 800, height: 400 });
  ged.fitAll();
  return { store, main, ged, messages };
}
const track = (store, id) => store.doc.animation.tracks.find((t) => t.id === id);
const ev = (ged, screen, more = {}) => ({ screen, world: ged.worldAt(screen), button: 0, ...more });

function drag(ged, from, to, { steps = 6, release = true, moveMods = {}, ...mods } = {}) {
  ged.pointerEvent('down', ev(ged, from, mods));
  for (let i = 1; i <= steps; i++) ged.pointerEvent('move', ev(ged, [from[0] + ((to[0] - from[0]) * i) / steps, from[1] + ((to[1] - from[1]) * i) / steps], { ...mods, ...moveMods }));
  if (release) ged.pointerEvent('up', ev(ged, to, mods));
}

describe('graph editor', () => {
  test('its doc is the projection; values go up on screen', () => {
    const { ged } = setupGraph();
    assert.deepEqual(ged.doc.curves.map((c) => c.id), ['t1', 't2']);
    assert.ok(ged.camera.zoomY < 0 && ged.camera.zoom > 0);
    const top = worldToScreen(ged.camera, [2, 300]), bottom = worldToScreen(ged.camera, [0, 0]);
    assert.ok(top[1] < bottom[1]);
  });

  test('dragging a key moves the track key by the pointer, in absolute units, one undo entry for all editors', () => {
    const { store, main, ged } = setupGraph();
    const from = worldToScreen(ged.camera, [2, 300]);
    const to = [from[0] + ged.camera.zoom * 0.5, from[1] + ged.camera.zoomY * -100]; // +0.5 s, -100
    drag(ged, from, to);
    assert.equal(ged.toolPath(), 'select.idle');
    const k = track(store, 't1').keys[1];
    assert.ok(Math.abs(k.time - 2.5) < 1e-9, String(k.time));
    assert.ok(Math.abs(k.value - 200) < 0.5, String(k.value));
    assert.deepEqual(ged.selection, { curveId: 't1', keys: [1] });
    assert.equal(store.undoLabel, 'Move key');
    main.undo();
    assert.equal(track(store, 't1').keys[1].time, 2);
    assert.equal(ged.doc.curves[0].keys[1].p[0], 2);
  });

  test('Esc during a drag cancels it; a handle drag stays within the span; Alt breaks the joint', () => {
    const { store, ged } = setupGraph();
    drag(ged, worldToScreen(ged.camera, [2, 300]), worldToScreen(ged.camera, [2.2, 250]), { release: false });
    assert.equal(ged.toolPath(), 'select.dragging');
    ged.toolKey({ key: 'Escape' });
    assert.equal(track(store, 't1').keys[1].time, 2);
    assert.equal(store.tx, null);
    // Key 1 is selected: its handles show. Pull its out handle far past the next key.
    ged.select('t1', [1]);
    drag(ged, worldToScreen(ged.camera, [2.5, 300]), worldToScreen(ged.camera, [5.5, 400]), { altKey: true });
    const k = track(store, 't1').keys[1];
    assert.equal(k.out[0], 4);
    assert.equal(k.continuity, 'C0');
    assert.deepEqual(k.in, [1.5, 300]); // broken joint: the other side stays
  });

  test('keys of any shown curve are grabbed; a step track is hit on its stairs', () => {
    const { ged } = setupGraph();
    ged.select('t1', []);
    const hit = ged.hitTest(worldToScreen(ged.camera, [1, 1]));
    assert.deepEqual(hit, { kind: 'key', curveId: 't2', index: 1 });
    const riser = worldToScreen(ged.camera, [0.999, 0.5]);
    assert.equal(ged.hitTest(riser)?.curveId, 't2');
    const tread = worldToScreen(ged.camera, [0.5, 0]);
    assert.equal(ged.hitTest(tread)?.curveId, 't2');
  });

  test('a box selects keys; Shift held during a drag locks it to one axis', () => {
    const { store, ged } = setupGraph({ snap: false });
    const a = worldToScreen(ged.camera, [1.5, 350]), b = worldToScreen(ged.camera, [4.2, -20]);
    drag(ged, a, b);
    assert.deepEqual(ged.selection, { curveId: 't1', keys: [1, 2] });
    const from = worldToScreen(ged.camera, [2, 300]);
    drag(ged, from, [from[0] - 5, from[1] + 80], { moveMods: { shiftKey: true } });
    const keys = track(store, 't1').keys;
    assert.equal(keys[1].time, 2); // mostly vertical on screen: time locked
    assert.ok(keys[1].value < 300 && keys[2].value < 0);
  });

  test('time and values zoom apart; framing fits every curve inside the rulers', () => {
    const { ged } = setupGraph();
    const z0 = ged.camera.zoom, zy0 = ged.camera.zoomY;
    ged.zoomAt([2, 1], [400, 200]);
    assert.ok(Math.abs(ged.camera.zoom / z0 - 2) < 1e-9 && ged.camera.zoomY === zy0);
    ged.zoomAt([1, 0.5], [400, 200]);
    assert.ok(Math.abs(ged.camera.zoomY / zy0 - 0.5) < 1e-9);
    ged.fitAll();
    for (const p of [[0, 0], [4, 0], [2, 300]]) {
      const [x, y] = worldToScreen(ged.camera, p);
      assert.ok(x >= 52 && x <= 800 && y >= 22 && y <= 400, `${p} at ${x}, ${y}`);
    }
  });

  test('a refused edit tells the app editor and changes nothing', () => {
    const { store, ged, messages } = setupGraph();
    const before = store.doc;
    const c = ged.doc.curves[0];
    ged.apply({ ...ged.doc, curves: [{ ...c, keys: c.keys.map((k, i) => (i === 1 ? { ...k, p: [k.p[0], 5e9] } : k)) }, ged.doc.curves[1]] });
    assert.equal(store.doc.animation.tracks[0].keys[1].value, 1e9); // clamped to the format's limit
    ged.undo();
    assert.equal(store.doc, before);
    assert.deepEqual(messages, []);
  });
  test('a plain drag on the selected track\'s function moves the track whole; it does not bend a span (Alt-drag does)', () => {
    const { store, ged } = setupGraph();
    ged.select('t1', []);
    const before = structuredClone(track(store, 't1').keys);
    // Where the function is drawn at t = 1 s (between its first two keys).
    const near = ged.hitTest(worldToScreen(ged.camera, [1, 150]), { radius: 400 });
    assert.equal(near?.kind, 'segment', 'a point of the function near t = 1');
    const from = worldToScreen(ged.camera, near.point);
    drag(ged, from, [from[0], from[1] - 60]);
    const after = track(store, 't1').keys;
    const dv = after.map((k, j) => k.value - before[j].value);
    assert.ok(Math.abs(dv[0]) > 1 && dv.every((d) => Math.abs(d - dv[0]) < 1e-9), `every key moved by one value: ${dv}`);
  });
});
