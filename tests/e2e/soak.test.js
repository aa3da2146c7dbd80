// Issue 10, "Nothing lost": a long session in one tab. 10,000 edits through the app's own paths
// (editor actions, commands through Editor.apply, animator keys, undo and redo; some drags with the
// real mouse), 100 play/pause cycles and 50 imports through the Import file input. Afterwards, with
// a forced GC (Chromium started with --js-flags=--expose-gc), the JS heap has grown by a bounded
// amount, window and document hold the listeners they held before (CDP
// DOMDebugger.getEventListeners), and no timer, interval or animation frame is left pending (an
// init script counts them). The measurements are printed.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { toPage } from './util.js';

const EDITS = 10_000, PLAYS = 100, IMPORTS = 50, DRAGS = 40;
// The history keeps 200 documents and the page caches derived data per document: a session may
// hold more than at boot, but not in proportion to what was done. 10,000 edits with a leak of even
// 2 KB each would be 20 MB.
const HEAP_GROWTH_LIMIT = 16 * 1024 * 1024;

/** Counts pending timers, intervals and animation frames (wrapping the page's own functions). */
function countTimers() {
  const pending = { timeout: new Set(), interval: new Set(), frame: new Set() };
  const { setTimeout: st, clearTimeout: ct, setInterval: si, clearInterval: ci, requestAnimationFrame: raf, cancelAnimationFrame: caf } = window;
  window.setTimeout = function (fn, ...rest) {
    const id = st.call(window, typeof fn === 'function' ? (...a) => { pending.timeout.delete(id); fn(...a); } : fn, ...rest);
    pending.timeout.add(id);
    return id;
  };
  window.clearTimeout = (id) => { pending.timeout.delete(id); ct.call(window, id); };
  window.setInterval = function (...args) { const id = si.apply(window, args); pending.interval.add(id); return id; };
  window.clearInterval = (id) => { pending.interval.delete(id); ci.call(window, id); };
  window.requestAnimationFrame = (fn) => { const id = raf.call(window, (t) => { pending.frame.delete(id); fn(t); }); pending.frame.add(id); return id; };
  window.cancelAnimationFrame = (id) => { pending.frame.delete(id); caf.call(window, id); };
  window.__timers = () => ({ timeouts: pending.timeout.size, intervals: pending.interval.size, frames: pending.frame.size });
}

let env, page, cdp;
before(async () => {
  env = await setup({ args: ['--js-flags=--expose-gc'] });
  page = await env.open('', { init: countTimers });
  cdp = await page.context().newCDPSession(page);
  await page.evaluate(() => {
    window.__messages = [];
    window.app.editor.on((what) => { if (what.message) window.__messages.push(what.message); });
  });
});
after(async () => { await env?.close(); });

async function heap() {
  for (let i = 0; i < 3; i++) {
    await page.evaluate(() => window.gc());
    await cdp.send('HeapProfiler.collectGarbage');
  }
  return (await cdp.send('Runtime.getHeapUsage')).usedSize;
}

async function listeners() {
  const out = {};
  for (const name of ['window', 'document']) {
    const { result } = await cdp.send('Runtime.evaluate', { expression: name });
    const { listeners: list } = await cdp.send('DOMDebugger.getEventListeners', { objectId: result.objectId });
    out[name] = list.length;
    out[`${name}Types`] = [...new Set(list.map((l) => l.type))].sort().join(',');
    await cdp.send('Runtime.releaseObject', { objectId: result.objectId });
  }
  return out;
}

/**
 * Waits until the page's own timers are back to `base` (toasts close after up to 15 s), or `ms`
 * has passed; returns the counts then (the caller's assertions report them). The wait's own
 * polling frame is not counted: the wrapper forgets a frame before it runs its callback.
 */
async function settled(base, ms = 30_000) {
  await page.waitForFunction((b) => {
    const now = window.__timers();
    return now.timeouts <= b.timeouts && now.intervals <= b.intervals && now.frames <= b.frames;
  }, base, { timeout: ms }).catch(() => {});
  return page.evaluate(() => window.__timers());
}

