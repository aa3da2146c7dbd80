// The selected node's fields in the Nodes panel: Parent, Position x/y, Rotation, Scale x/y,
// Opacity, Pivot x/y and Fill rule. Channel fields show the value at the playhead and write
// through animator.setChannels (Auto-key decides: a key at the playhead, or an offset of the
// track / the stored value). An animated channel's diamond is filled when a key sits exactly at
// the playhead; clicking it adds or removes that key. Built once: a field being typed in is never
// rebuilt or overwritten. Enter or blur commits, Esc restores, arrows step, bad input is refused.
// Below them, the Path part (pathprops.js): Follow path and its settings.
import { setNodeProps, subtreeIds } from '../../doc/nodes.js';
import { setKey, removeKeys, SAME_TIME } from '../../doc/tracks.js';
import { channelValue } from '../../anim/index.js';
import { h, applyCommand, parseNumber, formatNumber } from './dom.js';
import { nodeTree, indentOf, CHANNEL_LABELS } from './model.js';
import { buildPathProps } from './pathprops.js';
import { setTrim, DEFAULT_TRIM } from '../../doc/trim.js';
import { digitsFor, POSITION_DIGITS } from '../numbers.js';
import { paintChannelValue, PAINT_FIELD } from '../animator/paintvalues.js';

// [label, kind, key, component, step]
const FIELDS = [
  ['Position x', 'channel', 'translate.x', -1, 1], ['Position y', 'channel', 'translate.y', -1, 1],
  ['Rotation (°)', 'channel', 'rotate', -1, 1],
  ['Scale x', 'channel', 'scale.x', -1, 0.05], ['Scale y', 'channel', 'scale.y', -1, 0.05],
  ['Opacity', 'channel', 'opacity', -1, 0.05],
  ['Pivot x', 'pivot', 'pivot', 0, 1], ['Pivot y', 'pivot', 'pivot', 1, 1],
  // Trim paths (doc/trim.js): fractions of the curves' arc length, keyed like the others.
  ['Trim start', 'channel', 'trim.start', -1, 0.05], ['Trim end', 'channel', 'trim.end', -1, 0.05], ['Trim offset', 'channel', 'trim.offset', -1, 0.05],
  // Animated paint (animator/paintvalues.js): the node's own curves' paint, keyed like the others.
  ['Fill opacity', 'channel', 'fill.opacity', -1, 0.05], ['Stroke opacity', 'channel', 'stroke.opacity', -1, 0.05],
  ['Stroke width', 'channel', 'stroke.width', -1, 0.5], ['Dash offset', 'channel', 'dash.offset', -1, 1],
];
// The colour fields beside them: [label, channel].
const COLOURS = [['Fill colour', 'fill.color'], ['Stroke colour', 'stroke.color']];
// Paint rows: a colour (index into COLOURS) and a number field, or number fields only.
const PAINT_ROWS = [['Fill', 0, [11]], ['Stroke', 1, [12]], ['Width', -1, [13, 14]]];
const ROWS = [['Position', [0, 1]], ['Rotation', [2]], ['Scale', [3, 4]], ['Opacity', [5]], ['Pivot', [6, 7]]];
const TRIM_ROWS = [['Trim', [8, 9]], ['Offset', [10]]];
const TRIM_SHORT = { 'Trim start': 'start', 'Trim end': 'end', 'Trim offset': '', 'Fill opacity': 'α', 'Stroke opacity': 'α', 'Stroke width': '', 'Dash offset': 'dash' };

