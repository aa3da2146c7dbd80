// The SVG text of a document, written the way the import reads it back: a free curve is a
// <path>; a node is a <g data-node> with its own (parent-relative) matrix and opacity, nested as
// the node hierarchy is; a node with a fill rule whose curves share one stroke is ONE <path> of
// all its curves with that fill-rule (holes stay holes in any SVG reader); the paint fields are
// attributes (opacity, fill-opacity, stroke-opacity, caps, joins, dashes). The document itself
// goes in <metadata>, so this app reopens the file losslessly. For readers that do not know
// #rrggbbaa, a colour's alpha is written as fill-opacity / stroke-opacity (times the style's own),
// and the colour as #rrggbb. A cubic piece whose four points coincide (B-spline corners: a tripled
// key) draws nothing and is left out, so no zero-length `C` is written.
import { trimmedCurves } from '../../anim/trims.js';
import { nodePaint, paintedCurves } from '../../anim/paints.js';
import { poseTime } from '../../anim/pose.js';
import { toBeziers } from '../../splines/index.js';
import { nodesByCurve } from '../../doc/nodes.js';

const xml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const n = (v) => String(+(+v).toFixed(6) + 0);
const IDENTITY = [1, 0, 0, 1, 0, 0];
const MAX_NEST = 128; // levels of <g> (see writeTree)

/** A document colour as { color: '#rrggbb' | 'none', alpha } (format.md: #rgb, #rgba, #rrggbb, #rrggbbaa). */
export function splitColor(c) {
  const m = typeof c === 'string' ? /^#([0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i.exec(c.trim()) : null;
  if (!m) return { color: c, alpha: 1 };
  let h = m[1].toLowerCase();
  if (h.length <= 4) h = [...h].map((x) => x + x).join('');
  return { color: `#${h.slice(0, 6)}`, alpha: h.length === 8 ? parseInt(h.slice(6), 16) / 255 : 1 };
}

/** Path data of a curve, absolute M / C / Z; pieces that are a single point are left out. */
export function pathData(curve) {
  const all = toBeziers(curve);
  if (!all.length) return '';
  const pt = (p) => `${n(p[0])} ${n(p[1])}`;
  const parts = [`M${pt(all[0][0])}`];
  // Compared as written: a piece that rounds to one point would be a zero-length C in the file.
  for (const bz of all) {
    const [a, b, c, d] = bz.map(pt);
    if (a === b && a === c && a === d) continue;
    parts.push(`C${b} ${c} ${d}`);
  }
  if (curve.closed) parts.push('Z');
  return parts.join(' ');
}

const mul = ([a1, b1, c1, d1, e1, f1], [a2, b2, c2, d2, e2, f2]) =>
  [a1 * a2 + c1 * b2, b1 * a2 + d1 * b2, a1 * c2 + c1 * d2, b1 * c2 + d1 * d2, a1 * e2 + c1 * f2 + e1, b1 * e2 + d1 * f2 + f1];
function invert([a, b, c, d, e, f]) {
  const det = a * d - b * c;
  if (!Number.isFinite(det) || Math.abs(det) < 1e-300) return null;
  return [d / det, -b / det, -c / det, a / det, (c * f - d * e) / det, (b * e - a * f) / det];
}

/** A node's matrix from its stored channels: T(translate) T(pivot) R(rotate) S(scale) T(-pivot). */
export function localMatrix(node) {
  const r = (node.rotate * Math.PI) / 180, c = Math.cos(r), s = Math.sin(r);
  const [sx, sy] = node.scale, [px, py] = node.pivot, [tx, ty] = node.translate;
  const A = [c * sx, s * sx, -s * sy, c * sy];
  return [A[0], A[1], A[2], A[3], tx + px - (A[0] * px + A[2] * py), ty + py - (A[1] * px + A[3] * py)];
}

/** The paint attributes of a curve style (fill given separately, for compound paths). */
function paintAttrs(style, fill, { stroke = true } = {}) {
  const f = splitColor(fill), fo = f.alpha * (style.fillOpacity ?? 1);
  const a = [`fill="${xml(f.color)}"`];
  if (fill !== 'none' && fo < 1) a.push(`fill-opacity="${n(fo)}"`);
  if (stroke && style.stroke !== 'none' && style.width > 0) {
    const s = splitColor(style.stroke), so = s.alpha * (style.strokeOpacity ?? 1);
    a.push(`stroke="${xml(s.color)}"`, `stroke-width="${n(style.width)}"`, `stroke-linejoin="${style.linejoin ?? 'round'}"`, `stroke-linecap="${style.linecap ?? 'round'}"`);
    if (so < 1) a.push(`stroke-opacity="${n(so)}"`);
    if (style.dash?.length) a.push(`stroke-dasharray="${style.dash.map(n).join(' ')}"`);
    if (style.dash?.length && style.dashOffset) a.push(`stroke-dashoffset="${n(style.dashOffset)}"`);
  } else a.push('stroke="none"');
  if (style.opacity !== undefined && style.opacity < 1) a.push(`opacity="${n(style.opacity)}"`);
  return a.join(' ');
}

