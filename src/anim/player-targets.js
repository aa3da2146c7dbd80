// Where a player draws (player.js): the two kinds of target, each owning its canvas and the
// styles it sets on the page's element (and giving them back on dispose()).
//   elementTarget: a wrapper over the scene's visible rectangle in any element (position:
//     relative set on a static element; an element without a height gets the scene's
//     aspect-ratio), holding a layer surface (Canvas2D at once, WebGL2 swapped in once chosen).
//   canvasTarget: the page's own <canvas>, at its CSS size; the bars beside the scene (fit
//     'contain', 'none') are clipped away with CSS clip-path, and a dimension that came only
//     from its width/height attributes is fixed at its size (else every resize would grow it).
// makeTarget(el, { win, page, backend, swapped }) -> { surface, canvas (is it a canvas target),
//   layout(fitted, box, dpr) -> the view matrix, invalidate() (the next layout sizes the canvas),
//   clear(box, dpr) -> whether to draw an empty frame, accept(doc, box), failed(error), dispose() }.
import { visibleRect, viewOf } from './player-fit.js';
import { layerSurface, canvasSurface } from './player-surface.js';

export function elementTarget(el, { win, page, backend, swapped }) {
  const saved = { position: null, aspectRatio: null };
  if (win.getComputedStyle(el).position === 'static') { saved.position = el.style.position; el.style.position = 'relative'; }
  const wrapper = page.createElement('div');
  wrapper.className = 'spline-player';
  wrapper.setAttribute('role', 'img');
  wrapper.setAttribute('aria-label', 'Animation');
  Object.assign(wrapper.style, { position: 'absolute', left: '0', top: '0', width: '0', height: '0', overflow: 'hidden' });
  el.appendChild(wrapper);
  const surface = layerSurface(wrapper, backend, swapped);
  let drawn = '';
  return {
    surface, canvas: false,
    layout(fitted, box, dpr) {
      const r = visibleRect(fitted, box.width, box.height, dpr);
      Object.assign(wrapper.style, { left: `${box.left + r.x}px`, top: `${box.top + r.y}px`, width: `${r.width}px`, height: `${r.height}px` });
      const key = `${r.width}x${r.height}@${dpr}`;
      if (key !== drawn && r.width > 0 && r.height > 0) surface.resize(r.width, r.height, dpr);
      drawn = key;
      return viewOf(fitted, r.x, r.y);
    },
    invalidate() { drawn = ''; },
    clear: () => true,
    accept(doc, box) {
      if (box.height === 0 && el.clientHeight === 0 && !el.style.aspectRatio) {
        saved.aspectRatio = el.style.aspectRatio;
        el.style.aspectRatio = `${doc.scene.width} / ${doc.scene.height}`;
      }
    },
    failed(error) { wrapper.setAttribute('aria-label', `The animation could not be played: ${error.message}`); },
    dispose() {
      surface.dispose();
      wrapper.remove();
      if (saved.position !== null) el.style.position = saved.position;
      if (saved.aspectRatio !== null) el.style.aspectRatio = saved.aspectRatio;
    },
  };
}

export function canvasTarget(el, { win, backend, swapped }) {
  const saved = { width: el.style.width, height: el.style.height, clipPath: el.style.clipPath, bitmap: [el.width, el.height] };
  const pinned = pinIntrinsic(el, win);
  const surface = canvasSurface(el, backend, swapped);
  let drawn = '';
  // The bitmap at the box; the back end writes the CSS size, which goes back to the page's own (or our pin).
  const size = (box, dpr) => {
    surface.resize(box.width, box.height, dpr);
    el.style.width = pinned.width ?? saved.width;
    el.style.height = pinned.height ?? saved.height;
  };
  return {
    surface, canvas: true,
    layout(fitted, box, dpr) {
      const key = `${box.width}x${box.height}@${dpr}`;
      if (key !== drawn) size(box, dpr);
      const r = visibleRect(fitted, box.width, box.height, dpr);
      const covers = r.width >= box.width && r.height >= box.height;
      el.style.clipPath = covers ? saved.clipPath
        : `inset(${r.y}px ${box.width - r.x - r.width}px ${box.height - r.y - r.height}px ${r.x}px)`;
      drawn = key;
      return viewOf(fitted, 0, 0);
    },
    invalidate() { drawn = ''; },
    clear(box, dpr) {
      if (!(box.width > 0 && box.height > 0)) return false;
      size(box, dpr); drawn = '';
      el.style.clipPath = saved.clipPath;
      return true;
    },
    accept() {},
    failed() {},
    dispose() {
      surface.dispose();
      el.style.width = saved.width; el.style.height = saved.height; el.style.clipPath = saved.clipPath;
      [el.width, el.height] = saved.bitmap;
    },
  };
}

// A canvas whose CSS width or height follows its width/height attributes (no CSS size of its
// own) would grow with every resize to devicePixelRatio x its size: fix those at their size now.
function pinIntrinsic(canvas, win) {
  const w0 = canvas.clientWidth, h0 = canvas.clientHeight, aw = canvas.width, ah = canvas.height;
  const cs = win.getComputedStyle(canvas), cssW = cs.width, cssH = cs.height; // used sizes, as box-sizing counts them
  canvas.width = aw + 16; canvas.height = ah + 16;
  const followsW = canvas.clientWidth !== w0, followsH = canvas.clientHeight !== h0;
  canvas.width = aw; canvas.height = ah;
  return { width: followsW ? cssW : null, height: followsH ? cssH : null };
}
