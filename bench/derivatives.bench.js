// The graph's velocity and acceleration strips (issue 16, section 3; node bench/derivatives.bench.js,
// also run by npm run bench:anim): "the derivative plots of 100 tracks draw within 1.5x the value
// curves alone". 100 tracks of 12 unevenly spaced keys each, every track type in turn (Bezier,
// Hermite, Catmull-Rom, B-spline, linear, step, and Catmull-Rom and B-spline with timing
// "uniform"), shown at once in headless Chromium, drawn by the graph's own code
// (bench/derivatives-page.js): the value curves alone (drawBase) and the two derivative strips
// (drawDerivatives), each timed to the painted frame (a 1-pixel getImageData read-back), sides
// interleaved in rounds, medians and 95th percentiles. A program, not a test: nothing asserts a timing.
import { startServer } from '../scripts/serve.js';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';
import { rng, median } from './harness.js';

const TRACKS = 100, KEYS = 12, FRAMES = 60, ROUNDS = Number(process.env.BENCH_ROUNDS) || 4;
const SIDES = ['values', 'derivatives'];
const KINDS = [['bezier'], ['hermite'], ['catmull-rom'], ['bspline'], ['linear'], ['step'], ['catmull-rom', 'uniform'], ['bspline', 'uniform']];
const CHANNELS = ['translate.x', 'translate.y', 'rotate', 'scale.x', 'scale.y', 'opacity'];

function documentOf(seed = 3) {
  const rand = rng(seed), curves = [], nodes = [], tracks = [];
  const square = (id) => ({ id, name: id, type: 'bezier', closed: true, keys: [[0, 0], [10, 0], [10, 10], [0, 10]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })) });
  for (let i = 0; i < TRACKS; i++) {
    const [type, timing] = KINDS[i % KINDS.length], channel = CHANNELS[Math.floor(i / KINDS.length) % CHANNELS.length];
    const node = `n${Math.floor(i / CHANNELS.length)}`;
    if (!nodes.some((n) => n.id === node)) { curves.push(square(`c${node}`)); nodes.push({ id: node, name: node, shape: { curves: [`c${node}`] } }); }
    const keys = [];
    let time = 0;
    for (let k = 0; k < KEYS; k++) {
      const value = channel === 'opacity' ? rand() : channel.startsWith('scale') ? 0.5 + rand() : 200 * (rand() - 0.5);
      const key = { time: +time.toFixed(4), value };
      if (type === 'bezier') { key.in = [key.time - 0.05, value]; key.out = [key.time + 0.05, value + 10 * (rand() - 0.5)]; key.continuity = 'C0'; }
      if (type === 'hermite') { key.in = 40 * (rand() - 0.5); key.out = key.in; }
      keys.push(key);
      time += 0.15 + 0.6 * rand();
    }
    tracks.push({ id: `t${i}`, node: `${node}`, channel: `${channel}`, type, ...(timing ? { timing } : {}), extrapolate: 'hold', keys });
  }
  // One track per channel and node: a node per six tracks.
  const seen = new Set();
  for (const t of tracks) {
    let k = 0;
    while (seen.has(`${t.node}/${t.channel}`)) { t.node = `x${k++}-${t.node}`; }
    if (!nodes.some((n) => n.id === t.node)) { curves.push(square(`c${t.node}`)); nodes.push({ id: t.node, name: t.node, shape: { curves: [`c${t.node}`] } }); }
    seen.add(`${t.node}/${t.channel}`);
  }
  return { format: 'spline-studio', version: 3, curves, scene: { width: 800, height: 600, nodes }, animation: { duration: 8, fps: 30, tracks } };
}

const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };

async function main() {
  const start = Date.now();
  const { server, url } = await startServer(0);
  const browser = await chromium.launch({ executablePath: findChromium(), args: LAUNCH_ARGS, headless: true });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url + 'bench/anim.html');
  await page.addScriptTag({ type: 'module', url: '/bench/derivatives-page.js' });
  await page.waitForFunction(() => window.derivBench);
  const info = await page.evaluate((json) => window.derivBench.load(json), JSON.stringify(documentOf()));
  const times = Object.fromEntries(SIDES.map((s) => [s, []]));
  for (const s of SIDES) await page.evaluate((x) => window.derivBench.run(x, 5), s); // warm-up
  for (let r = 0; r < ROUNDS; r++) {
    for (const s of SIDES) times[s].push(...(await page.evaluate(([x, f]) => window.derivBench.run(x, f), [s, Math.ceil(FRAMES / ROUNDS)])).times);
  }
  await browser.close();
  server.close();
  const st = Object.fromEntries(SIDES.map((s) => [s, { med: median(times[s]), p95: pct(times[s], 0.95) }]));
  const ratio = st.derivatives.med / st.values.med;
  console.log(`Derivative plots: ${info.tracks} tracks of ${KEYS} uneven keys (all track types), graph 1180 px wide (values 250 px, strips 210 px), headless Chromium, ${FRAMES} frames per side in ${ROUNDS} rounds.`);
  console.log('Frame work = draw + 1-pixel read-back, in ms.\n');
  console.log('| case | value curves alone median | p95 | derivative plots median | p95 | derivatives / values | target |');
  console.log('|---|---|---|---|---|---|---|');
  console.log(`| ${info.tracks} tracks | ${st.values.med.toFixed(2)} | ${st.values.p95.toFixed(2)} | ${st.derivatives.med.toFixed(2)} | ${st.derivatives.p95.toFixed(2)} | ${ratio.toFixed(2)}x | <= 1.5x: ${ratio <= 1.5 ? 'met' : 'missed'} |`);
  console.log(`\nTotal run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
