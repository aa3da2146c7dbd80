// The WebGL2 back end's vertex data for a frame's items, built when the items' shapes change
// (not when they move). Three regions in one buffer, each in paint order: the fill fans (for the
// stencil), the cover quads (a box over each fill), the stroke triangles (caps, joins and dashes:
// stroke.js, dash.js). Every vertex is
// (x, y, cx, cy, paint) in the item's local space: its point, the centre it is offset from (a
// stroke's: stroke.js; the point itself for fills) and its paint; a paint's matrix, colour, depth
// and widening (hairlines: webgl2.js) are per frame data.
// A fill whose contour tiles by a fan from its centroid (geometry.js `direct`) skips the stencil:
// its triangles go with the strokes, before them.
// A layer is what must be drawn in order: one fill and the strokes on it. Consecutive layers
// whose screen boxes do not overlap are drawn together (see webgl2.js).
import { curveGeometry, fillOf, skippedStroke, unionFlatBox as unionBox } from './geometry.js';
import { compoundCurves, compoundPaint } from './paths.js';
import { parseColor } from './color.js';
import { fillAlpha, strokeAlpha, movesWhole } from '../../doc/paint.js';

/** Floats a vertex: x, y, cx, cy, paint. */
export const VERTEX_FLOATS = 5;

// A paint's colour with the style's opacity multiplied into its alpha (per paint: src/doc/style.js).
const faded = (colour, k) => (colour && k < 1 ? [colour[0], colour[1], colour[2], colour[3] * k] : colour);

/** Layers of one item: [{ fills: [fan], direct, fillBox, fillColor, rule, strokes: [{ tris, color }], box }]. */
function layersOf(item, level, tolPx) {
  const curves = item.curves, skip = item.skip ?? null, out = [];
  const strokeOf = (c) => {
    const s = skip?.get(c.id);
    if (s && movesWhole(c)) return null; // drawn whole by the editor's overlay during a drag
    const g = curveGeometry(c, level, tolPx);
    const part = s ? skippedStroke(c, level, tolPx, s) : null;
    const tris = part ? part.tris : s ? null : g.stroke, centres = part ? part.centres : g.strokeCentres;
    const k = strokeAlpha(c.style);
    return tris && tris.length && k > 0 ? { tris, centres, half: c.style.width / 2, color: faded(parseColor(c.style.stroke), k), box: g.strokeBox } : null;
  };
  if (item.fillRule) {
    const by = compoundPaint(curves), k = by ? fillAlpha(by.style) : 0, list = k > 0 ? compoundCurves(curves, skip) : null;
    const geos = (list ?? []).map((c) => fillOf(c, level, tolPx)).filter((g) => g.fan);
    const strokes = curves.filter((c) => !c.hidden).map(strokeOf).filter(Boolean);
    const fillBox = unionBox(geos.map((g) => g.fillBox));
    const direct = geos.length === 1 ? geos[0].direct : null;
    out.push({ fills: direct ? [] : geos.map((g) => g.fan), direct, fillBox, fillColor: geos.length ? faded(parseColor(by.style.fill), k) : null, rule: item.fillRule, strokes,
      box: unionBox([fillBox, ...strokes.map((s) => s.box)]) });
  } else {
    for (const c of curves) {
      if (c.hidden) continue;
      const k = c.style.fill !== 'none' && !skip?.has(c.id) ? fillAlpha(c.style) : 0;
      const g = k > 0 ? fillOf(c, level, tolPx) : null;
      const filled = !!g?.fan;
      const s = strokeOf(c);
      if (!filled && !s) continue;
      const direct = filled ? g.direct : null;
      out.push({ fills: filled && !direct ? [g.fan] : [], direct, fillBox: filled ? g.fillBox : null, fillColor: filled ? faded(parseColor(c.style.fill), k) : null,
        rule: 'nonzero', strokes: s ? [s] : [], box: unionBox([filled ? g.fillBox : null, s?.box]) });
    }
  }
  return out;
}

/**
 * Pack items (with their levels) into { verts: Float32Array, layers, paints, regions }.
 * layers[k] = { item, rule, fan: [first, count], cover: [first, count], stroke: [first, count], box };
 * paints[p] = { item, color, half } in draw order (a layer's fill, then its strokes; half: a
 * stroke's half width in local units, 0 for a fill).
 */
export function buildPack(items, levels, tolPx) {
  const layers = [], paints = [];
  let fanN = 0, coverN = 0, strokeN = 0;
  const all = [];
  items.forEach((item, i) => {
    for (const L of layersOf(item, levels[i], tolPx)) {
      let fn = 0;
      for (const f of L.fills) fn += f.length / 2;
      const hasFill = fn > 0 && L.fillColor, direct = L.direct && L.fillColor ? L.direct : null;
      let sn = direct ? direct.length / 2 : 0;
      for (const s of L.strokes) sn += s.tris.length / 2;
      if (!hasFill && !sn) continue;
      const rec = { item: i, rule: L.rule, fan: [fanN, hasFill ? fn : 0], cover: [coverN, hasFill ? 6 : 0], stroke: [strokeN, sn], box: L.box };
      if (hasFill) { fanN += fn; coverN += 6; }
      strokeN += sn;
      layers.push(rec); all.push({ L, hasFill, direct });
    }
  });
  const verts = new Float32Array(VERTEX_FLOATS * (fanN + coverN + strokeN));
  const put = (tris, at, paint, centres = null) => {
    const C = centres ?? tris;
    for (let i = 0, k = VERTEX_FLOATS * at; i < tris.length; i += 2) {
      verts[k++] = tris[i]; verts[k++] = tris[i + 1]; verts[k++] = C[i]; verts[k++] = C[i + 1]; verts[k++] = paint;
    }
  };
  const coverBase = fanN, strokeBase = fanN + coverN;
  all.forEach(({ L, hasFill, direct }, k) => {
    const rec = layers[k];
    if (hasFill) {
      const p = paints.length;
      paints.push({ item: rec.item, color: L.fillColor, half: 0 });
      let at = rec.fan[0];
      for (const f of L.fills) { put(f, at, p); at += f.length / 2; }
      const [x0, y0, x1, y1] = L.fillBox;
      put([x0, y0, x1, y0, x0, y1, x0, y1, x1, y0, x1, y1], coverBase + rec.cover[0], p);
    }
    let at = strokeBase + rec.stroke[0];
    // A fill that tiles without overlaps is drawn with the strokes (at its own depth), no stencil.
    if (direct) { put(direct, at, paints.length); paints.push({ item: rec.item, color: L.fillColor, half: 0 }); at += direct.length / 2; }
    for (const s of L.strokes) { put(s.tris, at, paints.length, s.centres); paints.push({ item: rec.item, color: s.color, half: s.half }); at += s.tris.length / 2; }
  });
  return { verts, layers, paints, regions: { fan: 0, cover: coverBase, stroke: strokeBase } };
}