const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const SESSION_DOC = {
  format: 'spline-studio', version: 2,
  curves: [
    { id: 'c1', name: 'Leaf', type: 'bezier', closed: true, keys: [{ p: [0, 0], in: [-30, 30], out: [30, -30] }, { p: [200, 0] }, { p: [100, 150], continuity: 'C0' }], style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 } },
    { id: 'c2', name: 'Stem', type: 'catmull-rom', keys: [{ p: [0, 200] }, { p: [100, 260] }, { p: [200, 200] }, { p: [300, 260] }] },
    { id: 'c3', name: 'Wave', type: 'hermite', keys: [{ p: [-200, 0], in: [50, 0], out: [50, 0] }, { p: [-100, 50] }, { p: [-50, -50] }] },
  ],
  scene: { nodes: [{ id: 'n1', name: 'Leaf', shape: { curves: ['c1'] } }] },
  animation: { duration: 2, fps: 30, tracks: [{ id: 't1', node: 'n1', channel: 'rotate', keys: [{ time: 0, value: 0 }, { time: 2, value: 90 }] }] },
};

test('a long session: 10,000 edits, 100 play/pause cycles, 50 imports; bounded heap, no timers or listeners left', { timeout: 600_000 }, async () => {
  const t0 = Date.now();
  await page.evaluate((d) => window.app.loadDocument(d), SESSION_DOC);
  await frame();
  // The baseline: once what the load scheduled (the autosave, the stored view) has run.
  const timers0 = await settled({ timeouts: 0, intervals: 0, frames: 0 }, 8000);
  const heap0 = await heap();
  const listeners0 = await listeners();
  const phases = {};
  let mark = Date.now();
  const phase = (name) => { phases[name] = `${((Date.now() - mark) / 1000).toFixed(1)} s`; mark = Date.now(); };

  // 10,000 edits through the editor's actions and commands, in batches with a frame between (the
  // panels and the canvas redraw as they do for a person), a tenth of them undos and redos.
  const BATCH = 250;
  let made = 0;
  for (let b = 0; b < EDITS / BATCH; b++) {
    made += await page.evaluate(async ([n, seed]) => {
      const C = await import('/src/doc/commands.js');
      const ed = window.app.editor, anim = window.app.animator;
      let s = seed;
      const rand = () => { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648; };
      let done = 0;
      for (let i = 0; i < n; i++) {
        const doc = ed.doc;
        const c = doc.curves[Math.floor(rand() * doc.curves.length)];
        const r = rand();
        if (!c) { ed.apply(C.createCurve(doc, { keys: [[0, 0], [50, 50], [100, 0]] }).doc, 'Add curve'); done++; continue; }
        if (r < 0.3) { ed.select(c.id, [Math.floor(rand() * c.keys.length)]); ed.run('nudge', rand() < 0.5 ? 1 : -1, rand() < 0.5 ? 1 : -1); } else if (r < 0.4) ed.run('undo');
        else if (r < 0.48) ed.run('redo');
        else if (r < 0.55) ed.apply(C.insertKeyAt(doc, c.id, rand()).doc, 'Add key');
        else if (r < 0.62 && c.keys.length > 3) ed.apply(C.deleteKeys(doc, c.id, [Math.floor(rand() * c.keys.length)]).doc, 'Delete key');
        else if (r < 0.68) ed.apply(C.setCurveProps(doc, c.id, { style: { width: 1 + Math.floor(rand() * 5) } }), 'Width');
        else if (r < 0.72 && doc.curves.length < 12) { ed.select(c.id); ed.run('duplicate'); } else if (r < 0.76 && doc.curves.length > 3) { ed.select(c.id); ed.run('delete'); } else if (r < 0.82) {
          anim.setTime(Math.floor(rand() * 60) / 30);
          ed.selectNode(doc.scene.nodes[0]?.id ?? null);
          ed.run('anim.addKey');
        } else if (r < 0.9) ed.apply(C.moveKeys(doc, c.id, c.keys.map((_, k) => k), [rand() * 4 - 2, rand() * 4 - 2]), 'Move');
        else ed.apply(C.setKeyPosition(doc, c.id, 0, [Math.round(rand() * 300), Math.round(rand() * 300)]), 'Move key');
        done++;
      }
      await new Promise((r) => requestAnimationFrame(() => r()));
      return done;
    }, [BATCH, 1 + b]);
  }
  assert.equal(made, EDITS);
  phase('edits');

  // Drags with the real mouse: the first key of the Stem curve, back and forth.
  await page.evaluate((d) => window.app.loadDocument(d), SESSION_DOC);
  await page.locator('button[data-tool="select"]').click();
  for (let i = 0; i < DRAGS; i++) {
    const p = await page.evaluate(() => window.app.getDocument().curves[1].keys[0].p);
    const [x, y] = await toPage(page, p);
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let k = 1; k <= 4; k++) await page.mouse.move(x + (i % 2 ? -5 : 5) * k, y + 3 * k);
    await page.mouse.up();
  }
  const moved = await page.evaluate(() => window.app.undoDepth());
  assert.ok(moved >= DRAGS * 0.9, `${moved} drags were undo entries`);
  phase('drags');

  // Play and pause.
  for (let i = 0; i < PLAYS; i++) {
    await page.evaluate(async () => {
      window.app.play();
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      window.app.pause();
    });
  }
  assert.equal(await page.evaluate(() => window.app.isPlaying()), false);
  phase('play/pause');

  // Imports through the file input: documents (replacing) and SVG paths (adding), alternately.
  const svg = (i) => `<svg xmlns="http://www.w3.org/2000/svg"><path d="M${i} 0 C ${i} 40 ${i + 40} 40 ${i + 40} 0" fill="none" stroke="#f00"/></svg>`;
  for (let i = 0; i < IMPORTS; i++) {
    const name = `soak-${i}.${i % 2 ? 'svg' : 'json'}`;
    const n = await page.evaluate(() => window.__messages.length);
    const text = i % 2 ? svg(i) : JSON.stringify(SESSION_DOC);
    await page.setInputFiles('#file-input', { name, mimeType: i % 2 ? 'image/svg+xml' : 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(([k, f]) => window.__messages.slice(k).some((m) => m.text.includes(f)), [n, name], { timeout: 30_000 });
    const m = await page.evaluate(([k, f]) => window.__messages.slice(k).find((x) => x.text.includes(f)), [n, name]);
    assert.notEqual(m.level, 'error', m.text);
  }
  phase('imports');

  await frame();
  const timers1 = await settled(timers0);
  const heap1 = await heap();
  const listeners1 = await listeners();
  const growth = heap1 - heap0;
  const report = {
    heapBefore: `${(heap0 / 1048576).toFixed(1)} MiB`, heapAfter: `${(heap1 / 1048576).toFixed(1)} MiB`, growth: `${(growth / 1048576).toFixed(2)} MiB`,
    timersBefore: timers0, timersAfter: timers1, listenersBefore: listeners0, listenersAfter: listeners1,
    history: await page.evaluate(() => window.app.undoDepth()), phases, total: `${((Date.now() - t0) / 1000).toFixed(0)} s`,
  };
  console.log(`soak: ${JSON.stringify(report, null, 1)}`);

  assert.ok(growth < HEAP_GROWTH_LIMIT, `the heap grew by ${(growth / 1048576).toFixed(1)} MiB`);
  assert.deepEqual({ window: listeners1.window, document: listeners1.document }, { window: listeners0.window, document: listeners0.document }, 'listeners on window and document');
  assert.equal(listeners1.windowTypes, listeners0.windowTypes);
  assert.ok(timers1.intervals <= timers0.intervals, `intervals left: ${timers1.intervals} (before ${timers0.intervals})`);
  assert.ok(timers1.timeouts <= timers0.timeouts, `timeouts left: ${timers1.timeouts} (before ${timers0.timeouts})`);
  assert.ok(timers1.frames <= timers0.frames, `animation frames pending: ${timers1.frames} (before ${timers0.frames})`);
  assert.deepEqual(page.errors, []);
});
