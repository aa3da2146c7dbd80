// From the walk's tree (walk.js) to document curves and scene nodes.
//   A shape's subpaths become Bezier curves (svgpath.js), with its transform baked in exactly
//   (an affine map of a Bezier is the Bezier of the mapped points) and its stroke width and dashes
//   scaled by sqrt|det| of that map. A path of several subpaths, or filled by the even-odd rule,
//   becomes one node whose curves fill together with the path's fill-rule (holes stay holes).
//   A filled open subpath stays one open curve with its fill: the renderers fill open curves
//   as SVG does (closed by a straight line for the fill, the stroke left open).
//   mode 'groups': every <g>, <svg>, <use> and <symbol> becomes a node in the hierarchy; its
//   matrix becomes the node's translate, rotate and scale when it splits into them, else it is
//   baked into what lies below. Group opacity becomes node opacity. Drawing order is the
//   document's: shapes of a group after a child node go into a node of their own.
//   mode 'flat': every matrix and opacity is baked; only compound paths are nodes.
// Room: at most `room.curves` curves and `room.nodes` nodes are made; shapes past that are left
// out whole and counted (the caller says so). A generator that yields now and then.
import { parsePathData } from '../../splines/index.js';
import { IDENTITY, multiply, isIdentity, applyMatrix, decompose } from './geometry.js';

const MAX_MAGNITUDE = 1e9, MAX_WIDTH = 1000, MAX_DASHES = 64;

/** A Bezier curve with every point and handle mapped by the affine matrix m. */
export function transformCurve(curve, m) {
  if (isIdentity(m)) return curve;
  return { ...curve, keys: curve.keys.map((k) => ({ ...k, p: applyMatrix(m, k.p), in: applyMatrix(m, k.in), out: applyMatrix(m, k.out) })) };
}

const TAG_NAMES = new Map([['path', 'Path'], ['rect', 'Rectangle'], ['circle', 'Circle'], ['ellipse', 'Ellipse'], ['line', 'Line'], ['polyline', 'Polyline'], ['polygon', 'Polygon']]);
const round = (v) => +v.toPrecision(12);

function styleOf(p, scale, alpha) {
  const s = {
    stroke: p.stroke, fill: p.fill, width: Math.min(MAX_WIDTH, round(p.width * scale)),
    opacity: p.opacity * alpha, fillOpacity: p.fillOpacity, strokeOpacity: p.strokeOpacity,
    linecap: p.linecap, linejoin: p.linejoin,
  };
  if (p.dash) {
    s.dash = p.dash.slice(0, MAX_DASHES).map((d) => Math.min(MAX_MAGNITUDE, round(d * scale)));
    if (p.dashOffset) s.dashOffset = Math.max(-MAX_MAGNITUDE, Math.min(MAX_MAGNITUDE, round(p.dashOffset * scale)));
  }
  return s;
}

/** The curves of one shape under matrix m and extra opacity alpha: { curves, compound, error }. */
export function shapeCurves(shape, m, alpha = 1) {
  const p = shape.paint;
  if (p.fill === 'none' && (p.stroke === 'none' || !(p.width > 0))) return { curves: [], compound: false, blank: true };
  const r = parsePathData(shape.d);
  const scale = Math.sqrt(Math.abs(m[0] * m[3] - m[1] * m[2]));
  const style = styleOf(p, scale, alpha);
  const base = (shape.name || TAG_NAMES.get(shape.tag) || 'Path').slice(0, 190);
  const out = [];
  r.curves.forEach((c, i) => out.push({ ...c, name: r.curves.length > 1 ? `${base} ${i + 1}` : base, style }));
  const curves = out.map((c) => transformCurve(c, m));
  const ok = curves.every((c) => c.keys.every((k) => Math.abs(k.p[0]) <= MAX_MAGNITUDE && Math.abs(k.p[1]) <= MAX_MAGNITUDE
    && Math.abs(k.in[0]) <= MAX_MAGNITUDE && Math.abs(k.in[1]) <= MAX_MAGNITUDE && Math.abs(k.out[0]) <= MAX_MAGNITUDE && Math.abs(k.out[1]) <= MAX_MAGNITUDE));
  if (!ok) return { curves: [], compound: false, error: 'coordinates beyond 1e9', blank: false };
  return { curves, compound: r.curves.length > 1 || (p.fillRule === 'evenodd' && p.fill !== 'none'), fillRule: p.fillRule, error: r.error };
}

/**
 * The import plan of a tree: { curves, nodes, stats } where nodes are
 * { key, name, parent (key | null), curves (indices into curves), fillRule, matrix, opacity }.
 */
