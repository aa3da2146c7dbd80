// Editor benchmark (npm run bench:editor): what a person waits for on a 10,000-key curve, in
// headless Chromium (software rendering), from the input event to the painted frame.
//   work: Ctrl+A (select all keys), an arrow nudge of all keys, a mouse drag of all keys (one
//         figure per frame), a mouse drag of one key; on the spiral of 10,000 keys of each type
//         (Bezier, Catmull-Rom, B-spline) fitted to a 1280 x 800 page.
//   input: the real keyboard and mouse (Playwright), integer CSS pixels as a mouse gives.
//   clock: starts when the page begins to dispatch the event (a window capture listener) and
//         stops after the frame that follows has drawn: a requestAnimationFrame callback queued
//         after the app's own (so it runs after the view's redraw in the same frame) reads one
//         pixel back from every canvas of the stage, which makes Chromium rasterise what the
//         frame drew into each (canvases are rasterised lazily, so a clock stopped at the end of
//         the JavaScript misses most of the work: the previous version of this bench did).
//   baseline: the same app at BASELINE (default: the commit before issue 19.5's changes, taken
//         from git into a temporary folder and served beside this checkout), driven by the same
//         input in the same browser, interleaved with ours round by round: ratio = its median /
//         ours (above 1: ours is faster). BENCH_BASELINE=<rev> picks another commit; =none skips.
//   CPU: beside each figure, the page's main-thread CPU time over the same span (CDP
//         Performance.getMetrics ThreadTime, less two idle frames'): what the work costs, which
//         on a loaded machine is much less than the wait. Autosave (300 ms after an edit) is let
//         finish before the next input and is in neither.
// Medians and 95th percentiles over the repetitions (BENCH_REPS, default 15; the drags are
// DRAG_FRAMES frames per repetition, fewer repetitions). A program, not a test: nothing asserts.
import { execSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join } from 'node:path';
import { createServer, startServer } from '../scripts/serve.js';
import { launchBrowser } from '../tests/e2e/harness.js';

const ROOT = new URL('../', import.meta.url).pathname;
const KEYS = 10_000;
const REPS = Number(process.env.BENCH_REPS) || 15;
const DRAG_REPS = Math.max(1, Math.round(REPS / 7)), DRAG_FRAMES = 30;
const BASELINE = process.env.BENCH_BASELINE ?? '42738f2';
const TYPES = (process.env.BENCH_TYPES ?? 'bezier,catmull-rom,bspline').split(',');
// Targets of issue 19.5 (and 7.6, 3): ms to the painted frame.
const TARGETS = { selectAll: ['median', 50], nudge: ['median', 50], dragAll: ['p95', 16], dragOne: ['p95', 16] };
const LABELS = { selectAll: 'Ctrl+A (select all 10,000 keys)', nudge: 'nudge all keys (arrow key)', dragAll: 'drag all keys, per frame', dragOne: 'drag one key, per frame' };

function bigCurve(type) {
  const keys = [];
  for (let i = 0; i < KEYS; i++) {
    // A spiral of small waves: every segment short and curved, spread over the view.
    const a = i * 0.02, r = 50 + i * 0.04;
    const p = [r * Math.cos(a), r * Math.sin(a)];
    const t = [-Math.sin(a) * r * 0.006, Math.cos(a) * r * 0.006];
    keys.push(type === 'bezier' ? { p, in: [p[0] - t[0], p[1] - t[1]], out: [p[0] + t[0], p[1] + t[1]], continuity: 'C1' } : { p });
  }
  return { format: 'spline-studio', version: 1, curves: [{ id: 'big', name: 'Big', type, keys }] };
}

const sorted = (xs) => [...xs].sort((a, b) => a - b);
const median = (xs) => { const s = sorted(xs); return s[Math.floor(s.length / 2)]; };
const pct = (xs, p) => { const s = sorted(xs); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };

// In the page: the clock. Every keydown, pointerdown, pointermove and pointerup starts it (the
// first listener on window, capture phase); the last listener on window (bubble phase, added after
// the app's) queues the frame callback that reads back and stops it.
function installClock() {
  const clock = window.__clock = { marks: [], t0: null };
  const layers = () => [...document.querySelectorAll('#stage canvas')];
  const probe = document.createElement('canvas').getContext('2d');
  const readBack = () => {
    for (const c of layers()) {
      if (c.width < 1 || c.height < 1) continue;
      const g = c.getContext('2d');
      if (g) g.getImageData(0, 0, 1, 1);
      else { probe.drawImage(c, 0, 0, 1, 1, 0, 0, 1, 1); probe.getImageData(0, 0, 1, 1); } // a WebGL layer
    }
  };
  // A modifier's own keydown (Control of Control+A) does nothing: the clock waits for the key.
  const counts = (e) => !(e.type === 'keydown' && ['Control', 'Shift', 'Alt', 'Meta'].includes(e.key));
  for (const type of ['keydown', 'pointerdown', 'pointermove', 'pointerup']) {
    window.addEventListener(type, (e) => { if (counts(e)) clock.t0 ??= performance.now(); }, true);
    window.addEventListener(type, (e) => {
      if (clock.queued || !counts(e)) return;
      clock.queued = true;
      requestAnimationFrame(() => {
        readBack();
        clock.marks.push({ type, ms: performance.now() - clock.t0 });
        clock.t0 = null; clock.queued = false;
      });
    });
  }
}

