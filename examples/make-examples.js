// Builds the example documents: node examples/make-examples.js
// The JSON files it writes are what the app loads; this script only records how they were made.
// Every document goes through restore() before it is written, so each file is in normal form.
// The animated ones (welcome, fish, ball, word) are built in make-animations.js.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { convert, fromPathData, toBeziers, reverse } from '../src/splines/index.js';
import assert from 'node:assert/strict';
import { restore, VERSION } from '../src/doc/restore.js';
import { fish, ball, word, welcomeAnimated } from './make-animations.js';

const here = (name) => fileURLToPath(new URL(name, import.meta.url));

// ---------------------------------------------------------------- helpers

const rad = (deg) => (deg * Math.PI) / 180;
const dir = (deg) => [Math.cos(rad(deg)), Math.sin(rad(deg))];
const round = (x, d = 3) => { const k = 10 ** d, r = Math.round(x * k) / k; return r === 0 ? 0 : r; };
const rp = (p, d) => [round(p[0], d), round(p[1], d)];

/**
 * A Bezier key at p. Angles are directions of travel in degrees, y down (0 = right, 90 = down);
 * the in handle sits behind p along aIn, the out handle ahead of p along aOut.
 * Same angle and length: C1; same angle: G1; otherwise C0 (unless `c` says otherwise).
 */
function bez(p, aIn, lIn, aOut = aIn, lOut = lIn, c) {
  const di = dir(aIn), dO = dir(aOut);
  const key = {
    p: rp(p),
    in: rp([p[0] - di[0] * lIn, p[1] - di[1] * lIn]),
    out: rp([p[0] + dO[0] * lOut, p[1] + dO[1] * lOut]),
    continuity: c ?? (aIn !== aOut ? 'C0' : lIn !== lOut ? 'G1' : 'C1'),
  };
  // Rounding must not break a C1 key's symmetry.
  if (key.continuity === 'C1') key.in = rp([2 * key.p[0] - key.out[0], 2 * key.p[1] - key.out[1]]);
  return key;
}

/** A Hermite key at p with rates (derivatives) of speed sIn / sOut along directions aIn / aOut. */
function her(p, aIn, sIn, aOut = aIn, sOut = sIn, c) {
  const di = dir(aIn), dO = dir(aOut);
  return {
    p: rp(p),
    in: rp([di[0] * sIn, di[1] * sIn]),
    out: rp([dO[0] * sOut, dO[1] * sOut]),
    continuity: c ?? (aIn !== aOut ? 'C0' : sIn !== sOut ? 'G1' : 'C1'),
  };
}

const pt = (p, c) => ({ p: rp(p), continuity: c });
const style = (stroke, fill, width) => ({ stroke, fill, width });

function curve(id, name, type, closed, keys, st) {
  return { id, name, type, closed, hidden: false, keys, style: st };
}

function documentOf(curves) {
  return restore({ format: 'spline-studio', version: 1, curves, scene: { nodes: [] }, animation: { duration: 5, fps: 30, tracks: [] } });
}

/** Equal documents, numbers to within rounding noise (1e-9 relative). */
function same(a, b) {
  if (typeof a === 'number' && typeof b === 'number') return Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a), Math.abs(b));
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return a === b;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a), kb = Object.keys(b);
  return ka.length === kb.length && ka.every((k) => Object.hasOwn(b, k) && same(a[k], b[k]));
}

/** Leaves a file alone when what it holds already reads as `doc` (no churn from noise or a version). */
function unchanged(name, doc) {
  if (!existsSync(here(name))) return false;
  try { return same(restore(readFileSync(here(name), 'utf8')), restore(doc)); } catch { return false; }
}

function write(name, doc) {
  const text = JSON.stringify(doc, null, 1) + '\n';
  restore(text); // must be accepted as written
  if (unchanged(name, doc)) { console.log(`${name}: unchanged`); return; }
  writeFileSync(here(name), text);
  console.log(`${name}: ${doc.curves.length} curves, ${doc.curves.reduce((n, c) => n + c.keys.length, 0)} keys`);
}

