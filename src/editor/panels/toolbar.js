// The toolbar: tools, undo/redo, the curve's type, its joints' continuity, open/closed, view toggles
// and file commands, in one row whatever the window's width (the rest in its More menu). Controls reflect the editor state on every change; each one runs an action
// or a command, so the keyboard and scripts reach the same code.
import { convertCurveSteps, setContinuityOf, setCurveProps, reverseCurve } from '../../doc/commands.js';
import { BASIS_OF_TYPE } from '../../splines/index.js';
import { parseGridSize } from '../snap.js';
import { continuityOptions, curveKind } from '../../splines/kinds.js';
import { mountOverflow } from './overflow.js';
import { lifetime, actionsSince } from '../lifetime.js';

// The menu of each curve type's continuities is its kind's (src/splines/kinds.js).
export { continuityOptions };
export const CONTINUITY_LABELS = Object.fromEntries(curveKind('bezier').continuities.map((c) => [c.id, c.label]));

const TYPE_LABEL = (t) => BASIS_OF_TYPE[t].label;

// The main toolbar keeps to one row (issue 15.17): what does not fit goes into its More menu
// (overflow.js), least needed first; undo, redo and the panel toggles stay to the last.
const OVERFLOW_ORDER = [
  '[data-action="help"]', '#renderer', '[data-toggle="polygons"]', '#grid-size', '[data-toggle="snap"]', '[data-toggle="grid"]',
  '[data-toggle="math"]', '[data-action="fit.all"]', '[data-action="file.importFont"]', '[data-action="file.exportOptions"]', '#export-menu',
  '[data-action="file.exportPng"]', '[data-action="file.exportSvg"]', '[data-action="file.exportJson"]', '[data-action="file.import"]',
  '[data-action="file.new"]', '#examples', '[data-action="redo"]', '[data-action="undo"]',
  '[data-timeline-toggle]', '[data-drawer="right"]', '[data-drawer="left"]',
];

