// Animating along a path from the interface (issue 15): the editor actions behind the node
// inspector's Path controls, callable by name from scripts and shortcuts too.
//   node.followPath [{ curveId, keepOffset }]  pick a curve on the canvas (or take curveId) for
//       the selected node to follow at constant speed over the whole animation: a path track,
//       progress 0 at the start to 1 at the end, linear. keepOffset (the inspector's Keep offset)
//       keeps the node where it is now by moving the path to start at it, as Blender's Follow
//       Path constraint keeps the object's own location as an offset; without it the pivot goes
//       onto the curve, as pasting a path into After Effects' Position does.
//   node.cancelPick                  end the pick, nothing changed
//   node.orientToPath [on]           turn the node along the path's tangent (the track's orient)
//   node.reversePath                 travel the path the other way, same timing
//   node.removePath                  delete the path track: the node is back on its translate
//   node.positionToPath              translate keys -> a new curve and a path track (spatial.js)
//   node.pathToPosition              the path track -> translate (and rotate) keys
// Each is one undo step and says what it did, or why it did nothing.
import { addPathTrack, reversePath, setTrackProps, removeTrack, trackOf } from '../../doc/tracks.js';
import { nodeById } from '../../doc/nodes.js';
import { pathPoint } from '../../anim/index.js';
import { positionToPath, pathToPosition } from './spatial.js';
import { createPickCurve } from '../tools/pickcurve.js';
import { lifetime, actionsSince } from '../lifetime.js';

const fmt = (v) => String(Math.round(v * 100) / 100);
const secs = (t) => `${fmt(t)} s`;

