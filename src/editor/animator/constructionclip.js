// Construction clip (issue 16): a segment's de Casteljau construction as a scene of nodes and
// tracks, so that a teacher plays it and exports it with the existing exporters (video, GIF,
// Lottie, ...). t runs from 0 to 1 over `seconds` (3 s by default, rounded to whole frames),
// from time 0, and holds at 1 after. Pure: doc in, { doc, nodeId } out, one edit.
// The construction of the Bezier segment (A, B, C, D) at t: level 1 P, Q, R = lerps of the
// control points, level 2 S, T = lerps of those, the point X = lerp(S, T); the part of the curve
// traced so far is the left half of the subdivision at t, the Bezier (A, P, S, X) exactly.
// What the document model holds exactly, and how each part is made of it:
//   - the control polygon A B C D does not move: a plain curve.
//   - each moving point is a node (a small circle curve) whose translate.x and .y are Hermite
//     tracks with one segment over the clip: P, Q, R are linear in t, S and T quadratic, X cubic,
//     and a cubic Hermite segment with the polynomial's end values and end slopes IS that
//     polynomial (time = t * seconds), so the dots are exact at every time.
//   - the level 1 lines P-Q-R: a 3-key polyline whose points move linearly in t, so a shape
//     track of two shape keys (t = 0 and t = 1) with a linear track is exact at every time: a
//     shape track blends its shapes linearly by the track's value, here t itself.
//   - the level 2 line S-T and the traced curve (A, P, S, X) move with quadratic and cubic points,
//     which a linear blend of two shapes cannot follow: their shape tracks have one shape key per
//     frame (time i / fps, the construction at that t) with a linear track. Every frame the
//     studio shows and every exporter writes is at a time i / fps (docs/format.md), where these
//     are exact; between frames (which nothing draws) they are the linear blend.
// Trim paths would draw the traced curve as a growing part of one path; shape keys of the
// subdivided segment are exact at every frame and need nothing new in the format (as After
// Effects users build such constructions from path keyframes).
import { deCasteljau } from '../../splines/index.js';
import { makeCurve, curvesOver, nodesOver, tracksOver } from '../../doc/document.js';
import { makeNode } from '../../doc/nodes.js';
import { newTrackId } from '../../doc/tracks.js';
import { SHAPE_CHANNEL } from '../../doc/shapekeys.js';
import { LIMITS } from '../../limits.js';

export const CLIP_SECONDS = 3;
// The canvas construction's colours (editor/canvas.js COLORS), so the clip looks like the canvas.
const STYLE = {
  polygon: { stroke: '#94a3b8', fill: 'none', width: 1.5 },
  level1: { stroke: '#2563eb', fill: 'none', width: 1.5 },
  level2: { stroke: '#7c3aed', fill: 'none', width: 1.5 },
  traced: { stroke: '#dc2626', fill: 'none', width: 3 },
};
const DOTS = [
  ['P', 'level1', 0, '#2563eb'], ['Q', 'level1', 1, '#2563eb'], ['R', 'level1', 2, '#2563eb'],
  ['S', 'level2', 0, '#7c3aed'], ['T', 'level2', 1, '#7c3aed'], ['P(t)', 'point', 0, '#dc2626'],
];
const KAPPA = 0.5522847498307936; // 4 (sqrt 2 - 1) / 3: a circle's Bezier handles

const lerp = (a, b, t) => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
const corner = (p) => ({ p: [p[0], p[1]], in: [p[0], p[1]], out: [p[0], p[1]], continuity: 'C0' });

/** The point `name` of the construction at t, with its derivative by t (exact, by the polynomial's form). */
function pointAndRate(bez, level, k, t) {
  const [A, B, C, D] = bez, G = [A, B, C, D];
  const diff = (p, q, f) => [f * (q[0] - p[0]), f * (q[1] - p[1])];
  if (level === 'level1') return { p: lerp(G[k], G[k + 1], t), d: diff(G[k], G[k + 1], 1) };
  if (level === 'level2') {
    // The quadratic Bezier (G_k, G_k+1, G_k+2): derivative 2 ((1 - t)(G_k+1 - G_k) + t (G_k+2 - G_k+1)).
    const a = G[k], b = G[k + 1], c = G[k + 2];
    return { p: lerp(lerp(a, b, t), lerp(b, c, t), t), d: lerp(diff(a, b, 2), diff(b, c, 2), t) };
  }
  const dc = deCasteljau(bez, t);
  return { p: dc.point, d: diff(dc.level2[0], dc.level2[1], 3) }; // B'(t) = 3 (T - S)
}

/** The keys of the moving curves at t. */
function shapesAt(bez, t) {
  const dc = deCasteljau(bez, t);
  return {
    level1: dc.level1.map(corner),
    level2: dc.level2.map(corner),
    traced: [{ p: bez[0].slice(), in: bez[0].slice(), out: dc.level1[0], continuity: 'C0' }, { p: dc.point, in: dc.level2[0], out: dc.point.slice(), continuity: 'C0' }],
  };
}

