// The player against lottie-web (node bench/player.bench.js; chained into npm run bench:anim), in
// headless Chromium at 1280 x 720, on every example that is animated. Our side is the shipped
// bundle (dist/spline-player.min.js, <spline-player>, renderer 'auto'); the peer is lottie-web's
// canvas renderer (lottie.min.js) playing our own Lottie export of the same document
// (exportLottie), so both draw the same animation in the same box.
// (a) Frame time, to the painted frame: goToAndStop(i) + a 1-pixel read-back, timed inside
//     requestAnimationFrame, every frame of the animation in order, the sides interleaved in
//     rounds (BENCH_ROUNDS, default 3). Medians; ratio lottie / ours (target >= 1.0 on each).
// (b) Time to the first frame, cold: a new browser context (empty cache) loads a page from
//     localhost holding the script and an element / loadAnimation with the document's URL; the
//     time is performance.now() (from navigation start) once the first frame is drawn and read
//     back (ours: the 'load' event; lottie-web: 'DOMLoaded', then goToAndStop(0) and the
//     read-back). FIRST_RUNS (default 5) loads a side, alternating. Medians; target lottie / ours >= 2.
// A program, not a test: nothing asserts.
import { fileURLToPath } from 'node:url';
import { mkdtemp, writeFile, copyFile, readFile, readdir } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { createServer } from '../scripts/serve.js';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';
import { restore } from '../src/doc/restore.js';
import { exportLottie } from '../src/anim/export/lottie.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS) || 3;
const FIRST_RUNS = Number(process.env.FIRST_RUNS) || 5;
const GPU = !!process.env.BENCH_GPU;
const W = 1280, H = 720;
const at = (p) => fileURLToPath(new URL(p, import.meta.url));
const LOTTIE = at('../node_modules/lottie-web/build/player/lottie.min.js');

