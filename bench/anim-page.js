// In-page half of the renderer benchmark (bench/anim.bench.js loads it into bench/anim.html).
// window.animBench.load(json) restores the document; run(side, frames) draws `frames` frames,
// one per animation frame, and returns the work of each in ms: poseAt + draw + a 1-pixel
// read-back (so that the GPU or the rasteriser has really finished). Sides: 'canvas2d' and
// 'webgl2' (our back ends, forced) and 'naive' (a hand-written Canvas2D loop: cached Path2D,
// setTransform, fill, stroke), each on its own 1280 x 720 canvas.
import { poseAt } from '/src/anim/index.js';
import { restore } from '/src/doc/restore.js';
import { createBackend } from '/src/anim/render/index.js';
import { drawCurve } from '/src/splines/index.js';

const W = 1280, H = 720, VIEW = [1, 0, 0, 1, 0, 0];
let doc = null, curveOf = null, time = 0;
const sides = {};

function canvas() {
  const c = document.createElement('canvas');
  c.style.cssText = 'position:absolute;left:0;top:0';
  document.getElementById('stage').appendChild(c);
  return c;
}

function itemsAt(pose) {
  const items = [];
  for (const n of doc.scene.nodes) {
    const p = pose[n.id];
    items.push({ id: n.id, curves: n.shape.curves.map((id) => curveOf.get(id)), fillRule: n.shape.fillRule, matrix: p.matrix, alpha: p.alpha });
  }
  return items;
}

function naive() {
  const c = canvas(); c.width = W; c.height = H;
  const ctx = c.getContext('2d'), paths = new Map();
  for (const curve of doc.curves) { const p = new Path2D(); drawCurve(p, curve); paths.set(curve.id, p); }
  return {
    draw(pose) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, W, H);
      ctx.lineJoin = 'round'; ctx.lineCap = 'round';
      for (const n of doc.scene.nodes) {
        const m = pose[n.id].matrix, curve = curveOf.get(n.shape.curves[0]), path = paths.get(curve.id);
        ctx.setTransform(m[0], m[1], m[2], m[3], m[4], m[5]);
        ctx.globalAlpha = pose[n.id].alpha;
        ctx.fillStyle = curve.style.fill; ctx.fill(path);
        ctx.strokeStyle = curve.style.stroke; ctx.lineWidth = curve.style.width; ctx.stroke(path);
      }
    },
    read() { return ctx.getImageData(0, 0, 1, 1).data[0]; },
    info: 'naive Canvas2D loop',
    dispose() { c.remove(); },
  };
}

function ours(kind) {
  const c = canvas(), r = createBackend(kind, c);
  r.resize(W, H, 1);
  return {
    draw(pose) { r.draw({ view: VIEW, background: '#ffffff', items: itemsAt(pose) }); },
    read() { return r.readPixels(0, 0, 1, 1)[0]; },
    info: `${r.info.renderer}${r.info.msaa ? `, MSAA ${r.info.msaa}x` : ''}`,
    dispose() { r.dispose(); c.remove(); },
  };
}

// 'poses': poseAt alone, the evaluation's share of a frame.
const posesOnly = () => ({ draw() {}, read: () => 0, info: 'poseAt only', dispose() {} });
const make = (side) => (side === 'naive' ? naive() : side === 'poses' ? posesOnly() : ours(side));

window.animBench = {
  load(json) {
    for (const s of Object.values(sides)) s.dispose();
    for (const k of Object.keys(sides)) delete sides[k];
    doc = restore(json);
    curveOf = new Map(doc.curves.map((c) => [c.id, c]));
    return { nodes: doc.scene.nodes.length, tracks: doc.animation.tracks.length };
  },
  info(side) { sides[side] ??= make(side); return sides[side].info; },
  async run(side, frames) {
    const s = (sides[side] ??= make(side));
    const times = [];
    let sink = 0;
    for (let f = 0; f < frames; f++) {
      await new Promise((ok) => requestAnimationFrame(ok));
      const t0 = performance.now();
      time += 1 / 60;
      const pose = poseAt(doc, time);
      s.draw(pose);
      sink += s.read();
      times.push(performance.now() - t0);
    }
    return { times, sink };
  },
};