function circleKeys(r) {
  const h = KAPPA * r;
  return [[r, 0, 0, h], [0, r, -h, 0], [-r, 0, 0, -h], [0, -r, h, 0]].map(([x, y, dx, dy]) => ({ p: [x, y], in: [x - dx, y - dy], out: [x + dx, y + dy], continuity: 'C1' }));
}

/**
 * `doc` with the construction of the Bezier segment `bez` (four world points) added on top of
 * the scene under one group node named `name`: { doc, nodeId, seconds }. `dotRadius` in world
 * units. Throws a RangeError saying why when it cannot be added (a limit of the document).
 */
export function constructionClip(doc, bez, { name = 'Construction clip', seconds = CLIP_SECONDS, dotRadius = 3 } = {}) {
  if (!Array.isArray(bez) || bez.length !== 4 || !bez.every((p) => Number.isFinite(p?.[0]) && Number.isFinite(p?.[1]))) {
    throw new RangeError('the segment needs four finite control points');
  }
  const fps = doc.animation.fps, frames = Math.max(1, Math.round(seconds * fps)), T = frames / fps;
  const over = curvesOver(doc.curves.length + 4 + DOTS.length) ?? nodesOver(doc.scene.nodes.length + 5 + DOTS.length)
    ?? tracksOver(doc.animation.tracks.length + 3 + 2 * DOTS.length);
  if (over) throw new RangeError(over);
  if ((frames + 1) * 2 > LIMITS.maxKeys) throw new RangeError(`a clip of ${frames + 1} frames needs more shape keys than a track holds`);
  let d = doc;
  const addCurve = (curveName, keys, style, closed = false) => {
    const c = makeCurve(d, { type: 'bezier', name: curveName, keys, style, closed });
    d = { ...d, curves: [...d.curves, c] };
    return c.id;
  };
  const addNode = (nodeName, curveIds, parent) => { const r = makeNode(d, curveIds, { name: nodeName, parent }); d = r.doc; return r.id; };
  const addTrack = (track) => { d = { ...d, animation: { ...d.animation, tracks: [...d.animation.tracks, { id: newTrackId(d), extrapolate: 'hold', ...track }] } }; };

  const group = addNode(name, [], null);
  addNode('Control polygon', [addCurve(`${name}: control polygon`, bez.map(corner), STYLE.polygon)], group);
  const at0 = shapesAt(bez, 0), at1 = shapesAt(bez, 1);
  const lines1 = addCurve(`${name}: level 1`, at0.level1, STYLE.level1);
  addNode('Level 1', [lines1], group);
  const lines2 = addCurve(`${name}: level 2`, at0.level2, STYLE.level2);
  addNode('Level 2', [lines2], group);
  const traced = addCurve(`${name}: traced curve`, at0.traced, STYLE.traced);
  addNode('Traced curve', [traced], group);
  // Level 1 moves linearly in t: two shapes, blended by the linear track's value t.
  addTrack({ curve: lines1, channel: SHAPE_CHANNEL, type: 'linear', keys: [{ time: 0, value: 0, continuity: 'C0', shape: at0.level1 }, { time: T, value: 1, continuity: 'C0', shape: at1.level1 }] });
  // Level 2 and the traced curve: one shape per frame.
  const perFrame = (id, part) => addTrack({ curve: id, channel: SHAPE_CHANNEL, type: 'linear', keys: Array.from({ length: frames + 1 }, (_, i) => ({ time: i / fps, value: i, continuity: 'C0', shape: shapesAt(bez, i / frames)[part] })) });
  perFrame(lines2, 'level2');
  perFrame(traced, 'traced');
  // The dots: a circle each, moved by exact cubic Hermite tracks (slopes per second = d/dt / T).
  for (const [dotName, level, k, color] of DOTS) {
    const id = addNode(dotName, [addCurve(`${name}: ${dotName}`, circleKeys(dotRadius), { stroke: '#ffffff', fill: color, width: 1 }, true)], group);
    const a = pointAndRate(bez, level, k, 0), b = pointAndRate(bez, level, k, 1);
    for (const axis of [0, 1]) {
      addTrack({ node: id, channel: axis ? 'translate.y' : 'translate.x', type: 'hermite', keys: [
        { time: 0, value: a.p[axis], in: a.d[axis] / T, out: a.d[axis] / T, continuity: 'C1' },
        { time: T, value: b.p[axis], in: b.d[axis] / T, out: b.d[axis] / T, continuity: 'C1' },
      ] });
    }
    // The node's stored place is where the dot starts (its pivot is the circle's centre, [0, 0]).
    d = { ...d, scene: { ...d.scene, nodes: d.scene.nodes.map((n) => (n.id === id ? { ...n, translate: [a.p[0], a.p[1]] } : n)) } };
  }
  if (d.animation.duration < T) d = { ...d, animation: { ...d.animation, duration: T } };
  return { doc: d, nodeId: group, seconds: T };
}
