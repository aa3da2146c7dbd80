// Files: export and re-import of JSON and SVG, bad files, drag and drop, paste, autosave.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, basename } from 'node:path';
import { setup } from './harness.js';
import { getDoc, loadCurves, clickWorld } from './util.js';

let env, dir;
before(async () => { env = await setup(); dir = await mkdtemp(join(tmpdir(), 'spline-files-')); });
after(async () => { await env?.close(); });

async function download(page, buttonName) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: buttonName, exact: true }).click()]);
  const path = join(dir, `${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(path);
  return { path, name: dl.suggestedFilename() };
}

async function importFile(page, path) {
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
}

async function startNew(page) {
  await page.getByRole('button', { name: 'New', exact: true }).click();
  await page.getByRole('button', { name: 'Discard and start new' }).click();
  assert.equal((await getDoc(page)).curves.length, 0);
}

test('Export JSON then Import gives back the same document', async () => {
  const page = await env.open();
  const original = await getDoc(page);
  const { path, name } = await download(page, 'Export JSON');
  assert.match(name, /\.json$/);
  assert.deepEqual(JSON.parse(await readFile(path, 'utf8')), original);
  await startNew(page);
  await importFile(page, path);
  await page.waitForFunction(() => window.app.getDocument().curves.length > 0);
  // The same document, named after the file it was opened from (it had no name: issue 15.16).
  assert.deepEqual(await getDoc(page), { ...original, name: basename(path).replace(/\.spline\.json$/, '') });
  assert.deepEqual(page.errors, []);
});

test('Export SVG writes path data the browser can measure, and reopens losslessly', async () => {
  const page = await env.open();
  const original = await getDoc(page);
  const { path } = await download(page, 'Export SVG');
  const svg = await readFile(path, 'utf8');
  assert.match(svg, /<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  // The exported path data traces the curves: the browser's own geometry agrees with our length.
  const check = await page.evaluate(async (text) => {
    const S = await import('/src/splines/index.js');
    const dom = new DOMParser().parseFromString(text, 'image/svg+xml');
    const host = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
    document.body.append(host);
    const out = [];
    for (const c of window.app.getDocument().curves) {
      const el = dom.getElementById(c.id);
      const p = document.createElementNS('http://www.w3.org/2000/svg', 'path');
      p.setAttribute('d', el.getAttribute('d'));
      host.append(p);
      out.push({ ours: S.length(c), browser: p.getTotalLength() });
    }
    host.remove();
    return out;
  }, svg);
  for (const { ours, browser } of check) assert.ok(Math.abs(ours - browser) / ours < 1e-3, `length ${ours} vs browser ${browser}`);
  await startNew(page);
  await importFile(page, path);
  await page.waitForFunction(() => window.app.getDocument().curves.length > 0);
  assert.deepEqual(await getDoc(page), { ...original, name: basename(path).replace(/\.svg$/, '') }, 'the same document, named after the file');
});

test('a foreign SVG adds its paths and shapes as curves, with transforms applied', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  const path = join(dir, 'foreign.svg');
  await writeFile(path, `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><g transform="translate(10 20)" fill="#ff0000" stroke="blue" stroke-width="2"><path d="M0 0 L10 0 L10 10 Z"/><circle cx="50" cy="50" r="10" style="fill: rgb(0, 128, 0)"/></g><script>alert(1)</script></svg>`);
  await importFile(page, path);
  // The file has a group: the import asks whether to keep it as a node; flattened, the transform is baked.
  await page.getByRole('button', { name: 'Flatten' }).click();
  await page.waitForFunction(() => window.app.getDocument().curves.length === 2);
  const doc = await getDoc(page);
  assert.deepEqual(doc.curves[0].keys.map((k) => k.p), [[10, 20], [20, 20], [20, 30]]);
  assert.equal(doc.curves[0].closed, true);
  assert.deepEqual(doc.curves[0].style, { stroke: '#0000ff', fill: '#ff0000', width: 2, linecap: 'butt', linejoin: 'miter' }, 'paint is inherited from the group (SVG\'s butt caps and miter joins)');
  assert.equal(doc.curves[1].style.fill, '#008000', 'the style attribute wins');
  assert.ok(doc.curves.every((c) => c.hidden === false), 'imported curves are in normal form');
  assert.notEqual(doc.curves[0].name, doc.curves[1].name, 'each imported curve has its own name');
  const r = await page.evaluate(async () => {
    const S = await import('/src/splines/index.js');
    const c = window.app.getDocument().curves[1];
    let worst = 0;
    for (let k = 0; k < 100; k++) { const [x, y] = S.pointAt(c, k / 100); worst = Math.max(worst, Math.abs(Math.hypot(x - 60, y - 70) - 10)); }
    return worst;
  });
  assert.ok(r < 0.01, `the circle lands at (60, 70) with radius 10 (error ${r})`);
  assert.deepEqual(page.errors, []);
});

test('a bad file gets a clear message naming what is wrong, and the document is untouched', async () => {
  const page = await env.open();
  const original = await getDoc(page);
  const bad = structuredClone(original);
  bad.curves[1].keys[2].p[0] = 'oops';
  const path = join(dir, 'bad.json');
  await writeFile(path, JSON.stringify(bad));
  await importFile(page, path);
  const alert = page.getByRole('alert');
  await alert.waitFor();
  const text = await alert.textContent();
  assert.match(text, /curves\[1\]\.keys\[2\]\.p\[0\]: expected a finite number/);
  assert.match(text, /unchanged/);
  assert.deepEqual(await getDoc(page), original);
  for (const [name, content, pattern] of [
    ['garbage.json', '{ not json', /not valid JSON/],
    ['other.json', '{"format": "something-else"}', /not a Spline Studio document/],
    ['future.json', '{"format": "spline-studio", "version": 99, "curves": []}', /newer version/],
    ['broken.svg', '<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 L', /not well-formed XML: the error is at line 1, column \d+/],
  ]) {
    const p = join(dir, name);
    await writeFile(p, content);
    await importFile(page, p);
    await page.getByRole('alert').filter({ hasText: pattern }).first().waitFor();
    assert.deepEqual(await getDoc(page), original, `${name} leaves the document untouched`);
  }
  assert.equal(page.errors.length, 0);
});

test('a file dropped on the canvas is imported', async () => {
  const page = await env.open();
  await loadCurves(page, []);
  const text = JSON.stringify({ format: 'spline-studio', version: 1, curves: [{ id: 'd', name: 'Dropped', type: 'catmull-rom', keys: [{ p: [0, 0] }, { p: [50, 50] }] }] });
  const dt = await page.evaluateHandle((t) => { const d = new DataTransfer(); d.items.add(new File([t], 'dropped.json', { type: 'application/json' })); return d; }, text);
  await page.dispatchEvent('#stage', 'dragenter', { dataTransfer: dt });
  await page.dispatchEvent('#stage', 'drop', { dataTransfer: dt });
  await page.waitForFunction(() => window.app.getDocument().curves.length === 1);
  assert.equal((await getDoc(page)).curves[0].name, 'Dropped');
});

test('pasting SVG path data adds a curve; pasting garbage changes nothing', async () => {
  const page = await env.open();
  const before = await getDoc(page);
  const paste = (t) => page.evaluate((text) => { const d = new DataTransfer(); d.setData('text/plain', text); document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: d, bubbles: true })); }, t);
  await paste('M 0 0 C 10 0 20 10 20 20');
  let doc = await getDoc(page);
  assert.equal(doc.curves.length, before.curves.length + 1);
  assert.deepEqual(doc.curves.at(-1).keys.map((k) => k.p), [[0, 0], [20, 20]]);
  await paste('hello there');
  await page.getByRole('alert').first().waitFor();
  assert.deepEqual(await getDoc(page), doc);
});

test('autosave: edits survive a reload', async () => {
  const page = await env.open();
  await loadCurves(page, [{ id: 'k', name: 'Kept', type: 'bezier', keys: [{ p: [0, 0] }, { p: [100, 0] }] }]);
  await clickWorld(page, [50, 0]);
  await page.keyboard.press('Shift+ArrowDown'); // nudge the curve by 10
  const edited = await getDoc(page);
  assert.deepEqual(edited.curves[0].keys[0].p, [0, 10]);
  await page.waitForFunction(() => document.querySelector('#status').textContent.includes('Saved'));
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  assert.deepEqual(await getDoc(page), edited);
});

test('autosave: a corrupt saved state does not stop the app; the data is kept aside', async () => {
  const page = await env.open();
  await page.evaluate(() => localStorage.setItem('spline-studio:autosave', '{"rev": 3, "doc": {"format": "spline-studio", "version": 1, "curves": [{"type": "nope"}]}}'));
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  const doc = await getDoc(page);
  assert.ok(doc.curves.length > 0, 'the example is shown');
  await page.getByRole('alert').filter({ hasText: /could not be read/ }).waitFor();
  const backups = await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('spline-studio:backup:')));
  assert.equal(backups.length, 1);
  assert.equal(page.errors.length, 0);
});

test('Export PNG downloads an image of the drawing', async () => {
  const page = await env.open();
  const { path, name } = await download(page, 'Export PNG');
  assert.match(name, /\.png$/);
  const bytes = await readFile(path);
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
  // Decode it in the page and check that the curves' colours are in it.
  const stats = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let painted = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240) painted++;
    return { w: img.width, h: img.height, painted: painted / (d.length / 4) };
  }, bytes.toString('base64'));
  assert.ok(stats.w > 100 && stats.h > 100, `size ${stats.w}x${stats.h}`);
  assert.ok(stats.painted > 0.02, `the drawing is in the image (${(stats.painted * 100).toFixed(1)}% painted)`);
});
