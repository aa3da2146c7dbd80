// Pointer input on the key lanes: click a diamond to select it (Shift / Ctrl / Cmd toggles), drag
// on empty lanes to box-select, drag keys to move them in time snapped to frames (one
// transaction: begin, apply from the snapshot on every move, commit on release, Esc cancels),
// double-click a diamond to bring the playhead to it, Ctrl+wheel zooms time, Shift+wheel pans.
import { hitDiamond, itemsInBox, toggleRefs, movedRefs, dragDelta, refKey } from './model.js';
import { xToTime } from './timemap.js';
import { ROW_H } from './draw.js';
import { lifetime } from '../lifetime.js';

const HIT = 8; // pixels, diamond metric
const DRAG = 3; // pixels before a press becomes a drag

/**
 * lanes: the element holding the lanes canvas. ctx: { editor, animator, state, redraw(),
 * rowAt(contentY), selectRow(row), zoom(factor, x), pan(dx), tip(text | null, x, y) }.
 * Returns { cancel(): boolean (Esc: cancel a drag or a box), busy, dispose() }.
 */
export function installKeyInput(lanes, ctx) {
  const { editor, animator, state } = ctx;
  const life = lifetime();
  let g = null; // the gesture in progress

  // Content coordinates (those of state.items): the lanes element scrolls with the rows (only its
  // canvas is sticky), so its box already carries the scroll; adding state.scrollTop again put a
  // click in a scrolled timeline that many pixels below the row it was on.
  const local = (e) => {
    const r = lanes.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  };

  life.listen(lanes, 'pointerdown', (e) => {
    if (e.button !== 0 || g) return;
    lanes.focus({ preventScroll: true });
    const p = local(e);
    const add = e.shiftKey || e.ctrlKey || e.metaKey;
    const hit = hitDiamond(state.items, p.x, p.y, HIT);
    lanes.setPointerCapture(e.pointerId);
    e.preventDefault();
    if (hit) {
      const before = animator.keySelection;
      const fully = hit.refs.every((r) => state.selected.has(refKey(r)));
      if (add) animator.selectKeys(toggleRefs(before, hit.refs));
      else if (!fully) animator.selectKeys(hit.refs);
      ctx.selectRow(hit.row, { keepKeys: true });
      const nowSelected = hit.refs.every((r) => animator.keySelection.some((q) => q.trackId === r.trackId && q.index === r.index));
      g = { kind: nowSelected ? 'press-key' : 'none', id: e.pointerId, start: p, hit, collapse: !add && fully && before.length > hit.refs.length };
    } else {
      g = { kind: 'press-empty', id: e.pointerId, start: p, add, base: add ? animator.keySelection.slice() : [] };
    }
  });

  life.listen(lanes, 'pointermove', (e) => {
    if (!g || e.pointerId !== g.id) return;
    const p = local(e);
    const far = Math.abs(p.x - g.start.x) > DRAG || Math.abs(p.y - g.start.y) > DRAG;
    if (g.kind === 'press-key' && far) startDrag();
    else if (g.kind === 'press-empty' && far) g.kind = 'box';
    if (g.kind === 'drag') moveDrag(p);
    else if (g.kind === 'box') {
      state.box = { x0: g.start.x, y0: g.start.y, x1: p.x, y1: p.y };
      const inside = itemsInBox(state.items, state.box).flatMap((it) => it.refs);
      animator.selectKeys(g.add ? [...g.base, ...inside] : inside);
      ctx.redraw();
    }
  });

  function startDrag() {
    const refs = animator.keySelection.slice();
    if (!refs.length) { g.kind = 'none'; return; }
    const base = editor.begin('Move keys');
    const tracks = new Map(base.animation.tracks.map((t) => [t.id, t]));
    let min = Infinity;
    for (const r of refs) min = Math.min(min, tracks.get(r.trackId)?.keys[r.index]?.time ?? Infinity);
    Object.assign(g, { kind: 'drag', base, refs, min, dt: 0, t0: xToTime(state.view, g.start.x) });
    lanes.classList.add('dragging');
  }

  function moveDrag(p) {
    const raw = xToTime(state.view, p.x) - g.t0;
    const dt = dragDelta(g.hit.time, raw, animator.fps, g.min);
    const frames = Math.round(dt * animator.fps);
    ctx.tip(`${frames >= 0 ? '+' : '−'}${Math.abs(frames)} f · ${(g.hit.time + dt).toFixed(2)} s`, p.x, p.y);
    if (dt === g.dt || editor.tx?.base !== g.base) return;
    g.dt = dt;
    editor.apply(dt ? animator.shiftedDoc(g.base, g.refs, dt) : g.base);
    animator.selectKeys(movedRefs(g.base, editor.doc, g.refs, dt));
  }

  function finish(e, cancelled = false) {
    if (!g || (e && e.pointerId !== g.id)) return;
    const done = g;
    g = null;
    ctx.tip(null);
    lanes.classList.remove('dragging');
    if (lanes.hasPointerCapture?.(done.id)) lanes.releasePointerCapture(done.id);
    if (done.kind === 'drag') {
      // The drag's transaction may have been ended by someone else (an action, Ctrl+Z).
      const mine = editor.tx?.base === done.base;
      if (mine && !cancelled && done.dt) {
        editor.commit();
        animator.selectKeys(movedRefs(done.base, editor.doc, done.refs, done.dt));
        // Keys dropped on other keys' frames replace them (as in After Effects): say so.
        const count = (d) => d.animation.tracks.reduce((n, t) => n + t.keys.length, 0);
        const lost = count(done.base) - count(editor.doc);
        if (lost > 0) editor.notify(`${lost} key${lost > 1 ? 's were' : ' was'} replaced by the keys dropped on ${lost > 1 ? 'their frames' : 'its frame'} (Undo brings ${lost > 1 ? 'them' : 'it'} back).`, 'warn', { key: 'keys-replaced' });
      } else {
        if (mine) editor.cancel();
        animator.selectKeys(done.refs);
      }
    } else if (done.kind === 'box') {
      state.box = null;
      if (cancelled) animator.selectKeys(done.base);
      ctx.redraw();
    } else if (done.kind === 'press-empty' && !cancelled) {
      if (!done.add) animator.selectKeys([]);
      const row = ctx.rowAt(done.start.y);
      if (row) ctx.selectRow(row, { keepKeys: true });
    } else if (done.kind === 'press-key' && done.collapse && !cancelled) {
      animator.selectKeys(done.hit.refs);
    }
  }

  life.listen(lanes, 'pointerup', (e) => finish(e));
  life.listen(lanes, 'pointercancel', (e) => finish(e, true));
  life.listen(lanes, 'lostpointercapture', (e) => { if (g && e.pointerId === g.id) finish(e, true); });

  life.listen(lanes, 'dblclick', (e) => {
    const p = local(e);
    const hit = hitDiamond(state.items, p.x, p.y, HIT);
    if (hit) animator.scrub(hit.time);
  });

  life.listen(lanes, 'wheel', (e) => {
    const r = lanes.getBoundingClientRect();
    if (e.ctrlKey || e.metaKey || e.altKey) {
      e.preventDefault();
      ctx.zoom(Math.exp(-e.deltaY * 0.0025), e.clientX - r.left);
    } else if (e.shiftKey || Math.abs(e.deltaX) > Math.abs(e.deltaY)) {
      e.preventDefault();
      ctx.pan(e.shiftKey && !e.deltaX ? e.deltaY : e.deltaX);
    }
  }, { passive: false });

  return {
    cancel() { if (!g) return false; finish(null, true); return true; },
    get busy() { return !!g; },
    dispose() { if (g) finish(null, true); life.dispose(); },
  };
}

export { ROW_H };