/**
 * One closed Bezier curve from SVG path data. Each joint is classified with a small tolerance
 * (corner, aligned or matching), then the coordinates are rounded and the handles of smooth keys
 * re-aligned, so that the stored continuity is what the handles show.
 */
function outline(d, id, name, st) {
  const [c] = fromPathData(d);
  const keys = c.keys.map((k) => {
    const u = [k.p[0] - k.in[0], k.p[1] - k.in[1]], v = [k.out[0] - k.p[0], k.out[1] - k.p[1]];
    const lu = Math.hypot(...u), lv = Math.hypot(...v);
    const cross = (u[0] * v[1] - u[1] * v[0]) / (lu * lv), dot = u[0] * v[0] + u[1] * v[1];
    const continuity = !(lu > 0 && lv > 0) || Math.abs(cross) > 1e-6 || dot <= 0 ? 'C0' : Math.abs(lu - lv) <= 1e-6 * lv ? 'C1' : 'G1';
    const key = { p: rp(k.p), in: rp(k.in), out: rp(k.out), continuity };
    if (continuity !== 'C0') {
      // Put the in handle exactly opposite the out handle (its own length for G1).
      const o = [key.out[0] - key.p[0], key.out[1] - key.p[1]], lo = Math.hypot(...o);
      const li = continuity === 'C1' ? lo : lu;
      key.in = rp([key.p[0] - (o[0] * li) / lo, key.p[1] - (o[1] * li) / lo]);
    }
    return key;
  });
  return curve(id, name, 'bezier', true, keys, st);
}

// ---------------------------------------------------------------- welcome.json

/** Offset outline of a centreline given as Hermite keys [p, angle, speed, halfWidth]: a closed
 *  Hermite shape with square (C0) base corners, G1 keys where the sides meet the round tip. */
function strokeShape(line) {
  const side = (s) => line.map(([p, a, v, w]) => {
    const d = dir(a), n = [-d[1], d[0]];
    return [[p[0] + s * n[0] * w, p[1] + s * n[1] * w], a, v];
  });
  const A = side(1), B = side(-1);
  const [pe, ae, , we] = line[line.length - 1];
  const de = dir(ae), cap = 1.657 * we; // a quarter circle's Hermite rate
  const tip = [pe[0] + de[0] * we, pe[1] + de[1] * we];
  const keys = [];
  const [a0] = A[0], [b0] = B[0];
  const baseAngle = Math.atan2(b0[1] - a0[1], b0[0] - a0[0]) * 180 / Math.PI;
  const baseLen = Math.hypot(b0[0] - a0[0], b0[1] - a0[1]);
  // B side forwards (from the base), tip, A side backwards.
  B.forEach(([p, a, v], i) => {
    if (i === 0) keys.push(her(p, baseAngle, baseLen, a, v));
    else if (i === B.length - 1) keys.push(her(p, a, v, a, cap));
    else keys.push(her(p, a, v));
  });
  keys.push(her(tip, ae + 90, cap));
  for (let i = A.length - 1; i >= 0; i--) {
    const [p, a, v] = A[i];
    if (i === A.length - 1) keys.push(her(p, a + 180, cap, a + 180, v));
    else if (i === 0) keys.push(her(p, a + 180, v, baseAngle, baseLen));
    else keys.push(her(p, a + 180, v));
  }
  return keys;
}

