// Reading an SVG file: only geometry is taken. The text is parsed by DOMParser into an inert
// document that is never inserted into the page, links are never followed, and only path data
// and basic shapes (rect, circle, ellipse, line, polyline, polygon) become curves, with the
// transforms of their ancestors applied exactly (an affine map of a Bezier is the Bezier of the
// mapped control points). An SVG written by Spline Studio carries its document in <metadata>.

const SKIP = new Set(['defs', 'clipPath', 'mask', 'symbol', 'marker', 'pattern', 'metadata', 'title', 'desc', 'style', 'script', 'foreignObject']);
const num = (el, name, dflt = 0) => { const v = parseFloat(el.getAttribute(name)); return Number.isFinite(v) ? v : dflt; };

/** { embedded: JSON text or null, paths: [{ d, matrix, name }] } from SVG text. Throws on bad XML. */
export function svgToPathData(text) {
  const dom = new DOMParser().parseFromString(text, 'image/svg+xml');
  const err = dom.querySelector('parsererror');
  if (err) throw new Error(`not a valid SVG file (${err.textContent.split('\n')[0].trim().slice(0, 160)})`);
  const root = dom.documentElement;
  if (root.localName !== 'svg') throw new Error(`not an SVG file (its root element is <${root.localName}>)`);
  const meta = [...dom.getElementsByTagName('metadata')].find((m) => m.getAttribute('data-format') === 'spline-studio' || m.id === 'spline-studio');
  if (meta) return { embedded: meta.textContent, paths: [] };
  const paths = [];
  const walk = (el, parent, inherited) => {
    if (SKIP.has(el.localName)) return;
    const m = multiply(parent, parseTransform(el.getAttribute('transform') || ''));
    const paint = paintOf(el, inherited);
    const d = shapeToPath(el);
    const title = [...el.children].find((c) => c.localName === 'title')?.textContent.trim();
    if (d) {
      const scale = Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2])) || 1;
      paths.push({ d, matrix: m, name: (title || el.getAttribute('id') || '').slice(0, 200) || null, style: { ...paint, width: Math.min(1000, paint.width * scale) } });
    }
    for (const child of el.children) walk(child, m, paint);
  };
  // SVG's own defaults: filled black, no stroke, width 1.
  walk(root, [1, 0, 0, 1, 0, 0], { fill: '#000000', stroke: 'none', width: 1 });
  return { embedded: null, paths };
}

const NAMED = { black: '#000000', white: '#ffffff', red: '#ff0000', green: '#008000', blue: '#0000ff', gray: '#808080', grey: '#808080', yellow: '#ffff00', orange: '#ffa500', purple: '#800080', currentcolor: '#000000' };

