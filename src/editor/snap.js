// Constraints on dragged positions: grid snapping and Shift's angle steps: 45 degrees for keys
// (moved along the axes and diagonals, as in Figma, Illustrator and Inkscape), 15 degrees for a
// handle's angle (finer, as Inkscape's default rotation snap).
export const KEY_STEP = Math.PI / 4;
export const HANDLE_STEP = Math.PI / 12;

/** p rounded to the grid when snapping is on. */
export function snapToGrid(options, p) {
  if (!options.snap) return p;
  const g = options.gridSize || 10;
  return [Math.round(p[0] / g) * g, Math.round(p[1] / g) * g];
}

/** p moved onto the nearest ray from `origin` at a multiple of `step` (same distance). */
export function constrainAngle(origin, p, step = KEY_STEP) {
  const dx = p[0] - origin[0], dy = p[1] - origin[1];
  const r = Math.hypot(dx, dy);
  if (r === 0) return p;
  const a = Math.round(Math.atan2(dy, dx) / step) * step;
  return [origin[0] + r * Math.cos(a), origin[1] + r * Math.sin(a)];
}

/**
 * p rounded to a hundredth of a screen pixel at `zoom` (a power of ten in world units), so that
 * positions made with the mouse read well (100.25, not 100.2499998) with no visible effect.
 */
export function roundToView(p, zoom) {
  const step = Math.pow(10, Math.floor(Math.log10(0.01 / zoom)));
  const digits = Math.max(0, -Math.floor(Math.log10(step)));
  return [+(Math.round(p[0] / step) * step).toFixed(digits), +(Math.round(p[1] / step) * step).toFixed(digits)];
}

/**
 * The position a drag from `origin` to `p` lands on, with Shift (angle, in steps of `step`) and
 * grid snapping. A constrained position is left unrounded: its angle is exactly a multiple of step.
 */
export function dragTarget(editor, origin, p, shiftKey, step = KEY_STEP) {
  return shiftKey ? constrainAngle(origin, p, step) : snapToGrid(editor.options, p);
}

export const DRAG_THRESHOLD = 3;
export const movedBeyond = (a, b, px = DRAG_THRESHOLD) => Math.hypot(a[0] - b[0], a[1] - b[1]) > px;