/** Closed B-spline keys around the top of a row of circles [x, y, r] (a cloud): C0 in the dips. */
function puffs(circles) {
  const keys = [];
  const deg = (a) => (a * 180) / Math.PI;
  // Where circle i meets circle i + 1 (the upper intersection), as an angle on each.
  const meet = (a, b) => {
    const [x0, y0, r0] = a, [x1, y1, r1] = b, d = Math.hypot(x1 - x0, y1 - y0);
    const l = (r0 * r0 - r1 * r1 + d * d) / (2 * d), h = Math.sqrt(r0 * r0 - l * l);
    const ex = (x1 - x0) / d, ey = (y1 - y0) / d;
    const p = [x0 + ex * l + ey * h, y0 + ey * l - ex * h]; // the upper one (y down)
    return p;
  };
  const angleOn = (c, p) => deg(Math.atan2(p[1] - c[1], p[0] - c[0]));
  let from = 90; // the first circle starts at its bottom
  for (let i = 0; i < circles.length; i++) {
    const c = circles[i];
    const last = i === circles.length - 1;
    const dip = last ? null : meet(c, circles[i + 1]);
    let to = last ? 90 : angleOn(c, dip);
    while (to <= from) to += 360;
    while (to - from > 360) to -= 360;
    const n = Math.max(1, Math.round((to - from) / 40));
    for (let j = i === 0 ? 0 : 1; j < n || (last && j === n); j++) {
      const a = rad(from + ((to - from) * j) / n), r = c[2] * 1.08;
      keys.push(pt([c[0] + r * Math.cos(a), Math.min(c[1] + r * Math.sin(a), c[1] + c[2])], 'C2'));
    }
    if (dip) {
      keys.push(pt(dip, 'C0'));
      from = angleOn(circles[i + 1], dip);
    }
  }
  return keys;
}

/** A closed Bezier triangle with C0 corners and sides bowed outwards by `bow` degrees. */
function triangle(ps, bow) {
  return ps.map((p, i) => {
    const prev = ps[(i + 2) % 3], next = ps[(i + 1) % 3];
    const aIn = Math.atan2(p[1] - prev[1], p[0] - prev[0]) * 180 / Math.PI;
    const aOut = Math.atan2(next[1] - p[1], next[0] - p[0]) * 180 / Math.PI;
    const lIn = Math.hypot(p[0] - prev[0], p[1] - prev[1]) / 3, lOut = Math.hypot(next[0] - p[0], next[1] - p[1]) / 3;
    return bez(p, aIn + bow, lIn, aOut - bow, lOut, 'C0');
  });
}

/** A bowed two-key Hermite strand from p to q, bent by `bend` degrees. */
function strand(p, q, bend, k = 1) {
  const a = Math.atan2(q[1] - p[1], q[0] - p[0]) * 180 / Math.PI, L = Math.hypot(q[0] - p[0], q[1] - p[1]) * k;
  return [her(p, a + bend, L), her(q, a - bend, L)];
}

