// In-page half of the derivative plots' benchmark (bench/derivatives.bench.js loads it into
// bench/anim.html). The graph editor's own drawing code on a document of 100 tracks shown at
// once: window.derivBench.load(json) builds a Store, a GraphEditor and the graph's document view
// over every track; run(side, frames) draws `frames` frames, one per animation frame, each after
// panning the view by a pixel (so nothing drawn before can be reused), and returns the work of
// each in ms up to a 1-pixel read-back of the canvas drawn (the painted frame). Sides:
//   'values'       the value curves alone (draw.js drawBase: grid, curves, rulers)
//   'derivatives'  the velocity and acceleration strips (derivative-plots.js drawDerivatives)
// each on its own canvas the size the graph has at 1400 x 900 with the strips on.
import { Store } from '/src/doc/store.js';
import { checkAnimation } from '/src/doc/scene.js';
import { restore } from '/src/doc/restore.js';
import { Editor } from '/src/editor/editor.js';
import { GraphEditor } from '/src/editor/graph/editor.js';
import { createDocView } from '/src/editor/graph/project.js';
import { drawBase } from '/src/editor/graph/draw.js';
import { drawDerivatives } from '/src/editor/graph/derivative-plots.js';

const W = 1180, VALUE_H = 250, STRIPS_H = 210, DPR = 1;
let ged = null, canvases = null, duration = 5;

function canvas(h) {
  const c = document.createElement('canvas');
  c.style.cssText = `position:relative;display:block;width:${W}px;height:${h}px`;
  document.getElementById('stage').appendChild(c);
  return c;
}

window.derivBench = {
  load(json) {
    const doc = restore(json);
    const store = new Store(doc), main = new Editor({ store, validate: checkAnimation });
    const ids = doc.animation.tracks.map((t) => t.id);
    ged = new GraphEditor({ store, docView: createDocView({ ids: () => ids }), validate: checkAnimation, host: main, width: W, height: VALUE_H });
    ged.fitAll();
    duration = doc.animation.duration;
    canvases ??= { values: canvas(VALUE_H), derivatives: canvas(STRIPS_H) };
    return { tracks: ged.doc.curves.length };
  },
  async run(side, frames) {
    const c = canvases[side], ctx = c.getContext('2d');
    const times = [];
    let sink = 0;
    for (let f = 0; f < frames; f++) {
      await new Promise((ok) => requestAnimationFrame(ok));
      ged.panBy([f % 2 ? -1 : 1, 0]);
      const t0 = performance.now();
      const s = { width: W, dpr: DPR, duration, curves: ged.doc.curves, selectedId: null };
      if (side === 'values') drawBase(c, ged, { ...s, height: VALUE_H, fps: 30, speed: null, unit: '' });
      else drawDerivatives(c, ged, { ...s, height: STRIPS_H, unit: '' });
      sink += ctx.getImageData(0, 0, 1, 1).data[0];
      times.push(performance.now() - t0);
    }
    return { times, sink };
  },
};
