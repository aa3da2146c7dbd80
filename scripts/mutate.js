// `npm run mutate`: mutation testing of the pure layers with StrykerJS (tests/MUTANTS.md has the
// scores and the survivors). Stryker's command runner runs `node --test` on the unit test files
// that import the mutated modules (directly or through other modules), inside tests/unit/<layer>
// of each module: a mutant of anim/pose.js runs pose.test.js and the few others that reach it, not
// the whole suite, so that a run fits a loaded 2-core machine. It is not part of `npm test`.
//
//   npm run mutate -- --folder doc              every module of one layer (splines | doc | anim)
//   npm run mutate -- --mutate src/anim/pose.js one module (or a comma list; --files is the same)
//   npm run mutate -- --folder anim --incremental   reuse the last run's results where nothing changed
//   options: --concurrency N (default 1), --tests a.test.js,b.test.js (instead of the reaching ones),
//            --reach (every test of the layer that reaches the module, not only its own tests),
//            --count (make the mutants and run the tests once, no mutant: how big a run would be),
//            --dry (print the plan and stop), --no-nice (run at normal priority; default nice 19).
// `npm run mutate` alone runs the three folders one after the other.
//
// Incremental results go to reports/mutation/<scope>.incremental.json, which git ignores: a
// machine-local cache, several MB, only valid for the exact test files it was made with. The
// command runner reports the whole test command as one test, so Stryker cannot see that a test
// changed (it would reuse a "Survived" that a new test now kills): this script keeps a hash of the
// test files next to the cache and passes --force when it differs.
import { readFileSync, readdirSync, statSync, existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { join, posix, relative } from 'node:path';
import { spawn } from 'node:child_process';
import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { importsOf } from './imports.js';

const root = fileURLToPath(new URL('..', import.meta.url));

// The modules each folder run mutates. anim: the runtime's pure modules and the player's
// clock-and-listener core (player.js, driven by a fake page in player-runtime.test.js); left out
// are the DOM-only modules (the <spline-player> element, its canvas targets and surfaces, the
// controls, the loaders), the GPU renderers (render/) and the encoders (export/), which the browser
// tests cover, and index.js (re-exports only).
export const FOLDERS = {
  splines: { dir: 'src/splines', exclude: ['src/splines/index.js'] },
  doc: { dir: 'src/doc', exclude: [] },
  anim: {
    dir: 'src/anim',
    only: ['clock.js', 'derivatives.js', 'frame.js', 'matrix.js', 'paint-order.js', 'player-fit.js', 'player.js', 'pose.js', 'shapes.js', 'tracks.js']
      .map((f) => `src/anim/${f}`),
  },
};

function jsFiles(dir) {
  const out = [];
  for (const name of readdirSync(join(root, dir)).sort()) {
    const path = posix.join(dir, name);
    if (statSync(join(root, path)).isDirectory()) out.push(...jsFiles(path));
    else if (name.endsWith('.js')) out.push(path);
  }
  return out;
}

export function folderModules(name) {
  const f = FOLDERS[name];
  if (!f) throw new Error(`unknown folder ${JSON.stringify(name)} (expected ${Object.keys(FOLDERS).join(', ')})`);
  if (f.only) return f.only;
  return jsFiles(f.dir).filter((p) => !p.includes('/', f.dir.length + 1) && !f.exclude.includes(p));
}

// Every file a module imports, transitively (relative imports only), as root-relative paths.
function reach(file, memo) {
  if (memo.has(file)) return memo.get(file);
  const out = new Set();
  memo.set(file, out);
  let text;
  try { text = readFileSync(join(root, file), 'utf8'); } catch { return out; }
  for (const spec of importsOf(text)) {
    if (!spec.startsWith('.')) continue;
    const target = posix.normalize(posix.join(posix.dirname(file), spec));
    out.add(target);
    for (const t of reach(target, memo)) out.add(t);
  }
  return out;
}

/**
 * The unit test files a module's mutants run: its own tests (tests/unit/<layer>/<name>.test.js and
 * <name>-*.test.js, as the test tree mirrors src/), else the tests of its layer that import it,
 * else those that reach it through other modules. With `reach`, every test of the layer that
 * reaches it: more mutants killed, at several times the cost (clock.js: 8 s a mutant instead of 1).
 */
export function testsFor(module, reach_ = false) {
  const memo = new Map(), layer = `tests/unit/${module.split('/')[1]}`;
  const all = jsFiles('tests/unit').filter((t) => t.endsWith('.test.js'));
  const inLayer = all.filter((t) => t.startsWith(`${layer}/`));
  // A module no test of its layer reaches (a splines module only the editor uses) is tested
  // from wherever its importers' tests are.
  let reaches = inLayer.filter((t) => reach(t, memo).has(module));
  const dir = reaches.length ? layer : 'tests/unit';
  const files = reaches.length ? inLayer : all;
  if (!reaches.length) reaches = all.filter((t) => reach(t, memo).has(module));
  if (reach_) return reaches;
  const name = posix.basename(module, '.js');
  const own = files.filter((t) => posix.dirname(t) === dir && dir === layer && (posix.basename(t) === `${name}.test.js` || posix.basename(t).startsWith(`${name}-`)));
  const direct = (t) => importsOf(readFileSync(join(root, t), 'utf8'))
    .some((spec) => spec.startsWith('.') && posix.normalize(posix.join(posix.dirname(t), spec)) === module);
  const importers = reaches.filter(direct);
  return own.length ? own : importers.length ? importers : reaches;
}

function parse(argv) {
  const o = { folders: [], mutate: [], tests: null, incremental: false, concurrency: 1, dry: false, nice: true, reach: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i], [flag, inline] = a.includes('=') ? a.split(/=(.*)/s) : [a, undefined];
    const value = () => inline ?? argv[++i];
    if (flag === '--folder') o.folders.push(...value().split(','));
    else if (flag === '--mutate' || flag === '--files') o.mutate.push(...value().split(','));
    else if (flag === '--tests') o.tests = value().split(',');
    else if (flag === '--incremental') o.incremental = true;
    else if (flag === '--concurrency') o.concurrency = Number(value());
    else if (flag === '--dry') o.dry = true;
    else if (flag === '--reach') o.reach = true;
    else if (flag === '--count') o.count = true;
    else if (flag === '--no-nice') o.nice = false;
    else throw new Error(`unknown option ${a} (see the header of scripts/mutate.js)`);
  }
  if (!(Number.isInteger(o.concurrency) && o.concurrency > 0)) throw new Error('--concurrency: expected a whole number above 0');
  return o;
}

