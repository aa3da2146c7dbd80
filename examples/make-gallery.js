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
import { setContinuity } from '../src/splines/index.js';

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
 *   C2 on a B-spline), 's' smooth and symmetric (C1; C2 on a B-spline), 'k' (Bezier only) smooth
 *   with the handle lengths that make the curvature continuous (G2, solved by the spline core).
 * Options: { a } the direction of travel at a smooth point, { aIn, aOut } at a corner (degrees,
 * y down: 0 right, 90 down), { k } a scale of both handle lengths.
 */
const JOINT = {
  bezier: { c: 'C0', g: 'G1', s: 'C1', k: 'G1' },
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
  let c = { id, name, type, closed, hidden: false, keys: keysOf(type, points, closed, tension), style: st };
  // 'k' points: built aligned (G1), then made G2 (their lengths solved exactly, not rounded).
  points.forEach(([, , j], i) => { if (j === 'k' && type === 'bezier') c = setContinuity(c, i, 'G2'); });
  return c;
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
    format: 'spline-studio', version: 3, curves,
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
    [412, 380, 'g'], [420, 430, 'g'], [422, 470, 'g'], [430, 482, 'c'], [398, 482, 'c'], [394, 440, 'g'], [382, 390, 'g'],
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
  // Tabby stripes: short open Catmull-Rom strokes down from the back.
  const stripes = [[392, 266, -6], [428, 264, -4], [464, 264, -2], [300, 300, 14]].map(([x, y, lean], i) => curve(`cat-stripe-${i + 1}`, `Stripe ${i + 1}`, 'catmull-rom', false, [
    [x, y + 2, 'c'], [x + lean / 2, y + 18, 'g'], [x + lean, y + 34, 'c'],
  ], style('#dd8a3a', 'none', 6)));
  curves.push(tail, farLegs, farHind, body, ...stripes, earBack, earFront, eye, pupil, nose, mouth, whiskers);
  const nodes = [
    node('cat', 'Cat', [farLegs, farHind, body, ...stripes, earBack, earFront, eye, pupil, nose, mouth, whiskers]),
    node('cat-tail', 'Cat tail', [tail], { parent: 'cat', pivot: [312, 300] }),
  ];
  const tracks = [swing('cat-tail-wag', 'cat-tail', 'rotate', [0, 9, -5, 7, 0], 4)];
  return documentOf({ background: '#fef9ef', curves, nodes, tracks });
}

// ---------------------------------------------------------------- rabbit

