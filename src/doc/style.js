// A curve style's optional paint (docs/format.md, "Style"), resolved, and the edits of it. Pure.
//
// Opacity is per paint in every renderer and export of this project: a curve's fill is drawn with
// alpha  fill colour's alpha · fillOpacity · opacity  and its stroke with
// stroke colour's alpha · strokeOpacity · opacity  (times the node's alpha down the hierarchy).
// This is SVG's `fill-opacity` / `stroke-opacity`, not SVG's group `opacity`: where a
// translucent curve's stroke lies over its own fill, the fill shows through the stroke. (A group
// opacity would need an offscreen layer a curve in both back ends; the difference is only that
// half of the stroke's width which overlaps the fill.) Exports write the same products.
import { STYLE_DEFAULTS } from './restore.js';
import { updateCurve } from './commands.js';

export { STYLE_DEFAULTS };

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

// --- edits ----------------------------------------------------------------------------------

const FIELDS = Object.keys(STYLE_DEFAULTS);

/**
 * The style with `patch` applied: each paint field equal to its default is dropped (as restore()
 * stores it), `dashOffset` only with a dash. Throws an Error naming the field on a bad value.
 */
export function withPaint(style, patch) {
  const next = { ...style };
  for (const [k, v] of Object.entries(patch)) {
    if (!FIELDS.includes(k)) throw new Error(`unknown paint field "${k}"`);
    next[k] = checkField(k, v);
  }
  for (const k of FIELDS) {
    const v = next[k];
    if (v === undefined || (k === 'dash' ? !v.length : v === STYLE_DEFAULTS[k])) delete next[k];
  }
  if (!next.dash) delete next.dashOffset;
  return next;
}

function checkField(k, v) {
  if (k === 'opacity' || k === 'fillOpacity' || k === 'strokeOpacity') {
    if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > 1) throw new Error('Opacity must be a number from 0 to 1 (or 0 % to 100 %).');
    return v === 0 ? 0 : v;
  }
  if (k === 'linecap') { if (!['butt', 'round', 'square'].includes(v)) throw new Error('Cap must be butt, round or square.'); return v; }
  if (k === 'linejoin') { if (!['miter', 'round', 'bevel'].includes(v)) throw new Error('Join must be miter, round or bevel.'); return v; }
  if (k === 'dash') {
    if (!Array.isArray(v)) throw new Error('A dash pattern is a list of lengths.');
    const d = v.map((x) => { if (typeof x !== 'number' || !Number.isFinite(x) || x < 0 || x > 1e9) throw new Error('Dash lengths must be numbers from 0 to 1e9.'); return x === 0 ? 0 : x; });
    if (d.length > 64) throw new Error(`A dash pattern has at most 64 lengths (this one has ${d.length}).`);
    if (!d.some((x) => x > 0)) return [];
    return d.length % 2 ? d.concat(d) : d;
  }
  if (typeof v !== 'number' || !Number.isFinite(v) || Math.abs(v) > 1e9) throw new Error('Dash offset must be a number (magnitude at most 1e9).');
  return v === 0 ? 0 : v;
}

/**
 * Read a dash pattern typed as text ("4 2", "4, 2", "" or "none" for solid): { dash } or
 * { error } with a message for the person.
 */
export function parseDash(text) {
  const t = String(text).trim();
  if (t === '' || /^(none|solid)$/i.test(t)) return { dash: [] };
  const parts = t.split(/[\s,]+/).filter(Boolean);
  const out = [];
  for (const p of parts) {
    if (!/^[+]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(p)) return { error: `"${p}" is not a length: type lengths separated by spaces, like "4 2".` };
    out.push(Number(p));
  }
  try { return { dash: checkField('dash', out) }; } catch (e) { return { error: e.message }; }
}

/** The dash pattern as the text field shows it ("4 2"; "" for solid). */
export const formatDash = (dash) => (Array.isArray(dash) && dash.length ? dash.map((v) => String(Math.round(v * 1e6) / 1e6)).join(' ') : '');

/** Command: doc with curve `id`'s paint fields patched (see withPaint; throws on a bad value). */
export function setPaint(doc, id, patch) {
  return updateCurve(doc, id, (c) => ({ ...c, style: withPaint(c.style, patch) }));
}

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
