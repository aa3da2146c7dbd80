// Reading the document's `reference` image (docs/format.md). Conventions of readers.js.
import { LIMITS, fail, within, own, isRecord, readBoolean, readNumber } from './readers.js';

export const DEFAULT_REFERENCE = Object.freeze({ x: 0, y: 0, opacity: 0.5, locked: false, hidden: false });
const DATA_IMAGE = /^data:image\/(?:png|jpeg|gif|webp);base64,[A-Za-z0-9+/]*={0,2}$/;

/**
 * The reference image traced over (an editor aid: drawn under the curves, never exported):
 * { src: a base64 data URL of a PNG, JPEG, GIF or WebP image, x, y (top-left), width, height
 * (document units, > 0), opacity 0..1, locked, hidden }. Absent or null: no image.
 */
export function readReference(r) {
  try {
    if (!isRecord(r)) fail('', 'expected an object or null');
    const src = own(r, 'src');
    if (typeof src !== 'string') fail('src', 'expected a data URL string (data:image/...;base64,...)');
    if (src.length > LIMITS.maxReferenceChars) fail('src', `image of ${(src.length / 1048576).toFixed(1)} MiB as a data URL, more than the limit of ${LIMITS.maxReferenceChars / 1048576} MiB`);
    if (!DATA_IMAGE.test(src)) fail('src', 'expected a base64 data URL of a PNG, JPEG, GIF or WebP image');
    const num = (k, fallback) => (own(r, k) === undefined ? fallback : readNumber(own(r, k), k));
    const size = (k) => {
      const v = own(r, k);
      if (v === undefined) fail(k, 'missing; expected a positive number');
      const n = readNumber(v, k);
      if (!(n > 0)) fail(k, 'expected a positive number');
      return n;
    };
    const opacity = num('opacity', DEFAULT_REFERENCE.opacity);
    if (opacity < 0 || opacity > 1) fail('opacity', 'expected a number from 0 to 1');
    return {
      src,
      x: num('x', DEFAULT_REFERENCE.x),
      y: num('y', DEFAULT_REFERENCE.y),
      width: size('width'),
      height: size('height'),
      opacity,
      locked: readBoolean(own(r, 'locked'), 'locked'),
      hidden: readBoolean(own(r, 'hidden'), 'hidden'),
    };
  } catch (error) {
    throw within('reference', error);
  }
}
