// `npm test`: installs dev dependencies if missing, then runs every unit test and every browser
// test in one `node --test` run. Flags: --unit or --e2e to run one half only.
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { ensureDeps } from './ensure-deps.js';

const root = fileURLToPath(new URL('..', import.meta.url));
const args = process.argv.slice(2);
const want = args.includes('--unit') ? ['unit'] : args.includes('--e2e') ? ['e2e'] : ['unit', 'e2e'];

function testFiles(dir) {
  const out = [];
  for (const name of readdirSync(dir).sort()) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...testFiles(path));
    else if (name.endsWith('.test.js')) out.push(path);
  }
  return out;
}

let parts = want, missingBrowser = null;
if (want.includes('e2e')) {
  ensureDeps();
  // Say once, up front, how to get a browser, instead of failing every browser test file.
  const { findChromium } = await import('../tests/e2e/harness.js');
  try { findChromium(); } catch (err) { missingBrowser = err.message; parts = want.filter((p) => p !== 'e2e'); }
}
if (missingBrowser) console.error(`\nBrowser tests cannot run: ${missingBrowser}\nRunning the unit tests only; npm test fails until a browser is installed.\n`);
const files = parts.flatMap((part) => testFiles(join(root, 'tests', part)));
// Browser tests each start Chromium; two cores do not run more than one well at a time.
const result = spawnSync(process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=spec', ...files], {
  cwd: root, stdio: 'inherit',
});
process.exit(missingBrowser ? 1 : result.status ?? 1);
