// The element walk of an SVG document: which elements draw, with what paint and under which
// transforms, as browsers decide it. The result is a tree of groups and shapes:
//   group { type: 'group', name, matrix, opacity, children }
//   shape { type: 'shape', name, d, matrix, paint }  (paint as style.js resolved; colours final)
// matrix is the element's own transform relative to its parent group (viewports and <use>
// offsets included). Nothing is followed outside the file: <use> takes local #id references only
// (x/y and transform applied; cycles and runaway nesting refused), <symbol> and <defs> content
// draws only through <use>, display="none" drops a subtree, visibility="hidden" a shape (a child
// may say visible again). What cannot come in is counted in `warnings` (a Map kind -> count).
// A generator: it yields now and then so that the caller can keep the page responsive.
import { specifiedValues } from './css.js';
import { computeStyle, INITIAL } from './style.js';
import { parseTransform, parseViewBox, viewBoxMatrix, parseLength, multiply, shapeToPath } from './geometry.js';
import { resolvePaint } from './paint.js';

export const SVG_NS = 'http://www.w3.org/2000/svg';
const SHAPES = new Set(['path', 'rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon']);
const CONTAINERS = new Set(['g', 'a', 'switch']);
// Not drawn where they stand (some draw through a reference, which is how they are read).
const NOT_DRAWN = new Set(['defs', 'symbol', 'clipPath', 'mask', 'marker', 'pattern', 'linearGradient', 'radialGradient',
  'filter', 'style', 'script', 'metadata', 'title', 'desc', 'stop', 'view', 'cursor', 'font', 'font-face', 'color-profile']);
const SKIPPED = new Map([['text', 'text'], ['image', 'image'], ['foreignObject', 'foreignObject'], ['video', 'media'], ['audio', 'media'],
  ['animate', 'animation'], ['animateTransform', 'animation'], ['animateMotion', 'animation'], ['set', 'animation']]);

/** Limits of the walk: element visits (with <use> expansions) and nesting depth. */
const WALK_LIMITS = Object.freeze({ maxVisits: 400_000, maxDepth: 200, maxUseDepth: 32 });

const count = (warnings, kind, n = 1) => warnings.set(kind, (warnings.get(kind) ?? 0) + n);

function nameOf(el) {
  const label = el.getAttribute('inkscape:label');
  if (label) return label.slice(0, 200);
  for (let c = el.firstElementChild; c; c = c.nextElementSibling) if (c.localName === 'title') { const t = c.textContent.trim(); if (t) return t.slice(0, 200); }
  const id = el.getAttribute('id');
  return id ? id.slice(0, 200) : null;
}

// The viewport of the root <svg>: a width and height (when given with a viewBox, the viewBox is
// scaled into them as browsers do); without them, user units are kept as they are.
function rootViewport(el) {
  const vb = parseViewBox(el.getAttribute('viewBox'));
  const w = parseLength(el.getAttribute('width')), h = parseLength(el.getAttribute('height'));
  if (vb && w > 0 && h > 0) return { matrix: viewBoxMatrix(vb, 0, 0, w, h, el.getAttribute('preserveAspectRatio') || ''), size: [vb[2], vb[3]], box: [0, 0, w, h] };
  if (vb) return { matrix: [1, 0, 0, 1, 0, 0], size: [vb[2], vb[3]], box: vb };
  const size = [w > 0 ? w : 300, h > 0 ? h : 150];
  return { matrix: [1, 0, 0, 1, 0, 0], size, box: [0, 0, size[0], size[1]] };
}

/**
 * Walk the document `dom` (from DOMParser). Returns (as the generator's return value)
 * { root: group, warnings, viewport: [x, y, w, h] } where viewport is the root's rectangle in
 * the coordinates the shapes come out in.
 */
