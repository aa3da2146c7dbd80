// SVG imported faithfully (issue 9): every file of the corpus in tests/fixtures/svg (real icons
// and illustrations from five icon sets, plus the new user's icon) is imported through the app's
// own file input, drawn by the app's renderer (the Canvas2D back end that Export PNG uses), and
// compared with Chromium's own rendering of the original file (an <img> of it drawn on a canvas
// of the same size over the same viewport).
//
// Tolerance: a pixel "differs" when any channel is off by more than 64 of 255, and at most 2% of
// the pixels may differ. Both sides anti-alias edges differently (the renderer fills Path2Ds of
// our exact Bezier conversion, Chromium's image path rasterises the SVG itself), which moves edge
// pixels by a few levels; a missing shape, a wrong colour, a filled hole or a lost transform
// changes whole areas (a missing hole of the ring is about 10% of that icon, a wrong colour of
// one small shape 3% or more), far beyond 2%.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { setup } from './harness.js';

const ROOT = new URL('../fixtures/svg/', import.meta.url).pathname;
const files = [];
(function collect(dir) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) collect(p);
    else if (name.endsWith('.svg')) files.push(p);
  }
})(ROOT);

let env, page;
before(async () => { env = await setup(); page = await env.open(); });
after(async () => { await env?.close(); });

async function importThroughTheApp(path, choice = 'Keep groups') {
  // An empty document, and no message left from the file before.
  await page.evaluate(() => { window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }); for (const t of document.querySelectorAll('.toast')) t.remove(); });
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import', exact: true }).click()]);
  await chooser.setFiles(path);
  // Files with groups ask whether to keep them: keep them (the default), then wait for the message.
  // One wait for whichever comes first (a race of two locator waits would leave the loser waiting,
  // to click the question of the next file).
  const done = page.locator('.toast').filter({ hasText: /Imported|Could not import/ }).first();
  const asked = await page.waitForFunction((label) => {
    if ([...document.querySelectorAll('.toast')].some((t) => /Imported|Could not import/.test(t.textContent))) return 'done';
    const dialog = document.querySelector('#dialog');
    return dialog?.open && [...dialog.querySelectorAll('button')].some((b) => b.textContent.includes(label)) ? 'asked' : false;
  }, choice).then((h) => h.jsonValue());
  if (asked === 'asked') await page.locator('#dialog').getByRole('button', { name: choice }).click();
  await done.waitFor();
  return (await done.textContent()).trim();
}

// Both renderings at `scale` pixels per user unit of the file's viewport; the fraction of pixels
// that differ by more than 64 in some channel.
function compare(text, scale) {
  return page.evaluate(async ({ text, scale }) => {
    const { readSvg } = await import('/src/editor/svg/read.js');
    const { poseAt } = await import('/src/anim/pose.js');
    const { frameOf } = await import('/src/anim/frame.js');
    const { createBackend } = await import('/src/anim/render/index.js');
    const [vx, vy, vw, vh] = (await readSvg(text)).viewport;
    const w = Math.round(vw * scale), h = Math.round(vh * scale);
    const ref = document.createElement('canvas');
    ref.width = w; ref.height = h;
    const rc = ref.getContext('2d');
    rc.fillStyle = '#ffffff'; rc.fillRect(0, 0, w, h);
    const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
    const img = new Image();
    img.src = url;
    await img.decode();
    rc.drawImage(img, 0, 0, w, h);
    URL.revokeObjectURL(url);
    const ours = document.createElement('canvas');
    ours.width = w; ours.height = h;
    const doc = window.app.getShownDocument();
    const b = createBackend('canvas2d', ours);
    b.resize(w, h, 1);
    b.draw(frameOf(doc, poseAt(doc, 0), [w / vw, 0, 0, h / vh, -vx * (w / vw), -vy * (h / vh)], { background: '#ffffff' }));
    const A = rc.getImageData(0, 0, w, h).data, B = ours.getContext('2d').getImageData(0, 0, w, h).data;
    let differ = 0, inked = 0;
    for (let i = 0; i < A.length; i += 4) {
      if (Math.abs(A[i] - B[i]) > 64 || Math.abs(A[i + 1] - B[i + 1]) > 64 || Math.abs(A[i + 2] - B[i + 2]) > 64) differ++;
      if (A[i] < 200 || A[i + 1] < 200 || A[i + 2] < 200) inked++;
    }
    return { differ: differ / (w * h), inked: inked / (w * h), w, h, ref: ref.toDataURL(), ours: ours.toDataURL() };
  }, { text, scale });
}

