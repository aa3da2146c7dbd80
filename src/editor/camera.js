// The view transform. World coordinates are the document's (y down, as in SVG); screen
// coordinates are CSS pixels of the canvas:  screen = (world - [x, y]) * [zoom, zoomY].
// zoomY is optional (absent: equal to zoom): the graph editor plots 5 s against 360 degrees, so
// its camera scales x and y independently. The curve editor keeps them equal.
// Every camera is finite and drawable: zoom within [MIN_ZOOM, MAX_ZOOM] (its magnitude), the
// top-left world point within MAX_PAN of the origin (twice the document's coordinate limit of
// 1e9), so that no input (a wheel delta of 1e308, NaN) makes the grid or the renderer loop or fail.
export const MIN_ZOOM = 0.01;
export const MAX_ZOOM = 1000;
export const MAX_PAN = 2e9;

const clampPan = (v, fallback) => (Number.isNaN(v) ? fallback : Math.min(MAX_PAN, Math.max(-MAX_PAN, v)));
const clampZoom = (z) => Math.sign(z || 1) * Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, Math.abs(z)));

export const createCamera = (x = 0, y = 0, zoom = 1, zoomY = zoom) => (zoomY === zoom ? { x, y, zoom } : { x, y, zoom, zoomY });

/** The vertical scale of a camera. */
const zoomYOf = (cam) => cam.zoomY ?? cam.zoom;

export const worldToScreen = (cam, [wx, wy]) => [(wx - cam.x) * cam.zoom, (wy - cam.y) * (cam.zoomY ?? cam.zoom)];
export const screenToWorld = (cam, [sx, sy]) => [sx / cam.zoom + cam.x, sy / (cam.zoomY ?? cam.zoom) + cam.y];

/** The camera as an affine matrix [a, b, c, d, e, f] (Canvas2D order): world -> screen. */
export const cameraMatrix = (cam) => {
  const zy = cam.zoomY ?? cam.zoom;
  return [cam.zoom, 0, 0, zy, -cam.x * cam.zoom, -cam.y * zy];
};

/**
 * Zoom by `factor` (both axes; [fx, fy] for each) keeping the world point under screen point `at`
 * fixed. A factor that is NaN or negative, or a point that is not finite, changes nothing; 0 and
 * Infinity zoom as far as the limits allow.
 */
export function zoomAt(cam, factor, at) {
  const [fx, fy] = Array.isArray(factor) ? factor : [factor, factor];
  if (!(fx >= 0) || !(fy >= 0) || !Number.isFinite(at?.[0]) || !Number.isFinite(at?.[1])) return cam;
  // The magnitude is clamped; a negative zoomY (values growing upwards, as a graph) keeps its sign.
  const zoom = clampZoom(cam.zoom * fx || Math.sign(cam.zoom) * MIN_ZOOM);
  const [wx, wy] = screenToWorld(cam, at);
  if (cam.zoomY === undefined && fx === fy) return { x: clampPan(wx - at[0] / zoom, cam.x), y: clampPan(wy - at[1] / zoom, cam.y), zoom };
  const zy = zoomYOf(cam);
  const zoomY = clampZoom(zy * fy || Math.sign(zy) * MIN_ZOOM);
  return { x: clampPan(wx - at[0] / zoom, cam.x), y: clampPan(wy - at[1] / zoomY, cam.y), zoom, zoomY };
}

/** Pan by a screen-space delta (a NaN delta changes nothing; a huge one stops at MAX_PAN). */
export const panBy = (cam, [dx, dy]) => ({
  ...cam,
  x: Number.isNaN(dx) ? cam.x : clampPan(cam.x - dx / cam.zoom, cam.x),
  y: Number.isNaN(dy) ? cam.y : clampPan(cam.y - dy / (cam.zoomY ?? cam.zoom), cam.y),
});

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
