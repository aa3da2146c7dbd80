// The Arrange section of the right panel, shown while 2 or more curves are selected: align them on
// their common box (left, centre, right, top, middle, bottom), distribute them with equal gaps,
// flip them, and rotate (degrees, clockwise) or scale (percent) them about their box's centre by
// numbers typed in, the keyboard's way to do what the box's handles do. Each button runs an
// editor action (arrange.*; multi.js), one undo step each. Also draws the selection's box on the
// overlay and shows the box's cursors on the canvas.
import { multiOf } from '../multi.js';
import { drawMultiBox } from '../multibox.js';
import { lifetime } from '../lifetime.js';

// Icons: a guide line and two bars placed against it (20 x 20).
const bars = (a, b) => `<rect x="${a[0]}" y="${a[1]}" width="${a[2]}" height="${a[3]}" rx="1"/><rect x="${b[0]}" y="${b[1]}" width="${b[2]}" height="${b[3]}" rx="1"/>`;
const ICONS = {
  left: `<path d="M3 2v16"/>${bars([5, 4, 11, 4], [5, 12, 7, 4])}`,
  center: `<path d="M10 2v16"/>${bars([4, 4, 12, 4], [6.5, 12, 7, 4])}`,
  right: `<path d="M17 2v16"/>${bars([4, 4, 11, 4], [8, 12, 7, 4])}`,
  top: `<path d="M2 3h16"/>${bars([4, 5, 4, 11], [12, 5, 4, 7])}`,
  middle: `<path d="M2 10h16"/>${bars([4, 4, 4, 12], [12, 6.5, 4, 7])}`,
  bottom: `<path d="M2 17h16"/>${bars([4, 4, 4, 11], [12, 8, 4, 7])}`,
  x: `<path d="M2 3v14M18 3v14"/><rect x="8" y="6" width="4" height="8" rx="1"/>`,
  y: `<path d="M3 2h14M3 18h14"/><rect x="6" y="8" width="8" height="4" rx="1"/>`,
  horizontal: '<path d="M10 2v16" stroke-dasharray="2 2"/><path d="M8 4L2 15h6zM12 4l6 11h-6z"/>',
  vertical: '<path d="M2 10h16" stroke-dasharray="2 2"/><path d="M4 8L15 2v6zM4 12l11 6v-6z"/>',
};
const BUTTONS = [
  ['align', 'left', 'Align left edges'], ['align', 'center', 'Align horizontal centres'], ['align', 'right', 'Align right edges'],
  ['align', 'top', 'Align top edges'], ['align', 'middle', 'Align vertical centres'], ['align', 'bottom', 'Align bottom edges'],
  ['distribute', 'x', 'Distribute horizontally: equal gaps (3 or more curves)'], ['distribute', 'y', 'Distribute vertically: equal gaps (3 or more curves)'],
  ['flip', 'horizontal', 'Flip horizontally (mirror left to right)'], ['flip', 'vertical', 'Flip vertically (mirror top to bottom)'],
];

export function mountArrangePanel(panel, ed, { canvas = null } = {}) {
  const life = lifetime();
  ed.overlays.push(drawMultiBox);
  life.add(() => { const i = ed.overlays.indexOf(drawMultiBox); if (i >= 0) ed.overlays.splice(i, 1); section.remove(); });
  const section = document.createElement('section');
  section.className = 'arrange';
  section.setAttribute('aria-label', 'Arrange');
  section.hidden = true;
  const button = ([verb, arg, title]) => `<button type="button" class="small icon" data-arrange="${verb}" data-arg="${arg}" aria-label="${title}" title="${title}"><svg class="ico" viewBox="0 0 20 20" aria-hidden="true">${ICONS[arg]}</svg></button>`;
  section.innerHTML = `<h2>Arrange <span class="arrange-count"></span></h2>
    <div class="arrange-row" role="group" aria-label="Align">${BUTTONS.slice(0, 6).map(button).join('')}</div>
    <div class="arrange-row" role="group" aria-label="Distribute and flip">${BUTTONS.slice(6).map(button).join('')}</div>
    <form class="arrange-row arrange-number" novalidate data-verb="rotate" aria-label="Rotate by degrees">
      <label>Rotate <input type="number" name="value" value="15" step="any" min="-360" max="360" aria-label="Rotate by degrees (clockwise)" title="Degrees, clockwise; negative turns anticlockwise (Alt+[ and Alt+] turn by 15°)"></label><span class="unit">°</span>
      <button type="submit" class="small">Rotate</button>
    </form>
    <form class="arrange-row arrange-number" novalidate data-verb="scale" aria-label="Scale by percent">
      <label>Scale <input type="number" name="value" value="110" step="any" min="1" max="10000" aria-label="Scale by percent" title="Percent of the present size, about the box's centre (< and > scale by 10%)"></label><span class="unit">%</span>
      <button type="submit" class="small">Scale</button>
    </form>`;
  const after = panel.querySelector('.curve-controls');
  if (after) after.after(section); else panel.appendChild(section);
  const count = section.querySelector('.arrange-count');

  section.addEventListener('click', (e) => {
    const b = e.target.closest('button[data-arrange]');
    if (b && !b.disabled) ed.run(`arrange.${b.dataset.arrange}`, b.dataset.arg);
  });

  // Enter in a field or its button applies it; the field keeps its value (apply again to repeat).
  section.addEventListener('submit', (e) => {
    e.preventDefault();
    const form = e.target.closest('form[data-verb]');
    const input = form.querySelector('input');
    const text = input.value.trim(); // a number field gives '' for what is not a number
    if (text === '') {
      ed.notify(`${form.dataset.verb === 'rotate' ? 'Rotate: type an angle in degrees' : 'Scale: type a percentage'} (a number) first.`, 'error', { key: 'arrange-number' });
      return;
    }
    ed.run(`arrange.${form.dataset.verb}`, Number(text));
  });

  const sync = () => {
    const multi = multiOf(ed);
    section.hidden = !multi;
    if (!multi) return;
    count.textContent = `${multi.ids.length} curves`;
    for (const b of section.querySelectorAll('button[data-arrange="distribute"]')) b.disabled = multi.ids.length < 3;
  };
  life.add(ed.on((what) => {
    if (what.selection || what.doc) sync();
    if (what.tool) ed.cursor = null; // another tool: its own cursor (the stylesheet's)
    if ((what.cursor || what.tool) && canvas) canvas.style.cursor = ed.cursor ?? '';
  }));
  sync();
  return { dispose: life.dispose };
}
