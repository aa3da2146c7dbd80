// What of a curve the screen can show under an extreme transform (src/anim/render/farpath.js),
// against independent references: winding numbers of the original contour (dense polylines,
// brute force), the pen's reach as the distance to the curve (a round pen paints exactly the
// points within half its width of a smooth curve), and arc lengths by dense sampling.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { farFrame, clipContour, fillContour, sweepPolygons, strokeRuns, dashRuns, cubicLength } from '../../../src/anim/render/farpath.js';
import { rng } from '../helpers.js';

// Winding number of point q about a closed polyline pts (brute force, crossing rule).
function winding(pts, [x, y]) {
  let w = 0;
  for (let i = 0; i < pts.length; i++) {
    const [x0, y0] = pts[i], [x1, y1] = pts[(i + 1) % pts.length];
    if (y0 <= y) { if (y1 > y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) > 0) w++; }
    else if (y1 <= y && (x1 - x0) * (y - y0) - (x - x0) * (y1 - y0) < 0) w--;
  }
  return w;
}
const bez = ([a, b, c, d], t) => {
  const u = 1 - t;
  return [0, 1].map((k) => u * u * u * a[k] + 3 * u * u * t * b[k] + 3 * u * t * t * c[k] + t * t * t * d[k]);
};
// A clipped contour (cyclic vertices with cubic edges) as a dense polyline.
function densify(verts, n = 64) {
  const out = [];
  for (let i = 0; i < verts.length; i++) {
    const prev = verts[(i + verts.length - 1) % verts.length], v = verts[i];
    if (v.cubic) for (let k = 1; k <= n; k++) out.push(bez([prev.p, v.cubic[0], v.cubic[1], v.p], k / n));
    else out.push(v.p);
  }
  return out;
}
const piecesDense = (pieces, n = 400) => pieces.flatMap((P) => Array.from({ length: n }, (_, k) => bez(P, k / n)));

describe('farpath: the frame', () => {
  test('re-centred on the local point under the canvas centre; singular values of the linear part', () => {
    const M = [3e9, 0, 0, 2e9, -5e11, 7e10];
    const f = farFrame(M, 800, 600);
    // M(c) is the canvas centre.
    assert.ok(Math.abs(M[0] * f.c[0] + M[2] * f.c[1] + M[4] - 400) < 1e-3);
    assert.ok(Math.abs(M[1] * f.c[0] + M[3] * f.c[1] + M[5] - 300) < 1e-3);
    assert.deepEqual(f.transform, [3e9, 0, 0, 2e9, 400, 300]);
    assert.ok(Math.abs(f.sMax - 3e9) / 3e9 < 1e-12 && Math.abs(f.sMin - 2e9) / 2e9 < 1e-12);
    assert.ok(Math.abs(f.box.x1 - 402 / 3e9) < 1e-22 && Math.abs(f.box.y0 + 302 / 2e9) < 1e-22);
    assert.equal(farFrame([1, 2, 2, 4, 0, 0], 10, 10), null, 'singular');
  });
});

