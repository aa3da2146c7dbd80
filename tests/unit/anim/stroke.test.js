// The WebGL2 stroke tessellation (src/anim/render/stroke.js, dash.js): caps and joins cover the
// exact SVG stroke shape, cap areas match their formulas, the miter limit of 4 falls back to bevel,
// dashes split a curve by arc length so that their lengths add up exactly, and Skia's measure tends
// to the true length.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { rng, approx } from '../helpers.js';
import { area, covered } from './triangles.js';
import { strokeTriangles, dotTriangles, arcStep } from '../../../src/anim/render/stroke.js';
import { dashStart, dashIntervals, dashPieces, measureCubic, cubicLength, arcLengths, cornersOf } from '../../../src/anim/render/dash.js';
import { flattenCurve } from '../../../src/anim/render/flatten.js';
import { curveGeometry } from '../../../src/anim/render/geometry.js';


test('caps: areas of a straight line of length L and half width h: butt 2hL, square 2h(L + 2h), round 2hL plus two inscribed half discs', () => {
  const L = 100, h = 5, tol = 0.05, line = [0, 0, 40, 0, L, 0];
  approx(area(strokeTriangles(line, false, h, tol, [], { cap: 'butt' })), 2 * h * L, 1e-9);
  approx(area(strokeTriangles(line, false, h, tol, [], { cap: 'square' })), 2 * h * (L + 2 * h), 1e-9);
  const k = Math.ceil(Math.PI / arcStep(h, tol)), half = 0.5 * h * h * k * Math.sin(Math.PI / k);
  approx(area(strokeTriangles(line, false, h, tol, [], { cap: 'round' })), 2 * h * L + 2 * half, 1e-9);
  assert.ok(Math.abs(half - (Math.PI * h * h) / 2) < tol * Math.PI * h, 'the half disc is within tol of the circle');
});

test('a zero-length dash: a disc (round), an axis-aligned square of side 2h (square, as Chromium), nothing (butt)', () => {
  const h = 4, tol = 0.01, k = Math.ceil((2 * Math.PI) / arcStep(h, tol));
  approx(area(dotTriangles(10, 20, h, tol, 'round')), 0.5 * h * h * k * Math.sin((2 * Math.PI) / k), 1e-9);
  const sq = dotTriangles(10, 20, h, tol, 'square');
  approx(area(sq), 4 * h * h, 1e-9);
  assert.ok(covered(sq, [10 + 0.99 * h, 20 - 0.99 * h]) && !covered(sq, [10 + 1.01 * h, 20]));
  assert.equal(dotTriangles(10, 20, h, tol, 'butt').length, 0);
});

// Hairlines (webgl2.js) widen a stroke by moving every vertex out from its centre by a factor k.
const widened = (tris, centres, k) => tris.map((v, i) => centres[i] + k * (v - centres[i]));

test('centres: every stroke vertex has one; widening by k about them gives the stroke of half width k h', () => {
  const h = 0.2, k = 3.125, tol = 1e-9, zig = [0, 0, 30, 0, 35, 20, 60, 22, 62, -10, 90, -8];
  for (const join of ['miter', 'bevel']) {
    for (const closed of [false, true]) {
      const centres = [], tris = strokeTriangles(zig, closed, h, tol, [], { cap: 'butt', join, centres });
      assert.equal(centres.length, tris.length, `${join}${closed ? ', closed' : ''}: a centre a vertex`);
      const wide = strokeTriangles(zig, closed, k * h, tol, [], { cap: 'butt', join });
      approx(area(widened(tris, centres, k)), area(wide), 1e-9);
    }
  }
  // Caps and a dot: the half discs and squares grow about their own centres (the same chords).
  const L = 100, line = [0, 0, 40, 0, L, 0], t2 = 0.05, n = Math.ceil(Math.PI / arcStep(h, t2));
  const c1 = [], round = strokeTriangles(line, false, h, t2, [], { cap: 'round', centres: c1 });
  approx(area(widened(round, c1, k)), 2 * k * h * L + k * k * h * h * n * Math.sin(Math.PI / n), 1e-9);
  const c2 = [], square = strokeTriangles(line, false, h, t2, [], { cap: 'square', centres: c2 });
  approx(area(widened(square, c2, k)), 2 * k * h * (L + 2 * k * h), 1e-9);
  const c3 = [], dot = dotTriangles(10, 20, h, t2, 'square', [], c3);
  approx(area(widened(dot, c3, k)), 4 * k * k * h * h, 1e-9);
  assert.ok(covered(widened(dot, c3, k), [10 + 0.99 * k * h, 20 + 0.99 * k * h]), 'the dot grows about its own centre');
});

