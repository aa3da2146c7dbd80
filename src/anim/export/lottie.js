// Export to Lottie (bodymovin JSON, version 5): one shape layer per drawn node (and per run of
// free curves), a null layer per node that only carries children, a background layer. Pure:
//   exportLottie(doc) -> { json (an object, JSON.stringify it), notes: [string] }
//
// Transforms. A Lottie layer's matrix is T(p) · R(r) · S(s / 100) · T(-a) (anchor a, position p,
// scale in percent, rotation in degrees, clockwise on screen with y down, as ours), and a child
// layer's is its parent layer's times its own. Our node's local matrix is
// T(translate) · T(pivot) · R(rotate) · S(scale) · T(-pivot), so a = pivot, p = translate + pivot,
// r = rotate, s = 100 scale, and "parent" is the parent node's layer: the world matrices are equal.
// Position has separate dimensions (p.s: true) because our channels have their own tracks; the
// two scale channels share keyframe times in Lottie, so both are cut at the union of their key
// times (exact: de Casteljau). Lottie layers do not inherit opacity, and ours is per paint (a
// translucent stroke shows the fill under it), so the layer's opacity stays 100 and every fill and
// stroke carries the node's alpha (the product of its and its ancestors' opacities: exact when
// one of them is animated, baked otherwise) times its colour's alpha. (This also keeps clear of
// lottie-web 5.13's canvas renderer, which sets globalAlpha to a paint's opacity alone, dropping
// the layer's, when both are below 100.)
//
// Keyframes. A Lottie segment eases the normalised value by a cubic-bezier of normalised time,
// which is exactly our pieces (timeline-segments.js): bezier tracks keep their handles, hermite,
// catmull-rom, bspline and linear tracks are cubics in linear time (time controls at thirds), step
// tracks are hold keyframes ("h": 1). A piece that comes back to its start value is cut at its
// turning point (Lottie could not scale its easing). What Lottie cannot express is baked to one
// linear keyframe per frame and listed in `notes`: path tracks (position, and rotation with
// orient), opacities of several animated ancestors, opacity overshooting 0..1 (clamped by us).
// Loop and pingpong extrapolation are unrolled into copies of the keys (exact), also listed.
//
// Shapes. Each curve is one Lottie path of its exact Bezier form (toBeziers): vertices v, tangents
// i and o relative to their vertex, closed c. A curve with shape keys has an animated path: one
// keyframe per exact piece of its shape track, cut where the track's value crosses a shape key
// (shape-plan.js), so Lottie's linear blend of vertices and tangents with the piece's easing is
// our blend; baked to one keyframe per frame (and listed) where it cannot be. Paint order as the renderer's: a curve's fill, then
// its stroke; with a fill rule, the compound fill of the closed curves ("r": 1 nonzero, 2 even-odd)
// and then every stroke. Lottie draws the first item of a list on top, so lists are reversed.
// Trim paths: a trimmed node's paths each in a group with a trim (tm) item, exact keyframes of its
// trim channels (each curve on its own: Lottie's m 1, "Simultaneously" in After Effects' words;
// Lottie clamps start and end and wraps the offset as we do:
// splines/trim.js), baked per frame and listed for "as one path" over several curves.
// Animated paint (paints.js): a node's fill and stroke colour (c), width (w) and dash offset are
// exact keyframes where Lottie's interpolation is ours: an sRGB colour track of opaque keys (its
// pieces cut where the value crosses a key's place, as shape keys are: on each, c is the linear
// mix of the gamma-encoded components with the piece's easing) and width and dash offset tracks
// (their pieces; a width eased below 0, which we clamp, is baked). The rest is baked to one linear
// keyframe per frame, and listed: an OKLab colour (Lottie mixes in gamma-encoded sRGB, so the
// OKLab mix is kept by sampling it; between two frames the mixes differ by less than a level of
// 255 on the examples), colour keys with alpha, and the opacities (o is the product of the node's
// alpha, the colour's alpha and the paint's opacity). Which paints exist comes from the tracks,
// not from frame 0 (a fill that fades in from opacity 0 is there).
import { toBeziers } from '../../splines/index.js';
import { plan, rgba } from './scene-plan.js';
import { paintsOfCurves, fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf } from '../../doc/style.js';
import { easingOf, normalisable, splitPieceAtTime, cover } from './timeline-segments.js';
import { shapePieces } from './shape-plan.js';
import { trimWithin, trimOfIntervals } from '../../splines/trim.js';
import { curveAt } from '../shapes.js';
import { nodePaint, paintedCurves } from '../paints.js';

