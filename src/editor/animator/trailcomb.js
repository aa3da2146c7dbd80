// The curvature comb of the selected node's motion path (issue 16): the path its pivot travels
// (trail.js draws it), with teeth of length kappa times the view's scale (editor/comb.js) and its
// inflections marked. Curvature does not depend on the parameter, so it is taken in time:
// kappa = cross(v, a) / |v|^3 with the velocity v and acceleration a of the pivot's world
// position. A motion path is whatever the node's tracks and its parents' make of it (translate,
// rotate, scale, path tracks, eases), so v and a are central differences of the exact position
// over H seconds (truncation error of order H^2, far below a pixel; one-sided at the ends), and an inflection, a change of
// sign of cross(v, a) between two samples, is found by bisection on that sign to BISECT steps.
// Samples where the node stands still (v = 0) have no curvature and no tooth.
import { worldMatrix } from '../../anim/index.js';
import { combOfSamples } from '../../splines/index.js';
import { drawCombOf } from '../comb.js';

const H = 1e-4; // seconds, the step of the differences
const BISECT = 40;
const MAX_SAMPLES = 600;
// One slot (the selected node in the shown document): a WeakMap by document would keep a comb for
// every version the undo history holds.
let last = { doc: null, nodeId: null, value: null };

function positionAt(doc, node, time) {
  const m = worldMatrix(doc, node.id, time), [px, py] = node.pivot ?? [0, 0];
  return [m[0] * px + m[2] * py + m[4], m[1] * px + m[3] * py + m[5]];
}

// A step of the position below this fraction of its size is rounding: the node stands still.
const STILL = 1e-10;
// At the animation's ends the differences are one-sided (the motion holds outside it).
function derivativesAt(doc, node, time, duration) {
  const p = positionAt(doc, node, time);
  const side = time - H < 0 ? 1 : time + H > duration ? -1 : 0; // (a clip shorter than 3 H is not one)
  let v, acc, step;
  if (side === 0) {
    const a = positionAt(doc, node, time - H), b = positionAt(doc, node, time + H);
    v = [(b[0] - a[0]) / (2 * H), (b[1] - a[1]) / (2 * H)];
    acc = [(b[0] - 2 * p[0] + a[0]) / (H * H), (b[1] - 2 * p[1] + a[1]) / (H * H)];
    step = Math.hypot(b[0] - a[0], b[1] - a[1]);
  } else {
    // Second-order one-sided formulas: v from 3 points, a from 4.
    const h = side * H, a = positionAt(doc, node, time + h), b = positionAt(doc, node, time + 2 * h), c = positionAt(doc, node, time + 3 * h);
    v = [(-3 * p[0] + 4 * a[0] - b[0]) / (2 * h), (-3 * p[1] + 4 * a[1] - b[1]) / (2 * h)];
    acc = [(2 * p[0] - 5 * a[0] + 4 * b[0] - c[0]) / (h * h), (2 * p[1] - 5 * a[1] + 4 * b[1] - c[1]) / (h * h)];
    step = Math.hypot(b[0] - p[0], b[1] - p[1]);
  }
  if (step <= STILL * (1 + Math.hypot(p[0], p[1]))) return { p, v: [0, 0], acc: [0, 0] };
  return { p, v, acc };
}

// Curvature below this, times the path's size, is the differences' rounding: straight.
const FLAT = 1e-6;
// The sign of the turn (cross(v, a)), 0 where the path is straight to within FLAT of `size`.
function turn(d, size) {
  const s = Math.hypot(d.v[0], d.v[1]), c = d.v[0] * d.acc[1] - d.v[1] * d.acc[0];
  return s > 0 && Math.abs(c / (s * s * s)) * size > FLAT ? Math.sign(c) : 0;
}

/** The motion path of `node` sampled with its derivatives in time, and its inflections: world units. */
export function motionComb(doc, node) {
  if (last.doc === doc && last.nodeId === node.id) return last.value;
  const duration = doc.animation?.duration ?? 0, fps = doc.animation?.fps ?? 30;
  const n = Math.max(2, Math.min(MAX_SAMPLES, Math.round(duration * fps) * 2));
  const points = [], d1 = [], d2 = [], marks = [], samples = [];
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i <= n; i++) {
    const time = (i / n) * duration, d = derivativesAt(doc, node, time, duration);
    samples.push({ time, d });
    x0 = Math.min(x0, d.p[0]); x1 = Math.max(x1, d.p[0]); y0 = Math.min(y0, d.p[1]); y1 = Math.max(y1, d.p[1]);
  }
  const size = Math.hypot(x1 - x0, y1 - y0);
  let prev = 0, prevTime = 0;
  for (const { time, d } of samples) {
    // Straight stretches (and a path that is straight throughout) get no teeth from rounding.
    const s = turn(d, size);
    points.push(d.p); d1.push(d.v); d2.push(s === 0 ? [0, 0] : d.acc);
    if (prev !== 0 && s !== 0 && s !== prev) {
      // Bisection on the sign of cross(v, a) between the two samples.
      let lo = prevTime, hi = time;
      // (the raw sign here: the FLAT band around the root would stop the bisection short of it)
      for (let k = 0; k < BISECT; k++) { const mid = (lo + hi) / 2, m = derivativesAt(doc, node, mid, duration); if (Math.sign(m.v[0] * m.acc[1] - m.v[1] * m.acc[0]) === prev) lo = mid; else hi = mid; }
      marks.push(positionAt(doc, node, (lo + hi) / 2));
    }
    if (s !== 0) { prev = s; prevTime = time; }
  }
  const out = { points, d1, d2, marks };
  last = { doc, nodeId: node.id, value: out };
  return out;
}

/** The overlay drawer: the selected animated node's motion path comb, while Show math and Curvature comb are on. */
export function drawMotionComb(ctx, ed, dpr) {
  if (!ed.options.math || !ed.options.comb) return;
  const node = ed.selectedNode?.();
  if (!node || !ed.doc.animation.tracks.some((t) => t.node === node.id)) return;
  const { points, d1, d2, marks } = motionComb(ed.doc, node);
  const cam = ed.camera, z = cam.zoom, zy = cam.zoomY ?? cam.zoom;
  const S = (p) => [(p[0] - cam.x) * z, (p[1] - cam.y) * zy];
  const L = (v) => [v[0] * z, v[1] * zy];
  const comb = combOfSamples(points.map(S), d1.map(L), d2.map(L));
  // A node that does not move has no path to comb.
  let moving = false;
  for (let j = 0; j < comb.count && !moving; j++) moving = Number.isFinite(comb.k[j]);
  if (moving) drawCombOf(ctx, comb, marks.map(S), ed.viewport, dpr);
}