export function buildNodeProps({ editor, animator, inspector = false }) {
  const title = h('h2', { textContent: 'Node' });
  const none = h('p', { className: 'hint', textContent: 'Select a node to edit its position, rotation, scale and opacity.' });
  const parent = h('select', { className: 'np-select', title: 'The node this one moves with' });
  parent.setAttribute('aria-label', 'Parent');
  // Parenting keeps the node's place on screen (animator.parentKeepsPlace; compensate.js).
  const keepPlace = h('input', { type: 'checkbox', checked: animator.parentKeepsPlace !== false });
  keepPlace.setAttribute('aria-label', 'Keep place when parenting');
  keepPlace.addEventListener('change', () => { animator.parentKeepsPlace = keepPlace.checked; });
  const keepLabel = h('label', { className: 'check np-keep', title: 'Keep the node where it is on screen when its parent changes (its transform and keys are recomputed). Alt while dropping a row in the Nodes list does the opposite.' }, keepPlace, 'Keep place');
  const fill = h('select', { className: 'np-select', title: 'How the node’s closed curves fill together' });
  fill.setAttribute('aria-label', 'Fill rule');
  for (const [v, t] of [['', 'None'], ['nonzero', 'Nonzero'], ['evenodd', 'Even-odd']]) fill.append(h('option', { value: v, textContent: t }));

  const colourFields = [];
  const fields = FIELDS.map(([label, kind, key, component, step]) => makeField(label, kind, key, component, step));
  const grid = h('div', { className: 'np-grid' },
    h('span', { className: 'np-label', textContent: 'Parent' }), h('div', { className: 'np-wide np-parent' }, parent, keepLabel));
  for (const [label, idx] of ROWS) {
    const cells = idx.map((i) => fields[i].cell);
    grid.append(h('span', { className: 'np-label', textContent: label }), h('div', { className: `np-cells n${idx.length}` }, ...cells));
  }
  grid.append(h('span', { className: 'np-label', textContent: 'Fill rule' }), h('div', { className: 'np-wide' }, fill));
  // Trim paths: start and end, then offset beside the mode (After Effects' "Trim Multiple Shapes").
  const trimMode = h('select', { className: 'np-select', title: 'Trim each of the node’s curves on its own, or all of them in order as one path (After Effects’ Trim Multiple Shapes)' });
  trimMode.setAttribute('aria-label', 'Trim mode');
  for (const [v, t] of [['individually', 'Each curve'], ['simultaneously', 'As one path']]) trimMode.append(h('option', { value: v, textContent: t }));
  for (const [label, idx] of TRIM_ROWS) {
    grid.append(h('span', { className: 'np-label', textContent: label }), h('div', { className: `np-cells n${idx.length}` }, ...idx.map((i) => fields[i].cell)));
  }
  grid.append(h('span', { className: 'np-label', textContent: 'Trim by' }), h('div', { className: 'np-wide' }, trimMode));
  // Paint of the node's own curves (After Effects' group Fill and Stroke): colour, opacity, width.
  const colours = COLOURS.map(([label, key]) => makeColour(label, key));
  for (const [label, ci, idx] of PAINT_ROWS) {
    const cells = [...(ci >= 0 ? [colours[ci].cell] : []), ...idx.map((i) => fields[i].cell)];
    grid.append(h('span', { className: 'np-label', textContent: label }), h('div', { className: `np-cells n${cells.length}` }, ...cells));
  }
  // A free curve selected beside the node can join it (a letter's counter, a second part).
  const addCurve = h('button', { type: 'button', className: 'small np-add', textContent: 'Add selected curve', title: 'Put the selected curves into this node, where they are on screen' });
  addCurve.setAttribute('aria-label', 'Add selected curve to node');
  addCurve.addEventListener('click', () => editor.run('node.addCurve'));
  const path = buildPathProps({ editor });
  // Constant speed (issue 16), under the Path part: re-times the node's position animation or path track.
  const speed = h('button', { type: 'button', className: 'small np-add', textContent: 'Constant speed', title: 'Re-time the node’s motion so it travels its motion path at one speed (a position animation becomes a path track along the same path)' });
  speed.setAttribute('aria-label', 'Constant speed');
  speed.addEventListener('click', () => editor.run('node.constantSpeed'));
  // Write on (writeon.js): trim end keyed 0 -> 1 over a second from the playhead, staggered per part.
  const writeOnBtn = h('button', { type: 'button', className: 'small np-add', textContent: 'Write on', title: 'Draw the node on: its trim end keyed from 0 to 1 over a second from the playhead; a node with child nodes (a word of letters) writes them on one after another' });
  writeOnBtn.setAttribute('aria-label', 'Write on');
  writeOnBtn.addEventListener('click', () => editor.run('node.writeOn'));
  const el = h('section', { className: 'node-props' }, title, none, grid, writeOnBtn, addCurve, path.el, speed);
  el.setAttribute('aria-label', 'Selected node');
  if (inspector) el.hidden = !editor.selectedNode();

  const node = () => editor.selectedNode();

  function makeField(label, kind, key, component, step) {
    const input = h('input', { type: 'text', className: 'np-num', inputMode: 'decimal', spellcheck: false, autocomplete: 'off' });
    const name = label.replace(' (°)', '');
    input.setAttribute('aria-label', name);
    const short = TRIM_SHORT[name] ?? (name.endsWith(' x') ? 'x' : name.endsWith(' y') ? 'y' : label.includes('°') ? '°' : '');
    const parts = [];
    if (short) parts.push(h('span', { className: 'np-axis', textContent: short }));
    parts.push(input);
    let key$ = null;
    if (kind === 'channel') {
      key$ = h('button', { type: 'button', className: 'np-key' });
      key$.setAttribute('aria-label', `Key ${name}`);
      parts.push(key$);
    }
    const cell = h('label', { className: 'np-cell' }, ...parts);
    // Shown to its channel's precision (numbers.js); the document keeps the full value.
    const digits = kind === 'pivot' ? POSITION_DIGITS : digitsFor(key);
    const f = { label: name, kind, key, component, step, digits, input, keyButton: key$, cell, shown: '' };
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') { e.preventDefault(); commit(f); input.select(); }
      else if (e.key === 'Escape') { e.preventDefault(); show(f, true); input.select(); }
      else if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
        e.preventDefault();
        // From the full value while the field shows it (rounded), else from what was typed.
        const v = input.value.trim() === f.shown ? NaN : parseNumber(input.value);
        const base = Number.isNaN(v) ? current(f) : v;
        const k = (e.shiftKey ? 10 : e.altKey ? 0.1 : 1) * f.step * (e.key === 'ArrowUp' ? 1 : -1);
        commit(f, Number((base + k).toFixed(10))); // to 1e-10: no float noise (1.05 + 0.05), the value kept
      }
    });
    input.addEventListener('blur', () => commit(f));
    input.addEventListener('input', () => { delete input.dataset.clean; });
    key$?.addEventListener('click', () => toggleKey(f));
    return f;
  }

  // On a path track the position comes from the path (pose.js): shown, read-only.
  const onPath = (f, n) => (f.key === 'translate.x' || f.key === 'translate.y') && !!animator.trackFor(n.id, 'path');

  /** The field's value now: the channel at the playhead (the path's position), or the stored pivot. */
  function current(f) {
    const n = node();
    if (!n) return NaN;
    if (f.kind === 'pivot') return n.pivot[f.component];
    if (onPath(f, n)) return editor.pose?.[n.id]?.translate[f.key === 'translate.x' ? 0 : 1] ?? NaN;
    if (PAINT_FIELD[f.key]) return paintChannelValue(editor.doc, n.id, f.key, animator.time) ?? NaN;
    return channelValue(editor.doc, n.id, f.key, animator.time);
  }

  /** Commit what the field holds (nothing when it still shows what it showed), or `value`. */
  function commit(f, value = null) {
    const n = node();
    if (!n) return;
    const text = f.input.value;
    if (value === null && text.trim() === f.shown) return;
    let v = value ?? parseNumber(text);
    if (Number.isNaN(v) || Math.abs(v) > 1e9) {
      editor.notify(`${f.label}: “${text.trim().slice(0, 24)}” is not a number; the value was kept.`, 'error', { key: 'node-field' });
      f.input.setAttribute('aria-invalid', 'true');
      show(f, true);
      return;
    }
    f.input.removeAttribute('aria-invalid');
    if (f.key === 'opacity' || f.key === 'trim.start' || f.key === 'trim.end' || f.key === 'fill.opacity' || f.key === 'stroke.opacity') v = Math.min(1, Math.max(0, v));
    if (f.key === 'stroke.width') v = Math.max(0, v);
    if (f.kind === 'pivot') {
      const pivot = n.pivot.slice();
      pivot[f.component] = v;
      editor.run('node.pivot', n.id, pivot); // the picture stays where it is (compensate.js)
    } else {
      try { animator.setChannels(n.id, { [f.key]: v }, `Set ${f.label}`); } catch (err) {
        editor.notify(`${f.label} was not set: ${err.message}.`, 'error', { key: 'node-field' });
      }
    }
    show(f, true);
  }

  function keyAtPlayhead(track) {
    if (!track) return -1;
    // Binary search: this runs for every channel on every frame of playback.
    const keys = track.keys, t = animator.time;
    let lo = 0, hi = keys.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (keys[mid].time < t - SAME_TIME) lo = mid + 1; else hi = mid; }
    return lo < keys.length && Math.abs(keys[lo].time - t) <= SAME_TIME ? lo : -1;
  }

  function toggleKey(f) {
    const n = node();
    if (!n) return;
    const track = animator.trackFor(n.id, f.key);
    const at = keyAtPlayhead(track);
    if (at >= 0) applyCommand(editor, (d) => removeKeys(d, [{ trackId: track.id, index: at }]), `Remove ${f.label} key`);
    else applyCommand(editor, (d) => setKey(d, n.id, f.key, animator.time, PAINT_FIELD[f.key] ? paintChannelValue(d, n.id, f.key, animator.time) : channelValue(d, n.id, f.key, animator.time)), `Key ${f.label}`);
  }

  // A colour field with its key button: the colour at the playhead; a change goes through
  // animator.setChannels, so an animated colour is keyed where it is edited (as every channel).
  function makeColour(label, key) {
    const input = h('input', { type: 'color', className: 'np-colour' });
    input.setAttribute('aria-label', label);
    const key$ = h('button', { type: 'button', className: 'np-key' });
    key$.setAttribute('aria-label', `Key ${label}`);
    const cell = h('label', { className: 'np-cell' }, input, key$);
    const f = { label, kind: 'colour', key, input, keyButton: key$, cell };
    input.addEventListener('change', () => {
      const n = node();
      if (!n) return;
      try { animator.setChannels(n.id, { [key]: input.value }, `Set ${label}`); } catch (err) {
        editor.notify(`${label} was not set: ${err.message}.`, 'error', { key: 'node-field' });
      }
      showColour(f);
    });
    key$.addEventListener('click', () => {
      const n = node();
      if (!n) return;
      const now = paintChannelValue(editor.doc, n.id, key, animator.time);
      if (now === null) { editor.notify(`“${n.name}” has no curves of its own: its ${label.toLowerCase()} paints nothing (Add selected curve puts one in it).`, 'info', { key: 'node-field' }); return; }
      const track = animator.trackFor(n.id, key), at = keyAtPlayhead(track);
      if (at >= 0) { applyCommand(editor, (d) => removeKeys(d, [{ trackId: track.id, index: at }]), `Remove ${label} key`); return; }
      // A colour key holds a colour: "none" (no fill) keys as the field's colour, transparent.
      const colour = now === 'none' ? `${input.value}00` : now;
      applyCommand(editor, (d) => setKey(d, n.id, key, animator.time, colour), `Key ${label}`);
    });
    colourFields.push(f);
    return f;
  }

  function showColour(f) {
    const n = node();
    if (!n) return;
    const v = paintChannelValue(editor.doc, n.id, f.key, animator.time);
    const hex = typeof v === 'string' && v.startsWith('#') ? v.slice(0, 7) : '#000000';
    if (document.activeElement !== f.input && f.input.value !== hex) f.input.value = hex;
    f.input.disabled = v === null;
    f.input.classList.toggle('off', v === 'none' || v === null);
    const track = animator.trackFor(n.id, f.key);
    const animated = !!track && track.keys.length > 0, on = keyAtPlayhead(track) >= 0;
    f.cell.classList.toggle('animated', animated);
    f.keyButton.classList.toggle('on', on);
    f.keyButton.setAttribute('aria-pressed', String(on));
    f.cell.title = v === 'none' ? `No ${f.label.toLowerCase().replace(' colour', '')}: choosing a colour paints the node's curves with it` : v === null ? 'The node has no curves of its own' : '';
    f.keyButton.title = on ? `Remove the key of ${f.label} at the playhead`
      : animated ? `Add a key of ${f.label} at the playhead` : `Animate ${f.label}: add a key at the playhead`;
  }

  /** Show a field's value unless it is being typed in (force: also then, after a commit or Esc). */
  function show(f, force = false) {
    const n = node();
    if (!n) return;
    if (force || document.activeElement !== f.input) {
      const s = formatNumber(current(f), f.digits);
      f.shown = s;
      if (f.input.value !== s) f.input.value = s;
      f.input.dataset.clean = 'true'; // shows the document: Ctrl+Z here is the app's undo
      if (!force) f.input.removeAttribute('aria-invalid');
    }
    if (!f.keyButton) return;
    const path = onPath(f, n);
    f.input.readOnly = path;
    f.cell.classList.toggle('from-path', path);
    f.keyButton.disabled = path;
    f.cell.title = path ? `${f.label} comes from the path the node follows (Remove path, or Path to position, gives it back)` : '';
    const track = animator.trackFor(n.id, f.key);
    const animated = !!track && track.keys.length > 0;
    const on = keyAtPlayhead(track) >= 0;
    f.cell.classList.toggle('animated', animated);
    f.keyButton.classList.toggle('on', on);
    f.keyButton.setAttribute('aria-pressed', String(on));
    f.keyButton.title = on ? `Remove the key of ${f.label} at the playhead`
      : animated ? `Add a key of ${f.label} at the playhead` : `Animate ${f.label}: add a key at the playhead`;
  }

  function fillParents(n) {
    const doc = editor.doc;
    const options = [['', 'None']];
    // The node and its descendants cannot be its parent (one walk, not a check per option).
    const inside = subtreeIds(doc, n.id);
    for (const { node: m, depth } of nodeTree(doc)) {
      if (!inside.has(m.id)) options.push([m.id, `${'\u00a0\u00a0\u00a0'.repeat(indentOf(depth))}${m.name}`]);
    }
    const sig = JSON.stringify(options);
    if (parent.dataset.sig !== sig) {
      parent.replaceChildren(...options.map(([v, t]) => h('option', { value: v, textContent: t })));
      parent.dataset.sig = sig;
    }
    parent.value = n.parent ?? '';
  }

  parent.addEventListener('change', () => {
    const n = node();
    if (!n) return;
    const to = parent.value || null;
    editor.run('node.parent', n.id, to, { keep: keepPlace.checked });
    sync({ doc: true });
  });
  trimMode.addEventListener('change', () => {
    const n = node();
    if (n) applyCommand(editor, (d) => setTrim(d, n.id, { mode: trimMode.value }), trimMode.value === 'simultaneously' ? 'Trim as one path' : 'Trim each curve');
  });
  fill.addEventListener('change', () => {
    const n = node();
    if (n) applyCommand(editor, (d) => setNodeProps(d, n.id, { fillRule: fill.value || null }), 'Set fill rule');
  });

  let lastId;
  function sync(what = {}) {
    if (!(what.doc || what.selection || what.time || what.node || what.tool || what.picking)) return;
    const n = node();
    const changed = (n?.id ?? null) !== lastId;
    lastId = n?.id ?? null;
    none.hidden = !!n;
    grid.hidden = !n;
    writeOnBtn.hidden = !n;
    path.el.hidden = !n;
    // In the inspector the section shows only for a selected node (the Curve section follows it).
    if (inspector) el.hidden = !n;
    title.textContent = n ? 'Node' : 'Node';
    // Every selected curve not in this node can join it (from another node too, keeping its place).
    const adding = n ? editor.selectedCurves().filter((c) => editor.nodeOfCurve(c.id)?.id !== n.id).length : 0;
    addCurve.hidden = !adding;
    addCurve.textContent = adding > 1 ? `Add ${adding} selected curves` : 'Add selected curve';
    addCurve.setAttribute('aria-label', adding > 1 ? `Add selected curves to node (${adding})` : 'Add selected curve to node');
    // Shown when the node moves: a path track, or keys of Position x or y.
    speed.hidden = !n || !['path', 'translate.x', 'translate.y'].some((ch) => (animator.trackFor(n.id, ch)?.keys.length ?? 0) >= 2);
    if (!n) return;
    if (what.doc || what.selection || what.node || what.tool || what.picking || changed) path.sync(n);
    if (changed) for (const f of fields) f.input.removeAttribute('aria-invalid');
    for (const f of fields) show(f, changed && document.activeElement !== f.input);
    for (const f of colourFields) showColour(f);
    if (what.doc || what.selection || changed) {
      fillParents(n);
      fill.value = n.shape.fillRule ?? '';
      trimMode.value = n.trim?.mode ?? DEFAULT_TRIM.mode;
    }
  }

  return { el, sync };
}

export { CHANNEL_LABELS };
