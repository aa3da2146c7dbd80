// A node's curves as its trim paths show them at a pose (pose.js puts `trim` on a node that has
// them; doc/trim.js is the model, splines/trim.js the exact math). frameOf draws these curves in
// place of the node's own, so both renderers, PNG, frames, video and the player draw the same.
// Fill under a trim does what After Effects does (and Lottie, whose trim modifier acts on the
// path that both fill and stroke then paint): the trim cuts the path and the fill fills the
// trimmed path, closed by a straight line as every open filled path is (doc/paint.js).
// Results are cached per node's curves and trim values (a few each), so a paused stage redraws
// the very same curve objects, which the renderers' caches key on.
// (The player's own file leaves this module to its parts file: scripts/build.js.)
import { trimPath } from '../splines/trim.js';

const cache = new WeakMap(); // first curve object -> [{ curves, trim, result }] (most recent last)
const KEPT = 8;

const sameTrim = (a, b) => a.start === b.start && a.end === b.end && a.offset === b.offset && a.mode === b.mode;
const sameCurves = (a, b) => a.length === b.length && a.every((c, i) => c === b[i]);

/** Whether a trim shows every curve whole (start 0, end 1, or a span of a whole turn). */
export const showsAll = (trim) => {
  const s = trim.start > 0 ? trim.start : 0, e = trim.end < 1 ? trim.end : 1;
  return Math.abs(e - s) >= 1;
};

/**
 * The curves to draw for a node's `curves` under `trim` ({ start, end, offset, mode }): the
 * curves themselves when nothing is cut, else each curve's pieces in order (none for a curve
 * trimmed away; a curve may become two pieces when the trim wraps past its end).
 */
export function trimmedCurves(curves, trim) {
  if (!trim || !curves.length || showsAll(trim)) return curves;
  let memo = cache.get(curves[0]);
  if (!memo) cache.set(curves[0], memo = []);
  for (let i = memo.length - 1; i >= 0; i--) {
    const e = memo[i];
    if (sameTrim(e.trim, trim) && sameCurves(e.curves, curves)) return e.result;
  }
  // Hidden curves stay as they are (drawn by nobody) and do not count in a path's length.
  const shown = curves.filter((c) => !c.hidden);
  const pieces = trimPath(shown, trim, trim.mode);
  const result = [];
  let k = 0;
  for (const c of curves) if (c.hidden) result.push(c); else result.push(...pieces[k++]);
  memo.push({ curves, trim: { ...trim }, result });
  if (memo.length > KEPT) memo.shift();
  return result;
}
