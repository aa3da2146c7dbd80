// Reading a curve's `style` (docs/format.md, "Style"): stroke, fill and width, and the optional
// paint fields, each kept only when it differs from its default. Conventions of readers.js.
import { LIMITS, fail, within, own, isRecord, list, readNumber } from './readers.js';

export const DEFAULT_STYLE = Object.freeze({ stroke: '#1f2937', fill: 'none', width: 2 });
/**
 * Optional paint fields of a style and their defaults. restore() keeps a field only when it
 * differs from its default, so documents that never use them are unchanged (and SVG-like: an
 * absent field means the default). Caps and joins default to round, as the editor always drew.
 */
export const STYLE_DEFAULTS = Object.freeze({ opacity: 1, fillOpacity: 1, strokeOpacity: 1, linecap: 'round', linejoin: 'round', dash: Object.freeze([]), dashOffset: 0 });
export const LINECAPS = Object.freeze(['butt', 'round', 'square']);
export const LINEJOINS = Object.freeze(['miter', 'round', 'bevel']);

const HEX_COLOUR = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i;

export function readStyle(s) {
  if (s === undefined) return { ...DEFAULT_STYLE };
  try {
    if (!isRecord(s)) fail('', 'expected an object');
    const width = own(s, 'width');
    if (width !== undefined && (typeof width !== 'number' || !Number.isFinite(width))) fail('width', 'expected a finite number');
    if (width !== undefined && (width < 0 || width > LIMITS.maxWidth)) fail('width', `expected a number from 0 to ${LIMITS.maxWidth}`);
    const out = {
      stroke: readColour(own(s, 'stroke'), 'stroke'),
      fill: readColour(own(s, 'fill'), 'fill'),
      width: width === undefined ? DEFAULT_STYLE.width : width === 0 ? 0 : width,
    };
    readPaint(s, out);
    return out;
  } catch (error) {
    throw within('style', error);
  }
}

/** The optional paint fields (STYLE_DEFAULTS) into `out`, each only when not its default. */
function readPaint(s, out) {
  for (const k of ['opacity', 'fillOpacity', 'strokeOpacity']) {
    const v = own(s, k);
    if (v === undefined) continue;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > 1) fail(k, 'expected a number from 0 to 1');
    if (v !== 1) out[k] = v === 0 ? 0 : v;
  }
  const cap = own(s, 'linecap');
  if (cap !== undefined && !LINECAPS.includes(cap)) fail('linecap', `expected one of ${list(LINECAPS)}`);
  if (cap !== undefined && cap !== STYLE_DEFAULTS.linecap) out.linecap = cap;
  const join = own(s, 'linejoin');
  if (join !== undefined && !LINEJOINS.includes(join)) fail('linejoin', `expected one of ${list(LINEJOINS)}`);
  if (join !== undefined && join !== STYLE_DEFAULTS.linejoin) out.linejoin = join;
  const dash = own(s, 'dash');
  if (dash !== undefined) {
    if (!Array.isArray(dash)) fail('dash', 'expected an array of dash and gap lengths');
    if (dash.length > LIMITS.maxDashes) fail('dash', `${dash.length} entries, more than the limit of ${LIMITS.maxDashes}`);
    const d = new Array(dash.length);
    let sum = 0;
    for (let i = 0; i < dash.length; i++) {
      const v = dash[i];
      if (typeof v !== 'number' || !Number.isFinite(v) || v < 0 || v > LIMITS.maxMagnitude) fail(`dash[${i}]`, 'expected a length from 0 to 1e9');
      sum += d[i] = v === 0 ? 0 : v;
    }
    // As in SVG: an all-zero list draws solid; an odd list is repeated to make it even.
    if (sum > 0) out.dash = d.length % 2 ? d.concat(d) : d;
  }
  const offset = own(s, 'dashOffset');
  if (offset !== undefined) {
    const v = readNumber(offset, 'dashOffset');
    if (out.dash && v !== 0) out.dashOffset = v;
  }
}

function readColour(v, field) {
  return v === undefined ? DEFAULT_STYLE[field] : readColourValue(v, field);
}

/** "none" or a hex colour, lower-cased. */
export function readColourValue(v, path) {
  if (v === 'none' || (typeof v === 'string' && HEX_COLOUR.test(v))) return v.toLowerCase();
  fail(path, 'expected "none" or a hex colour (#rgb, #rgba, #rrggbb or #rrggbbaa)');
}
