// The timeline panel: a header of controls, a ruler with the Time slider over it, one row per
// node and per open track with key diamonds, and the playhead across them. Cheap to update:
// during playback only the slider, the time readout and the playhead element move; the lanes
// canvas is redrawn on changes of the document, the selection, the keys or the view.
import { h, isTextField } from './dom.js';
import { buildHeader } from './header.js';
import { buildNames } from './names.js';
import { installKeyInput } from './keyinput.js';
import { installLaneKeys, viewShowing } from './lanekeys.js';
import { drawRuler, drawLanes, ROW_H } from './draw.js';
import { timelineRows, trackOwner } from './model.js';
import { fitView, zoomView, panView, timeToX, xToTime } from './timemap.js';
import { lastKeyTime } from './pastend.js';
import { lifetime } from '../lifetime.js';

const THUMB = 12; // px, width of the Time slider's thumb (timeline.css)

// mountTimeline returns the timeline's API, which the app hands to the graph editor
// (src/editor/graph: mountGraph(timeline, ...)), which lives in `graphHost` over the key rows:
//   { root, graphHost, graphShown(), setGraph(on), selectedTrackId(), onChange(fn) -> unsubscribe,
//     refuse(text), redraw(), dispose() }
// onChange(fn) hears { graph: on } when the Graph button toggles the graph and { track: id } when
// the selected track row changes; refuse(text) says why a field's value was not taken.
export function mountTimeline(root, { editor, animator }) {
  const life = lifetime();
  const changes = new Set();
  const tell = (what) => { for (const fn of changes) fn(what); };
  const refuse = (text) => editor.notify(text, 'error', { key: 'timeline-field' });
  const state = {
    view: { t0: 0, scale: 100, x0: 14 }, fit: true, width: 0, height: 0, dpr: 1, scrollTop: 0,
    rows: [], items: [], selected: new Set(), box: null, majorTicks: [],
    selectedTrackId: null, open: new Set(), closed: new Set(), graph: false,
  };
  const ctx = {
    editor, animator, refuse,
    graphOn: () => state.graph,
    toggleGraph: () => setGraph(!state.graph),
    selectedTrack: () => state.rows.find((r) => r.kind === 'track' && r.id === state.selectedTrackId)?.track
      ?? editor.doc.animation.tracks.find((t) => t.id === state.selectedTrackId) ?? null,
    easingTargets() {
      const by = new Map();
      const tracks = new Map(editor.doc.animation.tracks.map((t) => [t.id, t]));
      for (const r of animator.keySelection) {
        const t = tracks.get(r.trackId);
        // Any track: one that is not Bezier becomes Bezier first, as After Effects' Easy Ease does.
        if (!t || r.index >= t.keys.length - 1) continue;
        if (!by.has(t.id)) by.set(t.id, []);
        by.get(t.id).push(r.index);
      }
      return by;
    },
  };

  // --- structure ------------------------------------------------------------------------------
  const header = buildHeader(ctx);
  const names = buildNames({
    onSelectNode: (id) => selectRow({ kind: 'node', id }),
    onSelectTrack: (track) => selectRow(state.rows.find((r) => r.kind === 'track' && r.id === track.id) ?? { kind: 'track', id: track.id, track }),
    onSelectCurve: (row) => selectRow(row),
    onKeyShape: (curveId) => editor.run('shape.key', curveId),
    onToggle: (id) => toggleOpen(id),
  });
  const corner = h('div', { className: 'tl-corner', textContent: 'Nodes' });
  const slider = h('input', { type: 'range', className: 'tl-slider', min: '0', step: 'any' });
  slider.setAttribute('aria-label', 'Time');
  const rulerCanvas = h('canvas', { className: 'tl-ruler-canvas' });
  rulerCanvas.setAttribute('aria-hidden', 'true');
  const ruler = h('div', { className: 'tl-ruler' }, rulerCanvas, slider);
  const lanesCanvas = h('canvas', { className: 'tl-lanes-canvas' });
  lanesCanvas.setAttribute('aria-hidden', 'true');
  const tip = h('div', { className: 'tl-tip', hidden: true });
  const lanes = h('div', { className: 'tl-lanes', tabIndex: 0 }, lanesCanvas, tip);
  lanes.setAttribute('role', 'application');
  lanes.setAttribute('aria-label', 'Keys: Left and Right go to the previous and next key of the row, Up and Down to other rows, Alt+Left and Right move the selected keys a frame, Ctrl+Left and Right step frames; Delete, Ctrl+A, Ctrl+C, Ctrl+V; click or box-select keys, drag to move them');
  const grid = h('div', { className: 'tl-grid' }, names.el, lanes);
  const scroller = h('div', { className: 'tl-scroll' }, grid);
  const playhead = h('div', { className: 'tl-playhead' });
  playhead.setAttribute('aria-hidden', 'true');
  const empty = h('div', { className: 'tl-empty' },
    h('strong', { textContent: 'Nothing to animate yet.' }),
    h('span', { textContent: ' Select curves and press Ctrl+G (Make node) to animate them, or select a curve to key its shape.' }));
  // The graph editor's place: over the ruler and the key rows, beside the names.
  const graphHost = h('div', { className: 'tl-graph-host', hidden: true });
  const body = h('div', { className: 'tl-body' }, corner, ruler, scroller, playhead, graphHost, empty);
  root.classList.add('tl');
  root.replaceChildren(header.el, body);

  // --- layout and drawing ---------------------------------------------------------------------
  let lanesDirty = true, rulerDirty = true, frameRequested = false;
  const schedule = () => { if (!frameRequested && !life.disposed) { frameRequested = true; requestAnimationFrame(flush); } };
  const redraw = () => { lanesDirty = true; schedule(); };
  const redrawAll = () => { lanesDirty = true; rulerDirty = true; schedule(); };

  function flush() {
    frameRequested = false;
    if (rulerDirty) {
      rulerDirty = false;
      state.majorTicks = drawRuler(rulerCanvas, { ...state, fps: animator.fps, duration: animator.duration, tickEnd: lastKeyTime(editor.doc) });
      placeSlider();
    }
    if (lanesDirty) {
      lanesDirty = false;
      state.items = drawLanes(lanesCanvas, { ...state, fps: animator.fps, duration: animator.duration, selectedNodeId: editor.selectedNodeId });
    }
    placePlayhead();
  }

  function measure() {
    const w = lanes.clientWidth, hh = scroller.clientHeight;
    const dpr = window.devicePixelRatio || 1;
    if (w === state.width && hh === state.height && dpr === state.dpr) return;
    state.width = w; state.height = hh; state.dpr = dpr;
    if (state.fit) state.view = fitted();
    sizeLanes();
    redrawAll();
  }
  function sizeLanes() {
    const content = state.rows.length * ROW_H;
    grid.style.height = `${Math.max(content, state.height)}px`;
    lanesCanvas.style.height = `${state.height}px`;
  }

  // The slider spans exactly [x(0), x(duration)] of the ruler, so its thumb sits on the playhead.
  function placeSlider() {
    const x0 = timeToX(state.view, 0), x1 = timeToX(state.view, animator.duration);
    slider.style.left = `${x0 - THUMB / 2}px`;
    slider.style.width = `${Math.max(THUMB + 1, x1 - x0 + THUMB)}px`;
    slider.max = String(animator.duration);
    slider.step = String(1 / animator.fps);
  }
  let lastX = null;
  function placePlayhead() {
    const x = timeToX(state.view, animator.time);
    const value = String(animator.time);
    if (slider.value !== value) slider.value = value;
    if (x === lastX) return;
    lastX = x;
    const visible = x >= -1 && x <= state.width + 1;
    playhead.style.transform = `translateX(${x}px)`;
    playhead.hidden = !visible;
  }

  // --- model ----------------------------------------------------------------------------------
  let lastDoc = null, lastNode, lastCurve;
  function rebuild() {
    const doc = editor.doc, sel = editor.selectedNodeId, curve = editor.selection.curveId ?? null;
    if (doc === lastDoc && sel === lastNode && curve === lastCurve) return;
    lastDoc = doc; lastNode = sel; lastCurve = curve;
    const open = new Set(state.open);
    if (sel && !state.closed.has(sel)) open.add(sel);
    state.rows = timelineRows(doc, open, curve);
    // The selected track goes when it does, or when another node is selected (on the canvas, in the Nodes panel).
    if (state.selectedTrackId) {
      const t = doc.animation.tracks.find((q) => q.id === state.selectedTrackId);
      if (!t || (t.channel === 'shape' ? t.curve !== curve && trackOwner(doc, t) !== sel : t.node !== sel)) state.selectedTrackId = null;
    }
    const none = !state.rows.length;
    empty.hidden = !none;
    body.classList.toggle('is-empty', none);
    names.render(state.rows, { selectedNodeId: sel, selectedTrackId: state.selectedTrackId });
    sizeLanes();
    redraw();
  }
  let trackSent = null;
  const forceRebuild = () => {
    lastDoc = null; rebuild(); header.sync({ track: true });
    if (state.selectedTrackId !== trackSent) { trackSent = state.selectedTrackId; tell({ track: trackSent }); }
  };

  function setGraph(on) {
    state.graph = !!on;
    graphHost.hidden = !state.graph;
    // The graph covers the ruler and the key lanes: out of the Tab order while it does.
    ruler.inert = state.graph;
    lanes.inert = state.graph;
    root.classList.toggle('graph-on', state.graph);
    header.sync({ graph: true });
    tell({ graph: state.graph });
  }

  function toggleOpen(id) {
    const isOpen = state.rows.find((r) => r.kind === 'node' && r.id === id)?.open;
    if (isOpen) { state.open.delete(id); state.closed.add(id); } else { state.open.add(id); state.closed.delete(id); }
    forceRebuild();
  }

  /** Select a row's node (and its track for a track row); keys are deselected unless keepKeys. */
  function selectRow(row, { keepKeys = false } = {}) {
    const nodeId = row.kind === 'node' ? row.id : row.node ? row.node.id : row.track ? trackOwner(editor.doc, row.track) : null;
    const trackId = row.kind === 'track' ? row.id : null;
    if (!keepKeys && trackId !== state.selectedTrackId) animator.selectKeys([]);
    state.selectedTrackId = trackId;
    // A curve's row (its shape) selects the curve, so the canvas and the inspector show it.
    const curveId = row.curve?.id ?? (row.track?.channel === 'shape' ? row.track.curve : null);
    if (curveId && editor.selection.curveId !== curveId) editor.select(curveId);
    editor.selectNode(nodeId);
    forceRebuild();
  }

  // --- input ----------------------------------------------------------------------------------
  const keys = installKeyInput(lanes, {
    editor, animator, state, redraw, selectRow,
    rowAt: (y) => state.rows[Math.floor(y / ROW_H)] ?? null,
    zoom(factor, x) { state.fit = false; state.view = zoomView(state.view, factor, x, limits()); redrawAll(); },
    pan(dx) { state.fit = false; state.view = panView(state.view, dx, limits()); redrawAll(); },
    tip(text, x, y) {
      tip.hidden = !text;
      if (text) { tip.textContent = text; tip.style.transform = `translate(${Math.round(x + 12)}px, ${Math.round(Math.max(0, y - 26))}px)`; }
    },
  });
  // The lanes reach past the end as far as the last key (issue 15.11): zoom and pan keep to that.
  const extent = () => Math.max(animator.duration, lastKeyTime(editor.doc));
  const limits = () => ({ duration: extent(), fps: animator.fps, width: state.width });
  const laneKeys = installLaneKeys({
    editor, animator, state, selectRow,
    revealRow(i) {
      const top = i * ROW_H, bottom = top + ROW_H;
      if (top < scroller.scrollTop) scroller.scrollTop = top;
      else if (bottom > scroller.scrollTop + scroller.clientHeight) scroller.scrollTop = bottom - scroller.clientHeight;
    },
    revealTime(t) {
      const v = viewShowing(state.view, t, state.width);
      if (v !== state.view) { state.fit = false; state.view = v; redrawAll(); }
    },
  });
  function fitted() { return fitView(animator.duration, state.width, 14, { last: lastKeyTime(editor.doc) }); }

  scroller.addEventListener('scroll', () => { state.scrollTop = scroller.scrollTop; redraw(); }, { passive: true });
  slider.addEventListener('input', () => animator.scrub(Number(slider.value)));
  // The ruler outside the slider (before 0, after the end) scrubs too.
  ruler.addEventListener('pointerdown', (e) => {
    if (e.target === slider || e.button !== 0) return;
    const r = ruler.getBoundingClientRect();
    animator.scrub(xToTime(state.view, e.clientX - r.left));
  });
  // The wheel over the ruler zooms time (over the rows: Ctrl+wheel zooms, Shift+wheel pans).
  ruler.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = ruler.getBoundingClientRect();
    state.fit = false;
    state.view = zoomView(state.view, Math.exp(-e.deltaY * 0.0025), e.clientX - r.left, limits());
    redrawAll();
  }, { passive: false });
  ruler.addEventListener('dblclick', () => { state.fit = true; state.view = fitted(); redrawAll(); });
  slider.title = 'Time: click or drag to move the playhead (Left / Right: a frame). Wheel here zooms, double-click fits';

  // Keys with the timeline focused. Text fields keep theirs; buttons keep Enter and Space; the
  // rest of the app's shortcuts (Space to play, Ctrl+Z) pass through.
  life.listen(root, 'keydown', (e) => {
    const t = e.target;
    if (isTextField(t)) { e.stopPropagation(); return; }
    const mod = e.ctrlKey || e.metaKey;
    if (t.tagName === 'SELECT' && !mod) { e.stopPropagation(); return; }
    if ((e.key === 'Enter' || e.key === ' ') && t.closest('button')) { e.stopPropagation(); return; }
    const k = e.key, code = e.code;
    // The key lanes' own keys: arrows between keys and rows, Alt+arrows move keys (lanekeys.js).
    if (t === lanes && laneKeys.keydown(e)) { e.preventDefault(); e.stopPropagation(); return; }
    let done = true;
    if (k === 'ArrowLeft' && !mod) animator.stepFrames(e.shiftKey ? -10 : -1);
    else if (k === 'ArrowRight' && !mod) animator.stepFrames(e.shiftKey ? 10 : 1);
    else if (k === 'Home') animator.home();
    else if (k === 'End') animator.end();
    else if ((k === 'Delete' || k === 'Backspace') && !mod) animator.deleteKeys();
    else if (mod && !e.shiftKey && (k === 'c' || k === 'C' || code === 'KeyC')) animator.copyKeys();
    else if (mod && !e.shiftKey && (k === 'v' || k === 'V' || code === 'KeyV')) animator.pasteKeys();
    // Ctrl+A anywhere in the timeline selects keys, never the canvas's curves (issue 15.12): the
    // focused row's (a row of the names column, or the selected row), again: every key.
    else if (mod && !e.shiftKey && (k === 'a' || k === 'A' || code === 'KeyA')) laneKeys.selectAll(names.rowOf(t) ?? undefined);
    else if (k === 'Escape' && keys.cancel()) { /* cancelled a drag or a box */ }
    else done = false;
    if (done) { e.preventDefault(); e.stopPropagation(); }
  });

  // --- events ---------------------------------------------------------------------------------
  life.add(editor.on((what) => {
    if (what.doc || what.selection) {
      const durationChanged = lastDoc && editor.doc.animation.duration !== lastDoc.animation.duration;
      rebuild();
      if (durationChanged || what.doc) {
        if (state.fit) state.view = fitted();
        rulerDirty = true;
      }
      header.sync({ doc: !!what.doc, selection: !!what.selection });
      schedule();
    }
  }));
  life.add(animator.on((what) => {
    if (what.keys) {
      state.selected = new Set(animator.keySelection.map((r) => `${r.trackId}#${r.index}`));
      redraw();
    }
    header.sync(what);
    if (what.time) schedule();
  }));

  const resizes = new ResizeObserver(() => measure());
  resizes.observe(body);
  life.add(() => resizes.disconnect());
  life.listen(matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`), 'change', () => measure());
  rebuild();
  header.sync();
  measure();
  schedule();
  life.add(() => { changes.clear(); keys.dispose(); root.replaceChildren(); root.classList.remove('tl', 'graph-on'); });
  return {
    root, graphHost, setGraph, refuse, redraw: redrawAll,
    graphShown: () => state.graph,
    selectedTrackId: () => state.selectedTrackId,
    onChange(fn) { changes.add(fn); return () => changes.delete(fn); },
    dispose: life.dispose,
  };
}
