// The splitter between the canvas and the timeline (issue 15.17): drag it (mouse, pen or touch)
// to give the timeline, or the graph editor in it, more or less height; with the keyboard it is
// a window splitter as WAI-ARIA describes one (role="separator", focusable, aria-valuenow the
// timeline's height in pixels): ArrowUp / ArrowDown move it by 16 px (Shift: 64), PageUp /
// PageDown by 64, Home / End to the smallest and largest height; Esc during a drag puts it back.
// The key rows and the graph keep a height each (the graph starts taller, graph.css), as Blender
// keeps an area's size per editor, kept in this browser with the view ('spline-studio:timeline-
// height') and restored on reload. The canvas always keeps MIN_CANVAS px; the timeline at least
// its header and a row.
import { lifetime } from '../lifetime.js';
export const SPLIT_KEY = 'spline-studio:timeline-height';
const MIN_CANVAS = 120, STEP = 16, BIG_STEP = 64;
const VARS = { lanes: '--timeline-user-h', graph: '--graph-user-h' };

export function mountSplitter({ el, timeline, storage = null }) {
  const life = lifetime(), listen = life.listen;
  const body = document.body;
  const heights = read(storage);
  const which = () => (timeline.classList.contains('graph-on') ? 'graph' : 'lanes');
  const header = () => timeline.querySelector('.tl-header')?.offsetHeight ?? 38;
  const limits = () => {
    const min = Math.ceil(header() + 60); // the header, the ruler and a row or two
    const toolbar = document.querySelector('.toolbar')?.offsetHeight ?? 46;
    return { min, max: Math.max(min, Math.floor(innerHeight - toolbar - el.offsetHeight - MIN_CANVAS)) };
  };

  function apply(h, { save = false } = {}) {
    const { min, max } = limits(), v = Math.round(Math.max(min, Math.min(max, h)));
    body.style.setProperty(VARS[which()], `${v}px`);
    heights[which()] = v;
    if (save) write(storage, heights);
    sync();
  }
  function sync() {
    const { min, max } = limits(), now = Math.round(timeline.offsetHeight);
    el.setAttribute('aria-valuemin', String(min));
    el.setAttribute('aria-valuemax', String(max));
    el.setAttribute('aria-valuenow', String(now));
    el.setAttribute('aria-valuetext', `${which() === 'graph' ? 'Graph' : 'Timeline'} ${now} pixels high`);
  }
  for (const [k, name] of Object.entries(VARS)) if (heights[k]) body.style.setProperty(name, `${heights[k]}px`);

  // --- pointer ---------------------------------------------------------------------------------
  let drag = null;
  listen(el, 'pointerdown', (e) => {
    if (e.button !== 0) return;
    e.preventDefault();
    el.setPointerCapture(e.pointerId);
    drag = { id: e.pointerId, y: e.clientY, h: timeline.offsetHeight, had: heights[which()] ?? null };
    el.classList.add('dragging');
    el.focus({ preventScroll: true });
  });
  listen(el, 'pointermove', (e) => { if (drag && e.pointerId === drag.id) apply(drag.h - (e.clientY - drag.y)); });
  const end = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    el.classList.remove('dragging');
    write(storage, heights);
  };
  listen(el, 'pointerup', end);
  listen(el, 'pointercancel', end);
  listen(el, 'lostpointercapture', end);

  // --- keyboard --------------------------------------------------------------------------------
  listen(el, 'keydown', (e) => {
    const h = timeline.offsetHeight, { min, max } = limits();
    let to = null;
    if (e.key === 'ArrowUp') to = h + (e.shiftKey ? BIG_STEP : STEP);
    else if (e.key === 'ArrowDown') to = h - (e.shiftKey ? BIG_STEP : STEP);
    else if (e.key === 'PageUp') to = h + BIG_STEP;
    else if (e.key === 'PageDown') to = h - BIG_STEP;
    else if (e.key === 'Home') to = min;
    else if (e.key === 'End') to = max;
    else if (e.key === 'Escape' && drag) {
      e.preventDefault();
      const { had } = drag;
      try { el.releasePointerCapture(drag.id); } catch { /* gone */ }
      drag = null;
      el.classList.remove('dragging');
      if (had === null) { body.style.removeProperty(VARS[which()]); delete heights[which()]; } else apply(had);
      write(storage, heights);
      sync();
      return;
    }
    if (to === null) return;
    e.preventDefault();
    e.stopPropagation();
    apply(to, { save: true });
  });

  // The numbers follow the timeline's height whatever changes it (the graph, the window, collapse).
  if (typeof ResizeObserver === 'function') new ResizeObserver(() => sync()).observe(timeline);
  listen(window, 'resize', () => { if (heights[which()]) apply(heights[which()]); else sync(); });
  sync();
  // The lanes and the graph keep heights apart: the app calls graphToggled() when the Graph button
  // shows or hides it (the timeline's onChange).
  return { apply, sync, graphToggled: () => requestAnimationFrame(sync), dispose: life.dispose };
}

function read(storage) {
  try {
    const v = JSON.parse(storage?.getItem(SPLIT_KEY) ?? 'null');
    const ok = (n) => Number.isFinite(n) && n >= 40 && n <= 10000;
    return { ...(ok(v?.lanes) ? { lanes: v.lanes } : {}), ...(ok(v?.graph) ? { graph: v.graph } : {}) };
  } catch { return {}; }
}
function write(storage, heights) {
  try { storage?.setItem(SPLIT_KEY, JSON.stringify(heights)); } catch { /* full storage: the height lasts this session */ }
}
