// The export dialog: a modal <dialog> of its own (class "export-dialog"), first with the settings
// (size as a multiple of the scene; frame rate and frame count from the document), then with the
// progress (role="progressbar" and aria-valuenow, "Frame i of n", the time left) and a Cancel
// button that stops the export at once. Esc is Cancel in both steps. Keys pressed in the dialog
// stay in it, so the editor's shortcuts (Ctrl+Z, Space, Delete) do not run behind a modal; Tab stays
// in it and focus returns where it was on close (modal.js).
// All text goes in through textContent.

import { openModal } from '../panels/modal.js';

const el = (tag, props = {}, ...kids) => {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...kids);
  return e;
};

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
  // Esc: the dialog's own cancel event; it closes the dialog and cancels what is shown.
  dialog.addEventListener('cancel', (e) => { e.preventDefault(); onCancel?.(); });

  const title = (text) => el('h2', { id: 'export-dialog-title', textContent: text });

  /**
   * The settings step. options: { title, scales: [{ scale, width, height }], scale, rows: [[label,
   * text]], notes: [{ text, level }], action } -> Promise<{ scale } | null> (null: cancelled).
   */
  function ask({ title: heading, scales, scale, rows = [], notes = [], action = 'Export' }) {
    return new Promise((resolve) => {
      const done = (value) => { onCancel = null; if (!value) dialog.close(); resolve(value); };
      const sizes = el('fieldset', { className: 'sizes' }, el('legend', { textContent: 'Size' }));
      for (const s of scales) {
        const input = el('input', { type: 'radio', name: 'export-scale', value: String(s.scale), checked: s.scale === scale });
        sizes.append(el('label', {}, input, el('span', { className: 'scale', textContent: `${s.scale}×` }), el('span', { className: 'px', textContent: `${s.width} × ${s.height}` })));
      }
      const facts = el('dl', { className: 'facts' });
      for (const [k, v] of rows) facts.append(el('dt', { textContent: k }), el('dd', { textContent: v }));
      const cancel = el('button', { type: 'button', textContent: 'Cancel' });
      const go = el('button', { type: 'submit', className: 'primary', textContent: action });
      const form = el('form', { method: 'dialog' }, sizes, facts,
        ...notes.map((n) => el('p', { className: `note ${n.level ?? 'info'}`, textContent: n.text })),
        el('div', { className: 'buttons' }, cancel, go));
      form.addEventListener('submit', (e) => {
        e.preventDefault();
        const picked = form.querySelector('input[name="export-scale"]:checked');
        done({ scale: picked ? Number(picked.value) : scale });
      });
      cancel.addEventListener('click', () => done(null));
      onCancel = () => done(null);
      dialog.replaceChildren(title(heading), form);
      openModal(dialog, { focus: go });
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
    dialog.replaceChildren(title(heading), bar, el('p', { className: 'progress-text' }, counter, left), el('div', { className: 'buttons' }, stop));
    openModal(dialog, { focus: stop });
    const update = (done, elapsed = 0) => {
      if (cancelled) return;
      bar.setAttribute('aria-valuenow', String(done));
      bar.setAttribute('aria-valuetext', `${unit} ${done} of ${count}`);
      fill.style.width = `${count ? (100 * done) / count : 0}%`;
      counter.textContent = `${unit} ${done} of ${count}`;
      // The estimate waits for a few frames: the first ones pay for warming up.
      left.textContent = done >= 3 && done < count ? timeLeft((elapsed / done) * (count - done)) : done >= count ? 'Writing the file…' : '';
    };
    update(0);
    return {
      update,
      close() { onCancel = null; if (dialog.open) dialog.close(); },
    };
  }

  return { dialog, ask, progress, get open() { return dialog.open; }, close() { onCancel = null; if (dialog.open) dialog.close(); } };
}
