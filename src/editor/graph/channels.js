// The graph's channel list (issue 15, defect 10), at the side of the plot as Blender's channel
// region: one row per track the graph can show (the selected node's, or the selected track row),
// each with its colour and name (a button that selects its curve; pressed while selected), an
// eye (aria-label "Show <name>", pressed while shown) and a solo toggle ("Solo <name>"). While
// any row is soloed only the soloed rows are drawn; hidden rows are not drawn (nor edited).
// Rows are kept by id, so focus survives a re-render. Names via textContent.
import { h, icon } from '../timeline/dom.js';

/**
 * ctx: { onSelect(id), onShown(id), onSolo(id) }. Returns { el, render(items) } with items
 * [{ id (null: a row that only names, the speed graph's), name, color, type, shown, solo, selected }].
 */
export function createChannelList(ctx) {
  const el = h('div', { className: 'gr-channels' });
  el.setAttribute('role', 'list');
  el.setAttribute('aria-label', 'Channels');
  const rows = new Map();

  function make(key) {
    const swatch = h('span', { className: 'gr-swatch' });
    const name = h('button', { type: 'button', className: 'gr-ch-name' }, swatch, h('span', { className: 'gr-ch-text' }));
    const eye = h('button', { type: 'button', className: 'gr-ch-toggle gr-eye' });
    eye.append(icon('eye', 13));
    const solo = h('button', { type: 'button', className: 'gr-ch-toggle gr-solo', textContent: 'S' });
    const li = h('div', { className: 'gr-channel' }, name, eye, solo);
    li.setAttribute('role', 'listitem');
    li.dataset.key = key;
    const r = { li, name, eye, solo, swatch, id: null, sig: '' };
    name.addEventListener('click', () => { if (r.id) ctx.onSelect(r.id); });
    eye.addEventListener('click', () => ctx.onShown(r.id));
    solo.addEventListener('click', () => ctx.onSolo(r.id));
    return r;
  }

  function update(r, it) {
    r.id = it.id;
    r.swatch.style.background = it.color;
    r.name.querySelector('.gr-ch-text').textContent = it.name;
    r.name.setAttribute('aria-label', it.name);
    r.li.classList.toggle('off', !it.shown);
    r.li.classList.toggle('soloed', !!it.solo);
    const real = !!it.id;
    r.eye.hidden = r.solo.hidden = !real;
    if (!real) { r.name.disabled = true; r.name.title = it.name; r.name.removeAttribute('aria-pressed'); return; }
    r.name.disabled = false;
    r.name.setAttribute('aria-pressed', String(!!it.selected));
    r.name.title = `${it.name}: ${it.type} track; click to select its curve`;
    r.eye.setAttribute('aria-label', `Show ${it.name}`);
    r.eye.setAttribute('aria-pressed', String(!!it.shown));
    r.eye.title = `${it.shown ? 'Hide' : 'Show'} ${it.name} in the graph`;
    r.solo.setAttribute('aria-label', `Solo ${it.name}`);
    r.solo.setAttribute('aria-pressed', String(!!it.solo));
    r.solo.title = it.solo ? `Solo ${it.name}: on (only soloed channels are drawn); click to end` : `Solo ${it.name}: draw only the soloed channels`;
  }

  function render(items) {
    const seen = new Set();
    let at = el.firstElementChild;
    for (const it of items) {
      const key = it.id ?? `name:${it.name}`;
      seen.add(key);
      let r = rows.get(key);
      if (!r) { r = make(key); rows.set(key, r); }
      const sig = JSON.stringify([it.name, it.color, it.type, it.shown, it.solo, it.selected, it.id]);
      if (sig !== r.sig) { r.sig = sig; update(r, it); }
      if (r.li === at) at = at.nextElementSibling;
      else el.insertBefore(r.li, at);
    }
    for (const [key, r] of rows) if (!seen.has(key)) { r.li.remove(); rows.delete(key); }
    el.hidden = !items.length;
  }

  return { el, render };
}
