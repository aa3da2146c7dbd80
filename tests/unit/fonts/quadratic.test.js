// TrueType quadratics become cubic Bezier keys exactly: each cubic segment of a glyph's curve is,
// at every t, the quadratic opentype.js reads for the same stretch of the contour.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, subpaths } from './oracle.js';

const quad = (p0, q, p1, t) => (1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * q + t * t * p1;
const cubic = (a, b, c, d, t) => {
  const s = 1 - t;
  return s * s * s * a + 3 * s * s * t * b + 3 * s * t * t * c + t * t * t * d;
};

test('cubic keys equal the TrueType quadratics at 65 values of t, to 1e-12 of the glyph size', async () => {
  let checked = 0;
  for (const name of ['dejavu', 'fira']) {
    const { font, ot } = await open(name);
    for (const ch of 'oA8gésQ@&%') {
      const curves = font.glyphFor(ch).curves;
      const theirs = subpaths(ot.charToGlyph(ch).path.commands);
      curves.forEach((curve, i) => {
        const byStart = new Map(theirs[i].map((s) => [`${s.x0},${s.y0}`, s]));
        curve.keys.forEach((k, j) => {
          const next = curve.keys[(j + 1) % curve.keys.length];
          const s = byStart.get(k.p.join(','));
          assert.ok(s, `${name} ${ch}: a segment of opentype.js starts at key ${k.p}`);
          assert.deepEqual([s.x, s.y], next.p);
          if (s.type !== 'Q') return;
          for (let n = 0; n <= 64; n++) {
            const t = n / 64;
            const x = cubic(k.p[0], k.out[0], next.in[0], next.p[0], t), y = cubic(k.p[1], k.out[1], next.in[1], next.p[1], t);
            const ex = quad(s.x0, s.x1, s.x, t), ey = quad(s.y0, s.y1, s.y, t);
            assert.ok(Math.abs(x - ex) <= 1e-12 * font.unitsPerEm && Math.abs(y - ey) <= 1e-12 * font.unitsPerEm,
              `${name} ${ch} t=${t}: (${x}, ${y}) vs (${ex}, ${ey})`);
          }
          checked++;
        });
      });
    }
  }
  assert.ok(checked > 300, `${checked} quadratic segments checked`);
});

test('the handles of a converted quadratic lie two thirds of the way to its control point', async () => {
  const { font } = await open('dejavu');
  const pts = font.points(font.glyphIndex('o'))[0];
  // The first two points of DejaVu's "o" outer contour: an on-curve point and its control.
  const curve = font.glyphFor('o').curves[0];
  let found = 0;
  for (let i = 0; i < pts.on.length; i++) {
    const j = (i + 1) % pts.on.length, k = (i + 2) % pts.on.length;
    if (!(pts.on[i] && !pts.on[j] && pts.on[k])) continue;
    const key = curve.keys.find((q) => q.p[0] === pts.xs[i] && q.p[1] === pts.ys[i]);
    assert.deepEqual(key.out, [(pts.xs[i] + 2 * pts.xs[j]) / 3, (pts.ys[i] + 2 * pts.ys[j]) / 3]);
    found++;
  }
  for (let i = 0; i < pts.on.length; i++) {
    const j = (i + 1) % pts.on.length;
    if (pts.on[i] || pts.on[j]) continue; // two off-curve points: the implied point between them
    const mid = [(pts.xs[i] + pts.xs[j]) / 2, (pts.ys[i] + pts.ys[j]) / 2];
    const key = curve.keys.find((q) => q.p[0] === mid[0] && q.p[1] === mid[1]);
    assert.ok(key, `implied on-curve point ${mid}`);
    assert.equal(key.continuity, 'C1', 'the implied point of a quadratic spline is smooth, handles mirrored');
    found++;
  }
  assert.ok(found >= 4);
});
