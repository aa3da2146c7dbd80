// A fill or stroke paint as the document stores it ("none" or a hex colour). A gradient is
// replaced by its first stop's colour (following href chains to the gradient that has the
// stops), a pattern or a missing reference by its fallback colour or nothing; each is counted,
// so the import message names it.
import { specifiedValues } from './css.js';
import { parseColor, rgbaToColor } from './colors.js';

const count = (warnings, kind) => warnings.set(kind, (warnings.get(kind) ?? 0) + 1);

/** paint: { kind } from style.js; style: the element's computed style; which: 'fill' | 'stroke'. */
export function resolvePaint(paint, style, ctx, which) {
  switch (paint.kind) {
    case 'none': return 'none';
    case 'color': return paint.color;
    case 'current': return style.color;
    case 'url': {
      const target = paint.id ? ctx.byId.get(paint.id) : null;
      const tag = target?.localName;
      if (tag === 'linearGradient' || tag === 'radialGradient') {
        count(ctx.warnings, `gradient-${which}`);
        return firstStop(target, ctx, style.color);
      }
      const fallback = paint.fallback ? resolvePaint(paint.fallback, style, ctx, which) : 'none';
      count(ctx.warnings, tag === 'pattern' ? `pattern-${which}` : `missingPaint-${which}`);
      return fallback;
    }
    default: return 'none';
  }
}

// The colour of a gradient's first stop (stop-color times stop-opacity), or "none" without stops.
function firstStop(gradient, ctx, current) {
  const seen = new Set();
  for (let g = gradient; g && !seen.has(g) && seen.size < 32; ) {
    seen.add(g);
    const stop = [...g.children].find((c) => c.localName === 'stop');
    if (stop) {
      const spec = specifiedValues(stop, ctx.sheet);
      const c = parseColor(spec.get('stop-color') ?? 'black', current) ?? '#000000';
      const t = (spec.get('stop-opacity') ?? '1').trim();
      const op = Math.min(1, Math.max(0, t.endsWith('%') ? parseFloat(t) / 100 : Number(t)));
      if (c === 'none') return 'none';
      const alpha = (c.length === 9 ? parseInt(c.slice(7), 16) / 255 : 1) * (Number.isFinite(op) ? op : 1);
      return rgbaToColor(parseInt(c.slice(1, 3), 16), parseInt(c.slice(3, 5), 16), parseInt(c.slice(5, 7), 16), alpha);
    }
    const href = (g.getAttribute('href') ?? g.getAttributeNS('http://www.w3.org/1999/xlink', 'href') ?? '').trim();
    g = href.startsWith('#') ? ctx.byId.get(href.slice(1)) : null;
  }
  return 'none';
}
