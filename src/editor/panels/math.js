// The "Show math" panel: the class notes' math for the one segment that the canvas construction
// explains (mathSegment in construction.js), in the canvas' colours. This module lays the parts
// in math/ out and decides what each update has to redo:
//   heading.js    which segment, and which keys feed G
//   slider.js     the t slider
//   equation.js   M, G, the coefficients [a b c d]^T = M · G and the cubics x(t), y(t)
//   weights.js    the plot of the basis functions (plot.js) with its marker at t, and P(t)
//   casteljau.js  the de Casteljau points at t on the segment's Bezier form
//   arclength.js  s(t) of the segment and s(u) of the curve
//   bases.js      the segment's G in all four bases, with M_to^-1 · M_from
//   views.js      the canvas views' toggles (Curvature comb, Arc length dots); curvature.js kappa at t
//   format.js     numbers, matrices and polynomials as text; dom.js the shared DOM helpers
// The DOM is built once (and per basis once); an update returns early when the curve, segment
// and t are the same objects and values, and otherwise writes only text nodes whose value
// changed, so it stays cheap during drags.
import { geometry, structure, segmentBasis } from '../../splines/index.js';
import { mathSegment } from '../construction.js';
import { h } from './math/dom.js';
import { mathHeading } from './math/heading.js';
import { tSlider } from './math/slider.js';
import { mathEquation } from './math/equation.js';
import { mathWeights } from './math/weights.js';
import { mathCasteljau } from './math/casteljau.js';
import { mathViews } from './math/views.js';
import { mathCurvature } from './math/curvature.js';
import { mathBases } from './math/bases.js';
import { mathArcLength } from './math/arclength.js';

export { fmt, matrixForm } from './math/format.js';
export { ROLE_COLORS } from './math/dom.js';

const HINT = 'Select a curve (click it) to see the math of one of its segments.';

function sameGeometry(a, b) {
  if (!a || !b || a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) if (a[k][0] !== b[k][0] || a[k][1] !== b[k][1]) return false;
  return true;
}

// The segment's basis, or `previous` when it is the same matrix (a drag makes a new curve, and
// with it new per-segment bases; the panel's per-basis structure need not be rebuilt for that).
function sameBasis(b, previous) {
  if (!previous || b === previous) return b;
  if (b.label !== previous.label || b.matrix.length !== previous.matrix.length) return b;
  for (let k = 0; k < b.matrix.length; k++) if (b.matrix[k] !== previous.matrix[k]) return b;
  return previous;
}

export function mountMathPanel(root, ed) {
  const hint = h('p', { className: 'hint math-hint', textContent: HINT });
  const body = h('div', { className: 'math-body' });
  const views = mathViews(ed);
  const section = h('section', { className: 'math' }, h('h2', { id: 'math-heading', textContent: 'Math' }), views.el, hint, body);
  section.setAttribute('aria-labelledby', 'math-heading');
  root.replaceChildren(section);

  const heading = mathHeading(), slider = tSlider(ed), equation = mathEquation();
  const weighted = mathWeights(), casteljau = mathCasteljau(), kappa = mathCurvature(), four = mathBases(), arc = mathArcLength();
  const block = (cls, ...children) => h('div', { className: `math-block ${cls}` }, ...children);
  body.append(
    ...heading.elements,
    // t first, and pinned to the panel's edge while the rest scrolls: always in reach.
    block('math-t-block', slider.el),
    block('math-eq', ...equation.matrix),
    block('math-gc', ...equation.values),
    block('math-basis', h('p', { className: 'math-caption', textContent: 'Basis functions (the weights of G)' }), ...weighted.elements, kappa.el),
    block('math-construction', h('p', { className: 'math-caption', textContent: 'de Casteljau at t' }), ...casteljau.elements),
    block('math-arc', h('p', { className: 'math-caption', textContent: 'Arc length and speed' }), ...arc.elements),
    block('math-four', four.el),
  );

  let builtBasis = null; // the basis the per-basis structure was built for
  let last = { curve: null, index: -1, t: NaN, basis: null, g: null, head: '' };
  let mode = '';
  function setMode(m) {
    if (m === mode) return;
    mode = m;
    hint.hidden = m !== 'hint';
    body.hidden = m !== 'segment';
  }

  function update() {
    const show = !!ed.options.math;
    const opened = show && root.hidden;
    if (root.hidden === show) root.hidden = !show;
    if (!show) return;
    views.update();
    // Turned on: the panel scrolls to it (below the inspector's rows it may start out of view).
    if (opened) queueMicrotask(() => root.scrollIntoView({ block: 'nearest' }));
    const seg = mathSegment(ed);
    if (!seg) { setMode('hint'); last = { curve: null, index: -1, t: NaN, basis: null, g: null, head: '' }; return; }
    setMode('segment');
    const { curve, index } = seg;
    const t = Math.min(1, Math.max(0, Number(ed.mathT) || 0));
    // Fast path: nothing the panel shows can have changed.
    if (curve === last.curve && index === last.index && t === last.t) return;
    // A centripetal or chordal Catmull-Rom segment has its own matrix (its knots): its basis.
    const st = structure(curve), basis = sameBasis(segmentBasis(curve, index), last.basis);
    const G = geometry(curve, index);
    const refs = st.refs ? st.refs.subarray(4 * index, 4 * index + 4).join(',') : '';
    const head = `${curve.name}\u0000${st.count}\u0000${index}\u0000${curve.closed}\u0000${curve.keys.length}\u0000${refs}`;
    const geomChanged = !(basis === last.basis && sameGeometry(G, last.g));
    const tChanged = t !== last.t;
    const headChanged = head !== last.head || basis !== last.basis;
    last = { curve, index, t, basis, g: G.map((p) => p.slice()), head };
    if (!geomChanged && !tChanged && !headChanged) return;

    if (basis !== builtBasis) { builtBasis = basis; equation.build(basis); weighted.build(basis); }
    if (headChanged) heading.render(curve, st, index, basis);
    if (geomChanged) equation.update(basis, G);
    if (geomChanged || headChanged) four.update(curve, index);
    weighted.update(basis, G, t);
    slider.update(t);
    weighted.plot(basis, t);
    casteljau.update(curve, index, t);
    kappa.update(curve, index, t);
    arc.update(curve, index, t);
  }

  const off = ed.on(() => update());
  update();
  return { dispose() { off(); section.remove(); } };
}