describe('farpath: clipping keeps winding numbers', () => {
  test('random self-intersecting polygons: every point of the box winds as before (Sutherland-Hodgman)', () => {
    const rand = rng(7);
    const box = { x0: -1, y0: -1, x1: 1, y1: 1 };
    for (let trial = 0; trial < 200; trial++) {
      const n = 3 + Math.floor(rand() * 12), spread = rand() < 0.5 ? 3 : 1e6;
      const poly = Array.from({ length: n }, () => [(rand() * 2 - 1) * spread, (rand() * 2 - 1) * spread]);
      const clipped = clipContour(poly.map((p) => ({ p, cubic: null })), box).map((v) => v.p);
      for (const c of clipped) assert.ok(c[0] >= -1 - 1e-9 && c[0] <= 1 + 1e-9 && c[1] >= -1 - 1e-9 && c[1] <= 1 + 1e-9, 'inside the box');
      for (let k = 0; k < 40; k++) {
        const q = [rand() * 1.98 - 0.99, rand() * 1.98 - 0.99];
        assert.equal(winding(clipped, q), winding(poly, q), `trial ${trial}, point ${q}`);
      }
    }
  });

  test('a fill at scale 1e9: the pieces cut to the view wind around every view point as the curve does', () => {
    const rand = rng(3);
    for (let trial = 0; trial < 16; trial++) {
      // A random closed cubic contour in local units, seen at a huge scale around a random point near it.
      const pts = Array.from({ length: 5 }, (_, i) => { const a = (i / 5) * 2 * Math.PI; const r = 50 + rand() * 40; return [r * Math.cos(a), r * Math.sin(a)]; });
      // Straight pieces (collinear handles) at scales up to 1e9, where the polygon is its own exact
      // reference; curved ones at up to 1e5, where 4,000 chords a piece are within 0.1 px.
      const straight = trial % 2 === 0;
      const pieces0 = pts.map((p, i) => {
        const q = pts[(i + 1) % pts.length];
        if (straight) return [p, [p[0] + (q[0] - p[0]) / 3, p[1] + (q[1] - p[1]) / 3], [p[0] + (2 * (q[0] - p[0])) / 3, p[1] + (2 * (q[1] - p[1])) / 3], q];
        return [p, [p[0] + (rand() - 0.5) * 80, p[1] + (rand() - 0.5) * 80], [q[0] + (rand() - 0.5) * 80, q[1] + (rand() - 0.5) * 80], q];
      });
      const s = straight ? 10 ** (5 + rand() * 4) : 10 ** (3 + rand() * 2);
      const near = bez(pieces0[Math.floor(rand() * 5)], rand()); // the view looks at the outline itself
      const M = [s, 0, 0, s, 400 - s * near[0], 300 - s * near[1]];
      const frame = farFrame(M, 800, 600);
      const pieces = pieces0.map((P) => P.map(([x, y]) => [x - frame.c[0], y - frame.c[1]]));
      const verts = fillContour(pieces, frame);
      const clipped = densify(verts, 400);
      const dense = straight ? pieces.map((P) => P[0]) : piecesDense(pieces, 4000);
      const segDist = (q) => Math.min(...dense.map((p, i) => { const e = dense[(i + 1) % dense.length]; const vx = e[0] - p[0], vy = e[1] - p[1]; const t = Math.max(0, Math.min(1, ((q[0] - p[0]) * vx + (q[1] - p[1]) * vy) / (vx * vx + vy * vy || 1))); return Math.hypot(p[0] + t * vx - q[0], p[1] + t * vy - q[1]); }));
      let checked = 0;
      for (let k = 0; k < 200; k++) {
        const q = [frame.box.x0 + rand() * (frame.box.x1 - frame.box.x0), frame.box.y0 + rand() * (frame.box.y1 - frame.box.y0)];
        // Points within a pixel of the outline are where the dense references themselves disagree.
        const dMin = segDist(q) * s;
        if (dMin < 2) continue;
        assert.equal(winding(clipped, q), winding(dense, q), `trial ${trial} at scale ${s.toExponential(1)}`);
        checked++;
      }
      assert.ok(checked > 50);
      // Nothing far is left: every coordinate is within the clip box.
      for (const v of verts) assert.ok(v.p[0] >= frame.big.x0 - 1e-9 * frame.size && v.p[0] <= frame.big.x1 + 1e-9 * frame.size);
    }
  });
});

describe('farpath: the sweep of a wide round pen is the set of points within half its width', () => {
  test('random smooth open and closed curves, pens 2 to 50 views wide, round joins and caps', () => {
    const rand = rng(11);
    for (let trial = 0; trial < 24; trial++) {
      const closed = trial % 2 === 0;
      const n = 4;
      const pts = Array.from({ length: n }, (_, i) => { const a = (i / n) * 2 * Math.PI; const r = 40 + rand() * 30; return [r * Math.cos(a), r * Math.sin(a)]; });
      // C1 pieces (handles mirrored), so the only joins are the ends of an open curve.
      const tan = pts.map((p, i) => { const q = pts[(i + 1) % n], o = pts[(i + n - 1) % n]; return [(q[0] - o[0]) / 6, (q[1] - o[1]) / 6]; });
      const count = closed ? n : n - 1;
      const pieces0 = Array.from({ length: count }, (_, i) => { const p = pts[i], q = pts[(i + 1) % n], tp = tan[i], tq = tan[(i + 1) % n]; return [p, [p[0] + tp[0], p[1] + tp[1]], [q[0] - tq[0], q[1] - tq[1]], q]; });
      // At 1e5 px a unit (curves 5e6 px across, past FAR_PX), 3,000 chords a piece are within
      // 0.2 px of the curve: the reference is the distance to those chords.
      const s = 1e5, viewPx = Math.hypot(800, 600);
      const r = ((2 + rand() * 48) * viewPx) / s;
      const dense0 = piecesDense(pieces0, 3000);
      // Look where the pen's edge crosses: at distance ~r from some curve point.
      const q0 = dense0[Math.floor(rand() * dense0.length)], ang = rand() * 2 * Math.PI;
      const look = [q0[0] + r * Math.cos(ang), q0[1] + r * Math.sin(ang)];
      const M = [s, 0, 0, -s, 400 - s * look[0], 300 + s * look[1]];
      const frame = farFrame(M, 800, 600);
      const pieces = pieces0.map((P) => P.map(([x, y]) => [x - frame.c[0], y - frame.c[1]]));
      const dense = [...piecesDense(pieces, 3000), pieces[pieces.length - 1][3]];
      const polys = sweepPolygons(pieces, closed, r, 'round', 'round', frame);
      let inside = 0, outside = 0;
      for (let k = 0; k < 300; k++) {
        const q = [frame.box.x0 + rand() * (frame.box.x1 - frame.box.x0), frame.box.y0 + rand() * (frame.box.y1 - frame.box.y0)];
        let d = Infinity;
        for (let i = 0; i + 1 < dense.length; i++) {
          const p = dense[i], e = dense[i + 1], vx = e[0] - p[0], vy = e[1] - p[1];
          const t = Math.max(0, Math.min(1, ((q[0] - p[0]) * vx + (q[1] - p[1]) * vy) / (vx * vx + vy * vy || 1)));
          const dd = Math.hypot(p[0] + t * vx - q[0], p[1] + t * vy - q[1]);
          if (dd < d) d = dd;
        }
        if (Math.abs(d - r) * s < 1.5) continue; // within a pixel and a half of the pen's edge
        const covered = polys === 'all' || polys.some((poly) => winding(poly, q) !== 0);
        assert.equal(covered, d < r, `trial ${trial}: distance ${((d - r) * s).toFixed(1)} px from the edge`);
        if (covered) inside++; else outside++;
      }
      assert.ok(inside + outside > 100);
    }
  });

  test('the view inside the pen: one polygon, "all"; the view out of reach: nothing', () => {
    const P = [[0, 0], [10, 0], [20, 0], [30, 0]];
    const M = (x, y) => [1e8, 0, 0, 1e8, 400 - 1e8 * x, 300 - 1e8 * y];
    const f1 = farFrame(M(15, 1), 800, 600);
    const at = (f) => [P.map(([x, y]) => [x - f.c[0], y - f.c[1]])]; // one piece
    assert.equal(sweepPolygons(at(f1), false, 5, 'round', 'butt', f1), 'all');
    const f2 = farFrame(M(15, 30), 800, 600);
    assert.deepEqual(sweepPolygons(at(f2), false, 5, 'round', 'butt', f2), []);
    // Past a butt end nothing is painted; past a square one, half a width more.
    const f3 = farFrame(M(32, 0), 800, 600);
    assert.deepEqual(sweepPolygons(at(f3), false, 5, 'round', 'butt', f3), []);
    assert.equal(sweepPolygons(at(f3), false, 5, 'round', 'square', f3), 'all');
  });
});

