// An animated GIF (GIF89a, https://www.w3.org/Graphics/GIF/spec-gif89a.txt) of indexed frames that
// share one global colour table. Pure: indices in, byte chunks out.
//   Header "GIF89a", Logical Screen Descriptor (the size, the global table's size), the global
//   colour table, NETSCAPE2.0 application extension (loop count 0 = for ever; left out for an
//   animation that plays once), then per frame a Graphic Control Extension (disposal, delay,
//   transparent index) and an image (descriptor, LZW data in sub-blocks), then the trailer 0x3B.
// Delays are centiseconds, frame i lasting round((i + 1) · 100 / fps) - round(i · 100 / fps), so
// they add up to the animation's length exactly (30 fps: 3, 4, 3, 3, 4, 3, ...). Browsers show a
// delay under 2 cs as 10 cs, so a GIF's rate is at most 50 fps (the export offers no more).
// Frames are made smaller by differencing, as gifsicle's optimiser does:
//   opaque animation: every frame is left in place (disposal 1) and the next one is only the
//     rectangle of pixels that changed, with the pixels that did not change inside it made
//     transparent (long runs of one code, which LZW packs tightly); an unchanged frame is one
//     transparent pixel, so the frame count and the delays stay as they are.
//   transparent animation (pixels with alpha < 128 are transparent): a pixel cannot go back to
//     transparent over a kept frame, so every frame is restored to the background (disposal 2,
//     cleared: what browsers and ffmpeg do) and drawn whole within the box of its opaque pixels.
// The transparent index is the one after the palette's colours (so a palette has at most 255).
// (Differencing the pixels before mapping, and mapping only the changed region, was tried: no
// faster, and files a third larger, since anti-aliased pixels that change a little often keep
// their palette entry.)
//   createGifEncoder({ width, height, palette, fps, loop, transparent })
//     -> { add(indices), finish(), transparentIndex }
import { lzwEncode, subBlocks } from './lzw.js';
import { changedBox, boxWhereNot } from './diff.js';

/** The delay of each of `count` frames at `fps`, in centiseconds; they add up to round(count · 100 / fps). */
export function gifDelays(count, fps) {
  const at = (i) => Math.round((i * 100) / fps);
  return Array.from({ length: count }, (_, i) => at(i + 1) - at(i));
}

const le16 = (v) => [v & 255, (v >> 8) & 255];

/** The colour table size exponent: 2^(bits) entries hold `n` colours (at least 2 entries). */
export const tableBits = (n) => Math.max(1, Math.ceil(Math.log2(Math.max(2, n))));

/** The pixels of `box`; with `prev`, those equal to prev's become `T` (left as they were). */
function crop(indices, width, { x, y, w, h }, prev = null, T = 0) {
  const out = new Uint8Array(w * h);
  for (let r = 0; r < h; r++) {
    const src = (y + r) * width + x, dst = r * w;
    if (!prev) { out.set(indices.subarray(src, src + w), dst); continue; }
    for (let c = 0; c < w; c++) { const v = indices[src + c]; out[dst + c] = v === prev[src + c] ? T : v; }
  }
  return out;
}

/**
 * palette: RGB triples (at most 255 colours); fps: the rate (delays); loop: true (for ever) or
 * false (once); transparent: whether frames have transparent pixels (index = palette colours).
 */
export function createGifEncoder({ width, height, palette, fps, loop = true, transparent = false }) {
  if (!(Number.isInteger(width) && Number.isInteger(height) && width > 0 && height > 0 && width <= 0xffff && height <= 0xffff)) throw new Error(`bad GIF size ${width} x ${height}`);
  const colours = palette.length / 3;
  if (!(colours >= 1 && colours <= 255 && Number.isInteger(colours))) throw new Error(`a GIF palette here has 1 to 255 colours, not ${colours}`);
  if (!(fps > 0 && fps <= 50)) throw new Error(`a GIF plays at most 50 frames a second, not ${fps}`);
  const T = colours; // the transparent index
  const bits = tableBits(colours + 1), size = 1 << bits;
  const codeSize = Math.max(2, bits);
  let index = 0, state = null, finished = false;
  const at = (i) => Math.round((i * 100) / fps);

  function header() {
    const table = new Uint8Array(size * 3);
    table.set(palette);
    const head = [...new TextEncoder().encode('GIF89a'), ...le16(width), ...le16(height),
      0x80 | (7 << 4) | (bits - 1), T, 0]; // global table, 8-bit colour resolution; background = transparent
    const netscape = loop ? [0x21, 0xff, 0x0b, ...new TextEncoder().encode('NETSCAPE2.0'), 0x03, 0x01, 0, 0, 0x00] : [];
    return [Uint8Array.from(head), table, Uint8Array.from(netscape)];
  }

  function image(pixels, { x, y, w, h }, disposal, hasTransparency, delay) {
    const gce = Uint8Array.of(0x21, 0xf9, 0x04, (disposal << 2) | (hasTransparency ? 1 : 0), ...le16(delay), T, 0x00);
    const desc = Uint8Array.of(0x2c, ...le16(x), ...le16(y), ...le16(w), ...le16(h), 0x00, codeSize);
    return [gce, desc, subBlocks(lzwEncode(pixels, codeSize))];
  }

  return {
    transparentIndex: T,
    get count() { return index; },
    /** One frame's indices (width x height, transparent pixels = transparentIndex): its bytes. */
    add(indices) {
      if (finished) throw new Error('the GIF is finished');
      if (indices.length !== width * height) throw new Error(`a frame has ${width * height} pixels, not ${indices.length}`);
      const delay = at(index + 1) - at(index);
      const out = index === 0 ? header() : [];
      if (transparent) {
        const box = boxWhereNot(indices, T, width, height) ?? { x: 0, y: 0, w: 1, h: 1 };
        out.push(...image(crop(indices, width, box), box, 2, true, delay));
      } else if (!state) {
        out.push(...image(indices, { x: 0, y: 0, w: width, h: height }, 1, false, delay));
      } else {
        const box = changedBox(indices, state, width, height);
        if (!box) out.push(...image(Uint8Array.of(T), { x: 0, y: 0, w: 1, h: 1 }, 1, true, delay));
        else out.push(...image(crop(indices, width, box, state, T), box, 1, true, delay));
      }
      if (!transparent) { state ??= new Uint8Array(width * height); state.set(indices); }
      index++;
      return out;
    },
    /** The trailer: the last byte of the file. */
    finish() {
      if (!index) throw new Error('no frames to write');
      finished = true;
      return [Uint8Array.of(0x3b)];
    },
  };
}
