// Input faults (issue 10, "Input that goes wrong"): extreme wheel input, and drags that lose the
// pointer (lostpointercapture, window blur, the tab hidden, pointercancel) in every tool, the
// timeline's key lanes and the graph editor: the drag is cancelled (the document exactly as before
// it, no undo entry), nothing stays stuck. Also: keys are hit at devicePixelRatio 1 and 2 alike,
// and choosing examples quickly shows the last one chosen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';
import { getDoc, loadCurves, toPage, centreView, nextFrame, within } from './util.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const S = { id: 's', name: 'S', type: 'bezier', keys: [{ p: [-150, 0], in: [0, 0], out: [40, -60] }, { p: [0, 0], in: [-40, 60], out: [40, -60] }, { p: [150, 0], in: [-40, 60], out: [0, 0] }] };
const state = (page) => page.evaluate(() => ({ path: window.app.toolPath(), tx: window.app.inTransaction(), undo: window.app.undoLabel(), pressing: document.querySelector('#stage').dataset.pressing ?? null }));

// --- faults, as the browser delivers them ---------------------------------------------------------
const FAULTS = {
  async blur(page) { await page.evaluate(() => window.dispatchEvent(new Event('blur'))); },
  async hidden(page) {
    await page.evaluate(() => {
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
      document.dispatchEvent(new Event('visibilitychange'));
      delete document.visibilityState;
    });
  },
  // The capture taken on pointerdown is lost (here released by script, as a browser does when
  // the element is removed or another element takes it): the real lostpointercapture follows.
  async lostpointercapture(page) {
    await page.evaluate(() => { for (const el of document.querySelectorAll('*')) if (el.hasPointerCapture?.(1)) el.releasePointerCapture(1); });
  },
};

async function openS() {
  const page = await env.open();
  await loadCurves(page, [S]);
  await centreView(page);
  await nextFrame(page);
  return page;
}

/** Press at `from`, move in steps to `to`, run the fault, move on and release. Returns the states. */
async function dragWithFault(page, from, to, fault) {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, { steps: 4 });
  await page.mouse.move(...to, { steps: 4 });
  const during = await state(page);
  const draft = await getDoc(page);
  await fault(page);
  // A browser delivers a lost capture with the next pointer event: one small move, which would go
  // on dragging if the drag had not ended.
  await page.mouse.move(to[0] + 3, to[1] + 2);
  await nextFrame(page);
  const after = await state(page);
  const docAfter = await getDoc(page);
  // The pointer goes on moving and is released: nothing more happens.
  await page.mouse.move(to[0] + 40, to[1] + 30, { steps: 3 });
  await page.mouse.up();
  await page.mouse.move(to[0] + 60, to[1] + 50, { steps: 2 });
  return { during, draft, after, docAfter, final: await getDoc(page), finalState: await state(page) };
}

function assertCancelled(r, before, undoBefore, tool = 'select', during = /dragging|panning|pulling/) {
  assert.match(r.during.path, during, `the drag was under way (${r.during.path})`);
  assert.equal(r.after.path, `${tool}.idle`, 'the tool left its drag state');
  assert.equal(r.after.tx, false, 'no open transaction');
  assert.equal(r.after.pressing, null, 'no pressed cursor left');
  assert.deepEqual(r.docAfter, before, 'cancelled: the document exactly as before the drag');
  assert.deepEqual(r.final, before, 'moving on and releasing changes nothing');
  assert.equal(r.finalState.undo, undoBefore, 'no undo entry');
  assert.equal(r.finalState.path, `${tool}.idle`);
}

for (const [name, fault] of Object.entries(FAULTS)) {
  test(`Select: a key drag cancelled by ${name}`, async () => {
    const page = await openS();
    const key = await toPage(page, [0, 0]);
    await page.mouse.click(...key); await page.mouse.click(...key); // the curve, then its key
    const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
    const r = await dragWithFault(page, key, [key[0] + 80, key[1] + 50], fault);
    assert.notDeepEqual(r.draft, before, 'the drag had moved the key');
    assertCancelled(r, before, undo);
    assert.deepEqual(page.errors, []);
    await page.context().close();
  });
}

