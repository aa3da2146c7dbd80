// The view transform screen = (world - [x, y]) * zoom, zooming about a point, panning, fitting a
// box, and the editor's fit and zoom actions built on them.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import {
  createCamera, worldToScreen, screenToWorld, zoomAt, panBy, fitBox, gridStep, MIN_ZOOM, MAX_ZOOM,
} from '../../../src/editor/camera.js';
import { Editor } from '../../../src/editor/editor.js';
import { installEditActions } from '../../../src/editor/actions.js';
import { approx, rng, between, makeCurve } from '../helpers.js';

const CAMERAS = [createCamera(), createCamera(-100, 40, 2), createCamera(250.5, -3000, 0.037), createCamera(1e4, 1e4, 350)];

describe('camera: the transform', () => {
  test('screenToWorld inverts worldToScreen', () => {
    const rand = rng(7);
    for (const cam of CAMERAS) {
      for (let k = 0; k < 50; k++) {
        const w = [between(rand, -1e4, 1e4), between(rand, -1e4, 1e4)];
        approx(screenToWorld(cam, worldToScreen(cam, w)), w, 1e-12, `camera ${JSON.stringify(cam)}`);
      }
    }
  });

  test('the camera origin [x, y] is the top-left corner of the screen; one world unit is zoom pixels', () => {
    const cam = createCamera(-100, 40, 2);
    assert.deepEqual(worldToScreen(cam, [-100, 40]), [0, 0]);
    assert.deepEqual(worldToScreen(cam, [-99, 41]), [2, 2]);
    assert.deepEqual(screenToWorld(cam, [300, 200]), [50, 140]);
  });
});

describe('camera: zoomAt', () => {
  test('keeps the world point under the cursor fixed', () => {
    const rand = rng(11);
    for (const cam of CAMERAS) {
      for (const factor of [1.25, 0.8, 3, 0.1, 1]) {
        const at = [between(rand, 0, 800), between(rand, 0, 600)];
        const before = screenToWorld(cam, at);
        const next = zoomAt(cam, factor, at);
        if (cam.zoom * factor >= MIN_ZOOM && cam.zoom * factor <= MAX_ZOOM) approx(next.zoom, cam.zoom * factor, 1e-15);
        approx(screenToWorld(next, at), before, 1e-12, `factor ${factor} at ${at}`);
      }
    }
  });

  test('zoom is clamped to [MIN_ZOOM, MAX_ZOOM], and the point under the cursor still stays', () => {
    const cam = createCamera(10, 20, 1);
    const at = [123, 456];
    const big = zoomAt(cam, 1e9, at), small = zoomAt(cam, 1e-9, at);
    assert.equal(big.zoom, MAX_ZOOM);
    assert.equal(small.zoom, MIN_ZOOM);
    approx(screenToWorld(big, at), screenToWorld(cam, at), 1e-12);
    approx(screenToWorld(small, at), screenToWorld(cam, at), 1e-12);
  });

  test('zooming in then out by the inverse factor returns to the same camera', () => {
    const cam = createCamera(-100, 40, 2), at = [320, 77];
    approx(Object.values(zoomAt(zoomAt(cam, 1.25, at), 0.8, at)), Object.values(cam), 1e-12);
  });
});

describe('camera: panBy', () => {
  test('moves the picture with the pointer: the world point follows the screen delta', () => {
    for (const cam of CAMERAS) {
      const s = [200, 150], w = screenToWorld(cam, s);
      const next = panBy(cam, [35, -12]);
      assert.equal(next.zoom, cam.zoom);
      approx(worldToScreen(next, w), [235, 138], 1e-9, `camera ${JSON.stringify(cam)}`);
    }
  });
});