for (const path of files) {
  const name = relative(ROOT, path);
  test(`${name}: imported through the app, it draws as Chromium draws the file`, async () => {
    const message = await importThroughTheApp(path);
    assert.match(message, /^Imported/, message);
    const text = readFileSync(path, 'utf8');
    const r = await compare(text, 256 / Math.max(...(await page.evaluate(async (t) => (await (await import('/src/editor/svg/read.js')).readSvg(t)).viewport.slice(2), text))));
    if (process.env.SVG_FAITHFUL_OUT) {
      const { writeFileSync, mkdirSync } = await import('node:fs');
      mkdirSync(process.env.SVG_FAITHFUL_OUT, { recursive: true });
      const base = join(process.env.SVG_FAITHFUL_OUT, name.replace(/\W+/g, '_'));
      writeFileSync(`${base}.ref.png`, Buffer.from(r.ref.split(',')[1], 'base64'));
      writeFileSync(`${base}.ours.png`, Buffer.from(r.ours.split(',')[1], 'base64'));
      console.log(`${name}: ${(r.differ * 100).toFixed(2)}% differ`);
    }
    assert.ok(r.inked > 0.01, `${name}: the reference shows something (${(r.inked * 100).toFixed(1)}% inked)`);
    assert.ok(r.differ < 0.02, `${name}: ${(r.differ * 100).toFixed(2)}% of ${r.w}x${r.h} pixels differ by more than 64 (limit 2%). ${message}`);
    assert.deepEqual(page.errors, []);
  });
}

test('the new user\'s icon: every part comes in and the message names what was left out', async () => {
  const message = await importThroughTheApp(join(ROOT, 'new-user-icon.svg'));
  assert.match(message, /Imported 5 shapes/);
  assert.match(message, /1 hidden element/);
  const doc = await page.evaluate(() => window.app.getDocument());
  const rules = doc.scene.nodes.map((n) => n.shape.fillRule).filter(Boolean).sort();
  assert.deepEqual(rules, ['evenodd', 'nonzero'], 'the ring and the square hole are compound nodes with their fill rules');
  const fills = doc.curves.map((c) => c.style.fill);
  assert.ok(fills.includes('#000080'), 'navy');
  assert.ok(fills.includes('#1f7ead'), 'hsl(200, 70%, 40%)');
  assert.ok(fills.includes('#ffd700'), 'the <use>d star in gold');
  assert.ok(fills.includes('#f48525'), 'the class-styled path: hsl(28, 90%, 55%) from the <style> sheet');
  assert.ok(fills.includes('#14a05a'), 'the id-styled circle: rgb(20 160 90)');
  assert.ok(!fills.includes('#ff0000'), 'the hidden layer stays out');
  const star = doc.scene.nodes.find((n) => n.name === 'star');
  assert.ok(star, 'the <use> is a node named after what it uses');
  assert.deepEqual(star.scale, [2, 2]);
  assert.equal(doc.scene.nodes.find((n) => n.id === star.parent).name, 'Group 1', 'inside the node of its <g>');
});

test('Export PNG of the imported icon matches Chromium\'s rendering of the file', async () => {
  const path = join(ROOT, 'new-user-icon.svg');
  await importThroughTheApp(path);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export PNG', exact: true }).click()]);
  const png = readFileSync(await dl.path()).toString('base64');
  // The export is the scene (the document has nodes) at 2 pixels per unit; the icon's viewport is
  // 200 x 200 units at the origin.
  const r = await page.evaluate(async ({ png, text }) => {
    const load = async (src) => { const i = new Image(); i.src = src; await i.decode(); return i; };
    const out = await load(`data:image/png;base64,${png}`);
    const c = document.createElement('canvas');
    c.width = 400; c.height = 400;
    const ctx = c.getContext('2d');
    ctx.drawImage(out, 0, 0);
    const A = ctx.getImageData(0, 0, 400, 400).data;
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, 400, 400);
    ctx.drawImage(await load(URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }))), 0, 0, 400, 400);
    const B = ctx.getImageData(0, 0, 400, 400).data;
    let differ = 0;
    for (let i = 0; i < A.length; i += 4) if ([0, 1, 2].some((k) => Math.abs(A[i + k] - B[i + k]) > 64)) differ++;
    return { differ: differ / (400 * 400), size: [out.width, out.height] };
  }, { png, text: readFileSync(path, 'utf8') });
  assert.deepEqual(r.size, [2560, 1440], 'the scene at 2 pixels per unit');
  assert.ok(r.differ < 0.02, `${(r.differ * 100).toFixed(2)}% of pixels differ`);
});

