// Overflow of a bar of controls (the main toolbar, the timeline's header, the graph's toolbar):
// what does not fit in `maxRows` rows moves, in a given order, into a "More" popup at the end of
// the bar, as Google Docs' and Figma's toolbars do; the controls themselves move (their
// handlers, state and accessible names go with them) and come back when the window widens.
// The More button (aria-haspopup, aria-expanded, aria-controls) opens the popup: Enter, Space or
// ArrowDown open it on its first control; in it ArrowDown / ArrowUp move between buttons (a
// select or a field keeps its own arrows), Home / End jump, Esc closes it back to the button, Tab
// leaving it or a press outside closes it; choosing something (a button, a new value) closes it,
// except a button that opens a popup of its own (the Export animation menu).
// In the popup each control shows its accessible name as its text (an icon button reads "Grid",
// "JSON" reads "Export JSON"); a select or a field gets its name as a caption beside it.
// A group left without controls (all moved) is hidden with them.
//   mountOverflow(bar, { order: () => [elements, first to move first], maxRows, label, panelLabel })
//   -> { layout(), open(on), button, panel }
import { lifetime } from '../lifetime.js';

const CONTROL = 'button, select, input, textarea, .menu';
const FOCUSABLE = 'button:not([disabled]):not([hidden]), select:not([disabled]), input:not([disabled])';

let count = 0;