describe('camera: fitBox', () => {
  const inside = (cam, box, width, height, margin) => {
    const a = worldToScreen(cam, box.min), b = worldToScreen(cam, box.max), eps = 1e-9;
    for (const [x, y] of [a, b]) {
      assert.ok(x >= margin - eps && x <= width - margin + eps, `x ${x} inside [${margin}, ${width - margin}]`);
      assert.ok(y >= margin - eps && y <= height - margin + eps, `y ${y} inside [${margin}, ${height - margin}]`);
    }
    return [a, b];
  };

  test('contains the box within the margin and centres it', () => {
    const boxes = [
      { min: [0, 0], max: [100, 50] },
      { min: [-500, 20], max: [-480, 2000] },
      { min: [3, 3], max: [1.5e4, 4] },
      { min: [-1, -1], max: [1, 1] },
    ];
    for (const box of boxes) {
      for (const [width, height] of [[800, 600], [300, 900]]) {
        const cam = fitBox(box, width, height);
        const [a, b] = inside(cam, box, width, height, 60);
        approx([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], [width / 2, height / 2], 1e-9, 'centred');
      }
    }
  });

  test('fills the viewport along the tighter axis (unless the zoom limit of 20 stops it)', () => {
    const box = { min: [0, 0], max: [100, 50] };
    const cam = fitBox(box, 800, 600);
    approx(cam.zoom, Math.min(680 / 100, 480 / 50), 1e-15);
    const tiny = fitBox({ min: [0, 0], max: [1, 1] }, 800, 600);
    assert.equal(tiny.zoom, 20);
  });

  test('a box too wide for MIN_ZOOM is centred at MIN_ZOOM', () => {
    const box = { min: [0, 0], max: [1e6, 10] };
    const cam = fitBox(box, 800, 600);
    assert.equal(cam.zoom, MIN_ZOOM);
    approx(worldToScreen(cam, [5e5, 5]), [400, 300], 1e-9);
  });

  test('a single point gives a finite camera centred on it', () => {
    const cam = fitBox({ min: [5, 7], max: [5, 7] }, 800, 600);
    for (const v of Object.values(cam)) assert.ok(Number.isFinite(v));
    approx(worldToScreen(cam, [5, 7]), [400, 300], 1e-9);
  });
});

describe('camera: gridStep', () => {
  test('a grid cell is between 20 and 100 screen pixels at every zoom', () => {
    for (let e = -2; e <= 3; e += 0.1) {
      const zoom = 10 ** e, px = gridStep(zoom) * zoom;
      assert.ok(px >= 20 - 1e-9 && px <= 100 + 1e-9, `zoom ${zoom}: ${px} px`);
    }
  });
});

describe('editor: view actions', () => {
  const docOf = (...curves) => ({ format: 'spline-studio', version: 1, curves });
  const doc = docOf(
    makeCurve('catmull-rom', [{ p: [0, 0] }, { p: [400, 100] }, { p: [200, 300] }]),
    makeCurve('bspline', [{ p: [1000, -200] }, { p: [1200, -100] }], { id: 'c2' }),
  );
  const setup = () => { const ed = new Editor({ doc, width: 800, height: 600 }); installEditActions(ed); return ed; };

  test('fit.all shows every visible curve inside the viewport', () => {
    const ed = setup();
    ed.run('fit.all');
    for (const c of ed.doc.curves) {
      for (const k of c.keys) {
        const [x, y] = worldToScreen(ed.camera, k.p);
        assert.ok(x >= 0 && x <= 800 && y >= 0 && y <= 600, `${c.id} key at ${k.p} on screen at ${[x, y]}`);
      }
    }
  });

  test('fit.selection frames the selected keys', () => {
    const ed = setup();
    ed.select('c2', [0, 1]);
    ed.run('fit.selection');
    const a = worldToScreen(ed.camera, [1000, -200]), b = worldToScreen(ed.camera, [1200, -100]);
    for (const [x, y] of [a, b]) assert.ok(x >= 0 && x <= 800 && y >= 0 && y <= 600);
    approx([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], [400, 300], 1e-9);
  });

  test('zoom.in and zoom.out zoom about the centre of the viewport', () => {
    const ed = setup();
    ed.setCamera(createCamera(-100, 40, 2));
    const centre = screenToWorld(ed.camera, [400, 300]);
    ed.run('zoom.in');
    approx(ed.camera.zoom, 2.5, 1e-15);
    approx(screenToWorld(ed.camera, [400, 300]), centre, 1e-12);
    ed.run('zoom.out');
    approx(ed.camera.zoom, 2, 1e-15);
    ed.run('zoom.reset');
    approx(ed.camera.zoom, 1, 1e-15);
    approx(screenToWorld(ed.camera, [400, 300]), centre, 1e-12);
  });

  test('panning and zooming change no document and add no undo entry', () => {
    const ed = setup();
    const before = ed.doc;
    ed.run('zoom.in'); ed.panBy([10, 10]); ed.run('fit.all');
    assert.equal(ed.doc, before);
    assert.equal(ed.canUndo, false);
  });
});