function rabbit() {
  const ink = '#57462f', fur = '#d8c3a5', shade = '#bfa582', pink = '#f9c6d0';
  const curves = [];
  curves.push(shadow('rabbit-shadow', 400, 486, 190));
  // The far ear, behind the head: a Hermite leaf, corners at the base.
  const farEar = curve('rabbit-far-ear', 'Far ear', 'hermite', true, [
    [338, 214, 'c'], [352, 140, 'g'], [392, 74, 'g'], [404, 100, 'g'], [372, 222, 'c'],
  ], style(ink, shade, 3));
  // The tail: a white B-spline puff behind the rump.
  const tail = curve('rabbit-tail', 'Tail', 'bspline', true, ellipse(568, 372, 34, 32, 16).map(([x, y], i) => {
    // A fluffy edge: puffs (C2) between dips that are corners (C0).
    const f = i % 2 ? 1.22 : 0.94;
    return [568 + (x - 568) * f, 372 + (y - 372) * f, i % 2 ? 's' : 'c'];
  }), style(ink, '#ffffff', 2.5));
  // Head, body, haunch and feet: one B-spline around its control polygon. Heel, toes and the
  // front paw are C0 (the curve passes through them with a corner); the rest is C2.
  const body = curve('rabbit-body', 'Body', 'bspline', true, [
    [236, 256], [246, 212], [290, 188], [340, 200], [356, 246], [410, 262], [490, 270], [548, 318],
    [560, 404], [540, 462], [524, 486, 'c'], [368, 486, 'c'], [384, 466], [346, 452], [318, 462],
    [310, 486, 'c'], [262, 486, 'c'], [278, 452], [260, 400], [258, 330], [246, 304], [230, 286],
  ].map(([x, y, j = 's']) => [x, y, j]), style(ink, fur, 3));
  // The haunch line over the hind leg: an open Catmull-Rom.
  const haunch = curve('rabbit-haunch', 'Haunch', 'catmull-rom', false, [
    [506, 304, 'c'], [450, 324, 'g'], [420, 384, 'g'], [428, 436, 'g'], [452, 462, 'c'],
  ], style(ink, 'none', 2.5));
  // The near ear: a Bezier leaf (corners at the base, smooth round tip) with a pink inside.
  const ear = curve('rabbit-ear', 'Ear', 'bezier', true, [
    [296, 212, 'c'], [292, 130, 'g'], [320, 58, 'g'], [346, 118, 'g'], [336, 214, 'c'],
  ], style(ink, fur, 3));
  const earIn = curve('rabbit-ear-inside', 'Inside of the ear', 'catmull-rom', true, [
    [306, 196, 'c'], [306, 130, 'g'], [320, 84, 'g'], [334, 128, 'g'], [326, 198, 'c'],
  ], style('none', pink, 0));
  const eye = curve('rabbit-eye', 'Eye', 'bezier', true, ellipse(282, 238, 9, 10, 4, 's'), style(ink, '#3b2f2f', 1.5), 1.17);
  const glint = curve('rabbit-glint', 'Eye glint', 'bezier', true, ellipse(279, 234, 2.5, 2.5, 4, 's'), style('none', '#ffffff', 0), 1.17);
  const nose = curve('rabbit-nose', 'Nose', 'catmull-rom', true, [[238, 258, 'c'], [247, 254, 'g'], [246, 265, 'c']], style('#be185d', '#f472b6', 1.5));
  const whiskers = curve('rabbit-whiskers', 'Whiskers', 'catmull-rom', false, [
    [196, 250, 'c'], [220, 258, 'g'], [246, 268, 'c'], [220, 276, 'g'], [194, 288, 'c'],
  ], style('#78716c', 'none', 1.5));
  curves.push(farEar, ear, earIn, tail, body, haunch, eye, glint, nose, whiskers);
  const nodes = [
    node('rabbit', 'Rabbit', [tail, body, haunch, eye, glint, nose, whiskers]),
    node('rabbit-far-ear', 'Far ear', [farEar], { parent: 'rabbit', pivot: [355, 218] }),
    node('rabbit-ear', 'Ear', [ear, earIn], { parent: 'rabbit', pivot: [316, 214] }),
  ];
  // Ear twitch: mostly still, a quick flick, then still again.
  const tracks = [
    swing('rabbit-ear-twitch', 'rabbit-ear', 'rotate', [0, 0, 0, -7, 3, 0, 0, 0, 0], 4),
    swing('rabbit-far-ear-twitch', 'rabbit-far-ear', 'rotate', [0, 0, 0, 0, -6, 4, 0, 0, 0], 4),
  ];
  return documentOf({ background: '#f0fdf4', curves, nodes, tracks });
}

// ---------------------------------------------------------------- elephant

