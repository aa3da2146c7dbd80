// The renderer's pure geometry (src/anim/render: flatten.js, tessellate.js, geometry.js): the
// polylines stay within tolerance of the exact Bezier form, fans carry the winding number, and
// strokes cover the pen's sweep (the polyline grown by half the width) and nothing more.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { rng, randomCurve, bernstein, makeCurve, TYPES } from '../helpers.js';
import { covered, winding } from './triangles.js';
import { toBeziers } from '../../../src/splines/index.js';
import { flattenCurve, stepsFor } from '../../../src/anim/render/flatten.js';
import { fanTriangles, directFan, strokeTriangles, dedupe, signedArea, arcStep } from '../../../src/anim/render/tessellate.js';
import { levelFor, levelFits, curveGeometry, fillOf } from '../../../src/anim/render/geometry.js';

const distToSegment = (p, a, b) => {
  const dx = b[0] - a[0], dy = b[1] - a[1], L2 = dx * dx + dy * dy;
  const t = L2 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2)) : 0;
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
};
const pointsOf = (flat) => Array.from({ length: flat.length / 2 }, (_, i) => [flat[2 * i], flat[2 * i + 1]]);

const square = (x0, y0, x1, y1) => [x0, y0, x1, y0, x1, y1, x0, y1];

test('flattening: every point of the exact Bezier is within tol of its polyline, for every type', () => {
  const rand = rng(11);
  for (const type of TYPES) {
    for (const closed of [false, true]) {
      for (const tol of [1, 0.1, 0.01]) {
        const curve = randomCurve(rand, type, { n: 7, closed, size: 100 });
        const bez = toBeziers(curve), flat = flattenCurve(curve, tol);
        assert.equal(flat.starts.length, bez.length + 1);
        let worst = 0;
        bez.forEach((b, i) => {
          const pts = pointsOf(flat.points.slice(2 * flat.starts[i], 2 * flat.starts[i + 1] + 2));
          for (let k = 0; k <= 200; k++) {
            const q = bernstein(b, k / 200);
            let d = Infinity;
            for (let j = 0; j + 1 < pts.length; j++) d = Math.min(d, distToSegment(q, pts[j], pts[j + 1]));
            worst = Math.max(worst, d);
          }
        });
        assert.ok(worst <= tol * (1 + 1e-9), `${type} ${closed ? 'closed' : 'open'} tol ${tol}: ${worst}`);
      }
    }
  }
});

test('flattening: the polyline starts and ends on the keys and a closed curve comes back to its start', () => {
  const rand = rng(3), curve = randomCurve(rand, 'bezier', { n: 5, closed: true });
  const { points, count } = flattenCurve(curve, 0.1), p0 = curve.keys[0].p;
  assert.deepEqual([points[0], points[1]], p0);
  assert.ok(Math.hypot(points[2 * count - 2] - p0[0], points[2 * count - 1] - p0[1]) < 1e-12);
});

test('flattening: a straight segment is one step; steps grow as 1/sqrt(tol)', () => {
  assert.equal(stepsFor([[0, 0], [1, 1], [2, 2], [3, 3]], 0.01), 1);
  const b = [[0, 0], [0, 100], [100, 100], [100, 0]];
  const n1 = stepsFor(b, 1), n100 = stepsFor(b, 0.01);
  assert.ok(Math.abs(n100 / n1 - 10) < 1.5, `${n1} -> ${n100}`);
});

test('fan: a contour of n points gives n - 2 triangles, compounds add up', () => {
  assert.equal(fanTriangles([square(0, 0, 10, 10)]).length / 6, 2);
  const c = [];
  for (let i = 0; i < 12; i++) c.push(Math.cos(i / 2), Math.sin(i / 2));
  assert.equal(fanTriangles([c, square(0, 0, 1, 1)]).length / 6, 10 + 2);
});

test('fan: winding is the contours\' sum, so a reversed inner contour is a hole (nonzero), a same-way one counts 2 (a hole only even-odd)', () => {
  const outer = square(0, 0, 100, 100), innerSame = square(30, 30, 70, 70);
  const innerReversed = [30, 30, 30, 70, 70, 70, 70, 30];
  assert.ok(signedArea(outer) > 0 && signedArea(innerReversed) < 0);
  const ring = [10, 50], hole = [45, 55], outside = [150, 50]; // off the fans' diagonals
  const rev = fanTriangles([outer, innerReversed]), same = fanTriangles([outer, innerSame]);
  assert.equal(Math.abs(winding(rev, ring)), 1);
  assert.equal(winding(rev, hole), 0);
  assert.equal(Math.abs(winding(same, hole)), 2);
  assert.equal(winding(same, outside), 0);
  // A concave contour (an L): winding 1 inside, 0 in the notch, though the fan covers the notch.
  const L = [0, 0, 100, 0, 100, 40, 40, 40, 40, 100, 0, 100];
  const fan = fanTriangles([L]);
  assert.equal(Math.abs(winding(fan, [20, 80])), 1);
  assert.equal(winding(fan, [70, 70]), 0);
});

