// Issue 10, "Nothing injected", in the browser: 270 seeded, mutated JSON documents, SVG
// files and path-data texts go through the app's real import path (the Import file input; and
// window.app.loadDocument, the test hook over editor.load). Each is loaded or refused with a
// message; on refusal the current document is exactly as before; no page error; no request leaves
// the page; each import answers within a time box. The limit of 10,000 curves holds for imports.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { rng, pick } from '../unit/helpers.js';

const TIME_BOX = 60_000; // per import, on a loaded machine: a hang detector (a hang is forever), not a benchmark

let env, page;
const requests = [];
before(async () => {
  env = await setup();
  page = await env.open();
  const origin = new URL(env.url).origin;
  // Every request after boot is recorded; the imports must make none.
  page.on('request', (r) => { if (!r.url().startsWith('data:') && !r.url().startsWith('blob:')) requests.push(r.url()); });
  await page.route('**/*', (route) => (route.request().url().startsWith(origin) ? route.continue() : route.abort()));
  await page.evaluate(() => {
    window.__messages = [];
    window.app.editor.on((what) => { if (what.message) window.__messages.push(what.message); });
  });
});
after(async () => { await env?.close(); });

// ---- inputs ----------------------------------------------------------------------------------

const SEED_DOC = {
  format: 'spline-studio', version: 2,
  curves: [
    { id: 'c1', name: 'Leaf', type: 'bezier', closed: true, keys: [{ p: [0, 0], in: [-5, 5], out: [5, -5] }, { p: [50, 0] }, { p: [25, 40], continuity: 'C0' }], style: { stroke: '#ff0000', fill: '#bfdbfe', width: 3 } },
    { id: 'c2', type: 'hermite', keys: [{ p: [0, 0], in: [10, 0], out: [10, 0] }, { p: [30, 10] }] },
    { id: 'c3', type: 'bspline', keys: [{ p: [0, 0] }, { p: [10, 10] }, { p: [20, 0] }] },
  ],
  scene: { nodes: [{ id: 'n1', name: '<img src=x onerror=alert(1)>', shape: { curves: ['c1'] } }] },
  animation: { tracks: [{ id: 't1', node: 'n1', channel: 'rotate', keys: [{ time: 0, value: 0 }, { time: 1, value: 90 }] }] },
};
const HOSTILE = [NaN, Infinity, -Infinity, -0, 1e308, -1e308, null, true, '', '__proto__', 'constructor', 'x'.repeat(5000), [], {}, [1, 2, 3], [[0, 0]], '#ff0000', 'C1', 2e9];
const FIELDS = ['format', 'version', 'curves', 'keys', 'p', 'in', 'out', 'continuity', 'type', 'id', 'name', 'style', 'scene', 'nodes', 'parent', 'shape', 'animation', 'tracks', 'time', 'value', 'node', 'channel', '__proto__', 'constructor', 'prototype', 'junk'];

function containers(v, out = []) {
  if (v !== null && typeof v === 'object') { out.push(v); for (const k of Object.keys(v)) containers(v[k], out); }
  return out;
}

/** JSON text of a mutated document: values replaced, keys removed or added, text damaged. */
function mutatedJson(r) {
  const doc = structuredClone(SEED_DOC);
  for (let m = 0; m < 1 + Math.floor(r() * 3); m++) {
    const at = pick(r, containers(doc)), keys = Object.keys(at), op = r();
    if (op < 0.5 && keys.length) at[pick(r, keys)] = pick(r, HOSTILE);
    else if (op < 0.7 && keys.length) { if (Array.isArray(at)) at.splice(Math.floor(r() * at.length), 1); else delete at[pick(r, keys)]; } else if (!Array.isArray(at)) at[pick(r, FIELDS)] = pick(r, HOSTILE);
  }
  let text = JSON.stringify(doc);
  const op = r();
  if (op < 0.15) text = text.replace('{', `{"__proto__":{"polluted":1},"constructor":{"prototype":{"polluted":1}},`);
  else if (op < 0.3) text = text.slice(0, Math.floor(r() * text.length));
  else if (op < 0.4) { const i = Math.floor(r() * text.length); text = text.slice(0, i) + pick(r, ['{', '"', ']', '\\', 'NaN', '1e999']) + text.slice(i + 1); }
  return text;
}