function elephant() {
  const ink = '#3f4a5a', skin = '#a8b3c4', far = '#8c98aa', earFill = '#98a5b9';
  const curves = [];
  curves.push(shadow('elephant-shadow', 420, 488, 240));
  // The far legs, behind the body: B-splines, corners at the feet.
  const legOf = (id, name, x0, x1) => curve(id, name, 'bspline', true, [
    [x0, 340, 's'], [x1, 340, 's'], [x1 - 2, 430, 's'], [x1, 486, 'c'], [x0, 486, 'c'], [x0 - 2, 430, 's'],
  ], style(ink, far, 3));
  const farFront = legOf('elephant-far-front', 'Far front leg', 388, 438);
  const farHind = legOf('elephant-far-hind', 'Far hind leg', 494, 546);
  // The tail: an open Catmull-Rom with a corner where it leaves the rump.
  const tail = curve('elephant-tail', 'Tail', 'catmull-rom', false, [
    [624, 236, 'c'], [644, 270, 'g'], [650, 316, 'g'], [646, 350, 'c'],
  ], style(ink, 'none', 4));
  const tuft = curve('elephant-tuft', 'Tail tuft', 'catmull-rom', true, [
    [646, 344, 'c'], [656, 364, 'g'], [646, 380, 'c'], [636, 364, 'g'],
  ], style(ink, ink, 1));
  // Head, trunk, body and the near legs: one Hermite outline. Feet, the trunk tip and the corner
  // of the mouth are C0; the dome and the back are C1; the rest G1.
  const body = curve('elephant-body', 'Body', 'hermite', true, [
    [252, 138, 's'], [312, 132, 's'], [362, 152, 'g'], [450, 138, 's'], [560, 156, 's'], [620, 208, 'g'],
    [634, 290, 's'], [614, 360, 'g'], [600, 420, 'g'], [604, 476, 'g'], [610, 486, 'c'], [548, 486, 'c'],
    [546, 430, 'g'], [536, 384, 'c'], [450, 394, 's'], [376, 384, 'c'], [368, 440, 'g'], [372, 486, 'c'],
    [306, 486, 'c'], [310, 430, 'g'], [300, 352, 'g'], [272, 306, 'g'], [244, 300, 'c'],
    [232, 350, 'g'], [226, 404, 'g'], [204, 440, 'c', { aIn: 130, aOut: 200 }], [172, 432, 'c', { aIn: 200, aOut: -70 }],
    [186, 404, 'g'], [194, 340, 'g'], [196, 262, 'g'], [210, 196, 'g'],
  ], style(ink, skin, 3));
  const ear = curve('elephant-ear', 'Ear', 'catmull-rom', true, [
    [304, 166, 'c'], [360, 160, 'g'], [398, 196, 'g'], [402, 262, 'g'], [378, 318, 'g'], [336, 342, 'c'], [314, 300, 'g'], [300, 232, 'g'],
  ], style(ink, earFill, 3));
  const eye = curve('elephant-eye', 'Eye', 'catmull-rom', true, [[254, 204, 'c'], [264, 198, 'g'], [274, 204, 'c'], [264, 210, 'g']], style(ink, '#1f2937', 1.5));
  const tusk = curve('elephant-tusk', 'Tusk', 'bezier', true, [
    [262, 288, 'c'], [228, 318, 'g'], [196, 318, 'c', { aIn: 200, aOut: 20 }], [232, 334, 'g'], [266, 310, 'c'],
  ], style('#a8a29e', '#fffbeb', 2));
  const trunkLines = curve('elephant-trunk-lines', 'Trunk wrinkles', 'hermite', false, [
    [196, 372, 'c'], [210, 377, 'g'], [226, 374, 'c'],
  ], style(ink, 'none', 2));
  const trunkLines2 = curve('elephant-trunk-lines-2', 'Trunk wrinkles 2', 'hermite', false, [
    [192, 396, 'c'], [206, 402, 'g'], [222, 398, 'c'],
  ], style(ink, 'none', 2));
  const toes = [318, 340, 362, 556, 578, 600].map((x, i) => curve(`elephant-toe-${i + 1}`, `Toenail ${i + 1}`, 'bezier', true, [
    [x - 8, 486, 'c', { aIn: 0, aOut: -80 }], [x + 8, 486, 'c', { aIn: 80, aOut: 180 }],
  ], style(ink, '#e7e5e4', 1.5)));
  curves.push(tail, tuft, farFront, farHind, body, trunkLines, trunkLines2, ...toes, ear, eye, tusk);
  const nodes = [
    node('elephant-tail', 'Elephant tail', [tail, tuft], { parent: 'elephant', pivot: [624, 236] }),
    node('elephant', 'Elephant', [farFront, farHind, body, trunkLines, trunkLines2, ...toes, eye, tusk]),
    node('elephant-ear', 'Elephant ear', [ear], { parent: 'elephant', pivot: [306, 170] }),
  ];
  const tracks = [
    swing('elephant-tail-swish', 'elephant-tail', 'rotate', [0, 10, 0, -8, 0], 4),
    swing('elephant-ear-flap', 'elephant-ear', 'rotate', [0, -4, 0, -4, 0], 4),
  ];
  return documentOf({ background: '#fefce8', curves, nodes, tracks });
}

