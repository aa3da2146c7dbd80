// Issue 20, defect 4: the Lottie and animated-SVG exports of a long animation froze the page
// (3,600 s at 240 fps: 20-24 s). Past LONG_FRAMES frames they run in a worker with the export
// dialog's progress and Cancel: here a 10-minute animation at 60 fps whose scale is baked to a
// keyframe a frame, through the Export animation menu with the mouse. Cancel writes nothing;
// the next export writes every keyframe; and the page keeps painting frames meanwhile.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup } from './harness.js';

let env, app;
before(async () => {
  env = await setup();
  app = await env.open();
  await app.evaluate(async () => {
    const doc = JSON.parse(await (await fetch('/examples/ball.json')).text());
    const node = doc.scene.nodes[0];
    // Scale x steps, scale y eases: Lottie's two scale dimensions share keyframes, so the scale is
    // baked to one keyframe a frame (36,001 of them); so is the animated SVG's.
    doc.animation.tracks = doc.animation.tracks.filter((t) => !t.channel.startsWith('scale'));
    doc.animation.tracks.push(
      { id: 'sx', node: node.id, channel: 'scale.x', type: 'step', extrapolate: 'loop', keys: [{ time: 0, value: 1 }, { time: 0.5, value: 1.5 }, { time: 1, value: 1 }] },
      { id: 'sy', node: node.id, channel: 'scale.y', type: 'linear', extrapolate: 'pingpong', keys: [{ time: 0, value: 1 }, { time: 0.7, value: 1.3 }] },
    );
    doc.animation.duration = 600;
    doc.animation.fps = 60;
    window.app.loadDocument(doc);
  });
});
after(async () => { await env?.close(); });

async function exportVia(name) {
  await app.click('#export-menu .menu-button');
  await app.getByRole('menuitem', { name }).click();
}

test('Export Lottie of 36,001 frames: progress in the dialog, Cancel writes nothing, the page keeps painting', async () => {
  await app.evaluate(() => { window.__frames = 0; const tick = () => { window.__frames++; window.__raf = requestAnimationFrame(tick); }; tick(); });
  let downloaded = false;
  app.on('download', () => { downloaded = true; });
  await exportVia('Export Lottie');
  const bar = app.getByRole('progressbar', { name: 'Exporting Lottie' });
  await bar.waitFor();
  // The worker reports the frames it has posed.
  await app.waitForFunction(() => Number(document.querySelector('.export-dialog [role=progressbar]')?.getAttribute('aria-valuenow')) > 0, null, { polling: 50 });
  const painted = await app.evaluate(() => window.__frames);
  await app.waitForFunction((n) => window.__frames > n + 5, painted, { polling: 20 }); // the page is not frozen
  await app.getByRole('button', { name: 'Cancel' }).click();
  await app.locator('.toast', { hasText: 'Export cancelled: no file was written.' }).waitFor();
  assert.equal(await bar.isVisible(), false, 'the dialog closed');
  assert.equal(downloaded, false);
  app.removeAllListeners('download');
});

test('Export Lottie and Export animated SVG of 36,001 frames run to the end and write every frame', async () => {
  await exportVia('Export Lottie');
  const download = await app.waitForEvent('download', { timeout: 300_000 });
  assert.equal(download.suggestedFilename(), 'drawing.lottie.json');
  const json = JSON.parse(await readFile(await download.path(), 'utf8'));
  assert.equal(json.op, 36000);
  const layer = json.layers.find((l) => l.ks?.s?.a === 1);
  assert.ok(layer, 'a layer with an animated scale');
  assert.equal(layer.ks.s.k.length >= 36000, true, `${layer.ks.s.k.length} scale keyframes`);
  await app.locator('.toast', { hasText: 'Exported drawing.lottie.json' }).waitFor();

  await exportVia('Export animated SVG');
  const svg = await app.waitForEvent('download', { timeout: 300_000 });
  assert.equal(svg.suggestedFilename(), 'drawing.animated.svg');
  const text = await readFile(await svg.path(), 'utf8');
  assert.match(text, /^<svg|^<\?xml/);
  assert.ok(text.length > 100_000, `${text.length} bytes`);
  assert.deepEqual(app.errors, []);
});
