// "The four bases" in the Math panel (issue 16): the explained segment's geometry vector in each
// of Hermite, Bezier, B-spline and Catmull-Rom, each with its change-of-basis matrix
// M_to^-1 · M_from (splines/rebase.js) printed exactly, the resulting G, and whether the
// conversion is exact (the deviation of the two evaluations at 17 values of t is shown when it is
// not rounding). A collapsible section, open by default, so the rest of the panel stays in reach.
import { segmentInBases } from '../../../splines/rebase.js';
import { h, setText, roleNode, ROLE_COLORS } from './dom.js';
import { fmt, matrixForm } from './format.js';

const NOTE_UNIFORM = 'Every cubic basis spans every cubic: this segment alone converts exactly into each. As a curve, B-spline and Catmull-Rom segments share points of G with their neighbours, so a whole curve converts exactly to those kinds only where its joints already have their continuity (Curve type fits otherwise).';
const NOTE_KNOTS = 'This segment\u2019s own M comes from its knots (distances between its keys), so it converts exactly into the four uniform bases shown; no fixed matrix takes a segment into centripetal or chordal form (the knots depend on the points being solved for): that conversion is a fit.';

export function mathBases() {
  const details = h('details', { className: 'math-bases', open: true });
  const sub = (text) => h('sub', { textContent: text });
  const summary = h('summary', { className: 'math-caption' }, 'The four bases: G', sub('to'), ' = M', sub('to'), '\u207b\u00b9 \u00b7 M', sub('from'), ' \u00b7 G');
  const list = h('div', { className: 'math-bases-list' });
  const note = h('p', { className: 'math-note' });
  details.append(summary, list, note);
  let cards = null; // per basis: { title, badge, matrix cells, factor, G cells }

  function build(bases) {
    cards = bases.map((b) => {
      const title = h('span', { className: 'math-basis-name' });
      const badge = h('span', { className: 'math-badge' });
      const table = h('table', { className: 'math-matrix math-change' });
      table.setAttribute('aria-label', `${b.basis.label}: change of basis and G`);
      const m = [], g = [];
      const factor = h('td', { className: 'math-factor', rowSpan: 4 });
      const rows = [0, 1, 2, 3].map((r) => {
        const tr = h('tr', { className: r === 0 ? 'top' : r === 3 ? 'bottom' : '' });
        if (r === 0) tr.append(factor);
        for (let c = 0; c < 4; c++) {
          const td = h('td', { className: `math-m${c === 0 ? ' first' : ''}${c === 3 ? ' last' : ''}` });
          m.push(td); tr.append(td);
        }
        if (r === 0) tr.append(h('td', { className: 'math-op', textContent: '\u00b7G =', rowSpan: 4 }));
        const role = h('th', { className: 'math-vec', scope: 'row' }, roleNode(b.basis.roles[r], ROLE_COLORS[r]));
        const x = h('td', { className: 'math-num' }), y = h('td', { className: 'math-num' });
        g.push([x, y]);
        tr.append(role, x, y);
        return tr;
      });
      table.append(h('tbody', {}, ...rows));
      const card = h('div', { className: 'math-basis-card' }, h('p', { className: 'math-basis-head' }, title, badge), table);
      card.dataset.basis = b.id;
      list.append(card);
      return { card, title, badge, m, g, factor, table };
    });
  }

  /** Segment `index` of `curve`. */
  function update(curve, index) {
    const r = segmentInBases(curve, index);
    if (!cards) build(r.bases);
    const size = Math.max(1, ...r.G.map((p) => Math.hypot(p[0], p[1])));
    r.bases.forEach((b, k) => {
      const c = cards[k];
      setText(c.title, `${b.basis.label}${b.own ? ' (its own)' : ''}`);
      c.card.classList.toggle('own', b.own);
      const exact = b.deviation <= 1e-9 * size;
      setText(c.badge, exact ? 'exact' : `off by ${fmt(b.deviation)}`);
      c.badge.classList.toggle('inexact', !exact);
      c.card.dataset.exact = String(exact);
      const { factor, entries } = r.from.intervals
        ? { factor: null, entries: b.matrix.map((v) => fmt(Math.round(v * 1e3) / 1e3)) }
        : matrixForm(b.matrix);
      setText(c.factor, factor ? `${factor} \u00d7` : '');
      c.factor.hidden = !factor;
      entries.forEach((e, q) => setText(c.m[q], e));
      c.table.dataset.matrix = b.matrix.join(',');
      b.G.forEach((p, q) => { setText(c.g[q][0], fmt(p[0])); setText(c.g[q][1], fmt(p[1])); c.g[q][0].dataset.value = String(p[0]); c.g[q][1].dataset.value = String(p[1]); });
    });
    setText(note, r.from.intervals ? NOTE_KNOTS : NOTE_UNIFORM);
  }

  return { el: details, update };
}
