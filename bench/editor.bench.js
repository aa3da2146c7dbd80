// Editor benchmark (npm run bench:editor): one curve of 10,000 keys in headless Chromium; drag a
// key with the mouse for 120 frames and report the work per frame (input handling + drawing,
// measured in the page), median and 95th percentile, plus the time to load the document and to
// fit the view. The baseline is this same editor with drag caching switched off, so every frame
// redraws the whole scene: the ratio is what the local redraw buys.
// Then the operations of issue 7 item 6 on the same curves, each timed in the page from the call to
// the end of the redraw it causes (panels update on the same call): Ctrl+A, an arrow nudge of all
// 10,000 selected keys, a mouse drag of all 10,000 selected keys (frame p95), and conversions.
import { setTimeout as sleep } from 'node:timers/promises';
import { startServer } from '../scripts/serve.js';
import { launchBrowser } from '../tests/e2e/harness.js';

const KEYS = 10_000, FRAMES = 120, RUNS = 3;
// `node bench/editor.bench.js ops` runs only the operations table (issue 7 item 6).
const ONLY_OPS = process.argv.includes('ops');
const ALL_FRAMES = 40; // frames of the drag of all 10,000 keys (each redraws every segment)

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

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const pct = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)]; };

async function run(page, type, cache, all = false, frames = FRAMES) {
  const text = JSON.stringify(bigCurve(type));
  const load = await page.evaluate((json) => {
    const app = window.app;
    app.view.options.cacheDrags = true;
    const t0 = performance.now();
    app.editor.load(json, 'bench');
    const t1 = performance.now();
    app.editor.fitAll();
    app.view.renderNow();
    const t2 = performance.now();
    return { load: t1 - t0, fit: t2 - t1 };
  }, text);
  const index = KEYS / 2;
  // Select the curve and the key with the mouse, as a person would.
  const at = await page.evaluate((i) => window.app.worldToScreen(window.app.getDocument().curves[0].keys[i].p), index);
  await page.evaluate(([i, all]) => window.app.editor.select('big', all ? [...Array(window.app.editor.doc.curves[0].keys.length).keys()] : [i]), [index, all]);
  await page.evaluate((c) => { window.app.view.options.cacheDrags = c; window.app.view.stats.frameTimes = []; window.app.view.stats.record = true; }, cache);
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  for (let f = 0; f < frames; f++) {
    await page.mouse.move(at[0] + 40 * Math.sin(f / 10), at[1] + f * 0.5);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  await page.mouse.up();
  const times = await page.evaluate(() => { const s = window.app.view.stats; s.record = false; return s.frameTimes.splice(0); });
  const moved = await page.evaluate((i) => window.app.getDocument().curves[0].keys[i].p, index);
  return { ...load, times, moved };
}

/** Ctrl+A, a nudge of every key, conversions and a key insertion on a 10,000-key curve: ms from call to redrawn. */
async function operations(page, type) {
  await page.evaluate((json) => { window.app.editor.load(json, 'bench'); window.app.editor.fitAll(); window.app.view.renderNow(); }, JSON.stringify(bigCurve(type)));
  return page.evaluate(async (type) => {
    const { editor, view } = window.app;
    const { convertCurve, insertKeyAt } = await import('/src/doc/commands.js');
    const time = (fn) => { const t0 = performance.now(); fn(); view.renderNow(); return performance.now() - t0; };
    const out = {};
    editor.select('big', []);
    out.selectAll = time(() => editor.run('selectAll'));
    out.selected = editor.selection.keys.length;
    const nudges = [];
    for (let r = 0; r < 5; r++) nudges.push(time(() => editor.run('nudge', 1, 0)));
    out.nudge = nudges.sort((a, b) => a - b)[2];
    out.convert = {};
    out.convertFirst = {};
    const text = JSON.stringify(editor.doc);
    for (const to of ['bezier', 'hermite', 'bspline']) {
      if (to === type) continue;
      // Three times, each on the document loaded afresh (new keys: no memory of an earlier
      // conversion); the median is reported, the first (code not yet optimised) apart.
      const runs = [];
      for (let r = 0; r < 3; r++) {
        editor.load(text, 'bench');
        runs.push(time(() => editor.apply(convertCurve(editor.doc, 'big', to).doc, 'bench convert')));
      }
      out.convertFirst[to] = runs[0];
      out.convert[to] = runs.slice().sort((a, b) => a - b)[1];
      editor.load(text, 'bench');
    }
    // A key inserted mid-curve (B-spline and Catmull-Rom: the closest fit and its measured change).
    const inserts = [];
    for (let r = 0; r < 3; r++) {
      editor.load(text, 'bench');
      inserts.push(time(() => editor.apply(insertKeyAt(editor.doc, 'big', 0.5 + 0.37 / editor.doc.curves[0].keys.length).doc, 'bench insert')));
    }
    out.insert = inserts.sort((a, b) => a - b)[1];
    editor.load(text, 'bench');
    return out;
  }, type);
}

async function main() {
  const { server, url } = await startServer(0);
  const browser = await launchBrowser();
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(url);
  await page.waitForFunction(() => window.app?.ready === true);
  const rows = [];
  for (const type of ONLY_OPS ? [] : ['bezier', 'catmull-rom', 'bspline']) {
    const ours = [], base = [];
    for (let r = 0; r < RUNS; r++) {
      ours.push(await run(page, type, true));
      base.push(await run(page, type, false));
      await sleep(50);
    }
    const all = (rs) => rs.flatMap((x) => x.times.slice(1)); // the first frame builds the cache: reported apart
    const first = median(ours.map((x) => x.times[0]));
    rows.push({
      type, frames: all(ours).length,
      med: median(all(ours)), p95: pct(all(ours), 0.95), first,
      bmed: median(all(base)), bp95: pct(all(base), 0.95),
      load: median(ours.map((x) => x.load)), fit: median(ours.map((x) => x.fit)),
    });
  }
  const ops = [];
  for (const type of ['bezier', 'catmull-rom', 'bspline']) {
    const drag = await run(page, type, true, true, ALL_FRAMES);
    ops.push({ type, ...(await operations(page, type)), drag: drag.times.slice(1), dragFirst: drag.times[0] });
    console.error(type, JSON.stringify(ops.at(-1), (k, v) => (k === 'drag' ? undefined : v)));
  }
  await browser.close();
  server.close();
  const f = (x) => x.toFixed(2).padStart(7);
  if (rows.length) {
    console.log(`Editor drag benchmark: one curve of ${KEYS} keys, ${FRAMES} mouse-move frames x ${RUNS} runs, headless Chromium (software rendering).`);
    console.log('Frame work = input handling + drawing, in ms. Baseline = the same editor redrawing the whole scene every frame.\n');
    console.log('| curve | frame median | frame p95 | first frame (builds cache) | baseline median | baseline p95 | speed-up (p95) | load doc | fit view | target p95 < 8 ms |');
    console.log('|---|---|---|---|---|---|---|---|---|---|');
    for (const r of rows) {
      console.log(`| ${r.type} | ${f(r.med)} | ${f(r.p95)} | ${f(r.first)} | ${f(r.bmed)} | ${f(r.bp95)} | ${(r.bp95 / r.p95).toFixed(1)}x | ${f(r.load)} | ${f(r.fit)} | ${r.p95 < 8 ? 'met' : 'MISSED'} |`);
    }
  }
  const ok = (x, limit) => `${f(x)} ${x < limit ? 'met' : 'MISSED'}`;
  console.log(`\nOperations on a ${KEYS}-key curve (issue 7 item 6), ms from the call to the end of its redraw. Targets: Ctrl+A and nudge < 50, drag p95 < 16, convert < 1000.\n`);
  console.log('Conversions: median of three, each on the document loaded afresh; in brackets the first of the three.\n');
  console.log('| curve | Ctrl+A | nudge all keys | drag all keys median | drag all keys p95 | first drag frame | convert to Bezier | to Hermite | to B-spline | insert a key |');
  console.log('|---|---|---|---|---|---|---|---|---|---|');
  for (const r of ops) {
    const c = (to) => (to in r.convert ? `${ok(r.convert[to], 1000)} (${r.convertFirst[to].toFixed(0)})` : '-');
    console.log(`| ${r.type} | ${ok(r.selectAll, 50)} | ${ok(r.nudge, 50)} | ${f(median(r.drag))} | ${ok(pct(r.drag, 0.95), 16)} | ${f(r.dragFirst)} | ${c('bezier')} | ${c('hermite')} | ${c('bspline')} | ${f(r.insert)} |`);
  }
}

main().catch((err) => { console.error(err); process.exit(1); });
