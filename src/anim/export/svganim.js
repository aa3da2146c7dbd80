// Export to one self-contained animated SVG (SMIL: <animateTransform> and <animate> with keyTimes
// and keySplines), which plays by itself in a browser. Pure:
//   exportAnimatedSvg(doc) -> { svg (text), notes: [string] }
//
// Hierarchy. Each drawn node is a chain of nested <g>, one run per node from the root down, so the
// paint order stays the renderer's (a node is drawn where its first curve stands, which nested
// subtrees could not keep). A node's run is its world formula read left to right:
// translate(translate.x + pivot.x, 0) translate(0, translate.y + pivot.y) rotate(r) scale(sx, 1)
// scale(1, sy) translate(-pivot): static factors go into a group's transform attribute, each
// animated one into an <animateTransform additive="sum"> of its own group (post-multiplied onto
// that group's static transform, which holds the factors before it). Each channel thus has its own
// keyTimes, as our tracks do.
//
// Timing. An animation runs over [0, duration] (repeatCount "indefinite" when the document loops,
// else it freezes at the end). Its values come from exact pieces of the track (see
// timeline-segments.js): keyTimes are the pieces' times / duration, keySplines their normalised
// easing. SMIL requires keySplines within [0, 1], also in value, so pieces are cut at their
// turning points (each is monotone) and halved until their controls lie in the unit square; a
// step is two values at the same key time. Loop and pingpong tracks are unrolled (exact); path
// tracks and multiplied opacities are baked to one value per frame (linear between) and listed.
//
// Shapes. A curve with shape keys animates its path's d (<animate attributeName="d">): every value
// has the same commands (M, one C per segment, Z), which SMIL blends number by number, as our
// shape blend does, over the exact pieces of its shape track cut where the value crosses a shape
// key (shape-plan.js). A compound fill's one d holds every curve of it: exact when its morphing
// curves share their timing (a morph of a node gives them one), else baked per frame, as are
// shapes the pieces cannot say; each is listed.
//
// Opacity is per paint as in the renderer: fill-opacity and stroke-opacity of each path carry the
// node's alpha (its and its ancestors' opacities multiplied) times the colour's alpha times the
// curve's opacity and fill or stroke opacity (src/doc/style.js); caps, joins (miter limit 4) and
// dashes are written as SVG's own attributes. A filled open curve is one <path> left open: SVG
// closes it for the fill only, as the renderer does.
//
// Trim paths. A trimmed stroke is its whole path with pathLength="1" and an animated
// stroke-dasharray and stroke-dashoffset: the visible part of each frame as dashes (two where the
// trim wraps past the end), baked per frame from the exact trim (splines/trim.js; linear between
// frames), and hidden (visibility) at frames where nothing shows, since a zero-length dash with
// round caps would draw a dot. Where dashes cannot say it (a fill under a trim follows the trimmed
// path; a dashed stroke's own dashes) the trimmed path's d is baked per frame (discrete). Listed.
//
// Animated paint (paints.js). A node's animated fill, stroke, their opacities, the stroke width
// and the dash offset are <animate>s of fill, fill-opacity, stroke, stroke-opacity, stroke-width
// and stroke-dashoffset with one value per frame (calcMode linear): SMIL mixes colours in sRGB,
// so a colour mixed in OKLab is kept by sampling it every frame (between frames the mixes differ
// by less than a level of 255 on the examples), and so is an sRGB track (it is listed as baked
// too). Which paints exist is the tracks' (a fill fading in from 0 is there). A trimmed node's
// paint is animated the same way on its trimmed paths.
import { curveToPathData } from '../../splines/index.js';
import { plan, rgba } from './scene-plan.js';
import { paintsOfCurves, fillAlpha, strokeAlpha, capOf, joinOf, dashOf, dashOffsetOf } from '../../doc/style.js';
import { monotonePieces, splitPieceAt, easingOf, clip } from './timeline-segments.js';
import { curveAt } from '../shapes.js';
import { trimWithin, trimCurve } from '../../splines/trim.js';
import { nodePaint, paintedCurves } from '../paints.js';

