// Shared setup for browser tests: a system Chromium driven by playwright-core, the app served by
// scripts/serve.js on a free port, and a page that fails the test on any console or page error.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.js';

export const LAUNCH_ARGS = [
  '--no-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic',
];

/** CHROMIUM_PATH, else `chromium` on the PATH, else Playwright's own browser if installed. */
export function findChromium() {
  const env = process.env.CHROMIUM_PATH;
  if (env) {
    if (!existsSync(env)) throw new Error(`CHROMIUM_PATH is set to ${env}, but no file is there.`);
    return env;
  }
  for (const name of ['chromium', 'chromium-browser', 'google-chrome']) {
    try {
      const path = execSync(`command -v ${name}`, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
      if (path) return path;
    } catch { /* not on the PATH */ }
  }
  try {
    const own = chromium.executablePath();
    if (own && existsSync(own)) return own;
  } catch { /* no Playwright browser */ }
  throw new Error('No Chromium found for the browser tests. Install one with ' +
    '`sudo apt-get install -y chromium` (Debian/Ubuntu), or set CHROMIUM_PATH to a Chrome/Chromium binary.');
}

/** args: extra Chromium flags for this browser only (e.g. ['--js-flags=--expose-gc']). */
export async function launchBrowser({ args = [] } = {}) {
  return chromium.launch({ executablePath: findChromium(), args: [...LAUNCH_ARGS, ...args], headless: true });
}

/** Records the page's console errors and page errors into `page.errors` (a test asserts it empty). */
export function recordErrors(page) {
  page.errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') page.errors.push(`console: ${msg.text()}`); });
  page.on('pageerror', (err) => page.errors.push(`pageerror: ${err.message}`));
  return page;
}

/**
 * Start the server and a browser once per test file (`args`: extra Chromium flags). `open()` gives
 * a fresh page of the app (own context, so storage is empty) that records console and page errors
 * into `page.errors`; `openBare()` the same for a page that is not the app.
 */
export async function setup({ args = [] } = {}) {
  const { server, url } = await startServer(0);
  const browser = await launchBrowser({ args });
  const contexts = [];
  // init: a script (function or source) run in the page before any of its own (page.addInitScript).
  async function open(path = '', { viewport = { width: 1280, height: 800 }, deviceScaleFactor = 1, context, init } = {}) {
    const ctx = context ?? await browser.newContext({ viewport, deviceScaleFactor, acceptDownloads: true });
    if (!context) contexts.push(ctx);
    const page = await ctx.newPage();
    if (init) await page.addInitScript(init);
    recordErrors(page);
    await page.goto(url + path);
    // Generous: on a loaded machine the first boot may take a while (a hang still fails).
    await page.waitForFunction(() => window.app && window.app.ready === true, null, { timeout: 60000 });
    return page;
  }
  // A page of the server that is not the app (the bench page bench/anim.html: renderers and
  // exports without an editor), with its errors recorded as open() does; `scripts`: files added as
  // script tags once it has loaded. Nothing waits for an app to boot.
  async function openBare(path, { viewport = { width: 1280, height: 800 }, scripts = [] } = {}) {
    const ctx = await browser.newContext({ viewport });
    contexts.push(ctx);
    const page = recordErrors(await ctx.newPage());
    await page.goto(url + path);
    for (const file of scripts) await page.addScriptTag({ path: file });
    return page;
  }
  async function close() {
    for (const ctx of contexts) await ctx.close().catch(() => {});
    await browser.close();
    await new Promise((ok) => server.close(ok));
  }
  return { url, browser, open, openBare, close };
}
