// The view transform. World coordinates are the document's (y down, as in SVG); screen
// coordinates are CSS pixels of the canvas:  screen = (world - [x, y]) * [zoom, zoomY].
// zoomY is optional (absent: equal to zoom): the graph editor plots 5 s against 360 degrees, so
// its camera scales x and y independently. The curve editor keeps them equal.
export const MIN_ZOOM = 0.01;
export const MAX_ZOOM = 1000;

export const createCamera = (x = 0, y = 0, zoom = 1, zoomY = zoom) => (zoomY === zoom ? { x, y, zoom } : { x, y, zoom, zoomY });

/** The vertical scale of a camera. */
export const zoomYOf = (cam) => cam.zoomY ?? cam.zoom;

export const worldToScreen = (cam, [wx, wy]) => [(wx - cam.x) * cam.zoom, (wy - cam.y) * (cam.zoomY ?? cam.zoom)];
export const screenToWorld = (cam, [sx, sy]) => [sx / cam.zoom + cam.x, sy / (cam.zoomY ?? cam.zoom) + cam.y];

/** The camera as an affine matrix [a, b, c, d, e, f] (Canvas2D order): world -> screen. */
export const cameraMatrix = (cam) => {
  const zy = cam.zoomY ?? cam.zoom;
  return [cam.zoom, 0, 0, zy, -cam.x * cam.zoom, -cam.y * zy];
};

/** Zoom by `factor` (both axes; [fx, fy] for each) keeping the world point under screen point `at` fixed. */
export function zoomAt(cam, factor, at) {
  const [fx, fy] = Array.isArray(factor) ? factor : [factor, factor];
  // The magnitude is clamped; a negative zoomY (values growing upwards, as a graph) keeps its sign.
  const clamp = (z) => Math.sign(z || 1) * Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, Math.abs(z)));
  const zoom = clamp(cam.zoom * fx);
  const [wx, wy] = screenToWorld(cam, at);
  if (cam.zoomY === undefined && fx === fy) return { x: wx - at[0] / zoom, y: wy - at[1] / zoom, zoom };
  const zoomY = clamp(zoomYOf(cam) * fy);
  return { x: wx - at[0] / zoom, y: wy - at[1] / zoomY, zoom, zoomY };
}

/** Pan by a screen-space delta. */
export const panBy = (cam, [dx, dy]) => ({ ...cam, x: cam.x - dx / cam.zoom, y: cam.y - dy / (cam.zoomY ?? cam.zoom) });

/** The camera that shows box { min, max } centred in a viewport of width x height with a margin. */
export function fitBox(box, width, height, margin = 60) {
  const w = Math.max(box.max[0] - box.min[0], 1e-9), h = Math.max(box.max[1] - box.min[1], 1e-9);
  let zoom = Math.min((width - 2 * margin) / w, (height - 2 * margin) / h);
  if (!Number.isFinite(zoom) || zoom <= 0) zoom = 1;
  zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, Math.min(zoom, 20)));
  const cx = (box.min[0] + box.max[0]) / 2, cy = (box.min[1] + box.max[1]) / 2;
  return { x: cx - width / 2 / zoom, y: cy - height / 2 / zoom, zoom };
}

/** A "nice" grid spacing in world units for the zoom: about 20-60 screen pixels per cell. */
export function gridStep(zoom) {
  const target = 40 / zoom;
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  for (const m of [1, 2, 5, 10]) if (m * p * zoom >= 20) return m * p;
  return 10 * p;
}
