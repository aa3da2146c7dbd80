// Export and player benchmark (node bench/export.bench.js; chained into npm run bench:anim), in
// headless Chromium, served from the checkout and run in bench/anim.html:
// (a) Export speed for the fish example (180 frames), each a whole export as the app runs it
//     (src/anim/export/), rounds interleaved so that every side sees the same load:
//     video, 1280 x 720: for MP4 (H.264, mp4.js) and WebM (VP9, webm.js), the whole export
//       (encodeVideo: draw, read back into a VideoFrame, encode, mux) beside the encoder alone on
//       the same frames, drawn into VideoFrames beforehand and fed as fast as it takes them
//       (encodeFrameSource, the same code without the drawing): the floor. Targets (issue 18):
//       the whole export within 1.15x of its encoder alone; MP4 at least 2x faster than VP9.
//     images: GIF at 800 x 600 (target: under 10 s), animated PNG and PNG frames (zip) at
//       1280 x 720, and drawing the frames with no encoding (renderFrames + a 1-pixel read-back).
//     BENCH_QUEUE=n sets how many frames may wait in the video encoder (video.js QUEUE).
// (b) The peer: our player (src/anim/player.js, backend 'auto') against lottie-web's canvas
//     renderer playing our own Lottie export of the same document (exportLottie), for fish and
//     word. A frame's work, timed inside requestAnimationFrame, is evaluate + draw + a 1-pixel
//     read-back: player.seek(i / fps) + readPixels, against anim.goToAndStop(i, true) +
//     getImageData. Every frame of the animation in order, the two sides interleaved in rounds.
// Medians (and 95th percentiles) in ms; ratios of medians. A program, not a test: nothing asserts.
import { fileURLToPath } from 'node:url';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { startServer } from '../scripts/serve.js';
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '../tests/e2e/harness.js';

const ROUNDS = Number(process.env.BENCH_ROUNDS) || 3;
const GPU = !!process.env.BENCH_GPU;
// BENCH_PARTS=peer (or export) runs one half: the export rounds take minutes on a loaded machine.
const PARTS = new Set((process.env.BENCH_PARTS || 'export,peer').split(','));
const W = 1280, H = 720;
const LOTTIE = ['lottie.min.js']
  .map((f) => fileURLToPath(new URL(`../node_modules/lottie-web/build/player/${f}`, import.meta.url))).find(existsSync);