/** One side of the comparison: a page of the app at `url`. */
async function openSide(browser, name, url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('pageerror', (e) => console.error(`${name}: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.app?.ready === true);
  await page.evaluate(installClock);
  const marks = () => page.evaluate(() => window.__clock.marks.length);
  // The page's main-thread CPU time (ms): what the work costs, whatever else the machine runs.
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable', { timeDomain: 'threadTicks' });
  const cpuNow = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'ThreadTime').value * 1000;
  const settle = (k) => page.evaluate((k) => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok(k < 0 ? 0 : window.__clock.marks[k].ms)))), k);
  // Two frames with nothing to do: their CPU, taken off every figure below.
  const idle = [];
  for (let i = 0; i < 7; i++) { const c0 = await cpuNow(); await settle(-1); idle.push(await cpuNow() - c0); }
  const idleCpu = median(idle);
  const side = { lastCpu: 0 };
  // Run an input and wait for its painted frame: ms from its first event to that frame. Then
  // two more frames go by, so that a second event of the input (a click's pointerup) is done;
  // side.lastCpu is the main thread's CPU over all of it, less two idle frames'.
  const timed = async (input) => {
    const n = await marks(), c0 = await cpuNow();
    await input();
    await page.waitForFunction((k) => window.__clock.marks.length > k, n, { polling: 'raf' });
    const ms = await settle(n);
    side.lastCpu = Math.max(0, await cpuNow() - c0 - idleCpu);
    // An edit is autosaved 300 ms after it: done before the next input, outside what is timed
    // (a person who presses an arrow waits for the frame, not for the save).
    await page.waitForFunction(() => document.querySelector('#status')?.dataset.state !== 'pending', null, { polling: 50 });
    return ms;
  };
  const keyAt = (i) => page.evaluate((i) => window.app.worldToScreen(window.app.getDocument().curves[0].keys[i].p).map(Math.round), i);
  const selection = () => page.evaluate(() => { const s = window.app.getSelection(); return { curveId: s?.curveId ?? null, keys: s?.keys?.length ?? 0 }; });
  return Object.assign(side, {
    name, page, timed, keyAt, selection,
    async load(type) {
      await page.evaluate((doc) => window.app.loadDocument(doc), bigCurve(type));
      // Select the curve by a click on its stroke (between two keys of the outer turn).
      const [a, b] = [await keyAt(KEYS - 2), await keyAt(KEYS - 1)];
      await timed(() => page.mouse.click(Math.round((a[0] + b[0]) / 2), Math.round((a[1] + b[1]) / 2)));
      const s = await selection();
      if (s.curveId !== 'big') throw new Error(`${name}: a click on the curve did not select it`);
    },
    async drag(index, frames) {
      const at = await keyAt(index), times = [], cpu = [];
      await timed(() => page.mouse.move(at[0], at[1]));
      await timed(() => page.mouse.down());
      for (let f = 1; f <= frames; f++) {
        times.push(await timed(() => page.mouse.move(at[0] + Math.round(40 * Math.sin(f / 6)), at[1] + Math.round(f * 0.7))));
        cpu.push(side.lastCpu);
      }
      const drop = await timed(() => page.mouse.up());
      return { times, cpu, drop };
    },
  });
}

async function measure(sides, type) {
  const out = {};
  for (const s of sides) await s.load(type);
  // Every side in turn, the order swapped each round, so that neither always runs just after the other.
  let round = 0;
  const each = async (fn) => {
    for (const s of sides) (out[s.name] ??= {});
    for (const s of round++ % 2 ? [...sides].reverse() : sides) await fn(s, out[s.name]);
  };
  const push = (o, k, v) => (o[k] ??= []).push(...[v].flat());
  for (let r = 0; r < REPS; r++) {
    await each(async (s, o) => {
      // From the curve with no keys selected: Ctrl+A, then Escape back.
      push(o, 'selectAll', await s.timed(() => s.page.keyboard.press('Control+a')));
      push(o, 'selectAllCpu', s.lastCpu);
      const sel = await s.selection();
      if (sel.keys !== KEYS) throw new Error(`${s.name}: Ctrl+A selected ${sel.keys} keys`);
      await s.timed(() => s.page.keyboard.press('Escape'));
    });
  }
  await each(async (s) => { await s.timed(() => s.page.keyboard.press('Control+a')); });
  for (let r = 0; r < REPS; r++) {
    await each(async (s, o) => {
      push(o, 'nudge', await s.timed(() => s.page.keyboard.press(r % 2 ? 'ArrowLeft' : 'ArrowRight')));
      push(o, 'nudgeCpu', s.lastCpu);
    });
  }
  for (let r = 0; r < DRAG_REPS; r++) {
    await each(async (s, o) => {
      const { times, cpu, drop } = await s.drag(KEYS / 2, DRAG_FRAMES);
      push(o, 'dragAll', times); push(o, 'dragAllCpu', cpu); push(o, 'dragAllFirst', times[0]); push(o, 'dropAll', drop);
    });
  }
  for (let r = 0; r < DRAG_REPS; r++) {
    await each(async (s, o) => {
      await s.timed(() => s.page.keyboard.press('Escape'));
      const at = await s.keyAt(KEYS / 2 + 7);
      await s.timed(() => s.page.mouse.click(at[0], at[1]));
      const { times, cpu, drop } = await s.drag(KEYS / 2 + 7, DRAG_FRAMES);
      push(o, 'dragOne', times); push(o, 'dragOneCpu', cpu); push(o, 'dragOneFirst', times[0]); push(o, 'dropOne', drop);
    });
  }
  return out;
}

function baselineTree(rev) {
  if (!rev || rev === 'none') return null;
  try {
    const dir = mkdtempSync(join(tmpdir(), 'spline-bench-'));
    execSync(`git archive ${rev} | tar -x -C ${dir}`, { cwd: ROOT, stdio: ['ignore', 'ignore', 'pipe'] });
    const sha = execSync(`git rev-parse --short ${rev}`, { cwd: ROOT, encoding: 'utf8' }).trim();
    return { dir, sha };
  } catch (err) {
    console.error(`No baseline (${rev}): ${err.message.split('\n')[0]}`);
    return null;
  }
}

function serve(root) {
  const server = createServer(root);
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` })));
}

