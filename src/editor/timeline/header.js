// The timeline's header: transport (Home, previous key, step back, Play / Pause, step forward,
// next key, End), Loop, Onion skin,
// playback speed, the current time, Add key, Auto-key, the duration and fps of the animation,
// and the type and easing of the selected track. sync(what) updates only what changed.
import { setAnimationProps, setTrackType, setEasing, setTrackProps, EASING_PRESETS } from '../../doc/tracks.js';
import { h, icon, iconButton, setIcon, applyCommand, parseNumber, formatNumber } from './dom.js';
import { formatTime } from './timemap.js';
import { durationMessage } from './pastend.js';
import { TRACK_TYPE_OPTIONS } from '../../splines/kinds.js';
import { buildOnionSettings } from './onion-settings.js';
import { mountOverflow } from '../panels/overflow.js';

// The Duration field takes 0.01 s to 3600 s: the field shows 3 decimals, and a hundredth is the
// shortest length worth animating (a file may hold a shorter one: restore() takes any above 0,
// and the field then shows it in full). Frames per second: whole numbers from 1 to 240.
export const MIN_DURATION = 0.01, MAX_DURATION = 3600, MIN_FPS = 1, MAX_FPS = 240;
/** [id, label] of the easing presets (doc/tracks.js), in menu order. */
const EASINGS = EASING_PRESETS.map((e) => [e.id, e.label]);
/** [value, label] of the track's value before its first key and after its last (Blender's extrapolation, After Effects' loopOut types). */
export const EXTRAPOLATION_OPTIONS = [['hold', 'Hold'], ['loop', 'Loop'], ['pingpong', 'Ping-pong']];
// Catmull-Rom and B-spline tracks (issue 16): knots at the key times (smooth in time) or uniform
// (version 2's motion); a Catmull-Rom track's slopes from the keys as points (time, value).
export const TIMINGS = [['time', 'In time'], ['uniform', 'Per segment']];
export const TRACK_PARAMETERIZATIONS = [['uniform', 'Uniform'], ['centripetal', 'Centripetal'], ['chordal', 'Chordal']];

const group = (label, ...children) => {
  const g = h('div', { className: 'tl-group' }, ...children);
  g.setAttribute('role', 'group');
  g.setAttribute('aria-label', label);
  return g;
};

function select(label, options, title) {
  const s = h('select', { className: 'tl-select', title });
  s.setAttribute('aria-label', label);
  for (const [value, text] of options) s.append(h('option', { value, textContent: text }));
  return s;
}

/**
 * ctx: { editor, animator, selectedTrack(): track | null, easingTargets(): Map trackId -> indices,
 *   refuse(text): say why a field's value was not taken, graphOn(), toggleGraph() }
 * Returns { el, sync(what) }.
 */
