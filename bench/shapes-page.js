// In-page half of the shape-key benchmark (bench/shapes.bench.js loads it into bench/anim.html).
// window.shapesBench.load(staticJson, morphJson) restores both documents; run(side, frames)
// draws `frames` frames, one per animation frame, and returns the work of each in ms: poseAt +
// frameOf (which blends the shape keys at the time) + draw + a 1-pixel read-back. Sides:
// '<backend>-static' draws the document without shape tracks, '<backend>-morph' the same curves
// morphing (backend 'canvas2d' or 'webgl2', forced), each on its own 1280 x 720 canvas.
import { poseAt } from '/src/anim/index.js';
import { frameOf } from '/src/anim/frame.js';
import { restore } from '/src/doc/restore.js';
import { createBackend } from '/src/anim/render/index.js';

const W = 1280, H = 720, VIEW = [1, 0, 0, 1, 0, 0];
const docs = {}, sides = {};
let time = 0;

function make(side) {
  const [backend, which] = side.split('-');
  const c = document.createElement('canvas');
  c.style.cssText = 'position:absolute;left:0;top:0';
  document.getElementById('stage').appendChild(c);
  const r = createBackend(backend, c);
  r.resize(W, H, 1);
  return {
    draw(t) { const doc = docs[which]; r.draw(frameOf(doc, poseAt(doc, t), VIEW, { background: '#ffffff' })); },
    read() { return r.readPixels(0, 0, 1, 1)[0]; },
    dispose() { r.dispose(); c.remove(); },
  };
}

window.shapesBench = {
  load(staticJson, morphJson) {
    for (const s of Object.values(sides)) s.dispose();
    for (const k of Object.keys(sides)) delete sides[k];
    docs.static = restore(staticJson);
    docs.morph = restore(morphJson);
    return { curves: docs.morph.curves.length, tracks: docs.morph.animation.tracks.length };
  },
  async run(side, frames) {
    const s = (sides[side] ??= make(side));
    const times = [];
    let sink = 0;
    for (let f = 0; f < frames; f++) {
      await new Promise((ok) => requestAnimationFrame(ok));
      const t0 = performance.now();
      time += 1 / 60;
      s.draw(time);
      sink += s.read();
      times.push(performance.now() - t0);
    }
    return { times, sink };
  },
};