export function* walkSvg(dom, sheet, { maxShapes = Infinity } = {}) {
  const root = dom.documentElement;
  const warnings = new Map();
  // References by id through the parser's own index (the first element with that id, as browsers resolve it).
  const byId = { get: (id) => dom.getElementById(id) };
  const ctx = { sheet, byId, warnings };
  const vp = rootViewport(root);
  const top = { type: 'group', name: null, matrix: vp.matrix, opacity: 1, children: [] };
  const rootStyle = computeStyle(specifiedValues(root, sheet), INITIAL, diagOf(vp.size));
  if (rootStyle.opacity < 1) top.opacity = rootStyle.opacity;
  // Work items: [element, parent group, parent style, viewport size, use chain, depth].
  const stack = [];
  const pushChildren = (el, group, style, size, uses, depth) => {
    const kids = el.children;
    for (let i = kids.length - 1; i >= 0; i--) stack.push([kids[i], group, style, size, uses, depth]);
  };
  if (rootStyle.display !== 'none') pushChildren(root, top, rootStyle, vp.size, null, 1);
  let visits = 0, shapes = 0;
  while (stack.length) {
    const [el, group, parentStyle, size, uses, depth] = stack.pop();
    if (++visits > WALK_LIMITS.maxVisits) { count(warnings, 'runaway'); break; }
    if ((visits & 31) === 0) yield visits;
    if (el.namespaceURI !== SVG_NS) continue; // editor data (Inkscape, Sketch): not drawing
    const tag = el.localName;
    if (NOT_DRAWN.has(tag)) continue;
    if (SKIPPED.has(tag)) { count(warnings, SKIPPED.get(tag)); continue; }
    if (!SHAPES.has(tag) && !CONTAINERS.has(tag) && tag !== 'svg' && tag !== 'use') continue;
    if (depth > WALK_LIMITS.maxDepth) { count(warnings, 'deep'); continue; }
    const style = computeStyle(specifiedValues(el, sheet), parentStyle, diagOf(size));
    if (style.display === 'none') { count(warnings, 'hidden'); continue; }
    if (style.clipPath) count(warnings, 'clipPath');
    if (style.mask) count(warnings, 'mask');
    if (style.filter) count(warnings, 'filter');
    const own = parseTransform(el.getAttribute('transform'));
    if (SHAPES.has(tag)) {
      // The stage background this app's export paints under the drawing is not a shape of it.
      if (tag === 'rect' && el.getAttribute('data-background') === 'scene' && el.parentElement === root) continue;
      if (style.visibility !== 'visible') { count(warnings, 'hidden'); continue; }
      const d = shapeToPath(el, size);
      if (!d) continue;
      if (style.markers && tag !== 'rect' && tag !== 'circle' && tag !== 'ellipse') count(warnings, 'marker');
      const paint = {
        fill: resolvePaint(style.fill, style, ctx, 'fill'),
        stroke: resolvePaint(style.stroke, style, ctx, 'stroke'),
        fillRule: style.fillRule, width: style.strokeWidth, opacity: style.opacity,
        fillOpacity: style.fillOpacity, strokeOpacity: style.strokeOpacity,
        linecap: style.linecap, linejoin: style.linejoin, dash: style.dash, dashOffset: style.dashOffset,
      };
      // Past the curves the document has room for, shapes are only counted (for the message).
      const paints = paint.fill !== 'none' || (paint.stroke !== 'none' && paint.width > 0);
      if (paints && ++shapes > maxShapes) { count(warnings, 'overflow'); continue; }
      group.children.push({ type: 'shape', name: nameOf(el), d, matrix: own, paint, tag });
      continue;
    }
    const g = { type: 'group', name: nameOf(el), matrix: own, opacity: style.opacity, children: [] };
    if (tag === 'use' && !g.name) { const t = (el.getAttribute('href') ?? el.getAttributeNS('http://www.w3.org/1999/xlink', 'href') ?? '').trim(); if (t.startsWith('#')) g.name = t.slice(1, 201); }
    group.children.push(g);
    if (tag === 'svg') {
      const v = viewport(el, size, el);
      g.matrix = multiply(own, v.matrix);
      pushChildren(el, g, style, v.size, uses, depth + 1);
    } else if (tag === 'use') {
      const target = useTarget(el, uses, ctx);
      if (!target) continue;
      const x = parseLength(el.getAttribute('x'), size[0]) || 0, y = parseLength(el.getAttribute('y'), size[1]) || 0;
      g.matrix = multiply(own, [1, 0, 0, 1, x, y]);
      const chain = { el: target, up: uses, depth: (uses?.depth ?? 0) + 1 };
      if (target.localName === 'symbol' || target.localName === 'svg') {
        // A symbol (or svg) referenced by <use> is a viewport sized by the use (100% by default).
        const v = viewport(target, size, el, true);
        const sg = { type: 'group', name: nameOf(target), matrix: multiply(parseTransform(target.getAttribute('transform')), v.matrix), opacity: 1, children: [] };
        const tStyle = computeStyle(specifiedValues(target, sheet), style, diagOf(size));
        if (tStyle.display === 'none') { count(warnings, 'hidden'); continue; }
        sg.opacity = tStyle.opacity;
        g.children.push(sg);
        pushChildren(target, sg, tStyle, v.size, chain, depth + 2);
      } else stack.push([target, g, style, size, chain, depth + 1]);
    } else if (tag === 'switch') {
      // The first child that would render; conditional attributes are taken as met.
      const first = [...el.children].find((c) => c.namespaceURI === SVG_NS && !NOT_DRAWN.has(c.localName));
      if (first) stack.push([first, g, style, size, uses, depth + 1]);
    } else pushChildren(el, g, style, size, uses, depth + 1);
  }
  return { root: top, warnings, viewport: vp.box };
}

