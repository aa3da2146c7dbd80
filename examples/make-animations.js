// The animated example documents (document version 2, docs/animation.md): fish, ball, word, and
// the welcome cat with a swishing tail. make-examples.js calls these builders and writes the files.
// Each builder returns a document in normal form: every field written out, numbers rounded, so
// that restore() gives back a document equal to it.
import { restore } from '../src/doc/restore.js';
import { fromPathData, bounds, length as arcLength, pointAtLength } from '../src/splines/index.js';

export const SCENE = Object.freeze({ width: 1280, height: 720 });
export const FPS = 30;
const F = 1 / FPS; // one frame, in seconds

// ---------------------------------------------------------------- helpers

const rad = (deg) => (deg * Math.PI) / 180;
const dir = (deg) => [Math.cos(rad(deg)), Math.sin(rad(deg))];
const round = (x, d = 3) => { const k = 10 ** d, r = Math.round(x * k) / k; return r === 0 ? 0 : r; };
const rp = (p, d) => [round(p[0], d), round(p[1], d)];
const rt = (t) => round(t, 4); // times: a tenth of a millisecond

/** A Bezier curve key at p (angles are directions of travel, y down; see make-examples.js). */
function bez(p, aIn, lIn, aOut = aIn, lOut = lIn, c) {
  const di = dir(aIn), dO = dir(aOut);
  const key = {
    p: rp(p),
    in: rp([p[0] - di[0] * lIn, p[1] - di[1] * lIn]),
    out: rp([p[0] + dO[0] * lOut, p[1] + dO[1] * lOut]),
    continuity: c ?? (aIn !== aOut ? 'C0' : lIn !== lOut ? 'G1' : 'C1'),
  };
  if (key.continuity === 'C1') key.in = rp([2 * key.p[0] - key.out[0], 2 * key.p[1] - key.out[1]]);
  return key;
}
const pt = (p, c) => ({ p: rp(p), continuity: c });
const style = (stroke, fill, width) => ({ stroke, fill, width });
const curve = (id, name, type, closed, keys, st, hidden = false) => ({ id, name, type, closed, hidden, keys, style: st });

/** A closed Bezier from SVG path data, each joint classified as corner, aligned or matching. */
function outline(d, id, name, st) {
  const [c] = fromPathData(d);
  const keys = c.keys.map((k) => {
    const u = [k.p[0] - k.in[0], k.p[1] - k.in[1]], v = [k.out[0] - k.p[0], k.out[1] - k.p[1]];
    const lu = Math.hypot(...u), lv = Math.hypot(...v);
    const cross = (u[0] * v[1] - u[1] * v[0]) / (lu * lv), dot = u[0] * v[0] + u[1] * v[1];
    const continuity = !(lu > 0 && lv > 0) || Math.abs(cross) > 1e-6 || dot <= 0 ? 'C0' : Math.abs(lu - lv) <= 1e-6 * lv ? 'C1' : 'G1';
    const key = { p: rp(k.p), in: rp(k.in), out: rp(k.out), continuity };
    if (continuity !== 'C0') {
      const o = [key.out[0] - key.p[0], key.out[1] - key.p[1]], lo = Math.hypot(...o);
      const li = continuity === 'C1' ? lo : lu;
      key.in = rp([key.p[0] - (o[0] * li) / lo, key.p[1] - (o[1] * li) / lo]);
    }
    return key;
  });
  return curve(id, name, 'bezier', true, keys, st);
}

/** A circle as a closed Bezier of four matching keys. */
function circle(id, name, [cx, cy], r, st) {
  const k = 0.5522847498 * r;
  return curve(id, name, 'bezier', true, [
    bez([cx + r, cy], 90, k), bez([cx, cy + r], 180, k), bez([cx - r, cy], 270, k), bez([cx, cy - r], 0, k),
  ], st);
}

/** An ellipse as a closed B-spline of eight keys (a soft pebble or shadow when `wobble` is set). */
function blob(id, name, [cx, cy], rx, ry, st, turn = 0, wobble = [1, 1, 1, 1, 1, 1, 1, 1]) {
  // A closed uniform B-spline through-ish eight points: push them out so the curve meets rx, ry.
  const s = 1 / (Math.cos(Math.PI / 4) * (2 / 3) + 1 / 3); // inverse of the B-spline's shrink at 45°
  const c = Math.cos(rad(turn)), sn = Math.sin(rad(turn));
  return curve(id, name, 'bspline', true, wobble.map((w, i) => {
    const a = rad(i * 45), x = rx * s * w * Math.cos(a), y = ry * s * w * Math.sin(a);
    return pt([cx + c * x - sn * y, cy + sn * x + c * y], 'C2');
  }), st);
}