function welcome() {
  const ink = '#3f3f46';
  const curves = [];

  // A cloud: closed B-spline; the C0 keys are the dips between the puffs.
  const cloud = puffs([[548, 124, 26], [602, 96, 40], [664, 92, 34], [714, 124, 26]]);
  curves.push(curve('cloud', 'Cloud', 'bspline', true, cloud, style('#7dd3fc', '#e0f2fe', 2.5)));
  curves.push(curve('cloud-small', 'Small cloud', 'bspline', true, puffs([[92, 104, 18], [128, 88, 28], [170, 100, 20]]), style('#7dd3fc', '#e0f2fe', 2.5)));

  // The ground: an open Catmull-Rom through a few points.
  const ground = [[40, 446], [110, 441], [200, 445], [280, 443], [360, 444], [470, 442], [560, 445], [660, 442], [760, 446]];
  curves.push(curve('ground', 'Ground', 'catmull-rom', false, ground.map((p) => pt(p, 'C1')), style('#84cc16', 'none', 3)));

  // The tail, behind the cat: a closed Hermite shape around a curling centreline.
  const tail = strokeShape([
    [[290, 420], 180, 170, 11],
    [[165, 418], 198, 140, 12],
    [[105, 352], -85, 110, 11],
    [[138, 290], -20, 70, 8],
  ]);
  curves.push(curve('tail', 'Tail', 'hermite', true, tail, style('#c2410c', '#fed7aa', 3)));

  // The cat: one closed Bezier. Ear tips, neck and the notch between the paws are corners (C0),
  // cheeks and the bottom corners are aligned (G1), crown and flanks are smooth (C1).
  const cat = [
    bez([248, 92], -70, 15, 55, 18),         // left ear tip
    bez([298, 142], 45, 14, -8, 10),         // left ear, inner base
    bez([330, 136], 0, 14),                  // crown
    bez([362, 142], 8, 10, -45, 14),         // right ear, inner base
    bez([412, 92], -55, 18, 70, 15),         // right ear tip
    bez([424, 160], 75, 18, 75, 22),         // right temple
    bez([438, 228], 90, 20),                 // right cheek
    bez([396, 276], 155, 20, 65, 30),        // right side of the neck
    bez([440, 378], 90, 45),                 // right flank
    bez([398, 440], 180, 30, 180, 22),       // right of the bottom
    bez([330, 435], 195, 16, 165, 16),       // between the paws
    bez([262, 440], 180, 22, 180, 30),       // left of the bottom
    bez([220, 378], -90, 45),                // left flank
    bez([264, 276], -65, 30, 205, 20),       // left side of the neck
    bez([222, 228], -90, 20),                // left cheek
    bez([236, 160], -75, 22, -75, 18),       // left temple
  ];
  curves.push(curve('cat', 'Cat', 'bezier', true, cat, style('#c2410c', '#fed7aa', 3)));

  // Inner ears: small Bezier triangles with bowed sides.
  curves.push(curve('ear-l', 'Left inner ear', 'bezier', true, triangle([[255, 110], [288, 145], [247, 156]], 8), style('#c2410c', '#fbcfe8', 2)));
  curves.push(curve('ear-r', 'Right inner ear', 'bezier', true, triangle([[405, 110], [413, 156], [372, 145]], 8), style('#c2410c', '#fbcfe8', 2)));

  // Eyes: closed Catmull-Rom almonds (C0 at the corners), with slit pupils.
  const eye = (x, y, s) => [pt([x - 17, y + 2 * s], 'C0'), pt([x, y - 12], 'C1'), pt([x + 17, y - 2 * s], 'C0'), pt([x, y + 11], 'C1')];
  const pupil = (x, y) => [pt([x, y - 11], 'C0'), pt([x + 4, y], 'C1'), pt([x, y + 11], 'C0'), pt([x - 4, y], 'C1')];
  curves.push(curve('eye-l', 'Left eye', 'catmull-rom', true, eye(298, 195, 1), style(ink, '#bef264', 2)));
  curves.push(curve('eye-r', 'Right eye', 'catmull-rom', true, eye(362, 195, -1), style(ink, '#bef264', 2)));
  curves.push(curve('pupil-l', 'Left pupil', 'catmull-rom', true, pupil(299, 195), style(ink, ink, 1)));
  curves.push(curve('pupil-r', 'Right pupil', 'catmull-rom', true, pupil(361, 195), style(ink, ink, 1)));

  // Nose and mouth: small Beziers.
  curves.push(curve('nose', 'Nose', 'bezier', true, [
    bez([320, 215], 230, 5, -10, 7), bez([340, 215], 10, 7, 125, 5), bez([330, 226], 180, 4),
  ], style('#be185d', '#f9a8d4', 2)));
  curves.push(curve('mouth', 'Mouth', 'bezier', false, [
    bez([312, 234], 70, 8, 70, 8),
    bez([330, 231], -70, 10, 70, 10),
    bez([348, 234], -70, 8, -70, 8),
  ], style(ink, 'none', 2)));

  // Whiskers: one open Catmull-Rom per side, C0 at the tips and the root.
  const whiskers = (s) => [[-132, -18, 'C0'], [-80, -11, 'C1'], [-28, 0, 'C0'], [-80, 10, 'C1'], [-130, 24, 'C0']]
    .map(([dx, dy, c]) => pt([330 + s * dx, 228 + dy], c));
  curves.push(curve('whiskers-l', 'Left whiskers', 'catmull-rom', false, whiskers(1), style('#57534e', 'none', 2)));
  curves.push(curve('whiskers-r', 'Right whiskers', 'catmull-rom', false, whiskers(-1), style('#57534e', 'none', 2)));

  // A ball of yarn: closed B-spline, with Hermite strands wound round it and a loose end.
  const yc = [632, 398], yarnR = 51;
  const yarn = Array.from({ length: 8 }, (_, i) => {
    const a = rad(i * 45 + 10), r = yarnR * [1, 0.97, 1.02, 0.98, 1.01, 0.97, 1.03, 0.99][i];
    return pt([yc[0] + r * Math.cos(a), yc[1] + r * Math.sin(a)], 'C2');
  });
  curves.push(curve('yarn', 'Yarn', 'bspline', true, yarn, style('#7c3aed', '#ddd6fe', 3)));
  const onBall = (deg, r = 44) => [yc[0] + r * Math.cos(rad(deg)), yc[1] + r * Math.sin(rad(deg))];
  curves.push(curve('wrap-1', 'Yarn strand 1', 'hermite', false, strand(onBall(200), onBall(-40), -35), style('#7c3aed', 'none', 2)));
  curves.push(curve('wrap-2', 'Yarn strand 2', 'hermite', false, strand(onBall(150), onBall(10), -30), style('#7c3aed', 'none', 2)));
  curves.push(curve('wrap-3', 'Yarn strand 3', 'hermite', false, strand(onBall(-110), onBall(100), 30), style('#7c3aed', 'none', 2)));
  curves.push(curve('string', 'Yarn string', 'hermite', false, [
    her([586, 420], 160, 120),
    her([520, 441], 180, 120),
    her([480, 392], 0, 150),
    her([470, 440], 180, 150),
    her([402, 436], 180, 90),
  ], style('#7c3aed', 'none', 2.5)));

  return documentOf(curves);
}


