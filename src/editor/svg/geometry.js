// Geometry of SVG elements: basic shapes as path data, transform lists and viewports as
// matrices [a b c d e f] (SVG and Canvas2D order: (x, y) -> (a x + c y + e, b x + d y + f)),
// lengths with units, and the split of a matrix into the node channels translate, rotate, scale.

export const IDENTITY = Object.freeze([1, 0, 0, 1, 0, 0]);

export function multiply([a1, b1, c1, d1, e1, f1], [a2, b2, c2, d2, e2, f2]) {
  return [a1 * a2 + c1 * b2, b1 * a2 + d1 * b2, a1 * c2 + c1 * d2, b1 * c2 + d1 * d2, a1 * e2 + c1 * f2 + e1, b1 * e2 + d1 * f2 + f1];
}

export const isIdentity = (m) => m[0] === 1 && m[1] === 0 && m[2] === 0 && m[3] === 1 && m[4] === 0 && m[5] === 0;
export const applyMatrix = ([a, b, c, d, e, f], [x, y]) => [a * x + c * y + e, b * x + d * y + f];

const UNITS = new Map([['', 1], ['px', 1], ['pt', 4 / 3], ['pc', 16], ['mm', 96 / 25.4], ['cm', 96 / 2.54], ['in', 96], ['em', 16], ['ex', 8], ['q', 96 / 101.6]]);

/** A length in user units; `percentOf` is what 100% means; NaN when it is not a length. */
export function parseLength(text, percentOf = NaN) {
  if (text == null) return NaN;
  const m = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([a-zA-Z]*|%)\s*$/.exec(String(text));
  if (!m) return NaN;
  const v = parseFloat(m[1]);
  if (m[2] === '%') return (v / 100) * percentOf;
  const u = UNITS.get(m[2].toLowerCase());
  return u === undefined ? NaN : v * u;
}

/** Matrix of a transform attribute; an unreadable list is the identity (as browsers ignore it). */
export function parseTransform(text) {
  let m = [1, 0, 0, 1, 0, 0];
  if (!text) return m;
  const re = /\s*,?\s*(matrix|translate|scale|rotate|skewX|skewY)\s*\(([^)]*)\)/gy;
  let match, end = 0;
  const rad = (deg) => (deg * Math.PI) / 180;
  while ((match = re.exec(text))) {
    end = re.lastIndex;
    const v = match[2].trim() ? match[2].trim().split(/\s*,\s*|\s+/).map(Number) : [];
    if (v.some((x) => !Number.isFinite(x))) return [1, 0, 0, 1, 0, 0];
    let t = null;
    switch (match[1]) {
      case 'matrix': if (v.length === 6) t = v; break;
      case 'translate': if (v.length === 1 || v.length === 2) t = [1, 0, 0, 1, v[0], v[1] ?? 0]; break;
      case 'scale': if (v.length === 1 || v.length === 2) t = [v[0], 0, 0, v[1] ?? v[0], 0, 0]; break;
      case 'rotate': {
        if (v.length !== 1 && v.length !== 3) break;
        const a = rad(v[0]), c = Math.cos(a), s = Math.sin(a), cx = v[1] ?? 0, cy = v[2] ?? 0;
        t = multiply(multiply([1, 0, 0, 1, cx, cy], [c, s, -s, c, 0, 0]), [1, 0, 0, 1, -cx, -cy]);
        break;
      }
      case 'skewX': if (v.length === 1) t = [1, 0, Math.tan(rad(v[0])), 1, 0, 0]; break;
      case 'skewY': if (v.length === 1) t = [1, Math.tan(rad(v[0])), 0, 1, 0, 0]; break;
    }
    if (!t) return [1, 0, 0, 1, 0, 0];
    m = multiply(m, t);
  }
  if (text.slice(end).trim()) return [1, 0, 0, 1, 0, 0];
  return m;
}

/** The four numbers of a viewBox, or null when absent or unusable (then no scaling applies). */
export function parseViewBox(text) {
  if (!text) return null;
  const v = text.trim().split(/\s*,\s*|\s+/).map(Number);
  if (v.length !== 4 || !v.every(Number.isFinite) || !(v[2] > 0 && v[3] > 0)) return null;
  return v;
}

