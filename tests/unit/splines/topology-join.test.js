// joinAtEnds (src/splines/topology.js): two open curves joined at the ends chosen, not the
// nearest ones. The references are the definitions: a curve traced backwards is P(1 - u), so the
// joined curve starts where the unchosen end of a is and ends at the unchosen end of b, and its
// first segments are a's picture (backwards when a's start was chosen), to 1e-12.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { joinAtEnds } from '../../../src/splines/topology.js';
import { pointAt, segmentCount } from '../../../src/splines/index.js';
import { approx, rng, randomCurve, TYPES, makeCurve } from '../helpers.js';

const rand = rng(23);
const END = { start: 0, end: 1 };
const shift = (c, d, id) => ({ ...c, id, keys: c.keys.map((k) => ({ ...k, p: [k.p[0] + d[0], k.p[1] + d[1]], ...(k.in && c.type === 'bezier' ? { in: [k.in[0] + d[0], k.in[1] + d[1]], out: [k.out[0] + d[0], k.out[1] + d[1]] } : {}) })) });

describe('topology: joinAtEnds joins the chosen ends', () => {
  for (const type of TYPES) {
    for (const endA of ['start', 'end']) for (const endB of ['start', 'end']) {
      test(`${type}: a's ${endA} to b's ${endB}: a's other end first, the chosen ends meet, b's other end last`, () => {
        const a = randomCurve(rand, type, { n: 4, id: 'a' }), b = shift(randomCurve(rand, type, { n: 5, id: 'b' }), [400, 0], 'b');
        const { curve, merged } = joinAtEnds(a, endA, b, endB);
        assert.equal(merged, false, 'ends far apart: a segment joins them');
        assert.equal(curve.id, 'a');
        assert.equal(curve.keys.length, 9);
        // The chosen ends are neighbours in the joined keys, in the order a then b.
        const aChosen = endA === 'end' ? a.keys[3] : a.keys[0], bChosen = endB === 'start' ? b.keys[0] : b.keys[4];
        assert.deepEqual(curve.keys[3].p, aChosen.p);
        assert.deepEqual(curve.keys[4].p, bChosen.p);
        assert.deepEqual(curve.keys[0].p, (endA === 'end' ? a.keys[0] : a.keys[3]).p);
        assert.deepEqual(curve.keys[8].p, (endB === 'start' ? b.keys[4] : b.keys[0]).p);
        // Bezier and Hermite keep a's picture exactly on its segments (backwards if its start was chosen).
        if (type === 'bezier' || type === 'hermite') {
          const m = segmentCount(curve), ma = segmentCount(a);
          for (const s of [0, 0.25, 0.5, 0.9]) {
            const u = (s * ma) / m; // the same point on a's span of the joined curve
            const ua = endA === 'end' ? s : 1 - s;
            approx(pointAt(curve, u), pointAt(a, ua), 1e-9, `u = ${u}`);
          }
          approx(pointAt(curve, 1), pointAt(b, 1 - END[endB]), 1e-9);
        }
      });
    }
  }

  test('coincident chosen ends merge into one key, even when two other ends are nearer each other', () => {
    // a runs (0,0) -> (100,0); b runs (100,0) -> (5,0): b's end is 5 from a's start, but a's end and b's start are chosen.
    const k = (p) => ({ p, in: p, out: p, continuity: 'C0' });
    const a = makeCurve('bezier', [k([0, 0]), k([50, 40]), k([100, 0])], { id: 'a' });
    const b = makeCurve('bezier', [k([100, 0]), k([50, -40]), k([5, 0])], { id: 'b' });
    const { curve, merged } = joinAtEnds(a, 'end', b, 'start');
    assert.equal(merged, true);
    assert.deepEqual(curve.keys.map((x) => x.p), [[0, 0], [50, 40], [100, 0], [50, -40], [5, 0]]);
    // The other pair: a's start to b's end (they are 5 apart: a segment joins them).
    const r = joinAtEnds(a, 'start', b, 'end');
    assert.equal(r.merged, false);
    assert.deepEqual(r.curve.keys.map((x) => x.p), [[100, 0], [50, 40], [0, 0], [5, 0], [50, -40], [100, 0]]);
  });

  test('bad ends and closed or mixed curves are refused with a reason', () => {
    const a = randomCurve(rand, 'bezier', { n: 3, id: 'a' }), b = randomCurve(rand, 'bezier', { n: 3, id: 'b' });
    assert.throws(() => joinAtEnds(a, 'middle', b, 'start'), /an end is "start" or "end", not "middle"/);
    assert.throws(() => joinAtEnds({ ...a, closed: true }, 'end', b, 'start'), /only open curves/);
    assert.throws(() => joinAtEnds(a, 'end', randomCurve(rand, 'hermite', { n: 3 }), 'start'), /cannot be joined; convert one first/);
  });
});
