// The "Show math" panel: the class notes' math for the one segment that the canvas construction
// explains (mathSegment in construction.js). It shows the basis, its characteristic matrix M, the
// geometry vector G, the coefficients [a b c d]^T = M · G for x and y, the cubic written out, a
// plot of the four basis functions (the weights of G) with a marker at t, the t slider, and the
// de Casteljau points at t on the segment's Bezier form, in the canvas' colours.
// The DOM is built once (and the matrix once per basis); afterwards an update only writes the
// text nodes whose value changed and redraws the small plot when t or the basis changed, so it
// stays cheap during drags. All text goes through textContent (curve names are user data).
import { coefficients, weights, geometry, structure, segmentBezier, deCasteljau } from '../../splines/index.js';
import { COLORS } from '../canvas.js';
import { mathSegment } from '../construction.js';

const MINUS = '\u2212';
/** Colours of the four basis functions (and of their roles in G), distinct from the construction's. */
export const ROLE_COLORS = ['#0891b2', '#ea580c', '#16a34a', '#c026d3'];
const HINT = 'Select a curve (click it) to see the math of one of its segments.';
const PLOT_W = 250, PLOT_H = 130;

// --- number formatting ----------------------------------------------------------------------

/** At most 4 decimals, trailing zeros dropped, a real minus sign, never "-0". */
export function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  const r = Math.round(v * 1e4) / 1e4;
  if (r === 0) return '0';
  let s = r.toFixed(4);
  s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s.replace('-', MINUS);
}
/** Exactly 4 decimals (weights in a steady column). */
const fixed4 = (v) => { const s = (Math.round(v * 1e4) / 1e4 || 0).toFixed(4); return s.replace('-', MINUS); };
const pair = (p) => `(${fmt(p[0])}, ${fmt(p[1])})`;

function rational(v) {
  for (let q = 1; q <= 720; q++) {
    const p = Math.round(v * q);
    if (Math.abs(v * q - p) < 1e-9) return [p, q];
  }
  return null;
}
const gcd = (a, b) => (b ? gcd(b, a % b) : a);

/**
 * How to print a matrix exactly: as terminating decimals when every entry is one (Hermite,
 * Bezier: integers; Catmull-Rom: halves, as in the notes), otherwise as 1/L times integers
 * (B-spline: 1/6 ×, as in the notes). { factor: '1/6' | null, entries: [strings] }.
 */
export function matrixForm(matrix) {
  const rs = matrix.map(rational);
  if (rs.some((r) => !r)) return { factor: null, entries: matrix.map(fmt) };
  const L = rs.reduce((l, [, q]) => (l / gcd(l, q)) * q, 1);
  let k = L;
  while (k % 2 === 0) k /= 2;
  while (k % 5 === 0) k /= 5;
  const decimalsExact = k === 1 && matrix.every((v) => Math.abs(Math.round(v * 1e4) / 1e4 - v) < 1e-12);
  if (decimalsExact) return { factor: null, entries: matrix.map(fmt) };
  return { factor: `1/${L}`, entries: rs.map(([p, q]) => fmt(p * (L / q))) };
}

// --- DOM helpers ----------------------------------------------------------------------------

const h = (tag, props = {}, ...children) => {
  const { ariaHidden, ...rest } = props;
  const el = Object.assign(document.createElement(tag), rest);
  if (ariaHidden) el.setAttribute('aria-hidden', 'true');
  el.append(...children);
  return el;
};
const setText = (el, text) => { if (el.textContent !== text) el.textContent = text; };

/** A role name in the notes' spelling: "P0" is shown as P with a subscript 0 (textContent "P0"). */
function roleNode(role, color) {
  const m = /^([A-Za-z]+)(\d*)$/.exec(role);
  const el = h('span', { className: 'math-role' }, m ? m[1] : role);
  if (m && m[2]) el.append(h('sub', { textContent: m[2] }));
  if (color) el.style.color = color;
  return el;
}

// --- the plot of the basis functions --------------------------------------------------------

const plotCache = new Map();
function basisSamples(basis) {
  let s = plotCache.get(basis);
  if (s) return s;
  const N = 96, n = basis.size, values = Array.from({ length: n }, () => new Float64Array(N + 1));
  let lo = 0, hi = 1;
  for (let j = 0; j <= N; j++) {
    const w = weights(basis, j / N);
    for (let k = 0; k < n; k++) { values[k][j] = w[k]; lo = Math.min(lo, w[k]); hi = Math.max(hi, w[k]); }
  }
  const pad = 0.06 * (hi - lo);
  s = { N, values, lo: lo - pad, hi: hi + pad };
  plotCache.set(basis, s);
  return s;
}