// The exact stroke of the open polyline (-a, 0) -> (0, 0) -> (0, a) (a right angle, turning right
// on screen with y down) with butt caps: the two rectangles plus the join on the outer corner.
function rightAngle(join, h, a, p) {
  const [x, y] = p;
  const inA = x >= -a && x <= 0 && Math.abs(y) <= h, inB = y >= 0 && y <= a && Math.abs(x) <= h;
  if (inA || inB) return true;
  if (!(x > 0 && y < 0)) return false;
  if (join === 'miter') return x <= h && y >= -h;
  if (join === 'round') return x * x + y * y <= h * h;
  return x - y <= h; // bevel: the chord from (0, -h) to (h, 0)
}

test('joins: miter, round and bevel at a right angle cover exactly the SVG stroke shape (away from its edges)', () => {
  const h = 6, a = 40, tol = 0.05, pts = [-a, 0, 0, 0, 0, a], rand = rng(11);
  for (const join of ['miter', 'round', 'bevel']) {
    const tris = strokeTriangles(pts, false, h, tol, [], { cap: 'butt', join });
    let checked = 0;
    for (let s = 0; s < 2500; s++) {
      const p = [-a - 5 + (a + 15) * rand(), -15 + (a + 20) * rand()];
      // Points within 2 tol of an edge of the shape are left out (chords, float error).
      const near = [[1, 0], [-1, 0], [0, 1], [0, -1], [0.7, 0.7], [-0.7, -0.7], [0.7, -0.7], [-0.7, 0.7]]
        .some(([dx, dy]) => rightAngle(join, h, a, [p[0] + 2 * tol * dx, p[1] + 2 * tol * dy]) !== rightAngle(join, h, a, p));
      if (near) continue;
      checked++;
      assert.equal(covered(tris, p), rightAngle(join, h, a, p), `${join} at ${p}`);
    }
    assert.ok(checked > 2000);
  }
});

test('miter limit 4: a miter is drawn while 1 / cos(turn / 2) <= 4 and falls back to bevel past it', () => {
  const h = 5, tol = 0.01;
  for (const [ratio, mitred] of [[3.9, true], [4.1, false]]) {
    const half = Math.acos(1 / ratio), turn = 2 * half; // the turn between the two directions
    const d = [Math.cos(turn), Math.sin(turn)];
    const pts = [-50, 0, 0, 0, 50 * d[0], 50 * d[1]];
    const tris = strokeTriangles(pts, false, h, tol, [], { cap: 'butt', join: 'miter' });
    // The outer bisector (turning clockwise on screen: the outer side is y < 0 side of the first leg).
    const bis = [Math.sin(half), -Math.cos(half)];
    const tip = h * ratio;
    assert.equal(covered(tris, [bis[0] * tip * 0.97, bis[1] * tip * 0.97]), mitred, `ratio ${ratio}: near the miter tip`);
    assert.ok(covered(tris, [bis[0] * h * Math.cos(half) * 0.97, bis[1] * h * Math.cos(half) * 0.97]), 'inside the bevel');
    assert.ok(!covered(tris, [bis[0] * tip * 1.03, bis[1] * tip * 1.03]), 'never past the miter tip');
  }
});