/** SVG 2 section 8.2: the matrix that maps viewBox `vb` into the viewport (x, y, w, h). */
export function viewBoxMatrix(vb, x, y, w, h, par = '') {
  if (!vb) return [1, 0, 0, 1, x, y];
  const [vx, vy, vw, vh] = vb;
  const [align = 'xMidYMid', meet = 'meet'] = String(par).trim().split(/\s+/).filter(Boolean);
  let sx = w / vw, sy = h / vh;
  if (align !== 'none') { const s = meet === 'slice' ? Math.max(sx, sy) : Math.min(sx, sy); sx = sy = s; }
  let tx = x - vx * sx, ty = y - vy * sy;
  if (align !== 'none') {
    if (align.includes('xMid')) tx += (w - vw * sx) / 2;
    if (align.includes('xMax')) tx += w - vw * sx;
    if (align.includes('YMid')) ty += (h - vh * sy) / 2;
    if (align.includes('YMax')) ty += h - vh * sy;
  }
  return [sx, 0, 0, sy, tx, ty];
}

/**
 * A matrix as node channels { rotate (degrees), scale: [sx, sy], translate: [e, f] } with
 * M = T(translate) · R(rotate) · S(scale), or null when it has skew (its columns are not
 * orthogonal) or is singular: then the caller bakes it into the curves.
 */
export function decompose([a, b, c, d, e, f]) {
  const sx = Math.hypot(a, b), det = a * d - b * c;
  if (!(sx > 0) || !Number.isFinite(det) || Math.abs(det) < 1e-12) return null;
  const sy = det / sx;
  // Orthogonal columns: (a, b) . (c, d) = 0, relative to their lengths.
  if (Math.abs(a * c + b * d) > 1e-9 * sx * Math.hypot(c, d)) return null;
  const rotate = (Math.atan2(b, a) * 180) / Math.PI;
  return { rotate: rotate === 0 ? 0 : rotate, scale: [sx, sy], translate: [e, f] };
}

const num = (el, name, dflt = 0, percentOf = NaN) => { const v = parseLength(el.getAttribute(name), percentOf); return Number.isFinite(v) ? v : dflt; };

/** Path data of a basic shape or <path> (null when it draws nothing). `vp` is [width, height] of the viewport. */
export function shapeToPath(el, vp = [100, 100]) {
  const diag = Math.hypot(vp[0], vp[1]) / Math.SQRT2;
  const X = (n, d = 0) => num(el, n, d, vp[0]), Y = (n, d = 0) => num(el, n, d, vp[1]);
  switch (el.localName) {
    case 'path': return el.getAttribute('d') || null;
    case 'rect': {
      const x = X('x'), y = Y('y'), w = X('width'), h = Y('height');
      if (!(w > 0 && h > 0)) return null;
      let rx = X('rx', NaN), ry = Y('ry', NaN);
      if (!(rx >= 0)) rx = ry >= 0 ? ry : 0;
      if (!(ry >= 0)) ry = rx;
      rx = Math.min(rx, w / 2); ry = Math.min(ry, h / 2);
      if (!(rx > 0 && ry > 0)) return `M${x} ${y}H${x + w}V${y + h}H${x}Z`;
      return `M${x + rx} ${y}H${x + w - rx}A${rx} ${ry} 0 0 1 ${x + w} ${y + ry}V${y + h - ry}A${rx} ${ry} 0 0 1 ${x + w - rx} ${y + h}H${x + rx}A${rx} ${ry} 0 0 1 ${x} ${y + h - ry}V${y + ry}A${rx} ${ry} 0 0 1 ${x + rx} ${y}Z`;
    }
    case 'circle': case 'ellipse': {
      const cx = X('cx'), cy = Y('cy');
      const rx = el.localName === 'circle' ? num(el, 'r', 0, diag) : X('rx'), ry = el.localName === 'circle' ? rx : Y('ry');
      if (!(rx > 0 && ry > 0)) return null;
      return `M${cx + rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy + ry}A${rx} ${ry} 0 0 1 ${cx - rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy - ry}A${rx} ${ry} 0 0 1 ${cx + rx} ${cy}Z`;
    }
    case 'line': return `M${X('x1')} ${Y('y1')}L${X('x2')} ${Y('y2')}`;
    case 'polyline': case 'polygon': {
      // Pairs of numbers; an odd last number is dropped, as browsers do.
      const v = (el.getAttribute('points') || '').match(/[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/g) ?? [];
      if (v.length < 4) return null;
      const pts = [];
      for (let i = 0; i + 1 < v.length; i += 2) pts.push(`${v[i]} ${v[i + 1]}`);
      return `M${pts.join('L')}${el.localName === 'polygon' ? 'Z' : ''}`;
    }
    default: return null;
  }
}