const PAINT_WORDS = { fill: 'fill colour', stroke: 'stroke colour', width: 'stroke width', fillOpacity: 'fill opacity', strokeOpacity: 'stroke opacity', dashOffset: 'dash offset' };
const paintWords = (paint) => Object.keys(paint).map((k) => PAINT_WORDS[k]).join(', ');

const round = (x) => (Math.abs(x) < 1e-300 ? 0 : x);

/** A Lottie path (sh) of a curve: { c, v, i, o }. */
export function lottiePath(curve) {
  const segs = toBeziers(curve), n = segs.length;
  if (!n) return null;
  const v = [], i = [], o = [];
  const closed = !!curve.closed;
  const count = closed ? n : n + 1;
  for (let k = 0; k < count; k++) {
    const p = k < n ? segs[k][0] : segs[n - 1][3];
    v.push([p[0], p[1]]);
    const out = k < n ? segs[k][1] : p;
    const prev = k > 0 ? segs[k - 1] : closed ? segs[n - 1] : null;
    const inn = prev ? prev[2] : p;
    o.push([round(out[0] - p[0]), round(out[1] - p[1])]);
    i.push([round(inn[0] - p[0]), round(inn[1] - p[1])]);
  }
  return { c: closed, v, i, o };
}

const still = (k) => ({ a: 0, k });
const TRANSFORM = () => ({ ty: 'tr', p: still([0, 0]), a: still([0, 0]), s: still([100, 100]), r: still(0), o: still(100), sk: still(0), sa: still(0), nm: 'Transform' });

// `opacity(a)`: the paint's opacity property for a colour of alpha a (the node's alpha times a).
const STILL_OPACITY = (a) => still(a * 100);
// Paint as the renderer draws it (src/doc/style.js): the colour's alpha times the curve's opacity
// and fill or stroke opacity; caps (lc 1 butt, 2 round, 3 square), joins (lj 1 miter, 2 round,
// 3 bevel; ml 4, SVG's limit) and dashes (d: dash, gap, ..., offset).
const CAPS = { butt: 1, round: 2, square: 3 }, JOINS = { miter: 1, round: 2, bevel: 3 };
// A property baked to one linear keyframe per frame (frame i at time i): values[i] an array.
const bakedProp = (values) => ({ a: 1, k: values.map((v, i) => (i + 1 < values.length
  ? { t: i, s: v, o: { x: v.map(() => 1 / 3), y: v.map(() => 1 / 3) }, i: { x: v.map(() => 2 / 3), y: v.map(() => 2 / 3) } }
  : { t: i, s: v })) });