const PAINT_WORDS = { fill: 'fill colour', stroke: 'stroke colour', width: 'stroke width', fillOpacity: 'fill opacity', strokeOpacity: 'stroke opacity', dashOffset: 'dash offset' };
const paintWords = (paint) => Object.keys(paint).map((k) => PAINT_WORDS[k]).join(', ');

const xml = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const num = (v, digits = 6) => {
  if (!Number.isFinite(v)) return '0';
  let s = v.toFixed(digits);
  if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
};
const hex = (c) => `#${c.slice(0, 3).map((x) => Math.round(x * 255).toString(16).padStart(2, '0')).join('')}`;

/** A stroke's cap, join and dash as SVG attributes (the document's miter join has SVG's limit of 4). */
function penAttrs(style) {
  const join = joinOf(style), dash = dashOf(style), off = dashOffsetOf(style);
  return ` stroke-linejoin="${join}"${join === 'miter' ? ' stroke-miterlimit="4"' : ''} stroke-linecap="${capOf(style)}"` +
    (dash ? ` stroke-dasharray="${dash.map((v) => num(v)).join(' ')}"${off ? ` stroke-dashoffset="${num(off)}"` : ''}` : '');
}

/** Pieces whose normalised easing lies in the unit square (SMIL's rule), cut as needed. */
export function smilPieces(pieces) {
  const out = [];
  const fits = (p) => {
    const e = easingOf(p);
    return !e || (p.v1 === p.v0 ? Math.max(Math.abs(p.y1 - p.v0), Math.abs(p.y2 - p.v0)) === 0 : e.every((v) => v >= -1e-9 && v <= 1 + 1e-9));
  };
  const push = (p, depth) => {
    if (p.t1 - p.t0 <= 0 && !p.hold) return;
    if (fits(p) || depth >= 12) { out.push(p); return; }
    const [a, b] = splitPieceAt(p, 0.5);
    push(a, depth + 1); push(b, depth + 1);
  };
  for (const p of monotonePieces(pieces)) push(p, 0);
  return out;
}

const clamp01 = (v) => (v < 0 ? 0 : v > 1 ? 1 : v);

/**
 * The SMIL attributes of pieces covering [0, duration]: { values: [...], keyTimes, keySplines }.
 * map(v) turns a piece value into the animated value.
 */
function smilTimeline(pieces, duration, map) {
  const times = [], values = [], splines = [];
  const point = (t, v) => { times.push(t); values.push(v); };
  const LINEAR = '0 0 1 1';
  for (let j = 0; j < pieces.length; j++) {
    const p = pieces[j];
    if (j === 0) point(p.t0, map(p.v0));
    const e = easingOf(p);
    splines.push(e ? e.map((v) => num(clamp01(v), 9)).join(' ') : LINEAR);
    const end = p.hold ? p.v0 : p.v1;
    point(p.t1, map(end));
    const next = pieces[j + 1];
    const to = next ? next.v0 : p.hold ? p.v1 : null;
    if (to !== null && Math.abs(to - end) > 1e-12 * Math.max(1, Math.abs(to)) && (next || p.t1 < duration)) {
      // A jump: a second value at the same time.
      splines.push(LINEAR);
      point(p.t1, map(to));
    }
  }
  if (!times.length) return null;
  const keyTimes = times.map((t) => clamp01(t / duration));
  keyTimes[0] = 0; keyTimes[keyTimes.length - 1] = 1;
  return { values, keyTimes, keySplines: splines };
}

// Baked samples at frames i / fps as linear pieces over [0, duration].
function bakedPieces(samples, fps, duration) {
  const out = [];
  for (let i = 0; i + 1 < samples.length; i++) {
    const t0 = i / fps, t1 = (i + 1) / fps, v0 = samples[i], v1 = samples[i + 1];
    out.push({ t0, t1, v0, v1, x1: t0 + (t1 - t0) / 3, y1: v0 + (v1 - v0) / 3, x2: t1 - (t1 - t0) / 3, y2: v1 - (v1 - v0) / 3 });
  }
  return clip(out, 0, duration);
}