// The in-page half, a module added to the bench page: window.exportBench.
const PAGE = `
import { restore } from '/src/doc/restore.js';
import { createPlayer } from '/src/anim/player.js';
import { poseAt } from '/src/anim/index.js';
import { frameOf } from '/src/anim/frame.js';
import { createBackend } from '/src/anim/render/index.js';
const { renderFrames, frameCount } = await import('/src/anim/export/frames.js');
const { encodeFrames } = await import('/src/anim/export/sequence.js');
const { encodeVideo, encodeFrameSource, chooseCodec, hasVideoEncoder } = await import('/src/anim/export/video.js');
const { encodeGif, encodeApng } = await import('/src/anim/export/images.js');
const { exportLottie } = await import('/src/anim/export/lottie.js');
const W = ${W}, H = ${H}, QUEUE = ${Number(process.env.BENCH_QUEUE) || 0};
const docs = {};
const doc = async (name) => (docs[name] ??= restore(await (await fetch('/examples/' + name + '.json')).text()));
const raf = () => new Promise((ok) => requestAnimationFrame(ok));
let sink = 0;
const host = () => {
  const d = document.createElement('div');
  d.style.cssText = 'position:absolute;left:0;top:0;width:' + W + 'px;height:' + H + 'px';
  document.body.append(d);
  return d;
};
const sides = {};
window.exportBench = {
  async env() {
    const d = await doc('fish'), fps = d.animation.fps;
    const codecs = {};
    for (const c of ['mp4', 'webm']) codecs[c] = hasVideoEncoder() ? (await chooseCodec(W, H, fps, c))?.name ?? null : null;
    return { frames: frameCount(d.animation), codecs };
  },
  // (a) the frames drawn with no encoding: draw + 1-pixel read-back each.
  async drawFrames(name) {
    const d = await doc(name), times = [];
    const it = renderFrames(d, { width: W, height: H });
    const t0 = performance.now();
    for (;;) {
      const t = performance.now();
      const { value, done } = await it.next();
      if (done) break;
      sink += value.canvas.getContext('2d').getImageData(0, 0, 1, 1).data[0];
      times.push(performance.now() - t);
    }
    return { total: performance.now() - t0, times, count: times.length };
  },
  // The encoder alone: every frame drawn into a VideoFrame first (not timed), then encoded.
  async encoderAlone(container, name) {
    const d = await doc(name), fps = d.animation.fps, count = frameCount(d.animation);
    const choice = await chooseCodec(W, H, fps, container);
    const frames = [];
    for await (const { index, canvas } of renderFrames(d, { width: W, height: H })) {
      frames.push(new VideoFrame(canvas, { timestamp: Math.round((index * 1e6) / fps), duration: Math.round(1e6 / fps) }));
    }
    const source = (async function* () { for (let i = 0; i < frames.length; i++) yield { index: i, frame: frames[i] }; })();
    const t0 = performance.now();
    const r = await encodeFrameSource(source, choice, { fps, count, ...(QUEUE ? { queue: QUEUE } : {}) });
    return { total: performance.now() - t0, count, bytes: r.blob.size, codec: r.codec };
  },
  async exportRun(kind, name) {
    const d = await doc(name), t0 = performance.now();
    const opts = kind === 'gif' ? { width: 800, height: 600 } : { width: W, height: H };
    const r = kind === 'mp4' || kind === 'webm' ? await encodeVideo(d, { ...opts, container: kind, ...(QUEUE ? { queue: QUEUE } : {}) })
      : kind === 'gif' ? await encodeGif(d, opts) : kind === 'apng' ? await encodeApng(d, opts) : await encodeFrames(d, opts);
    return { total: performance.now() - t0, count: r.frames, bytes: r.blob.size, codec: r.codec ?? kind };
  },
  // (b) player against lottie-web.
  async open(name) {
    for (const s of Object.values(sides)) s.dispose();
    for (const k of Object.keys(sides)) delete sides[k];
    const d = await doc(name);
    const h1 = host(), player = createPlayer(h1, d, { autoplay: false });
    await player.ready;
    sides.ours = {
      frame(i) { player.seek(i / d.animation.fps); return player.readPixels(0, 0, 1, 1)[3]; },
      info: player.backend,
      dispose() { player.destroy(); h1.remove(); },
    };
    // The floor: our back end drawing frames built beforehand (no evaluation) + the read-back.
    const fps = d.animation.fps, n = Math.floor(d.animation.duration * fps + 1e-9) + 1, bg = d.scene.background === 'none' ? null : d.scene.background;
    const built = Array.from({ length: n }, (_, i) => frameOf(d, poseAt(d, i / fps), [W / d.scene.width, 0, 0, H / d.scene.height, 0, 0], { background: bg }));
    const h3 = host(), c3 = document.createElement('canvas');
    h3.append(c3);
    const b3 = createBackend(player.backend, c3);
    b3.resize(W, H, 1);
    sides.floor = {
      frame(i) { b3.draw(built[i]); return b3.readPixels(0, 0, 1, 1)[3]; },
      dispose() { b3.dispose(); h3.remove(); },
    };
    // Our evaluation alone (poseAt + frameOf), over every frame 20 times: under the timer's 0.1 ms.
    const e0 = performance.now();
    for (let r = 0; r < 20; r++) for (let i = 0; i < n; i++) sink += frameOf(d, poseAt(d, i / fps), [1, 0, 0, 1, 0, 0], { background: bg }).items.length;
    const evalMs = (performance.now() - e0) / (20 * n);
    const { json, notes } = exportLottie(d);
    const h2 = host();
    const anim = window.lottie.loadAnimation({ container: h2, renderer: 'canvas', loop: false, autoplay: false,
      animationData: JSON.parse(JSON.stringify(json)), rendererSettings: { clearCanvas: true } });
    await new Promise((ok) => (anim.isLoaded ? ok() : anim.addEventListener('DOMLoaded', ok)));
    const ctx = h2.querySelector('canvas').getContext('2d');
    sides.lottie = {
      frame(i) { anim.goToAndStop(i, true); return ctx.getImageData(0, 0, 1, 1).data[3]; },
      info: 'lottie-web ' + (window.lottie.version ?? '') + ' canvas',
      dispose() { anim.destroy(); h2.remove(); },
    };
    return { frames: Math.floor(d.animation.duration * d.animation.fps + 1e-9) + 1, ours: sides.ours.info, lottie: sides.lottie.info,
      size: [h1.querySelector('canvas').width, h1.querySelector('canvas').height, h2.querySelector('canvas').width, h2.querySelector('canvas').height],
      notes: notes.length, evalMs };
  },
  async run(side, from, to) {
    const s = sides[side], times = [];
    for (let i = from; i < to; i++) {
      await raf();
      const t0 = performance.now();
      sink += s.frame(i);
      times.push(performance.now() - t0);
    }
    return times;
  },
  sink: () => sink,
};
window.exportBenchReady = true;
`;

