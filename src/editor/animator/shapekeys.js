// Shape keys in the studio (issue 17): the curve editor shows every curve at the playhead and an
// edit of a keyed curve writes a shape key there (shapeview.js, installed as the editor's
// docView), and the actions behind the inspector's Shape keys row and the timeline's curve rows:
//   shape.key [curveId]      Key shape: the curve's keys as they are at the playhead become a
//                            shape key there (its first one starts its shape track)
//   shape.remove [curveId]   Remove shape keys: the curve keeps the shape it has at the playhead
// Morph to... is morphing.js's. Auto-key does not start shape keys (drawing with it on would key
// every stroke, as Blender keys no shapes in edit mode); Key shape does, and once a curve has
// them every edit at the playhead is keyed, with a notice the first time at each new time.
import { lifetime, actionsSince } from '../lifetime.js';
import { createShapeView } from './shapeview.js';
import { setShapeKey, removeShapeTrack, shapeTrackFor } from '../../doc/shapekeys.js';
import { hasShapeTracks, curveAt } from '../../anim/shapes.js';

const at = (t) => `${Number(t.toFixed(2))} s`;
const quote = (s) => `“${String(s).slice(0, 60)}”`;

export function installShapeKeys(editor, animator) {
  const life = lifetime(), before = new Map(editor.actions);
  const view = createShapeView(() => animator.time);
  editor.setDocView(view);
  life.add(() => editor.setDocView(null));
  const storeDoc = () => editor.draft ?? editor.history.present;
  // The playhead moved: the keyed curves are shown where they are now.
  life.add(animator.on((what) => { if (what.time && hasShapeTracks(storeDoc())) editor.refreshView(); }));
  life.add(editor.on((what) => {
    if (what.cancelled) { view.forget(); return; }
    if (!what.doc || what.preview || what.external) return;
    const w = view.takeWrites();
    if (w) {
      const names = w.names.map(quote).join(', ');
      editor.notify(`Shape key added at ${at(w.time)} to ${names}: a curve with shape keys is keyed where it is edited, as any animated channel is. Undo takes it back; Remove shape keys keeps one shape.`, 'info', { key: 'shape-key' });
    }
  }));

  const target = (curveId) => {
    const id = curveId ?? editor.selection.curveId ?? (editor.selection.curves?.length === 1 ? editor.selection.curves[0] : null);
    const c = id ? editor.doc.curves.find((x) => x.id === id) : null;
    if (!c) editor.notify('Select a curve first: Key shape stores its keys at the playhead, so that it can change shape over time.', 'info', { key: 'shape-key' });
    return c;
  };

  function keyShape(curveId) {
    const c = target(curveId);
    if (!c) return false;
    if (c.keys.length < 2) { editor.notify(`${quote(c.name)} has one key: draw its outline first, then key its shape.`, 'info', { key: 'shape-key' }); return false; }
    const t = animator.time, track = shapeTrackFor(editor.doc, c.id);
    const there = track?.keys.some((k) => Math.abs(k.time - t) <= 1e-9);
    let doc;
    try { doc = setShapeKey(editor.doc, c.id, t, curveAt(editor.doc, c, t).keys); } catch (err) { editor.notify(`No shape key was made: ${err.message}.`, 'error'); return false; }
    if (!editor.apply(doc, 'Key shape')) return false;
    view.takeWrites(); // said here
    const n = shapeTrackFor(editor.doc, c.id)?.keys.length ?? 0;
    editor.notify(there
      ? `${quote(c.name)}: its shape key at ${at(t)} is the shape it has now.`
      : n === 1
        ? `${quote(c.name)} keyed at ${at(t)}: move the playhead and edit it there to key another shape; in between, every key moves from one shape to the next with the track's timing.`
        : `${quote(c.name)} keyed at ${at(t)}: ${n} shape keys.`, 'info', { key: 'shape-key' });
    return true;
  }

  function removeShapeKeys(curveId) {
    const c = target(curveId);
    if (!c) return false;
    if (!shapeTrackFor(editor.doc, c.id)) { editor.notify(`${quote(c.name)} has no shape keys.`, 'info', { key: 'shape-key' }); return false; }
    if (!editor.apply(removeShapeTrack(editor.doc, c.id, c.keys), 'Remove shape keys')) return false;
    editor.notify(`${quote(c.name)} has no shape keys now: it keeps the shape it had at ${at(animator.time)}.`, 'info', { key: 'shape-key' });
    return true;
  }

  editor.defineAction('shape.key', (curveId) => keyShape(curveId));
  editor.defineAction('shape.remove', (curveId) => removeShapeKeys(curveId));
  life.add(actionsSince(editor, before));
  return { view, keyShape, removeShapeKeys, trackOf: (id) => shapeTrackFor(editor.doc, id), dispose: life.dispose };
}