// Whether two piece lists have the same times and easings (so one keySplines list serves both).
function sameTiming(a, b) {
  if (a.length !== b.length) return false;
  const close = (x, y) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(x), Math.abs(y));
  return a.every((p, i) => {
    const q = b[i];
    if (!!p.hold !== !!q.hold || !close(p.t0, q.t0) || !close(p.t1, q.t1) || !close(p.v0, q.v0) || !close(p.v1, q.v1)) return false;
    return p.hold || (close(p.x1, q.x1) && close(p.x2, q.x2) && close(p.y1, q.y1) && close(p.y2, q.y2));
  });
}

/** The longest list an attribute of the animated SVG holds, in bytes (xmllint's limit is 10 MB). */
export const MAX_ATTRIBUTE = 8 * 1048576;

export function exportAnimatedSvg(doc, { onProgress = null, maxAttribute = MAX_ATTRIBUTE } = {}) {
  const P = plan(doc, { holdEnds: true, onProgress });
  const { fps, duration } = P;
  const loop = doc.animation?.loop !== false;
  const w = doc.scene?.width ?? 1280, h = doc.scene?.height ?? 720;
  const timing = `begin="0s" dur="${num(duration, 9)}s" ${loop ? 'repeatCount="indefinite"' : 'fill="freeze"'}`;
  // One <animate>-like element (tag, head: its attributes before the lists), or, when its lists
  // would pass MAX_ATTRIBUTE bytes (xmllint refuses an attribute over 10 MB without --huge), a
  // chain of them, each over a slice of the time with its own lists: the first begins at 0 (and,
  // looping, again when the last ends), each next when the one before ends.
  let chains = 0;
  const animate = (tag, head, values, keyTimes, mode, splines = null) => {
    const kt = keyTimes.map((t) => num(t, 10));
    let size = 0;
    for (let i = 0; i < values.length; i++) size += values[i].length + kt[i].length + 2 + (splines && i ? splines[i - 1].length + 1 : 0);
    const lists = (a, b) => `values="${values.slice(a, b + 1).join(';')}" keyTimes="${keyTimes.slice(a, b + 1).map((t, i, all) => num(i === 0 ? 0 : i === all.length - 1 ? 1 : (t - keyTimes[a]) / (keyTimes[b] - keyTimes[a]), 10)).join(';')}" calcMode="${mode}"${splines ? ` keySplines="${splines.slice(a, b).join(';')}"` : ''}`;
    if (size <= maxAttribute || values.length < 3) {
      return `<${tag} ${head} values="${values.join(';')}" keyTimes="${kt.join(';')}" calcMode="${mode}"${splines ? ` keySplines="${splines.join(';')}"` : ''} ${timing}/>`;
    }
    // Slices of about MAX_ATTRIBUTE / 2 bytes, cut at keyframes; neighbours share the keyframe at the cut.
    const cuts = [0];
    let run = 0;
    for (let i = 1; i < values.length - 1; i++) {
      run += values[i].length + kt[i].length + 2 + (splines ? splines[i - 1].length + 1 : 0);
      if (run > maxAttribute / 2 && keyTimes[i] > keyTimes[cuts[cuts.length - 1]]) { cuts.push(i); run = 0; }
    }
    cuts.push(values.length - 1);
    const id = `sa${++chains}`, name = (k) => `${id}_${k}`, last = cuts.length - 2; // no "-": SMIL reads it as an offset
    const out = [];
    for (let k = 0; k <= last; k++) {
      const a = cuts[k], b = cuts[k + 1];
      const begin = k === 0 ? (loop ? `0s;${name(last)}.end` : '0s') : `${name(k - 1)}.end`;
      // Only one link is active at a time (an additive transform would add a frozen one's value
      // too): each is removed as the next begins; the last holds its end unless the chain loops.
      out.push(`<${tag} id="${name(k)}" ${head} ${lists(a, b)} begin="${begin}" dur="${num((keyTimes[b] - keyTimes[a]) * duration, 9)}s"${k === last && !loop ? ' fill="freeze"' : ''}/>`);
    }
    return out.join('');
  };

  const piecesOf = (ch) => (ch.kind === 'baked' ? bakedPieces(ch.samples, fps, duration) : smilPieces(ch.pieces));
  const timeline = (ch, map) => {
    const pieces = piecesOf(ch);
    const f = ch.kind === 'pieces' ? (v) => map(ch.factor * v + ch.offset) : map;
    return smilTimeline(pieces, duration, f);
  };
  // calcMode spline needs a keySpline per interval.
  const smil = (tag, head, tl, format) => animate(tag, head, tl.values.map(format), tl.keyTimes, 'spline', tl.keySplines);

  // The groups of one node, outermost first, as [open tags]; the caller closes them.
  const groupsOf = (node) => {
    const [px, py] = node.pivot;
    const factors = [
      { ch: P.channel(node, 'x'), type: 'translate', fmt: (v) => `${num(v + px)} 0` },
      { ch: P.channel(node, 'y'), type: 'translate', fmt: (v) => `0 ${num(v + py)}` },
      { ch: P.channel(node, 'rotate'), type: 'rotate', fmt: (v) => num(v) },
      { ch: P.channel(node, 'sx'), type: 'scale', fmt: (v) => `${num(v, 9)} 1` },
      { ch: P.channel(node, 'sy'), type: 'scale', fmt: (v) => `1 ${num(v, 9)}` },
    ];
    const open = [];
    let prefix = [];
    for (const f of factors) {
      if (f.ch.kind === 'static') {
        const s = f.fmt(f.ch.value);
        if (!((f.type === 'translate' && s === '0 0') || (f.type === 'rotate' && s === '0') || (f.type === 'scale' && (s === '1 1')))) prefix.push(`${f.type}(${s})`);
        continue;
      }
      const tl = timeline(f.ch, (v) => v);
      open.push(`<g${prefix.length ? ` transform="${prefix.join(' ')}"` : ''}>${smil('animateTransform', `attributeName="transform" type="${f.type}" additive="sum"`, tl, f.fmt)}`);
      prefix = [];
    }
    if (px !== 0 || py !== 0) prefix.push(`translate(${num(-px)} ${num(-py)})`);
    if (prefix.length) open.push(`<g transform="${prefix.join(' ')}">`);
    return open;
  };

  /** Ancestors, the top one first (a loop, not unshift: a chain may be 10,000 long). */
  const chainOf = (node) => {
    const out = [];
    for (let n = node; n; n = P.parentOf(n)) out.push(n);
    return out.reverse();
  };

  // A paint's opacity: a static attribute, or an <animate> child.
  const opacity = (alpha, a, attr) => {
    if (alpha.kind === 'static') return { attr: a * alpha.value < 1 ? ` ${attr}="${num(a * alpha.value)}"` : '', child: '' };
    const tl = timeline(alpha, (v) => a * v);
    return { attr: '', child: smil('animate', `attributeName="${attr}"`, tl, (v) => num(clamp01(v))) };
  };

  // A path's d: static, or its <animate> over the shape tracks of its curves (see the header).
  const shapeOf = (curves) => {
    const chans = curves.map((c) => P.shape(c));
    const still = curves.map((c, k) => (chans[k]?.kind === 'static' ? chans[k].curve : c));
    const moving = chans.map((ch, k) => (ch && ch.kind !== 'static' ? k : -1)).filter((k) => k >= 0);
    const join = (list) => list.map((c) => curveToPathData(c)).filter(Boolean).join(' ');
    if (!moving.length) return { d: join(still), child: '' };
    const piecesOf = (k) => chans[k].kind === 'pieces' ? chans[k].pieces : null;
    const first = piecesOf(moving[0]);
    const shared = first && moving.every((k) => piecesOf(k) && sameTiming(piecesOf(k), first));
    let tl;
    if (shared) {
      tl = smilTimeline(smilPieces(first), duration, (v) => join(still.map((c, k) => (moving.includes(k) ? chans[k].at(v) : c))));
    } else {
      if (moving.length > 1 && moving.every((k) => piecesOf(k))) P.notes.push(`${curves.map((c) => c.name).join(', ')}: one filled path whose shapes change on different timings, baked to ${P.frames + 1} keyframes`);
      const frame = (i) => join(still.map((c, k) => (!moving.includes(k) ? c : chans[k].kind === 'baked' ? chans[k].samples[i] : curveAt(doc, curves[k], i / fps))));
      const samples = Array.from({ length: P.frames + 1 }, (_, i) => i);
      tl = smilTimeline(bakedPieces(samples, fps, duration), duration, (v) => frame(Math.round(v)));
    }
    const d0 = tl ? tl.values[0] : join(still);
    return { d: d0, child: tl ? smil('animate', 'attributeName="d"', tl, (v) => v) : '' };
  };

  // Trim paths of a node: per frame, each shown curve's visible intervals (trimWithin) and the
  // curve at that time; null for a node without trims.
  const frameTimes = Array.from({ length: P.frames + 1 }, (_, i) => Math.min(i / fps, duration));
  const trimFrames = (node, curves) => {
    if (node === null || !P.trimmed(node)) return null;
    const shown = curves.filter((c) => !c.hidden), index = new Map(shown.map((c, k) => [c.id, k]));
    const mode = node.trim?.mode ?? 'individually';
    const frames = frameTimes.map((t, i) => {
      const at = shown.map((c) => curveAt(doc, c, t));
      return { at, within: trimWithin(at, P.pose(i)[node.id].trim, mode) };
    });
    return { index, frames, said: new Set() };
  };
  const keyTimesOf = (n) => frameTimes.slice(0, n).map((t) => clamp01(t / duration));
  // One value per frame, from half a frame before it to half a frame after (so that a time at a
  // frame, rounded either way, shows that frame): a trimmed path's d, whose commands change.
  const halfway = (n) => frameTimes.slice(0, n).map((t, i) => (i === 0 ? 0 : clamp01((t - 0.5 / fps) / duration)));
  const discrete = (attr, values) => (values.every((v) => v === values[0]) ? ''
    : animate('animate', `attributeName="${attr}"`, values, halfway(values.length), 'discrete'));
  const trimmedD = (T, curves) => T.frames.map(({ at, within }) => curves.map((c) => {
    const k = T.index.get(c.id);
    return k === undefined ? '' : trimCurve(at[k], within[k]).map((p) => curveToPathData(p)).filter(Boolean).join(' ');
  }).filter(Boolean).join(' ') || 'M0 0'); // a lone move draws nothing (an empty value would stop the animation)
  const sayTrim = (T, node, what) => {
    if (T.said.has(what)) return;
    T.said.add(what);
    P.notes.push(`${node.name}: trim paths baked to ${P.frames + 1} keyframes (${what})`);
  };
  // A trimmed stroke's dashes at each frame: [dasharray, dashoffset, shown], four dash entries
  // always (so that frames interpolate), on a path of pathLength 1.
  const dashesOf = (within) => {
    if (!within.length) return ['0 2 0 0', '0', false];
    if (within.length === 1) {
      const [a, b] = within[0];
      return b - a >= 1 ? ['2 1 0 0', '0', true] : [`${num(b - a, 9)} 2 0 0`, num(-a, 9), true];
    }
    const [[a], [, b]] = within;
    return [`${num(b, 9)} ${num(a - b, 9)} ${num(1 - a, 9)} 2`, '0', true];
  };

  // Animated paint of a node: per-frame values (see the header), or null.
  const paintOf = (node) => {
    const first = node && nodePaint(doc, node.id, 0);
    if (!first) return null;
    const per = frameTimes.map((t) => nodePaint(doc, node.id, t));
    P.notes.push(`${node.name}: animated paint (${paintWords(first)}) baked to ${per.length} values, one per frame${'fill' in first || 'stroke' in first ? ' (colours mixed in OKLab, or by the track\'s own sRGB, at every frame; SMIL mixes in sRGB between frames)' : ''}`);
    const stand = {};
    for (const k of Object.keys(first)) stand[k] = k === 'fill' || k === 'stroke' ? '#000000' : k === 'width' ? 1 : k === 'dashOffset' ? 0 : 1;
    return { has: (k) => k in first, at: (style) => per.map((q) => ({ ...style, ...q })), alpha: (i) => P.pose(i)[node.id]?.alpha ?? 1, stand };
  };
  const lin = (attr, values) => (values.every((v) => v === values[0]) ? ''
    : animate('animate', `attributeName="${attr}"`, values, keyTimesOf(values.length), 'linear'));
  // A paint's colour and opacity attributes and animations: { attr, child } (A: paintOf's).
  const paintAttrs = (A, style, which, alpha) => {
    const field = which === 'fill' ? 'fill' : 'stroke', k = which === 'fill' ? fillAlpha : strokeAlpha;
    const c = rgba(style[field]) ?? [0, 0, 0, 0];
    if (!A || !(A.has(field) || A.has(`${field}Opacity`) || (which === 'stroke' && (A.has('width') || A.has('dashOffset'))))) {
      const o = opacity(alpha, c[3] * k(style), `${field}-opacity`);
      return { attr: ` ${field}="${hex(c)}"${o.attr}${which === 'stroke' ? ` stroke-width="${num(style.width)}"` : ''}`, child: o.child };
    }
    const at = A.at(style), cs = at.map((q) => rgba(q[field]) ?? [0, 0, 0, 0]);
    const colours = cs.map(hex), ops = at.map((q, i) => num(clamp01(A.alpha(i) * cs[i][3] * k(q))));
    let attr = ` ${field}="${colours[0]}" ${field}-opacity="${ops[0]}"`, child = lin(field, colours) + lin(`${field}-opacity`, ops);
    if (which === 'stroke') {
      const ws = at.map((q) => num(q.width));
      attr += ` stroke-width="${ws[0]}"`;
      child += lin('stroke-width', ws);
      if (dashOf(style) && A.has('dashOffset')) child += lin('stroke-dashoffset', at.map((q) => num(dashOffsetOf(q))));
    }
    return { attr, child };
  };

  const pathsOf = (item, alpha) => {
    const out = [];
    const T = trimFrames(item.kind === 'node' ? item.node : null, item.curves);
    const A = paintOf(item.kind === 'node' ? item.node : null);
    const byId = A ? new Map(item.curves.map((c) => [c.id, c])) : null, real = (c) => byId?.get(c.id) ?? c;
    for (const paint of paintsOfCurves(A ? paintedCurves(item.curves, A.stand) : item.curves, item.kind === 'node' ? item.node.shape.fillRule : null)) {
      if (A && !T) {
        if (paint.fill) {
          const curves = paint.fill.curves.map(real), { d, child } = shapeOf(curves);
          if (!d) continue;
          const pa = paintAttrs(A, real(paint.fill.by).style, 'fill', alpha);
          const rule = curves.length > 1 || item.node.shape.fillRule ? ` fill-rule="${paint.fill.rule}"` : '';
          out.push(`<path d="${d}"${pa.attr}${rule} stroke="none">${child}${pa.child}</path>`);
        } else {
          const cv = real(paint.stroke.curve), { d, child } = shapeOf([cv]);
          if (!d) continue;
          const pa = paintAttrs(A, cv.style, 'stroke', alpha);
          out.push(`<path d="${d}" fill="none"${pa.attr}${penAttrs(cv.style)}>${child}${pa.child}</path>`);
        }
        continue;
      }
      if (paint.fill && T) {
        const ds = trimmedD(T, paint.fill.curves);
        sayTrim(T, item.node, 'a fill follows the trimmed path: its d per frame');
        const pa = paintAttrs(A, real(paint.fill.by).style, 'fill', alpha);
        const rule = paint.fill.curves.length > 1 || item.node.shape.fillRule ? ` fill-rule="${paint.fill.rule}"` : '';
        out.push(`<path d="${ds[0]}"${pa.attr}${rule} stroke="none">${discrete('d', ds)}${pa.child}</path>`);
        continue;
      }
      if (paint.stroke && T) {
        const cv = real(paint.stroke.curve), k = T.index.get(cv.id), st = cv.style, o = paintAttrs(A, st, 'stroke', alpha);
        if (k === undefined) continue;
        const head = `<path fill="none"${o.attr}`;
        if (dashOf(st)) {
          // Its own dashes start at the trimmed path's start (as the renderer dashes each piece).
          const ds = trimmedD(T, [cv]);
          sayTrim(T, item.node, 'a dashed stroke: its trimmed d per frame');
          out.push(`${head} d="${ds[0]}"${penAttrs(st)}>${discrete('d', ds)}${o.child}</path>`);
          continue;
        }
        const { d, child } = shapeOf([cv]);
        if (!d) continue;
        const dashes = T.frames.map((f) => dashesOf(f.within[k]));
        sayTrim(T, item.node, 'stroke-dasharray and stroke-dashoffset per frame');
        const arrays = dashes.map((x) => x[0]), offsets = dashes.map((x) => x[1]), shown = dashes.map((x) => (x[2] ? 'visible' : 'hidden'));
        const lin = (attr, values) => (values.every((v) => v === values[0]) ? ''
          : animate('animate', `attributeName="${attr}"`, values, keyTimesOf(values.length), 'linear'));
        out.push(`${head} d="${d}" pathLength="1" stroke-dasharray="${arrays[0]}" stroke-dashoffset="${offsets[0]}"${shown[0] === 'hidden' ? ' visibility="hidden"' : ''}${penAttrs(st)}>${child}${o.child}${lin('stroke-dasharray', arrays)}${lin('stroke-dashoffset', offsets)}${discrete('visibility', shown)}</path>`);
        continue;
      }
      if (paint.fill) {
        const { d, child } = shapeOf(paint.fill.curves);
        if (!d) continue;
        const st = paint.fill.by.style, c = rgba(st.fill), o = opacity(alpha, c[3] * fillAlpha(st), 'fill-opacity');
        const rule = paint.fill.curves.length > 1 || item.kind === 'node' && item.node.shape.fillRule ? ` fill-rule="${paint.fill.rule}"` : '';
        out.push(`<path d="${d}" fill="${hex(c)}"${o.attr}${rule} stroke="none">${child}${o.child}</path>`);
      } else {
        const cv = paint.stroke.curve, { d, child } = shapeOf([cv]);
        if (!d) continue;
        const st = cv.style, c = rgba(st.stroke), o = opacity(alpha, c[3] * strokeAlpha(st), 'stroke-opacity');
        out.push(`<path d="${d}" fill="none" stroke="${hex(c)}"${o.attr} stroke-width="${num(st.width)}"${penAttrs(st)}>${child}${o.child}</path>`);
      }
    }
    return out;
  };

  const body = [];
  const bg = doc.scene?.background;
  if (bg && bg !== 'none' && rgba(bg)) {
    const c = rgba(bg);
    body.push(`<rect x="0" y="0" width="${w}" height="${h}" fill="${hex(c)}"${c[3] < 1 ? ` fill-opacity="${num(c[3])}"` : ''}/>`);
  }
  const STATIC = { kind: 'static', value: 1 };
  for (const item of P.items) {
    if (item.kind === 'free') { body.push(...pathsOf(item, STATIC)); continue; }
    const open = chainOf(item.node).flatMap(groupsOf);
    const paths = pathsOf(item, P.channel(item.node, 'alpha'));
    if (!paths.length) continue;
    const title = `<title>${xml(item.node.name)}</title>`;
    body.push(`<g data-node="${xml(item.node.id)}">${title}${open.join('')}${paths.join('')}${'</g>'.repeat(open.length)}</g>`);
  }
  const svg = `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}">
<desc>Made by Spline Studio: an animation of ${num(duration, 9)} s${loop ? ', looping' : ''} (SMIL).</desc>
${body.join('\n')}
</svg>
`;
  return { svg, notes: P.notes };
}
