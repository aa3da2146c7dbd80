// The timeline's pure helpers: time <-> x, fit, zoom and pan, ruler ticks, labels, readout.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { timeToX, xToTime, snapToFrame, fitView, PAST_END, zoomView, panView, rulerTicks, tickLabel, formatTime } from '../../../../src/editor/timeline/timemap.js';

test('time and x map both ways; fit shows the whole duration inside the padding, and a little past the end', () => {
  const v = fitView(4, 828, 14);
  assert.equal(timeToX(v, 0), 14);
  assert.ok(Math.abs(timeToX(v, 4 * (1 + PAST_END)) - 814) < 1e-9, 'the lanes reach PAST_END past the end');
  assert.ok(timeToX(v, 4) < 814 - 40, 'the end marker is inside the lanes');
  // Keys past the end: the fit reaches past the last of them.
  const w = fitView(4, 828, 14, { last: 6 });
  assert.ok(Math.abs(timeToX(w, 6 * (1 + PAST_END)) - 814) < 1e-9);
  assert.equal(fitView(4, 828, 14, { last: 3 }).scale, v.scale, 'keys before the end change nothing');
  for (const t of [0, 0.3, 1.5, 4]) assert.ok(Math.abs(xToTime(v, timeToX(v, t)) - t) < 1e-12);
  assert.equal(snapToFrame(0.51, 30), 15 / 30);
  assert.equal(snapToFrame(1.49, 24), 36 / 24);
});

test('zoom keeps the time under the pointer; pan moves and stays near the animation', () => {
  const limits = { duration: 10, fps: 30, width: 800 };
  const v = fitView(10, 800);
  const at = 300, t = xToTime(v, at);
  const z = zoomView(v, 4, at, limits);
  assert.ok(Math.abs(z.scale - v.scale * 4) < 1e-9);
  assert.ok(Math.abs(xToTime(z, at) - t) < 1e-9, 'the time under the pointer stays');
  const far = panView(z, 1e6, limits);
  assert.ok(xToTime(far, far.x0) < 10, 'panning stops with some of the animation on screen');
  const back = panView(z, -1e6, limits);
  assert.ok(back.t0 <= 0 && back.t0 > -1, 'and near the start');
  const huge = zoomView(v, 1e9, at, limits);
  assert.equal(huge.scale, 200 * 30, 'at most 200 pixels per frame');
});

test('ruler ticks adapt to the zoom: labels apart, minor ticks divide the major step', () => {
  for (const scale of [8, 40, 150, 600, 3000]) {
    const view = { t0: 0, scale, x0: 10 };
    const { major, minor, majorStep, minorStep } = rulerTicks(view, 1000, { fps: 30, duration: 60 });
    assert.ok(major.length > 0, `labels at scale ${scale}`);
    for (let i = 1; i < major.length; i++) assert.ok(major[i].x - major[i - 1].x >= 64 - 1e-9, 'labels do not overlap');
    if (minorStep) {
      assert.equal(majorStep % minorStep, 0);
      for (const m of minor) assert.equal(m.frame % minorStep, 0);
    }
    for (const m of major) assert.equal(m.frame % majorStep, 0);
    assert.ok(major.every((m) => m.x >= -1 && m.x <= 1001), 'only ticks in view');
  }
  const close = rulerTicks({ t0: 0, scale: 3000, x0: 0 }, 1000, { fps: 30, duration: 5 });
  assert.equal(close.majorStep, 1, 'zoomed in: a label on every frame');
  const wide = rulerTicks({ t0: 0, scale: 10, x0: 0 }, 1000, { fps: 30, duration: 90 });
  assert.equal(wide.majorStep % 30, 0, 'zoomed out: whole seconds');
  for (const fps of [24, 25, 30, 60]) {
    for (const scale of [20, 90, 300, 1200]) {
      const { majorStep } = rulerTicks({ t0: 0, scale, x0: 0 }, 1000, { fps, duration: 20 });
      assert.ok(fps % majorStep === 0 || majorStep % fps === 0, `${fps} fps: a step of ${majorStep} frames divides or spans whole seconds`);
    }
  }
  const clipped = rulerTicks({ t0: 0, scale: 100, x0: 0 }, 1000, { fps: 30, duration: 2 });
  assert.ok(clipped.major.every((m) => m.frame <= 60), 'no ticks past the end');
});

test('labels and readout', () => {
  assert.equal(tickLabel(0, 30), '0s');
  assert.equal(tickLabel(60, 30), '2s');
  assert.equal(tickLabel(45, 30), '1:15');
  assert.equal(tickLabel(5, 30), '0:05');
  assert.equal(tickLabel(3, 8), '0:3');
  assert.equal(formatTime(1.5, 30), '1.50 s · frame 45');
  assert.equal(formatTime(0, 24), '0.00 s · frame 0');
});