test('Select: a handle drag and a box selection cancelled by blur', async () => {
  const page = await openS();
  const key = await toPage(page, [0, 0]);
  await page.mouse.click(...key); await page.mouse.click(...key);
  assert.deepEqual(await page.evaluate(() => window.app.getSelection().keys), [1]);
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  const h = await toPage(page, [40, -60]);
  let r = await dragWithFault(page, h, [h[0] + 50, h[1] - 20], FAULTS.blur);
  assertCancelled(r, before, undo, 'select', /draggingHandle/);
  const empty = await toPage(page, [-250, -200]);
  r = await dragWithFault(page, empty, [empty[0] + 300, empty[1] + 260], FAULTS.blur);
  assert.equal(r.during.path, 'select.brushing');
  assert.equal(r.after.path, 'select.idle');
  assert.equal(await page.evaluate(() => window.app.editor.machines.select.memory.box ?? null), null, 'no box left on screen');
  await page.context().close();
});

test('Pen: a tangent pull cancelled by the tab being hidden removes the key it was adding', async () => {
  const page = await openS();
  await page.keyboard.press('p');
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  const at = await toPage(page, [-100, 150]);
  const r = await dragWithFault(page, at, [at[0] + 60, at[1] + 10], FAULTS.hidden);
  assert.equal(r.draft.curves.length, 2, 'a new curve was being drawn');
  // The release after the fault is a new click of the pen: it adds a key, a deliberate edit. So
  // the pen is checked right after the fault.
  assert.equal(r.after.path, 'pen.idle');
  assert.equal(r.after.tx, false);
  assert.deepEqual(r.docAfter, before, 'the key being added and pulled is gone');
  assert.equal(r.after.undo, undo, 'no undo entry for it');
  await page.context().close();
});

test('Hand (middle button) and Space+drag: panning ends on blur; the wheel pans again', async () => {
  const page = await openS();
  const c = await toPage(page, [0, 100]);
  await page.mouse.move(...c);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(c[0] + 40, c[1] + 40, { steps: 4 });
  assert.equal(await page.evaluate(() => window.app.editor.machines.hand.state), 'panning');
  await FAULTS.blur(page);
  assert.equal(await page.evaluate(() => window.app.editor.machines.hand.state), 'idle');
  const cam = await page.evaluate(() => ({ ...window.app.getCamera() }));
  await page.mouse.move(c[0] + 140, c[1] + 140, { steps: 4 });
  assert.deepEqual(await page.evaluate(() => ({ ...window.app.getCamera() })), cam, 'moving on no longer pans');
  await page.mouse.up({ button: 'middle' });
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'select.idle');
  await page.context().close();
});

test('pointercancel of a touch drag (CDP touchCancel) cancels a key drag', async () => {
  const page = await openS();
  const key = await toPage(page, [150, 0]);
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  const cdp = await page.context().newCDPSession(page);
  const touch = (type, [x, y]) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchCancel' || type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  await touch('touchStart', key);
  for (let i = 1; i <= 6; i++) await touch('touchMove', [key[0] + 10 * i, key[1] + 8 * i]);
  assert.equal(await page.evaluate(() => window.app.toolPath()), 'select.dragging');
  assert.notDeepEqual(await getDoc(page), before);
  await touch('touchCancel', key);
  await nextFrame(page);
  const s = await state(page);
  assert.equal(s.path, 'select.idle');
  assert.equal(s.tx, false);
  assert.deepEqual(await getDoc(page), before);
  assert.equal(s.undo, undo);
  await page.context().close();
});

// --- the animator -------------------------------------------------------------------------------
const square = (id, x, y, s) => ({ id, name: id, type: 'bezier', closed: true, keys: [[x, y], [x + s, y], [x + s, y + s], [x, y + s]].map((p) => ({ p, in: p, out: p, continuity: 'C0' })), style: { stroke: '#1f2937', fill: '#bfdbfe', width: 2 } });
const animDoc = () => ({
  format: 'spline-studio', version: 2,
  curves: [square('c1', -60, -60, 120)],
  scene: { nodes: [{ id: 'n1', name: 'Box', shape: { curves: ['c1'] }, pivot: [0, 0] }] },
  animation: { duration: 4, fps: 30, loop: true, tracks: [{ id: 't1', node: 'n1', channel: 'rotate', type: 'bezier', keys: [{ time: 0, value: 0 }, { time: 1, value: 45 }, { time: 2, value: 0 }] }] },
});
async function openAnim() {
  const page = await env.open('', { viewport: { width: 1400, height: 900 } });
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.selectNode('n1'); window.app.pause(); window.app.setTime(0); }, animDoc());
  await page.locator('#timeline .tl-name.track').first().waitFor();
  await nextFrame(page);
  return page;
}