const curvePath = (c, fill = c.style.fill) =>
  `<path id="${xml(c.id)}" d="${pathData(c)}" ${paintAttrs(c.style, fill)}><title>${xml(c.name)}</title></path>`;

const STROKE_KEYS = ['stroke', 'width', 'strokeOpacity', 'linecap', 'linejoin', 'dashOffset', 'opacity'];
const sameStroke = (a, b) => STROKE_KEYS.every((k) => a[k] === b[k]) && String(a.dash ?? '') === String(b.dash ?? '');

// A compound node's body: one <path> when its curves share one stroke style (the compound fills
// every curve, open ones closed implicitly, in the first filled curve's paint, as SVG fills a
// path), else the fill as one path and each curve's stroke after it.
function compoundBody(node, curves) {
  const filled = curves.find((k) => k.style.fill !== 'none');
  const fill = filled ? filled.style.fill : 'none';
  const rule = node.shape.fillRule;
  const one = curves.every((k) => sameStroke(k.style, curves[0].style));
  const title = `<title>${xml(node.name)}</title>`;
  if (one) {
    const style = { ...curves[0].style, fillOpacity: filled?.style.fillOpacity, opacity: curves[0].style.opacity };
    return [`<path d="${curves.map((k) => pathData(k)).join(' ')}" fill-rule="${rule}" ${paintAttrs(style, fill)} data-curves="${xml(curves.map((k) => k.id).join(' '))}">${title}</path>`];
  }
  const body = [];
  if (filled) body.push(`<path d="${curves.map((k) => pathData(k)).join(' ')}" fill-rule="${rule}" ${paintAttrs({ ...filled.style }, fill, { stroke: false })}/>`);
  for (const k of curves) if (k.style.stroke !== 'none') body.push(curvePath(k, 'none'));
  return body;
}

/**
 * The SVG of `doc` on the page box { x, y, w, h }. pose (the animator's, at the playhead) gives
 * each node's world matrix, alpha and visibility; without it the stored channels are used.
 * background: a colour for a rectangle under everything (null or "none": transparent);
 * metadata: false leaves the document out (an export of part of it).
 */
