// In-page half of the trim-path benchmark (bench/trims.bench.js loads it into bench/anim.html).
// window.trimsBench.load(staticJson, trimJson, fullJson) restores the documents; run(side, frames) draws
// `frames` frames, one per animation frame, and returns the work of each in ms: poseAt + frameOf
// (which cuts every trimmed curve at its trim, splines/trim.js) + draw + a 1-pixel read-back.
// Sides: '<backend>-static' draws the document without trims, '<backend>-trim' the same curves
// trimmed with values that change every frame, '<backend>-full' trimmed to nearly all (backend 'canvas2d' or 'webgl2', forced), each on
// its own 1280 x 720 canvas.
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

window.trimsBench = {
  load(staticJson, trimJson, fullJson) {
    for (const s of Object.values(sides)) s.dispose();
    for (const k of Object.keys(sides)) delete sides[k];
    docs.static = restore(staticJson);
    docs.trim = restore(trimJson);
    docs.full = restore(fullJson);
    return { curves: docs.trim.curves.length, tracks: docs.trim.animation.tracks.length };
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
