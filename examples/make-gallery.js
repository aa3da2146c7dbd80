// Builds the gallery of animal outlines: node examples/make-gallery.js
// Writes examples/<animal>.json for each animal below. Every animal is authored as key data in an
// 800 x 600 frame: lists of points ON the outline with a joint letter each, turned into keys of
// the curve type chosen for that part (Bezier and Hermite handles from the neighbouring points,
// Catmull-Rom keys as they are, B-spline points as its control polygon). Each animal is one scene
// node (children for the parts that move), with a gentle looping animation.
// Every document goes through restore() before it is written, so each file is in normal form.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { restore } from '../src/doc/restore.js';

const here = (name) => fileURLToPath(new URL(name, import.meta.url));

// ---------------------------------------------------------------- authoring helpers

const rad = (deg) => (deg * Math.PI) / 180;
const round = (x, d = 3) => { const k = 10 ** d, r = Math.round(x * k) / k; return r === 0 ? 0 : r; };
const rp = (p) => [round(p[0]), round(p[1])];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const len = (v) => Math.hypot(v[0], v[1]);
const unit = (v) => { const l = len(v); return l ? [v[0] / l, v[1] / l] : [1, 0]; };
const dir = (deg) => [Math.cos(rad(deg)), Math.sin(rad(deg))];

/**
 * Joint letters of an authored point [x, y, joint, options]:
 *   'c' a corner (C0 for every type), 'g' smooth with free handle lengths (G1; C1 on Catmull-Rom,
 *   C2 on a B-spline), 's' smooth and symmetric (C1; C2 on a B-spline).
 * Options: { a } the direction of travel at a smooth point, { aIn, aOut } at a corner (degrees,
 * y down: 0 right, 90 down), { k } a scale of both handle lengths.
 */
const JOINT = {
  bezier: { c: 'C0', g: 'G1', s: 'C1' },
  hermite: { c: 'C0', g: 'G1', s: 'C1' },
  'catmull-rom': { c: 'C0', g: 'C1', s: 'C1' },
  bspline: { c: 'C0', g: 'C2', s: 'C2' },
};

/** Tangent directions and Bezier handle lengths at every authored point. */
function tangents(points, closed, tension) {
  const n = points.length;
  return points.map(([x, y, j = 's', o = {}], i) => {
    const p = [x, y];
    const prev = i > 0 ? points[i - 1] : closed ? points[n - 1] : null;
    const next = i < n - 1 ? points[i + 1] : closed ? points[0] : null;
    const cin = prev ? len(sub(p, prev)) : 0, cout = next ? len(sub(next, p)) : 0;
    const k = (o.k ?? 1) * tension;
    let dIn, dOut;
    if (j === 'c') {
      dIn = o.aIn !== undefined ? dir(o.aIn) : prev ? unit(sub(p, prev)) : next ? unit(sub(next, p)) : [1, 0];
      dOut = o.aOut !== undefined ? dir(o.aOut) : next ? unit(sub(next, p)) : dIn;
    } else {
      const d = o.a !== undefined ? dir(o.a) : unit(sub(next ?? p, prev ?? p));
      dIn = dOut = d;
    }
    let lIn = (k * (cin || cout)) / 3, lOut = (k * (cout || cin)) / 3;
    if (j === 's') lIn = lOut = (lIn + lOut) / 2;
    return { p, j, dIn, dOut, lIn, lOut };
  });
}

/** Keys of `type` through (or, for a B-spline, around) the authored points. */
function keysOf(type, points, closed, tension = 1) {
  const map = JOINT[type];
  if (type === 'catmull-rom' || type === 'bspline') {
    return points.map(([x, y, j = 's']) => ({ p: rp([x, y]), continuity: map[j] }));
  }
  return tangents(points, closed, tension).map(({ p, j, dIn, dOut, lIn, lOut }) => {
    const continuity = map[j];
    if (type === 'hermite') {
      // Rates: three times the Bezier handle (the derivative of the cubic at its ends).
      const out = rp([dOut[0] * 3 * lOut, dOut[1] * 3 * lOut]);
      const inn = continuity === 'C1' ? out : rp([dIn[0] * 3 * lIn, dIn[1] * 3 * lIn]);
      return { p: rp(p), in: inn, out, continuity };
    }
    const key = { p: rp(p), in: rp([p[0] - dIn[0] * lIn, p[1] - dIn[1] * lIn]), out: rp([p[0] + dOut[0] * lOut, p[1] + dOut[1] * lOut]), continuity };
    // Rounding must not break a symmetric key: its in handle is the mirror of the rounded out.
    if (continuity === 'C1') key.in = rp([2 * key.p[0] - key.out[0], 2 * key.p[1] - key.out[1]]);
    return key;
  });
}