const SVG_PARTS = [
  '<path d="M0 0 C 10 20 30 20 40 0 S 70 -20 80 0"/>',
  '<path d="m10 10 a25,25 0 1125,25 z" fill="#f00" stroke="none"/>',
  '<path d="M.5.5 10-2 1e1-3e0 1e-7 20 L+30+30 .5e2 40"/>',
  '<rect x="5" y="5" width="20" height="10" rx="3"/>',
  '<circle cx="50" cy="50" r="20" fill="constructor"/>',
  '<ellipse cx="0" cy="0" rx="10" ry="5" fill="__proto__"/>',
  '<polygon points="0,0 10,0 5,8"/>',
  '<polyline points="0 0 10 10 20 0 30 10" stroke="#00f" fill="none"/>',
  '<line x1="0" y1="0" x2="100" y2="1e308"/>',
  '<g transform="translate(10 20) rotate(30) scale(2)"><path d="M0 0 L 10 10"/></g>',
  '<g transform="matrix(1e308 0 0 1 0 0)"><path d="M0 0 L 10 10"/></g>',
  '<script>window.__injected = 1</script>',
  '<image href="http://example.invalid/x.png" width="10" height="10"/>',
  '<use href="http://example.invalid/sprite.svg#a"/>',
  '<foreignObject width="10" height="10"><div xmlns="http://www.w3.org/1999/xhtml"><img src="x" onerror="window.__injected = 1"/></div></foreignObject>',
  '<path d="M0 0 L 10 10" onload="window.__injected = 1" style="fill:url(http://example.invalid/p)"/>',
  '<path d="M 1e400 0 L 5 5"/>',
  '<path d="M0 0 A 0 0 0 0 0 10 10 a 10 10 0 0 0 0 0"/>',
  '<path d="M0,0L10,10,20,0Z m5 5 l 1 1"/>',
  '<path d="M0 0 L50 0 L50 50 Z m10 10 l20 0 L20 x 30"/>',
  '<path d=""/>',
  '<path d="garbage"/>',
  '<text x="0" y="0">&lt;img src=x onerror=alert(1)&gt;</text>',
  '<title>&lt;b&gt;name&lt;/b&gt;</title>',
];

