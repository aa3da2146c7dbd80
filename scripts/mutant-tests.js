// The test command of `npm run mutate` (scripts/mutate.js), run by Stryker's command runner once
// per mutant: it runs `node --test` on the unit tests that reach the module the active mutant is
// in, not on every test of the folder, so a mutant of doc/history.js does not wait for the fuzz
// tests of the SVG reader. The mutant's module is found in the instrumented sources of the sandbox
// (each mutant's id is written in its module's code); the initial run, with no active mutant,
// runs every test of the run.
import { readFileSync } from 'node:fs';
import { spawn } from 'node:child_process';

const byModule = JSON.parse(process.env.MUTATE_TESTS_BY_MODULE ?? '{}');
const active = process.env.__STRYKER_ACTIVE_MUTANT__;

function moduleOf(id) {
  const mark = new RegExp(`stryMutAct_\\w+\\(["']${id}["']\\)`);
  for (const m of Object.keys(byModule)) if (mark.test(readFileSync(m, 'utf8'))) return m;
  return null;
}

const owner = active === undefined ? null : moduleOf(active);
const tests = owner ? byModule[owner] : [...new Set(Object.values(byModule).flat())].sort();
const child = spawn(process.execPath, ['--test', '--test-reporter=dot', '--test-concurrency=1', ...tests], { stdio: 'inherit' });
child.on('exit', (code, signal) => process.exit(code ?? (signal ? 1 : 0)));