/** Every point of a curve moved by f (positions and Bezier handles; Hermite rates scaled by k). */
function mapCurve(c, f, k = 1) {
  return {
    ...c,
    keys: c.keys.map((key) => {
      if (c.type === 'bezier') return { ...key, p: rp(f(key.p)), in: rp(f(key.in)), out: rp(f(key.out)) };
      if (c.type === 'hermite') return { ...key, p: rp(f(key.p)), in: rp([key.in[0] * k, key.in[1] * k]), out: rp([key.out[0] * k, key.out[1] * k]) };
      return { ...key, p: rp(f(key.p)) };
    }),
  };
}

/** The curves in normal form (restore() reads them; the curve rules are the same in every version). */
function normalCurves(curves) {
  return restore({ format: 'spline-studio', version: 1, curves }).curves;
}

/** A scene node with every field written out. */
function node(id, name, curves, { parent = null, fillRule = null, pivot = [0, 0], translate = [0, 0], rotate = 0, scale = [1, 1], opacity = 1, hidden = false } = {}) {
  return {
    id, name, parent, hidden,
    shape: { curves, fillRule },
    pivot: rp(pivot), translate: rp(translate), rotate: round(rotate), scale: rp(scale), opacity: round(opacity),
  };
}

/** A track; path tracks also name their curve, say whether they orient the node, and have no offset. */
function track(id, nodeId, channel, type, keys, extrapolate = 'hold', path = null) {
  const t = { id, node: nodeId, channel, type, keys, extrapolate };
  if (channel === 'path') { t.curve = path.curve; t.orient = path.orient; t.offset = [0, 0]; }
  return t;
}

// Keys of the value tracks, by type.
/** Bezier key; handles are absolute [time, value] points (absent: the key itself). */
const bk = (time, value, hin, hout, continuity = 'C1') => ({
  time: rt(time), value: round(value),
  in: hin ? [rt(hin[0]), round(hin[1])] : [rt(time), round(value)],
  out: hout ? [rt(hout[0]), round(hout[1])] : [rt(time), round(value)],
  continuity,
});
/** Hermite key; slopes in value per second. */
const hk = (time, value, sin = 0, sout = sin, continuity = sin === sout ? 'C1' : 'C0') => ({ time: rt(time), value: round(value), in: round(sin), out: round(sout), continuity });
/** Catmull-Rom (continuity C1 or C0) and B-spline (C2 or C0) keys. */
const ck = (time, value, continuity = 'C1') => ({ time: rt(time), value: round(value), continuity });
const sk = (time, value, continuity = 'C2') => ({ time: rt(time), value: round(value), continuity });
/** Linear and step keys. */
const lk = (time, value) => ({ time: rt(time), value: round(value, 4), continuity: 'C0' });

/** The time at which a Bezier track segment from key a to key b first reaches `value`. */
function firstCrossing(a, b, value) {
  const at = (u, i) => {
    const w = [(1 - u) ** 3, 3 * (1 - u) ** 2 * u, 3 * (1 - u) * u * u, u ** 3];
    const P = [[a.time, a.value], a.out, b.in, [b.time, b.value]];
    return w.reduce((s, wk, k) => s + wk * P[k][i], 0);
  };
  const sign = Math.sign(at(0, 1) - value);
  let lo = 0, hi = 1;
  for (let u = 0; u <= 1; u += 1 / 256) if (Math.sign(at(u, 1) - value) !== sign) { hi = u; break; } else lo = u;
  for (let i = 0; i < 50; i++) { const m = (lo + hi) / 2; if (Math.sign(at(m, 1) - value) === sign) lo = m; else hi = m; }
  return at(hi, 0);
}

function animatedDocument({ curves, background, nodes, duration, loop = true, tracks }) {
  return {
    format: 'spline-studio',
    version: 2,
    curves: normalCurves(curves),
    scene: { width: SCENE.width, height: SCENE.height, background, nodes },
    animation: { duration, fps: FPS, loop, tracks },
  };
}