test('round trip: Export SVG of an imported file, read back without its embedded document, keeps holes, groups and the picture', async () => {
  const path = join(ROOT, 'new-user-icon.svg');
  await importThroughTheApp(path);
  const first = await page.evaluate(() => window.app.getDocument());
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export SVG', exact: true }).click()]);
  const exported = readFileSync(await dl.path(), 'utf8');
  // What any SVG reader sees: one path of two subpaths with its fill-rule per compound node, groups nested.
  const ring = exported.match(/<path d="(M[^"]*)" fill-rule="evenodd"/);
  assert.ok(ring, 'the ring is one path with fill-rule="evenodd"');
  assert.equal(ring[1].split('M').length - 1, 2, 'of two subpaths');
  assert.match(exported, /<g data-node="[^"]+" transform="matrix\([^)]*\)"><title>Group 1<\/title>\s*<g data-node/, 'the star\'s node is nested in its group\'s');
  // Without the embedded document the file is read as a foreign SVG.
  const foreign = exported.replace(/<metadata[\s\S]*?<\/metadata>/, '');
  const out = join(await (await import('node:fs/promises')).mkdtemp(join((await import('node:os')).tmpdir(), 'svg-rt-')), 'roundtrip.svg');
  (await import('node:fs')).writeFileSync(out, foreign);
  const message = await importThroughTheApp(out);
  assert.match(message, /Imported 5 shapes \(7 curves, 4 nodes\)/);
  const second = await page.evaluate(() => window.app.getDocument());
  const shape = (doc) => doc.scene.nodes.map((n) => ({ name: n.name, parent: doc.scene.nodes.find((p) => p.id === n.parent)?.name ?? null, fillRule: n.shape.fillRule, curves: n.shape.curves.length }));
  assert.deepEqual(shape(second), shape(first), 'the same nodes, hierarchy and fill rules');
  // (A width without a stroke draws nothing and is not written.)
  const paint = (c) => [c.closed, c.keys.length, { ...c.style, width: c.style.stroke === 'none' ? null : c.style.width }];
  assert.deepEqual(second.curves.map(paint), first.curves.map(paint), 'the same curves and paint');
  // The same picture: every curve point in world coordinates within 1e-5 of the first import's.
  const worst = await page.evaluate(async ([a, b]) => {
    const { poseAt } = await import('/src/anim/pose.js');
    const { nodesByCurve } = await import('/src/doc/nodes.js');
    const world = (doc) => {
      const pose = poseAt(doc, 0), of = nodesByCurve(doc);
      return doc.curves.map((c) => { const m = pose[of.get(c.id)?.id]?.matrix ?? [1, 0, 0, 1, 0, 0]; return c.keys.map(({ p }) => [m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]]); });
    };
    const A = world(a), B = world(b);
    let d = 0;
    A.forEach((keys, i) => keys.forEach((p, j) => { d = Math.max(d, Math.hypot(p[0] - B[i][j][0], p[1] - B[i][j][1])); }));
    return d;
  }, [first, second]);
  assert.ok(worst < 1e-5, `largest distance between the two imports: ${worst}`);
});

