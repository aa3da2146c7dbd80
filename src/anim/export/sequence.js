// PNG-sequence export: every frame of frames.js (time = i / fps) as a PNG, frame-0000.png ...,
// stored in one zip (zip.js). One frame at a time: drawing the next frame while the canvas's PNG
// encoder still holds the last picture makes the browser copy the canvas, and was slower (fish,
// 1280 x 720, Canvas2D: 3 frames in flight 5.9 s, one at a time 2.5 s).
import { createZipWriter } from './zip.js';
import { renderFrames, frameCount, abortError, nextTask } from './frames.js';

export const frameName = (i, count) => `frame-${String(i).padStart(Math.max(4, String(count - 1).length), '0')}.png`;

function pngOf(canvas) {
  if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type: 'image/png' });
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png'));
}

/** { blob, frames } of a zip of PNG frames; onProgress(framesDone, count); AbortError on abort. */
export async function encodeFrames(doc, { width, height, backend = 'canvas2d', signal = null, onProgress = null, date = new Date() } = {}) {
  const count = frameCount(doc.animation);
  const zip = createZipWriter({ date });
  const chunks = [];
  let done = 0;
  for await (const { index, canvas } of renderFrames(doc, { width, height, backend, signal })) {
    const bytes = new Uint8Array(await (await pngOf(canvas)).arrayBuffer());
    if (signal?.aborted) throw abortError(signal);
    chunks.push(...zip.add(frameName(index, count), bytes));
    onProgress?.(++done, count);
    await nextTask();
  }
  chunks.push(...zip.finish());
  return { blob: new Blob(chunks, { type: 'application/zip' }), frames: count };
}