export function buildHeader(ctx) {
  const { editor, animator } = ctx;
  const home = iconButton('Go to start', 'home', { title: 'Go to start (Home)' });
  const back = iconButton('Previous frame', 'back', { title: 'Previous frame (Left)' });
  const play = iconButton('Play', 'play', { className: 'play', title: 'Play (Space)' });
  const fwd = iconButton('Next frame', 'fwd', { title: 'Next frame (Right)' });
  const end = iconButton('Go to end', 'end', { title: 'Go to end (End)' });
  const loop = iconButton('Loop', 'loop', { title: 'Loop playback at the end' });
  const prevKey = iconButton('Previous key', 'prevKey', { title: 'Previous key of the selected node ([)' });
  const nextKey = iconButton('Next key', 'nextKey', { title: 'Next key of the selected node (])' });
  const onion = iconButton('Onion skin', 'onion', { title: 'Onion skin: ghosts of earlier (red) and later (green) frames under the current one (O)' });
  const onionMore = buildOnionSettings({ animator, refuse: ctx.refuse }); // frames before, after, step
  const speed = select('Playback speed', [['0.25', '0.25×'], ['0.5', '0.5×'], ['1', '1×'], ['2', '2×']], 'Playback speed');
  const time = h('span', { className: 'tl-time', title: 'Current time' });
  const addKey = iconButton('Add key', 'key', { text: 'Key', title: 'Key the selected node’s animated channels and those away from rest at the playhead (K); Shift+click or Shift+K keys every channel' });
  const autoKey = iconButton('Auto-key', 'record', { className: 'autokey', text: 'Auto-key', title: 'Auto-key (N): changes to a node make keys at the playhead' });
  const duration = numberField('Duration', 's', `Length of the animation in seconds (${MIN_DURATION} to ${MAX_DURATION})`, ctx.refuse);
  const fps = numberField('Frames per second', 'fps', `Frames per second (a whole number from ${MIN_FPS} to ${MAX_FPS})`, ctx.refuse);
  const durationText = h('span', { className: 'tl-caption', textContent: 'Duration' });
  const type = select('Track type', [['', 'Track type'], ...TRACK_TYPE_OPTIONS], 'Interpolation of the selected track');
  type.options[0].disabled = true;
  const easing = select('Easing', [['', 'Easing…'], ...EASINGS], '');
  easing.options[0].disabled = true;
  const extrapolation = select('Extrapolation', EXTRAPOLATION_OPTIONS, '');
  const timing = select('Timing', TIMINGS, 'Timing: in time, the knots at the key times (a smooth key is smooth in time); per segment, each segment uniform in its own time (version 2: a hitch where keys are unevenly spaced)');
  const knots = select('Track parameterization', TRACK_PARAMETERIZATIONS, 'How a Catmull-Rom track chooses the slope at a smooth key: the Catmull-Rom tangent of the keys as points (time, value), uniform, centripetal or chordal');
  // Graph: the graph editor (src/editor/graph) in place of the key rows; ctx.toggleGraph switches it.
  const graph = h('button', { type: 'button', className: 'ui-btn graph-toggle', textContent: 'Graph', title: 'Graph editor: the selected tracks as curves of value over time' });
  graph.setAttribute('aria-label', 'Graph');
  graph.setAttribute('aria-pressed', 'false');

  const el = h('div', { className: 'tl-header' },
    group('Playback', home, prevKey, back, play, fwd, nextKey, end, loop, speed),
    time,
    group('Keys', addKey, autoKey, onion, onionMore.button, onionMore.panel),
    group('Animation', durationText, duration.label, fps.label),
    h('span', { className: 'tl-spacer' }),
    group('Selected track', type, extrapolation, easing, timing, knots),
    group('View', graph));

  // Narrow windows: the header wraps to two rows at most; what does not fit then goes into its
  // More menu (overflow.js), least needed first (issue 15.17).
  const groupNamed = (name) => el.querySelector(`:scope > [role="group"][aria-label="${name}"]`);
  const overflow = mountOverflow(el, {
    maxRows: 2, label: 'More timeline controls', panelLabel: 'More timeline controls',
    order: () => [groupNamed('Selected track'), groupNamed('Animation'), speed, loop, prevKey, nextKey, home, end],
  });

  home.addEventListener('click', () => animator.home());
  back.addEventListener('click', () => animator.stepFrames(-1));
  fwd.addEventListener('click', () => animator.stepFrames(1));
  end.addEventListener('click', () => animator.end());
  play.addEventListener('click', () => animator.toggle());
  loop.addEventListener('click', () => animator.setLoop(!animator.loop));
  prevKey.addEventListener('click', () => animator.prevKey());
  nextKey.addEventListener('click', () => animator.nextKey());
  onion.addEventListener('click', () => animator.setOnion({ on: !animator.onion.on }));
  speed.addEventListener('change', () => animator.setSpeed(Number(speed.value)));
  addKey.addEventListener('click', (e) => animator.addKey({ all: e.shiftKey }));
  autoKey.addEventListener('click', () => animator.setAutoKey(!animator.autoKey));
  graph.addEventListener('click', () => ctx.toggleGraph?.());

  duration.onCommit = (v) => {
    if (!(v >= MIN_DURATION && v <= MAX_DURATION)) return `Duration must be from ${MIN_DURATION} to ${MAX_DURATION} seconds (${formatNumber(v, 6) === '0' && v !== 0 ? String(v) : formatNumber(v, 6)} is ${v < MIN_DURATION ? 'too short' : 'too long'}); it stays ${duration.read()} s`;
    const before = editor.doc;
    applyCommand(editor, (d) => setAnimationProps(d, { duration: v }), 'Set duration');
    // A shorter duration keeps the keys past it: say how many (issue 15, defect 11).
    const past = durationMessage(before, editor.doc);
    if (past) editor.notify(past, 'warn', { key: 'past-end' });
    return null;
  };
  fps.onCommit = (v) => {
    if (!Number.isInteger(v) || v < MIN_FPS || v > MAX_FPS) return `Frames per second must be a whole number from ${MIN_FPS} to ${MAX_FPS}; it stays ${fps.read()}`;
    applyCommand(editor, (d) => setAnimationProps(d, { fps: v }), 'Set frame rate');
    return null;
  };
  // A length under a thousandth (from a file) in full, not as "0".
  duration.read = () => (animator.duration < 0.001 ? String(animator.duration) : formatNumber(animator.duration, 3));
  fps.read = () => String(animator.fps);

  type.addEventListener('change', () => {
    const t = ctx.selectedTrack();
    if (t) applyCommand(editor, (d) => setTrackType(d, t.id, type.value), 'Set track type');
    sync({ doc: true });
  });
  extrapolation.addEventListener('change', () => {
    const t = ctx.selectedTrack(), mode = extrapolation.value;
    const label = EXTRAPOLATION_OPTIONS.find(([v]) => v === mode)?.[1] ?? mode;
    if (t && t.extrapolate !== mode) applyCommand(editor, (d) => setTrackProps(d, t.id, { extrapolate: mode }), `Extrapolation: ${label}`);
    sync({ doc: true });
  });
  const setProp = (el, prop, name) => el.addEventListener('change', () => {
    const t = ctx.selectedTrack();
    if (t) applyCommand(editor, (d) => setTrackProps(d, t.id, { [prop]: el.value }), `${name}: ${el.selectedOptions[0].textContent}`);
    sync({ doc: true });
  });
  setProp(timing, 'timing', 'Timing');
  setProp(knots, 'parameterization', 'Parameterization');
  easing.addEventListener('change', () => {
    const preset = easing.value;
    easing.value = '';
    const targets = ctx.easingTargets();
    if (!preset || !targets.size) return;
    const label = EASINGS.find(([v]) => v === preset)[1];
    applyCommand(editor, (d) => {
      for (const [trackId, indices] of targets) {
        if (d.animation.tracks.find((t) => t.id === trackId)?.type !== 'bezier') d = setTrackType(d, trackId, 'bezier');
        d = setEasing(d, trackId, indices, preset);
      }
      return d;
    }, `Easing: ${label}`);
  });

  let lastTime = null;
  function sync(what = {}) {
    const all = !Object.keys(what).length;
    if (all || what.time || what.doc) {
      const s = formatTime(animator.time, animator.fps);
      if (s !== lastTime) { time.textContent = s; lastTime = s; }
    }
    if (all || what.playing) {
      const on = animator.playing;
      play.setAttribute('aria-label', on ? 'Pause' : 'Play');
      play.title = on ? 'Pause (Space)' : 'Play (Space)';
      play.classList.toggle('on', on);
      setIcon(play, on ? 'pause' : 'play');
    }
    if (all || what.speed) speed.value = String(animator.speed);
    if (all || what.graph) graph.setAttribute('aria-pressed', String(!!ctx.graphOn?.()));
    if (all || what.onion) { onion.setAttribute('aria-pressed', String(animator.onion.on)); onionMore.sync(); }
    if (all || what.autoKey) {
      autoKey.setAttribute('aria-pressed', String(animator.autoKey));
      el.closest('.timeline')?.classList.toggle('recording', animator.autoKey);
    }
    if (all || what.doc) {
      loop.setAttribute('aria-pressed', String(animator.loop));
      duration.show();
      fps.show();
    }
    if (all || what.doc || what.keys || what.selection || what.track) {
      const t = ctx.selectedTrack();
      type.disabled = !t;
      type.title = t ? 'Interpolation of the selected track' : 'Select a track row (open a node with its arrow) to set its type';
      type.value = t ? t.type : '';
      extrapolation.disabled = !t;
      extrapolation.value = t ? t.extrapolate : 'hold';
      extrapolation.title = t ? 'Before the first key and after the last: hold the end values, loop the keyed span, or ping-pong it back and forth'
        : 'Select a track row to choose what it does before its first key and after its last (hold, loop, ping-pong)';
      // Timing: Catmull-Rom and B-spline tracks; the parameterization: Catmull-Rom tracks.
      const timed = t?.type === 'catmull-rom' || t?.type === 'bspline';
      timing.hidden = !timed;
      timing.value = timed ? t.timing ?? 'time' : 'time';
      knots.hidden = t?.type !== 'catmull-rom';
      knots.value = t?.type === 'catmull-rom' ? t.parameterization ?? 'uniform' : 'uniform';
      const targets = ctx.easingTargets();
      easing.disabled = !targets.size;
      easing.title = targets.size ? 'Ease the segments that start at the selected keys (a track that is not Bezier becomes Bezier)'
        : 'Select keys to ease the segments that start at them (the last key of a track starts none)';
    }
  }
  return { el, sync, overflow };
}