test('joins are styled only at corners: a smooth flattened curve with a miter join is the round strip', () => {
  const c = [];
  for (let i = 0; i < 64; i++) c.push(10 * Math.cos((i / 64) * 2 * Math.PI), 10 * Math.sin((i / 64) * 2 * Math.PI));
  const corners = new Uint8Array(64);
  const smooth = strokeTriangles(c, true, 8, 0.01, [], { join: 'miter', corners });
  const round = strokeTriangles(c, true, 8, 0.01, [], { join: 'round' });
  assert.deepEqual(smooth, round);
});

// The on-measure of a pattern from 0 to x (an independent count: whole periods, then entry by entry).
function onMeasure(dash, x) {
  const P = dash.reduce((a, b) => a + b, 0), ON = dash.filter((_, i) => i % 2 === 0).reduce((a, b) => a + b, 0);
  let n = Math.floor(x / P), r = x - n * P, m = n * ON;
  for (let i = 0; i < dash.length && r > 0; i++) { const v = Math.min(r, dash[i]); if (i % 2 === 0) m += v; r -= v; }
  return m;
}

test('dashes: the intervals\' lengths add up exactly to the pattern\'s on-measure over [offset, offset + L], any offset', () => {
  const rand = rng(3);
  for (let k = 0; k < 300; k++) {
    const n = 2 * (1 + Math.floor(rand() * 3)), dash = Array.from({ length: n }, () => Math.round(rand() * 200) / 10);
    if (!dash.some((v) => v > 0)) continue;
    const L = 1 + rand() * 500, offset = (rand() - 0.5) * 300, P = dash.reduce((a, b) => a + b, 0);
    const phi = ((offset % P) + P) % P;
    const spans = dashIntervals(L, dash, offset);
    const sum = spans.reduce((a, [s0, s1]) => a + (s1 - s0), 0);
    approx(sum, onMeasure(dash, phi + L) - onMeasure(dash, phi), 1e-9);
    for (let i = 0; i < spans.length; i++) {
      assert.ok(spans[i][0] >= 0 && spans[i][1] <= L && spans[i][0] <= spans[i][1]);
      if (i) assert.ok(spans[i][0] > spans[i - 1][1] || dash.some((v, j) => j % 2 && v === 0));
    }
  }
});

test('dashes: the pattern\'s phase at 0 (SVG: a positive offset moves the pattern back)', () => {
  assert.deepEqual(dashStart([10, 5], 0), { index: 0, left: 10 });
  assert.deepEqual(dashStart([10, 5], 3), { index: 0, left: 7 });
  assert.deepEqual(dashStart([10, 5], 12), { index: 1, left: 3 });
  assert.deepEqual(dashStart([10, 5], -3), { index: 1, left: 3 });
  assert.deepEqual(dashStart([0, 10], 0), { index: 0, left: 0 }); // a dot at the very start
  assert.deepEqual(dashIntervals(30, [0, 10], 0), [[0, 0], [10, 10], [20, 20]]);
});

test('dashes: pieces of a straight polyline start and end where the pattern says; interior vertices keep their corner flags', () => {
  const pts = [0, 0, 10, 0, 30, 0, 60, 0], S = new Float64Array([0, 10, 30, 60]);
  const pieces = dashPieces(pts, S, new Uint8Array([0, 1, 0, 0]), false, [12, 6], 0);
  assert.deepEqual(pieces.map((p) => [p.pts[0], p.pts[p.pts.length - 2]]), [[0, 12], [18, 30], [36, 48], [54, 60]]);
  assert.deepEqual(pieces[0].pts, [0, 0, 10, 0, 12, 0]);
  assert.deepEqual(pieces[0].corners, [0, 1, 0]);
});

