// The graph editor: a region named "Graph" in the timeline, in place of the key rows, toggled by
// the timeline header's "Graph" button. It plots the value over time of the selected tracks (the
// selected track row, else every track of the selected node), each in its channel's colour, and
// edits them with the curve editor's own code: a second Editor (editor.js here) on the app's Store
// whose document view (project.js) shows the tracks as curves over (time, value). So keys,
// Bezier handles, Hermite slopes (as rates), continuity, box select, Shift-click, drag
// transactions (Esc cancels, Alt breaks a joint), undo and frame snapping are the editor's.
//
// View, as in Blender's graph editor:
//   wheel                 zoom time about the pointer (over the value ruler: zoom values)
//   Shift + wheel         zoom values about the pointer
//   Ctrl/Cmd + wheel      zoom both axes (a trackpad pinch)
//   Alt + wheel           pan values; a horizontal wheel or trackpad swipe pans time
//   middle drag           pan (in the speed view, a plain drag too)
//   Ctrl + middle drag    zoom each axis by the drag (right: time in, up: values in)
//   Frame all, Frame selected (buttons; Home and F with the graph focused)
// Keys with the graph focused: Delete removes the selected keys; arrows nudge them (Left and
// Right a frame, Up and Down a tenth of the value grid; Shift: ten times), or without selected
// keys step the playhead; Ctrl+A selects every key of the curve; Esc cancels a drag; Ctrl+Z undo.
// Clicking or dragging the time ruler moves the playhead.
// "Speed" shows instead how fast the selected node moves, |d position / d time| in units per
// second (After Effects' speed graph), read-only. "Snap" puts dragged keys on whole frames.
// Issue 15, defect 10: "Normalize" shows each curve scaled into -1..1 (Blender's Normalize,
// normalize.js; edits keep real values), the channel list at the side shows, hides and solos
// each track (channels.js), the visible curves are framed when which ones are shown changes, and
// a drag held past the plot's edge pans the view so the dragged key or handle stays in it
// (autopan.js).
// Issue 16, section 3: "Velocity and acceleration" adds two strips under the value plot, each shown
// track's first and second derivative in time on axes of their own (derivative-plots.js), the
// jumps at keys marked and named on hover, and each key's class in time measured next to the
// continuity chosen (the strips' labels, the hover label, and beside Key continuity).
import { h } from '../timeline/dom.js';
import { lifetime } from '../lifetime.js';
import { tracksOfNode, CHANNEL_LABELS } from '../timeline/model.js';
import { moveKeys, setContinuityOf, setKeyPosition, updateCurve } from '../../doc/commands.js';
import { setTrackType, trackById } from '../../doc/tracks.js';
import { TRACK_CONTINUITY } from '../../doc/scene.js';
import { continuityShort, trackKind, TRACK_TYPE_OPTIONS } from '../../splines/kinds.js';
import { screenToWorld, worldToScreen } from '../camera.js';
import { conversionMessage } from './conversion.js';
import { GraphEditor, MARGINS } from './editor.js';
import { createDocView, projectTracks, putTracks, CHANNEL_COLORS, SPEED_COLOR, trackOfCurve, normOfCurve } from './project.js';
import { normalization } from './normalize.js';
import { createChannelList } from './channels.js';
import { createAutoPan } from './autopan.js';
import { drawBase, drawOver, valueStep } from './draw.js';
import { hasMotion, speedSamples } from './speed.js';
import { digitsFor } from '../numbers.js';
import { mountOverflow } from '../panels/overflow.js';
import { drawDerivatives, keyLabel, keyReport, markAt } from './derivative-plots.js';

const CONTINUITY_NAMES = { C0: 'Corner', G1: 'Aligned', C1: 'Matching derivatives', C2: 'Smooth (C2)' };
const UNITS = { rotate: 'deg', 'scale.x': '×', 'scale.y': '×', opacity: 'alpha', path: 'of path', 'translate.x': 'units', 'translate.y': 'units' };

const graphs = new WeakMap();
/** The graph mounted in a timeline's root element: { editor, state, region, frameAll(), ... } (for tests and scripts). */
export const graphOf = (root) => graphs.get(root) ?? null;

function button(label, text, title, pressed = null) {
  const b = h('button', { type: 'button', className: 'ui-btn gr-btn', textContent: text, title });
  b.setAttribute('aria-label', label);
  if (pressed !== null) b.setAttribute('aria-pressed', String(pressed));
  return b;
}

function selectEl(label, title) {
  const s = h('select', { className: 'tl-select gr-select', title });
  s.setAttribute('aria-label', label);
  return s;
}

