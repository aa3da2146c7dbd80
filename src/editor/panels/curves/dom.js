// DOM building blocks of the Curves panel: an element maker and the row icons (16 x 16, stroked
// with currentColor, made with createElementNS). Text goes in through textContent only.
import { h } from '../../dom.js';

export { h }; // the studio's one element maker (editor/dom.js)
const SVG_NS = 'http://www.w3.org/2000/svg';

// Static icon geometry.
const ICONS = {
  // The last path is the slash, which the stylesheet shows only on hidden curves.
  eye: ['M1.5 8S4 3.5 8 3.5 14.5 8 14.5 8 12 12.5 8 12.5 1.5 8 1.5 8Z', 'M8 6a2 2 0 1 0 0 4 2 2 0 1 0 0-4Z', 'M2.5 13.5 13.5 2.5'],
  rename: ['M10.5 2.5 13.5 5.5 6 13H3v-3Z', 'M9 4l3 3'],
  up: ['M8 13V3.5', 'M4 7.5 8 3.5l4 4'],
  down: ['M8 3v9.5', 'M4 8.5l4 4 4-4'],
  trash: ['M2.5 4.5h11', 'M6.5 4.5V2.75h3V4.5', 'M4 4.5l.7 9h6.6l.7-9', 'M6.75 7v4M9.25 7v4'],
  group: ['M2.5 2.5h5v5h-5z', 'M8.5 8.5h5v5h-5z', 'M5 7.5V11h3.5'],
};

export function icon(name) {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '14');
  svg.setAttribute('height', '14');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('focusable', 'false');
  ICONS[name].forEach((d, i, all) => {
    const p = document.createElementNS(SVG_NS, 'path');
    p.setAttribute('d', d);
    if (name === 'eye' && i === all.length - 1) p.setAttribute('class', 'slash');
    svg.append(p);
  });
  return svg;
}

/** A button showing only an icon; its label is its accessible name and tooltip, `act` its action. */
export function iconButton(label, iconName, act, className = '') {
  const b = h('button', { type: 'button', className: `icon ${className}`.trim(), title: label });
  b.setAttribute('aria-label', label);
  b.dataset.act = act;
  b.append(icon(iconName));
  return b;
}
