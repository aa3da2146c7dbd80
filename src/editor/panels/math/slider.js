// The t slider of the Math panel: it sets the editor's mathT (the t of the construction drawn on
// the canvas) and shows it; its own keys never reach the editor's shortcuts.
import { h, setText } from './dom.js';

export function tSlider(ed) {
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.001', className: 'math-slider' });
  slider.setAttribute('aria-label', 't');
  const tOut = h('output', { className: 'math-num' });
  const el = h('div', { className: 'math-t' }, h('span', { className: 'math-t-label', textContent: 't', ariaHidden: 'true' }), slider, tOut);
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

  /** Show t (the slider moves only if it is elsewhere, so a drag is not fought). */
  function update(t) {
    if (Math.abs(Number(slider.value) - t) > 1e-9) slider.value = String(t);
    setText(tOut, t.toFixed(3));
  }

  return { el, update };
}
