// The weights at t in the Math panel: the plot of the basis functions (the weights of G) with
// its marker at t, a legend with each role's weight, and P(t) = Σ weight · G. The plot is redrawn
// only when the basis, t or the device pixel ratio changed.
import { weights } from '../../../splines/index.js';
import { h, setText, roleNode, ROLE_COLORS } from './dom.js';
import { fixed4, pair } from './format.js';
import { drawPlot, PLOT_W, PLOT_H } from './plot.js';

export function mathWeights() {
  const canvas = h('canvas', { className: 'math-plot' });
  canvas.setAttribute('role', 'img');
  canvas.style.width = `${PLOT_W}px`; canvas.style.height = `${PLOT_H}px`;
  const legend = h('ul', { className: 'math-legend' });
  legend.setAttribute('aria-label', 'Weights at t');
  const weightCells = [];
  const pointLine = h('p', { className: 'math-point' });
  const pointValue = h('span', { className: 'math-num' });
  pointLine.append(h('span', { textContent: 'P(t) = Σ weight · G = ' }), pointValue);
  let plotState = { basis: null, t: NaN, dpr: 0 };

  /** The legend's rows and the plot's description, per basis. */
  function build(basis) {
    const n = basis.size, roles = basis.roles;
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

  /** Weights and P(t) of geometry G at t; the plot when it is out of date. */
  function update(basis, G, t) {
    const n = basis.size;
    const w = weights(basis, t);
    for (let k = 0; k < n; k++) setText(weightCells[k], fixed4(w[k]));
    let px = 0, py = 0;
    for (let k = 0; k < n; k++) { px += w[k] * G[k][0]; py += w[k] * G[k][1]; }
    setText(pointValue, pair([px, py]));
    pointValue.dataset.x = String(px); pointValue.dataset.y = String(py);
  }

  function plot(basis, t) {
    const dpr = window.devicePixelRatio || 1;
    if (plotState.basis !== basis || plotState.t !== t || plotState.dpr !== dpr) {
      drawPlot(canvas, basis, t);
      plotState = { basis, t, dpr };
    }
  }

  return { elements: [canvas, legend, pointLine], build, update, plot };
}