function drawPlot(canvas, basis, t) {
  const dpr = window.devicePixelRatio || 1;
  const W = Math.round(PLOT_W * dpr), H = Math.round(PLOT_H * dpr);
  if (canvas.width !== W || canvas.height !== H) { canvas.width = W; canvas.height = H; }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, W, H);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const { N, values, lo, hi } = basisSamples(basis);
  const L = 24, R = 8, T = 6, B = 16, w = PLOT_W - L - R, hgt = PLOT_H - T - B;
  const X = (u) => L + u * w, Y = (v) => T + ((hi - v) / (hi - lo)) * hgt;
  const crisp = (v) => Math.round(v * dpr) / dpr + 0.5 / dpr;
  ctx.font = '10px ui-monospace, SFMono-Regular, Menlo, Consolas, monospace';
  ctx.lineWidth = 1;
  // Frame: weight 0 and 1, t = 0, 0.5 and 1.
  ctx.strokeStyle = '#e5e7eb';
  ctx.beginPath();
  for (const v of [1]) { ctx.moveTo(L, crisp(Y(v))); ctx.lineTo(L + w, crisp(Y(v))); }
  for (const u of [0.5, 1]) { ctx.moveTo(crisp(X(u)), T); ctx.lineTo(crisp(X(u)), T + hgt); }
  ctx.stroke();
  ctx.strokeStyle = '#9ca3af';
  ctx.beginPath();
  ctx.moveTo(L, crisp(Y(0))); ctx.lineTo(L + w, crisp(Y(0)));
  ctx.moveTo(crisp(X(0)), T); ctx.lineTo(crisp(X(0)), T + hgt);
  ctx.stroke();
  ctx.fillStyle = '#6b7280';
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  ctx.fillText('0', L - 4, Y(0)); ctx.fillText('1', L - 4, Y(1));
  ctx.textAlign = 'center'; ctx.textBaseline = 'top';
  ctx.fillText('0', X(0), T + hgt + 3); ctx.fillText('0.5', X(0.5), T + hgt + 3); ctx.fillText('1', X(1), T + hgt + 3);
  ctx.font = 'italic 11px Georgia, "Times New Roman", serif';
  ctx.fillText('t', X(0.75), T + hgt + 2);
  // The basis functions.
  ctx.lineWidth = 1.75; ctx.lineJoin = 'round';
  values.forEach((vals, k) => {
    ctx.beginPath();
    for (let j = 0; j <= N; j++) { const x = X(j / N), y = Y(vals[j]); j ? ctx.lineTo(x, y) : ctx.moveTo(x, y); }
    ctx.strokeStyle = ROLE_COLORS[k % ROLE_COLORS.length];
    ctx.stroke();
  });
  // The marker at t and the value of each function there.
  const mx = crisp(X(t));
  ctx.strokeStyle = 'rgba(17, 24, 39, 0.55)'; ctx.lineWidth = 1;
  ctx.setLineDash([3, 2]);
  ctx.beginPath(); ctx.moveTo(mx, T); ctx.lineTo(mx, T + hgt); ctx.stroke();
  ctx.setLineDash([]);
  weights(basis, t).forEach((v, k) => {
    ctx.beginPath(); ctx.arc(X(t), Y(v), 3.5, 0, 2 * Math.PI);
    ctx.fillStyle = ROLE_COLORS[k % ROLE_COLORS.length]; ctx.fill();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 1.25; ctx.stroke();
  });
}

// --- the panel ------------------------------------------------------------------------------

