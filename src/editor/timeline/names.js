// The timeline's left column: one row per node (indented by depth, with an arrow that shows or
// hides its tracks) and one per open track (its channel and type); a curve's row (its shape track,
// or the selected curve without one) names the curve and has a Key shape button. Rows are keyed by
// id and only touched when what they show changed, so focus survives a re-render. Names via textContent.
import { h, icon } from './dom.js';
import { CHANNEL_LABELS, indentOf } from './model.js';
import { TRACK_TYPE_OPTIONS } from '../../splines/kinds.js';

const TYPE_LABEL = Object.fromEntries(TRACK_TYPE_OPTIONS);

/**
 * ctx: { onSelectNode(id), onSelectTrack(track), onSelectCurve(row), onKeyShape(curveId), onToggle(nodeId) }.
 * Returns { el, render(rows, { selectedNodeId, selectedTrackId }) }.
 */
export function buildNames(ctx) {
  const el = h('div', { className: 'tl-names' });
  el.setAttribute('role', 'list');
  el.setAttribute('aria-label', 'Nodes and tracks');
  const rows = new Map(); // key -> { li, sig, ... }

  el.addEventListener('click', (e) => {
    const li = e.target.closest('.tl-name');
    if (!li) return;
    const row = rows.get(li.dataset.key)?.row;
    if (!row) return;
    if (e.target.closest('.tl-disclose')) ctx.onToggle(row.id);
    else if (e.target.closest('.tl-keyshape')) ctx.onKeyShape(row.curve.id);
    else if (row.kind === 'node') ctx.onSelectNode(row.id);
    else if (row.kind === 'curve') ctx.onSelectCurve(row);
    else ctx.onSelectTrack(row.track);
  });

  function make(row) {
    const li = h('div', { className: `tl-name ${row.kind === 'node' ? 'node' : 'track'}${row.curve ? ' shape' : ''}` });
    li.setAttribute('role', 'listitem');
    const label = h('button', { type: 'button', className: 'tl-label' });
    if (row.kind === 'node') {
      const disclose = h('button', { type: 'button', className: 'tl-disclose' });
      disclose.append(icon('chevron', 12));
      li.append(disclose, label);
      return { li, label, disclose, sig: '' };
    }
    const type = h('span', { className: 'tl-type' });
    li.append(label, type);
    const r = { li, label, type, sig: '' };
    if (row.curve) {
      // Key shape on the curve's own row, as the inspector's key buttons are beside their fields.
      r.key = h('button', { type: 'button', className: 'tl-keyshape' });
      r.key.append(icon('key', 12));
      li.append(r.key);
    }
    return r;
  }

  function update(r, row, sel) {
    const { li, label } = r;
    li.style.setProperty('--depth', String(indentOf(row.depth)));
    li.classList.toggle('selected', sel);
    if (sel) label.setAttribute('aria-current', 'true'); else label.removeAttribute('aria-current');
    if (row.kind === 'node') {
      label.textContent = row.node.name;
      label.title = `${row.node.name}: click to select${row.node.hidden ? ' (hidden)' : ''}`;
      li.classList.toggle('is-hidden', !!row.node.hidden);
      r.disclose.hidden = !row.tracks.length;
      r.disclose.setAttribute('aria-expanded', String(row.open));
      r.disclose.setAttribute('aria-label', `${row.open ? 'Hide' : 'Show'} tracks of ${row.node.name}`);
      r.disclose.title = r.disclose.getAttribute('aria-label');
      r.disclose.tabIndex = row.tracks.length ? 0 : -1;
    } else if (row.curve) {
      const node = row.node ? ` in ${row.node.name}` : '';
      label.textContent = row.curve.name;
      label.title = `${row.curve.name}${node}: its shape${row.track ? ` (${row.track.keys.length} shape keys)` : ''}: click to select`;
      label.setAttribute('aria-label', `Shape track of ${row.curve.name}`);
      r.type.textContent = row.track ? `Shape · ${TYPE_LABEL[row.track.type] ?? row.track.type}` : 'Shape';
      r.key.setAttribute('aria-label', 'Key shape');
      r.key.title = `Key shape: store the keys of ${row.curve.name} at the playhead`;
    } else {
      const name = CHANNEL_LABELS[row.track.channel] ?? row.track.channel;
      label.textContent = name;
      label.title = `${row.node.name} · ${name}: click to select the track`;
      label.setAttribute('aria-label', `${name} track of ${row.node.name}`);
      r.type.textContent = TYPE_LABEL[row.track.type] ?? row.track.type;
    }
  }

  function render(list, { selectedNodeId, selectedTrackId }) {
    const focused = el.contains(document.activeElement) ? document.activeElement : null;
    const seen = new Set();
    let at = el.firstElementChild;
    for (const row of list) {
      const key = `${row.kind}:${row.id}`;
      seen.add(key);
      let r = rows.get(key);
      if (!r) { r = make(row); r.li.dataset.key = key; rows.set(key, r); }
      r.row = row;
      const sel = row.kind === 'node' ? row.id === selectedNodeId && !selectedTrackId : row.id === selectedTrackId;
      const sig = row.kind === 'node'
        ? JSON.stringify([row.node.name, row.node.hidden, row.depth, row.open, row.tracks.length, sel])
        : row.curve ? JSON.stringify(['curve', row.curve.name, row.track?.type, row.track?.keys.length, row.node?.name, row.depth, sel])
          : JSON.stringify([row.track.channel, row.track.type, row.node.name, row.depth, sel]);
      if (sig !== r.sig) { r.sig = sig; update(r, row, sel); }
      if (r.li === at) at = at.nextElementSibling;
      else el.insertBefore(r.li, at);
    }
    for (const [key, r] of rows) if (!seen.has(key)) { r.li.remove(); rows.delete(key); }
    if (focused && !el.contains(document.activeElement) && focused.isConnected) focused.focus({ preventScroll: true });
  }

  /** The row of the names column that element `t` is in, or null. */
  const rowOf = (t) => (t instanceof Element && el.contains(t) ? rows.get(t.closest('.tl-name')?.dataset.key)?.row ?? null : null);

  return { el, render, rowOf };
}