// CPU seconds of the browser's whole process tree (Linux /proc; null elsewhere): on a shared,
// loaded machine the wall time mostly measures the wait for a core, the CPU time the work.
function browserCpu() {
  let stats;
  try {
    stats = new Map(readdirSync('/proc').filter((d) => /^\d+$/.test(d)).flatMap((d) => {
      try {
        const st = readFileSync(`/proc/${d}/stat`, 'utf8'), f = st.slice(st.lastIndexOf(')') + 2).split(' ');
        return [[+d, { ppid: +f[1], cpu: (+f[11] + +f[12]) / 100 }]];
      } catch { return []; }
    }));
  } catch { return null; }
  const roots = [...stats].filter(([pid, s]) => s.ppid === process.pid && /chrom/.test(readFileSync(`/proc/${pid}/cmdline`, 'utf8'))).map(([pid]) => pid);
  if (!roots.length) return null;
  let sum = 0;
  const todo = [...roots], seen = new Set();
  while (todo.length) {
    const p = todo.pop();
    if (seen.has(p)) continue;
    seen.add(p);
    sum += stats.get(p)?.cpu ?? 0;
    for (const [pid, st] of stats) if (st.ppid === p) todo.push(pid);
  }
  return sum;
}
/** Run `go` and add the browser's CPU seconds meanwhile to its result. */
async function withCpu(go) {
  const c0 = browserCpu(), r = await go(), c1 = browserCpu();
  return { ...r, cpu: c0 === null || c1 === null ? null : c1 - c0 };
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b), n = s.length; return n % 2 ? s[(n - 1) >> 1] : (s[n / 2 - 1] + s[n / 2]) / 2; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };
const ms = (x) => x.toFixed(1).padStart(6);