export function* planImport(root, { mode = 'groups', room = { curves: Infinity, nodes: Infinity } } = {}) {
  const curves = [], nodes = [];
  const stats = { shapes: 0, dropped: 0, blank: 0, pathErrors: [], badShapes: 0 };
  let groupCount = 0, work = 0;
  const newNode = (props) => {
    if (nodes.length >= room.nodes) return null;
    const n = { key: nodes.length, name: null, parent: null, curves: [], fillRule: null, matrix: IDENTITY, opacity: 1, ...props };
    nodes.push(n);
    return n;
  };
  function* visit(group, at, pending, alpha) {
    for (const child of group.children) {
      if (++work % 16 === 0) yield curves.length;
      if (child.type === 'shape') {
        const made = shapeCurves(child, multiply(pending, child.matrix), alpha);
        if (made.error) stats.pathErrors.push(made.error);
        if (made.blank) { stats.blank++; continue; }
        if (!made.curves.length) { stats.badShapes++; continue; }
        if (curves.length + made.curves.length > room.curves) { stats.dropped++; continue; }
        let owner = null;
        if (made.compound && at.single) {
          // A group around one compound path (<g><path fill-rule=.../></g>, as Figma and this
          // app's export write it) is one node: the group's, with the path's fill rule.
          owner = at.node;
          owner.fillRule = made.fillRule;
          owner.name ??= child.name;
        } else if (made.compound) {
          owner = newNode({ name: child.name || `${TAG_NAMES.get(child.tag) || 'Path'}`, parent: at.node?.key ?? null, fillRule: made.fillRule });
          if (!owner) { stats.dropped++; continue; }
          at.hasChildNode = true; at.run = null;
        } else if (at.node) {
          if (!at.hasChildNode) owner = at.node;
          else {
            at.run ??= newNode({ name: `${at.node.name} (shapes)`.slice(0, 200), parent: at.node.key });
            if (!at.run) { stats.dropped++; continue; }
            owner = at.run;
          }
        }
        for (const c of made.curves) { owner?.curves.push(curves.length); curves.push(c); }
        stats.shapes++;
      } else if (mode === 'groups') {
        const local = multiply(pending, child.matrix);
        const split = isIdentity(local) ? null : decompose(local);
        const fits = split && Math.abs(split.translate[0]) < MAX_MAGNITUDE / 2 && Math.abs(split.translate[1]) < MAX_MAGNITUDE / 2
          && Math.abs(split.scale[0]) < MAX_MAGNITUDE && Math.abs(split.scale[1]) < MAX_MAGNITUDE;
        const single = child.children.length === 1 && child.children[0].type === 'shape';
        const name = child.name || (single ? null : `Group ${++groupCount}`);
        const node = newNode({ name: name?.slice(0, 200) ?? null, parent: at.node?.key ?? null, matrix: fits ? local : IDENTITY, opacity: child.opacity });
        if (!node) { yield* visit(child, at, local, alpha * child.opacity); continue; }
        at.hasChildNode = true; at.run = null;
        yield* visit(child, { node, hasChildNode: false, run: null, single }, fits ? IDENTITY : local, 1);
        node.name ??= child.children[0]?.name || `Group ${++groupCount}`;
      } else {
        yield* visit(child, at, multiply(pending, child.matrix), alpha * child.opacity);
      }
    }
  }
  yield* visit(root, { node: null, hasChildNode: false, run: null }, root.matrix, root.opacity);
  return { curves, nodes: prune(nodes, curves), stats };
}

// Nodes with no curves below them are dropped; each kept node gets a pivot at the centre of what
// lies below it (in its own coordinates) and its channels from its matrix.
function prune(nodes, curves) {
  const box = nodes.map(() => null);
  const grow = (b, x, y) => (b ? [Math.min(b[0], x), Math.min(b[1], y), Math.max(b[2], x), Math.max(b[3], y)] : [x, y, x, y]);
  for (let i = nodes.length - 1; i >= 0; i--) {
    const n = nodes[i];
    let b = box[i];
    for (const ci of n.curves) for (const k of curves[ci].keys) { b = grow(b, k.p[0], k.p[1]); b = grow(b, k.in[0], k.in[1]); b = grow(b, k.out[0], k.out[1]); }
    box[i] = b;
    if (b && n.parent !== null) {
      let pb = box[n.parent];
      for (const [x, y] of [[b[0], b[1]], [b[2], b[1]], [b[0], b[3]], [b[2], b[3]]]) { const q = applyMatrix(n.matrix, [x, y]); pb = grow(pb, q[0], q[1]); }
      box[n.parent] = pb;
    }
  }
  const kept = nodes.filter((_, i) => box[i]);
  return kept.map((n) => {
    const b = box[n.key];
    const pivot = [round((b[0] + b[2]) / 2) + 0, round((b[1] + b[3]) / 2) + 0];
    const split = decompose(n.matrix) ?? { rotate: 0, scale: [1, 1], translate: [0, 0] };
    const [a, bb, c, d, e, f] = n.matrix;
    // world = T(translate) T(pivot) R S T(-pivot) = M  =>  translate = t + A pivot - pivot.
    const translate = [round(e + a * pivot[0] + c * pivot[1] - pivot[0]) + 0, round(f + bb * pivot[0] + d * pivot[1] - pivot[1]) + 0];
    return { ...n, pivot, translate, rotate: round(split.rotate) + 0, scale: split.scale.map((v) => round(v) + 0) };
  });
}