test('what cannot come in is named with counts: gradients by their first colour, text, clip paths, markers', async () => {
  const dir = await (await import('node:fs/promises')).mkdtemp(join((await import('node:os')).tmpdir(), 'svg-named-'));
  const path = join(dir, 'rich.svg');
  (await import('node:fs')).writeFileSync(path, `<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 100 40">
    <defs>
      <linearGradient id="base"><stop offset="0" stop-color="#ff8800" stop-opacity="0.5"/><stop offset="1" stop-color="blue"/></linearGradient>
      <radialGradient id="via" xlink:href="#base"/>
      <clipPath id="clip"><rect width="10" height="10"/></clipPath>
      <marker id="m"><circle r="1"/></marker>
    </defs>
    <rect width="10" height="10" fill="url(#base)"/><circle cx="20" cy="5" r="5" fill="url(#via)"/><rect x="30" width="10" height="10" style="fill: url('#base') green"/>
    <text x="0" y="30">Hello</text><text x="50" y="30">again</text>
    <rect x="50" width="10" height="10" clip-path="url(#clip)"/>
    <path d="M70 0 L80 10 L90 0" stroke="black" fill="none" marker-end="url(#m)"/>
  </svg>`);
  const message = await importThroughTheApp(path);
  assert.match(message, /^Imported 5 shapes/);
  assert.match(message, /gradient fill of 3 shapes replaced by its first colour/i);
  assert.match(message, /2 text elements skipped/);
  assert.match(message, /clip path on 1 element ignored/);
  assert.match(message, /markers of 1 shape skipped/);
  const fills = await page.evaluate(() => window.app.getDocument().curves.map((c) => c.style.fill));
  assert.deepEqual(fills.slice(0, 3), ['#ff880080', '#ff880080', '#ff880080'], 'the first stop, with its stop-opacity, also through an href chain');
});

test('Flatten: the icon imported with its groups baked draws the same, and only compound paths are nodes', async () => {
  page = await env.open(); // a fresh page: nothing left from the imports before
  const path = join(ROOT, 'new-user-icon.svg');
  const message = await importThroughTheApp(path, 'Flatten');
  assert.match(message, /Imported 5 shapes \(7 curves, 2 nodes\) from new-user-icon\.svg, groups flattened/);
  const doc = await page.evaluate(() => window.app.getDocument());
  assert.deepEqual(doc.scene.nodes.map((n) => [n.parent, n.shape.fillRule, n.translate, n.rotate, n.scale]), [[null, 'evenodd', [0, 0], 0, [1, 1]], [null, 'nonzero', [0, 0], 0, [1, 1]]]);
  const star = doc.curves.find((c) => c.name === 'star');
  assert.equal(star.style.width, 0.5 * 2 * 2, 'the stroke width scaled by the baked use and root scales');
  const text = readFileSync(path, 'utf8');
  const r = await compare(text, 2.56);
  assert.ok(r.differ < 0.02, `${(r.differ * 100).toFixed(2)}% of pixels differ`);
});

test('pasting SVG text imports it like a file', async () => {
  await page.evaluate(() => { window.app.loadDocument({ format: 'spline-studio', version: 2, curves: [] }); for (const t of document.querySelectorAll('.toast')) t.remove(); });
  await page.evaluate((text) => { const d = new DataTransfer(); d.setData('text/plain', text); document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: d, bubbles: true })); },
    '<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0H10V10H0Z M3 3V7H7V3Z" fill="rebeccapurple"/></svg>');
  const done = page.locator('.toast').filter({ hasText: /Imported 1 shape \(2 curves, 1 node\) from the pasted SVG/ }).first();
  await done.waitFor();
  const doc = await page.evaluate(() => window.app.getDocument());
  assert.equal(doc.curves[0].style.fill, '#663399');
  assert.equal(doc.scene.nodes[0].shape.fillRule, 'nonzero');
  // Inline SVG copied from an HTML page has no xmlns: it is read as SVG all the same.
  await page.evaluate((text) => { const d = new DataTransfer(); d.setData('text/plain', text); document.dispatchEvent(new ClipboardEvent('paste', { clipboardData: d, bubbles: true })); },
    '<svg viewBox="0 0 24 24"><circle cx="12" cy="12" r="5" fill="teal"/></svg>');
  await page.locator('.toast').filter({ hasText: /Imported 1 shape \(1 curve\) from the pasted SVG/ }).first().waitFor();
  assert.equal((await page.evaluate(() => window.app.getDocument())).curves.at(-1).style.fill, '#008080');
});
