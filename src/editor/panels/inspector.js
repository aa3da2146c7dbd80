// Numeric entry for the selected key: position and handles (Bezier) or rates (Hermite), so every
// edit can also be made from the keyboard; plus the legend of joint markers, and the live region
// that announces the selection to screen readers ("Key 3 of 7, Bezier, Aligned"); and the paint of
// the selected curve (opacity, fill and stroke opacity; in "Stroke details": cap, join, dash
// pattern and offset), each change one undoable edit through src/doc/style.js setPaint.
//
// The fields are built once per (curve, key, type) and then only their values change, so the
// field being edited keeps the focus and the caret; arrow keys step the field (Shift: 10, Alt: 0.1).
import { setKeyPosition, updateCurve } from '../../doc/commands.js';
import { HAS_HANDLES, BASIS_OF_TYPE, enforce, handles, makeKey } from '../../splines/index.js';
import { continuityOptions } from './toolbar.js';
import { setPaint, parseDash, formatDash, STYLE_DEFAULTS } from '../../doc/style.js';
import { nodeOpsRow } from '../pathactions.js';
import { formatFixed, POSITION_DIGITS } from '../numbers.js';
import { h } from '../dom.js';


// Positions, handles and rates to 0.01 (numbers.js); the document keeps the full value.
const fmt = (v) => formatFixed(v, POSITION_DIGITS);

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
    // From the full value while the field shows it (rounded), else from what was typed.
    const base = input.value.trim() === '' || input.dataset.clean === 'true' ? get() : Number(input.value);
    commit(Number(((Number.isFinite(base) ? base : get()) + step).toFixed(10))); // to 1e-10: no float noise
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
  ['Curvature (G2)', '<path d="M7 1.8 11.5 4.4 11.5 9.6 7 12.2 2.5 9.6 2.5 4.4Z" fill="#fff" stroke="#2563eb" stroke-width="1.5"/>'],
];

const jointWord = (type, continuity) => {
  const o = continuityOptions(type).find(([v]) => v === continuity);
  return (o ? o[1] : continuity ?? '').replace(/\s*\(.*\)$/, '');
};

/** What a screen reader hears when the selection changes. */
function describeSelection(c, keys) {
  if (!c) return '';
  const type = BASIS_OF_TYPE[c.type]?.label ?? c.type;
  if (keys.length === 1) {
    const k = c.keys[keys[0]];
    return `Key ${keys[0] + 1} of ${c.keys.length}, ${type}, ${jointWord(c.type, k?.continuity)}`;
  }
  if (keys.length > 1) return `${keys.length} keys of ${c.keys.length} selected, curve "${c.name}"`;
  return `Curve "${c.name}", ${type}, ${c.keys.length} ${c.keys.length === 1 ? 'key' : 'keys'}${c.closed ? ', closed' : ''}`;
}

/**
 * The paint section: { section, sync() }. Fields show the selected curve's values (defaults when
 * a field is absent); a change applies one edit named for it; bad input keeps the document, shows
 * the old value again and says why in the section's alert line.
 */
