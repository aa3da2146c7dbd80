// SVG import against hostile and huge files (issue 10): entity bombs refused before parsing,
// malformed files reported by line and column, prototype keys as paint, no request leaving the
// page, 10,000 paths imported in slices with progress and Cancel, and the document's limits.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setup } from './harness.js';
import { frames } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'svg-safety-')); });
after(async () => { await env?.close(); });

const SVG = (body, attrs = '') => `<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" ${attrs}>${body}</svg>`;

async function pick(page, name, text) {
  const path = join(dir, name);
  await writeFile(path, text);
  await page.evaluate(() => { for (const t of document.querySelectorAll('.toast')) t.remove(); });
  const [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 180000 }), page.getByRole('button', { name: 'Import', exact: true }).click({ timeout: 180000 })]);
  await chooser.setFiles(path);
}

// The text of the first notice matching `pattern`, read in the page as soon as it shows (a notice
// times out and goes away, and the page may be busy right after a large import).
const message = async (page, pattern, timeout = 60000) => {
  const handle = await page.waitForFunction(({ source, flags }) => {
    const re = new RegExp(source, flags);
    return [...document.querySelectorAll('.toast')].map((t) => t.textContent.trim()).find((t) => re.test(t)) ?? false;
  }, { source: pattern.source, flags: pattern.flags }, { timeout, polling: 50 });
  return handle.jsonValue();
};

test('an entity bomb is refused at once with a message, before any parsing; the document is untouched', async () => {
  const page = await env.open();
  const before = await page.evaluate(() => window.app.getDocument());
  const lol = ['<!ENTITY a0 "lollollollollollollollollollol">'];
  for (let i = 1; i < 10; i++) lol.push(`<!ENTITY a${i} "${`&a${i - 1};`.repeat(10)}">`);
  await pick(page, 'bomb.svg', `<?xml version="1.0"?><!DOCTYPE svg [${lol.join('')}]>${SVG('<text>&a9;</text><path d="M0 0H10V10Z"/>')}`);
  const text = await message(page, /Could not import bomb\.svg/);
  assert.match(text, /declares XML entities/);
  assert.match(text, /unchanged/);
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before);
  assert.deepEqual(page.errors, []);
});

test('a malformed SVG gets line and column, not the parser\'s text', async () => {
  const page = await env.open();
  const before = await page.evaluate(() => window.app.getDocument());
  await pick(page, 'broken.svg', `<svg xmlns="http://www.w3.org/2000/svg">\n  <path d="M0 0H10"/>\n  <g><path d="M1 1"></g>\n</svg>`);
  const text = await message(page, /Could not import broken\.svg/);
  assert.match(text, /not well-formed XML: the error is at line 3, column \d+/);
  assert.doesNotMatch(text, /This page contains|Below is a rendering|parsererror/);
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before);
});

test('fill="constructor" and friends are unknown colours: the shapes import with inherited paint and Object.prototype is untouched', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  await pick(page, 'proto.svg', SVG('<g fill="#ff0000"><path d="M0 0H10V10Z" fill="constructor"/><path d="M20 0H30V10Z" fill="__proto__" stroke="toString" style="fill: hasOwnProperty; __proto__: red"/><path class="__proto__" d="M40 0H50V10Z"/></g><style>.__proto__ { fill: valueOf } #constructor { fill: blue }</style>', 'viewBox="0 0 60 20"'));
  await page.getByRole('button', { name: 'Keep groups' }).click();
  const text = await message(page, /Imported 3 shapes/);
  const doc = await page.evaluate(() => window.app.getDocument());
  assert.deepEqual(doc.curves.map((c) => c.style.fill), ['#ff0000', '#ff0000', '#ff0000'], text);
  assert.deepEqual(doc.curves.map((c) => c.style.stroke), ['none', 'none', 'none']);
  assert.deepEqual(await page.evaluate(() => [Object.getOwnPropertyNames(Object.prototype).length, ({}).constructor === Object, typeof ({}).toString, ({}).red]), [12, true, 'function', undefined]);
  assert.deepEqual(page.errors, []);
});

