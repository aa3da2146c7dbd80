// The curvature at t in the Math panel: kappa = cross(B', B'') / |B'|^3 of the explained segment at
// the slider's t (signed: positive where the curve turns toward its left normal), and the radius
// of curvature 1 / |kappa|, next to P(t).
import { curvatureAt } from '../../../splines/index.js';
import { h, setText } from './dom.js';
import { fmt } from './format.js';

export function mathCurvature() {
  const value = h('span', { className: 'math-num' });
  const radius = h('span', { className: 'math-muted' });
  const el = h('p', { className: 'math-point math-kappa' }, h('span', { textContent: 'κ(t) = cross(B′, B″) / |B′|³ = ' }), value, radius);

  function update(curve, index, t) {
    const k = curvatureAt(curve, index, t);
    value.dataset.value = String(k);
    if (!Number.isFinite(k)) { setText(value, 'undefined'); setText(radius, ' (B′ = 0 here: a cusp)'); return; }
    // Small curvatures need more than 4 decimals: 4 significant digits.
    setText(value, k === 0 ? '0' : Math.abs(k) >= 1e-3 ? fmt(k) : k.toPrecision(4).replace('-', '\u2212'));
    setText(radius, k === 0 ? ' (straight)' : ` (radius ${fmt(1 / Math.abs(k))})`);
  }
  return { el, update };
}