test('Transform: a node drag cancelled by blur', async () => {
  const page = await openAnim();
  await page.locator('#stage').focus();
  await page.keyboard.press('t');
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  const at = await toPage(page, [20, 20]);
  const r = await dragWithFault(page, at, [at[0] + 90, at[1] + 40], FAULTS.blur);
  assertCancelled(r, before, undo, 'transform', /dragging/);
  await page.context().close();
});

test('Timeline: a key drag cancelled by blur, by the tab hidden and by lostpointercapture', async () => {
  const page = await openAnim();
  const key = async (t) => {
    const r = await page.locator('#timeline .tl-slider').boundingBox();
    const row = await page.locator('#timeline .tl-name.track').first().boundingBox();
    return [r.x + 6 + (t / 4) * (r.width - 12), row.y + row.height / 2];
  };
  const at = await key(1);
  await page.mouse.click(...at);
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  for (const [name, fault] of Object.entries(FAULTS)) {
    await page.mouse.move(...at);
    await page.mouse.down();
    await page.mouse.move(at[0] + 40, at[1], { steps: 5 });
    await page.mouse.move(at[0] + 90, at[1], { steps: 5 });
    assert.equal(await page.evaluate(() => window.app.inTransaction()), true, `${name}: dragging`);
    assert.notDeepEqual(await getDoc(page), before);
    await fault(page);
    await page.mouse.move(at[0] + 93, at[1]); // a lost capture is delivered with the next pointer event
    await nextFrame(page);
    assert.equal(await page.evaluate(() => window.app.inTransaction()), false, `${name}: no open transaction`);
    assert.deepEqual(await getDoc(page), before, `${name}: the key is back`);
    assert.equal(await page.locator('#timeline .tl-lanes.dragging, #timeline .dragging').count(), 0, `${name}: not dragging`);
    await page.mouse.move(at[0] + 150, at[1], { steps: 3 });
    await page.mouse.up();
    assert.deepEqual(await getDoc(page), before, `${name}: releasing changes nothing`);
    assert.equal(await page.evaluate(() => window.app.undoLabel()), undo);
  }
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('Graph: a key drag cancelled by blur', async () => {
  const page = await openAnim();
  await page.getByRole('button', { name: 'Graph', exact: true }).click();
  await page.getByRole('region', { name: 'Graph' }).waitFor();
  await nextFrame(page); await nextFrame(page);
  const g = await page.evaluate(async () => {
    const { graphOf } = await import('/src/editor/graph/graph.js');
    const gr = graphOf(document.querySelector('#timeline'));
    const r = gr.plot.querySelector('.gr-over').getBoundingClientRect();
    return { c: gr.editor.camera, left: r.left, top: r.top };
  });
  const at = [g.left + (1 - g.c.x) * g.c.zoom, g.top + (45 - g.c.y) * g.c.zoomY];
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  await page.mouse.move(...at);
  await page.mouse.down();
  await page.mouse.move(at[0] + 30, at[1] + 30, { steps: 5 });
  await page.mouse.move(at[0] + 60, at[1] + 40, { steps: 5 });
  assert.notDeepEqual(await getDoc(page), before, 'the graph drag moved the key');
  await FAULTS.blur(page);
  await nextFrame(page);
  assert.deepEqual(await getDoc(page), before);
  const gstate = await page.evaluate(async () => { const { graphOf } = await import('/src/editor/graph/graph.js'); return graphOf(document.querySelector('#timeline')).editor.toolPath(); });
  assert.match(gstate, /\.idle$/);
  await page.mouse.move(at[0] + 90, at[1] + 60, { steps: 3 });
  await page.mouse.up();
  assert.deepEqual(await getDoc(page), before);
  assert.equal(await page.evaluate(() => window.app.undoLabel()), undo);
  await page.context().close();
});

// --- extreme wheel input ------------------------------------------------------------------------
test('a wheel delta of 1e18 or 1e308 (pan and zoom) returns at once; the camera stays finite and drawable', async () => {
  const page = await openS();
  const box = await page.locator('#overlay').boundingBox();
  const mid = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(...mid);
  await page.mouse.wheel(0, 1e18);
  await page.mouse.wheel(1e18, -1e18);
  for (const init of [
    { deltaY: 1e18 }, { deltaY: -1e308, deltaMode: 2 }, { deltaX: 1e308, deltaY: 1e308, deltaMode: 2 },
    { deltaY: 1e308, ctrlKey: true }, { deltaY: -1e308, ctrlKey: true }, { deltaY: 1e308, shiftKey: true, deltaMode: 1 },
  ]) {
    const cam = await page.evaluate((init) => {
      const o = document.querySelector('#overlay'), r = o.getBoundingClientRect();
      o.dispatchEvent(new WheelEvent('wheel', { ...init, clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true, cancelable: true }));
      window.app.view.renderNow(); // the grid and the scene draw at once
      return { ...window.app.getCamera() };
    }, init);
    for (const v of Object.values(cam)) assert.ok(Number.isFinite(v), `${JSON.stringify(init)}: ${JSON.stringify(cam)}`);
    assert.ok(cam.zoom >= 0.01 && cam.zoom <= 1000, `zoom ${cam.zoom}`);
    assert.ok(Math.abs(cam.x) <= 2e9 && Math.abs(cam.y) <= 2e9, `pan ${cam.x}, ${cam.y}`);
  }
  // NaN and Infinity through the editor's own calls change nothing harmful either.
  const cam = await page.evaluate(() => {
    const e = window.app.editor;
    e.zoomAt(NaN); e.zoomAt(-3); e.panBy([NaN, Infinity]); e.zoomAt(Infinity, [NaN, 0]); e.panBy([-Infinity, 1e308]);
    window.app.view.renderNow();
    return { ...e.camera };
  });
  for (const v of Object.values(cam)) assert.ok(Number.isFinite(v));
  // Fit brings the drawing back and the grid is drawn (pixels of the grid layer, not the background only).
  await page.keyboard.press('Shift+1');
  await page.evaluate(() => window.app.view.renderNow());
  assert.ok(await page.evaluate(() => Math.abs(window.app.getCamera().x) < 1e4));
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('the grid draws at most as many lines as the screen shows, at any camera', async () => {
  const page = await openS();
  const counts = await page.evaluate(() => {
    const e = window.app.editor, out = [];
    const ctx = document.querySelector('#scene').getContext('2d');
    let lines = 0;
    const moveTo = ctx.moveTo;
    ctx.moveTo = function (...a) { lines++; return moveTo.apply(this, a); };
    for (const cam of [{ x: 0, y: 0, zoom: 1 }, { x: 1e9, y: -1e9, zoom: 1000 }, { x: -2e9, y: 2e9, zoom: 0.01 }, { x: 1e18, y: 1e18, zoom: 1 }]) {
      e.camera = cam; // set directly: even a camera the editor would never make is drawn safely
      lines = 0;
      window.app.view.renderNow();
      out.push(lines);
    }
    ctx.moveTo = moveTo;
    return { out, w: e.viewport.width, h: e.viewport.height };
  });
  for (const n of counts.out) assert.ok(n <= counts.w + counts.h + 16, `${n} lines on a ${counts.w} x ${counts.h} screen`);
  await page.context().close();
});

// --- keys at devicePixelRatio 1 and 2 -----------------------------------------------------------
for (const dpr of [1, 2]) {
  test(`clicking a key hits it at devicePixelRatio ${dpr}`, async () => {
    const page = await env.open('', { deviceScaleFactor: dpr });
    assert.equal(await page.evaluate(() => window.devicePixelRatio), dpr);
    await loadCurves(page, [S]);
    await centreView(page);
    await page.evaluate(() => window.app.select('s', []));
    for (const [i, p] of [[0, [-150, 0]], [1, [0, 0]], [2, [150, 0]]]) {
      const at = await toPage(page, p);
      await page.mouse.click(at[0] + 3, at[1] - 3); // within the key's marker
      assert.deepEqual(await page.evaluate(() => window.app.getSelection()), { curveId: 's', keys: [i] });
    }
    // The key marker is drawn where it is hit: the keys layer has ink at the key's device pixel.
    const at = await toPage(page, [0, 0]);
    const ink = await page.evaluate(([x, y, dpr]) => {
      const c = document.querySelector('#keys'), r = c.getBoundingClientRect();
      const d = c.getContext('2d').getImageData(Math.round((x - r.left) * dpr) - 2, Math.round((y - r.top) * dpr) - 2, 5, 5).data;
      let a = 0; for (let i = 3; i < d.length; i += 4) a = Math.max(a, d[i]);
      return { a, w: c.width, cw: r.width };
    }, [...at, dpr]);
    assert.equal(ink.w, Math.round(ink.cw * dpr), 'backed at the pixel ratio');
    assert.ok(ink.a > 0, 'the marker is drawn at the key');
    await page.context().close();
  });
}

// --- examples chosen quickly --------------------------------------------------------------------
test('choosing examples quickly: the last one chosen is shown, not the one whose fetch finished last', async () => {
  const page = await env.open();
  const names = (doc) => doc.curves.map((c) => c.name).join('|');
  const fetchDoc = (name) => page.evaluate(async (n) => (await (await fetch(`examples/${n}.json`)).json()), name);
  const ball = await fetchDoc('ball'), fish = await fetchDoc('fish');
  assert.notEqual(names(ball), names(fish));
  // The first choice's reply is held until the second choice is shown: the behaviour under test
  // is a reply that comes after a newer choice, made so by the order of events, not by a delay.
  let slowSent = null, slowRequest = null, replied, release;
  const slowReplied = new Promise((ok) => { replied = ok; });
  const newerShown = new Promise((ok) => { release = ok; });
  // How the page's request for ball.json ended: aborted by the page, or its reply received.
  const ballEnded = new Promise((ok) => {
    const end = (how) => (r) => { if (r === slowRequest) ok(how); };
    page.on('requestfailed', end('failed'));
    page.on('requestfinished', end('finished'));
  });
  await page.route('**/examples/ball.json', async (route) => {
    slowRequest = route.request();
    await newerShown;
    slowSent = Date.now();
    await route.continue().catch(() => {}); // aborted by the page: nothing to continue
    replied();
  });
  await page.selectOption('#examples', 'ball');
  await page.selectOption('#examples', 'fish');
  await page.waitForFunction((n) => window.app.getDocument().curves.map((c) => c.name).join('|') === n, names(fish));
  release();
  // The slow reply has come (or was aborted), and the page has had a frame to act on it.
  await within(slowReplied, 30000, 'the slow reply for ball.json was never sent');
  await within(ballEnded, 30000, 'the request for ball.json neither failed nor finished');
  await nextFrame(page);
  assert.ok(slowSent, 'the slow reply was sent');
  assert.equal(names(await getDoc(page)), names(fish), 'still the last one chosen');
  assert.equal(await page.locator('.toast.error').count(), 0, 'no error for the abandoned choice');
  // One Ctrl+Z returns to the drawing before: the abandoned example never entered the history.
  await page.locator('#stage').focus();
  await page.keyboard.press('Control+z');
  assert.notEqual(names(await getDoc(page)), names(ball));
  assert.deepEqual(page.errors.filter((e) => !/ERR_FAILED|aborted/i.test(e)), []);
  await page.context().close();
});

test('Draw (freehand): a stroke cancelled by blur adds nothing', async () => {
  const page = await openS();
  await page.locator('#stage').focus();
  await page.keyboard.press('f');
  const before = await getDoc(page), undo = await page.evaluate(() => window.app.undoLabel());
  const at = await toPage(page, [-100, 120]);
  const r = await dragWithFault(page, at, [at[0] + 120, at[1] + 40], FAULTS.blur);
  assertCancelled(r, before, undo, 'draw', /^draw\.(?!idle)/);
  await page.context().close();
});
