// A canvas's backing store sized to CSS size x devicePixelRatio (both back ends): [w, h] in device pixels.
export function sizeCanvas(canvas, widthCss, heightCss, ratio = 1) {
  const w = Math.max(1, Math.round(widthCss * ratio)), h = Math.max(1, Math.round(heightCss * ratio));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  if (canvas.style) { canvas.style.width = `${widthCss}px`; canvas.style.height = `${heightCss}px`; }
  return [w, h];
}
