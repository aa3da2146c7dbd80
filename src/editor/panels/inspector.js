// Numeric entry for the selected key: position and handles (Bezier) or rates (Hermite), so every
// edit can also be made from the keyboard; plus the legend of joint markers.
import { setKeyPosition, updateCurve } from '../../doc/commands.js';
import { HAS_HANDLES, enforce, handles, makeKey } from '../../splines/index.js';

const h = (tag, props = {}, ...children) => {
  const el = Object.assign(document.createElement(tag), props);
  el.append(...children);
  return el;
};

function numberInput(label, value, onChange) {
  const input = h('input', { type: 'number', step: 'any', value: fmt(value) });
  input.setAttribute('aria-label', label);
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (input.value.trim() === '' || !Number.isFinite(v) || Math.abs(v) > 1e9) { input.value = fmt(value); return; }
    onChange(v);
  });
  return input;
}
const fmt = (v) => String(Math.round(v * 1e6) / 1e6);

const LEGEND = [
  ['Corner (C0)', '<rect x="3" y="3" width="8" height="8" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
  ['Aligned (G1)', '<path d="M7 1.6 12.4 7 7 12.4 1.6 7Z" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
  ['Smooth / matching derivatives (C1, C2)', '<circle cx="7" cy="7" r="4" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
];

export function mountInspector(root, ed) {
  let sig = '';
  function render() {
    const c = ed.selectedCurve();
    const keys = ed.selection.keys;
    const nextSig = c && keys.length === 1 ? `${c.id}:${keys[0]}:${JSON.stringify(c.keys[keys[0]])}:${c.type}:${c.keys.length}`
      : `${c?.id}:${keys.length}:${c?.name}:${c?.keys.length}`;
    if (nextSig === sig) return;
    sig = nextSig;
    const section = h('section', { className: 'inspector' }, h('h2', { textContent: 'Key' }));
    if (!c) section.append(h('p', { className: 'hint', textContent: 'Select a curve or a key to edit it here. Add point (P) draws a new curve.' }));
    else if (keys.length !== 1) {
      section.append(h('p', { className: 'hint', textContent: keys.length ? `${keys.length} keys selected: drag, nudge with the arrow keys, or set their continuity.` : `"${c.name}": ${c.keys.length} keys. Click a key to edit it.` }));
    } else {
      const i = keys[0], k = c.keys[i];
      const row = (label, a, b) => h('div', { className: 'row' }, h('span', { textContent: label }), a, b);
      section.append(h('p', { className: 'hint', textContent: `Key ${i + 1} of ${c.keys.length}` }));
      section.append(row('Position', numberInput('Key x', k.p[0], (v) => edit(setKeyPosition(ed.doc, c.id, i, [v, k.p[1]]))),
        numberInput('Key y', k.p[1], (v) => edit(setKeyPosition(ed.doc, c.id, i, [k.p[0], v])))));
      if (HAS_HANDLES(c.type)) {
        const isRate = c.type === 'hermite';
        for (const side of ['in', 'out']) {
          const label = isRate ? `Rate ${side}` : `Handle ${side}`;
          const value = k[side];
          const set = (axis, v) => {
            const next = { ...k, [side]: axis === 0 ? [v, value[1]] : [value[0], v] };
            // The partner follows the joint's continuity, as when dragging.
            const [hIn, hOut] = enforce(k.continuity, ...handles(c.type, next), side);
            const key = makeKey(c.type, k.p, hIn, hOut, k.continuity);
            edit(updateCurve(ed.doc, c.id, (cur) => ({ ...cur, keys: cur.keys.map((x, j) => (j === i ? key : x)) })));
          };
          section.append(row(label, numberInput(`${label} x`, value[0], (v) => set(0, v)), numberInput(`${label} y`, value[1], (v) => set(1, v))));
        }
        if (isRate) section.append(h('p', { className: 'hint', textContent: 'Rates are derivatives dP/dt at the key; the arrows show a third of each.' }));
      }
    }
    const legend = h('section', {}, h('h2', { textContent: 'Joints' }));
    const grid = h('div', { className: 'legend' });
    for (const [label, svg] of LEGEND) {
      const icon = h('span');
      icon.innerHTML = `<svg width="14" height="14" viewBox="0 0 14 14">${svg}</svg>`; // static markup, no user text
      grid.append(icon, h('span', { textContent: label }));
    }
    legend.append(grid);
    root.replaceChildren(section, legend);
  }
  function edit(doc) {
    const sel = ed.copySelection();
    ed.apply(doc, 'Edit key');
    ed.select(sel.curveId, sel.keys);
  }
  ed.on((what) => { if (!what.preview && (what.doc || what.selection)) render(); });
  render();
}