// With animated paint `anim` ({ styles(style) -> the style at every frame, alpha(i) -> the node's
// alpha }), the colour, opacity, width and dash offset are baked per frame.
const colourOf = (c) => { const [r, g, b] = rgba(c) ?? [0, 0, 0]; return [r, g, b, 1]; };
function fillOf(style, rule, opacity = STILL_OPACITY, anim = null) {
  const cx = anim?.exact('fill') ?? null, at = anim && (anim.has('fill') || anim.has('fillOpacity')) ? anim.styles(style) : null;
  const [r, g, b, a] = rgba(style.fill) ?? [0, 0, 0, 0];
  // An exact colour track's keys are opaque: its opacity is the style's (and the node's alpha).
  return { ty: 'fl', nm: 'Fill', c: cx ?? (at && anim.has('fill') ? bakedProp(at.map((s) => colourOf(s.fill))) : still([r, g, b, 1])),
    o: at && !(cx && !anim.has('fillOpacity')) ? bakedProp(at.map((s, i) => [100 * anim.alpha(i) * (rgba(s.fill)?.[3] ?? 0) * fillAlpha(s)])) : opacity((cx ? 1 : a) * fillAlpha(style)), r: rule === 'evenodd' ? 2 : 1 };
}
function strokeOf(style, opacity = STILL_OPACITY, anim = null) {
  const at = anim ? anim.styles(style) : null, has = (k) => !!anim?.has(k);
  const [r, g, b, a] = rgba(style.stroke) ?? [0, 0, 0, 0];
  const ex = (k) => anim?.exact(k) ?? null, cx = ex('stroke');
  const out = { ty: 'st', nm: 'Stroke', c: cx ?? (has('stroke') ? bakedProp(at.map((s) => colourOf(s.stroke))) : still([r, g, b, 1])),
    o: (has('stroke') && !cx) || has('strokeOpacity') ? bakedProp(at.map((s, i) => [100 * anim.alpha(i) * (rgba(s.stroke)?.[3] ?? 0) * strokeAlpha(s)])) : opacity((cx ? 1 : a) * strokeAlpha(style)),
    w: ex('width') ?? (has('width') ? bakedProp(at.map((s) => [s.width])) : still(style.width)), lc: CAPS[capOf(style)], lj: JOINS[joinOf(style)], ml: 4 };
  const dash = dashOf(style);
  if (dash) {
    out.d = dash.map((v, i) => (i % 2 ? { n: 'g', nm: 'gap', v: still(v) } : { n: 'd', nm: 'dash', v: still(v) }));
    out.d.push({ n: 'o', nm: 'offset', v: ex('dashOffset') ?? (has('dashOffset') ? bakedProp(at.map((s) => [dashOffsetOf(s)])) : still(dashOffsetOf(style))) });
  }
  return out;
}
/** A curve's path property: still, or keyframes of its shape track (plan.shape). */
function pathProperty(P, curve) {
  const ch = P?.shape(curve) ?? null;
  if (!ch) return still(lottiePath(curve));
  if (ch.kind === 'static') return still(lottiePath(ch.curve));
  // Baked: the value of a piece is its frame's index, so each keyframe holds that frame's path.
  if (ch.kind === 'baked') return { a: 1, k: keyframes([bakedPieces(ch.samples.map((_, i) => i), P.fps)], P.fps, (v) => lottiePath(ch.samples[Math.round(v)])) };
  return { a: 1, k: keyframes([ch.pieces], P.fps, (v) => lottiePath(ch.at(v))) };
}

/** The shape items of a drawn item, top first. */
function shapesOf(item, opacity = STILL_OPACITY, P = null, trimOf = null, anim = null) {
  const path = (curve) => ({ ty: 'sh', nm: curve.name, ks: pathProperty(P, curve) });
  // A trimmed node's path is a group of its own with its trim (tm) after it: the trim acts on
  // the paths before it in its group, and the fill or stroke of the enclosing group paints the
  // trimmed path (fill follows the trim, as After Effects and our renderers do).
  const shapeOf = (curve) => {
    const tm = trimOf?.(curve);
    return tm ? { ty: 'gr', nm: `${curve.name} trimmed`, it: [path(curve), tm, TRANSFORM()] } : path(curve);
  };
  const groups = [];
  // With animated paint, which paints exist is the tracks' (anim.structure: the curves with an
  // opaque stand-in for every animated field), their values the frames'.
  const byId = anim ? new Map(item.curves.map((c) => [c.id, c])) : null;
  const real = (c) => byId?.get(c.id) ?? c;
  for (const paint of paintsOfCurves(anim ? anim.structure(item.curves) : item.curves, item.kind === 'node' ? item.node.shape.fillRule : null)) {
    if (paint.fill) {
      const paths = paint.fill.curves.map(real).filter((c) => toBeziers(c).length).map(shapeOf);
      if (paths.length) groups.push({ ty: 'gr', nm: paint.fill.curves.length > 1 ? 'Compound fill' : `${paint.fill.curves[0].name} fill`, it: [...paths, fillOf(real(paint.fill.by).style, paint.fill.rule, opacity, anim), TRANSFORM()] });
    } else {
      const c = real(paint.stroke.curve);
      if (toBeziers(c).length) groups.push({ ty: 'gr', nm: `${c.name} stroke`, it: [shapeOf(c), strokeOf(c.style, opacity, anim), TRANSFORM()] });
    }
  }
  return groups.reverse();
}

