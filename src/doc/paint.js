// A curve style's optional paint (docs/format.md, "Style") as every renderer and export reads it:
// alphas, cap, join, dash, and the order of a group's paints. Pure; imports nothing, so the
// runtime (src/anim) reads styles without the edits (style.js) and the commands they pull in.
//
// Opacity is per paint in every renderer and export of this project: a curve's fill is drawn with
// alpha  fill colour's alpha · fillOpacity · opacity  and its stroke with
// stroke colour's alpha · strokeOpacity · opacity  (times the node's alpha down the hierarchy).
// This is SVG's `fill-opacity` / `stroke-opacity`, not SVG's group `opacity`: where a
// translucent curve's stroke lies over its own fill, the fill shows through the stroke. (A group
// opacity would need an offscreen layer a curve in both back ends; the difference is only that
// half of the stroke's width which overlaps the fill.) Exports write the same products.

/** SVG's miter limit, which the document's 'miter' join means. */
export const MITER_LIMIT = 4;

const clamp01 = (v) => (v > 1 ? 1 : v > 0 ? v : 0);
const num01 = (v) => (typeof v === 'number' && Number.isFinite(v) ? clamp01(v) : 1);

/** Alpha multiplier of the fill (opacity · fillOpacity), in [0, 1]. */
export const fillAlpha = (style) => num01(style.opacity) * num01(style.fillOpacity);

/** Alpha multiplier of the stroke (opacity · strokeOpacity), in [0, 1]. */
export const strokeAlpha = (style) => num01(style.opacity) * num01(style.strokeOpacity);

/** The line cap: 'butt' | 'round' | 'square'. */
export const capOf = (style) => (style.linecap === 'butt' || style.linecap === 'square' ? style.linecap : 'round');

/** The line join: 'miter' | 'round' | 'bevel'. */
export const joinOf = (style) => (style.linejoin === 'miter' || style.linejoin === 'bevel' ? style.linejoin : 'round');

/** The dash pattern (even length, some length > 0) or null for solid. */
export function dashOf(style) {
  const d = style.dash;
  if (!Array.isArray(d) || !d.length) return null;
  let sum = 0;
  for (const v of d) { if (!(v >= 0) || !Number.isFinite(v)) return null; sum += v; }
  if (!(sum > 0)) return null;
  return d.length % 2 ? d.concat(d) : d;
}

/** The dash offset (0 without a dash). */
export const dashOffsetOf = (style) => (dashOf(style) && Number.isFinite(style.dashOffset) ? style.dashOffset : 0);

/**
 * Whether a drag redraws this curve whole rather than only its moving segments: a fill (open or
 * closed: the fill spans every segment) or a dash (the phase of every later dash depends on the
 * length of every segment before it).
 */
export const movesWhole = (curve) => curve.style.fill !== 'none' || dashOf(curve.style) !== null;

/** Whether a curve's fill paints (open curves fill as SVG does: implicitly closed). */
export const fills = (curve) => curve.style.fill !== 'none' && curve.keys.length >= 2 && fillAlpha(curve.style) > 0;

// --- paint order ----------------------------------------------------------------------------

const visibleColour = (s) => typeof s === 'string' && s !== 'none' && !/^#(?:[0-9a-f]{3}0|[0-9a-f]{6}00)$/i.test(s);

/**
 * The paints of a group of curves (a node's, or one free curve), bottom first, as every renderer
 * draws them: [{ fill: { curves, by, rule } } | { stroke: { curve } }]. `by` is the curve whose
 * fill colour and opacities the fill uses. fillRule null: each filled curve (open ones closed
 * implicitly) fills by itself, nonzero, under its own stroke; a rule: one compound fill of every
 * curve in the first filled curve's paint, then every stroke in order. Hidden curves are left out.
 */
export function paintsOfCurves(curves, fillRule = null) {
  const out = [], shown = curves.filter((c) => !c.hidden);
  const stroked = (c) => visibleColour(c.style.stroke) && c.style.width > 0 && strokeAlpha(c.style) > 0 && c.keys.length >= 2;
  if (fillRule) {
    const members = shown.filter((c) => c.keys.length >= 2), by = members.find((c) => c.style.fill !== 'none');
    if (by && visibleColour(by.style.fill) && fillAlpha(by.style) > 0) out.push({ fill: { curves: members, by, rule: fillRule } });
    for (const c of shown) if (stroked(c)) out.push({ stroke: { curve: c } });
    return out;
  }
  for (const c of shown) {
    if (fills(c) && visibleColour(c.style.fill)) out.push({ fill: { curves: [c], by: c, rule: 'nonzero' } });
    if (stroked(c)) out.push({ stroke: { curve: c } });
  }
  return out;
}