export function writeSvg(doc, { x, y, w, h }, pose = null, { background = doc.scene?.background ?? null, metadata = true } = {}) {
  const nodeOf = nodesByCurve(doc);
  const nodes = doc.scene?.nodes ?? [];
  const byId = new Map(nodes.map((k) => [k.id, k]));
  const kids = new Map();
  for (const k of nodes) { const p = k.parent && byId.has(k.parent) ? k.parent : null; if (!kids.has(p)) kids.set(p, []); kids.get(p).push(k); }
  const drawn = (c) => !c.hidden && c.keys.length > 1;
  const curvesOf = new Map();
  const firstAt = new Map();
  doc.curves.forEach((c, i) => {
    const node = nodeOf.get(c.id);
    if (!node) return;
    if (!curvesOf.has(node.id)) curvesOf.set(node.id, []);
    if (drawn(c)) curvesOf.get(node.id).push(c);
    if (!firstAt.has(node.id)) firstAt.set(node.id, i);
  });
  // Every node reachable from a root, parents before children (a stack, not recursion: a valid
  // chain of 10,000 nodes would overflow the call stack).
  const reached = [];
  for (const stack = (kids.get(null) ?? []).slice().reverse(); stack.length;) {
    const k = stack.pop();
    reached.push(k);
    for (const c of kids.get(k.id) ?? []) stack.push(c);
  }
  // Where a subtree first draws, so siblings come out in drawing order: children before parents.
  const at = new Map();
  for (let i = reached.length - 1; i >= 0; i--) {
    const k = reached[i];
    let f = firstAt.get(k.id) ?? Infinity;
    for (const c of kids.get(k.id) ?? []) f = Math.min(f, at.get(c.id));
    at.set(k.id, f);
  }
  const byFirst = (list) => list.slice().sort((a, b) => at.get(a.id) - at.get(b.id));
  const world = (k) => pose?.[k.id]?.matrix ?? null;
  // A node's <g> holds its children's up to MAX_NEST levels; deeper, each node's <g> is a sibling
  // inside the deepest one, its matrix and opacity relative to it, in the same drawing order
  // (xmllint refuses 256 levels and Chromium a few thousand; this app's import reads 200).
  // Output is one flat list of lines: an empty group's opening line is taken back.
  const writeTree = (root, lines) => {
    // Frames: { k, world, alpha: the node's parent's; box: the open <g> it goes in, { world, alpha, depth } }.
    const stack = [{ k: root, world: IDENTITY, alpha: 1, box: { world: IDENTITY, alpha: 1, depth: 0 } }];
    while (stack.length) {
      const top = stack.pop();
      if (top.close) {
        if (!top.body && lines.length === top.start + 1) lines.length = top.start; else lines.push(top.close);
        continue;
      }
      const { k, box } = top, p = pose?.[k.id];
      if (k.hidden || (p && !p.visible)) continue;
      const alpha = p ? p.alpha : top.alpha * k.opacity;
      if (!(alpha > 0)) continue;
      const wm = world(k) ?? mul(top.world, localMatrix(k));
      const inv = invert(box.world);
      if (!inv) continue;
      const local = mul(inv, wm), localAlpha = box.alpha > 0 ? alpha / box.alpha : 0;
      // Trim paths at the playhead: the pieces the stage draws (anim/trims.js).
      // Animated paint at the playhead (anim/paints.js), before the trim, as frameOf does.
      const paint = pose ? nodePaint(doc, k.id, poseTime(pose)) : null;
      const own = paintedCurves(curvesOf.get(k.id) ?? [], paint), curves = p?.trim ? trimmedCurves(own, p.trim).filter(drawn) : own;
      const body = curves.length ? (k.shape.fillRule ? compoundBody(k, curves) : curves.map((c) => curvePath(c))) : [];
      const pad = '  '.repeat(box.depth + 1);
      const isId = local.every((v, i) => Math.abs(v - IDENTITY[i]) < 1e-12);
      const nest = box.depth + 1 < MAX_NEST;
      const start = lines.length;
      lines.push(`${pad}<g data-node="${xml(k.id)}"${isId ? '' : ` transform="matrix(${local.map(n).join(' ')})"`}${localAlpha < 1 ? ` opacity="${n(localAlpha)}"` : ''}><title>${xml(k.name)}</title>${body.join('')}`);
      const inner = nest ? { world: wm, alpha, depth: box.depth + 1 } : box;
      // Nested: the children go inside and the group closes after them. Flat: it closes now
      // (taken back when it has no body) and the children follow as its siblings.
      if (nest) stack.push({ close: `${pad}</g>`, start, body: body.length > 0 });
      else if (!body.length) lines.length = start; else lines.push(`${pad}</g>`);
      const children = byFirst(kids.get(k.id) ?? []);
      for (let i = children.length - 1; i >= 0; i--) stack.push({ k: children[i], world: wm, alpha, box: inner });
    }
    return lines;
  };
  // Top level in drawing order: free curves where they stand, root nodes where their subtree first draws.
  const items = [];
  doc.curves.forEach((c, i) => { if (!nodeOf.get(c.id) && drawn(c)) items.push([i, () => [`  ${curvePath(c)}`]]); });
  for (const k of kids.get(null) ?? []) items.push([at.get(k.id), () => writeTree(k, [])]);
  items.sort((a, b) => a[0] - b[0]);
  const out = items.flatMap(([, f]) => f());
  const b = background && background !== 'none' ? splitColor(background) : null;
  const bg = b && b.alpha > 0
    ? `  <rect data-background="scene" x="${n(x)}" y="${n(y)}" width="${n(w)}" height="${n(h)}" fill="${xml(b.color)}"${b.alpha < 1 ? ` fill-opacity="${n(b.alpha)}"` : ''}/>\n` : '';
  const meta = metadata ? `  <metadata id="spline-studio" data-format="spline-studio">${xml(JSON.stringify(doc))}</metadata>\n` : '';
  return `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="${n(x)} ${n(y)} ${n(w)} ${n(h)}" width="${n(w)}" height="${n(h)}">
${meta}${bg}${out.join('\n')}
</svg>
`;
}