export function mountMathPanel(root, ed) {
  const hint = h('p', { className: 'hint math-hint', textContent: HINT });
  const body = h('div', { className: 'math-body' });
  const section = h('section', { className: 'math' }, h('h2', { id: 'math-heading', textContent: 'Math' }), hint, body);
  section.setAttribute('aria-labelledby', 'math-heading');
  root.replaceChildren(section);

  // Heading and which keys feed the segment.
  const title = h('h3', { className: 'math-title' });
  const curveName = h('p', { className: 'math-curve' });
  const keysLine = h('p', { className: 'math-keys' });
  const keysNote = h('p', { className: 'math-note' });

  // [a b c d]^T = M · G.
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

  // The plot, its legend (role and weight at t) and P(t).
  const canvas = h('canvas', { className: 'math-plot' });
  canvas.setAttribute('role', 'img');
  canvas.style.width = `${PLOT_W}px`; canvas.style.height = `${PLOT_H}px`;
  const legend = h('ul', { className: 'math-legend' });
  legend.setAttribute('aria-label', 'Weights at t');
  const weightCells = [];
  const pointLine = h('p', { className: 'math-point' });
  const pointValue = h('span', { className: 'math-num' });
  pointLine.append(h('span', { textContent: 'P(t) = Σ weight · G = ' }), pointValue);

  // The t slider.
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.001', className: 'math-slider' });
  slider.setAttribute('aria-label', 't');
  const tOut = h('output', { className: 'math-num' });
  const tRow = h('div', { className: 'math-t' }, h('span', { className: 'math-t-label', textContent: 't', ariaHidden: 'true' }), slider, tOut);
  slider.addEventListener('input', () => {
    const v = Math.min(1, Math.max(0, Number(slider.value)));
    if (!Number.isFinite(v)) return;
    ed.mathT = v;
    ed.emit({ overlay: true, math: true });
  });
  // The range's own keys must not also reach the editor's shortcuts (arrow keys nudge keys).
  slider.addEventListener('keydown', (e) => {
    if (['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown'].includes(e.key)) e.stopPropagation();
  });

  // de Casteljau rows: Bezier form (only for other kinds), level 1, level 2, the point.
  const castNote = h('p', { className: 'math-note' });
  const castList = h('div', { className: 'math-casteljau' });
  castList.setAttribute('role', 'list');
  castList.setAttribute('aria-label', 'de Casteljau construction');
  const castRow = (name, formula, color, level) => {
    const value = h('span', { className: 'math-num' });
    const row = h('div', { className: `math-cast-row level-${level}` },
      h('span', { className: 'math-dot', ariaHidden: 'true' }), h('span', { className: 'math-cast-name', textContent: name }),
      h('span', { className: 'math-cast-formula', textContent: formula }), value);
    row.setAttribute('role', 'listitem');
    row.dataset.point = name;
    row.firstChild.style.background = color;
    castList.append(row);
    return { row, value };
  };
  const bezForm = ['A', 'B', 'C', 'D'].map((n) => castRow(n, '', COLORS.polygon, 0));
  const level1 = [['P', '(1−t)A + tB'], ['Q', '(1−t)B + tC'], ['R', '(1−t)C + tD']].map(([n, f]) => castRow(n, f, COLORS.blue, 1));
  const level2 = [['S', '(1−t)P + tQ'], ['T', '(1−t)Q + tR']].map(([n, f]) => castRow(n, f, COLORS.violet, 2));
  const red = castRow('P(t)', '(1−t)S + tT', COLORS.red, 3);

  const block = (cls, ...children) => h('div', { className: `math-block ${cls}` }, ...children);
  body.append(
    title, curveName, keysLine, keysNote,
    // t first, and pinned to the panel's edge while the rest scrolls: always in reach.
    block('math-t-block', tRow),
    block('math-eq', matrixCaption, matrixTable),
    block('math-gc', valuesTable, ...poly.map((p) => p.el)),
    block('math-basis', h('p', { className: 'math-caption', textContent: 'Basis functions (the weights of G)' }), canvas, legend, pointLine),
    block('math-construction', h('p', { className: 'math-caption', textContent: 'de Casteljau at t' }), castNote, castList),
  );

  // --- per-basis structure (rebuilt only when the basis changes) ------------------------------
  let builtBasis = null;
  function buildBasis(basis) {
    builtBasis = basis;
    const n = basis.size, roles = basis.roles;
    const { factor, entries } = matrixForm(basis.matrix);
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

    // Legend of the plot.
    weightCells.length = 0;
    legend.replaceChildren(...roles.map((role, k) => {
      const v = h('span', { className: 'math-num' });
      weightCells.push(v);
      const sw = h('span', { className: 'math-swatch', ariaHidden: 'true' });
      sw.style.background = ROLE_COLORS[k];
      const li = h('li', {}, sw, roleNode(role), v);
      li.dataset.role = role;
      return li;
    }));
    canvas.setAttribute('aria-label', `Plot of the ${n} ${basis.label} basis functions over t from 0 to 1 (weights of ${roles.join(', ')}), with a marker at t`);
  }

  // --- updates ----------------------------------------------------------------------------------
  let last = { curve: null, index: -1, t: NaN, basis: null, g: null, head: '' };
  let plotState = { basis: null, t: NaN, dpr: 0 };
  let mode = '';
  function setMode(m) {
    if (m === mode) return;
    mode = m;
    hint.hidden = m !== 'hint';
    body.hidden = m !== 'segment';
  }

  function sameGeometry(a, b) {
    if (!a || !b || a.length !== b.length) return false;
    for (let k = 0; k < a.length; k++) if (a[k][0] !== b[k][0] || a[k][1] !== b[k][1]) return false;
    return true;
  }

  function update() {
    const show = !!ed.options.math;
    if (root.hidden === show) root.hidden = !show;
    if (!show) return;
    const seg = mathSegment(ed);
    if (!seg) { setMode('hint'); last = { curve: null, index: -1, t: NaN, basis: null, g: null, head: '' }; return; }
    setMode('segment');
    const { curve, index } = seg;
    const t = Math.min(1, Math.max(0, Number(ed.mathT) || 0));
    // Fast path: nothing the panel shows can have changed.
    if (curve === last.curve && index === last.index && t === last.t) return;
    const st = structure(curve), basis = st.basis;
    const G = geometry(curve, index);
    const refs = st.refs ? st.refs.subarray(4 * index, 4 * index + 4).join(',') : '';
    const head = `${curve.name}\u0000${st.count}\u0000${index}\u0000${curve.closed}\u0000${curve.keys.length}\u0000${refs}`;
    const geomChanged = !(basis === last.basis && sameGeometry(G, last.g));
    const tChanged = t !== last.t;
    const headChanged = head !== last.head || basis !== last.basis;
    last = { curve, index, t, basis, g: G.map((p) => p.slice()), head };
    if (!geomChanged && !tChanged && !headChanged) return;

    if (basis !== builtBasis) buildBasis(basis);
    const n = basis.size;
    if (headChanged) renderHeading(curve, st, index, basis);

    if (geomChanged) {
      const cx = coefficients(basis, G.map((p) => p[0])), cy = coefficients(basis, G.map((p) => p[1]));
      for (let k = 0; k < n; k++) { setText(gCells[k][0], fmt(G[k][0])); setText(gCells[k][1], fmt(G[k][1])); }
      for (let r = 0; r < n; r++) {
        setText(coefCells[r][0], fmt(cx[r])); setText(coefCells[r][1], fmt(cy[r]));
        coefCells[r][0].dataset.value = String(cx[r]); coefCells[r][1].dataset.value = String(cy[r]);
      }
      [cx, cy].forEach((c, a) => polynomial(c).forEach((text, k) => setText(poly[a].terms[k], text)));
    }

    // Weights at t and P(t).
    const w = weights(basis, t);
    for (let k = 0; k < n; k++) setText(weightCells[k], fixed4(w[k]));
    let px = 0, py = 0;
    for (let k = 0; k < n; k++) { px += w[k] * G[k][0]; py += w[k] * G[k][1]; }
    setText(pointValue, pair([px, py]));
    pointValue.dataset.x = String(px); pointValue.dataset.y = String(py);

    // Slider and plot.
    if (Math.abs(Number(slider.value) - t) > 1e-9) slider.value = String(t);
    setText(tOut, t.toFixed(3));
    const dpr = window.devicePixelRatio || 1;
    if (plotState.basis !== basis || plotState.t !== t || plotState.dpr !== dpr) {
      drawPlot(canvas, basis, t);
      plotState = { basis, t, dpr };
    }

    // de Casteljau on the Bezier form.
    const isBezier = curve.type === 'bezier';
    setText(castNote, isBezier ? 'The construction of the notes, as drawn on the canvas:'
      : 'de Casteljau on the segment\'s Bezier form (exact; A B C D here are its Bezier control points), as drawn on the canvas:');
    const bez = segmentBezier(curve, index);
    const dc = deCasteljau(bez, t);
    bezForm.forEach((r, k) => { r.row.hidden = isBezier; if (!isBezier) setText(r.value, pair(bez[k])); });
    level1.forEach((r, k) => setText(r.value, pair(dc.level1[k])));
    level2.forEach((r, k) => setText(r.value, pair(dc.level2[k])));
    setText(red.value, pair(dc.point));
  }

  function renderHeading(curve, st, index, basis) {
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
  }

  /** The terms of a t³ + b t² + c t + d with numbers: ['7.7 t³', '− 11.7 t²', '+ 5 t', '− 0.6']. */
  function polynomial(c) {
    const pw = ['t³', 't²', 't', ''];
    return c.map((v, k) => {
      const f = fmt(v), neg = f.startsWith(MINUS), mag = neg ? f.slice(1) : f;
      const term = pw[k] ? `${mag} ${pw[k]}` : mag;
      return k === 0 ? (neg ? MINUS : '') + term : `${neg ? MINUS : '+'} ${term}`;
    });
  }

  ed.on(() => update());
  update();
}
