// The player's geometry (pure, no DOM): where the scene rectangle (0, 0)-(width, height) of a
// document goes in a box of CSS pixels, and which part of the box shows it.
//   fitScene(sceneW, sceneH, boxW, boxH, fit) -> { scale, x, y, width, height }
//     fit 'contain': the whole scene, as large as fits (bars on two sides when aspects differ);
//     'cover': the box filled, the scene cropped on two sides; 'none': 1 scene unit = 1 CSS px.
//     Always centred. x, y: the scene's top-left corner in the box; width, height: its size there.
//   visibleRect(fitted, boxW, boxH, dpr) -> { x, y, width, height }: the scene's rectangle cut
//     to the box and snapped outwards to device pixels (so a canvas placed there is crisp).
//   viewOf(fitted, originX, originY) -> the view matrix (world -> CSS px of a canvas whose
//     top-left is at (originX, originY) in the box), as the renderer's frame.view wants it.
export const FITS = Object.freeze(['contain', 'cover', 'none']);

export function fitScene(sceneW, sceneH, boxW, boxH, fit = 'contain') {
  if (!FITS.includes(fit)) throw new TypeError(`fit must be ${FITS.map((f) => `'${f}'`).join(', ')}; got ${JSON.stringify(fit)}`);
  const sw = Math.max(1e-9, sceneW), sh = Math.max(1e-9, sceneH);
  const bw = Math.max(0, boxW), bh = Math.max(0, boxH);
  const scale = fit === 'none' ? 1 : fit === 'cover' ? Math.max(bw / sw, bh / sh) : Math.min(bw / sw, bh / sh);
  const width = sw * scale, height = sh * scale;
  return { scale, x: (bw - width) / 2, y: (bh - height) / 2, width, height };
}

export function visibleRect(fitted, boxW, boxH, dpr = 1) {
  const r = dpr > 0 && Number.isFinite(dpr) ? dpr : 1;
  const x0 = Math.max(0, fitted.x), y0 = Math.max(0, fitted.y);
  const x1 = Math.min(boxW, fitted.x + fitted.width), y1 = Math.min(boxH, fitted.y + fitted.height);
  if (!(x1 > x0) || !(y1 > y0)) return { x: 0, y: 0, width: 0, height: 0 };
  // Outwards to whole device pixels, but never past the box (it may itself end mid-pixel).
  const sx0 = Math.max(0, Math.floor(x0 * r + 1e-6) / r), sy0 = Math.max(0, Math.floor(y0 * r + 1e-6) / r);
  const sx1 = Math.min(boxW, Math.ceil(x1 * r - 1e-6) / r), sy1 = Math.min(boxH, Math.ceil(y1 * r - 1e-6) / r);
  return { x: sx0, y: sy0, width: sx1 - sx0, height: sy1 - sy0 };
}

export function viewOf(fitted, originX = 0, originY = 0) {
  return [fitted.scale, 0, 0, fitted.scale, fitted.x - originX, fitted.y - originY];
}
