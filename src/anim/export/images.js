// The exports made of the frames' pixels: animated GIF (gif.js), animated PNG (apng.js) and the
// sprite sheet (sprites.js), each drawing the frames of frames.js at time = i / fps (fps: the
// export's rate, rate.js) and writing its parts into a Blob store (blobstore.js) as it goes.
//   encodeGif(doc, opts)     two passes: the colours of every frame (the palette), then each frame
//                            mapped, differenced against the last and LZW-compressed
//   encodeApng(doc, opts)    each frame's changed region as a PNG from the canvas's own encoder
//   encodeSpriteSheet(doc, opts)  every frame drawn into one canvas, its PNG and the atlas, zipped
// opts: { width, height, fps, backend, signal, onProgress(done, count, phase) }. All throw an
// AbortError as soon as `signal` aborts; nothing is kept.
import { renderFrames, frameCount, abortError, nextTask } from './frames.js';
import { withFps } from './rate.js';
import { createBlobStore } from './blobstore.js';
import { createGifWork } from './gif-work.js';
import { createApngWriter } from './apng.js';
import { sheetLayout, sheetProblem, cellOf, sheetAtlas } from './sprites.js';
import { createZipWriter } from './zip.js';
import { changedBox, wordsOf } from './diff.js';

function makeCanvas(width, height) {
  if (typeof OffscreenCanvas === 'function') return new OffscreenCanvas(width, height);
  return Object.assign(document.createElement('canvas'), { width, height });
}

/**
 * Frames with their pixels (RGBA, not premultiplied): { index, count, canvas, rgba }. A Canvas2D
 * frame is read where it was drawn (its context made for reading); a WebGL2 one through a 2-D copy.
 */
async function* pixelFrames(doc, { width, height, backend = 'canvas2d', signal }) {
  let canvas = null;
  if (backend === 'canvas2d') {
    canvas = makeCanvas(width, height);
    canvas.getContext('2d', { willReadFrequently: true });
  }
  let copy = null;
  for await (const f of renderFrames(doc, { width, height, backend, canvas, signal })) {
    let ctx = f.canvas.getContext('2d', { willReadFrequently: true });
    if (!ctx) {
      copy ??= makeCanvas(width, height).getContext('2d', { willReadFrequently: true });
      copy.clearRect(0, 0, width, height);
      copy.drawImage(f.canvas, 0, 0);
      ctx = copy;
    }
    yield { ...f, rgba: ctx.getImageData(0, 0, width, height).data };
  }
}

function pngOf(canvas) {
  if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type: 'image/png' });
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png'));
}
const bytesOf = async (blob) => new Uint8Array(await blob.arrayBuffer());

/**
 * { blob, frames, colours, transparent } of an animated GIF; dither: 'none' | 'ordered' |
 * 'floyd-steinberg'. Two passes over the frames (gif-work.js): first their colours, drawn at half
 * size (the same fills, a quarter of the pixels to draw and read back), then each frame.
 * (The work in a worker while the page drew the next frame was tried: on this loaded 2-core
 * machine it took a quarter more CPU time and was slower, 12-17 s against 9-13 s at 800 x 600.)
 */
export async function encodeGif(doc, { width, height, fps = doc.animation.fps, dither = 'none', backend = 'canvas2d', signal = null, onProgress = null } = {}) {
  const d = withFps(doc, fps), count = frameCount(d.animation);
  const work = createGifWork({ width, height, fps, loop: d.animation.loop !== false, dither, transparent: doc.scene.background === 'none' });
  const small = { width: Math.max(1, Math.round(width / 2)), height: Math.max(1, Math.round(height / 2)) };
  for await (const { index, rgba } of pixelFrames(d, { ...small, backend, signal })) {
    work.colours(rgba);
    onProgress?.(index + 1, count, 'palette');
    await nextTask();
  }
  const { colours, transparent } = work.palette();
  const store = createBlobStore();
  for await (const { index, rgba } of pixelFrames(d, { width, height, backend, signal })) {
    for (const part of work.frame(rgba)) store.push(part);
    onProgress?.(index + 1, count, 'frames');
    await nextTask();
  }
  if (signal?.aborted) throw abortError(signal);
  for (const part of work.finish()) store.push(part);
  return { blob: new Blob(store.parts(), { type: 'image/gif' }), frames: count, colours, transparent };
}

