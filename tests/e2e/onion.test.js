// Onion skin (issue 15.8): ghosts lie UNDER the current frame, tinted (red before, green after),
// fading with their distance from the playhead; the frames before and after and their step are
// set in a popover beside the Onion skin toggle, by keyboard, and kept with the view. Pixels of
// the stage as seen: a screenshot of it, every layer included.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup } from './harness.js';

let env;
before(async () => { env = await setup(); });
after(async () => { await env?.close(); });

const circle = (id, r, fill) => {
  const k = 0.5523 * r, dirs = [[1, 0], [0, 1], [-1, 0], [0, -1]];
  return { id, name: id, type: 'bezier', closed: true, hidden: false, style: { stroke: 'none', fill, width: 0 },
    keys: dirs.map(([dx, dy]) => { const p = [dx * r, dy * r], t = [-dy * k, dx * k]; return { p, in: [p[0] - t[0], p[1] - t[1]], out: [p[0] + t[0], p[1] + t[1]], continuity: 'C1' }; }) };
};
const node = (id, curve, translate, parent = null) => ({ id, name: id, parent, hidden: false, shape: { curves: [curve], fillRule: null },
  pivot: [0, 0], translate, rotate: 0, scale: [1, 1], opacity: 1 });
const WALL = { id: 'wall', name: 'Wall', type: 'catmull-rom', closed: true, hidden: false, style: { stroke: 'none', fill: '#f1f5f9', width: 0 },
  keys: [[0, 0], [800, 0], [800, 400], [0, 400]].map((p) => ({ p, continuity: 'C0' })) };
// A light-blue ball moving right 10 units a frame (30 fps): at 1 s it is at x = 400. With
// `scene`: a wall behind it (a free curve drawn first) and a dark spot on it (a child node).
const BALL = (r, scene = false) => ({
  format: 'spline-studio', version: 2,
  curves: [...(scene ? [WALL] : []), circle('body', r, '#bfdbfe'), ...(scene ? [circle('spot', 8, '#1e3a8a')] : [])],
  scene: { width: 800, height: 400, background: '#ffffff', nodes: [node('ball', 'body', [100, 200]), ...(scene ? [node('spot', 'spot', [20, 0], 'ball')] : [])] },
  animation: { duration: 2, fps: 30, loop: false, tracks: [{ id: 'bx', node: 'ball', channel: 'translate.x', type: 'linear', extrapolate: 'hold',
    keys: [{ time: 0, value: 100, continuity: 'C0' }, { time: 2, value: 700, continuity: 'C0' }] }] },
});

async function open(r, scene = false, renderer = 'auto') {
  const page = await env.open(`?renderer=${renderer}`, { viewport: { width: 1280, height: 800 } });
  await page.evaluate((d) => { window.app.loadDocument(d); window.app.pause(); window.app.setTime(1); }, BALL(r, scene));
  if (await page.getByRole('button', { name: 'Grid', exact: true }).getAttribute('aria-pressed') === 'true') await page.getByRole('button', { name: 'Grid', exact: true }).click();
  return page;
}

/**
 * RGB of the stage as a person sees it at world points: a screenshot of it (every canvas layer
 * and what lies over them), decoded in the page.
 */
async function seen(page, points) {
  await page.evaluate(() => window.app.view.renderNow());
  const stage = page.locator('#stage'), box = await stage.boundingBox();
  const png = (await stage.screenshot()).toString('base64');
  return page.evaluate(async ({ png, pts, box }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${png}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    return pts.map((p) => {
      const [x, y] = window.app.worldToScreen(p);
      return Array.from(ctx.getImageData(Math.round(x - box.x), Math.round(y - box.y), 1, 1).data).slice(0, 3);
    });
  }, { png, pts: points, box });
}

const BLUE = [191, 219, 254];
const reddish = ([r, g, b]) => r > g + 10 && r > b;
const greenish = ([r, g, b]) => g > r + 10 && g > b;
const white = (c) => c.every((v) => v === 255);
const strength = (c) => 3 * 255 - c[0] - c[1] - c[2]; // how far from the white page

for (const renderer of ['canvas2d', 'webgl2']) test(`ghosts go under the current frame (${renderer}): its fill is exact where ghosts overlap it; they show tinted around it`, async () => {
  const page = await open(40, false, renderer);
  assert.equal(await page.evaluate(() => window.app.rendererBackend()), renderer);
  const onion = page.getByRole('button', { name: 'Onion skin', exact: true });
  const points = [[400, 200], [425, 200], [375, 195], [446, 200], [354, 200], [520, 200]];
  const off = await seen(page, points);
  for (const c of off.slice(0, 3)) assert.deepEqual(c, BLUE, 'the current frame without ghosts');
  await onion.click();
  assert.equal(await onion.getAttribute('aria-pressed'), 'true');
  const on = await seen(page, points);
  for (const [i, c] of on.slice(0, 3).entries()) assert.deepEqual(c, BLUE, `the current frame's fill is exact over the ghosts at ${points[i]}: ${c}`);
  assert.ok(greenish(on[3]), `a later frame's ghost shows green just past the ball: ${on[3]}`);
  assert.ok(reddish(on[4]), `an earlier frame's ghost shows red just before it: ${on[4]}`);
  assert.ok(white(on[5]), `no ghost beyond the three frames after: ${on[5]}`);
  assert.deepEqual(page.errors, []);
});

