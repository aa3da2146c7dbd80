// Shape-key benchmark (issue 17; chained into npm run bench:anim). Two parts, each against a
// peer measured in the same run, interleaved, medians:
//   (a) matching two 1,000-key outlines (Morph to's work: Bezier form, subdivision to one key
//       count, the start key and direction of least travel; splines/morph.js matchOutlines), in
//       node, against a baseline that does the same matching by brute force (every rotation and
//       direction scored in full, no early exit), for equal and unequal key counts. Target: under
//       100 ms.
//   (b) a frame of 100 curves of 64 keys each morphing (a shape track of two shape keys each) in
//       headless Chromium at 1280 x 720, against the same frame of the same curves not morphing,
//       on both back ends: poseAt + frameOf + draw + a 1-pixel read-back, timed inside
//       requestAnimationFrame. Target: within 1.3x.
// A program, not a test: nothing asserts a timing.
import { startServer } from '../scripts/serve.js';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';
import { rng } from './harness.js';
import { matchOutlines, bezierOf, cutsFor, splitAt } from '../src/splines/morph.js';
import { reverse } from '../src/splines/edit.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS) || 4;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b), n = s.length; return n % 2 ? s[(n - 1) >> 1] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };
const ms = (x) => x.toFixed(2).padStart(7);

/** A closed Bezier outline of n keys: a wobbly ring of radius r about (cx, cy), smooth keys. */
function outline(n, r, [cx, cy], seed) {
  const rand = rng(seed), keys = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n, rr = r * (0.8 + 0.4 * rand());
    const p = [cx + rr * Math.cos(a), cy + rr * Math.sin(a)], h = (Math.PI * rr) / (1.5 * n);
    const t = [-Math.sin(a) * h, Math.cos(a) * h];
    keys.push({ p, in: [p[0] - t[0], p[1] - t[1]], out: [p[0] + t[0], p[1] + t[1]], continuity: 'C1' });
  }
  return { id: `o${seed}`, name: `o${seed}`, type: 'bezier', closed: true, hidden: false, keys, style: { stroke: '#1f2937', fill: '#60a5fa', width: 2 } };
}

// The baseline: the same matching, with every candidate scored in full.
function bruteMatch(a, b) {
  let A = bezierOf(a), B = bezierOf(b);
  const M = Math.max(A.keys.length, B.keys.length);
  if (A.keys.length < M) A = splitAt(A, cutsFor(A, M));
  if (B.keys.length < M) B = splitAt(B, cutsFor(B, M));
  let best = Infinity;
  for (const dir of [B, reverse(B)]) {
    for (let r = 0; r < M; r++) {
      let s = 0;
      for (let i = 0; i < M; i++) { const q = dir.keys[(i + r) % M].p, p = A.keys[i].p; s += Math.hypot(p[0] - q[0], p[1] - q[1]); }
      if (s < best) best = s;
    }
  }
  return best;
}

function matching() {
  const cases = [['1,000 and 1,000 keys', 1000, 1000], ['1,000 and 640 keys', 1000, 640]];
  const rows = [];
  for (const [label, na, nb] of cases) {
    const ours = [], base = [];
    let travel = 0, baseline = 0;
    for (let r = 0; r < 5 * ROUNDS; r++) {
      // Fresh objects each time: the core caches per curve object (arc-length tables).
      const a = outline(na, 300, [640, 360], 11 + r), b = outline(nb, 260, [660, 350], 29 + r);
      let t0 = performance.now();
      travel = matchOutlines(a, b).start.travel;
      ours.push(performance.now() - t0);
      const a2 = outline(na, 300, [640, 360], 11 + r), b2 = outline(nb, 260, [660, 350], 29 + r);
      t0 = performance.now();
      baseline = bruteMatch(a2, b2);
      base.push(performance.now() - t0);
    }
    rows.push({ label, ours: median(ours), p95: pct(ours, 0.95), base: median(base), same: Math.abs(travel - baseline) <= 1e-9 * baseline });
  }
  return rows;
}