// ---------------------------------------------------------------- fish.json

/**
 * A koi seen from above, swimming round a pond along a closed B-spline path at constant speed
 * (a linear path track, orient on), its tail a child node wagging about the tail's joint
 * (Hermite, pingpong, two wags a second). Lily pads float over the water and drift (B-spline
 * tracks); the fish passes under them.
 */
export function fish() {
  const duration = 6;
  const curves = [];

  // The pond floor: a few pebbles, static free curves drawn first.
  const pebbles = [
    [[90, 620], 34, 22, 10], [[150, 660], 22, 15, -20], [[1190, 90], 40, 26, 30], [[1120, 60], 20, 14, 0],
    [[640, 400], 26, 17, 60], [[688, 420], 16, 11, 10], [[470, 70], 24, 15, -15], [[900, 690], 30, 18, 5],
    [[60, 250], 18, 13, 40], [[1240, 420], 22, 16, -30],
  ];
  pebbles.forEach(([c, rx, ry, turn], i) => curves.push(blob(`pebble-${i + 1}`, `Pebble ${i + 1}`, c, rx, ry,
    style('none', i % 3 === 0 ? '#0c6a85' : i % 3 === 1 ? '#1186a3' : '#0b5f78', 0), turn,
    [1, 0.94, 1.05, 0.97, 1.02, 0.93, 1.04, 0.98])));

  // The swim path: a closed B-spline, a faint thin line on the water.
  const path = curve('swim-path', 'Swim path', 'bspline', true, [
    [230, 180], [520, 110], [860, 150], [1140, 250], [1110, 520], [820, 610], [560, 470], [300, 600], [110, 420],
  ].map((p) => pt(p, 'C2')), style('#cffafe59', 'none', 1.5));
  curves.push(path);

  // The koi, drawn facing +x about its own origin (the pivot, which rides on the path).
  const body = 'koi', tail = 'koi-tail';
  const tailCurves = [
    outline('M-54 8 C-68 7 -80 6 -92 5 C-104 12 -118 30 -140 40 C-150 43 -158 38 -158 30 C-148 20 -136 10 -130 0 C-136 -10 -148 -20 -158 -30 C-158 -38 -150 -43 -140 -40 C-118 -30 -104 -12 -92 -5 C-80 -6 -68 -7 -54 -8 Z',
      'koi-fin', 'Tail fin', style('#c2410c', '#fdba74d9', 2)),
    curve('koi-fin-rays', 'Tail fin rays', 'catmull-rom', false, [pt([-148, 30], 'C0'), pt([-100, 4], 'C0'), pt([-148, -30], 'C0')], style('#ea580c80', 'none', 1.5)),
  ];
  const bodyCurves = [
    outline('M46 24 C44 38 34 52 18 58 C8 61 2 55 6 47 C12 38 20 32 26 26 Z', 'koi-fin-r', 'Right fin', style('#c2410c', '#fed7aacc', 2)),
    outline('M46 -24 C44 -38 34 -52 18 -58 C8 -61 2 -55 6 -47 C12 -38 20 -32 26 -26 Z', 'koi-fin-l', 'Left fin', style('#c2410c', '#fed7aacc', 2)),
    curve('koi-body', 'Koi body', 'bezier', true, [
      bez([98, 0], 90, 16),
      bez([48, 30], 176, 26),
      bez([-28, 21], 188, 28),
      bez([-66, 9], 196, 12, 270, 7),
      bez([-66, -9], 270, 7, -16, 12),
      bez([-28, -21], -8, 28),
      bez([48, -30], 4, 26),
    ], style('#c2410c', '#fff7ed', 2.5)),
    blob('koi-patch-head', 'Head patch', [56, -3], 24, 17, style('none', '#f97316', 0), 8, [1, 0.9, 1.1, 0.95, 1, 1.08, 0.9, 1]),
    blob('koi-patch-back', 'Back patch', [-14, 5], 22, 11, style('none', '#ef4444', 0), -6, [1, 1.1, 0.9, 1, 1.05, 0.92, 1, 1.05]),
    curve('koi-spine', 'Dorsal fin', 'catmull-rom', false, [pt([30, 0], 'C0'), pt([-10, 1], 'C1'), pt([-50, 0], 'C0')], style('#c2410c', 'none', 2)),
    circle('koi-eye-l', 'Left eye', [78, -15], 4, style('#1c1917', '#1c1917', 1)),
    circle('koi-eye-r', 'Right eye', [78, 15], 4, style('#1c1917', '#1c1917', 1)),
  ];
  curves.push(...tailCurves, ...bodyCurves);

  // Lily pads over the water: a disc with a notch, and a flower on one.
  const padStyle = style('#3f6212', '#65a30d', 2.5), veinStyle = style('#4d7c0f', 'none', 1.5);
  const pad = (id, [cx, cy], r, notch) => {
    const a0 = notch - 14, a1 = notch + 14, on = (a, rr = r) => [cx + rr * Math.cos(rad(a)), cy + rr * Math.sin(rad(a))];
    const p0 = on(a1), p1 = on(a0);
    return outline(`M${cx} ${cy} L${p0[0]} ${p0[1]} A${r} ${r} 0 0 1 ${on(a1 + 166)[0]} ${on(a1 + 166)[1]} A${r} ${r} 0 0 1 ${p1[0]} ${p1[1]} Z`, id, 'Lily pad', padStyle);
  };
  const vein = (id, [cx, cy], r, notch) => {
    const tip = (a) => pt([cx + 0.78 * r * Math.cos(rad(notch + a)), cy + 0.78 * r * Math.sin(rad(notch + a))], 'C0');
    return curve(id, 'Veins', 'catmull-rom', false, [tip(75), pt([cx, cy], 'C0'), tip(180), pt([cx, cy], 'C0'), tip(285)], veinStyle);
  };
  const pads = [
    { id: 'pad-1', c: [360, 190], r: 66, notch: 200, drift: 6 },
    { id: 'pad-2', c: [930, 560], r: 58, notch: -40, drift: -5 },
    { id: 'pad-3', c: [1150, 330], r: 44, notch: 120, drift: 7 },
    { id: 'pad-4', c: [170, 560], r: 40, notch: 30, drift: -6 },
  ];
  const padCurves = {};
  for (const p of pads) {
    padCurves[p.id] = [`${p.id}-leaf`, `${p.id}-veins`];
    curves.push(pad(`${p.id}-leaf`, p.c, p.r, p.notch), vein(`${p.id}-veins`, p.c, p.r, p.notch));
  }
  // A water lily on pad 2: five petals round a yellow heart.
  const [fx, fy] = [pads[1].c[0] - 6, pads[1].c[1] + 4];
  for (let i = 0; i < 5; i++) {
    const a = i * 72 - 90, L = 30, w = 12, d = dir(a), n = [-d[1], d[0]];
    const at = (l, m) => [fx + d[0] * l + n[0] * m, fy + d[1] * l + n[1] * m];
    curves.push(curve(`lily-petal-${i + 1}`, `Petal ${i + 1}`, 'bezier', true, [
      { p: rp([fx, fy]), in: rp(at(0.45 * L, -w)), out: rp(at(0.45 * L, w)), continuity: 'C0' },
      { p: rp(at(L, 0)), in: rp(at(L, 0.75 * w)), out: rp(at(L, -0.75 * w)), continuity: 'C1' },
    ], style('#be185d', '#fbcfe8', 1.5)));
    padCurves['pad-2'].push(`lily-petal-${i + 1}`);
  }
  curves.push(circle('lily-heart', 'Lily heart', [fx, fy], 7, style('#ca8a04', '#fde047', 1.5)));
  padCurves['pad-2'].push('lily-heart');

  // Where the fish starts: the path's start point.
  const start = pointAtLength(path, 0);
  const nodes = [
    node(body, 'Koi', bodyCurves.map((c) => c.id), { translate: start }),
    node(tail, 'Koi tail', tailCurves.map((c) => c.id), { parent: body, pivot: [-60, 0] }),
    ...pads.map((p) => node(p.id, `Lily pad ${p.id.slice(-1)}`, padCurves[p.id], { pivot: p.c })),
  ];
  // The tail node first in the list would draw it behind the body whichever order a renderer uses
  // for siblings; the tail is listed right after its parent so the hierarchy reads top-down, and
  // the tail's curves come before the body's in the document's curve list.
  const tracks = [
    // Once round the pond per loop, at constant speed.
    track('koi-swim', body, 'path', 'linear', [lk(0, 0), lk(duration, 1)], 'loop', { curve: path.id, orient: true }),
    // Tail wag: from one side to the other in a quarter second, eased at both ends; pingpong
    // repeats it, two full wags a second (twelve per lap).
    track('koi-wag', tail, 'rotate', 'hermite', [hk(0, -22, 0), hk(0.25, 22, 0)], 'pingpong'),
    // Lily pads turn a few degrees and back, slowly (B-spline: a smooth drift that only
    // approaches its control values; evenly spaced keys keep it smooth in time, and doubled end
    // keys make it start and end level, so the loop joins without a kink).
    ...pads.map((p, i) => track(`${p.id}-drift`, p.id, 'rotate', 'bspline',
      [0, 0, 1, i % 2 ? 0.3 : -0.2, -0.8, 0, 0].map((v, j) => sk(j, v * p.drift)), 'loop')),
  ];
  return animatedDocument({ curves, background: '#0e7490', nodes, duration, tracks });
}