/** A colour as the document stores it (#rrggbb, #rgb or none), or undefined if not understood. */
export function parseColor(text) {
  const t = String(text).trim().toLowerCase();
  if (t === 'none' || t === 'transparent') return 'none';
  if (/^#([0-9a-f]{3}|[0-9a-f]{4}|[0-9a-f]{6}|[0-9a-f]{8})$/.test(t)) return t;
  if (NAMED[t]) return NAMED[t];
  const m = /^rgba?\(\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)/.exec(t);
  if (m) return `#${[m[1], m[2], m[3]].map((v) => Math.min(255, +v).toString(16).padStart(2, '0')).join('')}`;
  return undefined;
}

// Fill, stroke and stroke width from attributes and the style attribute, inherited downwards.
function paintOf(el, inherited) {
  const style = Object.fromEntries((el.getAttribute('style') || '').split(';').map((d) => d.split(':').map((x) => x.trim())).filter((d) => d.length === 2));
  const get = (name) => style[name] ?? el.getAttribute(name);
  const fill = get('fill') != null ? parseColor(get('fill')) : undefined;
  const stroke = get('stroke') != null ? parseColor(get('stroke')) : undefined;
  const width = parseFloat(get('stroke-width'));
  return {
    fill: fill ?? inherited.fill,
    stroke: stroke ?? inherited.stroke,
    width: Number.isFinite(width) && width >= 0 ? width : inherited.width,
  };
}

function shapeToPath(el) {
  switch (el.localName) {
    case 'path': return el.getAttribute('d') || null;
    case 'rect': {
      const x = num(el, 'x'), y = num(el, 'y'), w = num(el, 'width'), h = num(el, 'height');
      if (!(w > 0 && h > 0)) return null;
      let rx = num(el, 'rx', NaN), ry = num(el, 'ry', NaN);
      if (!Number.isFinite(rx)) rx = Number.isFinite(ry) ? ry : 0;
      if (!Number.isFinite(ry)) ry = rx;
      rx = Math.min(rx, w / 2); ry = Math.min(ry, h / 2);
      if (!(rx > 0 && ry > 0)) return `M${x} ${y}H${x + w}V${y + h}H${x}Z`;
      return `M${x + rx} ${y}H${x + w - rx}A${rx} ${ry} 0 0 1 ${x + w} ${y + ry}V${y + h - ry}A${rx} ${ry} 0 0 1 ${x + w - rx} ${y + h}H${x + rx}A${rx} ${ry} 0 0 1 ${x} ${y + h - ry}V${y + ry}A${rx} ${ry} 0 0 1 ${x + rx} ${y}Z`;
    }
    case 'circle': case 'ellipse': {
      const cx = num(el, 'cx'), cy = num(el, 'cy');
      const rx = el.localName === 'circle' ? num(el, 'r') : num(el, 'rx'), ry = el.localName === 'circle' ? rx : num(el, 'ry');
      if (!(rx > 0 && ry > 0)) return null;
      return `M${cx + rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy + ry}A${rx} ${ry} 0 0 1 ${cx - rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy - ry}A${rx} ${ry} 0 0 1 ${cx + rx} ${cy}Z`;
    }
    case 'line': return `M${num(el, 'x1')} ${num(el, 'y1')}L${num(el, 'x2')} ${num(el, 'y2')}`;
    case 'polyline': case 'polygon': {
      const pts = (el.getAttribute('points') || '').trim();
      if (!pts) return null;
      return `M${pts}${el.localName === 'polygon' ? 'Z' : ''}`;
    }
    default: return null;
  }
}

/** Matrix [a b c d e f] (SVG order) of a transform attribute; unknown parts are ignored. */
export function parseTransform(text) {
  let m = [1, 0, 0, 1, 0, 0];
  const re = /(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)/g;
  let match;
  while ((match = re.exec(text))) {
    const v = match[2].split(/[\s,]+/).filter(Boolean).map(Number);
    if (v.some((x) => !Number.isFinite(x))) continue;
    const rad = (deg) => (deg * Math.PI) / 180;
    let t;
    switch (match[1]) {
      case 'matrix': if (v.length === 6) t = v; break;
      case 'translate': t = [1, 0, 0, 1, v[0] ?? 0, v[1] ?? 0]; break;
      case 'scale': t = [v[0] ?? 1, 0, 0, v[1] ?? v[0] ?? 1, 0, 0]; break;
      case 'rotate': {
        const a = rad(v[0] ?? 0), c = Math.cos(a), s = Math.sin(a), cx = v[1] ?? 0, cy = v[2] ?? 0;
        t = multiply(multiply([1, 0, 0, 1, cx, cy], [c, s, -s, c, 0, 0]), [1, 0, 0, 1, -cx, -cy]);
        break;
      }
      case 'skewX': t = [1, 0, Math.tan(rad(v[0] ?? 0)), 1, 0, 0]; break;
      case 'skewY': t = [1, Math.tan(rad(v[0] ?? 0)), 0, 1, 0, 0]; break;
    }
    if (t) m = multiply(m, t);
  }
  return m;
}

export function multiply([a1, b1, c1, d1, e1, f1], [a2, b2, c2, d2, e2, f2]) {
  return [a1 * a2 + c1 * b2, b1 * a2 + d1 * b2, a1 * c2 + c1 * d2, b1 * c2 + d1 * d2, a1 * e2 + c1 * f2 + e1, b1 * e2 + d1 * f2 + f1];
}

const apply = ([a, b, c, d, e, f], [x, y]) => [a * x + c * y + e, b * x + d * y + f];

/** A bezier curve with every point and handle mapped by the affine matrix m. */
export function transformCurve(curve, m) {
  if (m.every((v, i) => v === [1, 0, 0, 1, 0, 0][i])) return curve;
  return { ...curve, keys: curve.keys.map((k) => ({ ...k, p: apply(m, k.p), in: apply(m, k.in), out: apply(m, k.out) })) };
}