/**
 * A closed outline around a centreline [[x, y, halfWidth], ...]: square (corner) ends at the
 * base, a round tip. The sides are smooth points; returns authored points for keysOf.
 */
function tube(line, { tip = 's' } = {}) {
  const side = (s) => line.map(([x, y, w], i) => {
    const a = line[Math.max(0, i - 1)], b = line[Math.min(line.length - 1, i + 1)];
    const d = unit(sub(b, a)), nrm = [-d[1], d[0]];
    return [x + s * nrm[0] * w, y + s * nrm[1] * w];
  });
  const A = side(1), B = side(-1);
  const [ex, ey, ew] = line.at(-1), d = unit(sub(line.at(-1), line.at(-2)));
  const pts = [];
  B.forEach(([x, y], i) => pts.push([x, y, i === 0 ? 'c' : 's']));
  pts.push([ex + d[0] * ew, ey + d[1] * ew, tip]);
  for (let i = A.length - 1; i >= 0; i--) pts.push([A[i][0], A[i][1], i === 0 ? 'c' : 's']);
  return pts;
}

/** Points of an ellipse (smooth), for B-spline shadows and Catmull-Rom eyes. */
function ellipse(cx, cy, rx, ry, n = 8, j = 's', turn = 0) {
  return Array.from({ length: n }, (_, i) => {
    const a = rad(turn + (360 * i) / n);
    return [cx + rx * Math.cos(a), cy + ry * Math.sin(a), j];
  });
}

const style = (stroke, fill, width) => ({ stroke, fill, width });

function curve(id, name, type, closed, points, st, tension) {
  return { id, name, type, closed, hidden: false, keys: keysOf(type, points, closed, tension), style: st };
}

/** The centre of the curves' keys: where a node turns by default. */
function centre(curves) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of curves) for (const k of c.keys) {
    x0 = Math.min(x0, k.p[0]); x1 = Math.max(x1, k.p[0]); y0 = Math.min(y0, k.p[1]); y1 = Math.max(y1, k.p[1]);
  }
  return rp([(x0 + x1) / 2, (y0 + y1) / 2]);
}

function node(id, name, curves, { parent = null, pivot } = {}) {
  return {
    id, name, parent, hidden: false,
    shape: { curves: curves.map((c) => c.id), fillRule: null },
    pivot: pivot ? rp(pivot) : centre(curves), translate: [0, 0], rotate: 0, scale: [1, 1], opacity: 1,
  };
}

/** A looping Catmull-Rom track: values at evenly spaced times, the last equal to the first. */
function swing(id, nodeId, channel, values, duration) {
  const n = values.length;
  return {
    id, node: nodeId, channel, type: 'catmull-rom', extrapolate: 'loop',
    keys: values.map((value, i) => ({ time: round((duration * i) / (n - 1), 6), value, continuity: 'C1' })),
  };
}

function documentOf({ background, curves, nodes, tracks = [], duration = 4 }) {
  return restore({
    format: 'spline-studio', version: 2, curves,
    scene: { width: 800, height: 600, background, nodes },
    animation: { duration, fps: 30, loop: true, tracks },
  });
}

/** A soft shadow on the ground under an animal: a closed B-spline ellipse. */
const shadow = (id, cx, cy, rx) => curve(id, 'Shadow', 'bspline', true, ellipse(cx, cy, rx, 12, 8), style('none', '#0000001a', 0));

// ---------------------------------------------------------------- cat