// ---------------------------------------------------------------- ball.json

/**
 * A beach ball thrown in from the left: five bounces, each lower, then it rolls off to the right.
 * translate.y is Bezier (each half arc an exact parabola: slow at the top, fast at the floor),
 * translate.x and the spin are linear, squash and stretch are Hermite, about a pivot at the
 * ball's bottom, so the ball squashes onto the floor. The shadow's size and opacity follow the
 * height: its Bezier tracks are the height track mapped linearly.
 */
export function ball() {
  const duration = 4.5, floor = 600, R = 64;
  const cx = 0, cy = floor - R; // the ball is drawn at x = 0 resting on the floor; translate moves it
  const x0 = -90, x1 = SCENE.width + 90;
  const h0 = 420, fall = 18; // first fall: 420 px in 18 frames
  const g = (2 * h0) / (fall * F) ** 2; // px / s²
  const halves = [13, 9, 6, 4]; // frames of each later half arc (up = down)
  const contact = 2; // frames on the floor at each impact (squash)

  // The timeline, counted in frames: frame 0 is the top of the first fall. Each half arc is an
  // exact parabola (a cubic Bezier with handles a third of the way along, at the top's height and
  // at two thirds of it); each impact is `contact` frames flat on the floor.
  const yKeys = [], sx = [], sy = [];
  const squash = (rel) => [1 + 0.34 * rel, 1 - 0.4 * rel]; // [scale.x, scale.y] at the deepest squash
  const stretch = (rel) => [1 - 0.1 * rel, 1 + 0.2 * rel];
  // Times are stored to 1e-4 s: the start of a contact rounds down and its end up, so that the
  // frames at both ends (i / fps) fall inside the contact and show the ball on the floor.
  const down = (f) => Math.floor((f / FPS) * 1e4) / 1e4, up = (f) => Math.ceil((f / FPS) * 1e4) / 1e4;
  let top = 0, n = fall, h = h0;
  yKeys.push(bk(0, -h, null, [(n * F) / 3, -h])); // at the top: level (it arrives flying level)
  sx.push(hk(0, 1)); sy.push(hk(0, 1));
  for (let k = 0; k <= halves.length; k++) {
    const fc = top + n, fl = fc + contact, tc = down(fc), tl = up(fl), T = n * F;
    const rel = n / fall; // impact speed relative to the first (g T)
    const m = halves[k] ?? 0, Tn = m * F, hn = (g * Tn * Tn) / 2;
    yKeys.push(bk(tc, 0, [tc - T / 3, -(2 * h) / 3], [tc + (contact * F) / 3, 0], 'C0'));
    yKeys.push(bk(tl, 0, [tl - (contact * F) / 3, 0], m ? [tl + Tn / 3, -(2 * hn) / 3] : null, 'C0'));
    const [ax, ay] = stretch(rel), [qx, qy] = squash(rel);
    sx.push(hk((fc - 1) / FPS, ax), hk((fc + 1) / FPS, qx)); sy.push(hk((fc - 1) / FPS, ay), hk((fc + 1) / FPS, qy));
    if (m) {
      const [bx, by] = stretch(m / fall), tt = (fl + m) / FPS;
      sx.push(hk((fl + 1) / FPS, bx)); sy.push(hk((fl + 1) / FPS, by));
      yKeys.push(bk(tt, -hn, [tt - Tn / 3, -hn], [tt + Tn / 3, -hn], 'C1'));
      sx.push(hk(tt, 1)); sy.push(hk(tt, 1));
      top = fl + m; n = m; h = hn;
    } else {
      sx.push(hk((fl + 1) / FPS, 1)); sy.push(hk((fl + 1) / FPS, 1));
    }
  }
  const travel = [lk(0, x0), lk(duration, x1)];
  const spin = ((x1 - x0) / R) * (180 / Math.PI); // rolling without slipping, degrees

  // Shadow: scale and opacity linear in the height, so the same Bezier keys, mapped.
  const map = (keys, a, b) => keys.map((k) => ({ ...k, value: round(a + b * k.value), in: [k.in[0], round(a + b * k.in[1])], out: [k.out[0], round(a + b * k.out[1])] }));
  const shadowScale = map(yKeys, 1, 0.6 / h0), shadowOpacity = map(yKeys, 1, 0.7 / h0);

  const curves = [];
  curves.push(curve('wall', 'Wall', 'catmull-rom', true, [[0, 0], [SCENE.width, 0], [SCENE.width, floor], [0, floor]].map((p) => pt(p, 'C0')), style('none', '#fef3c7', 0)));
  curves.push(curve('floor', 'Floor', 'catmull-rom', true, [[0, floor], [SCENE.width, floor], [SCENE.width, SCENE.height], [0, SCENE.height]].map((p) => pt(p, 'C0')), style('none', '#fcd34d', 0)));
  curves.push(curve('floor-line', 'Floor line', 'bezier', false, [bez([0, floor], 0, 0), bez([SCENE.width, floor], 0, 0)], style('#92400e', 'none', 4)));
  for (let i = 0; i < 9; i++) { // floor boards
    const x = 70 + i * 150;
    curves.push(curve(`board-${i + 1}`, `Board ${i + 1}`, 'bezier', false, [bez([x, floor + 2], 0, 0), bez([x - 60, SCENE.height], 0, 0)], style('#d9770680', 'none', 2)));
  }
  curves.push(blob('shadow', 'Shadow', [cx, floor + 3], R * 0.95, 9, style('none', '#78350f80', 0)));
  const k = 0.5522847498 * R, d = 0.42 * R;
  const ballCurves = [
    circle('ball-skin', 'Ball', [cx, cy], R, style('#7f1d1d', '#ef4444', 3)),
    // Two gores between the poles (half ellipses against the outline): yellow left, blue right.
    curve('gore-left', 'Yellow gore', 'bezier', true, [
      bez([cx, cy - R], 0, 0.5522847498 * d, 180, k, 'C0'), bez([cx - R, cy], 90, k),
      bez([cx, cy + R], 0, k, 180, 0.5522847498 * d, 'C0'), bez([cx - d, cy], 270, k),
    ], style('#7f1d1d', '#fde047', 2)),
    curve('gore-right', 'Blue gore', 'bezier', true, [
      bez([cx, cy - R], 180, 0.5522847498 * d, 0, k, 'C0'), bez([cx + R, cy], 90, k),
      bez([cx, cy + R], 180, k, 0, 0.5522847498 * d, 'C0'), bez([cx + d, cy], 270, k),
    ], style('#7f1d1d', '#60a5fa', 2)),
  ];
  // A highlight at the upper left: a crescent hugging the outline, on a node that does not spin.
  const shine = outline(`M${cx - 46} ${cy - 8} C${cx - 46} ${cy - 30} ${cx - 30} ${cy - 46} ${cx - 10} ${cy - 50} C${cx - 24} ${cy - 40} ${cx - 34} ${cy - 26} ${cx - 46} ${cy - 8} Z`,
    'ball-shine', 'Shine', style('none', '#ffffffd9', 0));
  curves.push(...ballCurves, shine);

  const nodes = [
    node('shadow', 'Shadow', ['shadow'], { pivot: [cx, floor + 3], translate: [x0, 0] }),
    node('ball', 'Ball', [], { pivot: [cx, floor], translate: [x0, -h0] }),
    node('ball-spin', 'Spin', ballCurves.map((c) => c.id), { parent: 'ball', pivot: [cx, cy] }),
    node('ball-shine', 'Shine', ['ball-shine'], { parent: 'ball' }),
  ];
  const tracks = [
    track('ball-x', 'ball', 'translate.x', 'linear', travel),
    track('ball-y', 'ball', 'translate.y', 'bezier', yKeys),
    track('ball-squash-x', 'ball', 'scale.x', 'hermite', sx),
    track('ball-squash-y', 'ball', 'scale.y', 'hermite', sy),
    track('ball-roll', 'ball-spin', 'rotate', 'linear', [lk(0, 0), lk(duration, round(spin, 1))]),
    track('shadow-x', 'shadow', 'translate.x', 'linear', travel),
    track('shadow-scale-x', 'shadow', 'scale.x', 'bezier', shadowScale),
    track('shadow-scale-y', 'shadow', 'scale.y', 'bezier', shadowScale),
    track('shadow-fade', 'shadow', 'opacity', 'bezier', shadowOpacity),
  ];
  return animatedDocument({ curves, background: '#fef3c7', nodes, duration, tracks });
}

