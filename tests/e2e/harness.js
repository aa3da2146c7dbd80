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

// Playwright's waits and actions give up after this long (its own default is 30 s): on a loaded
// machine a boot or a large import can take that long, and only a hang should fail a test.
export const WAIT_MS = 60_000;
const PLAIN_VIEWPORT = { width: 1280, height: 800 };

/**
 * Start the server and a browser once per test file (`args`: extra Chromium flags). `open()` gives
 * a fresh page of the app (own context, so storage is empty) that records console and page errors
 * into `page.errors`; `openBare()` the same for a page that is not the app.
 *
 * Booting the app in a fresh context costs about a second of CPU (its ES modules, a renderer
 * process, a WebGL2 context). A file that asks for a plain page (no path, options or init) more
 * than once gets, from its second on, pages booted ahead: while a test runs, the next plain page
 * boots in its own fresh context, so the second core does the boot instead of the test waiting
 * for it. Such a page is exactly what a plain open() would boot; it has only been idle for longer.
 */
export async function setup({ args = [] } = {}) {
  const { server, url } = await startServer(0);
  const browser = await launchBrowser({ args });
  const contexts = [];
  let plainOpens = 0, spare = null, closing = false;
  async function newContext(options) {
    const ctx = await browser.newContext({ acceptDownloads: true, ...options });
    ctx.setDefaultTimeout(WAIT_MS);
    contexts.push(ctx);
    return ctx;
  }
  async function boot(path, { viewport, deviceScaleFactor, context, init }) {
    const ctx = context ?? await newContext({ viewport, deviceScaleFactor });
    const page = await ctx.newPage();
    if (init) await page.addInitScript(init);
    recordErrors(page);
    await page.goto(url + path);
    // Generous: on a loaded machine the first boot may take a while (a hang still fails).
    await page.waitForFunction(() => window.app && window.app.ready === true, null, { timeout: 2 * WAIT_MS });
    return page;
  }
  const bootSpare = () => {
    const p = boot('', { viewport: PLAIN_VIEWPORT, deviceScaleFactor: 1 });
    p.catch(() => {}); // a spare that failed is not used: the open() that wanted it boots its own
    return p;
  };
  // init: a script (function or source) run in the page before any of its own (page.addInitScript).
  async function open(path = '', { viewport = PLAIN_VIEWPORT, deviceScaleFactor = 1, context, init } = {}) {
    const plain = path === '' && !context && !init && deviceScaleFactor === 1
      && viewport.width === PLAIN_VIEWPORT.width && viewport.height === PLAIN_VIEWPORT.height && Object.keys(viewport).length === 2;
    if (!plain) return boot(path, { viewport, deviceScaleFactor, context, init });
    plainOpens++;
    const ready = spare && await spare.catch(() => null);
    spare = null;
    const page = ready && !ready.isClosed() ? ready : await boot(path, { viewport, deviceScaleFactor });
    if (plainOpens >= 2 && !closing) spare = bootSpare();
    return page;
  }
  // A page of the server that is not the app (the bench page bench/anim.html: renderers and
  // exports without an editor), with its errors recorded as open() does; `scripts`: files added as
  // script tags once it has loaded. Nothing waits for an app to boot.
  async function openBare(path, { viewport = PLAIN_VIEWPORT, scripts = [] } = {}) {
    const ctx = await newContext({ viewport });
    const page = recordErrors(await ctx.newPage());
    await page.goto(url + path);
    for (const file of scripts) await page.addScriptTag({ path: file });
    return page;
  }
  async function close() {
    closing = true; // a spare still booting fails when its context closes; nothing waits for it
    for (const ctx of contexts) await ctx.close().catch(() => {});
    await browser.close();
    await new Promise((ok) => server.close(ok));
  }
  return { url, browser, open, openBare, close };
}
