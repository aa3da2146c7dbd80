// Numeric entry for the selected key: position and handles (Bezier) or rates (Hermite), so every
// edit can also be made from the keyboard; plus the legend of joint markers, and the live region
// that announces the selection to screen readers ("Key 3 of 7, Bezier, Aligned").
//
// The fields are built once per (curve, key, type) and then only their values change, so the
// field being edited keeps the focus and the caret; arrow keys step the field (Shift: 10, Alt: 0.1).
import { setKeyPosition, updateCurve } from '../../doc/commands.js';
import { HAS_HANDLES, BASIS_OF_TYPE, enforce, handles, makeKey } from '../../splines/index.js';
import { continuityOptions } from './toolbar.js';

const h = (tag, props = {}, ...children) => {
  const el = Object.assign(document.createElement(tag), props);
  el.append(...children);
  return el;
};

const fmt = (v) => String(Math.round(v * 1e6) / 1e6);

/** A number field bound to a value of the current key: `get()` reads it, `set(v)` applies it. */
function numberInput(label, get, set) {
  const input = h('input', { type: 'number', step: 'any' });
  input.setAttribute('aria-label', label);
  const show = (force = false) => {
    // A value being typed is not overwritten by changes made elsewhere (a drag, an undo).
    if (!force && document.activeElement === input && input.dataset.clean === 'false') return;
    const v = get();
    if (v === undefined) return;
    const text = fmt(v);
    if (input.value !== text) input.value = text;
    input.dataset.clean = 'true';
  };
  const commit = (v) => {
    if (!Number.isFinite(v) || Math.abs(v) > 1e9) { show(true); return; }
    set(v);
    show(true);
  };
  input.addEventListener('input', () => { input.dataset.clean = 'false'; });
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (input.value.trim() === '') { show(true); return; }
    commit(v);
  });
  input.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    e.preventDefault();
    e.stopPropagation();
    const step = (e.shiftKey ? 10 : e.altKey ? 0.1 : 1) * (e.key === 'ArrowUp' ? 1 : -1);
    const base = input.value.trim() === '' ? get() : Number(input.value);
    commit(Math.round(((Number.isFinite(base) ? base : get()) + step) * 1e6) / 1e6);
  });
  // Esc leaves a half-typed value and shows the document's again.
  input.addEventListener('keyup', (e) => { if (e.key === 'Escape') show(true); });
  input.show = show;
  show();
  return input;
}