const diagOf = ([w, h]) => Math.hypot(w, h) / Math.SQRT2;

// The viewport of a nested <svg> (x, y, width, height, viewBox, preserveAspectRatio), or of a
// <symbol> / <svg> drawn by <use> (`sizer` the use element, whose width and height win).
function viewport(el, size, sizer, viaUse = false) {
  const len = (e, n, of) => parseLength(e.getAttribute(n), of);
  const x = viaUse ? 0 : len(el, 'x', size[0]) || 0, y = viaUse ? 0 : len(el, 'y', size[1]) || 0;
  let w = viaUse ? len(sizer, 'width', size[0]) : NaN, h = viaUse ? len(sizer, 'height', size[1]) : NaN;
  if (!(w >= 0)) w = len(el, 'width', size[0]);
  if (!(h >= 0)) h = len(el, 'height', size[1]);
  if (!(w >= 0)) w = size[0];
  if (!(h >= 0)) h = size[1];
  const vb = parseViewBox(el.getAttribute('viewBox'));
  return { matrix: viewBoxMatrix(vb, x, y, w, h, el.getAttribute('preserveAspectRatio') || ''), size: vb ? [vb[2], vb[3]] : [w, h] };
}

// The element a <use> draws: a local #id only (nothing is ever fetched), not one of its own
// ancestors or a use already being expanded (a cycle), and not nested past maxUseDepth.
function useTarget(el, uses, { byId, warnings }) {
  const href = (el.getAttribute('href') ?? el.getAttributeNS('http://www.w3.org/1999/xlink', 'href') ?? '').trim();
  if (!href) return null;
  if (href[0] !== '#') { count(warnings, 'externalUse'); return null; }
  const target = byId.get(href.slice(1));
  if (!target || target.namespaceURI !== SVG_NS) { count(warnings, 'missingUse'); return null; }
  if ((uses?.depth ?? 0) >= WALK_LIMITS.maxUseDepth) { count(warnings, 'useCycle'); return null; }
  for (let up = el; up; up = up.parentElement) if (up === target) { count(warnings, 'useCycle'); return null; }
  for (let u = uses; u; u = u.up) if (u.el === target) { count(warnings, 'useCycle'); return null; }
  return target;
}