function cat() {
  const ink = '#7c2d12', fur = '#f6ad55', dark = '#dd8a3a';
  const curves = [];
  curves.push(shadow('cat-shadow', 450, 484, 210));
  // The far legs, behind the body: Catmull-Rom, corners at the paws.
  const farLegs = curve('cat-far-legs', 'Far legs', 'catmull-rom', true, [
    [540, 380, 'g'], [528, 430, 'g'], [524, 470, 'g'], [530, 482, 'c'], [500, 482, 'c'], [500, 440, 'g'], [505, 390, 'g'],
  ], style(ink, dark, 3));
  const farHind = curve('cat-far-hind', 'Far hind leg', 'catmull-rom', true, [
    [380, 380, 'g'], [388, 430, 'g'], [390, 470, 'g'], [398, 482, 'c'], [366, 482, 'c'], [362, 440, 'g'], [350, 390, 'g'],
  ], style(ink, dark, 3));
  // The tail: a Hermite tube up and over, its own node (it wags).
  const tail = curve('cat-tail', 'Tail', 'hermite', true, tube([
    [312, 300, 13], [262, 270, 12], [238, 210, 11], [250, 150, 10], [282, 118, 9], [306, 126, 8],
  ]), style(ink, fur, 3));
  // Head, body and the near legs: one Bezier outline. Ear tips and paws are corners (C0), the
  // cheeks and chest smooth with free handles (G1), the back symmetric (C1).
  const body = curve('cat-body', 'Body', 'bezier', true, [
    [300, 282, 's'], [400, 264, 's'], [486, 262, 's'],
    [530, 236, 'g'], [532, 196, 'g'],
    [538, 168, 'c', { aIn: -80, aOut: -75 }], [546, 116, 'c', { aIn: -80, aOut: 60 }], [578, 148, 'c', { aIn: 30, aOut: -30 }],
    [614, 110, 'c', { aIn: -55, aOut: 95 }], [626, 160, 'c', { aIn: 95, aOut: 60 }],
    [640, 184, 'g'], [652, 212, 'c', { aIn: 70, aOut: 130 }], [640, 234, 'g'], [616, 252, 'g'],
    [598, 272, 'g'], [604, 330, 's'], [590, 410, 'g'], [590, 468, 'g'], [600, 482, 'c'], [560, 482, 'c'],
    [556, 430, 'g'], [552, 390, 'c'], [470, 396, 's'], [404, 392, 'c'],
    [394, 424, 'g'], [368, 462, 'g'], [378, 482, 'c'], [336, 482, 'c'], [330, 446, 'g'], [294, 396, 's'], [284, 332, 's'],
  ], style(ink, fur, 3));
  const earIn = (id, name, pts) => curve(id, name, 'bspline', true, pts, style('none', '#fbcfe8', 0));
  const earBack = earIn('cat-ear-back', 'Back inner ear', [[549, 132, 'c'], [568, 152, 'c'], [546, 160, 'c']]);
  const earFront = earIn('cat-ear-front', 'Front inner ear', [[612, 126, 'c'], [620, 158, 'c'], [594, 150, 'c']]);
  const eye = curve('cat-eye', 'Eye', 'catmull-rom', true, [[598, 192, 'c'], [612, 182, 'g'], [626, 190, 'c'], [612, 198, 'g']], style(ink, '#bef264', 2));
  const pupil = curve('cat-pupil', 'Pupil', 'catmull-rom', true, [[613, 181, 'c'], [616, 190, 'g'], [613, 199, 'c'], [610, 190, 'g']], style(ink, ink, 1));
  const nose = curve('cat-nose', 'Nose', 'bezier', true, [[640, 204, 'c'], [652, 208, 'c'], [646, 216, 'c']], style('#be185d', '#f472b6', 1.5));
  const mouth = curve('cat-mouth', 'Mouth', 'hermite', false, [[645, 218, 'c'], [638, 230, 'g'], [626, 228, 'c']], style(ink, 'none', 2));
  const whiskers = curve('cat-whiskers', 'Whiskers', 'catmull-rom', false, [
    [704, 204, 'c'], [672, 212, 'g'], [642, 222, 'c'], [672, 230, 'g'], [702, 242, 'c'],
  ], style('#57534e', 'none', 1.5));
  curves.push(tail, farLegs, farHind, body, earBack, earFront, eye, pupil, nose, mouth, whiskers);
  const nodes = [
    node('cat', 'Cat', [farLegs, farHind, body, earBack, earFront, eye, pupil, nose, mouth, whiskers]),
    node('cat-tail', 'Cat tail', [tail], { parent: 'cat', pivot: [312, 300] }),
  ];
  const tracks = [swing('cat-tail-wag', 'cat-tail', 'rotate', [0, 6, -4, 5, 0], 4)];
  return documentOf({ background: '#fef9ef', curves, nodes, tracks });
}

// ---------------------------------------------------------------- writing

export const GALLERY = { cat };

function write(name, doc) {
  const text = JSON.stringify(doc, null, 1) + '\n';
  restore(text); // must be accepted as written
  writeFileSync(here(`${name}.json`), text);
  console.log(`${name}.json: ${doc.curves.length} curves, ${doc.curves.reduce((n, c) => n + c.keys.length, 0)} keys`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const only = process.argv.slice(2);
  for (const [name, make] of Object.entries(GALLERY)) if (!only.length || only.includes(name)) write(name, make());
}
