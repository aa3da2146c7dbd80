// DOM building blocks of the Math panel: an element maker, a text writer that touches only what
// changed (updates run on every drag frame), the role names of G, and the colours of the roles.
// All text goes through textContent (curve names are user data).
import { h } from '../../dom.js';

/** Colours of the four basis functions (and of their roles in G), distinct from the construction's. */
export const ROLE_COLORS = ['#0891b2', '#ea580c', '#16a34a', '#c026d3'];

export { h }; // the studio's one element maker (editor/dom.js); `ariaHidden: true` sets aria-hidden
export const setText = (el, text) => { if (el.textContent !== text) el.textContent = text; };

/** A role name in the notes' spelling: "P0" is shown as P with a subscript 0 (textContent "P0"). */
export function roleNode(role, color) {
  const m = /^([A-Za-z]+)(\d*)$/.exec(role);
  const el = h('span', { className: 'math-role' }, m ? m[1] : role);
  if (m && m[2]) el.append(h('sub', { textContent: m[2] }));
  if (color) el.style.color = color;
  return el;
}