function paintSection(ed) {
  const section = h('section', { className: 'inspector paint', hidden: true }, h('h2', { textContent: 'Paint' }));
  const message = h('p', { className: 'hint paint-error', role: 'alert' });
  const fields = [];
  let shown = null;
  const get = (k) => { const c = ed.selectedCurve(); return c ? (c.style[k] ?? STYLE_DEFAULTS[k]) : undefined; };
  const say = (text, input) => {
    message.textContent = text;
    if (input) { input.setAttribute('aria-invalid', 'true'); input.addEventListener('input', () => input.removeAttribute('aria-invalid'), { once: true }); }
  };
  const apply = (patch, label, input) => {
    const c = ed.selectedCurve();
    if (!c) return;
    let doc;
    try { doc = setPaint(ed.doc, c.id, patch); } catch (e) { say(e.message, input); sync(true); return; }
    say('');
    if (doc === ed.doc || JSON.stringify(doc.curves.find((x) => x.id === c.id).style) === JSON.stringify(c.style)) { sync(true); return; }
    const sel = ed.copySelection();
    ed.apply(doc, label);
    ed.select(sel.curveId, sel.keys);
  };
  // A percentage field for an opacity in [0, 1].
  const percent = (k, label, name) => {
    const input = h('input', { type: 'number', min: '0', max: '100', step: '1' });
    input.setAttribute('aria-label', label.replace(' %', ' opacity (%)').replace('Opacity opacity', 'Opacity'));
    input.show = (force) => {
      if (!force && document.activeElement === input && input.dataset.clean === 'false') return;
      const v = get(k);
      if (v !== undefined) input.value = String(Math.round(v * 1e4) / 100);
      input.dataset.clean = 'true';
    };
    input.addEventListener('input', () => { input.dataset.clean = 'false'; });
    input.addEventListener('change', () => {
      const t = input.value.trim(), v = Number(t);
      if (t === '' || !Number.isFinite(v) || v < 0 || v > 100) { say(`${label.replace(' %', ' opacity')} is a percentage from 0 to 100.`.replace('Opacity opacity', 'Opacity'), input); input.show(true); return; }
      apply({ [k]: Math.round(v * 100) / 1e4 }, name, input);
    });
    fields.push(input);
    return h('label', { className: 'paint-field' }, h('span', { textContent: label }), input);
  };
  const choice = (k, label, options, name) => {
    const select = h('select');
    select.setAttribute('aria-label', label);
    for (const [v, text] of options) select.append(h('option', { value: v, textContent: text }));
    select.show = () => { const v = get(k); if (v !== undefined && select.value !== v) select.value = v; };
    select.addEventListener('change', () => apply({ [k]: select.value }, name, select));
    fields.push(select);
    return h('label', { className: 'paint-field' }, h('span', { textContent: label }), select);
  };
  const dash = h('input', { type: 'text', placeholder: 'solid', spellcheck: false, autocomplete: 'off' });
  dash.setAttribute('aria-label', 'Dash pattern');
  dash.title = 'Dash and gap lengths in document units, like "4 2"; empty for a solid line';
  dash.show = (force) => {
    if (!force && document.activeElement === dash && dash.dataset.clean === 'false') return;
    const c = ed.selectedCurve();
    if (c) dash.value = formatDash(c.style.dash);
    dash.dataset.clean = 'true';
  };
  dash.addEventListener('input', () => { dash.dataset.clean = 'false'; });
  dash.addEventListener('change', () => {
    const r = parseDash(dash.value);
    if (r.error) { say(r.error, dash); dash.show(true); return; }
    apply({ dash: r.dash }, r.dash.length ? 'Dash stroke' : 'Solid stroke', dash);
  });
  dash.addEventListener('keyup', (e) => { if (e.key === 'Escape') { dash.show(true); say(''); } });
  fields.push(dash);
  const offset = numberInput('Dash offset', () => get('dashOffset'), (v) => {
    const c = ed.selectedCurve();
    if (c && !c.style.dash && v !== 0) { say('Set a dash pattern first: the offset shifts the dashes along the curve.', offset); offset.show(true); return; }
    apply({ dashOffset: v }, 'Change dash offset', offset);
  });
  fields.push(offset);

  const details = h('details', { className: 'stroke-details' }, h('summary', { textContent: 'Stroke details' }),
    h('div', { className: 'paint-grid' },
      choice('linecap', 'Cap', [['round', 'Round'], ['butt', 'Butt'], ['square', 'Square']], 'Change line cap'),
      choice('linejoin', 'Join', [['round', 'Round'], ['miter', 'Miter'], ['bevel', 'Bevel']], 'Change line join'),
      h('label', { className: 'paint-field' }, h('span', { textContent: 'Dash' }), dash),
      h('label', { className: 'paint-field' }, h('span', { textContent: 'Offset' }), offset)));
  section.append(
    h('div', { className: 'paint-grid three' },
      percent('opacity', 'Opacity %', 'Change opacity'), percent('fillOpacity', 'Fill %', 'Change fill opacity'), percent('strokeOpacity', 'Stroke %', 'Change stroke opacity')),
    details, message);

  function sync(force = false) {
    const c = ed.selectedCurve();
    section.hidden = !c;
    if (!c) { shown = null; return; }
    if (shown !== c.id) { shown = c.id; message.textContent = ''; force = true; }
    for (const f of fields) f.show(force);
  }
  return { section, sync };
}

export function mountInspector(root, ed, { announcer = document.querySelector('#announce') } = {}) {
  const paint = paintSection(ed);
  const nodeOps = nodeOpsRow(ed); // Break, Join, Delete keeping shape
  let shape = '', textSig = '', fields = [], hint = null, section = null;
  const legend = h('section', { className: 'joints-legend' }, h('h2', { textContent: 'Joints' }));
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
    section.append(hint, nodeOps.row);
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
    root.replaceChildren(section, paint.section, legend);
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
    paint.sync();
    nodeOps.sync();
  }
  function edit(doc) {
    const sel = ed.copySelection();
    ed.apply(doc, 'Edit key');
    ed.select(sel.curveId, sel.keys);
  }
  const off = ed.on((what) => { if (!what.preview && (what.doc || what.selection)) render(); });
  render();
  return { dispose() { off(); root.replaceChildren(); } };
}