/** 100 nodes on a 10 x 10 grid, each a 64-key outline; `morph`: each curve with a shape track of two shapes. */
function documentOf(morph) {
  const curves = [], nodes = [], tracks = [];
  for (let i = 0; i < 100; i++) {
    const c = outline(64, 28, [0, 0], 100 + i), id = `c${i + 1}`;
    curves.push({ ...c, id, name: id, style: { stroke: '#1f2937', fill: ['#ef4444', '#f59e0b', '#10b981', '#3b82f6', '#8b5cf6'][i % 5], width: 2 } });
    nodes.push({ id: `n${i + 1}`, name: `n${i + 1}`, parent: null, hidden: false, shape: { curves: [id], fillRule: null },
      pivot: [0, 0], translate: [64 + 128 * (i % 10), 40 + 72 * Math.floor(i / 10)], rotate: 0, scale: [1, 1], opacity: 1 });
    if (morph) {
      const other = outline(64, 28, [0, 0], 900 + i).keys;
      tracks.push({ id: `t${i + 1}`, curve: id, channel: 'shape', type: 'linear', extrapolate: 'pingpong',
        keys: [{ time: 0, value: 0, continuity: 'C0', shape: c.keys }, { time: 1, value: 1, continuity: 'C0', shape: other }] });
    }
  }
  return JSON.stringify({ format: 'spline-studio', version: 3, curves, scene: { width: 1280, height: 720, background: '#ffffff', nodes },
    animation: { duration: 2, fps: 60, loop: true, tracks } });
}

async function frames() {
  const SIDES = ['canvas2d-static', 'canvas2d-morph', 'webgl2-static', 'webgl2-morph'];
  const { server, url } = await startServer(0);
  const browser = await chromium.launch({ executablePath: findChromium(), args: LAUNCH_ARGS, headless: true });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url + 'bench/anim.html');
  await page.addScriptTag({ type: 'module', url: '/bench/shapes-page.js' });
  await page.waitForFunction(() => window.shapesBench);
  await page.evaluate(([a, b]) => window.shapesBench.load(a, b), [documentOf(false), documentOf(true)]);
  const times = Object.fromEntries(SIDES.map((s) => [s, []]));
  for (const s of SIDES) await page.evaluate((x) => window.shapesBench.run(x, 5), s); // warm-up
  for (let r = 0; r < ROUNDS; r++) for (const s of SIDES) times[s].push(...(await page.evaluate(([x, f]) => window.shapesBench.run(x, f), [s, 30])).times);
  const gl = await page.evaluate(async () => (await import('/src/anim/render/index.js')).probeWebGL2());
  await browser.close();
  server.close();
  return { times, gl };
}

async function main() {
  const start = Date.now();
  const rows = matching();
  console.log('Shape keys (issue 17): matching two outlines (Morph to), in node; medians of fresh objects.\n');
  console.log('| outlines | ours: matchOutlines | ours p95 | baseline: brute force | ours / baseline | same travel | target < 100 ms |');
  console.log('|---|---|---|---|---|---|---|');
  for (const r of rows) console.log(`| ${r.label} | ${ms(r.ours)} | ${ms(r.p95)} | ${ms(r.base)} | ${(r.ours / r.base).toFixed(2)}x | ${r.same ? 'yes' : 'NO'} | ${r.ours < 100 ? 'met' : '**missed**'} |`);
  const { times, gl } = await frames();
  const st = (s) => ({ med: median(times[s]), p95: pct(times[s], 0.95) });
  console.log(`\nA frame of 100 curves of 64 keys, 1280 x 720, headless Chromium; WebGL2: ${gl.renderer || 'none'} (${gl.software ? 'software' : 'hardware'}).`);
  console.log('Frame work = poseAt + frameOf + draw + 1-pixel read-back, ms (median / p95).\n');
  console.log('| back end | not morphing median | p95 | morphing median | p95 | morphing / not | target ≤ 1.3x |');
  console.log('|---|---|---|---|---|---|---|');
  for (const b of ['canvas2d', 'webgl2']) {
    const a = st(`${b}-static`), m = st(`${b}-morph`), k = m.med / a.med;
    console.log(`| ${b === 'webgl2' ? 'WebGL2' : 'Canvas2D'} | ${ms(a.med)} | ${ms(a.p95)} | ${ms(m.med)} | ${ms(m.p95)} | ${k.toFixed(2)}x | ${k <= 1.3 ? 'met' : '**missed**'} |`);
  }
  console.log(`\nTotal run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
