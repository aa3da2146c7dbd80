// `npm test`: installs dev dependencies if missing, lints (ESLint, `npm run lint`), checks the
// public surfaces' JSDoc types (TypeScript, `npm run types`), then runs every unit test and every
// browser test, and ends with the ten slowest test files. Unit test files run several at once
// (each is a node process on one core); browser test files run one at a time (each drives its own
// Chromium, and two cores do not run two of them well). Flags: --unit or --e2e to run one half only;
// --slowest=N to list N files instead of ten; test file paths to run only those files (no checks
// then); --no-checks to skip the lint and type steps.
import { readdirSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { availableParallelism } from 'node:os';
import { spawnSync } from 'node:child_process';
import { run } from 'node:test';
import { spec } from 'node:test/reporters';
import { fileURLToPath } from 'node:url';
import { ensureDeps } from './ensure-deps.js';

const root = fileURLToPath(new URL('..', import.meta.url));
const args = process.argv.slice(2);
const flag = (name) => args.find((a) => a === name || a.startsWith(`${name}=`));
const slowest = Number(flag('--slowest')?.split('=')[1] ?? 10);
const given = args.filter((a) => !a.startsWith('--')).map((a) => resolve(a));
const want = flag('--unit') ? ['unit'] : flag('--e2e') ? ['e2e'] : ['unit', 'e2e'];
process.chdir(root); // the test files run from the checkout, wherever this was started

function testFiles(dir) {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...testFiles(path));
    else if (name.endsWith('.test.js')) out.push(path);
  }
  return out;
}

const PHASES = {
  unit: { title: 'unit tests', dir: join(root, 'tests', 'unit'), concurrency: Math.max(2, availableParallelism()) },
  e2e: { title: 'browser tests', dir: join(root, 'tests', 'e2e'), concurrency: 1 },
};
const inPhase = (part) => (given.length
  ? given.filter((f) => f.startsWith(PHASES[part].dir + '/'))
  : testFiles(PHASES[part].dir));
let parts = given.length ? ['unit', 'e2e'].filter((p) => inPhase(p).length) : want;
const stray = given.filter((f) => !parts.some((p) => f.startsWith(PHASES[p].dir + '/')));
if (stray.length) { console.error(`Not a test file under tests/unit or tests/e2e: ${stray.join(', ')}`); process.exit(1); }

// The static checks: quick (seconds), and a failure there is cheaper to read before the tests.
// Each is its npm script's command, run with this node.
const CHECKS = [
  { title: 'lint', args: ['node_modules/eslint/bin/eslint.js', '--cache', '--cache-location', 'node_modules/.cache/eslint/', '.'] },
  { title: 'types', args: ['node_modules/typescript/bin/tsc', '-p', 'jsconfig.json'] },
];
const checks = given.length || flag('--no-checks') || !parts.includes('unit') ? [] : CHECKS;

let missingBrowser = null;
if (checks.length || parts.includes('e2e')) ensureDeps();
if (parts.includes('e2e')) {
  // Say once, up front, how to get a browser, instead of failing every browser test file.
  const { findChromium } = await import('../tests/e2e/harness.js');
  try { findChromium(); } catch (err) { missingBrowser = err.message; parts = parts.filter((p) => p !== 'e2e'); }
}
if (missingBrowser) console.error(`\nBrowser tests cannot run: ${missingBrowser}\nRunning the unit tests only; npm test fails until a browser is installed.\n`);

/** Run one phase's files through node's test runner, reported as `node --test` would (spec). */
async function runPhase({ title, concurrency }, files, durations, failures) {
  console.log(`\n${title}: ${files.length} files, ${concurrency} at a time\n`);
  const t0 = performance.now();
  let failed = 0;
  const stream = run({ files, concurrency });
  // A file's own completion event is named by its path (its duration: from start to exit).
  stream.on('test:complete', (d) => { if (d.nesting === 0 && d.file && d.name === d.file) durations.push({ file: d.file, ms: d.details.duration_ms }); });
  stream.on('test:fail', (d) => {
    if (d.todo || d.skip) return;
    failed++;
    failures.push(d.file && d.name !== d.file ? `${relative(root, d.file)}: ${d.name}` : relative(root, d.file ?? d.name));
  });
  const out = stream.compose(new spec());
  out.pipe(process.stdout, { end: false });
  await new Promise((ok, fail) => { out.on('end', ok); out.on('error', fail); });
  return { failed, ms: performance.now() - t0 };
}

const durations = [], summary = [], failures = [];
for (const { title, args: cmd } of checks) {
  console.log(`\n${title}: node ${cmd.join(' ')}`);
  const t0 = performance.now();
  const { status } = spawnSync(process.execPath, cmd, { cwd: root, stdio: 'inherit' });
  const ms = performance.now() - t0;
  console.log(`${title}: ${status === 0 ? 'passed' : 'FAILED'} in ${(ms / 1000).toFixed(1)} s`);
  summary.push(`${title}: ${(ms / 1000).toFixed(1)} s${status === 0 ? '' : ', failed'}`);
  if (status !== 0) { failures.push(title); process.exitCode = 1; }
}
for (const part of parts) {
  const { failed, ms } = await runPhase(PHASES[part], inPhase(part), durations, failures);
  summary.push(`${PHASES[part].title}: ${(ms / 1000).toFixed(1)} s${failed ? `, ${failed} failed` : ''}`);
  if (failed) process.exitCode = 1;
}
const s = (ms) => `${(ms / 1000).toFixed(1).padStart(7)} s`;
if (slowest > 0 && durations.length) {
  console.log(`\nThe slowest test files (${Math.min(slowest, durations.length)} of ${durations.length}):`);
  for (const { file, ms } of durations.sort((a, b) => b.ms - a.ms).slice(0, slowest)) console.log(`${s(ms)}  ${relative(root, file)}`);
}
// Said again at the very end: a unit test that failed is otherwise 15 minutes of output above.
if (failures.length) console.log(`\nFailed:\n${failures.map((f) => `  ${f}`).join('\n')}`);
console.log(`\n${summary.join('; ')}`);
if (missingBrowser) process.exitCode = 1;