export function mountToolbar(root, ed) {
  const life = lifetime(), before = new Map(ed.actions);
  const $ = (sel) => root.querySelector(sel);
  const typeSelect = $('#curve-type'), contSelect = $('#continuity'), closedBox = $('#closed');
  const paramSelect = $('#parameterization'), paramField = $('#parameterization-field');
  const typeLabel = typeSelect.parentElement.querySelector('span');

  life.listen(root, 'click', (e) => {
    const b = e.target.closest('button');
    if (!b || b.disabled) return;
    if (b.dataset.tool) ed.run(`tool.${b.dataset.tool}`);
    else if (b.dataset.toggle) ed.run(`toggle.${b.dataset.toggle}`);
    else if (b.dataset.action) ed.run(b.dataset.action);
  });

  // After a choice in a dropdown the keyboard goes back to the canvas (V, P, arrows, Delete...).
  const giveBackKeys = () => document.querySelector('#stage')?.focus({ preventScroll: true });

  life.listen(typeSelect, 'change', () => {
    const type = typeSelect.value, c = ed.selectedCurve();
    // The choice is also the type of the next new curve, so what the control shows is what you get.
    ed.setOption('newType', type);
    giveBackKeys();
    if (!c) return;
    convertInSteps(c, type);
  });

  // A conversion runs in slices of ~50 ms (issue 7: a 10,000-key fit must not freeze the page).
  // One that takes over 200 ms shows its progress with Cancel; cancelling, or any edit of the
  // document meanwhile, drops it and changes nothing.
  let running = null;
  function convertInSteps(c, type) {
    running?.cancel('another conversion started');
    const start = ed.doc, steps = convertCurveSteps(start, c.id, type);
    const job = { cancelled: false, shown: false };
    const progress = (f) => {
      const text = `Converting "${c.name}" to ${TYPE_LABEL(type)}… ${Math.floor(f * 100)}%`;
      const msg = document.querySelector('.toast[data-key="convert"] .msg');
      if (job.shown && msg) { msg.textContent = text; return; }
      job.shown = true;
      ed.notify(text, 'warn', { key: 'convert', sticky: true, actions: [['Cancel', () => job.cancel('cancelled')]] });
    };
    job.cancel = (why) => {
      if (job.cancelled) return;
      job.cancelled = true; running = null;
      steps.return();
      if (why === 'cancelled' || why === 'the drawing changed') ed.notify(`Conversion of "${c.name}" ${why === 'cancelled' ? 'cancelled' : 'stopped: the drawing changed'}; nothing was changed.`, 'info', { key: 'convert' });
    };
    running = job;
    const slice = () => {
      if (job.cancelled) return;
      if (ed.doc !== start) { job.cancel('the drawing changed'); return; }
      const until = performance.now() + (job.shown ? 50 : 200);
      let s;
      try {
        do s = steps.next(); while (!s.done && performance.now() < until);
      } catch (err) {
        running = null;
        ed.notify(`"${c.name}" could not be converted: ${err.message}.`, 'error', { key: 'convert' });
        return;
      }
      if (!s.done) { progress(s.value); setTimeout(slice, 0); return; }
      running = null;
      if (job.shown) document.querySelector('.toast[data-key="convert"]')?.remove();
      finish(c, type, s.value);
    };
    slice();
  }

  function finish(c, type, { doc, exact, deviation }) {
    // A refused conversion (say a fit past the 1e9 limit) says so itself and changes nothing.
    if (!ed.apply(doc, `Convert to ${TYPE_LABEL(type)}`)) return;
    ed.select(c.id, []);
    if (exact) ed.notify(`Converted "${c.name}" to ${TYPE_LABEL(type)} exactly.`, 'info', { key: 'convert' });
    else ed.notify(`${TYPE_LABEL(type)} cannot represent this shape exactly: "${c.name}" is now the closest fit (it moved by up to ${deviation.toPrecision(3)} units). Undo restores it.`, 'warn', { key: 'convert' });
  }

  // A Catmull-Rom curve's parameterization (issue 16): the same keys, knots spaced by the chords.
  if (paramSelect) life.listen(paramSelect, 'change', () => {
    const c = ed.selectedCurve();
    giveBackKeys();
    if (!c || c.type !== 'catmull-rom' || (c.parameterization ?? 'uniform') === paramSelect.value) return;
    const sel = ed.copySelection();
    ed.apply(setCurveProps(ed.doc, c.id, { parameterization: paramSelect.value }), `Parameterization: ${paramSelect.selectedOptions[0].textContent}`);
    ed.select(sel.curveId, sel.keys);
  });

  life.listen(contSelect, 'change', () => {
    const c = ed.selectedCurve();
    if (!c || !ed.selection.keys.length || contSelect.value === 'mixed') return;
    const keys = ed.selection.keys;
    // Curvature (G2) cannot be had at an inflection: the edit is refused with the reason.
    let doc;
    try { doc = setContinuityOf(ed.doc, c.id, keys, contSelect.value); } catch (err) {
      ed.notify(`The joint was not changed: ${err.message}.`, 'error', { key: 'continuity' });
      sync();
      giveBackKeys();
      return;
    }
    ed.apply(doc, 'Set continuity');
    ed.select(c.id, keys);
    giveBackKeys();
  });

  // The grid size (snap.js): the grid's spacing and where grid snaps land; a bad value is refused.
  const gridSize = $('#grid-size');
  if (gridSize) life.listen(gridSize, 'change', () => {
    const r = parseGridSize(gridSize.value);
    if (r.error) { ed.notify(`${r.error}: the grid size stays ${ed.options.gridSize}.`, 'error', { key: 'grid-size' }); gridSize.value = String(ed.options.gridSize); return; }
    ed.setOption('gridSize', r.value);
  });

  life.listen(closedBox, 'change', () => {
    const c = ed.selectedCurve();
    if (c) ed.apply(setCurveProps(ed.doc, c.id, { closed: closedBox.checked }), closedBox.checked ? 'Close curve' : 'Open curve');
  });

  ed.defineAction('reverse', () => {
    const c = ed.selectedCurve();
    if (!c) return;
    const n = c.keys.length;
    ed.apply(reverseCurve(ed.doc, c.id), 'Reverse curve');
    // Keep the same keys selected in their new positions.
    ed.select(c.id, ed.selection.keys.map((i) => (c.closed ? (n - i) % n : n - 1 - i)));
  });

  function sync() {
    for (const b of root.querySelectorAll('[data-tool]')) b.setAttribute('aria-pressed', String(b.dataset.tool === ed.tool));
    for (const b of root.querySelectorAll('[data-toggle]')) b.setAttribute('aria-pressed', String(!!ed.options[b.dataset.toggle]));
    $('[data-action="undo"]').disabled = !ed.canUndo;
    $('[data-action="redo"]').disabled = !ed.canRedo;
    $('[data-action="undo"]').title = ed.canUndo ? `Undo ${ed.undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
    $('[data-action="redo"]').title = ed.canRedo ? `Redo ${ed.redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z, Ctrl+Y)';
    const c = ed.selectedCurve();
    typeSelect.value = c ? c.type : ed.options.newType;
    typeSelect.title = c ? `Basis of "${c.name}" (changing it converts the curve)` : 'Basis of new curves';
    typeLabel.textContent = c ? 'Type' : 'New';
    typeLabel.parentElement.title = c ? 'The spline basis of the selected curve: changing it converts the curve' : 'The spline basis of the next curve you draw';
    if (gridSize && document.activeElement !== gridSize) gridSize.value = String(ed.options.gridSize);
    closedBox.disabled = !c;
    closedBox.checked = !!c?.closed;
    if (paramSelect) {
      const cr = c?.type === 'catmull-rom';
      paramField.hidden = !cr;
      paramSelect.disabled = !cr;
      paramSelect.value = cr ? c.parameterization ?? 'uniform' : 'uniform';
    }
    $('[data-action="reverse"]').disabled = !c;
    const opts = continuityOptions(c?.type ?? ed.options.newType);
    const values = c ? [...new Set(ed.selection.keys.map((i) => c.keys[i]?.continuity))] : [];
    const none = values.length === 0;
    const sig = opts.map((o) => o[0]).join() + (values.length > 1 ? '+mixed' : none ? '+none' : '');
    if (contSelect.dataset.sig !== sig) {
      contSelect.replaceChildren(...opts.map(([v, label]) => new Option(label, v)));
      if (values.length > 1) { const o = new Option('Mixed', 'mixed'); o.disabled = true; contSelect.add(o, 0); }
      if (none) { const o = new Option('Select keys', 'none'); o.disabled = true; contSelect.add(o, 0); }
      contSelect.dataset.sig = sig;
    }
    contSelect.disabled = none;
    contSelect.value = values.length === 1 ? values[0] : values.length > 1 ? 'mixed' : 'none';
    document.querySelector('#stage').dataset.tool = ed.tool;
  }
  // Not on previews, hover or camera moves: only what the controls show can change them.
  life.add(ed.on((what) => { if (!what.preview && (what.doc || what.selection || what.tool || what.options || what.committed || what.cancelled)) sync(); }));
  life.add(actionsSince(ed, before));
  sync();
  const bar = root.querySelector('.toolbar');
  const overflow = bar ? mountOverflow(bar, { order: () => OVERFLOW_ORDER.map((q) => bar.querySelector(q)), label: 'More', panelLabel: 'More tools' }) : null;
  if (overflow) life.add(overflow.dispose);
  return { sync, overflow, dispose: life.dispose };
}
