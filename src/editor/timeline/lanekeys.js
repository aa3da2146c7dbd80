// The key lanes from the keyboard (issue 15, defects 12 and 13), so an animation can be made and
// changed without a mouse. The lanes are one composite control (role "application"): as in a
// grid (WAI-ARIA), plain arrows move inside it, between keys and rows; the modifiers are After
// Effects' timeline shortcuts (Alt+arrows move keys, Ctrl+arrows and Page Up/Down step frames).
//   Left / Right          the previous / next key of the focused row: it alone is selected and the
//                         playhead goes to it (from the selected keys of the row, else the playhead)
//   Shift+Left / Right    the same, adding the key to the selection
//   Up / Down             the row above / below is focused (and selected, as a click on its lane);
//                         its key at the playhead, if any, is selected
//   Alt+Left / Right      move the selected keys a frame earlier / later (Shift: 10 frames), one
//                         undo step each; never before 0 (refused with a message)
//   Ctrl+Left / Right,    the playhead a frame back / forward (Shift: 10 frames): frames without
//   Page Up / Page Down   the mouse (the Time slider's arrows and the header's buttons do the same)
//   Ctrl+A                the keys of the focused row; again (all of them selected), every key
// (Delete, Ctrl+C / Ctrl+V, Home / End and Esc are the timeline's, timeline.js.) The focused row is
// the selected row: the selected track's, else the selected node's, else the first.
import { rowDiamonds, movedRefs, refKey } from './model.js';
import { timeToX } from './timemap.js';

const EPS = 1e-9;

/**
 * ctx: { editor, animator, state, selectRow(row, { keepKeys }), revealRow(index), revealTime(t) }.
 * Returns { keydown(e): boolean (handled), selectAll(row?) }.
 */