export function mountOverflow(bar, { order, maxRows = 1, label = 'More', panelLabel = label, groupSelector = '.group, .tl-group' } = {}) {
  const life = lifetime(), listen = life.listen;
  const id = `overflow-${++count}`;
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'more-button';
  button.setAttribute('aria-label', label);
  button.setAttribute('aria-haspopup', 'true');
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', id);
  button.title = `${label}: the controls that do not fit`;
  button.innerHTML = '<svg class="ico" viewBox="0 0 20 20" aria-hidden="true" focusable="false"><circle cx="4.5" cy="10" r="1.6" fill="currentColor"/><circle cx="10" cy="10" r="1.6" fill="currentColor"/><circle cx="15.5" cy="10" r="1.6" fill="currentColor"/></svg>';
  button.hidden = true;
  const panel = document.createElement('div');
  panel.id = id;
  panel.className = 'more-panel';
  panel.setAttribute('role', 'toolbar');
  panel.setAttribute('aria-orientation', 'vertical');
  panel.setAttribute('aria-label', panelLabel);
  panel.hidden = true;
  bar.append(button, panel);

  const moved = []; // [{ el, parent, next, item }] in the order they moved
  const domIndex = new Map(); // element -> its place among the managed elements, in document order

  // --- layout -----------------------------------------------------------------------------------
  function rows() {
    const tops = [];
    for (const el of bar.children) {
      if (el === panel || el.hidden) continue;
      const r = el.getBoundingClientRect();
      if (!r.width || !r.height) continue; // not shown, or a spacer
      const mid = r.top + r.height / 2;
      if (!tops.some((t) => Math.abs(t - mid) < 10)) tops.push(mid);
    }
    return tops.length;
  }
  const fits = () => (maxRows === 1 ? bar.scrollWidth <= bar.clientWidth + 1 : rows() <= maxRows && bar.scrollWidth <= bar.clientWidth + 1);

  function syncGroups() {
    for (const g of bar.querySelectorAll(`:scope > :is(${groupSelector})`)) {
      const has = [...g.querySelectorAll(CONTROL)].some((c) => !c.closest('.more-panel'));
      if (g.dataset.overflowHidden === 'true' && has) { g.hidden = false; delete g.dataset.overflowHidden; }
      else if (!has && !g.hidden) { g.hidden = true; g.dataset.overflowHidden = 'true'; }
    }
  }

  function moveOut(el) {
    const item = document.createElement('div');
    item.className = 'more-item';
    const name = el.getAttribute?.('aria-label') || el.querySelector?.('[aria-label]')?.getAttribute('aria-label') || el.textContent.trim();
    if (el.matches('button')) el.dataset.moreLabel = name;
    else if (el.matches('.menu')) el.querySelector('.menu-button')?.setAttribute('data-more-label', el.querySelector('.menu-button').getAttribute('aria-label') ?? name);
    else if (el.matches('select, input')) {
      const cap = document.createElement('span');
      cap.className = 'more-caption';
      cap.setAttribute('aria-hidden', 'true');
      cap.textContent = name;
      item.append(cap);
    }
    moved.push({ el, parent: el.parentNode, next: el.nextSibling, item });
    item.append(el);
    // In document order in the popup, whatever the order they moved in.
    const at = domIndex.get(el);
    const after = [...panel.children].find((c) => domIndex.get(c.lastElementChild) > at);
    panel.insertBefore(item, after ?? null);
  }

  function restoreAll() {
    while (moved.length) {
      const { el, parent, next, item } = moved.pop();
      parent.insertBefore(el, next && next.parentNode === parent ? next : null);
      delete el.dataset.moreLabel;
      el.querySelector?.('.menu-button')?.removeAttribute('data-more-label');
      item.remove();
    }
  }

  let busy = false, lastWidth = -1;
  function layout() {
    if (busy) return;
    busy = true;
    const wasOpen = !panel.hidden, focus = panel.contains(document.activeElement) ? document.activeElement : null;
    try {
      const list = order().filter((el) => el && bar.contains(el));
      const all = [...list].sort((a, b) => (a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
      all.forEach((el, i) => domIndex.set(el, i));
      restoreAll();
      button.hidden = true;
      syncGroups();
      if (!fits()) {
        button.hidden = false;
        for (const el of list) {
          if (!el.getClientRects().length) continue; // not shown at this size anyway
          moveOut(el);
          syncGroups();
          if (fits()) break;
        }
      }
      lastWidth = bar.clientWidth;
      if (!moved.length) { button.hidden = true; open(false); } else if (wasOpen) place();
      if (focus && !bar.contains(focus)) button.focus();
    } finally { busy = false; }
  }

  // --- the popup --------------------------------------------------------------------------------
  function place() {
    const r = button.getBoundingClientRect();
    panel.style.top = `${Math.round(r.bottom + 4)}px`;
    const w = panel.offsetWidth;
    panel.style.left = `${Math.round(Math.max(4, Math.min(r.right - w, innerWidth - w - 4)))}px`;
    // Room below, else above the bar (a bar at the bottom of the window).
    const h = panel.offsetHeight;
    if (r.bottom + 4 + h > innerHeight - 4 && r.top - 4 - h >= 4) panel.style.top = `${Math.round(r.top - 4 - h)}px`;
    panel.style.maxHeight = `${Math.max(120, innerHeight - 8)}px`;
  }
  const focusables = () => [...panel.querySelectorAll(FOCUSABLE)].filter((el) => el.getClientRects().length);
  function open(on, { focusFirst = false, focusButton = false } = {}) {
    if (on === !panel.hidden) { if (on && focusFirst) focusables()[0]?.focus(); return; }
    panel.hidden = !on;
    button.setAttribute('aria-expanded', String(on));
    if (on) { place(); if (focusFirst) focusables()[0]?.focus(); }
    else if (focusButton) button.focus();
  }
  listen(button, 'click', () => open(panel.hidden));
  listen(button, 'keydown', (e) => {
    if (e.key === 'ArrowDown' || e.key === 'Enter' || e.key === ' ') { e.preventDefault(); e.stopPropagation(); open(true, { focusFirst: true }); }
  });
  listen(panel, 'keydown', (e) => {
    if (e.key === 'Escape' && !e.defaultPrevented) { e.preventDefault(); e.stopPropagation(); open(false, { focusButton: true }); return; }
    // Up / Down move between the items, a closed select's too (arrowing through the menu must not
    // pick the next example); Space or Alt+Down opens a select's list. A field or a nested menu
    // keeps its keys.
    const isSelect = e.target instanceof HTMLSelectElement;
    if (!(e.target instanceof HTMLButtonElement || isSelect) || e.target.closest('[role="menu"]')) return;
    if (isSelect && (e.altKey || e.key === 'Home' || e.key === 'End')) return;
    const all = focusables(), i = all.indexOf(e.target);
    const go = (k) => { e.preventDefault(); e.stopPropagation(); all[(k + all.length) % all.length]?.focus(); };
    if (e.key === 'ArrowDown') go(i + 1);
    else if (e.key === 'ArrowUp') go(i - 1);
    else if (e.key === 'Home') go(0);
    else if (e.key === 'End') go(all.length - 1);
  });
  // Choosing closes the popup; a button with a popup of its own keeps it open for that popup.
  listen(panel, 'click', (e) => {
    const b = e.target.closest('button');
    if (!b || b.disabled || b.matches('[aria-haspopup]')) return;
    // A menu item's action takes the focus where it goes (a dialog); a button's gives it back here.
    open(false, { focusButton: !b.matches('[role="menuitem"]') });
  });
  // A new choice in a select closes it too; the focus comes back to More unless the choice sent it
  // elsewhere (an example opened gives the keys to the canvas).
  listen(panel, 'change', (e) => { if (e.target.matches('select')) open(false, { focusButton: panel.contains(document.activeElement) }); });
  listen(panel, 'focusout', (e) => {
    const to = e.relatedTarget;
    if (!panel.hidden && to && !panel.contains(to) && to !== button && !to.closest?.('.menu-list')) open(false);
  });
  listen(document, 'pointerdown', (e) => {
    if (!panel.hidden && !panel.contains(e.target) && !button.contains(e.target) && !e.target.closest?.('.menu-list')) open(false);
  }, true);
  listen(window, 'resize', () => { if (!panel.hidden) place(); });

  if (typeof ResizeObserver === 'function') {
    // Again when the width changes, or when what the bar holds grew past its rows (a longer time).
    const resizes = new ResizeObserver(() => { if (bar.clientWidth !== lastWidth || !fits()) layout(); });
    resizes.observe(bar);
    life.add(() => resizes.disconnect());
  }
  layout();
  return { layout, open, button, panel, dispose: life.dispose };
}