// ---------------------------------------------------------------- horse

function horse() {
  const ink = '#4a2c17', coat = '#c8875a', far = '#a86d45', hair = '#3b2314';
  // Long legs: the authored points below the belly are stretched down to the ground at y 542.
  const L = (y) => (y > 330 ? round(330 + (y - 330) * 1.33) : y);
  const legs = (pts) => pts.map(([x, y, ...rest]) => [x, L(y), ...rest]);
  const curves = [];
  curves.push(shadow('horse-shadow', 420, 544, 200));
  // The tail: a flowing Bezier shape, corners where it leaves the croup and at its tip.
  const tail = curve('horse-tail', 'Tail', 'bezier', true, legs([
    [276, 238, 'c'], [236, 266, 'g'], [214, 340, 'g'], [216, 430, 'c'], [240, 370, 'g'], [256, 310, 'g'], [282, 262, 'c'],
  ]), style(hair, hair, 2));
  // The far legs: Hermite, corners at the hooves.
  const farFront = curve('horse-far-front', 'Far front leg', 'hermite', true, legs([
    [474, 330, 'g'], [490, 380, 'g'], [484, 428, 'g'], [474, 472, 'g'], [478, 490, 'c'], [452, 490, 'c'], [454, 468, 'g'], [462, 424, 'g'], [462, 370, 'g'], [450, 330, 'g'],
  ]), style(ink, far, 2.5));
  const farHind = curve('horse-far-hind', 'Far hind leg', 'hermite', true, legs([
    [356, 330, 'g'], [372, 380, 'g'], [352, 424, 'g'], [356, 472, 'g'], [362, 490, 'c'], [336, 490, 'c'], [334, 466, 'g'], [332, 430, 'g'], [324, 404, 'g'], [320, 340, 'g'],
  ]), style(ink, far, 2.5));
  // Head, neck, body and the near legs: one Catmull-Rom outline through its keys; ear, muzzle,
  // jaw, elbow, stifle and hooves are corners (C0), the rest C1.
  const body = curve('horse-body', 'Body', 'catmull-rom', true, legs([
    [284, 230, 'g'], [340, 240, 'g'], [410, 244, 'g'], [482, 222, 'g'], [522, 194, 'g'], [554, 154, 'g'],
    [578, 124, 'g'], [592, 108, 'c'], [598, 76, 'c'], [612, 100, 'c'], [630, 116, 'g'], [658, 158, 'g'],
    [680, 198, 'g'], [690, 222, 'c'], [682, 238, 'g'], [664, 240, 'c'], [642, 232, 'g'], [616, 226, 'g'],
    [598, 210, 'g'], [588, 192, 'c'], [574, 224, 'g'], [560, 262, 'g'], [556, 298, 'g'],
    [542, 334, 'g'], [532, 378, 'g'], [526, 424, 'g'], [526, 470, 'g'], [532, 490, 'c'], [506, 490, 'c'],
    [506, 468, 'g'], [504, 424, 'g'], [500, 374, 'c'], [430, 372, 'g'], [370, 362, 'g'], [336, 350, 'c'],
    [342, 390, 'g'], [322, 430, 'g'], [316, 470, 'g'], [320, 490, 'c'], [294, 490, 'c'], [294, 462, 'g'],
    [290, 432, 'c'], [270, 398, 'g'], [252, 334, 'g'], [254, 276, 'g'],
  ]), style(ink, coat, 3));
  // The mane along the crest and the forelock: B-splines around their control polygons.
  const mane = curve('horse-mane', 'Mane', 'bspline', true, [
    [596, 102, 'c'], [572, 110], [540, 146], [504, 184], [462, 220], [478, 240], [522, 210], [560, 168], [594, 124],
  ].map(([x, y, j = 's']) => [x, y, j]), style(hair, hair, 2));
  const forelock = curve('horse-forelock', 'Forelock', 'bspline', true, [
    [604, 100, 'c'], [626, 110], [640, 130, 'c'], [618, 122],
  ].map(([x, y, j = 's']) => [x, y, j]), style(hair, hair, 2));
  const eye = curve('horse-eye', 'Eye', 'bezier', true, ellipse(630, 144, 6, 7, 4, 's'), style(ink, '#1c1917', 1.5), 1.17);
  const nostril = curve('horse-nostril', 'Nostril', 'catmull-rom', false, [[676, 208, 'c'], [684, 214, 'g'], [680, 222, 'c']], style(ink, 'none', 2));
  const hoof = (id, x0, x1) => curve(id, 'Hoof', 'bezier', true, legs([[x0, 478, 'c'], [x1, 478, 'c'], [x1 + 2, 490, 'c'], [x0 - 2, 490, 'c']]), style(ink, hair, 1.5));
  const hooves = [hoof('horse-hoof-front', 508, 530), hoof('horse-hoof-hind', 296, 318)];
  const farHooves = [hoof('horse-hoof-far-front', 455, 476), hoof('horse-hoof-far-hind', 338, 360)];
  curves.push(tail, farFront, farHind, ...farHooves, body, ...hooves, mane, forelock, eye, nostril);
  const nodes = [
    node('horse-tail', 'Horse tail', [tail], { parent: 'horse', pivot: [278, 246] }),
    node('horse', 'Horse', [farFront, farHind, ...farHooves, body, ...hooves, mane, forelock, eye, nostril]),
  ];
  const tracks = [swing('horse-tail-swish', 'horse-tail', 'rotate', [0, 8, -4, 6, 0], 4)];
  return documentOf({ background: '#f0f9ff', curves, nodes, tracks });
}