const median = (xs) => { const s = [...xs].sort((a, b) => a - b), n = s.length; return n % 2 ? s[(n - 1) >> 1] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const ms = (x) => x.toFixed(1).padStart(6);

// The served folder: both players, every animated example and its Lottie export, the pages.
async function stage() {
  const root = await mkdtemp(join(tmpdir(), 'player-bench-'));
  // The player and the files it loads from next to itself (extras, WebGL2, the parts that a
  // document with shape keys or a path track waits for before its first frame).
  for (const f of ['spline-player.min.js', 'spline-player-extras.min.js', 'spline-player-webgl2.min.js', 'spline-player-parts.min.js']) {
    await copyFile(at(`../dist/${f}`), join(root, f));
  }
  await copyFile(LOTTIE, join(root, 'lottie.min.js'));
  const names = [];
  // BENCH_ONLY=word-curves,fish runs those examples alone.
  const ONLY = process.env.BENCH_ONLY?.split(',').map((x) => x.trim()).filter(Boolean);
  for (const f of (await readdir(at('../examples/'))).filter((f) => f.endsWith('.json')).sort()) {
    const text = await readFile(at(`../examples/${f}`), 'utf8');
    const doc = restore(text);
    if (!doc.animation.tracks.length) continue;
    const name = f.slice(0, -5);
    if (ONLY && !ONLY.includes(name)) continue;
    names.push(name);
    await writeFile(join(root, `${name}.json`), text);
    await writeFile(join(root, `${name}.lottie.json`), JSON.stringify(exportLottie(doc).json));
  }
  const box = `style="display:block;width:${W}px;height:${H}px"`;
  await writeFile(join(root, 'ours.html'), `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><style>body{margin:0}</style>
<script src="spline-player.min.js"></script></head><body><spline-player id="p" ${box}></spline-player><script>
const p = document.getElementById('p');
p.addEventListener('load', () => { p.player.readPixels(0, 0, 1, 1); window.firstFrame = performance.now(); }, { once: true });
p.addEventListener('error', (e) => { window.failed = e.detail.message; });
p.src = location.hash.slice(1) + '.json';
</script></body></html>`);
  await writeFile(join(root, 'lottie.html'), `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><style>body{margin:0}</style>
<script src="lottie.min.js"></script></head><body><div id="p" ${box}></div><script>
const anim = lottie.loadAnimation({ container: document.getElementById('p'), renderer: 'canvas', loop: false, autoplay: false, path: location.hash.slice(1) + '.lottie.json' });
anim.addEventListener('DOMLoaded', () => { anim.goToAndStop(0, true); document.querySelector('canvas').getContext('2d').getImageData(0, 0, 1, 1); window.firstFrame = performance.now(); });
anim.addEventListener('data_failed', () => { window.failed = 'data_failed'; });
</script></body></html>`);
  await writeFile(join(root, 'both.html'), `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><style>body{margin:0}div,spline-player{position:absolute;left:0;top:0}</style>
<script src="spline-player.min.js"></script><script src="lottie.min.js"></script></head><body></body></html>`);
  return { root, names };
}

// In the page of both players: window.sides.open(name) -> frames; run(side, from, to) -> times.
const SIDES = `window.sides = (() => {
  let ours = null, anim = null, ctx = null, sink = 0;
  const raf = () => new Promise((ok) => requestAnimationFrame(ok));
  return {
    async open(name) {
      ours?.remove(); anim?.destroy(); document.body.textContent = '';
      ours = Object.assign(document.createElement('spline-player'), { style: 'width:${W}px;height:${H}px' });
      document.body.append(ours);
      await ours.load(await (await fetch(name + '.json')).text());
      const box = Object.assign(document.createElement('div'), { style: 'width:${W}px;height:${H}px' });
      document.body.append(box);
      anim = lottie.loadAnimation({ container: box, renderer: 'canvas', loop: false, autoplay: false, animationData: await (await fetch(name + '.lottie.json')).json(), rendererSettings: { clearCanvas: true } });
      await new Promise((ok) => (anim.isLoaded ? ok() : anim.addEventListener('DOMLoaded', ok)));
      ctx = box.querySelector('canvas').getContext('2d');
      return { frames: ours.totalFrames, backend: ours.player.backend, lottieFrames: anim.totalFrames };
    },
    async run(side, from, to) {
      const times = [];
      for (let i = from; i < to; i++) {
        await raf();
        const t0 = performance.now();
        if (side === 'ours') { ours.goToAndStop(i); sink += ours.player.readPixels(0, 0, 1, 1)[3]; }
        else { anim.goToAndStop(Math.min(i, anim.totalFrames - 1), true); sink += ctx.getImageData(0, 0, 1, 1).data[3]; }
        times.push(performance.now() - t0);
      }
      return times;
    },
    sink: () => sink,
  };
})();`;

async function main() {
  const start = Date.now();
  const { root, names } = await stage();
  const server = createServer(root);
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const url = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({ executablePath: findChromium(), args: [...LAUNCH_ARGS, ...(GPU ? ['--headless=new', '--enable-gpu', '--ignore-gpu-blocklist'] : [])], headless: true });

  // (a) frame time
  const ctx = await browser.newContext({ viewport: { width: W, height: H } });
  const page = await ctx.newPage();
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(url + 'both.html');
  await page.addScriptTag({ content: SIDES });
  const frameRows = [];
  for (const name of names) {
    const info = await page.evaluate((n) => window.sides.open(n), name);
    const times = { ours: [], lottie: [] };
    for (const s of ['ours', 'lottie']) await page.evaluate(([x]) => window.sides.run(x, 0, 10), [s]); // warm-up
    const slice = Math.ceil(info.frames / ROUNDS);
    for (let r = 0; r < ROUNDS; r++) {
      const from = r * slice, to = Math.min(info.frames, from + slice);
      for (const s of (r % 2 ? ['lottie', 'ours'] : ['ours', 'lottie'])) times[s].push(...(await page.evaluate(([x, a, b]) => window.sides.run(x, a, b), [s, from, to])));
    }
    frameRows.push({ name, info, ours: median(times.ours), lottie: median(times.lottie) });
    console.error(`  frames: ${name} done (${((Date.now() - start) / 1000).toFixed(0)} s)`);
  }
  const ua = await page.evaluate(() => navigator.userAgent);
  await ctx.close();

  // (b) time to the first frame, cold
  const firstRows = [];
  for (const name of names) {
    const t = { ours: [], lottie: [] };
    for (let r = 0; r < FIRST_RUNS; r++) {
      for (const side of (r % 2 ? ['lottie', 'ours'] : ['ours', 'lottie'])) {
        const c = await browser.newContext({ viewport: { width: W, height: H } });
        const p = await c.newPage();
        await p.goto(`${url}${side}.html#${name}`);
        const v = await p.waitForFunction(() => window.firstFrame ?? (window.failed ? -1 : null), null, { timeout: 60000, polling: 10 }).then((h) => h.jsonValue());
        if (v < 0) throw new Error(`${side} could not load ${name}`);
        t[side].push(v);
        await c.close();
      }
    }
    firstRows.push({ name, ours: median(t.ours), lottie: median(t.lottie) });
    console.error(`  first frame: ${name} done (${((Date.now() - start) / 1000).toFixed(0)} s)`);
  }
  await browser.close();
  server.close();

  const min = await readFile(at('../dist/spline-player.min.js')), lot = await readFile(LOTTIE);
  const chrome = /Chrome\/([\d.]+)/.exec(ua)?.[1] ?? '?';
  console.log(`Player benchmark: <spline-player> (dist/spline-player.min.js, ${(gzipSync(min, { level: 9 }).length / 1024).toFixed(1)} KB gzipped; backend ${frameRows[0].info.backend}) against lottie-web ${JSON.parse(await readFile(at('../node_modules/lottie-web/package.json'), 'utf8')).version} canvas (lottie.min.js, ${(gzipSync(lot, { level: 9 }).length / 1024).toFixed(1)} KB gzipped) on our Lottie export; ${W} x ${H}, headless Chromium ${chrome}${GPU ? ' with --enable-gpu' : ''}, ${ROUNDS} rounds, ${FIRST_RUNS} cold loads a side.\n`);
  console.log('| example | frames | ours frame median (ms) | lottie-web frame median (ms) | lottie / ours (target ≥ 1.0) | ours first frame (ms) | lottie-web first frame (ms) | lottie / ours (target ≥ 2) |');
  console.log('|---|---|---|---|---|---|---|---|');
  for (let i = 0; i < names.length; i++) {
    const f = frameRows[i], s = firstRows[i], fr = f.lottie / f.ours, sr = s.lottie / s.ours;
    console.log(`| ${f.name} | ${f.info.frames} | ${ms(f.ours)} | ${ms(f.lottie)} | ${fr.toFixed(2)}x${fr >= 1 ? '' : ' **no**'} | ${ms(s.ours)} | ${ms(s.lottie)} | ${sr.toFixed(2)}x${sr >= 2 ? '' : ' **no**'} |`);
  }
  console.log(`\nFrame = goToAndStop(i) + a 1-pixel read-back inside requestAnimationFrame; first frame = performance.now() from navigation start once the first frame is drawn and read back, a new context (cold cache) each load.`);
  console.log(`Total run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
