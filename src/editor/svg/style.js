// Computed paint of an SVG element from its specified values (css.js) and its parent's computed
// paint, as SVG 2 and CSS define them: inherited properties fall back to the parent's value,
// the others to their initial value; "inherit" takes the parent's; an unreadable value is
// ignored (the parent's or the initial value stands). currentColor stays a keyword until a shape
// paints with it, so a child with its own `color` gets that colour (CSS Color 4).
import { parseColor } from './colors.js';
import { parseLength } from './geometry.js';

/** The root's inherited paint: SVG's initial values (filled black, no stroke, width 1, butt, miter). */
export const INITIAL = Object.freeze({
  fill: Object.freeze({ kind: 'color', color: '#000000' }),
  stroke: Object.freeze({ kind: 'none' }),
  fillOpacity: 1, strokeOpacity: 1, fillRule: 'nonzero', strokeWidth: 1,
  linecap: 'butt', linejoin: 'miter', dash: null, dashOffset: 0,
  color: '#000000', visibility: 'visible', markers: false,
  // Not inherited: reset on every element.
  display: 'inline', opacity: 1, clipPath: false, mask: false, filter: false,
});

const NONE = Object.freeze({ kind: 'none' });
const CURRENT = Object.freeze({ kind: 'current' });

/** A paint value: { kind: 'none' | 'current' | 'color' | 'url' }, or null when unreadable. */
export function parsePaint(text, color) {
  const t = text.trim();
  const url = /^url\(\s*(['"]?)#([^'")\s]+)\1\s*\)\s*(.*)$/i.exec(t);
  if (url) {
    const fallback = url[3] ? parsePaint(url[3], color) : null;
    return { kind: 'url', id: url[2], fallback: fallback?.kind === 'url' ? null : fallback };
  }
  if (/^url\(/i.test(t)) return { kind: 'url', id: null, fallback: null }; // not a local reference: never followed
  const low = t.toLowerCase();
  if (low === 'none') return NONE;
  if (low === 'currentcolor') return CURRENT;
  if (low === 'context-fill' || low === 'context-stroke') return NONE;
  const c = parseColor(low, color);
  return c === undefined ? null : c === 'none' ? NONE : { kind: 'color', color: c };
}

function opacity(text) {
  const t = text.trim();
  const v = t.endsWith('%') ? parseFloat(t) / 100 : Number(t);
  return Number.isFinite(v) ? Math.min(1, Math.max(0, v)) : null;
}

function dashArray(text, diag) {
  const t = text.trim();
  if (t.toLowerCase() === 'none') return { value: null };
  const parts = t.split(/\s*,\s*|\s+/).filter(Boolean);
  const v = parts.map((p) => parseLength(p, diag));
  // A negative or unreadable entry makes the whole list invalid: SVG then draws a solid line.
  if (!v.length || v.some((x) => !(x >= 0))) return { value: null };
  return { value: v.reduce((a, b) => a + b, 0) > 0 ? v : null };
}

const KEYWORDS = new Map([
  ['fill-rule', ['nonzero', 'evenodd']],
  ['stroke-linecap', ['butt', 'round', 'square']],
  ['stroke-linejoin', ['miter', 'round', 'bevel', 'miter-clip', 'arcs']],
  ['visibility', ['visible', 'hidden', 'collapse']],
]);
const keyword = (prop, text) => { const t = text.trim().toLowerCase(); return KEYWORDS.get(prop).includes(t) ? t : null; };
const on = (text) => text.trim().toLowerCase() !== 'none';

/**
 * The computed paint of an element: `spec` its specified values (Map), `parent` its parent's
 * computed paint, `diag` the viewport's normalised diagonal (what 100% of a stroke width is).
 */
export function computeStyle(spec, parent, diag) {
  const plain = parent.display === 'inline' && parent.opacity === 1 && !parent.clipPath && !parent.mask && !parent.filter;
  // Nothing specified: the parent's inherited values, shared (most elements of a large file).
  if (!spec.size && plain) return parent;
  const out = { ...parent, display: 'inline', opacity: 1, clipPath: false, mask: false, filter: false };
  if (!spec.size) return out;
  const get = (prop) => { const v = spec.get(prop); return v === undefined || v.trim().toLowerCase() === 'inherit' ? undefined : v; };
  let v;
  if ((v = get('color')) !== undefined) { const c = parseColor(v, parent.color); if (c !== undefined) out.color = c === 'none' ? '#00000000' : c; }
  if ((v = get('fill')) !== undefined) out.fill = parsePaint(v, out.color) ?? parent.fill;
  if ((v = get('stroke')) !== undefined) out.stroke = parsePaint(v, out.color) ?? parent.stroke;
  if ((v = get('fill-opacity')) !== undefined) out.fillOpacity = opacity(v) ?? parent.fillOpacity;
  if ((v = get('stroke-opacity')) !== undefined) out.strokeOpacity = opacity(v) ?? parent.strokeOpacity;
  if ((v = get('opacity')) !== undefined) out.opacity = opacity(v) ?? 1;
  if ((v = get('fill-rule')) !== undefined) out.fillRule = keyword('fill-rule', v) ?? parent.fillRule;
  if ((v = get('stroke-linecap')) !== undefined) out.linecap = keyword('stroke-linecap', v) ?? parent.linecap;
  if ((v = get('stroke-linejoin')) !== undefined) {
    const j = keyword('stroke-linejoin', v);
    out.linejoin = j === 'miter-clip' || j === 'arcs' ? 'miter' : j ?? parent.linejoin;
  }
  if ((v = get('stroke-width')) !== undefined) { const w = parseLength(v, diag); out.strokeWidth = w >= 0 ? w : parent.strokeWidth; }
  if ((v = get('stroke-dasharray')) !== undefined) out.dash = dashArray(v, diag).value;
  if ((v = get('stroke-dashoffset')) !== undefined) { const o = parseLength(v, diag); out.dashOffset = Number.isFinite(o) ? o : parent.dashOffset; }
  if ((v = get('visibility')) !== undefined) out.visibility = keyword('visibility', v) ?? parent.visibility;
  if (spec.has('marker-start') || spec.has('marker-mid') || spec.has('marker-end')) {
    out.markers = ['marker-start', 'marker-mid', 'marker-end'].some((k) => { const m = get(k); return m === undefined ? parent.markers : on(m); });
  }
  if ((v = get('display')) !== undefined && v.trim().toLowerCase() === 'none') out.display = 'none';
  if ((v = get('clip-path')) !== undefined) out.clipPath = on(v);
  if ((v = get('mask')) !== undefined) out.mask = on(v);
  if ((v = get('filter')) !== undefined) out.filter = on(v);
  return out;
}
