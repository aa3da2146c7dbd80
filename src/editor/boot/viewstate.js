// The view survives a reload: zoom, the world point at the canvas centre, grid, snap, grid size
// and polygons are kept in this browser (for any document, as Figma keeps a file's view), saved
// 150 ms after the last change and at once when the page is hidden.
import { parseGridSize } from '../snap.js';
import { MAX_PAN } from '../camera.js';
import { lifetime } from '../lifetime.js';

export const VIEW_KEY = 'spline-studio:view';

/** Put back the kept view (if any is readable), then keep every later change. */
export function installViewMemory(editor, storage) {
  const life = lifetime();
  if (!storage) return { dispose: life.dispose };
  try {
    const v = JSON.parse(storage.getItem(VIEW_KEY) ?? 'null');
    const ok = (n) => typeof n === 'number' && Number.isFinite(n);
    if (v && ok(v.cx) && ok(v.cy) && Math.abs(v.cx) <= MAX_PAN && Math.abs(v.cy) <= MAX_PAN && ok(v.zoom) && v.zoom > 0 && v.zoom <= 1000 && (v.zoomY === undefined || (ok(v.zoomY) && v.zoomY !== 0))) {
      const zy = v.zoomY ?? v.zoom, { width, height } = editor.viewport;
      const cam = { x: v.cx - width / 2 / v.zoom, y: v.cy - height / 2 / zy, zoom: v.zoom };
      if (v.zoomY !== undefined && v.zoomY !== v.zoom) cam.zoomY = v.zoomY;
      editor.setCamera(cam);
    }
    for (const name of ['grid', 'snap', 'polygons']) if (typeof v?.[name] === 'boolean' && editor.options[name] !== v[name]) editor.setOption(name, v[name]);
    if (v?.gridSize !== undefined && !parseGridSize(v.gridSize).error) editor.setOption('gridSize', v.gridSize);
  } catch { /* nothing kept, or unreadable: the fitted view */ }
  let timer = 0;
  const save = () => {
    timer = 0;
    const c = editor.camera, zy = c.zoomY ?? c.zoom, { width, height } = editor.viewport;
    const o = editor.options;
    const v = { cx: c.x + width / 2 / c.zoom, cy: c.y + height / 2 / zy, zoom: c.zoom, grid: !!o.grid, snap: !!o.snap, polygons: !!o.polygons, gridSize: o.gridSize };
    if (zy !== c.zoom) v.zoomY = zy;
    try { storage.setItem(VIEW_KEY, JSON.stringify(v)); } catch { /* full storage: the view lasts this session */ }
  };
  life.add(editor.on((what) => { if ((what.camera || what.options) && !timer) timer = setTimeout(save, 150); }));
  life.listen(window, 'pagehide', () => { if (timer) { clearTimeout(timer); save(); } });
  life.add(() => { if (timer) { clearTimeout(timer); save(); } }); // a change not yet kept is kept now
  return { dispose: life.dispose };
}