/** A number field: Enter or blur commits, Esc restores. onCommit(v) returns an error or null, which refuse(text) says. */
function numberField(label, caption, unit, title, refuse) {
  const input = h('input', { type: 'text', className: 'tl-num gr-num', inputMode: 'decimal', spellcheck: false, autocomplete: 'off', title });
  input.setAttribute('aria-label', label);
  const el = h('label', { className: 'tl-field gr-field', title }, h('span', { className: 'gr-caption', textContent: caption }), input);
  if (unit) el.append(h('span', { className: 'unit', textContent: unit }));
  const f = { el, input, read: () => '', onCommit: () => null };
  f.show = () => { if (document.activeElement !== input) input.value = f.read(); };
  const commit = () => {
    if (input.disabled || input.value.trim() === f.read()) return;
    const v = Number(input.value.trim().replace(',', '.'));
    const error = input.value.trim() === '' || !Number.isFinite(v) ? `${label}: "${input.value.trim().slice(0, 20)}" is not a number` : f.onCommit(v);
    if (error) refuse(error);
    input.value = f.read();
  };
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') { e.preventDefault(); commit(); }
    else if (e.key === 'Escape') { e.preventDefault(); input.value = f.read(); input.blur(); }
  });
  input.addEventListener('blur', commit);
  return f;
}

const fmt = (v, digits) => { const r = Number(v.toFixed(digits)); return String(r === 0 ? 0 : r); };

/**
 * The graph editor in a mounted timeline: `timeline` is mountTimeline's API (its graphHost,
 * graphShown(), selectedTrackId(), onChange(fn), refuse(text)). Returns the graph's API with dispose().
 */