const LEGEND = [
  ['Corner (C0)', '<rect x="3" y="3" width="8" height="8" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
  ['Aligned (G1)', '<path d="M7 1.6 12.4 7 7 12.4 1.6 7Z" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
  ['Smooth / matching derivatives (C1, C2)', '<circle cx="7" cy="7" r="4" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
];

const jointWord = (type, continuity) => {
  const o = continuityOptions(type).find(([v]) => v === continuity);
  return (o ? o[1] : continuity ?? '').replace(/\s*\(.*\)$/, '');
};

/** What a screen reader hears when the selection changes. */
export function describeSelection(c, keys) {
  if (!c) return '';
  const type = BASIS_OF_TYPE[c.type]?.label ?? c.type;
  if (keys.length === 1) {
    const k = c.keys[keys[0]];
    return `Key ${keys[0] + 1} of ${c.keys.length}, ${type}, ${jointWord(c.type, k?.continuity)}`;
  }
  if (keys.length > 1) return `${keys.length} keys of ${c.keys.length} selected, curve "${c.name}"`;
  return `Curve "${c.name}", ${type}, ${c.keys.length} ${c.keys.length === 1 ? 'key' : 'keys'}${c.closed ? ', closed' : ''}`;
}

export function mountInspector(root, ed, { announcer = document.querySelector('#announce') } = {}) {
  let shape = '', textSig = '', fields = [], hint = null, section = null;
  const legend = h('section', {}, h('h2', { textContent: 'Joints' }));
  const grid = h('div', { className: 'legend' });
  for (const [label, svg] of LEGEND) {
    const icon = h('span');
    icon.innerHTML = `<svg width="14" height="14" viewBox="0 0 14 14">${svg}</svg>`; // static markup, no user text
    grid.append(icon, h('span', { textContent: label }));
  }
  legend.append(grid);

  // The key being edited, read fresh at every edit (never a copy from when the fields were built).
  const current = () => {
    const c = ed.selectedCurve(), keys = ed.selection.keys;
    return c && keys.length === 1 && c.keys[keys[0]] ? { c, i: keys[0], k: c.keys[keys[0]] } : null;
  };

  function build(c, i) {
    section = h('section', { className: 'inspector' }, h('h2', { textContent: 'Key' }));
    fields = [];
    hint = h('p', { className: 'hint' });
    section.append(hint);
    if (c && i !== null) {
      const row = (label, a, b) => h('div', { className: 'row' }, h('span', { textContent: label }), a, b);
      const field = (label, get, set) => { const f = numberInput(label, () => { const s = current(); return s ? get(s.k) : undefined; }, set); fields.push(f); return f; };
      const setPos = (axis) => (v) => {
        const s = current();
        if (!s) return;
        edit(setKeyPosition(ed.doc, s.c.id, s.i, axis === 0 ? [v, s.k.p[1]] : [s.k.p[0], v]));
      };
      section.append(row('Position', field('Key x', (k) => k.p[0], setPos(0)), field('Key y', (k) => k.p[1], setPos(1))));
      if (HAS_HANDLES(c.type)) {
        const isRate = c.type === 'hermite';
        for (const side of ['in', 'out']) {
          const label = isRate ? `Rate ${side}` : `Handle ${side}`;
          const set = (axis) => (v) => {
            const s = current();
            if (!s) return;
            const { c: cur, i: at, k } = s, value = k[side];
            const next = { ...k, [side]: axis === 0 ? [v, value[1]] : [value[0], v] };
            // The partner follows the joint's continuity, as when dragging.
            const [hIn, hOut] = enforce(k.continuity, ...handles(cur.type, next), side);
            const key = makeKey(cur.type, k.p, hIn, hOut, k.continuity);
            edit(updateCurve(ed.doc, cur.id, (cc) => ({ ...cc, keys: cc.keys.map((x, j) => (j === at ? key : x)) })));
          };
          section.append(row(label, field(`${label} x`, (k) => k[side][0], set(0)), field(`${label} y`, (k) => k[side][1], set(1))));
        }
        if (isRate) section.append(h('p', { className: 'hint', textContent: 'Rates are derivatives dP/dt at the key; the arrows show a third of each.' }));
      }
    }
    root.replaceChildren(section, legend);
  }

  let said = '';
  function render() {
    const c = ed.selectedCurve();
    const keys = ed.selection.keys;
    const one = c && keys.length === 1 && c.keys[keys[0]] ? keys[0] : null;
    // Rebuilt only when what the fields are changes; values are updated in place.
    const nextShape = one !== null ? `${c.id}:${one}:${c.type}` : 'none';
    if (nextShape !== shape) { shape = nextShape; build(c, one); }
    else for (const f of fields) f.show();
    const text = !c ? 'Select a curve or a key to edit it here. Add point (P) draws a new curve.'
      : one !== null ? `Key ${one + 1} of ${c.keys.length}`
        : keys.length ? `${keys.length} keys selected: drag, nudge with the arrow keys, or set their continuity.` : `"${c.name}": ${c.keys.length} keys. Click a key to edit it.`;
    if (text !== textSig) { textSig = text; hint.textContent = text; }
    const say = describeSelection(c, keys);
    if (announcer && say !== said) { said = say; announcer.textContent = say; }
  }
  function edit(doc) {
    const sel = ed.copySelection();
    ed.apply(doc, 'Edit key');
    ed.select(sel.curveId, sel.keys);
  }
  ed.on((what) => { if (!what.preview && (what.doc || what.selection)) render(); });
  render();
}
