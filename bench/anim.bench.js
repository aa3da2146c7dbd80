// Renderer benchmark (npm run bench:anim): 100, 1,000 and 5,000 nodes in headless Chromium at
// 1280 x 720, each node a filled and stroked 16-key closed curve with 3 tracks (translate.x,
// rotate, scale.x). Per renderer the work of a frame, measured in the page: poseAt + draw + a
// 1-pixel read-back, median and 95th percentile, and poseAt alone. Sides: our Canvas2D and WebGL2 back ends
// (forced, whatever 'auto' would pick) and a naive hand-written Canvas2D loop over the same
// cached paths, the practical limit for Canvas2D. Sides are interleaved in rounds so that they
// see the same machine load. A program, not a test: nothing asserts a timing.
import { startServer } from '../scripts/serve.js';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';
import { rng } from './harness.js';

const SIZES = [100, 1000, 5000];
const FRAMES = { 100: 120, 1000: 40, 5000: 12 }; // per side, split over ROUNDS
const ROUNDS = Number(process.env.BENCH_ROUNDS) || 4;
const SIDES = ['canvas2d', 'webgl2', 'naive', 'poses'];
const GPU = !!process.env.BENCH_GPU; // ask headless Chrome for the machine's GPU (else it uses SwiftShader)

function documentOf(n, seed = 7) {
  const rand = rng(seed), curves = [], nodes = [], tracks = [];
  const palette = ['#ef4444', '#f59e0b', '#10b981', '#3b82f6', '#8b5cf6', '#ec4899'];
  for (let i = 0; i < n; i++) {
    const r = 14 + 14 * rand(), keys = [];
    for (let k = 0; k < 16; k++) {
      const a = (k / 16) * 2 * Math.PI, rr = r * (k % 2 ? 0.7 + 0.2 * rand() : 1);
      keys.push({ p: [rr * Math.cos(a), rr * Math.sin(a)], continuity: 'C1' });
    }
    const id = `c${i + 1}`, node = `n${i + 1}`, x = 30 + rand() * 1220, y = 30 + rand() * 660;
    curves.push({ id, name: id, type: 'catmull-rom', closed: true, keys,
      style: { stroke: '#1f2937', fill: palette[i % palette.length], width: 1.5 + 2 * rand() } });
    nodes.push({ id: node, name: node, parent: null, hidden: false, shape: { curves: [id], fillRule: null },
      pivot: [0, 0], translate: [x, y], rotate: 0, scale: [1, 1], opacity: 1 });
    const ph = rand() * 2, track = (channel, values) => tracks.push({ id: `t${tracks.length + 1}`, node, channel, type: 'catmull-rom',
      extrapolate: 'loop', keys: values.map((value, k) => ({ time: k, value, continuity: 'C1' })) });
    track('translate.x', [x, x + 40 * (rand() - 0.5), x - 30 * rand(), x]);
    track('rotate', [ph * 90, ph * 90 + 120, ph * 90 + 240, ph * 90 + 360]);
    track('scale.x', [1, 1.4, 0.7, 1]);
  }
  return { format: 'spline-studio', version: 2, curves, scene: { width: 1280, height: 720, background: '#ffffff', nodes },
    animation: { duration: 3, fps: 60, loop: true, tracks } };
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b), n = s.length; return n % 2 ? s[(n - 1) >> 1] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };
const ms = (x) => x.toFixed(1).padStart(6);

async function main() {
  const start = Date.now();
  const { server, url } = await startServer(0);
  const browser = await chromium.launch({ executablePath: findChromium(), args: [...LAUNCH_ARGS, ...(GPU ? ['--headless=new', '--enable-gpu', '--ignore-gpu-blocklist'] : [])], headless: true });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url + 'bench/anim.html');
  await page.addScriptTag({ type: 'module', url: '/bench/anim-page.js' });
  await page.waitForFunction(() => window.animBench);
  const env = await page.evaluate(async () => {
    const R = await import('/src/anim/render/index.js');
    return { auto: R.chooseBackend('auto'), gl: R.probeWebGL2(), ua: navigator.userAgent };
  });
  const rows = [];
  let infos = null;
  for (const n of SIZES) {
    await page.evaluate((json) => window.animBench.load(json), JSON.stringify(documentOf(n)));
    infos = Object.fromEntries(await Promise.all(SIDES.map(async (s) => [s, await page.evaluate((x) => window.animBench.info(x), s)])));
    const times = Object.fromEntries(SIDES.map((s) => [s, []]));
    for (const s of SIDES) await page.evaluate((x) => window.animBench.run(x, 3), s); // warm-up: caches, shaders, tessellation
    for (let r = 0; r < ROUNDS; r++) {
      for (const s of SIDES) times[s].push(...(await page.evaluate(([x, f]) => window.animBench.run(x, f), [s, Math.ceil(FRAMES[n] / ROUNDS)])).times);
    }
    const st = Object.fromEntries(SIDES.map((s) => [s, { med: median(times[s]), p95: pct(times[s], 0.95) }]));
    rows.push({ n, st });
    console.error(`  ${n} nodes done (${((Date.now() - start) / 1000).toFixed(0)} s)`);
  }
  await browser.close();
  server.close();
  console.log(`Renderer benchmark: 1280 x 720, nodes = filled + stroked 16-key closed curves with 3 tracks each; headless Chromium${GPU ? ' with --enable-gpu' : ''}.`);
  console.log(`WebGL2: ${env.gl.renderer || 'none'} (${env.gl.software ? 'software' : 'hardware'}; 'auto' picks ${env.auto.kind}); ours WebGL2 as built: ${infos.webgl2}.`);
  console.log('Frame work = poseAt + draw + 1-pixel read-back, in ms (median / 95th percentile).\n');
  console.log('| nodes | Canvas2D median | Canvas2D p95 | WebGL2 median | WebGL2 p95 | naive Canvas2D median | naive p95 | Canvas2D / naive | WebGL2 / Canvas2D | poseAt alone median | poseAt p95 |');
  console.log('|---|---|---|---|---|---|---|---|---|---|---|');
  const ms2 = (x) => x.toFixed(2).padStart(6);
  for (const { n, st } of rows) {
    const c = st.canvas2d, g = st.webgl2, v = st.naive, p = st.poses;
    console.log(`| ${n.toLocaleString('en')} | ${ms(c.med)} | ${ms(c.p95)} | ${ms(g.med)} | ${ms(g.p95)} | ${ms(v.med)} | ${ms(v.p95)} | ${(c.med / v.med).toFixed(2)}x | ${(g.med / c.med).toFixed(2)}x | ${ms2(p.med)} | ${ms2(p.p95)} |`);
  }
  console.log(`\nTotal run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
