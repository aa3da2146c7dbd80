// Constant speed (issue 16): re-timing a 1,000-key motion (node bench/retime.bench.js, also run by
// npm run bench:anim). Ours: constantSpeed() (src/editor/animator/constantspeed.js), then the
// first pose a player or the stage evaluates afterwards (poseAt at mid-span, which builds the
// path's exact arc-length table): the whole cost until the re-timed motion can be drawn. Baseline:
// what a tool without exact arc length does, bake: sample the old motion at 10,000 times through
// poseAt, measure the polyline, and key x and y at equal steps of distance (linear tracks). Both
// sides are timed interleaved (harness.js), medians; the speed spread (max - min) / max over 400
// times inside the span (central differences) says how constant each result is.
import { compare, rng, sink, sinkReport } from './harness.js';
import { restore } from '../src/doc/restore.js';
import { poseAt } from '../src/anim/index.js';
import { constantSpeed } from '../src/editor/animator/constantspeed.js';

const N = 1000, SAMPLES = 10000;

function walk(seed) {
  const rand = rng(seed), xs = [], ys = [], times = [];
  let x = 0, y = 0, a = 0, t = 0;
  for (let i = 0; i < N; i++) {
    times.push(+t.toFixed(6)); xs.push(x); ys.push(y);
    a += (rand() - 0.5) * 0.7; x += 20 * Math.cos(a); y += 20 * Math.sin(a);
    t += 0.01 + 0.05 * rand(); // unevenly spaced keys
  }
  return { xs, ys, times };
}
const square = { id: 'c', type: 'bezier', closed: true, keys: [[0, 0], [10, 0], [10, 10], [0, 10]].map((p) => ({ p })) };

function positionDoc() {
  const { xs, ys, times } = walk(1);
  const track = (id, channel, vs) => ({ id, node: 'n', channel, type: 'catmull-rom', keys: vs.map((value, i) => ({ time: times[i], value })) });
  return restore({ format: 'spline-studio', version: 3, curves: [square], scene: { nodes: [{ id: 'n', name: 'N', shape: { curves: ['c'] } }] },
    animation: { duration: times.at(-1), tracks: [track('x', 'translate.x', xs), track('y', 'translate.y', ys)] } });
}
function pathDoc() {
  const { xs, ys, times } = walk(2), rand = rng(3);
  const path = { id: 'p', type: 'catmull-rom', closed: false, keys: xs.map((x, i) => ({ p: [x, ys[i]] })) };
  let v = 0;
  const keys = times.map((time) => ({ time, value: (v = Math.min(1, v + rand() / (N / 2))) }));
  return restore({ format: 'spline-studio', version: 3, curves: [square, path], scene: { nodes: [{ id: 'n', name: 'N', shape: { curves: ['c'] } }] },
    animation: { duration: times.at(-1), tracks: [{ id: 'f', node: 'n', channel: 'path', curve: 'p', type: 'linear', keys }] } });
}

const span = (doc) => {
  const ts = doc.animation.tracks.flatMap((t) => [t.keys[0].time, t.keys.at(-1).time]);
  return [Math.min(...ts), Math.max(...ts)];
};
const position = (doc, t) => poseAt(doc, t).n.translate;

function ours(doc) {
  const r = constantSpeed(doc, 'n');
  const [a, b] = r.span;
  sink(position(r.doc, (a + b) / 2)[0]);
  return r.doc;
}

function baked(doc) {
  const [a, b] = span(doc), pts = new Array(SAMPLES + 1), s = new Float64Array(SAMPLES + 1);
  for (let i = 0; i <= SAMPLES; i++) pts[i] = position(doc, a + ((b - a) * i) / SAMPLES);
  for (let i = 1; i <= SAMPLES; i++) s[i] = s[i - 1] + Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
  const xk = [], yk = [];
  let j = 0;
  for (let i = 0; i <= SAMPLES; i++) {
    const want = (s[SAMPLES] * i) / SAMPLES;
    while (j < SAMPLES - 1 && s[j + 1] < want) j++;
    const f = s[j + 1] > s[j] ? (want - s[j]) / (s[j + 1] - s[j]) : 0, time = a + ((b - a) * i) / SAMPLES;
    xk.push({ time, value: pts[j][0] + f * (pts[j + 1][0] - pts[j][0]), continuity: 'C0' });
    yk.push({ time, value: pts[j][1] + f * (pts[j + 1][1] - pts[j][1]), continuity: 'C0' });
  }
  const tracks = [{ id: 'bx', node: 'n', channel: 'translate.x', type: 'linear', extrapolate: 'hold', keys: xk },
    { id: 'by', node: 'n', channel: 'translate.y', type: 'linear', extrapolate: 'hold', keys: yk }];
  const out = { ...doc, animation: { ...doc.animation, tracks } };
  sink(position(out, (a + b) / 2)[0]);
  return out;
}

function spread(doc) {
  const [a, b] = span(doc), h = 1e-6 * (b - a), v = [];
  for (let q = 1; q < 400; q++) {
    const t = a + ((b - a) * (q + 0.37)) / 400, p = position(doc, t - h), r = position(doc, t + h);
    v.push(Math.hypot(r[0] - p[0], r[1] - p[1]) / (2 * h));
  }
  return (Math.max(...v) - Math.min(...v)) / Math.max(...v);
}

const rows = [];
for (const [name, make] of [['1,000-key translate.x + translate.y (Catmull-Rom, uneven)', positionDoc], ['1,000-key path track (linear, uneven speeds) along a 1,000-key curve', pathDoc]]) {
  const base = make();
  // Fresh documents per repetition (the caches of compiled tracks and arc-length tables are per object).
  const t = compare({ ours: { setup: () => structuredClone(base), run: (d) => { ours(d); return 1; } },
    baked: { setup: () => structuredClone(base), run: (d) => { baked(d); return 1; } } });
  rows.push({ name, ours: t.ours / 1e6, baked: t.baked / 1e6, so: spread(ours(structuredClone(base))), sb: spread(baked(structuredClone(base))) });
}
console.log('Constant speed: re-timing a 1,000-key motion, to the first pose evaluated after it (ms, medians); speed spread = (max - min) / max of the speed at 400 times.\n');
console.log('| motion | ours: constantSpeed + first pose | baseline: bake 10,000 samples | ours / baseline | target | ours speed spread | baseline speed spread |');
console.log('|---|---|---|---|---|---|---|');
for (const r of rows) {
  console.log(`| ${r.name} | ${r.ours.toFixed(1)} | ${r.baked.toFixed(1)} | ${(r.ours / r.baked).toFixed(2)} | < 50 ms: ${r.ours < 50 ? 'met' : 'missed'} | ${r.so.toExponential(1)} | ${r.sb.toExponential(1)} |`);
}
console.log(`\n(sink: ${sinkReport()})`);
