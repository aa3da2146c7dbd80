// The work of a GIF export after the drawing, in the order the frames come: the colours of every
// frame (the histogram, at half size), then the palette, then each frame mapped, differenced and
// compressed (quantize.js, gif.js). Pure and synchronous: the drawing is the caller's (images.js).
//   createGifWork({ width, height, fps, loop, dither, transparent })
//     -> { colours(rgba), palette() -> { colours, transparent }, frame(rgba) -> parts, finish() -> parts }
import { createHistogram, addPixels, medianCut, createMapper } from './quantize.js';
import { createGifEncoder } from './gif.js';

export function createGifWork({ width, height, fps, loop = true, dither = 'none', transparent = false }) {
  const hist = createHistogram();
  let gif = null, mapper = null, indices = null, colours = 0;
  return {
    /** A frame of the first pass (any size): its colours go into the palette. */
    colours(rgba) { addPixels(hist, rgba); },
    /** The palette of every colour seen: { colours, transparent } (transparent: any pixel was). */
    palette() {
      const see = transparent || hist.transparent > 0;
      const palette = medianCut(hist, 255);
      colours = palette.length / 3;
      mapper = createMapper(palette);
      gif = createGifEncoder({ width, height, palette, fps, loop, transparent: see });
      indices = new Uint8Array(width * height);
      return { colours, transparent: see };
    },
    /** One frame of the second pass (width x height RGBA): the GIF's bytes for it. */
    frame(rgba) {
      mapper.map(rgba, width, height, { dither, transparent: gif.transparentIndex, out: indices });
      return gif.add(indices);
    },
    finish: () => gif.finish(),
  };
}
