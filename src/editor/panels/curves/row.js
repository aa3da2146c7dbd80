// One row of the Curves list: its DOM (swatch, name, visibility, type and key count, actions),
// filling it in from a curve, and the signature that says whether it needs filling in again.
// Keys are never iterated (a curve may hold 200,000): the key count is keys.length. Names are
// user input: they only reach the page through textContent and attribute values.
import { BASIS_OF_TYPE } from '../../../splines/index.js';
import { h, icon, iconButton } from './dom.js';
import { splitColour } from './colour.js';

/** One row, filled in per curve by updateRow: swatch, name, visibility, meta, actions. */
function buildRowTemplate() {
  const li = h('li', { className: 'curve-row' });
  li.setAttribute('role', 'listitem');
  const swatch = h('span', { className: 'swatch' });
  swatch.setAttribute('aria-hidden', 'true');
  const name = h('button', { type: 'button', className: 'name' });
  name.dataset.act = 'select';
  const vis = iconButton('Hide', 'eye', 'visibility', 'vis');
  vis.setAttribute('aria-pressed', 'false');
  const meta = h('span', { className: 'meta' }, h('span', { className: 'tag' }), h('span', { className: 'keys' }));
  const actions = h('span', { className: 'actions' },
    iconButton('Rename', 'rename', 'rename'), iconButton('Move up', 'up', 'up'),
    iconButton('Move down', 'down', 'down'), iconButton('Delete curve', 'trash', 'delete', 'danger'));
  li.append(swatch, name, vis, meta, actions);
  // The list is one tab stop (roving tabindex): only the current control has tabindex 0.
  for (const b of li.querySelectorAll('button')) b.tabIndex = -1;
  return li;
}

/**
 * A maker of empty rows: id -> { li, swatch, name, vis, tag, keys, rename, up, down, del, sig }.
 * Rows are clones of one template, much cheaper than building each for documents with
 * thousands of curves.
 */
export function rowMaker() {
  const template = buildRowTemplate();
  return (id) => {
    const li = template.cloneNode(true);
    li.dataset.id = id;
    const [swatch, name, vis, meta, actions] = li.children;
    const [rename, up, down, del] = actions.children;
    return { li, swatch, name, vis, tag: meta.firstElementChild, keys: meta.lastElementChild, rename, up, down, del, sig: '' };
  };
}

const typeLabel = (t) => BASIS_OF_TYPE[t]?.label ?? String(t);
// Thousands separators by hand: toLocaleString took a third of a second for 10,000 rows.
const grouped = (n) => { const s = String(n); return s.length <= 3 ? s : s.replace(/\B(?=(\d{3})+$)/g, ','); };
const keyCount = (n) => `${grouped(n)} ${n === 1 ? 'key' : 'keys'}`;

/**
 * Fill a row in from curve c; top and bottom: the row is first / last of its level (the list, or
 * its node); node: the node it is in (the row is then nested under the node's row), or null.
 */
export function updateRow(row, c, selected, top, bottom, node = null) {
  row.li.classList.toggle('nested', !!node);
  if (node) row.li.dataset.node = node.id; else delete row.li.dataset.node;
  const { hex, alpha } = splitColour(c.style.stroke) ?? {};
  const fill = splitColour(c.style.fill); // open curves fill too (closed for the fill, as SVG)
  row.li.setAttribute('aria-label', c.name);
  row.li.classList.toggle('selected', selected);
  row.li.classList.toggle('is-hidden', c.hidden);
  if (selected) row.li.setAttribute('aria-current', 'true'); else row.li.removeAttribute('aria-current');
  row.swatch.style.background = fill ? fill.hex + fill.alpha : '';
  row.swatch.style.borderColor = hex ? hex + alpha : '';
  row.swatch.classList.toggle('no-stroke', !hex || c.style.width <= 0);
  row.swatch.classList.toggle('no-fill', !fill);
  row.swatch.title = `Stroke ${c.style.stroke}, fill ${c.style.fill}, width ${c.style.width}`;
  row.name.textContent = c.name;
  row.name.title = `${c.name}${node ? ` (in node “${node.name}”)` : ''}\nClick to select, double-click (or F2) to rename`;
  row.vis.setAttribute('aria-label', c.hidden ? 'Show' : 'Hide');
  row.vis.setAttribute('aria-pressed', String(c.hidden));
  row.vis.title = c.hidden ? 'Show curve' : 'Hide curve';
  row.tag.textContent = typeLabel(c.type);
  row.tag.dataset.type = c.type;
  row.keys.textContent = keyCount(c.keys.length);
  setDisabled(row.up, top);
  setDisabled(row.down, bottom);
}

// aria-disabled rather than disabled: a focused button that becomes unavailable (moved to the
// top) keeps the focus instead of dropping it on <body>.
function setDisabled(b, off) {
  if (off) b.setAttribute('aria-disabled', 'true'); else b.removeAttribute('aria-disabled');
}

// O(1) per curve, cached by the curve object (an edit makes a new one).
const sigCache = new WeakMap();
/** What updateRow shows, as a string: a row whose signature is unchanged is not touched. */
export function rowSignature(c, selected, top, bottom, node = null) {
  let base = sigCache.get(c);
  if (base === undefined) {
    const s = c.style;
    base = JSON.stringify([c.name, c.type, c.hidden, c.closed, s.stroke, s.fill, s.width, c.keys.length]);
    sigCache.set(c, base);
  }
  return `${base}${selected ? 'S' : ''}${top ? 'T' : ''}${bottom ? 'B' : ''}${node ? `N${node.id}\n${node.name}` : ''}`;
}

/**
 * A maker of node rows, the heading of a node's curves in the list: { li, name, count, up, down,
 * sig }. Clicking the name selects the node; Up and Down move the node (all its curves) in the
 * drawing order.
 */
export function nodeRowMaker() {
  const li = h('li', { className: 'curve-node' });
  li.setAttribute('role', 'listitem');
  const mark = h('span', { className: 'node-mark' }, icon('group'));
  mark.setAttribute('aria-hidden', 'true');
  const name = h('button', { type: 'button', className: 'name' });
  name.dataset.act = 'node';
  const count = h('span', { className: 'node-count' });
  const actions = h('span', { className: 'actions' }, iconButton('Move node up', 'up', 'up'), iconButton('Move node down', 'down', 'down'));
  li.append(mark, name, count, actions);
  for (const b of li.querySelectorAll('button')) b.tabIndex = -1;
  return (id) => {
    const el = li.cloneNode(true);
    el.dataset.nodeRow = id;
    const [, nm, ct, acts] = el.children;
    return { li: el, name: nm, count: ct, up: acts.children[0], down: acts.children[1], sig: '' };
  };
}

/** Fill a node row in: its name, how many curves, whether it is the selected node, top / bottom. */
export function updateNodeRow(row, node, curves, selected, top, bottom) {
  row.li.setAttribute('aria-label', `Node ${node.name}`);
  row.li.classList.toggle('selected', selected);
  row.li.classList.toggle('is-hidden', !!node.hidden);
  row.name.textContent = node.name;
  row.name.title = `Node “${node.name}”: its curves are listed under it\nClick to select the node`;
  row.count.textContent = `${grouped(curves)} ${curves === 1 ? 'curve' : 'curves'}`;
  setDisabled(row.up, top);
  setDisabled(row.down, bottom);
}
