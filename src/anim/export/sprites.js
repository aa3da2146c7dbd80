// A sprite sheet: every frame of the animation in one PNG, in a grid, row by row, and an atlas of
// where each one is, in TexturePacker's "JSON (Hash)" format, which Phaser (load.atlas) and PixiJS
// (Assets.load -> Spritesheet) read:
//   { frames: { "frame-0000.png": { frame: { x, y, w, h }, rotated: false, trimmed: false,
//       spriteSourceSize: { x: 0, y: 0, w, h }, sourceSize: { w, h } }, ... },
//     animations: { "<name>": ["frame-0000.png", ...] },   (PixiJS: sheet.animations[name])
//     meta: { app, version, image, format: "RGBA8888", size: { w, h }, scale: "1" } }
// The grid is near square: c columns, r = ceil(n / c) rows, c chosen so that the sheet's sides are
// closest (c · w ≈ r · h). Frames are not trimmed or rotated: every one is the whole scene, so a
// player can place them without offsets. Pure: numbers in, layout and JSON out.
import { frameName } from './sequence.js';

/** Browsers make no canvas larger than this on a side (and PNG viewers struggle past it). */
export const MAX_SHEET_SIDE = 16384;

/** { columns, rows, width, height } of a near-square grid of `count` frames of w x h pixels. */
export function sheetLayout(count, w, h) {
  if (!(count >= 1 && w >= 1 && h >= 1)) throw new Error('a sprite sheet needs at least one frame of at least one pixel');
  let best = null;
  for (let columns = 1; columns <= count; columns++) {
    const rows = Math.ceil(count / columns);
    if (columns > 1 && (rows - 1) * columns >= count) continue; // a whole empty row: fewer columns do it
    const width = columns * w, height = rows * h;
    const score = Math.max(width, height) / Math.min(width, height) + (rows * columns - count) * 1e-9;
    if (!best || score < best.score || (score === best.score && width * height < best.width * best.height)) best = { columns, rows, width, height, score };
  }
  const { columns, rows, width, height } = best;
  return { columns, rows, width, height };
}

/** Whether the sheet fits the largest canvas; the message to say when it does not. */
export function sheetProblem(layout) {
  if (layout.width <= MAX_SHEET_SIDE && layout.height <= MAX_SHEET_SIDE) return null;
  return `The sheet would be ${layout.width.toLocaleString('en-US')} × ${layout.height.toLocaleString('en-US')} pixels, larger than ${MAX_SHEET_SIDE.toLocaleString('en-US')} a side: choose a smaller size or a lower frame rate.`;
}

/** Where frame `i` goes: its top-left corner. */
export const cellOf = (layout, i, w, h) => ({ x: (i % layout.columns) * w, y: Math.floor(i / layout.columns) * h });

/** The atlas JSON object (TexturePacker hash) of `count` frames of w x h in `layout`. */
export function sheetAtlas({ count, w, h, layout, image, name = 'animation', app = 'Spline Studio', version = '1', scale = 1 }) {
  const frames = {}, names = [];
  for (let i = 0; i < count; i++) {
    const key = frameName(i, count);
    const { x, y } = cellOf(layout, i, w, h);
    frames[key] = { frame: { x, y, w, h }, rotated: false, trimmed: false, spriteSourceSize: { x: 0, y: 0, w, h }, sourceSize: { w, h } };
    names.push(key);
  }
  return {
    frames,
    animations: { [name]: names },
    meta: { app, version, image, format: 'RGBA8888', size: { w: layout.width, h: layout.height }, scale: String(scale) },
  };
}