test('dashes: on a closed square the dash through the start is one piece, joined at the start corner', () => {
  const pts = [0, 0, 100, 0, 100, 100, 0, 100, 0, 0], S = new Float64Array([0, 100, 200, 300, 400]);
  const pieces = dashPieces(pts, S, new Uint8Array([1, 1, 1, 1, 1]), true, [30, 20], 15);
  // The pattern is on over [0, 15], then [35, 65], ... and over [385, 400]: 385..400 + 0..15 is one dash.
  const last = pieces[pieces.length - 1];
  assert.deepEqual([last.pts[0], last.pts[1]], [0, 15]);
  assert.deepEqual(last.pts.slice(-2), [15, 0]);
  assert.ok(last.pts.some((v, i) => i % 2 === 0 && v === 0 && last.pts[i + 1] === 0), 'passes through the start corner');
  assert.equal(last.corners[last.pts.findIndex((v, i) => i % 2 === 0 && v === 0 && last.pts[i + 1] === 0) / 2], 1);
  approx(pieces.reduce((a, p) => a + (p.s1 - p.s0), 0), 8 * 30, 1e-9);
});

test('measure: Skia\'s chord measure tends to the true length (Gauss-Legendre), and a straight cubic has its chord\'s length', () => {
  const seg = [[0, 0], [40, 80], [120, -30], [160, 50]];
  // The true length: a polyline of 100,000 steps (its error is below 1e-8 here).
  let exact = 0;
  const B = (t) => { const u = 1 - t; return [0, 1].map((k) => u * u * u * seg[0][k] + 3 * u * u * t * seg[1][k] + 3 * u * t * t * seg[2][k] + t * t * t * seg[3][k]); };
  for (let i = 0; i < 100000; i++) { const a = B(i / 100000), b = B((i + 1) / 100000); exact += Math.hypot(b[0] - a[0], b[1] - a[1]); }
  let prev = Infinity;
  for (const tol of [1, 0.1, 0.01, 0.001]) {
    const m = measureCubic(seg, tol), s = m[m.length - 1];
    assert.ok(s <= exact + 1e-9, 'chords are never longer than the curve');
    assert.ok(exact - s < prev, 'closer as tol shrinks');
    prev = exact - s;
  }
  assert.ok(prev < 1e-5 * exact);
  // Gauss-Legendre (8 points) on halves of the cubic.
  approx(cubicLength(seg, 0, 0.5) + cubicLength(seg, 0.5, 1), exact, 1e-6);
  const line = [[0, 0], [0, 0], [30, 40], [30, 40]];
  approx(measureCubic(line, 0.5).at(-1), 50, 1e-12);
});

test('a dashed curve: cumulative lengths match the measure, corners sit at C0 keys, and the dashes cover the pattern\'s share', () => {
  const k = (p, i, o, continuity = 'C0') => ({ p, in: i, out: o, continuity });
  const curve = { id: 'c', type: 'bezier', closed: false, hidden: false, style: { stroke: '#000', fill: 'none', width: 2, dash: [7, 3] },
    keys: [k([0, 0], [0, 0], [30, 40]), k([60, 0], [50, 30], [80, 20], 'C0'), k([120, 0], [100, 40], [120, 0])] };
  const flat = flattenCurve(curve, 0.05), S = arcLengths(curve, flat, 0.5), C = cornersOf(curve, flat);
  assert.equal(C[flat.starts[1]], 1, 'the C0 key with a kink is a corner');
  assert.equal(C.reduce((a, b) => a + b, 0), 1);
  const L = S[S.length - 1], pieces = dashPieces(flat.points, S, C, false, [7, 3], 0);
  approx(pieces.reduce((a, p) => a + (p.s1 - p.s0), 0), onMeasure([7, 3], L), 1e-9);
  const g = curveGeometry(curve, 0, 0.25);
  assert.ok(g.stroke.length > 0 && area(g.stroke) < 2 * 1 * L, 'the dashed stroke covers less than the solid one');
});
