// Trim-path benchmark (issue 17; chained into npm run bench:anim): a frame of 100 curves of 64
// keys each, every one trimmed (each node's trim end and offset animated, so every frame cuts
// every curve anew at new arc lengths: splines/trim.js through measure.js), in headless Chromium
// at 1280 x 720, against the same frame of the same curves without trims, on both back ends:
// poseAt + frameOf + draw + a 1-pixel read-back, timed inside requestAnimationFrame, interleaved
// rounds, medians. Target: within 1.2x. A program, not a test: nothing asserts a timing.
import { startServer } from '../scripts/serve.js';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';
import { rng } from './harness.js';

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
  return keys;
}

/**
 * 100 nodes on a 10 x 10 grid, each a stroked 64-key outline; `trim`: each node's trim end and
 * offset animated: 'half' the end from 0.05 to 0.95 and back (about half the ink of the frame
 * without trims), 'full' from 0.95 to 0.999 (as much ink as without: the cutting alone).
 */
function documentOf(trim) {
  const [lo, hi] = trim === 'full' ? [0.95, 0.999] : [0.05, 0.95];
  const curves = [], nodes = [], tracks = [];
  for (let i = 0; i < 100; i++) {
    const id = `c${i + 1}`, node = `n${i + 1}`;
    curves.push({ id, name: id, type: 'bezier', closed: true, hidden: false, keys: outline(64, 28, [0, 0], 100 + i), style: { stroke: ['#ef4444', '#f59e0b', '#10b981', '#3b82f6', '#8b5cf6'][i % 5], fill: 'none', width: 4 } });
    nodes.push({ id: node, name: node, parent: null, hidden: false, shape: { curves: [id], fillRule: null },
      pivot: [0, 0], translate: [64 + 128 * (i % 10), 40 + 72 * Math.floor(i / 10)], rotate: 0, scale: [1, 1], opacity: 1 });
    if (trim) {
      tracks.push({ id: `e${i + 1}`, node, channel: 'trim.end', type: 'linear', extrapolate: 'pingpong', keys: [{ time: 0, value: lo, continuity: 'C0' }, { time: 1, value: hi, continuity: 'C0' }] });
      tracks.push({ id: `o${i + 1}`, node, channel: 'trim.offset', type: 'linear', extrapolate: 'loop', keys: [{ time: 0, value: 0, continuity: 'C0' }, { time: 3, value: 1, continuity: 'C0' }] });
    }
  }
  return JSON.stringify({ format: 'spline-studio', version: 3, curves, scene: { width: 1280, height: 720, background: '#ffffff', nodes },
    animation: { duration: 2, fps: 60, loop: true, tracks } });
}

async function frames() {
  const SIDES = ['canvas2d-static', 'canvas2d-trim', 'canvas2d-full', 'webgl2-static', 'webgl2-trim', 'webgl2-full'];
  const { server, url } = await startServer(0);
  const browser = await chromium.launch({ executablePath: findChromium(), args: LAUNCH_ARGS, headless: true });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url + 'bench/anim.html');
  await page.addScriptTag({ type: 'module', url: '/bench/trims-page.js' });
  await page.waitForFunction(() => window.trimsBench);
  await page.evaluate(([a, b, c]) => window.trimsBench.load(a, b, c), [documentOf(false), documentOf('half'), documentOf('full')]);
  const times = Object.fromEntries(SIDES.map((s) => [s, []]));
  for (const s of SIDES) await page.evaluate((x) => window.trimsBench.run(x, 5), s); // warm-up
  for (let r = 0; r < ROUNDS; r++) for (const s of SIDES) times[s].push(...(await page.evaluate(([x, f]) => window.trimsBench.run(x, f), [s, 30])).times);
  const gl = await page.evaluate(async () => (await import('/src/anim/render/index.js')).probeWebGL2());
  await browser.close();
  server.close();
  return { times, gl };
}

async function main() {
  const start = Date.now();
  const { times, gl } = await frames();
  const st = (s) => ({ med: median(times[s]), p95: pct(times[s], 0.95) });
  console.log(`Trim paths (issue 17): a frame of 100 curves of 64 keys, every one trimmed anew each frame, 1280 x 720, headless Chromium; WebGL2: ${gl.renderer || 'none'} (${gl.software ? 'software' : 'hardware'}).`);
  console.log('Frame work = poseAt + frameOf + draw + 1-pixel read-back, ms (median / p95).\n');
  console.log('| back end | trims | no trims median | p95 | trimmed median | p95 | trimmed / not | target ≤ 1.2x |');
  console.log('|---|---|---|---|---|---|---|---|');
  for (const b of ['canvas2d', 'webgl2']) {
    for (const [side, label] of [['trim', 'end 0.05-0.95'], ['full', 'end 0.95-0.999']]) {
      const a = st(`${b}-static`), m = st(`${b}-${side}`), k = m.med / a.med;
      console.log(`| ${b === 'webgl2' ? 'WebGL2' : 'Canvas2D'} | ${label}, offset moving | ${ms(a.med)} | ${ms(a.p95)} | ${ms(m.med)} | ${ms(m.p95)} | ${k.toFixed(2)}x | ${k <= 1.2 ? 'met' : '**missed**'} |`);
    }
  }
  console.log(`\nTotal run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