// ------------------------------------------------------------------ keyframes

const LINEAR_EASE = [1 / 3, 1 / 3, 2 / 3, 2 / 3];

/** Pieces of a baked channel: linear between the samples at frames i / fps. */
function bakedPieces(samples, fps) {
  const out = [];
  for (let i = 0; i + 1 < samples.length; i++) {
    const t0 = i / fps, t1 = (i + 1) / fps, v0 = samples[i], v1 = samples[i + 1];
    out.push({ t0, t1, v0, v1, x1: t0 + (t1 - t0) / 3, y1: v0 + (v1 - v0) / 3, x2: t1 - (t1 - t0) / 3, y2: v1 - (v1 - v0) / 3, linear: true });
  }
  if (samples.length === 1) out.push({ t0: 0, t1: 0, v0: samples[0], v1: samples[0], x1: 0, y1: samples[0], x2: 0, y2: samples[0], linear: true });
  return out;
}

/**
 * Keyframes from aligned piece lists (one per dimension, equal times): each keyframe holds the
 * start values s and the easing (o, i) of its piece, per dimension; the last one the end values.
 * A jump between pieces (loop seams, step keys) is a hold keyframe followed by one at the same
 * time. map(v, dim) turns a piece value into the property's value.
 */
function keyframes(dims, fps, map) {
  const n = dims[0].length, out = [];
  const at = (t) => t * fps;
  for (let j = 0; j < n; j++) {
    const ps = dims.map((d) => d[j]);
    const p = ps[0];
    const kf = { t: at(p.t0), s: ps.map((q, d) => map(q.v0, d)) };
    if (ps.some((q) => q.hold)) kf.h = 1;
    else {
      const e = ps.map((q) => (q.linear ? LINEAR_EASE : easingOf(q)));
      kf.o = { x: e.map((x) => x[0]), y: e.map((x) => x[1]) };
      kf.i = { x: e.map((x) => x[2]), y: e.map((x) => x[3]) };
    }
    out.push(kf);
    const next = j + 1 < n ? dims.map((d) => d[j + 1]) : null;
    const ends = ps.map((q, d) => map(q.hold ? q.v0 : q.v1, d));
    if (!next) { out.push({ t: at(p.t1), s: ps.map((q, d) => map(q.v1, d)) }); break; }
    const jump = ps.some((q, d) => Math.abs((q.hold ? q.v0 : q.v1) - next[d].v0) > 1e-12 * Math.max(1, Math.abs(next[d].v0)));
    if (jump && !kf.h) out.push({ t: at(p.t1), s: ends, h: 1 });
  }
  return out;
}

// Cut piece lists at the union of their times, so that every list has the same boundaries.
function align(lists) {
  const times = [...new Set(lists.flatMap((l) => l.flatMap((p) => [p.t0, p.t1])))].sort((a, b) => a - b);
  const merged = [];
  for (const t of times) if (!merged.length || t - merged[merged.length - 1] > 1e-9) merged.push(t);
  return lists.map((l) => {
    const out = [];
    for (let p of l) {
      for (const t of merged) {
        if (t > p.t0 + 1e-9 && t < p.t1 - 1e-9) { const [a, b] = splitPieceAtTime(p, t); out.push(a); p = b; }
      }
      out.push(p);
    }
    return out;
  });
}

