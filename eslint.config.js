// ESLint (flat config): a small set of rules that catch real mistakes (an undefined name, an
// unused import or variable, dead code after a return, a duplicate key, x = x, a loose ==), not
// style. `npm run lint`; `npm test` runs it before the unit tests. Globals are declared by where
// the code runs: src/ in the browser (and the unit tests import it into node, so src/ uses only
// what both have, plus browser APIs behind feature checks); scripts/, tests/, bench/ and
// examples/ in node; bench/*-page.js are loaded into a page. The browser tests (tests/e2e/) and
// the benchmarks that drive a page (bench/*.bench.js) are node, but the functions they hand to
// page.evaluate() run in the page, so both sets are declared there.
import globals from 'globals';

const rules = {
  'no-undef': 'error',
  // After-used: an unused parameter before a used one is a signature (an event handler's (e, i)).
  // A leading _ marks a name kept on purpose; a rest sibling drops a key from a copy.
  'no-unused-vars': ['error', {
    args: 'after-used', argsIgnorePattern: '^_', varsIgnorePattern: '^_',
    caughtErrors: 'all', caughtErrorsIgnorePattern: '^_', ignoreRestSiblings: true,
  }],
  'no-unreachable': 'error',
  'no-dupe-keys': 'error',
  'no-self-assign': 'error',
  // The code compares with === everywhere but `x == null` (null or undefined), which it keeps.
  eqeqeq: ['error', 'always', { null: 'ignore' }],
};

export default [
  { ignores: ['node_modules/', 'dist/', 'test-results/', 'reports/', '.stryker-tmp/'] },
  {
    files: ['**/*.js'],
    languageOptions: { ecmaVersion: 'latest', sourceType: 'module' },
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules,
  },
  // Globals merge across matching entries, so each file gets exactly one of these three.
  { files: ['src/**/*.js', 'bench/*-page.js'], languageOptions: { globals: globals.browser } },
  {
    files: ['scripts/**/*.js', 'tests/**/*.js', 'bench/**/*.js', 'examples/**/*.js', '*.js'],
    ignores: ['bench/*-page.js', 'bench/*.bench.js', 'tests/e2e/**'],
    languageOptions: { globals: globals.node },
  },
  { files: ['tests/e2e/**/*.js', 'bench/*.bench.js'], languageOptions: { globals: { ...globals.node, ...globals.browser } } },
];