async function main() {
  const started = Date.now(), load0 = loadavg()[0];
  const { server, url } = await startServer(0);
  const base = baselineTree(BASELINE);
  const baseServer = base ? await serve(base.dir) : null;
  const browser = await launchBrowser();
  const sides = [await openSide(browser, 'ours', url)];
  if (baseServer) sides.push(await openSide(browser, 'base', baseServer.url));
  const rows = [];
  for (const type of TYPES) {
    const r = await measure(sides, type);
    rows.push({ type, r });
    console.error(type, 'done', ((Date.now() - started) / 1000).toFixed(0), 's');
  }
  await browser.close();
  server.close(); baseServer?.server.close();
  if (base) rmSync(base.dir, { recursive: true, force: true });
  const f = (x) => (x === undefined ? '-' : x >= 100 ? x.toFixed(0) : x.toFixed(1));
  console.log(`Editor benchmark: one curve of ${KEYS.toLocaleString('en')} keys, headless Chromium (software rendering), 1280 x 800, dpr 1.`);
  console.log('ms from the input event to the painted frame (a 1-pixel read-back of every stage canvas after the frame\'s drawing).');
  console.log(`Repetitions: ${REPS} (Ctrl+A, nudge), ${DRAG_REPS} drags x ${DRAG_FRAMES} frames. Baseline: ${base ? `the app at ${base.sha}, same input, interleaved` : 'none'}.`);
  console.log(`Load average (1 min): ${load0.toFixed(1)} at the start, ${loadavg()[0].toFixed(1)} at the end; ${((Date.now() - started) / 1000).toFixed(0)} s.\n`);
  console.log('CPU: the page\'s main-thread CPU time over the same span, median (less two idle frames); what the work costs, whatever else the machine runs.\n');
  console.log('| curve | work | this code median | this code p95 | baseline median | baseline p95 | speed-up (median) | CPU, this code | CPU, baseline | target | met? |');
  console.log('|---|---|---|---|---|---|---|---|---|---|---|');
  for (const { type, r } of rows) {
    for (const work of ['selectAll', 'nudge', 'dragAll', 'dragOne']) {
      const o = r.ours[work], b = r.base?.[work];
      const [stat, limit] = TARGETS[work], v = stat === 'p95' ? pct(o, 0.95) : median(o);
      const cpu = (x) => (x ? f(median(x[`${work}Cpu`])) : '-');
      console.log(`| ${type} | ${LABELS[work]} | ${f(median(o))} | ${f(pct(o, 0.95))} | ${b ? f(median(b)) : '-'} | ${b ? f(pct(b, 0.95)) : '-'} | ${b ? `${(median(b) / median(o)).toFixed(1)}x` : '-'} | ${cpu(r.ours)} | ${cpu(r.base)} | ${stat} < ${limit} | ${v < limit ? 'yes' : '**no**'} |`);
    }
    const extra = (k) => `${f(median(r.ours[k]))}${r.base ? ` (baseline ${f(median(r.base[k]))})` : ''}`;
    console.log(`| ${type} | first frame of the drags, drop (all keys; one key) | ${extra('dragAllFirst')}, ${extra('dropAll')}; ${extra('dragOneFirst')}, ${extra('dropOne')} | | | | | | | info | |`);
  }
}

main().catch((err) => { console.error(err); process.exit(1); });
