// PNG-sequence export: every frame of frames.js (time = i / fps) as a PNG, frame-0000.png ...,
// stored in one zip (zip.js). The canvas's PNG encoder copies the picture when it is called, so
// a few encodings run while the next frames are drawn; entries are still added in frame order.
import { createZipWriter } from './zip.js';
import { renderFrames, frameCount, abortError, nextTask } from './frames.js';

const IN_FLIGHT = 3;

export const frameName = (i, count) => `frame-${String(i).padStart(Math.max(4, String(count - 1).length), '0')}.png`;

function pngOf(canvas) {
  if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type: 'image/png' });
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png'));
}

/** { blob, frames } of a zip of PNG frames; onProgress(framesDone, count); AbortError on abort. */
export async function encodeFrames(doc, { width, height, backend = 'canvas2d', signal = null, onProgress = null, date = new Date() } = {}) {
  const count = frameCount(doc.animation);
  const zip = createZipWriter({ date });
  const chunks = [], pending = [];
  let done = 0;
  const settle = async () => {
    const { index, png } = pending.shift();
    const bytes = new Uint8Array(await (await png).arrayBuffer());
    if (signal?.aborted) throw abortError(signal);
    chunks.push(...zip.add(frameName(index, count), bytes));
    onProgress?.(++done, count);
  };
  try {
    for await (const { index, canvas } of renderFrames(doc, { width, height, backend, signal })) {
      const png = pngOf(canvas);
      png.catch(() => {}); // awaited in order below; an early rejection must not go unhandled
      pending.push({ index, png });
      if (pending.length >= IN_FLIGHT) await settle();
      await nextTask();
    }
    while (pending.length) await settle();
  } finally { pending.length = 0; }
  chunks.push(...zip.finish());
  return { blob: new Blob(chunks, { type: 'application/zip' }), frames: count };
}