test('no request leaves the page during an import, whatever the file refers to', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  const hostile = SVG(`
    <style>@import url(http://127.0.0.1:9/a.css); path { fill: url(http://127.0.0.1:9/p.svg#x) red; }</style>
    <use href="http://127.0.0.1:9/x.svg#star"/><use xlink:href="other.svg#a"/>
    <image href="http://127.0.0.1:9/i.png" width="10" height="10"/>
    <script href="http://127.0.0.1:9/s.js"/><script>fetch('http://127.0.0.1:9/run')</script>
    <foreignObject><iframe xmlns="http://www.w3.org/1999/xhtml" src="http://127.0.0.1:9/f"/></foreignObject>
    <rect width="10" height="10" filter="url(http://127.0.0.1:9/f.svg#f)" style="background: url(http://127.0.0.1:9/b.png)"/>
    <path d="M20 0H30V10Z" stroke="url(#missing) blue"/>
    <a href="http://127.0.0.1:9/link"><circle cx="50" cy="5" r="5"/></a>`, 'viewBox="0 0 60 20"');
  requests.length = 0;
  await pick(page, 'hostile.svg', hostile);
  await page.getByRole('button', { name: 'Keep groups' }).click();
  const text = await message(page, /Imported/);
  // The imported shapes are drawn: the view is fitted to them two frames after the import, then
  // redrawn; a reference the drawing followed would be requested by then.
  await frames(page, 4);
  assert.deepEqual(requests, [], `requests during the import: ${requests.join(', ')}`);
  assert.match(text, /<use>s of other files not followed/);
  assert.match(text, /1 image skipped/);
  assert.match(text, /1 foreignObject element skipped/);
  assert.match(text, /filter on 1 element ignored/);
  assert.match(text, /CSS rule/);
  assert.deepEqual(page.errors, []);
});

// An import of 10,000 squares now takes well under the 250 ms after which progress shows, so the
// tests of progress and Cancel make it long on purpose: every getAttribute() of the page's SVG DOM
// spins for `ms` first (the importer reads a few attributes an element), as a slow machine would.
// Removed again by the returned function; nothing of the app is changed.
async function slowAttributes(page, ms = 0.05) {
  await page.evaluate((ms) => {
    const plain = Element.prototype.getAttribute;
    window.__plainGetAttribute = plain;
    Element.prototype.getAttribute = function (name) {
      if (this.namespaceURI === 'http://www.w3.org/2000/svg') { const end = performance.now() + ms; while (performance.now() < end); }
      return plain.call(this, name);
    };
  }, ms);
  return () => page.evaluate(() => { Element.prototype.getAttribute = window.__plainGetAttribute; });
}

const manyPaths = (n) => SVG(Array.from({ length: n }, (_, i) => `<path d="M${i % 100 * 10} ${Math.floor(i / 100) * 10}h8v8h-8z" fill="hsl(${i % 360}, 70%, 50%)"/>`).join('\n'), 'viewBox="0 0 1000 1000"');

test('10,000 paths import in slices: the page keeps drawing frames, a progress notice offers Cancel, all 10,000 arrive', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  // Count animation frames during the import: a page frozen in one task draws none.
  await page.evaluate(() => { window.__frames = 0; const tick = () => { window.__frames++; window.__raf = requestAnimationFrame(tick); }; tick(); });
  const restoreDom = await slowAttributes(page);
  await pick(page, 'many.svg', manyPaths(10_000));
  const progress = page.locator('.toast').filter({ hasText: /Reading many\.svg|Converting many\.svg/ }).first();
  await progress.waitFor({ timeout: 60000 });
  assert.equal(await progress.getByRole('button', { name: 'Cancel' }).count(), 1);
  const text = await message(page, /Imported 10,000 shapes/, 120000);
  await restoreDom();
  const drawn = await page.evaluate(() => { cancelAnimationFrame(window.__raf); return window.__frames; });
  assert.ok(drawn >= 5, `frames drawn during the import: ${drawn}`);
  assert.equal(await page.evaluate(() => window.app.getDocument().curves.length), 10_000, text);
  assert.deepEqual(page.errors, []);
});

