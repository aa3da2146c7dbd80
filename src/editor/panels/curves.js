// The Curves panel: every curve of the document in drawing order (top of the list = drawn on
// top, so the last curve of doc.curves comes first), with select, rename, hide/show, reorder and
// delete per row, and below it the stroke, fill and width of the selected curve.
//
// Cheap by construction: change events with `preview` (drag frames) are ignored; rows are keyed
// by curve id and only a row whose signature (name, type, hidden, closed, style, key count,
// selected, position) changed is touched, so focus and a double-click in progress survive a
// re-render. Keys are never iterated (a curve may hold 200,000). Names are user input: they only
// ever reach the page through textContent and attribute values.
import { setCurveProps, reorderCurve, removeCurve, curveIndex } from '../../doc/commands.js';
import { BASIS_OF_TYPE } from '../../splines/index.js';

const MAX_NAME = 200;
const MAX_WIDTH = 1000;
const DEFAULT_STROKE = '#1f2937';
const DEFAULT_FILL = '#bfdbfe';
const SVG_NS = 'http://www.w3.org/2000/svg';

const h = (tag, props = {}, ...children) => {
  const el = Object.assign(document.createElement(tag), props);
  el.append(...children);
  return el;
};

// Static icon geometry (16 x 16, stroked with currentColor); built with createElementNS.
const ICONS = {
  // The last path is the slash, which the stylesheet shows only on hidden curves.
  eye: ['M1.5 8S4 3.5 8 3.5 14.5 8 14.5 8 12 12.5 8 12.5 1.5 8 1.5 8Z', 'M8 6a2 2 0 1 0 0 4 2 2 0 1 0 0-4Z', 'M2.5 13.5 13.5 2.5'],
  rename: ['M10.5 2.5 13.5 5.5 6 13H3v-3Z', 'M9 4l3 3'],
  up: ['M8 13V3.5', 'M4 7.5 8 3.5l4 4'],
  down: ['M8 3v9.5', 'M4 8.5l4 4 4-4'],
  trash: ['M2.5 4.5h11', 'M6.5 4.5V2.75h3V4.5', 'M4 4.5l.7 9h6.6l.7-9', 'M6.75 7v4M9.25 7v4'],
};