// ---------------------------------------------------------------- word.json

/**
 * "Spline" from letters.json, each letter a node (the counters of p and e cut out by fillRule
 * evenodd), flying in from the upper right one after another and landing with overshoot:
 * translate.y and rotate are Bezier with handles past the rest value, translate.x Hermite,
 * scale Catmull-Rom (a squash as it lands), opacity linear. A caret (step tracks) waits where
 * the next letter lands and blinks. The whole word, a parent node, fades out before the loop.
 */
export function word(letters) {
  const duration = 4.5, background = '#f8fafc';
  const byId = new Map(letters.curves.map((c) => [c.id, c]));
  const groups = [
    { id: 'S', curves: ['S'], fill: '#f472b6' },
    { id: 'p', curves: ['p', 'p-counter'], fill: '#fb923c' },
    { id: 'l', curves: ['l'], fill: '#facc15' },
    { id: 'i', curves: ['i', 'i-dot'], fill: '#4ade80' },
    { id: 'n', curves: ['n'], fill: '#38bdf8' },
    { id: 'e', curves: ['e', 'e-counter'], fill: '#a78bfa' },
  ];
  // Scale the word up about its middle and centre it in the scene.
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of letters.curves) {
    const b = bounds(c);
    x0 = Math.min(x0, b.min[0]); y0 = Math.min(y0, b.min[1]); x1 = Math.max(x1, b.max[0]); y1 = Math.max(y1, b.max[1]);
  }
  const k = 1.2, mid = [(x0 + x1) / 2, (y0 + y1) / 2], at = [SCENE.width / 2, SCENE.height / 2 + 10];
  const place = (p) => [at[0] + k * (p[0] - mid[0]), at[1] + k * (p[1] - mid[1])];
  const baseline = place([0, 380])[1];
  const ink = '#1e1b4b';
  const curves = [];
  const nodes = [node('word', 'Word', [], { pivot: at })];
  const tracks = [];
  const stagger = 0.22, flight = 0.8, first = 0.3;
  const landings = [];
  groups.forEach((gr, i) => {
    const cs = gr.curves.map((id, j) => {
      const c = mapCurve(byId.get(id), place, k);
      // Counters keep the background colour: cut out by evenodd, and right even if drawn alone.
      return { ...c, style: style(ink, j > 0 && id.endsWith('counter') ? background : gr.fill, 3) };
    });
    curves.push(...cs);
    let bx0 = Infinity, bx1 = -Infinity;
    for (const c of cs) { const b = bounds(c); bx0 = Math.min(bx0, b.min[0]); bx1 = Math.max(bx1, b.max[0]); }
    const id = `letter-${gr.id}`, pivot = [(bx0 + bx1) / 2, baseline];
    nodes.push(node(id, `Letter ${gr.id}`, cs.map((c) => c.id), { parent: 'word', fillRule: gr.curves.length > 1 && gr.curves[1].endsWith('counter') ? 'evenodd' : null, pivot }));
    const s = first + i * stagger, e = s + flight;
    const turn = [-40, 32, -28, 36, -34, 30][i];
    // Drop from above the scene, fast then slowing; the last handle lies below the baseline, so
    // the letter dips a little past its place and settles back.
    const drop = [bk(s, -560, null, [s + 0.3 * flight, -60], 'C1'), bk(e, 0, [s + 0.62 * flight, 70], null, 'C1')];
    tracks.push(track(`${id}-y`, id, 'translate.y', 'bezier', drop));
    // From the right, arcing in (Hermite: fast start, level arrival).
    tracks.push(track(`${id}-x`, id, 'translate.x', 'hermite', [hk(s, 240, -900), hk(s + 0.7 * flight, 0, 0)]));
    // Turning upright, past it and back.
    tracks.push(track(`${id}-turn`, id, 'rotate', 'bezier', [
      bk(s, turn, null, [s + 0.35 * flight, turn * 0.3]),
      bk(e + 0.1, 0, [s + 0.75 * flight, -turn * 0.35], null),
    ]));
    // Growing in, a squash as it lands (about the pivot on the baseline), a small rebound.
    const land = firstCrossing(drop[0], drop[1], 0); // reaches the baseline
    // Catmull-Rom keys evenly spaced (its slopes are per key step, so even steps keep it smooth in
    // time): growing for four steps, the squash on landing, a rebound, rest.
    const b = (land - s) / 4, grow = (vs) => vs.map((v, j) => ck(s + j * b, v));
    tracks.push(track(`${id}-sx`, id, 'scale.x', 'catmull-rom', grow([0.4, 0.6, 0.8, 0.96, 1.16, 0.95, 1, 1])));
    tracks.push(track(`${id}-sy`, id, 'scale.y', 'catmull-rom', grow([0.4, 0.62, 0.85, 1.06, 0.82, 1.05, 1, 1])));
    tracks.push(track(`${id}-fade`, id, 'opacity', 'linear', [lk(s, 0), lk(s + 0.2, 1)]));
    landings.push({ time: land, right: bx1 });
  });

  // The caret: a bar just left of the word; it jumps (step) past each letter as it lands,
  // and blinks (step, loop) all along.
  const firstLeft = place([x0, 0])[0] - 14, top = place([0, 140])[1], bottom = baseline;
  curves.push(curve('caret', 'Caret', 'catmull-rom', true, [[firstLeft - 3, top], [firstLeft + 3, top], [firstLeft + 3, bottom], [firstLeft - 3, bottom]].map((p) => pt(p, 'C0')), style('none', ink, 0)));
  nodes.push(node('caret', 'Caret', ['caret'], { parent: 'word' }));
  tracks.push(track('caret-x', 'caret', 'translate.x', 'step', [lk(0, 0), ...landings.map((l) => lk(l.time, l.right + 14 - firstLeft))]));
  tracks.push(track('caret-blink', 'caret', 'opacity', 'step', [lk(0, 1), lk(0.4, 0), lk(0.8, 1)], 'loop'));
  // The word holds, then fades out before the loop starts again.
  tracks.push(track('word-fade', 'word', 'opacity', 'linear', [lk(3.7, 1), lk(4.3, 0)]));
  return animatedDocument({ curves, background, nodes, duration, tracks });
}