/** An SVG file of a few parts, sometimes damaged (truncated, a flipped character, entities, DOCTYPE). */
function mutatedSvg(r) {
  const parts = Array.from({ length: 1 + Math.floor(r() * 5) }, () => pick(r, SVG_PARTS));
  let text = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">${parts.join('')}</svg>`;
  const op = r();
  if (op < 0.12) text = text.slice(0, Math.floor(r() * text.length));
  else if (op < 0.24) { const i = Math.floor(r() * text.length); text = text.slice(0, i) + pick(r, ['<', '>', '"', '&', '/', '\u0000']) + text.slice(i + 1); } else if (op < 0.3) {
    // A small "billion laughs": refused or harmless, never a frozen tab.
    text = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>${text.replace('</svg>', '<title>&c;</title></svg>')}`;
  } else if (op < 0.34) text = `<?xml version="1.0"?><!DOCTYPE svg SYSTEM "http://example.invalid/svg.dtd">${text}`;
  else if (op < 0.38) text = text.replace('<svg', '<svg onload="window.__injected = 1"');
  return text;
}

function mutatedPathData(r) {
  const d = pick(r, ['M0 0 L10 10', 'm10 10 a25,25 0 1125,25', 'M.5.5.5.5', 'M0 0 C1 2 3 4 5 6 S 7 8 9 10 Q 1 1 2 2 T 3 3 Z', 'M0 0 1e308 1e308', 'M0 0 H 10 V 10 h -10 z']);
  const i = Math.floor(r() * (d.length + 1));
  return r() < 0.5 ? d : d.slice(0, i) + pick(r, ['', 'x', ',,', '-', 'e', '.', 'Z']) + d.slice(i);
}

// ---- the path through the page -----------------------------------------------------------------

const docText = () => page.evaluate(() => JSON.stringify(window.app.getShownDocument()));

/** Import one file through the file input; returns { message, ms }. */
async function importThrough(name, text, mime) {
  const n = await page.evaluate(() => window.__messages.length);
  const t0 = Date.now();
  await page.setInputFiles('#file-input', { name, mimeType: mime, buffer: Buffer.from(text) });
  // The import's own message names the file (other messages, an autosave warning, may come too).
  // An SVG with groups asks whether to keep them as nodes: answered with the mouse, as a person would.
  // One wait in the page for either (no polling loop from here: a page-wide role query on a
  // document of 10,000 curve rows costs seconds a try and starves the import it waits for).
  const label = name.length % 2 ? 'Keep groups' : 'Flatten';
  for (;;) {
    const state = await page.waitForFunction(([k, file, label]) => {
      if (window.__messages.slice(k).some((m) => m.text.includes(file))) return 'answered';
      const dialog = document.querySelector('#dialog');
      return dialog?.open && [...dialog.querySelectorAll('button')].some((b) => b.textContent === label) ? 'asked' : false;
    }, [n, name, label], { timeout: Math.max(1, TIME_BOX - (Date.now() - t0)) }).then((h) => h.jsonValue(), () => null);
    if (state === 'answered') break;
    if (state === null) {
      const seen = await page.evaluate((k) => window.__messages.slice(k), n);
      throw new Error(`${name}: no message within ${TIME_BOX} ms (saw ${JSON.stringify(seen)}); input: ${text.slice(0, 300)}`);
    }
    await page.locator('#dialog').getByRole('button', { name: label, exact: true }).click();
  }
  const message = await page.evaluate(([k, file]) => window.__messages.slice(k).find((m) => m.text.includes(file)), [n, name]);
  return { message, ms: Date.now() - t0 };
}

/** Checks one import: loaded (a valid normal document) or refused (the document as before, a message). */
async function checkImport(label, name, text, mime, stats) {
  const before = await docText();
  const { message, ms } = await importThrough(name, text, mime);
  assert.ok(ms < TIME_BOX, `${label}: ${ms} ms`);
  assert.ok(typeof message.text === 'string' && message.text.length > 0, `${label}: a message`);
  const after = await docText();
  if (message.level === 'error') {
    stats.refused++;
    assert.equal(after, before, `${label}: refused ("${message.text}") but the document changed`);
    assert.match(message.text, /unchanged/, `${label}: the refusal says the document is unchanged`);
  } else {
    stats.loaded++;
    const valid = await page.evaluate(async () => {
      const { restore } = await import('/src/doc/restore.js');
      const doc = window.app.getShownDocument();
      return JSON.stringify(restore(JSON.parse(JSON.stringify(doc)))) === JSON.stringify(doc);
    });
    assert.ok(valid, `${label}: the imported document passes restore() unchanged`);
  }
  assert.deepEqual(page.errors, [], `${label}: page errors`);
}

async function sane(label) {
  // Scripts in the body only: the page's own start guard is a classic script in its head.
  const r = await page.evaluate(() => ({ injected: window.__injected ?? null, polluted: ({}).polluted ?? null, nodes: document.querySelectorAll('foreignObject, body script, svg image, svg use').length }));
  assert.deepEqual(r, { injected: null, polluted: null, nodes: 0 }, `${label}: nothing ran, nothing polluted, no imported markup in the page`);
  const outside = requests.filter((u) => !u.startsWith(env.url) || !/\/(src|examples)\//.test(new URL(u).pathname));
  assert.deepEqual(outside, [], `${label}: requests left the page`);
}

/** A fresh start between batches: a small document, loaded through the test hook. */
async function reset() {
  await page.evaluate((d) => window.app.loadDocument(d), SEED_DOC);
}

test('100 mutated JSON documents through the Import file input', async () => {
  const r = rng(1010), stats = { loaded: 0, refused: 0 };
  for (let i = 0; i < 100; i++) {
    if (i % 40 === 0) await reset();
    await checkImport(`json ${i}`, `case-${i}.json`, mutatedJson(r), 'application/json', stats);
  }
  await sane('json');
  console.log(`fuzz-import json: ${JSON.stringify(stats)}`);
  assert.ok(stats.loaded > 5 && stats.refused > 30, JSON.stringify(stats));
});

test('80 mutated SVG files and 30 path-data texts through the Import file input', async () => {
  const r = rng(2020), stats = { loaded: 0, refused: 0 };
  for (let i = 0; i < 110; i++) {
    if (i % 40 === 0) await reset();
    if (i < 80) await checkImport(`svg ${i}`, `case-${i}.svg`, mutatedSvg(r), 'image/svg+xml', stats);
    else await checkImport(`path ${i}`, `case-${i}.txt`, mutatedPathData(r), 'text/plain', stats);
  }
  await sane('svg');
  console.log(`fuzz-import svg: ${JSON.stringify(stats)}`);
  assert.ok(stats.loaded > 15 && stats.refused > 5, JSON.stringify(stats));
});

test('60 mutated documents through window.app.loadDocument: loaded, or a DocumentError with nothing changed', async () => {
  await reset();
  const r = rng(3030);
  let loaded = 0, refused = 0;
  for (let i = 0; i < 60; i++) {
    const text = mutatedJson(r);
    const res = await page.evaluate((t) => {
      const before = JSON.stringify(window.app.getShownDocument());
      try {
        window.app.loadDocument(t);
        return { ok: true };
      } catch (err) {
        return { ok: false, name: err.name, message: err.message, same: JSON.stringify(window.app.getShownDocument()) === before };
      }
    }, text);
    if (res.ok) loaded++;
    else {
      refused++;
      assert.equal(res.name, 'DocumentError', `case ${i}: ${res.name}: ${res.message}`);
      assert.ok(res.message.length > 0);
      assert.ok(res.same, `case ${i}: the document changed on refusal`);
    }
  }
  assert.deepEqual(page.errors, []);
  await sane('loadDocument');
  assert.ok(loaded > 0 && refused > 0, `${loaded} loaded, ${refused} refused`);
});

test('imports past 10,000 curves: refused with the count (path data) or cut to what fits and said (SVG)', async () => {
  const curves = Array.from({ length: 9990 }, (_, i) => ({ id: `c${i + 1}`, keys: [{ p: [i, 0] }, { p: [i, 5] }] }));
  const full = async () => {
    await page.evaluate((cs) => window.app.loadDocument({ format: 'spline-studio', version: 2, curves: cs }), curves);
    return docText();
  };
  // Path data: 30 subpaths are 30 curves, through appendCurves: refused, nothing changed.
  let before = await full();
  const subpaths = Array.from({ length: 30 }, (_, i) => `M${i} 0 L${i} 10`).join(' ');
  const { message } = await importThrough('many.txt', subpaths, 'text/plain');
  assert.equal(message.level, 'error');
  assert.match(message.text, /This would make 10,020 curves; a document holds at most 10,000/);
  assert.match(message.text, /unchanged/);
  assert.equal(await docText(), before);
  // An SVG of 30 paths: refused the same way, or (the SVG importer's choice) the 10 that fit, saying so.
  before = await full();
  const paths = Array.from({ length: 30 }, (_, i) => `<path d="M${i} 0 L${i} 10"/>`).join('');
  const svg = await importThrough('many.svg', `<svg xmlns="http://www.w3.org/2000/svg">${paths}</svg>`, 'image/svg+xml');
  const count = await page.evaluate(() => window.app.getShownDocument().curves.length);
  if (svg.message.level === 'error') {
    assert.match(svg.message.text, /10,020 curves|at most 10,000/);
    assert.equal(await docText(), before);
  } else {
    assert.equal(count, 10_000);
    assert.match(svg.message.text, /20 shapes did not fit.*at most 10,000 curves/s);
  }
  // Ten fit.
  await full();
  const ten = Array.from({ length: 10 }, (_, i) => `M${i} 0 L${i} 10`).join(' ');
  const ok = await importThrough('ten.txt', ten, 'text/plain');
  assert.notEqual(ok.message.level, 'error', ok.message.text);
  assert.equal(await page.evaluate(() => window.app.getShownDocument().curves.length), 10_000);
  // And Ctrl+D on the full document is refused with the same kind of message.
  await page.evaluate(() => window.app.select(window.app.getShownDocument().curves[0].id));
  await page.locator('#overlay').focus();
  const n = await page.evaluate(() => window.__messages.length);
  await page.keyboard.press('Control+d');
  await page.waitForFunction((k) => window.__messages.length > k, n, { timeout: TIME_BOX });
  assert.match((await page.evaluate(() => window.__messages.at(-1))).text, /10,001 curves; a document holds at most 10,000/);
  assert.equal(await page.evaluate(() => window.app.getShownDocument().curves.length), 10_000);
  assert.deepEqual(page.errors, []);
});