function scopeName(o) {
  if (o.mutate.length) return o.mutate.map((m) => m.replace(/^src\//, '').replace(/\.js$/, '').replace(/\//g, '-')).join('+');
  return o.folders.join('+');
}

function run(o) {
  const modules = o.mutate.length
    ? o.mutate.map((m) => posix.normalize(relative(root, join(root, m)).split('\\').join('/')))
    : o.folders.flatMap(folderModules);
  for (const m of modules) if (!existsSync(join(root, m))) throw new Error(`no such module ${m}`);
  const byModule = Object.fromEntries(modules.map((m) => [m, o.tests ?? testsFor(m, o.reach)]));
  for (const [m, t] of Object.entries(byModule)) if (!t.length) throw new Error(`no unit test reaches ${m}: nothing could kill its mutants`);
  const tests = [...new Set(Object.values(byModule).flat())].sort();
  const scope = scopeName(o);
  const dir = join(root, 'reports', 'mutation');
  mkdirSync(dir, { recursive: true });
  console.log(`mutate ${scope}: ${modules.length} module(s), ${tests.length} test file(s); per module:`);
  for (const [m, t] of Object.entries(byModule)) console.log(`  ${m}: ${t.map((f) => f.replace(/^tests\/unit\//, '')).join(' ')}`);
  if (o.dry) return Promise.resolve(0);
  const args = ['stryker', 'run', 'stryker.config.mjs', '--concurrency', String(o.concurrency)];
  if (o.count) args.push('--dryRunOnly'); // instrument and run the tests once: the log says how many mutants
  if (o.incremental) {
    const incrementalFile = join(dir, `${scope}.incremental.json`);
    const hash = createHash('sha256');
    for (const t of tests) hash.update(t).update(readFileSync(join(root, t)));
    const digest = hash.digest('hex'), stamp = `${incrementalFile}.tests`;
    const same = existsSync(stamp) && readFileSync(stamp, 'utf8') === digest;
    args.push('--incremental', '--incrementalFile', relative(root, incrementalFile));
    if (!same) { args.push('--force'); console.log('  tests changed since the last incremental run (or none yet): every mutant runs'); }
    writeFileSync(stamp, digest);
  }
  const env = {
    ...process.env,
    MUTATE_MODULES: modules.join(','),
    MUTATE_TESTS_BY_MODULE: JSON.stringify(byModule),
    MUTATE_REPORT: relative(root, join(dir, scope)),
  };
  return new Promise((resolve) => {
    // nice 19 from the start, so that Stryker's workers and every node --test they start inherit it.
    const child = o.nice ? spawn('nice', ['-n', '19', 'npx', ...args], { cwd: root, env, stdio: 'inherit' })
      : spawn('npx', args, { cwd: root, env, stdio: 'inherit' });
    child.on('exit', (code) => resolve(code ?? 1));
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const o = parse(process.argv.slice(2));
  const runs = o.folders.length || o.mutate.length ? [o] : Object.keys(FOLDERS).map((f) => ({ ...o, folders: [f] }));
  let code = 0;
  for (const r of runs) code = (await run(r)) || code;
  process.exit(code);
}
