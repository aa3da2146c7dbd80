// The de Casteljau construction at t in the Math panel, on the segment's Bezier form, in the
// canvas' colours: the Bezier control points A B C D (only for other kinds), the level-1 points
// P Q R, the level-2 points S T, and the point P(t).
import { segmentBezier, deCasteljau } from '../../../splines/index.js';
import { COLORS } from '../../canvas.js';
import { h, setText } from './dom.js';
import { pair } from './format.js';

export function mathCasteljau() {
  const note = h('p', { className: 'math-note' });
  const list = h('div', { className: 'math-casteljau' });
  list.setAttribute('role', 'list');
  list.setAttribute('aria-label', 'de Casteljau construction');
  const castRow = (name, formula, color, level) => {
    const value = h('span', { className: 'math-num' });
    const row = h('div', { className: `math-cast-row level-${level}` },
      h('span', { className: 'math-dot', ariaHidden: 'true' }), h('span', { className: 'math-cast-name', textContent: name }),
      h('span', { className: 'math-cast-formula', textContent: formula }), value);
    row.setAttribute('role', 'listitem');
    row.dataset.point = name;
    row.firstChild.style.background = color;
    list.append(row);
    return { row, value };
  };
  const bezForm = ['A', 'B', 'C', 'D'].map((n) => castRow(n, '', COLORS.polygon, 0));
  const level1 = [['P', '(1−t)A + tB'], ['Q', '(1−t)B + tC'], ['R', '(1−t)C + tD']].map(([n, f]) => castRow(n, f, COLORS.blue, 1));
  const level2 = [['S', '(1−t)P + tQ'], ['T', '(1−t)Q + tR']].map(([n, f]) => castRow(n, f, COLORS.violet, 2));
  const red = castRow('P(t)', '(1−t)S + tT', COLORS.red, 3);

  /** Segment `index` of curve at t. */
  function update(curve, index, t) {
    const isBezier = curve.type === 'bezier';
    setText(note, isBezier ? 'The construction of the notes, as drawn on the canvas:'
      : 'de Casteljau on the segment\'s Bezier form (exact; A B C D here are its Bezier control points), as drawn on the canvas:');
    const bez = segmentBezier(curve, index);
    const dc = deCasteljau(bez, t);
    bezForm.forEach((r, k) => { r.row.hidden = isBezier; if (!isBezier) setText(r.value, pair(bez[k])); });
    level1.forEach((r, k) => setText(r.value, pair(dc.level1[k])));
    level2.forEach((r, k) => setText(r.value, pair(dc.level2[k])));
    setText(red.value, pair(dc.point));
  }

  // Construction clip (issue 16): this construction as nodes and tracks, to play and export.
  const clip = h('button', { type: 'button', className: 'small math-clip', textContent: 'Construction clip', title: 'Add this construction to the document as an animation: t from 0 to 1 over 3 s (nodes and tracks), to play or export as video, GIF or Lottie' });
  clip.dataset.action = 'math.constructionClip';
  return { elements: [note, list, clip], update };
}
