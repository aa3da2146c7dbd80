// Layout of small windows: the Curves and Inspector panels become drawers over the canvas (opened
// from the toolbar, closed with Esc, their close button or the toggle again), and the timeline can
// collapse to its header. Only one drawer is open at a time on a phone-sized screen. The splitter
// above the timeline sets its height (splitter.js).
import { mountSplitter } from './splitter.js';
import { lifetime } from '../lifetime.js';

const DRAWERS = '(max-width: 900px)';
const SMALL = '(max-width: 900px), (max-height: 640px)';

export function mountLayout({ workspace, timeline, stage, storage = null }) {
  const toggles = [...document.querySelectorAll('[data-drawer]')];
  const timelineToggle = document.querySelector('[data-timeline-toggle]');
  const panelOf = (side) => workspace.querySelector(`.panel.${side}`);
  const drawers = matchMedia(DRAWERS);
  const life = lifetime();

  function open(side, on) {
    const panel = panelOf(side);
    if (!panel) return;
    if (on && window.innerWidth <= 600) for (const other of ['left', 'right']) if (other !== side) open(other, false);
    workspace.classList.toggle(`show-${side}`, on);
    for (const b of toggles) if (b.dataset.drawer === side) b.setAttribute('aria-expanded', String(on));
    if (!on && panel.contains(document.activeElement)) {
      toggles.find((b) => b.dataset.drawer === side)?.focus({ preventScroll: true });
    }
  }
  const isOpen = (side) => workspace.classList.contains(`show-${side}`);
  for (const b of toggles) life.listen(b, 'click', () => open(b.dataset.drawer, !isOpen(b.dataset.drawer)));
  for (const b of workspace.querySelectorAll('[data-drawer-close]')) {
    life.listen(b, 'click', () => open(b.closest('.panel').classList.contains('left') ? 'left' : 'right', false));
  }
  // Esc in an open drawer closes it (a field's own Esc, e.g. cancelling a rename, comes first).
  life.listen(workspace, 'keydown', (e) => {
    if (e.key !== 'Escape' || !drawers.matches || e.defaultPrevented) return;
    const panel = e.target.closest?.('.panel');
    if (!panel) return;
    e.preventDefault();
    e.stopPropagation();
    open(panel.classList.contains('left') ? 'left' : 'right', false);
  });
  // On a phone the drawer covers most of the canvas: a press on what is left of it closes it.
  life.listen(stage, 'pointerdown', () => {
    if (window.innerWidth > 600) return;
    for (const side of ['left', 'right']) if (isOpen(side)) open(side, false);
  }, true);
  // Back to the wide layout: panels are columns again, nothing to close.
  life.listen(drawers, 'change', () => { if (!drawers.matches) for (const side of ['left', 'right']) open(side, false); });

  // The timeline: collapsed to its header by default in small windows, as the user left it otherwise.
  const KEY = 'spline-studio:timeline';
  let saved = null;
  try { saved = storage?.getItem(KEY) ?? null; } catch { /* no storage */ }
  function collapse(on, remember = false) {
    document.body.classList.toggle('timeline-collapsed', on);
    timelineToggle?.setAttribute('aria-expanded', String(!on));
    if (remember) try { storage?.setItem(KEY, on ? 'collapsed' : 'open'); } catch { /* full storage */ }
  }
  collapse(saved ? saved === 'collapsed' : matchMedia(SMALL).matches);
  if (timelineToggle) life.listen(timelineToggle, 'click', () => collapse(!document.body.classList.contains('timeline-collapsed'), true));
  // The toasts sit above the timeline whatever its height.
  if (typeof ResizeObserver === 'function') {
    const resizes = new ResizeObserver(() => document.body.style.setProperty('--timeline-now', `${timeline.offsetHeight}px`));
    resizes.observe(timeline);
    life.add(() => resizes.disconnect());
  }
  // The splitter above the timeline: its height (and the graph's), kept with the view.
  const splitEl = document.querySelector('#timeline-splitter');
  const splitter = splitEl ? mountSplitter({ el: splitEl, timeline, storage }) : null;
  if (splitter) life.add(splitter.dispose);
  return { open, isOpen, collapse, splitter, dispose: life.dispose };
}