async function main() {
  const start = Date.now();
  const { server, url } = await startServer(0);
  const browser = await chromium.launch({ executablePath: findChromium(), args: [...LAUNCH_ARGS, ...(GPU ? ['--headless=new', '--enable-gpu', '--ignore-gpu-blocklist'] : [])], headless: true });
  const page = await browser.newPage({ viewport: { width: W, height: H } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => { if (m.type() === 'error') console.error('console:', m.text()); });
  await page.goto(url + 'bench/anim.html');
  if (!LOTTIE) throw new Error('lottie-web is not installed (npm install): it is the peer of part (b)');
  await page.addScriptTag({ path: LOTTIE });
  await page.addScriptTag({ type: 'module', content: PAGE });
  await page.waitForFunction(() => window.exportBenchReady, null, { timeout: 30000 });
  const env = await page.evaluate(() => window.exportBench.env());
  const ua = await page.evaluate(() => navigator.userAgent);

  // (a) Export speed: rounds of every side, interleaved so that all see the same load.
  const video = ['mp4', 'webm'].filter((c) => env.codecs[c]);
  const runs = { draw: [], frames: [], apng: [], gif: [] };
  for (const c of video) { runs[`${c}-alone`] = []; runs[`${c}-export`] = []; }
  if (PARTS.has('export')) await page.evaluate(() => window.exportBench.drawFrames('fish')); // warm-up: paths, caches
  for (let r = 0; r < (PARTS.has('export') ? ROUNDS : 0); r++) {
    for (const c of r % 2 ? [...video].reverse() : video) {
      const pair = [['alone', () => page.evaluate((k) => window.exportBench.encoderAlone(k, 'fish'), c)], ['export', () => page.evaluate((k) => window.exportBench.exportRun(k, 'fish'), c)]];
      for (const [side, go] of r % 2 ? pair.reverse() : pair) runs[`${c}-${side}`].push(await withCpu(go));
    }
    for (const k of ['gif', 'apng', 'frames']) runs[k].push(await withCpu(() => page.evaluate((x) => window.exportBench.exportRun(x, 'fish'), k)));
    runs.draw.push(await withCpu(() => page.evaluate(() => window.exportBench.drawFrames('fish'))));
    console.error(`  export round ${r + 1}/${ROUNDS} done (${((Date.now() - start) / 1000).toFixed(0)} s)`);
  }

  // (b) The peer, fish and word: every frame, the sides interleaved in ROUNDS slices.
  const peer = [];
  for (const name of PARTS.has('peer') ? ['fish', 'word'] : []) {
    const info = await page.evaluate((n) => window.exportBench.open(n), name);
    const times = { ours: [], lottie: [], floor: [] };
    for (const s of ['ours', 'lottie', 'floor']) await page.evaluate(([x]) => window.exportBench.run(x, 0, 10), [s]); // warm-up
    const slice = Math.ceil(info.frames / ROUNDS);
    for (let r = 0; r < ROUNDS; r++) {
      const from = r * slice, to = Math.min(info.frames, from + slice);
      for (const s of (r % 2 ? ['lottie', 'floor', 'ours'] : ['ours', 'floor', 'lottie'])) times[s].push(...(await page.evaluate(([x, a, b]) => window.exportBench.run(x, a, b), [s, from, to])));
    }
    peer.push({ name, info, times });
    console.error(`  peer ${name} done (${((Date.now() - start) / 1000).toFixed(0)} s)`);
  }
  await page.evaluate(() => window.exportBench.sink());
  await browser.close();
  server.close();

  const chrome = /Chrome\/([\d.]+)/.exec(ua)?.[1] ?? '?';
  console.log(`Export and player benchmark: 1280 x 720, headless Chromium ${chrome}${GPU ? ' with --enable-gpu' : ''}, ${ROUNDS} rounds.`);
  if (PARTS.has('export')) {
    const med = (rs) => median(rs.map((x) => x.total));
    const cpu = (rs) => (rs.every((x) => x.cpu !== null) ? median(rs.map((x) => x.cpu)) : null);
    const cpuText = (rs) => (cpu(rs) === null ? '—' : `${cpu(rs).toFixed(2)} s`);
    const sec = (x) => (x / 1000).toFixed(2);
    const load = (() => { try { return readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' '); } catch { return '?'; } })();
    console.log(`\n(a) Export speed, fish (${env.frames} frames), Canvas2D drawing as the app's 'auto' picks without a GPU; medians of ${ROUNDS} rounds${process.env.BENCH_QUEUE ? `, encoder queue ${process.env.BENCH_QUEUE}` : ''}; wall time, and the CPU time of the browser's processes meanwhile (load average at the end: ${load}).\n`);
    console.log('| video, 1280 x 720 | encoder alone (frames drawn before) | whole export | export / encoder alone | target ≤ 1.15 | CPU: encoder alone | CPU: whole export | CPU export / alone | file |');
    console.log('|---|---|---|---|---|---|---|---|---|');
    for (const c of video) {
      const A = runs[`${c}-alone`], E = runs[`${c}-export`], a = med(A), e = med(E);
      const cr = cpu(A) && cpu(E) ? `${(cpu(E) / cpu(A)).toFixed(2)}x` : '—';
      console.log(`| ${c === 'mp4' ? 'MP4' : 'WebM'} (${E[0].codec}) | ${sec(a)} s | ${sec(e)} s | ${(e / a).toFixed(2)}x | ${e / a <= 1.15 ? 'met' : '**no**'} | ${cpuText(A)} | ${cpuText(E)} | ${cr} | ${(E[0].bytes / 1048576).toFixed(1)} MiB |`);
    }
    if (video.length === 2) {
      const m = med(runs['mp4-export']), w = med(runs['webm-export']);
      const cr = cpu(runs['mp4-export']) ? ` (CPU time: ${(cpu(runs['webm-export']) / cpu(runs['mp4-export'])).toFixed(2)}x)` : '';
      console.log(`\nMP4 against VP9 WebM, whole exports: ${(w / m).toFixed(2)}x faster${cr} (target ≥ 2: ${w / m >= 2 ? 'met' : '**no**'}); encoders alone: ${(med(runs['webm-alone']) / med(runs['mp4-alone'])).toFixed(2)}x.`);
    } else console.log(`\nOnly ${video.join(', ') || 'no video'} can be encoded here: the MP4 against VP9 comparison needs both.`);
    console.log('\n| images | size | whole export | per frame | target | CPU time | file |');
    console.log('|---|---|---|---|---|---|---|');
    const img = (label, size, rs, target) => console.log(`| ${label} | ${size} | ${sec(med(rs))} s | ${(med(rs) / rs[0].count).toFixed(1)} ms | ${target} | ${cpuText(rs)} | ${rs[0].bytes ? `${(rs[0].bytes / 1048576).toFixed(1)} MiB` : '—'} |`);
    img('GIF (one palette, no dithering)', '800 x 600', runs.gif, med(runs.gif) < 10_000 ? '< 10 s: met' : '< 10 s: **no**');
    img('Animated PNG', `${W} x ${H}`, runs.apng, '—');
    img('PNG frames (zip)', `${W} x ${H}`, runs.frames, '—');
    img('Drawing the frames, no encoding', `${W} x ${H}`, runs.draw, '—');
  }
  if (PARTS.has('peer')) {
    console.log(`\n(b) The peer: our player against lottie-web's canvas renderer playing our Lottie export. Frame work = evaluate + draw + 1-pixel read-back, in ms; every frame of the animation.\n`);
    console.log('| example | frames | ours median | ours p95 | lottie-web median | lottie-web p95 | lottie / ours (median) | lottie / ours (p95) | target ≥ 2x | floor median (draw + read-back only) | ours above floor | lottie above floor | our evaluation |');
    console.log('|---|---|---|---|---|---|---|---|---|---|---|---|---|');
    for (const { name, info, times } of peer) {
      const o = { med: median(times.ours), p95: pct(times.ours, 0.95) }, l = { med: median(times.lottie), p95: pct(times.lottie, 0.95) }, f = median(times.floor);
      console.log(`| ${name} | ${info.frames} | ${ms(o.med)} | ${ms(o.p95)} | ${ms(l.med)} | ${ms(l.p95)} | ${(l.med / o.med).toFixed(2)}x | ${(l.p95 / o.p95).toFixed(2)}x | ${l.med / o.med >= 2 ? 'met' : '**no**'} | ${ms(f)} | ${ms(o.med - f)} | ${ms(l.med - f)} | ${info.evalMs.toFixed(3)} |`);
    }
    console.log(`\nFloor: our back end drawing frames built beforehand, + the read-back (rasterising 1280 x 720; what any Canvas2D player pays). Our evaluation: poseAt + frameOf per frame, mean of 20 passes (performance.now() is coarsened to 0.1 ms here).`);
    const i0 = peer[0].info;
    console.log(`\nOurs: player backend ${i0.ours}, canvas ${i0.size[0]} x ${i0.size[1]}; peer: ${i0.lottie}, canvas ${i0.size[2]} x ${i0.size[3]}.`);
  }
  console.log(`Total run time ${((Date.now() - start) / 1000).toFixed(0)} s.`);
}

main().catch((err) => { console.error(err); process.exit(1); });