// ---------------------------------------------------------------- letters.json

/** Signed area of a closed curve by the shoelace formula over samples (y down: > 0 is clockwise). */
function area(c) {
  let s = 0;
  for (const [a, b, cc, d] of toBeziers(c)) {
    const at = (t) => {
      const u = 1 - t, w = [u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t];
      return [0, 1].map((j) => w[0] * a[j] + w[1] * b[j] + w[2] * cc[j] + w[3] * d[j]);
    };
    for (let i = 0; i < 32; i++) {
      const p = at(i / 32), q = at((i + 1) / 32);
      s += p[0] * q[1] - q[0] * p[1];
    }
  }
  return s / 2;
}

/** A closed outline from path data, turned clockwise (outer) or anticlockwise (counter). */
function glyph(d, id, name, st, clockwise) {
  const c = outline(d, id, name, st);
  return (area(c) > 0) === clockwise ? c : { ...reverse(c), style: st };
}

function letters() {
  const f = (x) => String(x);
  const P = (x, y) => `${f(x)} ${f(y)}`;
  const base = 380, xh = 210, asc = 130, cap = 140, desc = 450;
  const stem = 36, bowl = 32;
  // Outer outlines run clockwise and counters anticlockwise, so the outlines of one letter joined
  // into one path (nonzero fill, as an SVG or font would) leave the counters open. The editor
  // fills every curve on its own, so the counters are also filled white, the canvas colour.
  const ink = style('#312e81', '#a5b4fc', 2), hole = style('#312e81', '#ffffff', 2);
  const curves = [];
  const on = (c, r, deg) => [c[0] + r * Math.cos(rad(deg)), c[1] + r * Math.sin(rad(deg))];

  // S: two stacked rings cut at radial terminals; the spine joins them smoothly.
  {
    const h = 17, r1 = 47, r2 = 56, cx = 40 + r2 + h;
    const c1 = [cx, cap + h + r1], c2 = [cx, cap + h + 2 * r1 + r2];
    const tTop = -35, tBottom = 145;
    const d = [
      `M${P(...on(c1, r1 + h, tTop))}`,
      `A${r1 + h} ${r1 + h} 0 1 0 ${P(cx, c1[1] + r1 + h)}`,
      `A${r2 - h} ${r2 - h} 0 1 1 ${P(...on(c2, r2 - h, tBottom))}`,
      `L${P(...on(c2, r2 + h, tBottom))}`,
      `A${r2 + h} ${r2 + h} 0 1 0 ${P(cx, c2[1] - r2 - h)}`,
      `A${r1 - h} ${r1 - h} 0 1 1 ${P(...on(c1, r1 - h, tTop))}`,
      'Z',
    ].join(' ');
    curves.push(glyph(d, 'S', 'S', ink, true));
  }
  // p: stem and round bowl; the counter is a D, cut by the stem (C0 corners there).
  {
    const xs = 216, Ro = 85, Ri = Ro - bowl, cy = xh + Ro;
    const yo = Math.sqrt(Ro * Ro - (Ro - stem) ** 2), yi = Math.sqrt(Ri * Ri - (Ro - stem) ** 2);
    curves.push(glyph(`M${P(xs, xh)} H${f(xs + stem)} V${f(cy - yo)} A${Ro} ${Ro} 0 1 1 ${P(xs + stem, cy + yo)} V${desc} H${xs} Z`, 'p', 'p', ink, true));
    curves.push(glyph(`M${P(xs + stem, cy - yi)} A${Ri} ${Ri} 0 1 1 ${P(xs + stem, cy + yi)} Z`, 'p-counter', 'p counter', hole, false));
  }
  // l and i: plain stems (four C0 corners); the dot of the i is a circle (four C1 keys).
  curves.push(glyph(`M416 ${asc} H${416 + stem} V${base} H416 Z`, 'l', 'l', ink, true));
  curves.push(glyph(`M482 ${xh} H${482 + stem} V${base} H482 Z`, 'i', 'i', ink, true));
  curves.push(glyph(`M${500 - 21} 164 A21 21 0 1 1 ${500 + 21} 164 A21 21 0 1 1 ${500 - 21} 164 Z`, 'i-dot', 'i dot', ink, true));
  // n: stem and arch; the arch flows into both stems (G1 joints), the shoulder is a corner.
  {
    const xs = 548, Ro = 75, Ri = Ro - stem, cx = xs + Ro, cy = xh + Ro;
    const yo = Math.sqrt(Ro * Ro - Ri * Ri);
    curves.push(glyph(`M${xs} ${xh} H${xs + stem} V${f(cy - yo)} A${Ro} ${Ro} 0 0 1 ${P(cx + Ro, cy)} V${base} H${cx + Ri} V${cy} A${Ri} ${Ri} 0 0 0 ${P(xs + stem, cy)} V${base} H${xs} Z`, 'n', 'n', ink, true));
  }
  // e: a ring with a bar and an open aperture at the lower right; the eye is the counter.
  {
    const Ro = 85, Ri = Ro - bowl, cx = 726 + Ro, cy = xh + Ro, barTop = 288, barBottom = 316, t = 40;
    const ob = Math.sqrt(Ro * Ro - (barBottom - cy) ** 2), ib = Math.sqrt(Ri * Ri - (barBottom - cy) ** 2);
    const it = Math.sqrt(Ri * Ri - (barTop - cy) ** 2);
    curves.push(glyph(`M${P(...on([cx, cy], Ro, t))} A${Ro} ${Ro} 0 1 1 ${P(cx + ob, barBottom)} L${P(cx - ib, barBottom)} A${Ri} ${Ri} 0 0 0 ${P(...on([cx, cy], Ri, t))} Z`, 'e', 'e', ink, true));
    curves.push(glyph(`M${P(cx + it, barTop)} A${Ri} ${Ri} 0 0 0 ${P(cx - it, barTop)} Z`, 'e-counter', 'e counter', hole, false));
  }
  return documentOf(curves);
}

