// The Construction clip command (issue 16): the action `math.constructionClip` (the Math panel's
// button and the Animation menu's item run it) turns the explained segment's de Casteljau
// construction (constructionclip.js) into nodes and tracks on top of the scene, one undo step,
// with the segment's world place at the playhead (a curve in a node is taken through its matrix).
import { segmentBezier, applyAffine } from '../../splines/index.js';
import { mathSegment } from '../construction.js';
import { constructionClip } from './constructionclip.js';
import { actionsSince } from '../lifetime.js';

export function installConstructionClip(editor, animator) {
  const before = new Map(editor.actions);
  editor.defineAction('math.constructionClip', () => {
    const seg = mathSegment(editor);
    if (!seg) { editor.notify('Select a curve first: Construction clip animates the de Casteljau construction of the segment the Math panel explains.', 'info', { key: 'construction-clip' }); return; }
    const m = editor.matrixOf(seg.curve.id);
    const bez = segmentBezier(seg.curve, seg.index).map((p) => (m ? applyAffine(m, p) : p));
    // Dots 0.8% of the segment's size across, so they read at the size the segment is seen.
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const [x, y] of bez) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    const dotRadius = Math.max(1e-3, 0.008 * Math.hypot(x1 - x0, y1 - y0));
    let r;
    try { r = constructionClip(editor.doc, bez, { dotRadius }); } catch (err) {
      editor.notify(`Construction clip was not made: ${err.message}.`, 'error', { key: 'construction-clip' });
      return;
    }
    if (!editor.apply(r.doc, 'Construction clip')) return;
    editor.select(null);
    editor.selectNode(r.nodeId);
    animator.setTime(0);
    editor.notify(`Construction clip: segment ${seg.index + 1} of "${seg.curve.name}" drawn by de Casteljau as t goes from 0 to 1 over ${r.seconds} s, as nodes under "Construction clip". Play it (Space) or export it from the Animation menu; Undo removes it.`, 'info', { key: 'construction-clip' });
  });
  return { dispose: actionsSince(editor, before) };
}