function icon(name) {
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

function iconButton(label, iconName, act, className = '') {
  const b = h('button', { type: 'button', className: `icon ${className}`.trim(), title: label });
  b.setAttribute('aria-label', label);
  b.dataset.act = act;
  b.append(icon(iconName));
  return b;
}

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

/** '#rgb' | '#rgba' | '#rrggbb' | '#rrggbbaa' -> { hex: '#rrggbb', alpha: '' | 'aa' }; 'none' -> null. */
export function splitColour(value) {
  const s = String(value ?? '').trim().toLowerCase();
  if (s === 'none' || s === '') return null;
  let m = /^#([0-9a-f])([0-9a-f])([0-9a-f])([0-9a-f])?$/.exec(s);
  if (m) return { hex: `#${m[1]}${m[1]}${m[2]}${m[2]}${m[3]}${m[3]}`, alpha: m[4] ? m[4] + m[4] : '' };
  m = /^#([0-9a-f]{6})([0-9a-f]{2})?$/.exec(s);
  if (m) return { hex: `#${m[1]}`, alpha: m[2] ?? '' };
  return { hex: '#000000', alpha: '' };
}

const typeLabel = (t) => BASIS_OF_TYPE[t]?.label ?? String(t);
// Thousands separators by hand: toLocaleString took a third of a second for 10,000 rows.
const grouped = (n) => { const s = String(n); return s.length <= 3 ? s : s.replace(/\B(?=(\d{3})+$)/g, ','); };
const keyCount = (n) => `${grouped(n)} ${n === 1 ? 'key' : 'keys'}`;

export function mountCurvesPanel(root, ed) {
  // --- static structure ---------------------------------------------------------------------
  const count = h('span', { className: 'curves-count' });
  const head = h('div', { className: 'curves-head' }, h('h2', { textContent: 'Curves' }), count);
  const list = h('ul', { className: 'curves-list' });
  list.setAttribute('role', 'list');
  list.setAttribute('aria-label', 'Curves');
  const empty = h('p', { className: 'hint curves-empty', textContent: 'No curves yet: choose Add point (P) and click on the canvas.' });
  const listSection = h('section', { className: 'curves' }, head, list, empty);
  listSection.tabIndex = -1; // a place for focus to land when the last row goes away

  /** id -> { li, swatch, name, vis, tag, keys, rename, up, down, del, sig } */
  const rows = new Map();
  let editing = null; // { id, input, done } while a name is being edited
  let lastCurves = null, lastSelected, lastSelectedAt = -1, lastMany = "";

  const style = buildStyleSection();
  root.replaceChildren(listSection, style.section);

  // Keyboard: Enter and Space belong to the focused control, not to the canvas tools (the app's
  // window handler would otherwise end a pen curve on Enter or start panning on Space).
  root.addEventListener('keydown', (e) => {
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('button, input, select')) e.stopPropagation();
  });

  // --- the list -----------------------------------------------------------------------------
  // Rows are clones of one template (much cheaper than building each, for documents with
  // thousands of curves); clicks and keys are handled once, on the list.
  const template = buildRowTemplate();
  function makeRow(id) {
    const li = template.cloneNode(true);
    li.dataset.id = id;
    const [swatch, name, vis, meta, actions] = li.children;
    const [rename, up, down, del] = actions.children;
    return { li, swatch, name, vis, tag: meta.firstElementChild, keys: meta.lastElementChild, rename, up, down, del, sig: '' };
  }

  list.addEventListener('click', (e) => {
    const li = e.target.closest('.curve-row');
    const id = li?.dataset.id;
    if (!id || !curveOf(id)) return;
    const act = e.target.closest('button')?.dataset.act ?? (e.target.closest('input') ? 'none' : 'select');
    if (act === 'select' && (e.shiftKey || e.ctrlKey || e.metaKey) && ed.selectCurves) {
      // Shift / Ctrl-click a row adds it to the selection or takes it out, as on the canvas.
      const now = ed.selection.curves ?? (ed.selection.curveId ? [ed.selection.curveId] : []);
      ed.selectCurves(now.includes(id) ? now.filter((x) => x !== id) : [...now, id]);
    } else if (act === 'select') ed.select(id, []);
    else if (act === 'rename') startRename(id);
    else if (act === 'visibility') {
      const c = curveOf(id);
      ed.apply(setCurveProps(ed.doc, id, { hidden: !c.hidden }), c.hidden ? 'Show curve' : 'Hide curve');
      // A hidden curve cannot be edited on the canvas, so it stops being the selection.
      if (!c.hidden && ed.selection.curveId === id) ed.select(null);
    } else if (act === 'up') move(id, +1);
    else if (act === 'down') move(id, -1);
    else if (act === 'delete') {
      const wasSelected = ed.selection.curveId === id;
      ed.apply(removeCurve(ed.doc, id), 'Delete curve');
      if (wasSelected) ed.select(null);
    }
  });
  list.addEventListener('dblclick', (e) => {
    const name = e.target.closest('.name');
    if (name) startRename(name.closest('.curve-row').dataset.id);
  });
  list.addEventListener('keydown', (e) => {
    const name = e.target.closest('.name');
    if (name && e.key === 'F2') { e.preventDefault(); startRename(name.closest('.curve-row').dataset.id); return; }
    const b = e.target.closest('button'), li = b?.closest('.curve-row');
    if (!b || !li || e.ctrlKey || e.metaKey || e.altKey) return;
    // Arrow keys inside the list: Up/Down (Home/End) go from row to row in the same column and
    // select that curve; Left/Right go along the controls of a row.
    const cols = rowControls(li), col = Math.max(0, cols.indexOf(b));
    let row = null, target = null;
    if (e.key === 'ArrowDown') row = li.nextElementSibling;
    else if (e.key === 'ArrowUp') row = li.previousElementSibling;
    else if (e.key === 'Home') row = list.firstElementChild;
    else if (e.key === 'End') row = list.lastElementChild;
    else if (e.key === 'ArrowRight') target = cols[Math.min(col + 1, cols.length - 1)];
    else if (e.key === 'ArrowLeft') target = cols[Math.max(col - 1, 0)];
    else return;
    e.preventDefault();
    e.stopPropagation();
    if (row) {
      const rc = rowControls(row);
      target = rc[Math.min(col, rc.length - 1)];
      if (row.dataset.id && ed.selection.curveId !== row.dataset.id) ed.select(row.dataset.id, []);
    }
    if (target) { setCurrent(target); target.focus(); target.scrollIntoView?.({ block: 'nearest' }); }
  });
  // The controls of a row in order, for the arrow keys (a name hidden by a rename is skipped).
  const rowControls = (li) => [...li.querySelectorAll('button')].filter((x) => !x.hidden);
  let current = null;
  function setCurrent(el) {
    if (current === el) return;
    if (current) current.tabIndex = -1;
    current = el;
    if (el) el.tabIndex = 0;
  }
  list.addEventListener('focusin', (e) => {
    const b = e.target.closest('button');
    if (b && b.closest('.curve-row')) setCurrent(b);
  });

  const curveOf = (id) => ed.doc.curves.find((c) => c.id === id) ?? null;

  /** Up in the list is later in doc.curves (drawn on top). */
  function move(id, step) {
    const i = curveIndex(ed.doc, id);
    const to = i + step;
    if (i < 0 || to < 0 || to >= ed.doc.curves.length) return;
    ed.apply(reorderCurve(ed.doc, id, to), 'Reorder curves');
  }

  function updateRow(row, c, selected, top, bottom) {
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
    row.name.title = `${c.name}\nClick to select, double-click (or F2) to rename`;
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

  let scrollFrame = 0, scrollTarget = null; // the row to bring into view at the next frame
  let fillFrame = 0; // a frame that goes on making the rows of a long list
  const MAKE_PER_FRAME = 500;
  function render() {
    const doc = ed.doc, curves = doc.curves, selected = ed.selection.curveId;
    // Several curves selected (the Select tool's Shift-click or box): their rows are marked too.
    const many = ed.selection.curves?.length ? new Set(ed.selection.curves) : null;
    const manyKey = many ? ed.selection.curves.join('\n') : '';
    if (curves === lastCurves && selected === lastSelected && manyKey === lastMany) return;
    const selectionMoved = selected !== lastSelected;
    lastCurves = curves; lastSelected = selected; lastMany = manyKey;

    const n = curves.length;
    if (count.textContent !== String(n)) {
      count.textContent = String(n);
      count.title = `${n} ${n === 1 ? 'curve' : 'curves'}`;
      empty.hidden = n > 0;
      list.hidden = n === 0;
    }

    const focused = root.contains(document.activeElement) ? document.activeElement : null;
    const focusedRow = focused?.closest('.curve-row');
    const focusedIndex = focusedRow ? [...list.children].indexOf(focusedRow) : -1;

    const seen = new Set();
    let at = list.firstElementChild, selectedAt = -1, made = 0, later = false;
    for (let i = n - 1; i >= 0; i--) {
      const c = curves[i];
      if (seen.has(c.id)) continue; // ids are unique in a restored document; be safe anyway
      seen.add(c.id);
      let row = rows.get(c.id);
      if (!row) {
        // Rows are made at most MAKE_PER_FRAME a frame (the selected one always), so opening
        // 10,000 curves never blocks the page while the list fills in (issue 10).
        if (made >= MAKE_PER_FRAME && c.id !== selected) { later = true; continue; }
        row = makeRow(c.id); rows.set(c.id, row); made++;
      }
      const on = c.id === selected || (many !== null && many.has(c.id));
      const sig = rowSignature(c, on, i === n - 1, i === 0);
      if (sig !== row.sig) { row.sig = sig; updateRow(row, c, on, i === n - 1, i === 0); }
      if (c.id === selected) selectedAt = seen.size - 1;
      if (row.li === at) at = at.nextElementSibling;
      else list.insertBefore(row.li, at);
    }
    if (later && !fillFrame) fillFrame = requestAnimationFrame(() => { fillFrame = 0; lastCurves = null; render(); });
    for (const [id, row] of rows) {
      if (seen.has(id)) continue;
      row.li.remove();
      rows.delete(id);
      if (editing?.id === id) editing = null;
    }

    // Keep the keyboard where it was: moving a row in the DOM drops its focus, removing it loses it.
    if (focused && !root.contains(document.activeElement)) {
      if (focused.isConnected) focused.focus({ preventScroll: true });
      else if (focusedIndex >= 0) {
        const next = list.children[Math.min(focusedIndex, list.children.length - 1)];
        (next?.querySelector('.name') ?? listSection).focus({ preventScroll: true });
      }
    }
    // The selected row stays in view: when the selection changes, and when its row moves
    // (reordered, curves added or removed above it). Once a frame: scrollIntoView lays the page
    // out, and a script making 300 edits in one task spent 64% of its time in it.
    if (selected && (selectionMoved || selectedAt !== lastSelectedAt)) {
      scrollTarget = selected;
      if (!scrollFrame) {
        scrollFrame = requestAnimationFrame(() => {
          scrollFrame = 0;
          rows.get(scrollTarget)?.li.scrollIntoView?.({ block: 'nearest' });
        });
      }
    }
    lastSelectedAt = selectedAt;
    // The one tab stop: the selected row's name (unless the keyboard is in the list), else the first row's.
    const inList = list.contains(document.activeElement);
    if (!current || !current.isConnected || current.hidden || (selectionMoved && !inList)) {
      const row = (selected && rows.get(selected)) || null;
      setCurrent((row ? row.name : list.firstElementChild?.querySelector('.name')) ?? null);
    }
  }

  // O(1) per curve: the key count is keys.length, never a walk over the keys.
  const sigCache = new WeakMap();
  function rowSignature(c, selected, top, bottom) {
    let base = sigCache.get(c);
    if (base === undefined) {
      const s = c.style;
      base = JSON.stringify([c.name, c.type, c.hidden, c.closed, s.stroke, s.fill, s.width, c.keys.length]);
      sigCache.set(c, base);
    }
    return `${base}${selected ? 'S' : ''}${top ? 'T' : ''}${bottom ? 'B' : ''}`;
  }

  // --- rename ---------------------------------------------------------------------------------
  function startRename(id) {
    const row = rows.get(id), c = curveOf(id);
    if (!row || !c) return;
    if (editing) { if (editing.id === id) { editing.input.focus(); return; } editing.done(false); }
    const input = h('input', { type: 'text', className: 'rename', value: c.name, maxLength: MAX_NAME, spellcheck: false });
    input.setAttribute('aria-label', 'Curve name');
    const state = { id, input, finished: false, done: null };
    state.done = (save) => {
      if (state.finished) return;
      const value = input.value.trim().slice(0, MAX_NAME);
      if (save && !value) {
        input.setAttribute('aria-invalid', 'true');
        input.title = 'A curve needs a name';
        input.classList.add('invalid');
        return false;
      }
      state.finished = true;
      if (editing === state) editing = null;
      const hadFocus = document.activeElement === input;
      input.remove();
      row.name.hidden = false;
      if (hadFocus) row.name.focus({ preventScroll: true });
      const cur = curveOf(id);
      if (save && cur && value !== cur.name) ed.apply(setCurveProps(ed.doc, id, { name: value }), 'Rename curve');
      return true;
    };
    editing = state;
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') { e.preventDefault(); state.done(true); }
      else if (e.key === 'Escape') { e.preventDefault(); state.done(false); }
    });
    input.addEventListener('input', () => {
      if (input.value.trim()) { input.removeAttribute('aria-invalid'); input.classList.remove('invalid'); input.title = ''; }
    });
    // Leaving the field keeps a valid name and forgets an empty one.
    input.addEventListener('blur', () => { if (!state.done(true)) state.done(false); });
    row.name.hidden = true;
    row.name.after(input);
    input.focus();
    input.select();
  }

  // --- style of the selected curve -------------------------------------------------------------
  function buildStyleSection() {
    const section = h('section', { className: 'curve-style' }, h('h2', { textContent: 'Style' }));
    const none = h('p', { className: 'hint', textContent: 'Select a curve to set its stroke, fill and width.' });
    const strokeColour = h('input', { type: 'color', className: 'colour' });
    strokeColour.setAttribute('aria-label', 'Stroke colour');
    const noStroke = h('input', { type: 'checkbox' });
    const fillColour = h('input', { type: 'color', className: 'colour' });
    fillColour.setAttribute('aria-label', 'Fill colour');
    const fillOn = h('input', { type: 'checkbox' });
    const width = h('input', { type: 'number', className: 'width', min: '0', max: String(MAX_WIDTH), step: '0.5' });
    width.setAttribute('aria-label', 'Width');
    const strokeHex = h('span', { className: 'hex' });
    const fillHex = h('span', { className: 'hex' });
    const openHint = h('p', { className: 'hint open-hint', textContent: 'An open curve is filled as if closed; its stroke stays open.' });

    const row = (label, ...rest) => h('div', { className: 'style-row' }, h('span', { className: 'label', textContent: label }), ...rest);
    const check = (input, text) => h('label', { className: 'check' }, input, text);
    const fields = h('div', { className: 'style-fields' },
      row('Stroke', strokeColour, strokeHex),
      h('div', { className: 'style-row sub' }, h('span'), check(noStroke, 'No stroke')),
      row('Fill', fillColour, fillHex),
      h('div', { className: 'style-row sub' }, h('span'), check(fillOn, 'Fill')),
      openHint,
      row('Width', width));
    section.append(none, fields);

    // Colours the person chose before switching stroke or fill off, so switching it back on
    // restores them (this session only).
    const remembered = { stroke: new Map(), fill: new Map() };
    let sig = null;

    function sync() {
      const c = ed.selectedCurve();
      const next = c ? JSON.stringify([c.id, c.closed, c.style.stroke, c.style.fill, c.style.width]) : '';
      if (next === sig) return;
      sig = next;
      none.hidden = !!c;
      fields.hidden = !c;
      if (!c) return;
      const st = splitColour(c.style.stroke), fi = splitColour(c.style.fill);
      if (st) remembered.stroke.set(c.id, c.style.stroke);
      if (fi) remembered.fill.set(c.id, c.style.fill);
      strokeColour.value = (st ?? splitColour(remembered.stroke.get(c.id) ?? DEFAULT_STROKE)).hex;
      fillColour.value = (fi ?? splitColour(remembered.fill.get(c.id) ?? DEFAULT_FILL)).hex;
      strokeHex.textContent = st ? c.style.stroke : 'none';
      fillHex.textContent = fi ? c.style.fill : 'none';
      strokeColour.classList.toggle('off', !st);
      fillColour.classList.toggle('off', !fi);
      noStroke.checked = !st;
      fillOn.checked = !!fi;
      openHint.hidden = c.closed;
      if (Number(width.value) !== c.style.width || width.value === '') width.value = String(c.style.width);
    }

    // Live colour: the first `input` opens a transaction, each tick previews, `change` commits
    // one undo entry (or nothing, if the colour ended where it started).
    function colourControl(input, hexText, prop, label) {
      let tx = null; // { id, start, handle: ed.tx } while our own transaction is open
      // The document's form of the picked colour: unchanged if the picker shows the current one
      // (so '#abc' or an alpha channel survive), else '#rrggbb' plus the alpha the colour had.
      const value = (c) => {
        const cur = splitColour(c.style[prop]);
        const hex = input.value.toLowerCase();
        if (cur && cur.hex === hex) return c.style[prop];
        const before = cur ?? splitColour(remembered[prop].get(c.id));
        return hex + (before?.alpha ?? '');
      };
      const ours = () => tx && ed.inTransaction && ed.tx === tx.handle;
      input.addEventListener('input', () => {
        const c = ed.selectedCurve();
        if (!c) return;
        if (!ours() || tx.id !== c.id) {
          ed.begin(label);
          tx = { id: c.id, start: c.style[prop], handle: ed.tx };
        }
        const v = value(c);
        if (v !== c.style[prop]) ed.apply(setCurveProps(ed.doc, c.id, { style: { [prop]: v } }));
        hexText.textContent = v;
        input.classList.remove('off');
        previewSwatch(c.id);
      });
      input.addEventListener('change', () => {
        if (ours()) {
          const c = curveOf(tx.id);
          const unchanged = !c || c.style[prop] === tx.start;
          tx = null;
          if (unchanged) ed.cancel(); else ed.commit();
          return;
        }
        tx = null;
        const c = ed.selectedCurve();
        if (!c) return;
        const v = value(c);
        if (v !== c.style[prop]) ed.apply(setCurveProps(ed.doc, c.id, { style: { [prop]: v } }), label);
      });
    }
    colourControl(strokeColour, strokeHex, 'stroke', 'Change stroke');
    colourControl(fillColour, fillHex, 'fill', 'Change fill');

    // The list swatch follows the colour while previewing (preview events re-render nothing);
    // forgetting the signatures makes the next real change (commit or cancel) redraw the row.
    function previewSwatch(id) {
      const row = rows.get(id), i = curveIndex(ed.doc, id);
      if (!row || i < 0) return;
      const n = ed.doc.curves.length;
      updateRow(row, ed.doc.curves[i], id === ed.selection.curveId, i === n - 1, i === 0);
      row.sig = '';
      lastCurves = null;
      sig = null;
    }

    noStroke.addEventListener('change', () => {
      const c = ed.selectedCurve();
      if (!c) return;
      const v = noStroke.checked ? 'none' : remembered.stroke.get(c.id) ?? strokeColour.value;
      if (v !== c.style.stroke) ed.apply(setCurveProps(ed.doc, c.id, { style: { stroke: v } }), noStroke.checked ? 'Remove stroke' : 'Add stroke');
    });
    fillOn.addEventListener('change', () => {
      const c = ed.selectedCurve();
      if (!c) return;
      const v = fillOn.checked ? remembered.fill.get(c.id) ?? fillColour.value : 'none';
      if (v !== c.style.fill) ed.apply(setCurveProps(ed.doc, c.id, { style: { fill: v } }), fillOn.checked ? 'Fill curve' : 'Remove fill');
    });
    width.addEventListener('change', () => {
      const c = ed.selectedCurve();
      if (!c) return;
      const v = Number(width.value);
      if (width.value.trim() === '' || !Number.isFinite(v) || v < 0 || v > MAX_WIDTH) {
        width.value = String(c.style.width);
        width.setAttribute('aria-invalid', 'true');
        setTimeout(() => width.removeAttribute('aria-invalid'), 1200);
        return;
      }
      const w = v === 0 ? 0 : v; // no -0 in documents
      if (w !== c.style.width) ed.apply(setCurveProps(ed.doc, c.id, { style: { width: w } }), 'Change width');
    });

    return { section, sync };
  }

  ed.on((what) => {
    if (what.preview) return;
    if (what.doc || what.selection) { render(); style.sync(); }
  });
  render();
  style.sync();
}