// ---------------------------------------------------------------- bases.json

function bases() {
  const points = [[0, 130], [50, 20], [150, 0], [190, 120], [280, 140], [320, 30]];
  const at = (dx, dy) => points.map(([x, y]) => pt([x + dx, y + dy], 'C2'));
  const bspline = curve('bspline', 'B-spline (6 control points)', 'bspline', false, at(0, 0), style('#16a34a', 'none', 3));
  // The control points joined by straight lines: a Catmull-Rom whose keys are all corners.
  const polygon = (dy, id, name) => curve(id, name, 'catmull-rom', false,
    at(0, dy).map((k) => ({ ...k, continuity: 'C0' })), style('#94a3b8', 'none', 1));
  const catmull = curve('catmull-rom', 'Catmull-Rom (same 6 points)', 'catmull-rom', false,
    at(0, 240).map((k) => ({ ...k, continuity: 'C1' })), style('#dc2626', 'none', 3));
  const shift = (c, dx, dy, id, name, st) => ({
    ...c, id, name, style: st,
    keys: c.keys.map((k) => (c.type === 'bezier'
      ? { ...k, p: [k.p[0] + dx, k.p[1] + dy], in: [k.in[0] + dx, k.in[1] + dy], out: [k.out[0] + dx, k.out[1] + dy] }
      : { ...k, p: [k.p[0] + dx, k.p[1] + dy] })),
  });
  const toBezier = convert(bspline, 'bezier'), toHermite = convert(catmull, 'hermite');
  if (!toBezier.exact || !toHermite.exact) throw new Error('conversion was not exact');
  const bezier = shift(toBezier.curve, 420, 0, 'bezier', 'Bezier (the B-spline, converted)', style('#2563eb', 'none', 3));
  const hermite = shift(toHermite.curve, 420, 0, 'hermite', 'Hermite (the Catmull-Rom, converted)', style('#7c3aed', 'none', 3));
  const joints = curve('joints', 'Corner, aligned, matching', 'bezier', false, [
    bez([0, 580], -60, 60),
    bez([180, 580], 60, 60, -60, 60),      // corner (C0): the tangent breaks
    bez([370, 580], 45, 40, 45, 100),      // aligned (G1): same direction, handle lengths differ
    bez([560, 580], -45, 60),              // matching (C1): equal and opposite handles
    bez([740, 580], 60, 60),
  ], style('#ea580c', 'none', 3));
  return documentOf([polygon(0, 'polygon-b', 'Control points of the B-spline'), bspline, bezier,
    polygon(240, 'polygon-c', 'Control points of the Catmull-Rom'), catmull, hermite, joints]);
}

const lettersDoc = letters();
write('letters.json', lettersDoc);
write('bases.json', bases());

// The animated examples (document version 2): make-animations.js builds them in normal form.
function writeAnimated(name, doc) {
  const text = JSON.stringify(doc, null, 1) + '\n';
  if (VERSION >= doc.version) {
    // restore() must accept the file as written and give back exactly what it says.
    assert.deepStrictEqual(restore(text), JSON.parse(text), `${name} is not in normal form`);
  } else {
    console.warn(`${name}: not checked, restore() reads up to version ${VERSION}`);
  }
  if (unchanged(name, doc)) { console.log(`${name}: unchanged`); return; }
  writeFileSync(here(name), text);
  const { nodes } = doc.scene, { tracks, duration } = doc.animation;
  console.log(`${name}: ${doc.curves.length} curves, ${nodes.length} nodes, ${tracks.length} tracks, ${duration} s`);
}
writeAnimated('welcome.json', welcomeAnimated(welcome()));
writeAnimated('fish.json', fish());
writeAnimated('ball.json', ball());
writeAnimated('word.json', word(lettersDoc));
