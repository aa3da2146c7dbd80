// The export options dialog (SVG or PNG): what to export (the page, the selection or the content's
// box), the PNG scale with its pixel size (refused past MAX_PNG_SIDE, with the reason shown), a
// transparent background, and the file name it will get. Enter exports, Esc cancels; the choices
// are remembered (files.saveChoices), and the SVG and PNG buttons then export with them at once.
import { openModal } from './modal.js';
import { exportPlan, pngSize, exportFileName, MAX_PNG_SIDE } from '../files-plan.js';
import { actionsSince } from '../lifetime.js';
import { h as el } from '../dom.js';

const PRESETS = [1, 2, 3, 4];
const fmt = (v) => String(Math.round(v * 100) / 100);

function radios(name, items) {
  const box = el('div', { className: 'choices', role: 'radiogroup' });
  const inputs = {};
  for (const [value, label] of items) {
    const input = el('input', { type: 'radio', name, value });
    const note = el('span', { className: 'note' });
    box.append(el('label', {}, input, el('span', {}, label), note));
    inputs[value] = { input, note };
  }
  return { box, inputs, get value() { return Object.keys(inputs).find((k) => inputs[k].input.checked); } };
}

export function mountExportDialog(editor, files) {
  const dialog = el('dialog', { className: 'export-options-dialog' });
  dialog.setAttribute('aria-label', 'Export options');
  const format = radios('export-format', [['png', 'PNG'], ['svg', 'SVG']]);
  const area = radios('export-area', [['page', 'Page'], ['selection', 'Selection'], ['content', 'Content']]);
  const scale = el('input', { type: 'number', min: '0.1', step: '0.5', className: 'scale' });
  scale.setAttribute('aria-label', 'Scale');
  const presets = el('div', { className: 'presets' }, ...PRESETS.map((p) => {
    const b = el('button', { type: 'button', textContent: `${p}x` });
    b.dataset.scale = p;
    b.addEventListener('click', () => { scale.value = p; update(); });
    return b;
  }));
  const size = el('p', { className: 'size' });
  size.setAttribute('aria-live', 'polite');
  const transparent = el('input', { type: 'checkbox' });
  const fileLine = el('p', { className: 'file' });
  const cancel = el('button', { type: 'button', textContent: 'Cancel' });
  const go = el('button', { type: 'button', className: 'primary', textContent: 'Export' });
  const scaleRow = el('div', { className: 'row scale-row' }, el('span', { className: 'label', textContent: 'Scale' }), presets, scale);
  dialog.append(
    el('h2', { textContent: 'Export' }),
    el('div', { className: 'row' }, el('span', { className: 'label', textContent: 'Format' }), format.box),
    el('div', { className: 'row' }, el('span', { className: 'label', textContent: 'Area' }), area.box),
    scaleRow, size,
    el('label', { className: 'row check' }, transparent, el('span', { textContent: 'Transparent background' })),
    fileLine,
    el('div', { className: 'buttons' }, cancel, go),
  );
  document.body.append(dialog);

  // The current choices, and whether they can be exported (a reason when not).
  const read = () => ({ format: format.value, area: area.value, scale: Number(scale.value), transparent: transparent.checked });
  function check(c) {
    let plan;
    try { plan = exportPlan(editor.doc, { area: c.area, only: editor.selectedCurves().map((x) => x.id), boundsOf: (x) => editor.boundsOf([x]) }); } catch (err) { return { error: `Nothing to export: ${err.message}.` }; }
    const units = `${fmt(plan.box.w)} × ${fmt(plan.box.h)} units`;
    if (c.format === 'svg') return { text: units };
    if (!(c.scale > 0) || !Number.isFinite(c.scale)) return { error: 'The scale must be a number above 0.' };
    const [w, h] = pngSize(plan.box, c.scale);
    if (w > MAX_PNG_SIDE || h > MAX_PNG_SIDE) return { error: `${w} × ${h} px is too large: at most ${MAX_PNG_SIDE.toLocaleString('en-US')} px a side. Choose a smaller scale.` };
    return { text: `${w} × ${h} px` };
  }
  function update() {
    const c = read();
    const png = c.format === 'png';
    scaleRow.hidden = !png;
    for (const b of presets.children) b.classList.toggle('on', Number(b.dataset.scale) === c.scale);
    const n = editor.selectedCurves().length;
    area.inputs.selection.note.textContent = n ? `${n} curve${n === 1 ? '' : 's'}` : 'none selected';
    const page = exportPlan(editor.doc).box;
    area.inputs.page.note.textContent = `${fmt(page.w)} × ${fmt(page.h)}`;
    const r = check(c);
    size.textContent = r.error ?? r.text;
    size.classList.toggle('error', !!r.error);
    go.disabled = !!r.error;
    fileLine.textContent = `File: ${exportFileName(editor.doc, c.format, { area: c.area })}`;
  }
  dialog.addEventListener('input', update);
  dialog.addEventListener('change', update);

  // Focus goes back to where it was (the … button, or the canvas after a shortcut): modal.js.
  const close = () => { if (dialog.open) dialog.close(); };
  function submit() {
    const c = read();
    if (check(c).error) return;
    files.saveChoices(c);
    close();
    files.exportAs(c.format, c);
  }
  go.addEventListener('click', submit);
  cancel.addEventListener('click', close);
  // The dialog's keys are its own: Enter exports, Esc cancels; nothing reaches the editor's shortcuts.
  dialog.addEventListener('keydown', (e) => {
    e.stopPropagation();
    // (Enter on Cancel or Export is that button's; on a scale preset it exports, as elsewhere.)
    if (e.key === 'Enter' && e.target !== cancel && e.target !== go) { e.preventDefault(); submit(); }
  });
  dialog.addEventListener('cancel', (e) => { e.preventDefault(); close(); });
  dialog.addEventListener('click', (e) => { if (e.target === dialog) { const r = dialog.getBoundingClientRect(); if (e.clientX < r.left || e.clientX > r.right || e.clientY < r.top || e.clientY > r.bottom) close(); } });

  /** Open with the remembered choices; `format` ('svg' | 'png') overrides the remembered one. */
  function open(fmtChoice) {
    const c = files.readChoices();
    if (fmtChoice) c.format = fmtChoice;
    format.inputs[c.format].input.checked = true;
    area.inputs[c.area].input.checked = true;
    scale.value = c.scale;
    transparent.checked = c.transparent;
    update();
    openModal(dialog, { focus: go });
  }
  const before = new Map(editor.actions);
  editor.defineAction('file.exportOptions', (f) => open(f));
  const off = editor.on((what) => { if (dialog.open && (what.selection || what.doc)) update(); });
  const undefine = actionsSince(editor, before);
  return { open, dialog, dispose() { off(); undefine(); if (dialog.open) dialog.close(); dialog.remove(); } };
}
