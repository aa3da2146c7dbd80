// The graph's velocity and acceleration strips (issue 16, section 3): the words of a key's hover
// label, from the math of anim/derivatives.js, and the strips' tick steps.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { keyLabel, niceStep, chosenName, markAt } from '../../../../src/editor/graph/derivative-plots.js';

const track = (type, keys, more = {}) => ({ id: 't', node: 'n', channel: 'translate.x', type, keys, extrapolate: 'hold', ...more });
const key = (time, value, continuity) => ({ time, value, ...(continuity ? { continuity } : {}) });
const ISSUE = [key(0, 0, 'C1'), key(1, 4, 'C1'), key(1.25, 12, 'C1'), key(3, 24, 'C1')];

describe('derivative plots: key labels', () => {
  test('the issue\'s hitch: "velocity jumps 6 -> 24 /s: C0 in time", what was chosen after it', () => {
    const tr = track('catmull-rom', ISSUE, { timing: 'uniform' });
    assert.equal(keyLabel(tr, 1, { strip: 'velocity', digits: 2 }), 'velocity jumps 6 -> 24 /s: C0 in time (chosen: Smooth (C1))');
    assert.equal(keyLabel(tr, 1, { strip: 'velocity', unit: 'units', digits: 2 }), 'velocity jumps 6 -> 24 units/s: C0 in time (chosen: Smooth (C1))');
  });
  test('smooth in time: one velocity, the acceleration\'s jump named for the key itself', () => {
    const tr = track('catmull-rom', ISSUE);
    assert.equal(keyLabel(tr, 1, { strip: 'velocity', digits: 2 }), 'velocity 9.6 /s on both sides: C1 in time (chosen: Smooth (C1))');
    assert.match(keyLabel(tr, 1, { digits: 2 }), /^velocity 9\.6 \/s on both sides; acceleration jumps -?[\d.]+ -> -?[\d.]+ \/s²: C1 in time/);
  });
  test('a step track: the value itself jumps', () => {
    const tr = track('step', [key(0, 0), key(1, 5), key(2, 3)]);
    assert.equal(keyLabel(tr, 1, { digits: 2 }), 'value jumps 0 -> 5: not continuous in time (chosen: Corner (C0))');
  });
  test('numbers to the channel\'s precision, more digits where that is needed to show a jump', () => {
    const tr = track('linear', [key(0, 0), key(1, 1), key(2, 2.0001)]);
    assert.equal(keyLabel(tr, 1, { strip: 'velocity', digits: 2 }), 'velocity jumps 1 -> 1.0001 /s: C0 in time (chosen: Corner (C0))');
  });
  test('chosen continuity as the toolbar names it (the default: the type\'s smoothest)', () => {
    assert.equal(chosenName(track('bspline', [key(0, 0), key(1, 1)]), 0), 'Smooth (C2)');
    assert.equal(chosenName(track('bezier', [{ time: 0, value: 0, continuity: 'G1' }]), 0), 'Aligned (G1)');
  });
});

describe('derivative plots: axes and hover', () => {
  test('tick steps are 1, 2 or 5 times a power of ten, at least span / count', () => {
    assert.deepEqual([niceStep(10, 5), niceStep(9, 2), niceStep(0.03, 3), niceStep(700, 2)], [2, 5, 0.01, 500]);
  });
  test('markAt: the key within 6 px in the strip under the point, a jump before a smooth key', () => {
    const result = { strips: [{ top: 0, bottom: 50 }, { top: 50, bottom: 100 }], marks: [
      { x: 100, strip: 0, curveId: 'a', index: 1, y0: 10, y1: 30, jumps: false },
      { x: 103, strip: 0, curveId: 'b', index: 2, y0: 10, y1: 30, jumps: true },
      { x: 100, strip: 1, curveId: 'a', index: 1, y0: 60, y1: 70, jumps: true },
    ] };
    assert.equal(markAt(result, [101, 20]).curveId, 'b');
    assert.equal(markAt(result, [101, 80]).strip, 1);
    assert.equal(markAt(result, [120, 20]), null);
  });
});
