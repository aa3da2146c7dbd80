// The curve editor's view of a document with shape keys (an Editor docView; editor.js): every
// curve with a shape track is shown as it is at the playhead, so the canvas, hit testing, the
// key fields and every tool see and edit the curve the person sees. Writing back (put):
//   - a curve whose keys an edit changed, keeping its key count, type and closedness, gets a
//     shape key at the playhead: the key there is replaced, or one is added (the rule of every
//     animated channel, After Effects' once a property's stopwatch is on);
//   - an edit that changed the shape track itself (a structural edit of commands.js, which makes
//     it in every shape key; Key shape; keys moved in the timeline) is kept as the command made it;
//   - a structural change the track did not follow is refused (no command leaves a curve whose
//     shape keys disagree with it);
//   - other fields (name, style, hidden) are the curve's own and pass through.
// The curve's own `keys` are the shape it was last edited to (the shape it keeps when its shape
// keys are removed). Pure but for the time, read through `time()`; `takeWrites()` hands over the
// curves that got a new shape key since it was last called (for the notice).
import { curveAt, hasShapeTracks } from '../../anim/shapes.js';
import { setShapeKey, shapeTrackFor } from '../../doc/shapekeys.js';

export function createShapeView(time) {
  let writes = [];

  function get(doc) {
    if (!hasShapeTracks(doc)) return doc;
    const t = time();
    let curves = null;
    doc.curves.forEach((c, i) => {
      const at = curveAt(doc, c, t);
      if (at === c) return;
      curves ??= doc.curves.slice();
      curves[i] = at;
    });
    return curves ? { ...doc, curves } : doc;
  }

  function put(base, edited) {
    if (!hasShapeTracks(base)) return edited;
    const view = get(base), t = time();
    if (edited === view) return base;
    const shown = new Map(view.curves.map((c) => [c.id, c]));
    const stored = new Map(base.curves.map((c) => [c.id, c]));
    let out = edited, curves = null;
    const added = [];
    edited.curves.forEach((c, i) => {
      const v = shown.get(c.id), track = shapeTrackFor(edited, c.id);
      if (!v || !track || track !== shapeTrackFor(view, c.id)) return; // not keyed, or the edit made its track
      let next;
      if (c === v) next = stored.get(c.id);
      else if (c.keys === v.keys) next = { ...c, keys: stored.get(c.id).keys };
      else {
        if (c.keys.length !== v.keys.length || c.type !== v.type || !!c.closed !== !!v.closed) {
          throw new Error(`"${c.name}" has shape keys, and this edit changes its keys in a way its shape keys cannot follow`);
        }
        if (!track.keys.some((k) => Math.abs(k.time - t) <= 1e-9)) added.push(c.name);
        out = setShapeKey(out, c.id, t, c.keys);
        next = c;
      }
      if (next === c) return;
      curves ??= edited.curves.slice();
      curves[i] = next;
    });
    if (curves) out = { ...out, curves };
    writes = added.length ? { names: added, time: t } : writes;
    return out;
  }

  return {
    get, put,
    /** { names, time } of the curves that got a new shape key since the last call, or null. */
    takeWrites() { const w = writes; writes = []; return w.names ? w : null; },
    /** Forget what takeWrites would have said (an edit that was cancelled). */
    forget() { writes = []; },
  };
}