export function installFollowPath(editor, animator) {
  const life = lifetime(), before = new Map(editor.actions);
  const pick = createPickCurve();
  editor.addTool(pick.tool);
  life.add(() => { if (pick.picking) pick.cancel(editor); editor.removeTool(pick.tool.id); });
  const state = { keepOffset: false, pickingNode: null };
  const say = (text, level = 'info') => editor.notify(text, level, { key: 'pick-curve' });
  const nodeNow = () => editor.selectedNode();
  const pathOf = (node) => (node ? trackOf(editor.doc, node.id, 'path') : null);
  const curveName = (id) => editor.doc.curves.find((c) => c.id === id)?.name ?? id;
  const needNode = (what) => {
    const node = nodeNow();
    if (!node) say(`Select a node first: ${what}.`);
    return node;
  };

  /** Why `curveId` cannot be the path of `node` (null: it can). */
  function refusal(node, curveId) {
    const c = editor.doc.curves.find((x) => x.id === curveId);
    if (!c) return 'That curve is gone.';
    if (node.shape.curves.includes(curveId)) return `"${c.name}" is part of "${node.name}": a node cannot follow its own curve. Click another curve (Esc cancels).`;
    if (c.keys.length < 2) return `"${c.name}" has a single key: it has no length to follow. Click another curve (Esc cancels).`;
    return null;
  }

  function follow(node, curveId, keepOffset) {
    const doc = editor.doc, curve = doc.curves.find((c) => c.id === curveId);
    let offset = [0, 0];
    if (keepOffset) {
      // The pivot where it is now (in the parent's space) minus where the path starts.
      const pose = editor.pose?.[node.id] ?? animator.poseAt()[node.id];
      const start = pathPoint(curve, 0).point;
      offset = [pose.translate[0] + node.pivot[0] - start[0], pose.translate[1] + node.pivot[1] - start[1]];
    }
    const had = pathOf(node);
    let next;
    try { next = addPathTrack(doc, node.id, curveId, { orient: had?.orient ?? false, offset }); } catch (err) { say(`"${node.name}" does not follow a path: ${err.message}.`, 'error'); return false; }
    if (!editor.apply(next, `Follow path "${curve.name}"`)) return false;
    const moved = trackOf(doc, node.id, 'translate.x') || trackOf(doc, node.id, 'translate.y');
    say(`"${node.name}" follows "${curve.name}" from 0 s to ${secs(doc.animation.duration)} at constant speed${keepOffset ? ', kept where it is (offset from the path\'s start)' : ''}.`
      + `${moved ? ' Its position keys wait underneath (Remove path brings them back).' : ''} Ease its Path track in the timeline; Orient to path turns it along the curve.`);
    warnSpace(node, curve);
    return true;
  }

  // The path is read in the node's parent's space; a curve drawn in another (moving) space is
  // followed in its own coordinates, not where it is seen: said, not refused.
  function warnSpace(node, curve) {
    const holder = editor.nodeOfCurve(curve.id);
    if ((holder?.id ?? null) === (node.parent ?? null)) return;
    const a = editor.matrixOf(curve.id) ?? [1, 0, 0, 1, 0, 0];
    const b = (node.parent && editor.pose?.[node.parent]?.matrix) || [1, 0, 0, 1, 0, 0];
    if (a.every((v, i) => Math.abs(v - b[i]) <= 1e-9 * Math.max(1, Math.abs(v)))) return;
    editor.notify(`"${curve.name}" is drawn ${holder ? `inside node "${holder.name}"` : 'outside any node'}, and "${node.name}" moves in ${node.parent ? `"${nodeById(editor.doc, node.parent)?.name}"'s space` : 'the scene\'s space'}: it follows the curve's shape as if drawn there, not where it is seen now.`, 'warn', { key: 'path-space' });
  }

  editor.defineAction('node.followPath', (opts = {}) => {
    const node = needNode('Follow path makes the selected node travel along a curve you click');
    if (!node) return;
    const keepOffset = opts.keepOffset ?? state.keepOffset;
    if (opts.curveId) {
      const why = refusal(node, opts.curveId);
      if (why) { say(why.replace(/ Click another curve \(Esc cancels\)\./, ''), 'error'); return; }
      follow(node, opts.curveId, keepOffset);
      return;
    }
    if (pick.picking) { pick.cancel(editor); return; } // a second press ends the pick
    state.pickingNode = node.id;
    pick.start(editor, {
      accepts: (id) => refusal(nodeById(editor.doc, node.id) ?? node, id),
      empty: `Click a curve for "${node.name}" to follow: that was empty space. Esc cancels.`,
      onPick: (id) => { state.pickingNode = null; const n = nodeById(editor.doc, node.id); if (n) follow(n, id, keepOffset); },
      onCancel: () => { state.pickingNode = null; say('Follow path cancelled: nothing changed.'); },
    });
    editor.notify(`Click the curve for "${node.name}" to follow${keepOffset ? ' (it keeps its place: the path is moved to start at it)' : ''}. Esc cancels.`, 'info', { key: 'pick-curve', sticky: true, actions: [['Cancel', () => pick.cancel(editor)]] });
  });
  editor.defineAction('node.cancelPick', () => pick.cancel(editor));
  life.add(editor.on((what) => { if (what.loaded && pick.picking) pick.cancel(editor); }));

  const withPath = (what, fn) => {
    const node = needNode(what);
    const path = pathOf(node);
    if (node && !path) say(`"${node.name}" follows no path: press Follow path and click a curve first.`);
    if (node && path) fn(node, path);
  };
  editor.defineAction('node.orientToPath', (on) => withPath('Orient to path turns a node along its path', (node, path) => {
    const value = on ?? !path.orient;
    if (value === path.orient) return;
    editor.apply(setTrackProps(editor.doc, path.id, { orient: value }), value ? 'Orient to path' : 'Do not orient to path');
  }));
  editor.defineAction('node.reversePath', () => withPath('Reverse direction sends a node the other way along its path', (node, path) => {
    if (editor.apply(reversePath(editor.doc, path.id), 'Reverse path direction')) say(`"${node.name}" now travels "${curveName(path.curve)}" the other way, with the same timing.`);
  }));
  editor.defineAction('node.removePath', () => withPath('Remove path stops a node following a path', (node, path) => {
    if (editor.apply(removeTrack(editor.doc, path.id), 'Remove path')) say(`"${node.name}" no longer follows "${curveName(path.curve)}": it is back on its own position. The curve stays.`);
  }));
  editor.defineAction('node.positionToPath', () => {
    const node = needNode('Position to path turns its position keys into a path');
    if (!node) return;
    let r;
    try { r = positionToPath(editor.doc, node.id); } catch (err) { say(`No path was made: ${err.message}.`, 'error'); return; }
    if (!editor.apply(r.doc, 'Position to path')) return;
    say(`"${node.name}" now follows "Path of ${node.name}", a curve of ${r.curveKeys} keys through its ${r.keys} positions${r.nodeId ? ' (in a node of its own under the same parent)' : ''}; the timing is kept at the keys, and ${r.maxError < 0.005 ? 'the motion is the same at every frame' : `the motion is within ${fmt(r.maxError)} units of the old one at every frame`}.`);
  });
  editor.defineAction('node.pathToPosition', () => withPath('Path to position turns a path into position keys', (node, path) => {
    let r;
    try { r = pathToPosition(editor.doc, node.id); } catch (err) { say(`No keys were made: ${err.message}.`, 'error'); return; }
    if (!editor.apply(r.doc, 'Path to position')) return;
    say(r.mode === 'keys'
      ? `"${node.name}" has position keys at its path's ${r.count} key times instead of the path (the same motion at every frame${r.rotated ? '; the orientation became rotation keys' : ''}).`
      : `"${node.name}" has a position key at every frame (${r.count}) instead of the path: keys at the path's ${path.keys.length} key times alone would cut its corners${r.rotated ? '; the orientation became rotation keys too' : ''}.`);
  }));

  life.add(actionsSince(editor, before));
  return {
    get keepOffset() { return state.keepOffset; },
    setKeepOffset(on) { state.keepOffset = !!on; },
    /** The node whose path is being picked, or null. */
    get pickingNode() { return pick.picking ? state.pickingNode : null; },
    dispose: life.dispose,
  };
}