/** A text field for a number with a unit; Enter or blur commits, Esc restores, bad input is refused (refuse(text) says why). */
function numberField(name, unit, title, refuse) {
  const input = h('input', { type: 'text', className: 'tl-num', inputMode: 'decimal', spellcheck: false, autocomplete: 'off', title });
  input.setAttribute('aria-label', name);
  const label = h('label', { className: 'tl-field', title }, input, h('span', { className: 'unit', textContent: unit }));
  const f = { label, input, onCommit: null, read: () => '', show: null, editor: null };
  // data-clean: the field shows the document (Ctrl+Z there is the app's undo, not the text's).
  const clean = () => { input.dataset.clean = 'true'; };
  input.addEventListener('input', () => { delete input.dataset.clean; });
  f.show = () => { if (document.activeElement !== input) { input.value = f.read(); clean(); } };
  const commit = () => {
    if (input.value.trim() === f.read()) { input.removeAttribute('aria-invalid'); return; }
    const v = parseNumber(input.value);
    const error = Number.isNaN(v) ? `${name}: "${input.value.trim().slice(0, 20)}" is not a number` : f.onCommit(v);
    if (error) {
      input.setAttribute('aria-invalid', 'true');
      refuse(error);
      input.value = f.read();
      input.select();
      return;
    }
    input.removeAttribute('aria-invalid');
    input.value = f.read();
    clean();
  };
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') { e.preventDefault(); commit(); }
    else if (e.key === 'Escape') { e.preventDefault(); input.value = f.read(); input.removeAttribute('aria-invalid'); input.blur(); }
  });
  input.addEventListener('blur', () => { commit(); input.removeAttribute('aria-invalid'); });
  return f;
}

export { icon };
