// Modal dialogs, one behaviour for every dialog of the app (issue 15): a native <dialog> opened
// with showModal(), so the page behind is inert and Esc fires the dialog's 'cancel' (each dialog
// says what cancelling means), plus what the platform leaves out:
//   - Tab and Shift+Tab wrap inside the dialog. Chromium lets sequential focus leave a modal
//     dialog (to the document's body, or the browser's own UI), after which Enter does nothing;
//     WAI-ARIA's dialog pattern keeps focus inside, from the last control back to the first.
//   - On close, focus goes back to where it was when the dialog opened (the button that opened
//     it, the canvas after a shortcut), or to the canvas when that element is gone or hidden.
// openModal(dialog, { focus }) opens (focus: the element to focus first; else the dialog's
// [autofocus] or first control) and returns nothing; closing is the dialog's own close().

const TABBABLE = 'a[href], button, input, select, textarea, iframe, summary, [tabindex], [contenteditable="true"]';
const installed = new WeakSet();
const openers = new WeakMap();

const visible = (el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden';

/** The controls Tab stops at inside `root`, in order (a radio group is one stop: its checked radio). */
export function tabStops(root) {
  const all = [...root.querySelectorAll(TABBABLE)].filter((el) => !el.disabled && el.tabIndex >= 0 && !el.closest('[hidden], [inert]') && visible(el));
  const radioSeen = new Set();
  return all.filter((el) => {
    if (!(el instanceof HTMLInputElement) || el.type !== 'radio' || !el.name) return true;
    const group = all.filter((r) => r instanceof HTMLInputElement && r.type === 'radio' && r.name === el.name);
    const stop = group.find((r) => r.checked) ?? group[0];
    if (radioSeen.has(el.name) || el !== stop) return false;
    radioSeen.add(el.name);
    return true;
  });
}

const usable = (el) => !!el && el.isConnected && !el.disabled && !el.closest('[inert], [hidden]') && visible(el);

/**
 * Focus back to `el`; an item of a menu that closed gives it to the menu's button (ARIA's
 * aria-controls), anything else gone to the canvas.
 */
function returnFocus(el) {
  const menu = el?.closest?.('[role="menu"]');
  const owner = menu?.id ? document.querySelector(`[aria-controls="${menu.id}"]`) : null;
  const target = [el, owner].find(usable) ?? document.querySelector('#stage');
  target?.focus({ preventScroll: true });
}

function install(dialog) {
  if (installed.has(dialog)) return;
  installed.add(dialog);
  // Capture: before the dialog's own handlers, which keep keys from the editor's shortcuts.
  dialog.addEventListener('keydown', (e) => {
    if (e.key !== 'Tab' || e.ctrlKey || e.metaKey || e.altKey || !dialog.open) return;
    const stops = tabStops(dialog);
    if (!stops.length) { e.preventDefault(); dialog.focus(); return; }
    const at = stops.indexOf(document.activeElement);
    const first = stops[0], last = stops[stops.length - 1];
    if (e.shiftKey && at <= 0) { e.preventDefault(); last.focus(); }
    else if (!e.shiftKey && (at === -1 || at === stops.length - 1)) { e.preventDefault(); first.focus(); }
  }, true);
  dialog.addEventListener('close', () => {
    if (dialog.open) return; // opened again before this event came: focus stays in it
    const back = openers.get(dialog);
    openers.delete(dialog);
    returnFocus(back);
  });
}

/** Open `dialog` as a modal (if it is not open already) and move focus into it. */
export function openModal(dialog, { focus = null } = {}) {
  install(dialog);
  if (!dialog.open) {
    const from = document.activeElement;
    openers.set(dialog, from && from !== document.body && !dialog.contains(from) ? from : null);
    dialog.showModal();
  }
  const target = focus ?? dialog.querySelector('[autofocus]') ?? tabStops(dialog)[0] ?? dialog;
  if (target === dialog && !dialog.hasAttribute('tabindex')) dialog.tabIndex = -1;
  target.focus({ preventScroll: true });
}