test('Cancel stops a long import and leaves the document as it was', async () => {
  const page = await env.open();
  const before = await page.evaluate(() => window.app.getDocument());
  await slowAttributes(page);
  await pick(page, 'many.svg', manyPaths(10_000));
  const cancel = page.locator('.toast').filter({ hasText: /Reading many\.svg|Converting many\.svg/ }).getByRole('button', { name: 'Cancel' }).first();
  await cancel.click({ timeout: 60000 });
  await message(page, /Import of many\.svg cancelled\. The current document is unchanged/);
  // The message comes from the import's own catch, after its last slice; a few frames later
  // nothing of it has arrived.
  await frames(page, 4);
  assert.deepEqual(await page.evaluate(() => window.app.getDocument()), before);
});

// Dropped on the canvas (as files.test.js drops a file): with 9,990 curves in the Curves panel the
// page is busy for many seconds after each change, and in our runs the Import button's file
// chooser did not open in that state (most likely the click's user activation expired first).
async function drop(page, name, text) {
  await page.evaluate(() => { for (const t of document.querySelectorAll('.toast')) t.remove(); });
  const dt = await page.evaluateHandle(([t, n]) => { const d = new DataTransfer(); d.items.add(new File([t], n, { type: 'image/svg+xml' })); return d; }, [text, name]);
  await page.dispatchEvent('#stage', 'dragenter', { dataTransfer: dt });
  await page.dispatchEvent('#stage', 'drop', { dataTransfer: dt });
}

test('the document limit: an import that would pass 10,000 curves brings in what fits and says so', async () => {
  const page = await env.open();
  await page.evaluate(() => {
    const curves = Array.from({ length: 9_990 }, (_, i) => ({ id: `c${i}`, type: 'bezier', keys: [{ p: [i, 0] }, { p: [i, 5] }] }));
    window.app.loadDocument({ format: 'spline-studio', version: 2, curves });
  });
  await drop(page, 'twenty.svg', manyPaths(20));
  const text = await message(page, /Imported 10 shapes/, 180000);
  assert.match(text, /10 shapes did not fit and were left out: a document holds at most 10,000 curves/);
  assert.equal(await page.evaluate(() => window.app.getDocument().curves.length), 10_000);
  // Full: nothing more comes in, with a message, and nothing changes.
  await drop(page, 'more.svg', manyPaths(3));
  const full = await message(page, /Could not import more\.svg/, 180000);
  assert.match(full, /already holds the most curves it can/);
  assert.equal(await page.evaluate(() => window.app.getDocument().curves.length), 10_000);
});

test('<use> cycles, exponential <use> nesting and very deep nesting are cut off with a message, never a hang', async () => {
  const page = await env.open();
  await page.evaluate(() => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }));
  // Ten levels of ten <use>s each would be 10^10 copies of the square.
  const levels = ['<g id="u0"><rect width="1" height="1"/></g>'];
  for (let i = 1; i <= 10; i++) levels.push(`<g id="u${i}">${Array.from({ length: 10 }, (_, k) => `<use href="#u${i - 1}" x="${k}"/>`).join('')}</g>`);
  const deep = `${'<g>'.repeat(300)}<rect x="5" width="1" height="1"/>${'</g>'.repeat(300)}`;
  const text = SVG(`<g id="loop"><circle r="2"/><use href="#loop"/></g>
    <g id="a"><use href="#b"/></g><g id="b"><use href="#a"/></g>
    ${deep}<defs>${levels.join('')}</defs><use href="#u10"/>`, 'viewBox="0 0 100 100"');
  await pick(page, 'laughs.svg', text);
  await page.getByRole('button', { name: 'Flatten' }).click({ timeout: 120000 });
  const msg = await message(page, /Imported|Could not import/, 180000);
  assert.match(msg, /Imported/);
  assert.match(msg, /did not fit and were left out/, 'what does not fit is said');
  assert.match(msg, /more elements than the import reads/, 'the exponential expansion is cut');
  assert.match(msg, /would repeat forever skipped/, 'the cycles are named');
  assert.match(msg, /nested more than 200 deep/);
  const n = await page.evaluate(() => window.app.getDocument().curves.length);
  assert.ok(n > 0 && n <= 10_000, `${n} curves`);
  assert.deepEqual(page.errors, []);
});
