// The head of the Math panel: which segment of which curve is explained, and which keys feed
// each role of its geometry vector G (with a note when an end or corner key is repeated).
import { h, setText, roleNode, ROLE_COLORS } from './dom.js';
import { fmt } from './format.js';

export function mathHeading() {
  const title = h('h3', { className: 'math-title' });
  const curveName = h('p', { className: 'math-curve' });
  const keysLine = h('p', { className: 'math-keys' });
  const keysNote = h('p', { className: 'math-note' });
  const knotsNote = h('p', { className: 'math-note math-knots' });

  /** st: the curve's structure(); index: the segment; basis: its basis. */
  function render(curve, st, index, basis) {
    setText(title, `Segment ${index + 1} of ${st.count} · ${basis.label}`);
    setText(curveName, `“${curve.name}”`);
    curveName.title = curve.name;
    const roles = basis.roles, n = curve.keys.length, i = index, j = (index + 1) % n;
    let feeds, refs = null;
    if (st.refs) {
      refs = Array.from(st.refs.subarray(4 * i, 4 * i + 4));
      feeds = refs.map((r) => `key ${r + 1}`);
    } else if (curve.type === 'bezier') feeds = [`key ${i + 1}`, `key ${i + 1} out`, `key ${j + 1} in`, `key ${j + 1}`];
    else feeds = [`key ${i + 1}`, `key ${j + 1}`, `key ${i + 1} out`, `key ${j + 1} in`];
    keysLine.replaceChildren(h('span', { className: 'math-muted', textContent: 'From ' }));
    roles.forEach((role, k) => {
      if (k) keysLine.append(h('span', { className: 'math-muted', textContent: ' · ' }));
      keysLine.append(h('span', { className: 'math-feed' }, roleNode(role, ROLE_COLORS[k]), ` ${feeds[k]}`));
    });
    if (refs) keysLine.dataset.keys = refs.join(','); else delete keysLine.dataset.keys;
    const repeats = refs && new Set(refs).size < refs.length;
    keysNote.hidden = !repeats;
    if (repeats) setText(keysNote, curve.type === 'bspline'
      ? 'An end or corner (C0) key counts three times in the control sequence.'
      : 'At an end or a corner (C0) key, the missing neighbour is the key itself.');
    // A centripetal or chordal segment: its knot intervals |P_k+1 − P_k|^α, which make its M.
    const d = basis.intervals;
    knotsNote.hidden = !d;
    if (d) {
      setText(knotsNote, `Knot intervals |Pₖ₊₁ − Pₖ|^${basis.parameterization === 'chordal' ? '1' : '0.5'}: ${d.map(fmt).join(', ')} (M is this segment's own, Barry–Goldman).`);
      knotsNote.dataset.intervals = d.join(',');
    } else delete knotsNote.dataset.intervals;
  }

  return { elements: [title, curveName, keysLine, keysNote, knotsNote], render };
}