export function mountGraph(timeline, { editor, animator }) {
  if (!timeline?.graphHost) throw new TypeError('mountGraph needs the timeline it lives in (mountTimeline\'s result)');
  const tl = timeline, life = lifetime();
  const state = {
    on: false, speed: false, snap: true, nodeId: null, trackId: null, width: 0, height: 0, dpr: 1, framed: false, valueCamera: null, speedCache: null,
    derivs: false, dwidth: 0, dheight: 0, plots: null, // the derivative strips: shown, their size, what was drawn (for the hover)
    normalize: false, hidden: new Set(), solo: new Set(), norms: new Map(), // track ids hidden / soloed; the normalizations shown
  };

  /** The ids of the tracks the graph can show: the selected track row, else the selected node's tracks. */
  function channelIds(doc) {
    if (state.speed) return [];
    const t = state.trackId ? trackById(doc, state.trackId) : null;
    if (t) return [t.id];
    return state.nodeId ? tracksOfNode(doc, state.nodeId).map((x) => x.id) : [];
  }
  /** Of those, the ones drawn: the soloed ones if any is, else the ones not hidden. */
  function shownIds(doc) {
    const ids = channelIds(doc);
    const soloed = ids.filter((id) => state.solo.has(id));
    return soloed.length ? soloed : ids.filter((id) => !state.hidden.has(id));
  }
  // A curve keeps its normalization through a drag (Blender keeps the factor while transforming),
  // else the track's own range is measured again.
  function normOf(track) {
    if (!state.normalize) return null;
    if (editor.inTransaction && state.norms.has(track.id)) return state.norms.get(track.id);
    const n = normalization(track);
    state.norms.set(track.id, n);
    return n;
  }
  const docView = createDocView({ ids: shownIds, options: () => ({ snap: state.snap }), label: (t) => CHANNEL_LABELS[t.channel] ?? t.channel, norm: normOf });
  const ged = new GraphEditor({ store: editor.store, docView, validate: editor.validateAnimation, host: editor });
  const fps = () => editor.doc.animation.fps;

  // --- structure ------------------------------------------------------------------------------
  const frameAll = button('Frame all', 'Frame all', 'Fit every shown curve (Home)');
  const frameSel = button('Frame selected', 'Frame selected', 'Fit the selected keys, or the selected curve (F)');
  const speedBtn = button('Speed', 'Speed', 'Speed graph: how fast the selected node moves, in units per second', false);
  const snapBtn = button('Snap to frames', 'Snap', 'Dragged keys land on whole frames', true);
  const derivBtn = button('Velocity and acceleration', 'Velocity & acceleration', 'Velocity and acceleration: each shown track\'s first and second derivative in time, under its curve, with the jumps at keys', false);
  const normBtn = button('Normalize', 'Normalize', 'Normalize: each curve scaled to -1..1, so channels of different units read side by side (as Blender); edits keep the real values', false);
  const interp = selectEl('Interpolation', 'Interpolation of the selected curve’s track');
  interp.append(h('option', { value: '', textContent: 'Interpolation', disabled: true }));
  for (const [value, text] of TRACK_TYPE_OPTIONS) interp.append(h('option', { value, textContent: text }));
  const cont = selectEl('Key continuity', 'What the two sides of the selected keys share');
  const timeField = numberField('Key time', 'Time', 's', 'Time of the selected key, in seconds (select one key)', tl.refuse);
  const valueField = numberField('Key value', 'Value', '', 'Value of the selected key (select one key)', tl.refuse);
  // The selected key's class in time, measured from its one-sided derivatives, beside the chosen one.
  const measured = h('span', { className: 'gr-measured', hidden: true });
  const sep = () => h('span', { className: 'gr-sep' });
  const bar = h('div', { className: 'gr-bar' },
    frameAll, frameSel, sep(), normBtn, speedBtn, derivBtn, snapBtn, sep(), interp, cont, measured, sep(), timeField.el, valueField.el);
  const base = h('canvas', { className: 'gr-base' });
  base.setAttribute('aria-hidden', 'true');
  const over = h('canvas', { className: 'gr-over' });
  over.setAttribute('aria-hidden', 'true');
  const channels = createChannelList({
    onSelect: (id) => { ged.select(id, []); plot.focus({ preventScroll: true }); },
    onShown: (id) => setChannels(() => {
      // Showing a channel while others are soloed adds it to the solo (it would stay hidden otherwise).
      if (state.solo.size && channelIds(editor.doc).some((x) => state.solo.has(x))) { if (state.solo.has(id)) state.solo.delete(id); else state.solo.add(id); }
      else if (state.hidden.has(id)) state.hidden.delete(id); else state.hidden.add(id);
    }),
    onSolo: (id) => setChannels(() => { if (state.solo.has(id)) state.solo.delete(id); else state.solo.add(id); }),
  });
  const empty = h('div', { className: 'gr-empty', hidden: true });
  const plot = h('div', { className: 'gr-plot', tabIndex: 0 }, base, over, empty);
  plot.setAttribute('role', 'application');
  plot.setAttribute('aria-label', 'Graph curves: drag keys and handles, box-select; wheel zooms time, Shift+wheel zooms values, middle-drag pans; Delete, arrows, Ctrl+Z');
  // One row in any width: what does not fit goes into its More menu, from the end (issue 15.17).
  mountOverflow(bar, { label: 'More graph controls', order: () => [...bar.children].filter((el) => !el.matches('.more-button, .more-panel')).reverse() });
  const dcanvas = h('canvas', { className: 'gr-dbase' });
  dcanvas.setAttribute('aria-hidden', 'true');
  const dplayhead = h('div', { className: 'gr-dplayhead' });
  const derivs = h('div', { className: 'gr-derivs', hidden: true }, dcanvas, dplayhead);
  derivs.setAttribute('role', 'img');
  derivs.setAttribute('aria-label', 'Velocity and acceleration of the shown tracks in time; hover a key to read its jump');
  const tip = h('div', { className: 'gr-tip', hidden: true });
  tip.setAttribute('role', 'tooltip');
  const plots = h('div', { className: 'gr-plots' }, plot, derivs, tip);
  const region = h('section', { className: 'graph' }, bar, h('div', { className: 'gr-body' }, channels.el, plots));
  region.setAttribute('role', 'region');
  region.setAttribute('aria-label', 'Graph');
  tl.graphHost.append(region);

  // --- drawing --------------------------------------------------------------------------------
  let baseDirty = true, overDirty = true, frame = 0;
  function request(baseToo = false) {
    if (baseToo) baseDirty = true;
    overDirty = true;
    if (!frame && state.on) frame = requestAnimationFrame(flush);
  }
  function speedPoints() {
    const doc = editor.doc, cam = ged.camera;
    const t0 = screenToWorld(cam, [MARGINS.left, 0])[0], t1 = screenToWorld(cam, [state.width, 0])[0];
    const n = Math.max(10, Math.min(1500, Math.ceil((state.width - MARGINS.left) / 2)));
    const c = state.speedCache;
    if (c && c.doc === doc && c.node === state.nodeId && c.t0 === t0 && c.t1 === t1 && c.n === n) return c.points;
    const points = speedSamples(doc, state.nodeId, t0, t1, n);
    state.speedCache = { doc, node: state.nodeId, t0, t1, n, points };
    return points;
  }
  function unit() {
    if (state.speed) return 'units/s';
    if (state.normalize) return '±1';
    const cs = ged.doc.curves, c = ged.selectedCurve() ?? (cs.length === 1 ? cs[0] : null);
    const t = c && trackOfCurve(c);
    const u = t ? UNITS[t.channel] : null;
    return u && u.length <= 7 ? u : '';
  }
  function flush() {
    frame = 0;
    if (!state.on || !state.width || !state.height) return;
    const common = { width: state.width, height: state.height, dpr: state.dpr, speed: state.speed ? { points: speedPoints() } : null };
    if (baseDirty) {
      drawBase(base, ged, { ...common, fps: fps(), duration: animator.duration, curves: ged.doc.curves, selectedId: ged.selection.curveId, unit: unit() });
    }
    if (overDirty || baseDirty) drawOver(over, ged, { ...common, time: animator.time });
    if (state.derivs && !state.speed && state.dwidth && state.dheight) {
      if (baseDirty) {
        state.plots = drawDerivatives(dcanvas, ged, { width: state.dwidth, height: state.dheight, dpr: state.dpr, duration: animator.duration, curves: ged.doc.curves, selectedId: ged.selection.curveId, unit: unit() });
      }
      const px = worldToScreen(ged.camera, [animator.time, 0])[0];
      dplayhead.hidden = !(px >= MARGINS.left - 1 && px <= state.dwidth + 1);
      dplayhead.style.transform = `translateX(${Math.round(px)}px)`;
    }
    baseDirty = overDirty = false;
  }

  function measure() {
    const dr = derivs.getBoundingClientRect();
    if (Math.round(dr.width) !== state.dwidth || Math.round(dr.height) !== state.dheight) { state.dwidth = Math.round(dr.width); state.dheight = Math.round(dr.height); request(true); }
    const r = plot.getBoundingClientRect();
    const w = Math.round(r.width), hh = Math.round(r.height), dpr = window.devicePixelRatio || 1;
    if (w === state.width && hh === state.height && dpr === state.dpr) return;
    state.width = w; state.height = hh; state.dpr = dpr;
    if (!w || !hh) return;
    ged.setViewport(w, hh);
    if (!state.framed && state.on) { state.framed = true; fit(); }
    request(true);
  }

  // --- what is shown --------------------------------------------------------------------------
  function updateShown({ frameNew = true } = {}) {
    const nodeId = editor.selectedNodeId, trackId = tl.selectedTrackId();
    if (nodeId === state.nodeId && trackId === state.trackId) return;
    const nodeChanged = nodeId !== state.nodeId;
    state.nodeId = nodeId; state.trackId = trackId;
    if (state.speed && (!nodeId || !hasMotion(editor.doc, nodeId))) setSpeed(false);
    ged.refreshView();
    // New curves are framed when they come into view (as they would open in a new graph).
    if (frameNew && state.on && state.width) fit();
    else if (nodeChanged || trackId) state.framed = false;
  }

  function fit() {
    if (state.speed) return frameSpeed();
    ged.fitAll();
  }
  function frameSpeed() {
    const d = animator.duration, pts = speedSamples(editor.doc, state.nodeId, 0, d, 300);
    let max = 0;
    for (let i = 1; i < pts.length; i += 2) max = Math.max(max, pts[i]);
    ged.frame({ min: [0, 0], max: [d, max > 0 ? max * 1.05 : 1] });
  }

  function setSpeed(on) {
    if (on === state.speed) return;
    if (on) state.valueCamera = ged.camera;
    state.speed = on;
    state.speedCache = null;
    ged.refreshView();
    if (on) frameSpeed(); else if (state.valueCamera) ged.setCamera(state.valueCamera);
    sync();
  }

  // --- the bar --------------------------------------------------------------------------------
  /** The track that Interpolation sets: the selected curve's, else the only one shown. */
  function targetCurve() {
    const cs = ged.doc.curves;
    return ged.selectedCurve() ?? (cs.length === 1 ? cs[0] : null);
  }
  function selectedKey() {
    const c = ged.selectedCurve();
    return c && ged.selection.keys.length === 1 ? { c, i: ged.selection.keys[0], k: c.keys[ged.selection.keys[0]] } : null;
  }

  function sync() {
    const doc = editor.doc, curves = ged.doc.curves;
    frameAll.disabled = !state.speed && !curves.length;
    frameSel.disabled = !state.speed && !curves.length;
    const motion = !!state.nodeId && hasMotion(doc, state.nodeId);
    speedBtn.disabled = !motion && !state.speed;
    speedBtn.setAttribute('aria-pressed', String(state.speed));
    speedBtn.title = motion ? 'Speed graph: how fast the selected node moves, in units per second' : 'Speed graph: select a node that moves (a position or path track)';
    snapBtn.setAttribute('aria-pressed', String(state.snap));
    derivBtn.setAttribute('aria-pressed', String(state.derivs && !state.speed));
    derivBtn.disabled = state.speed;
    derivs.hidden = !state.derivs || state.speed;
    region.classList.toggle('derivs-on', state.derivs && !state.speed);
    const c = targetCurve(), t = c && trackOfCurve(c);
    interp.disabled = !t;
    interp.value = t ? t.type : '';
    // Continuity: the options of the track's type, the value shared by the selected keys.
    const sel = ged.selectedCurve(), st = sel && trackOfCurve(sel);
    const allowed = st ? TRACK_CONTINUITY[st.type] : [];
    const keys = sel ? ged.selection.keys : [];
    const names = allowed.map((v) => [v, continuityShort(st.type, v)]);
    const sig = names.map((n) => n.join(':')).join(',');
    if (cont.dataset.sig !== sig) {
      cont.dataset.sig = sig;
      cont.replaceChildren(h('option', { value: '', textContent: 'Continuity', disabled: true }), ...names.map(([v, text]) => h('option', { value: v, textContent: text })));
    }
    cont.disabled = !keys.length || allowed.length < 2;
    const common = keys.length ? sel.keys[keys[0]]?.continuity : null;
    cont.value = common && keys.every((i) => sel.keys[i]?.continuity === common) && allowed.includes(common) ? common : '';
    const one = selectedKey();
    for (const f of [timeField, valueField]) f.input.disabled = !one;
    timeField.read = () => (selectedKey() ? fmt(selectedKey().k.p[0], 4) : '');
    // The value in the track's own units (a normalized curve shows -1..1, the field the real
    // value), to its channel's precision (numbers.js); an unchanged field commits nothing.
    valueField.read = () => { const s = selectedKey(); return s ? fmt(trackOfCurve(s.c)?.keys[s.i]?.value ?? s.k.p[1], digitsFor(trackOfCurve(s.c)?.channel)) : ''; };
    timeField.show(); valueField.show();
    const mt = one && state.derivs ? trackOfCurve(one.c) : null, mr = mt && keyReport(mt, one.i);
    measured.hidden = !mr;
    if (mr) {
      measured.textContent = `in time: ${mr.measured === 'jump' ? 'not C0' : mr.measured}`;
      measured.title = keyLabel(mt, one.i, { unit: UNITS[mt.channel] ?? '', digits: digitsFor(mt.channel) });
    }
    normBtn.setAttribute('aria-pressed', String(state.normalize));
    normBtn.disabled = state.speed;
    // The channel list and the empty state.
    const ids = channelIds(doc), shown = new Set(shownIds(doc));
    const byId = new Map(doc.animation.tracks.map((t) => [t.id, t]));
    channels.render(state.speed
      ? [{ id: null, name: 'Speed (units per second)', color: SPEED_COLOR }]
      : ids.map((id) => byId.get(id)).filter((t) => t?.keys.length).map((t) => ({
        id: t.id, name: CHANNEL_LABELS[t.channel] ?? t.channel, color: CHANNEL_COLORS[t.channel] ?? '#334155', type: t.type,
        shown: shown.has(t.id), solo: state.solo.has(t.id), selected: ged.selection.curveId === t.id,
      })));
    empty.hidden = state.speed || curves.length > 0;
    empty.textContent = ids.length ? 'Every channel is hidden: show one in the list.'
      : state.nodeId ? 'This node has no tracks yet: key it (K) to animate it.' : 'Select a node, or one of its track rows, to see its curves.';
    plot.classList.toggle('speed', state.speed);
  }

  /** Show, hide or solo channels (change(): the edit of state.hidden / state.solo), then frame what is shown. */
  function setChannels(change) {
    change();
    if (ged.inTransaction) ged.interrupt();
    ged.refreshView();
    if (state.on && state.width) fit();
    sync();
  }
  /** Show or hide the velocity and acceleration strips; the value plot is framed again in the room left. */
  function setDerivatives(on) {
    if (on === state.derivs) return;
    state.derivs = on;
    state.plots = null;
    hideTip();
    sync();
    state.framed = false;
    if (state.on) requestAnimationFrame(() => { if (life.disposed) return; measure(); if (!state.framed && state.width) { state.framed = true; fit(); } request(true); });
  }
  function setNormalize(on) {
    if (on === state.normalize || state.speed) return;
    if (ged.inTransaction) ged.interrupt();
    state.normalize = on;
    state.norms.clear();
    ged.refreshView();
    if (state.on && state.width) fit();
    sync();
  }

  frameAll.addEventListener('click', () => fit());
  frameSel.addEventListener('click', () => (state.speed ? frameSpeed() : ged.fitSelection()));
  speedBtn.addEventListener('click', () => setSpeed(!state.speed));
  snapBtn.addEventListener('click', () => { state.snap = !state.snap; sync(); });
  normBtn.addEventListener('click', () => setNormalize(!state.normalize));
  derivBtn.addEventListener('click', () => setDerivatives(!state.derivs));
  interp.addEventListener('change', () => {
    const c = targetCurve(), t = c && trackOfCurve(c);
    const type = interp.value;
    if (!t || !type) return;
    let next;
    try { next = setTrackType(editor.doc, t.id, type); } catch (err) { editor.notify(`The type was not changed: ${err.message}.`, 'error'); sync(); return; }
    const label = trackKind(type)?.label ?? type;
    editor.apply(next, `Track type: ${label}`);
    const after = trackById(editor.doc, t.id);
    if (after && after.type === type) ged.notify(conversionMessage(c.name, t, after, label), 'info', { key: 'graph-type' });
    sync();
  });
  cont.addEventListener('change', () => {
    const c = ged.selectedCurve();
    if (!c || !cont.value) return;
    try { ged.apply(setContinuityOf(ged.doc, c.id, ged.selection.keys, cont.value), `Continuity: ${CONTINUITY_NAMES[cont.value] ?? cont.value}`); } catch (err) {
      ged.notify(`The continuity was not changed: ${err.message}.`, 'error');
    }
    sync();
  });
  timeField.onCommit = (v) => {
    const s = selectedKey();
    if (!s) return null;
    if (Math.abs(v) > 3600) return 'Key time: expected seconds from -3600 to 3600';
    ged.apply(setKeyPosition(ged.doc, s.c.id, s.i, [v, s.k.p[1]]), 'Set key time');
    return null;
  };
  valueField.onCommit = (v) => {
    const s = selectedKey();
    if (!s) return null;
    if (Math.abs(v) > 1e9) return 'Key value: expected a magnitude of at most 1e9';
    if (!normOfCurve(s.c)) { ged.apply(setKeyPosition(ged.doc, s.c.id, s.i, [s.k.p[0], v]), 'Set key value'); return null; }
    // Normalized: the key is set in the track's own units, exactly (not through the scaling).
    const doc = editor.doc, plain = projectTracks(doc, [s.c.id]);
    const edited = setKeyPosition(plain, s.c.id, s.i, [s.k.p[0], v]);
    editor.apply(putTracks(doc, edited, plain, { fps: doc.animation.fps, snap: false }), 'Set key value');
    return null;
  };

  // --- pointer --------------------------------------------------------------------------------
  const local = (e) => { const r = over.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  const payload = (e) => {
    const screen = local(e);
    return {
      screen, world: ged.worldAt(screen), button: state.speed && e.button === 0 ? 1 : e.button, buttons: e.buttons,
      shiftKey: e.shiftKey, altKey: e.altKey, ctrlKey: e.ctrlKey, metaKey: e.metaKey, pointerType: e.pointerType,
    };
  };
  let drag = null; // { id, kind: 'scrub' | 'zoom' | 'edit', event: an edit's last pointer payload }
  // A key or handle dragged past the plot's edge: the view pans and it stays at the edge (autopan.js).
  const autopan = createAutoPan({
    bounds: () => ({ x0: MARGINS.left, y0: MARGINS.top, x1: state.width - 1, y1: state.height - 1 }),
    panBy: (d) => ged.panBy(d),
    move: (screen) => { if (drag?.kind === 'edit' && drag.event) ged.pointerEvent('move', { ...drag.event, screen, world: ged.worldAt(screen) }); },
    // Only while a key or handle is being dragged (Esc ends the drag, not the press).
    active: () => drag?.kind === 'edit' && dragsThing(),
  });
  function dragsThing() { const p = ged.toolPath(); return p === 'select.dragging' || p === 'select.draggingHandle'; }
  const scrub = (x) => animator.scrub(Math.max(0, Math.min(animator.duration, screenToWorld(ged.camera, [x, 0])[0])));
  over.addEventListener('pointerdown', (e) => {
    if (drag) return;
    hideTip(); // a label would hide what is being dragged
    plot.focus({ preventScroll: true });
    e.preventDefault();
    over.setPointerCapture(e.pointerId);
    const [x, y] = local(e);
    if (e.button === 0 && y < MARGINS.top) { drag = { id: e.pointerId, kind: 'scrub' }; scrub(x); return; }
    if (e.button === 1 && (e.ctrlKey || e.metaKey)) { drag = { id: e.pointerId, kind: 'zoom', last: [x, y], at: [x, y] }; return; }
    drag = { id: e.pointerId, kind: 'edit' };
    ged.pointerEvent('down', payload(e));
  });
  over.addEventListener('pointermove', (e) => {
    if (!drag) { if (!state.speed) { ged.pointerEvent('move', payload(e)); keyTip(); } return; }
    if (e.pointerId !== drag.id) return;
    const [x, y] = local(e);
    if (drag.kind === 'scrub') scrub(x);
    else if (drag.kind === 'zoom') {
      ged.zoomAt([Math.exp((x - drag.last[0]) * 0.01), Math.exp(-(y - drag.last[1]) * 0.01)], drag.at);
      drag.last = [x, y];
    } else {
      const p = payload(e);
      drag.event = p;
      if (dragsThing()) { p.screen = autopan.track(p.screen); p.world = ged.worldAt(p.screen); }
      ged.pointerEvent('move', p);
    }
  });
  const end = (type) => (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const d = drag;
    drag = null;
    autopan.stop();
    if (d.kind === 'edit') ged.pointerEvent(type, payload(e));
  };
  over.addEventListener('pointerup', end('up'));
  over.addEventListener('pointercancel', end('cancel'));
  over.addEventListener('lostpointercapture', end('cancel'));
  over.addEventListener('pointerleave', () => { hideTip(); if (!drag && ged.hover) { ged.hover = null; ged.hoverKey = null; request(false); } });
  over.addEventListener('contextmenu', (e) => e.preventDefault());
  over.addEventListener('auxclick', (e) => e.preventDefault());
  over.addEventListener('wheel', (e) => wheel(e, local(e)), { passive: false });
  function wheel(e, at, timeOnly = false) {
    e.preventDefault();
    hideTip(); // the view moves away from the key it named
    const unitPx = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const dy = (e.shiftKey ? (e.deltaY || e.deltaX) : e.deltaY) * unitPx;
    const f = Math.exp(-dy * (Math.abs(dy) >= 50 ? 0.0015 : 0.01));
    if (timeOnly) {
      // Under the value plot only time zooms and pans: the strips fit their own values.
      if (Math.abs(e.deltaX) > Math.abs(e.deltaY)) ged.panBy([-e.deltaX * unitPx, 0]);
      else if (at[0] >= MARGINS.left) ged.zoomAt([f, 1], at);
    } else if (e.ctrlKey || e.metaKey) ged.zoomAt([f, f], at);
    else if (e.shiftKey || at[0] < MARGINS.left) ged.zoomAt([1, f], at);
    else if (e.altKey) ged.panBy([0, -dy]);
    else if (Math.abs(e.deltaX) > Math.abs(e.deltaY)) ged.panBy([-e.deltaX * unitPx, 0]);
    else ged.zoomAt([f, 1], at);
  }

  // --- the derivative strips: hover labels, scrubbing, wheel -----------------------------------
  const dlocal = (e) => { const r = dcanvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  function hideTip() { tip.hidden = true; tip.textContent = ''; }
  /** Show a label at a point of the plots column (CSS px from its top left), kept inside it. */
  function showTip(text, x, y) {
    tip.textContent = text;
    tip.hidden = false;
    const pr = plots.getBoundingClientRect(), w = tip.offsetWidth, hh = tip.offsetHeight;
    tip.style.left = `${Math.max(MARGINS.left, Math.min(pr.width - w - 4, x + 10))}px`;
    tip.style.top = `${y - hh - 8 >= 0 ? y - hh - 8 : y + 14}px`;
  }
  function labelOf(curveId, index, strip) {
    const c = ged.doc.curves.find((x) => x.id === curveId), t = c && trackOfCurve(c);
    return t ? keyLabel(t, index, { strip, unit: UNITS[t.channel] ?? '', digits: digitsFor(t.channel) }) : '';
  }
  // A key hovered in the value plot: its measured class, while the strips are shown.
  function keyTip() {
    const hv = ged.hover;
    if (!state.derivs || hv?.kind !== 'key') { if (!tip.hidden && !tip.dataset.strip) hideTip(); return; }
    const c = ged.doc.curves.find((x) => x.id === hv.curveId), k = c?.keys[hv.index];
    if (!k) return;
    const [x, y] = worldToScreen(ged.camera, k.p);
    delete tip.dataset.strip;
    showTip(labelOf(hv.curveId, hv.index, null), x, y);
  }
  let dscrub = null;
  derivs.addEventListener('pointermove', (e) => {
    const [x, y] = dlocal(e);
    if (dscrub === e.pointerId) { scrub(x); return; }
    const m = markAt(state.plots, [x, y], ged.selection.curveId);
    if (!m) { hideTip(); return; }
    tip.dataset.strip = String(m.strip);
    showTip(labelOf(m.curveId, m.index, m.strip === 0 ? 'velocity' : 'acceleration'), m.x, plot.offsetHeight + Math.min(m.y0, m.y1));
  });
  derivs.addEventListener('pointerleave', () => hideTip());
  derivs.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    e.preventDefault();
    derivs.setPointerCapture(e.pointerId);
    dscrub = e.pointerId;
    scrub(dlocal(e)[0]);
  });
  const dend = (e) => { if (dscrub === e.pointerId) dscrub = null; };
  derivs.addEventListener('pointerup', dend);
  derivs.addEventListener('pointercancel', dend);
  derivs.addEventListener('wheel', (e) => { const [x] = dlocal(e); wheel(e, [x, state.height / 2], true); }, { passive: false });

  // --- keys -----------------------------------------------------------------------------------
  function nudge(frames, steps) {
    const c = ged.selectedCurve();
    if (!c || !ged.selection.keys.length) return false;
    ged.apply(moveKeys(ged.doc, c.id, ged.selection.keys, [frames / fps(), (steps * valueStep(ged.camera)) / 10]), 'Nudge keys');
    return true;
  }
  function deleteKeys() {
    const c = ged.selectedCurve();
    if (!c || !ged.selection.keys.length) return;
    const drop = new Set(ged.selection.keys), n = drop.size;
    const doc = updateCurve(ged.doc, c.id, (cur) => ({ ...cur, keys: cur.keys.filter((_, i) => !drop.has(i)) }));
    ged.select(c.id, []);
    ged.apply(doc, n > 1 ? 'Delete keys' : 'Delete key');
  }
  plot.addEventListener('keydown', (e) => {
    if (e.target !== plot) return;
    const mod = e.ctrlKey || e.metaKey, k = e.key, code = e.code;
    let done = true;
    if ((k === 'Escape' || k === 'Enter') && ged.toolKey(e)) { /* the tool took it */ }
    else if (mod && (k === 'z' || k === 'Z' || code === 'KeyZ')) { if (e.shiftKey) ged.redo(); else ged.undo(); }
    else if (mod && (k === 'y' || k === 'Y' || code === 'KeyY')) ged.redo();
    else if (mod && (k === 'a' || k === 'A' || code === 'KeyA')) {
      const c = ged.selectedCurve() ?? ged.doc.curves[0];
      if (c) ged.select(c.id, c.keys.map((_, i) => i));
    } else if ((k === 'Delete' || k === 'Backspace') && !mod) deleteKeys();
    else if (k === 'Home' && !mod) fit();
    else if ((k === 'f' || k === 'F') && !mod) (state.speed ? frameSpeed() : ged.fitSelection());
    else if (k.startsWith('Arrow') && !mod && !e.altKey) {
      const big = e.shiftKey ? 10 : 1;
      const [df, dv] = { ArrowLeft: [-big, 0], ArrowRight: [big, 0], ArrowUp: [0, big], ArrowDown: [0, -big] }[k] ?? [0, 0];
      done = nudge(df, dv);
    } else done = false;
    if (done) { e.preventDefault(); e.stopPropagation(); }
  });

  // --- events ---------------------------------------------------------------------------------
  life.add(ged.on((what) => {
    if (what.message) return;
    // After a drag the normalized curves are measured again (their range may have changed).
    if (what.committed && state.normalize) queueMicrotask(() => { if (!ged.inTransaction) ged.refreshView(); });
    if (what.doc || what.camera || what.view || what.selection) request(true);
    else request(false);
    if (what.doc || what.selection || what.view) {
      sync();
      // The graph's selected keys are the animator's too (the timeline's Easing acts on them).
      if (what.selection && !what.external) {
        const id = ged.selection.curveId;
        animator.selectKeys(id ? ged.selection.keys.map((index) => ({ trackId: id, index })) : []);
      }
    }
  }));
  life.add(editor.on((what) => { if (what.selection || what.doc || what.node) updateShown(); }));
  life.add(animator.on((what) => { if (what.time) request(false); if (what.time && state.speed) request(false); }));
  function showGraph(on) {
    state.on = on;
    if (state.on) {
      updateShown({ frameNew: false });
      state.width = 0; // measured again once laid out
      requestAnimationFrame(() => { if (life.disposed) return; measure(); if (!state.framed && state.width) { state.framed = true; fit(); } request(true); });
    } else if (ged.inTransaction) ged.interrupt();
  }
  life.add(tl.onChange((what) => {
    if ('track' in what) updateShown();
    if ('graph' in what) showGraph(what.graph);
  }));
  const resizes = new ResizeObserver(() => { if (state.on) measure(); });
  resizes.observe(plot);
  resizes.observe(derivs);
  life.add(() => resizes.disconnect());

  updateShown({ frameNew: false });
  sync();
  if (tl.graphShown()) showGraph(true);
  life.add(() => {
    if (frame) cancelAnimationFrame(frame);
    frame = 0; state.on = false;
    if (ged.inTransaction) ged.interrupt();
    ged.dispose();
    region.remove();
    graphs.delete(tl.root);
  });
  const api = { editor: ged, state, region, plot, derivs, frameAll: fit, setSpeed, setDerivatives, request, flush: () => { if (frame) cancelAnimationFrame(frame); frame = 0; baseDirty = overDirty = true; flush(); }, dispose: life.dispose };
  graphs.set(tl.root, api);
  return api;
}
