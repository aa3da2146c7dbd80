// Installs the dev dependencies (test and benchmark tools) if they are missing, so that
// `npm test` and `npm run bench` work on a fresh clone. The app itself needs none of them.
import { existsSync, readFileSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));

export function ensureDeps() {
  const missing = Object.keys(pkg.devDependencies ?? {})
    .filter((name) => !existsSync(new URL(`../node_modules/${name}/package.json`, import.meta.url)));
  if (missing.length === 0) return;
  console.log(`Installing dev dependencies (missing: ${missing.join(', ')}) ...`);
  const cmd = existsSync(new URL('../package-lock.json', import.meta.url))
    ? 'npm ci --no-audit --no-fund' : 'npm install --no-audit --no-fund';
  execSync(cmd, { cwd: root, stdio: 'inherit' });
}

if (import.meta.url === `file://${process.argv[1]}`) ensureDeps();
