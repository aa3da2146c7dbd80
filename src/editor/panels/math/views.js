// The Math panel's canvas views (issue 16): two toggles, "Curvature comb" (the selected curve's
// comb and its inflections, and the selected node's motion path comb: editor/comb.js,
// animator/trailcomb.js) and "Arc length dots" (dots at equal t and at equal arc length along the
// explained segment: editor/arcdots.js), each an editor option, with the dots' legend. They sit
// at the top of the panel, shown with or without a selected curve (a node's motion path has its
// comb without one), and the panel is in the Inspector drawer on small windows.
import { h } from './dom.js';
import { ARC_DOT_COLORS } from '../../arcdots.js';

const VIEWS = [
  { option: 'comb', label: 'Curvature comb', title: 'Curvature comb: teeth along the normal, kappa long (scaled to the view), their envelope, and the inflection points; also for the selected node\u2019s motion path' },
  { option: 'arcDots', label: 'Arc length dots', title: 'Arc length dots: along the explained segment, dots at equal steps of t and at equal steps of arc length' },
];

export function mathViews(ed) {
  const buttons = VIEWS.map((v) => {
    const b = h('button', { type: 'button', className: 'small math-view', textContent: v.label, title: v.title });
    b.dataset.option = v.option;
    b.setAttribute('aria-pressed', 'false');
    b.addEventListener('click', () => ed.setOption(v.option, !ed.options[v.option]));
    return b;
  });
  const swatch = (color, ring) => {
    const s = h('span', { className: `math-dot${ring ? ' ring' : ''}`, ariaHidden: 'true' });
    if (ring) s.style.borderColor = color; else s.style.background = color;
    return s;
  };
  const legend = h('p', { className: 'math-note math-dots-legend' },
    swatch(ARC_DOT_COLORS.t), ' equal steps of t · ', swatch(ARC_DOT_COLORS.s, true), ' equal arc length');
  const el = h('div', { className: 'math-views', role: 'group' }, ...buttons, legend);
  el.setAttribute('aria-label', 'Math on the canvas');

  function update() {
    for (const b of buttons) {
      const on = !!ed.options[b.dataset.option];
      if (b.getAttribute('aria-pressed') !== String(on)) b.setAttribute('aria-pressed', String(on));
    }
    legend.hidden = !ed.options.arcDots;
  }
  return { el, update };
}