test('direct fill: a convex or star-shaped contour tiles by a fan from its centroid (winding 1 inside, 0 outside); others do not', () => {
  const star = [];
  for (let i = 0; i < 20; i++) { const r = i % 2 ? 40 : 100, a = (i / 20) * 2 * Math.PI; star.push(r * Math.cos(a), r * Math.sin(a)); }
  const tiles = directFan(star), area = (t) => { let s = 0; for (let i = 0; i < t.length; i += 6) s += signedArea(Array.from(t.slice(i, i + 6))); return s; };
  assert.equal(tiles.length / 6, 20);
  assert.ok(Math.abs(area(tiles) - signedArea(star)) < 1e-6 * Math.abs(signedArea(star)));
  for (const p of [[10, 3], [-20, 15], [30, -10]]) assert.equal(Math.abs(winding(tiles, p)), 1);
  assert.equal(winding(tiles, [90, 30]), 0); // between two points of the star
  const twice = [];
  for (let i = 0; i < 24; i++) twice.push(Math.cos((i / 12) * 2 * Math.PI), Math.sin((i / 12) * 2 * Math.PI));
  assert.equal(directFan(twice), null, 'a contour that goes round twice');
  const crescent = [];
  for (let i = 0; i <= 16; i++) crescent.push(100 * Math.cos((i / 16) * 1.8 * Math.PI), 100 * Math.sin((i / 16) * 1.8 * Math.PI));
  for (let i = 16; i >= 0; i--) crescent.push(90 * Math.cos((i / 16) * 1.8 * Math.PI), 90 * Math.sin((i / 16) * 1.8 * Math.PI));
  assert.equal(directFan(crescent), null, 'a thin crescent is not star-shaped from its centroid');
});

test('stroke: a straight open line is two quads and two round caps', () => {
  const h = 5, tol = 0.1, k = Math.ceil(Math.PI / arcStep(h, tol));
  const tris = strokeTriangles([0, 0, 50, 0, 100, 0], false, h, tol);
  assert.equal(tris.length / 6, 2 * 2 + 2 * (k - 1));
});

test('stroke: a closed square has four quads and four round joins (a fan and one closing triangle each)', () => {
  const h = 5, tol = 0.1, k = Math.ceil((Math.PI / 2) / arcStep(h, tol));
  const tris = strokeTriangles(square(0, 0, 100, 100), true, h, tol);
  assert.equal(tris.length / 6, 4 * 2 + 4 * (k + 1));
});

test('stroke: a smooth closed curve is one mitred strip, two triangles a step and no joins', () => {
  const c = [];
  for (let i = 0; i < 64; i++) c.push(100 * Math.cos((i / 64) * 2 * Math.PI), 100 * Math.sin((i / 64) * 2 * Math.PI));
  assert.equal(strokeTriangles(c, true, 2, 0.25).length / 6, 128);
});

test('stroke: covers every point within h - tol of the polyline and none beyond h + tol (round joins and caps)', () => {
  const rand = rng(5), h = 4, tol = 0.05;
  const cases = [
    { pts: square(0, 0, 60, 40), closed: true },
    { pts: [0, 0, 40, 30, 80, 0, 82, 40, 20, 45], closed: false },
    { pts: [0, 0, 50, 0, 0, 1], closed: false }, // a hairpin
  ];
  for (const { pts, closed } of cases) {
    const tris = strokeTriangles(pts, closed, h, tol), P = pointsOf(pts);
    const dist = (q) => {
      let d = Infinity;
      for (let j = 0; j < P.length - (closed ? 0 : 1); j++) d = Math.min(d, distToSegment(q, P[j], P[(j + 1) % P.length]));
      return d;
    };
    for (let s = 0; s < 4000; s++) {
      const q = [-10 + 110 * rand(), -10 + 70 * rand()], d = dist(q);
      if (d < h - tol) assert.ok(covered(tris, q), `uncovered ${q} at ${d}`); // chords stay within tol of the circle
      else if (d > h + tol + 1e-6) assert.ok(!covered(tris, q), `covered ${q} at ${d}`);
    }
  }
});

test('dedupe drops repeated points and a closed polyline\'s repeated start', () => {
  assert.deepEqual(dedupe([0, 0, 0, 0, 1, 0, 1, 1, 0, 0], 0, 4, true), [0, 0, 1, 0, 1, 1]);
  assert.deepEqual(dedupe([0, 0, 1, 0, 1, 0], 0, 2, false), [0, 0, 1, 0]);
});

test('levels of detail: level L is right up to a stretch of 2^L, and kept while within 1.5x coarser or 4x finer', () => {
  assert.equal(levelFor(1), 0);
  assert.equal(levelFor(1.01), 1);
  assert.equal(levelFor(0.3), -1);
  assert.ok(levelFits(1, 1.9) && levelFits(1, 2.9) && !levelFits(1, 3.1) && levelFits(1, 0.5) && !levelFits(1, 0.49));
});

test('curve geometry is cached by curve identity and level; the fill box holds the contour', () => {
  const c = makeCurve('catmull-rom', [[0, 0], [10, 0], [10, 10], [0, 10]].map((p) => ({ p, continuity: 'C1' })), { closed: true });
  c.style = { stroke: '#000', fill: '#f00', width: 2 };
  const g = fillOf(c, 0, 0.25);
  assert.equal(curveGeometry(c, 0, 0.25), g);
  assert.equal(fillOf(c, 0, 0.25), g);
  assert.notEqual(curveGeometry(c, 3, 0.25), g);
  assert.ok(g.fan.length > 0 && g.stroke.length > 0);
  for (const [x, y] of pointsOf(g.contour)) assert.ok(x >= g.fillBox[0] && x <= g.fillBox[2] && y >= g.fillBox[1] && y <= g.fillBox[3]);
  assert.ok(g.strokeBox[0] <= g.fillBox[0] - 1 && g.strokeBox[2] >= g.fillBox[2] + 1);
});
