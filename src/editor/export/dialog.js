// The export dialog: a modal <dialog> of its own (class "export-dialog"), first with the settings
// (size as a multiple of the scene; frame rate and frame count from the document, or choices such
// as the frame rate and the dithering, with facts and notes that follow them), then with the
// progress (role="progressbar" and aria-valuenow, "Frame i of n", the time left) and a Cancel
// button that stops the export at once. Esc is Cancel in both steps. Keys pressed in the dialog
// stay in it, so the editor's shortcuts (Ctrl+Z, Space, Delete) do not run behind a modal; Tab stays
// in it and focus returns where it was on close (modal.js).
// All text goes in through textContent. While the progress step is shown, leaving or reloading
// the page asks first (the browser's own "Leave site?" prompt, as Figma does during an export):
// an export of minutes is lost with the page.

import { openModal } from '../panels/modal.js';
import { h as el } from '../dom.js';

/** "about 1 min 5 s left" from milliseconds. */
export function timeLeft(ms) {
  if (!Number.isFinite(ms) || ms < 0) return '';
  const s = Math.max(1, Math.round(ms / 1000));
  if (s < 60) return `About ${s} s left`;
  return `About ${Math.floor(s / 60)} min ${s % 60} s left`;
}

export function createExportDialog(host = document.body) {
  const dialog = el('dialog', { className: 'export-dialog' });
  dialog.setAttribute('aria-labelledby', 'export-dialog-title');
  for (const type of ['keydown', 'keyup']) dialog.addEventListener(type, (e) => { if (e.key !== 'Escape') e.stopPropagation(); });
  host.append(dialog);
  let onCancel = null;
  const holdPage = (e) => { e.preventDefault(); e.returnValue = ''; };
  const release = () => window.removeEventListener('beforeunload', holdPage);
  // Esc: the dialog's own cancel event; it closes the dialog and cancels what is shown.
  dialog.addEventListener('cancel', (e) => { e.preventDefault(); onCancel?.(); });

  const title = (text) => el('h2', { id: 'export-dialog-title', textContent: text });

  /**
   * The settings step (or, with no scales, a plain question). options: { title, scales: [{ scale, width, height }], scale, rows: [[label,
   * text]], notes: [{ text, level }], action, choices, update } -> Promise<{ scale, ...choices } |
   * null> (null: cancelled). choices: [{ name, label, options: [{ value, label }], value }], each
   * a select. update(values) -> { rows, notes, disabled: [scale], blocked } is called with the
   * current { scale, ...choices } at first and on every change: what the facts and notes say
   * then, the sizes that cannot be chosen, and whether the export cannot run at all.
   */
  function ask({ title: heading, scales, scale, rows = [], notes = [], action = 'Export', choices = [], update = null }) {
    return new Promise((resolve) => {
      const done = (value) => { onCancel = null; if (!value) dialog.close(); resolve(value); };
      const sizes = el('fieldset', { className: 'sizes' }, el('legend', { textContent: 'Size' }));
      for (const s of scales) {
        const input = el('input', { type: 'radio', name: 'export-scale', value: String(s.scale), checked: s.scale === scale });
        sizes.append(el('label', {}, input, el('span', { className: 'scale', textContent: `${s.scale}×` }), el('span', { className: 'px', textContent: `${s.width} × ${s.height}` })));
      }
      const selects = choices.map((c) => {
        const select = el('select', { name: c.name });
        for (const o of c.options) select.append(el('option', { value: String(o.value), textContent: o.label, selected: String(o.value) === String(c.value) }));
        return { c, select };
      });
      const choiceRow = selects.length ? [el('div', { className: 'choices' }, ...selects.map(({ c, select }) => el('label', {}, el('span', { textContent: c.label }), select)))] : [];
      const facts = el('dl', { className: 'facts' });
      const noteBox = el('div', { className: 'notes' });
      const cancel = el('button', { type: 'button', textContent: 'Cancel' });
      const go = el('button', { type: 'submit', className: 'primary', textContent: action });
      const form = el('form', { method: 'dialog' }, ...(scales.length ? [sizes] : []), ...choiceRow, facts, noteBox, el('div', { className: 'buttons' }, cancel, go));
      const values = () => {
        const picked = form.querySelector('input[name="export-scale"]:checked');
        const out = { scale: picked ? Number(picked.value) : scale };
        for (const { c, select } of selects) {
          const o = c.options.find((x) => String(x.value) === select.value);
          out[c.name] = o ? o.value : c.value;
        }
        return out;
      };
      const show = ({ rows: r = rows, notes: n = notes, disabled = [], blocked = false } = {}) => {
        facts.replaceChildren(...r.flatMap(([k, v]) => [el('dt', { textContent: k }), el('dd', { textContent: v })]));
        noteBox.replaceChildren(...n.map((x) => el('p', { className: `note ${x.level ?? 'info'}`, textContent: x.text })));
        const radios = [...form.querySelectorAll('input[name="export-scale"]')];
        for (const input of radios) input.disabled = disabled.includes(Number(input.value));
        if (radios.some((i) => i.checked && i.disabled)) {
          const free = radios.filter((i) => !i.disabled);
          if (free.length) free[free.length - 1].checked = true;
        }
        go.disabled = blocked || (radios.length > 0 && radios.every((i) => i.disabled)); // no sizes: a question without them
      };
      const refresh = () => show(update ? update(values()) : {});
      form.addEventListener('change', refresh);
      form.addEventListener('submit', (e) => {
        e.preventDefault();
        if (!go.disabled) done(values());
      });
      cancel.addEventListener('click', () => done(null));
      onCancel = () => done(null);
      refresh();
      dialog.replaceChildren(title(heading), form);
      openModal(dialog, { focus: go.disabled ? cancel : go });
    });
  }

  /** The progress step: { update(done, elapsedMs), close() }; `cancel` runs on Cancel or Esc. */
  function progress({ title: heading, count, unit = 'Frame', cancel }) {
    const fill = el('div', { className: 'fill' });
    const bar = el('div', { className: 'bar' }, fill);
    bar.setAttribute('role', 'progressbar');
    bar.setAttribute('aria-label', heading);
    bar.setAttribute('aria-valuemin', '0');
    bar.setAttribute('aria-valuemax', String(count));
    const counter = el('span', { className: 'count' });
    const left = el('span', { className: 'left' });
    const stop = el('button', { type: 'button', textContent: 'Cancel' });
    let cancelled = false;
    const doCancel = () => {
      if (cancelled) return;
      cancelled = true;
      stop.disabled = true;
      counter.textContent = 'Cancelling…';
      cancel?.();
    };
    stop.addEventListener('click', doCancel);
    onCancel = doCancel;
    window.addEventListener('beforeunload', holdPage);
    dialog.replaceChildren(title(heading), bar, el('p', { className: 'progress-text' }, counter, left), el('div', { className: 'buttons' }, stop));
    openModal(dialog, { focus: stop });
    // label: what is counted now, when it is not `unit` (a first pass: "Colours: frame"); no
    // estimate is shown then, since it would be of that pass alone.
    const update = (done, elapsed = 0, label = null) => {
      if (cancelled) return;
      const text = `${label ?? unit} ${done} of ${count}`;
      bar.setAttribute('aria-valuenow', String(done));
      bar.setAttribute('aria-valuetext', text);
      fill.style.width = `${count ? (100 * done) / count : 0}%`;
      counter.textContent = text;
      // The estimate waits for a few frames: the first ones pay for warming up.
      left.textContent = label ? '' : done >= 3 && done < count ? timeLeft((elapsed / done) * (count - done)) : done >= count ? 'Writing the file…' : '';
    };
    update(0);
    return {
      update,
      close() { onCancel = null; release(); if (dialog.open) dialog.close(); },
    };
  }

  return { dialog, ask, progress, get open() { return dialog.open; }, close() { onCancel = null; release(); if (dialog.open) dialog.close(); } };
}

const shared = new WeakMap();
/** The one export dialog of a page (every export's settings and progress show in it). */
export function sharedExportDialog(host = document.body) {
  if (!shared.has(host)) shared.set(host, createExportDialog(host));
  return shared.get(host);
}