test('a hierarchy\'s ghosts go under all of its current frame (a child\'s too) and over what is drawn before it (a wall)', async () => {
  const page = await open(40, true);
  await page.getByRole('button', { name: 'Onion skin', exact: true }).click();
  const WALL_RGB = [241, 245, 249], SPOT = [30, 58, 138];
  // The spot is at 420 now, at 430 a frame later: (434, 200) is the ball's, under the spot's ghost.
  const [ball, underSpotGhost, spot, past, before, wall] = await seen(page, [[400, 200], [434, 200], [420, 200], [446, 200], [354, 200], [600, 120]]);
  assert.deepEqual(ball, BLUE);
  assert.deepEqual(underSpotGhost, BLUE, `the child's ghost does not tint its parent's current frame: ${underSpotGhost}`);
  assert.deepEqual(spot, SPOT);
  assert.ok(greenish(past) && !past.every((v, i) => v === WALL_RGB[i]), `the ghosts show over the wall drawn before the ball: ${past}`);
  assert.ok(reddish(before), `and the earlier ones: ${before}`);
  assert.deepEqual(wall, WALL_RGB);
  // With the spot selected, only it is ghosted (under itself; over the ball, which is drawn
  // before it and is not in the selected hierarchy): none of the ball's.
  await page.evaluate(() => window.app.selectNode('spot'));
  const [nearBall, spotBefore, spotNow] = await seen(page, [[455, 215], [400, 200], [420, 200]]);
  assert.deepEqual(nearBall, WALL_RGB, `no ghost of the ball with the spot selected: ${nearBall}`);
  assert.ok(reddish(spotBefore) || spotBefore[2] < BLUE[2] - 20, `the spot's ghost two frames before shows on the ball: ${spotBefore}`);
  assert.deepEqual(spotNow, SPOT);
  assert.deepEqual(page.errors, []);
});

test('Onion skin settings: frames before, after and step by keyboard; ghosts fade with distance; kept with the view after a reload', async () => {
  const page = await open(12);
  await page.getByRole('button', { name: 'Onion skin', exact: true }).click();
  // Step 1: ghosts 10 units apart overlap; with step 3 they stand 30 apart, each alone.
  const settings = page.getByRole('button', { name: 'Onion settings' });
  assert.equal(await settings.getAttribute('aria-expanded'), 'false');
  await settings.focus();
  await page.keyboard.press('Enter');
  const dialog = page.getByRole('dialog', { name: 'Onion settings' });
  await dialog.waitFor();
  assert.equal(await settings.getAttribute('aria-expanded'), 'true');
  const before = dialog.getByRole('spinbutton', { name: 'Frames before' });
  assert.ok(await before.evaluate((el) => el === document.activeElement), 'the first field has the focus');
  assert.equal(await before.inputValue(), '3');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('1');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('4');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('3');
  await page.keyboard.press('Enter');
  assert.deepEqual(await page.evaluate(() => { const o = window.app.animator.onion; return [o.before, o.after, o.step]; }), [1, 4, 3]);
  // A value out of range is refused with a message and the field shows the value in use.
  await page.keyboard.press('Control+a');
  await page.keyboard.type('0');
  await page.keyboard.press('Enter');
  await page.locator('.toast', { hasText: 'Frame step must be a whole number from 1 to 60' }).waitFor();
  assert.equal(await dialog.getByRole('spinbutton', { name: 'Frame step' }).inputValue(), '3');
  assert.equal(await page.evaluate(() => window.app.animator.onion.step), 3);
  await page.keyboard.press('Escape');
  await dialog.waitFor({ state: 'hidden' });
  assert.ok(await settings.evaluate((el) => el === document.activeElement), 'Esc gives the focus back to the settings button');
  assert.equal(await settings.getAttribute('aria-expanded'), 'false');

  // Ghost centres: 400 -/+ 30 k. One frame before, four after, each fainter than the one before it.
  const at = (dx) => [400 + dx, 200];
  const px = await seen(page, [at(-30), at(-60), at(30), at(60), at(90), at(120), at(150), at(0)]);
  assert.ok(reddish(px[0]), `one ghost before: ${px[0]}`);
  assert.ok(white(px[1]), `only one before: ${px[1]}`);
  for (let k = 2; k <= 5; k++) assert.ok(greenish(px[k]), `ghost ${k - 1} after: ${px[k]}`);
  for (let k = 3; k <= 5; k++) assert.ok(strength(px[k]) < strength(px[k - 1]) - 10, `ghost ${k - 1} after is fainter than ghost ${k - 2}: ${px[k - 1]} then ${px[k]}`);
  assert.ok(white(px[6]), `only four after: ${px[6]}`);
  assert.deepEqual(px[7], BLUE);

  // Kept with the view: a reload restores the settings (the onion skin itself stays a toggle).
  await page.reload();
  await page.waitForFunction(() => window.app?.ready === true);
  assert.deepEqual(await page.evaluate(() => { const o = window.app.animator.onion; return [o.before, o.after, o.step]; }), [1, 4, 3]);
  await page.getByRole('button', { name: 'Onion settings' }).click();
  assert.equal(await page.getByRole('dialog', { name: 'Onion settings' }).getByRole('spinbutton', { name: 'Frames after' }).inputValue(), '4');
  assert.deepEqual(page.errors, []);
});
