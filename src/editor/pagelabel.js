// Where the page's size label goes: always outside the page, as Figma labels a frame. Above the
// page's top-left corner where the window has room for it and no artwork lies there (a drawing
// that spills over the page's top edge), else below its bottom-left corner; when both places
// hold artwork, the one on screen (above first). Screen pixels; the label's box is its text's.
// The artwork test uses each visible curve's exact box (splines/bounds.js, kept per curve object:
// curves are immutable), padded by half its stroke and mapped through its node's matrix at the
// playhead; past MAX_TESTED curves it is left out (the test would cost more than the label is
// worth on every frame of a huge drawing) and only the window's room decides.
import { bounds } from '../splines/index.js';
import { screenToWorld } from './camera.js';

const MAX_TESTED = 5000;
const GAP = 3; // px between the page's edge and the label
const boxes = new WeakMap();

function boxOf(c) {
  let b = boxes.get(c);
  if (!b) {
    const e = bounds(c), pad = c.style?.stroke !== 'none' && c.style?.width > 0 ? c.style.width / 2 : 0;
    b = [e.min[0] - pad, e.min[1] - pad, e.max[0] + pad, e.max[1] + pad];
    boxes.set(c, b);
  }
  return b;
}

/** Whether any visible curve's box meets the world box [x0, y0, x1, y1]. */
function artworkMeets(ed, doc, [x0, y0, x1, y1]) {
  let n = 0;
  for (const c of doc.curves) {
    if (c.hidden || !c.keys.length) continue;
    if (++n > MAX_TESTED) return false;
    let [a0, b0, a1, b1] = boxOf(c);
    const m = ed.matrixOf?.(c.id);
    if (m) {
      const xs = [], ys = [];
      for (const [x, y] of [[a0, b0], [a1, b0], [a0, b1], [a1, b1]]) { xs.push(m[0] * x + m[2] * y + m[4]); ys.push(m[1] * x + m[3] * y + m[5]); }
      a0 = Math.min(...xs); a1 = Math.max(...xs); b0 = Math.min(...ys); b1 = Math.max(...ys);
    }
    if (a0 <= x1 && a1 >= x0 && b0 <= y1 && b1 >= y0) return true;
  }
  return false;
}

/**
 * The label's place for the page at screen box { x, y, w, h } and a text of size tw x th:
 * { x, y, baseline: 'bottom' | 'top' } (the text's anchor), or null when it fits nowhere on screen.
 */
export function pageLabelSpot(ed, doc, page, tw, th) {
  const { width, height } = ed.viewport;
  const lx = page.x + 1;
  const spots = [
    { x: lx, y: page.y - GAP, baseline: 'bottom', box: [lx, page.y - GAP - th, lx + tw, page.y - GAP] },
    { x: lx, y: page.y + page.h + GAP, baseline: 'top', box: [lx, page.y + page.h + GAP, lx + tw, page.y + page.h + GAP + th] },
  ];
  const onScreen = (s) => s.box[0] >= 0 && s.box[1] >= 0 && s.box[2] <= width && s.box[3] <= height;
  const shown = spots.filter(onScreen);
  if (!shown.length) return null;
  const world = (s) => {
    const a = screenToWorld(ed.camera, [s.box[0], s.box[1]]), b = screenToWorld(ed.camera, [s.box[2], s.box[3]]);
    return [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[0], b[0]), Math.max(a[1], b[1])];
  };
  const free = shown.find((s) => !artworkMeets(ed, doc, world(s)));
  const { box, ...spot } = free ?? shown[0];
  return spot;
}
