// StrykerJS for `npm run mutate` (scripts/mutate.js sets what to mutate and which tests run).
// The command runner runs node's own test runner on the unit tests that reach each mutated module;
// coverage analysis is off (the command runner cannot report coverage), so every mutant runs them all.
const modules = (process.env.MUTATE_MODULES ?? "src/anim/clock.js").split(",");
const report = process.env.MUTATE_REPORT ?? 'reports/mutation/stryker';

/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  mutate: modules,
  testRunner: 'command',
  // scripts/mutant-tests.js runs the tests that reach the active mutant's module (MUTATE_TESTS_BY_MODULE).
  commandRunner: { command: 'node scripts/mutant-tests.js' },
  coverageAnalysis: 'off',
  reporters: ['clear-text', 'progress', 'json', 'html'],
  jsonReporter: { fileName: `${report}.json` },
  htmlReporter: { fileName: `${report}.html` },
  clearTextReporter: { allowColor: false, logTests: false, reportMutants: false },
  // The sandbox needs the sources, the unit tests and what they read (docs/schema.json, fixtures);
  // node_modules is linked, not copied.
  ignorePatterns: ['/tests/e2e', '/reports', '/test-results', '/.stryker-tmp', '/tmp'],
  tempDirName: '.stryker-tmp',
  // A loaded machine: a mutant that makes a test loop forever is cut off, not waited for.
  timeoutMS: 10000,
  timeoutFactor: 2,
  disableTypeChecks: false,
  thresholds: { high: 90, low: 85, break: null },
};
