// Small DOM helpers shared by the timeline and the Nodes panel: elements, stroked 16 x 16 icons,
// icon buttons, and running a doc command with its refusal shown as a message.
import { h } from '../dom.js';

export { h }; // the studio's one element maker (editor/dom.js)
const SVG_NS = 'http://www.w3.org/2000/svg';

/** Static icon geometry (16 x 16, stroked or filled with currentColor). */
const ICONS = {
  home: [['M3 3v10', 's'], ['M13 3.5 6.5 8l6.5 4.5Z', 'f']],
  back: [['M12.5 3.5 6 8l6.5 4.5Z', 'f'], ['M4.5 3.5v9', 's']],
  play: [['M4.5 2.75 13 8l-8.5 5.25Z', 'f']],
  pause: [['M4 3h2.75v10H4zM9.25 3H12v10H9.25z', 'f']],
  fwd: [['M3.5 3.5 10 8l-6.5 4.5Z', 'f'], ['M11.5 3.5v9', 's']],
  end: [['M13 3v10', 's'], ['M3 3.5 9.5 8 3 12.5Z', 'f']],
  loop: [['M3 9.5V7a2.5 2.5 0 0 1 2.5-2.5H12', 's'], ['M10 2.5l2 2-2 2', 's'], ['M13 6.5V9a2.5 2.5 0 0 1-2.5 2.5H4', 's'], ['M6 9.5l-2 2 2 2', 's']],
  key: [['M8 2.5 13.5 8 8 13.5 2.5 8Z', 's'], ['M8 5.5v5M5.5 8h5', 's']],
  record: [['M8 3.5a4.5 4.5 0 1 0 0 9 4.5 4.5 0 1 0 0-9Z', 'f']],
  chevron: [['M6 4l4 4-4 4', 's']],
  eye: [['M1.5 8S4 3.5 8 3.5 14.5 8 14.5 8 12 12.5 8 12.5 1.5 8 1.5 8Z', 's'], ['M8 6a2 2 0 1 0 0 4 2 2 0 1 0 0-4Z', 's'], ['M2.5 13.5 13.5 2.5', 's', 'slash']],
  trash: [['M2.5 4.5h11', 's'], ['M6.5 4.5V2.75h3V4.5', 's'], ['M4 4.5l.7 9h6.6l.7-9', 's'], ['M6.75 7v4M9.25 7v4', 's']],
  group: [['M2.5 2.5h5v5h-5z', 's'], ['M8.5 8.5h5v5h-5z', 's'], ['M5 7.5V11h3.5', 's']],
  prevKey: [['M9 4 5 8l4 4 4-4Z', 's'], ['M3 3.5v9', 's']],
  nextKey: [['M7 4l4 4-4 4-4-4Z', 's'], ['M13 3.5v9', 's']],
  onion: [['M5.5 4.5a3.5 3.5 0 1 0 0 7', 's'], ['M8 3.5a4.5 4.5 0 1 1 0 9 4.5 4.5 0 1 1 0-9Z', 's'], ['M10.5 4.5a3.5 3.5 0 1 1 0 7', 's']],
};

export function icon(name, size = 14) {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', String(size));
  svg.setAttribute('height', String(size));
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('focusable', 'false');
  svg.classList.add('ui-ico');
  for (const [d, kind, cls] of ICONS[name]) {
    const p = document.createElementNS(SVG_NS, 'path');
    p.setAttribute('d', d);
    p.setAttribute('class', `${kind === 'f' ? 'fill' : 'stroke'}${cls ? ` ${cls}` : ''}`);
    svg.append(p);
  }
  return svg;
}

/** Swap the icon of a button in place (the Play / Pause toggle). */
export function setIcon(button, name) {
  const old = button.querySelector('svg.ui-ico');
  const next = icon(name);
  if (old) old.replaceWith(next); else button.prepend(next);
}

export function iconButton(label, iconName, { className = '', title = label, text = '' } = {}) {
  const b = h('button', { type: 'button', className: `ui-btn ${className}`.trim(), title });
  b.setAttribute('aria-label', label);
  b.append(icon(iconName));
  if (text) b.append(h('span', { className: 'text', textContent: text }));
  return b;
}

/**
 * Apply `make()` (a doc -> doc command that may throw RangeError) as one undo entry; a refusal
 * is told to the person and changes nothing. Returns whether the document changed.
 */
export function applyCommand(editor, make, label, refused = `${label} was not done`) {
  let doc;
  try { doc = make(editor.doc); } catch (err) {
    editor.notify(`${refused}: ${err.message}.`, 'error', { key: 'anim-ui' });
    return false;
  }
  if (!doc || doc === editor.doc) return false;
  const before = editor.doc;
  editor.apply(doc, label);
  return editor.doc !== before;
}

/** Whether a key event is typing into a text field (its keys belong to the field). */
export const isTextField = (t) => t instanceof HTMLElement && (t.isContentEditable || t.tagName === 'TEXTAREA'
  || (t.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'range', 'color'].includes(t.type)));

/** Parse a number typed by a person ("1,5" is 1.5); NaN when it is not one. */
export function parseNumber(text) {
  const s = String(text).trim().replace(',', '.');
  if (!/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(s)) return NaN;
  return Number(s);
}

/** A number for a field: up to `digits` decimals, no trailing zeros, no -0. */
export function formatNumber(v, digits = 3) {
  if (!Number.isFinite(v)) return '';
  const r = Number(v.toFixed(digits));
  return String(r === 0 ? 0 : r);
}
