// Follow path's pick (tools/pickcurve.js, editor/animator/followpath.js) and the motion path's
// dot-keys (trail.js, dotkeys.js) driven headlessly by synthetic pointer events: what each state
// does, every refusal said, Esc and Cancel leaving the document as it was, one undo step per act.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { Editor } from '../../../../src/editor/editor.js';
import { Animator } from '../../../../src/editor/animator/animator.js';
import { installFollowPath } from '../../../../src/editor/animator/followpath.js';
import { createTrail } from '../../../../src/editor/animator/trail.js';
import { movePositionKey, dotKeys } from '../../../../src/editor/animator/dotkeys.js';
import { createTransformTool } from '../../../../src/editor/tools/transform.js';
import { checkAnimation } from '../../../../src/doc/scene.js';
import { restore } from '../../../../src/doc/restore.js';
import { canUndo } from '../../../../src/doc/history.js';
import { approx } from '../../helpers.js';

const corner = (p) => ({ p, in: p, out: p, continuity: 'C0' });
const doc = (tracks = []) => restore({
  format: 'spline-studio', version: 2,
  curves: [
    { id: 'box', type: 'bezier', closed: true, keys: [[0, 0], [40, 0], [40, 40], [0, 40]].map(corner), style: { fill: '#93c5fd' } },
    { id: 'road', name: 'Road', type: 'bezier', keys: [corner([100, 300]), corner([500, 300])] },
  ],
  scene: { nodes: [{ id: 'n', name: 'Box', shape: { curves: ['box'] }, pivot: [20, 20] }] },
  animation: { duration: 2, fps: 10, tracks },
});

function setup(d = doc()) {
  const editor = new Editor({ doc: d, validate: checkAnimation, width: 800, height: 600 });
  editor.setCamera({ x: 0, y: 0, zoom: 1 });
  const animator = new Animator(editor, { clock: () => 0 });
  editor.addTool(createTransformTool(animator));
  const trail = createTrail(animator);
  editor.addGrabber(trail.tool);
  const follow = installFollowPath(editor, animator);
  const messages = [];
  editor.on((what) => { if (what.message) messages.push(what.message.text); });
  editor.selectNode('n');
  editor.setTool('transform');
  const at = (type, screen, more = {}) => editor.pointerEvent(type, { screen, world: screen, button: 0, ...more });
  const click = (p) => { at('move', p); at('down', p); at('up', p); };
  return { editor, animator, follow, messages, at, click, last: () => messages[messages.length - 1] };
}

describe('Follow path: picking a curve', () => {
  test('the pick says why a click cannot be used, and a click on another curve makes the path track in one undo step', () => {
    const { editor, click, at, last } = setup();
    const before = editor.doc;
    editor.run('node.followPath');
    assert.equal(editor.toolPath(), 'pickCurve.picking');
    assert.match(last(), /Click the curve for "Box" to follow/);
    at('move', [300, 300]);
    assert.equal(editor.cursor, 'pointer', 'over the road');
    at('move', [20, 0]);
    assert.equal(editor.cursor, 'not-allowed', 'over the node\'s own curve');
    click([20, 0]);
    assert.match(last(), /a node cannot follow its own curve/);
    click([700, 100]);
    assert.match(last(), /that was empty space/);
    assert.equal(editor.doc, before);
    click([300, 300]);
    assert.equal(editor.toolPath(), 'transform.idle');
    assert.equal(editor.cursor, null);
    const track = editor.doc.animation.tracks[0];
    assert.deepEqual([track.channel, track.curve, track.keys.map((k) => [k.time, k.value])], ['path', 'road', [[0, 0], [2, 1]]]);
    editor.undo();
    assert.equal(editor.doc, before, 'one undo step');
  });

  test('Esc, the notice\'s Cancel, a second press and another tool each end the pick with nothing changed', () => {
    const { editor, last } = setup();
    const before = editor.doc;
    for (const end of [
      () => editor.toolKey({ key: 'Escape' }),
      () => editor.run('node.cancelPick'),
      () => editor.run('node.followPath'),
      () => editor.setTool('select'),
    ]) {
      editor.setTool('transform');
      editor.run('node.followPath');
      assert.equal(editor.tool, 'pickCurve');
      end();
      assert.notEqual(editor.tool, 'pickCurve');
      assert.match(last(), /Follow path cancelled: nothing changed/);
      assert.equal(editor.doc, before);
    }
    assert.equal(canUndo(editor.history), false);
  });

  test('keepOffset moves the path to start at the node; by name with a curve id; refusals without a node or a path', () => {
    const { editor, animator, last } = setup();
    editor.run('node.followPath', { curveId: 'road', keepOffset: true });
    assert.deepEqual(editor.doc.animation.tracks[0].offset, [20 - 100, 20 - 300]);
    approx(editor.pose.n.translate, [0, 0], 1e-12, 'at 0 s it has not moved');
    animator.setTime(1);
    approx(editor.pose.n.translate, [300 - 20 - 80, 300 - 20 - 280], 1e-9, 'halfway along the road, moved by the offset');
    editor.run('node.followPath', { curveId: 'box' });
    assert.match(last(), /cannot follow its own curve/);
    editor.run('node.removePath');
    assert.equal(editor.doc.animation.tracks.length, 0);
    editor.run('node.reversePath');
    assert.match(last(), /follows no path/);
    editor.selectNode(null);
    editor.run('node.followPath');
    assert.match(last(), /Select a node first/);
    assert.equal(editor.tool, 'transform');
  });
});