// ---------------------------------------------------------------- welcome.json

/**
 * The welcome cat (built by make-examples.js) as a version 2 document: the same curves, in the
 * same order, with the tail a node swishing about its base (Catmull-Rom, loop). The base of the
 * tail is hidden behind the cat; the pivot is where the tail leaves the cat's side.
 */
export function welcomeAnimated(cat) {
  const duration = 4;
  const doc = {
    format: 'spline-studio',
    version: 2,
    curves: cat.curves,
    // The page fits the drawing (x 40-760, y 54-446): the cat is framed as it was before it moved.
    scene: { width: 800, height: 500, background: '#ffffff', nodes: [
      node('tail', 'Tail', ['tail'], { pivot: [262, 420] }),
    ] },
    animation: { duration, fps: FPS, loop: true, tracks: [] },
  };
  // Positive degrees turn clockwise on screen: the tail, to the left of its base, rises. Keys are
  // evenly spaced and the first step equals the last (0 - 6 = 6 - 12), so the Catmull-Rom slopes
  // at the two ends agree and the loop has no kink.
  const swish = [6, 0, 10, 3, 13, 2, 9, 12, 6];
  doc.animation.tracks.push(track('tail-swish', 'tail', 'rotate', 'catmull-rom',
    swish.map((v, i) => ck((i * duration) / (swish.length - 1), v)), 'loop'));
  return doc;
}

/** Path length helper for the tests and previews. */
export const pathLength = (c) => arcLength(c);
