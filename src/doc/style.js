// The edits of a curve style's optional paint (docs/format.md, "Style"), pure. How a style is
// read (the alphas, cap, join, dash and paint order every renderer and export uses) is paint.js,
// which the runtime imports without these edits; its names are re-exported here for the studio.
import { STYLE_DEFAULTS } from './restore.js';
import { updateCurve } from './commands.js';

export { STYLE_DEFAULTS };
export { MITER_LIMIT, fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf, movesWhole, fills, paintsOfCurves } from './paint.js';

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
