// The Select tool's bend drag (its `dragging` state with m.bending; the tool keeps six states): a
// drag on a segment of the selected curve, or Alt-drag on any segment, bends it (doc/pathops.js
// bendSegment): the point pressed follows the pointer exactly, the segment's ends stay, and smooth
// end keys keep their joint (their other handle follows). One transaction: recomputed from the
// press on every move; the dragging state's up commits one undo entry, its Esc / cancel / leave
// restore the curve.
import { bendSegment } from '../../doc/pathops.js';
import { segmentCount, locate } from '../../splines/index.js';

// Near an end the weights 1 / (b1^2 + b2^2) grow without bound: the grab is kept this far inside.
const T_MIN = 0.05;

export const bendingState = {
  enter(ed, e, m) {
    const { curveId, u } = m.hit;
    const c = ed.doc.curves.find((x) => x.id === curveId);
    const [i, t] = locate(segmentCount(c), u);
    m.bend = { curveId, i, t: Math.min(1 - T_MIN, Math.max(T_MIN, t)), from: ed.localAt(curveId, m.start.screen) };
    if (ed.selection.curveId !== curveId) ed.select(curveId, []);
    m.base = ed.begin('Bend segment');
    bendingState.move(ed, e, m);
  },
  move(ed, e, m) {
    const { curveId, i, t, from } = m.bend, to = ed.localAt(curveId, e.screen);
    try { ed.apply(bendSegment(m.base, curveId, i, t, [to[0] - from[0], to[1] - from[1]]).doc); } catch (err) {
      ed.notify(`That edit was not made: ${err.message}.`, 'error', { key: 'bend' });
    }
  },
};