/** { blob, frames } of an animated PNG (full colour and alpha; loops as the document does). */
export async function encodeApng(doc, { width, height, fps = doc.animation.fps, backend = 'canvas2d', signal = null, onProgress = null } = {}) {
  const d = withFps(doc, fps), count = frameCount(d.animation);
  const apng = createApngWriter({ width, height, frames: count, fps, loop: d.animation.loop !== false });
  const store = createBlobStore();
  const part = makeCanvas(1, 1), partCtx = part.getContext('2d');
  let prev = null;
  for await (const { index, canvas, rgba } of pixelFrames(d, { width, height, backend, signal })) {
    const words = wordsOf(rgba);
    // Only the region that changed is stored; an unchanged frame is one pixel that stays as it is.
    const box = prev ? changedBox(prev, words, width, height) ?? { x: 0, y: 0, w: 1, h: 1 } : null;
    let png;
    if (!box || box.w * box.h === width * height) png = await pngOf(canvas);
    else {
      part.width = box.w; part.height = box.h; // (clears it)
      partCtx.drawImage(canvas, box.x, box.y, box.w, box.h, 0, 0, box.w, box.h);
      png = await pngOf(part);
    }
    if (signal?.aborted) throw abortError(signal);
    for (const c of apng.add(await bytesOf(png), box ?? {})) store.push(c);
    prev = words;
    onProgress?.(index + 1, count, 'frames');
    await nextTask();
  }
  for (const c of apng.finish()) store.push(c);
  return { blob: new Blob(store.parts(), { type: 'image/apng' }), frames: count };
}

/** The sprite sheet's layout for an export of `doc` at width x height and `fps`, and its problem if any. */
export function spriteSheetPlan(doc, { width, height, fps = doc.animation.fps }) {
  const count = frameCount(withFps(doc, fps).animation);
  const layout = sheetLayout(count, width, height);
  return { count, layout, problem: sheetProblem(layout) };
}

/** { blob (a zip of <name>.png and <name>.json), frames, layout } of a sprite sheet. */
export async function encodeSpriteSheet(doc, { width, height, fps = doc.animation.fps, name = 'animation', scale = 1, backend = 'canvas2d', signal = null, onProgress = null, date = new Date() } = {}) {
  const d = withFps(doc, fps);
  const { count, layout, problem } = spriteSheetPlan(doc, { width, height, fps });
  if (problem) throw new Error(problem);
  const sheet = makeCanvas(layout.width, layout.height), ctx = sheet.getContext('2d');
  if (!ctx) throw new Error(`the browser could not make a ${layout.width} × ${layout.height} canvas`);
  for await (const { index, canvas } of renderFrames(d, { width, height, backend, signal })) {
    const { x, y } = cellOf(layout, index, width, height);
    ctx.drawImage(canvas, x, y);
    onProgress?.(index + 1, count, 'frames');
    await nextTask();
  }
  onProgress?.(count, count, 'writing');
  const png = await bytesOf(await pngOf(sheet));
  if (signal?.aborted) throw abortError(signal);
  sheet.width = sheet.height = 1; // let the big canvas go before the zip is made
  const atlas = sheetAtlas({ count, w: width, h: height, layout, image: `${name}.png`, name, scale });
  const zip = createZipWriter({ date });
  const parts = [...zip.add(`${name}.png`, png), ...zip.add(`${name}.json`, new TextEncoder().encode(JSON.stringify(atlas, null, 1))), ...zip.finish()];
  return { blob: new Blob(parts, { type: 'application/zip' }), frames: count, layout, atlas };
}