// ---------------------------------------------------------------- bird

function bird() {
  const ink = '#1e3a8a', blue = '#60a5fa', deep = '#2563eb', breast = '#fb923c';
  const curves = [];
  // The branch: a thick open Hermite stroke, with a leaf.
  const branch = curve('bird-branch', 'Branch', 'hermite', false, [
    [120, 430, 'c'], [330, 414, 's'], [520, 420, 'g'], [700, 398, 'c'],
  ], style('#78350f', 'none', 14));
  const twig = curve('bird-twig', 'Twig', 'hermite', false, [[560, 418, 'c'], [600, 452, 'g'], [640, 462, 'c']], style('#78350f', 'none', 7));
  const leaf = curve('bird-leaf', 'Leaf', 'bezier', true, [
    [636, 462, 'c', { aIn: 200, aOut: -35, k: 1.6 }], [706, 466, 'c', { aIn: 25, aOut: 155, k: 1.6 }],
  ], style('#166534', '#86efac', 2));
  // The tail feathers: a Hermite fan behind the body, a corner at each end.
  const tail = curve('bird-tail', 'Tail', 'hermite', true, [
    [486, 294, 'c'], [552, 318, 'g'], [624, 340, 'c'], [600, 366, 'c'], [618, 398, 'c'], [544, 370, 'g'], [480, 338, 'c'],
  ], style(ink, deep, 2.5));
  // The beak, under the face: a Bezier triangle with corners.
  const beak = curve('bird-beak', 'Beak', 'bezier', true, [
    [282, 200, 'c', { aIn: 100, aOut: 165 }], [222, 222, 'c', { aIn: 165, aOut: 10 }], [280, 240, 'c', { aIn: -10, aOut: -90 }],
  ], style('#92400e', '#fbbf24', 2));
  // Head and body: one Catmull-Rom outline; the beak's base and the root of the tail are corners.
  const body = curve('bird-body', 'Body', 'catmull-rom', true, [
    [270, 204, 'c'], [286, 174, 'g'], [322, 160, 'g'], [358, 176, 'g'], [384, 212, 'g'], [430, 244, 'g'],
    [476, 270, 'g'], [504, 290, 'c'], [496, 334, 'c'], [452, 360, 'g'], [396, 372, 'g'], [336, 352, 'g'],
    [290, 306, 'g'], [272, 266, 'g'], [268, 238, 'c'],
  ], style(ink, blue, 3));
  // The breast: a B-spline patch inside the outline.
  const chest = curve('bird-breast', 'Breast', 'bspline', true, [
    [290, 248], [310, 234], [346, 262], [376, 318], [362, 356], [324, 350], [298, 306],
  ].map(([x, y]) => [x, y, 's']), style('none', breast, 0));
  // The wing: a Bezier with a pointed tip (C0) and smooth coverts; feather lines in Catmull-Rom.
  const wing = curve('bird-wing', 'Wing', 'bezier', true, [
    [352, 226, 'c', { aIn: 120, aOut: -10 }], [440, 246, 's'], [560, 318, 'c', { aIn: 30, aOut: 190 }],
    [470, 322, 'g'], [396, 306, 'g'], [356, 272, 'g'],
  ], style(ink, deep, 2.5));
  const feathers = [[[430, 300, 'c'], [470, 296, 'g'], [512, 306, 'c']], [[404, 276, 'c'], [452, 278, 'g'], [500, 292, 'c']]]
    .map((pts, i) => curve(`bird-feather-${i + 1}`, `Feather line ${i + 1}`, 'catmull-rom', false, pts, style('#bfdbfe', 'none', 2)));
  const eye = curve('bird-eye', 'Eye', 'bezier', true, ellipse(312, 206, 8, 8, 4, 's'), style(ink, '#111827', 1.5), 1.17);
  const glint = curve('bird-glint', 'Eye glint', 'bezier', true, ellipse(309, 203, 2.4, 2.4, 4, 's'), style('none', '#ffffff', 0), 1.17);
  const legs = [[372, 368], [406, 372]].map(([x, y], i) => curve(`bird-leg-${i + 1}`, `Leg ${i + 1}`, 'catmull-rom', false, [
    [x, y, 'c'], [x - 4, 404, 'c'], [x - 18, 418, 'c'], [x - 4, 404, 'c'], [x + 10, 418, 'c'],
  ], style('#92400e', 'none', 3)));
  curves.push(branch, twig, leaf, tail, beak, ...legs, body, chest, wing, ...feathers, eye, glint);
  const nodes = [
    node('bird-tail', 'Bird tail', [tail], { parent: 'bird', pivot: [490, 316] }),
    node('bird', 'Bird', [beak, ...legs, body, chest, wing, ...feathers, eye, glint]),
  ];
  const tracks = [swing('bird-tail-bob', 'bird-tail', 'rotate', [0, -9, 3, -7, 0], 3)];
  return documentOf({ background: '#ecfeff', curves, nodes, tracks, duration: 3 });
}

