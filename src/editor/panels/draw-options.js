// The Draw tool's DOM side (the tool is one of the editor's TOOLS, its action tool.draw, key F):
// its one option (the tool draws its own live stroke as its overlay), the tolerance in screen pixels, in a small box beside the tools
// shown while Draw is the tool. The tolerance is kept in this browser.
import { DRAW_TOLERANCE } from '../tools/draw.js';
import { lifetime } from '../lifetime.js';

const KEY = 'spline-studio:draw-tolerance';
const MIN = 0.25, MAX = 50;

export function mountDrawTool(stage, ed, storage = null) {
  const life = lifetime();
  let kept = Number(storage?.getItem(KEY));
  if (!(kept >= MIN && kept <= MAX)) kept = DRAW_TOLERANCE;
  ed.setOption('drawTolerance', kept);

  const box = document.createElement('div');
  box.className = 'tool-options';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', 'Draw options');
  box.hidden = true;
  box.innerHTML = '<label title="How far the fitted curve may stray from your stroke, in screen pixels (at the zoom when you draw). Smaller: more keys, closer to the stroke.">Tolerance <input type="number" min="0.25" max="50" step="0.5" aria-label="Draw tolerance in pixels"> px</label>';
  const input = box.querySelector('input');
  input.value = String(kept);
  stage.appendChild(box);
  life.add(() => box.remove());

  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (!(v >= MIN && v <= MAX)) {
      ed.notify(`The tolerance must be a number from ${MIN} to ${MAX} pixels; it stays ${ed.options.drawTolerance}.`, 'error', { key: 'draw-tolerance' });
      input.value = String(ed.options.drawTolerance);
      return;
    }
    ed.setOption('drawTolerance', v);
    try { storage?.setItem(KEY, String(v)); } catch { /* full storage: the value lasts this session */ }
  });
  // Enter or Esc in the field gives the keyboard back to the canvas.
  input.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === 'Escape') { input.blur(); stage.focus({ preventScroll: true }); } });

  const sync = () => { box.hidden = ed.tool !== 'draw'; };
  life.add(ed.on((what) => { if (what.tool) sync(); }));
  sync();
  return { box, input, dispose: life.dispose };
}
