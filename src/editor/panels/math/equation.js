// The equation of the Math panel, [a b c d]^T = M · G: the characteristic matrix M of the basis
// (built once per basis, printed exactly), the geometry vector G and the coefficients for x and
// y in one table, and x(t), y(t) written out as cubics.
import { coefficients } from '../../../splines/index.js';
import { h, setText, roleNode, ROLE_COLORS } from './dom.js';
import { fmt, matrixForm, polynomial } from './format.js';

export function mathEquation() {
  const matrixCaption = h('p', { className: 'math-caption' });
  const matrixTable = h('table', { className: 'math-matrix' });
  matrixTable.setAttribute('aria-label', 'Characteristic matrix');

  // Geometry and coefficients: one table, roles then coefficients.
  const valuesTable = h('table', { className: 'math-values' });
  const gCells = [], coefCells = [];
  // x(t) = a t³ + b t² + c t + d, one span per term so that lines wrap between terms.
  const poly = ['x', 'y'].map((axis) => {
    const terms = [0, 1, 2, 3].map(() => h('span', { className: 'math-term' }));
    const el = h('div', { className: 'math-poly' }, h('span', { className: 'math-term', textContent: `${axis}(t) =` }));
    for (const term of terms) el.append(' ', term);
    el.dataset.axis = axis;
    return { el, terms };
  });

  /** The structure that depends only on the basis: M, and the rows of G and of the coefficients. */
  function build(basis) {
    const n = basis.size, roles = basis.roles;
    // A centripetal or chordal segment's own matrix has no exact short form: 3 decimals, to fit.
    const { factor, entries } = basis.intervals
      ? { factor: null, entries: basis.matrix.map((v) => fmt(Math.round(v * 1e3) / 1e3)) }
      : matrixForm(basis.matrix);
    matrixCaption.replaceChildren(`${basis.label} matrix: [a b c d]ᵀ = M · G`);
    const coefNames = ['a', 'b', 'c', 'd'].slice(4 - n);
    const rows = [];
    for (let r = 0; r < n; r++) {
      const tr = h('tr');
      tr.append(h('th', { className: 'math-vec', textContent: coefNames[r], scope: 'row' }));
      if (r === 0) {
        const eq = h('td', { className: 'math-op', textContent: '=', rowSpan: n });
        tr.append(eq);
        if (factor) tr.append(h('td', { className: 'math-factor', textContent: `${factor} ×`, rowSpan: n }));
      }
      for (let c = 0; c < n; c++) {
        const td = h('td', { className: 'math-m', textContent: entries[r * n + c] });
        if (c === 0) td.classList.add('first');
        if (c === n - 1) td.classList.add('last');
        tr.append(td);
      }
      if (r === 0) tr.append(h('td', { className: 'math-op', textContent: '·', rowSpan: n }));
      tr.append(h('td', { className: 'math-vec' }, roleNode(roles[r], ROLE_COLORS[r])));
      if (r === 0) tr.classList.add('top');
      if (r === n - 1) tr.classList.add('bottom');
      rows.push(tr);
    }
    matrixTable.replaceChildren(h('tbody', {}, ...rows));
    if (factor) matrixTable.dataset.factor = factor; else delete matrixTable.dataset.factor;

    // Values: G (role, x, y) then the coefficients (a..d, x, y).
    gCells.length = 0; coefCells.length = 0;
    const head = h('thead', {}, h('tr', {}, h('th', { className: 'math-group', textContent: 'G', scope: 'col' }), h('th', { textContent: 'x', scope: 'col' }), h('th', { textContent: 'y', scope: 'col' })));
    const gBody = h('tbody', { className: 'math-g' });
    for (let k = 0; k < n; k++) {
      const th = h('th', { scope: 'row' }, roleNode(roles[k], ROLE_COLORS[k]));
      const x = h('td', { className: 'math-num' }), y = h('td', { className: 'math-num' });
      gCells.push([x, y]);
      gBody.append(h('tr', {}, th, x, y));
    }
    const cHead = h('tr', { className: 'math-subhead' }, h('th', { className: 'math-group', textContent: 'M · G', scope: 'col', colSpan: 3 }));
    const cBody = h('tbody', { className: 'math-coef' }, cHead);
    for (let r = 0; r < n; r++) {
      const x = h('td', { className: 'math-num' }), y = h('td', { className: 'math-num' });
      x.dataset.axis = 'x'; y.dataset.axis = 'y'; x.dataset.coef = y.dataset.coef = coefNames[r];
      coefCells.push([x, y]);
      cBody.append(h('tr', {}, h('th', { scope: 'row', textContent: coefNames[r] }), x, y));
    }
    valuesTable.replaceChildren(head, gBody, cBody);
    valuesTable.setAttribute('aria-label', 'Geometry vector and coefficients');
  }

  /** G of the segment (as built for basis): its values, the coefficients M · G and the cubics. */
  function update(basis, G) {
    const n = basis.size;
    const cx = coefficients(basis, G.map((p) => p[0])), cy = coefficients(basis, G.map((p) => p[1]));
    for (let k = 0; k < n; k++) { setText(gCells[k][0], fmt(G[k][0])); setText(gCells[k][1], fmt(G[k][1])); }
    for (let r = 0; r < n; r++) {
      setText(coefCells[r][0], fmt(cx[r])); setText(coefCells[r][1], fmt(cy[r]));
      coefCells[r][0].dataset.value = String(cx[r]); coefCells[r][1].dataset.value = String(cy[r]);
    }
    [cx, cy].forEach((c, a) => polynomial(c).forEach((text, k) => setText(poly[a].terms[k], text)));
  }

  return { matrix: [matrixCaption, matrixTable], values: [valuesTable, ...poly.map((p) => p.el)], build, update };
}