export function installLaneKeys(ctx) {
  const { editor, animator, state } = ctx;

  function focusedIndex() {
    const rows = state.rows;
    if (!rows.length) return -1;
    const i = state.selectedTrackId
      ? rows.findIndex((r) => r.kind === 'track' && r.id === state.selectedTrackId)
      : rows.findIndex((r) => r.kind === 'node' && r.id === editor.selectedNodeId);
    return i;
  }

  const selected = () => new Set(animator.keySelection.map(refKey));
  const fullySelected = (d, sel) => d.refs.every((r) => sel.has(refKey(r)));

  /** Left / Right: the previous or next key of the focused row. */
  function stepKey(dir, extend) {
    let i = focusedIndex();
    if (i < 0) { if (!state.rows.length) return false; i = 0; ctx.selectRow(state.rows[0], { keepKeys: false }); }
    const row = state.rows[i], all = rowDiamonds(row);
    if (!all.length) { say(`${rowName(row)} has no keys: Up and Down go to another row.`); return true; }
    const sel = selected();
    const mine = all.filter((d) => fullySelected(d, sel));
    // From the row's selected keys (the last one going right, the first going left), else the playhead.
    const anchor = mine.length ? (dir > 0 ? mine[mine.length - 1].time : mine[0].time) : animator.time;
    const next = dir > 0 ? all.find((d) => d.time > anchor + EPS) : [...all].reverse().find((d) => d.time < anchor - EPS);
    if (!next) { say(`No ${dir > 0 ? 'later' : 'earlier'} key on ${rowName(row)}.`); return true; }
    animator.selectKeys(extend ? [...animator.keySelection, ...next.refs] : next.refs);
    animator.setTime(Math.min(animator.duration, Math.max(0, next.time)));
    ctx.revealTime(next.time);
    return true;
  }

  /** Up / Down: the row above or below; its key at the playhead is selected. */
  function stepRow(dir) {
    const rows = state.rows;
    if (!rows.length) return false;
    const i = focusedIndex();
    const j = i < 0 ? 0 : Math.max(0, Math.min(rows.length - 1, i + dir));
    if (j === i) return true;
    const row = rows[j];
    const frame = 0.5 / animator.fps;
    const here = rowDiamonds(row).find((d) => Math.abs(d.time - animator.time) < frame);
    animator.selectKeys(here ? here.refs : []);
    ctx.selectRow(row, { keepKeys: true });
    ctx.revealRow(j);
    return true;
  }

  /** Alt+Left / Right: the selected keys a number of frames earlier or later (one undo step). */
  function nudge(frames) {
    const refs = animator.keySelection.slice();
    if (!refs.length) { say('Select keys first (Left and Right select the keys of a row), then Alt+Left / Right moves them by a frame.'); return true; }
    const base = editor.doc, dt = frames / animator.fps;
    const tracks = new Map(base.animation.tracks.map((t) => [t.id, t]));
    const first = Math.min(...refs.map((r) => tracks.get(r.trackId)?.keys[r.index]?.time ?? Infinity));
    if (first + dt < -EPS) { say(`The keys were not moved: the first one is at ${first.toFixed(2)} s and keys cannot go before 0 s.`, 'warn'); return true; }
    let doc;
    try { doc = animator.shiftedDoc(base, refs, dt); } catch (err) { say(`The keys were not moved: ${err.message}.`, 'error'); return true; }
    editor.apply(doc, frames < 0 ? 'Move keys earlier' : 'Move keys later');
    if (editor.doc === base) return true;
    animator.selectKeys(movedRefs(base, editor.doc, refs, dt));
    const count = (d) => d.animation.tracks.reduce((n, t) => n + t.keys.length, 0);
    const lost = count(base) - count(editor.doc);
    // Keys moved onto other keys' frames replace them, as a drag does (After Effects): say so.
    if (lost > 0) say(`${lost} key${lost > 1 ? 's were' : ' was'} replaced by the keys moved onto ${lost > 1 ? 'their frames' : 'its frame'} (Undo brings ${lost > 1 ? 'them' : 'it'} back).`, 'warn');
    const times = animator.keySelection.map((r) => editor.doc.animation.tracks.find((t) => t.id === r.trackId)?.keys[r.index]?.time).filter((t) => t !== undefined);
    if (times.length) ctx.revealTime(frames < 0 ? Math.min(...times) : Math.max(...times));
    return true;
  }

  /** Ctrl+A: the keys of `row` (default: the focused row); when they are all selected already, every key. */
  function selectAll(row = state.rows[focusedIndex()]) {
    const sel = selected();
    const refs = row ? rowDiamonds(row).flatMap((d) => d.refs) : [];
    if (refs.length && !refs.every((r) => sel.has(refKey(r)))) { animator.selectKeys(refs); return; }
    // Every key of every track (a closed node's tracks too: their keys are on its row).
    const every = [];
    for (const t of editor.doc.animation.tracks) t.keys.forEach((_, index) => every.push({ trackId: t.id, index }));
    animator.selectKeys(every);
  }

  const rowName = (row) => (row.kind === 'node' ? `"${row.node.name}"` : `this track of "${row.node.name}"`);
  const say = (text, level = 'info') => editor.notify(text, level, { key: 'lane-keys' });

  function keydown(e) {
    const k = e.key, mod = e.ctrlKey || e.metaKey;
    const arrow = k === 'ArrowLeft' ? -1 : k === 'ArrowRight' ? 1 : 0;
    if (arrow && e.altKey && !mod) return nudge(arrow * (e.shiftKey ? 10 : 1));
    if (arrow && mod && !e.altKey) { animator.stepFrames(arrow * (e.shiftKey ? 10 : 1)); return true; }
    if ((k === 'PageUp' || k === 'PageDown') && !mod && !e.altKey) { animator.stepFrames((k === 'PageUp' ? -1 : 1) * (e.shiftKey ? 10 : 1)); return true; }
    if (arrow && !mod && !e.altKey) return stepKey(arrow, e.shiftKey);
    if ((k === 'ArrowUp' || k === 'ArrowDown') && !mod && !e.altKey && !e.shiftKey) return stepRow(k === 'ArrowUp' ? -1 : 1);
    // Other arrow combinations mean nothing here, and must not nudge the canvas's selection.
    return k.startsWith('Arrow') && !mod;
  }

  return { keydown, selectAll, focusedIndex };
}

/** The view panned so that time t is inside it (with a margin), or the same view when it is. */
export function viewShowing(view, t, width, margin = 24) {
  const x = timeToX(view, t);
  if (x >= view.x0 && x <= width - margin) return view;
  const span = (width - view.x0) / view.scale;
  return { ...view, t0: t - span / 2 };
}