describe('farpath: runs and dashes', () => {
  test('pieces out of the pen\'s reach are left out; a closed curve kept whole stays one closed run', () => {
    const P = [[[0, 0], [10, 0], [20, 0], [30, 0]], [[30, 0], [30, 10], [30, 20], [30, 30]]];
    const f = farFrame([1e6, 0, 0, 1e6, 400 - 1e6 * 15, 300], 800, 600);
    const pieces = P.map((Q) => Q.map(([x, y]) => [x - f.c[0], y - f.c[1]]));
    const runs = strokeRuns(pieces, false, 1, f, { measure: true });
    assert.equal(runs.length, 1);
    // The run starts where the pen (1 unit) and the view (8e-4 units) reach: 14 along, less a subdivided piece.
    assert.ok(runs[0].pieces.length >= 1 && runs[0].before > 13.99 && runs[0].before <= 14, `the run starts ${runs[0].before} along`);
    const wide = farFrame([1, 0, 0, 1, 0, 0], 800, 600);
    const whole = strokeRuns(pieces, true, 1, wide);
    assert.equal(whole.length, 1);
    assert.equal(whole[0].closed, true);
  });

  test('dashes cut at exact arc lengths, with Canvas2D\'s phase (offset, odd lists repeated)', () => {
    const f = farFrame([1, 0, 0, 1, 0, 0], 4000, 4000);
    const line = [[[0, 0], [100, 0], [200, 0], [300, 0]].map(([x, y]) => [x - f.c[0], y - f.c[1]])];
    const runs = dashRuns(line, [40, 20, 10], 5, 1, f);
    // Pattern [40 20 10 40 20 10] (on off on off on off), period 140, starting 5 in: on 5-40, 60-70,
    // 110-130, then 0-40, 60-70, 110-130 of the next period: dashes at 0-35, 55-65, 105-125, 135-175,
    // 195-205, 245-265, and 275-300 cut by the end.
    const want = [[0, 35], [55, 65], [105, 125], [135, 175], [195, 205], [245, 265], [275, 300]];
    assert.equal(runs.length, want.length);
    runs.forEach((run, i) => {
      const a = run.pieces[0][0][0] + f.c[0], b = run.pieces[run.pieces.length - 1][3][0] + f.c[0];
      assert.ok(Math.abs(a - want[i][0]) < 1e-9 && Math.abs(b - want[i][1]) < 1e-9, `dash ${i}: ${a}-${b}`);
    });
  });

  test('cubicLength against dense sampling', () => {
    const rand = rng(5);
    for (let k = 0; k < 50; k++) {
      const P = Array.from({ length: 4 }, () => [rand() * 100, rand() * 100]);
      let dense = 0, prev = P[0];
      for (let i = 1; i <= 200000; i++) { const q = bez(P, i / 200000); dense += Math.hypot(q[0] - prev[0], q[1] - prev[1]); prev = q; }
      assert.ok(Math.abs(cubicLength(P) - dense) <= 1e-6 * dense + 1e-6, `${cubicLength(P)} vs ${dense}`);
    }
  });
});