// ---------------------------------------------------------------- turtle

function turtle() {
  const ink = '#365314', skin = '#a3c45a', far = '#86a84a', shell = '#4d7c0f', scute = '#84cc16', rim = '#d9a441';
  const curves = [];
  curves.push(shadow('turtle-shadow', 430, 474, 230));
  // Legs: B-spline blobs with C0 toes; the far ones darker, behind the shell.
  const leg = (id, name, x, fill) => curve(id, name, 'bspline', true, [
    [x - 26, 396, 's'], [x + 26, 396, 's'], [x + 30, 440, 's'], [x + 34, 470, 'c'], [x + 14, 466, 's'], [x + 2, 472, 'c'],
    [x - 12, 466, 's'], [x - 26, 472, 'c'], [x - 30, 440, 's'],
  ], style(ink, fill, 2.5));
  const farFront = leg('turtle-far-front', 'Far front leg', 474, far);
  const farHind = leg('turtle-far-hind', 'Far hind leg', 338, far);
  const tail = curve('turtle-tail', 'Tail', 'hermite', true, [[244, 396, 'c'], [204, 420, 'c'], [246, 418, 'c']], style(ink, skin, 2.5));
  // Head and neck: a Bezier reaching out from under the shell.
  const head = curve('turtle-head', 'Head', 'bezier', true, [
    [556, 360, 'c', { aIn: 180, aOut: -15 }], [612, 336, 'g'], [654, 314, 'g'], [694, 322, 's'], [706, 352, 'g'],
    [676, 374, 'g'], [624, 392, 'g'], [568, 412, 'c', { aIn: 160, aOut: 90 }],
  ], style(ink, skin, 2.5));
  const eye = curve('turtle-eye', 'Eye', 'bezier', true, ellipse(676, 336, 6, 6.5, 4, 's'), style(ink, '#1c1917', 1.5), 1.17);
  const smile = curve('turtle-smile', 'Smile', 'hermite', false, [[704, 354, 'c'], [688, 362, 'g'], [670, 358, 'c']], style(ink, 'none', 2));
  // The near legs in front of the rim.
  const front = leg('turtle-front', 'Front leg', 540, skin);
  const hind = leg('turtle-hind', 'Hind leg', 296, skin);
  // The shell: a Bezier dome, corners at the rim, its shoulders curvature-continuous (G2); the
  // rim a Catmull-Rom band.
  const dome = curve('turtle-shell', 'Shell', 'bezier', true, [
    [240, 402, 'c', { aIn: 180, aOut: -78 }], [300, 276, 'k'], [410, 224, 's'], [522, 276, 'k'], [584, 402, 'c', { aIn: 78, aOut: 180 }],
  ], style(ink, shell, 3));
  const band = curve('turtle-rim', 'Rim', 'catmull-rom', true, [
    [222, 402, 'c'], [410, 398, 'g'], [600, 402, 'c'], [584, 426, 'g'], [410, 434, 'g'], [238, 426, 'g'],
  ], style(ink, rim, 2.5));
  // The scutes: Catmull-Rom plates with corners (C0) and gently bowed sides.
  const plate = (id, name, pts) => curve(id, name, 'catmull-rom', true, pts.map(([x, y]) => [x, y, 'c']), style(ink, scute, 2));
  const scutes = [
    plate('turtle-scute-1', 'Scute 1', [[372, 262], [448, 262], [474, 318], [446, 366], [374, 366], [346, 318]]),
    plate('turtle-scute-2', 'Scute 2', [[330, 286], [354, 328], [356, 378], [284, 384], [290, 326]]),
    plate('turtle-scute-3', 'Scute 3', [[490, 286], [530, 326], [536, 384], [464, 378], [466, 328]]),
  ];
  curves.push(head, eye, smile, farFront, farHind, tail, front, hind, dome, band, ...scutes);
  const nodes = [
    node('turtle', 'Turtle', [farFront, farHind, tail, front, hind, dome, band, ...scutes]),
    node('turtle-head', 'Turtle head', [head, eye, smile], { parent: 'turtle', pivot: [560, 386] }),
  ];
  // A node is drawn where its first curve is in the list: the head's curves come first, so the
  // head (a child) is drawn under the shell.
  const tracks = [swing('turtle-head-nod', 'turtle-head', 'rotate', [0, -6, 0, 3, 0], 4)];
  return documentOf({ background: '#fffbeb', curves, nodes, tracks });
}

// ---------------------------------------------------------------- writing

export const GALLERY = { cat, rabbit, elephant, horse, bird, turtle };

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