describe('dot-keys of the motion path', () => {
  const keyed = () => doc([
    { id: 'x', node: 'n', channel: 'translate.x', type: 'linear', keys: [{ time: 0, value: 0 }, { time: 2, value: 200 }] },
  ]);

  test('a dot-key per position key time, where the pivot is then; none on a path', () => {
    const d = keyed();
    assert.deepEqual(dotKeys(d, 'n'), [{ time: 0, world: [20, 20] }, { time: 2, world: [220, 20] }]);
    const along = restore({ ...structuredClone(d), animation: { ...d.animation, tracks: [...d.animation.tracks, { id: 'p', node: 'n', channel: 'path', curve: 'road', type: 'linear', keys: [{ time: 0, value: 0 }] }] } });
    assert.deepEqual(dotKeys(along, 'n'), []);
  });

  test('movePositionKey: a keyed axis moves its key, an axis without a track is keyed at every dot-key time, the others held', () => {
    const out = movePositionKey(keyed(), 'n', 2, [15, -30]);
    const track = (ch) => out.animation.tracks.find((t) => t.channel === ch).keys.map((k) => [k.time, k.value]);
    assert.deepEqual(track('translate.x'), [[0, 0], [2, 215]]);
    assert.deepEqual(track('translate.y'), [[0, 0], [2, -30]]);
    assert.deepEqual(restore(out), out);
  });

  test('a drag of a dot-key (not the playhead\'s) is one transaction: previewed, Esc restores, release commits one step', () => {
    const { editor, animator, at } = setup(keyed());
    animator.setTime(1);
    const before = editor.doc;
    at('move', [220, 20]);
    at('down', [220, 20]);
    at('move', [230, 60]);
    assert.equal(editor.inTransaction, true);
    assert.deepEqual(editor.doc.animation.tracks[0].keys[1].value, 210, 'live');
    editor.toolKey({ key: 'Escape' });
    assert.equal(editor.doc, before);
    at('up', [230, 60]);
    at('down', [220, 20]);
    at('move', [230, 60]);
    at('up', [230, 60]);
    assert.deepEqual(editor.doc.animation.tracks.map((t) => [t.channel, t.keys.map((k) => k.value)]), [['translate.x', [0, 210]], ['translate.y', [0, 40]]]);
    editor.undo();
    assert.equal(editor.doc, before, 'one undo step');
    assert.equal(editor.toolPath(), 'transform.idle', 'the tool never saw the drag');
  });

  test('the dot-key under the node now belongs to the tool: a press there moves the node', () => {
    const { editor, animator, at } = setup(keyed());
    animator.setTime(2);
    at('down', [220, 20]);
    assert.equal(editor.toolPath(), 'transform.pointing');
    at('up', [220, 20]);
    animator.setTime(1);
    at('down', [20, 20]);
    at('up', [20, 20]);
    assert.equal(animator.time, 0, 'a click on a dot-key takes the playhead to its time');
  });
});
