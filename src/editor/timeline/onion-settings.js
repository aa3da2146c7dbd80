// Onion skin settings: a small popover beside the Onion skin toggle with how many ghost frames
// are shown before and after the playhead and the step between them (Blender's grease pencil:
// Frames Before, Frames After; a step of 2 shows every other frame, for animation on twos).
// They are kept in this browser with the view (localStorage 'spline-studio:onion') and restored
// on the next visit; whether the onion skin is on stays a toggle (O).
// The popover is a non-modal dialog: its button says whether it is open (aria-expanded), opening
// it moves the focus to its first field, Esc or the button closes it and gives the focus back,
// a press outside or leaving it with Tab closes it. Values apply as they are typed; one that is
// not a whole number in range is refused with a message and the field shows the value in use.
import { h } from './dom.js';

export const ONION_KEY = 'spline-studio:onion';
/** [name, accessible name, visible label, min, max, title] of each setting. */
const FIELDS = [
  ['before', 'Frames before', 'Before', 0, 20, 'How many ghost frames before the playhead (red)'],
  ['after', 'Frames after', 'After', 0, 20, 'How many ghost frames after the playhead (green)'],
  ['step', 'Frame step', 'Step', 1, 60, 'Frames from one ghost to the next (2: every other frame)'],
];

/** The saved settings as { before, after, step } (only valid fields), or {} for none. */
export function readOnionSettings(text) {
  let v = null;
  try { v = JSON.parse(text ?? 'null'); } catch { return {}; }
  const out = {};
  for (const [key, , , min, max] of FIELDS) if (Number.isInteger(v?.[key]) && v[key] >= min && v[key] <= max) out[key] = v[key];
  return out;
}

/** Why `text` is not a value of setting `key`, or null. */
export function onionFieldError(key, text) {
  const [, name, , min, max] = FIELDS.find((f) => f[0] === key);
  const n = Number(String(text).trim());
  return String(text).trim() !== '' && Number.isInteger(n) && n >= min && n <= max ? null : `${name} must be a whole number from ${min} to ${max}`;
}

const SVG_NS = 'http://www.w3.org/2000/svg';
function caret() {
  const svg = document.createElementNS(SVG_NS, 'svg');
  for (const [k, v] of [['viewBox', '0 0 10 16'], ['width', '8'], ['height', '14'], ['aria-hidden', 'true'], ['focusable', 'false'], ['class', 'ui-ico']]) svg.setAttribute(k, v);
  const p = document.createElementNS(SVG_NS, 'path');
  p.setAttribute('d', 'M2 6.5l3 3 3-3');
  p.setAttribute('class', 'stroke');
  svg.append(p);
  return svg;
}

/**
 * { button, panel, sync(), open(on) } for the animator's onion settings; `storage` keeps them
 * (default: this browser's localStorage, when there is one). The caller puts button and panel
 * next to the Onion skin toggle.
 */
export function buildOnionSettings({ animator, refuse, storage = browserStorage() }) {
  const button = h('button', { type: 'button', className: 'ui-btn onion-more', title: 'Onion skin settings: frames before and after, and their step' });
  button.setAttribute('aria-label', 'Onion settings');
  button.setAttribute('aria-haspopup', 'dialog');
  button.setAttribute('aria-expanded', 'false');
  button.append(caret());
  const panel = h('div', { className: 'tl-popover onion-settings', hidden: true });
  panel.id = `onion-settings-${Math.random().toString(36).slice(2, 8)}`;
  panel.setAttribute('role', 'dialog');
  panel.setAttribute('aria-label', 'Onion settings');
  button.setAttribute('aria-controls', panel.id);
  const inputs = {};
  for (const [key, name, label, min, max, title] of FIELDS) {
    const input = h('input', { type: 'number', className: 'tl-num', min: String(min), max: String(max), step: '1', title });
    input.setAttribute('aria-label', name);
    inputs[key] = input;
    panel.append(h('label', { className: 'tl-field', title }, h('span', { className: 'pop-caption', textContent: label }), input));
  }

  const saved = readOnionSettings(safeGet(storage));
  if (Object.keys(saved).length) animator.setOnion(saved);
  const save = () => safeSet(storage, JSON.stringify({ before: animator.onion.before, after: animator.onion.after, step: animator.onion.step }));

  for (const [key] of FIELDS) {
    const input = inputs[key];
    const apply = (final) => {
      const error = onionFieldError(key, input.value);
      if (error) {
        if (!final) return; // half typed: wait for the whole value
        input.setAttribute('aria-invalid', 'true');
        refuse(`${error}; it stays ${animator.onion[key]}.`);
        input.value = String(animator.onion[key]);
        return;
      }
      input.removeAttribute('aria-invalid');
      const v = Number(input.value);
      if (v !== animator.onion[key]) { animator.setOnion({ [key]: v }); save(); }
      if (final) input.value = String(v);
    };
    input.addEventListener('input', () => apply(false));
    input.addEventListener('change', () => apply(true));
  }

  const place = () => {
    const r = button.getBoundingClientRect(), p = panel.getBoundingClientRect();
    // Above the button (the timeline sits at the bottom of the window), else below it.
    const top = r.top - p.height - 6 >= 4 ? r.top - p.height - 6 : r.bottom + 6;
    panel.style.left = `${Math.max(4, Math.min(r.left, innerWidth - p.width - 4))}px`;
    panel.style.top = `${top}px`;
  };
  function open(on, { focus = on } = {}) {
    if (on === !panel.hidden) return;
    panel.hidden = !on;
    button.setAttribute('aria-expanded', String(on));
    if (on) { sync(); place(); if (focus) { inputs.before.focus(); inputs.before.select(); } }
    else if (focus) button.focus();
  }
  button.addEventListener('click', () => open(panel.hidden));
  panel.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') { e.preventDefault(); e.stopPropagation(); open(false, { focus: true }); }
    else if (e.key === 'Enter') { e.preventDefault(); e.target.dispatchEvent(new Event('change', { bubbles: true })); }
  });
  panel.addEventListener('focusout', (e) => {
    if (!panel.hidden && e.relatedTarget && !panel.contains(e.relatedTarget) && e.relatedTarget !== button) open(false, { focus: false });
  });
  document.addEventListener('pointerdown', (e) => {
    if (!panel.hidden && !panel.contains(e.target) && !button.contains(e.target)) open(false, { focus: false });
  });
  window.addEventListener('resize', () => open(false, { focus: false }));

  function sync() {
    for (const [key] of FIELDS) if (document.activeElement !== inputs[key]) inputs[key].value = String(animator.onion[key]);
    button.classList.toggle('on', animator.onion.on);
  }
  sync();
  return { button, panel, sync, open };
}

function browserStorage() { try { return globalThis.localStorage ?? null; } catch { return null; } }
function safeGet(storage) { try { return storage?.getItem(ONION_KEY) ?? null; } catch { return null; } }
function safeSet(storage, v) { try { storage?.setItem(ONION_KEY, v); } catch { /* full storage: the settings last this session */ } }