const constantPieces = (value, duration) => [{ t0: 0, t1: duration, v0: value, v1: value, x1: duration / 3, y1: value, x2: 2 * duration / 3, y2: value }];

// A 1-D property: static, exact keyframes or baked keyframes.
function property1(ch, fps, map) {
  if (ch.kind === 'static') return still(map(ch.value));
  const pieces = ch.kind === 'baked' ? bakedPieces(ch.samples, fps) : normalisable(ch.pieces);
  const f = ch.kind === 'pieces' ? (v) => map(ch.factor * v + ch.offset) : map;
  return { a: 1, k: keyframes([pieces], fps, f) };
}

// ------------------------------------------------------------------ export

export function exportLottie(doc, { onProgress = null } = {}) {
  const P = plan(doc, { holdEnds: false, onProgress });
  const { fps, duration } = P;
  const w = doc.scene?.width ?? 1280, h = doc.scene?.height ?? 720;
  const op = duration * fps;
  const notes = P.notes;
  const layers = [];
  let nextInd = 1;
  const indOf = new Map();
  for (const node of P.nodes) indOf.set(node.id, nextInd++);

  const scaleProp = (node) => {
    const sx = P.channel(node, 'sx'), sy = P.channel(node, 'sy');
    if (sx.kind === 'static' && sy.kind === 'static') return still([100 * sx.value, 100 * sy.value, 100]);
    const asPieces = (ch) => (ch.kind === 'static' ? constantPieces(ch.value, duration)
      : ch.kind === 'baked' ? bakedPieces(ch.samples, fps) : normalisable(ch.pieces));
    let lists = [sx, sy].map(asPieces);
    // Both dimensions share keyframes: cut at the union of their times. Hold tracks without
    // padding may start and end at other times than each other: pad both over [0, duration].
    lists = lists.map((l) => pad(l, duration));
    lists = align(lists);
    const mixed = lists[0].length !== lists[1].length || lists[0].some((p, j) => !!p.hold !== !!lists[1][j].hold);
    if (mixed) {
      notes.push(`${node.name}: scale baked to ${P.frames + 1} keyframes (one scale channel steps, the other does not; Lottie’s two scale dimensions share their keyframes)`);
      const s = (k) => Array.from({ length: P.frames + 1 }, (_, i) => P.pose(i)[node.id].scale[k]);
      lists = [bakedPieces(s(0), fps), bakedPieces(s(1), fps)];
    }
    const k = keyframes(lists, fps, (v) => 100 * v).map((kf) => ({ ...kf, s: [...kf.s, 100], ...(kf.o ? { o: { x: [...kf.o.x, 1 / 3], y: [...kf.o.y, 1 / 3] }, i: { x: [...kf.i.x, 2 / 3], y: [...kf.i.y, 2 / 3] } } : {}) }));
    return { a: 1, k };
  };

  const transformOf = (node) => {
    const [px, py] = node.pivot;
    return {
      o: still(100),
      r: property1(P.channel(node, 'rotate'), fps, (v) => v),
      p: { s: true, x: property1(P.channel(node, 'x'), fps, (v) => v + px), y: property1(P.channel(node, 'y'), fps, (v) => v + py) },
      a: still([px, py, 0]),
      s: scaleProp(node),
    };
  };

  const layer = (ind, ty, nm, ks, extra = {}) => ({ ddd: 0, ind, ty, nm, sr: 1, ks, ao: 0, ip: 0, op: op + 1, st: 0, bm: 0, ...extra });
  const STILL_KS = () => ({ o: still(100), r: still(0), p: still([0, 0, 0]), a: still([0, 0, 0]), s: still([100, 100, 100]) });

  // Trim paths (tm) of a node's curves: "individually" (each on its own), one exact trim per path
  // (m 1, After Effects' "Simultaneously"; the node's trim channels as keyframes: s and e in
  // percent, o in degrees); "as one path" with several curves, each curve's share of the whole
  // path's trim baked per frame (the shares move with every curve's length), and said. (Lottie's
  // own "as one path", m 2, would need every path of the node in one group, but a node's fill
  // and each stroke are groups of their own: doc/paint.js's paint order.)
  const trimOfNode = (node, curves) => {
    if (!P.trimmed(node)) return null;
    const shown = curves.filter((c) => !c.hidden && toBeziers(c).length);
    const mode = node.trim?.mode ?? 'individually';
    if (mode !== 'simultaneously' || shown.length < 2) {
      const tm = { ty: 'tm', nm: 'Trim Paths', s: property1(P.channel(node, 'ts'), fps, (v) => 100 * v), e: property1(P.channel(node, 'te'), fps, (v) => 100 * v), o: property1(P.channel(node, 'to'), fps, (v) => 360 * v), m: 1 };
      return () => tm;
    }
    notes.push(`${node.name}: trim paths as one path baked to ${P.frames + 1} keyframes per curve (each curve's share of the whole path's trim)`);
    const per = Array.from({ length: P.frames + 1 }, (_, i) => {
      const t = i / fps, trim = P.pose(i)[node.id].trim;
      return trimWithin(shown.map((c) => curveAt(doc, c, t)), trim, 'simultaneously').map(trimOfIntervals);
    });
    const byId = new Map(shown.map((c, k) => [c.id, k]));
    return (curve) => {
      const k = byId.get(curve.id);
      if (k === undefined) return null;
      const baked = (f) => ({ kind: 'baked', samples: per.map((p) => f(p[k])) });
      return { ty: 'tm', nm: 'Trim Paths', s: property1(baked((x) => x.start), fps, (v) => 100 * v), e: property1(baked((x) => x.end), fps, (v) => 100 * v), o: property1(baked((x) => x.offset), fps, (v) => 360 * v), m: 1 };
    };
  };

  // Animated paint: the node's paint at every frame (paints.js), for fillOf and strokeOf.
  const paintOfNode = (node) => {
    const first = nodePaint(doc, node.id, 0);
    if (!first) return null;
    const per = Array.from({ length: P.frames + 1 }, (_, i) => nodePaint(doc, node.id, i / fps));
    const trackOf = (ch) => doc.animation.tracks.find((t) => t.node === node.id && t.channel === ch && t.keys.length) ?? null;
    const laid = (t) => (t.keys.length > 1 ? cover(t, 0, duration, { holdEnds: false, maxPieces: 4 * (P.frames + 1) }) : null);
    // Exact where Lottie's own interpolation is ours: an sRGB colour track of opaque keys (c
    // between keyframes is the linear mix of the gamma-encoded components with the piece's
    // easing: the track's pieces cut where its value crosses a key's place, as shape keys are),
    // a width or dash offset track that never goes below 0 / any (their pieces as keyframes).
    const exactColour = (field) => {
      const t = trackOf(field === 'fill' ? 'fill.color' : 'stroke.color');
      if (!t || t.interpolation !== 'srgb' || t.keys.some((k) => k.color.length !== 7)) return null;
      if (t.keys.length === 1) return still(colourOf(t.keys[0].color));
      const r = laid(t);
      if (!r) return null;
      const S = t.keys.length, cs = t.keys.map((k) => colourOf(k.color));
      const at = (v) => { const j = v <= 0 ? 0 : v >= S - 1 ? S - 2 : Math.floor(v), w = v - j; return [0, 1, 2].map((i) => Math.min(1, Math.max(0, (1 - w) * cs[j][i] + w * cs[j + 1][i]))).concat(1); };
      return { a: 1, k: keyframes([shapePieces(r.pieces, S)], fps, (v) => at(v)).map((kf) => ({ ...kf, s: kf.s[0] })) };
    };
    const exactNumber = (field) => {
      const t = trackOf(field === 'width' ? 'stroke.width' : 'dash.offset');
      if (!t) return null;
      if (t.keys.length === 1) return still(t.keys[0].value);
      const r = laid(t);
      if (!r) return null;
      const pieces = normalisable(r.pieces);
      if (field === 'width' && pieces.some((q) => Math.min(q.v0, q.v1, q.y1, q.y2) < 0)) return null; // an overshoot below 0 we clamp
      return { a: 1, k: keyframes([pieces], fps, (v) => v) };
    };
    const exact = { fill: exactColour('fill'), stroke: exactColour('stroke'), width: exactNumber('width'), dashOffset: exactNumber('dashOffset') };
    const baked = Object.keys(first).filter((k) => !exact[k]);
    if (baked.length) notes.push(`${node.name}: animated paint (${paintWords(Object.fromEntries(baked.map((k) => [k, 1])))}) baked to ${P.frames + 1} keyframes, one per frame${baked.includes('fill') || baked.includes('stroke') ? ' (colours mixed in OKLab at every frame; Lottie mixes in sRGB between frames)' : ''}`);
    const stand = {};
    for (const k of Object.keys(first)) stand[k] = k === 'fill' || k === 'stroke' ? '#000000' : k === 'width' ? 1 : k === 'dashOffset' ? 0 : 1;
    return {
      has: (k) => k in first,
      exact: (k) => exact[k] ?? null,
      styles: (style) => per.map((p) => ({ ...style, ...p })),
      alpha: (i) => P.pose(i)[node.id]?.alpha ?? 1,
      structure: (curves) => paintedCurves(curves, stand),
    };
  };
  const drawn = new Set();
  const painted = []; // bottom first
  for (const item of P.items) {
    if (item.kind === 'free') {
      const shapes = shapesOf(item, STILL_OPACITY, P);
      if (shapes.length) painted.push(layer(nextInd++, 4, item.curves.length > 1 ? 'Free curves' : item.curves[0].name, STILL_KS(), { shapes }));
      continue;
    }
    const node = item.node, parent = P.parentOf(node);
    const alpha = P.channel(node, 'alpha');
    const shapes = shapesOf(item, (a) => property1(alpha, fps, (v) => 100 * a * v), P, trimOfNode(node, item.curves), paintOfNode(node));
    drawn.add(node.id);
    painted.push(layer(indOf.get(node.id), 4, node.name, transformOf(node), { shapes, ...(parent ? { parent: indOf.get(parent.id) } : {}) }));
  }
  layers.push(...painted.reverse());
  // Nodes that draw nothing themselves still carry their children's transforms.
  for (const node of P.nodes) {
    if (drawn.has(node.id)) continue;
    const parent = P.parentOf(node);
    layers.push(layer(indOf.get(node.id), 3, node.name, transformOf(node), parent ? { parent: indOf.get(parent.id) } : {}));
  }
  const bg = doc.scene?.background;
  if (bg && bg !== 'none' && rgba(bg)) {
    const rect = { c: true, v: [[0, 0], [w, 0], [w, h], [0, h]], i: [[0, 0], [0, 0], [0, 0], [0, 0]], o: [[0, 0], [0, 0], [0, 0], [0, 0]] };
    layers.push(layer(nextInd++, 4, 'Background', STILL_KS(), { shapes: [{ ty: 'gr', nm: 'Background', it: [{ ty: 'sh', nm: 'Stage', ks: still(rect) }, fillOf({ fill: bg }, 'nonzero'), TRANSFORM()] }] }));
  }
  const json = { v: '5.7.4', fr: fps, ip: 0, op, w, h, nm: 'Spline Studio animation', ddd: 0, assets: [], layers, markers: [] };
  return { json, notes };
}

// Pieces padded with constants to cover [0, duration] (a hold track's pieces may start later and
// end earlier); the value held is the end's.
function pad(list, duration) {
  const out = list.slice();
  const first = out[0], last = out[out.length - 1];
  if (first.t0 > 0) out.unshift(constantPieces(first.v0, first.t0)[0]);
  if (last.t1 < duration) {
    const v = last.v1, t0 = last.t1, h = duration - t0;
    out.push({ t0, t1: duration, v0: v, v1: v, x1: t0 + h / 3, y1: v, x2: t0 + 2 * h / 3, y2: v });
  }
  return out;
}
