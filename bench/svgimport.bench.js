// SVG import benchmark (node bench/svgimport.bench.js): 1 MB SVG files imported in headless
// Chromium, timed in the page. Issue 9 asks for a 1 MB SVG imported in under 1 s; issue 10 for
// 10,000 paths without freezing the page.
//   files: "icons" (the twemoji and mdi files of tests/fixtures/svg, each in a <g transform>,
//          repeated to 1 MB: curves, arcs, groups, many colours) and "10k paths" (10,000 small
//          filled paths, the issue 10 case, padded with a <style> sheet and classes to 1 MB).
//   ours:  importSvg (src/editor/svgimport.js): DOMParser, the cascade, the walk, the plan and the
//          appendCurves command, in 16 ms slices (wall time, event loop free in between), and the
//          longest single task (long-task observer) during it.
//   baseline: the importer this replaced (src/editor/svgimport.js at commit 661ad38, taken from git),
//          parse and convert to curves as it did, then the same appendCurves (one synchronous
//          task), same files. It reads less (no <style>, <use>, viewports or colour forms).
//   DOMParser alone: the one step that cannot be sliced. "Longest step of ours": the longest piece
//   of the import that runs without a break (DOMParser, or one generator step of the walk or the
//   plan); "any long task meanwhile": the Long Tasks API's longest task during importSvg, which
//   also counts the page's own frames and garbage collection.
//   app:   the whole import through the app (files.js importText: ours plus editor.apply and
//          every panel redrawing), for the record: the panels are not the importer's.
import { execSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import { startServer } from '../scripts/serve.js';
import { launchBrowser } from '../tests/e2e/harness.js';

const RUNS = Number(process.env.BENCH_REPS) || 5;
const ROOT = new URL('../', import.meta.url).pathname;
const MB = 1024 * 1024;

function iconsFile() {
  const dir = `${ROOT}tests/fixtures/svg/`;
  const bodies = ['twemoji', 'mdi'].flatMap((d) => readdirSync(dir + d).filter((f) => f.endsWith('.svg')).map((f) => readFileSync(`${dir}${d}/${f}`, 'utf8')))
    .map((t) => t.replace(/^[\s\S]*?<svg[^>]*>/, '').replace(/<\/svg>\s*$/, ''));
  const parts = [];
  let size = 0, i = 0;
  while (size < MB) {
    const b = bodies[i % bodies.length];
    const part = `<g transform="translate(${(i % 40) * 40} ${Math.floor(i / 40) * 40})">${b}</g>\n`;
    parts.push(part); size += part.length; i++;
  }
  return { name: 'icons', text: `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1600 ${Math.ceil(i / 40) * 40}">\n${parts.join('')}</svg>` };
}

function pathsFile() {
  const rules = Array.from({ length: 50 }, (_, k) => `.c${k} { fill: hsl(${k * 7}, 70%, 50%); stroke: rgb(${k} 0 0 / 50%) }`).join('\n');
  const paths = Array.from({ length: 10_000 }, (_, i) => `<path class="c${i % 50}" id="p${i}" d="M${(i % 100) * 10} ${Math.floor(i / 100) * 10}c2 -3 6 -3 8 0s-2 8 -4 8s-6 -3 -4 -8z" stroke-width="0.5"/>`);
  let text = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000"><style>${rules}</style>\n${paths.join('\n')}\n</svg>`;
  text = text.replace('</svg>', `<!-- ${'x'.repeat(Math.max(0, MB - text.length - 20))} -->\n</svg>`);
  return { name: '10k paths', text };
}

function baselineSource() {
  try { return execSync('git show 661ad38:src/editor/svgimport.js', { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }); } catch { return null; }
}

async function main() {
  const { server, url } = await startServer(0);
  const browser = await launchBrowser();
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(url);
  await page.waitForFunction(() => window.app?.ready === true);
  const baseline = baselineSource();
  const rows = [];
  for (const file of [iconsFile(), pathsFile()]) {
    const r = await page.evaluate(async ({ text, baseline, RUNS }) => {
      const { importSvg } = await import('/src/editor/svgimport.js');
      const S = await import('/src/splines/index.js');
      const { appendCurves } = await import('/src/doc/commands.js');
      const old = baseline ? await import(URL.createObjectURL(new Blob([baseline], { type: 'text/javascript' }))) : null;
      const ed = window.app.editor;
      const empty = () => ({ format: 'spline-studio', version: 2, curves: [] });
      let longest = 0;
      const obs = typeof PerformanceObserver === 'function' && PerformanceObserver.supportedEntryTypes?.includes('longtask')
        ? new PerformanceObserver((l) => { for (const e of l.getEntries()) longest = Math.max(longest, e.duration); }) : null;
      const ours = [], base = [], longs = [], parse = [];
      let made = null;
      for (let k = 0; k < RUNS + 1; k++) {
        ed.load(empty(), 'bench');
        longest = 0; obs?.observe({ entryTypes: ['longtask'] });
        const t0 = performance.now();
        made = await importSvg(text, ed.doc, { mode: 'groups', name: 'bench.svg' });
        const t1 = performance.now();
        await new Promise((r) => setTimeout(r, 50));
        obs?.disconnect();
        if (k) { ours.push(t1 - t0); longs.push(longest); }
        const p0 = performance.now();
        new DOMParser().parseFromString(text, 'image/svg+xml');
        if (k) parse.push(performance.now() - p0);
        if (old) {
          const b0 = performance.now();
          const { paths } = old.svgToPathData(text);
          const curves = [];
          for (const { d, matrix, style } of paths) for (const c of S.parsePathData(d).curves) curves.push(old.transformCurve({ ...c, style }, matrix));
          appendCurves(ed.doc, curves);
          const b1 = performance.now();
          if (k) base.push(b1 - b0);
        }
      }
      // The longest uninterrupted step of ours: the DOMParser call, then each slice's generator
      // steps (a slice runs steps until 16 ms pass, so a step is the most it can overrun).
      const R = await import('/src/editor/svg/read.js');
      const W = await import('/src/editor/svg/walk.js');
      const P = await import('/src/editor/svg/build.js');
      const stepMax = (gen) => { let worst = 0, st; do { const t = performance.now(); st = gen.next(); worst = Math.max(worst, performance.now() - t); } while (!st.done); return [st.value, worst]; };
      const q0 = performance.now();
      const dom = R.parseXml(text);
      const parseStep = performance.now() - q0;
      const [walked, walkStep] = stepMax(W.walkSvg(dom, R.styleSheetOf(dom)));
      const [, planStep] = stepMax(P.planImport(walked.root, {}));
      const step = Math.max(parseStep, walkStep, planStep);
      // The whole app path once: importText as a file import does it (then the panels redraw).
      ed.load(empty(), 'bench');
      const a0 = performance.now();
      const applied = ed.apply(made.doc, 'bench');
      await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      const a1 = performance.now();
      const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
      return { ours: median(ours), longest: median(longs), step, parse: median(parse), base: base.length ? median(base) : null, apply: a1 - a0, applied, curves: made.doc.curves.length, nodes: made.nodeIds.length, chars: text.length };
    }, { text: file.text, baseline, RUNS });
    rows.push({ name: file.name, ...r });
  }
  await browser.close();
  server.close();
  const f = (v) => (v == null ? 'n/a' : `${v.toFixed(0)} ms`);
  console.log(`SVG import, median of ${RUNS} runs (headless Chromium; load on this machine varies)\n`);
  console.log('| file | size | curves, nodes | ours: importSvg | longest step of ours | any long task meanwhile | DOMParser alone | baseline (old importer + appendCurves, one task) | ours / baseline | editor.apply + panels (not the importer) |');
  console.log('|---|---|---|---|---|---|---|---|---|---|');
  for (const r of rows) {
    console.log(`| ${r.name} | ${(r.chars / MB).toFixed(2)} MB | ${r.curves.toLocaleString('en-US')}, ${r.nodes.toLocaleString('en-US')} | ${f(r.ours)} | ${f(r.step)} | ${f(r.longest)} | ${f(r.parse)} | ${f(r.base)} | ${r.base ? (r.ours / r.base).toFixed(2) : 'n/a'} | ${f(r.apply)}${r.applied ? '' : ' (refused)'} |`);
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
